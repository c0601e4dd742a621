//! Elementary rotations, the vessel's zyx Euler attitude, Euler-rate map and skew matrix
//! (paper eqs. 1, 37, 53; Fossen 2011, ch. 2).

use crate::error::KinematicsError;
use crate::scalar::{Real, to_f64};
use nalgebra::{Matrix3, Vector3};

/// R_{x,phi}: rotation by `phi` rad about x.
pub fn rot_x<T: Real>(phi: T) -> Matrix3<T> {
    let (s, c) = phi.sin_cos_fast();
    let (o, l) = (T::zero(), T::one());
    Matrix3::new(l, o, o, o, c, -s, o, s, c)
}

/// R_{y,theta}: rotation by `theta` rad about y.
pub fn rot_y<T: Real>(theta: T) -> Matrix3<T> {
    let (s, c) = theta.sin_cos_fast();
    let (o, l) = (T::zero(), T::one());
    Matrix3::new(c, o, s, o, l, o, -s, o, c)
}

/// R_{z,psi}: rotation by `psi` rad about z.
pub fn rot_z<T: Real>(psi: T) -> Matrix3<T> {
    let (s, c) = psi.sin_cos_fast();
    let (o, l) = (T::zero(), T::one());
    Matrix3::new(c, -s, o, s, c, o, o, o, l)
}

/// R_b^n(Theta) for roll `phi`, pitch `theta`, yaw `psi` (rad): body {b} to NED {n}.
///
/// Departure from eq. (37), printed as R_x R_y R_z (ERRATA item 5): this is Fossen's zyx
/// convention R_b^n = R_z(psi) R_y(theta) R_x(phi), as in the MSS toolbox the paper used.
/// Written out (Fossen 2011, eq. 2.18) rather than as three products.
pub fn r_b_n<T: Real>(phi: T, theta: T, psi: T) -> Matrix3<T> {
    let (sf, cf) = phi.sin_cos_fast();
    let (st, ct) = theta.sin_cos_fast();
    let (sp, cp) = psi.sin_cos_fast();
    Matrix3::new(
        cp * ct,
        -sp * cf + cp * st * sf,
        sp * sf + cp * cf * st,
        sp * ct,
        cp * cf + sf * st * sp,
        -cp * sf + st * sp * cf,
        -st,
        ct * sf,
        ct * cf,
    )
}

/// Smallest |cos theta| accepted by [`euler_rate_matrix`]: 1e-6, i.e. pitch within 0.06 deg of
/// +-90 deg is refused.
pub const MIN_COS_PITCH: f64 = 1e-6;

/// T(Theta) of Fossen (2011, eq. 2.41): Theta_dot = T(Theta) omega_b^n for the zyx angles, with
/// omega_b^n = [p q r] in {b}. Singular at theta = +-pi/2, where a typed error is returned.
pub fn euler_rate_matrix<T: Real>(phi: T, theta: T) -> Result<Matrix3<T>, KinematicsError> {
    let (sf, cf) = phi.sin_cos_fast();
    let (st, ct) = theta.sin_cos_fast();
    if !(ct.abs() >= nalgebra::convert::<f64, T>(MIN_COS_PITCH)) {
        return Err(KinematicsError::PitchSingular {
            theta: to_f64(theta),
        });
    }
    let (o, l) = (T::zero(), T::one());
    let tt = st / ct;
    Ok(Matrix3::new(
        l,
        sf * tt,
        cf * tt,
        o,
        cf,
        -sf,
        o,
        sf / ct,
        cf / ct,
    ))
}

/// T(Theta)^-1 of Fossen (2011, eq. 2.42): omega_b^n = T(Theta)^-1 Theta_dot, the body rates
/// from the zyx Euler-angle rates. Unlike T(Theta) it is defined at every attitude.
pub fn euler_rate_matrix_inverse<T: Real>(phi: T, theta: T) -> Matrix3<T> {
    let (sf, cf) = phi.sin_cos_fast();
    let (st, ct) = theta.sin_cos_fast();
    let (o, l) = (T::zero(), T::one());
    Matrix3::new(l, o, -st, o, cf, ct * sf, o, -sf, ct * cf)
}

/// S(v), the skew-symmetric matrix with S(v) w = v x w (used in eq. 53).
pub fn skew<T: Real>(v: &Vector3<T>) -> Matrix3<T> {
    let o = T::zero();
    Matrix3::new(o, -v.z, v.y, v.z, o, -v.x, -v.y, v.x, o)
}
