//! Compensation that is claimed is compensation that happens (issue 31): the integrator that
//! unwinds after a large error, commands that arrive on a faulty tick, and the tracking
//! supervision that reports a loop which does not follow.

use crate::common;

use common::*;
use nalgebra::Vector3;
use tac_control::*;
use tac_kinematics::workspace::table4;

/// Regression (issue 31): the integrator latched. Conditional integration judged the integral
/// against the rate clip, so once K_i e dt alone exceeded one tick's rate limit (|e| above
/// about 0.05 rad) the integral never moved again and the joints stayed 0.5-0.9 m off their
/// reference with the mode "compensating". Here the encoders freeze for 1 s while the sea moves
/// the joints' reference away (the commands are held), then come back: within the way back
/// plus the loop's settling time the joints and the TCP are where a twin controller that never
/// lost its encoders has them.
#[test]
fn the_integrator_unwinds_after_a_large_error() {
    let cfg = config();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let alpha0: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let amp = 1.5;
    let target = tcp_in_n(&home, &parked_base(&cfg, 0.0, amp));
    let run = |dropout: bool| {
        let mut alpha = alpha0;
        let mut ctl = Controller::new(cfg, alpha).unwrap();
        let (mut enc_seq, mut reading) = (0u32, alpha);
        let mut trace = Vec::new();
        for i in 0..40_000u32 {
            let t = f64::from(i) * DT;
            // The encoders stop updating from 10 s to 11 s: counter and reading frozen.
            if !(dropout && (10_000..11_000).contains(&i)) {
                enc_seq = enc_seq.wrapping_add(1);
                reading = alpha;
            }
            let mut inp = inputs(t, amp, reading, i, Command::Track(target.into()));
            inp.encoder_sequence = enc_seq;
            let out = ctl.step(&inp);
            plant(&mut alpha, &out.u_alpha, DT);
            trace.push((out.status.mode, out.alpha_ref, alpha));
        }
        trace
    };
    let (twin, hit) = (run(false), run(true));
    let (_, r, a) = hit[11_000];
    let frozen_error = (0..3).map(|k| (r[k] - a[k]).abs()).fold(0.0, f64::max);
    assert!(
        frozen_error > 0.05,
        "the dropout must move the reference: {frozen_error} rad"
    );
    // Way back (about 1.5 s) plus 5 s of settling.
    let (mut worst_joint, mut worst_tcp) = (0.0f64, 0.0f64);
    for (i, ((_, _, a_twin), (mode, _, a))) in twin.iter().zip(&hit).enumerate().skip(17_500) {
        assert_eq!(*mode, Mode::Compensating, "at tick {i}");
        for k in 0..3 {
            worst_joint = worst_joint.max((a[k] - a_twin[k]).abs());
        }
        let p = |a: &[f64; 3]| cfg.geometry.fpk(&Vector3::from(*a)).unwrap();
        worst_tcp = worst_tcp.max((p(a) - p(a_twin)).norm());
    }
    assert!(
        worst_joint < 1e-4,
        "joints {worst_joint} rad from the twin's"
    );
    assert!(worst_tcp < 1e-3, "TCP {worst_tcp} m from the twin's");
}

/// Regression (issue 31): a command that arrived on a tick with a NaN in the MRU data was
/// marked active without being latched and was never obeyed (the TCP ended 1.7 m from the
/// Track point, with no fault and no refusal). A Track point latches whatever the vessel data;
/// a HoldHere waits for the first tick with vessel data and latches where the TCP is then.
#[test]
fn a_command_on_a_faulty_tick_is_not_lost() {
    let cfg = config();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let amp = 1.0;
    let first = tcp_in_n(&home, &parked_base(&cfg, 0.0, amp));
    let second = first + Vector3::new(0.3, -0.4, 0.2);
    for faulty_ticks in [1u32, 3, 200] {
        let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
        let mut ctl = Controller::new(cfg, alpha).unwrap();
        let mut target = first;
        for i in 0..30_000u32 {
            let t = f64::from(i) * DT;
            // The operator moves the target at 10 s, on a tick with a NaN heave.
            let command = if i < 10_000 { first } else { second };
            if i == 10_000 {
                target = second;
            }
            let mut inp = inputs(t, amp, alpha, i, Command::Track(command.into()));
            if (10_000..10_000 + faulty_ticks).contains(&i) {
                inp.eta[2] = f64::NAN;
            }
            let out = ctl.step(&inp);
            plant(&mut alpha, &out.u_alpha, DT);
            if t > 25.0 {
                let e = tcp_error_n(&cfg, t + DT, amp, &alpha, &target);
                assert!(
                    e < 0.03,
                    "{faulty_ticks} faulty ticks: TCP {e} m off the Track point"
                );
            }
        }
        assert_eq!(ctl.mode(), Mode::Compensating);
    }
}

/// HoldHere sent on a tick without vessel data latches on the next tick that has them, where
/// the TCP is then (not where it was when the controller last latched a target: here the
/// start, about 1 m away in {n} after 10 s of uncompensated motion).
#[test]
fn hold_here_on_a_faulty_tick_latches_when_the_data_return() {
    let cfg = config();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let amp = 1.0;
    let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let start = tcp_in_n(&home, &parked_base(&cfg, 0.0, amp));
    let mut held = None;
    for i in 0..30_000u32 {
        let t = f64::from(i) * DT;
        let command = if i < 10_000 {
            Command::Off
        } else {
            Command::HoldHere
        };
        let mut inp = inputs(t, amp, alpha, i, command);
        if i == 10_000 {
            inp.nu[4] = f64::INFINITY;
        }
        if i == 10_001 {
            // Where the TCP is when the command can first be obeyed.
            let p = cfg.geometry.fpk(&Vector3::from(alpha)).unwrap();
            held = Some(tcp_in_n(&p, &parked_base(&cfg, t, amp)));
        }
        let out = ctl.step(&inp);
        if i == 10_000 {
            assert_eq!(out.status.mode, Mode::Idle);
        }
        plant(&mut alpha, &out.u_alpha, DT);
        if t > 25.0 {
            let h = held.unwrap();
            assert!(
                (h - start).norm() > 0.2,
                "the vessel must have moved the TCP"
            );
            let e = tcp_error_n(&cfg, t + DT, amp, &alpha, &h);
            assert!(e < 0.03, "TCP {e} m from where HoldHere was obeyed");
        }
    }
    assert_eq!(ctl.mode(), Mode::Compensating);
}

/// Tracking supervision (issue 31): commands that slew too slowly for the sea (rate limit
/// 0.08 rad/s against joints that must move about 0.15 rad/s) leave the joints behind their
/// reference while the motor model agrees with the encoders and the mode says compensating:
/// `TRACKING` is raised within `following_time` of a joint leaving its bound, never blocks
/// compensation, and clears once the sea calms (at 20 s) and the joints follow again. With
/// Table 4's 3 rad/s it is never raised.
#[test]
fn a_loop_that_does_not_follow_is_reported() {
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let amp = |t: f64| if t < 20.0 { 1.5 } else { 0.1 };
    let run = |rate: f64| {
        let mut cfg = config();
        cfg.limits.rate = rate;
        let target = tcp_in_n(&home, &parked_base(&cfg, 0.0, amp(0.0)));
        let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
        let mut ctl = Controller::new(cfg, alpha).unwrap();
        let mut flagged = Vec::new();
        for i in 0..40_000u32 {
            let t = f64::from(i) * DT;
            let out = ctl.step(&inputs(t, amp(t), alpha, i, Command::Track(target.into())));
            plant(&mut alpha, &out.u_alpha, DT);
            let f = out.status.faults;
            assert!(!f.blocks_compensation(), "{f:?} at {t}");
            if f.contains(Faults::TRACKING) {
                flagged.push(t);
            }
        }
        flagged
    };
    assert!(run(3.0).is_empty(), "a healthy loop was flagged");
    let slow = run(0.08);
    let (first, last) = (slow[0], slow[slow.len() - 1]);
    assert!(first < 10.0, "flagged only at {first} s");
    assert!((20.0..30.0).contains(&last), "last flagged at {last} s");
}
