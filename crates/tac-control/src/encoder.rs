//! Encoder supervision: is each measured joint angle where the joint can physically be?
//!
//! A reading is judged three ways (the fault contract in the crate docs says what follows):
//! - **range**: within the joint's travel, [alpha_min, alpha_max] widened by `alpha_tolerance`;
//! - **reach**: within `alpha_tolerance + max_joint_rate * dt * n` of the last accepted reading,
//!   n ticks ago (the joint cannot move faster than `max_joint_rate`); the window widens while
//!   readings are refused, so no correct reading stays refused for ever;
//! - **model**: within `max_tracking_error` of the motor model (eq. 58, integrated exactly over
//!   each tick under the zero-order hold, `alpha_m += (1 - e^(-dt/T_DC)) (K_DC u - alpha_m)`)
//!   driven by the commands sent: catches a stuck or slipping encoder and a jammed motor, which
//!   the reach test cannot see.
//!
//! While a joint's readings are refused it is *unlocked*; it locks again on a reading that is in
//! range, agrees with the model, and either is within reach and follows one consistent tick
//! (a change of at most `alpha_tolerance + max_joint_rate * dt` from the raw reading before it),
//! or ends `reacquire_ticks` consistent ticks (an encoder that re-zeroed or slipped within the
//! model tolerance). Requiring one consistent tick keeps single garbage values that happen to
//! fall within the widening reach from being taken as the joint.

use crate::controller::Prepared;
use crate::faults::Faults;
use nalgebra::{Vector3, convert};
use tac_kinematics::Real;

/// One joint's supervision state.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct JointWatch<T> {
    /// Last accepted reading, rad.
    pub(crate) accepted: T,
    /// Ticks since `accepted` was read (0 on the tick it was).
    since: u32,
    /// Last tick's raw reading, rad, if it was finite.
    prev_raw: Option<T>,
    /// Consecutive ticks whose raw reading changed by no more than a joint can move in a tick.
    run: u32,
    /// Joint angle of the motor model driven by the commands, rad.
    model: T,
    /// The last reading was accepted.
    locked: bool,
}

impl<T: Real> JointWatch<T> {
    /// A joint known to be at `alpha` (rad), locked.
    pub(crate) fn at(alpha: T) -> Self {
        Self {
            accepted: alpha,
            since: 0,
            prev_raw: Some(alpha),
            run: 0,
            model: alpha,
            locked: true,
        }
    }
}

impl<T: Real> Prepared<'_, T> {
    /// Judges this tick's readings `alpha` (rad) after the commands `u_prev` (rad) of the last
    /// tick; returns the encoder fault bits (empty: every joint accepted, and then
    /// `watch[k].accepted == alpha[k]`).
    pub(crate) fn judge_encoders(
        &self,
        watch: &mut [JointWatch<T>; 3],
        alpha: &[T; 3],
        u_prev: &[T; 3],
    ) -> Faults {
        let f = &self.cfg.faults;
        let (tol, dt) = (f.alpha_tolerance, self.cfg.dt);
        let one_tick = tol + f.max_joint_rate * dt;
        let (lo, hi) = (
            self.cfg.geometry.alpha_min() - tol,
            self.cfg.geometry.alpha_max() + tol,
        );
        let mut bits = Faults::empty();
        for ((w, &a), &u) in watch.iter_mut().zip(alpha).zip(u_prev) {
            // eq. (58) over one tick from the last command.
            w.model = w.model + (T::one() - self.motor_pole) * (self.cfg.motor.k_dc * u - w.model);
            w.since = w.since.saturating_add(1);
            if !a.is_finite() {
                bits |= Faults::ENCODER_NON_FINITE;
                w.prev_raw = None;
                w.run = 0;
                w.locked = false;
                continue;
            }
            w.run = if w.prev_raw.is_some_and(|p| (a - p).abs() <= one_tick) {
                w.run.saturating_add(1)
            } else {
                0
            };
            w.prev_raw = Some(a);
            let in_range = a >= lo && a <= hi;
            let reach = tol + f.max_joint_rate * dt * convert::<f64, T>(f64::from(w.since));
            let reachable = (a - w.accepted).abs() <= reach;
            let tracks = (a - w.model).abs() <= f.max_tracking_error;
            let plausible = if w.locked {
                reachable
            } else {
                (reachable && w.run >= 1) || w.run >= f.reacquire_ticks
            };
            if !(in_range && plausible) {
                bits |= Faults::ALPHA_JUMP;
            }
            if !tracks {
                bits |= Faults::ENCODER_TRACKING;
            }
            w.locked = in_range && plausible && tracks;
            if w.locked {
                w.accepted = a;
                w.since = 0;
            }
        }
        bits
    }
}

/// The accepted readings of the three joints, rad.
pub(crate) fn accepted<T: Real>(watch: &[JointWatch<T>; 3]) -> Vector3<T> {
    Vector3::new(watch[0].accepted, watch[1].accepted, watch[2].accepted)
}
