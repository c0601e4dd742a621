//! The TAC's kinematics (tac-kinematics) behind the C ABI: IPK (eqs. 7-16), FPK, the
//! Jacobian J and its inverse (eqs. 32, 56), for any geometry that passes tac-kinematics'
//! checks (Table 1's dimensions), in double or single precision.

use crate::error::{Refusal, TacError, TacStatus, report};
use nalgebra::{Matrix3, Vector3};
use tac_kinematics::{KinematicsError, Real};

/// The TAC's dimensions (paper Table 1), m and rad.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacGeometryOf<T> {
    /// Base-plate centre to arm pivot, m.
    pub l_k: T,
    /// Arm length, m.
    pub l_a: T,
    /// Rod length, m.
    pub l_r: T,
    /// Top-plate centre to rod joint, m.
    pub l_p: T,
    /// Smallest joint angle, rad.
    pub alpha_min: T,
    /// Largest joint angle, rad.
    pub alpha_max: T,
}

/// The geometry in double precision.
pub type TacGeometry = TacGeometryOf<f64>;
/// The geometry in single precision.
pub type TacGeometryF32 = TacGeometryOf<f32>;

fn geometry<T: Real>(g: &TacGeometryOf<T>) -> Result<TacGeometry_<T>, Refusal> {
    Ok(TacGeometry_::new(
        g.l_k,
        g.l_a,
        g.l_r,
        g.l_p,
        g.alpha_min,
        g.alpha_max,
    )?)
}

/// tac-kinematics' geometry type (the C struct takes its name).
type TacGeometry_<T> = tac_kinematics::TacGeometry<T>;

/// J or J^-1 at a pose (tac-kinematics' `TacGeometry::jacobian` or `inverse_jacobian`).
type JacobianOf<T> =
    fn(&TacGeometry_<T>, &Vector3<T>, &Vector3<T>) -> Result<Matrix3<T>, KinematicsError>;

/// The parts of a kinematics call read from C: the geometry checked and `n` input vectors.
///
/// # Safety
/// `g` NULL or readable; each `inputs` pointer NULL or 3 readable `T`.
unsafe fn read<T: Real, const N: usize>(
    g: *const TacGeometryOf<T>,
    inputs: [(*const T, &'static str); N],
) -> Result<(TacGeometry_<T>, [Vector3<T>; N]), Refusal> {
    // SAFETY: the caller's contract.
    let g = unsafe { g.as_ref() }.ok_or(Refusal::new(TacStatus::NullPointer, "geometry"))?;
    let g = geometry(g)?;
    let mut v = [Vector3::zeros(); N];
    for (slot, (p, name)) in v.iter_mut().zip(inputs) {
        // SAFETY: the caller's contract: NULL or 3 readable values.
        let p = unsafe { p.cast::<[T; 3]>().as_ref() }
            .ok_or(Refusal::new(TacStatus::NullPointer, name))?;
        *slot = Vector3::from(*p);
    }
    Ok((g, v))
}

/// Writes `n` values to `out` (NULL refused).
///
/// # Safety
/// `out` NULL or writable for `N` values.
unsafe fn write<T: Real, const N: usize>(
    out: *mut T,
    name: &'static str,
    values: [T; N],
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: the caller's contract.
    match unsafe { out.cast::<[T; N]>().as_mut() } {
        Some(out) => {
            *out = values;
            report(TacStatus::Ok, "", error)
        }
        None => report(TacStatus::NullPointer, name, error),
    }
}

fn row_major<T: Real>(m: &Matrix3<T>) -> [T; 9] {
    let mut out = [T::zero(); 9];
    for (k, o) in out.iter_mut().enumerate() {
        *o = m[(k / 3, k % 3)];
    }
    out
}

/// # Safety
/// As the extern functions state.
unsafe fn table4<T: Real>(out: *mut TacGeometryOf<T>) -> TacStatus {
    let g = TacGeometry_::<T>::table4();
    // SAFETY: the caller's contract.
    match unsafe { out.as_mut() } {
        Some(out) => {
            *out = TacGeometryOf {
                l_k: g.l_k(),
                l_a: g.l_a(),
                l_r: g.l_r(),
                l_p: g.l_p(),
                alpha_min: g.alpha_min(),
                alpha_max: g.alpha_max(),
            };
            TacStatus::Ok
        }
        None => TacStatus::NullPointer,
    }
}

/// # Safety
/// As the extern functions state.
unsafe fn ipk<T: Real>(
    g: *const TacGeometryOf<T>,
    p_c_t: *const T,
    alpha: *mut T,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    let r = unsafe { read(g, [(p_c_t, "p_c_t")]) }
        .and_then(|(g, [p])| g.ipk(&p).map_err(Refusal::from));
    match r {
        // SAFETY: forwarded contract.
        Ok(a) => unsafe { write(alpha, "alpha", a.into(), error) },
        Err(e) => e.report(error),
    }
}

/// # Safety
/// As the extern functions state.
unsafe fn fpk<T: Real>(
    g: *const TacGeometryOf<T>,
    alpha: *const T,
    p_c_t: *mut T,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    let r = unsafe { read(g, [(alpha, "alpha")]) }
        .and_then(|(g, [a])| g.fpk(&a).map_err(Refusal::from));
    match r {
        // SAFETY: forwarded contract.
        Ok(p) => unsafe { write(p_c_t, "p_c_t", p.into(), error) },
        Err(e) => e.report(error),
    }
}

/// # Safety
/// As the extern functions state.
unsafe fn jacobian<T: Real>(
    g: *const TacGeometryOf<T>,
    p_c_t: *const T,
    alpha: *const T,
    j: *mut T,
    error: *mut TacError,
    f: JacobianOf<T>,
) -> TacStatus {
    // SAFETY: forwarded contract.
    let r = unsafe { read(g, [(p_c_t, "p_c_t"), (alpha, "alpha")]) }
        .and_then(|(g, [p, a])| f(&g, &p, &a).map_err(Refusal::from));
    match r {
        // SAFETY: forwarded contract.
        Ok(m) => unsafe { write(j, "j", row_major(&m), error) },
        Err(e) => e.report(error),
    }
}

/// Fills `out` with the geometry of paper Table 4 (l_k 2.00, l_a 3.25, l_r 7.00, l_p 1.25 m,
/// alpha -40..70 deg).
///
/// # Safety
/// `out` NULL (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_geometry_table4(out: *mut TacGeometry) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { table4(out) }
}

/// `tac_geometry_table4` in single precision.
///
/// # Safety
/// `out` NULL (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_geometry_table4_f32(out: *mut TacGeometryF32) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { table4(out) }
}

/// Inverse position kinematics (eqs. 7-16): the joint angles `alpha` (3, rad) that put the
/// TCP at `p_c_t` (3, m in {t}), upper assembly, within the joint limits.
/// `TAC_STATUS_UNREACHABLE` names the arm that cannot reach (`error->arm`).
///
/// # Safety
/// `geometry`, `p_c_t` (3 values) NULL or readable; `alpha` NULL or writable for 3; `error`
/// NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_ipk(
    geometry: *const TacGeometry,
    p_c_t: *const f64,
    alpha: *mut f64,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { ipk(geometry, p_c_t, alpha, error) }
}

/// `tac_ipk` in single precision.
///
/// # Safety
/// As `tac_ipk`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_ipk_f32(
    geometry: *const TacGeometryF32,
    p_c_t: *const f32,
    alpha: *mut f32,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { ipk(geometry, p_c_t, alpha, error) }
}

/// Forward position kinematics: the TCP `p_c_t` (3, m in {t}) at joint angles `alpha`
/// (3, rad), the upper intersection of the rod spheres (eq. 6).
///
/// # Safety
/// As `tac_ipk`, with `alpha` read and `p_c_t` written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_fpk(
    geometry: *const TacGeometry,
    alpha: *const f64,
    p_c_t: *mut f64,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { fpk(geometry, alpha, p_c_t, error) }
}

/// `tac_fpk` in single precision.
///
/// # Safety
/// As `tac_fpk`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_fpk_f32(
    geometry: *const TacGeometryF32,
    alpha: *const f32,
    p_c_t: *mut f32,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { fpk(geometry, alpha, p_c_t, error) }
}

/// The Jacobian J = A^-1 B (eq. 32) at a consistent pose (`p_c_t` = FPK(`alpha`)): the TCP
/// velocity in {t} is `j` (9 values, row-major) times the joint rates. Near a singularity
/// (normalised measure below 1e-6) `TAC_STATUS_SINGULAR`.
///
/// # Safety
/// `geometry`, `p_c_t`, `alpha` (3 values each) NULL or readable; `j` NULL or writable for 9.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_jacobian(
    geometry: *const TacGeometry,
    p_c_t: *const f64,
    alpha: *const f64,
    j: *mut f64,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { jacobian(geometry, p_c_t, alpha, j, error, TacGeometry_::jacobian) }
}

/// `tac_jacobian` in single precision.
///
/// # Safety
/// As `tac_jacobian`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_jacobian_f32(
    geometry: *const TacGeometryF32,
    p_c_t: *const f32,
    alpha: *const f32,
    j: *mut f32,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { jacobian(geometry, p_c_t, alpha, j, error, TacGeometry_::jacobian) }
}

/// The inverse Jacobian J^-1 = B^-1 A (eq. 56), row-major: joint rates from the TCP velocity.
///
/// # Safety
/// As `tac_jacobian`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_inverse_jacobian(
    geometry: *const TacGeometry,
    p_c_t: *const f64,
    alpha: *const f64,
    j_inv: *mut f64,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe {
        jacobian(
            geometry,
            p_c_t,
            alpha,
            j_inv,
            error,
            TacGeometry_::inverse_jacobian,
        )
    }
}

/// `tac_inverse_jacobian` in single precision.
///
/// # Safety
/// As `tac_jacobian`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_inverse_jacobian_f32(
    geometry: *const TacGeometryF32,
    p_c_t: *const f32,
    alpha: *const f32,
    j_inv: *mut f32,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe {
        jacobian(
            geometry,
            p_c_t,
            alpha,
            j_inv,
            error,
            TacGeometry_::inverse_jacobian,
        )
    }
}
