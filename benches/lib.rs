//! Shared, deterministic inputs for the benchmarks: poses spread over the whole joint-limit box,
//! so that branch predictors and caches see realistic variety rather than one repeated point.

use nalgebra::Vector3;
use tac_kinematics::{Real, TacGeometry};

/// Number of distinct poses a benchmark cycles through (a power of two, for cheap wrapping).
pub const POSES: usize = 1024;

/// `POSES` joint-angle vectors in the geometry's limit box (a fixed linear congruential
/// sequence, so every run and machine measures the same inputs) and their TCP positions.
pub fn poses<T: Real>(g: &TacGeometry<T>) -> (Vec<Vector3<T>>, Vec<Vector3<T>>) {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut unit = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let (lo, hi): (f64, f64) = (to_f64(g.alpha_min()), to_f64(g.alpha_max()));
    let mut alphas = Vec::with_capacity(POSES);
    let mut points = Vec::with_capacity(POSES);
    while alphas.len() < POSES {
        let a = Vector3::from_fn(|_, _| nalgebra::convert::<f64, T>(lo + (hi - lo) * unit()));
        if let Ok(p) = g.fpk(&a) {
            alphas.push(a);
            points.push(p);
        }
    }
    (alphas, points)
}

fn to_f64<T: Real>(x: T) -> f64 {
    x.to_subset().unwrap_or(f64::NAN)
}
