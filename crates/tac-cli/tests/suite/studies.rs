//! `tac operability` and `tac sweep` as a user runs them: the files of a study, errors that
//! name the bad argument, an onset per (Tp, heading, seed) group.

use std::path::{Path, PathBuf};
use std::process::Command;

fn tac() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tac"))
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn operability_writes_its_tables_and_figures() {
    let out = scratch("operability");
    let site = out.with_extension("csv");
    std::fs::write(
        &site,
        "# a small site\nhs_m,tp_s,occurrence\n1,8,5\n2,8,4\n3,8,2\n4,8,1\n1,10,3\n3,10,2\n",
    )
    .unwrap();
    let o = tac()
        .args(["operability", "--quiet", "--duration", "70", "--seeds", "1"])
        .args(["--headings-deg", "135,180", "--scatter"])
        .arg(&site)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(stdout.contains("heading 135.0 deg:") && stdout.contains("% of the time operable"));
    for f in [
        "cells.csv",
        "limits.csv",
        "scatter.csv",
        "scenario.toml",
        "operability.json",
        "operability.png",
        "polar.png",
        "manifest.json",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let cells = std::fs::read_to_string(out.join("cells.csv")).unwrap();
    // Header and 2 headings x 4 H_s x 2 T_p cells.
    assert_eq!(cells.lines().count(), 1 + 16);
    assert!(cells.starts_with("heading_deg,hs_m,tp_s,spectrum_tp_s,probability,operable,source"));
    // Regression: the manifest held the scenario's name where its TOML belongs.
    let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    let manifest: serde_json::Value = serde_json::from_str(&manifest).unwrap();
    let toml = std::fs::read_to_string(out.join("scenario.toml")).unwrap();
    assert_eq!(manifest["scenario"].as_str(), Some(toml.as_str()));
    assert!(manifest["version"].is_string());
}

#[test]
fn operability_refuses_bad_criteria_and_sites_by_name() {
    let o = tac()
        .args(["operability", "--quiet", "--criteria", "e_c_max<=-1"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("criterion `e_c_max<=-1`"),
        "{err}"
    );
    let bad = scratch("bad-site").with_extension("csv");
    std::fs::write(&bad, "hs_m,tp_s,occurrence\n1,8,5\n1,8,2\n").unwrap();
    let o = tac()
        .args(["operability", "--quiet", "--scatter"])
        .arg(&bad)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("bad-site.csv:3:"),
        "{err}"
    );
}

#[test]
fn sweep_finds_the_onset_of_every_group() {
    let out = scratch("sweep-groups");
    let o = tac()
        .args(["sweep", "--quiet", "--duration", "70", "--hs", "2.5:4.5:1"])
        .args(["--heading-deg", "135,180", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{stdout}");
    for h in ["heading 135 deg", "heading 180 deg"] {
        assert!(
            stdout.contains(&format!("Tp 9.7 s, {h}, seed 2016: ")),
            "{stdout}"
        );
    }
}
