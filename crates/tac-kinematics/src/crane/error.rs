//! Errors of the crane kinematics.

use core::fmt;

/// Why a crane chain cannot be built or a crane computation has no answer.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum CraneError {
    /// A DH parameter or input is NaN or infinite (`link` is 1-based; 0 for inputs).
    NonFinite {
        /// Field name (`a`, `alpha`, `d`, `theta`, `q`, `target`, ...).
        field: &'static str,
        /// 1-based link number, or 0 for an input not tied to a link.
        link: usize,
    },
    /// A joint's limits are NaN or have min >= max.
    InvalidLimits {
        /// 1-based link number.
        link: usize,
        /// Lower limit given.
        min: f64,
        /// Upper limit given.
        max: f64,
    },
    /// The chain has a different number of movable joints than its joint vector.
    JointCount {
        /// Joint-vector length the chain was declared with.
        expected: usize,
        /// Revolute and prismatic links found.
        found: usize,
    },
    /// A length that must be positive is not.
    NonPositive {
        /// Field name.
        field: &'static str,
        /// The value given, m.
        value: f64,
    },
    /// A joint value is outside its limits.
    OutsideJointLimits {
        /// 0-based joint number (beta_0 is 0).
        joint: usize,
        /// The value, rad or m.
        value: f64,
        /// The limit crossed.
        bound: f64,
    },
    /// Inverse kinematics: the target is out of the boom-and-jib reach.
    Unreachable {
        /// Shoulder-to-target distance, m.
        distance: f64,
        /// Smallest reachable distance |L_1 - L_2|, m.
        min: f64,
        /// Largest reachable distance L_1 + L_2, m.
        max: f64,
    },
    /// Inverse kinematics: the target is on the slewing axis, where beta_0 is undetermined.
    OnSlewAxis,
    /// The chain is not a fixed link followed by a revolute slew joint (a_2 = 0,
    /// alpha_2 = +-pi/2) and a planar revolute boom and jib (alpha_3 = 0, d_3 = d_4 = 0), so
    /// the elbow inverse kinematics does not apply.
    NotElbow,
}

impl fmt::Display for CraneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            CraneError::NonFinite { field, link: 0 } => write!(f, "{field} must be finite"),
            CraneError::NonFinite { field, link } => {
                write!(f, "link {link}: {field} must be finite")
            }
            CraneError::InvalidLimits { link, min, max } => {
                write!(
                    f,
                    "link {link}: joint limits must satisfy min < max, got {min} .. {max}"
                )
            }
            CraneError::JointCount { expected, found } => write!(
                f,
                "the chain has {found} movable joints but its joint vector has {expected}"
            ),
            CraneError::NonPositive { field, value } => {
                write!(f, "{field} must be > 0 m, got {value}")
            }
            CraneError::OutsideJointLimits {
                joint,
                value,
                bound,
            } => {
                write!(
                    f,
                    "joint beta_{joint} = {value} is beyond its limit {bound}"
                )
            }
            CraneError::Unreachable { distance, min, max } => write!(
                f,
                "target {distance} m from the shoulder is outside the reach {min} .. {max} m"
            ),
            CraneError::OnSlewAxis => write!(f, "target lies on the slewing axis"),
            CraneError::NotElbow => write!(
                f,
                "the chain is not a slewing elbow crane (need a_2 = 0, alpha_2 = +-pi/2, alpha_3 = 0, d_3 = d_4 = 0)"
            ),
        }
    }
}

impl core::error::Error for CraneError {}
