//! The paper's crane: a fixed base link and an elbow manipulator (Table 3, eqs. 42-44).

use super::dh::{DhChain, DhLink, JointKind, check_finite};
use super::error::CraneError;
use crate::scalar::{Real, c, to_f64};
use crate::transform::Transform;
use nalgebra::{Matrix3, SMatrix, Vector3};

/// Which of the two inverse-kinematics solutions (eq. 43's +-sqrt) to take, by geometry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Elbow {
    /// The elbow (jib root) lies above the line from the shoulder (boom root) to the wrist
    /// (jib tip), measured along the slewing axis.
    Up,
    /// The elbow lies below that line.
    Down,
}

/// The luffing and jib joints' common axis z_2 = z_3 and their origins o_2, o_3, in {b}.
struct Axes<T: Real> {
    z_2: Vector3<T>,
    o_2: Vector3<T>,
    o_3: Vector3<T>,
}

/// A slewing, luffing, knuckle-jib crane: link 1 fixed from the vessel origin {b} to the
/// crane base, then joints beta_0 (slew), beta_1 (boom luffing), beta_2 (jib), ending in the
/// TAC frame {t} at the jib tip (T_t^b = A_1 A_2 A_3 A_4, eq. 41).
///
/// DH table (Table 3, with its illegible entries resolved as ERRATA item 6 asks):
///
/// | link | a_j | alpha_j | d_j | theta_j |
/// |---|---|---|---|---|
/// | 1 (fixed) | L_sx | pi | -L_sz | 0 |
/// | 2 | 0 | **-pi/2** | L_0 | beta_0 |
/// | 3 | L_1 | 0 | 0 | beta_1 |
/// | 4 | L_2 | **pi** | 0 | beta_2 |
///
/// Interpretation. {b} is Fossen's body frame (x forward, y starboard, z down). Link 1 puts
/// the crane base L_sx forward (aft for L_sx < 0) and L_sz above the vessel origin, with z_1
/// up. As printed (alpha_2 = +pi/2) the luffing axis z_2 points aft, so eq. (60)'s negative
/// beta_1 lowers the boom and puts the jib tip 17 m below the vessel origin, under the
/// waterline. With alpha_2 = -pi/2 the luffing axis points forward and the eq. (60) pose is the
/// paper's Fig. 7: slewed to starboard, boom raised 45 deg, jib vertical, tip 29.2 m above the
/// origin and 13.6 m to starboard, x_t pointing straight up, so the TAC plates lie parallel
/// to the deck and the TCP home p_d^t = [x_d, 0, 0] is above the tip on the jib's line (which
/// is what section 8's L_2d = L_2 + x_d needs). Link 4's twist, printed as a lone "pi" with a
/// lost sign, only turns {t} about x_t; alpha_4 = pi (= -pi) gives y_t to port and z_t aft in
/// that pose. In this frame convention the eq. (60) pose is geometrically [`Elbow::Down`]; the
/// paper calls its branch "elbow-up" after the sign of beta_2 in Spong's convention.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElbowCrane<T: Real = f64> {
    chain: DhChain<T, 4, 3>,
    l_1: T,
    l_2: T,
    /// sign(z_1 . y_2): +1 if y_2 points up the slewing axis, -1 if down.
    up_sign: T,
}

impl<T: Real> ElbowCrane<T> {
    /// A crane with the geometry of Table 3 (as interpreted above): base offsets `l_sx`, `l_sz`
    /// (m, any finite sign), pedestal `l_0`, boom `l_1`, jib `l_2` (m, > 0). No joint limits
    /// (the paper gives none); add them through [`Self::with_chain`].
    pub fn new(l_sx: T, l_sz: T, l_0: T, l_1: T, l_2: T) -> Result<Self, CraneError> {
        for (field, v) in [
            ("l_sx", l_sx),
            ("l_sz", l_sz),
            ("l_0", l_0),
            ("l_1", l_1),
            ("l_2", l_2),
        ] {
            if !v.is_finite() {
                return Err(CraneError::NonFinite { field, link: 0 });
            }
        }
        for (field, v) in [("l_0", l_0), ("l_1", l_1), ("l_2", l_2)] {
            if v <= T::zero() {
                return Err(CraneError::NonPositive {
                    field,
                    value: to_f64(v),
                });
            }
        }
        let (o, pi, half_pi) = (T::zero(), T::pi(), T::frac_pi_2());
        let chain = DhChain::new([
            DhLink::fixed(l_sx, pi, -l_sz, o),
            DhLink::revolute(o, -half_pi, l_0, o),
            DhLink::revolute(l_1, o, o, o),
            DhLink::revolute(l_2, pi, o, o),
        ])?;
        Self::with_chain(chain)
    }

    /// Table 4: L_sx -20.70, L_sz 3.00, L_0 3.00, L_1 19.20, L_2 9.60 m.
    pub fn table4() -> Self {
        let (o, pi, half_pi) = (T::zero(), T::pi(), T::frac_pi_2());
        // The same table as `new` (the test `table4_matches_new` checks it).
        let chain = DhChain::from_links_unchecked([
            DhLink::fixed(c(-20.70), pi, c(-3.00), o),
            DhLink::revolute(o, -half_pi, c(3.00), o),
            DhLink::revolute(c(19.20), o, o, o),
            DhLink::revolute(c(9.60), pi, o, o),
        ]);
        Self {
            chain,
            l_1: c(19.20),
            l_2: c(9.60),
            up_sign: -T::one(),
        }
    }

    /// A crane from a validated chain of this structure (e.g. the preset's with limits added):
    /// link 1 fixed, link 2 the slew joint with a_2 = 0, links 3-4 boom and jib with d = 0.
    pub fn with_chain(chain: DhChain<T, 4, 3>) -> Result<Self, CraneError> {
        let [l1, l2, l3, l4] = *chain.links();
        let revolute = [l2.kind, l3.kind, l4.kind] == [JointKind::Revolute; 3];
        let planar = l2.a == T::zero()
            && l2.alpha.cos().abs() <= T::default_epsilon() * c(8.0)
            && l3.alpha == T::zero()
            && l3.d == T::zero()
            && l4.d == T::zero();
        if l1.kind != JointKind::Fixed || !revolute || !planar {
            return Err(CraneError::NotElbow);
        }
        for (field, v) in [("l_1", l3.a), ("l_2", l4.a)] {
            if v <= T::zero() {
                return Err(CraneError::NonPositive {
                    field,
                    value: to_f64(v),
                });
            }
        }
        let up_sign = if l2.alpha.sin() >= T::zero() {
            T::one()
        } else {
            -T::one()
        };
        Ok(Self {
            chain,
            l_1: l3.a,
            l_2: l4.a,
            up_sign,
        })
    }

    /// The DH chain.
    pub fn chain(&self) -> &DhChain<T, 4, 3> {
        &self.chain
    }

    /// The stationary pose of eq. (60): beta = (-pi/2, -pi/4, -pi/4) rad.
    pub fn eq60_pose() -> Vector3<T> {
        Vector3::new(-T::frac_pi_2(), -T::frac_pi_4(), -T::frac_pi_4())
    }

    /// T_t^b (eq. 41): the TAC frame {t} in the vessel frame {b}.
    pub fn forward(&self, beta: &Vector3<T>) -> Result<Transform<T>, CraneError> {
        Ok(self.closed_form(beta)?.0)
    }

    /// T_t^b and J_beta together.
    pub fn forward_and_jacobian(
        &self,
        beta: &Vector3<T>,
    ) -> Result<(Transform<T>, SMatrix<T, 6, 3>), CraneError> {
        let (t, Axes { z_2, o_2, o_3 }) = self.closed_form(beta)?;
        // eqs. (45)-(48): joint j turns about z_{j-1} through o_{j-1}; z_1 is the fixed link's
        // z, z_2 = z_3 (the boom and jib axes are parallel).
        let a_1 = self.base();
        let (o_1, z_1) = (a_1.o, a_1.r.column(2).into_owned());
        let mut jac = SMatrix::<T, 6, 3>::zeros();
        for (k, (z, o)) in [(z_1, o_1), (z_2, o_2), (z_2, o_3)].into_iter().enumerate() {
            jac.fixed_view_mut::<3, 1>(0, k)
                .copy_from(&z.cross(&(t.o - o)));
            jac.fixed_view_mut::<3, 1>(3, k).copy_from(&z);
        }
        Ok((t, jac))
    }

    /// J_beta (eqs. 45-48) in {b}: [v_t^b; omega_t^b] = J_beta beta_dot.
    pub fn jacobian(&self, beta: &Vector3<T>) -> Result<SMatrix<T, 6, 3>, CraneError> {
        Ok(self.forward_and_jacobian(beta)?.1)
    }

    /// A_1, the fixed link (the chain computed it once; `with_chain` checked it is fixed).
    fn base(&self) -> Transform<T> {
        self.chain.fixed(0).unwrap_or_else(Transform::identity)
    }

    /// eq. (41) in closed form: T_t^b = A_1 A_2(beta_0) A_3(beta_1) A_4(beta_2) with A_1 and
    /// the twists precomputed by the chain and the planar boom-jib pair summed as angles (theta_3 + theta_4),
    /// so that three sin_cos and two 3 x 3 products make the pose; with the joint axes the
    /// Jacobian needs. Equal to the generic DH chain's product to rounding (test
    /// `closed_form_matches_the_dh_chain`).
    fn closed_form(&self, beta: &Vector3<T>) -> Result<(Transform<T>, Axes<T>), CraneError> {
        check_finite(beta)?;
        let [_, link2, link3, link4] = *self.chain.links();
        let (s2, c2) = (link2.theta + beta.x).sin_cos_fast();
        let theta_3 = link3.theta + beta.y;
        let (s3, c3) = theta_3.sin_cos_fast();
        let (s34, c34) = (theta_3 + link4.theta + beta.z).sin_cos_fast();
        let ((sa2, ca2), (sa4, ca4)) = (self.chain.twist(1), self.chain.twist(3));
        let o = T::zero();
        // A_2 (a_2 = 0) and the boom-jib pair A_3 A_4 (alpha_3 = 0, d_3 = d_4 = 0).
        let r_2 = Matrix3::new(
            c2,
            -s2 * ca2,
            s2 * sa2,
            s2,
            c2 * ca2,
            -c2 * sa2,
            o,
            sa2,
            ca2,
        );
        let r_34 = Matrix3::new(
            c34,
            -s34 * ca4,
            s34 * sa4,
            s34,
            c34 * ca4,
            -c34 * sa4,
            o,
            sa4,
            ca4,
        );
        let elbow = Vector3::new(self.l_1 * c3, self.l_1 * s3, o);
        let tip = elbow + Vector3::new(self.l_2 * c34, self.l_2 * s34, o);
        let a_1 = self.base();
        let m = a_1.r * r_2;
        let o_2 = a_1.o + a_1.r.column(2) * link2.d;
        let t = Transform {
            r: m * r_34,
            o: o_2 + m * tip,
        };
        let axes = Axes {
            z_2: m.column(2).into_owned(),
            o_2,
            o_3: o_2 + m * elbow,
        };
        Ok((t, axes))
    }

    /// Joint angles that put the jib tip o_t at `o_t_b` (m, in {b}), eqs. (42)-(44).
    ///
    /// Departures from the printed equations: atan2 throughout (ERRATA item 7), and the
    /// planar problem is solved in frame 2 of the chain itself, so the signs follow from the DH
    /// table instead of being written for one convention. beta_0 = atan2(y_1, x_1) turns the
    /// boom plane towards the target (the solutions with the boom reaching back over the slewing
    /// axis are not returned). Checks the chain's joint limits.
    pub fn inverse(&self, o_t_b: &Vector3<T>, elbow: Elbow) -> Result<Vector3<T>, CraneError> {
        self.solve(o_t_b, self.l_2, elbow)
    }

    /// Section 8: joint angles that put the TCP home p_d^t = [x_d, 0, 0] at `p_d_b` (m, in
    /// {b}), by the inverse kinematics with L_2d = L_2 + x_d.
    pub fn inverse_tcp(
        &self,
        p_d_b: &Vector3<T>,
        x_d: T,
        elbow: Elbow,
    ) -> Result<Vector3<T>, CraneError> {
        if !x_d.is_finite() {
            return Err(CraneError::NonFinite {
                field: "x_d",
                link: 0,
            });
        }
        if self.l_2 + x_d <= T::zero() {
            return Err(CraneError::NonPositive {
                field: "l_2 + x_d",
                value: to_f64(self.l_2 + x_d),
            });
        }
        self.solve(p_d_b, self.l_2 + x_d, elbow)
    }

    fn solve(&self, target_b: &Vector3<T>, l_2: T, elbow: Elbow) -> Result<Vector3<T>, CraneError> {
        if !(target_b.x.is_finite() && target_b.y.is_finite() && target_b.z.is_finite()) {
            return Err(CraneError::NonFinite {
                field: "target",
                link: 0,
            });
        }
        let [link1, link2, link3, link4] = *self.chain.links();
        // eq. (42): the target in the crane-base frame {1}.
        let p_1 = link1.transform(T::zero()).inverse().apply(target_b);
        let radial = (p_1.x * p_1.x + p_1.y * p_1.y).sqrt();
        if radial <= T::default_epsilon() * (self.l_1 + l_2) {
            return Err(CraneError::OnSlewAxis);
        }
        // eq. (43), beta_0.
        let beta_0 = p_1.y.atan2(p_1.x) - link2.theta;
        // The target in frame 2, whose x-y plane holds boom and jib.
        let p_2 = link2.transform(beta_0).inverse().apply(&p_1);
        let (x, y) = (p_2.x, p_2.y);
        let r2 = x * x + y * y;
        // eq. (44).
        let delta = (r2 - self.l_1 * self.l_1 - l_2 * l_2) / (c::<T>(2.0) * self.l_1 * l_2);
        if !(delta.abs() <= T::one()) {
            return Err(CraneError::Unreachable {
                distance: to_f64(r2.sqrt()),
                min: to_f64((self.l_1 - l_2).abs()),
                max: to_f64(self.l_1 + l_2),
            });
        }
        // Elbow up is a jib bent away from "up": beta_2 of sign -up_sign.
        let sigma = match elbow {
            Elbow::Up => -self.up_sign,
            Elbow::Down => self.up_sign,
        };
        // Geometric angles of boom (from x_2) and jib (from the boom), then minus the offsets.
        let jib = (sigma * (T::one() - delta * delta).sqrt()).atan2(delta);
        let (s2, c2) = jib.sin_cos_fast();
        let boom = y.atan2(x) - (l_2 * s2).atan2(self.l_1 + l_2 * c2);
        let beta = Vector3::new(
            wrap(beta_0),
            wrap(boom - link3.theta),
            wrap(jib - link4.theta),
        );
        self.chain.check_limits(&beta)?;
        Ok(beta)
    }
}

/// Wraps into (-pi, pi].
///
/// By rounding, not `%`: float `%` becomes a call to compiler_builtins' `fmod`, whose unwind
/// tables need `rust_eh_personality`, which a `no_std` firmware binary does not have (found by
/// the firmware link check).
fn wrap<T: Real>(a: T) -> T {
    let two_pi = T::two_pi();
    let a = a - two_pi * (a / two_pi).round();
    if a <= -T::pi() { a + two_pi } else { a }
}

impl<T: Real> Default for ElbowCrane<T> {
    /// Table 4.
    fn default() -> Self {
        Self::table4()
    }
}
