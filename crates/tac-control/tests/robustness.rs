//! The controller under hostile inputs: any bit pattern in every input, sensor faults, and the
//! way back to compensation.

mod common;

use common::*;
use nalgebra::Vector3;
use proptest::prelude::*;
use tac_control::*;
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::workspace::table4;

#[allow(
    clippy::needless_range_loop,
    reason = "three parallel per-joint arrays"
)]
fn assert_sane(out: &Outputs<f64>, prev_u: &[f64; 3], cfg: &ControllerConfig<'static, f64>) {
    let all = out
        .u_alpha
        .iter()
        .chain(&out.alpha_ref)
        .chain(&out.alpha_dot_ref)
        .chain(&out.p_ref_t);
    for x in all {
        assert!(x.is_finite(), "non-finite output {out:?}");
    }
    for k in 0..3 {
        assert!(
            out.u_alpha[k] >= cfg.limits.u_min && out.u_alpha[k] <= cfg.limits.u_max,
            "{out:?}"
        );
        assert!(
            (out.u_alpha[k] - prev_u[k]).abs() <= cfg.limits.rate * cfg.dt * (1.0 + 1e-9) + 1e-15
        );
        assert!(
            out.alpha_ref[k] >= cfg.geometry.alpha_min() - 1e-9
                && out.alpha_ref[k] <= cfg.geometry.alpha_max() + 1e-9
        );
    }
    assert!(
        cfg.hull.plane_distance(&Vector3::from(out.p_ref_t)) <= 1e-9,
        "reference outside the hull"
    );
    assert!(cfg.geometry.ipk(&Vector3::from(out.p_ref_t)).is_ok());
    assert!(out.status.workspace_distance.is_finite() && out.status.saturated_by.is_finite());
}

/// A value that is sometimes sane, sometimes any f64 bit pattern (NaN, inf, subnormal, huge).
fn wild(sane: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => Just(sane),
        2 => (-1.0..1.0f64).prop_map(move |d| sane + d),
        1 => any::<u64>().prop_map(f64::from_bits),
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(f64::MIN_POSITIVE / 3.0), Just(1e300), Just(-1e300)],
    ]
}

fn wild_inputs() -> impl Strategy<Value = Inputs<f64>> {
    let six = |s: [f64; 6]| {
        [
            wild(s[0]),
            wild(s[1]),
            wild(s[2]),
            wild(s[3]),
            wild(s[4]),
            wild(s[5]),
        ]
    };
    let three = |s: [f64; 3]| [wild(s[0]), wild(s[1]), wild(s[2])];
    let beta: [f64; 3] = ElbowCrane::<f64>::eq60_pose().into();
    (
        six([0.1, -0.2, 0.5, 0.03, -0.02, 0.3]),
        six([0.1, 0.0, 0.2, 0.01, 0.01, 0.0]),
        three(beta),
        three([0.0; 3]),
        three([0.34, 0.34, 0.34]),
        (
            any::<u32>(),
            any::<u32>(),
            0u8..4,
            three([-20.7, 13.6, -36.0]),
        ),
    )
        .prop_map(
            |(eta, nu, beta, beta_dot, alpha, (mru, enc, c, target))| Inputs {
                eta,
                nu,
                mru_sequence: mru % 4,
                beta,
                beta_dot,
                alpha,
                encoder_sequence: enc % 4,
                command: match c {
                    0 => Command::Off,
                    1 => Command::HoldHere,
                    _ => Command::Track(target),
                },
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// 200 runs x 600 ticks = 120,000 ticks of hostile inputs: every output finite and within
    /// its limits, the reference always reachable.
    #[test]
    fn hostile_inputs_give_safe_outputs(seq in proptest::collection::vec(wild_inputs(), 600)) {
        let cfg = config();
        let mut ctl = Controller::new(cfg, [0.34; 3]).unwrap();
        let mut prev = [0.34; 3];
        for inp in &seq {
            let out = ctl.step(inp);
            assert_sane(&out, &prev, &cfg);
            prev = out.u_alpha;
        }
    }
}

/// Faults: a NaN burst, a stale motion sensor and a jump in alpha each put the controller in a
/// hold with finite, limited outputs; it recovers and compensates again when data are good.
#[test]
fn faults_hold_and_recover() {
    let cfg = config();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let mut prev = ctl
        .step(&inputs(0.0, 0.5, alpha, 0, Command::HoldHere))
        .u_alpha;
    let mut seq = 1u32;
    let mut modes = Vec::new();
    for i in 1..30_000u32 {
        let t = f64::from(i) * DT;
        let mut inp = inputs(t, 0.5, alpha, seq, Command::HoldHere);
        match i {
            5_000..5_100 => inp.eta[2] = f64::NAN,  // NaN burst
            10_000..10_200 => inp.mru_sequence = 7, // stale motion sensor
            15_000 => inp.alpha[1] += 0.3,          // encoder glitch
            20_000..20_050 => inp.nu[3] = f64::INFINITY,
            _ => {}
        }
        if !(10_000..10_200).contains(&i) {
            seq = seq.wrapping_add(1);
        }
        let out = ctl.step(&inp);
        assert_sane(&out, &prev, &cfg);
        prev = out.u_alpha;
        plant(&mut alpha, &out.u_alpha, DT);
        if modes.last() != Some(&out.status.mode) {
            modes.push(out.status.mode);
        }
        if (5_000..5_100).contains(&i) {
            assert!(out.status.faults.intersects(Faults::MRU_NON_FINITE));
            assert_eq!(out.status.mode, Mode::FaultHold);
        }
        if i == 10_199 {
            assert!(out.status.faults.intersects(Faults::MRU_STALE));
        }
        if i == 15_000 {
            assert!(out.status.faults.intersects(Faults::ALPHA_JUMP));
        }
    }
    assert_eq!(ctl.mode(), Mode::Compensating, "modes {modes:?}");
    assert!(
        modes.iter().filter(|m| **m == Mode::FaultHold).count() >= 3,
        "{modes:?}"
    );
    assert!(modes.contains(&Mode::Recovering));
}
