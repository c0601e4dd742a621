//! The measurements `tac workspace` reports: the paper's grid hulls against the exact test,
//! the boundary-sampling hull, the conservative hull and the home point.

use super::boundary::boundary_samples;
use super::conservative::{ConservativeHull, ConservativeParams, conservative_hull};
use super::error::WorkspaceError;
use super::grid::{GridHull, grid_hull, hull_planes, search_cube, volume};
use super::montecarlo::{MonteCarloEstimate, reachable_volume, unreachable_inside};
use core::fmt;
use nalgebra::Vector3;
use parry3d_f64::math::Vector3 as PVec;
use parry3d_f64::transformation::try_convex_hull;
use std::time::Instant;
use tac_kinematics::TacGeometry;

/// Settings of the analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisOptions {
    /// Grid steps h of the paper's method, m.
    pub grid_steps: Vec<f64>,
    /// Monte Carlo samples per estimate.
    pub samples: usize,
    /// Seed of every estimate.
    pub seed: u64,
    /// Intervals per face edge of the boundary-sampling hull.
    pub face_samples_per_edge: usize,
    /// Conservative hull parameters.
    pub conservative: ConservativeParams,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        Self {
            grid_steps: vec![0.2, 0.1, 0.05],
            samples: 2_000_000,
            seed: 2016,
            face_samples_per_edge: 100,
            conservative: ConservativeParams::table4(),
        }
    }
}

/// A convex hull and how it compares with the true workspace.
#[derive(Debug, Clone)]
pub struct HullRow {
    /// What was hulled.
    pub method: String,
    /// Points handed to the hull algorithm.
    pub points: usize,
    /// Hull vertices.
    pub vertices: usize,
    /// Hull volume, m^3.
    pub volume: f64,
    /// Fraction of the hull's volume that is unreachable (Monte Carlo in its bounding box).
    pub unreachable: MonteCarloEstimate,
    /// Wall-clock build time, s (single run, informative; benches measure properly).
    pub seconds: f64,
}

/// Everything `tac workspace` prints.
#[derive(Debug, Clone)]
pub struct Analysis {
    /// Reachable volume inside the eq. (33) cube, m^3 (exact test, Monte Carlo).
    pub reachable: MonteCarloEstimate,
    /// The paper's grid hulls, one per step.
    pub grid: Vec<HullRow>,
    /// The grid hulls themselves (for figures).
    pub grid_hulls: Vec<GridHull>,
    /// Hull of the boundary sampled through FPK of the joint box's faces.
    pub faces: HullRow,
    /// The conservative hull.
    pub conservative: ConservativeHull,
    /// Its build time, s.
    pub conservative_seconds: f64,
    /// Samples its bounding box took, those it accepted, and those accepted but unreachable.
    pub conservative_test: (usize, usize, usize),
    /// Distance from the home [x_d, 0, 0] to the conservative hull's boundary, m.
    pub home_hull_clearance: f64,
}

fn aabb(points: impl Iterator<Item = Vector3<f64>>) -> ([f64; 3], [f64; 3]) {
    let (lo, hi) = points.fold(
        (
            Vector3::repeat(f64::INFINITY),
            Vector3::repeat(f64::NEG_INFINITY),
        ),
        |(lo, hi), p| (lo.inf(&p), hi.sup(&p)),
    );
    (lo.into(), hi.into())
}

/// Runs every measurement.
pub fn analyse(g: &TacGeometry<f64>, opts: &AnalysisOptions) -> Result<Analysis, WorkspaceError> {
    let (cube_lo, cube_hi) = search_cube(g);
    let reachable = reachable_volume(g, cube_lo, cube_hi, opts.samples, opts.seed);
    let mut grid = Vec::new();
    let mut grid_hulls = Vec::new();
    for &h in &opts.grid_steps {
        let t = Instant::now();
        let hull = grid_hull(g, h)?;
        let seconds = t.elapsed().as_secs_f64();
        let (lo, hi) = aabb(hull.vertices.iter().copied());
        let (unreachable, _) =
            unreachable_inside(g, lo, hi, opts.samples, opts.seed, |p| hull.contains(p));
        grid.push(HullRow {
            method: format!(
                "paper grid, h = {h} m ({} points tested, {} reachable)",
                hull.tested, hull.reachable
            ),
            points: hull.shell,
            vertices: hull.vertices.len(),
            volume: hull.volume,
            unreachable,
            seconds,
        });
        grid_hulls.push(hull);
    }
    let t = Instant::now();
    let samples = boundary_samples(g, opts.face_samples_per_edge)?;
    let pts: Vec<PVec> = samples
        .points
        .iter()
        .map(|p| PVec::new(p.x, p.y, p.z))
        .collect();
    let (verts, tris) = try_convex_hull(&pts).map_err(|_| WorkspaceError::Hull("face samples"))?;
    let seconds = t.elapsed().as_secs_f64();
    let verts: Vec<Vector3<f64>> = verts.iter().map(|v| Vector3::new(v.x, v.y, v.z)).collect();
    let planes = hull_planes(&verts, &tris);
    let (lo, hi) = aabb(verts.iter().copied());
    let (unreachable, _) = unreachable_inside(g, lo, hi, opts.samples, opts.seed, |p| {
        planes.iter().all(|(n, d)| n.dot(p) <= d + 1e-9)
    });
    let faces = HullRow {
        method: format!(
            "FPK of the joint box's faces, {} per edge",
            opts.face_samples_per_edge
        ),
        points: pts.len(),
        vertices: verts.len(),
        volume: volume(&verts, &tris),
        unreachable,
        seconds,
    };
    let t = Instant::now();
    let conservative = conservative_hull(g, &opts.conservative)?;
    let conservative_seconds = t.elapsed().as_secs_f64();
    let hull = conservative.polytope.hull()?;
    let (lo, hi) = aabb(
        conservative
            .polytope
            .vertices()
            .iter()
            .map(|v| Vector3::from(*v)),
    );
    let (bad, accepted) =
        unreachable_inside(g, lo, hi, opts.samples, opts.seed, |p| hull.contains(p));
    let false_inside = (bad.value * accepted as f64).round() as usize;
    let home_hull_clearance = -hull.signed_distance(&Vector3::new(conservative.home.x_d, 0.0, 0.0));
    Ok(Analysis {
        reachable,
        grid,
        grid_hulls,
        faces,
        conservative,
        conservative_seconds,
        conservative_test: (opts.samples, accepted, false_inside),
        home_hull_clearance,
    })
}

impl fmt::Display for Analysis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = self.reachable;
        writeln!(
            f,
            "true workspace (exact test, Monte Carlo): {:.2} +- {:.2} m^3",
            r.value, r.std_error
        )?;
        writeln!(
            f,
            "convex hulls (fraction of hull volume that is unreachable, Monte Carlo):"
        )?;
        for row in self.grid.iter().chain(core::iter::once(&self.faces)) {
            writeln!(
                f,
                "  {}: {} hull points, {} vertices, {:.2} m^3 ({:+.1}% vs true), unreachable {:.2} +- {:.2}%, built in {:.2} s",
                row.method,
                row.points,
                row.vertices,
                row.volume,
                100.0 * (row.volume / r.value - 1.0),
                100.0 * row.unreachable.value,
                100.0 * row.unreachable.std_error,
                row.seconds
            )?;
        }
        let c = &self.conservative;
        let vol = c.polytope.volume();
        let (n, acc, bad) = self.conservative_test;
        writeln!(
            f,
            "conservative hull: {} planes, {} vertices, {:.2} m^3 = {:.1}% of the true workspace (loss {:.1}%), margin {:.4} m, built in {:.2} s",
            c.polytope.planes().len(),
            c.polytope.vertices().len(),
            vol,
            100.0 * vol / r.value,
            100.0 * (1.0 - vol / r.value),
            c.margin,
            self.conservative_seconds
        )?;
        writeln!(
            f,
            "  false inside: {bad} of {acc} accepted among {n} samples of its bounding box"
        )?;
        writeln!(
            f,
            "home: x_d = {:.4} m (x_t-axis point farthest from the workspace boundary), clearance {:.4} m to the boundary, {:.4} m to the conservative hull",
            c.home.x_d, c.home.margin, self.home_hull_clearance
        )
    }
}
