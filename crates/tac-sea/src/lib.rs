//! Sea states and vessel motion (paper section 9, "a supply ship model from the MSS toolbox
//! driven by a wave spectrum"): DNV-RP-C205 spectra and cos-2s spreading, seeded discretisation
//! into wave components and their superposition in time by phasor recurrence; RAO tables in one
//! documented convention with importers for ShipX/VERES `.re1`, WAMIT `.4` and a plain CSV; the
//! built-in supply vessel from its main particulars; 6-DOF vessel motion (eta, nu, nu_dot) with
//! encounter frequency; recorded-motion replay.
//!
//! Depends on `tac-kinematics` for the frames (R_b^n, T(Theta)) only; it knows nothing of the
//! TAC, the controller or the simulation.

mod bimodal;
mod closed_form;
mod convention;
mod coverage;
mod csv;
mod describe;
mod import;
mod motion;
mod rao;
mod rao_rows;
mod recorded;
mod scatter;
mod settings;
mod spectrum;
mod speeds;
mod table_text;
mod tabulated;
mod veres;
mod wamit;
mod waves;

pub use bimodal::OchiHubblePeak;
pub use closed_form::{NaturalPeriods, ShipParticulars};
pub use convention::{
    AngleUnit, Axes, Convention, Phase, PhaseSense, from_amplitude_phase, from_convention,
};
pub use coverage::{Coverage, Extrapolation, HeadingGap, Outside, RaoNotice};
pub use csv::{RAO_CSV_HEADER, rao_from_csv, rao_to_csv};
pub use describe::gamma_source;
pub use import::{gdf_beside, gdf_ulen, read_rao};
pub use motion::{G, MotionError, MotionState, VesselMotion};
pub use rao::{C64, MIRROR, RaoError, RaoTable};
pub use recorded::{COLUMNS, RecordedMotion};
pub use scatter::{
    DnvJointModel, PeriodKind, ScatterDiagram, ScatterError, tp_from_tz, tz_over_tp,
};
pub use settings::{
    OchiHubblePeaks, SeaSettings, SeaSettingsError, SpectrumKind, SpectrumTableSettings,
    SteepnessCheck, steepness_message,
};
pub use spectrum::{CosTwoS, SeaStateError, Spectrum, dnv_gamma};
pub use speeds::RaoSpeeds;
pub use table_text::{ParseError, TextFileError, read_text, text_of};
pub use tabulated::{DirectionalTable, SpectrumTable};
pub use veres::{VeresParticulars, parse_re1};
pub use wamit::parse_4;
pub use waves::{Discretisation, PhasorBank, RENORMALISE, SeaState, WaveComponent, components};
