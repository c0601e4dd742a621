//! Sea states (issue: vessel motion): DNV-RP-C205 spectra and spreading, seeded discretisation
//! into wave components, and their superposition in time by phasor recurrence. RAO tables,
//! importers and the vessel-motion source build on these.

mod spectrum;
mod waves;

pub use spectrum::{CosTwoS, SeaStateError, Spectrum, dnv_gamma};
pub use waves::{Discretisation, PhasorBank, RENORMALISE, SeaState, WaveComponent, components};
