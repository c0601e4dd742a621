//! The MRU's latency, rate and protocol between the vessel and the controller (issue 18):
//! the paper's scenario with a 20 ms MRU at 100 Hz, with and without the predictor, and
//! through the protocols' bytes.

use tac_sim::{MruProtocol, Scenario, simulate};

/// The paper's scenario, 300 s, with the given sensors.
fn run(
    delay: f64,
    rate_hz: Option<f64>,
    protocol: MruProtocol,
    predictor: bool,
) -> tac_sim::Metrics {
    let mut s = Scenario::paper();
    s.duration = 300.0;
    s.sensors.delay = delay;
    s.sensors.mru_rate_hz = rate_hz;
    s.sensors.protocol = protocol;
    s.sensors.predictor = predictor;
    s.sensors.mru_lever_arm_m = [12.0, -4.0, -15.0];
    s.sensors.mru_mounting_deg = [0.4, -0.6, 3.0];
    simulate(&s, &mut |_| {}).unwrap().metrics
}

#[test]
fn the_predictor_bridges_a_20_ms_mru_at_100_hz() {
    let ideal = run(0.0, None, MruProtocol::Ideal, false).e_c;
    let late = run(0.02, Some(100.0), MruProtocol::Ideal, false).e_c;
    let predicted = run(0.02, Some(100.0), MruProtocol::Ideal, true).e_c;
    eprintln!(
        "e_c RMS: no delay {:.2} mm, 20 ms at 100 Hz {:.2} mm, predicted {:.2} mm",
        ideal.norm.rms * 1e3,
        late.norm.rms * 1e3,
        predicted.norm.rms * 1e3
    );
    assert!(
        predicted.norm.rms <= 1.2 * ideal.norm.rms,
        "{} {}",
        predicted.norm.rms,
        ideal.norm.rms
    );
    assert!(
        late.norm.rms > 2.0 * ideal.norm.rms,
        "the delay costs: {}",
        late.norm.rms
    );
}

#[test]
fn km_binary_carries_the_whole_motion_through_a_lever_arm() {
    // Position, velocities and rates through the bytes, the mounting undone by tac-io.
    let ideal = run(0.02, Some(100.0), MruProtocol::Ideal, true).e_c;
    let km = run(0.02, Some(100.0), MruProtocol::Kmbinary, true).e_c;
    eprintln!(
        "e_c RMS: ideal {:.2} mm, KM Binary {:.2} mm",
        ideal.norm.rms * 1e3,
        km.norm.rms * 1e3
    );
    assert!((km.norm.rms / ideal.norm.rms - 1.0).abs() < 0.05);
}

#[test]
fn heave_and_attitude_only_protocols_compensate_the_vertical() {
    // TSS1 and EM3000 carry no surge or sway (and TSS1 no heading): the horizontal error stays,
    // the vertical is compensated as with the whole motion.
    let ideal = run(0.02, Some(100.0), MruProtocol::Ideal, true).e_c;
    for p in [MruProtocol::Tss1, MruProtocol::Em3000] {
        let e = run(0.02, Some(100.0), p, true).e_c;
        eprintln!(
            "{}: e_c RMS {:.1} mm (down {:.2} mm; ideal {:.2} mm)",
            p.as_str(),
            e.norm.rms * 1e3,
            e.z.rms * 1e3,
            ideal.z.rms * 1e3
        );
        assert!(
            e.z.rms < 1.5 * ideal.z.rms + 0.003,
            "{}: {}",
            p.as_str(),
            e.z.rms
        );
    }
}
