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
