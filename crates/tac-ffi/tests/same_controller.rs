//! The C ABI's controller is tac-control's, setting for setting: a config changed in every
//! field, set up once through `tac_controller_init` and once by hand in Rust (the fields
//! mapped here independently of the crate's own mapping), gives the same outputs bit for bit
//! over a run of a moving vessel, in both precisions; with the crane in the loop and the
//! load-aware mode on or off, and the vessel's fault thresholds across the run's motion.

use proptest::prelude::*;
use std::mem::MaybeUninit;
use tac_control::{
    Command, ControllerConfig, CraneActuators, CraneLoop, Inputs, LoadInput, SwayDamping,
};
use tac_ffi::*;
use tac_kinematics::Real;
use tac_kinematics::workspace::{ConvexHull, table4};

/// What both precisions need here.
trait Scalar: Real {
    fn hull() -> ConvexHull<'static, Self>;
    fn of(x: f64) -> Self;
}

impl Scalar for f64 {
    fn hull() -> ConvexHull<'static, f64> {
        table4::hull()
    }
    fn of(x: f64) -> Self {
        x
    }
}

impl Scalar for f32 {
    fn hull() -> ConvexHull<'static, f32> {
        table4::hull_f32()
    }
    fn of(x: f64) -> Self {
        x as f32
    }
}

/// The Rust controller from the C config, field by field.
fn by_hand<T: Scalar>(c: &TacControllerConfigOf<T>) -> ControllerConfig<'static, T> {
    let mut r = ControllerConfig::table4(c.dt, T::hull());
    r.gains.kp = c.gains.kp;
    r.gains.ki = c.gains.ki;
    r.gains.kd = c.gains.kd;
    r.motor.k_dc = c.motor.k_dc;
    r.motor.t_dc = c.motor.t_dc;
    r.feedforward = c.feedforward == 1;
    r.limits.u_min = c.limits.u_min;
    r.limits.u_max = c.limits.u_max;
    r.limits.rate = c.limits.rate;
    r.integral_limit = c.integral_limit;
    r.rate_filter = c.rate_filter;
    r.ramp_time = c.ramp_time;
    r.faults.stale_ticks = c.faults.stale_ticks;
    r.faults.alpha_tolerance = c.faults.alpha_tolerance;
    r.faults.max_joint_rate = c.faults.max_joint_rate;
    r.faults.max_tracking_error = c.faults.max_tracking_error;
    r.faults.reacquire_ticks = c.faults.reacquire_ticks;
    r.faults.max_roll_pitch = c.faults.max_roll_pitch;
    r.faults.max_position = c.faults.max_position;
    r.faults.max_linear_rate = c.faults.max_linear_rate;
    r.faults.max_angular_rate = c.faults.max_angular_rate;
    r.faults.recover_ticks = c.faults.recover_ticks;
    r.faults.max_following_error = c.faults.max_following_error;
    r.faults.following_time = c.faults.following_time;
    r.singularity_threshold = c.singularity_threshold;
    let l = &c.crane_loop;
    r.crane_loop = (c.crane_loop_enabled == 1).then_some(CraneLoop {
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
    r.sway = (c.sway_enabled == 1).then_some(SwayDamping {
        zeta: c.sway.zeta,
        max_offset: c.sway.max_offset,
        recentre_time: c.sway.recentre_time,
        observer_speed: c.sway.observer_speed,
    });
    r
}

/// Every setting scaled by its own factor in [0.9, 1.1] (counts by +0..2), flags as given.
fn perturb<T: Scalar>(c: &mut TacControllerConfigOf<T>, k: &[f64], flags: (u8, u8, u8)) {
    let mut i = 0;
    let mut s = |x: &mut T| {
        *x *= T::of(k[i % k.len()]);
        i += 1;
    };
    for x in [
        &mut c.gains.kp,
        &mut c.gains.ki,
        &mut c.gains.kd,
        &mut c.motor.k_dc,
        &mut c.motor.t_dc,
        &mut c.limits.rate,
        &mut c.integral_limit,
        &mut c.rate_filter,
        &mut c.ramp_time,
        &mut c.faults.alpha_tolerance,
        &mut c.faults.max_joint_rate,
        &mut c.faults.max_tracking_error,
        &mut c.faults.max_roll_pitch,
        &mut c.faults.max_position,
        &mut c.faults.max_linear_rate,
        &mut c.faults.max_angular_rate,
        &mut c.faults.max_following_error,
        &mut c.faults.following_time,
        &mut c.singularity_threshold,
        &mut c.crane_loop.recentre_time,
        &mut c.crane_loop.rate_damping,
        &mut c.sway.zeta,
        &mut c.sway.max_offset,
        &mut c.sway.recentre_time,
        &mut c.sway.observer_speed,
    ] {
        s(x);
    }
    for j in 0..3 {
        s(&mut c.crane_loop.rate_max[j]);
        s(&mut c.crane_loop.accel_max[j]);
    }
    // The limits narrowed, so both ends stay valid.
    c.limits.u_min *= T::of(0.9 + 0.1 * k[0].fract().abs());
    c.limits.u_max *= T::of(0.9 + 0.1 * k[1].fract().abs());
    c.faults.stale_ticks += (k[2] * 10.0) as u32 % 3;
    c.faults.reacquire_ticks += (k[3] * 10.0) as u32 % 3;
    c.faults.recover_ticks += (k[4] * 10.0) as u32 % 3;
    // The vessel's thresholds across the run's own motion (heave 0.8 m at 0.63 m/s, roll
    // 0.05 rad at 0.039 rad/s), so that where each one lies decides when faults are raised.
    let u = |j: usize| (k[j] - 0.9) * 5.0;
    c.faults.max_position = T::of(0.5 + 0.5 * u(5));
    c.faults.max_linear_rate = T::of(0.4 + 0.4 * u(6));
    c.faults.max_roll_pitch = T::of(0.03 + 0.03 * u(7));
    c.faults.max_angular_rate = T::of(0.025 + 0.02 * u(8));
    (c.feedforward, c.crane_loop_enabled, c.sway_enabled) = flags;
}

/// The inputs of tick `n`: a rolling, heaving vessel, the crane still, a load swinging.
fn inputs_at<T: Scalar>(n: usize, alpha: [T; 3]) -> TacInputsOf<T> {
    let t = n as f64 * 1e-3;
    let w = 2.0 * std::f64::consts::PI / 8.0;
    let s = (w * t).sin();
    TacInputsOf {
        eta: [0.0, 0.0, 0.8 * s, 0.05 * s, 0.02 * (w * t).cos(), 0.1].map(T::of),
        nu: [
            0.0,
            0.0,
            0.8 * w * (w * t).cos(),
            0.05 * w * (w * t).cos(),
            0.0,
            0.0,
        ]
        .map(T::of),
        mru_sequence: (n / 10) as u32,
        beta: [0.0, -0.5, -1.3].map(T::of),
        beta_dot: [T::of(0.0); 3],
        alpha,
        encoder_sequence: n as u32,
        command: if n < 50 {
            TAC_COMMAND_OFF
        } else {
            TAC_COMMAND_HOLD_HERE
        },
        target_n: [T::of(0.0); 3],
        target_velocity_n: [T::of(0.0); 3],
        load_present: 1,
        load_angles: [0.02 * s, -0.01 * s].map(T::of),
        load_length: T::of(20.0),
    }
}

fn command<T: Copy>(i: &TacInputsOf<T>) -> Command<T> {
    match i.command {
        TAC_COMMAND_OFF => Command::Off,
        TAC_COMMAND_HOLD_HERE => Command::HoldHere,
        TAC_COMMAND_TRACK => Command::Track(i.target_n),
        _ => Command::Follow {
            p_d_n: i.target_n,
            v_d_n: i.target_velocity_n,
        },
    }
}

/// Runs `ticks` through the C ABI (`init`, `step`) and through tac-control; every output
/// equal.
fn same_run<T: Scalar, H>(
    cfg: &TacControllerConfigOf<T>,
    mut handle: H,
    init: unsafe extern "C" fn(
        *mut H,
        *const TacControllerConfigOf<T>,
        *const T,
        *mut TacError,
    ) -> TacStatus,
    step: unsafe extern "C" fn(*mut H, *const TacInputsOf<T>, *mut TacOutputsOf<T>) -> TacStatus,
    ticks: usize,
) -> Result<(), TestCaseError> {
    let alpha0 = [T::of(0.3); 3];
    let mut e = MaybeUninit::<TacError>::zeroed();
    // SAFETY: valid pointers.
    let s = unsafe { init(&mut handle, cfg, alpha0.as_ptr(), e.as_mut_ptr()) };
    let rust = by_hand(cfg).prepare();
    prop_assert_eq!(s == TacStatus::Ok, rust.is_ok());
    let Ok(prepared) = rust else {
        return Ok(());
    };
    let mut state = prepared.state_at(alpha0).unwrap();
    let mut alpha = alpha0;
    for n in 0..ticks {
        let i = inputs_at(n, alpha);
        let mut out = MaybeUninit::<TacOutputsOf<T>>::zeroed();
        // SAFETY: valid pointers.
        let status = unsafe { step(&mut handle, &i, out.as_mut_ptr()) };
        prop_assert_eq!(status, TacStatus::Ok);
        // SAFETY: written by the step.
        let out = unsafe { out.assume_init() };
        let r = prepared.process(
            &mut state,
            &Inputs {
                eta: i.eta,
                nu: i.nu,
                mru_sequence: i.mru_sequence,
                beta: i.beta,
                beta_dot: i.beta_dot,
                alpha: i.alpha,
                encoder_sequence: i.encoder_sequence,
                command: command(&i),
                load: Some(LoadInput {
                    angles: i.load_angles,
                    length: i.load_length,
                }),
            },
        );
        prop_assert_eq!(out.u_alpha, r.u_alpha, "tick {}", n);
        prop_assert_eq!(out.alpha_ref, r.alpha_ref);
        prop_assert_eq!(out.alpha_dot_ref, r.alpha_dot_ref);
        prop_assert_eq!(out.p_ref_t, r.p_ref_t);
        prop_assert_eq!(out.beta_dot_cmd, r.beta_dot_cmd);
        prop_assert_eq!(out.mode, r.status.mode.code());
        prop_assert_eq!(out.faults, r.status.faults.bits());
        prop_assert_eq!(out.sway_offset_n, r.status.sway_offset);
        prop_assert_eq!(out.pid_i, r.status.pid.map(|p| p.i));
        prop_assert_eq!(out.command_clipped, r.status.command_clipped);
        // The joints follow their commands (a first-order lag of 0.2 s at 1 kHz).
        for (a, u) in alpha.iter_mut().zip(r.u_alpha) {
            *a += (u - *a) * T::of(1e-3 / 0.2);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn the_c_controller_is_tac_controls_setting_for_setting(
        k in proptest::collection::vec(0.9..1.1f64, 31),
        flags in (0u8..2, 0u8..2, 0u8..2),
    ) {
        let mut c = MaybeUninit::uninit();
        let mut c32 = MaybeUninit::uninit();
        // SAFETY: writable configs, written by the calls.
        let (mut c, mut c32) = unsafe {
            tac_controller_config_table4(1e-3, c.as_mut_ptr());
            tac_controller_config_table4_f32(1e-3, c32.as_mut_ptr());
            (c.assume_init(), c32.assume_init())
        };
        perturb(&mut c, &k, flags);
        perturb(&mut c32, &k, flags);
        same_run(
            &c,
            TacController { opaque: [0; TAC_CONTROLLER_WORDS] },
            tac_controller_init,
            tac_controller_step,
            600,
        )?;
        same_run(
            &c32,
            TacControllerF32 { opaque: [0; TAC_CONTROLLER_F32_WORDS] },
            tac_controller_init_f32,
            tac_controller_step_f32,
            600,
        )?;
    }
}
