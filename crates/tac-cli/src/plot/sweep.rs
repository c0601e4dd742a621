//! The sweep figure: errors, time saturated and the workspace margin against H_s.

use super::PlotError;
use super::stacked::{BLUE, GREEN, GREY, Line, ORANGE, Panel, RED, Shade, line, stacked};
use plotters::prelude::RGBColor;
use std::path::Path;
use tac_sim::Metrics;

/// The sweep figure against H_s. One (T_p, heading) group: errors (log scale), time saturated
/// and the workspace margin, a curve per seed. Several: a panel of errors per group (a facet:
/// its T_p and heading in the axis label), seeds as curves of the same colours, the H_s range
/// where a run saturated shaded; no legend grows with the number of runs.
pub fn sweep_figure(path: &Path, rows: &[Metrics], title: &str) -> Result<(), PlotError> {
    let mut groups: Vec<((f64, f64), Vec<&Metrics>)> = Vec::new();
    for m in rows {
        let key = (m.tp, m.relative_heading_deg);
        match groups.iter_mut().find(|g| g.0 == key) {
            Some(g) => g.1.push(m),
            None => groups.push((key, vec![m])),
        }
    }
    let panels = if groups.len() == 1 {
        let ms = &groups[0].1;
        vec![
            Panel {
                log_y: true,
                markers: true,
                shades: saturated(ms),
                ..Panel::new("error (m)", errors(ms))
            },
            Panel {
                markers: true,
                ..Panel::new(
                    "saturated (% of time)",
                    curves(
                        ms,
                        &|m| 100.0 * m.saturated_fraction,
                        "time saturated",
                        GREEN,
                    ),
                )
            },
            Panel {
                markers: true,
                ..Panel::new(
                    "min margin (m)",
                    curves(ms, &|m| m.min_margin, "min workspace margin", GREEN),
                )
            },
        ]
    } else {
        groups
            .iter()
            .map(|((tp, heading), ms)| Panel {
                log_y: true,
                markers: true,
                shades: saturated(ms),
                ..Panel::new(
                    format!("Tp {tp} s, {heading:.0} deg: error (m)"),
                    errors(ms),
                )
            })
            .collect()
    };
    stacked(path, title, "significant wave height Hs (m)", &panels)
}

/// A curve per seed of `f` against H_s, labelled once (with the number of seeds).
fn curves(ms: &[&Metrics], f: &dyn Fn(&Metrics) -> f64, label: &str, color: RGBColor) -> Vec<Line> {
    let mut seeds: Vec<u64> = ms.iter().map(|m| m.seed).collect();
    seeds.sort_unstable();
    seeds.dedup();
    seeds
        .iter()
        .enumerate()
        .map(|(n, &seed)| {
            let mut pts: Vec<(f64, f64)> = ms
                .iter()
                .filter(|m| m.seed == seed)
                .map(|m| (m.hs, f(m)))
                .collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let label = if n == 0 && seeds.len() > 1 {
                format!("{label} ({} seeds)", seeds.len())
            } else if n == 0 {
                label.to_string()
            } else {
                String::new()
            };
            line(&label, color, false, pts)
        })
        .collect::<Vec<_>>()
}

/// e_s RMS, e_c RMS and e_c max.
fn errors(ms: &[&Metrics]) -> Vec<Line> {
    let mut v = curves(ms, &|m| m.e_s.norm.rms, "$e_s$ RMS", ORANGE);
    v.extend(curves(ms, &|m| m.e_c.norm.rms, "$e_c$ RMS", BLUE));
    v.extend(curves(ms, &|m| m.e_c.norm.max, "$e_c$ max", GREY));
    v
}

/// The H_s range where a run saturated, shaded.
fn saturated(ms: &[&Metrics]) -> Vec<Shade> {
    let hs: Vec<f64> = ms
        .iter()
        .filter(|m| m.saturated_time > 0.0)
        .map(|m| m.hs)
        .collect();
    let lo = hs.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ms.iter().map(|m| m.hs).fold(f64::NEG_INFINITY, f64::max);
    if hs.is_empty() {
        Vec::new()
    } else {
        vec![Shade {
            from: lo,
            to: hi,
            color: RED,
            label: "a run saturated",
        }]
    }
}
