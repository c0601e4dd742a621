//! The `tac` program as a user runs it: output folders all or nothing with a manifest, errors
//! that name the path, and a non-zero exit when stdout cannot be written.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn tac() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tac"))
}

/// `tac simulate --duration 12 --quiet ARGS --out OUT`, run to the end; whether it succeeded.
fn simulate_into(out: &Path, args: &[&str]) -> bool {
    tac()
        .args(["simulate", "--duration", "12", "--quiet"])
        .args(args)
        .arg("--out")
        .arg(out)
        .status()
        .unwrap()
        .success()
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn manifest(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("manifest.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// A complete run: the manifest lists exactly the files in the folder, with their sizes, and
/// the scenario and seed; no INCOMPLETE note, no staging folder. A second run with fewer
/// files removes the first run's extra ones.
#[test]
fn a_complete_run_has_a_manifest_of_its_files() {
    let out = scratch("complete");
    assert!(simulate_into(&out, &["--seed", "7"]));
    let m = manifest(&out);
    assert_eq!(m["command"], "simulate");
    assert_eq!(m["seed"], 7);
    assert!(m["scenario"].as_str().unwrap().contains("seed = 7"));
    let mut listed: Vec<String> = m["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            let name = f["name"].as_str().unwrap().to_string();
            let len = std::fs::metadata(out.join(&name)).unwrap().len();
            assert_eq!(f["bytes"].as_u64(), Some(len), "{name}");
            name
        })
        .collect();
    listed.push("manifest.json".into());
    listed.sort();
    let mut present: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    present.sort();
    assert_eq!(listed, present);
    assert!(present.contains(&"series.csv".to_string()));
    assert!(present.iter().any(|p| p.ends_with(".png")));

    assert!(simulate_into(&out, &["--no-figures"]));
    let n = manifest(&out)["files"].as_array().unwrap().len();
    let present = std::fs::read_dir(&out).unwrap().count();
    assert_eq!(present, n + 1, "the first run's figures are gone");
}

/// A run stopped while it runs leaves the folder marked incomplete: no manifest (the previous
/// run's was removed when this one started) and an INCOMPLETE note.
#[test]
fn a_stopped_run_is_marked_incomplete() {
    let out = scratch("stopped");
    assert!(simulate_into(&out, &["--no-figures"]));
    assert!(out.join("manifest.json").exists());
    let mut child = tac()
        .args(["simulate", "--duration", "100000", "--quiet", "--out"])
        .arg(&out)
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while !out.join("INCOMPLETE").exists() {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the run never started"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300));
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!out.join("manifest.json").exists());
    assert!(out.join("INCOMPLETE").exists());
    // The next run completes and leaves no staging folder of the stopped one behind.
    assert!(simulate_into(&out, &["--no-figures"]));
    assert!(out.join("manifest.json").exists() && !out.join("INCOMPLETE").exists());
    let leftovers = std::fs::read_dir(&out)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with(".tac-staging")
        })
        .count();
    assert_eq!(leftovers, 0);
}

/// An output folder that cannot be made names the path; so does an unreadable scenario.
#[test]
fn io_errors_name_the_path() {
    let dir = scratch("blocked");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let out = tac()
        .args(["simulate", "--duration", "12", "--quiet", "--out"])
        .arg(file.join("sub"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("a-file/sub") && err.contains("cannot create folder"),
        "{err}"
    );

    let out = tac()
        .args(["simulate", "--quiet"])
        .arg(dir.join("missing.toml"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("missing.toml"), "{err}");
}

/// Writing to a full stdout is an error, not a silent success.
#[test]
fn a_full_stdout_exits_non_zero() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return assert!(
            !Path::new("/dev/full").exists(),
            "/dev/full exists but cannot be opened"
        );
    };
    let out = tac().arg("preset").stdout(full).output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("standard output"), "{err}");
}

/// `tac fmu`: a whole FMU or none. Without its shared library it says how to build it and
/// writes nothing; with one, the zip holds the description of the version asked for, the
/// library under that version's platform folder, the scenario with the RAO file it names
/// copied beside it (the key rewritten to the copy), and the documentation.
#[test]
fn tac_fmu_writes_a_whole_fmu_or_none() {
    let dir = scratch("fmu");
    std::fs::create_dir_all(&dir).unwrap();
    let missing = dir.join("none.fmu");
    let out = tac()
        .args([
            "fmu",
            "controller",
            "--library",
            "/nonexistent/libtac_fmu.so",
            "--out",
        ])
        .arg(&missing)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("cargo build --release -p tac-fmu"), "{err}");
    assert!(!missing.exists() && std::fs::read_dir(&dir).unwrap().next().is_none());
    let bad = tac()
        .args(["fmu", "plant", "--fmi", "4", "--out"])
        .arg(&missing)
        .output()
        .unwrap();
    assert!(!bad.status.success() && !missing.exists());

    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let library = Path::new(env!("CARGO_BIN_EXE_tac"));
    let fmu = dir.join("plant.fmu");
    let ok = tac()
        .args([
            "fmu",
            "plant",
            "--fmi",
            "2",
            "--duration",
            "30",
            "--library",
        ])
        .arg(library)
        .arg(repo.join("scenarios/short-crested-beam.toml"))
        .arg("--out")
        .arg(&fmu)
        .output()
        .unwrap();
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut read = |name: &str| {
        let mut f = zip
            .by_name(name)
            .unwrap_or_else(|_| panic!("{name} not in the FMU"));
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut f, &mut bytes).unwrap();
        bytes
    };
    let description = String::from_utf8(read("modelDescription.xml")).unwrap();
    assert!(
        description.contains("fmiVersion=\"2.0\"") && description.contains("guid=\"{tac-plant-")
    );
    assert_eq!(
        read("binaries/linux64/tac_plant.so"),
        std::fs::read(library).unwrap()
    );
    let scenario: toml::Table =
        toml::from_str(&String::from_utf8(read("resources/scenario.toml")).unwrap()).unwrap();
    assert_eq!(scenario["vessel"]["rao_file"].as_str(), Some("input.re1"));
    assert_eq!(
        read("resources/input.re1"),
        std::fs::read(repo.join("data/rao/mss-supply/input.re1")).unwrap()
    );
    assert!(
        String::from_utf8(read("documentation/index.html"))
            .unwrap()
            .contains("e_c")
    );
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["plant.fmu"], "no partial file left");
}
