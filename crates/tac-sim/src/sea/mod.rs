//! Sea states (issue: vessel motion): DNV-RP-C205 spectra and spreading, seeded discretisation
//! into wave components, and their superposition in time by phasor recurrence. RAO tables,
//! importers and the vessel-motion source build on these.

mod closed_form;
mod csv;
mod import;
mod motion;
mod rao;
mod recorded;
mod spectrum;
mod speeds;
mod table_text;
mod veres;
mod wamit;
mod waves;

pub use closed_form::{NaturalPeriods, ShipParticulars};
pub use csv::{RAO_CSV_HEADER, rao_from_csv, rao_to_csv};
pub use import::read_rao;
pub use motion::{G, MotionState, VesselMotion};
pub use rao::{C64, MIRROR, RaoError, RaoTable};
pub use recorded::{COLUMNS, RecordedMotion};
pub use spectrum::{CosTwoS, SeaStateError, Spectrum, dnv_gamma};
pub use speeds::RaoSpeeds;
pub use veres::{VeresParticulars, parse_re1};
pub use wamit::parse_4;
pub use waves::{Discretisation, PhasorBank, RENORMALISE, SeaState, WaveComponent, components};
