//! The load-aware mode: the TAC keeps compensating the vessel's motion and also moves the TCP
//! to damp the sway of a load hanging from it.
//!
//! Scheme: place the suspension point so that the load itself, not only the sway, is
//! regulated. With x the load's horizontal position in {n}, p the TCP's and L the wire, the
//! small-angle pendulum is x_ddot = (g / L) (p - x). Putting the TCP at
//!
//!   p = p_d - (2 zeta / omega) x_dot,   omega = sqrt(g / L),
//!
//! (p_d the target: the load should hang below it) gives
//! x_ddot + 2 zeta omega x_dot + omega^2 (x - p_d) = omega^2 e, with e the TAC's tracking
//! residual: the load settles below the target with damping ratio zeta, and the residual
//! reaches it only through that second-order low-pass (gain 1 / (2 zeta) at omega, falling
//! above). The TCP offset delta = -(2 zeta / omega) x_dot is bounded by the load's velocity (no
//! drift, nothing to recentre) and by `max_offset` (the share of the TAC's stroke given to it);
//! its rate is delta_dot = -(2 zeta / omega) x_ddot = 2 zeta omega s, with s = x - p the wire's
//! horizontal offset, measured. This is the load-position form of the velocity feedback of the
//! sway (Abdel-Rahman, Nayfeh and Masoud, "Dynamics and control of cranes: a review", J.
//! Vibration and Control 9, 2003): it needs the wire angle, the wire length and the TCP's own
//! position, no model of the load's mass. The wire angle is measured at the TCP in {t} (a gimbal
//! encoder or inclinometer) and turned into {n} with the same R_t^n as the reference; x_dot is
//! estimated by an observer of the pendulum driven by the TCP (x = p + s measured, p the TCP
//! from the measured joints, FPK, in {n}), whose error poles sit `observer_speed` times faster
//! than the pendulum: it averages the angle sensor's noise instead of differentiating it.

use crate::controller::{Prepared, State, finite};
use nalgebra::{Matrix3, Vector3, convert};
use tac_kinematics::Real;

/// Anti-sway settings.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct SwayDamping<T: Real = f64> {
    /// Damping ratio given to the sway.
    pub zeta: T,
    /// Largest horizontal TCP offset for anti-sway, m.
    pub max_offset: T,
    /// Time constant of the offset's fade to zero when there is no reading, s.
    pub recentre_time: T,
    /// Bandwidth of the load observer as a multiple of the pendulum's frequency omega.
    pub observer_speed: T,
}

/// Damping ratio 0.7, at most 1 m of the TAC's stroke, fading out over 5 s without a
/// reading, the observer three times as fast as the pendulum.
impl<T: Real> Default for SwayDamping<T> {
    fn default() -> Self {
        Self {
            zeta: convert(0.7),
            max_offset: convert(1.0),
            recentre_time: convert(5.0),
            observer_speed: convert(3.0),
        }
    }
}

/// The load sensors' reading this tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadInput<T> {
    /// Wire angles at the TCP, rad: from -x_t towards y_t and towards z_t (the wire direction
    /// in {t} is [-1, tan a, tan b], normalised).
    pub angles: [T; 2],
    /// Wire length (winch payout), m.
    pub length: T,
}

/// The anti-sway part of the state.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct SwayState<T: Real> {
    /// TCP offset in {n}, m.
    pub(crate) offset: Vector3<T>,
    /// Its rate, m/s.
    pub(crate) offset_rate: Vector3<T>,
    /// The observer's estimate of the load's horizontal position in {n}, m (`None` until the
    /// first reading).
    x_hat: Option<Vector3<T>>,
    /// Its estimate of the load's horizontal velocity, m/s.
    v_hat: Vector3<T>,
}

impl<T: Real> SwayState<T> {
    pub(crate) fn new() -> Self {
        Self {
            offset: Vector3::zeros(),
            offset_rate: Vector3::zeros(),
            x_hat: None,
            v_hat: Vector3::zeros(),
        }
    }
}

impl<T: Real> Prepared<'_, T> {
    /// Advances the anti-sway offset one tick; `active` when compensating with a good reading
    /// (else the offset fades out and the rate estimate restarts). `r_t_n` is R_t^n and `p_n`
    /// the TCP in {n} from the measured joints.
    pub(crate) fn sway_offset(
        &self,
        state: &mut State<T>,
        load: Option<&LoadInput<T>>,
        r_t_n: &Matrix3<T>,
        p_n: &Vector3<T>,
        active: bool,
    ) {
        let Some(cfg) = self.cfg.sway else {
            return;
        };
        let dt = self.cfg.dt;
        let sw = &mut state.sway;
        let reading = load.filter(|l| {
            active
                && finite(&l.angles)
                && l.length.is_finite()
                && l.length > T::zero()
                && l.angles.iter().all(|a| a.abs() < convert(1.4))
        });
        let horizontal = |v: Vector3<T>| Vector3::new(v.x, v.y, T::zero());
        match reading {
            Some(l) => {
                let u = Vector3::new(-T::one(), l.angles[0].tan(), l.angles[1].tan()).normalize();
                let s = horizontal(r_t_n * u * l.length);
                let p = horizontal(*p_n);
                let x_m = p + s;
                let g: T = convert(tac_kinematics::vessel::G);
                let omega = (g / l.length).sqrt();
                // The pendulum observer: x_hat_dot = v_hat + L1 (x_m - x_hat),
                // v_hat_dot = omega^2 (p - x_hat) + L2 (x_m - x_hat), error poles at
                // omega_o (damping 0.7): L1 = 1.4 omega_o, L2 = omega_o^2 - omega^2.
                let w_o = omega * cfg.observer_speed;
                let (l1, l2) = (w_o * convert::<f64, T>(1.4), w_o * w_o - omega * omega);
                let x_hat = sw.x_hat.unwrap_or(x_m);
                let innovation = x_m - x_hat;
                let x_next = x_hat + (sw.v_hat + innovation * l1) * dt;
                sw.v_hat += ((p - x_hat) * (omega * omega) + innovation * l2) * dt;
                sw.x_hat = Some(x_next);
                let two_zeta: T = convert::<f64, T>(2.0) * cfg.zeta;
                sw.offset = -sw.v_hat * (two_zeta / omega);
                sw.offset_rate = (x_next - p) * (two_zeta * omega);
            }
            None => {
                sw.x_hat = None;
                sw.v_hat = Vector3::zeros();
                sw.offset_rate = -sw.offset / cfg.recentre_time;
                sw.offset += sw.offset_rate * dt;
            }
        }
        let n = sw.offset.norm();
        if n > cfg.max_offset {
            let dir = sw.offset / n;
            sw.offset = dir * cfg.max_offset;
            let out = sw.offset_rate.dot(&dir).max(T::zero());
            sw.offset_rate -= dir * out;
        }
        if !(finite(sw.offset.as_slice()) && finite(sw.offset_rate.as_slice())) {
            *sw = SwayState::new();
        }
    }
}
