//! Closed-form kinematics of the TAC, the Delta-robot three-axis compensator at a crane's jib tip
//! (Henriksen, Røine, Skjong & Johansen 2016, sections 2-5).
//!
//! - [`TacGeometry`]: validated dimensions (Table 1), the Table 4 preset.
//! - [`TacGeometry::ipk`]: inverse position kinematics (eqs. 7-16), knees out, any branch.
//! - [`TacGeometry::fpk`]: forward position kinematics, well conditioned everywhere.
//! - [`TacGeometry::jacobian`], [`TacGeometry::inverse_jacobian`]: eqs. (32) and (56), with
//!   singularity measures and typed near-singular errors.
//! - [`frames`]: rotations, R_b^n, T(Theta), S(.).
//! - [`crane`]: DH chains (eqs. 38-41), geometric Jacobian (eqs. 45-48), the paper's crane and
//!   its inverse kinematics (eqs. 42-44).
//! - [`vessel`]: the vessel's motion carried to the TAC base (eq. 49).
//! - With feature `batch`: `TacGeometry::<f64>::ipk_many` / `fpk_many`, four points per step
//!   in SIMD lanes, for analysis over many points.
//!
//! `no_std`, no allocation, no panics, fixed work per call; generic over [`Real`] (`f64` by
//! default, `f32` for single-precision FPUs).
//!
//! Accuracy in `f32` against `f64` (Table 4 geometry, 61^3 grid over the closed joint-limit box,
//! test `f32_worst_case_on_a_grid`): FPK within 2.2e-6 m, IPK within 5.2e-7 rad; the property
//! test `f32_accuracy` bounds both by 1e-5 over 10^4 random poses. In `f64` the round trips
//! agree to a few 1e-15 (tests bound them by 1e-9).
//!
//! ```
//! use nalgebra::Vector3;
//! use tac_kinematics::TacGeometry;
//! let g = TacGeometry::<f64>::table4();
//! let alpha = Vector3::new(0.2, -0.1, 0.5);
//! let p_c_t = g.fpk(&alpha)?;
//! assert!((g.ipk(&p_c_t)? - alpha).amax() < 1e-12);
//! # Ok::<(), tac_kinematics::KinematicsError>(())
//! ```
#![cfg_attr(not(any(test, feature = "std")), no_std)]
#![warn(clippy::std_instead_of_core, clippy::alloc_instead_of_core)]

#[cfg(feature = "batch")]
mod batch;
pub mod crane;
mod error;
mod fpk;
pub mod frames;
mod geometry;
mod ipk;
mod jacobian;
#[cfg(feature = "batch")]
mod lanes;
mod scalar;
mod transform;
mod trig;
pub mod vessel;
pub mod workspace;

pub use error::{Arm, GeometryError, KinematicsError, Limit, Singularity};
pub use geometry::TacGeometry;
pub use ipk::{Branch, IpkSolution};
pub use jacobian::{DEFAULT_SINGULARITY_THRESHOLD, SingularityMeasures, VelocityFactors};
pub use scalar::Real;
pub use transform::Transform;
