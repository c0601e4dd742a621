//! The TCP home p_d^t = [x_d, 0, 0] (paper section 8), defined precisely.
//!
//! The paper asks for the point "in the middle of the workspace" on the x_t axis. Here x_d is
//! the point of the x_t axis farthest from the workspace boundary dW: it maximises the radius
//! of the ball of reachable points around the home, so the TCP can move equally far in every
//! direction before reaching a joint limit or the end of a rod's reach.

use super::boundary::BoundarySamples;
use nalgebra::Vector3;

/// The home point and its clearance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Home {
    /// x_d, m along x_t.
    pub x_d: f64,
    /// Distance from [x_d, 0, 0] to the nearest sampled boundary point, m.
    pub margin: f64,
}

/// Maximises the distance to the boundary samples over x in [x_lo, x_hi] (the axis reach), by
/// a scan at 1 cm then golden-section search to 1e-7 m. The answer's error is bounded by the
/// sampling of dW (it overestimates the true clearance by at most the sample spacing in space).
pub fn home_on_axis(boundary: &BoundarySamples, x_lo: f64, x_hi: f64) -> Home {
    let clearance = |x: f64| {
        let p = Vector3::new(x, 0.0, 0.0);
        boundary
            .points
            .iter()
            .map(|q| (q - p).norm_squared())
            .fold(f64::INFINITY, f64::min)
            .sqrt()
    };
    let steps = ((x_hi - x_lo) / 0.01).ceil().max(1.0) as usize;
    let best = (0..=steps)
        .map(|i| x_lo + (x_hi - x_lo) * i as f64 / steps as f64)
        .map(|x| (x, clearance(x)))
        .fold(
            (x_lo, f64::NEG_INFINITY),
            |b, c| if c.1 > b.1 { c } else { b },
        );
    let (mut a, mut b) = ((best.0 - 0.01).max(x_lo), (best.0 + 0.01).min(x_hi));
    let phi = (5f64.sqrt() - 1.0) / 2.0;
    while b - a > 1e-7 {
        let (c, d) = (b - phi * (b - a), a + phi * (b - a));
        if clearance(c) > clearance(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let x_d = 0.5 * (a + b);
    Home {
        x_d,
        margin: clearance(x_d),
    }
}
