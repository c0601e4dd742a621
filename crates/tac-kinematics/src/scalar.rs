//! The floating-point type the kinematics is generic over.

use nalgebra::RealField;

/// A real scalar usable by every routine of this crate: `f64` (the default) or `f32`.
///
/// Implemented for those two only: each brings its own [`Real::sin_cos_fast`].
pub trait Real: RealField + Copy {
    /// sin and cos of `self` (rad) together, for the angles of attitude, crane and arms: libm's
    /// in f64; in f32 one reduction and two polynomials in single precision (within 6e-8 of
    /// libm's, which computes in f64: software on a Cortex-M4F).
    fn sin_cos_fast(self) -> (Self, Self);
}

impl Real for f64 {
    #[inline]
    fn sin_cos_fast(self) -> (Self, Self) {
        nalgebra::ComplexField::sin_cos(self)
    }
}

impl Real for f32 {
    #[inline]
    fn sin_cos_fast(self) -> (Self, Self) {
        crate::trig::sin_cos_f32(self)
    }
}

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
