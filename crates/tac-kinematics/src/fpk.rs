//! Forward position kinematics (paper section 4), by an equivalent, well-conditioned method.

use crate::error::KinematicsError;
use crate::geometry::TacGeometry;
use crate::scalar::{Real, to_f64};
use nalgebra::Vector3;

impl<T: Real> TacGeometry<T> {
    /// TCP position p_c^t = FPK(alpha) in {t}, m, the upper solution (x_c above the knees).
    ///
    /// Departure from eqs. (20)-(25) (ERRATA item 3): those invert C = [c_1 c_2 c_3], which is
    /// singular whenever the indented knees lie in a plane through o_t, e.g. at alpha = (0, 0, 0)
    /// inside the workspace. Here the three equal spheres of eq. (6) are intersected directly:
    /// p lies on the normal through the circumcentre m of the triangle c_1 c_2 c_3, at height
    /// h = sqrt(l_r^2 - |m - c_3|^2). This is conditioned by the triangle's shape only; for any
    /// angles in (-pi/2, pi/2) the knees are 120 deg apart around x_t, so it never degenerates.
    ///
    /// Angles outside the joint limits are accepted (a measured angle may overshoot a limit);
    /// non-finite angles are an error.
    ///
    /// ```
    /// use nalgebra::Vector3;
    /// use tac_kinematics::TacGeometry;
    /// let g = TacGeometry::<f64>::table4();
    /// let p = g.fpk(&Vector3::zeros())?;
    /// assert!((p - Vector3::new(33f64.sqrt(), 0.0, 0.0)).norm() < 1e-14);
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn fpk(&self, alpha: &Vector3<T>) -> Result<Vector3<T>, KinematicsError> {
        if !(alpha.x.is_finite() && alpha.y.is_finite() && alpha.z.is_finite()) {
            return Err(KinematicsError::NonFinite { field: "alpha" });
        }
        // eq. (4).
        let c1 = self.c_i_t(0, alpha.x);
        let c2 = self.c_i_t(1, alpha.y);
        let c3 = self.c_i_t(2, alpha.z);
        let u = c1 - c3;
        let v = c2 - c3;
        let w = u.cross(&v);
        let w2 = w.norm_squared();
        let scale2 = self.l_a() * self.l_a() + self.l_k() * self.l_k();
        if w2 <= T::default_epsilon() * scale2 * scale2 {
            return Err(KinematicsError::CollinearKnees);
        }
        // Circumcentre of the triangle, relative to c_3.
        let m = (v * u.norm_squared() - u * v.norm_squared()).cross(&w) * (T::one() / (w2 + w2));
        let h2 = self.l_r() * self.l_r() - m.norm_squared();
        if h2 < T::zero() {
            return Err(KinematicsError::SpheresDoNotMeet {
                deficit: to_f64(h2),
            });
        }
        let n = w / w2.sqrt();
        let h = if n.x >= T::zero() {
            h2.sqrt()
        } else {
            -h2.sqrt()
        };
        Ok(c3 + m + n * h)
    }
}
