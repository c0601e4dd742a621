//! One entry point for RAO files of any supported format, chosen by the file name.

use super::csv::rao_from_csv;
use super::rao::{RaoError, RaoTable};
use super::veres::parse_re1;
use super::wamit::parse_4;

/// The table in `text` of the file `name`: ShipX/VERES `.re1` (the table whose speed is
/// nearest `speed`, m/s), WAMIT `.4` (non-dimensional: its length scale `wamit_ulen`, m, is
/// required; there is no default, since a wrong one scales the rotations by its ratio) or this
/// project's `.csv` layout.
pub fn read_rao(
    name: &str,
    text: &str,
    wamit_ulen: Option<f64>,
    speed: f64,
) -> Result<RaoTable, RaoError> {
    let lower = name.to_ascii_lowercase();
    if lower.ends_with(".re1") {
        let (_, tables) = parse_re1(name, text)?;
        tables
            .into_iter()
            .min_by(|a, b| (a.speed - speed).abs().total_cmp(&(b.speed - speed).abs()))
            .ok_or_else(|| super::rao_rows::at(name, text.lines().count(), "no speed in the file"))
    } else if lower.ends_with(".4") {
        let ulen = wamit_ulen.ok_or_else(|| RaoError::NeedsUlen {
            file: name.to_string(),
        })?;
        parse_4(name, text, ulen)
    } else if lower.ends_with(".csv") {
        rao_from_csv(name, text)
    } else {
        Err(RaoError::UnknownFormat {
            file: name.to_string(),
        })
    }
}

/// WAMIT's length scale ULEN, m, from a geometric data file (`.gdf`): the first number of its
/// second line (WAMIT User Manual, section 6.1: line 1 a header, line 2 `ULEN GRAV`).
pub fn gdf_ulen(name: &str, text: &str) -> Result<f64, RaoError> {
    let line = text.lines().nth(1).unwrap_or_default();
    let first = line.split_whitespace().next().unwrap_or_default();
    match first.parse::<f64>() {
        Ok(u) if u.is_finite() && u > 0.0 => Ok(u),
        _ => Err(super::rao_rows::at(
            name,
            2,
            format!("expected ULEN (m, > 0) first on the second line, got `{line}`"),
        )),
    }
}

/// The `.gdf` beside a `.4` file (same stem), if there is one.
pub fn gdf_beside(rao_path: &std::path::Path) -> Option<std::path::PathBuf> {
    let gdf = rao_path.with_extension("gdf");
    gdf.is_file().then_some(gdf)
}
