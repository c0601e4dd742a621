//! Velocity kinematics (paper section 5): J (eq. 32) and J^-1 = B^-1 A (eq. 56), closed form.

use crate::error::{Arm, KinematicsError, Singularity};
use crate::geometry::TacGeometry;
use crate::scalar::{Real, c, to_f64};
use nalgebra::{Matrix3, Vector3};

/// Default threshold on the normalised singularity measures, below which [`TacGeometry::jacobian`]
/// and [`TacGeometry::inverse_jacobian`] refuse to answer. A controller sets its own margin through
/// [`VelocityFactors`].
pub const DEFAULT_SINGULARITY_THRESHOLD: f64 = 1e-6;

/// The factors of eq. (30), A p_dot = B alpha_dot, at one pose.
///
/// A has rows s_i^t = p_c^t - c_i^t (eq. 5); B = diag(s_i^t . d_i^t) (eq. 28). Built by
/// [`TacGeometry::velocity_factors`]; everything else here is a few products of these.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityFactors<T: Real = f64> {
    /// s_i^t, m, the rows of A.
    pub s: [Vector3<T>; 3],
    /// s_i^t . d_i^t, m^2/rad, the diagonal of B.
    pub sd: Vector3<T>,
    /// det A, m^3.
    pub det_a: T,
    l_r: T,
    l_a: T,
}

/// How far a pose is from each kind of singularity; 1 is best, 0 singular.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingularityMeasures<T: Real = f64> {
    /// |det A| / l_r^3: 1 when the rods are mutually orthogonal, 0 when coplanar (parallel
    /// singularity, J unbounded).
    pub parallel: T,
    /// |s_i . d_i| / (l_r l_a) per arm: 1 when rod and arm tangent are aligned, 0 when the arm is
    /// stretched or folded (serial singularity, J^-1 unbounded).
    pub serial: Vector3<T>,
}

impl<T: Real> SingularityMeasures<T> {
    /// The arm nearest to a serial singularity and its measure.
    pub fn worst_serial(&self) -> (Arm, T) {
        let mut worst = (Arm::One, self.serial.x);
        for (arm, m) in [(Arm::Two, self.serial.y), (Arm::Three, self.serial.z)] {
            if m < worst.1 {
                worst = (arm, m);
            }
        }
        worst
    }
}

impl<T: Real> VelocityFactors<T> {
    /// The normalised singularity measures of this pose.
    pub fn measures(&self) -> SingularityMeasures<T> {
        let serial_scale = self.l_r * self.l_a;
        SingularityMeasures {
            parallel: self.det_a.abs() / (self.l_r * self.l_r * self.l_r),
            serial: self.sd.map(|b| b.abs() / serial_scale),
        }
    }

    /// J = A^-1 B (eq. 32), with A^-1 from cofactors (cross products of the rows), so that
    /// p_dot_c^t = J alpha_dot (eq. 31). Refused when |det A| / l_r^3 < `threshold`.
    pub fn jacobian(&self, threshold: T) -> Result<Matrix3<T>, KinematicsError> {
        let measure = self.det_a.abs() / (self.l_r * self.l_r * self.l_r);
        if !(measure >= threshold) {
            return Err(near(Singularity::Parallel, measure, threshold));
        }
        let [s1, s2, s3] = self.s;
        let inv_det = T::one() / self.det_a;
        // Columns of A^-1 are (s2 x s3, s3 x s1, s1 x s2) / det A; column j of J is scaled by b_j.
        Ok(Matrix3::from_columns(&[
            s2.cross(&s3) * (self.sd.x * inv_det),
            s3.cross(&s1) * (self.sd.y * inv_det),
            s1.cross(&s2) * (self.sd.z * inv_det),
        ]))
    }

    /// J^-1 = B^-1 A (eq. 56): row i is s_i^T / (s_i . d_i), so that alpha_dot = J^-1 p_dot_c^t.
    /// Refused when an arm's |s_i . d_i| / (l_r l_a) < `threshold`.
    pub fn inverse_jacobian(&self, threshold: T) -> Result<Matrix3<T>, KinematicsError> {
        let (arm, measure) = self.measures().worst_serial();
        if !(measure >= threshold) {
            return Err(near(Singularity::Serial(arm), measure, threshold));
        }
        let [s1, s2, s3] = self.s;
        Ok(Matrix3::from_rows(&[
            (s1 / self.sd.x).transpose(),
            (s2 / self.sd.y).transpose(),
            (s3 / self.sd.z).transpose(),
        ]))
    }

    /// Frobenius-norm condition number ||J||_F ||J^-1||_F (>= 3; 3 is isotropic), or the
    /// near-singular error of whichever factor fails `threshold`.
    pub fn condition_frobenius(&self, threshold: T) -> Result<T, KinematicsError> {
        let j = self.jacobian(threshold)?;
        let j_inv = self.inverse_jacobian(threshold)?;
        Ok(j.norm() * j_inv.norm())
    }
}

fn near<T: Real>(kind: Singularity, measure: T, threshold: T) -> KinematicsError {
    KinematicsError::NearSingular {
        kind,
        measure: to_f64(measure),
        threshold: to_f64(threshold),
    }
}

impl<T: Real> TacGeometry<T> {
    /// The factors A and B of eq. (30) at TCP `p_c_t` (m, {t}) and angles `alpha` (rad), which
    /// should belong together (p = FPK(alpha) or alpha = IPK(p)).
    pub fn velocity_factors(&self, p_c_t: &Vector3<T>, alpha: &Vector3<T>) -> VelocityFactors<T> {
        // eq. (5) and eq. (28).
        let knees = [
            self.c_d_i_t(0, alpha.x),
            self.c_d_i_t(1, alpha.y),
            self.c_d_i_t(2, alpha.z),
        ];
        self.factors_from(p_c_t, knees)
    }

    /// [`Self::velocity_factors`] at an IPK solution, from its sines and cosines (no
    /// trigonometric call): the controller's path from p_ref^t to alpha_dot_ref (eq. 56).
    pub fn velocity_factors_of(
        &self,
        p_c_t: &Vector3<T>,
        ipk: &crate::IpkSolution<T>,
    ) -> VelocityFactors<T> {
        let (s, cs) = (&ipk.sin, &ipk.cos);
        let knees = [
            self.c_d_i_t_sc(0, s.x, cs.x),
            self.c_d_i_t_sc(1, s.y, cs.y),
            self.c_d_i_t_sc(2, s.z, cs.z),
        ];
        self.factors_from(p_c_t, knees)
    }

    /// A and B (eq. 30) from c_i^t and d_i^t of the three arms.
    #[inline(always)]
    fn factors_from(
        &self,
        p_c_t: &Vector3<T>,
        [(c1, d1), (c2, d2), (c3, d3)]: [(Vector3<T>, Vector3<T>); 3],
    ) -> VelocityFactors<T> {
        let (s1, s2, s3) = (p_c_t - c1, p_c_t - c2, p_c_t - c3);
        VelocityFactors {
            s: [s1, s2, s3],
            sd: Vector3::new(s1.dot(&d1), s2.dot(&d2), s3.dot(&d3)),
            det_a: s1.dot(&s2.cross(&s3)),
            l_r: self.l_r(),
            l_a: self.l_a(),
        }
    }

    /// J(p_c^t, alpha) (eq. 32) with [`DEFAULT_SINGULARITY_THRESHOLD`].
    ///
    /// ```
    /// use nalgebra::Vector3;
    /// use tac_kinematics::TacGeometry;
    /// let g = TacGeometry::<f64>::table4();
    /// let alpha = Vector3::new(0.1, 0.2, 0.3);
    /// let p = g.fpk(&alpha)?;
    /// let j = g.jacobian(&p, &alpha)?;
    /// let j_inv = g.inverse_jacobian(&p, &alpha)?;
    /// assert!((j * j_inv - nalgebra::Matrix3::identity()).amax() < 1e-12);
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn jacobian(
        &self,
        p_c_t: &Vector3<T>,
        alpha: &Vector3<T>,
    ) -> Result<Matrix3<T>, KinematicsError> {
        self.velocity_factors(p_c_t, alpha)
            .jacobian(c(DEFAULT_SINGULARITY_THRESHOLD))
    }

    /// J^-1(p_c^t, alpha) = B^-1 A (eq. 56) with [`DEFAULT_SINGULARITY_THRESHOLD`].
    pub fn inverse_jacobian(
        &self,
        p_c_t: &Vector3<T>,
        alpha: &Vector3<T>,
    ) -> Result<Matrix3<T>, KinematicsError> {
        self.velocity_factors(p_c_t, alpha)
            .inverse_jacobian(c(DEFAULT_SINGULARITY_THRESHOLD))
    }
}
