//! Operability studies: "when can we work?" for a TAC scenario over a site's scatter diagram
//! and the wave headings one may choose.
//!
//! A [`Study`] takes a base [`tac_sim::Scenario`], a [`tac_sea::ScatterDiagram`], relative
//! headings, [`Criterion`]s and seeds. Its frequency-domain screen ([`LinearModel`]: the
//! linearised kinematics, the discrete joint loop and the MRU, spectral moments and Rice's
//! formula) judges every cell in microseconds; the cells near a limit, and those whose criteria
//! the screen cannot predict, are simulated ([`Search`], a bisection over each column's H_s
//! bins) with several seeds. The result ([`Operability`]) gives each cell's verdict and where
//! it came from, the limiting H_s per heading and period and the percentage of time operable.

mod criteria;
mod linear;
mod screen;
mod search;
mod study;
mod table;

pub use criteria::{Criterion, CriterionError, Predicted, Quantity};
pub use linear::{LinearModel, Prediction, Transfer, log_grid};
pub use screen::Screen;
pub use search::Search;
pub use study::{Probe, Study, StudyError, fails_already, simulate_probe};
pub use table::{CellResult, Operability, SeedStats, Source};
