//! The controller against independent computations and a simulated plant.

use crate::common;

use common::*;
use nalgebra::{Vector3, Vector6};

use tac_control::*;
use tac_kinematics::crane::ElbowCrane;

use tac_kinematics::vessel::tac_base_motion;
use tac_kinematics::workspace::table4;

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
    cfg.feedforward = true;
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

/// Closed loop with the lag plant, PI and the model feed-forward: the TCP error in {n} shrinks
/// to the O(dt^2) of the one-step prediction, about 1e-6 m against metres of uncompensated
/// motion. (K_d = 0 here: with feed-forward the derivative term only adds the lag of the rate
/// filter, about K_d alpha_ddot tau; the paper's PID is `paper_pid_compensates`.)
#[test]
fn closed_loop_holds_the_tcp_still() {
    let mut cfg = config();
    cfg.feedforward = true;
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
        assert!(
            out.status.faults.is_empty(),
            "{:?} at {t}",
            out.status.faults
        );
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
    let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    // A target 5 m below the TCP in {n}: far outside the TAC's reach.
    let b = parked_base(&cfg, 0.0, 0.0);
    let target = tcp_in_n(&home, &b) + Vector3::new(0.0, 0.0, 5.0);
    let mut last = None;
    for i in 0..5_000u32 {
        let out = ctl.step(&inputs(
            f64::from(i) * DT,
            0.0,
            alpha,
            i,
            Command::Track(target.into()),
        ));
        plant(&mut alpha, &out.u_alpha, DT);
        last = Some(out);
    }
    let out = last.unwrap();
    assert_eq!(out.status.mode, Mode::Compensating, "{:?}", out.status);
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
    // Joints outside their travel (regression: accepted when the FPK still had a solution).
    assert!(matches!(
        Controller::new(config(), [2.0, 0.3, 0.3]),
        Err(ConfigError::OutOfRange {
            field: "alpha_now",
            value: 2.0,
            ..
        })
    ));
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
    cfg.feedforward = true;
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
            load: None,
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

/// Config apart from state: one prepared configuration drives two states, and each advances
/// exactly as a `Controller` of its own does.
#[test]
fn one_prepared_config_drives_several_states() {
    let cfg = config();
    let alpha0 = [0.35; 3];
    let prepared = cfg.prepare().unwrap();
    let (mut a, mut b) = (
        prepared.state_at(alpha0).unwrap(),
        prepared.state_at([0.3; 3]).unwrap(),
    );
    let mut whole = Controller::new(cfg, alpha0).unwrap();
    let target = [1.0, 2.0, 3.0];
    for k in 0..3000u32 {
        let t = f64::from(k) * DT;
        let cmd = if k < 100 {
            Command::Off
        } else {
            Command::HoldHere
        };
        let inp = inputs(t, 0.5, alpha0, k, cmd);
        let out_a = prepared.process(&mut a, &inp);
        let out_whole = whole.step(&inp);
        assert_eq!(out_a, out_whole, "tick {k}");
        let _ = prepared.process(&mut b, &inputs(t, 0.5, [0.3; 3], k, Command::Track(target)));
    }
    assert_eq!(whole.state(), &a);
    assert_ne!(a, b);
}
