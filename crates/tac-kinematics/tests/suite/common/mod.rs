//! Independent reference computations and input strategies shared by the integration tests.
#![allow(dead_code)]

use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use tac_kinematics::TacGeometry;
use tac_kinematics::frames::rot_x;

/// The arm frame angles theta_i of eq. (1), as printed.
pub const THETA: [f64; 3] = [
    5.0 * std::f64::consts::PI / 6.0,
    1.5 * std::f64::consts::PI,
    std::f64::consts::PI / 6.0,
];

pub fn table4() -> TacGeometry<f64> {
    TacGeometry::table4()
}

/// R_{t_i}^t from eq. (1) through a plain rotation matrix (not the crate's exact constants).
pub fn r_ti(i: usize) -> Matrix3<f64> {
    rot_x(THETA[i])
}

/// Indented knee c_i^t, written from eqs. (3)-(4) as a knee plus l_p along y_{t_i}.
pub fn c_i(g: &TacGeometry<f64>, i: usize, alpha_i: f64) -> Vector3<f64> {
    let knee_ti = Vector3::new(
        g.l_a() * alpha_i.sin(),
        -g.l_k() - g.l_a() * alpha_i.cos(),
        0.0,
    );
    r_ti(i) * (knee_ti + Vector3::new(0.0, g.l_p(), 0.0))
}

/// Residual of eq. (6) for arm i: |p - c_i|^2 - l_r^2, m^2.
pub fn loop_residual(g: &TacGeometry<f64>, i: usize, alpha_i: f64, p: &Vector3<f64>) -> f64 {
    (p - c_i(g, i, alpha_i)).norm_squared() - g.l_r() * g.l_r()
}

/// Whether any angle at all closes arm i's loop: the distances from p to the circle of indented
/// knees (centre R_ti [0, a, 0], radius l_a, in the plane normal to z_{t_i}) span
/// [sqrt((rho - l_a)^2 + z^2), sqrt((rho + l_a)^2 + z^2)].
pub fn arm_can_reach(g: &TacGeometry<f64>, i: usize, p: &Vector3<f64>) -> (f64, f64) {
    let local = r_ti(i).transpose() * p;
    let rho = (local.x.powi(2) + (local.y - (g.l_p() - g.l_k())).powi(2)).sqrt();
    let z2 = local.z.powi(2);
    (
        ((rho - g.l_a()).powi(2) + z2).sqrt(),
        ((rho + g.l_a()).powi(2) + z2).sqrt(),
    )
}

/// Whether the knee-out root of eq. (6) (F decreasing through zero) exists for arm i inside the
/// joint limits, found by scanning F(alpha) = loop_residual on a fine grid.
pub fn scan_finds_knee_out_root(g: &TacGeometry<f64>, i: usize, p: &Vector3<f64>) -> bool {
    let n = 4000;
    let (lo, hi) = (g.alpha_min(), g.alpha_max());
    let mut prev = loop_residual(g, i, lo, p);
    (1..=n).any(|k| {
        let f = loop_residual(g, i, lo + (hi - lo) * k as f64 / n as f64, p);
        let down = prev > 0.0 && f < 0.0;
        prev = f;
        down
    })
}

/// Angles anywhere in the closed joint-limit box.
pub fn alpha_in_box(g: TacGeometry<f64>) -> impl Strategy<Value = Vector3<f64>> {
    let r = g.alpha_min()..=g.alpha_max();
    (r.clone(), r.clone(), r).prop_map(|(a, b, c)| Vector3::new(a, b, c))
}
