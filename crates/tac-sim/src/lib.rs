//! The TAC simulator (paper sections 9-10): scenarios (TOML, with the paper's preset), the plant
//! (motors of eq. 58, TAC, crane, vessel motion from `tac-sea`, MRU), the controller of
//! `tac-control` at its fixed rate, the metrics of eq. (61), and parallel sweeps.
//!
//! A [`Scenario`] is read and validated ([`Scenario::from_toml`], [`Scenario::from_file`]),
//! resolved once into a ready-to-run [`Simulation`] ([`Scenario::resolve`]: files read, the
//! controller prepared), and stepped tick by tick ([`Simulation::step`] gives a [`Tick`]) into
//! separate recorders for the metrics ([`MetricsRecorder`]) and the time series
//! ([`SeriesRecorder`], described by [`SERIES`]); [`simulate`] does all of that.
//!
//! It writes no files, draws no figures and parses no arguments: that is the `tac` program's
//! (`tac-cli`) and the Python module's work.

mod error;
pub mod plant;
mod record;
mod resolve;
mod scenario;
mod simulate;
mod simulation;
mod sweep;
mod tick;

pub use error::SimError;
pub use plant::load;
pub use plant::{CraneServo, Encoders, MotionSource, Motors, Mru, Pose, Reading};
pub use record::{
    Accumulator, Column, CraneMetrics, ErrorStats, FollowingBound, LoadMetrics, METRIC_UNITS,
    MetricUnit, Metrics, MetricsRecorder, Part, RunLabel, SERIES, SERIES_BUDGET_BYTES, Series,
    SeriesRecorder, SimResult, Stat, Value, Values, column, metric_unit,
};
pub use resolve::{motion_source, rao_table};
pub use scenario::{
    Built, Control, Crane, CranePoint, EtaChannel, Fault, FaultKind, Load, Motor, MruProtocol,
    Noise, OchiHubblePeaks, Output, Scenario, ScenarioError, SeaSettings, Sensors, SpectrumKind,
    SpectrumTableSettings, SteepnessCheck, Vessel,
};
pub use simulate::{simulate, simulate_until};
pub use simulation::Simulation;
pub use sweep::{Onset, SweepSpec, run_all, saturation_onset, thread_pool};
pub use tick::{LoadTick, Sensed, Tick};
