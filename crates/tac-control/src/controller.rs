//! The fixed-rate controller (paper section 8), split as configuration apart from state: a
//! [`Prepared`] configuration (validated, with its derived constants; read-only, may live in
//! flash and serve several controllers) and the [`State`] carried between ticks, joined by
//! [`Controller`]. The tick itself, stage by stage, is in `step.rs`.

use crate::config::ControllerConfig;
use crate::crane_loop::CraneShare;
use crate::encoder::JointWatch;
use crate::error::ConfigError;
use crate::pid::{JointPid, PidInput, PidParams, clamp};
use crate::signals::{Command, Inputs, Mode, Outputs};
use crate::sway::SwayState;
use nalgebra::Vector3;
use tac_kinematics::Real;

/// A [`ControllerConfig`] that passed [`ControllerConfig::validate`], with the constants derived
/// from it once (PID parameters per tick, feed-forward gains, blend step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prepared<'a, T: Real = f64> {
    pub(crate) cfg: ControllerConfig<'a, T>,
    pub(crate) pid: PidParams<T>,
    /// Feed-forward (c, 1 / K_DC), if configured.
    pub(crate) ff_gains: Option<(T, T)>,
    /// Blend progress per tick, dt / ramp_time (1 for an instant blend).
    pub(crate) ramp_step: T,
    /// The motor model's pole per tick, e^(-dt / T_DC) (0 for T_DC = 0).
    pub(crate) motor_pole: T,
    /// `faults.following_time` in ticks.
    pub(crate) following_ticks: u32,
}

/// Which command was active last tick (to detect changes).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) enum Active<T> {
    Off,
    HoldHere,
    Track([T; 3]),
    Follow,
}

impl<T: Copy> Active<T> {
    pub(crate) fn of(command: &Command<T>) -> Self {
        match *command {
            Command::Off => Active::Off,
            Command::HoldHere => Active::HoldHere,
            Command::Track(p) => Active::Track(p),
            Command::Follow { .. } => Active::Follow,
        }
    }
}

/// A sensor's sample counter and how many ticks it has not changed.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct Staleness {
    sequence: u32,
    unchanged: u32,
}

impl Staleness {
    /// Records this tick's counter; true when it has not changed for more than `limit` ticks.
    pub(crate) fn update(&mut self, sequence: u32, limit: u32) -> bool {
        self.unchanged = if sequence == self.sequence {
            self.unchanged.saturating_add(1)
        } else {
            0
        };
        self.sequence = sequence;
        self.unchanged > limit
    }
}

/// What the controller carries from one tick to the next. Built by [`Prepared::state_at`];
/// advanced only by [`Prepared::process`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct State<T: Real = f64> {
    pub(crate) pid: [JointPid<T>; 3],
    pub(crate) mode: Mode,
    /// Blend progress in [0, 1] for the blending modes.
    pub(crate) blend: T,
    /// Start (engaging, recovering) or end (disengaging) of the current blend, and the held
    /// reference when idle or in a fault, m in {t}.
    pub(crate) p_hold_t: Vector3<T>,
    /// The compensated TCP target in {n}, m, once latched.
    pub(crate) target_n: Option<Vector3<T>>,
    /// The target's velocity in {n}, m/s (zero but for Follow).
    pub(crate) target_v_n: Vector3<T>,
    pub(crate) active: Active<T>,
    pub(crate) last_p_ref_t: Vector3<T>,
    pub(crate) last_alpha_ref: Vector3<T>,
    pub(crate) last_u: [T; 3],
    /// Encoder supervision per joint; holds the last accepted readings.
    pub(crate) encoders: [JointWatch<T>; 3],
    /// The crane joint-rate command of the last tick, rad/s (zero without the crane loop).
    pub(crate) beta_dot_cmd: [T; 3],
    /// What the crane is asked for and does, for its share of the compensation.
    pub(crate) crane_share: CraneShare<T>,
    /// The anti-sway offset of the TCP target.
    pub(crate) sway: SwayState<T>,
    pub(crate) mru: Staleness,
    pub(crate) encoder: Staleness,
    /// Consecutive ticks without a compensation-blocking fault.
    pub(crate) good_ticks: u32,
    pub(crate) encoder_was_bad: bool,
    /// Per joint, consecutive judged ticks beyond the following bound (tracking supervision).
    pub(crate) off_reference: [u32; 3],
}

impl<T: Real> State<T> {
    /// The mode after the last tick.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The last motor commands u_alpha, rad.
    pub fn last_command(&self) -> [T; 3] {
        self.last_u
    }
}

pub(crate) fn finite<T: Real>(xs: &[T]) -> bool {
    xs.iter().all(|x| x.is_finite())
}

impl<'a, T: Real> ControllerConfig<'a, T> {
    /// Validates the configuration and derives its per-tick constants.
    pub fn prepare(self) -> Result<Prepared<'a, T>, ConfigError> {
        self.validate()?;
        let pid = PidParams {
            kp: self.gains.kp,
            ki: self.gains.ki,
            kd: self.gains.kd,
            dt: self.dt,
            rate_alpha: self.dt / (self.rate_filter + self.dt),
            integral_limit: self.integral_limit,
            u_min: self.limits.u_min,
            u_max: self.limits.u_max,
            du_max: self.limits.rate * self.dt,
        };
        // Model feed-forward: the inverse of the motor lag (eq. 58) under a zero-order hold,
        // u_ff = (alpha_ref + c alpha_dot_ref) / K_DC with c = dt / (1 - exp(-dt / T_DC)), which
        // makes alpha reach alpha_ref + dt alpha_dot_ref at the next tick (c -> T_DC + dt / 2;
        // using T_DC itself leaves an O(dt) tracking error).
        let m = self.motor;
        let motor_pole = if m.t_dc > T::zero() {
            (-self.dt / m.t_dc).exp()
        } else {
            T::zero()
        };
        let ff_gains = self.feedforward.then(|| {
            let c = if m.t_dc > T::zero() {
                self.dt / (T::one() - motor_pole)
            } else {
                T::zero()
            };
            (c, T::one() / m.k_dc)
        });
        let ramp_step = if self.ramp_time > T::zero() {
            self.dt / self.ramp_time
        } else {
            T::one()
        };
        let ticks = (self.faults.following_time / self.dt).ceil();
        let following_ticks = ticks.to_subset().map_or(u32::MAX, |t: f64| t as u32);
        Ok(Prepared {
            cfg: self,
            pid,
            ff_gains,
            ramp_step,
            motor_pole,
            following_ticks,
        })
    }
}

/// The joint loop's per-tick constants as the controller runs eq. (57) on the eq. (58) motor
/// model: what a frequency-domain analysis of the loop needs, read from the one place they are
/// derived ([`ControllerConfig::prepare`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLoop<T: Real = f64> {
    /// PID gains K_p, K_i (1/s), K_d (s).
    pub kp: T,
    /// Integral gain, 1/s.
    pub ki: T,
    /// Derivative gain, s.
    pub kd: T,
    /// Control period, s.
    pub dt: T,
    /// Low-pass coefficient of the measured rate, dt / (tau + dt).
    pub rate_alpha: T,
    /// The motor model's pole per tick, e^(-dt / T_DC) (0 for T_DC = 0).
    pub motor_pole: T,
    /// The motor model's gain K_DC.
    pub k_dc: T,
    /// Feed-forward u_ff = (alpha_ref + c alpha_dot_ref) k, as (c, k), if configured.
    pub feedforward: Option<(T, T)>,
}

impl<'a, T: Real> Prepared<'a, T> {
    /// The configuration it was prepared from.
    pub fn config(&self) -> &ControllerConfig<'a, T> {
        &self.cfg
    }

    /// The joint loop's per-tick constants.
    pub fn joint_loop(&self) -> JointLoop<T> {
        JointLoop {
            kp: self.pid.kp,
            ki: self.pid.ki,
            kd: self.pid.kd,
            dt: self.pid.dt,
            rate_alpha: self.pid.rate_alpha,
            motor_pole: self.motor_pole,
            k_dc: self.cfg.motor.k_dc,
            feedforward: self.ff_gains,
        }
    }

    /// The state of a controller whose joints are at `alpha_now` (rad, within the joint
    /// limits): idle, holding them.
    pub fn state_at(&self, alpha_now: [T; 3]) -> Result<State<T>, ConfigError> {
        let cfg = &self.cfg;
        if !finite(&alpha_now) {
            return Err(ConfigError::NonFinite { field: "alpha_now" });
        }
        let alpha = Vector3::from(alpha_now);
        let (lo, hi) = (cfg.geometry.alpha_min(), cfg.geometry.alpha_max());
        let out_of_range = |a: T| ConfigError::OutOfRange {
            field: "alpha_now",
            value: a.to_subset().unwrap_or(f64::NAN),
            min: lo.to_subset().unwrap_or(f64::NAN),
            max: hi.to_subset().unwrap_or(f64::NAN),
        };
        if let Some(&a) = alpha_now.iter().find(|&&a| a < lo || a > hi) {
            return Err(out_of_range(a));
        }
        let p = cfg
            .geometry
            .fpk(&alpha)
            .map_err(|_| out_of_range(alpha.x))?;
        let params = &self.pid;
        let u0 = alpha_now.map(|a| clamp(a, params.u_min, params.u_max));
        let mut pid = alpha_now.map(JointPid::new);
        for ((j, &a), &u) in pid.iter_mut().zip(&alpha_now).zip(&u0) {
            let input = PidInput {
                alpha_ref: a,
                alpha_dot_ref: T::zero(),
                alpha: a,
                ff: self.ff(a, T::zero()),
            };
            j.reset_bumpless(a, u, &input, params);
        }
        Ok(State {
            pid,
            mode: Mode::Idle,
            blend: T::zero(),
            p_hold_t: p,
            target_n: None,
            target_v_n: Vector3::zeros(),
            active: Active::Off,
            last_p_ref_t: p,
            last_alpha_ref: alpha,
            last_u: u0,
            encoders: alpha_now.map(JointWatch::at),
            beta_dot_cmd: [T::zero(); 3],
            crane_share: CraneShare::new(),
            sway: SwayState::new(),
            mru: Staleness::default(),
            encoder: Staleness::default(),
            good_ticks: 0,
            encoder_was_bad: false,
            off_reference: [0; 3],
        })
    }

    /// u_ff for one joint (0 without feed-forward).
    pub(crate) fn ff(&self, alpha_ref: T, alpha_dot_ref: T) -> T {
        self.ff_gains.map_or(T::zero(), |(c, inv_k)| {
            (alpha_ref + c * alpha_dot_ref) * inv_k
        })
    }
}

/// The controller: a [`Prepared`] configuration and its [`State`], stepped together.
#[derive(Debug, Clone)]
pub struct Controller<'a, T: Real = f64> {
    prepared: Prepared<'a, T>,
    state: State<T>,
}

impl<'a, T: Real> Controller<'a, T> {
    /// Builds the controller with the joints at `alpha_now` (rad), idle and holding them.
    pub fn new(cfg: ControllerConfig<'a, T>, alpha_now: [T; 3]) -> Result<Self, ConfigError> {
        let prepared = cfg.prepare()?;
        let state = prepared.state_at(alpha_now)?;
        Ok(Self { prepared, state })
    }

    /// Joins a prepared configuration and a state (e.g. one kept across a restart).
    pub fn from_parts(prepared: Prepared<'a, T>, state: State<T>) -> Self {
        Self { prepared, state }
    }

    /// The prepared configuration and the state.
    pub fn into_parts(self) -> (Prepared<'a, T>, State<T>) {
        (self.prepared, self.state)
    }

    /// The configuration.
    pub fn config(&self) -> &ControllerConfig<'a, T> {
        &self.prepared.cfg
    }

    /// The prepared configuration.
    pub fn prepared(&self) -> &Prepared<'a, T> {
        &self.prepared
    }

    /// The state.
    pub fn state(&self) -> &State<T> {
        &self.state
    }

    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.state.mode
    }

    /// One control tick: call every `dt` seconds.
    pub fn step(&mut self, inp: &Inputs<T>) -> Outputs<T> {
        self.prepared.process(&mut self.state, inp)
    }
}
