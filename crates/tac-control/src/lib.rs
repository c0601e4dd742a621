//! The TAC controller (paper section 8): at a fixed rate, turns the vessel's measured motion
//! into motor commands that keep the TCP still in the Earth frame.
//!
//! - [`ControllerConfig`]: validated configuration (geometry, crane, workspace hull, gains,
//!   sample period, limits, fault thresholds), with the paper's Table 4 preset.
//! - [`Controller::step`]: one tick. Reference generation (eqs. 49-55, velocity corrected per
//!   ERRATA item 8), saturation into the conservative workspace hull, alpha_ref = IPK (eq. 51),
//!   alpha_dot_ref = J^-1 v_ref (eq. 56), PID (eq. 57) with anti-windup, optional motor-model
//!   feed-forward, smooth engage/disengage, sensor-fault hold and recovery.
//!
//! `no_std`, no allocation, bounded work per step, no panics (proved at link time by the
//! firmware link check); generic over `f64`/`f32`.
#![cfg_attr(not(test), no_std)]
#![warn(clippy::std_instead_of_core, clippy::alloc_instead_of_core)]

mod config;
mod controller;
mod error;
mod io;
mod pid;
mod reference;

pub use config::{CommandLimits, ControllerConfig, FaultLimits, MotorModel, PidGains};
pub use controller::Controller;
pub use error::ConfigError;
pub use io::{Command, Faults, Inputs, Mode, Outputs, PidTerms, Status};
pub use reference::{reference, reference_moving, tcp_in_n};
pub use tac_kinematics as kinematics;
