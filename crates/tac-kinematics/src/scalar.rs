//! The floating-point type the kinematics is generic over.

use nalgebra::RealField;

/// A real scalar usable by every routine of this crate: `f64` (the default) or `f32`.
///
/// Any `nalgebra::RealField + Copy` qualifies; the blanket impl means callers never implement it.
pub trait Real: RealField + Copy {}

impl<T: RealField + Copy> Real for T {}

/// Converts an `f64` constant into `T` (exact for `f64`, rounded to nearest for `f32`).
#[inline(always)]
pub(crate) fn c<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

/// Converts a `T` into `f64` for error reports; every `Real` embeds in `f64`.
#[inline]
pub(crate) fn to_f64<T: Real>(x: T) -> f64 {
    x.to_subset().unwrap_or(f64::NAN)
}
