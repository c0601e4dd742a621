//! NULL pointers, handles not set up or of the other precision, and the status names.

use super::*;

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
