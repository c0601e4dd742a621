//! Offline workspace analysis (paper section 6): the paper's grid-and-hull method, the exact
//! reachability test, Monte Carlo volumes, a conservative runtime hull, the home point x_d, the
//! reach along the x_t axis and the key figures of a geometry, and the code generation of the
//! committed hull table (`tac_kinematics::workspace::table4`, which the no_std runtime uses).
//!
//! Builds on `tac-kinematics` only; it never depends on the simulation.

mod analysis;
mod boundary;
mod codegen;
mod conservative;
mod error;
mod grid;
mod home;
mod montecarlo;
mod polytope;
mod report;

pub use analysis::{Analysis, AnalysisOptions, HullRow, analyse};
pub use boundary::{BoundarySamples, boundary_samples, check_bijective};
pub use codegen::rust_tables;
pub use conservative::{
    ConservativeHull, ConservativeParams, Growth, conservative_hull, conservative_hull_until, grow,
    ring_directions,
};
pub use error::WorkspaceError;
pub use grid::{GridHull, grid_hull, search_cube};
pub use home::{Home, home_on_axis};
pub use montecarlo::{
    MonteCarloEstimate, box_volume, fraction, reachable_volume, samples, unreachable_inside,
};
pub use polytope::Polytope;
pub use report::{GeometryReport, ReportError, axis_reach};
