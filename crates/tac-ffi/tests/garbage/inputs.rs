//! Garbage inputs to the step, the kinematics and the motion input.

use super::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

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
