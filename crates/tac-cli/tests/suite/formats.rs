//! `tac simulate --format csv|parquet|netcdf`: the same run written three ways and read back
//! with each format's own reader (netcdf3, parquet), against each other; units on every
//! variable; the CSV at its stated resolution.

use std::path::{Path, PathBuf};
use std::process::Command;

/// `tac simulate --format FORMAT` into its own folder (`tag`: tests run in parallel).
fn run(format: &str, tag: &str) -> PathBuf {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("format-{format}-{tag}"));
    let _ = std::fs::remove_dir_all(&out);
    let ok = Command::new(env!("CARGO_BIN_EXE_tac"))
        .args(["simulate", "--duration", "14", "--quiet", "--no-figures"])
        .args(["--format", format, "--out"])
        .arg(&out)
        .status()
        .unwrap()
        .success();
    assert!(ok, "tac simulate --format {format}");
    out
}

/// The CSV as columns by header name.
fn csv(dir: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

fn column(h: &[String], rows: &[Vec<String>], name: &str) -> Vec<f64> {
    let i = h
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("{name}"));
    rows.iter().map(|r| r[i].parse().unwrap()).collect()
}

#[test]
fn the_three_formats_hold_the_same_series() {
    let (h, rows) = csv(&run("csv", "same"));
    let nc_dir = run("netcdf", "same");
    let pq_dir = run("parquet", "same");
    assert!(!nc_dir.join("series.csv").exists() && nc_dir.join("series.nc").exists());

    // netCDF: dimensions, units, values (to the CSV's 1e-7 m), flags, attributes.
    let mut r = netcdf3::FileReader::open(nc_dir.join("series.nc")).unwrap();
    let p_c_n = r.read_var_f64("p_c_n").unwrap();
    let phi = r.read_var_f64("eta_euler").unwrap();
    let in_metrics = r.read_var_i32("in_metrics").unwrap();
    let t = r.read_var_f64("time").unwrap();
    let modes = r.read_var_i32("mode").unwrap();
    let (ds, _) = r.close();
    let n = rows.len();
    assert_eq!(ds.get_dim("time").unwrap().size(), n);
    for v in ds.get_vars() {
        let units = ds.get_var_attr_as_string(v.name(), "units");
        assert!(units.is_some(), "{} has no units", v.name());
        assert!(ds.get_var_attr_as_string(v.name(), "long_name").is_some());
    }
    assert_eq!(ds.get_var_attr_as_string("p_c_n", "units").unwrap(), "m");
    assert_eq!(
        ds.get_var_attr_as_string("eta_euler", "units").unwrap(),
        "rad"
    );
    let toml = ds.get_global_attr_as_string("scenario_toml").unwrap();
    assert!(toml.contains("duration = 14.0"));
    let z = column(&h, &rows, "p_c_n_z_m");
    for i in 0..n {
        assert!((p_c_n[3 * i + 2] - z[i]).abs() <= 0.51e-7, "row {i}");
    }
    let csv_phi = column(&h, &rows, "eta_phi_rad");
    assert!((0..n).all(|i| (phi[3 * i] - csv_phi[i]).abs() <= 0.51e-8));
    assert!((0..n).all(|i| (in_metrics[i] == 1) == (t[i] >= 10.0)));
    let names = ds.get_var_attr_as_string("mode", "flag_meanings").unwrap();
    let names: Vec<&str> = names.split(' ').collect();
    let mode_col = h.iter().position(|c| c == "mode").unwrap();
    assert!((0..n).all(|i| names[modes[i] as usize] == rows[i][mode_col]));

    // Parquet: the same columns, typed, every bit of the netCDF's doubles.
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::record::RowAccessor;
    let f = std::fs::File::open(pq_dir.join("series.parquet")).unwrap();
    let reader = SerializedFileReader::new(f).unwrap();
    let meta = reader.metadata().file_metadata();
    assert_eq!(meta.num_rows() as usize, n);
    let kv = meta.key_value_metadata().unwrap();
    let units = kv.iter().find(|k| k.key == "units").unwrap();
    let units: serde_json::Value = serde_json::from_str(units.value.as_ref().unwrap()).unwrap();
    assert_eq!(units["p_c_n_z_m"], "m");
    assert_eq!(units["beta_dot_slew_rad_per_s"], "rad/s");
    let names: Vec<String> = meta
        .schema_descr()
        .columns()
        .iter()
        .map(|c| c.name().to_string())
        .collect();
    let csv_names: Vec<String> = h.iter().map(|c| c.replace('/', "_per_")).collect();
    assert_eq!(names, csv_names);
    let zi = names.iter().position(|c| c == "p_c_n_z_m").unwrap();
    let mut k = 0;
    for row in reader.get_row_iter(None).unwrap() {
        let row = row.unwrap();
        assert_eq!(row.get_double(zi).unwrap(), p_c_n[3 * k + 2]);
        k += 1;
    }
    assert_eq!(k, n);
}

/// The CSV writes each unit at a fixed resolution, trailing zeros dropped, and no "-0".
#[test]
fn csv_numbers_are_short_and_exact_to_their_resolution() {
    let (h, rows) = csv(&run("csv", "short"));
    let t = h.iter().position(|c| c == "t_s").unwrap();
    let x = h.iter().position(|c| c == "p_c_n_x_m").unwrap();
    for r in &rows {
        assert!(
            r[t].split('.')
                .nth(1)
                .is_none_or(|d| d.len() <= 6 && !d.ends_with('0'))
        );
        assert!(
            r[x].split('.')
                .nth(1)
                .is_none_or(|d| d.len() <= 7 && !d.ends_with('0'))
        );
        assert!(r.iter().all(|v| v != "-0"));
    }
    assert_eq!(rows[1][t], "0.02");
}

/// metrics.json carries the units of its keys and still reads back as the metrics.
#[test]
fn metrics_json_has_units_and_reads_as_metrics() {
    let dir = run("csv", "metrics");
    let text = std::fs::read_to_string(dir.join("metrics.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["units"]["e_c"], "m");
    assert_eq!(v["units"]["roll_rms_deg"], "degree");
    let m: tac_sim::Metrics = serde_json::from_str(&text).unwrap();
    assert_eq!(m.e_c.norm.rms, v["e_c"]["norm"]["rms"].as_f64().unwrap());
}

/// The JSON data of a view page.
fn view_data(path: &Path) -> serde_json::Value {
    let html = std::fs::read_to_string(path).unwrap();
    let open = "<script type=\"application/json\" id=\"tac-data\">";
    let start = html.find(open).unwrap() + open.len();
    let end = start + html[start..].find("</script>").unwrap();
    serde_json::from_str(&html[start..end]).unwrap()
}

#[test]
fn tac_view_reads_each_format_back_to_the_same_view() {
    let views: Vec<serde_json::Value> = ["csv", "parquet", "netcdf"]
        .iter()
        .map(|f| {
            let dir = run(f, "view");
            let ok = Command::new(env!("CARGO_BIN_EXE_tac"))
                .args(["view", "--at", "worst-e_c"])
                .arg(&dir)
                .status()
                .unwrap()
                .success();
            assert!(ok, "tac view of the {f} folder");
            view_data(&dir.join("view.html"))
        })
        .collect();
    // Parquet and netCDF keep every bit: the same page data; the CSV's, to its resolution
    // (the frames' float32 of the same values, the moment asked for the same).
    assert_eq!(views[1], views[2]);
    for key in ["count", "start", "stride", "mode", "faults", "saturated"] {
        assert_eq!(views[0][key], views[1][key], "{key}");
    }
    let times = |v: &serde_json::Value| -> Vec<f64> {
        use base64::Engine as _;
        let bytes = base64::engine::general_purpose::STANDARD
            .decode(v["t"].as_str().unwrap())
            .unwrap();
        bytes
            .chunks(8)
            .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
            .collect()
    };
    let (t_csv, t_bits) = (times(&views[0]), times(&views[1]));
    assert_eq!(t_csv.len(), t_bits.len());
    assert!(
        t_csv
            .iter()
            .zip(&t_bits)
            .all(|(a, b)| (a - b).abs() <= 5e-7)
    );
    assert!(views[0]["count"].as_u64().unwrap() > 300);
}

#[test]
fn tac_view_says_what_is_missing() {
    let empty = Path::new(env!("CARGO_TARGET_TMPDIR")).join("view-empty");
    let _ = std::fs::remove_dir_all(&empty);
    std::fs::create_dir_all(&empty).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_tac"))
        .arg("view")
        .arg(&empty)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("scenario.toml"), "{err}");
    let out = Command::new(env!("CARGO_BIN_EXE_tac"))
        .args(["view", "--at", "worst"])
        .arg(&empty)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("--at") && err.contains("worst-e_c"),
        "{err}"
    );
    let out = Command::new(env!("CARGO_BIN_EXE_tac"))
        .args([
            "simulate",
            "--duration",
            "12",
            "--at",
            "3",
            "--quiet",
            "--out",
        ])
        .arg(empty.join("never"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("add --view"), "{err}");
    // A folder with its scenario but no series.
    std::fs::write(empty.join("scenario.toml"), "name = \"none\"\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_tac"))
        .arg("view")
        .arg(&empty)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("no series.csv"),
        "{err}"
    );
}

#[test]
fn simulate_view_and_tac_view_write_the_same_page() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("view-same");
    let _ = std::fs::remove_dir_all(&dir);
    let ok = Command::new(env!("CARGO_BIN_EXE_tac"))
        .args(["simulate", "--duration", "14", "--quiet", "--no-figures"])
        .args([
            "--view",
            "--at",
            "worst-e_c",
            "--format",
            "parquet",
            "--out",
        ])
        .arg(&dir)
        .status()
        .unwrap()
        .success();
    assert!(ok);
    let again = dir.join("again.html");
    let ok = Command::new(env!("CARGO_BIN_EXE_tac"))
        .args(["view", "--at", "worst-e_c", "--out"])
        .arg(&again)
        .arg(&dir)
        .status()
        .unwrap()
        .success();
    assert!(ok);
    let (a, b) = (
        std::fs::read(dir.join("view.html")).unwrap(),
        std::fs::read(&again).unwrap(),
    );
    assert!(
        a == b,
        "tac view of the folder differs from tac simulate --view's page"
    );
    let manifest = std::fs::read_to_string(dir.join("manifest.json")).unwrap();
    assert!(
        manifest.contains("view.html"),
        "the page is in the run's manifest"
    );
}
