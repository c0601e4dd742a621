//! The crane in the loop: a macro-mini split of the compensation between the crane's three
//! joints (slow, large reach) and the TAC (fast, small reach).
//!
//! Scheme (after Sharon, Hogan and Hardt, "The macro/micro manipulator: an improved
//! architecture for robot control", Robotics and Computer-Integrated Manufacturing 10(3), 1993:
//! the macro arm moves slowly to keep the micro arm near the middle of its range, the micro arm
//! does the fast, precise part): the TAC keeps doing
//! what it does alone (its reference, eqs. 49-55, is computed from the *measured* crane joints
//! and rates, so whatever the crane does is compensated); the crane is given joint rates that
//! move the TAC's home point p_h^t = [x_d, 0, 0] onto the target, so the TAC's reference stays
//! near the centre of its workspace:
//!
//!   beta_dot = J_h^+ ( R_n^b v_d^n - (v_b + w_b x r_h^b) + R_t^b (p_ref^t - p_h^t) / tau ),
//!
//! where r_h^b = o_t^b + R_t^b p_h^t is the home point in {b}, J_h = J_v - S(R_t^b p_h^t) J_w the
//! Jacobian of that point's velocity (from the crane Jacobian J_beta, eqs. 45-48), J_h^+ its
//! damped least-squares inverse in units of the joints' rate limits (`rate_damping`: the
//! crane leaves to the TAC the motion that would cost it much of its rate; the damping falls
//! to zero as the TAC's reference comes within 0.5 m of its workspace boundary), the first two
//! terms the velocity the home point needs against the vessel's motion (feed-forward), and the
//! last one recentres the TAC with time constant `tau`. The command is then limited ([`limit`]:
//! scaled into the rate limits and the braking distance to the angle limits, direction kept;
//! then a step towards it within the acceleration limits), so the crane takes the part of the
//! motion its hydraulics can follow and the TAC the fast remainder. A pseudo-inverse with the
//! recentring in the null space (the other scheme the issue names) needs redundancy in the
//! three TCP coordinates; here the crane alone is square (3 joints, 3 coordinates), so the
//! split is by dynamics, not by null space.
//!
//! **The crane helps or stands aside.** A crane asked for more than it can do makes things
//! worse, not better: limited in rate and above all in acceleration, or lagging behind its
//! commands (its hydraulic servo), it moves out of phase with the vessel, and the TAC must then
//! compensate the vessel's motion *and* the crane's wrong one (regression: with rate limits
//! 3/2/3 deg/s and accelerations 1.5/1/1.5 deg/s^2 at H_s 4.5 m, 40.1 s saturated and e_c RMS
//! 137 mm against 25.7 s and 87.4 mm with the TAC alone). So the crane is asked for a share
//! k in [0, 1] of the wanted rates, `k = k_limits k_follow`, both from running statistics over
//! `SHARE_MEMORY` s ([`CraneShare`]):
//! - `k_limits`: the largest share whose rates and accelerations stay within the joints'
//!   limits at `PEAK_FACTOR` times their RMS, `min_j min(1, r_j / (c rms(w_j)),
//!   a_j / (c rms(w_dot_j)))`: the crane takes the part of the motion it can follow in phase,
//!   not a clipped and distorted version of all of it;
//! - `k_follow`: how much of what it is asked the crane really does in phase, the least-squares
//!   gain `<m . c> / <m . m>` of the measured joint rates m against the rates c it was asked
//!   for (k times the wanted rates, before the limiter; each joint in units of its rate limit),
//!   clamped to [0, 1]: for a servo of gain g and lag phi it is cos(phi) / g, the share that
//!   leaves the TAC the least to do, and it falls as the crane's own tracking error grows,
//!   whether from its servo or from the limiter cutting what it was asked.
//!
//! J_h is inverted by damped least squares near the straight-arm singularity, and each joint
//! brakes before the angle limits given for the loop (which keep the crane on its elbow
//! branch: crossing the straight arm would flip it). Degrades safely: without live vessel and
//! crane data or out of compensation, the crane's command decelerates to zero within its
//! acceleration limit and the TAC carries on alone.

use crate::controller::{Prepared, State, finite};
use crate::signals::Inputs;
use nalgebra::{Matrix3, SMatrix, Vector3, convert};
use tac_kinematics::Real;
use tac_kinematics::Transform;
use tac_kinematics::frames::r_b_n;

/// A crane joint's actuator limits: slew (beta_0), boom luffing (beta_1), jib (beta_2).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct CraneActuators<T: Real = f64> {
    /// Largest joint rate per joint, rad/s.
    pub rate_max: [T; 3],
    /// Largest joint acceleration per joint, rad/s^2.
    pub accel_max: [T; 3],
    /// Smallest joint angle the loop may drive each joint to, rad (it brakes to stop there).
    pub beta_min: [T; 3],
    /// Largest joint angle, rad.
    pub beta_max: [T; 3],
}

/// The crane in the loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CraneLoop<T: Real = f64> {
    /// The crane joints' limits (the commands respect them).
    pub actuators: CraneActuators<T>,
    /// Time constant of the TAC's recentring by the crane, s.
    pub recentre_time: T,
    /// How much of the motion the crane leaves to the TAC: the weight of the joint rates (in
    /// units of their limits) against the home point's velocity error in the crane's damped
    /// least squares (0: the crane takes all it can).
    pub rate_damping: T,
    /// The TAC home point's x_t, m (p_h^t = [x_d, 0, 0]).
    pub x_d: T,
}

/// Default joint rate limits (slew, luff, jib), deg/s: assumptions (no public data sheet
/// with joint speeds was found) for a knuckle-boom crane of the paper's size (19.2 m boom,
/// 9.6 m jib) built for motion compensation: slewing 1.5 rpm (9 deg/s), the boom luffing its
/// 0-80 deg range in about 13 s (6 deg/s), the jib twice as fast (12 deg/s). The README's
/// crane-in-the-loop section gives what the compensation needs per joint and the result with a
/// slower crane (6, 4, 6 deg/s).
pub const CRANE_RATE_DEG_S: [f64; 3] = [9.0, 6.0, 12.0];

/// Default joint acceleration limits (slew, luff, jib), deg/s^2: full rate within 1 s.
pub const CRANE_ACCEL_DEG_S2: [f64; 3] = [9.0, 6.0, 12.0];

/// Default angle limits of the loop (slew, luff, jib), degrees, for the paper's crane about
/// the eq. (60) pose: half a turn of slew either way, the boom between 85 and 5 deg up, and the
/// jib kept 5 deg off the straight arm (its elbow branch).
pub const CRANE_LOOP_MIN_DEG: [f64; 3] = [-270.0, -85.0, -175.0];

/// Largest angles of the loop, degrees (see [`CRANE_LOOP_MIN_DEG`]).
pub const CRANE_LOOP_MAX_DEG: [f64; 3] = [90.0, -5.0, -5.0];

impl<T: Real> CraneLoop<T> {
    /// The defaults for a TAC whose home is at `x_d` (m): the limits above, recentring in 4 s,
    /// rate damping 0.2.
    pub fn defaults(x_d: T) -> Self {
        let rad = |v: [f64; 3]| v.map(|d| convert::<f64, T>(d.to_radians()));
        Self {
            actuators: CraneActuators {
                rate_max: rad(CRANE_RATE_DEG_S),
                accel_max: rad(CRANE_ACCEL_DEG_S2),
                beta_min: rad(CRANE_LOOP_MIN_DEG),
                beta_max: rad(CRANE_LOOP_MAX_DEG),
            },
            recentre_time: convert(4.0),
            rate_damping: convert(0.2),
            x_d,
        }
    }
}

/// What the crane was given this tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CraneCommand<T> {
    /// Crane joint-rate commands beta_dot, rad/s (zero without the crane in the loop).
    pub beta_dot: [T; 3],
    /// The crane shares the compensation this tick (else it decelerates to rest).
    pub active: bool,
    /// The rate or acceleration limit cut the wanted command this tick.
    pub limited: bool,
}

/// Time constant of the crane-share statistics, s: a sea state's worth of wave groups.
const SHARE_MEMORY: f64 = 60.0;

/// The wanted rates' RMS times this must fit within the limits for the crane to take all.
const PEAK_FACTOR: f64 = 2.0;

/// Time constant of the low-pass through which the wanted rates are differentiated, s (the
/// MRU's samples step the wanted rate; the waves are ten times slower).
const ACCEL_FILTER: f64 = 0.2;

/// Running statistics of what the crane is asked for and what it does (exponential means
/// over [`SHARE_MEMORY`], bias-corrected from the first tick), for its share k (crate docs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct CraneShare<T> {
    /// Sum of the means' weights (1 - d^n).
    weight: T,
    /// Mean square of the wanted rates, per joint, rad^2/s^2.
    rate_sq: [T; 3],
    /// Mean square of the low-passed wanted rates' derivatives, per joint, rad^2/s^4.
    accel_sq: [T; 3],
    /// The low-passed wanted rates, rad/s (None before the first).
    filtered: Option<[T; 3]>,
    /// Mean of m . c and of m . m (measured and asked rates in units of the limits).
    followed: T,
    measured_sq: T,
    /// The rates asked for last tick (k times the wanted ones), rad/s.
    asked: [T; 3],
}

impl<T: Real> CraneShare<T> {
    pub(crate) fn new() -> Self {
        let z = T::zero();
        Self {
            weight: z,
            rate_sq: [z; 3],
            accel_sq: [z; 3],
            filtered: None,
            followed: z,
            measured_sq: z,
            asked: [z; 3],
        }
    }

    /// Takes this tick's wanted rates `wanted` and the measured rates `measured` (rad/s);
    /// returns the share k and remembers what it asks for.
    fn update(
        &mut self,
        act: &CraneActuators<T>,
        wanted: &Vector3<T>,
        measured: &[T; 3],
        dt: T,
    ) -> T {
        let c = |x: f64| convert::<f64, T>(x);
        let a = dt / (c(SHARE_MEMORY) + dt);
        let lp = dt / (c(ACCEL_FILTER) + dt);
        self.weight += a * (T::one() - self.weight);
        let prev = self.filtered.unwrap_or_else(|| (*wanted).into());
        let mut filtered = prev;
        let (mut mc, mut mm) = (T::zero(), T::zero());
        let mut k_limits = T::one();
        let peak = c(PEAK_FACTOR);
        for j in 0..3 {
            filtered[j] = prev[j] + lp * (wanted[j] - prev[j]);
            let w_dot = (filtered[j] - prev[j]) / dt;
            self.rate_sq[j] += a * (wanted[j] * wanted[j] - self.rate_sq[j]);
            self.accel_sq[j] += a * (w_dot * w_dot - self.accel_sq[j]);
            let rate_rms = (self.rate_sq[j] / self.weight).sqrt();
            let accel_rms = (self.accel_sq[j] / self.weight).sqrt();
            for (limit, rms) in [(act.rate_max[j], rate_rms), (act.accel_max[j], accel_rms)] {
                if peak * rms > limit {
                    k_limits = k_limits.min(limit / (peak * rms));
                }
            }
            let r2 = act.rate_max[j] * act.rate_max[j];
            mc += measured[j] * self.asked[j] / r2;
            mm += measured[j] * measured[j] / r2;
        }
        self.filtered = Some(filtered);
        self.followed += a * (mc - self.followed);
        self.measured_sq += a * (mm - self.measured_sq);
        // A crane at rest has shown nothing yet: it is trusted with its share.
        let tiny: T = c(1e-12);
        let k_follow = if self.measured_sq > tiny {
            (self.followed / self.measured_sq)
                .max(T::zero())
                .min(T::one())
        } else {
            T::one()
        };
        let k = k_limits * k_follow;
        let k = if k.is_finite() { k } else { T::zero() };
        self.asked = (*wanted * k).into();
        k
    }
}

/// The crane's forward kinematics and Jacobian at the measured joints.
pub(crate) type CraneKinematics<T> = (Transform<T>, SMatrix<T, 6, 3>);

/// What the crane reacts to on a tick it shares the compensation: its kinematics, the TAC's
/// live reference p_ref^t (m) and that reference's margin inside the workspace hull (m,
/// negative outside), from the saturation stage.
pub(crate) struct CraneView<'a, T: Real> {
    pub(crate) kin: &'a CraneKinematics<T>,
    pub(crate) p_ref_t: Vector3<T>,
    pub(crate) margin: T,
}

impl<T: Real> Prepared<'_, T> {
    /// This tick's crane command (the crate docs' scheme) when the crane shares the
    /// compensation (`view`), or a stop within the limits.
    pub(crate) fn crane_command(
        &self,
        state: &mut State<T>,
        inp: &Inputs<T>,
        view: Option<CraneView<'_, T>>,
    ) -> CraneCommand<T> {
        let beta = Vector3::from(inp.beta);
        let Some(cl) = self.cfg.crane_loop else {
            return CraneCommand {
                beta_dot: [T::zero(); 3],
                active: false,
                limited: false,
            };
        };
        let wanted = view.and_then(|v| self.crane_wanted(&cl, state, inp, &v));
        let active = wanted.is_some();
        // The crane's share of what it is wanted to do (the crate docs: helps or stands aside).
        let wanted = wanted.map(|w| {
            let k = state
                .crane_share
                .update(&cl.actuators, &w, &inp.beta_dot, self.cfg.dt);
            w * k
        });
        let (beta_dot, limited) = limit(
            &cl.actuators,
            &beta,
            &Vector3::from(state.beta_dot_cmd),
            &wanted.unwrap_or_else(Vector3::zeros),
            self.cfg.dt,
        );
        state.beta_dot_cmd = beta_dot.into();
        CraneCommand {
            beta_dot: beta_dot.into(),
            active,
            limited: limited && active,
        }
    }

    /// The joint rates that carry the TAC's home point onto the target and recentre the TAC;
    /// `None` with non-finite data.
    fn crane_wanted(
        &self,
        cl: &CraneLoop<T>,
        state: &State<T>,
        inp: &Inputs<T>,
        view: &CraneView<'_, T>,
    ) -> Option<Vector3<T>> {
        let (t_t_b, jac) = view.kin;
        let (eta, nu, p_ref_t) = (&inp.eta, &inp.nu, &view.p_ref_t);
        let p_h_t = Vector3::new(cl.x_d, T::zero(), T::zero());
        let q = t_t_b.r * p_h_t;
        let j_h = home_point_jacobian(jac, &q);
        // In units of each joint's rate limit, so the damping weighs how much of its limit a
        // joint would spend.
        let r = Matrix3::from_diagonal(&Vector3::from(cl.actuators.rate_max));
        // As the TAC's reference nears its workspace boundary the crane takes all it can.
        let near_edge: T = nalgebra::convert(FULL_SHARE_MARGIN);
        let damping = cl.rate_damping * (view.margin / near_edge).max(T::zero()).min(T::one());
        let j_inv = r * damped_inverse(&(j_h * r), damping)?;
        let r_h_b = t_t_b.o + q;
        let (v_b, w_b) = (
            Vector3::new(nu[0], nu[1], nu[2]),
            Vector3::new(nu[3], nu[4], nu[5]),
        );
        // The target's velocity in {b}: R_n^b v_d^n.
        let v_d_b = r_b_n(eta[3], eta[4], eta[5]).transpose() * state.target_v_n;
        let need_b = v_d_b - (v_b + w_b.cross(&r_h_b));
        let recentre = t_t_b.r * (p_ref_t - p_h_t) / cl.recentre_time;
        let beta_dot = j_inv * (need_b + recentre);
        finite(beta_dot.as_slice()).then_some(beta_dot)
    }
}

/// J_h = J_v - S(q) J_w: the velocity in {b} of the point of {t} at q = R_t^b p_h^t from the
/// jib tip, per unit joint rate (J_beta's rows: [v; w] = J_beta beta_dot, eq. 45).
pub fn home_point_jacobian<T: Real>(jac: &SMatrix<T, 6, 3>, q: &Vector3<T>) -> Matrix3<T> {
    let j_v: Matrix3<T> = jac.fixed_rows::<3>(0).into_owned();
    let j_w: Matrix3<T> = jac.fixed_rows::<3>(3).into_owned();
    let mut out = j_v;
    for k in 0..3 {
        let w = j_w.column(k).into_owned();
        out.set_column(k, &(j_v.column(k) + w.cross(q)));
    }
    out
}

/// Within this distance of the workspace boundary (m) the TAC's reference makes the crane take
/// all the motion it can: the rate damping falls linearly to 0 over it.
const FULL_SHARE_MARGIN: f64 = 0.5;

/// Below this normalised measure of J_h (|det| over the product of the column norms, 1 for
/// orthogonal columns, 0 singular) the inverse is damped further.
const DAMP_BELOW: f64 = 0.3;

/// The damped least-squares inverse (J^T J + mu I)^-1 J^T (Nakamura and Hanafusa 1986,
/// Wampler 1986), the minimiser of |J x - v|^2 + mu |x|^2, with mu = (`damping` + s^2 / 10)
/// times the mean squared column norm, s rising from 0 to 1 as the normalised measure of J
/// falls from [`DAMP_BELOW`] to 0: the rates stay bounded through the straight-arm singularity,
/// and `damping` leaves part of the motion to the TAC everywhere (more where the crane would
/// need much of its rate for little motion). `None` for a non-finite J.
fn damped_inverse<T: Real>(j: &Matrix3<T>, damping: T) -> Option<Matrix3<T>> {
    let norms = [j.column(0).norm(), j.column(1).norm(), j.column(2).norm()];
    let scale = norms[0] * norms[1] * norms[2];
    if !(scale > T::zero() && scale.is_finite()) {
        return None;
    }
    let m = j.determinant().abs() / scale;
    let below: T = nalgebra::convert(DAMP_BELOW);
    let near = if m < below {
        let w = T::one() - m / below;
        w * w / nalgebra::convert::<f64, T>(10.0)
    } else {
        T::zero()
    };
    let mean2 = (norms[0] * norms[0] + norms[1] * norms[1] + norms[2] * norms[2])
        / nalgebra::convert::<f64, T>(3.0);
    let jt = j.transpose();
    (jt * j + Matrix3::identity() * ((damping + near) * mean2))
        .try_inverse()
        .map(|inv| inv * jt)
}

/// The command nearest `wanted` (rad/s) reachable from `prev` at the joints `beta` (rad):
/// `wanted` scaled down (direction kept) into each joint's allowed rates (the rate limit, and
/// towards a joint limit no faster than braking at `accel_max` can stop, sqrt(2 a d)), then
/// approached by a step scaled down into the acceleration limits. The result keeps the rate
/// limits whenever `prev` does (a convex combination of two points of the rate box). Returns
/// it and whether a limit cut it.
pub fn limit<T: Real>(
    act: &CraneActuators<T>,
    beta: &Vector3<T>,
    prev: &Vector3<T>,
    wanted: &Vector3<T>,
    dt: T,
) -> (Vector3<T>, bool) {
    let two: T = nalgebra::convert(2.0);
    let mut scale = T::one();
    for k in 0..3 {
        let (r, a) = (act.rate_max[k], act.accel_max[k]);
        let room_up = (act.beta_max[k] - beta[k]).max(T::zero());
        let room_down = (beta[k] - act.beta_min[k]).max(T::zero());
        let hi = r.min((two * a * room_up).sqrt());
        let lo = (-r).max(-(two * a * room_down).sqrt());
        let w = wanted[k];
        if w > hi {
            scale = scale.min(hi / w);
        } else if w < lo {
            scale = scale.min(lo / w);
        }
    }
    let scale = scale.max(T::zero());
    let target = wanted * scale;
    let step = target - prev;
    let mut s = T::one();
    for k in 0..3 {
        let a = step[k].abs();
        let a_max = act.accel_max[k] * dt;
        if a > a_max {
            s = s.min(a_max / a);
        }
    }
    let out = prev + step * s;
    (out, scale < T::one() || s < T::one())
}
