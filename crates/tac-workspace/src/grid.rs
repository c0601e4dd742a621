//! The paper's workspace method (section 6), faithfully: a cube (eq. 33) sampled with step h
//! (eq. 34), the points whose IPK is real and inside the joint limits, and their convex hull.

use super::error::WorkspaceError;
use nalgebra::Vector3;
use parry3d_f64::math::Vector3 as PVec;
use parry3d_f64::transformation::try_convex_hull;
use tac_kinematics::TacGeometry;

/// The search cube of eq. (33), m: X in [0, l_a + l_r], Y and Z in +-(l_r + l_p - l_k).
pub fn search_cube(g: &TacGeometry<f64>) -> ([f64; 3], [f64; 3]) {
    let yz = g.l_r() + g.l_p() - g.l_k();
    ([0.0, -yz, -yz], [g.l_a() + g.l_r(), yz, yz])
}

/// The convex hull of the reachable grid points.
#[derive(Debug, Clone)]
pub struct GridHull {
    /// Grid step h, m.
    pub h: f64,
    /// Grid points tested.
    pub tested: usize,
    /// Grid points with a real IPK inside the joint limits.
    pub reachable: usize,
    /// Reachable points with an unreachable (or missing) 6-neighbour, handed to the hull:
    /// the others are interior to their neighbours' hull and cannot be vertices.
    pub shell: usize,
    /// Hull vertices, m.
    pub vertices: Vec<Vector3<f64>>,
    /// Hull triangles (indices into `vertices`), outward by parry's orientation.
    pub triangles: Vec<[u32; 3]>,
    /// Outward unit normal and offset of each triangle's plane.
    pub planes: Vec<(Vector3<f64>, f64)>,
    /// Volume, m^3.
    pub volume: f64,
}

impl GridHull {
    /// Whether `p` is inside the hull (all triangle planes, 1e-9 m tolerance).
    pub fn contains(&self, p: &Vector3<f64>) -> bool {
        self.planes.iter().all(|(n, d)| n.dot(p) <= d + 1e-9)
    }
}

/// Runs the paper's method with grid step `h` (m).
pub fn grid_hull(g: &TacGeometry<f64>, h: f64) -> Result<GridHull, WorkspaceError> {
    if !(h.is_finite() && h >= 0.01) {
        return Err(WorkspaceError::Parameter {
            name: "h",
            reason: "must be a finite step >= 0.01 m",
        });
    }
    let (lo, hi) = search_cube(g);
    // eq. (34): points from the minimum with fixed step h, up to the maximum.
    let counts = [0, 1, 2].map(|i| ((hi[i] - lo[i]) / h + 1e-9).floor() as usize + 1);
    let [nx, ny, nz] = counts;
    let at = |i: usize, j: usize, k: usize| {
        Vector3::new(
            lo[0] + h * i as f64,
            lo[1] + h * j as f64,
            lo[2] + h * k as f64,
        )
    };
    let index = |i: usize, j: usize, k: usize| (i * ny + j) * nz + k;
    let mut reach = vec![false; nx * ny * nz];
    for i in 0..nx {
        for j in 0..ny {
            for k in 0..nz {
                reach[index(i, j, k)] = g.ipk(&at(i, j, k)).is_ok();
            }
        }
    }
    let is = |i: isize, j: isize, k: isize| {
        i >= 0
            && j >= 0
            && k >= 0
            && (i as usize) < nx
            && (j as usize) < ny
            && (k as usize) < nz
            && reach[index(i as usize, j as usize, k as usize)]
    };
    let mut shell = Vec::new();
    let mut reachable = 0;
    for i in 0..nx {
        for j in 0..ny {
            for k in 0..nz {
                if !reach[index(i, j, k)] {
                    continue;
                }
                reachable += 1;
                let (a, b, c) = (i as isize, j as isize, k as isize);
                let interior = is(a - 1, b, c)
                    && is(a + 1, b, c)
                    && is(a, b - 1, c)
                    && is(a, b + 1, c)
                    && is(a, b, c - 1)
                    && is(a, b, c + 1);
                if !interior {
                    let p = at(i, j, k);
                    shell.push(PVec::new(p.x, p.y, p.z));
                }
            }
        }
    }
    let (verts, triangles) = try_convex_hull(&shell)
        .map_err(|_| WorkspaceError::Hull("too few reachable grid points for a hull"))?;
    let vertices: Vec<Vector3<f64>> = verts.iter().map(|v| Vector3::new(v.x, v.y, v.z)).collect();
    let planes = hull_planes(&vertices, &triangles);
    let volume = volume(&vertices, &triangles);
    Ok(GridHull {
        h,
        tested: nx * ny * nz,
        reachable,
        shell: shell.len(),
        vertices,
        triangles,
        planes,
        volume,
    })
}

/// Outward unit planes of a triangulated convex hull: degenerate triangles (area below
/// 1e-12 m^2, whose normal is undefined) are skipped and coplanar triangles share one plane.
pub(crate) fn hull_planes(verts: &[Vector3<f64>], tris: &[[u32; 3]]) -> Vec<(Vector3<f64>, f64)> {
    let centroid = verts.iter().sum::<Vector3<f64>>() / verts.len().max(1) as f64;
    let mut planes: Vec<(Vector3<f64>, f64)> = Vec::new();
    for t in tris {
        let [a, b, c] = t.map(|i| verts[i as usize]);
        let cross = (b - a).cross(&(c - a));
        if cross.norm() < 2e-12 {
            continue;
        }
        let mut n = cross.normalize();
        if n.dot(&(a - centroid)) < 0.0 {
            n = -n;
        }
        let d = n.dot(&a);
        if !planes
            .iter()
            .any(|(m, e)| (m - n).norm() < 1e-9 && (e - d).abs() < 1e-9)
        {
            planes.push((n, d));
        }
    }
    planes
}

/// Volume of a closed triangulated surface, m^3: the signed sum of the tetrahedra on the
/// centroid with parry's outward winding (an absolute sum would count a slightly folded
/// triangle twice; the regression test `grid_hull_volume_converges` guards this).
pub(crate) fn volume(verts: &[Vector3<f64>], tris: &[[u32; 3]]) -> f64 {
    let centroid = verts.iter().sum::<Vector3<f64>>() / verts.len().max(1) as f64;
    let signed: f64 = tris
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| verts[i as usize] - centroid);
            a.dot(&b.cross(&c)) / 6.0
        })
        .sum();
    signed.abs()
}
