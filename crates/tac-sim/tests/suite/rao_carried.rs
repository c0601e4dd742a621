//! An RAO table carried in the scenario (`vessel.rao_csv`) runs as the file it came from, and
//! waves beyond a table's data are reported in the metrics or refused by
//! `vessel.rao_extrapolation` (issue 35: they were extrapolated silently).

use std::path::PathBuf;
use tac_sea::{Extrapolation, rao_to_csv};
use tac_sim::{Scenario, rao_table, simulate};

fn short(mut s: Scenario) -> Scenario {
    (s.duration, s.settle, s.output.series_hz) = (21.0, 1.0, 0.0);
    s
}

#[test]
fn a_carried_table_runs_like_its_file_and_survives_the_toml() {
    let mut file = short(Scenario::paper());
    file.base_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    file.vessel.rao_file = Some("data/rao/mss-supply/input.re1".into());
    let mut carried = short(Scenario::paper());
    carried.vessel.rao_csv = Some(rao_to_csv(&rao_table(&file).unwrap()));
    let back = Scenario::from_toml("back.toml", &carried.to_toml()).unwrap();
    assert_eq!(back, carried);
    let (a, b) = (
        simulate(&file, &mut |_| {}).unwrap().metrics,
        simulate(&back, &mut |_| {}).unwrap().metrics,
    );
    // The CSV keeps the values to the last bit and the headings to rounding of degrees.
    assert!((a.e_c.norm.rms / b.e_c.norm.rms - 1.0).abs() < 1e-9);
    assert!((a.e_s.norm.rms / b.e_s.norm.rms - 1.0).abs() < 1e-9);
    // Not with a file as well.
    let mut both = carried.clone();
    both.vessel.rao_file = file.vessel.rao_file.clone();
    let e = both.validate().unwrap_err().to_string();
    assert!(e.contains("vessel.rao_csv"), "{e}");
    // A broken table names the key.
    let mut broken = carried;
    broken.vessel.rao_csv = Some("omega,beta_deg,dof,re,im\n1.0,0.0,7,0.0,0.0\n".into());
    let e = broken.validate().unwrap_err().to_string();
    assert!(e.contains("vessel.rao_csv"), "{e}");
}

#[test]
fn waves_beyond_the_table_are_reported_or_refused() {
    // T_p 4 s: the discretisation's 0.5-4 omega_p reaches 6.3 rad/s; the VERES table ends at
    // a lower frequency.
    let mut s = short(Scenario::paper());
    s.base_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    s.vessel.rao_file = Some("data/rao/mss-supply/input.re1".into());
    (s.sea.hs, s.sea.tp, s.sea.steepness) = (1.0, 4.0, tac_sea::SteepnessCheck::Ignore);
    let m = simulate(&s, &mut |_| {}).unwrap().metrics;
    let n = m.rao_notice.clone().expect("reported");
    assert_eq!(n.policy, Extrapolation::Hold);
    assert!(n.above.count > 0 && n.above.share > 0.0);
    let json = serde_json::to_string(&m).unwrap();
    assert!(json.contains("\"rao_notice\""));
    s.vessel.rao_extrapolation = Extrapolation::Refuse;
    let e = simulate(&s, &mut |_| {}).unwrap_err().to_string();
    assert!(
        e.contains("`vessel.rao_extrapolation`") && e.contains("are refused"),
        "{e}"
    );
    // The paper's sea stays inside the built-in table: nothing reported.
    let paper = simulate(&short(Scenario::paper()), &mut |_| {})
        .unwrap()
        .metrics;
    assert!(paper.rao_notice.is_none());
    assert!(
        !serde_json::to_string(&paper)
            .unwrap()
            .contains("rao_notice")
    );
}
