//! The controller against independent computations, a simulated plant, and hostile inputs.

use nalgebra::{Vector3, Vector6};
use proptest::prelude::*;
use tac_control::*;
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::frames::{euler_rate_matrix, r_b_n};
use tac_kinematics::vessel::{TacBaseMotion, tac_base_motion};
use tac_kinematics::workspace::table4;

const DT: f64 = 0.001;

fn config() -> ControllerConfig<'static, f64> {
    ControllerConfig::table4(DT, table4::hull())
}

/// A vessel trajectory (eta(t)) with nu from Fossen's kinematics: v = R^T p_dot,
/// omega = T(Theta)^-1 Theta_dot; the crane parked in the eq. (60) pose.
fn vessel(t: f64, amp: f64) -> ([f64; 6], [f64; 6]) {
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
    let w = euler_rate_matrix(e[3], e[4])
        .unwrap()
        .try_inverse()
        .unwrap()
        * e_dot.fixed_rows::<3>(3);
    (e.into(), [v.x, v.y, v.z, w.x, w.y, w.z])
}

fn inputs(t: f64, amp: f64, alpha: [f64; 3], tick: u32, command: Command<f64>) -> Inputs<f64> {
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
    }
}

/// The TAC base's motion with the crane parked in the eq. (60) pose.
fn parked_base(cfg: &ControllerConfig<'static, f64>, t: f64, amp: f64) -> TacBaseMotion<f64> {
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

/// ERRATA item 8: v_ref^t is the time derivative of p_ref^t, along a moving vessel and crane.
#[test]
fn velocity_reference_is_the_derivative() {
    let crane = ElbowCrane::<f64>::table4();
    let p_d_n = Vector3::new(-18.0, 15.0, -36.0);
    let beta = |t: f64| {
        ElbowCrane::<f64>::eq60_pose()
            + Vector3::new(0.05 * t.sin(), 0.03 * (1.3 * t).sin(), 0.02 * t)
    };
    let at = |t: f64| {
        let (eta, nu) = vessel(t, 1.0);
        let h = 1e-6;
        let b_dot = (beta(t + h) - beta(t - h)) / (2.0 * h);
        let (t_t_b, jac) = crane.forward_and_jacobian(&beta(t)).unwrap();
        let tw = jac * b_dot;
        let base = tac_base_motion(
            &Vector6::from(eta),
            &Vector6::from(nu),
            &t_t_b,
            &tw.fixed_rows::<3>(0).into_owned(),
            &tw.fixed_rows::<3>(3).into_owned(),
        );
        reference(&p_d_n, &base)
    };
    for t in [0.0, 2.1, 5.5, 13.7] {
        let (_, v) = at(t);
        let h = 1e-4;
        let fd = (at(t + h).0 - at(t - h).0) / (2.0 * h);
        assert!((v - fd).amax() < 1e-6, "t {t}: {v} vs {fd}");
        assert!(v.norm() > 0.1, "the test trajectory must move");
    }
}

/// With a moving target, v_ref^t of `reference_moving` is the time derivative of p_ref^t.
#[test]
fn moving_target_velocity_is_the_derivative() {
    let cfg = config();
    let target = |t: f64| {
        (
            Vector3::new(-20.0 + 0.3 * t, 13.0 + 0.5 * (0.4 * t).sin(), -36.0),
            Vector3::new(0.3, 0.2 * (0.4 * t).cos(), 0.0),
        )
    };
    let at = |t: f64| {
        let (p, v) = target(t);
        reference_moving(&p, &v, &parked_base(&cfg, t, 1.0))
    };
    for t in [0.3, 4.0, 9.9] {
        let h = 1e-4;
        let fd = (at(t + h).0 - at(t - h).0) / (2.0 * h);
        assert!((at(t).1 - fd).amax() < 1e-6, "t {t}");
    }
}

/// Follow: the TCP tracks a target moving in {n} (0.1 m/s along x, a slow sway in y) while
/// the vessel moves, without re-blending; a non-finite target velocity is a TARGET fault.
#[test]
fn follow_tracks_a_moving_target() {
    const AMP: f64 = 0.4;
    let mut cfg = config();
    cfg.feedforward = Some(MotorModel {
        k_dc: 1.0,
        t_dc: 0.2,
    });
    cfg.gains.kd = 0.0;
    cfg.ramp_time = 1.0;
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let start = tcp_in_n(&home, &parked_base(&cfg, 0.0, AMP));
    let target = |t: f64| {
        let s = (t - 2.0).max(0.0);
        let p = start + Vector3::new(0.1 * s.min(6.0), 0.3 * (0.5 * s).sin(), 0.0);
        let v = Vector3::new(
            if s > 0.0 && s < 6.0 { 0.1 } else { 0.0 },
            0.15 * (0.5 * s).cos(),
            0.0,
        );
        (
            p,
            if t < 2.0 {
                Vector3::new(0.0, 0.0, 0.0)
            } else {
                v
            },
        )
    };
    let mut worst: f64 = 0.0;
    for i in 0..14_000u32 {
        let t = f64::from(i) * DT;
        let (p, v) = target(t);
        let out = ctl.step(&inputs(
            t,
            AMP,
            alpha,
            i,
            Command::Follow {
                p_d_n: p.into(),
                v_d_n: v.into(),
            },
        ));
        assert!(out.status.faults.is_empty(), "{:?}", out.status.faults);
        assert_eq!(
            out.status.saturated_by, 0.0,
            "t {t}: target kept inside the workspace"
        );
        plant(&mut alpha, &out.u_alpha, DT);
        if t > 3.0 {
            assert_eq!(ctl.mode(), Mode::Compensating, "t {t}");
            let (p1, _) = target(t + DT);
            let q = cfg.geometry.fpk(&Vector3::from(alpha)).unwrap();
            worst = worst.max((tcp_in_n(&q, &parked_base(&cfg, t + DT, AMP)) - p1).norm());
        }
    }
    // Measured 1.8e-5 m; without the target velocity in v_ref it is 1.5e-3 m.
    println!("follow: worst TCP error {worst:.2e} m");
    assert!(worst < 2e-4, "{worst}");
    let out = ctl.step(&inputs(
        14.0,
        AMP,
        alpha,
        14_000,
        Command::Follow {
            p_d_n: start.into(),
            v_d_n: [f64::NAN, 0.0, 0.0],
        },
    ));
    assert!(out.status.faults.intersects(Faults::TARGET));
    assert!(out.u_alpha.iter().all(|u| u.is_finite()));
}

/// A first-order lag per joint (eq. 58), integrated exactly over each tick (zero-order hold).
fn plant(alpha: &mut [f64; 3], u: &[f64; 3], dt: f64) {
    let a = (-dt / 0.2f64).exp();
    for k in 0..3 {
        alpha[k] = a * alpha[k] + (1.0 - a) * u[k];
    }
}

fn tcp_error_n(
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

/// Closed loop with the lag plant, PI and the model feed-forward: the TCP error in {n} shrinks
/// to the O(dt^2) of the one-step prediction, about 1e-6 m against metres of uncompensated
/// motion. (K_d = 0 here: with feed-forward the derivative term only adds the lag of the rate
/// filter, about K_d alpha_ddot tau; the paper's PID is `paper_pid_compensates`.)
#[test]
fn closed_loop_holds_the_tcp_still() {
    let mut cfg = config();
    cfg.feedforward = Some(MotorModel {
        k_dc: 1.0,
        t_dc: 0.2,
    });
    cfg.ramp_time = 1.0;
    cfg.gains.kd = 0.0;
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let amp = 1.0;
    // Start still at the home, then compensate "where you are now".
    let base0 = parked_base(&cfg, 0.0, amp);
    let target = tcp_in_n(&home, &base0);
    let (mut late_max, mut uncompensated_max) = (0.0f64, 0.0f64);
    let ticks = 60_000;
    for i in 0..ticks {
        let t = i as f64 * DT;
        let out = ctl.step(&inputs(t, amp, alpha, i, Command::Track(target.into())));
        assert!(out.status.faults.is_empty(), "{:?} at {t}", out.status.faults);
        plant(&mut alpha, &out.u_alpha, DT);
        if t > 20.0 {
            late_max = late_max.max(tcp_error_n(&cfg, t + DT, amp, &alpha, &target));
            uncompensated_max = uncompensated_max.max(tcp_error_n(
                &cfg,
                t + DT,
                amp,
                &cfg.geometry.ipk(&home).unwrap().into(),
                &target,
            ));
        }
    }
    assert_eq!(ctl.mode(), Mode::Compensating);
    assert!(
        uncompensated_max > 0.5,
        "the sea must move the TCP: {uncompensated_max}"
    );
    assert!(
        late_max < 1e-5,
        "error {late_max} m vs uncompensated {uncompensated_max} m"
    );
    println!("closed loop: TCP error {late_max:.3e} m vs uncompensated {uncompensated_max:.3} m");
}

/// The paper's PID alone (no feed-forward) also compensates, less tightly.
#[test]
fn paper_pid_compensates() {
    let cfg = config();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let alpha0: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut alpha = alpha0;
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let (mut late, mut unc) = (0.0f64, 0.0f64);
    let mut target = None;
    for i in 0..40_000u32 {
        let t = f64::from(i) * DT;
        let out = ctl.step(&inputs(t, 1.0, alpha, i, Command::HoldHere));
        plant(&mut alpha, &out.u_alpha, DT);
        if i == 0 {
            let b = parked_base(&cfg, 0.0, 1.0);
            target = Some(tcp_in_n(
                &cfg.geometry.fpk(&Vector3::from(alpha0)).unwrap(),
                &b,
            ));
        }
        if t > 20.0 {
            let tg = target.unwrap();
            late = late.max(tcp_error_n(&cfg, t + DT, 1.0, &alpha, &tg));
            unc = unc.max(tcp_error_n(&cfg, t + DT, 1.0, &alpha0, &tg));
        }
    }
    assert!(late < 0.1 * unc, "{late} vs {unc}");
}

#[allow(
    clippy::needless_range_loop,
    reason = "three parallel per-joint arrays"
)]
fn assert_sane(out: &Outputs<f64>, prev_u: &[f64; 3], cfg: &ControllerConfig<'static, f64>) {
    let all = out
        .u_alpha
        .iter()
        .chain(&out.alpha_ref)
        .chain(&out.alpha_dot_ref)
        .chain(&out.p_ref_t);
    for x in all {
        assert!(x.is_finite(), "non-finite output {out:?}");
    }
    for k in 0..3 {
        assert!(
            out.u_alpha[k] >= cfg.limits.u_min && out.u_alpha[k] <= cfg.limits.u_max,
            "{out:?}"
        );
        assert!(
            (out.u_alpha[k] - prev_u[k]).abs() <= cfg.limits.rate * cfg.dt * (1.0 + 1e-9) + 1e-15
        );
        assert!(
            out.alpha_ref[k] >= cfg.geometry.alpha_min() - 1e-9
                && out.alpha_ref[k] <= cfg.geometry.alpha_max() + 1e-9
        );
    }
    assert!(
        cfg.hull.plane_distance(&Vector3::from(out.p_ref_t)) <= 1e-9,
        "reference outside the hull"
    );
    assert!(cfg.geometry.ipk(&Vector3::from(out.p_ref_t)).is_ok());
    assert!(out.status.workspace_distance.is_finite() && out.status.saturated_by.is_finite());
}

/// A value that is sometimes sane, sometimes any f64 bit pattern (NaN, inf, subnormal, huge).
fn wild(sane: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => Just(sane),
        2 => (-1.0..1.0f64).prop_map(move |d| sane + d),
        1 => any::<u64>().prop_map(f64::from_bits),
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(f64::MIN_POSITIVE / 3.0), Just(1e300), Just(-1e300)],
    ]
}

fn wild_inputs() -> impl Strategy<Value = Inputs<f64>> {
    let six = |s: [f64; 6]| {
        [
            wild(s[0]),
            wild(s[1]),
            wild(s[2]),
            wild(s[3]),
            wild(s[4]),
            wild(s[5]),
        ]
    };
    let three = |s: [f64; 3]| [wild(s[0]), wild(s[1]), wild(s[2])];
    let beta: [f64; 3] = ElbowCrane::<f64>::eq60_pose().into();
    (
        six([0.1, -0.2, 0.5, 0.03, -0.02, 0.3]),
        six([0.1, 0.0, 0.2, 0.01, 0.01, 0.0]),
        three(beta),
        three([0.0; 3]),
        three([0.34, 0.34, 0.34]),
        (
            any::<u32>(),
            any::<u32>(),
            0u8..4,
            three([-20.7, 13.6, -36.0]),
        ),
    )
        .prop_map(
            |(eta, nu, beta, beta_dot, alpha, (mru, enc, c, target))| Inputs {
                eta,
                nu,
                mru_sequence: mru % 4,
                beta,
                beta_dot,
                alpha,
                encoder_sequence: enc % 4,
                command: match c {
                    0 => Command::Off,
                    1 => Command::HoldHere,
                    _ => Command::Track(target),
                },
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// 200 runs x 600 ticks = 120,000 ticks of hostile inputs: every output finite and within
    /// its limits, the reference always reachable.
    #[test]
    fn hostile_inputs_give_safe_outputs(seq in proptest::collection::vec(wild_inputs(), 600)) {
        let cfg = config();
        let mut ctl = Controller::new(cfg, [0.34; 3]).unwrap();
        let mut prev = [0.34; 3];
        for inp in &seq {
            let out = ctl.step(inp);
            assert_sane(&out, &prev, &cfg);
            prev = out.u_alpha;
        }
    }
}

/// Faults: a NaN burst, a stale motion sensor and a jump in alpha each put the controller in a
/// hold with finite, limited outputs; it recovers and compensates again when data are good.
#[test]
fn faults_hold_and_recover() {
    let cfg = config();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let mut prev = ctl
        .step(&inputs(0.0, 0.5, alpha, 0, Command::HoldHere))
        .u_alpha;
    let mut seq = 1u32;
    let mut modes = Vec::new();
    for i in 1..30_000u32 {
        let t = f64::from(i) * DT;
        let mut inp = inputs(t, 0.5, alpha, seq, Command::HoldHere);
        match i {
            5_000..5_100 => inp.eta[2] = f64::NAN,  // NaN burst
            10_000..10_200 => inp.mru_sequence = 7, // stale motion sensor
            15_000 => inp.alpha[1] += 0.3,          // encoder glitch
            20_000..20_050 => inp.nu[3] = f64::INFINITY,
            _ => {}
        }
        if !(10_000..10_200).contains(&i) {
            seq = seq.wrapping_add(1);
        }
        let out = ctl.step(&inp);
        assert_sane(&out, &prev, &cfg);
        prev = out.u_alpha;
        plant(&mut alpha, &out.u_alpha, DT);
        if modes.last() != Some(&out.status.mode) {
            modes.push(out.status.mode);
        }
        if (5_000..5_100).contains(&i) {
            assert!(out.status.faults.intersects(Faults::MRU_NON_FINITE));
            assert_eq!(out.status.mode, Mode::FaultHold);
        }
        if i == 10_199 {
            assert!(out.status.faults.intersects(Faults::MRU_STALE));
        }
        if i == 15_000 {
            assert!(out.status.faults.intersects(Faults::ALPHA_JUMP));
        }
    }
    assert_eq!(ctl.mode(), Mode::Compensating, "modes {modes:?}");
    assert!(
        modes.iter().filter(|m| **m == Mode::FaultHold).count() >= 3,
        "{modes:?}"
    );
    assert!(modes.contains(&Mode::Recovering));
}

/// Engage and disengage are smooth: the command changes by far less than the rate limit per
/// tick around the transitions, and the reference has no step. (Entering saturation does step
/// the velocity reference; that case is `saturation_is_reported`.)
#[test]
fn engage_and_disengage_are_smooth() {
    let cfg = config();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let mut prev: Option<Outputs<f64>> = None;
    let mut modes = Vec::new();
    for i in 0..20_000u32 {
        let t = f64::from(i) * DT;
        let command = if (2_000..12_000).contains(&i) {
            Command::HoldHere
        } else {
            Command::Off
        };
        let out = ctl.step(&inputs(t, 0.3, alpha, i, command));
        assert_eq!(
            out.status.saturated_by, 0.0,
            "this test must stay inside the workspace"
        );
        plant(&mut alpha, &out.u_alpha, DT);
        if let Some(p) = prev {
            let dp = (Vector3::from(out.p_ref_t) - Vector3::from(p.p_ref_t)).norm();
            assert!(
                dp < 3e-3,
                "reference step {dp} m at tick {i} ({:?})",
                out.status.mode
            );
            for k in 0..3 {
                assert!(
                    (out.u_alpha[k] - p.u_alpha[k]).abs() < 0.3 * cfg.limits.rate * DT,
                    "command step at {i}: {:?} -> {:?}, {:?}, {:?} -> {:?}",
                    p.u_alpha,
                    out.u_alpha,
                    out.status.mode,
                    p.status.pid[k],
                    out.status.pid[k]
                );
            }
        }
        if modes.last() != Some(&out.status.mode) {
            modes.push(out.status.mode);
        }
        prev = Some(out);
    }
    assert_eq!(
        modes,
        vec![
            Mode::Idle,
            Mode::Engaging,
            Mode::Compensating,
            Mode::Disengaging,
            Mode::Idle
        ]
    );
}

/// A reference outside the workspace is saturated onto the hull, and the status says by how
/// much.
#[test]
fn saturation_is_reported() {
    let cfg = config();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    // A target 5 m below the TCP in {n}: far outside the TAC's reach.
    let b = parked_base(&cfg, 0.0, 0.0);
    let target = tcp_in_n(&home, &b) + Vector3::new(0.0, 0.0, 5.0);
    let mut last = None;
    for i in 0..5_000u32 {
        last = Some(ctl.step(&inputs(
            f64::from(i) * DT,
            0.0,
            alpha,
            i,
            Command::Track(target.into()),
        )));
    }
    let out = last.unwrap();
    assert!(out.status.saturated_by > 1.0, "{:?}", out.status);
    assert!((out.status.workspace_distance - out.status.saturated_by).abs() < 1e-12);
    assert!(
        cfg.hull.plane_distance(&Vector3::from(out.p_ref_t)).abs() < 1e-9,
        "on the boundary"
    );
}

#[test]
fn bad_configuration_is_a_typed_error() {
    let mut cfg = config();
    cfg.dt = 0.0;
    assert!(matches!(
        cfg.validate(),
        Err(ConfigError::OutOfRange { field: "dt", .. })
    ));
    let mut cfg = config();
    cfg.gains.kp = f64::NAN;
    assert_eq!(
        cfg.validate(),
        Err(ConfigError::NonFinite { field: "gains.kp" })
    );
    let mut cfg = config();
    cfg.limits.u_max = cfg.limits.u_min;
    assert!(matches!(
        cfg.validate(),
        Err(ConfigError::OutOfRange {
            field: "limits.u_max",
            ..
        })
    ));
    assert!(matches!(
        Controller::new(config(), [f64::NAN, 0.0, 0.0]),
        Err(ConfigError::NonFinite { field: "alpha_now" })
    ));
    assert!(matches!(
        config().home(20.0),
        Err(ConfigError::HomeOutsideHull { .. })
    ));
    assert!(config().home(table4::X_D).is_ok());
    let e = ConfigError::OutOfRange {
        field: "dt",
        value: 0.0,
        min: 1e-5,
        max: 0.1,
    };
    assert!(e.to_string().contains("dt"));
}

/// The same controller in f32 (single-precision FPUs) with the f32 hull: it engages,
/// compensates and keeps the TCP still to a few micrometres (4.2e-6 m measured).
#[test]
fn single_precision_controller_compensates() {
    let cfg64 = config();
    let mut cfg = ControllerConfig::<f32>::table4(DT as f32, table4::hull_f32());
    cfg.feedforward = Some(MotorModel {
        k_dc: 1.0,
        t_dc: 0.2,
    });
    cfg.gains.kd = 0.0;
    let home = Vector3::new(table4::X_D as f32, 0.0, 0.0);
    let mut alpha: [f32; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let target = tcp_in_n(
        &Vector3::new(table4::X_D, 0.0, 0.0),
        &parked_base(&cfg64, 0.0, 1.0),
    );
    let mut late = 0.0f64;
    for i in 0..30_000u32 {
        let t = f64::from(i) * DT;
        let inp = inputs(
            t,
            1.0,
            alpha.map(f64::from),
            i,
            Command::Track(target.into()),
        );
        let inp32 = Inputs {
            eta: inp.eta.map(|x| x as f32),
            nu: inp.nu.map(|x| x as f32),
            mru_sequence: inp.mru_sequence,
            beta: inp.beta.map(|x| x as f32),
            beta_dot: [0.0; 3],
            alpha,
            encoder_sequence: inp.encoder_sequence,
            command: Command::Track(target.map(|x| x as f32).into()),
        };
        let out = ctl.step(&inp32);
        assert!(out.u_alpha.iter().all(|u| u.is_finite()));
        let mut a64 = alpha.map(f64::from);
        plant(&mut a64, &out.u_alpha.map(f64::from), DT);
        alpha = a64.map(|x| x as f32);
        if t > 20.0 {
            late = late.max(tcp_error_n(&cfg64, t + DT, 1.0, &a64, &target));
        }
    }
    assert_eq!(ctl.mode(), Mode::Compensating);
    println!("f32 closed loop: TCP error {late:.3e} m");
    assert!(late < 1e-4, "f32 TCP error {late} m");
}
