//! The crane: following a path with the TAC alone, and sharing the compensation in the loop.

use crate::common;

use common::{run, short};
use nalgebra::Vector3;
use tac_sim::*;

/// A slewing crane: the target follows the crane's calm-water TCP (Command::Follow), so the
/// TAC still only compensates the waves; the error stays as small as with the crane parked.
#[test]
fn crane_path_is_followed() {
    let parked = short(2.0, 60.0);
    let mut moving = parked.clone();
    moving.crane.path = vec![
        CranePoint {
            t: 15.0,
            beta_deg: [-90.0, -45.0, -45.0],
        },
        CranePoint {
            t: 35.0,
            beta_deg: [-75.0, -40.0, -50.0],
        },
    ];
    let (a, b) = (run(&parked), run(&moving));
    let (ma, mb) = (&a.metrics, &b.metrics);
    // The target itself moved by metres.
    let (first, last) = (b.series.p_d_n[0], b.series.p_d_n[b.series.t.len() - 1]);
    let moved = Vector3::from(first) - Vector3::from(last);
    assert!(moved.norm() > 3.0, "{moved}");
    assert_eq!(mb.saturated_time, 0.0);
    assert_eq!((mb.non_finite_commands, mb.fault_time), (0, 0.0));
    assert!(
        mb.not_compensating_time == 0.0,
        "no re-blending while following"
    );
    assert!(
        mb.e_c.norm.rms < 1.5 * ma.e_c.norm.rms,
        "{} vs parked {}",
        mb.e_c.norm.rms,
        ma.e_c.norm.rms
    );
}

/// The crane in the loop on the paper's scenario at Hs 4.5 m (the TAC alone saturates from
/// 2.84 m): no saturation, e_c RMS within 25 mm with the paper's PID and 10 mm with
/// feed-forward, no crane joint over its rate or acceleration limit, and the TAC alone worse.
#[test]
fn crane_in_the_loop_compensates_hs_4_5() {
    let mut s = Scenario::paper();
    s.sea.hs = 4.5;
    s.output.series_hz = 0.0;
    let alone = run(&s).metrics;
    s.crane.in_loop = true;
    let crane = run(&s).metrics;
    s.control.feedforward = true;
    let ff = run(&s).metrics;
    println!(
        "Hs 4.5: e_c RMS alone {:.2} mm ({:.2} s saturated), crane in the loop {:.2} mm ({:.2} s), with feed-forward {:.2} mm; rate use {:?}",
        alone.e_c.norm.rms * 1e3,
        alone.saturated_time,
        crane.e_c.norm.rms * 1e3,
        crane.saturated_time,
        ff.e_c.norm.rms * 1e3,
        crane.crane.rate_use
    );
    assert!(alone.saturated_time > 10.0);
    for m in [&crane, &ff] {
        assert_eq!(m.saturated_time, 0.0);
        assert!(m.crane.in_loop);
        assert_eq!(m.crane.over_limit, 0);
        assert!(m.crane.rate_use.iter().all(|&u| u <= 1.0 + 1e-9));
        assert_eq!((m.non_finite_commands, m.unreachable_commands), (0, 0));
    }
    assert!(crane.e_c.norm.rms < 0.025, "{}", crane.e_c.norm.rms);
    assert!(ff.e_c.norm.rms < 0.010, "{}", ff.e_c.norm.rms);
    assert!(!alone.crane.in_loop && alone.crane.rate_use == [0.0; 3]);
}

/// Regression (issue 31): a slow crane in the loop was worse than no crane (rate 3/2/3 deg/s,
/// acceleration 1.5/1/1.5 deg/s^2 at H_s 4.5 m: 40.1 s saturated and e_c RMS 137 mm against
/// 25.7 s and 87.4 mm alone). The crane now helps or stands aside: over a grid of its limits,
/// rates 1 to 12 deg/s and accelerations 0.5 to 12 deg/s^2, at H_s 3 and 4.5 m in the paper's
/// sea, the crane in the loop is never worse than the TAC alone in saturated time or e_c RMS
/// (within 2 %).
#[test]
fn the_crane_helps_or_stands_aside() {
    let mut cases = Vec::new();
    for hs in [3.0, 4.5] {
        let mut s = Scenario::paper();
        s.sea.hs = hs;
        s.output.series_hz = 0.0;
        cases.push(s.clone());
        for rate in [1.0, 3.0, 6.0, 12.0] {
            for accel in [0.5, 2.0, 6.0, 12.0] {
                let mut c = s.clone();
                c.crane.in_loop = true;
                c.crane.rate_limit_deg_s = [rate; 3];
                c.crane.accel_limit_deg_s2 = [accel; 3];
                cases.push(c);
            }
        }
    }
    let stop = std::sync::atomic::AtomicBool::new(false);
    let ms: Vec<Metrics> = run_all(&cases, &|_, _| {}, &stop).unwrap();
    for (s, m) in cases.iter().zip(&ms) {
        if !s.crane.in_loop {
            continue;
        }
        let alone = ms
            .iter()
            .zip(&cases)
            .find(|(_, c)| !c.crane.in_loop && c.sea.hs == s.sea.hs)
            .unwrap()
            .0;
        let what = format!(
            "Hs {} rate {:?} accel {:?}: e_c RMS {:.2} mm, {:.2} s saturated; alone {:.2} mm, {:.2} s",
            s.sea.hs,
            s.crane.rate_limit_deg_s,
            s.crane.accel_limit_deg_s2,
            m.e_c.norm.rms * 1e3,
            m.saturated_time,
            alone.e_c.norm.rms * 1e3,
            alone.saturated_time
        );
        println!("{what}");
        assert!(m.e_c.norm.rms <= 1.02 * alone.e_c.norm.rms, "{what}");
        assert!(m.saturated_time <= 1.02 * alone.saturated_time, "{what}");
    }
}
