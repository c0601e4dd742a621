//! Monte Carlo volumes with the exact reachability test, seeded and reproducible.

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tac_kinematics::TacGeometry;

/// A Monte Carlo estimate and its standard error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The estimate.
    pub value: f64,
    /// One standard error.
    pub std_error: f64,
}

/// Fraction of `n` uniform samples in the box [lo, hi] for which `hit` holds, with the samples
/// drawn from ChaCha8 seeded with `seed`.
pub fn fraction(
    lo: [f64; 3],
    hi: [f64; 3],
    n: usize,
    seed: u64,
    mut hit: impl FnMut(&Vector3<f64>) -> bool,
) -> Estimate {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut count = 0usize;
    for _ in 0..n {
        let p = Vector3::new(
            rng.random_range(lo[0]..hi[0]),
            rng.random_range(lo[1]..hi[1]),
            rng.random_range(lo[2]..hi[2]),
        );
        if hit(&p) {
            count += 1;
        }
    }
    let f = count as f64 / n.max(1) as f64;
    Estimate {
        value: f,
        std_error: (f * (1.0 - f) / n.max(1) as f64).sqrt(),
    }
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
) -> Estimate {
    let f = fraction(lo, hi, n, seed, |p| g.ipk(p).is_ok());
    let v = box_volume(lo, hi);
    Estimate {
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
) -> (Estimate, usize) {
    let mut accepted = 0usize;
    let mut bad = 0usize;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..n {
        let p = Vector3::new(
            rng.random_range(lo[0]..hi[0]),
            rng.random_range(lo[1]..hi[1]),
            rng.random_range(lo[2]..hi[2]),
        );
        if inside(&p) {
            accepted += 1;
            if g.ipk(&p).is_err() {
                bad += 1;
            }
        }
    }
    let f = bad as f64 / accepted.max(1) as f64;
    (
        Estimate {
            value: f,
            std_error: (f * (1.0 - f) / accepted.max(1) as f64).sqrt(),
        },
        accepted,
    )
}
