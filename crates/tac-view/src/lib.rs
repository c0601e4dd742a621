//! A run seen in 3D (issue 33): the vessel, the crane, the TAC's base, arms, rods and plate,
//! the wire and the load, the workspace hull, the target and the TCP's trail, from a
//! scenario and its recorded series, written as one self-contained HTML file that opens
//! offline in a browser (three.js r111, vendored with its licence in `vendor/three`).
//!
//! The bodies' poses are computed here with the project's kinematics (`scene.rs`): the
//! crane's joints from its DH chain, the TAC base from eq. (49), the knees from the recorded
//! joint angles (eq. 3), the plate by FPK; the page only places them. The series is read a
//! sample at a time ([`SceneBuilder::push`]) and kept at the view's frame rate (25 Hz by
//! default, at most [`MAX_FRAMES`] frames), with each frame's largest e_c and e_s so the
//! plots keep every peak; the moment the view opens at ([`At`]) is a frame of its own.
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let sc = tac_sim::Scenario::paper();
//! let run = tac_sim::simulate(&sc, &mut |_| {})?;
//! let opts = tac_view::ViewOptions::default();
//! let html = tac_view::html_of_series(&sc, &run.series, Some(&run.metrics), &opts)?;
//! std::fs::write("view.html", html)?;
//! # Ok(()) }
//! ```

mod html;
mod sample;
mod scene;

pub use html::html;
pub use sample::Sample;
pub use scene::{
    F_CRANE_B, F_KNEES_T, F_LOAD_N, F_O_B_N, F_O_T_N, F_P_C_N, F_P_C_T, F_P_D_N, F_P_S_N, F_Q_B_N,
    F_Q_T_N, FRAME, Fixed, HullShape, LAYOUT, MAX_FRAMES, SEA_COMPONENTS, Scene, SceneBuilder,
    SeaSurface,
};

use tac_sim::{Metrics, Scenario, Series};

/// The moment the view opens at.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum At {
    /// The start of the run.
    #[default]
    Start,
    /// The sample nearest to this time, s.
    Time(f64),
    /// The largest e_c from `settle` on (`worst-e_c`).
    WorstEc,
    /// The first sample whose reference was saturated (`first-saturation`).
    FirstSaturation,
}

impl std::str::FromStr for At {
    type Err = ViewError;

    /// `start`, `worst-e_c`, `first-saturation`, or a time in seconds (`731.2`).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "start" => Ok(At::Start),
            "worst-e_c" => Ok(At::WorstEc),
            "first-saturation" => Ok(At::FirstSaturation),
            _ => match s.parse::<f64>() {
                Ok(t) if t.is_finite() && t >= 0.0 => Ok(At::Time(t)),
                _ => Err(ViewError::Option {
                    field: "at",
                    message: format!(
                        "{s:?} is none of start, worst-e_c, first-saturation or a time >= 0 s"
                    ),
                }),
            },
        }
    }
}

/// How the view is made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewOptions {
    /// The moment the view opens at.
    pub at: At,
    /// Frames per second of run time kept for the 3D view, Hz (default 25; a run longer than
    /// [`MAX_FRAMES`] frames at this rate is kept at a lower one).
    pub frame_hz: f64,
}

impl Default for ViewOptions {
    fn default() -> Self {
        Self {
            at: At::Start,
            frame_hz: 25.0,
        }
    }
}

/// Why a view could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ViewError {
    /// The scenario does not build.
    #[error("scenario: {0}")]
    Scenario(String),
    /// The scenario records no series (`output.series_hz = 0`).
    #[error("the run recorded no series (output.series_hz = 0): a view needs one")]
    NoSeries,
    /// A sample of the series cannot be drawn.
    #[error("series row {row}: {message}")]
    Series {
        /// The row (0 = the first sample).
        row: usize,
        /// What is wrong with it.
        message: String,
    },
    /// An option out of its bounds.
    #[error("{field}: {message}")]
    Option {
        /// The option.
        field: &'static str,
        /// Its bound.
        message: String,
    },
}

/// The scene of an in-memory series of `sc`.
pub fn scene_of_series(
    sc: &Scenario,
    series: &Series,
    opts: &ViewOptions,
) -> Result<Scene, ViewError> {
    let mut b = SceneBuilder::new(sc, opts)?;
    for i in 0..series.len() {
        if let Some(s) = Sample::from_series(series, i) {
            b.push(&s)?;
        }
    }
    b.finish()
}

/// The view's HTML of an in-memory series of `sc` (with the run's metrics in its header when
/// given).
pub fn html_of_series(
    sc: &Scenario,
    series: &Series,
    metrics: Option<&Metrics>,
    opts: &ViewOptions,
) -> Result<String, ViewError> {
    Ok(html(&scene_of_series(sc, series, opts)?, metrics))
}
