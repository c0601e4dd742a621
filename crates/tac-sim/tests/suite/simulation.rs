//! The closed-loop simulation: calm sea, the uncompensated error against the vessel motion at
//! the TCP computed independently, compensation in a moderate sea, reproducibility, sensor
//! faults, scenario validation, and the building blocks (statistics, motors, interpolation).
//! The crane's own tests are in `crane.rs`, the reliability ones (encoder faults, the memory
//! budget, stopping) in `reliability.rs`.

use nalgebra::Vector3;
use std::path::Path;
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::workspace::table4;
use tac_sea::{
    Discretisation, Extrapolation, SeaState, ShipParticulars, Spectrum, VesselMotion, components,
};
use tac_sim::*;

use crate::common;

use common::{run, short};

/// The scenario's vessel motion (long-crested JONSWAP, built-in vessel, heading 0, zero
/// speed) built from the sea module directly, without the simulator, stepping by `dt`.
fn synthesiser(s: &Scenario, dt: f64) -> VesselMotion {
    let sea = SeaState {
        spectrum: Spectrum::jonswap(s.sea.hs, s.sea.tp, None).unwrap(),
        heading: s.sea.heading_deg.to_radians(),
        spreading: None,
    };
    let d = Discretisation {
        frequencies: s.sea.frequencies,
        ..Discretisation::default()
    };
    let comps = components(&sea, &d, s.seed).unwrap();
    let table = ShipParticulars::supply_vessel()
        .standard_table(0.0)
        .unwrap();
    VesselMotion::new(&table, &comps, 0.0, 0.0, dt, Extrapolation::Hold).unwrap()
}

/// No waves: the vessel is still, the TCP stays at the target, both errors vanish.
#[test]
fn calm_sea_gives_zero_error() {
    let r = run(&short(0.0, 30.0));
    let m = &r.metrics;
    assert!(m.e_s.norm.max < 1e-9, "{}", m.e_s.norm.max);
    assert!(m.e_c.norm.max < 1e-9, "{}", m.e_c.norm.max);
    assert_eq!(m.saturated_time, 0.0);
    assert_eq!(m.fault_time, 0.0);
}

/// p_s^n (joints held at home) equals the vessel's motion at the TCP's on-board position,
/// computed from the synthesiser directly (`MotionState::point`, no interpolation) at the
/// knots, and the error e_s is its distance from the calm-water TCP.
#[test]
fn uncompensated_error_is_the_vessel_motion_at_the_tcp() {
    let mut s = short(2.0, 40.0);
    s.output.series_hz = 20.0; // = the knot rate: samples fall on knots
    let r = run(&s);
    // Independent: the crane's TCP on board and the synthesiser stepped at the knot rate.
    let crane = ElbowCrane::<f64>::table4();
    let t_t_b = crane.forward(&ElbowCrane::eq60_pose()).unwrap();
    let r_b = t_t_b.apply(&Vector3::new(table4::X_D, 0.0, 0.0));
    let mut vm = synthesiser(&s, 0.05);
    let calm = r_b; // vessel at rest at the origin, heading 0
    let mut worst = 0.0_f64;
    for i in 0..r.series.t.len() {
        let state = vm.state();
        assert!((state.t - r.series.t[i]).abs() < 1e-9);
        let (p, _) = state.point(&r_b);
        let p_s = Vector3::from(r.series.p_s_n[i]);
        worst = worst.max((p - p_s).norm());
        let e_s = (calm - p).norm();
        assert!((e_s - r.series.e_s[i]).abs() < 1e-9, "t {}", state.t);
        vm.step();
    }
    assert!(worst < 1e-9, "{worst}");
    assert!(r.metrics.e_s.norm.max > 0.3, "the sea must move the TCP");
}

/// A moderate sea: the compensated error is a few percent of the uncompensated one, without
/// saturation or faults.
#[test]
fn moderate_sea_is_compensated() {
    let r = run(&short(2.0, 120.0));
    let m = &r.metrics;
    assert!(m.e_s.norm.rms > 0.3);
    assert!(
        m.e_c.norm.rms < 0.03 * m.e_s.norm.rms,
        "{} vs {}",
        m.e_c.norm.rms,
        m.e_s.norm.rms
    );
    assert!(m.reduction_percent > 97.0);
    assert_eq!(m.saturated_time, 0.0);
    assert_eq!((m.non_finite_commands, m.unreachable_commands), (0, 0));
    assert_eq!(m.not_compensating_time, 0.0, "engaged before settle");
}

/// The same seed gives the same run; another seed another sea.
#[test]
fn reproducible_from_the_seed() {
    let s = short(2.5, 30.0);
    let (a, b) = (run(&s), run(&s));
    assert_eq!(a.metrics, b.metrics);
    assert_eq!(a.series, b.series);
    let mut other = s.clone();
    other.seed += 1;
    assert_ne!(run(&other).metrics.e_s, a.metrics.e_s);
}

/// With the model feed-forward the error shrinks by orders of magnitude (the PID alone lags
/// the motor); a delayed MRU makes it grow.
#[test]
fn feedforward_and_delay_change_the_error_as_expected() {
    let base = short(2.0, 60.0);
    let pid = run(&base).metrics.e_c.norm.rms;
    let mut ff = base.clone();
    ff.control.feedforward = true;
    ff.control.gains.kd = 0.0;
    let with_ff = run(&ff).metrics.e_c.norm.rms;
    assert!(with_ff < 0.05 * pid, "{with_ff} vs {pid}");
    let mut late = ff.clone();
    late.sensors.delay = 0.05;
    let delayed = run(&late).metrics.e_c.norm.rms;
    assert!(delayed > 10.0 * with_ff, "{delayed} vs {with_ff}");
}

fn faulted(kind: FaultKind, channel: Option<EtaChannel>, bias: Option<f64>) -> Metrics {
    let mut s = short(2.0, 60.0);
    s.faults.push(Fault {
        kind,
        start: 20.0,
        duration: 5.0,
        channel,
        bias,
        joint: None,
        offset_deg: None,
    });
    run(&s).metrics
}

/// Dropout, NaN burst and bias: nothing non-finite or unreachable is commanded; dropout and
/// NaN are flagged and held, then compensation resumes.
#[test]
fn sensor_faults_degrade_safely() {
    for (name, m) in [
        ("dropout", faulted(FaultKind::Dropout, None, None)),
        ("nan", faulted(FaultKind::Nan, None, None)),
        (
            "bias",
            faulted(FaultKind::Bias, Some(EtaChannel::Z), Some(0.5)),
        ),
    ] {
        assert_eq!(m.non_finite_commands, 0, "{name}");
        assert_eq!(m.unreachable_commands, 0, "{name}");
        match name {
            "dropout" | "nan" => {
                assert!(m.fault_time > 4.0, "{name}: {}", m.fault_time);
                assert!(m.not_compensating_time < 15.0, "{name}: recovers");
            }
            _ => {
                // A heave bias the controller cannot see moves the TCP by the bias.
                assert!(m.e_c.z.max > 0.45 && m.e_c.z.max < 0.6, "{}", m.e_c.z.max);
                assert_eq!(m.fault_time, 0.0);
            }
        }
    }
}

/// Unknown keys and out-of-range values name the key; a written scenario reads back equal.
#[test]
fn scenario_files_are_validated() {
    let e = Scenario::from_toml("x.toml", "[sea]\nhs = 3.0\nheigth = 2\n").unwrap_err();
    assert_eq!(e.key, "sea.heigth", "{e}");
    assert!(e.to_string().contains("heigth"), "{e}");
    // The bound is the spectrum constructor's, named with the scenario key.
    let e = Scenario::from_toml("x.toml", "[sea]\nhs = 31.0\n").unwrap_err();
    assert_eq!(e.key, "sea.hs");
    assert!(e.message.contains("[0, 30]"), "{e}");
    // Type errors name the key's full path and the line, not a value or the file.
    let e = Scenario::from_toml("x.toml", "[control.gains]\nkp = \"ten\"\n").unwrap_err();
    assert_eq!(e.key, "control.gains.kp", "{e}");
    assert_eq!((e.file.as_str(), e.line), ("x.toml", Some((2, 6))), "{e}");
    assert!(
        e.to_string()
            .starts_with("x.toml:2:6: scenario key `control.gains.kp`"),
        "{e}"
    );
    // A value out of range names the line where its key is set; a syntax error has no key.
    let e = Scenario::from_toml(
        "x.toml",
        "seed = 1
[sea]
tp = 9.0
hs = 31.0
",
    )
    .unwrap_err();
    assert_eq!(e.line, Some((4, 1)), "{e}");
    let e = Scenario::from_toml(
        "x.toml", "= 3
",
    )
    .unwrap_err();
    assert!(
        e.key.is_empty() && e.to_string().starts_with("x.toml:1:1: TOML syntax"),
        "{e}"
    );
    let e = Scenario::from_toml("x.toml", "[sea]\nhs = true\n").unwrap_err();
    assert_eq!(e.key, "sea.hs", "{e}");
    // The controller's bounds are its own (ControllerConfig::validate), under the scenario key.
    let e = Scenario::from_toml("x.toml", "[control.gains]\nki = -1.0\n").unwrap_err();
    assert_eq!(e.key, "control.gains.ki", "{e}");
    let e = Scenario::from_toml("x.toml", "[control.faults]\nrecover_ticks = 0\n").unwrap_err();
    assert_eq!(e.key, "control.faults.recover_ticks", "{e}");
    let e = Scenario::from_toml("x.toml", "[motor.model]\nk_dc = 0.0\n").unwrap_err();
    assert_eq!(e.key, "motor.model.k_dc", "{e}");
    let e = Scenario::from_toml("x.toml", "duration = -1.0\n").unwrap_err();
    assert_eq!(e.key, "duration");
    let e = Scenario::from_toml("x.toml", "[control]\nrate_hz = 1e9\n").unwrap_err();
    assert_eq!(e.key, "control.rate_hz");
    let e = Scenario::from_toml(
        "x.toml",
        "[[faults]]\nkind = \"bias\"\nstart = 1.0\nduration = 1.0\n",
    )
    .unwrap_err();
    assert_eq!(e.key, "faults[0].channel");
    let e = Scenario::from_toml("x.toml", "[sea]\nspectrum = \"bretschneider\"\n").unwrap_err();
    assert!(e.message.contains("bretschneider"), "{e}");
    let e = Scenario::from_toml("x.toml", "[sea\nhs = 1").unwrap_err();
    assert_eq!((e.file.as_str(), e.line), ("x.toml", Some((1, 5))), "{e}");

    let mut s = Scenario::paper();
    s.sea.spreading_s = Some(4.0);
    s.faults.push(Fault {
        kind: FaultKind::Bias,
        start: 1.0,
        duration: 2.0,
        channel: Some(EtaChannel::Roll),
        bias: Some(0.5),
        joint: None,
        offset_deg: None,
    });
    s.crane.path.push(CranePoint {
        t: 30.0,
        beta_deg: [-80.0, -45.0, -45.0],
    });
    let back = Scenario::from_toml("round.toml", &s.to_toml()).unwrap();
    assert_eq!(back, s);
    assert_eq!(
        Scenario::from_toml("empty.toml", "").unwrap(),
        Scenario::paper()
    );
}

/// A missing file is an error naming it, not a panic.
#[test]
fn missing_files_are_reported() {
    let mut s = short(1.0, 10.0);
    s.vessel.rao_file = Some("no/such/table.re1".into());
    let e = simulate(&s, &mut |_| {}).unwrap_err().to_string();
    assert!(e.contains("no/such/table.re1"), "{e}");
}

/// The streaming statistics against a sort of the same samples.
#[test]
fn statistics_match_a_direct_computation() {
    let mut acc = Accumulator::default();
    let xs: Vec<f64> = (0..100_000)
        .map(|i| {
            let t = f64::from(i) * 0.01;
            0.3 * t.sin() + 0.05 * (7.3 * t).cos() - 0.01
        })
        .collect();
    for &x in &xs {
        acc.add(x);
    }
    let st = acc.stat();
    let mut abs: Vec<f64> = xs.iter().map(|x| x.abs()).collect();
    abs.sort_by(f64::total_cmp);
    let p95 = abs[(0.95 * abs.len() as f64).ceil() as usize - 1];
    let rms = (xs.iter().map(|x| x * x).sum::<f64>() / xs.len() as f64).sqrt();
    assert!((st.rms - rms).abs() < 1e-12 * rms);
    assert_eq!(st.max, abs[abs.len() - 1]);
    assert!(
        st.p95 >= p95 && st.p95 <= p95 * 1.0055,
        "{} vs {p95}",
        st.p95
    );
}

/// The motors against the analytic step response of eq. (58), and their limits.
#[test]
fn motor_step_response() {
    let dt = 1e-3;
    let mut m = Motors::new([0.0; 3], 1.0, 0.2, dt, 1, None, None);
    for _ in 0..200 {
        m.step(&[0.5, -0.2, 1.0]);
    }
    let e = 1.0 - (-0.2_f64 / 0.2).exp();
    let a = m.alpha();
    assert!(
        (a[0] - 0.5 * e).abs() < 1e-12 && (a[2] - e).abs() < 1e-12,
        "{a:?}"
    );
    let mut limited = Motors::new([0.0; 3], 1.0, 0.2, dt, 4, Some(0.5), Some((-0.1, 0.3)));
    for _ in 0..100 {
        limited.step(&[1.0, -1.0, 0.02]);
    }
    let a = limited.alpha();
    assert!(
        (a[0] - 0.05).abs() < 1e-12,
        "rate limited to 0.5 rad/s: {a:?}"
    );
    for _ in 0..2000 {
        limited.step(&[1.0, -1.0, 0.02]);
    }
    let a = limited.alpha();
    assert_eq!((a[0], a[1]), (0.3, -0.1), "stops");
}

/// The interpolated motion between 20 Hz knots against the synthesiser stepped at 1 kHz.
#[test]
fn interpolation_between_knots_is_accurate() {
    let sea = SeaState {
        spectrum: Spectrum::jonswap(4.0, 8.0, None).unwrap(),
        heading: 2.0,
        spreading: None,
    };
    let comps = components(&sea, &Discretisation::default(), 3).unwrap();
    let table = ShipParticulars::supply_vessel()
        .standard_table(0.0)
        .unwrap();
    let fine = VesselMotion::new(&table, &comps, 0.3, 0.0, 1e-3, Extrapolation::Hold).unwrap();
    let coarse = VesselMotion::new(&table, &comps, 0.3, 0.0, 0.05, Extrapolation::Hold).unwrap();
    let mut src = MotionSource::synthesised(coarse, 0.3, 0.0);
    let mut fine = fine;
    let (mut worst, mut scale) = ([0.0_f64; 2], [0.0_f64; 2]);
    for i in 0..30_000 {
        let s = fine.state();
        let p = src.at(f64::from(i) * 1e-3).unwrap();
        worst[0] = worst[0].max((p.eta - s.eta).amax());
        worst[1] = worst[1].max((p.nu - s.nu).amax());
        scale[0] = scale[0].max(s.eta.fixed_rows::<5>(0).amax());
        scale[1] = scale[1].max(s.nu.amax());
        fine.step();
    }
    assert!(worst[0] < 1e-4 * scale[0], "eta {worst:?} of {scale:?}");
    assert!(worst[1] < 1e-3 * scale[1], "nu {worst:?} of {scale:?}");
}

/// A parallel sweep gives the same rows as the runs one by one, in order.
#[test]
fn sweep_is_deterministic() {
    let base = short(1.0, 20.0);
    let spec = SweepSpec {
        hs: vec![0.5, 1.5, 2.5],
        seeds: vec![1, 2],
        ..SweepSpec::default()
    };
    let scenarios = spec.scenarios(&base).unwrap();
    assert_eq!(scenarios.len(), 6);
    let par = run_all(
        &scenarios,
        &|_, _| {},
        &std::sync::atomic::AtomicBool::new(false),
    )
    .unwrap();
    for (s, m) in scenarios.iter().zip(&par) {
        assert_eq!(&run(s).metrics, m);
    }
    assert!(par[0].e_s.norm.rms < par[1].e_s.norm.rms);
}

/// The example scenarios in scenarios/ parse and resolve from a fresh clone (their files are in
/// the repository, found relative to the scenario file); the faults example runs clean of
/// non-finite and unreachable commands and flags its dropout and NaN burst.
#[test]
fn example_scenarios() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let s = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
            s.resolve()
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            if s.name == "faults" {
                let mut s = s;
                s.control.rate_hz = 500.0;
                let m = simulate(&s, &mut |_| {}).unwrap().metrics;
                assert_eq!((m.non_finite_commands, m.unreachable_commands), (0, 0));
                assert!(m.fault_time > 3.0, "{}", m.fault_time);
            }
            n += 1;
        }
    }
    assert!(n >= 3, "{n} scenarios in {}", dir.display());
}

/// A recorded motion replays as the vessel: a record of the synthesised motion at 100 Hz gives
/// the same uncompensated error as the synthesis (to the linear interpolation between samples).
#[test]
fn recorded_motion_replays() {
    let s = short(2.0, 40.0);
    let mut vm = synthesiser(&s, 0.01);
    let mut csv = String::from("t,x,y,z,phi,theta,psi,u,v,w,p,q,r\n");
    for _ in 0..=4100 {
        let st = vm.state();
        let row: Vec<String> = std::iter::once(st.t)
            .chain(st.eta.iter().copied())
            .chain(st.nu.iter().copied())
            .map(|v| v.to_string())
            .collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
        vm.step();
    }
    let dir = std::env::temp_dir().join(format!("tac-recorded-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("motion.csv"), csv).unwrap();
    let mut rec = s.clone();
    rec.vessel.motion_file = Some("motion.csv".into());
    rec.base_dir = dir.clone();
    let a = run(&s).metrics;
    let b = simulate(&rec, &mut |_| {}).unwrap().metrics;
    assert!(
        (a.e_s.norm.rms - b.e_s.norm.rms).abs() < 1e-3 * a.e_s.norm.rms,
        "{} vs {}",
        a.e_s.norm.rms,
        b.e_s.norm.rms
    );
    // Too short a record is refused, naming the span.
    let mut long = rec.clone();
    long.duration = 100.0;
    let e = simulate(&long, &mut |_| {}).unwrap_err().to_string();
    assert!(e.contains("motion_file covers"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A WAMIT table needs its ULEN: refused naming `vessel.wamit_ulen` without it, read from the
/// `.gdf` beside the `.4` when there is one, and the scenario's value wins over the `.gdf`.
#[test]
fn wamit_ulen_from_the_scenario_or_the_gdf() {
    let dir = std::env::temp_dir().join(format!("tac-ulen-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let data = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/rao/mss-fpso");
    std::fs::copy(data.join("fpso.4"), dir.join("fpso.4")).unwrap();
    let mut s = short(1.0, 10.0);
    s.base_dir = dir.clone();
    s.vessel.rao_file = Some("fpso.4".into());
    let e = tac_sim::rao_table(&s).unwrap_err().to_string();
    assert!(
        e.contains("`vessel.wamit_ulen`: ") && e.contains("fpso.4"),
        "{e}"
    );
    std::fs::write(dir.join("fpso.gdf"), "FPSO\n 100.0 9.80665\n 0 1\n 1\n").unwrap();
    let from_gdf = tac_sim::rao_table(&s).unwrap();
    s.vessel.wamit_ulen = Some(100.0);
    assert_eq!(tac_sim::rao_table(&s).unwrap(), from_gdf);
    s.vessel.wamit_ulen = Some(1.0);
    let roll = |t: &tac_sea::RaoTable| t.at(9, 10).unwrap()[3].norm();
    let one = tac_sim::rao_table(&s).unwrap();
    assert!((roll(&one) / roll(&from_gdf) - 100.0).abs() < 1e-9);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Regressions (issue 31): messages that name what is wrong, in a line one can read.
#[test]
fn messages_name_the_cause() {
    // A negative rate: 738 characters with both bounds in full decimal before.
    let e = Scenario::from_toml("neg.toml", "name = \"x\"\n[control]\nrate_hz = -5\n")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`control.rate_hz`: -5 Hz: the control rate must be a positive"),
        "{e}"
    );
    assert!(e.len() < 150, "{} characters: {e}", e.len());
    // A duration shorter than the settle time blamed `settle`, a key the user never set.
    let e = Scenario::from_toml("short.toml", "name = \"x\"\nduration = 5.0\n")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`duration`: 5 s is shorter than the settle time"),
        "{e}"
    );
    // A short motion-CSV line said "not a number".
    let header = "t,x,y,z,phi,theta,psi,u,v,w,p,q,r\n";
    let text = format!("{header}0,0,0,0,0,0,0,0,0,0,0,0,0\n1,0,0\n");
    let e = tac_sea::RecordedMotion::parse("m.csv", &text)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("m.csv:3: column `z` missing"), "{e}");
    let text = format!("{header}0,0,0,abc,0,0,0,0,0,0,0,0,0\n");
    let e = tac_sea::RecordedMotion::parse("m.csv", &text)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("m.csv:2: column `z`: `abc` is not a number"),
        "{e}"
    );
}
