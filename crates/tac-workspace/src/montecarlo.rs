//! Monte Carlo volumes with the exact reachability test, seeded and reproducible.

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tac_kinematics::TacGeometry;

/// A Monte Carlo estimate and its standard error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MonteCarloEstimate {
    /// The estimate.
    pub value: f64,
    /// One standard error.
    pub std_error: f64,
}

/// `n` uniform samples of the box [lo, hi], from ChaCha8 seeded with `seed`.
pub fn samples(
    lo: [f64; 3],
    hi: [f64; 3],
    n: usize,
    seed: u64,
) -> impl Iterator<Item = Vector3<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n).map(move |_| {
        Vector3::new(
            rng.random_range(lo[0]..hi[0]),
            rng.random_range(lo[1]..hi[1]),
            rng.random_range(lo[2]..hi[2]),
        )
    })
}

/// A binomial proportion `hits / n` and its standard error.
fn proportion(hits: usize, n: usize) -> MonteCarloEstimate {
    let f = hits as f64 / n.max(1) as f64;
    MonteCarloEstimate {
        value: f,
        std_error: (f * (1.0 - f) / n.max(1) as f64).sqrt(),
    }
}

/// Fraction of `n` uniform samples in the box [lo, hi] for which `hit` holds ([`samples`]).
pub fn fraction(
    lo: [f64; 3],
    hi: [f64; 3],
    n: usize,
    seed: u64,
    mut hit: impl FnMut(&Vector3<f64>) -> bool,
) -> MonteCarloEstimate {
    proportion(samples(lo, hi, n, seed).filter(|p| hit(p)).count(), n)
}

/// Volume of the box [lo, hi], m^3.
pub fn box_volume(lo: [f64; 3], hi: [f64; 3]) -> f64 {
    (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2])
}

/// The reachable volume inside [lo, hi] (exact test: knee-out IPK inside the joint limits), m^3.
pub fn reachable_volume(
    g: &TacGeometry<f64>,
    lo: [f64; 3],
    hi: [f64; 3],
    n: usize,
    seed: u64,
) -> MonteCarloEstimate {
    let f = fraction(lo, hi, n, seed, |p| g.ipk(p).is_ok());
    let v = box_volume(lo, hi);
    MonteCarloEstimate {
        value: f.value * v,
        std_error: f.std_error * v,
    }
}

/// Among uniform samples of [lo, hi] that `inside` accepts, the fraction that is unreachable,
/// and how many were accepted.
pub fn unreachable_inside(
    g: &TacGeometry<f64>,
    lo: [f64; 3],
    hi: [f64; 3],
    n: usize,
    seed: u64,
    inside: impl Fn(&Vector3<f64>) -> bool,
) -> (MonteCarloEstimate, usize) {
    let (mut accepted, mut bad) = (0usize, 0usize);
    for p in samples(lo, hi, n, seed).filter(|p| inside(p)) {
        accepted += 1;
        bad += usize::from(g.ipk(&p).is_err());
    }
    (proportion(bad, accepted), accepted)
}
