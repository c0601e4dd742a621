//! Shared by the controller's tests: a vessel trajectory with Fossen-consistent nu, the
//! inputs of one tick, the TAC base's motion with the crane parked, and a lag plant (eq. 58).
#![allow(dead_code)]

use nalgebra::{Vector3, Vector6};
use tac_control::*;
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::frames::{euler_rate_matrix_inverse, r_b_n};
use tac_kinematics::vessel::{TacBaseMotion, tac_base_motion};
use tac_kinematics::workspace::table4;

pub const DT: f64 = 0.001;

pub fn config() -> ControllerConfig<'static, f64> {
    ControllerConfig::table4(DT, table4::hull())
}

/// A vessel trajectory (eta(t)) with nu from Fossen's kinematics: v = R^T p_dot,
/// omega = T(Theta)^-1 Theta_dot; the crane parked in the eq. (60) pose.
pub fn vessel(t: f64, amp: f64) -> ([f64; 6], [f64; 6]) {
    let eta = |t: f64| {
        Vector6::new(
            amp * 0.3 * (0.5 * t).sin(),
            amp * 0.4 * (0.45 * t + 0.3).sin(),
            amp * 0.8 * (0.62 * t).sin(),
            amp * 0.05 * (0.55 * t + 1.0).sin(),
            amp * 0.03 * (0.7 * t).sin(),
            0.2 + amp * 0.02 * (0.3 * t).sin(),
        )
    };
    let h = 1e-5;
    let e = eta(t);
    let e_dot = (eta(t + h) - eta(t - h)) / (2.0 * h);
    let v = r_b_n(e[3], e[4], e[5]).transpose() * e_dot.fixed_rows::<3>(0);
    let w = euler_rate_matrix_inverse(e[3], e[4]) * e_dot.fixed_rows::<3>(3);
    (e.into(), [v.x, v.y, v.z, w.x, w.y, w.z])
}

pub fn inputs(t: f64, amp: f64, alpha: [f64; 3], tick: u32, command: Command<f64>) -> Inputs<f64> {
    let (eta, nu) = vessel(t, amp);
    Inputs {
        eta,
        nu,
        mru_sequence: tick,
        beta: ElbowCrane::<f64>::eq60_pose().into(),
        beta_dot: [0.0; 3],
        alpha,
        encoder_sequence: tick,
        command,
        load: None,
    }
}

/// The TAC base's motion with the crane parked in the eq. (60) pose.
pub fn parked_base(cfg: &ControllerConfig<'static, f64>, t: f64, amp: f64) -> TacBaseMotion<f64> {
    let (eta, nu) = vessel(t, amp);
    let (t_t_b, _) = cfg
        .crane
        .forward_and_jacobian(&ElbowCrane::<f64>::eq60_pose())
        .unwrap();
    tac_base_motion(
        &Vector6::from(eta),
        &Vector6::from(nu),
        &t_t_b,
        &Vector3::zeros(),
        &Vector3::zeros(),
    )
}

/// A first-order lag per joint (eq. 58), integrated exactly over each tick (zero-order hold).
pub fn plant(alpha: &mut [f64; 3], u: &[f64; 3], dt: f64) {
    let a = (-dt / 0.2f64).exp();
    for k in 0..3 {
        alpha[k] = a * alpha[k] + (1.0 - a) * u[k];
    }
}

pub fn tcp_error_n(
    cfg: &ControllerConfig<'static, f64>,
    t: f64,
    amp: f64,
    alpha: &[f64; 3],
    target: &Vector3<f64>,
) -> f64 {
    let base = parked_base(cfg, t, amp);
    let p = cfg.geometry.fpk(&Vector3::from(*alpha)).unwrap();
    (tcp_in_n(&p, &base) - target).norm()
}
