//! Reference generation (paper eqs. 49-55): the TCP set point seen from the moving TAC base.

use nalgebra::Vector3;
use tac_kinematics::Real;
use tac_kinematics::vessel::TacBaseMotion;

/// p_ref^t and v_ref^t for a fixed TCP target p_d^n, given the base's pose and velocity.
///
/// p_ref^t = R_n^t (p_d^n - o_t^n) with R_n^t = (R_t^n)^T (eq. 50). Its time derivative, with
/// R_t^n_dot = S(w_t^n) R_t^n and p_d^n constant, is
/// v_ref^t = -(R_t^n)^T (w_t^n x (p_d^n - o_t^n) + v_t^n). This replaces eqs. (52)-(54), which
/// mix frames (ERRATA item 8); the test `velocity_reference_is_the_derivative` checks it
/// against finite differences of p_ref^t along a moving trajectory.
pub fn reference<T: Real>(p_d_n: &Vector3<T>, base: &TacBaseMotion<T>) -> (Vector3<T>, Vector3<T>) {
    reference_moving(p_d_n, &Vector3::zeros(), base)
}

/// p_ref^t and v_ref^t for a moving target p_d^n with velocity v_d^n (m/s, {n}), e.g. the
/// calm-water TCP of a moving crane: eq. (50), and its derivative with
/// p_d^n_dot = v_d^n, v_ref^t = (R_t^n)^T (v_d^n - v_t^n - w_t^n x (p_d^n - o_t^n)).
pub fn reference_moving<T: Real>(
    p_d_n: &Vector3<T>,
    v_d_n: &Vector3<T>,
    base: &TacBaseMotion<T>,
) -> (Vector3<T>, Vector3<T>) {
    let rel_n = p_d_n - base.o_t_n;
    let p_ref_t = base.r_t_n.tr_mul(&rel_n);
    let v_ref_t = base
        .r_t_n
        .tr_mul(&(v_d_n - base.v_t_n - base.w_t_n.cross(&rel_n)));
    (p_ref_t, v_ref_t)
}

/// The TCP in {n} from its position in {t}: p_c^n = o_t^n + R_t^n p_c^t.
pub fn tcp_in_n<T: Real>(p_c_t: &Vector3<T>, base: &TacBaseMotion<T>) -> Vector3<T> {
    base.o_t_n + base.r_t_n * p_c_t
}
