//! `tac view`: a run's output folder as `view.html`, the run in 3D in a browser (tac-view),
//! offline, in one file.

use super::Res;
use crate::write::read_back::{for_each_sample, series_file};
use std::path::{Path, PathBuf};
use tac_sim::{Metrics, Scenario};
use tac_view::{At, SceneBuilder, ViewOptions};

/// Where the view opens and at what frame rate (shared by `tac view` and `tac simulate --view`).
#[derive(clap::Args, Debug, Clone)]
pub struct ViewOpts {
    /// Where the view opens: `start`, `worst-e_c` (the largest e_c from the settle time on),
    /// `first-saturation`, or a time in seconds. The page's address can also say `#t=731.2`.
    #[arg(long, default_value = "start", value_parser = parse_at)]
    pub at: At,
    /// Frames per second of run time kept for the 3D view, Hz (a run longer than 36 000
    /// frames at this rate is kept at a lower one).
    #[arg(long, default_value_t = ViewOptions::default().frame_hz)]
    pub frame_hz: f64,
}

fn parse_at(s: &str) -> Result<At, String> {
    s.parse::<At>().map_err(|e| e.to_string())
}

#[derive(clap::Args)]
pub struct ViewArgs {
    /// An output folder of `tac simulate` (scenario.toml and series.csv, series.parquet or
    /// series.nc; metrics.json for the header's figures if it is there).
    pub dir: PathBuf,
    #[command(flatten)]
    pub view: ViewOpts,
    /// The file to write (default: DIR/view.html).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

impl ViewOpts {
    fn options(&self) -> ViewOptions {
        ViewOptions {
            at: self.at,
            frame_hz: self.frame_hz,
        }
    }
}

/// The view's HTML of the run whose series file is in `dir`, for scenario `sc`.
pub fn view_html(
    dir: &Path,
    sc: &Scenario,
    metrics: Option<&Metrics>,
    opts: &ViewOpts,
) -> Res<String> {
    let path = series_file(dir).map_err(|e| {
        if dir.join("log.csv").is_file() {
            format!(
                "{e}; its log.csv is `tac run`'s, the controller's side only (no vessel or \
                 TCP truth to draw): view the simulated run of the same scenario instead"
            )
            .into()
        } else {
            e
        }
    })?;
    let mut b = SceneBuilder::new(sc, &opts.options())?;
    for_each_sample(&path, &mut |s| Ok(b.push(s)?))?;
    let scene = b.finish()?;
    for note in &scene.notes {
        eprintln!("note: {note}");
    }
    Ok(tac_view::html(&scene, metrics))
}

pub fn view_cmd(a: &ViewArgs) -> Res<()> {
    let toml = a.dir.join("scenario.toml");
    let sc = Scenario::from_file(&toml)?;
    let metrics_path = a.dir.join("metrics.json");
    let metrics: Option<Metrics> = match std::fs::read_to_string(&metrics_path) {
        Ok(text) => Some(
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", metrics_path.display()))?,
        ),
        Err(_) => None,
    };
    let html = view_html(&a.dir, &sc, metrics.as_ref(), &a.view)?;
    let out = a.out.clone().unwrap_or_else(|| a.dir.join("view.html"));
    std::fs::write(&out, &html).map_err(|e| format!("{}: {e}", out.display()))?;
    say!(
        "wrote {} ({:.1} MB): open it in a browser (offline; `#t=SECONDS` in the address opens at a time)",
        out.display(),
        html.len() as f64 / 1e6
    );
    Ok(())
}
