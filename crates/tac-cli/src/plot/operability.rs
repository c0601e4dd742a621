//! Operability figures: the scatter diagram per heading shaded by the verdict with the limit
//! line, and percent operability against heading on a polar plot.

use super::{PlotError, draw_err, ensure_font};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use tac_operability::{Operability, Source};

/// Cell colour: green operable, red not; darker where the sea state is more frequent.
fn shade(operable: bool, probability: f64, max_p: f64) -> RGBColor {
    let w = if max_p > 0.0 && probability > 0.0 {
        // Log scale over four decades below the most frequent cell.
        ((probability / max_p).log10() / 4.0 + 1.0).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mix = |light: f64, dark: f64| (light + (dark - light) * w) as u8;
    if operable {
        RGBColor(mix(225.0, 30.0), mix(245.0, 140.0), mix(225.0, 60.0))
    } else {
        RGBColor(mix(250.0, 190.0), mix(225.0, 40.0), mix(225.0, 40.0))
    }
}

/// Bin edges from centres (half-way between neighbours; the ends mirrored).
fn edges(c: &[f64]) -> Vec<f64> {
    let n = c.len();
    if n == 1 {
        return vec![c[0] - 0.5, c[0] + 0.5];
    }
    let mut e = vec![c[0] - 0.5 * (c[1] - c[0])];
    e.extend(c.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    e.push(c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]));
    e
}

/// One panel per heading: the scatter diagram's cells shaded by verdict and frequency, the
/// simulated cells dotted, the limiting H_s as a black step line, the screen's own estimate
/// dashed.
pub fn operability_figure(path: &Path, op: &Operability) -> Result<(), PlotError> {
    ensure_font()?;
    let nk = op.headings_deg.len();
    let cols = nk.clamp(1, 4);
    let rows = nk.div_ceil(cols);
    let width = 420 * cols as u32;
    let root = BitMapBackend::new(path, (width, 60 + 380 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(draw_err)?;
    let crit: Vec<String> = op.criteria.iter().map(ToString::to_string).collect();
    let title = format!(
        "'{}', {} s: {} (green operable, red not; darker: more frequent; dots: simulated)",
        op.scenario,
        op.duration,
        crit.join(", ")
    );
    // About 0.55 em per character: the title fits the width.
    let size = (f64::from(width) / (0.55 * title.len() as f64)).clamp(11.0, 22.0);
    let root = root
        .titled(&title, ("sans-serif", size))
        .map_err(draw_err)?;
    let grid = Grid {
        op,
        he: edges(&op.hs),
        pe: edges(&op.period),
        max_p: op.probability.iter().copied().fold(0.0, f64::max),
        period_label: if op.period_kind == "tz_s" {
            "T_z (s)"
        } else {
            "T_p (s)"
        },
    };
    for (k, area) in root.split_evenly((rows, cols)).iter().enumerate().take(nk) {
        grid.heading_panel(area, k)?;
    }
    root.present().map_err(draw_err)
}

/// Percent of time operable against the relative wave heading (180 head seas at the top, 90
/// to the right), rings every 25 %.
pub fn polar_figure(path: &Path, op: &Operability) -> Result<(), PlotError> {
    ensure_font()?;
    let root = BitMapBackend::new(path, (720, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(draw_err)?;
    let title = format!(
        "Time operable (%) by relative wave heading: '{}'",
        op.scenario
    );
    let root = root.titled(&title, ("sans-serif", 20)).map_err(draw_err)?;
    let (w, h) = root.dim_in_pixel();
    let (cx, cy) = (f64::from(w) / 2.0, f64::from(h) / 2.0);
    let r_max = 0.4 * f64::from(w.min(h));
    // Heading theta (deg) to pixel: 180 up, 90 right.
    let at = |theta_deg: f64, pct: f64| {
        let a = (180.0 - theta_deg).to_radians();
        let r = r_max * pct / 100.0;
        ((cx + r * a.sin()) as i32, (cy - r * a.cos()) as i32)
    };
    let grey = RGBColor(190, 190, 190);
    for pct in [25.0, 50.0, 75.0, 100.0] {
        let ring: Vec<_> = (0..=72).map(|k| at(5.0 * f64::from(k), pct)).collect();
        root.draw(&PathElement::new(ring, grey)).map_err(draw_err)?;
        root.draw(&Text::new(
            format!("{pct:.0} %"),
            at(180.0 - 8.0, pct),
            ("sans-serif", 13)
                .into_font()
                .color(&RGBColor(120, 120, 120)),
        ))
        .map_err(draw_err)?;
    }
    for k in 0..12 {
        let th = 30.0 * f64::from(k);
        root.draw(&PathElement::new(vec![at(th, 0.0), at(th, 100.0)], grey))
            .map_err(draw_err)?;
        let (x, y) = at(th, 112.0);
        root.draw(&Text::new(
            format!("{th:.0}"),
            (x - 12, y - 7),
            ("sans-serif", 15).into_font(),
        ))
        .map_err(draw_err)?;
    }
    let mut pts: Vec<(f64, f64)> = op
        .headings_deg
        .iter()
        .zip(&op.percent_operable)
        .map(|(&h, &p)| (h.rem_euclid(360.0), p))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut poly: Vec<_> = pts.iter().map(|&(h, p)| at(h, p)).collect();
    if pts.len() > 2 {
        poly.push(poly[0]);
    }
    let blue = RGBColor(31, 119, 180);
    root.draw(&PathElement::new(poly, blue.stroke_width(3)))
        .map_err(draw_err)?;
    for &(h, p) in &pts {
        root.draw(&Circle::new(at(h, p), 4, blue.filled()))
            .map_err(draw_err)?;
    }
    root.draw(&Text::new(
        "180 = head seas",
        (10, (f64::from(h) - 24.0) as i32),
        ("sans-serif", 14).into_font(),
    ))
    .map_err(draw_err)?;
    root.present().map_err(draw_err)
}

/// The operability figure's bins and shading, the same in every heading's panel.
struct Grid<'a> {
    op: &'a Operability,
    /// Bin edges in H_s and in the period.
    he: Vec<f64>,
    pe: Vec<f64>,
    /// The most probable cell's probability.
    max_p: f64,
    period_label: &'static str,
}

impl Grid<'_> {
    /// Heading `k`'s panel: the cells, then the limit lines.
    fn heading_panel(
        &self,
        area: &DrawingArea<BitMapBackend<'_>, Shift>,
        k: usize,
    ) -> Result<(), PlotError> {
        let (op, he, pe, max_p, period_label) =
            (self.op, &self.he, &self.pe, self.max_p, self.period_label);
        let (nh, np) = (op.hs.len(), op.period.len());
        let caption = format!(
            "heading {} deg: {:.1} % operable",
            op.headings_deg[k], op.percent_operable[k]
        );
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 18))
            .margin(8)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(pe[0]..pe[np], he[0]..he[nh])
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(period_label)
            .y_desc("H_s (m)")
            .draw()
            .map_err(draw_err)?;
        for i in 0..nh {
            for j in 0..np {
                let c = (k * nh + i) * np + j;
                let cell = &op.cells[c];
                let fill = shade(cell.operable, op.probability[i * np + j], max_p);
                chart
                    .draw_series([Rectangle::new(
                        [(pe[j], he[i]), (pe[j + 1], he[i + 1])],
                        fill.filled(),
                    )])
                    .map_err(draw_err)?;
                if cell.source == Source::Simulated {
                    chart
                        .draw_series([Circle::new((op.period[j], op.hs[i]), 2, BLACK.filled())])
                        .map_err(draw_err)?;
                }
            }
        }
        // Limit lines: the top edge of the last operable bin, as steps over the periods.
        let steps = |h: &dyn Fn(usize) -> Option<f64>| -> Vec<(f64, f64)> {
            (0..np)
                .filter_map(|j| h(j).map(|y| [(pe[j], y), (pe[j + 1], y)]))
                .flatten()
                .collect()
        };
        let simulated = steps(&|j| {
            let lo = op.limit_hs[k * np + j];
            Some(lo.map_or(he[0], |h| {
                he[op.hs.iter().position(|&x| x == h).unwrap_or(0) + 1]
            }))
        });
        chart
            .draw_series(LineSeries::new(simulated, BLACK.stroke_width(2)))
            .map_err(draw_err)?;
        let screen = steps(&|j| {
            let beyond = op.screen_limit_beyond[k * np + j];
            op.screen_limit_hs[k * np + j].map(|s| if beyond { he[nh] } else { s.max(he[0]) })
        });
        chart
            .draw_series(DashedLineSeries::new(
                screen,
                6,
                4,
                RGBColor(80, 80, 80).stroke_width(1),
            ))
            .map_err(draw_err)?;
        Ok(())
    }
}
