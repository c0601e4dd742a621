//! The frequency-domain prediction against the time-domain simulation of the same scenario,
//! in the linear regime (no saturation), on the VERES supply vessel: head and beam seas.

use std::path::PathBuf;
use tac_operability::{LinearModel, log_grid};
use tac_sim::{Scenario, simulate};

fn veres(hs: f64, tp: f64, heading_deg: f64) -> Scenario {
    let mut s = Scenario::paper();
    s.base_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    s.vessel.rao_file = Some("data/rao/mss-supply/input.re1".into());
    s.sea.hs = hs;
    s.sea.tp = tp;
    s.sea.heading_deg = heading_deg;
    s.output.series_hz = 0.0;
    s
}

fn predicted(s: &Scenario) -> tac_operability::Prediction {
    let model = LinearModel::new(s).unwrap();
    let grid = log_grid(0.1, 8.0, 0.002);
    let rel = (s.sea.heading_deg - s.vessel.heading_deg).to_radians();
    let (sea, _) = s.sea.build().unwrap();
    model.predict(
        &model.transfer(rel, &grid),
        sea.spectrum.band(0.5, 4.0),
        |w| sea.spectrum.density(w),
    )
}

#[test]
fn screen_matches_simulation_within_5_percent_head_and_beam() {
    for (name, hs, tp, heading) in [("head", 2.0, 9.0, 180.0), ("beam", 1.0, 9.0, 90.0)] {
        let mut s = veres(hs, tp, heading);
        s.duration = 1210.0;
        let p = predicted(&s);
        let m = simulate(&s, &mut |_| {}).unwrap().metrics;
        assert_eq!(m.saturated_time, 0.0, "{name}: not linear");
        let (es, ec) = (m.e_s.norm.rms, m.e_c.norm.rms);
        println!(
            "{name}: e_s {:.4} (screen {:.4}, {:+.2} %), e_c {:.5} (screen {:.5}, {:+.2} %)",
            es,
            p.e_s_rms,
            100.0 * (p.e_s_rms / es - 1.0),
            ec,
            p.e_c_rms,
            100.0 * (p.e_c_rms / ec - 1.0)
        );
        assert!((p.e_s_rms / es - 1.0).abs() < 0.05, "{name} e_s");
        assert!((p.e_c_rms / ec - 1.0).abs() < 0.05, "{name} e_c");
    }
}

#[test]
fn screen_follows_the_mru_delay_and_rate_and_the_paper_vessel() {
    // The built-in vessel in the paper's sea below its saturation onset, then with a 20 ms
    // MRU delay (which dominates e_c), then also sampled at 100 Hz.
    let mut cases = Vec::new();
    let mut s = Scenario::paper();
    s.sea.hs = 2.5;
    s.duration = 1210.0;
    s.output.series_hz = 0.0;
    cases.push(("paper Hs 2.5", s.clone()));
    s.sensors.delay = 0.02;
    cases.push(("20 ms", s.clone()));
    // A 100 Hz MRU steps the reference every 10 ticks; the steps drive the command into its
    // slew limit (a nonlinearity the model leaves out), so the limit is lifted here.
    s.sensors.mru_rate_hz = Some(100.0);
    s.control.limits.rate = 1e3;
    cases.push(("20 ms, 100 Hz MRU", s));
    for (name, s) in cases {
        let p = predicted(&s);
        let m = simulate(&s, &mut |_| {}).unwrap().metrics;
        let (es, ec) = (m.e_s.norm.rms, m.e_c.norm.rms);
        println!(
            "{name}: e_s {es:.4} (screen {:.4}), e_c {ec:.5} (screen {:.5}, {:+.2} %), \
             max {:.5} (screen {:.5}), exit chance {:.3}, clipped {} s",
            p.e_s_rms,
            p.e_c_rms,
            100.0 * (p.e_c_rms / ec - 1.0),
            m.e_c.norm.max,
            p.e_c_max,
            p.exit_probability,
            m.clipped_time
        );
        assert!((p.e_s_rms / es - 1.0).abs() < 0.05, "{name} e_s");
        assert!((p.e_c_rms / ec - 1.0).abs() < 0.05, "{name} e_c");
        // The extreme is a random variable: within 30 % of the one realisation.
        assert!((p.e_c_max / m.e_c.norm.max - 1.0).abs() < 0.3, "{name} max");
        println!(
            "{name}: smallest workspace margin {:.3} m (screen {:.3} m)",
            m.min_margin, p.min_margin
        );
        assert!((p.min_margin - m.min_margin).abs() < 0.15, "{name} margin");
    }
}

#[test]
fn exit_chance_brackets_the_simulated_saturation_onset() {
    // The paper scenario saturates from H_s 2.88 m (tac paper's onset search, seed 2016): the
    // screen's chance of leaving the workspace in the 1190 s must rise through it.
    let at = |hs: f64| {
        let mut s = Scenario::paper();
        s.sea.hs = hs;
        predicted(&s).exit_probability
    };
    let (below, above) = (at(2.2), at(3.6));
    println!(
        "exit chance: H_s 2.2 m {below:.3}, 2.88 m {:.3}, 3.6 m {above:.3}",
        at(2.88)
    );
    assert!(below < 0.1 && above > 0.9, "{below} {above}");
}
