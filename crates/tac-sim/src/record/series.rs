//! The time series at its output rate: the columns of [`SERIES`](super::SERIES) kept every
//! `every`-th tick, and the in-memory budget a run is checked against before it starts.

use super::Series;
use crate::scenario::{Scenario, ScenarioError};
use crate::tick::Tick;

impl Series {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

/// Largest time series kept in memory by [`crate::simulate`] and the Python `simulate`,
/// 512 MiB (2.2 million samples: 12 h at the default 50 Hz); longer runs stream their series
/// to disk (`tac simulate`) or record metrics only (`output.series_hz = 0`).
pub const SERIES_BUDGET_BYTES: u64 = 512 << 20;

impl Scenario {
    /// Samples of the time series the run records: one every `rate_hz / series_hz` ticks.
    pub fn series_samples(&self) -> u64 {
        let hz = self.output.series_hz;
        if !(hz > 0.0) || !(self.control.rate_hz > 0.0) {
            return 0;
        }
        let every = ((self.control.rate_hz / hz).round() as u64).max(1);
        let ticks = (self.duration * self.control.rate_hz).round() as u64;
        ticks.div_ceil(every)
    }

    /// Refuses, before the run, a time series that would not fit [`SERIES_BUDGET_BYTES`] in
    /// memory, naming `output.series_hz` and the rate that would fit.
    pub fn check_series_budget(&self) -> Result<(), ScenarioError> {
        let n = self.series_samples();
        let bytes = n.saturating_mul(Series::ROW_BYTES as u64);
        if bytes <= SERIES_BUDGET_BYTES {
            return Ok(());
        }
        let fits_hz = (SERIES_BUDGET_BYTES / Series::ROW_BYTES as u64) as f64 / self.duration;
        Err(ScenarioError::new(
            "output.series_hz",
            format!(
                "{n} samples ({:.1} GiB) over {} s at {} Hz exceed the in-memory budget of {} MiB: \
                 set series_hz <= {fits_hz:.3}, or 0 for metrics only, or stream the series to \
                 disk with `tac simulate`",
                bytes as f64 / f64::from(1u32 << 30),
                self.duration,
                self.output.series_hz,
                SERIES_BUDGET_BYTES >> 20
            ),
        ))
    }
}

/// Keeps every `every`-th tick (none if `every` is `None`).
#[derive(Debug, Clone, Default)]
pub struct SeriesRecorder {
    every: Option<u64>,
    series: Series,
}

impl SeriesRecorder {
    /// A recorder keeping ticks 0, every, 2 every, ...
    pub fn new(every: Option<u64>) -> Self {
        Self {
            every: every.map(|e| e.max(1)),
            series: Series::default(),
        }
    }

    /// Keeps the tick if it falls on the output rate.
    pub fn record(&mut self, k: &Tick) {
        if !self.every.is_some_and(|e| k.k.is_multiple_of(e)) {
            return;
        }
        self.series.push(k);
    }

    /// The series recorded.
    pub fn finish(self) -> Series {
        self.series
    }

    /// Samples held now.
    pub fn len(&self) -> usize {
        self.series.len()
    }

    /// Whether it holds none.
    pub fn is_empty(&self) -> bool {
        self.series.is_empty()
    }

    /// The samples held so far, leaving it empty (for writing a long series in chunks).
    pub fn take(&mut self) -> Series {
        core::mem::take(&mut self.series)
    }
}
