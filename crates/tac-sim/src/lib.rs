//! The TAC simulator (paper sections 9-10): scenarios (TOML, with the paper's preset), the plant
//! (motors of eq. 58, TAC, crane, vessel motion from `tac-sea`, MRU), the controller of
//! `tac-control` at its fixed rate, the metrics of eq. (61), and parallel sweeps.
//!
//! It writes no files, draws no figures and parses no arguments: that is the `tac` program's
//! (`tac-cli`) and the Python module's work.

mod plant;
mod run;
mod scenario;
mod sensors;
mod source;
mod stats;
mod sweep;

pub use plant::Motors;
pub use run::{
    ErrorStats, Metrics, Series, SimError, SimResult, motion_source, rao_table, simulate,
};
pub use scenario::{
    Control, Crane, CranePoint, EtaChannel, Fault, FaultKind, Motor, Noise, Output, Scenario,
    ScenarioError, Sea, Sensors, SpectrumKind, Vessel,
};
pub use sensors::{Mru, Reading};
pub use source::{MotionSource, Pose};
pub use stats::{Accumulator, Stat};
pub use sweep::{Onset, SweepSpec, run_all, saturation_onset, thread_pool};
