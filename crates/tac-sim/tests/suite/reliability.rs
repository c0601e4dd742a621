//! The simulator under faults and limits: encoder faults flagged and left behind, the memory
//! budget of an in-memory series, and runs that stop when asked.

use crate::common;

use common::{run, short};
use std::path::Path;
use tac_sim::*;

/// The encoder-faults example, tick by tick: each fault is flagged within its window (the
/// 3-degree slip on its first tick), the commands stay finite and reachable, and compensation
/// resumes within the fault contract's bound (reacquire + recover ticks, then the ramp) after
/// each window ends.
#[test]
fn encoder_faults_are_flagged_and_left_behind() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/encoder-faults.toml");
    let s = Scenario::from_file(&path).unwrap();
    let mut sim = s.resolve().unwrap();
    let dt = 1.0 / s.control.rate_hz;
    let f = &s.control.faults;
    let way_back = f64::from(f.reacquire_ticks + f.recover_ticks + 5) * dt + s.control.ramp_time;
    let windows: Vec<(f64, f64)> = s
        .faults
        .iter()
        .map(|f| (f.start, f.start + f.duration))
        .collect();
    let mut flagged = vec![false; windows.len()];
    let mut compensating_after = vec![None; windows.len()];
    while let Some(tick) = sim.step().unwrap() {
        assert!(tick.finite && tick.reachable, "t = {}", tick.t);
        let encoder_fault = tick.status.faults.intersects(tac_control::Faults::ENCODER);
        for (i, &(a, b)) in windows.iter().enumerate() {
            if tick.t >= a && tick.t < b.max(a + 0.1) && encoder_fault {
                flagged[i] = true;
            }
            if tick.t >= b
                && compensating_after[i].is_none()
                && tick.status.mode == tac_control::Mode::Compensating
            {
                compensating_after[i] = Some(tick.t - b);
            }
        }
    }
    for (i, w) in windows.iter().enumerate() {
        assert!(flagged[i], "fault {i} {w:?} not flagged");
        if i + 1 < windows.len() {
            let back = compensating_after[i].unwrap_or(f64::INFINITY);
            assert!(
                back <= way_back,
                "fault {i} {w:?}: compensating {back} s after (bound {way_back})"
            );
        }
    }
}

/// A series that would not fit the in-memory budget is refused before the run, naming the key
/// and the rate that fits; the sample count it is judged by is the count a run records.
#[test]
fn series_beyond_the_memory_budget_is_refused_up_front() {
    let mut s = Scenario::paper();
    s.duration = 1e6;
    let start = std::time::Instant::now();
    let e = simulate(&s, &mut |_| {}).unwrap_err();
    assert!(
        start.elapsed().as_secs_f64() < 5.0,
        "refused before running"
    );
    let SimError::Scenario(e) = e else {
        panic!("{e}")
    };
    assert_eq!(e.key, "output.series_hz");
    assert!(e.message.contains("series_hz <="), "{e}");
    s.output.series_hz = 0.0;
    assert!(s.check_series_budget().is_ok());

    let mut short = short(1.0, 13.0);
    short.output.series_hz = 7.0;
    let r = run(&short);
    assert_eq!(r.series.len() as u64, short.series_samples());
    assert!((r.series.len() as u64) * (Series::ROW_BYTES as u64) < SERIES_BUDGET_BYTES);
}

/// A run stops soon after its stop flag is set from another thread (as the Python module does
/// on Ctrl-C), with a typed error; so does a sweep.
#[test]
fn runs_stop_when_asked() {
    use std::sync::atomic::{AtomicBool, Ordering};
    let mut s = Scenario::paper();
    s.duration = 1e5;
    s.output.series_hz = 0.0;
    let stop = AtomicBool::new(false);
    let start = std::time::Instant::now();
    let (run, sweep) = std::thread::scope(|scope| {
        scope.spawn(|| {
            std::thread::sleep(std::time::Duration::from_millis(200));
            stop.store(true, Ordering::Relaxed);
        });
        let run = simulate_until(&s, &mut |_| {}, &stop);
        let sweep = run_all(&[s.clone(), s.clone()], &|_, _| {}, &stop);
        (run, sweep)
    });
    assert!(matches!(run, Err(SimError::Stopped)), "{run:?}");
    assert!(matches!(sweep, Err(SimError::Stopped)), "{sweep:?}");
    // 10^5 s would take over a minute; stopping takes a poll interval.
    assert!(
        start.elapsed().as_secs_f64() < 10.0,
        "{:?}",
        start.elapsed()
    );
}

/// Regression (issue 31): the integrator latched after the encoder dropout, leaving the TCP
/// 0.5-0.9 m off its reference for the remaining 120 s with the mode "compensating" (e_c RMS
/// 543 mm). Outside each fault's window and its documented way back (reacquire + recover
/// ticks, the ramp, and the joint loop's settling, `following_time`), e_c's RMS is within 1.2x
/// of the same scenario without faults; the controller never claims compensation with a joint
/// off its reference (`untracked_time` 0). The 3-degree slip, which no sensor here can see, runs
/// to the end and is left out with its window.
#[test]
fn encoder_faults_leave_compensation_as_it_was() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/encoder-faults.toml");
    let faulty = Scenario::from_file(&path).unwrap();
    let mut clean = faulty.clone();
    clean.faults.clear();
    let f = &faulty.control.faults;
    let dt = 1.0 / faulty.control.rate_hz;
    let way_back = f64::from(f.reacquire_ticks + f.recover_ticks) * dt
        + faulty.control.ramp_time
        + f.following_time;
    let windows: Vec<(f64, f64)> = faulty
        .faults
        .iter()
        .map(|f| (f.start, f.start + f.duration + way_back))
        .collect();
    let outside = |t: f64| t >= faulty.settle && !windows.iter().any(|&(a, b)| (a..b).contains(&t));
    let e_c_outside = |s: &Scenario| {
        let mut sim = s.resolve().unwrap();
        let mut m = sim.metrics_recorder();
        let (mut sum, mut n) = (0.0, 0u32);
        while let Some(tick) = sim.step().unwrap() {
            m.record(&tick);
            if outside(tick.t) {
                sum += tick.e_c * tick.e_c;
                n += 1;
            }
        }
        ((sum / f64::from(n)).sqrt(), f64::from(n) * dt, m.finish())
    };
    let (faulty_rms, span, mf) = e_c_outside(&faulty);
    let (clean_rms, _, mc) = e_c_outside(&clean);
    println!(
        "e_c RMS outside the fault windows ({span:.0} s): {:.2} mm with faults, {:.2} mm without",
        faulty_rms * 1e3,
        clean_rms * 1e3
    );
    assert!(span > 60.0, "only {span} s outside the windows");
    assert!(
        faulty_rms <= 1.2 * clean_rms,
        "{faulty_rms} against {clean_rms}"
    );
    assert_eq!((mf.untracked_time, mc.untracked_time), (0.0, 0.0));
}

/// Every example scenario runs without the controller claiming compensation while a joint is
/// off its reference (issue 31), and without a non-finite or unreachable command.
#[test]
fn no_example_claims_compensation_it_does_not_do() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let mut s = Scenario::from_file(&path).unwrap();
        s.output.series_hz = 0.0;
        let m = simulate(&s, &mut |_| {}).unwrap().metrics;
        assert_eq!(m.untracked_time, 0.0, "{}", path.display());
        assert_eq!((m.non_finite_commands, m.unreachable_commands), (0, 0));
        n += 1;
    }
    assert!(n >= 8, "{n} scenarios");
}
