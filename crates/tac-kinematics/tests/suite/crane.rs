//! Crane kinematics (paper section 7) against independent computations.

use nalgebra::{Matrix3, Matrix4, SVector, Vector3, Vector6};
use proptest::prelude::*;
use tac_kinematics::crane::{CraneError, DhChain, DhLink, Elbow, ElbowCrane, JointKind};
use tac_kinematics::frames::{euler_rate_matrix_inverse, r_b_n, skew};
use tac_kinematics::vessel::tac_base_motion;

/// eq. (38) typed in as printed (with Rot_x as the last factor), a plain 4 x 4 matrix.
fn a_matrix(a: f64, alpha: f64, d: f64, theta: f64) -> Matrix4<f64> {
    let (st, ct, sa, ca) = (theta.sin(), theta.cos(), alpha.sin(), alpha.cos());
    Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        a * ct, //
        st,
        ct * ca,
        -ct * sa,
        a * st, //
        0.0,
        sa,
        ca,
        d, //
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

/// The vee of a skew-symmetric matrix.
fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    ) * 0.5
}

/// A 5-link chain: link 2 fixed, link 4 prismatic, the rest revolute.
fn random_chain() -> impl Strategy<Value = [(f64, f64, f64, f64); 5]> {
    let row = (-5.0..5.0f64, -3.2..3.2f64, -5.0..5.0f64, -3.2..3.2f64);
    [row.clone(), row.clone(), row.clone(), row.clone(), row]
}

fn build(rows: &[(f64, f64, f64, f64); 5]) -> DhChain<f64, 5, 4> {
    let kinds = [
        JointKind::Revolute,
        JointKind::Fixed,
        JointKind::Revolute,
        JointKind::Prismatic,
        JointKind::Revolute,
    ];
    let links = core::array::from_fn(|j| {
        let (a, alpha, d, theta) = rows[j];
        match kinds[j] {
            JointKind::Revolute => DhLink::revolute(a, alpha, d, theta),
            JointKind::Prismatic => DhLink::prismatic(a, alpha, d, theta),
            JointKind::Fixed => DhLink::fixed(a, alpha, d, theta),
        }
    });
    DhChain::new(links).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// FK of a random DH table equals the plain product of eq. (38) matrices (eq. 39), for the
    /// end frame and every intermediate frame.
    #[test]
    fn fk_equals_matrix_product(rows in random_chain(), q in (-3.2..3.2f64, -3.2..3.2f64, -2.0..2.0f64, -3.2..3.2f64)) {
        let chain = build(&rows);
        let q = SVector::<f64, 4>::new(q.0, q.1, q.2, q.3);
        // Joint variables enter theta (revolute) or d (prismatic); link 2 is fixed.
        let vars = [
            (rows[0].2, rows[0].3 + q[0]),
            (rows[1].2, rows[1].3),
            (rows[2].2, rows[2].3 + q[1]),
            (rows[3].2 + q[2], rows[3].3),
            (rows[4].2, rows[4].3 + q[3]),
        ];
        let frames = chain.frames(&q).unwrap();
        let mut product = Matrix4::identity();
        for j in 0..5 {
            product *= a_matrix(rows[j].0, rows[j].1, vars[j].0, vars[j].1);
            prop_assert!((frames[j].to_homogeneous() - product).amax() < 1e-9, "frame {}", j + 1);
        }
        prop_assert!((chain.forward(&q).unwrap().to_homogeneous() - product).amax() < 1e-9);
    }

    /// The geometric Jacobian's columns equal central differences of FK: the linear part of
    /// the end origin, the angular part through R_dot R^T = S(omega).
    #[test]
    fn jacobian_matches_finite_differences(rows in random_chain(), q in (-3.2..3.2f64, -3.2..3.2f64, -2.0..2.0f64, -3.2..3.2f64)) {
        let chain = build(&rows);
        let q = SVector::<f64, 4>::new(q.0, q.1, q.2, q.3);
        let jac = chain.jacobian(&q).unwrap();
        let t = chain.forward(&q).unwrap();
        let h = 1e-6;
        for k in 0..4 {
            let mut e = SVector::<f64, 4>::zeros();
            e[k] = h;
            let (tp, tm) = (chain.forward(&(q + e)).unwrap(), chain.forward(&(q - e)).unwrap());
            let v = (tp.o - tm.o) / (2.0 * h);
            let w = vee(&((tp.r - tm.r) / (2.0 * h) * t.r.transpose()));
            prop_assert!((jac.fixed_view::<3, 1>(0, k) - v).amax() < 1e-6, "v col {k}");
            prop_assert!((jac.fixed_view::<3, 1>(3, k) - w).amax() < 1e-6, "w col {k}");
        }
    }

    /// FK(IK(tip)) = tip for the Table 4 crane, both elbows; IK(FK(beta)) = beta wherever the
    /// boom plane faces the target (the wrist ahead of the slewing axis; behind it, the IK
    /// returns the equivalent pose slewed by pi).
    #[test]
    fn crane_ik_inverts_fk(b0 in -3.1..3.1f64, b1 in -1.5..1.5f64, b2 in prop_oneof![-3.0..-0.05f64, 0.05..3.0f64]) {
        let crane = ElbowCrane::<f64>::table4();
        let beta = Vector3::new(b0, b1, b2);
        let tip = crane.forward(&beta).unwrap().o;
        // The wrist's horizontal reach in the boom plane: ahead of the axis for this beta_0.
        let reach = 19.2 * b1.cos() + 9.6 * (b1 + b2).cos();
        for elbow in [Elbow::Up, Elbow::Down] {
            let back = crane.inverse(&tip, elbow).unwrap();
            prop_assert!((crane.forward(&back).unwrap().o - tip).amax() < 1e-9);
        }
        if reach < 1e-3 {
            return Ok(());
        }
        // Elbow up has beta_2 > 0 here (the luffing axis points forward, y_2 down).
        let elbow = if b2 > 0.0 { Elbow::Up } else { Elbow::Down };
        let back = crane.inverse(&tip, elbow).unwrap();
        prop_assert!((back - beta).amax() < 1e-9, "{beta:?} -> {back:?}");
    }
}

/// Constant joint offsets, another base and the other slew twist: IK still inverts FK (regression for the
/// offsets being ignored, and for angle wrapping with offsets beyond pi).
#[test]
fn crane_ik_with_offsets_and_other_twist() {
    let chain = DhChain::new([
        DhLink::fixed(3.0, 0.4, 2.0, 0.3),
        DhLink::revolute(0.0, std::f64::consts::FRAC_PI_2, 4.0, 7.0),
        DhLink::revolute(12.0, 0.0, 0.0, -0.6),
        DhLink::revolute(8.0, 0.7, 0.0, 2.9),
    ])
    .unwrap();
    let crane = ElbowCrane::with_chain(chain).unwrap();
    for beta in [
        Vector3::new(0.3, 0.2, -1.0),
        Vector3::new(-2.5, 1.0, 0.4),
        Vector3::new(3.0, -0.8, -3.0),
    ] {
        let tip = crane.forward(&beta).unwrap().o;
        let found = [Elbow::Up, Elbow::Down].map(|e| crane.inverse(&tip, e).unwrap());
        for b in found {
            assert!((crane.forward(&b).unwrap().o - tip).amax() < 1e-9);
            assert!(b.iter().all(|a: &f64| a.abs() <= std::f64::consts::PI));
        }
        let wrapped = beta.map(|a| {
            (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
        });
        assert!(
            found.iter().any(|b| (b - wrapped).amax() < 1e-9),
            "{beta} not in {found:?}"
        );
    }
}

/// ERRATA item 6: the eq. (60) pose is the paper's Fig. 7 situation.
#[test]
fn eq60_pose_points_to_starboard_with_level_plates() {
    let crane = ElbowCrane::<f64>::table4();
    let t = crane.forward(&ElbowCrane::eq60_pose()).unwrap();
    // Slewed to starboard, beyond the side (B/2 = 9.6 m), at the crane base's x.
    assert!((t.o.x - -20.70).abs() < 1e-12, "{}", t.o);
    assert!((t.o.y - 19.2 * std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12 && t.o.y > 9.6);
    // Tip 6 m (base) + 13.58 m (boom) + 9.6 m (jib) above the vessel origin: z is down in {b}.
    assert!((t.o.z - -(6.0 + 19.2 * std::f64::consts::FRAC_1_SQRT_2 + 9.6)).abs() < 1e-12);
    // x_t straight up (-z_b): the TAC plates are parallel to the deck.
    assert!((t.r.column(0) - Vector3::new(0.0, 0.0, -1.0)).amax() < 1e-12);
    // y_t to port and z_t aft (alpha_4 = pi).
    assert!((t.r.column(1) - Vector3::new(0.0, -1.0, 0.0)).amax() < 1e-12);
    assert!((t.r.column(2) - Vector3::new(-1.0, 0.0, 0.0)).amax() < 1e-12);
    // It is the geometric elbow-down solution.
    let back = crane.inverse(&t.o, Elbow::Down).unwrap();
    assert!((back - ElbowCrane::eq60_pose()).amax() < 1e-12);
}

/// Section 8: with L_2d = L_2 + x_d the TCP home lands on the requested point.
#[test]
fn inverse_tcp_places_the_home_point() {
    let crane = ElbowCrane::<f64>::table4();
    let x_d = 6.96;
    let p_d_b = Vector3::new(-20.7, 15.0, -30.0);
    for elbow in [Elbow::Up, Elbow::Down] {
        let beta = crane.inverse_tcp(&p_d_b, x_d, elbow).unwrap();
        let t = crane.forward(&beta).unwrap();
        let home = t.apply(&Vector3::new(x_d, 0.0, 0.0));
        assert!((home - p_d_b).amax() < 1e-9, "{elbow:?}: {home}");
    }
}

#[test]
fn table4_matches_new() {
    let t = ElbowCrane::<f64>::table4();
    assert_eq!(ElbowCrane::new(-20.70, 3.00, 3.00, 19.20, 9.60).unwrap(), t);
    assert_eq!(ElbowCrane::<f64>::default(), t);
    assert_eq!(
        ElbowCrane::<f32>::new(-20.70, 3.00, 3.00, 19.20, 9.60).unwrap(),
        ElbowCrane::<f32>::table4()
    );
}

#[test]
fn crane_errors_are_typed() {
    let crane = ElbowCrane::<f64>::table4();
    let shoulder_b = Vector3::new(-20.7, 0.0, -6.0);
    let far = shoulder_b + Vector3::new(0.0, 30.0, 0.0);
    match crane.inverse(&far, Elbow::Up) {
        Err(CraneError::Unreachable { distance, min, max }) => {
            assert!(
                (distance - 30.0).abs() < 1e-9
                    && (min - 9.6).abs() < 1e-12
                    && (max - 28.8).abs() < 1e-12
            );
        }
        other => panic!("{other:?}"),
    }
    let near = shoulder_b + Vector3::new(0.0, 5.0, 0.0);
    assert!(matches!(
        crane.inverse(&near, Elbow::Up),
        Err(CraneError::Unreachable { .. })
    ));
    assert_eq!(
        crane.inverse(&(shoulder_b + Vector3::new(0.0, 0.0, -12.0)), Elbow::Up),
        Err(CraneError::OnSlewAxis)
    );
    assert_eq!(
        crane.inverse(&Vector3::new(f64::NAN, 0.0, 0.0), Elbow::Up),
        Err(CraneError::NonFinite {
            field: "target",
            link: 0
        })
    );
    assert_eq!(
        ElbowCrane::new(-20.7, 3.0, 3.0, 0.0, 9.6),
        Err(CraneError::NonPositive {
            field: "l_1",
            value: 0.0
        })
    );
    assert_eq!(
        crane.forward(&Vector3::new(0.0, f64::INFINITY, 0.0)),
        Err(CraneError::NonFinite {
            field: "q",
            link: 0
        })
    );
    // Chains: wrong joint count, bad limits, limits enforced by the IK.
    let r = DhLink::revolute(1.0, 0.0, 0.0, 0.0);
    assert_eq!(
        DhChain::<f64, 2, 1>::new([r, r]),
        Err(CraneError::JointCount {
            expected: 1,
            found: 2
        })
    );
    assert_eq!(
        DhChain::<f64, 1, 1>::new([r.with_limits(1.0, -1.0)]),
        Err(CraneError::InvalidLimits {
            link: 1,
            min: 1.0,
            max: -1.0
        })
    );
    assert_eq!(
        DhChain::<f64, 1, 1>::new([DhLink::revolute(f64::NAN, 0.0, 0.0, 0.0)]),
        Err(CraneError::NonFinite {
            field: "a",
            link: 1
        })
    );
    let [l1, l2, l3, l4] = *crane.chain().links();
    let limited =
        ElbowCrane::with_chain(DhChain::new([l1, l2, l3.with_limits(-1.0, 0.5), l4]).unwrap())
            .unwrap();
    let tip = crane.forward(&ElbowCrane::eq60_pose()).unwrap().o;
    let r = limited.inverse(&tip, Elbow::Down);
    assert!(r.is_ok(), "{r:?}");
    let steep = crane.forward(&Vector3::new(-1.5, -1.2, 0.8)).unwrap().o;
    assert!(matches!(
        limited.inverse(&steep, Elbow::Up),
        Err(CraneError::OutsideJointLimits { joint: 1, bound, .. }) if bound == -1.0
    ));
    assert_eq!(
        ElbowCrane::with_chain(
            DhChain::new([
                l1,
                l2.with_limits(-1.0, 1.0),
                DhLink::revolute(19.2, 0.0, 1.0, 0.0),
                l4
            ])
            .unwrap()
        ),
        Err(CraneError::NotElbow)
    );
    // A slew twist other than +-pi/2 tilts the boom plane off the slewing axis.
    let tilted = DhLink::revolute(0.0, 1.2, 3.0, 0.0);
    assert_eq!(
        ElbowCrane::with_chain(DhChain::new([l1, tilted, l3, l4]).unwrap()),
        Err(CraneError::NotElbow)
    );
}

/// eq. (49) and the TAC base velocity against finite differences in time, along a trajectory
/// of the vessel (eta(t), with nu derived from eta_dot through Fossen's kinematics) and of the
/// crane (beta(t), twist from J_beta).
#[test]
fn tac_base_velocity_is_the_time_derivative() {
    let crane = ElbowCrane::<f64>::table4();
    let eta = |t: f64| {
        Vector6::new(
            0.3 * t,
            0.5 * (0.7 * t).sin(),
            1.2 * (0.9 * t).sin(),
            0.08 * (0.6 * t).sin(),
            0.05 * (0.8 * t + 1.0).sin(),
            0.3 + 0.02 * t,
        )
    };
    let beta = |t: f64| {
        ElbowCrane::eq60_pose() + Vector3::new(0.1 * t.sin(), 0.05 * (2.0 * t).sin(), -0.04 * t)
    };
    let h = 1e-5;
    let motion = |t: f64| {
        let (e, b) = (eta(t), beta(t));
        let e_dot = (eta(t + h) - eta(t - h)) / (2.0 * h);
        let b_dot = (beta(t + h) - beta(t - h)) / (2.0 * h);
        // nu from eta_dot: v = R^T p_dot, omega = T(Theta)^-1 Theta_dot.
        let r = r_b_n(e[3], e[4], e[5]);
        let v = r.transpose() * e_dot.fixed_rows::<3>(0);
        let w = euler_rate_matrix_inverse(e[3], e[4]) * e_dot.fixed_rows::<3>(3);
        let nu = Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z);
        let twist = crane.jacobian(&b).unwrap() * b_dot;
        tac_base_motion(
            &e,
            &nu,
            &crane.forward(&b).unwrap(),
            &twist.fixed_rows::<3>(0).into_owned(),
            &twist.fixed_rows::<3>(3).into_owned(),
        )
    };
    for t in [0.0, 1.3, 4.7, 9.1] {
        let m = motion(t);
        let (p, q) = (motion(t + 1e-4), motion(t - 1e-4));
        let v_fd = (p.o_t_n - q.o_t_n) / 2e-4;
        let w_fd = vee(&((p.r_t_n - q.r_t_n) / 2e-4 * m.r_t_n.transpose()));
        assert!(
            (m.v_t_n - v_fd).amax() < 1e-5,
            "t {t}: {} vs {v_fd}",
            m.v_t_n
        );
        assert!(
            (m.w_t_n - w_fd).amax() < 1e-6,
            "t {t}: {} vs {w_fd}",
            m.w_t_n
        );
        // eq. (49) directly.
        let e = eta(t);
        let o = r_b_n(e[3], e[4], e[5]) * crane.forward(&beta(t)).unwrap().o + e.fixed_rows::<3>(0);
        assert!((m.o_t_n - o).amax() < 1e-12);
        assert!((skew(&m.w_t_n) + skew(&m.w_t_n).transpose()).amax() == 0.0);
    }
}

proptest! {
    /// The closed-form pose and Jacobian against the generic DH chain's products (the path
    /// they replace): within 1e-12 m, rad (and m/rad for J) for any joint angles and any
    /// elbow crane of this structure, twists included.
    #[test]
    fn closed_form_matches_the_dh_chain(
        beta in prop::array::uniform3(-7.0..7.0f64),
        dims in prop::array::uniform5(0.5..30.0f64),
        offsets in prop::array::uniform3(-3.2..3.2f64),
        twist_4 in -3.2..3.2f64,
        sign in any::<bool>(),
    ) {
        let half_pi = if sign { std::f64::consts::FRAC_PI_2 } else { -std::f64::consts::FRAC_PI_2 };
        let chain = DhChain::new([
            DhLink::fixed(-dims[0], 3.0, -dims[1], 0.4),
            DhLink::revolute(0.0, half_pi, dims[2], offsets[0]),
            DhLink::revolute(dims[3], 0.0, 0.0, offsets[1]),
            DhLink::revolute(dims[4], twist_4, 0.0, offsets[2]),
        ])
        .unwrap();
        let crane = ElbowCrane::with_chain(chain).unwrap();
        let beta = Vector3::from(beta);
        let (t, j) = crane.forward_and_jacobian(&beta).unwrap();
        let (t0, j0) = chain.forward_and_jacobian(&beta).unwrap();
        prop_assert!((t.r - t0.r).abs().max() < 1e-12);
        prop_assert!((t.o - t0.o).abs().max() < 1e-12 * (1.0 + t0.o.norm()));
        prop_assert!((j - j0).abs().max() < 1e-12 * (1.0 + j0.abs().max()));
        prop_assert_eq!(crane.forward(&beta).unwrap(), t);
    }
}

#[test]
fn closed_form_refuses_non_finite_angles_like_the_chain() {
    let crane = ElbowCrane::<f64>::table4();
    let bad = Vector3::new(0.0, f64::NAN, 0.0);
    assert_eq!(
        crane.forward(&bad).unwrap_err(),
        crane.chain().forward(&bad).unwrap_err()
    );
    assert!(crane.forward_and_jacobian(&bad).is_err());
}

/// Limits on the 5-link chain's four joints (link 2 fixed), each joint's pair ordered.
fn limited_chain(bounds: [(f64, f64); 4]) -> DhChain<f64, 5, 4> {
    let r = DhLink::revolute(1.0, 0.3, 0.5, 0.1);
    let [b0, b1, b2, b3] = bounds;
    let ordered = |(a, b): (f64, f64)| (a.min(b), a.max(b) + 1e-3);
    let lim = |l: DhLink<f64>, b| {
        let (lo, hi) = ordered(b);
        l.with_limits(lo, hi)
    };
    DhChain::new([
        lim(r, b0),
        DhLink::fixed(0.2, 0.0, 1.0, 0.0),
        lim(r, b1),
        lim(DhLink::prismatic(0.0, 0.0, 1.0, 0.0), b2),
        lim(r, b3),
    ])
    .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    /// `check_limits` (one flag over the cached limits, then the walk over the links) against
    /// the DH table read directly: Ok exactly when every value is finite and within its link's
    /// [min, max]; else the first non-finite value, or the first joint outside, with its bound.
    /// Values sit on the bounds, just outside them, and are NaN or infinite in some cases.
    #[test]
    fn check_limits_agrees_with_the_table(
        bounds in prop::array::uniform4((-2.0..2.0f64, -2.0..2.0f64)),
        picks in prop::array::uniform4((0usize..6, -2.5..2.5f64)),
    ) {
        let chain = limited_chain(bounds);
        let movable: Vec<_> = chain
            .links()
            .iter()
            .filter(|l| l.kind != JointKind::Fixed)
            .map(|l| l.limits)
            .collect();
        let q = SVector::<f64, 4>::from_fn(|j, _| {
            let (kind, v) = picks[j];
            let l = movable[j];
            match kind {
                0 => l.min,
                1 => l.max,
                2 => l.min - 1e-12,
                3 => [f64::NAN, f64::INFINITY][usize::from(v > 0.0)],
                _ => v,
            }
        });
        let want = if q.iter().any(|v| !v.is_finite()) {
            Err(CraneError::NonFinite { field: "q", link: 0 })
        } else {
            match q.iter().zip(&movable).position(|(v, l)| *v < l.min || *v > l.max) {
                None => Ok(()),
                Some(joint) => {
                    let (v, l) = (q[joint], movable[joint]);
                    Err(CraneError::OutsideJointLimits {
                        joint,
                        value: v,
                        bound: if v < l.min { l.min } else { l.max },
                    })
                }
            }
        };
        prop_assert_eq!(chain.check_limits(&q), want);
    }
}
