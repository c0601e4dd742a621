//! Inverse position kinematics (paper section 3, eqs. 7-16, corrected per ERRATA items 1, 2, 4).

use crate::error::{Arm, KinematicsError, Limit};
use crate::geometry::TacGeometry;
use crate::scalar::{Real, c, to_f64};
use nalgebra::Vector3;

/// Which of the two solutions of eq. (15) an arm takes.
///
/// Defined by the sign of s_i . d_i (eq. 30), which is continuous along any path that avoids
/// the arm's serial singularity: `KneeOut` has s_i . d_i > 0 (the knee lies on the outer side of
/// the line from the arm's circle of indented knees to the TCP), `KneeIn` has s_i . d_i < 0.
/// The TAC runs knees out (paper section 3); the other 7 of the 8 configurations are for analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Branch {
    /// Knee pointing outwards (the paper's choice).
    #[default]
    KneeOut,
    /// Knee pointing inwards.
    KneeIn,
}

impl<T: Real> TacGeometry<T> {
    /// Joint angles alpha = IPK(p_c^t) (eq. 16), knees out, inside the joint limits, for a TCP
    /// in the TAC's assembly mode (above the plane of the indented knees, the FPK's solution).
    ///
    /// `p_c_t` is the TCP in {t}, m; the result is (alpha_1, alpha_2, alpha_3) in rad.
    /// Fixed work: three closed-form arm solutions, no iteration, no allocation.
    /// This is the exact reachability test: `ipk(p).is_ok()` if and only if the TAC can put its
    /// TCP at p.
    ///
    /// ```
    /// use nalgebra::Vector3;
    /// use tac_kinematics::TacGeometry;
    /// let g = TacGeometry::<f64>::table4();
    /// // With alpha = 0 the indented knees sit 4 m from the axis: x = sqrt(7^2 - 4^2).
    /// let alpha = g.ipk(&Vector3::new(33f64.sqrt(), 0.0, 0.0))?;
    /// assert!(alpha.amax() < 1e-12);
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn ipk(&self, p_c_t: &Vector3<T>) -> Result<Vector3<T>, KinematicsError> {
        self.ipk_with(p_c_t, [Branch::KneeOut; 3])
    }

    /// [`Self::ipk`] with each angle's sine and cosine, which the half-angle tangents give
    /// without a trigonometric call (see [`IpkSolution`]): what the velocity kinematics of the
    /// same pose need ([`Self::velocity_factors_of`]).
    pub fn ipk_solution(&self, p_c_t: &Vector3<T>) -> Result<IpkSolution<T>, KinematicsError> {
        self.ipk_solution_with(p_c_t, [Branch::KneeOut; 3])
    }

    /// IPK with a chosen branch per arm (any of the 8 configurations), inside the joint limits,
    /// in the TAC's assembly mode.
    ///
    /// An angle within `16 eps pi` of a limit is accepted (round-off at the limit itself).
    pub fn ipk_with(
        &self,
        p_c_t: &Vector3<T>,
        branches: [Branch; 3],
    ) -> Result<Vector3<T>, KinematicsError> {
        match self.fast_path(p_c_t, branches) {
            Some((_, alpha)) => Ok(alpha),
            None => self.ipk_careful(p_c_t, branches).map(|s| s.alpha),
        }
    }

    /// [`Self::ipk_with`] with the sines and cosines of the angles.
    #[inline]
    pub fn ipk_solution_with(
        &self,
        p_c_t: &Vector3<T>,
        branches: [Branch; 3],
    ) -> Result<IpkSolution<T>, KinematicsError> {
        match self.fast_path(p_c_t, branches) {
            Some((q, alpha)) => Ok(solution(q, alpha)),
            None => self.ipk_careful(p_c_t, branches),
        }
    }

    /// The three arms and every check of the careful path below, folded into one flag without
    /// a branch: the quotients and angles when the point passes them all, else `None` (the
    /// careful path then finds the first failure and names it). The arithmetic is the careful
    /// path's, so an accepted point gets the same angles from both.
    #[inline(always)]
    fn fast_path(&self, p_c_t: &Vector3<T>, branches: [Branch; 3]) -> Option<Solved<T>> {
        let (x, y, z) = (p_c_t.x, p_c_t.y, p_c_t.z);
        let mut ok = x.is_finite() & y.is_finite() & z.is_finite();
        let mut q = [(T::zero(), T::zero()); 3];
        for (i, (qi, b)) in q.iter_mut().zip(branches).enumerate() {
            let (num, den, arm_ok) = self.quotient_unchecked(i, x, y, z, b);
            *qi = (num, den);
            ok &= arm_ok;
        }
        let alpha = Vector3::new(
            half_angle_to_alpha(q[0]),
            half_angle_to_alpha(q[1]),
            half_angle_to_alpha(q[2]),
        );
        let (lo, hi) = self.accepted_angles();
        for a in [alpha.x, alpha.y, alpha.z] {
            ok &= !(a < lo) & !(a > hi);
        }
        (ok & self.assembled(p_c_t, q)).then_some((q, alpha))
    }

    /// The IPK with each check in turn, returning the first that fails.
    #[cold]
    #[inline(never)]
    fn ipk_careful(
        &self,
        p_c_t: &Vector3<T>,
        branches: [Branch; 3],
    ) -> Result<IpkSolution<T>, KinematicsError> {
        let (q, alpha) = self.solve_limited(p_c_t, branches)?;
        if self.assembled(p_c_t, q) {
            Ok(solution(q, alpha))
        } else {
            Err(KinematicsError::LowerAssembly)
        }
    }

    /// Whether the quotients `q` put the TCP `p_c_t` in the TAC's assembly mode (not the
    /// mirror one).
    #[inline(always)]
    fn assembled(&self, p_c_t: &Vector3<T>, q: [(T, T); 3]) -> bool {
        // Assembly mode. Three spheres meet in two points: the TAC's (above the plane of c_i,
        // x_c > x_i, paper section 4) and its mirror image, which eq. (16) alone does not
        // exclude (regression test `mirror_assembly_is_rejected_for_other_geometries`). The
        // TAC's point has det[s_1 s_2 s_3] = (p - c_3) . w of the sign of w_x, with
        // w = (c_1 - c_3) x (c_2 - c_3), as the FPK chooses it. Both signs are taken without
        // division, in homogeneous coordinates: with tan(alpha_i / 2) = num / den and
        // W = num^2 + den^2 > 0, W c_i = X_i is polynomial, det(X_i - W_i p) = -W_1 W_2 W_3 det A
        // and det[Y_i Z_i W_i] = W_1 W_2 W_3 w_x.
        let hom = |i: usize, (num, den): (T, T)| {
            let w = num * num + den * den;
            let (co, si) = self.arm_cs(i);
            let rho = self.a() * w - self.l_a() * (den * den - num * num);
            (
                Vector3::new(c::<T>(2.0) * self.l_a() * num * den, co * rho, si * rho),
                w,
            )
        };
        let ((x1, w1), (x2, w2), (x3, w3)) = (hom(0, q[0]), hom(1, q[1]), hom(2, q[2]));
        let det = |a: Vector3<T>, b: Vector3<T>, c: Vector3<T>| a.dot(&b.cross(&c));
        let d = det(x1 - p_c_t * w1, x2 - p_c_t * w2, x3 - p_c_t * w3);
        let e = det(
            Vector3::new(x1.y, x1.z, w1),
            Vector3::new(x2.y, x2.z, w2),
            Vector3::new(x3.y, x3.z, w3),
        );
        // `!(>)`: a NaN product (never from accepted quotients) is not a rejection.
        !(d * e > T::zero())
    }

    /// The paper's criterion (section 6) alone: a real knee-out IPK inside the joint limits,
    /// without the assembly-mode check of [`Self::ipk`]. It also accepts points of the mirror
    /// assembly, below the knees, which the TAC cannot reach; kept to reproduce the paper's
    /// workspace method.
    pub fn ipk_paper_criterion(&self, p_c_t: &Vector3<T>) -> Result<Vector3<T>, KinematicsError> {
        self.solve_limited(p_c_t, [Branch::KneeOut; 3])
            .map(|(_, alpha)| alpha)
    }

    /// The three half-angle quotients and angles, inside the joint limits.
    #[inline(always)]
    fn solve_limited(
        &self,
        p_c_t: &Vector3<T>,
        [b1, b2, b3]: [Branch; 3],
    ) -> Result<Solved<T>, KinematicsError> {
        // The three quotients first, the three (independent) arctangents next, the checks last:
        // keeps the slow transcendental calls free to overlap.
        let q1 = self.half_angle_quotient(Arm::One, p_c_t, b1);
        let q2 = self.half_angle_quotient(Arm::Two, p_c_t, b2);
        let q3 = self.half_angle_quotient(Arm::Three, p_c_t, b3);
        let (q1, q2, q3) = (q1?, q2?, q3?);
        let alpha = Vector3::new(
            half_angle_to_alpha(q1),
            half_angle_to_alpha(q2),
            half_angle_to_alpha(q3),
        );
        let (lo, hi) = self.accepted_angles();
        for (arm, a) in [
            (Arm::One, alpha.x),
            (Arm::Two, alpha.y),
            (Arm::Three, alpha.z),
        ] {
            if a < lo {
                return Err(self.limit_error(arm, a, Limit::Min));
            }
            if a > hi {
                return Err(self.limit_error(arm, a, Limit::Max));
            }
        }
        Ok(([q1, q2, q3], alpha))
    }

    /// The joint limits widened by `16 eps pi` (round-off at the limit itself is accepted).
    #[inline(always)]
    fn accepted_angles(&self) -> (T, T) {
        let tol = T::default_epsilon() * c(16.0) * T::pi();
        (self.alpha_min() - tol, self.alpha_max() + tol)
    }

    /// The angle of one arm that closes its loop (eq. 6) with the TCP at `p_c_t`, in (-pi, pi],
    /// ignoring the joint limits.
    ///
    /// Solves e cos a + f sin a + g = 0 (eq. 11) with, per ERRATA item 2, p^{t_i} = [x, y_i, z_i]:
    /// e = 2 l_a (y_i - a), f = -2 l_a x, g = x^2 + (y_i - a)^2 + z_i^2 + l_a^2 - l_r^2.
    /// Departure from eq. (15): the tangent half-angle root is evaluated as
    /// alpha = 2 atan2(num, den), choosing between the two algebraically equal forms
    /// (-f + sigma sqrt(D)) / (g - e) and (g + e) / (-f - sigma sqrt(D)) the longer vector
    /// (num, den). This needs no division, so g - e -> 0 (ERRATA item 4, alpha -> pi) is exact.
    /// At a root, dF/dalpha = sigma sqrt(D) = -2 s_i . d_i, so knee out is sigma = -1.
    pub fn solve_arm(
        &self,
        arm: Arm,
        p_c_t: &Vector3<T>,
        branch: Branch,
    ) -> Result<T, KinematicsError> {
        self.half_angle_quotient(arm, p_c_t, branch)
            .map(half_angle_to_alpha)
    }

    /// tan(alpha_i / 2) = num / den for one arm (see [`Self::solve_arm`]).
    #[inline(always)]
    fn half_angle_quotient(
        &self,
        arm: Arm,
        p_c_t: &Vector3<T>,
        branch: Branch,
    ) -> Result<(T, T), KinematicsError> {
        let (x, y, z) = (p_c_t.x, p_c_t.y, p_c_t.z);
        if !(x.is_finite() && y.is_finite() && z.is_finite()) {
            return Err(KinematicsError::NonFinite { field: "p_c_t" });
        }
        let (num, den, ok) = self.quotient_unchecked(arm.index(), x, y, z, branch);
        if ok {
            return Ok((num, den));
        }
        let (_, _, g, r2) = self.coefficients(arm.index(), x, y, z);
        let disc = r2 - g * g;
        let scale = self.l_a() * self.l_r();
        if r2 <= T::default_epsilon() * scale * scale {
            return Err(KinematicsError::DegenerateArm { arm });
        }
        let d = if disc.is_finite() {
            to_f64(disc)
        } else {
            f64::NEG_INFINITY
        };
        Err(KinematicsError::NoRealSolution {
            arm,
            discriminant: d,
        })
    }

    /// e, f, g of eq. (12) as corrected in ERRATA item 2, and e^2 + f^2.
    #[inline(always)]
    fn coefficients(&self, i: usize, x: T, y: T, z: T) -> (T, T, T, T) {
        let (co, si) = self.arm_cs(i);
        // p^{t_i} = (R_{t_i}^t)^T p^t (eq. 2).
        let y_i = co * y + si * z;
        let z_i = -si * y + co * z;
        let dy = y_i - self.a();
        let two_la = c::<T>(2.0) * self.l_a();
        // eq. (12) as corrected in ERRATA item 2.
        let e = two_la * dy;
        let f = -two_la * x;
        let g = x * x + dy * dy + z_i * z_i + self.l_a() * self.l_a() - self.l_r() * self.l_r();
        (e, f, g, e * e + f * f)
    }

    /// The quotient (num, den) of one arm at a finite point and whether it exists: the arm is
    /// not degenerate (e, f not both zero) and the discriminant is real.
    #[inline(always)]
    fn quotient_unchecked(&self, i: usize, x: T, y: T, z: T, branch: Branch) -> (T, T, bool) {
        let (e, f, g, r2) = self.coefficients(i, x, y, z);
        let scale = self.l_a() * self.l_r();
        // Discriminant of eq. (14)/(15). The test is false for NaN too: a point so far away
        // that g^2 overflows gives inf - inf (regression test `non_finite_inputs_are_typed_errors`).
        let disc = r2 - g * g;
        let ok = (r2 > T::default_epsilon() * scale * scale) & (disc >= T::zero());
        // NaN when the discriminant is negative: such a quotient is flagged and not used.
        let root = disc.sqrt();
        let sigma = match branch {
            Branch::KneeOut => -root,
            Branch::KneeIn => root,
        };
        // The two forms are parallel vectors (num, den): (-f + sigma)(-f - sigma) = f^2 - D =
        // (g - e)(g + e). Take the one whose (f, sigma) entry has no cancellation (-f and sigma
        // of one sign); that one can only be short when f and sigma both vanish, a double root
        // with f = 0, where it is (0, 0) and the other form is exact (regression test
        // `tangent_root_with_f_zero`). The first test is data-independent in the workspace, so
        // its branch predicts well.
        let (n1, d1) = (-f + sigma, g - e);
        let (n2, d2) = (g + e, -f - sigma);
        let first = (-f >= T::zero()) == (sigma >= T::zero());
        let (na, da, nb, db) = if first {
            (n1, d1, n2, d2)
        } else {
            (n2, d2, n1, d1)
        };
        let tiny = T::default_epsilon() * scale;
        let (num, den) = if na.abs() + da.abs() > tiny {
            (na, da)
        } else {
            (nb, db)
        };
        (num, den, ok)
    }

    fn limit_error(&self, arm: Arm, alpha: T, limit: Limit) -> KinematicsError {
        let bound = match limit {
            Limit::Min => self.alpha_min(),
            Limit::Max => self.alpha_max(),
        };
        KinematicsError::OutsideJointLimits {
            arm,
            alpha: to_f64(alpha),
            limit,
            bound: to_f64(bound),
        }
    }
}

/// Joint angles from IPK with their sines and cosines.
///
/// The sines and cosines come from the half-angle tangents t = tan(alpha_i / 2) that eq. (15)
/// solves for (sin = 2t / (1 + t^2), cos = (1 - t^2) / (1 + t^2), in the quotient form), not
/// from sin_cos(alpha): within a few ulps of it, and three trigonometric calls fewer for the
/// Jacobian of the same pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IpkSolution<T: Real = f64> {
    /// alpha_i, rad.
    pub alpha: Vector3<T>,
    /// sin alpha_i.
    pub sin: Vector3<T>,
    /// cos alpha_i.
    pub cos: Vector3<T>,
}

/// The half-angle quotients (num, den) of the three arms and the angles they give.
type Solved<T> = ([(T, T); 3], Vector3<T>);

/// alpha = 2 atan(num / den) in (-pi, pi] (eq. 13 inverted).
#[inline(always)]
fn half_angle_to_alpha<T: Real>((num, den): (T, T)) -> T {
    // Where |alpha| <= pi/2 (all of Table 4's workspace) num/den lies in [-1, 1] and atan is
    // enough; it is cheaper than atan2 in both libm and glibc.
    if den > T::zero() && num.abs() <= den {
        c::<T>(2.0) * (num / den).atan()
    } else {
        wrap_pi(c::<T>(2.0) * num.atan2(den))
    }
}

/// The solution with the sines and cosines of its angles, from the half-angle quotients:
/// tan(a/2) = n/d gives sin a = 2 n d / W, cos a = (d^2 - n^2) / W with W = n^2 + d^2
/// (eq. 13's substitution).
#[inline(always)]
fn solution<T: Real>(q: [(T, T); 3], alpha: Vector3<T>) -> IpkSolution<T> {
    let sin_cos = |(num, den): (T, T)| {
        let inv = T::one() / (num * num + den * den);
        (c::<T>(2.0) * num * den * inv, (den * den - num * num) * inv)
    };
    let ((s1, c1), (s2, c2), (s3, c3)) = (sin_cos(q[0]), sin_cos(q[1]), sin_cos(q[2]));
    IpkSolution {
        alpha,
        sin: Vector3::new(s1, s2, s3),
        cos: Vector3::new(c1, c2, c3),
    }
}

/// Wraps an angle from (-2 pi, 2 pi] into (-pi, pi].
#[inline]
fn wrap_pi<T: Real>(a: T) -> T {
    if a > T::pi() {
        a - T::two_pi()
    } else if a <= -T::pi() {
        a + T::two_pi()
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        /// The branch-free fast path gives exactly what the careful path gives, errors
        /// included, over the search cube (eq. 33) and beyond it, for every branch choice.
        #[test]
        fn fast_path_equals_the_careful_path(
            x in -1.0..11.0f64, y in -7.0..7.0f64, z in -7.0..7.0f64, k in 0usize..8,
        ) {
            let g = TacGeometry::<f64>::table4();
            let b = |bit: usize| if k >> bit & 1 == 0 { Branch::KneeOut } else { Branch::KneeIn };
            let branches = [b(0), b(1), b(2)];
            let p = Vector3::new(x, y, z);
            prop_assert_eq!(g.ipk_solution_with(&p, branches), g.ipk_careful(&p, branches));
        }
    }

    #[test]
    fn fast_path_equals_the_careful_path_on_special_inputs() {
        let g = TacGeometry::<f64>::table4();
        let x_axis = |x: f64| Vector3::new(x, 0.0, 0.0);
        for p in [
            x_axis(f64::NAN),
            x_axis(f64::INFINITY),
            x_axis(1e300),
            x_axis(0.0),
            Vector3::new(0.0, g.a(), 0.0),
            x_axis(33f64.sqrt()),
        ] {
            let b = [Branch::KneeOut; 3];
            assert_eq!(g.ipk_solution_with(&p, b), g.ipk_careful(&p, b), "{p:?}");
        }
    }
}
