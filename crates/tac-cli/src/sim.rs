//! The `simulate`, `sweep`, `preset` commands and the simulation part of `paper`.

use crate::output::{metrics_json, series_csv, summary, sweep_csv, sweep_table};
use crate::plot::{series_figures, sweep_figure};
use crate::{Overrides, SimulateArgs, SweepArgs};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::time::Instant;
use tac_sim::{Metrics, Scenario, SweepSpec, run_all, saturation_onset, simulate, thread_pool};

type Res<T> = Result<T, Box<dyn core::error::Error>>;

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

fn bar(len: u64, quiet: bool, what: &str) -> ProgressBar {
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

/// Runs one scenario, writes its files into `out`, prints the summary.
pub fn run_one(sc: &Scenario, out: &Path, figures: bool, quiet: bool) -> Res<Metrics> {
    let pb = bar(1000, quiet, "simulating");
    let start = Instant::now();
    let result = simulate(sc, &mut |f| pb.set_position((f * 1000.0) as u64))?;
    pb.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    let m = &result.metrics;
    say!("{}", summary(m));
    say!(
        "speed: {:.0} s simulated in {wall:.2} s wall clock ({:.0}x real time at {} Hz control)",
        sc.duration,
        sc.duration / wall,
        sc.control.rate_hz
    );
    std::fs::create_dir_all(out)?;
    std::fs::write(out.join("metrics.json"), metrics_json(m))?;
    std::fs::write(out.join("scenario.toml"), sc.to_toml())?;
    if !result.series.t.is_empty() {
        std::fs::write(out.join("series.csv"), series_csv(&result.series))?;
        if figures {
            let [t0, t1] = sc
                .output
                .plot_window
                .unwrap_or([sc.settle, (sc.settle + 120.0).min(sc.duration)]);
            let paths = series_figures(out, &result.series, t0, t1, &sc.name)?;
            for p in paths {
                say!("figure: {}", p.display());
            }
        }
    }
    let series = if result.series.t.is_empty() {
        ""
    } else {
        ", series.csv"
    };
    say!(
        "wrote {}/{{metrics.json, scenario.toml{series}}}",
        out.display()
    );
    Ok(result.metrics)
}

pub fn simulate_cmd(a: &SimulateArgs) -> Res<()> {
    let mut sc = load(&a.file, &a.overrides)?;
    if let Some(hs) = a.hs {
        sc.sea.hs = hs;
    }
    run_one(&sc, &a.out, !a.no_figures, a.quiet).map(|_| ())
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
    let scenarios = spec.scenarios(&sc);
    for s in &scenarios {
        s.validate()?;
    }
    let pool = thread_pool(a.threads)?;
    let pb = bar(scenarios.len() as u64, a.quiet, "sweep");
    let start = Instant::now();
    let single_group = spec.tp.len() <= 1 && spec.heading_deg.len() <= 1 && spec.seeds.len() <= 1;
    let (onset, rows) = pool.install(|| {
        if single_group && a.refine > 0.0 {
            let base = scenarios.first().cloned().unwrap_or(sc.clone());
            saturation_onset(&base, &spec.hs, a.refine, &|_, _| pb.inc(1))
                .map(|o| (o.bracket, o.runs))
        } else {
            run_all(&scenarios, &|_, _| pb.inc(1)).map(|r| (None, r))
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
    match onset {
        Some((lo, hi)) => say!(
            "saturation starts between Hs = {lo:.2} m (no saturation) and {hi:.2} m (the paper: compensation up to and including 3.0 m)"
        ),
        None if single_group => say!("no run saturated"),
        None => {}
    }
    std::fs::create_dir_all(&a.out)?;
    std::fs::write(a.out.join("sweep.csv"), sweep_csv(&rows))?;
    std::fs::write(
        a.out.join("sweep.json"),
        serde_json::to_string_pretty(&rows)?,
    )?;
    let png = a.out.join("sweep.png");
    sweep_figure(&png, &rows, &format!("{}: sweep over Hs", sc.name))?;
    say!(
        "wrote {}/{{sweep.csv, sweep.json, sweep.png}}",
        a.out.display()
    );
    Ok(())
}

/// The main job's simulation part: the paper scenario, then the H_s sweep with the onset.
pub fn paper_cmd(out: &Path, quiet: bool) -> Res<()> {
    let sc = Scenario::paper();
    say!("\n== the paper's scenario (section 10) ==");
    run_one(&sc, &out.join("scenario"), true, quiet)?;
    say!("\n== sweep: Hs 0.5 .. 5.0 m, saturation onset ==");
    sweep_cmd(&SweepArgs {
        file: None,
        overrides: Overrides {
            duration: Some(sc.duration),
            seed: None,
            rate_hz: None,
        },
        hs: "0.5:5.0:0.5".into(),
        tp: None,
        heading_deg: None,
        seeds: Vec::new(),
        threads: None,
        refine: 0.05,
        out: out.join("sweep"),
        quiet,
    })
}
