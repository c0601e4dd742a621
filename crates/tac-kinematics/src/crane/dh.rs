//! A serial chain in Denavit-Hartenberg form (paper eqs. 38-41) and its geometric Jacobian
//! (eqs. 45-48), with the number of links N and of joint variables M fixed at compile time.

use super::error::CraneError;
use crate::scalar::{Real, to_f64};
use crate::transform::Transform;
use nalgebra::{SMatrix, SVector, Vector3};

/// What a link's joint variable moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// theta_j = theta + q (rotation about z_{j-1}).
    Revolute,
    /// d_j = d + q (translation along z_{j-1}).
    Prismatic,
    /// No joint variable (the paper's link 1, from the vessel origin to the crane base).
    Fixed,
}

/// Limits of one joint variable, rad (revolute) or m (prismatic); infinite bounds mean none.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits<T: Real = f64> {
    /// Lower limit.
    pub min: T,
    /// Upper limit.
    pub max: T,
}

impl<T: Real> JointLimits<T> {
    /// No limits (-inf .. inf).
    pub fn none() -> Self {
        let inf = T::one() / T::zero();
        Self {
            min: -inf,
            max: inf,
        }
    }
}

/// One row of a DH table (eq. 38): A_j = Rot_z(theta_j) Trans_z(d_j) Trans_x(a_j) Rot_x(alpha_j).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DhLink<T: Real = f64> {
    /// Link length a_j, m.
    pub a: T,
    /// Link twist alpha_j, rad.
    pub alpha: T,
    /// Link offset d_j, m (the constant part for a prismatic joint).
    pub d: T,
    /// Joint angle theta_j, rad (the constant part for a revolute joint).
    pub theta: T,
    /// What the joint variable moves.
    pub kind: JointKind,
    /// Limits of the joint variable (ignored for a fixed link).
    pub limits: JointLimits<T>,
}

impl<T: Real> DhLink<T> {
    /// A revolute link without limits.
    pub fn revolute(a: T, alpha: T, d: T, theta: T) -> Self {
        Self {
            a,
            alpha,
            d,
            theta,
            kind: JointKind::Revolute,
            limits: JointLimits::none(),
        }
    }

    /// A prismatic link without limits.
    pub fn prismatic(a: T, alpha: T, d: T, theta: T) -> Self {
        Self {
            a,
            alpha,
            d,
            theta,
            kind: JointKind::Prismatic,
            limits: JointLimits::none(),
        }
    }

    /// A fixed link.
    pub fn fixed(a: T, alpha: T, d: T, theta: T) -> Self {
        Self {
            a,
            alpha,
            d,
            theta,
            kind: JointKind::Fixed,
            limits: JointLimits::none(),
        }
    }

    /// The same link with joint limits.
    pub fn with_limits(mut self, min: T, max: T) -> Self {
        self.limits = JointLimits { min, max };
        self
    }

    /// A_j (eq. 38) for joint variable `q` (ignored for a fixed link).
    #[inline]
    pub fn transform(&self, q: T) -> Transform<T> {
        self.transform_with_twist(q, self.alpha.sin_cos_fast())
    }

    /// A_j with sin and cos of the constant twist alpha_j given.
    #[inline]
    fn transform_with_twist(&self, q: T, (sa, ca): (T, T)) -> Transform<T> {
        let (theta, d) = match self.kind {
            JointKind::Revolute => (self.theta + q, self.d),
            JointKind::Prismatic => (self.theta, self.d + q),
            JointKind::Fixed => (self.theta, self.d),
        };
        let (st, ct) = theta.sin_cos_fast();
        let o = T::zero();
        Transform {
            r: nalgebra::Matrix3::new(ct, -st * ca, st * sa, st, ct * ca, -ct * sa, o, sa, ca),
            o: Vector3::new(self.a * ct, self.a * st, d),
        }
    }

    fn is_movable(&self) -> bool {
        self.kind != JointKind::Fixed
    }
}

/// A validated serial chain of `N` DH links with `M` joint variables (revolute or prismatic
/// links, in order; fixed links take none). Frame 0 is the chain's base, frame N its end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DhChain<T: Real, const N: usize, const M: usize> {
    links: [DhLink<T>; N],
    /// Per link: (sin, cos) of the twist, and A_j itself for a fixed link; computed once.
    cache: [(T, T, Option<Transform<T>>); N],
    /// The movable links' limits in joint order (what `check_limits` compares with).
    limits: [JointLimits<T>; M],
}

impl<T: Real, const N: usize, const M: usize> DhChain<T, N, M> {
    /// Checks that every parameter is finite, every limit pair ordered, and that exactly `M`
    /// links are movable.
    pub fn new(links: [DhLink<T>; N]) -> Result<Self, CraneError> {
        let mut found = 0;
        for (j, l) in links.iter().enumerate() {
            let link = j + 1;
            for (field, v) in [
                ("a", l.a),
                ("alpha", l.alpha),
                ("d", l.d),
                ("theta", l.theta),
            ] {
                if !v.is_finite() {
                    return Err(CraneError::NonFinite { field, link });
                }
            }
            if l.is_movable() {
                found += 1;
                if !(l.limits.min < l.limits.max) {
                    return Err(CraneError::InvalidLimits {
                        link,
                        min: to_f64(l.limits.min),
                        max: to_f64(l.limits.max),
                    });
                }
            }
        }
        if found != M {
            return Err(CraneError::JointCount { expected: M, found });
        }
        Ok(Self::from_links_unchecked(links))
    }

    /// A chain whose validity the caller guarantees (presets, with a test calling `new`).
    pub(crate) fn from_links_unchecked(links: [DhLink<T>; N]) -> Self {
        let cache = links.map(|l| {
            let (sa, ca) = l.alpha.sin_cos_fast();
            let fixed = (!l.is_movable()).then(|| l.transform(T::zero()));
            (sa, ca, fixed)
        });
        let mut limits = [JointLimits::none(); M];
        let movable = links.iter().filter(|l| l.is_movable());
        for (slot, l) in limits.iter_mut().zip(movable) {
            *slot = l.limits;
        }
        Self {
            links,
            cache,
            limits,
        }
    }

    /// The DH table.
    pub fn links(&self) -> &[DhLink<T>; N] {
        &self.links
    }

    /// (sin, cos) of link `j`'s twist (0-based), computed once.
    pub(crate) fn twist(&self, j: usize) -> (T, T) {
        self.cache
            .get(j)
            .map_or((T::zero(), T::one()), |c| (c.0, c.1))
    }

    /// A_j of link `j` (0-based) if it is fixed, computed once.
    pub(crate) fn fixed(&self, j: usize) -> Option<Transform<T>> {
        self.cache.get(j).and_then(|c| c.2)
    }

    /// A_1 .. A_N (eq. 38) at joint values `q`: all trigonometry first, so that the
    /// independent sin_cos calls can overlap.
    #[inline(always)]
    fn link_transforms(&self, q: &SVector<T, M>) -> Result<[Transform<T>; N], CraneError> {
        check_finite(q)?;
        let mut qs = q.iter().copied();
        let mut out = [Transform::identity(); N];
        for ((a_j, link), (sa, ca, fixed)) in out.iter_mut().zip(&self.links).zip(&self.cache) {
            *a_j = match fixed {
                Some(t) => *t,
                None => link.transform_with_twist(qs.next().unwrap_or(T::zero()), (*sa, *ca)),
            };
        }
        Ok(out)
    }

    /// T_j^0 for j = 1..N (eqs. 39-41): entry j-1 is the pose of frame j in the base frame.
    #[inline]
    pub fn frames(&self, q: &SVector<T, M>) -> Result<[Transform<T>; N], CraneError> {
        let mut frames = self.link_transforms(q)?;
        let mut acc: Option<Transform<T>> = None;
        for frame in frames.iter_mut() {
            if let Some(prev) = acc {
                *frame = prev.then(frame);
            }
            acc = Some(*frame);
        }
        Ok(frames)
    }

    /// T_N^0 = A_1 ... A_N, the end frame in the base frame (eq. 41).
    #[inline]
    pub fn forward(&self, q: &SVector<T, M>) -> Result<Transform<T>, CraneError> {
        let a = self.link_transforms(q)?;
        let mut it = a.iter();
        let first = it.next().copied().unwrap_or_else(Transform::identity);
        Ok(it.fold(first, |acc, a_j| acc.then(a_j)))
    }

    /// The geometric Jacobian J_beta (eqs. 45-48), 6 x M, in the base frame: rows 0-2 give the
    /// end origin's velocity v (m/s), rows 3-5 the end frame's angular velocity omega (rad/s),
    /// for joint rates q_dot. Column k belongs to the k-th movable link j, whose axis is
    /// z_{j-1}: revolute [z_{j-1} x (o_N - o_{j-1}); z_{j-1}] (eq. 47), prismatic [z_{j-1}; 0].
    /// Fixed links have no column (the paper skips its link 1 this way, eq. 48).
    pub fn jacobian(&self, q: &SVector<T, M>) -> Result<SMatrix<T, 6, M>, CraneError> {
        Ok(self.forward_and_jacobian(q)?.1)
    }

    /// T_N^0 and J_beta from one pass over the frames.
    pub fn forward_and_jacobian(
        &self,
        q: &SVector<T, M>,
    ) -> Result<(Transform<T>, SMatrix<T, 6, M>), CraneError> {
        let frames = self.frames(q)?;
        let end = frames.last().copied().unwrap_or_else(Transform::identity);
        let mut jac = SMatrix::<T, 6, M>::zeros();
        let mut prev = Transform::identity();
        let mut columns = jac.column_iter_mut();
        for (link, frame) in self.links.iter().zip(frames.iter()) {
            if link.is_movable()
                && let Some(mut col) = columns.next()
            {
                let z = prev.r.column(2).into_owned();
                let (v, w) = match link.kind {
                    JointKind::Prismatic => (z, Vector3::zeros()),
                    _ => (z.cross(&(end.o - prev.o)), z),
                };
                col.fixed_rows_mut::<3>(0).copy_from(&v);
                col.fixed_rows_mut::<3>(3).copy_from(&w);
            }
            prev = *frame;
        }
        Ok((end, jac))
    }

    /// Checks every joint variable against its limits.
    pub fn check_limits(&self, q: &SVector<T, M>) -> Result<(), CraneError> {
        // Every joint in one flag, without a branch (the controller asks this every tick);
        // only a failure walks the links to name the first bad joint.
        let inside = q.iter().zip(&self.limits).fold(true, |ok, (&v, l)| {
            ok & v.is_finite() & !(v < l.min) & !(v > l.max)
        });
        if inside {
            return Ok(());
        }
        check_finite(q)?;
        for (joint, (limits, &v)) in self.limits.iter().zip(q.iter()).enumerate() {
            let bound = if v < limits.min {
                limits.min
            } else if v > limits.max {
                limits.max
            } else {
                continue;
            };
            return Err(CraneError::OutsideJointLimits {
                joint,
                value: to_f64(v),
                bound: to_f64(bound),
            });
        }
        Ok(())
    }
}

pub(crate) fn check_finite<T: Real, const M: usize>(q: &SVector<T, M>) -> Result<(), CraneError> {
    if q.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(CraneError::NonFinite {
            field: "q",
            link: 0,
        })
    }
}
