//! The `tac` program's commands, a file each with its arguments, and what they share: the
//! scenario a command starts from with its overrides, the progress bar, and lists and ranges
//! of values on the command line.

pub mod fmu;
pub mod operability;
pub mod paper;
pub mod rig;
pub mod run;
pub mod simulate;
pub mod sweep;
pub mod view;
pub mod workspace;

use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use tac_sim::Scenario;

pub(crate) type Res<T> = Result<T, Box<dyn core::error::Error>>;

/// Options shared by `simulate` and `sweep` to override a scenario.
#[derive(clap::Args)]
pub struct Overrides {
    /// Simulated time, s.
    #[arg(long)]
    pub duration: Option<f64>,
    /// Seed of the waves and the sensor noise.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Control rate, Hz.
    #[arg(long)]
    pub rate_hz: Option<f64>,
}

/// Prints the scenario's steepness warning, if any, to stderr (with its H_s and T_p).
pub(crate) fn warn_steep(sc: &Scenario) {
    if let Some(w) = sc.steepness_warning() {
        eprintln!("warning: H_s {} m, T_p {} s: {w}", sc.sea.hs, sc.sea.tp);
    }
}

/// The scenario of FILE (relative paths in it start from its folder), or the paper's.
pub(crate) fn load(file: &Option<PathBuf>, o: &Overrides) -> Res<Scenario> {
    let mut sc = match file {
        Some(path) => Scenario::from_file(path)?,
        None => Scenario::paper(),
    };
    if let Some(d) = o.duration {
        sc.duration = d;
    }
    if let Some(s) = o.seed {
        sc.seed = s;
    }
    if let Some(r) = o.rate_hz {
        sc.control.rate_hz = r;
    }
    // Validated once, when the run resolves it (Scenario::resolve).
    Ok(sc)
}

pub(crate) fn bar(len: u64, quiet: bool, what: &str) -> ProgressBar {
    let pb = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(len)
    };
    pb.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} {elapsed_precise} (eta {eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    pb.set_message(what.to_string());
    pb
}

/// "1,2,3" or "start:stop:step" (inclusive of stop within rounding).
pub(crate) fn values(key: &str, text: &str) -> Res<Vec<f64>> {
    let bad = |what: &str| format!("--{key} {text}: {what}");
    if let Some((a, rest)) = text.split_once(':') {
        let (b, c) = rest
            .split_once(':')
            .ok_or_else(|| bad("a range is start:stop:step"))?;
        let p = |s: &str| s.trim().parse::<f64>().map_err(|e| bad(&e.to_string()));
        let (start, stop, step) = (p(a)?, p(b)?, p(c)?);
        if !(step > 0.0 && stop >= start && ((stop - start) / step) < 10_000.0) {
            return Err(bad("need step > 0, stop >= start and at most 10000 values").into());
        }
        let n = ((stop - start) / step + 1e-9).floor() as usize;
        return Ok((0..=n).map(|i| start + step * i as f64).collect());
    }
    text.split(',')
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .map_err(|e| bad(&e.to_string()).into())
        })
        .collect()
}

/// The scenario of `tac run` and `tac rig`: FILE, or the paper's with TSS1; `--protocol`
/// overrides its `sensors.protocol`.
pub(crate) fn live_scenario(file: Option<&Path>, protocol: Option<&str>) -> Res<Scenario> {
    let mut sc = match file {
        Some(p) => Scenario::from_file(p)?,
        None => {
            let mut s = Scenario::paper();
            s.sensors.protocol = tac_sim::MruProtocol::Tss1;
            s
        }
    };
    if let Some(p) = protocol {
        sc.sensors.protocol = p.parse().map_err(|e| format!("--protocol: {e}"))?;
    }
    Ok(sc)
}

/// `tac preset`: the paper's scenario as TOML, a template for your own.
pub fn preset() {
    say!("{}", Scenario::paper().to_toml());
}
