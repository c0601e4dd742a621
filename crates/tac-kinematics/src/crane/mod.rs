//! Crane kinematics (paper section 7): a general DH chain, its geometric Jacobian, and the
//! paper's slewing elbow crane with its inverse kinematics.

mod dh;
mod elbow;
mod error;

pub use dh::{DhChain, DhLink, JointKind, JointLimits};
pub use elbow::{Elbow, ElbowCrane};
pub use error::CraneError;
