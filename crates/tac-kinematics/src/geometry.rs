//! The TAC's dimensions (paper Table 1) and the fixed arm frames {t_i} (eq. 1).

use crate::error::GeometryError;
use crate::scalar::{Real, c, to_f64};
use nalgebra::{Matrix3, Vector3};

/// Validated dimensions of the Delta-robot crane head (paper Table 1), in m and rad.
///
/// Frame {t}: origin at the centre of the base (bottom) plate, x_t along the robot's axis towards
/// the top plate, y_t and z_t in the base plate (paper Fig. 2). Arm i works in the x_t-y_{t_i}
/// plane of {t_i} = R_x(theta_i) {t}, theta = (5 pi/6, 3 pi/2, pi/6) (eq. 1).
///
/// ```
/// use tac_kinematics::TacGeometry;
/// let g = TacGeometry::<f64>::table4();
/// assert_eq!(g.l_r(), 7.0);
/// assert!((g.alpha_max().to_degrees() - 70.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacGeometry<T: Real = f64> {
    l_k: T,
    l_a: T,
    l_r: T,
    l_p: T,
    alpha_min: T,
    alpha_max: T,
    /// (cos theta_i, sin theta_i) of R_{t_i}^t = R_x(theta_i), eq. (1).
    arm_cs: [(T, T); 3],
}

impl<T: Real> TacGeometry<T> {
    /// Builds a geometry, checking every field.
    ///
    /// - `l_k`: base-plate centre to arm pivot, m; `l_a`: arm, m; `l_r`: rod, m; `l_p`: top-plate
    ///   centre to rod joint, m. All finite and > 0.
    /// - `alpha_min < alpha_max`, both in (-pi, pi) rad; alpha_i = 0 is the arm in the base plane
    ///   pointing outwards, pi/2 along +x_t (eq. 3 as corrected in ERRATA item 1).
    /// - The rod must close the loop (eq. 6) somewhere: with all three angles equal to some alpha
    ///   in the limits, the indented knees lie on a circle of radius |l_p - l_k - l_a cos alpha|,
    ///   which must be below `l_r`.
    ///
    /// ```
    /// use tac_kinematics::{GeometryError, TacGeometry};
    /// let err = TacGeometry::new(2.0, 3.25, -7.0, 1.25, -0.7, 1.2).unwrap_err();
    /// assert_eq!(err, GeometryError::NonPositive { field: "l_r", value: -7.0 });
    /// ```
    pub fn new(
        l_k: T,
        l_a: T,
        l_r: T,
        l_p: T,
        alpha_min: T,
        alpha_max: T,
    ) -> Result<Self, GeometryError> {
        for (field, value) in [("l_k", l_k), ("l_a", l_a), ("l_r", l_r), ("l_p", l_p)] {
            if !value.is_finite() {
                return Err(GeometryError::NonFinite { field });
            }
            if value <= T::zero() {
                return Err(GeometryError::NonPositive {
                    field,
                    value: to_f64(value),
                });
            }
        }
        for (field, value) in [("alpha_min", alpha_min), ("alpha_max", alpha_max)] {
            if !value.is_finite() {
                return Err(GeometryError::NonFinite { field });
            }
            if value <= -T::pi() || value >= T::pi() {
                return Err(GeometryError::LimitOutOfRange {
                    field,
                    value: to_f64(value),
                });
            }
        }
        if alpha_min >= alpha_max {
            return Err(GeometryError::InvertedLimits {
                alpha_min: to_f64(alpha_min),
                alpha_max: to_f64(alpha_max),
            });
        }
        // Range of rho(alpha) = a - l_a cos(alpha) over the limits; cos is largest at 0 (if
        // inside) and smallest at an end, since the limits lie in (-pi, pi).
        let a = l_p - l_k;
        let (cos_lo, cos_hi) = (alpha_min.cos(), alpha_max.cos());
        let cos_max = if alpha_min <= T::zero() && alpha_max >= T::zero() {
            T::one()
        } else {
            cos_lo.max(cos_hi)
        };
        let cos_min = cos_lo.min(cos_hi);
        let (rho_lo, rho_hi) = (a - l_a * cos_max, a - l_a * cos_min);
        let needed = if rho_lo <= T::zero() && rho_hi >= T::zero() {
            T::zero()
        } else {
            rho_lo.abs().min(rho_hi.abs())
        };
        if l_r <= needed {
            return Err(GeometryError::RodTooShort {
                l_r: to_f64(l_r),
                needed: to_f64(needed),
            });
        }
        Ok(Self::from_parts(l_k, l_a, l_r, l_p, alpha_min, alpha_max))
    }

    /// Assembles a geometry without checks; callers guarantee validity.
    fn from_parts(l_k: T, l_a: T, l_r: T, l_p: T, alpha_min: T, alpha_max: T) -> Self {
        let half_sqrt3: T = c(0.866_025_403_784_438_6);
        let half: T = c(0.5);
        Self {
            l_k,
            l_a,
            l_r,
            l_p,
            alpha_min,
            alpha_max,
            // R_x(5pi/6), R_x(3pi/2), R_x(pi/6): exact values, not cos(pi * k) rounded.
            arm_cs: [
                (-half_sqrt3, half),
                (T::zero(), -T::one()),
                (half_sqrt3, half),
            ],
        }
    }

    /// The geometry of paper Table 4: l_k 2.00, l_a 3.25, l_r 7.00, l_p 1.25 m, alpha -40..70 deg.
    pub fn table4() -> Self {
        // Validated by the test `table4_is_valid`.
        let deg: T = c(core::f64::consts::PI / 180.0);
        Self::from_parts(
            c(2.0),
            c(3.25),
            c(7.0),
            c(1.25),
            c::<T>(-40.0) * deg,
            c::<T>(70.0) * deg,
        )
    }

    /// Base-plate centre to arm pivot l_k, m.
    #[inline]
    pub fn l_k(&self) -> T {
        self.l_k
    }
    /// Arm length l_a, m.
    #[inline]
    pub fn l_a(&self) -> T {
        self.l_a
    }
    /// Rod length l_r, m.
    #[inline]
    pub fn l_r(&self) -> T {
        self.l_r
    }
    /// Top-plate centre to rod joint l_p, m.
    #[inline]
    pub fn l_p(&self) -> T {
        self.l_p
    }
    /// Lower joint limit, rad.
    #[inline]
    pub fn alpha_min(&self) -> T {
        self.alpha_min
    }
    /// Upper joint limit, rad.
    #[inline]
    pub fn alpha_max(&self) -> T {
        self.alpha_max
    }
    /// a = l_p - l_k (eq. 4), m: the indented-knee offset along y_{t_i}.
    #[inline]
    pub fn a(&self) -> T {
        self.l_p - self.l_k
    }

    /// (cos theta_i, sin theta_i) of R_{t_i}^t = R_x(theta_i) (eq. 1).
    #[inline]
    pub(crate) fn arm_cs(&self, i: usize) -> (T, T) {
        match i {
            0 => self.arm_cs[0],
            1 => self.arm_cs[1],
            _ => self.arm_cs[2],
        }
    }

    /// R_{t_i}^t (eq. 1): maps {t_i} coordinates into {t}.
    pub fn r_ti_t(&self, arm: crate::Arm) -> Matrix3<T> {
        let (co, si) = self.arm_cs(arm.index());
        let (o, l) = (T::zero(), T::one());
        Matrix3::new(l, o, o, o, co, -si, o, si, co)
    }

    /// Indented knee point c_i^t (eq. 4) for arm index `i` at angle `alpha_i`, in {t}, m.
    #[inline]
    pub(crate) fn c_i_t(&self, i: usize, alpha_i: T) -> Vector3<T> {
        self.c_d_i_t(i, alpha_i).0
    }

    /// c_i^t (eq. 4, m) and d_i^t = d c_i^t / d alpha_i (eq. 28, m/rad), from one sin_cos.
    #[inline]
    pub(crate) fn c_d_i_t(&self, i: usize, alpha_i: T) -> (Vector3<T>, Vector3<T>) {
        let (s, cs) = alpha_i.sin_cos_fast();
        self.c_d_i_t_sc(i, s, cs)
    }

    /// [`Self::c_d_i_t`] from sin alpha_i and cos alpha_i.
    #[inline]
    pub(crate) fn c_d_i_t_sc(&self, i: usize, s: T, cs: T) -> (Vector3<T>, Vector3<T>) {
        let (co, si) = self.arm_cs(i);
        let rho = self.a() - self.l_a * cs;
        let ls = self.l_a * s;
        (
            Vector3::new(ls, co * rho, si * rho),
            Vector3::new(self.l_a * cs, co * ls, si * ls),
        )
    }

    /// Knee point k_i^t (eq. 3, ERRATA item 1: R_{t_i}^t [l_a sin a_i, -l_k - l_a cos a_i, 0]), m.
    pub fn knee_t(&self, arm: crate::Arm, alpha_i: T) -> Vector3<T> {
        let (co, si) = self.arm_cs(arm.index());
        let (s, cs) = alpha_i.sin_cos_fast();
        let rho = -self.l_k - self.l_a * cs;
        Vector3::new(self.l_a * s, co * rho, si * rho)
    }
}

impl<T: Real> Default for TacGeometry<T> {
    /// Table 4.
    fn default() -> Self {
        Self::table4()
    }
}
