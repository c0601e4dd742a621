//! A convex polytope inside the true (non-convex) workspace: every point it accepts is
//! reachable.
//!
//! Method. Sample the boundary dW as the image of the joint box's faces (see
//! [`super::boundary`]). Over a fixed set of plane directions n_k, find offsets d_k such that
//! every boundary sample q lies at least `margin` outside the polytope, i.e.
//! max_k (n_k . q - d_k) >= margin, while keeping the d_k large. The polytope is grown from a
//! small one around the home point (which excludes every sample): in each sweep every plane
//! moves out by at most `step`, and no further than the smallest n_k . q - margin over the
//! samples that no other plane excludes, nor beyond the outer support value. Growth stops when
//! no plane moves. Every step keeps every sample excluded. A final check at a finer sampling
//! cuts any sample found inside with the plane nearest to excluding it.
//!
//! The start is the support polytope of the boundary samples above an optional bottom cut,
//! scaled about the home point by the largest factor that keeps every sample excluded. Below
//! x_t ~ 4.9 m the Table 4 workspace hangs three lobes (one per arm) whose inner faces look
//! towards the axis, and it is not convex there; above, it tested convex. Fixing the -x_t
//! plane at such a cut lets the other planes approach the dome (see `bottom_x`).
//!
//! Why it is inside W. The margin covers the gaps between samples: a point of a face of the
//! joint box lies within spacing / sqrt(2) of a sample in joint space, so within
//! L spacing / sqrt(2) in space, with L >= max ||J||_2 (measured on a grid, times a safety
//! factor); the plane distance max_k (n_k . p - d_k) is 1-Lipschitz, so no point of dW lies in
//! the polytope. The polytope is convex and holds the home point, which is in W, so it lies
//! entirely inside W.

use super::boundary::{boundary_samples, check_bijective};
use super::error::WorkspaceError;
use super::home::{Home, home_on_axis};
use super::polytope::Polytope;
use crate::report::axis_reach;
use nalgebra::Vector3;
use std::f64::consts::PI;
use std::sync::atomic::{AtomicBool, Ordering};
use tac_kinematics::TacGeometry;

/// How the conservative hull is built.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConservativeParams {
    /// Plane directions per latitude, from +x_t to -x_t (each a multiple of 3 keeps the hull's
    /// 3-fold symmetry); the poles +-x_t are added.
    pub rings: &'static [usize],
    /// Intervals per face edge for the optimisation (steps 1-2).
    pub fit_samples_per_edge: usize,
    /// Intervals per face edge for the final check (step 3); sets the margin.
    pub check_samples_per_edge: usize,
    /// Grid intervals per axis for the bound on ||J||_2.
    pub jacobian_grid: usize,
    /// Factor on the measured max ||J||_2.
    pub lipschitz_safety: f64,
    /// Largest move of a plane per growth sweep, m.
    pub step: f64,
    /// If set, the -x_t plane is fixed at x_t = this value (m) instead of grown: it cuts off
    /// the lower part of the workspace, where the arms' lobes make it non-convex, which lets
    /// the other planes grow much further.
    pub bottom_x: Option<f64>,
}

impl ConservativeParams {
    /// The parameters of the committed Table 4 hull: the defaults with the bottom cut at
    /// x_t = 4.95 m, the best of `tac workspace --scan-bottom` (4.50 .. 5.50 m in 0.05 m steps).
    pub fn table4() -> Self {
        Self {
            bottom_x: Some(4.95),
            ..Self::default()
        }
    }
}

impl Default for ConservativeParams {
    /// 146 directions; fit on 6 x 81^2, check on 6 x 401^2 boundary samples; J on 25^3; no
    /// bottom cut.
    fn default() -> Self {
        Self {
            rings: &[6, 12, 15, 18, 21, 21, 18, 15, 12, 6],
            fit_samples_per_edge: 80,
            check_samples_per_edge: 400,
            jacobian_grid: 24,
            lipschitz_safety: 1.25,
            step: 0.05,
            bottom_x: None,
        }
    }
}

/// The conservative hull and the figures it was built with.
#[derive(Debug, Clone, PartialEq)]
pub struct ConservativeHull {
    /// The polytope.
    pub polytope: Polytope,
    /// Required clearance of every boundary sample, m.
    pub margin: f64,
    /// The Lipschitz bound L used, m/rad.
    pub lipschitz: f64,
    /// Boundary samples in the final check.
    pub samples: usize,
    /// Directions tried (planes before pruning).
    pub directions: usize,
    /// The home point the polytope was grown from.
    pub home: Home,
    /// Growth sweeps until no plane moved.
    pub sweeps: usize,
    /// Samples of the final check that had to be cut.
    pub check_cuts: usize,
}

/// Unit directions on latitude rings about x_t, symmetric under the TAC's 3-fold rotation and
/// its mirror planes (azimuth measured from arm 1's plane).
pub fn ring_directions(rings: &[usize]) -> Vec<Vector3<f64>> {
    let mut dirs = vec![Vector3::x(), -Vector3::x()];
    let arm1 = 5.0 * PI / 6.0;
    for (i, &m) in rings.iter().enumerate() {
        let polar = PI * (i + 1) as f64 / (rings.len() + 1) as f64;
        let offset = if i % 2 == 0 { 0.0 } else { PI / m as f64 };
        for j in 0..m {
            let az = arm1 + offset + 2.0 * PI * j as f64 / m as f64;
            dirs.push(Vector3::new(
                polar.cos(),
                polar.sin() * az.cos(),
                polar.sin() * az.sin(),
            ));
        }
    }
    dirs
}

/// The two largest values v_k = n_k . q - d_k, with their plane indices.
#[derive(Debug, Clone, Copy)]
struct TopTwo {
    k1: usize,
    v1: f64,
    k2: usize,
    v2: f64,
}

impl TopTwo {
    fn of(dirs: &[Vector3<f64>], d: &[f64], q: &Vector3<f64>) -> Self {
        let mut t = TopTwo {
            k1: 0,
            v1: f64::NEG_INFINITY,
            k2: 0,
            v2: f64::NEG_INFINITY,
        };
        for (k, (n, dk)) in dirs.iter().zip(d).enumerate() {
            let v = n.dot(q) - dk;
            if v > t.v1 {
                t = TopTwo {
                    k1: k,
                    v1: v,
                    k2: t.k1,
                    v2: t.v1,
                };
            } else if v > t.v2 {
                t.k2 = k;
                t.v2 = v;
            }
        }
        t
    }

    /// The best exclusion of the sample by planes other than k.
    fn without(&self, k: usize) -> f64 {
        if self.k1 == k { self.v2 } else { self.v1 }
    }
}

/// What [`grow`] works on: the plane directions and their support values (the farthest any
/// sample reaches along each), the boundary samples to keep out with `margin`, the largest
/// move of a plane per sweep, and a plane that does not move.
#[derive(Debug, Clone, Copy)]
pub struct Growth<'a> {
    /// Unit plane normals.
    pub dirs: &'a [Vector3<f64>],
    /// Largest offset per plane, m.
    pub support: &'a [f64],
    /// Boundary samples, m in {t}.
    pub samples: &'a [Vector3<f64>],
    /// Clearance every sample keeps outside, m.
    pub margin: f64,
    /// Largest move of an offset per sweep, m.
    pub step: f64,
    /// A plane that stays where it is.
    pub frozen: Option<usize>,
}

/// Grows the offsets `d` (every sample already excluded by `margin`) as described in the module
/// docs; returns the number of sweeps. Returns early, between two sweeps, once `stop` is set.
pub fn grow(g: &Growth<'_>, d: &mut [f64], stop: &AtomicBool) -> usize {
    let Growth {
        dirs,
        support,
        samples,
        margin,
        step,
        frozen,
    } = *g;
    let mut top: Vec<TopTwo> = samples.iter().map(|q| TopTwo::of(dirs, d, q)).collect();
    let mut sweeps = 0;
    loop {
        sweeps += 1;
        let mut moved = false;
        for k in 0..dirs.len() {
            if Some(k) == frozen {
                continue;
            }
            let mut limit = support[k].min(d[k] + step);
            for (q, t) in samples.iter().zip(&top) {
                if t.without(k) < margin {
                    limit = limit.min(dirs[k].dot(q) - margin);
                }
            }
            if limit > d[k] + 1e-12 {
                d[k] = limit;
                moved = true;
                // v_k fell for every sample; only those with k among their best two change.
                for (q, t) in samples.iter().zip(top.iter_mut()) {
                    if t.k1 == k || t.k2 == k {
                        *t = TopTwo::of(dirs, d, q);
                    }
                }
            }
        }
        if !moved || sweeps >= 10_000 || stop.load(Ordering::Relaxed) {
            return sweeps;
        }
    }
}

/// Builds the conservative hull of `g`'s workspace.
pub fn conservative_hull(
    g: &TacGeometry<f64>,
    params: &ConservativeParams,
) -> Result<ConservativeHull, WorkspaceError> {
    conservative_hull_until(g, params, &AtomicBool::new(false))
}

/// [`conservative_hull`], ending with [`WorkspaceError::Stopped`] soon after `stop` is set
/// (between stages and between sweeps of the growth; e.g. from another thread on Ctrl-C).
pub fn conservative_hull_until(
    g: &TacGeometry<f64>,
    params: &ConservativeParams,
    stop: &AtomicBool,
) -> Result<ConservativeHull, WorkspaceError> {
    let stopped = || {
        if stop.load(Ordering::Relaxed) {
            Err(WorkspaceError::Stopped)
        } else {
            Ok(())
        }
    };
    let max_j = check_bijective(g, params.jacobian_grid)?;
    stopped()?;
    let check = boundary_samples(g, params.check_samples_per_edge)?;
    let fit = boundary_samples(g, params.fit_samples_per_edge)?;
    stopped()?;
    let lipschitz = max_j * params.lipschitz_safety;
    let margin = lipschitz * check.spacing * std::f64::consts::FRAC_1_SQRT_2;
    let dirs = ring_directions(params.rings);
    let (support, upper) = supports(&dirs, &check.points, params.bottom_x);
    stopped()?;
    let (x_lo, x_hi) =
        axis_reach(g, 10_000).map_err(|_| WorkspaceError::Hull("x_t axis unreachable"))?;
    let home = home_on_axis(&check, x_lo, x_hi);
    stopped()?;
    let frozen = params.bottom_x.map(|_| 1); // ring_directions puts -x_t second.
    let start = Start {
        dirs: &dirs,
        upper: &upper,
        home: Vector3::new(home.x_d, 0.0, 0.0),
        bottom_x: params.bottom_x,
        fit: &fit.points,
        margin,
    };
    let mut d = start.planes(&stopped)?;
    let growth = Growth {
        dirs: &dirs,
        support: &support,
        samples: &fit.points,
        margin,
        step: params.step,
        frozen,
    };
    let sweeps = grow(&growth, &mut d, stop);
    stopped()?;
    let check_cuts = cut_check_samples(&dirs, &mut d, &check.points, margin);
    let planes: Vec<(Vector3<f64>, f64)> = dirs.iter().copied().zip(d).collect();
    let polytope = Polytope::from_planes(&planes)?;
    Ok(ConservativeHull {
        polytope,
        margin,
        lipschitz,
        samples: check.points.len(),
        directions: dirs.len(),
        home,
        sweeps,
        check_cuts,
    })
}

/// Support values along each direction of all the samples, and of those above the bottom cut
/// (for the start): one pass over the samples, which do not fit in cache.
fn supports(
    dirs: &[Vector3<f64>],
    points: &[Vector3<f64>],
    bottom_x: Option<f64>,
) -> (Vec<f64>, Vec<f64>) {
    let bottom = bottom_x.unwrap_or(f64::NEG_INFINITY);
    let mut support = vec![f64::NEG_INFINITY; dirs.len()];
    let mut upper = support.clone();
    for q in points {
        for ((n, s), u) in dirs.iter().zip(&mut support).zip(&mut upper) {
            let v = n.dot(q);
            *s = s.max(v);
            if q.x >= bottom {
                *u = u.max(v);
            }
        }
    }
    (support, upper)
}

/// The start of the growth: the support polytope of the samples above the bottom cut, scaled
/// about the home.
struct Start<'a> {
    dirs: &'a [Vector3<f64>],
    upper: &'a [f64],
    home: Vector3<f64>,
    bottom_x: Option<f64>,
    fit: &'a [Vector3<f64>],
    margin: f64,
}

impl Start<'_> {
    /// The plane offsets scaled by `s` about the home (the bottom cut kept).
    fn scaled(&self, s: f64) -> Vec<f64> {
        let mut d: Vec<f64> = self
            .dirs
            .iter()
            .zip(self.upper)
            .map(|(n, u)| n.dot(&self.home) + s * (u - n.dot(&self.home)))
            .collect();
        if let Some(x) = self.bottom_x {
            d[1] = -x;
        }
        d
    }

    /// Whether every fit sample is excluded by the margin.
    fn feasible(&self, d: &[f64]) -> bool {
        self.fit
            .iter()
            .all(|q| TopTwo::of(self.dirs, d, q).v1 >= self.margin)
    }

    /// The offsets at the largest scale (bisection to 1e-4) that keeps every fit sample
    /// excluded by the margin.
    fn planes(
        &self,
        stopped: &dyn Fn() -> Result<(), WorkspaceError>,
    ) -> Result<Vec<f64>, WorkspaceError> {
        let (mut lo, mut hi) = (0.0, 1.0);
        if !self.feasible(&self.scaled(lo)) {
            return Err(WorkspaceError::Hull(
                "the home point is not clear of the boundary",
            ));
        }
        while hi - lo > 1e-4 {
            stopped()?;
            let mid = 0.5 * (lo + hi);
            if self.feasible(&self.scaled(mid)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(self.scaled(lo))
    }
}

/// The check at the finer sampling: a sample found inside lies between fit samples, just short
/// of the margin; the plane nearest to excluding it is pulled in. Gives how many were.
fn cut_check_samples(
    dirs: &[Vector3<f64>],
    d: &mut [f64],
    check: &[Vector3<f64>],
    margin: f64,
) -> usize {
    let mut cuts = 0;
    for q in check {
        let t = TopTwo::of(dirs, d, q);
        if t.v1 < margin {
            d[t.k1] = dirs[t.k1].dot(q) - margin;
            cuts += 1;
        }
    }
    cuts
}
