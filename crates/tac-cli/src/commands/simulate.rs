//! `tac simulate`: one closed-loop run of a scenario, its series streamed to disk, its
//! metrics, scenario and figures written all or nothing.

use super::{Overrides, Res, bar, load, warn_steep};
use crate::plot::{run_title, series_figures};
use crate::write::formats::{Format, SeriesSink};
use crate::write::outdir::RunDir;
use crate::write::text::{metrics_json, summary};
use std::path::Path;
use std::time::Instant;
use tac_sim::{Metrics, Scenario, SeriesRecorder};

#[derive(clap::Args)]
pub struct SimulateArgs {
    /// A TOML scenario; absent: the paper's.
    pub file: Option<std::path::PathBuf>,
    #[command(flatten)]
    pub overrides: Overrides,
    /// Significant wave height, m.
    #[arg(long)]
    pub hs: Option<f64>,
    /// Output folder.
    #[arg(long, default_value = "out/simulate")]
    pub out: std::path::PathBuf,
    /// Skip the figures.
    #[arg(long)]
    pub no_figures: bool,
    /// The time series' file: csv (series.csv), parquet (series.parquet, streamed) or
    /// netcdf (series.nc, held in memory within the series budget).
    #[arg(long, value_enum, default_value = "csv")]
    pub format: Format,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
    /// Also write view.html: the run in 3D in a browser (as `tac view OUT` would).
    #[arg(long)]
    pub view: bool,
    #[command(flatten)]
    pub view_opts: super::view::ViewOpts,
}

/// Samples of the figures' window kept in memory at most: a longer window is decimated
/// further (the figures are a few thousand pixels wide).
const FIGURE_SAMPLES: u64 = 200_000;

/// Series rows written to disk per chunk (the series never accumulates in memory).
const CHUNK: usize = 4096;

/// Runs one scenario, writes its files into `out` (all or nothing: see [`RunDir`]), prints the
/// summary. The time series is streamed to `series.csv` as the run goes and only the figures'
/// window is kept, so memory does not grow with the duration.
pub fn run_one(
    sc: &Scenario,
    out: &Path,
    figures: bool,
    format: Format,
    quiet: bool,
    view: Option<&super::view::ViewOpts>,
) -> Res<Metrics> {
    if view.is_some() && !(sc.output.series_hz > 0.0) {
        return Err("--view needs the run's series: output.series_hz is 0".into());
    }
    let mut sim = sc.resolve()?;
    warn_steep(sc);
    let dir = RunDir::begin(out)?;
    let pb = bar(1000, quiet, "simulating");
    let start = Instant::now();
    let mut metrics = sim.metrics_recorder();
    let mut chunk = sim.series_recorder();
    let [t0, t1] = sc
        .output
        .plot_window
        .unwrap_or([sc.settle, (sc.settle + 120.0).min(sc.duration)]);
    let every = sc.series_every();
    let window_ticks = ((t1 - t0).max(0.0) * sc.control.rate_hz) as u64;
    let mut window =
        SeriesRecorder::new(every.map(|e| e.max(window_ticks.div_ceil(FIGURE_SAMPLES))));
    let mut sink = match every {
        Some(_) => Some(SeriesSink::begin(format, &dir, sc)?),
        None => None,
    };
    let (_, ticks) = sim.progress();
    let progress_every = (ticks / 1000).max(1);
    while let Some(tick) = sim.step()? {
        metrics.record(&tick);
        chunk.record(&tick);
        if figures && (t0..=t1).contains(&tick.t) {
            window.record(&tick);
        }
        if let Some(f) = sink.as_mut().filter(|_| chunk.len() >= CHUNK) {
            f.write(chunk.take())?;
        }
        if tick.k % progress_every == 0 {
            pb.set_position(tick.k * 1000 / ticks.max(1));
        }
    }
    if let Some(mut f) = sink {
        f.write(chunk.take())?;
        f.finish()?;
    }
    pb.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    let m = metrics.finish();
    if let Some(notice) = &m.rao_notice {
        eprintln!("warning: {notice}");
    }
    if sc.vessel.motion_file.is_none() {
        let (sea, _) = sc.sea.build().map_err(tac_sim::ScenarioError::from)?;
        say!("sea:            {}", sea.describe());
    }
    say!("{}", summary(&m));
    say!(
        "speed: {:.0} s simulated in {wall:.2} s wall clock ({:.0}x real time at {} Hz control)",
        sc.duration,
        sc.duration / wall,
        sc.control.rate_hz
    );
    dir.write("metrics.json", metrics_json(&m))?;
    let toml = sc.to_toml();
    dir.write("scenario.toml", &toml)?;
    let series = window.finish();
    if figures && !series.is_empty() {
        series_figures(
            dir.staging(),
            &series,
            t0,
            t1,
            &run_title(&m, sc.duration, (t0, t1.min(sc.duration))),
        )
        .map_err(|e| format!("{}: {e}", dir.staging().display()))?;
    }
    if let Some(opts) = view {
        // Read back from the series file just written: the same view as `tac view OUT`.
        let html = super::view::view_html(dir.staging(), sc, Some(&m), opts)?;
        dir.write("view.html", html)?;
    }
    let manifest = dir.commit("simulate", Some((&toml, sc.seed)))?;
    for f in manifest.files.iter().filter(|f| f.name.ends_with(".png")) {
        say!("figure: {}", out.join(&f.name).display());
    }
    if view.is_some() {
        say!(
            "view:   {} (the run in 3D: open it in a browser)",
            out.join("view.html").display()
        );
    }
    let names: Vec<&str> = manifest
        .files
        .iter()
        .filter(|f| !f.name.ends_with(".png"))
        .map(|f| f.name.as_str())
        .collect();
    say!(
        "wrote {}/{{{}, manifest.json}}",
        out.display(),
        names.join(", ")
    );
    Ok(m)
}

pub fn simulate_cmd(a: &SimulateArgs) -> Res<()> {
    let mut sc = load(&a.file, &a.overrides)?;
    if let Some(hs) = a.hs {
        sc.sea.hs = hs;
    }
    let d = tac_view::ViewOptions::default();
    let shaped = a.view_opts.at != d.at || a.view_opts.frame_hz != d.frame_hz;
    if shaped && !a.view {
        return Err("--at and --frame-hz shape the view: add --view".into());
    }
    let view = a.view.then_some(&a.view_opts);
    run_one(&sc, &a.out, !a.no_figures, a.format, a.quiet, view).map(|_| ())
}
