//! PNG figures (plotters, bitmap backend). Text is drawn with a TrueType font read at run time:
//! `$TAC_FONT` if set, else DejaVu Sans from the usual system folders (Debian package
//! `fonts-dejavu-core`).

mod operability;
mod series;
mod stacked;
mod sweep;
mod text;
mod workspace;

pub use operability::{operability_figure, polar_figure};
pub use series::{run_title, series_figures};
pub use sweep::sweep_figure;
pub use workspace::workspace_figure;

use core::fmt;
use std::sync::OnceLock;

/// Why a figure was not written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PlotError {
    /// No usable TrueType font was found (the paths tried are listed).
    NoFont(String),
    /// Drawing or encoding failed.
    Draw(String),
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::NoFont(tried) => write!(
                f,
                "no TrueType font for figure text (tried {tried}); set TAC_FONT to a .ttf file or install fonts-dejavu-core"
            ),
            PlotError::Draw(e) => write!(f, "figure: {e}"),
        }
    }
}

impl core::error::Error for PlotError {}

const FONT_PATHS: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];

/// Registers the font as "sans-serif" once per process.
pub(crate) fn ensure_font() -> Result<(), PlotError> {
    static FONT: OnceLock<Result<(), PlotError>> = OnceLock::new();
    FONT.get_or_init(|| {
        let env = std::env::var("TAC_FONT").ok();
        let candidates: Vec<String> = env
            .into_iter()
            .chain(FONT_PATHS.iter().map(|s| s.to_string()))
            .collect();
        for path in &candidates {
            if let Ok(bytes) = std::fs::read(path) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if plotters::style::register_font(
                    "sans-serif",
                    plotters::style::FontStyle::Normal,
                    bytes,
                )
                .is_ok()
                {
                    return Ok(());
                }
            }
        }
        Err(PlotError::NoFont(candidates.join(", ")))
    })
    .clone()
}

pub(crate) fn draw_err<E: fmt::Debug>(e: E) -> PlotError {
    PlotError::Draw(format!("{e:?}"))
}
