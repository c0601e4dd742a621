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
//! - One tick: sensor checks; reference generation (eqs. 49-55, velocity corrected per ERRATA
//!   item 8); the mode machine; smooth engage/disengage/recovery blends ([`smoothstep`]);
//!   saturation onto the conservative workspace hull; alpha_ref = IPK (eq. 51),
//!   alpha_dot_ref = J^-1 v_ref (eq. 56); PID (eq. 57) with anti-windup and optional motor-model
//!   feed-forward. Sensor faults ([`Faults`]) hold the last good reference; compensation resumes
//!   by itself with a blend once the data are good again.
//!
//! `no_std`, no allocation, bounded work per step, no panics (proved at link time by the
//! firmware link check); generic over `f64`/`f32`. Feature `serde`: Serialize/Deserialize for
//! the configuration parts ([`PidGains`], [`MotorModel`], [`CommandLimits`], [`FaultLimits`]).
#![cfg_attr(not(test), no_std)]
#![warn(clippy::std_instead_of_core, clippy::alloc_instead_of_core)]

mod blend;
mod config;
mod controller;
mod error;
mod faults;
mod io;
mod pid;
mod reference;
mod step;

pub use blend::smoothstep;
pub use config::{CommandLimits, ControllerConfig, FaultLimits, MotorModel, PidGains};
pub use controller::{Controller, Prepared, State};
pub use error::ConfigError;
pub use faults::Faults;
pub use io::{Command, Inputs, Mode, Outputs, PidTerms, Status};
pub use reference::{reference, reference_moving, tcp_in_n};
pub use tac_kinematics as kinematics;
