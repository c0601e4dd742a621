//! The `simulate`, `sweep`, `preset` commands and the simulation part of `paper`.

use crate::formats::{Format, SeriesSink};
use crate::outdir::RunDir;
use crate::output::{compare_table, metrics_json, summary, sweep_csv, sweep_table};
use crate::plot::{run_title, series_figures, sweep_figure};
use crate::{Overrides, SimulateArgs, SweepArgs};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::time::Instant;
use tac_sim::{
    Metrics, Scenario, SeriesRecorder, SweepSpec, run_all, saturation_onset, thread_pool,
};

type Res<T> = Result<T, Box<dyn core::error::Error>>;

/// Prints the scenario's steepness warning, if any, to stderr (with its H_s and T_p).
pub(crate) fn warn_steep(sc: &Scenario) {
    if let Some(w) = sc.steepness_warning() {
        eprintln!("warning: H_s {} m, T_p {} s: {w}", sc.sea.hs, sc.sea.tp);
    }
}

/// The scenario of FILE (relative paths in it start from its folder), or the paper's.
fn load(file: &Option<PathBuf>, o: &Overrides) -> Res<Scenario> {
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
) -> Res<Metrics> {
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
    let every = (sc.output.series_hz > 0.0)
        .then(|| ((sc.control.rate_hz / sc.output.series_hz).round() as u64).max(1));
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
        series_figures(dir.staging(), &series, t0, t1, &run_title(&m, sc.duration))
            .map_err(|e| format!("{}: {e}", dir.staging().display()))?;
    }
    let manifest = dir.commit("simulate", Some((&toml, sc.seed)))?;
    for f in manifest.files.iter().filter(|f| f.name.ends_with(".png")) {
        say!("figure: {}", out.join(&f.name).display());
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
    run_one(&sc, &a.out, !a.no_figures, a.format, a.quiet).map(|_| ())
}

/// "1,2,3" or "start:stop:step" (inclusive of stop within rounding).
pub fn values(key: &str, text: &str) -> Res<Vec<f64>> {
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

pub fn sweep_cmd(a: &SweepArgs) -> Res<()> {
    let sc = load(&a.file, &a.overrides)?;
    sweep_scenario(&sc, a).map(|_| ())
}

/// A sweep's rows and the saturation onset bracket of its first (Tp, heading, seed) group, if
/// searched and found.
pub type SweepRows = (Vec<Metrics>, Option<(f64, f64)>);

/// The sweep of `a` on the scenario `sc`: prints the table and the onset, writes the folder.
fn sweep_scenario(sc: &Scenario, a: &SweepArgs) -> Res<SweepRows> {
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

/// The main job's simulation part: the paper scenario, then the H_s sweeps with the onset,
/// the TAC alone (the paper) and with the crane in the loop, side by side.
pub fn paper_cmd(out: &Path, quiet: bool) -> Res<()> {
    let sc = Scenario::paper();
    say!("\n== the paper's scenario (section 10) ==");
    run_one(&sc, &out.join("scenario"), true, Format::Csv, quiet)?;
    let args = |dir: &str| SweepArgs {
        file: None,
        overrides: Overrides {
            duration: Some(sc.duration),
            seed: None,
            rate_hz: None,
        },
        hs: "0.5:6.0:0.5".into(),
        tp: None,
        heading_deg: None,
        seeds: Vec::new(),
        threads: None,
        refine: 0.05,
        out: out.join(dir),
        quiet,
    };
    say!("\n== sweep, the TAC alone (the paper): Hs 0.5 .. 6.0 m, saturation onset ==");
    let alone = sweep_scenario(&sc, &args("sweep"))?;
    let mut in_loop = sc.clone();
    in_loop.name = "crane in the loop".into();
    in_loop.crane.in_loop = true;
    say!("\n== sweep, the crane in the loop: Hs 0.5 .. 6.0 m, saturation onset ==");
    let crane = sweep_scenario(&in_loop, &args("sweep-crane"))?;
    say!("\n== the TAC alone against the crane in the loop ==");
    say!("{}", compare_table(&alone, &crane));
    Ok(())
}
