//! The MRU's bytes in, the controller's eta and nu out (tac-io's `MotionInput`: a protocol's
//! decoder, the sensor's mounting, the wave-frequency predictor) behind the C ABI.

use crate::error::{Refusal, TacError, TacStatus, report};
use crate::slot::{self, Stored};
use tac_io::{
    Em3000, KmBinary, MotionInput, Mounting, Nmea, NmeaSettings, PredictorConfig, Protocol,
    RollConvention, Tss1,
};
use tac_kinematics::Real;

/// `protocol`: TSS1 (heave, roll from the horizontal, pitch; no heading).
pub const TAC_PROTOCOL_TSS1: u32 = 0;
/// `protocol`: Kongsberg EM Attitude 3000.
pub const TAC_PROTOCOL_EM3000: u32 = 1;
/// `protocol`: Kongsberg KM Binary.
pub const TAC_PROTOCOL_KM_BINARY: u32 = 2;
/// `protocol`: NMEA 0183 (`$PASHR`, `$PSXN,23`, `$--HDT`), heave signs as tac-io's defaults.
pub const TAC_PROTOCOL_NMEA: u32 = 3;

/// `roll_convention`: Tait-Bryan (zyx Euler) roll.
pub const TAC_ROLL_TAIT_BRYAN: u32 = 0;
/// `roll_convention`: roll measured from the horizontal plane.
pub const TAC_ROLL_HORIZONTAL: u32 = 1;

/// The sensor's placement on the vessel (tac-io's `Mounting`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacMounting {
    /// Position in {b} (x forward, y starboard, z down), m.
    pub lever_arm_b: [f64; 3],
    /// Axes in {b} as zyx angles (roll, pitch, yaw), rad.
    pub angles_b: [f64; 3],
    /// Heading while the stream carries none (TSS1), rad.
    pub heading_fallback: f64,
    /// Latitude and longitude of the origin of {n}, rad.
    pub reference_lat_lon: [f64; 2],
}

/// The predictor's settings (tac-io's `PredictorConfig`; see its documentation).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacPredictorConfigOf<T> {
    /// Age of a sample when it reaches the controller, s.
    pub latency: T,
    /// Longest prediction, s.
    pub max_horizon: T,
    /// Time constant of the running statistics, s.
    pub memory: T,
    /// Lowest wave frequency fitted, rad/s.
    pub omega_min: T,
    /// Highest wave frequency fitted, rad/s.
    pub omega_max: T,
    /// Standard deviation of a position, m.
    pub sigma_position: T,
    /// Standard deviation of an angle, rad.
    pub sigma_angle: T,
    /// Standard deviation of a velocity, m/s.
    pub sigma_velocity: T,
    /// Standard deviation of a rate, rad/s.
    pub sigma_rate: T,
    /// Largest normalised innovation squared of an accepted measurement.
    pub gate: T,
    /// After this long with every measurement refused, a channel starts afresh, s.
    pub reacquire_time: T,
    /// Standard deviation of a sample's time, s.
    pub sigma_time: T,
}

/// What a tick gives the controller (tac-io's `Motion`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacMotionOf<T> {
    /// eta, m and rad: `TacInputs.eta`.
    pub eta: [T; 6],
    /// nu, m/s and rad/s: `TacInputs.nu`.
    pub nu: [T; 6],
    /// Samples taken: `TacInputs.mru_sequence`.
    pub sequence: u32,
    /// How far past the newest sample the motion was predicted, s.
    pub horizon: T,
}

/// What the decoder and the predictor counted.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TacCounters {
    /// Frames decoded into samples.
    pub frames: u32,
    /// Frames refused (checksum, length, a field out of its format or range).
    pub bad_frames: u32,
    /// Well-formed frames of a kind not decoded.
    pub ignored: u32,
    /// Bytes dropped while looking for a frame's start.
    pub skipped_bytes: u32,
    /// Samples the sensor marked not valid.
    pub invalid_samples: u32,
    /// Measurements the predictor's outlier gate refused.
    pub rejected: u32,
    /// Channels the predictor started afresh.
    pub resets: u32,
}

/// The predictor's settings in double precision.
pub type TacPredictorConfig = TacPredictorConfigOf<f64>;
/// The predictor's settings in single precision.
pub type TacPredictorConfigF32 = TacPredictorConfigOf<f32>;
/// A tick's motion in double precision.
pub type TacMotion = TacMotionOf<f64>;
/// A tick's motion in single precision.
pub type TacMotionF32 = TacMotionOf<f32>;

/// Words of a double-precision motion input handle (1328 bytes used).
pub const TAC_MOTION_INPUT_WORDS: usize = 192;
/// Words of a single-precision motion input handle (800 bytes used).
pub const TAC_MOTION_INPUT_F32_WORDS: usize = 128;

/// A motion input in double precision, set up by `tac_motion_input_init`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct TacMotionInput {
    /// Opaque.
    pub opaque: [u64; TAC_MOTION_INPUT_WORDS],
}

/// A motion input in single precision (the rotations and the predictor in f32), set up by
/// `tac_motion_input_init_f32`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct TacMotionInputF32 {
    /// Opaque.
    pub opaque: [u64; TAC_MOTION_INPUT_F32_WORDS],
}

impl Stored for MotionInput<f64> {
    const TAG: u64 = 0x5441_4301_0001_0064;
}

impl Stored for MotionInput<f32> {
    const TAG: u64 = 0x5441_4301_0001_0032;
}

const _: () = assert!(slot::fits::<MotionInput<f64>>(TAC_MOTION_INPUT_WORDS));
const _: () = assert!(slot::fits::<MotionInput<f32>>(TAC_MOTION_INPUT_F32_WORDS));

fn predictor<T: Real>(c: &TacPredictorConfigOf<T>) -> PredictorConfig<T> {
    PredictorConfig {
        latency: c.latency,
        max_horizon: c.max_horizon,
        memory: c.memory,
        omega_min: c.omega_min,
        omega_max: c.omega_max,
        sigma_position: c.sigma_position,
        sigma_angle: c.sigma_angle,
        sigma_velocity: c.sigma_velocity,
        sigma_rate: c.sigma_rate,
        gate: c.gate,
        reacquire_time: c.reacquire_time,
        sigma_time: c.sigma_time,
    }
}

fn build<T: Real>(
    protocol: u32,
    roll: u32,
    m: &TacMounting,
    p: &TacPredictorConfigOf<T>,
    predict: u8,
) -> Result<MotionInput<T>, Refusal> {
    let roll = match roll {
        TAC_ROLL_TAIT_BRYAN => RollConvention::TaitBryan,
        TAC_ROLL_HORIZONTAL => RollConvention::Horizontal,
        r => return Err(Refusal::code("roll_convention", r, 0, 1)),
    };
    let decoder = match protocol {
        TAC_PROTOCOL_TSS1 => Protocol::Tss1(Tss1::new()),
        TAC_PROTOCOL_EM3000 => Protocol::Em3000(Em3000::new(roll)),
        TAC_PROTOCOL_KM_BINARY => Protocol::KmBinary(KmBinary::new(roll)),
        TAC_PROTOCOL_NMEA => Protocol::Nmea(Nmea::new(NmeaSettings {
            roll_convention: roll,
            ..NmeaSettings::default()
        })),
        p => return Err(Refusal::code("protocol", p, 0, 3)),
    };
    let predict = match predict {
        0 => false,
        1 => true,
        v => return Err(Refusal::code("predict", u32::from(v), 0, 1)),
    };
    let mounting = Mounting {
        lever_arm_b: m.lever_arm_b,
        angles_b: m.angles_b,
        heading_fallback: m.heading_fallback,
        reference_lat_lon: m.reference_lat_lon,
    };
    mounting.validate()?;
    let cfg = predictor(p);
    cfg.validate()?;
    Ok(MotionInput::new(decoder, mounting, cfg, predict))
}

/// # Safety
/// As the extern functions state.
unsafe fn init<T: Real>(
    mem: *mut u64,
    protocol: u32,
    roll: u32,
    mounting: *const TacMounting,
    cfg: *const TacPredictorConfigOf<T>,
    predict: u8,
    error: *mut TacError,
) -> TacStatus
where
    MotionInput<T>: Stored,
{
    if mem.is_null() {
        return report(TacStatus::NullPointer, "motion_input", error);
    }
    // SAFETY: NULL or readable (plain numbers).
    let Some(mounting) = (unsafe { mounting.as_ref() }) else {
        return report(TacStatus::NullPointer, "mounting", error);
    };
    // SAFETY: NULL or readable (plain numbers).
    let Some(cfg) = (unsafe { cfg.as_ref() }) else {
        return report(TacStatus::NullPointer, "predictor", error);
    };
    match build(protocol, roll, mounting, cfg, predict) {
        Ok(input) => {
            // SAFETY: `mem` is a handle's words and the value fits (checked at compile time).
            unsafe { slot::put(mem, input) };
            report(TacStatus::Ok, "", error)
        }
        Err(r) => r.report(error),
    }
}

/// # Safety
/// `mem` NULL or a handle's words, exclusively ours for the call.
unsafe fn held<'a, T: Real>(mem: *mut u64) -> Result<&'a mut MotionInput<T>, TacStatus>
where
    MotionInput<T>: Stored,
{
    if mem.is_null() {
        return Err(TacStatus::NullPointer);
    }
    // SAFETY: forwarded contract.
    unsafe { slot::get::<MotionInput<T>>(mem) }.ok_or(TacStatus::NotInitialised)
}

/// # Safety
/// As the extern functions state.
unsafe fn receive<T: Real>(mem: *mut u64, t: f64, bytes: *const u8, len: usize) -> TacStatus
where
    MotionInput<T>: Stored,
{
    // SAFETY: forwarded contract.
    let input = match unsafe { held::<T>(mem) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    if !t.is_finite() {
        return TacStatus::NonFinite;
    }
    let bytes: &[u8] = if len == 0 {
        &[]
    } else if bytes.is_null() {
        return TacStatus::NullPointer;
    } else {
        // SAFETY: the caller's contract: `bytes` is readable for `len` bytes.
        unsafe { core::slice::from_raw_parts(bytes, len) }
    };
    input.receive(t, bytes);
    TacStatus::Ok
}

/// # Safety
/// As the extern functions state.
unsafe fn tick<T: Real>(mem: *mut u64, t: f64, out: *mut TacMotionOf<T>) -> TacStatus
where
    MotionInput<T>: Stored,
{
    // SAFETY: NULL or writable.
    let Some(out) = (unsafe { out.as_mut() }) else {
        return TacStatus::NullPointer;
    };
    // SAFETY: forwarded contract.
    let input = match unsafe { held::<T>(mem) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    if !t.is_finite() {
        return TacStatus::NonFinite;
    }
    let m = input.tick(t);
    *out = TacMotionOf {
        eta: m.eta,
        nu: m.nu,
        sequence: m.sequence,
        horizon: m.horizon,
    };
    TacStatus::Ok
}

/// # Safety
/// As the extern functions state.
unsafe fn counters<T: Real>(mem: *mut u64, out: *mut TacCounters) -> TacStatus
where
    MotionInput<T>: Stored,
{
    // SAFETY: NULL or writable.
    let Some(out) = (unsafe { out.as_mut() }) else {
        return TacStatus::NullPointer;
    };
    // SAFETY: forwarded contract.
    let input = match unsafe { held::<T>(mem) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    let c = input.counters();
    *out = TacCounters {
        frames: c.frames,
        bad_frames: c.bad_frames,
        ignored: c.ignored,
        skipped_bytes: c.skipped_bytes,
        invalid_samples: input.invalid_samples(),
        rejected: input.predictor().rejected(),
        resets: input.predictor().resets(),
    };
    TacStatus::Ok
}

/// # Safety
/// `out` NULL or writable.
unsafe fn predictor_default<T: Real>(latency: T, out: *mut TacPredictorConfigOf<T>) -> TacStatus {
    let c = PredictorConfig::new(latency);
    // SAFETY: the caller's contract.
    match unsafe { out.as_mut() } {
        Some(out) => {
            *out = TacPredictorConfigOf {
                latency: c.latency,
                max_horizon: c.max_horizon,
                memory: c.memory,
                omega_min: c.omega_min,
                omega_max: c.omega_max,
                sigma_position: c.sigma_position,
                sigma_angle: c.sigma_angle,
                sigma_velocity: c.sigma_velocity,
                sigma_rate: c.sigma_rate,
                gate: c.gate,
                reacquire_time: c.reacquire_time,
                sigma_time: c.sigma_time,
            };
            TacStatus::Ok
        }
        None => TacStatus::NullPointer,
    }
}

/// Fills `out` with a sensor at the vessel's origin, aligned with {b}, heading fallback
/// north, {n} at 0 deg N 0 deg E.
///
/// # Safety
/// `out` NULL (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_mounting_default(out: *mut TacMounting) -> TacStatus {
    let m = Mounting::default();
    // SAFETY: the caller's contract.
    match unsafe { out.as_mut() } {
        Some(out) => {
            *out = TacMounting {
                lever_arm_b: m.lever_arm_b,
                angles_b: m.angles_b,
                heading_fallback: m.heading_fallback,
                reference_lat_lon: m.reference_lat_lon,
            };
            TacStatus::Ok
        }
        None => TacStatus::NullPointer,
    }
}

/// Fills `out` with the predictor's defaults for a sensor `latency` s late (tac-io's
/// `PredictorConfig::new`).
///
/// # Safety
/// `out` NULL (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_predictor_config_default(
    latency: f64,
    out: *mut TacPredictorConfig,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { predictor_default(latency, out) }
}

/// `tac_predictor_config_default` in single precision.
///
/// # Safety
/// `out` NULL (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_predictor_config_default_f32(
    latency: f32,
    out: *mut TacPredictorConfigF32,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { predictor_default(latency, out) }
}

/// Sets up `input`: the `protocol`'s decoder (`TAC_PROTOCOL_*`) with its roll convention
/// (`TAC_ROLL_*`; TSS1's is fixed), the sensor's `mounting`, the predictor's settings, and
/// `predict` 1 to predict each tick's motion to the tick (0: the filtered motion at the newest
/// sample). A refused setting is named in `*error` (which may be NULL).
///
/// # Safety
/// `input`, `mounting`, `predictor` NULL (refused) or valid; `error` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_motion_input_init(
    input: *mut TacMotionInput,
    protocol: u32,
    roll_convention: u32,
    mounting: *const TacMounting,
    predictor: *const TacPredictorConfig,
    predict: u8,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe {
        init(
            input.cast(),
            protocol,
            roll_convention,
            mounting,
            predictor,
            predict,
            error,
        )
    }
}

/// `tac_motion_input_init` in single precision.
///
/// # Safety
/// As `tac_motion_input_init`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_motion_input_init_f32(
    input: *mut TacMotionInputF32,
    protocol: u32,
    roll_convention: u32,
    mounting: *const TacMounting,
    predictor: *const TacPredictorConfigF32,
    predict: u8,
    error: *mut TacError,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe {
        init(
            input.cast(),
            protocol,
            roll_convention,
            mounting,
            predictor,
            predict,
            error,
        )
    }
}

/// Feeds `len` bytes received at `t_arrival` (s, the clock of `tac_motion_input_tick`; finite)
/// to the decoder; each complete, valid sample updates the predictor. `bytes` may be NULL when
/// `len` is 0. Bad frames are counted and skipped, never an error.
///
/// # Safety
/// `input` NULL or a handle not used by another call at the same time; `bytes` readable for
/// `len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_motion_input_receive(
    input: *mut TacMotionInput,
    t_arrival: f64,
    bytes: *const u8,
    len: usize,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { receive::<f64>(input.cast(), t_arrival, bytes, len) }
}

/// `tac_motion_input_receive` in single precision.
///
/// # Safety
/// As `tac_motion_input_receive`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_motion_input_receive_f32(
    input: *mut TacMotionInputF32,
    t_arrival: f64,
    bytes: *const u8,
    len: usize,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { receive::<f32>(input.cast(), t_arrival, bytes, len) }
}

/// The vessel's motion at `t_now` (s, finite) for this tick's `TacInputs`.
///
/// # Safety
/// `input` NULL or a handle not used by another call at the same time; `out` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_motion_input_tick(
    input: *mut TacMotionInput,
    t_now: f64,
    out: *mut TacMotion,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { tick::<f64>(input.cast(), t_now, out) }
}

/// `tac_motion_input_tick` in single precision.
///
/// # Safety
/// As `tac_motion_input_tick`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_motion_input_tick_f32(
    input: *mut TacMotionInputF32,
    t_now: f64,
    out: *mut TacMotionF32,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { tick::<f32>(input.cast(), t_now, out) }
}

/// The decoder's and the predictor's counts so far.
///
/// # Safety
/// As `tac_motion_input_tick`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_motion_input_counters(
    input: *mut TacMotionInput,
    out: *mut TacCounters,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { counters::<f64>(input.cast(), out) }
}

/// `tac_motion_input_counters` in single precision.
///
/// # Safety
/// As `tac_motion_input_tick`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tac_motion_input_counters_f32(
    input: *mut TacMotionInputF32,
    out: *mut TacCounters,
) -> TacStatus {
    // SAFETY: forwarded contract.
    unsafe { counters::<f32>(input.cast(), out) }
}
