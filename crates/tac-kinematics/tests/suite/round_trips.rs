//! Property tests of IPK, FPK and the Jacobian over the whole joint-limit box (Table 4).

use crate::common;

use common::*;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use tac_kinematics::{KinematicsError, TacGeometry};

fn config() -> ProptestConfig {
    ProptestConfig::with_cases(10_000)
}

proptest! {
    #![proptest_config(config())]

    /// IPK(FPK(alpha)) = alpha to 1e-9 rad.
    #[test]
    fn ipk_inverts_fpk(alpha in alpha_in_box(table4())) {
        let g = table4();
        let p = g.fpk(&alpha).unwrap();
        let back = g.ipk(&p).unwrap();
        prop_assert!((back - alpha).amax() < 1e-9, "alpha {alpha:?} -> {back:?}");
    }

    /// Around and beyond the workspace: whatever IPK accepts satisfies eq. (6) for all three arms,
    /// lies on the knee-out branch, and maps back through FPK to the same point to 1e-9 m; whatever
    /// it rejects is confirmed unreachable by an independent computation.
    #[test]
    fn ipk_decides_correctly(
        alpha in {
            let g = table4();
            let r = g.alpha_min() - 0.3..g.alpha_max() + 0.3;
            (r.clone(), r.clone(), r).prop_map(|(a, b, c)| Vector3::new(a, b, c))
        },
        dp in (-0.5..0.5f64, -0.5..0.5f64, -0.5..0.5f64),
    ) {
        let g = table4();
        let p = g.fpk(&alpha).unwrap() + Vector3::new(dp.0, dp.1, dp.2);
        check_ipk_decision(&g, &p)?;
    }

    /// Mirror points: FPK(alpha) reflected through the plane of the indented knees closes every
    /// loop with the same angles; IPK must tell them apart.
    #[test]
    fn ipk_decides_mirror_points(alpha in alpha_in_box(table4())) {
        let g = table4();
        let p = g.fpk(&alpha).unwrap();
        let (c1, c2, c3) = (c_i(&g, 0, alpha[0]), c_i(&g, 1, alpha[1]), c_i(&g, 2, alpha[2]));
        let n = (c1 - c3).cross(&(c2 - c3)).normalize();
        let mirror = p - n * (2.0 * (p - c3).dot(&n));
        for i in 0..3 {
            prop_assert!(loop_residual(&g, i, alpha[i], &mirror).abs() < 1e-9);
        }
        check_ipk_decision(&g, &mirror)?;
    }

    /// The same decision check over the paper's search cube (eq. 33).
    #[test]
    fn ipk_decides_correctly_in_cube(
        x in 0.0..10.25f64, y in -6.25..6.25f64, z in -6.25..6.25f64,
    ) {
        check_ipk_decision(&table4(), &Vector3::new(x, y, z))?;
    }

    /// IPK's sines and cosines from the half-angle tangents equal sin_cos of its angles, and
    /// the velocity factors built from them equal those built from the angles (the path they
    /// replace on the controller's step), to 1e-12; `ipk_solution` accepts exactly what `ipk`
    /// accepts, with the same angles.
    #[test]
    fn ipk_solution_matches_sin_cos_of_its_angles(
        alpha in alpha_in_box(table4()),
        dp in (-0.3..0.3f64, -0.3..0.3f64, -0.3..0.3f64),
    ) {
        let g = table4();
        let p = g.fpk(&alpha).unwrap() + Vector3::new(dp.0, dp.1, dp.2);
        match (g.ipk(&p), g.ipk_solution(&p)) {
            (Ok(a), Ok(sol)) => {
                prop_assert_eq!(a, sol.alpha);
                for i in 0..3 {
                    let (s, c) = a[i].sin_cos();
                    prop_assert!((sol.sin[i] - s).abs() < 1e-12 && (sol.cos[i] - c).abs() < 1e-12);
                }
                let (want, got) = (g.velocity_factors(&p, &a), g.velocity_factors_of(&p, &sol));
                for i in 0..3 {
                    prop_assert!((want.s[i] - got.s[i]).amax() < 1e-12);
                }
                prop_assert!((want.sd - got.sd).amax() < 1e-12);
                prop_assert!((want.det_a - got.det_a).abs() < 1e-12);
                if let (Ok(j1), Ok(j2)) = (want.inverse_jacobian(1e-6), got.inverse_jacobian(1e-6)) {
                    prop_assert!((j1 - j2).amax() < 1e-9 * j1.amax().max(1.0));
                }
            }
            (Err(e1), Err(e2)) => prop_assert_eq!(e1, e2),
            (a, b) => prop_assert!(false, "ipk {a:?} against ipk_solution {b:?}"),
        }
    }

    /// J (eq. 32) equals central finite differences of FPK; J^-1 (eq. 56) is its inverse.
    #[test]
    fn jacobian_matches_finite_differences(alpha in alpha_in_box(table4())) {
        let g = table4();
        let p = g.fpk(&alpha).unwrap();
        let j = g.jacobian(&p, &alpha).unwrap();
        let h = 1e-6;
        let mut fd = Matrix3::zeros();
        for k in 0..3 {
            let mut e = Vector3::zeros();
            e[k] = h;
            let col = (g.fpk(&(alpha + e)).unwrap() - g.fpk(&(alpha - e)).unwrap()) / (2.0 * h);
            fd.set_column(k, &col);
        }
        prop_assert!((j - fd).amax() < 1e-7 * j.amax().max(1.0), "J {j} vs FD {fd}");
        let j_inv = g.inverse_jacobian(&p, &alpha).unwrap();
        prop_assert!((j_inv * j - Matrix3::identity()).amax() < 1e-10);
    }
}

fn check_ipk_decision(g: &TacGeometry<f64>, p: &Vector3<f64>) -> Result<(), TestCaseError> {
    match g.ipk(p) {
        Ok(alpha) => {
            let (lo, hi) = (g.alpha_min() - 1e-12, g.alpha_max() + 1e-12);
            prop_assert!(
                alpha.iter().all(|a| (lo..=hi).contains(a)),
                "limits: {alpha:?}"
            );
            for i in 0..3 {
                let residual = loop_residual(g, i, alpha[i], p);
                prop_assert!(
                    residual.abs() < 1e-9 * g.l_r(),
                    "eq. (6) arm {i}: {residual:e}"
                );
            }
            let m = g.velocity_factors(p, &alpha);
            prop_assert!(m.sd.min() > 0.0, "not knee-out: s.d = {:?}", m.sd);
            let back = g.fpk(&alpha).unwrap();
            prop_assert!((back - p).amax() < 1e-9, "p {p:?} -> {back:?}");
        }
        Err(KinematicsError::NoRealSolution { arm, .. }) => {
            let (d_min, d_max) = arm_can_reach(g, arm.index(), p);
            prop_assert!(
                g.l_r() < d_min + 1e-12 || g.l_r() > d_max - 1e-12,
                "{arm} called unreachable, but rod {} in [{d_min}, {d_max}]",
                g.l_r()
            );
        }
        Err(KinematicsError::OutsideJointLimits { arm, .. }) => {
            prop_assert!(
                !scan_finds_knee_out_root(g, arm.index(), p),
                "{arm} called outside the limits, but a knee-out root lies inside"
            );
        }
        Err(KinematicsError::LowerAssembly) => {
            // The paper's criterion holds, the loops close, but FPK of those angles is the other
            // sphere intersection, higher up.
            let alpha = g.ipk_paper_criterion(p).unwrap();
            for i in 0..3 {
                prop_assert!(loop_residual(g, i, alpha[i], p).abs() < 1e-9 * g.l_r());
            }
            let upper = g.fpk(&alpha).unwrap();
            prop_assert!((upper - p).norm() > 1e-9, "mirror point {p:?} equals FPK");
            let knees = (c_i(g, 0, alpha[0]) + c_i(g, 1, alpha[1]) + c_i(g, 2, alpha[2])) / 3.0;
            prop_assert!(
                (upper - knees).x > (p - knees).x,
                "{p:?} is not below {upper:?}"
            );
        }
        Err(e) => prop_assert!(false, "unexpected error {e} at {p:?}"),
    }
    Ok(())
}
