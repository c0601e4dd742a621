//! A whole run: resolve the scenario once, step it to the end, record metrics and series.

use crate::error::SimError;
use crate::record::{Metrics, SimResult};
use crate::scenario::Scenario;
use std::sync::atomic::{AtomicBool, Ordering};

/// Ticks between two looks at the progress callback and the stop flag, at most (about 10 ms
/// of simulation at the paper's rate on this machine).
const POLL_TICKS: u64 = 10_000;

/// Runs the scenario (file paths relative to its `base_dir`); `progress` receives the fraction
/// done at least a hundred times. The time series is kept in memory: a series beyond
/// [`crate::SERIES_BUDGET_BYTES`] is refused before the run; memory is otherwise constant in
/// the duration.
pub fn simulate(sc: &Scenario, progress: &mut dyn FnMut(f64)) -> Result<SimResult, SimError> {
    simulate_until(sc, progress, &AtomicBool::new(false))
}

/// [`simulate`], stopping with [`SimError::Stopped`] soon after `stop` is set (it is looked at
/// with the progress, at least every 10^4 ticks), e.g. from another thread on Ctrl-C.
pub fn simulate_until(
    sc: &Scenario,
    progress: &mut dyn FnMut(f64),
    stop: &AtomicBool,
) -> Result<SimResult, SimError> {
    sc.check_series_budget()?;
    let mut sim = sc.resolve()?;
    let mut metrics = sim.metrics_recorder();
    let mut series = sim.series_recorder();
    let (_, ticks) = sim.progress();
    let poll_every = (ticks / 100).clamp(1, POLL_TICKS);
    while let Some(tick) = sim.step()? {
        metrics.record(&tick);
        series.record(&tick);
        if tick.k % poll_every == 0 {
            progress(tick.k as f64 / ticks as f64);
            if stop.load(Ordering::Relaxed) {
                return Err(SimError::Stopped);
            }
        }
    }
    progress(1.0);
    Ok(SimResult {
        metrics: metrics.finish(),
        series: series.finish(),
    })
}

/// A run that ends as soon as `decided` says its outcome is known: `decided` sees the metrics
/// so far and the share of the evaluated time (after `settle`) they cover, every poll (at fixed
/// ticks, so the same scenario always stops at the same tick). Returns the metrics (of the
/// ticks run: `evaluated` says how far) and whether the run was decided before its end. No time
/// series is kept. `stop` as for [`simulate_until`].
pub fn simulate_decided(
    sc: &Scenario,
    decided: &dyn Fn(&Metrics, f64) -> bool,
    stop: &AtomicBool,
) -> Result<(Metrics, bool), SimError> {
    let mut sim = sc.resolve()?;
    let mut metrics = sim.metrics_recorder();
    let (_, ticks) = sim.progress();
    let poll_every = (ticks / 100).clamp(1, POLL_TICKS);
    let evaluated = (sc.duration - sc.settle).max(f64::MIN_POSITIVE);
    while let Some(tick) = sim.step()? {
        metrics.record(&tick);
        if tick.k % poll_every == 0 {
            if stop.load(Ordering::Relaxed) {
                return Err(SimError::Stopped);
            }
            let so_far = metrics.finish();
            if so_far.evaluated > 0.0 && decided(&so_far, so_far.evaluated / evaluated) {
                return Ok((so_far, true));
            }
        }
    }
    Ok((metrics.finish(), false))
}
