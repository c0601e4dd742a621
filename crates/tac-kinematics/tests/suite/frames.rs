//! Rotations, R_b^n (zyx, ERRATA item 5), T(Theta) and S(.) against independent computations.

use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use tac_kinematics::KinematicsError;
use tac_kinematics::frames::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// R_b^n = R_z(psi) R_y(theta) R_x(phi), orthonormal with det 1.
    #[test]
    fn r_b_n_is_zyx(phi in -3.2..3.2f64, theta in -1.5..1.5f64, psi in -3.2..3.2f64) {
        let r = r_b_n(phi, theta, psi);
        let product = rot_z(psi) * rot_y(theta) * rot_x(phi);
        prop_assert!((r - product).amax() < 1e-14);
        prop_assert!((r.transpose() * r - Matrix3::identity()).amax() < 1e-14);
        prop_assert!((r.determinant() - 1.0).abs() < 1e-14);
    }

    /// With Theta_dot = T(Theta) omega, d/dt R_b^n(Theta) = R_b^n S(omega) (Fossen eq. 2.55),
    /// by central differences in time.
    #[test]
    fn euler_rates_move_the_attitude(
        phi in -1.0..1.0f64, theta in -1.2..1.2f64, psi in -3.0..3.0f64,
        w in (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64),
    ) {
        let omega = Vector3::new(w.0, w.1, w.2);
        let rate = euler_rate_matrix(phi, theta).unwrap() * omega;
        let h = 1e-6;
        let at = |s: f64| r_b_n(phi + s * rate.x, theta + s * rate.y, psi + s * rate.z);
        let r_dot = (at(h) - at(-h)) / (2.0 * h);
        let expected = r_b_n(phi, theta, psi) * skew(&omega);
        prop_assert!((r_dot - expected).amax() < 1e-8, "{r_dot} vs {expected}");
    }

    #[test]
    fn skew_is_the_cross_product(v in (-9.0..9.0f64, -9.0..9.0f64, -9.0..9.0f64), u in (-9.0..9.0f64, -9.0..9.0f64, -9.0..9.0f64)) {
        let (v, u) = (Vector3::new(v.0, v.1, v.2), Vector3::new(u.0, u.1, u.2));
        prop_assert!((skew(&v) * u - v.cross(&u)).amax() < 1e-12);
        prop_assert!((skew(&v) + skew(&v).transpose()).amax() == 0.0);
    }
}

#[test]
fn elementary_rotations_turn_the_right_way() {
    let q = std::f64::consts::FRAC_PI_2;
    assert!((rot_z(q) * Vector3::x() - Vector3::y()).amax() < 1e-15);
    assert!((rot_x(q) * Vector3::y() - Vector3::z()).amax() < 1e-15);
    assert!((rot_y(q) * Vector3::z() - Vector3::x()).amax() < 1e-15);
}

#[test]
fn euler_rate_map_refuses_gimbal_lock() {
    let err = euler_rate_matrix(0.1, std::f64::consts::FRAC_PI_2).unwrap_err();
    assert!(
        matches!(err, KinematicsError::PitchSingular { .. }),
        "{err}"
    );
    assert!(euler_rate_matrix(0.1, f64::NAN).is_err());
    assert!(euler_rate_matrix(0.1, 1.5).is_ok());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// The closed-form T(Theta)^-1 (Fossen eq. 2.42) is the inverse of T(Theta) (eq. 2.41).
    #[test]
    fn euler_rate_inverse_inverts(phi in -3.1f64..3.1, theta in -1.5f64..1.5) {
        let t = euler_rate_matrix(phi, theta).unwrap();
        let t_inv = euler_rate_matrix_inverse(phi, theta);
        let err = (t * t_inv - Matrix3::identity()).abs().max();
        prop_assert!(err < 1e-12, "|T T^-1 - I| = {err}");
        let lu = t.try_inverse().unwrap();
        prop_assert!((lu - t_inv).abs().max() < 1e-9 * lu.abs().max());
    }
}
