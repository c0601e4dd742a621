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
pub mod load;
mod mru_link;
mod plant;
mod record;
mod run;
mod scenario;
mod scenario_sensors;
mod sea_state;
mod sensors;
mod series;
mod setup;
mod simulation;
mod source;
mod stats;
mod sweep;
mod units;
mod validate;

pub use error::SimError;
pub use plant::{CraneServo, Motors};
pub use record::{
    CraneMetrics, ErrorStats, FollowingBound, Metrics, MetricsRecorder, RunLabel,
    SERIES_BUDGET_BYTES, Series, SeriesRecorder, SimResult,
};
pub use run::{simulate, simulate_until};
pub use scenario::{
    Control, Crane, CranePoint, EtaChannel, Fault, FaultKind, Load, Motor, MruProtocol, Noise,
    OchiHubble, Output, Scenario, Sea, Sensors, SpectrumKind, SpectrumTableSpec, SteepnessCheck,
    Vessel,
};
pub use sensors::{Encoders, Mru, Reading};
pub use series::{Quantity, SERIES, Values, quantity};
pub use setup::{motion_source, rao_table};
pub use simulation::{Sensed, Simulation, Tick};
pub use source::{MotionSource, Pose};
pub use stats::{Accumulator, Stat};
pub use sweep::{Onset, SweepSpec, run_all, saturation_onset, thread_pool};
pub use units::{METRIC_UNITS, MetricUnit, metric_unit};
pub use validate::ScenarioError;
