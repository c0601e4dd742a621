//! Validated controller configuration.

use crate::crane_loop::CraneLoop;
use crate::error::{ConfigError, CraneLoopField};
use crate::sway::SwayDamping;
use nalgebra::{Vector3, convert};
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::workspace::ConvexHull;
use tac_kinematics::{Real, TacGeometry};

/// PID gains per joint (eq. 57 with diagonal K_p, K_i, K_d).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct PidGains<T: Real = f64> {
    /// Proportional gain, (rad of command) / rad.
    pub kp: T,
    /// Integral gain, 1/s.
    pub ki: T,
    /// Derivative gain, s.
    pub kd: T,
}

/// The motor model of eq. (58), alpha / u = K_DC / (T_DC s + 1), for feed-forward.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct MotorModel<T: Real = f64> {
    /// Static gain K_DC.
    pub k_dc: T,
    /// Time constant T_DC, s.
    pub t_dc: T,
}

/// Limits on the motor command u_alpha (a position command, rad).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct CommandLimits<T: Real = f64> {
    /// Smallest command, rad.
    pub u_min: T,
    /// Largest command, rad.
    pub u_max: T,
    /// Largest change of the command, rad/s.
    pub rate: T,
}

/// When sensor data count as faulty.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct FaultLimits<T: Real = f64> {
    /// A sensor whose sequence number has not changed for more ticks than this is stale.
    pub stale_ticks: u32,
    /// Encoder noise and quantisation allowed beyond the joint's possible motion, rad.
    pub alpha_tolerance: T,
    /// Largest speed a joint can physically reach, rad/s: a reading farther from the last
    /// accepted one than this speed allows is refused (`ALPHA_JUMP`).
    pub max_joint_rate: T,
    /// Largest credible difference between a reading and the motor model driven by the
    /// commands (eq. 58), rad: beyond it the encoder is stuck or slipped, or the motor jammed
    /// (`ENCODER_TRACKING`).
    pub max_tracking_error: T,
    /// Consecutive physically consistent readings after which a refused joint is re-acquired
    /// where it reads (e.g. after an encoder slip), ticks.
    pub reacquire_ticks: u32,
    /// Largest credible |roll| and |pitch|, rad.
    pub max_roll_pitch: T,
    /// Largest credible |x|, |y|, |z| of the vessel position eta, m.
    pub max_position: T,
    /// Largest credible |u|, |v|, |w|, m/s.
    pub max_linear_rate: T,
    /// Largest credible |p|, |q|, |r|, rad/s.
    pub max_angular_rate: T,
    /// Consecutive good ticks needed before leaving a fault hold.
    pub recover_ticks: u32,
    /// Tracking supervision: a joint farther than this (plus `T_DC |alpha_dot_ref|`, the
    /// first-order lag's own following error) from its reference, rad, for longer than
    /// `following_time` is not following it (`TRACKING`).
    pub max_following_error: T,
    /// See `max_following_error`, s: longer than the joint loop takes to settle.
    pub following_time: T,
}

/// Everything the controller needs, checked by [`ControllerConfig::validate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerConfig<'a, T: Real = f64> {
    /// The TAC's dimensions.
    pub geometry: TacGeometry<T>,
    /// The crane carrying it.
    pub crane: ElbowCrane<T>,
    /// The runtime workspace (a conservative hull: every point inside is reachable).
    pub hull: ConvexHull<'a, T>,
    /// Control period, s.
    pub dt: T,
    /// PID gains (the same for the three joints).
    pub gains: PidGains<T>,
    /// The joints' motor model (eq. 58): the encoder supervision's reference, and the
    /// feed-forward's model when that is on.
    pub motor: MotorModel<T>,
    /// Model feed-forward u_ff = (alpha_ref + T_DC alpha_dot_ref) / K_DC from `motor`; off in
    /// the paper.
    pub feedforward: bool,
    /// Command limits.
    pub limits: CommandLimits<T>,
    /// Bound on |K_i * integral| per joint, rad (anti-windup backstop).
    pub integral_limit: T,
    /// Time constant of the low-pass on the measured joint rate, s.
    pub rate_filter: T,
    /// Duration of the smooth blends (engage, disengage, recovery), s.
    pub ramp_time: T,
    /// Sensor fault thresholds.
    pub faults: FaultLimits<T>,
    /// Threshold on the normalised singularity measures of J (and of the crane's J_h).
    pub singularity_threshold: T,
    /// The crane in the loop (its joints share the compensation), or none: the TAC alone, as
    /// in the paper.
    pub crane_loop: Option<CraneLoop<T>>,
    /// The load-aware mode (anti-sway of a hanging load), or none.
    pub sway: Option<SwayDamping<T>>,
}

/// Checks that `v` is finite and inside [min, max], naming `field` if not.
fn range<T: Real>(field: &'static str, v: T, min: f64, max: f64) -> Result<(), ConfigError> {
    let f = v.to_subset().unwrap_or(f64::NAN);
    if !f.is_finite() {
        Err(ConfigError::NonFinite { field })
    } else if f < min || f > max {
        Err(ConfigError::OutOfRange {
            field,
            value: f,
            min,
            max,
        })
    } else {
        Ok(())
    }
}

fn motor_field(field: &'static str) -> &'static str {
    match field {
        "k_dc" => "motor.k_dc",
        "t_dc" => "motor.t_dc",
        f => f,
    }
}

/// The paper's Table 4 gains: K_p 10, K_i 60, K_d 1.
impl<T: Real> Default for PidGains<T> {
    fn default() -> Self {
        Self {
            kp: convert(10.0),
            ki: convert(60.0),
            kd: convert(1.0),
        }
    }
}

/// The paper's motor (Table 4, eq. 58): K_DC 1, T_DC 0.2 s.
impl<T: Real> Default for MotorModel<T> {
    fn default() -> Self {
        Self {
            k_dc: T::one(),
            t_dc: convert(0.2),
        }
    }
}

impl<T: Real> MotorModel<T> {
    /// Checks K_DC in [1e-3, 1e3] and T_DC in [0, 100] s (T_DC = 0: no lag).
    pub fn validate(&self) -> Result<(), ConfigError> {
        range("k_dc", self.k_dc, 1e-3, 1e3)?;
        range("t_dc", self.t_dc, 0.0, 1e2)
    }
}

/// Commands within the Table 4 joint limits (-40 .. 70 deg), slewing at most 3 rad/s.
impl<T: Real> Default for CommandLimits<T> {
    fn default() -> Self {
        let g = TacGeometry::<T>::table4();
        Self {
            u_min: g.alpha_min(),
            u_max: g.alpha_max(),
            rate: convert(3.0),
        }
    }
}

/// Thresholds for a 1 kHz controller on a crane-mounted TAC: stale after 50 ticks; joints
/// slower than 5 rad/s (the commands slew at most 3 rad/s, Table 4 motor K_DC 1), 0.01 rad of
/// encoder noise allowed, 0.2 rad of model error, re-acquired after 100 consistent ticks; a
/// joint 0.1 rad (plus its lag) off its reference for 1 s is not following it; roll
/// or pitch over 0.6 rad; 20 good ticks to recover.
impl<T: Real> Default for FaultLimits<T> {
    fn default() -> Self {
        Self {
            stale_ticks: 50,
            alpha_tolerance: convert(0.01),
            max_joint_rate: convert(5.0),
            max_tracking_error: convert(0.2),
            reacquire_ticks: 100,
            max_roll_pitch: convert(0.6),
            max_position: convert(1.0e4),
            max_linear_rate: convert(20.0),
            max_angular_rate: convert(2.0),
            recover_ticks: 20,
            max_following_error: convert(0.1),
            following_time: convert(1.0),
        }
    }
}

impl<'a, T: Real> ControllerConfig<'a, T> {
    /// The paper's setting (Table 4): TAC and crane of Table 4, PID K_p 10, K_i 60, K_d 1, no
    /// feed-forward, commands within the joint limits, slew 3 rad/s; sample period `dt`, the
    /// given hull (e.g. `tac_kinematics::workspace::table4::hull()`).
    pub fn table4(dt: T, hull: ConvexHull<'a, T>) -> Self {
        Self {
            geometry: TacGeometry::<T>::table4(),
            crane: ElbowCrane::table4(),
            hull,
            dt,
            gains: PidGains::default(),
            motor: MotorModel::default(),
            feedforward: false,
            limits: CommandLimits::default(),
            integral_limit: convert(2.0),
            rate_filter: convert(0.01),
            ramp_time: convert(2.0),
            faults: FaultLimits::default(),
            singularity_threshold: convert(1e-3),
            crane_loop: None,
            sway: None,
        }
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ConfigError> {
        range("dt", self.dt, 1e-5, 0.1)?;
        range("gains.kp", self.gains.kp, 0.0, 1e4)?;
        range("gains.ki", self.gains.ki, 0.0, 1e5)?;
        range("gains.kd", self.gains.kd, 0.0, 1e3)?;
        self.motor.validate().map_err(|e| match e {
            ConfigError::NonFinite { field } => ConfigError::NonFinite {
                field: motor_field(field),
            },
            ConfigError::OutOfRange {
                field,
                value,
                min,
                max,
            } => ConfigError::OutOfRange {
                field: motor_field(field),
                value,
                min,
                max,
            },
            e => e,
        })?;
        let pi = core::f64::consts::PI;
        range("limits.u_min", self.limits.u_min, -pi, pi)?;
        let u_min = self.limits.u_min.to_subset().unwrap_or(-pi);
        range("limits.u_max", self.limits.u_max, u_min + 1e-6, pi)?;
        range("limits.rate", self.limits.rate, 1e-6, 1e3)?;
        range("integral_limit", self.integral_limit, 0.0, 10.0)?;
        range("rate_filter", self.rate_filter, 0.0, 10.0)?;
        range("ramp_time", self.ramp_time, 0.0, 600.0)?;
        self.validate_faults()?;
        range(
            "singularity_threshold",
            self.singularity_threshold,
            0.0,
            1.0,
        )?;
        if let Some(s) = &self.sway {
            s.validate()?;
        }
        if let Some(cl) = &self.crane_loop {
            cl.validate()?;
            self.home(cl.x_d)?;
        }
        Ok(())
    }

    /// The sensor fault thresholds (`faults.*`).
    fn validate_faults(&self) -> Result<(), ConfigError> {
        let pi = core::f64::consts::PI;
        let f = &self.faults;
        range("faults.alpha_tolerance", f.alpha_tolerance, 0.0, 1.0)?;
        range("faults.max_joint_rate", f.max_joint_rate, 1e-3, 1e3)?;
        range("faults.max_tracking_error", f.max_tracking_error, 1e-4, pi)?;
        range(
            "faults.reacquire_ticks",
            f64::from(f.reacquire_ticks),
            1.0,
            1e6,
        )?;
        range(
            "faults.max_roll_pitch",
            self.faults.max_roll_pitch,
            1e-3,
            1.5,
        )?;
        range("faults.max_position", self.faults.max_position, 1e-3, 1e8)?;
        range(
            "faults.max_linear_rate",
            self.faults.max_linear_rate,
            1e-3,
            1e3,
        )?;
        range(
            "faults.max_angular_rate",
            self.faults.max_angular_rate,
            1e-3,
            1e2,
        )?;
        range(
            "faults.stale_ticks",
            f64::from(self.faults.stale_ticks),
            1.0,
            1e6,
        )?;
        range(
            "faults.recover_ticks",
            f64::from(self.faults.recover_ticks),
            1.0,
            1e6,
        )?;
        range(
            "faults.max_following_error",
            f.max_following_error,
            1e-4,
            pi,
        )?;
        range("faults.following_time", f.following_time, 1e-3, 600.0)?;
        Ok(())
    }

    /// The home point p_d^t = [x_d, 0, 0], m, for a given x_d, checked against the hull.
    pub fn home(&self, x_d: T) -> Result<Vector3<T>, ConfigError> {
        let p = Vector3::new(x_d, T::zero(), T::zero());
        if self.hull.contains(&p) {
            Ok(p)
        } else {
            Err(ConfigError::HomeOutsideHull {
                x_d: x_d.to_subset().unwrap_or(f64::NAN),
            })
        }
    }
}

impl<T: Real> SwayDamping<T> {
    /// Checks the load-aware mode's settings: zeta in [0, 2], the offset within 5 m, the
    /// recentring time in [1, 1000] s and the observer speed in [1.1, 100].
    pub fn validate(&self) -> Result<(), ConfigError> {
        let s = self;
        range("sway.zeta", s.zeta, 0.0, 2.0)?;
        range("sway.max_offset", s.max_offset, 0.0, 5.0)?;
        range("sway.recentre_time", s.recentre_time, 1.0, 1e3)?;
        range("sway.observer_speed", s.observer_speed, 1.1, 100.0)
    }
}

impl<T: Real> CraneLoop<T> {
    /// Checks rates in (0, 1] rad/s, accelerations in (0, 10] rad/s^2, angle limits within
    /// +-2 pi with min < max, the rate damping in [0, 10] and the recentring time in
    /// [0.05, 600] s.
    pub fn validate(&self) -> Result<(), ConfigError> {
        use CraneLoopField as F;
        let check = |field: F, v: T, min: f64, max: f64| {
            let value = v.to_subset().unwrap_or(f64::NAN);
            if value.is_finite() && value >= min && value <= max {
                Ok(())
            } else {
                Err(ConfigError::CraneLoop {
                    field,
                    value,
                    min,
                    max,
                })
            }
        };
        let a = &self.actuators;
        let two_pi = 2.0 * core::f64::consts::PI;
        for k in 0..3 {
            check(F::RateMax(k), a.rate_max[k], 1e-6, 1.0)?;
            check(F::AccelMax(k), a.accel_max[k], 1e-6, 10.0)?;
            check(F::BetaMin(k), a.beta_min[k], -two_pi, two_pi)?;
            let lo = a.beta_min[k].to_subset().unwrap_or(-two_pi);
            check(F::BetaMax(k), a.beta_max[k], lo + 1e-6, two_pi)?;
        }
        check(F::RateDamping, self.rate_damping, 0.0, 10.0)?;
        check(F::RecentreTime, self.recentre_time, 0.05, 600.0)
    }
}
