//! Typed, allocation-free errors. Every variant names what was wrong and, where there is one, the
//! bound that was crossed.

use core::fmt;

/// One of the TAC's three jointed arms (paper Fig. 2: arm i lies in the plane of frame {t_i}).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Arm {
    /// Arm 1, frame {t_1} = R_x(5 pi / 6) (eq. 1).
    One,
    /// Arm 2, frame {t_2} = R_x(3 pi / 2) (eq. 1).
    Two,
    /// Arm 3, frame {t_3} = R_x(pi / 6) (eq. 1).
    Three,
}

impl Arm {
    /// The three arms in order.
    pub const ALL: [Arm; 3] = [Arm::One, Arm::Two, Arm::Three];

    /// Zero-based index (arm 1 is 0).
    #[inline]
    pub const fn index(self) -> usize {
        match self {
            Arm::One => 0,
            Arm::Two => 1,
            Arm::Three => 2,
        }
    }
}

impl fmt::Display for Arm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "arm {}", self.index() + 1)
    }
}

/// Which joint limit was crossed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Limit {
    /// Below `alpha_min`.
    Min,
    /// Above `alpha_max`.
    Max,
}

/// A geometry that cannot be built (see [`crate::TacGeometry::new`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum GeometryError {
    /// The named field is NaN or infinite.
    NonFinite {
        /// Field name, as in paper Table 1 (`l_k`, `alpha_min`, ...).
        field: &'static str,
    },
    /// The named length is zero or negative.
    NonPositive {
        /// Field name.
        field: &'static str,
        /// The value given, in m.
        value: f64,
    },
    /// `alpha_min >= alpha_max`.
    InvertedLimits {
        /// Lower limit given, rad.
        alpha_min: f64,
        /// Upper limit given, rad.
        alpha_max: f64,
    },
    /// A joint limit outside the open interval (-pi, pi), where the angle is not unique.
    LimitOutOfRange {
        /// Field name.
        field: &'static str,
        /// The value given, rad.
        value: f64,
    },
    /// The rod `l_r` is too short to close the loop (eq. 6) at any angle inside the limits: the
    /// three indented knees are always further than `l_r` from the axis.
    RodTooShort {
        /// Rod length given, m.
        l_r: f64,
        /// The smallest rod length that closes the loop somewhere, m.
        needed: f64,
    },
}

impl fmt::Display for GeometryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            GeometryError::NonFinite { field } => write!(f, "{field} must be finite"),
            GeometryError::NonPositive { field, value } => {
                write!(f, "{field} must be > 0 m, got {value}")
            }
            GeometryError::InvertedLimits {
                alpha_min,
                alpha_max,
            } => write!(
                f,
                "alpha_min ({alpha_min} rad) must be below alpha_max ({alpha_max} rad)"
            ),
            GeometryError::LimitOutOfRange { field, value } => {
                write!(f, "{field} must lie in (-pi, pi) rad, got {value}")
            }
            GeometryError::RodTooShort { l_r, needed } => write!(
                f,
                "l_r = {l_r} m cannot close the loop anywhere inside the joint limits (needs > {needed} m)"
            ),
        }
    }
}

impl core::error::Error for GeometryError {}

/// Why a kinematic computation has no (safe) answer.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum KinematicsError {
    /// The named input is NaN or infinite.
    NonFinite {
        /// Input name (`p_c_t`, `alpha`, ...).
        field: &'static str,
    },
    /// IPK: the rod sphere around the TCP does not meet the arm's circle of indented knees
    /// (eq. 15 has a negative discriminant): the point is out of this arm's reach.
    NoRealSolution {
        /// The arm that cannot reach.
        arm: Arm,
        /// e^2 + f^2 - g^2 (eq. 15), m^4; negative (-inf where it overflows).
        discriminant: f64,
    },
    /// IPK: the arm reaches the point, but only at an angle beyond a joint limit.
    OutsideJointLimits {
        /// The arm whose angle is out of range.
        arm: Arm,
        /// The angle the chosen branch needs, rad.
        alpha: f64,
        /// Which limit it crosses.
        limit: Limit,
        /// That limit's value, rad.
        bound: f64,
    },
    /// IPK: the TCP lies on the axis of the arm's knee circle, where every angle closes the loop
    /// or none does (e = f = 0 in eq. 11).
    DegenerateArm {
        /// The arm concerned.
        arm: Arm,
    },
    /// IPK: every arm closes its loop inside its limits, but the TCP is the mirror intersection
    /// of the rod spheres, below the plane of the indented knees: the top plate would have to
    /// pass through them (the TAC's FPK returns the other intersection).
    LowerAssembly,
    /// FPK: the three rod spheres (eq. 6) do not intersect.
    SpheresDoNotMeet {
        /// l_r^2 minus the squared circumradius of the indented knees, m^2; negative.
        deficit: f64,
    },
    /// FPK: the three indented knees are (nearly) collinear, so the intersection is not unique.
    CollinearKnees,
    /// The Euler-rate map T(Theta) is singular: pitch too close to +-90 deg.
    PitchSingular {
        /// The pitch angle given, rad.
        theta: f64,
    },
    /// The Jacobian, or its inverse, is near a singularity; see [`Singularity`].
    NearSingular {
        /// Which kind, and where.
        kind: Singularity,
        /// The normalised measure found (1 is best, 0 singular).
        measure: f64,
        /// The threshold it fell below.
        threshold: f64,
    },
}

/// The two kinds of Delta-robot singularity, as seen in eq. (32).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Singularity {
    /// s_i . d_i -> 0: arm i is stretched or folded; J loses rank and J^-1 blows up.
    Serial(Arm),
    /// det [s_1 s_2 s_3] -> 0: the rods are coplanar; J blows up.
    Parallel,
}

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            KinematicsError::NonFinite { field } => write!(f, "{field} must be finite"),
            KinematicsError::NoRealSolution { arm, discriminant } => write!(
                f,
                "{arm} cannot reach the point: no real solution (discriminant {discriminant:e} m^4 < 0)"
            ),
            KinematicsError::OutsideJointLimits {
                arm,
                alpha,
                limit,
                bound,
            } => {
                let side = match limit {
                    Limit::Min => "below alpha_min",
                    Limit::Max => "above alpha_max",
                };
                write!(f, "{arm} needs alpha = {alpha} rad, {side} = {bound} rad")
            }
            KinematicsError::DegenerateArm { arm } => {
                write!(f, "{arm}: the point lies on the axis of its knee circle")
            }
            KinematicsError::LowerAssembly => write!(
                f,
                "the point is the mirror intersection of the rod spheres, below the knees: not reachable by the TAC"
            ),
            KinematicsError::SpheresDoNotMeet { deficit } => write!(
                f,
                "the rod spheres do not intersect (l_r^2 - circumradius^2 = {deficit:e} m^2 < 0)"
            ),
            KinematicsError::CollinearKnees => write!(f, "the three indented knees are collinear"),
            KinematicsError::PitchSingular { theta } => write!(
                f,
                "Euler-rate map singular: pitch {theta} rad is within 1e-6 of cos(theta) = 0"
            ),
            KinematicsError::NearSingular {
                kind,
                measure,
                threshold,
            } => match kind {
                Singularity::Serial(arm) => write!(
                    f,
                    "near a serial singularity at {arm}: |s.d|/(l_r l_a) = {measure:e} < {threshold:e}"
                ),
                Singularity::Parallel => write!(
                    f,
                    "near a parallel singularity: |det A|/l_r^3 = {measure:e} < {threshold:e}"
                ),
            },
        }
    }
}

impl core::error::Error for KinematicsError {}
