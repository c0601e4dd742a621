//! Rigid transforms T = [R o; 0 1] (paper eq. 40), kept as a rotation and a translation.

use crate::scalar::Real;
use nalgebra::{Matrix3, Matrix4, Vector3};

/// A rigid transform from a child frame to its parent: x_parent = r x_child + o.
///
/// T_j^i in the paper's notation (eq. 40) is the pose of frame j in frame i: `r` = R_j^i,
/// `o` = o_j^i.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform<T: Real = f64> {
    /// Rotation R_child^parent.
    pub r: Matrix3<T>,
    /// Origin of the child frame in the parent frame, m.
    pub o: Vector3<T>,
}

impl<T: Real> Transform<T> {
    /// The identity.
    pub fn identity() -> Self {
        Self {
            r: Matrix3::identity(),
            o: Vector3::zeros(),
        }
    }

    /// T_k^i = T_j^i T_k^j (`self` = T_j^i, `next` = T_k^j).
    #[inline(always)]
    pub fn then(&self, next: &Self) -> Self {
        Self {
            r: self.r * next.r,
            o: self.r * next.o + self.o,
        }
    }

    /// The inverse, T_i^j = (T_j^i)^-1 = [R^T, -R^T o].
    #[inline]
    pub fn inverse(&self) -> Self {
        let rt = self.r.transpose();
        Self {
            r: rt,
            o: -(rt * self.o),
        }
    }

    /// A point given in the child frame, expressed in the parent frame.
    #[inline]
    pub fn apply(&self, p_child: &Vector3<T>) -> Vector3<T> {
        self.r * p_child + self.o
    }

    /// The 4 x 4 homogeneous matrix of eq. (40).
    pub fn to_homogeneous(&self) -> Matrix4<T> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.r);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.o);
        m
    }
}

impl<T: Real> Default for Transform<T> {
    fn default() -> Self {
        Self::identity()
    }
}
