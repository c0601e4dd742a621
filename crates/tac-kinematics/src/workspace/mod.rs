//! The TAC workspace at run time (paper section 6): a precomputed convex polytope that the
//! control loop can test and project onto in bounded time, without allocation.
//!
//! The tables are produced offline by `tac workspace --emit-rust` (the `tac` program, from
//! `tac_workspace::conservative_hull` and `tac_workspace::rust_tables`), which
//! also measures how the paper's grid-and-hull method compares with the exact test
//! ([`crate::TacGeometry::ipk`] inside the joint limits). The committed [`table4`] hull is
//! *conservative*: every point it contains is reachable.

mod hull;
mod project;
pub mod table4;

pub use hull::{ConvexHull, HullError, Planes, Projection};
