//! `tac sweep`: a scenario over significant wave heights, peak periods, headings and seeds in
//! parallel, the metrics table and the H_s at which the workspace saturates.

use super::{Overrides, Res, bar, load, values, warn_steep};
use crate::plot::sweep_figure;
use crate::write::outdir::RunDir;
use crate::write::text::{sweep_csv, sweep_table};
use std::sync::atomic::AtomicBool;
use std::time::Instant;
use tac_sim::{
    Metrics, Scenario, SweepSpec, beyond_table_warning, run_all, saturation_onset, thread_pool,
};

#[derive(clap::Args)]
pub struct SweepArgs {
    /// A TOML scenario; absent: the paper's.
    pub file: Option<std::path::PathBuf>,
    #[command(flatten)]
    pub overrides: Overrides,
    /// Significant wave heights, m: a list (1,2,3) or a range start:stop:step.
    #[arg(long, default_value = "0.5:5.0:0.5")]
    pub hs: String,
    /// Peak periods, s (list or range; absent: the scenario's).
    #[arg(long)]
    pub tp: Option<String>,
    /// Wave directions of travel in the Earth frame, degrees: 0 north, 90 east (list or range;
    /// absent: the scenario's).
    #[arg(long)]
    pub heading_deg: Option<String>,
    /// Seeds (comma-separated; absent: the scenario's).
    #[arg(long, value_delimiter = ',')]
    pub seeds: Vec<u64>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Refine the saturation onset by bisection to this many metres (0: no refinement), for
    /// every (Tp, heading, seed) combination in turn.
    #[arg(long, default_value_t = 0.05)]
    pub refine: f64,
    /// Output folder.
    #[arg(long, default_value = "out/sweep")]
    pub out: std::path::PathBuf,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

pub fn sweep_cmd(a: &SweepArgs) -> Res<()> {
    let sc = load(&a.file, &a.overrides)?;
    sweep_scenario(&sc, a).map(|_| ())
}

/// A sweep's rows and the saturation onset bracket of its first (Tp, heading, seed) group, if
/// searched and found.
pub type SweepRows = (Vec<Metrics>, Option<(f64, f64)>);

/// The sweep of `a` on the scenario `sc`: prints the table and the onset, writes the folder.
pub(crate) fn sweep_scenario(sc: &Scenario, a: &SweepArgs) -> Res<SweepRows> {
    let sc = sc.clone();
    let spec = SweepSpec {
        hs: values("hs", &a.hs)?,
        tp: a
            .tp
            .as_deref()
            .map(|t| values("tp", t))
            .transpose()?
            .unwrap_or_default(),
        heading_deg: a
            .heading_deg
            .as_deref()
            .map(|t| values("heading-deg", t))
            .transpose()?
            .unwrap_or_default(),
        seeds: a.seeds.clone(),
    };
    let scenarios = spec.scenarios(&sc)?;
    for s in &scenarios {
        s.validate()?;
        if s.seed == scenarios[0].seed && s.sea.heading_deg == scenarios[0].sea.heading_deg {
            warn_steep(s);
        }
    }
    let pool = thread_pool(a.threads)?;
    let pb = bar(scenarios.len() as u64, a.quiet, "sweep");
    let start = Instant::now();
    let never = AtomicBool::new(false);
    // One (Tp, heading, seed) group per combination; the onset search bisects each in turn
    // (its runs in parallel).
    let groups = SweepSpec {
        hs: Vec::new(),
        ..spec.clone()
    }
    .scenarios(&sc)?;
    let (onsets, rows) = pool.install(|| -> Result<_, tac_sim::SimError> {
        if a.refine > 0.0 {
            let mut onsets = Vec::new();
            let mut rows = Vec::new();
            for g in &groups {
                let o = saturation_onset(g, &spec.hs, a.refine, &|_, _| pb.inc(1), &never)?;
                onsets.push((g.sea.tp, g.sea.heading_deg, g.seed, o.bracket));
                rows.extend(o.runs);
            }
            Ok((onsets, rows))
        } else {
            Ok((Vec::new(), run_all(&scenarios, &|_, _| pb.inc(1), &never)?))
        }
    })?;
    pb.finish_and_clear();
    if let Some(w) = beyond_table_warning(&rows) {
        eprintln!("warning: {w}");
    }
    say!("{}", sweep_table(&rows));
    say!(
        "{} runs of {} s in {:.1} s wall clock on {} threads",
        rows.len(),
        sc.duration,
        start.elapsed().as_secs_f64(),
        pool.current_num_threads()
    );
    for (tp, heading, seed, bracket) in &onsets {
        let group = if onsets.len() > 1 {
            format!("Tp {tp} s, heading {heading} deg, seed {seed}: ")
        } else {
            String::new()
        };
        match bracket {
            Some((lo, hi)) => say!(
                "{group}saturation starts between Hs = {lo:.2} m (no saturation) and {hi:.2} m (the paper: compensation up to and including 3.0 m)"
            ),
            None => say!("{group}no run saturated"),
        }
    }
    let onset = onsets.first().and_then(|o| o.3);
    let dir = RunDir::begin(&a.out)?;
    dir.write("sweep.csv", sweep_csv(&rows))?;
    dir.write("sweep.json", serde_json::to_string_pretty(&rows)?)?;
    let png = dir.staging().join("sweep.png");
    sweep_figure(&png, &rows, &format!("{}: sweep over Hs", sc.name))
        .map_err(|e| format!("{}: {e}", png.display()))?;
    let toml = sc.to_toml();
    dir.write("scenario.toml", &toml)?;
    dir.commit("sweep", Some((&toml, sc.seed)))?;
    say!(
        "wrote {}/{{sweep.csv, sweep.json, sweep.png, scenario.toml, manifest.json}}",
        a.out.display()
    );
    Ok((rows, onset))
}
