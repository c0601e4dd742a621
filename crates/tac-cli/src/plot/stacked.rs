//! Panels stacked over a shared x axis: the layout of every time-series and sweep figure.
//! Titles and legends take `$symbols$` (`text.rs`); shaded x intervals mark saturation and
//! time outside compensation. The colours are the Python module's too (`tac.plot.COLORS`):
//! blue the compensated quantity, orange the uncompensated one or a reference, grey targets.

use super::text;
use super::{PlotError, draw_err, ensure_font};
use plotters::coord::Shift;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::prelude::*;
use std::path::Path;

/// One curve: label, colour, dashed, points.
pub struct Line {
    pub label: String,
    pub color: RGBColor,
    pub dashed: bool,
    pub points: Vec<(f64, f64)>,
}

/// An x interval shaded in a colour, with its legend label.
#[derive(Clone)]
pub struct Shade {
    pub from: f64,
    pub to: f64,
    pub color: RGBColor,
    pub label: &'static str,
}

/// One panel.
pub struct Panel {
    pub y_label: String,
    pub log_y: bool,
    /// Dots at the points (for a few points, as a sweep's).
    pub markers: bool,
    pub lines: Vec<Line>,
    pub shades: Vec<Shade>,
}

impl Panel {
    /// A panel of lines, linear y, no markers or shading.
    pub fn new(y_label: impl Into<String>, lines: Vec<Line>) -> Self {
        Self {
            y_label: y_label.into(),
            log_y: false,
            markers: false,
            lines,
            shades: Vec::new(),
        }
    }
}

pub const BLUE: RGBColor = RGBColor(31, 119, 180);
pub const ORANGE: RGBColor = RGBColor(230, 120, 20);
pub const GREEN: RGBColor = RGBColor(44, 160, 44);
pub const GREY: RGBColor = RGBColor(110, 110, 110);
pub const RED: RGBColor = RGBColor(214, 39, 40);
pub const PURPLE: RGBColor = RGBColor(148, 103, 189);

pub fn line(label: &str, color: RGBColor, dashed: bool, points: Vec<(f64, f64)>) -> Line {
    Line {
        label: label.into(),
        color,
        dashed,
        points,
    }
}

/// The legend in the plotting area's upper-right corner: a sample of each line and each shade
/// kind, with its label.
fn legend(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    lines: &[Line],
    shades: &[Shade],
) -> Result<(), PlotError> {
    let size = 15.0;
    let mut entries: Vec<(&str, RGBColor, u8)> = lines
        .iter()
        .map(|l| (l.label.as_str(), l.color, u8::from(l.dashed)))
        .collect();
    for s in shades {
        if !entries.iter().any(|e| e.0 == s.label) {
            entries.push((s.label, s.color, 2));
        }
    }
    let entries: Vec<_> = entries.into_iter().filter(|e| !e.0.is_empty()).collect();
    if entries.is_empty() {
        return Ok(());
    }
    let w = entries
        .iter()
        .map(|e| text::width(area, e.0, size))
        .max()
        .unwrap_or(0)
        + 44;
    let h = 22 * entries.len() as i32 + 8;
    let (aw, _) = area.dim_in_pixel();
    let x0 = aw as i32 - w - 10;
    area.draw(&Rectangle::new(
        [(x0, 8), (x0 + w, 8 + h)],
        WHITE.mix(0.85).filled(),
    ))
    .map_err(draw_err)?;
    area.draw(&Rectangle::new(
        [(x0, 8), (x0 + w, 8 + h)],
        BLACK.stroke_width(1),
    ))
    .map_err(draw_err)?;
    for (n, (label, color, kind)) in entries.iter().enumerate() {
        let y = 8 + 15 + 22 * n as i32;
        let sample: [(i32, i32); 2] = [(x0 + 8, y), (x0 + 30, y)];
        match kind {
            2 => area
                .draw(&Rectangle::new(
                    [(x0 + 8, y - 7), (x0 + 30, y + 7)],
                    color.mix(0.25).filled(),
                ))
                .map_err(draw_err)?,
            1 => area
                .draw(&PathElement::new(sample.to_vec(), color.stroke_width(1)))
                .map_err(draw_err)?,
            _ => area
                .draw(&PathElement::new(sample.to_vec(), color.stroke_width(3)))
                .map_err(draw_err)?,
        }
        text::draw(area, (x0 + 36, y), label, size, &BLACK)?;
    }
    Ok(())
}

/// Draws `panels` stacked into `path` under `title` (one line per `\n`, the first larger).
pub fn stacked(path: &Path, title: &str, x_label: &str, panels: &[Panel]) -> Result<(), PlotError> {
    ensure_font()?;
    let lines: Vec<&str> = title.lines().collect();
    let head = 20 + 30 * lines.len() as u32;
    let height = head + 260 * panels.len() as u32;
    let root = BitMapBackend::new(path, (1200, height)).into_drawing_area();
    root.fill(&WHITE).map_err(draw_err)?;
    for (n, l) in lines.iter().enumerate() {
        let size = if n == 0 { 24.0 } else { 18.0 };
        let tw = text::width(&root, l, size);
        text::draw(
            &root,
            ((1200 - tw).max(0) / 2, 22 + 30 * n as i32),
            l,
            size,
            &BLACK,
        )?;
    }
    let (_, body) = root.split_vertically(head);
    let areas = body.split_evenly((panels.len(), 1));
    for (area, panel) in areas.iter().zip(panels) {
        let pts = panel.lines.iter().flat_map(|l| l.points.iter());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(x, y) in pts {
            if x.is_finite() && y.is_finite() && (!panel.log_y || y > 0.0) {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
        if x0 > x1 {
            continue;
        }
        if x1 <= x0 {
            x1 = x0 + 1.0;
        }
        let mut builder = ChartBuilder::on(area);
        builder
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(90);
        if panel.log_y {
            let (lo, hi) = (y0.max(1e-9) / 2.0, y1.max(y0.max(1e-9) * 10.0) * 2.0);
            let mut chart = builder
                .build_cartesian_2d(x0..x1, (lo..hi).log_scale())
                .map_err(draw_err)?;
            draw_panel(&mut chart, panel, x_label, (lo, hi))?;
        } else {
            let pad = ((y1 - y0) * 0.08).max(1e-9);
            let (lo, hi) = (y0 - pad, y1 + pad);
            let mut chart = builder
                .build_cartesian_2d(x0..x1, lo..hi)
                .map_err(draw_err)?;
            draw_panel(&mut chart, panel, x_label, (lo, hi))?;
        }
    }
    root.present().map_err(draw_err)
}

/// One panel on its chart (linear or log y over [lo, hi]): the grid and labels, the shaded
/// intervals, the lines (a log axis drops points <= 0) and the legend.
fn draw_panel<'a, X, Y>(
    chart: &mut ChartContext<'a, BitMapBackend<'a>, Cartesian2d<X, Y>>,
    panel: &Panel,
    x_label: &str,
    (lo, hi): (f64, f64),
) -> Result<(), PlotError>
where
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(panel.y_label.as_str())
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(draw_err)?;
    for s in &panel.shades {
        chart
            .draw_series([Rectangle::new(
                [(s.from, lo), (s.to, hi)],
                s.color.mix(0.25).filled(),
            )])
            .map_err(draw_err)?;
    }
    for l in &panel.lines {
        let pts: Vec<_> = l
            .points
            .iter()
            .copied()
            .filter(|p| !panel.log_y || p.1 > 0.0)
            .collect();
        let style = ShapeStyle::from(&l.color).stroke_width(if l.dashed { 1 } else { 2 });
        if l.dashed {
            chart
                .draw_series(DashedLineSeries::new(pts.iter().copied(), 8, 5, style))
                .map_err(draw_err)?;
        } else {
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), style))
                .map_err(draw_err)?;
        }
        if panel.markers {
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 3, l.color.filled())))
                .map_err(draw_err)?;
        }
    }
    legend(
        &chart.plotting_area().strip_coord_spec(),
        &panel.lines,
        &panel.shades,
    )
}
