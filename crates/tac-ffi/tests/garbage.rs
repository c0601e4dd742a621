//! Every exported function called with garbage: NULL pointers, handles never set up (zeroed,
//! random words, the other precision's), NaN, infinities and out-of-range settings, codes
//! outside their sets, random bytes. Each call returns its documented status, names the field
//! where it takes a `TacError`, and writes nothing on a refusal; no call panics (a panic in an
//! `extern "C"` function aborts this test binary, so a pass is the proof).

use proptest::prelude::*;
use std::ffi::CStr;
use std::mem::MaybeUninit;
use std::ptr::{null, null_mut};
use tac_ffi::*;

const HEADER: &str = include_str!("../include/tac.h");

fn no_error() -> TacError {
    TacError {
        status: TacStatus::Ok,
        field: [0; TAC_FIELD_LEN],
        value: 0.0,
        min: 0.0,
        max: 0.0,
        arm: 0,
    }
}

fn field(e: &TacError) -> String {
    let bytes: Vec<u8> = e.field.iter().map(|&c| c as u8).collect();
    CStr::from_bytes_until_nul(&bytes)
        .expect("field is NUL-terminated")
        .to_str()
        .expect("ASCII")
        .to_owned()
}

fn config() -> TacControllerConfig {
    let mut c = MaybeUninit::uninit();
    // SAFETY: a writable config.
    let s = unsafe { tac_controller_config_table4(1e-3, c.as_mut_ptr()) };
    assert_eq!(s, TacStatus::Ok);
    // SAFETY: written by the call.
    unsafe { c.assume_init() }
}

fn config_f32() -> TacControllerConfigF32 {
    let mut c = MaybeUninit::uninit();
    // SAFETY: a writable config.
    let s = unsafe { tac_controller_config_table4_f32(1e-3, c.as_mut_ptr()) };
    assert_eq!(s, TacStatus::Ok);
    // SAFETY: written by the call.
    unsafe { c.assume_init() }
}

fn zeroed() -> Box<TacController> {
    Box::new(TacController {
        opaque: [0; TAC_CONTROLLER_WORDS],
    })
}

fn zeroed_f32() -> Box<TacControllerF32> {
    Box::new(TacControllerF32 {
        opaque: [0; TAC_CONTROLLER_F32_WORDS],
    })
}

const ALPHA0: [f64; 3] = [0.3, 0.3, 0.3];

fn controller(cfg: &TacControllerConfig) -> Box<TacController> {
    let mut c = zeroed();
    let mut e = no_error();
    // SAFETY: valid pointers.
    let s = unsafe { tac_controller_init(&mut *c, cfg, ALPHA0.as_ptr(), &mut e) };
    assert_eq!(s, TacStatus::Ok, "{}", field(&e));
    c
}

fn inputs() -> TacInputs {
    TacInputs {
        eta: [0.0; 6],
        nu: [0.0; 6],
        mru_sequence: 0,
        beta: [0.0, -0.4, -1.2],
        beta_dot: [0.0; 3],
        alpha: ALPHA0,
        encoder_sequence: 0,
        command: TAC_COMMAND_HOLD_HERE,
        target_n: [0.0; 3],
        target_velocity_n: [0.0; 3],
        load_present: 0,
        load_angles: [0.0; 2],
        load_length: 20.0,
    }
}

/// Outputs filled with a sentinel, to see that a refused step writes nothing.
fn sentinel() -> TacOutputs {
    let x = -12345.0;
    TacOutputs {
        u_alpha: [x; 3],
        alpha_ref: [x; 3],
        alpha_dot_ref: [x; 3],
        p_ref_t: [x; 3],
        beta_dot_cmd: [x; 3],
        mode: 99,
        crane_active: 99,
        crane_limited: 99,
        faults: 0xffff,
        workspace_distance: x,
        saturated_by: x,
        command_clipped: [x; 3],
        pid_p: [x; 3],
        pid_i: [x; 3],
        pid_d: [x; 3],
        pid_ff: [x; 3],
        sway_offset_n: [x; 3],
    }
}

fn all_finite(o: &TacOutputs) -> bool {
    let arrays = [
        o.u_alpha,
        o.alpha_ref,
        o.alpha_dot_ref,
        o.p_ref_t,
        o.beta_dot_cmd,
        o.command_clipped,
        o.pid_p,
        o.pid_i,
        o.pid_d,
        o.pid_ff,
        o.sway_offset_n,
    ];
    arrays.iter().flatten().all(|x| x.is_finite())
        && o.workspace_distance.is_finite()
        && o.saturated_by.is_finite()
}

/// A call with its error out-parameter, and the field its refusal must name.
type Call<'a> = (&'a str, &'a dyn Fn(&mut TacError) -> TacStatus);

#[test]
fn null_pointers_are_refused_by_every_function() {
    use TacStatus::NullPointer as N;
    let cfg = config();
    let cfg32 = config_f32();
    let mut e = no_error();
    // SAFETY: the whole test: every pointer is NULL or valid, as the header allows.
    unsafe {
        assert_eq!(tac_controller_config_table4(1e-3, null_mut()), N);
        assert_eq!(tac_controller_config_table4_f32(1e-3, null_mut()), N);
        let a = ALPHA0.as_ptr();
        let inits: [Call; 4] = [
            ("controller", &|e| {
                tac_controller_init(null_mut(), &cfg, a, e)
            }),
            ("config", &|e| {
                tac_controller_init(&mut *zeroed(), null(), a, e)
            }),
            ("alpha0", &|e| {
                tac_controller_init(&mut *zeroed(), &cfg, null(), e)
            }),
            ("alpha0", &|e| {
                tac_controller_init_f32(&mut *zeroed_f32(), &cfg32, null(), e)
            }),
        ];
        for (name, call) in inits {
            let mut e = no_error();
            let s = call(&mut e);
            assert_eq!((s, e.status, field(&e)), (N, N, name.to_owned()));
        }
        // A NULL error pointer is allowed.
        assert_eq!(
            tac_controller_init(&mut *zeroed(), &cfg, null(), null_mut()),
            N
        );
        let mut c = controller(&cfg);
        let mut out = sentinel();
        assert_eq!(tac_controller_step(null_mut(), &inputs(), &mut out), N);
        assert_eq!(tac_controller_step(&mut *c, null(), &mut out), N);
        assert_eq!(tac_controller_step(&mut *c, &inputs(), null_mut()), N);
        assert_eq!(tac_controller_step_f32(null_mut(), null(), null_mut()), N);
        assert_eq!(out, sentinel());

        let mut g = MaybeUninit::uninit();
        assert_eq!(tac_geometry_table4(null_mut()), N);
        assert_eq!(tac_geometry_table4_f32(null_mut()), N);
        assert_eq!(tac_geometry_table4(g.as_mut_ptr()), TacStatus::Ok);
        let g = g.assume_init();
        let (p, a) = ([6.5, 0.1, -0.2], [0.3, 0.4, 0.5]);
        let mut o3 = [0.0; 3];
        let mut o9 = [0.0; 9];
        let (pp, ap) = (p.as_ptr(), a.as_ptr());
        let (o3, o9) = (o3.as_mut_ptr(), o9.as_mut_ptr());
        let calls: [Call; 12] = [
            ("geometry", &|e| tac_ipk(null(), pp, o3, e)),
            ("p_c_t", &|e| tac_ipk(&g, null(), o3, e)),
            ("alpha", &|e| tac_ipk(&g, pp, null_mut(), e)),
            ("alpha", &|e| tac_fpk(&g, null(), o3, e)),
            ("p_c_t", &|e| tac_fpk(&g, ap, null_mut(), e)),
            ("p_c_t", &|e| tac_jacobian(&g, null(), ap, o9, e)),
            ("alpha", &|e| tac_jacobian(&g, pp, null(), o9, e)),
            ("j", &|e| tac_inverse_jacobian(&g, pp, ap, null_mut(), e)),
            ("geometry", &|e| tac_ipk_f32(null(), null(), null_mut(), e)),
            ("geometry", &|e| tac_fpk_f32(null(), null(), null_mut(), e)),
            ("geometry", &|e| {
                tac_jacobian_f32(null(), null(), null(), null_mut(), e)
            }),
            ("geometry", &|e| {
                tac_inverse_jacobian_f32(null(), null(), null(), null_mut(), e)
            }),
        ];
        for (name, call) in calls {
            let mut e = no_error();
            assert_eq!((call(&mut e), field(&e)), (N, name.to_owned()));
        }

        assert_eq!(tac_mounting_default(null_mut()), N);
        assert_eq!(tac_predictor_config_default(0.01, null_mut()), N);
        assert_eq!(tac_predictor_config_default_f32(0.01, null_mut()), N);
        let mut m = MaybeUninit::uninit();
        tac_mounting_default(m.as_mut_ptr());
        let m = m.assume_init();
        let mut pc = MaybeUninit::uninit();
        tac_predictor_config_default(0.01, pc.as_mut_ptr());
        let pc = pc.assume_init();
        let mut mi = Box::new(TacMotionInput {
            opaque: [0; TAC_MOTION_INPUT_WORDS],
        });
        let mut mi32 = Box::new(TacMotionInputF32 {
            opaque: [0; TAC_MOTION_INPUT_F32_WORDS],
        });
        let (mip, mi32p): (*mut TacMotionInput, *mut TacMotionInputF32) = (&mut *mi, &mut *mi32);
        let calls: [Call; 4] = [
            ("motion_input", &|e| {
                tac_motion_input_init(null_mut(), 0, 0, &m, &pc, 1, e)
            }),
            ("mounting", &|e| {
                tac_motion_input_init(mip, 0, 0, null(), &pc, 1, e)
            }),
            ("predictor", &|e| {
                tac_motion_input_init(mip, 0, 0, &m, null(), 1, e)
            }),
            ("predictor", &|e| {
                tac_motion_input_init_f32(mi32p, 0, 0, &m, null(), 1, e)
            }),
        ];
        for (name, call) in calls {
            let mut e = no_error();
            assert_eq!((call(&mut e), field(&e)), (N, name.to_owned()));
        }
        assert_eq!(
            tac_motion_input_init(&mut *mi, 0, 0, &m, &pc, 1, &mut e),
            TacStatus::Ok
        );
        assert_eq!(tac_motion_input_receive(null_mut(), 0.0, null(), 0), N);
        assert_eq!(tac_motion_input_receive(&mut *mi, 0.0, null(), 5), N);
        assert_eq!(
            tac_motion_input_receive(&mut *mi, 0.0, null(), 0),
            TacStatus::Ok
        );
        assert_eq!(tac_motion_input_tick(null_mut(), 0.0, null_mut()), N);
        assert_eq!(tac_motion_input_tick(&mut *mi, 0.0, null_mut()), N);
        assert_eq!(tac_motion_input_counters(&mut *mi, null_mut()), N);
        assert_eq!(tac_motion_input_counters_f32(null_mut(), null_mut()), N);
        assert_eq!(tac_motion_input_receive_f32(null_mut(), 0.0, null(), 0), N);
        assert_eq!(tac_motion_input_tick_f32(null_mut(), 0.0, null_mut()), N);
    }
}

#[test]
fn handles_not_set_up_or_of_the_other_precision_are_refused() {
    use TacStatus::NotInitialised as U;
    let mut out = sentinel();
    // SAFETY: the whole test: valid pointers; the handles' words are plain integers.
    unsafe {
        assert_eq!(tac_controller_step(&mut *zeroed(), &inputs(), &mut out), U);
        // An f32 controller's words in an f64 handle.
        let mut c32 = zeroed_f32();
        let mut e = no_error();
        let a32 = [0.3f32; 3];
        assert_eq!(
            tac_controller_init_f32(&mut *c32, &config_f32(), a32.as_ptr(), &mut e),
            TacStatus::Ok
        );
        let mut c64 = zeroed();
        c64.opaque[..TAC_CONTROLLER_F32_WORDS].copy_from_slice(&c32.opaque);
        assert_eq!(tac_controller_step(&mut *c64, &inputs(), &mut out), U);
        // And the other way round.
        let c = controller(&config());
        let mut back = zeroed_f32();
        back.opaque
            .copy_from_slice(&c.opaque[..TAC_CONTROLLER_F32_WORDS]);
        let mut i32_ = MaybeUninit::<TacInputsF32>::zeroed().assume_init();
        i32_.command = TAC_COMMAND_OFF;
        let mut o32 = MaybeUninit::<TacOutputsF32>::zeroed().assume_init();
        assert_eq!(tac_controller_step_f32(&mut *back, &i32_, &mut o32), U);
        let mut mi = Box::new(TacMotionInput {
            opaque: [0; TAC_MOTION_INPUT_WORDS],
        });
        let mut m = MaybeUninit::zeroed().assume_init();
        let mut k = TacCounters::default();
        assert_eq!(
            tac_motion_input_receive(&mut *mi, 0.0, [1u8].as_ptr(), 1),
            U
        );
        assert_eq!(tac_motion_input_tick(&mut *mi, 0.0, &mut m), U);
        assert_eq!(tac_motion_input_counters(&mut *mi, &mut k), U);
    }
    assert_eq!(out, sentinel());
}

/// Sets one setting of the double-precision config.
type Set = fn(&mut TacControllerConfig, f64);

/// Every floating-point setting of the config with the name a refusal gives it.
fn settings() -> Vec<(&'static str, Set)> {
    vec![
        ("dt", |c, v| c.dt = v),
        ("gains.kp", |c, v| c.gains.kp = v),
        ("gains.ki", |c, v| c.gains.ki = v),
        ("gains.kd", |c, v| c.gains.kd = v),
        ("motor.k_dc", |c, v| c.motor.k_dc = v),
        ("motor.t_dc", |c, v| c.motor.t_dc = v),
        ("limits.u_min", |c, v| c.limits.u_min = v),
        ("limits.u_max", |c, v| c.limits.u_max = v),
        ("limits.rate", |c, v| c.limits.rate = v),
        ("integral_limit", |c, v| c.integral_limit = v),
        ("rate_filter", |c, v| c.rate_filter = v),
        ("ramp_time", |c, v| c.ramp_time = v),
        ("faults.alpha_tolerance", |c, v| {
            c.faults.alpha_tolerance = v
        }),
        ("faults.max_joint_rate", |c, v| c.faults.max_joint_rate = v),
        ("faults.max_tracking_error", |c, v| {
            c.faults.max_tracking_error = v
        }),
        ("faults.max_roll_pitch", |c, v| c.faults.max_roll_pitch = v),
        ("faults.max_position", |c, v| c.faults.max_position = v),
        ("faults.max_linear_rate", |c, v| {
            c.faults.max_linear_rate = v
        }),
        ("faults.max_angular_rate", |c, v| {
            c.faults.max_angular_rate = v
        }),
        ("faults.max_following_error", |c, v| {
            c.faults.max_following_error = v
        }),
        ("faults.following_time", |c, v| c.faults.following_time = v),
        ("singularity_threshold", |c, v| c.singularity_threshold = v),
        ("crane_loop.rate_max[0]", |c, v| {
            c.crane_loop_enabled = 1;
            c.crane_loop.rate_max[0] = v
        }),
        ("crane_loop.accel_max[2]", |c, v| {
            c.crane_loop_enabled = 1;
            c.crane_loop.accel_max[2] = v
        }),
        ("crane_loop.beta_min[1]", |c, v| {
            c.crane_loop_enabled = 1;
            c.crane_loop.beta_min[1] = v
        }),
        ("crane_loop.beta_max[1]", |c, v| {
            c.crane_loop_enabled = 1;
            c.crane_loop.beta_max[1] = v
        }),
        ("crane_loop.recentre_time", |c, v| {
            c.crane_loop_enabled = 1;
            c.crane_loop.recentre_time = v
        }),
        ("crane_loop.rate_damping", |c, v| {
            c.crane_loop_enabled = 1;
            c.crane_loop.rate_damping = v
        }),
        ("sway.zeta", |c, v| {
            c.sway_enabled = 1;
            c.sway.zeta = v
        }),
        ("sway.max_offset", |c, v| {
            c.sway_enabled = 1;
            c.sway.max_offset = v
        }),
        ("sway.recentre_time", |c, v| {
            c.sway_enabled = 1;
            c.sway.recentre_time = v
        }),
        ("sway.observer_speed", |c, v| {
            c.sway_enabled = 1;
            c.sway.observer_speed = v
        }),
    ]
}

/// Initialises a fresh handle from `cfg`; the status, the error, and whether the handle was
/// written.
fn try_init(cfg: &TacControllerConfig) -> (TacStatus, TacError, bool) {
    let mut c = zeroed();
    let mut e = no_error();
    // SAFETY: valid pointers.
    let s = unsafe { tac_controller_init(&mut *c, cfg, ALPHA0.as_ptr(), &mut e) };
    (s, e, c.opaque.iter().any(|&w| w != 0))
}

#[test]
fn every_refused_setting_is_named_as_in_the_header() {
    for (name, set) in settings() {
        // The name's last part is a member of a struct in the header.
        let member = name.rsplit('.').next().unwrap().split('[').next().unwrap();
        assert!(
            HEADER.contains(&format!(" {member};")) || HEADER.contains(&format!(" {member}[")),
            "{member}"
        );
        for (v, want) in [
            (f64::NAN, TacStatus::NonFinite),
            (f64::INFINITY, TacStatus::NonFinite),
            (1e30, TacStatus::OutOfRange),
            (-1e30, TacStatus::OutOfRange),
        ] {
            let mut cfg = config();
            set(&mut cfg, v);
            let (s, e, written) = try_init(&cfg);
            assert_eq!((s, e.status), (want, want), "{name} = {v}");
            assert_eq!(field(&e), name, "{name} = {v}");
            assert!(!written, "{name} = {v}: a refused set-up wrote the handle");
            if want == TacStatus::OutOfRange {
                assert!(e.min <= e.max, "{name}: [{}, {}]", e.min, e.max);
                assert!(!(e.value >= e.min && e.value <= e.max), "{name}");
            }
        }
    }
    for (name, set) in [
        (
            "faults.stale_ticks",
            (|c, v| c.faults.stale_ticks = v) as fn(&mut TacControllerConfig, u32),
        ),
        ("faults.reacquire_ticks", |c, v| {
            c.faults.reacquire_ticks = v
        }),
        ("faults.recover_ticks", |c, v| c.faults.recover_ticks = v),
    ] {
        let mut cfg = config();
        set(&mut cfg, 0);
        let (s, e, _) = try_init(&cfg);
        assert_eq!((s, field(&e)), (TacStatus::OutOfRange, name.to_owned()));
    }
    type Flag = fn(&mut TacControllerConfig, u8);
    let flags: [(&str, Flag); 3] = [
        ("feedforward", |c, v| c.feedforward = v),
        ("crane_loop_enabled", |c, v| c.crane_loop_enabled = v),
        ("sway_enabled", |c, v| c.sway_enabled = v),
    ];
    for (name, set) in flags {
        for v in [2u8, 7, 255] {
            let mut cfg = config();
            set(&mut cfg, v);
            let (s, e, _) = try_init(&cfg);
            assert_eq!(
                (s, field(&e)),
                (TacStatus::InvalidArgument, name.to_owned())
            );
            assert_eq!((e.value, e.min, e.max), (f64::from(v), 0.0, 1.0));
        }
    }
    let mut cfg = config();
    cfg.crane_loop_enabled = 1;
    cfg.crane_loop.x_d = 20.0;
    let (s, e, _) = try_init(&cfg);
    assert_eq!(
        (s, field(&e), e.value),
        (TacStatus::HomeOutsideHull, "crane_loop.x_d".into(), 20.0)
    );
    let mut c = zeroed();
    let mut e = no_error();
    for (alpha0, name) in [
        ([0.3, f64::NAN, 0.3], "alpha0"),
        ([0.3, 0.3, 2.0], "alpha0"),
    ] {
        // SAFETY: valid pointers.
        let s = unsafe { tac_controller_init(&mut *c, &config(), alpha0.as_ptr(), &mut e) };
        assert_ne!(s, TacStatus::Ok);
        assert_eq!(field(&e), name);
    }
}

#[test]
fn status_names_cover_every_status_and_nothing_else() {
    for s in i32::MIN..=i32::MIN + 2 {
        // SAFETY: a static C string.
        let name = unsafe { CStr::from_ptr(tac_status_name(s)) };
        assert_eq!(name.to_str().unwrap(), "TAC_STATUS_UNKNOWN");
    }
    for (s, code) in [
        (TacStatus::Ok, 0),
        (TacStatus::NullPointer, 1),
        (TacStatus::NotInitialised, 2),
        (TacStatus::InvalidArgument, 3),
        (TacStatus::NonFinite, 4),
        (TacStatus::OutOfRange, 5),
        (TacStatus::HomeOutsideHull, 6),
        (TacStatus::Unreachable, 7),
        (TacStatus::Singular, 8),
    ] {
        assert_eq!(s as i32, code);
        // SAFETY: a static C string.
        let name = unsafe { CStr::from_ptr(tac_status_name(code)) }
            .to_str()
            .unwrap();
        assert!(HEADER.contains(&format!("{name} = {code},")), "{name}");
    }
    // SAFETY: a static C string.
    let name = unsafe { CStr::from_ptr(tac_status_name(9)) };
    assert_eq!(name.to_str().unwrap(), "TAC_STATUS_UNKNOWN");
}

/// Any f64, NaN and the infinities often.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -10.0..10.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => any::<u64>().prop_map(f64::from_bits),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    /// A config with garbage in some settings: built, or refused naming a setting, never
    /// half-written.
    #[test]
    fn garbage_settings_are_refused_or_built(
        picks in proptest::collection::vec((0usize..32, any_f64()), 1..4),
        flags in (0u8..4, 0u8..4, 0u8..4),
        stale in any::<u32>(),
    ) {
        let mut cfg = config();
        let all = settings();
        for &(k, v) in &picks {
            (all[k % all.len()].1)(&mut cfg, v);
        }
        (cfg.feedforward, cfg.crane_loop_enabled, cfg.sway_enabled) = flags;
        cfg.faults.stale_ticks = stale;
        let (s, e, written) = try_init(&cfg);
        match s {
            TacStatus::Ok => prop_assert!(written),
            TacStatus::NonFinite | TacStatus::OutOfRange | TacStatus::InvalidArgument
            | TacStatus::HomeOutsideHull => {
                prop_assert!(!written);
                prop_assert_eq!(e.status, s);
                let f = field(&e);
                let member = f.rsplit('.').next().unwrap().split('[').next().unwrap();
                prop_assert!(!member.is_empty() && HEADER.contains(member), "{}", f);
            }
            other => prop_assert!(false, "{:?}", other),
        }
    }

    /// Steps on garbage: a bad code takes no step and writes nothing; any other input is a
    /// step whose outputs are finite and within the command limits (faults are the fault
    /// contract's, reported in the outputs).
    #[test]
    fn steps_on_garbage_inputs_stay_finite_within_the_limits(
        ticks in proptest::collection::vec(
            (proptest::array::uniform6(any_f64()), proptest::array::uniform3(any_f64()),
             0u32..6, 0u8..3, any::<u32>(), proptest::array::uniform3(any_f64())),
            1..25),
    ) {
        let cfg = config();
        let mut c = controller(&cfg);
        for (k, (eta, alpha, command, load, seq, target)) in ticks.into_iter().enumerate() {
            let i = TacInputs {
                eta,
                alpha,
                command,
                load_present: load,
                encoder_sequence: seq,
                mru_sequence: k as u32,
                target_n: target,
                ..inputs()
            };
            let mut out = sentinel();
            // SAFETY: valid pointers.
            let s = unsafe { tac_controller_step(&mut *c, &i, &mut out) };
            if command > TAC_COMMAND_FOLLOW || load > 1 {
                prop_assert_eq!(s, TacStatus::InvalidArgument);
                prop_assert_eq!(out, sentinel());
            } else {
                prop_assert_eq!(s, TacStatus::Ok);
                prop_assert!(all_finite(&out));
                for u in out.u_alpha {
                    prop_assert!(u >= cfg.limits.u_min && u <= cfg.limits.u_max);
                }
                prop_assert!(out.mode <= TAC_MODE_RECOVERING);
                prop_assert_eq!(out.faults & !((1 << 11) - 1), 0);
            }
        }
    }

    /// The kinematics on garbage: a documented status; on success finite outputs, and IPK
    /// then FPK returns to the point.
    #[test]
    fn kinematics_on_garbage_answer_or_refuse(
        geometry in proptest::option::of(proptest::array::uniform6(any_f64())),
        p in proptest::array::uniform3(prop_oneof![3 => 4.0..9.0f64, 1 => any_f64()]),
        alpha in proptest::array::uniform3(prop_oneof![3 => -0.6..1.2f64, 1 => any_f64()]),
    ) {
        let mut g = MaybeUninit::uninit();
        // SAFETY: writable.
        unsafe { tac_geometry_table4(g.as_mut_ptr()) };
        // SAFETY: written.
        let mut g: TacGeometry = unsafe { g.assume_init() };
        let garbage = geometry.is_some();
        if let Some([l_k, l_a, l_r, l_p, lo, hi]) = geometry {
            g = TacGeometry { l_k, l_a, l_r, l_p, alpha_min: lo, alpha_max: hi };
        }
        let documented = [
            TacStatus::Ok, TacStatus::NonFinite, TacStatus::OutOfRange,
            TacStatus::Unreachable, TacStatus::Singular,
        ];
        let mut e = no_error();
        let mut a = [9.0; 3];
        let mut back = [9.0; 3];
        let mut j = [9.0; 9];
        // SAFETY: these calls: valid pointers.
        let s = unsafe { tac_ipk(&g, p.as_ptr(), a.as_mut_ptr(), &mut e) };
        prop_assert!(documented.contains(&s), "{:?}", s);
        if s == TacStatus::Ok {
            prop_assert!(a.iter().all(|x| x.is_finite()));
            // SAFETY: valid pointers.
            let s = unsafe { tac_fpk(&g, a.as_ptr(), back.as_mut_ptr(), &mut e) };
            prop_assert_eq!(s, TacStatus::Ok);
            if !garbage {
                for k in 0..3 {
                    prop_assert!((back[k] - p[k]).abs() < 1e-9);
                }
            }
        } else {
            prop_assert_eq!(a, [9.0; 3]);
            prop_assert_eq!(e.status, s);
        }
        // SAFETY: valid pointers.
        let s = unsafe { tac_jacobian(&g, p.as_ptr(), alpha.as_ptr(), j.as_mut_ptr(), &mut e) };
        prop_assert!(documented.contains(&s));
        let answered = if s == TacStatus::Ok {
            j.iter().all(|x| x.is_finite())
        } else {
            j == [9.0; 9]
        };
        prop_assert!(answered);
        // SAFETY: valid pointers.
        let s = unsafe { tac_inverse_jacobian(&g, p.as_ptr(), alpha.as_ptr(), j.as_mut_ptr(), &mut e) };
        prop_assert!(documented.contains(&s));
        let (p32, a32) = (p.map(|x| x as f32), alpha.map(|x| x as f32));
        let g32 = TacGeometryF32 {
            l_k: g.l_k as f32, l_a: g.l_a as f32, l_r: g.l_r as f32, l_p: g.l_p as f32,
            alpha_min: g.alpha_min as f32, alpha_max: g.alpha_max as f32,
        };
        let (mut o3, mut o9) = ([0f32; 3], [0f32; 9]);
        // SAFETY: these calls: valid pointers.
        unsafe {
            prop_assert!(documented.contains(&tac_ipk_f32(&g32, p32.as_ptr(), o3.as_mut_ptr(), &mut e)));
            prop_assert!(documented.contains(&tac_fpk_f32(&g32, a32.as_ptr(), o3.as_mut_ptr(), &mut e)));
            prop_assert!(documented.contains(&tac_jacobian_f32(&g32, p32.as_ptr(), a32.as_ptr(), o9.as_mut_ptr(), &mut e)));
            prop_assert!(documented.contains(&tac_inverse_jacobian_f32(&g32, p32.as_ptr(), a32.as_ptr(), o9.as_mut_ptr(), &mut e)));
        }
    }

    /// The motion input on random bytes and codes: set up or refused naming the code; any
    /// bytes taken; non-finite times refused.
    #[test]
    fn motion_input_takes_any_bytes_and_refuses_bad_codes(
        protocol in 0u32..6,
        roll in 0u32..3,
        predict in 0u8..3,
        latency in any_f64(),
        lever in any_f64(),
        chunks in proptest::collection::vec((proptest::collection::vec(any::<u8>(), 0..64), -1e3..1e5f64), 0..12),
        t_bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
    ) {
        let mut m = MaybeUninit::uninit();
        let mut pc = MaybeUninit::uninit();
        // SAFETY: these calls: valid pointers.
        let (mut m, mut pc): (TacMounting, TacPredictorConfig) = unsafe {
            tac_mounting_default(m.as_mut_ptr());
            tac_predictor_config_default(0.01, pc.as_mut_ptr());
            (m.assume_init(), pc.assume_init())
        };
        pc.latency = latency;
        m.lever_arm_b[1] = lever;
        let mut mi = Box::new(TacMotionInput { opaque: [0; TAC_MOTION_INPUT_WORDS] });
        let mut e = no_error();
        // SAFETY: valid pointers.
        let s = unsafe { tac_motion_input_init(&mut *mi, protocol, roll, &m, &pc, predict, &mut e) };
        let bad_code = protocol > 3 || roll > 1 || predict > 1;
        let bad_value = !(0.0..=10.0).contains(&latency) || !(-1e3..=1e3).contains(&lever);
        if bad_code {
            prop_assert_eq!(s, TacStatus::InvalidArgument);
            prop_assert!(["protocol", "roll_convention", "predict"].contains(&field(&e).as_str()));
        } else if bad_value {
            prop_assert!(matches!(s, TacStatus::NonFinite | TacStatus::OutOfRange));
            prop_assert!(["latency", "lever_arm_b[1]"].contains(&field(&e).as_str()), "{}", field(&e));
        } else {
            prop_assert_eq!(s, TacStatus::Ok);
        }
        let expect = if s == TacStatus::Ok { TacStatus::Ok } else { TacStatus::NotInitialised };
        let mut out = MaybeUninit::<TacMotion>::zeroed();
        let mut k = TacCounters::default();
        // SAFETY: these calls: valid pointers, `bytes` readable for its length.
        unsafe {
            for (bytes, t) in &chunks {
                prop_assert_eq!(tac_motion_input_receive(&mut *mi, *t, bytes.as_ptr(), bytes.len()), expect);
                prop_assert_eq!(tac_motion_input_tick(&mut *mi, *t, out.as_mut_ptr()), expect);
            }
            prop_assert_eq!(tac_motion_input_counters(&mut *mi, &mut k), expect);
            if s == TacStatus::Ok {
                prop_assert_eq!(tac_motion_input_receive(&mut *mi, t_bad, [0u8].as_ptr(), 1), TacStatus::NonFinite);
                prop_assert_eq!(tac_motion_input_tick(&mut *mi, t_bad, out.as_mut_ptr()), TacStatus::NonFinite);
            }
        }
    }
}
