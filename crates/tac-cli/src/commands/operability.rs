//! The `operability` command: a scenario over a site's scatter diagram and wave headings,
//! screened in the frequency domain and simulated near the limits (`tac-operability`).

use super::{Res, bar, values};
use crate::plot::{operability_figure, polar_figure};
use crate::write::outdir::RunDir;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use tac_operability::{Criterion, Study};
use tac_sea::{DnvJointModel, ScatterDiagram};
use tac_sim::{Scenario, thread_pool};

/// The built-in site: `dnv-north-atlantic`.
pub const NORTH_ATLANTIC: &str = "dnv-north-atlantic";

/// Arguments of `tac operability`.
#[derive(clap::Args)]
pub struct OperabilityArgs {
    /// A TOML scenario; absent: the paper's. Its duration after `settle` is the operation's.
    file: Option<PathBuf>,
    /// The site: a scatter CSV (`hs_m,tp_s,occurrence` or `hs_m,tz_s,occurrence`), or
    /// `dnv-north-atlantic` (the DNV-RP-C205 joint model on 1 m x 1 s bins, H_s 0.5-16.5 m,
    /// T_z 3.5-18.5 s).
    #[arg(long, default_value = NORTH_ATLANTIC)]
    scatter: String,
    /// Wave directions relative to the vessel, degrees (180 head seas; list or range).
    #[arg(long, default_value = "0:330:30")]
    headings_deg: String,
    /// Criteria, comma-separated `quantity<=limit`: e_c_rms, e_c_p95, e_c_max (m),
    /// saturated_fraction, exit_probability, sway_rms_deg, sway_max_deg, load_error_rms (m),
    /// crane_rate_use; and `min_margin>=limit` (m).
    #[arg(long, default_value = "e_c_max<=0.05,exit_probability<=0.05")]
    criteria: String,
    /// Seeds of the time-domain runs.
    #[arg(long, value_delimiter = ',', default_values_t = [1, 2, 3])]
    seeds: Vec<u64>,
    /// Band of trust of the screen (relative in H_s): cells nearer the screen's limit are
    /// simulated.
    #[arg(long, default_value_t = 0.25)]
    band: f64,
    /// Run every simulation to its end at the scenario's control rate: the reference study
    /// (by default a run stops once its cell is certain to fail, and a cell's other seeds run
    /// only if its first did not stop, which changes no verdict, only the failed cells'
    /// figures, then of the ticks run).
    #[arg(long)]
    exhaustive: bool,
    /// Control rate of the search's runs, Hz (default: the scenario's `control.rate_hz`). A
    /// run's work is proportional to it: the paper's TAC and the crane in the loop give the
    /// North Atlantic table of 1 kHz at 250 Hz, 3 times sooner. Check a new scenario once
    /// against `--exhaustive` (scripts/compare-operability.py); ignored with `--exhaustive`.
    #[arg(long)]
    search_rate_hz: Option<f64>,
    /// Simulated time per run, s (the operation lasts this minus the scenario's settle).
    #[arg(long)]
    duration: Option<f64>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Output folder.
    #[arg(long, default_value = "out/operability")]
    out: PathBuf,
    /// No progress output.
    #[arg(long, short)]
    quiet: bool,
}

/// The DNV North Atlantic joint model on 1 m x 1 s bins (H_s 0.5-16.5 m, T_z 3.5-18.5 s).
pub fn north_atlantic() -> Res<ScatterDiagram> {
    let (hs, tz) = DnvJointModel::north_atlantic_bins();
    Ok(DnvJointModel::north_atlantic().diagram(hs, tz)?)
}

fn scatter(arg: &str) -> Res<ScatterDiagram> {
    if arg == NORTH_ATLANTIC {
        return north_atlantic();
    }
    let text = tac_sea::read_text(std::path::Path::new(arg))?;
    Ok(ScatterDiagram::from_csv(arg, &text)?)
}

/// `tac operability`.
pub fn operability_cmd(a: &OperabilityArgs) -> Res<()> {
    let mut base = match &a.file {
        Some(path) => Scenario::from_file(path)?,
        None => Scenario::paper(),
    };
    if let Some(d) = a.duration {
        base.duration = d;
    }
    let criteria = a
        .criteria
        .split(',')
        .map(Criterion::parse)
        .collect::<Result<Vec<_>, _>>()?;
    let study = Study {
        exhaustive: a.exhaustive,
        ..Study::new(
            base,
            scatter(&a.scatter)?,
            values("--headings-deg", &a.headings_deg)?,
            criteria,
            a.seeds.clone(),
            a.band,
        )?
        .with_search_rate(a.search_rate_hz)?
    };
    let pool = thread_pool(a.threads)?;
    let pb = bar(0, a.quiet, "simulating the cells near a limit (this round)");
    let done = |n: usize, of: usize| {
        pb.set_length(of as u64);
        pb.set_position(n as u64);
    };
    let op = pool.install(|| study.run(&done, &AtomicBool::new(false)))?;
    pb.finish_and_clear();
    say!("{}", op.summary());
    let dir = RunDir::begin(&a.out)?;
    dir.write("cells.csv", op.cells_csv())?;
    dir.write("limits.csv", op.limits_csv())?;
    dir.write("scatter.csv", study.scatter.to_csv())?;
    let toml = study.base.to_toml();
    dir.write("scenario.toml", &toml)?;
    dir.write(
        "operability.json",
        serde_json::to_string_pretty(&op).unwrap_or_default(),
    )?;
    let staging = dir.staging().to_path_buf();
    operability_figure(&staging.join("operability.png"), &op)?;
    polar_figure(&staging.join("polar.png"), &op)?;
    dir.commit("operability", Some((&toml, study.base.seed)))?;
    say!(
        "wrote {}: cells.csv, limits.csv, scatter.csv, operability.json, operability.png, polar.png",
        a.out.display()
    );
    Ok(())
}
