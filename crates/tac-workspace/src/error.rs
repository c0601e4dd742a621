//! Errors of the offline workspace analysis.

use core::fmt;
use tac_kinematics::KinematicsError;
use tac_kinematics::workspace::HullError;

/// Why a workspace could not be analysed or built.
#[derive(Debug, Clone, PartialEq)]
pub enum WorkspaceError {
    /// A kinematic computation failed where the method needs it to succeed.
    Kinematics(KinematicsError),
    /// The FPK is not one-to-one with the knee-out IPK on the joint-limit box (a singular or
    /// knee-in pose inside it), so the workspace boundary is not the image of the box's faces.
    NotBijective {
        /// A joint-angle vector where IPK(FPK(alpha)) != alpha, rad.
        alpha: [f64; 3],
    },
    /// A parameter is out of range.
    Parameter {
        /// Parameter name.
        name: &'static str,
        /// Why.
        reason: &'static str,
    },
    /// The hull came out degenerate or too large for the runtime tables.
    Hull(&'static str),
    /// The runtime tables were refused.
    Tables(HullError),
}

impl fmt::Display for WorkspaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WorkspaceError::Kinematics(e) => write!(f, "{e}"),
            WorkspaceError::NotBijective { alpha } => write!(
                f,
                "FPK is not one-to-one on the joint box: IPK(FPK(alpha)) != alpha at alpha = {alpha:?} rad"
            ),
            WorkspaceError::Parameter { name, reason } => write!(f, "{name}: {reason}"),
            WorkspaceError::Hull(why) => write!(f, "hull: {why}"),
            WorkspaceError::Tables(e) => write!(f, "{e}"),
        }
    }
}

impl core::error::Error for WorkspaceError {}

impl From<KinematicsError> for WorkspaceError {
    fn from(e: KinematicsError) -> Self {
        WorkspaceError::Kinematics(e)
    }
}

impl From<HullError> for WorkspaceError {
    fn from(e: HullError) -> Self {
        WorkspaceError::Tables(e)
    }
}
