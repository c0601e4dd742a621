//! Configuration errors.

use core::fmt;

/// A controller configuration that cannot be built; the field is named in the paper's terms.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum ConfigError {
    /// The named field is NaN or infinite.
    NonFinite {
        /// Field name.
        field: &'static str,
    },
    /// The named field is outside its allowed range.
    OutOfRange {
        /// Field name.
        field: &'static str,
        /// The value given.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A setting of the crane loop (`CraneLoop`) is non-finite (`value` NaN or infinite) or
    /// outside its range, in the unit it is stored in (rad, rad/s, rad/s^2, s).
    CraneLoop {
        /// Which setting.
        field: CraneLoopField,
        /// The value given.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// The home point [x_d, 0, 0] is not inside the workspace hull.
    HomeOutsideHull {
        /// x_d given, m.
        x_d: f64,
    },
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ConfigError::NonFinite { field } => write!(f, "{field} must be finite"),
            ConfigError::OutOfRange {
                field,
                value,
                min,
                max,
            } => {
                write!(f, "{field} = {value} is outside [{min}, {max}]")
            }
            ConfigError::CraneLoop {
                field,
                value,
                min,
                max,
            } => {
                write!(f, "crane_loop.{field} = {value} is outside [{min}, {max}]")
            }
            ConfigError::HomeOutsideHull { x_d } => {
                write!(
                    f,
                    "x_d = {x_d} m: the home [x_d, 0, 0] is outside the workspace hull"
                )
            }
        }
    }
}

impl core::error::Error for ConfigError {}

/// A setting of the crane loop, as a typed path: a caller that stores the setting under
/// another name or in another unit (a scenario's `crane.rate_limit_deg_s[1]`) maps it with a
/// `match`, never by editing the message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CraneLoopField {
    /// `actuators.rate_max[joint]`, rad/s.
    RateMax(usize),
    /// `actuators.accel_max[joint]`, rad/s^2.
    AccelMax(usize),
    /// `actuators.beta_min[joint]`, rad.
    BetaMin(usize),
    /// `actuators.beta_max[joint]`, rad.
    BetaMax(usize),
    /// `rate_damping`, 1.
    RateDamping,
    /// `recentre_time`, s.
    RecentreTime,
}

impl CraneLoopField {
    /// Whether the setting is an angle or an angular rate or acceleration (radians in it).
    pub fn is_angular(self) -> bool {
        !matches!(
            self,
            CraneLoopField::RateDamping | CraneLoopField::RecentreTime
        )
    }
}

impl fmt::Display for CraneLoopField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            CraneLoopField::RateMax(j) => write!(f, "rate_max[{j}]"),
            CraneLoopField::AccelMax(j) => write!(f, "accel_max[{j}]"),
            CraneLoopField::BetaMin(j) => write!(f, "beta_min[{j}]"),
            CraneLoopField::BetaMax(j) => write!(f, "beta_max[{j}]"),
            CraneLoopField::RateDamping => f.write_str("rate_damping"),
            CraneLoopField::RecentreTime => f.write_str("recentre_time"),
        }
    }
}
