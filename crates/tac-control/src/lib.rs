//! The TAC controller (paper section 8): reference generation from the vessel's motion sensor,
//! workspace handling, feed-forward and PID at a fixed control rate.
//!
//! `no_std` and allocation-free like [`tac_kinematics`], on which it builds. The controller itself
//! is the subject of its own issue; this crate currently re-exports the kinematics it will use so
//! that the firmware link check covers both crates from the start.
#![cfg_attr(not(test), no_std)]
#![warn(clippy::std_instead_of_core, clippy::alloc_instead_of_core)]

pub use tac_kinematics as kinematics;
