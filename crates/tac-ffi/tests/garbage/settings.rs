//! Every refused setting named as in the header; garbage settings refused or built.

use super::*;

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
}
