//! Every `[sea]` spectrum kind from TOML: parsed, checked with the key named, run, labelled.

use tac_sim::{Scenario, SweepSpec, simulate};

fn scenario(sea: &str) -> Result<Scenario, String> {
    let text = format!("duration = 11.0\nsettle = 1.0\n[sea]\n{sea}");
    let s = Scenario::from_toml("sea.toml", &text).map_err(|e| e.to_string())?;
    s.validate().map_err(|e| e.to_string())?;
    Ok(s)
}

#[test]
fn every_kind_runs_and_labels_its_sea() {
    let oh = "spectrum = \"ochi-hubble\"\n[sea.ochi_hubble]\nhs = [1.0, 2.0]\ntp = [6.0, 12.0]\nlambda = [2.0, 3.0]\n";
    let table = "spectrum = \"table\"\nheading_deg = 45.0\n[sea.table]\nomega = [0.4, 0.6, 0.8, 1.0]\ndensity = [0.0, 0.5, 0.3, 0.0]\n";
    let directional = "spectrum = \"table\"\n[sea.table]\nomega = [0.4, 0.6, 0.8]\ntheta_deg = [0.0, 90.0, 180.0, 270.0]\ndensity = [0, 0, 0, 0, 0.2, 0.1, 0.0, 0.1, 0, 0, 0, 0]\n";
    for (sea, hs) in [
        ("spectrum = \"torsethaugen\"\nhs = 2.0\ntp = 8.0\n", 2.0),
        (oh, 5f64.sqrt()),
        // m0 by the trapezoid: 0.2 (0.5 / 2 + 0.8 / 2 + 0.3 / 2) = 0.16 m^2.
        (table, 4.0 * 0.16f64.sqrt()),
        // S at the middle frequency: (0.2 + 0.1 + 0 + 0.1) pi/2 = 0.2 pi; the trapezoid over
        // omega: 0.2 (0.2 pi / 2 + 0.2 pi / 2) = 0.04 pi.
        (
            directional,
            4.0 * (0.2 * 0.2 * std::f64::consts::PI * 2.0 / 2.0).sqrt(),
        ),
    ] {
        let s = scenario(sea).unwrap();
        let back = Scenario::from_toml("back.toml", &s.to_toml()).unwrap();
        assert_eq!(back, s);
        let r = simulate(&s, &mut |_| {}).unwrap();
        assert!(
            (r.metrics.hs / hs - 1.0).abs() < 1e-9,
            "{sea}: {} vs {hs}",
            r.metrics.hs
        );
        assert!(r.metrics.e_s.norm.rms > 0.0);
    }
}

#[test]
fn missing_and_bad_tables_name_the_key() {
    let e = scenario("spectrum = \"ochi-hubble\"\n").unwrap_err();
    assert!(e.contains("`sea.ochi_hubble`"), "{e}");
    let e = scenario("spectrum = \"table\"\n").unwrap_err();
    assert!(e.contains("`sea.table`"), "{e}");
    let e =
        scenario("spectrum = \"table\"\n[sea.table]\nomega = [0.5, 0.4]\ndensity = [1.0, 1.0]\n")
            .unwrap_err();
    assert!(e.contains("`sea.table.omega"), "{e}");
    let e = scenario("spectrum = \"ochi-hubble\"\n[sea.ochi_hubble]\nhs = [1.0, 2.0]\ntp = [6.0, 12.0]\nlambda = [0.0, 3.0]\n").unwrap_err();
    assert!(e.contains("`sea.ochi_hubble.lambda`"), "{e}");
    let e = scenario("spectrum = \"torsethaugen\"\ngamma = 3.3\n").unwrap_err();
    assert!(e.contains("`sea.gamma`"), "{e}");
}

#[test]
fn steep_seas_warn_refuse_or_pass_as_asked() {
    let s = scenario("hs = 6.0\ntp = 6.0\n").unwrap();
    assert!(s.steepness_warning().unwrap().contains("steepness"));
    let e = scenario("hs = 6.0\ntp = 6.0\nsteepness = \"error\"\n").unwrap_err();
    assert!(
        e.contains("`sea.steepness`") && e.contains("sea.toml:"),
        "{e}"
    );
    let s = scenario("hs = 6.0\ntp = 6.0\nsteepness = \"ignore\"\n").unwrap();
    assert!(s.steepness_warning().is_none());
    assert!(Scenario::paper().steepness_warning().is_none());
}

#[test]
fn sweeps_over_hs_need_a_parametric_sea() {
    let s =
        scenario("spectrum = \"table\"\n[sea.table]\nomega = [0.4, 0.6]\ndensity = [0.1, 0.1]\n")
            .unwrap();
    let spec = SweepSpec {
        hs: vec![1.0, 2.0],
        ..SweepSpec::default()
    };
    let e = spec.scenarios(&s).unwrap_err().to_string();
    assert!(e.contains("`sea.spectrum`"), "{e}");
    let seeds = SweepSpec {
        seeds: vec![1, 2],
        ..SweepSpec::default()
    };
    assert_eq!(seeds.scenarios(&s).unwrap().len(), 2);
}
