//! The joint PID of eq. (57), with explicit sample period, output limits and anti-windup.
//!
//! The derivative term is K_d (alpha_dot_ref - alpha_dot): alpha_dot_ref comes from the
//! analytic velocity reference (eq. 56), not from differencing alpha_ref, so a jump of the set
//! point does not kick the derivative; alpha_dot is the measured angle differenced and low-pass
//! filtered. Anti-windup by conditional integration: the integral does not grow while the
//! command, without this tick's increment, is already held at a limit (u_min, u_max, or the
//! rate window) in the direction the error pushes it, and is bounded in any case. Judging the
//! command *with* the increment froze the integrator for good whenever K_i e dt alone exceeded
//! the rate window (|e| above about 0.05 rad with Table 4's gains), leaving a joint off its
//! reference while the mode said "compensating" (regression tests in
//! tests/suite/controller.rs and tac-sim's `encoder_faults_leave_compensation_as_it_was`);
//! judging against u_min/u_max only let sensor noise that keeps the rate window busy wind the
//! integral (rough-sensors.toml: e_c RMS 45.1 -> 53.2 mm).

use crate::signals::PidTerms;
use tac_kinematics::Real;

/// The per-joint state.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct JointPid<T: Real> {
    /// K_i times the integral of the error, rad.
    pub integral: T,
    /// Filtered measured rate, rad/s.
    pub rate: T,
    /// Previous measured angle, rad.
    pub last_alpha: T,
}

/// One joint's inputs to [`JointPid::update`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct PidInput<T> {
    pub alpha_ref: T,
    pub alpha_dot_ref: T,
    pub alpha: T,
    pub ff: T,
}

/// Fixed parameters of one update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PidParams<T> {
    pub kp: T,
    pub ki: T,
    pub kd: T,
    pub dt: T,
    /// Low-pass coefficient dt / (tau + dt).
    pub rate_alpha: T,
    pub integral_limit: T,
    pub u_min: T,
    pub u_max: T,
    /// Largest command change this tick, rad.
    pub du_max: T,
}

impl<T: Real> JointPid<T> {
    pub fn new(alpha: T) -> Self {
        Self {
            integral: T::zero(),
            rate: T::zero(),
            last_alpha: alpha,
        }
    }

    /// Resets the state so that the next command continues from `u_prev` without a step
    /// (bumpless transfer): the integral takes whatever the other terms do not supply.
    pub fn reset_bumpless(&mut self, alpha: T, u_prev: T, input: &PidInput<T>, p: &PidParams<T>) {
        self.last_alpha = alpha;
        self.rate = T::zero();
        let others = p.kp * (input.alpha_ref - alpha) + p.kd * input.alpha_dot_ref + input.ff;
        self.integral = clamp(u_prev - others, -p.integral_limit, p.integral_limit);
    }

    /// Returns the clipped command, how much it was clipped, and the terms.
    pub fn update(
        &mut self,
        input: &PidInput<T>,
        u_prev: T,
        p: &PidParams<T>,
    ) -> (T, T, PidTerms<T>) {
        let raw_rate = (input.alpha - self.last_alpha) / p.dt;
        self.rate += p.rate_alpha * (raw_rate - self.rate);
        self.last_alpha = input.alpha;
        let e = input.alpha_ref - input.alpha;
        let pt = p.kp * e;
        let dt_term = p.kd * (input.alpha_dot_ref - self.rate);
        let candidate = clamp(
            self.integral + p.ki * e * p.dt,
            -p.integral_limit,
            p.integral_limit,
        );
        // Conditional integration: the new integral is kept unless the command is already
        // held at a limit (a command limit or this tick's rate window) without it, in the
        // direction the error pushes. Judged on the command *before* this tick's increment:
        // judged after it, an increment K_i e dt larger than the rate window itself (|e| above
        // about 0.05 rad) always "pushed out", and the integrator never moved again.
        let lo = p.u_min.max(u_prev - p.du_max);
        let hi = p.u_max.min(u_prev + p.du_max);
        let u_without = pt + self.integral + dt_term + input.ff;
        let pushes_out = (u_without >= hi && e > T::zero()) || (u_without <= lo && e < T::zero());
        if !pushes_out {
            self.integral = candidate;
        }
        let u_raw = pt + self.integral + dt_term + input.ff;
        let u = clamp(u_raw, lo, hi);
        (
            u,
            u_raw - u,
            PidTerms {
                p: pt,
                i: self.integral,
                d: dt_term,
                ff: input.ff,
            },
        )
    }
}

/// Clamp that maps NaN to `lo` (never returns NaN for finite bounds).
pub(crate) fn clamp<T: Real>(x: T, lo: T, hi: T) -> T {
    if x > hi {
        hi
    } else if x >= lo {
        x
    } else {
        lo
    }
}
