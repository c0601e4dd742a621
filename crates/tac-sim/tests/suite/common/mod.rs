//! Shared by the simulator's tests: a short, cheap variant of the paper's scenario and a run.
#![allow(dead_code)]

use tac_sim::{Scenario, SimResult, simulate};

/// The paper's scenario at `hs` (m) for `duration` (s), at 500 Hz with 80 frequencies.
pub fn short(hs: f64, duration: f64) -> Scenario {
    let mut s = Scenario::paper();
    s.sea.hs = hs;
    s.duration = duration;
    s.settle = 10.0;
    s.control.rate_hz = 500.0;
    s.sea.frequencies = 80;
    s
}

/// Runs it to the end; the controller never claims compensation while a joint is off its
/// reference (issue 31: every test shows `untracked_time` zero).
pub fn run(s: &Scenario) -> SimResult {
    let r = simulate(s, &mut |_| {}).unwrap();
    assert_eq!(
        r.metrics.untracked_time, 0.0,
        "{}: claimed but not compensating",
        s.name
    );
    r
}
