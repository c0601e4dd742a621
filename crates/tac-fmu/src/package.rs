//! The `.fmu` file: a zip of `modelDescription.xml`, the shared library under
//! `binaries/<platform>/<modelIdentifier>.so`, the scenario (and the RAO or motion file it
//! names) under `resources/`, and `documentation/index.html` with the variables.

use crate::description::{Fmi, Header, model_description};
use crate::instance::token;
use crate::model::alpha_home;
use crate::vars::{self, Causality, Kind, Var};
use std::io::Write;
use std::path::{Path, PathBuf};
use tac_sim::Scenario;

/// What `package` needs.
#[derive(Debug, Clone)]
pub struct Package<'a> {
    /// Which model.
    pub kind: Kind,
    /// FMI 2.0 or 3.0.
    pub fmi: Fmi,
    /// The scenario (its relative files found from `base_dir`).
    pub scenario: &'a Scenario,
    /// This platform's build of this crate's shared library (`libtac_fmu.so`).
    pub library: &'a Path,
    /// The generation date (ISO 8601, UTC), for the description.
    pub date: &'a str,
}

/// Why an FMU could not be written.
#[derive(Debug)]
pub struct PackageError(pub String);

impl std::fmt::Display for PackageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PackageError {}

fn err(what: impl std::fmt::Display) -> PackageError {
    PackageError(what.to_string())
}

/// The FMU's files in order: (path in the zip, bytes).
pub fn files(p: &Package<'_>) -> Result<Vec<(String, Vec<u8>)>, PackageError> {
    let mut scenario = p.scenario.clone();
    // The files the scenario names go into resources/ under their own names.
    let mut extra: Vec<(String, Vec<u8>)> = Vec::new();
    for (key, file) in [
        ("vessel.rao_file", &mut scenario.vessel.rao_file),
        ("vessel.motion_file", &mut scenario.vessel.motion_file),
    ] {
        if let Some(f) = file.as_mut() {
            let path = p.scenario.base_dir.join(&*f);
            let name = Path::new(&*f)
                .file_name()
                .and_then(|n| n.to_str())
                .ok_or_else(|| err(format!("{key} = {f:?}: not a file name")))?
                .to_string();
            let bytes =
                std::fs::read(&path).map_err(|e| err(format!("{key}: {}: {e}", path.display())))?;
            extra.push((format!("resources/{name}"), bytes));
            *f = name;
        }
    }
    scenario.base_dir = PathBuf::new();
    let toml = scenario.to_toml();
    // The scenario as the FMU will read it, checked now rather than at instantiation.
    let checked = Scenario::from_toml("the FMU's scenario", &toml).map_err(err)?;
    let home = alpha_home(&checked).map_err(err)?;
    let vars = vars::variables(p.kind, &checked, home);
    let t = token(p.kind, &toml);
    let what = match p.kind {
        Kind::Controller => "the TAC controller (tac-control) of the scenario",
        Kind::Plant => {
            "the plant of the scenario: sea, vessel, crane, TAC motors, load and sensors (tac-sim)"
        }
    };
    let description = format!("{what}: {}", checked.name);
    let header = Header {
        kind: p.kind,
        token: &t,
        step: 1.0 / checked.control.rate_hz,
        stop_time: checked.duration,
        description: &description,
        date: p.date,
    };
    let library = std::fs::read(p.library).map_err(|e| {
        err(format!(
            "{}: {e} (build it: cargo build --release -p tac-fmu)",
            p.library.display()
        ))
    })?;
    let mut out = vec![
        (
            "modelDescription.xml".to_string(),
            model_description(p.fmi, &header, &vars).into_bytes(),
        ),
        (
            format!(
                "binaries/{}/{}.so",
                p.fmi.platform(),
                p.kind.model_identifier()
            ),
            library,
        ),
        ("resources/scenario.toml".to_string(), toml.into_bytes()),
    ];
    out.extend(extra);
    out.push((
        "documentation/index.html".to_string(),
        documentation(p, &description, &vars).into_bytes(),
    ));
    Ok(out)
}

/// Writes the FMU to `out`.
pub fn package(p: &Package<'_>, out: &Path) -> Result<(), PackageError> {
    let files = files(p)?;
    let file = std::fs::File::create(out).map_err(|e| err(format!("{}: {e}", out.display())))?;
    let mut zip = zip::ZipWriter::new(std::io::BufWriter::new(file));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, bytes) in files {
        zip.start_file(name, options).map_err(err)?;
        zip.write_all(&bytes).map_err(err)?;
    }
    zip.finish().map_err(err)?.flush().map_err(err)?;
    Ok(())
}

fn documentation(p: &Package<'_>, description: &str, vars: &[Var]) -> String {
    let esc = |s: &str| {
        s.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
    };
    let mut rows = String::new();
    for (vr, v) in vars.iter().enumerate() {
        let causality = match v.causality {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter (fixed)",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        rows.push_str(&format!(
            "<tr><td>{vr}</td><td><code>{}</code></td><td>{causality}</td><td>{:?}</td><td>{}</td><td>{}</td></tr>\n",
            esc(v.name),
            v.ty,
            esc(v.unit),
            esc(v.description)
        ));
    }
    let step = match p.kind {
        Kind::Controller => {
            "Each step is one control period (the scenario's control.rate_hz); a step runs one tick of the controller on the inputs set at its start, and its outputs are the commands for the step."
        }
        Kind::Plant => {
            "A step is a whole number of control periods; the commands set at its start act over it, and the outputs are the sensors and the truth at its end. Past the scenario's duration (or the experiment's stop time) a step ends the run (Discard)."
        }
    };
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title></head><body>\n<h1>{name}</h1>\n<p>{}</p>\n<p>{step}</p>\n<p>The plant's sensor outputs are the controller's inputs one for one, and the controller's commands the plant's inputs: connect them by name, step the controller, then the plant (tac's guide, \"The C library and the FMUs\").</p>\n<table border=\"1\"><tr><th>value reference</th><th>name</th><th>causality</th><th>type</th><th>unit</th><th>what</th></tr>\n{rows}</table>\n</body></html>\n",
        esc(description),
        name = p.kind.model_name(),
    )
}

/// `secs` after the Unix epoch as ISO 8601 UTC (`2026-12-25T09:30:00Z`), for the description's
/// generationDateAndTime (civil date from days: H. Hinnant's algorithm).
pub fn iso8601(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem / 60 % 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn iso8601_is_the_calendar_date() {
        assert_eq!(super::iso8601(0), "1970-01-01T00:00:00Z");
        // 2000-03-01 (after a century leap day) and 2026-12-25 09:30:05.
        assert_eq!(super::iso8601(951_868_800), "2000-03-01T00:00:00Z");
        assert_eq!(super::iso8601(1_798_191_005), "2026-12-25T09:30:05Z");
    }
}
