//! The TAC simulator (paper sections 9-10): scenarios (TOML, with the paper's preset), the plant
//! (motors of eq. 58, TAC, crane, vessel motion from `tac-sea`, MRU), the controller of
//! `tac-control` at its fixed rate, the metrics of eq. (61), and parallel sweeps.
//!
//! Settings, built parts, running state: a [`Scenario`] (the settings, embedding the owning
//! crates' own types: tac-sea's [`SeaSettings`], tac-control's gains, limits and thresholds) is
//! read and checked ([`Scenario::from_toml`], [`Scenario::from_file`]); [`Scenario::build`]
//! makes its typed parts (sea state, discretisation, prepared controller) and
//! [`Scenario::resolve`] a ready-to-run [`Simulation`] from them (files read, plant, sensors and
//! recorders set up), which keeps no scenario and converts no unit in the tick. It is stepped
//! tick by tick ([`Simulation::step`] gives a [`Tick`]) into separate recorders for the metrics
//! ([`MetricsRecorder`]) and the time series ([`SeriesRecorder`], its columns described once by
//! [`SERIES`]); [`simulate`] does all of that.
//!
//! The rooms: `scenario/` (settings and their checks), `resolve.rs`, `plant/` (vessel motion,
//! motors, crane, load, sensors, the MRU's link), `simulation.rs` and `tick.rs`, `record/`
//! (the column table, metrics, series), `simulate.rs` and `sweep.rs`.
//!
//! It writes no files, draws no figures and parses no arguments: that is the `tac` program's
//! (`tac-cli`) and the Python module's work.

mod error;
mod plant;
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
pub use simulate::{simulate, simulate_decided, simulate_until};
pub use simulation::Simulation;
pub use sweep::{Onset, SweepSpec, beyond_table_warning, run_all, saturation_onset, thread_pool};
pub use tick::{LoadTick, Sensed, Tick};
