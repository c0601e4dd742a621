//! The TAC controller (paper section 8): at a fixed rate, turns the vessel's measured motion
//! into motor commands that keep the TCP still in the Earth frame.
//!
//! - [`ControllerConfig`]: the configuration (geometry, crane, workspace hull, gains, sample
//!   period, limits, fault thresholds), with the paper's Table 4 preset; each bound is checked in
//!   one place, [`ControllerConfig::validate`].
//! - [`Prepared`]: a validated configuration with its derived constants, and [`State`]: what a
//!   controller carries between ticks. [`Prepared::process`] advances a state by one tick;
//!   [`Controller`] joins the two (`Controller::step`). Keep them apart to hold the
//!   configuration in flash and the state in RAM, or to run several states on one configuration.
//! - Beyond the paper: the crane in the loop ([`CraneLoop`]: its joints share the compensation)
//!   and the load-aware mode ([`SwayDamping`]: the TCP also damps a hanging load's sway).
//! - One tick: sensor checks; reference generation (eqs. 49-55, velocity corrected per ERRATA
//!   item 8); the mode machine; smooth engage/disengage/recovery blends ([`smoothstep`]);
//!   saturation onto the conservative workspace hull; alpha_ref = IPK (eq. 51),
//!   alpha_dot_ref = J^-1 v_ref (eq. 56); PID (eq. 57) with anti-windup and optional motor-model
//!   feed-forward. Sensor faults ([`Faults`]) hold the last good reference; compensation resumes
//!   by itself with a blend once the data are good again (the fault contract below).
//!
//! # Fault contract (for firmware integrators)
//!
//! Every [`Faults`] bit is judged afresh each tick from that tick's data: none latches. While
//! any bit but `KINEMATICS` and `TRACKING` ([`Faults::REPORTED`]) is set the controller is in
//! [`Mode::FaultHold`]: the TCP reference
//! is frozen where it was (in {t}), and with an encoder fault the motor commands are frozen at
//! their last value (the PID cannot run without a joint angle); every output stays finite and
//! within the command limits and rate limit. Compensation resumes by itself once
//! `faults.recover_ticks` consecutive ticks are clear, through a `ramp_time` blend from the held
//! reference (the PID re-initialised bumplessly: the command does not step), so the way back
//! from a fault is at most `reacquire_ticks + recover_ticks` ticks plus `ramp_time` once the
//! data are consistent (tests/suite/reacquire.rs and tests/suite/robustness.rs check this
//! bound).
//!
//! | bit | cause | controller | firmware must | resumes by itself when |
//! |---|---|---|---|---|
//! | `MRU_NON_FINITE`, `MRU_RANGE` | vessel data NaN/inf, or beyond `max_position`, `max_roll_pitch`, `max_linear_rate`, `max_angular_rate` | hold | alarm; if it lasts, brake the crane and stop the lift | the data are finite and credible |
//! | `MRU_STALE` | `mru_sequence` unchanged for more than `stale_ticks` ticks | hold | alarm; check the MRU link | the counter moves |
//! | `CRANE` | crane angles/rates NaN, inf or beyond the crane's limits | hold | alarm; crane encoders | they are finite and in range |
//! | `TARGET` | Track/Follow target NaN, inf or beyond `max_position`/`max_linear_rate` | hold (keeps the last target) | reject the operator input | a sane target arrives |
//! | `ENCODER_NON_FINITE`, `ENCODER_STALE` | TAC joint angle NaN/inf, or `encoder_sequence` frozen | hold reference and commands | alarm; the motors' own position loops hold the joints | a finite, new reading |
//! | `ALPHA_JUMP` | a reading outside the joint's travel, or farther from the last accepted one than `max_joint_rate` allows (plus `alpha_tolerance`) | hold reference and commands | alarm; count glitches (a failing encoder or cable) | a reading within reach that follows one consistent tick, or `reacquire_ticks` consistent ticks (an encoder that slipped: it is taken where it reads) |
//! | `ENCODER_TRACKING` | a reading more than `max_tracking_error` from the motor model (eq. 58) driven by the commands sent: a stuck or slipped encoder, or a jammed motor | hold reference and commands | alarm; if it lasts, brake and have the joint and encoder checked (a re-zeroed encoder) | the reading agrees with the model again |
//! | `KINEMATICS` | the saturated reference not reachable, or J near singular | holds the last reachable reference; compensation goes on | log | next tick |
//! | `TRACKING` | a joint farther than `max_following_error` plus its lag (T_DC \|alpha_dot_ref\|) from its reference for longer than `following_time` (tracking supervision: the loop is not following, whatever the mode says) | reports it; compensation goes on | alarm; if it lasts, stop the lift and check the drive (torque limit, brake, jam) | every joint within the bound (the next tick it is) |
//!
//! With the crane in the loop ([`CraneLoop`]), any bit that stops compensation also brings the
//! crane's joint-rate commands to rest within their acceleration limits; they resume with
//! compensation. The load-aware mode ([`SwayDamping`]) has no fault bit of its own: without a
//! finite, credible wire reading (or out of compensation) its TCP offset fades to zero over
//! `recentre_time` and compensation of the TCP goes on; it resumes with the next good reading.
//!
//! The controller never brakes, powers down or asks the operator: those are the firmware's,
//! as is a watchdog on the control period itself (a missed tick is not visible from inside).
//! A firmware that wants an operator acknowledgement before compensation resumes sends
//! [`Command::Off`] on a fault and waits for the operator before sending a compensating
//! command again; `Off` is always obeyed, with or without faults.
//!
//! `no_std`, no allocation, bounded work per step, no panics (proved at link time by the
//! firmware link check); generic over `f64`/`f32`. Feature `serde`: Serialize/Deserialize for
//! the configuration parts ([`PidGains`], [`MotorModel`], [`CommandLimits`], [`FaultLimits`]).
#![cfg_attr(not(test), no_std)]
#![warn(clippy::std_instead_of_core, clippy::alloc_instead_of_core)]

mod blend;
mod config;
mod controller;
mod crane_loop;
mod encoder;
mod error;
mod faults;
mod pid;
mod reference;
mod signals;
mod step;
mod sway;

pub use blend::smoothstep;
pub use config::{CommandLimits, ControllerConfig, FaultLimits, MotorModel, PidGains};
pub use controller::{Controller, JointLoop, Prepared, State};
pub use crane_loop::{
    CRANE_ACCEL_DEG_S2, CRANE_LOOP_MAX_DEG, CRANE_LOOP_MIN_DEG, CRANE_RATE_DEG_S, CraneActuators,
    CraneCommand, CraneLoop, home_point_jacobian, limit,
};
pub use error::{ConfigError, CraneLoopField};
pub use faults::Faults;
pub use reference::{reference, reference_moving, tcp_in_n};
pub use signals::{Command, Inputs, Mode, Outputs, PidTerms, Status};
pub use sway::{LoadInput, SwayDamping};
pub use tac_kinematics as kinematics;
