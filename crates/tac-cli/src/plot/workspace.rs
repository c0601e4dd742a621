//! 3D figure of the workspace: boundary points, the paper's grid hull and the conservative hull.

use super::{PlotError, draw_err, ensure_font};
use nalgebra::Vector3;
use plotters::prelude::*;
use std::path::Path;

/// Draws `boundary` points (dW, grey), the edges of `outer` triangles (the paper's convex hull,
/// orange) and of `inner` faces (the conservative hull, blue) in {t}, x_t up, to a PNG.
pub fn workspace_figure(
    path: &Path,
    boundary: &[Vector3<f64>],
    outer: (&[Vector3<f64>], &[[u32; 3]]),
    inner: &[Vec<Vector3<f64>>],
    title: &str,
) -> Result<(), PlotError> {
    ensure_font()?;
    let root = BitMapBackend::new(path, (1200, 1000)).into_drawing_area();
    root.fill(&WHITE).map_err(draw_err)?;
    let (lo, hi) = boundary.iter().fold(
        (
            Vector3::repeat(f64::INFINITY),
            Vector3::repeat(f64::NEG_INFINITY),
        ),
        |(lo, hi), p| (lo.inf(p), hi.sup(p)),
    );
    let half = ((hi - lo).max() * 0.5).max(1e-3);
    let c = (lo + hi) * 0.5;
    // Plot axes: horizontal y_t, z_t and vertical x_t (plotters' 3D y is up).
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 28))
        .margin(20)
        .build_cartesian_3d(
            c.y - half..c.y + half,
            c.x - half..c.x + half,
            c.z - half..c.z + half,
        )
        .map_err(draw_err)?;
    chart.with_projection(|mut pb| {
        pb.pitch = 0.35;
        pb.yaw = 0.6;
        pb.scale = 0.85;
        pb.into_matrix()
    });
    chart
        .configure_axes()
        .x_labels(5)
        .y_labels(5)
        .z_labels(5)
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(draw_err)?;
    let to3 = |p: &Vector3<f64>| (p.y, p.x, p.z);
    chart
        .draw_series(
            boundary
                .iter()
                .map(|p| Circle::new(to3(p), 1, RGBColor(150, 150, 150).filled())),
        )
        .map_err(draw_err)?
        .label("workspace boundary FPK(faces of the joint box)")
        .legend(|(x, y)| Circle::new((x + 10, y), 4, RGBColor(150, 150, 150).filled()));
    let (verts, tris) = outer;
    let orange = RGBColor(230, 120, 20).mix(0.45);
    let edges = tris.iter().flat_map(|t| {
        let [a, b, c2] = t.map(|i| verts.get(i as usize).copied().unwrap_or_default());
        [(a, b), (b, c2), (c2, a)]
    });
    chart
        .draw_series(
            edges.map(|(a, b)| PathElement::new(vec![to3(&a), to3(&b)], orange.stroke_width(1))),
        )
        .map_err(draw_err)?
        .label("paper: convex hull of the reachable grid")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], orange.stroke_width(3)));
    let blue = RGBColor(20, 70, 200);
    let face_edges = inner.iter().flat_map(|face| {
        let n = face.len();
        (0..n).map(move |j| (face[j], face[(j + 1) % n]))
    });
    chart
        .draw_series(
            face_edges.map(|(a, b)| PathElement::new(vec![to3(&a), to3(&b)], blue.stroke_width(3))),
        )
        .map_err(draw_err)?
        .label("conservative runtime hull (inside the workspace)")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], blue.stroke_width(3)));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 18))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(draw_err)?;
    root.present().map_err(draw_err)
}
