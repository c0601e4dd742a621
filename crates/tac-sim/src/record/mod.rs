//! What a run keeps of its ticks: the metrics of eq. (61) and the rest (from `settle` on),
//! accumulated every tick, and the time series at their output rate. Both are fed the same
//! [`Tick`](crate::Tick)s, separately, so a caller stepping the loop itself can keep either.

mod columns;
mod metrics;
mod series;
mod stats;
mod units;

pub use columns::{Column, Part, SERIES, Series, Value, Values, column};
pub use metrics::{
    CraneMetrics, ErrorStats, FollowingBound, LoadMetrics, Metrics, MetricsRecorder, RunLabel,
};
pub use series::{SERIES_BUDGET_BYTES, SeriesRecorder};
pub use stats::{Accumulator, Stat};
pub use units::{METRIC_UNITS, MetricUnit, metric_unit};

/// A run's metrics and time series.
#[derive(Debug, Clone)]
pub struct SimResult {
    /// The metrics.
    pub metrics: Metrics,
    /// The time series at `output.series_hz`.
    pub series: Series,
}
