//! Named cases: the printed FPK's singular pose, the reach and joint-limit edges, the eq. (15)
//! degeneracy, all eight branches, and the typed errors.

use crate::common;

use common::*;
use nalgebra::Vector3;
use tac_kinematics::{
    Arm, Branch, GeometryError, KinematicsError, Limit, Singularity, TacGeometry,
};

/// ERRATA item 3: at alpha = 0 the printed C matrix is singular. The pose is symmetric: the
/// indented knees lie on a circle of radius l_k - l_p + l_a = 4 m, so p = [sqrt(7^2 - 4^2), 0, 0].
#[test]
fn fpk_at_zero_angles_is_exact() {
    let g = table4();
    let p = g.fpk(&Vector3::zeros()).unwrap();
    assert!(
        (p - Vector3::new(33f64.sqrt(), 0.0, 0.0)).amax() < 1e-14,
        "{p}"
    );
    // The printed method's C = [c_1 c_2 c_3] has rank 2 here (all c_i^t have x = 0).
    let c = nalgebra::Matrix3::from_columns(&[c_i(&g, 0, 0.0), c_i(&g, 1, 0.0), c_i(&g, 2, 0.0)]);
    assert!(c.determinant().abs() < 1e-12);
    // Nearby poses, where the printed method loses digits, stay exact round trips.
    for d in [1e-12, 1e-9, 1e-6, 1e-3] {
        let alpha = Vector3::new(d, -d, 0.5 * d);
        let back = g.ipk(&g.fpk(&alpha).unwrap()).unwrap();
        assert!((back - alpha).amax() < 1e-14, "d {d}: {back}");
    }
}

/// Along the axis the reach ends where the rods stretch in line with... the joint limit or the
/// rod length; just past the last reachable point IPK refuses with the right reason.
#[test]
fn just_outside_the_reach() {
    let g = table4();
    // alpha = alpha_max on all arms is the highest symmetric pose.
    let top = g.fpk(&Vector3::repeat(g.alpha_max())).unwrap();
    assert!(g.ipk(&top).is_ok());
    let above = top + Vector3::new(1e-6, 0.0, 0.0);
    assert!(matches!(
        g.ipk(&above),
        Err(KinematicsError::OutsideJointLimits {
            limit: Limit::Max,
            ..
        })
    ));
    // Out of every arm's reach: further than l_a + l_r from the pivots.
    let far = Vector3::new(g.l_a() + g.l_r() + 1e-6, 0.0, 0.0);
    let err = g.ipk(&far).unwrap_err();
    assert!(
        matches!(err, KinematicsError::NoRealSolution { arm: Arm::One, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("arm 1"));
}

#[test]
fn just_outside_the_joint_limits() {
    let g = table4();
    for (arm, limit, bound) in [
        (Arm::One, Limit::Min, g.alpha_min()),
        (Arm::Two, Limit::Max, g.alpha_max()),
        (Arm::Three, Limit::Min, g.alpha_min()),
    ] {
        let mut alpha = Vector3::repeat(0.3);
        alpha[arm.index()] = bound;
        let p = g.fpk(&alpha).unwrap();
        assert!(
            (g.ipk(&p).unwrap() - alpha).amax() < 1e-12,
            "at the limit itself"
        );
        let step = if limit == Limit::Min { -1e-7 } else { 1e-7 };
        alpha[arm.index()] = bound + step;
        let err = g.ipk(&g.fpk(&alpha).unwrap()).unwrap_err();
        match err {
            KinematicsError::OutsideJointLimits {
                arm: a,
                alpha: got,
                limit: l,
                bound: b,
            } => {
                assert_eq!((a, l), (arm, limit));
                assert!((got - (bound + step)).abs() < 1e-12 && (b - bound).abs() < 1e-15);
            }
            other => panic!("{arm}: {other}"),
        }
    }
}

/// ERRATA item 4: when g_i - e_i = 0 the printed quotient divides by zero; the root is
/// alpha_i = pi. Construct a TCP whose arm-2 knee-in solution is exactly pi.
#[test]
fn half_angle_degeneracy_gives_pi() {
    let g = table4();
    let c2 = c_i(&g, 1, std::f64::consts::PI);
    // In the arm-2 plane, a TCP l_r away from c_2(pi), on the side that makes the branch knee-in.
    let p = c2 + common::r_ti(1) * Vector3::new(g.l_r() * 0.6, g.l_r() * 0.8, 0.0);
    let a = g.solve_arm(Arm::Two, &p, Branch::KneeIn).unwrap();
    let other = g.solve_arm(Arm::Two, &p, Branch::KneeOut).unwrap();
    let pi = std::f64::consts::PI;
    let hit = (a.abs() - pi).abs().min((other.abs() - pi).abs());
    assert!(hit < 1e-12, "{a} {other}");
    assert!(loop_residual(&g, 1, a, &p).abs() < 1e-9);
    assert!(loop_residual(&g, 1, other, &p).abs() < 1e-9);
}

/// All 8 configurations close all three loops, and each branch has the sign of s.d it claims.
#[test]
fn eight_configurations() {
    let g = table4();
    let p = g.fpk(&Vector3::new(0.2, 0.4, -0.1)).unwrap();
    let mut seen = Vec::new();
    for k in 0..8 {
        let b = |bit: usize| {
            if k >> bit & 1 == 0 {
                Branch::KneeOut
            } else {
                Branch::KneeIn
            }
        };
        let branches = [b(0), b(1), b(2)];
        let alpha = Vector3::from_fn(|i, _| g.solve_arm(Arm::ALL[i], &p, branches[i]).unwrap());
        let sd = g.velocity_factors(&p, &alpha).sd;
        for i in 0..3 {
            assert!(loop_residual(&g, i, alpha[i], &p).abs() < 1e-9);
            assert_eq!(
                sd[i] > 0.0,
                branches[i] == Branch::KneeOut,
                "config {k} arm {i}"
            );
        }
        seen.push(alpha);
    }
    for (i, a) in seen.iter().enumerate() {
        for b in &seen[i + 1..] {
            assert!((a - b).amax() > 1e-3, "two configurations coincide");
        }
    }
    // Table 4's knee-in angles fold the knee back towards the base (|alpha| > 2.9 rad, wrapped
    // into (-pi, pi]): far outside the limits, so only the default branch is reachable.
    for arm in Arm::ALL {
        let a = g.solve_arm(arm, &p, Branch::KneeIn).unwrap();
        assert!(a.abs() > 2.9, "{arm}: {a}");
    }
    assert!(matches!(
        g.ipk_with(&p, [Branch::KneeIn, Branch::KneeOut, Branch::KneeOut]),
        Err(KinematicsError::OutsideJointLimits { arm: Arm::One, .. })
    ));
}

#[test]
fn non_finite_inputs_are_typed_errors() {
    let g = table4();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(
            g.ipk(&Vector3::new(5.0, bad, 0.0)),
            Err(KinematicsError::NonFinite { field: "p_c_t" })
        );
        assert_eq!(
            g.fpk(&Vector3::new(0.0, 0.0, bad)),
            Err(KinematicsError::NonFinite { field: "alpha" })
        );
    }
    // Huge but finite: unreachable, not NaN.
    assert!(matches!(
        g.ipk(&Vector3::new(1e200, 1e200, 0.0)),
        Err(KinematicsError::NoRealSolution { .. })
    ));
    // Degenerate arm: TCP on the axis of arm 1's knee circle (x = 0, y_1 = a).
    let on_axis = common::r_ti(0) * Vector3::new(0.0, g.a(), 0.0);
    assert_eq!(
        g.ipk(&on_axis),
        Err(KinematicsError::DegenerateArm { arm: Arm::One })
    );
}

#[test]
fn near_singular_is_typed() {
    let g = table4();
    let alpha = Vector3::new(0.1, 0.2, 0.3);
    let p = g.fpk(&alpha).unwrap();
    let f = g.velocity_factors(&p, &alpha);
    let m = f.measures();
    assert!(m.parallel > 0.1 && m.worst_serial().1 > 0.3, "{m:?}");
    match f.jacobian(2.0) {
        Err(KinematicsError::NearSingular {
            kind: Singularity::Parallel,
            measure,
            threshold,
        }) => {
            assert!((measure - m.parallel).abs() < 1e-15 && threshold == 2.0);
        }
        other => panic!("{other:?}"),
    }
    let (worst, _) = m.worst_serial();
    assert!(matches!(
        f.inverse_jacobian(2.0),
        Err(KinematicsError::NearSingular { kind: Singularity::Serial(a), .. }) if a == worst
    ));
    // A TCP in the base plane with the arms flat: s_i is parallel... its J^-1 is refused, not inf.
    let flat = g.velocity_factors(&Vector3::new(0.0, 0.0, 0.0), &Vector3::zeros());
    assert!(flat.inverse_jacobian(1e-6).is_err() || flat.jacobian(1e-6).is_err());
    let cond = f.condition_frobenius(1e-6).unwrap();
    assert!(cond >= 3.0 - 1e-12, "{cond}");
}

#[test]
fn geometry_validation_names_the_field() {
    let ok = |l_k, l_a, l_r, l_p, lo, hi| TacGeometry::<f64>::new(l_k, l_a, l_r, l_p, lo, hi);
    assert_eq!(ok(2.0, 3.25, 7.0, 1.25, -0.7, 1.2).map(|_| ()), Ok(()));
    assert_eq!(
        ok(f64::NAN, 3.25, 7.0, 1.25, -0.7, 1.2).unwrap_err(),
        GeometryError::NonFinite { field: "l_k" }
    );
    assert_eq!(
        ok(2.0, 0.0, 7.0, 1.25, -0.7, 1.2).unwrap_err(),
        GeometryError::NonPositive {
            field: "l_a",
            value: 0.0
        }
    );
    assert_eq!(
        ok(2.0, 3.25, 7.0, -1.0, -0.7, 1.2).unwrap_err(),
        GeometryError::NonPositive {
            field: "l_p",
            value: -1.0
        }
    );
    assert_eq!(
        ok(2.0, 3.25, 7.0, 1.25, 1.2, -0.7).unwrap_err(),
        GeometryError::InvertedLimits {
            alpha_min: 1.2,
            alpha_max: -0.7
        }
    );
    assert_eq!(
        ok(2.0, 3.25, 7.0, 1.25, -0.7, 3.2).unwrap_err(),
        GeometryError::LimitOutOfRange {
            field: "alpha_max",
            value: 3.2
        }
    );
    assert_eq!(
        ok(2.0, 3.25, 7.0, 1.25, f64::INFINITY, 1.0).unwrap_err(),
        GeometryError::NonFinite { field: "alpha_min" }
    );
    // Indented knees at least 0.75 + 3.25 cos(70 deg) = 1.86 m from the axis: a 1.5 m rod never
    // closes the loop.
    let e = ok(2.0, 3.25, 1.5, 1.25, -0.7, 70f64.to_radians()).unwrap_err();
    match e {
        GeometryError::RodTooShort { l_r, needed } => {
            assert_eq!(l_r, 1.5);
            assert!((needed - (0.75 + 3.25 * 70f64.to_radians().cos())).abs() < 1e-12);
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("l_r"));
}

#[test]
fn table4_is_valid() {
    let t = TacGeometry::<f64>::table4();
    let checked = TacGeometry::new(
        2.0,
        3.25,
        7.0,
        1.25,
        (-40f64).to_radians(),
        70f64.to_radians(),
    )
    .unwrap();
    assert_eq!(t, checked);
    assert_eq!(TacGeometry::<f64>::default(), t);
    let t32 = TacGeometry::<f32>::table4();
    assert_eq!(
        t32,
        TacGeometry::<f32>::new(
            2.0,
            3.25,
            7.0,
            1.25,
            (-40f32).to_radians(),
            70f32.to_radians()
        )
        .unwrap()
    );
}

/// The knee of eq. (3) (ERRATA item 1) is l_p from the indented knee and l_a from the pivot.
#[test]
fn knee_positions() {
    let g = table4();
    for arm in Arm::ALL {
        for a in [-0.5, 0.0, 0.7, 1.2] {
            let k = g.knee_t(arm, a);
            let pivot = g.r_ti_t(arm) * Vector3::new(0.0, -g.l_k(), 0.0);
            assert!(((k - pivot).norm() - g.l_a()).abs() < 1e-12);
            assert!(((c_i(&g, arm.index(), a) - k).norm() - g.l_p()).abs() < 1e-12);
        }
        // alpha = pi/2 puts the knee straight above the pivot, along +x_t.
        let up = g.knee_t(arm, std::f64::consts::FRAC_PI_2)
            - g.r_ti_t(arm) * Vector3::new(0.0, -g.l_k(), 0.0);
        assert!((up - Vector3::new(g.l_a(), 0.0, 0.0)).amax() < 1e-12);
    }
}

/// Found by the paper's grid method at h = 0.05 m: at (0, 0, 4.5) arm 2 has f = 0 and a double
/// root (D = 0) at alpha = pi; the quotient chosen was (0, 0), and IPK returned alpha_2 = 0,
/// which does not close the loop (residual -48.75 m^2), as a reachable point.
#[test]
fn tangent_root_with_f_zero() {
    let g = table4();
    let p = Vector3::new(0.0, 0.0, 4.5);
    for branch in [Branch::KneeOut, Branch::KneeIn] {
        let a = g.solve_arm(Arm::Two, &p, branch).unwrap();
        assert!((a.abs() - std::f64::consts::PI).abs() < 1e-12, "{a}");
        assert!(loop_residual(&g, 1, a, &p).abs() < 1e-9);
    }
    assert!(matches!(
        g.ipk(&p),
        Err(KinematicsError::OutsideJointLimits { arm: Arm::Two, .. })
    ));
    assert!(g.ipk_paper_criterion(&p).is_err());
}

/// The assembly-mode check of `ipk`: in this geometry (found by a random search over
/// geometries) the mirror intersection of the rod spheres, below the base plate, has the same
/// knee-out angles inside the limits, so the paper's criterion accepts it. Table 4 never gets
/// there (the mirror-point property test), but firmware for another geometry must not.
#[test]
fn mirror_assembly_is_rejected_for_other_geometries() {
    let g = TacGeometry::new(1.607, 1.502, 2.449, 0.589, -1.153, 1.377).unwrap();
    let alpha = Vector3::new(0.927847329842368, 0.6085285057649217, 0.8462646150306352);
    let upper = g.fpk(&alpha).unwrap();
    let c = |i: usize| c_i(&g, i, alpha[i]);
    let n = (c(0) - c(2)).cross(&(c(1) - c(2))).normalize();
    let mirror = upper - n * (2.0 * (upper - c(2)).dot(&n));
    assert!(mirror.x < 0.0, "below the base plate: {mirror}");
    let paper = g.ipk_paper_criterion(&mirror).unwrap();
    assert!((paper - alpha).amax() < 1e-9);
    assert_eq!(g.ipk(&mirror), Err(KinematicsError::LowerAssembly));
    assert!((g.ipk(&upper).unwrap() - alpha).amax() < 1e-9);
}
