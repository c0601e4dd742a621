//! The controller (tac-control) behind the C ABI: its settings as plain structs, a handle the
//! caller stores, and one step per tick, in double (`tac_controller_*`) or single precision
//! (`tac_controller_*_f32`: the Cortex-M4F's FPU).
//!
//! The TAC's geometry, the crane and the workspace hull are the paper's Table 4 and the
//! committed conservative hull (`tac_kinematics::workspace::table4`); every other setting is
//! the caller's, checked once by `tac_controller_init*` (tac-control's
//! `ControllerConfig::validate`, the field named in the `TacError`).

use crate::error::{Refusal, TacError, TacStatus, report};
use crate::signals::*;
use crate::slot::{self, Stored};
use tac_control::{
    Command, CraneActuators, CraneLoop, Inputs, LoadInput, Prepared, State, SwayDamping,
};
use tac_kinematics::Real;
use tac_kinematics::workspace::{ConvexHull, table4};

/// PID gains of eq. (57), the same for the three joints.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacPidGainsOf<T> {
    /// Proportional gain, (rad of command) / rad.
    pub kp: T,
    /// Integral gain, 1/s.
    pub ki: T,
    /// Derivative gain, s.
    pub kd: T,
}

/// The joints' motor model of eq. (58), alpha / u = K_DC / (T_DC s + 1).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacMotorOf<T> {
    /// Static gain K_DC.
    pub k_dc: T,
    /// Time constant T_DC, s.
    pub t_dc: T,
}

/// Limits on the motor command u_alpha (a position command).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacCommandLimitsOf<T> {
    /// Smallest command, rad.
    pub u_min: T,
    /// Largest command, rad.
    pub u_max: T,
    /// Largest change of the command, rad/s.
    pub rate: T,
}

/// When sensor data count as faulty (tac-control's `FaultLimits`; the fault contract).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacFaultLimitsOf<T> {
    /// A sequence counter unchanged for more ticks than this is stale.
    pub stale_ticks: u32,
    /// Encoder noise and quantisation allowed beyond the joint's possible motion, rad.
    pub alpha_tolerance: T,
    /// Largest speed a joint can reach, rad/s.
    pub max_joint_rate: T,
    /// Largest credible distance of a reading from the motor model, rad.
    pub max_tracking_error: T,
    /// Consistent readings after which a refused joint is re-acquired, ticks.
    pub reacquire_ticks: u32,
    /// Largest credible |roll| and |pitch|, rad.
    pub max_roll_pitch: T,
    /// Largest credible |x|, |y|, |z| of eta, m.
    pub max_position: T,
    /// Largest credible |u|, |v|, |w|, m/s.
    pub max_linear_rate: T,
    /// Largest credible |p|, |q|, |r|, rad/s.
    pub max_angular_rate: T,
    /// Consecutive good ticks before leaving a fault hold.
    pub recover_ticks: u32,
    /// Tracking supervision: largest following error beyond the lag, rad ...
    pub max_following_error: T,
    /// ... for longer than this, s.
    pub following_time: T,
}

/// The crane in the loop (tac-control's `CraneLoop`, its actuators' limits flattened in).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacCraneLoopOf<T> {
    /// Largest joint rate per crane joint (slew, luff, jib), rad/s.
    pub rate_max: [T; 3],
    /// Largest joint acceleration per joint, rad/s^2.
    pub accel_max: [T; 3],
    /// Smallest angle the loop may drive each joint to, rad.
    pub beta_min: [T; 3],
    /// Largest angle, rad.
    pub beta_max: [T; 3],
    /// Time constant of the TAC's recentring by the crane, s.
    pub recentre_time: T,
    /// Weight of the crane's joint rates in its damped least squares (0: all it can).
    pub rate_damping: T,
    /// The TAC home point's x_t, m.
    pub x_d: T,
}

/// The load-aware mode (tac-control's `SwayDamping`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacSwayOf<T> {
    /// Damping ratio given to the sway.
    pub zeta: T,
    /// Largest horizontal TCP offset, m.
    pub max_offset: T,
    /// Time constant of the offset's fade without a reading, s.
    pub recentre_time: T,
    /// Observer bandwidth as a multiple of the pendulum's frequency.
    pub observer_speed: T,
}

/// Everything the controller takes (tac-control's `ControllerConfig` but the geometry, the
/// crane and the hull, which are Table 4's). Fill it with `tac_controller_config_table4`, then
/// change what differs.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacControllerConfigOf<T> {
    /// Control period, s: call the step every `dt`.
    pub dt: T,
    /// PID gains.
    pub gains: TacPidGainsOf<T>,
    /// Motor model (encoder supervision, and feed-forward when on).
    pub motor: TacMotorOf<T>,
    /// 1: model feed-forward on; 0: off (the paper).
    pub feedforward: u8,
    /// Command limits.
    pub limits: TacCommandLimitsOf<T>,
    /// Bound on |K_i integral| per joint, rad.
    pub integral_limit: T,
    /// Time constant of the measured joint rate's low-pass, s.
    pub rate_filter: T,
    /// Duration of the engage, disengage and recovery blends, s.
    pub ramp_time: T,
    /// Sensor fault thresholds.
    pub faults: TacFaultLimitsOf<T>,
    /// Threshold on the normalised singularity measures of J.
    pub singularity_threshold: T,
    /// 1: the crane in the loop with `crane_loop`; 0: the TAC alone (the paper).
    pub crane_loop_enabled: u8,
    /// The crane loop's settings (read only when enabled).
    pub crane_loop: TacCraneLoopOf<T>,
    /// 1: the load-aware mode with `sway`; 0: off.
    pub sway_enabled: u8,
    /// The load-aware mode's settings (read only when enabled).
    pub sway: TacSwayOf<T>,
}

/// Settings in double precision.
pub type TacControllerConfig = TacControllerConfigOf<f64>;
/// Settings in single precision.
pub type TacControllerConfigF32 = TacControllerConfigOf<f32>;

/// Words of a double-precision controller handle (2192 bytes used: room to grow within the
/// ABI, checked when the library compiles).
pub const TAC_CONTROLLER_WORDS: usize = 320;
/// Words of a single-precision controller handle (1200 bytes used).
pub const TAC_CONTROLLER_F32_WORDS: usize = 192;

/// A controller in double precision: storage the caller owns (static, stack or member),
/// set up by `tac_controller_init`. It may be copied whole (a snapshot of the state).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct TacController {
    /// Opaque.
    pub opaque: [u64; TAC_CONTROLLER_WORDS],
}

/// A controller in single precision, set up by `tac_controller_init_f32`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct TacControllerF32 {
    /// Opaque.
    pub opaque: [u64; TAC_CONTROLLER_F32_WORDS],
}

/// What a controller handle holds.
struct Held<T: Real> {
    prepared: Prepared<'static, T>,
    state: State<T>,
}

impl Stored for Held<f64> {
    const TAG: u64 = 0x5441_4301_0000_0064;
}

impl Stored for Held<f32> {
    const TAG: u64 = 0x5441_4301_0000_0032;
}

const _: () = assert!(slot::fits::<Held<f64>>(TAC_CONTROLLER_WORDS));
const _: () = assert!(slot::fits::<Held<f32>>(TAC_CONTROLLER_F32_WORDS));

/// The scalar types of the C ABI, with what they need of the library's tables.
pub(crate) trait Scalar: Real {
    /// The committed Table 4 hull.
    fn hull() -> ConvexHull<'static, Self>;
}

impl Scalar for f64 {
    fn hull() -> ConvexHull<'static, f64> {
        table4::hull()
    }
}

impl Scalar for f32 {
    fn hull() -> ConvexHull<'static, f32> {
        table4::hull_f32()
    }
}

fn flag(field: &'static str, v: u8) -> Result<bool, Refusal> {
    match v {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(Refusal::code(field, u32::from(v), 0, 1)),
    }
}

fn table4<T: Scalar>(dt: T) -> TacControllerConfigOf<T> {
    let c = tac_control::ControllerConfig::table4(dt, T::hull());
    let cl = CraneLoop::defaults(nalgebra::convert(table4::X_D));
    let s = SwayDamping::<T>::default();
    let f = c.faults;
    TacControllerConfigOf {
        dt,
        gains: TacPidGainsOf {
            kp: c.gains.kp,
            ki: c.gains.ki,
            kd: c.gains.kd,
        },
        motor: TacMotorOf {
            k_dc: c.motor.k_dc,
            t_dc: c.motor.t_dc,
        },
        feedforward: u8::from(c.feedforward),
        limits: TacCommandLimitsOf {
            u_min: c.limits.u_min,
            u_max: c.limits.u_max,
            rate: c.limits.rate,
        },
        integral_limit: c.integral_limit,
        rate_filter: c.rate_filter,
        ramp_time: c.ramp_time,
        faults: TacFaultLimitsOf {
            stale_ticks: f.stale_ticks,
            alpha_tolerance: f.alpha_tolerance,
            max_joint_rate: f.max_joint_rate,
            max_tracking_error: f.max_tracking_error,
            reacquire_ticks: f.reacquire_ticks,
            max_roll_pitch: f.max_roll_pitch,
            max_position: f.max_position,
            max_linear_rate: f.max_linear_rate,
            max_angular_rate: f.max_angular_rate,
            recover_ticks: f.recover_ticks,
            max_following_error: f.max_following_error,
            following_time: f.following_time,
        },
        singularity_threshold: c.singularity_threshold,
        crane_loop_enabled: 0,
        crane_loop: TacCraneLoopOf {
            rate_max: cl.actuators.rate_max,
            accel_max: cl.actuators.accel_max,
            beta_min: cl.actuators.beta_min,
            beta_max: cl.actuators.beta_max,
            recentre_time: cl.recentre_time,
            rate_damping: cl.rate_damping,
            x_d: cl.x_d,
        },
        sway_enabled: 0,
        sway: TacSwayOf {
            zeta: s.zeta,
            max_offset: s.max_offset,
            recentre_time: s.recentre_time,
            observer_speed: s.observer_speed,
        },
    }
}

/// The controller a C configuration describes, checked, at joints `alpha0`.
fn build<T: Scalar>(cfg: &TacControllerConfigOf<T>, alpha0: [T; 3]) -> Result<Held<T>, Refusal> {
    let mut c = tac_control::ControllerConfig::table4(cfg.dt, T::hull());
    c.gains.kp = cfg.gains.kp;
    c.gains.ki = cfg.gains.ki;
    c.gains.kd = cfg.gains.kd;
    c.motor.k_dc = cfg.motor.k_dc;
    c.motor.t_dc = cfg.motor.t_dc;
    c.feedforward = flag("feedforward", cfg.feedforward)?;
    c.limits.u_min = cfg.limits.u_min;
    c.limits.u_max = cfg.limits.u_max;
    c.limits.rate = cfg.limits.rate;
    c.integral_limit = cfg.integral_limit;
    c.rate_filter = cfg.rate_filter;
    c.ramp_time = cfg.ramp_time;
    let (f, g) = (&mut c.faults, &cfg.faults);
    f.stale_ticks = g.stale_ticks;
    f.alpha_tolerance = g.alpha_tolerance;
    f.max_joint_rate = g.max_joint_rate;
    f.max_tracking_error = g.max_tracking_error;
    f.reacquire_ticks = g.reacquire_ticks;
    f.max_roll_pitch = g.max_roll_pitch;
    f.max_position = g.max_position;
    f.max_linear_rate = g.max_linear_rate;
    f.max_angular_rate = g.max_angular_rate;
    f.recover_ticks = g.recover_ticks;
    f.max_following_error = g.max_following_error;
    f.following_time = g.following_time;
    c.singularity_threshold = cfg.singularity_threshold;
    if flag("crane_loop_enabled", cfg.crane_loop_enabled)? {
        let l = &cfg.crane_loop;
        c.crane_loop = Some(CraneLoop {
            actuators: CraneActuators {
                rate_max: l.rate_max,
                accel_max: l.accel_max,
                beta_min: l.beta_min,
                beta_max: l.beta_max,
            },
            recentre_time: l.recentre_time,
            rate_damping: l.rate_damping,
            x_d: l.x_d,
        });
    }
    if flag("sway_enabled", cfg.sway_enabled)? {
        let s = &cfg.sway;
        c.sway = Some(SwayDamping {
            zeta: s.zeta,
            max_offset: s.max_offset,
            recentre_time: s.recentre_time,
            observer_speed: s.observer_speed,
        });
    }
    let prepared = c.prepare()?;
    let state = prepared.state_at(alpha0).map_err(|e| {
        // tac-control names the angles `alpha_now`; here they are the call's `alpha0`.
        let mut r = Refusal::from(e);
        r.field = "alpha0";
        r
    })?;
    Ok(Held { prepared, state })
}

/// One step: the inputs' codes checked, then tac-control's `Prepared::process`.
fn step<T: Real>(held: &mut Held<T>, i: &TacInputsOf<T>) -> Result<TacOutputsOf<T>, TacStatus> {
    let command = match i.command {
        TAC_COMMAND_OFF => Command::Off,
        TAC_COMMAND_HOLD_HERE => Command::HoldHere,
        TAC_COMMAND_TRACK => Command::Track(i.target_n),
        TAC_COMMAND_FOLLOW => Command::Follow {
            p_d_n: i.target_n,
            v_d_n: i.target_velocity_n,
        },
        _ => return Err(TacStatus::InvalidArgument),
    };
    let load = match i.load_present {
        0 => None,
        1 => Some(LoadInput {
            angles: i.load_angles,
            length: i.load_length,
        }),
        _ => return Err(TacStatus::InvalidArgument),
    };
    let out = held.prepared.process(
        &mut held.state,
        &Inputs {
            eta: i.eta,
            nu: i.nu,
            mru_sequence: i.mru_sequence,
            beta: i.beta,
            beta_dot: i.beta_dot,
            alpha: i.alpha,
            encoder_sequence: i.encoder_sequence,
            command,
            load,
        },
    );
    Ok(outputs(&out))
}

/// # Safety
/// `out` NULL or writable.
unsafe fn config_table4<T: Scalar>(dt: T, out: *mut TacControllerConfigOf<T>) -> TacStatus {
    // SAFETY: the caller's contract; `as_mut` takes care of NULL.
    match unsafe { out.as_mut() } {
        Some(out) => {
            *out = table4(dt);
            TacStatus::Ok
        }
        None => TacStatus::NullPointer,
    }
}

/// # Safety
/// Each pointer NULL or valid as the header states.
unsafe fn init<T: Scalar>(
    mem: *mut u64,
    cfg: *const TacControllerConfigOf<T>,
    alpha0: *const T,
    error: *mut TacError,
) -> TacStatus
where
    Held<T>: Stored,
{
    if mem.is_null() {
        return report(TacStatus::NullPointer, "controller", error);
    }
    // SAFETY: the caller's contract: NULL or a readable config (every bit pattern is valid).
    let Some(cfg) = (unsafe { cfg.as_ref() }) else {
        return report(TacStatus::NullPointer, "config", error);
    };
    // SAFETY: NULL or three readable values.
    let Some(alpha0) = (unsafe { alpha0.cast::<[T; 3]>().as_ref() }) else {
        return report(TacStatus::NullPointer, "alpha0", error);
    };
    match build(cfg, *alpha0) {
        Ok(held) => {
            // SAFETY: `mem` is a handle's words (the caller's contract) and the handle fits a
            // `Held<T>` (checked at compile time).
            unsafe { slot::put(mem, held) };
            report(TacStatus::Ok, "", error)
        }
        Err(r) => r.report(error),
    }
}

/// # Safety
/// Each pointer NULL or valid as the header states; `mem` not aliased during the call.
unsafe fn step_at<T: Real>(
    mem: *mut u64,
    inputs: *const TacInputsOf<T>,
    outputs: *mut TacOutputsOf<T>,
) -> TacStatus
where
    Held<T>: Stored,
{
    // SAFETY: NULL or readable inputs (plain numbers: every bit pattern valid).
    let Some(inputs) = (unsafe { inputs.as_ref() }) else {
        return TacStatus::NullPointer;
    };
    // SAFETY: NULL or writable outputs.
    let Some(outputs) = (unsafe { outputs.as_mut() }) else {
        return TacStatus::NullPointer;
    };
    // SAFETY: `mem` is NULL or a handle's words, exclusively ours for the call.
    let Some(held) = (unsafe { slot::get::<Held<T>>(mem) }) else {
        return if mem.is_null() {
            TacStatus::NullPointer
        } else {
            TacStatus::NotInitialised
        };
    };
    match step(held, inputs) {
        Ok(o) => {
            *outputs = o;
            TacStatus::Ok
        }
        Err(s) => s,
    }
}

/// Fills `out` with the paper's settings (Table 4: K_p 10, K_i 60, K_d 1, motor K_DC 1,
/// T_DC 0.2 s, no feed-forward, commands within the joint limits slewing at most 3 rad/s, the
/// default fault thresholds; crane loop and load-aware mode off, with their defaults filled in)
/// for the control period `dt` (s).
///
/// # Safety
/// `out` is NULL (refused) or points to a writable `TacControllerConfig`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_controller_config_table4(
    dt: f64,
    out: *mut TacControllerConfig,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { config_table4(dt, out) }
}

/// `tac_controller_config_table4` in single precision (the defaults computed in f32, as a
/// Rust firmware computes them).
///
/// # Safety
/// `out` is NULL (refused) or points to a writable `TacControllerConfigF32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_controller_config_table4_f32(
    dt: f32,
    out: *mut TacControllerConfigF32,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { config_table4(dt, out) }
}

/// Sets up `controller` from `config` with its joints at `alpha0` (3 angles, rad, within the
/// joint limits): idle, holding them. Every setting is checked; a refused one is named in
/// `*error` (which may be NULL) and `controller` is not written.
///
/// # Safety
/// `controller`, `config` and `alpha0` (3 doubles) are NULL (refused) or valid; `error` is
/// NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_controller_init(
    controller: *mut TacController,
    config: *const TacControllerConfig,
    alpha0: *const f64,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract; a TacController is the handle's words.
    unsafe { init(controller.cast(), config, alpha0, error) }
}

/// `tac_controller_init` in single precision.
///
/// # Safety
/// As `tac_controller_init`, with `alpha0` 3 floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_controller_init_f32(
    controller: *mut TacControllerF32,
    config: *const TacControllerConfigF32,
    alpha0: *const f32,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { init(controller.cast(), config, alpha0, error) }
}

/// One control tick (call every `dt`): `inputs` in, `outputs` written. The same bounded work
/// every call; faults in the data are reported in `outputs->faults` and handled by the fault
/// contract (the step is taken). `TAC_STATUS_INVALID_ARGUMENT` (a command not `TAC_COMMAND_*`,
/// `load_present` not 0 or 1), `TAC_STATUS_NULL_POINTER` and `TAC_STATUS_NOT_INITIALISED`
/// take no step and leave `outputs` as it was.
///
/// # Safety
/// `controller` is NULL, or a `TacController` (set up or not) not used by another call at the
/// same time; `inputs` and `outputs` NULL or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_controller_step(
    controller: *mut TacController,
    inputs: *const TacInputs,
    outputs: *mut TacOutputs,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { step_at(controller.cast(), inputs, outputs) }
}

/// `tac_controller_step` in single precision.
///
/// # Safety
/// As `tac_controller_step`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_controller_step_f32(
    controller: *mut TacControllerF32,
    inputs: *const TacInputsF32,
    outputs: *mut TacOutputsF32,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { step_at(controller.cast(), inputs, outputs) }
}
