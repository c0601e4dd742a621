//! A convex polytope for the control loop: membership, signed distance and projection in
//! bounded time, over borrowed tables (no allocation).

use crate::scalar::{Real, c};
use core::fmt;
use nalgebra::Vector3;

/// Why hull tables were refused by [`ConvexHull::new`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum HullError {
    /// Fewer than 4 planes, plane columns of unequal length, or
    /// `face_start.len() != planes + 1`.
    Shape,
    /// A number in the named table is NaN or infinite.
    NonFinite {
        /// `planes` or `vertices`.
        table: &'static str,
        /// Row index.
        row: usize,
    },
    /// A plane normal is not of unit length (to 1e-6).
    NotUnit {
        /// Plane index.
        plane: usize,
    },
    /// `face_start` decreases, overruns `face_vertices`, or a face has fewer than 3 vertices.
    FaceRange {
        /// Face (plane) index.
        face: usize,
    },
    /// A face names a vertex that does not exist.
    VertexIndex {
        /// Face (plane) index.
        face: usize,
    },
}

impl fmt::Display for HullError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            HullError::Shape => write!(
                f,
                "hull tables: need >= 4 planes and face_start.len() = planes.len() + 1"
            ),
            HullError::NonFinite { table, row } => write!(f, "hull {table}[{row}] is not finite"),
            HullError::NotUnit { plane } => write!(f, "hull planes[{plane}] normal is not unit"),
            HullError::FaceRange { face } => {
                write!(
                    f,
                    "hull face {face}: bad face_start range (need >= 3 vertices)"
                )
            }
            HullError::VertexIndex { face } => {
                write!(f, "hull face {face}: vertex index out of range")
            }
        }
    }
}

impl core::error::Error for HullError {}

/// The face planes of a polytope, as four columns (struct of arrays, so that the membership
/// loop vectorises): face k is {p : `n_x[k] p_x + n_y[k] p_y + n_z[k] p_z <= d[k]`}, with a
/// unit outward normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Planes<'a, T: Real = f64> {
    /// x components of the unit outward normals.
    pub n_x: &'a [T],
    /// y components.
    pub n_y: &'a [T],
    /// z components.
    pub n_z: &'a [T],
    /// Offsets, m.
    pub d: &'a [T],
}

impl<T: Real> Planes<'_, T> {
    /// Number of planes (of the shortest column).
    pub fn len(&self) -> usize {
        self.n_x
            .len()
            .min(self.n_y.len())
            .min(self.n_z.len())
            .min(self.d.len())
    }

    /// Whether there are no planes.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Every plane as (normal, offset), in order (zipped columns: no index checks).
    pub fn iter(&self) -> impl Iterator<Item = (Vector3<T>, T)> + '_ {
        let columns = self.n_x.iter().zip(self.n_y).zip(self.n_z).zip(self.d);
        columns.map(|(((&x, &y), &z), &d)| (Vector3::new(x, y, z), d))
    }

    /// Plane k as (normal, offset).
    pub fn get(&self, k: usize) -> Option<(Vector3<T>, T)> {
        Some((
            Vector3::new(*self.n_x.get(k)?, *self.n_y.get(k)?, *self.n_z.get(k)?),
            *self.d.get(k)?,
        ))
    }
}

/// A convex polytope {p : n_k . p <= d_k for all k} in {t}, m, with its faces.
///
/// - `planes`: unit outward normal and offset of each face.
/// - `vertices`: the polytope's corners, all of them (`project` proves its answer against them).
/// - face k's corners are `face_vertices[face_start[k]..face_start[k + 1]]`, ordered
///   counter-clockwise seen from outside (about n_k).
///
/// Work per call is bounded by the table sizes: [`Self::contains`] is one dot product per
/// plane, [`Self::project`] at most two polygon searches per face and three passes over the
/// vertices. Every index is read with a checked `get`, so a malformed table cannot panic
/// (tables are validated once by [`Self::new`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvexHull<'a, T: Real = f64> {
    planes: Planes<'a, T>,
    vertices: &'a [[T; 3]],
    face_start: &'a [u16],
    face_vertices: &'a [u16],
}

/// Where a point was moved by [`ConvexHull::project`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection<T: Real = f64> {
    /// The nearest point of the polytope, m (the input itself when inside).
    pub point: Vector3<T>,
    /// Distance moved, m (0 when inside).
    pub distance: T,
}

impl<'a, T: Real> ConvexHull<'a, T> {
    /// Validates the tables (see the type's docs).
    pub fn new(
        planes: Planes<'a, T>,
        vertices: &'a [[T; 3]],
        face_start: &'a [u16],
        face_vertices: &'a [u16],
    ) -> Result<Self, HullError> {
        let n = planes.n_x.len();
        let columns_agree = [planes.n_y.len(), planes.n_z.len(), planes.d.len()]
            .iter()
            .all(|&l| l == n);
        if n < 4 || !columns_agree || face_start.len() != n + 1 {
            return Err(HullError::Shape);
        }
        for row in 0..n {
            let Some((normal, d)) = planes.get(row) else {
                return Err(HullError::Shape);
            };
            if !(normal.iter().all(|v| v.is_finite()) && d.is_finite()) {
                return Err(HullError::NonFinite {
                    table: "planes",
                    row,
                });
            }
            if (normal.norm_squared() - T::one()).abs() > c(2e-6) {
                return Err(HullError::NotUnit { plane: row });
            }
        }
        for (row, v) in vertices.iter().enumerate() {
            if !v.iter().all(|x| x.is_finite()) {
                return Err(HullError::NonFinite {
                    table: "vertices",
                    row,
                });
            }
        }
        for (face, w) in face_start.windows(2).enumerate() {
            let &[s, e] = w else {
                return Err(HullError::Shape);
            };
            let (s, e) = (usize::from(s), usize::from(e));
            let Some(corners) = face_vertices.get(s..e).filter(|f| f.len() >= 3) else {
                return Err(HullError::FaceRange { face });
            };
            if corners.iter().any(|&i| usize::from(i) >= vertices.len()) {
                return Err(HullError::VertexIndex { face });
            }
        }
        Ok(Self {
            planes,
            vertices,
            face_start,
            face_vertices,
        })
    }

    /// Tables known to be valid (generated ones, checked by a test calling [`Self::new`]).
    pub(crate) const fn from_tables_unchecked(
        planes: Planes<'a, T>,
        vertices: &'a [[T; 3]],
        face_start: &'a [u16],
        face_vertices: &'a [u16],
    ) -> Self {
        Self {
            planes,
            vertices,
            face_start,
            face_vertices,
        }
    }

    /// The face planes.
    pub fn planes(&self) -> Planes<'a, T> {
        self.planes
    }

    /// The vertex table, m.
    pub fn vertices(&self) -> &'a [[T; 3]] {
        self.vertices
    }

    /// The vertex indices of face k, counter-clockwise about its outward normal (empty for a
    /// face index out of range).
    pub fn face(&self, k: usize) -> &'a [u16] {
        let range = self.face_start.get(k).zip(self.face_start.get(k + 1));
        range
            .and_then(|(&s, &e)| self.face_vertices.get(usize::from(s)..usize::from(e)))
            .unwrap_or(&[])
    }

    /// The plane columns cut to one length, each as chunks of four and the rest: the loops
    /// over planes run four lanes at a time. Forced inline and written out: a form mapping
    /// over the four columns without `inline(always)` measured 43 against 34 ns for
    /// `contains`.
    #[inline(always)]
    fn chunked_columns(&self) -> [(&'a [[T; 4]], &'a [T]); 4] {
        let n = self.planes.len();
        let column = |c: &'a [T]| c.get(..n).unwrap_or(&[]).as_chunks::<4>();
        let p = self.planes;
        [column(p.n_x), column(p.n_y), column(p.n_z), column(p.d)]
    }

    /// max_k (n_k . p - d_k), m: <= 0 inside. Outside it is a lower bound of the distance to
    /// the polytope; inside, minus the exact distance to the boundary. 1-Lipschitz in p.
    /// A non-finite p is infinitely far outside (+inf).
    #[inline]
    pub fn plane_distance(&self, p: &Vector3<T>) -> T {
        let inf = T::one() / T::zero();
        if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
            return inf;
        }
        let [(x4, xr), (y4, yr), (z4, zr), (d4, dr)] = self.chunked_columns();
        // Four running maxima over fixed-size chunks of the columns: one chain through every
        // plane would be bound by the latency of each comparison, and four lanes vectorise.
        let max = |a: T, b: T| if b > a { b } else { a };
        let mut acc = [-inf; 4];
        for (((x, y), z), d) in x4.iter().zip(y4).zip(z4).zip(d4) {
            for l in 0..4 {
                acc[l] = max(acc[l], x[l] * p.x + y[l] * p.y + z[l] * p.z - d[l]);
            }
        }
        let mut worst = max(max(acc[0], acc[1]), max(acc[2], acc[3]));
        for (((x, y), z), d) in xr.iter().zip(yr).zip(zr).zip(dr) {
            worst = max(worst, *x * p.x + *y * p.y + *z * p.z - *d);
        }
        worst
    }

    /// The most violated plane and its violation: (k, n_k . p - d_k) with the largest
    /// violation (the first such k), for a finite `p`; [`Self::plane_distance`] with the plane.
    fn most_violated(&self, p: &Vector3<T>) -> (usize, T) {
        let [(x4, xr), (y4, yr), (z4, zr), (d4, dr)] = self.chunked_columns();
        // Four running maxima and the chunk each was found in, as in `plane_distance` (whose
        // branch-free maxima are twice as fast: it stays the one the step calls every tick).
        let mut acc = [-T::one() / T::zero(); 4];
        let mut at = [0usize; 4];
        let chunks = x4.iter().zip(y4).zip(z4).zip(d4);
        for (j, (((x, y), z), d)) in chunks.enumerate() {
            for l in 0..4 {
                let g = x[l] * p.x + y[l] * p.y + z[l] * p.z - d[l];
                if g > acc[l] {
                    acc[l] = g;
                    at[l] = j;
                }
            }
        }
        let mut best = (0, -T::one() / T::zero());
        for l in 0..4 {
            let k = 4 * at[l] + l;
            if acc[l] > best.1 || (acc[l] == best.1 && k < best.0) {
                best = (k, acc[l]);
            }
        }
        let rest = xr.iter().zip(yr).zip(zr).zip(dr);
        for (j, (((x, y), z), d)) in rest.enumerate() {
            let g = *x * p.x + *y * p.y + *z * p.z - *d;
            if g > best.1 {
                best = (4 * x4.len() + j, g);
            }
        }
        best
    }

    /// The N most violated planes, most violated first (ties by index).
    fn most_violated_planes<const N: usize>(&self, p: &Vector3<T>) -> [usize; N] {
        let mut top = [(0, -T::one() / T::zero()); N];
        for (k, (n, d)) in self.planes.iter().enumerate() {
            let g = n.dot(p) - d;
            // Most planes are not among the N: one comparison with the N-th.
            if top.last().is_some_and(|last| g > last.1) {
                let mut entry = (k, g);
                for slot in &mut top {
                    if entry.1 > slot.1 {
                        core::mem::swap(slot, &mut entry);
                    }
                }
            }
        }
        top.map(|(k, _)| k)
    }

    /// Whether `p` (m, {t}) is inside or on the polytope. NaN is outside.
    #[inline]
    pub fn contains(&self, p: &Vector3<T>) -> bool {
        self.plane_distance(p) <= T::zero()
    }

    /// Signed distance to the boundary, m: negative inside (minus the margin), positive
    /// outside (the exact Euclidean distance, through [`Self::project`]).
    pub fn signed_distance(&self, p: &Vector3<T>) -> T {
        let g = self.plane_distance(p);
        if g <= T::zero() {
            g
        } else {
            self.project(p).distance
        }
    }

    /// The nearest point of the polytope to `p` (saturation, paper section 6), exact.
    ///
    /// The nearest point lies on a face whose plane `p` violates (n_k . p > d_k). If the foot
    /// of the perpendicular on the most violated plane lies inside its face, it is the
    /// answer: then (p - q) . (y - q) = g (n_k . y - d_k) <= 0 for every y of the polytope,
    /// the optimality condition. Otherwise the answer is on an edge of a violated face. The
    /// nearest point s of the most violated face's edges is tried first, then the nearest
    /// point of those and the next two faces' edges, then of those and the three faces after
    /// them: s is the answer when it meets the same condition, (p - s) . v <= (p - s) . s for
    /// every vertex v (one pass over the vertices instead of every edge of every violated
    /// face, which is searched only when all three fail: for none of the `workspace` bench's
    /// 1024 references 0.5-3 m outside, 365 of which end on an edge). A non-finite `p` is
    /// returned as the polytope's first vertex at infinite distance.
    pub fn project(&self, p: &Vector3<T>) -> Projection<T> {
        let inf = T::one() / T::zero();
        if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
            return Projection {
                point: self.corner(0),
                distance: inf,
            };
        }
        let (k_max, g_max) = self.most_violated(p);
        if g_max <= T::zero() {
            return Projection {
                point: *p,
                distance: T::zero(),
            };
        }
        // The interior case first: the cheap exit. Every point of the polytope is at least
        // g_k from p for every k, so a foot inside face k (at distance g_k) is the answer only
        // where g_k is the largest violation. Then the most violated face's edges.
        if let Some((n, _)) = self.planes.get(k_max) {
            let q = p - n * g_max;
            if self.inside_face(k_max, &n, &q) {
                return Projection {
                    point: q,
                    distance: g_max,
                };
            }
        }
        let edges_of = |k: usize| self.face_edges(k);
        let at_edge = |(point, d2): (Vector3<T>, T)| Projection {
            point,
            distance: d2.sqrt(),
        };
        let (s, d2) = nearest_on_edges(p, edges_of(k_max), (*p, inf));
        if self.supports(p, &s) {
            return at_edge((s, d2));
        }
        // Then the edges of the next two most violated faces, then of the three after them
        // (where the nearest point lay in 28 and 1 of the 29 cases of the `workspace` bench's
        // far set that the first face's edges missed).
        let [_, k_2, k_3, k_4, k_5, k_6] = self.most_violated_planes(p);
        let best = nearest_on_edges(p, edges_of(k_2).chain(edges_of(k_3)), (s, d2));
        if self.supports(p, &best.0) {
            return at_edge(best);
        }
        let best = nearest_on_edges(p, [k_4, k_5, k_6].into_iter().flat_map(edges_of), best);
        if self.supports(p, &best.0) {
            return at_edge(best);
        }
        // The rest, rarely needed: the feet of the planes as violated as the first to
        // rounding (ties), then every edge of every violated face.
        let tol = T::default_epsilon() * c(64.0) * (g_max + p.norm() + T::one());
        for (k, (n, d)) in self.planes.iter().enumerate() {
            let g = n.dot(p) - d;
            if k != k_max && g >= g_max - tol {
                let q = p - n * g;
                if self.inside_face(k, &n, &q) {
                    return Projection {
                        point: q,
                        distance: g,
                    };
                }
            }
        }
        let violated = self
            .planes
            .iter()
            .enumerate()
            .filter(|(_, (n, d))| n.dot(p) - *d > T::zero());
        at_edge(violated.fold((*p, inf), |best, (k, _)| {
            nearest_on_edges(p, edges_of(k), best)
        }))
    }

    /// Whether the polytope lies on the inner side of the plane through `s` normal to
    /// `p - s`: (p - s) . v <= (p - s) . s for every vertex v, to rounding. For s on the
    /// boundary that is the optimality condition of the nearest point to `p`.
    fn supports(&self, p: &Vector3<T>, s: &Vector3<T>) -> bool {
        let r = p - s;
        // Rounding: a true nearest point refused (a vertex far larger than s) only costs the
        // full search; one accepted wrongly is farther from p than the true one by less than
        // 64 eps (|s| + 1) m.
        let bound = r.dot(s) + T::default_epsilon() * c(64.0) * r.amax() * (s.amax() + T::one());
        // Four running maxima: the pass vectorises and no chain waits on each comparison; a
        // point that is not the nearest one usually fails early, so the maxima are looked at
        // every 16 vertices.
        let max = |a: T, b: T| if b > a { b } else { a };
        let (chunks, rest) = self.vertices.as_chunks::<4>();
        let mut acc = [-T::one() / T::zero(); 4];
        for sixteen in chunks.chunks(4) {
            for four in sixteen {
                for l in 0..4 {
                    let [x, y, z] = four[l];
                    acc[l] = max(acc[l], r.x * x + r.y * y + r.z * z);
                }
            }
            if max(max(acc[0], acc[1]), max(acc[2], acc[3])) > bound {
                return false;
            }
        }
        rest.iter()
            .all(|&[x, y, z]| r.x * x + r.y * y + r.z * z <= bound)
    }

    /// Vertex i, or the origin for an index out of range (impossible for validated tables).
    #[inline]
    fn corner(&self, i: u16) -> Vector3<T> {
        self.vertices
            .get(usize::from(i))
            .map_or(Vector3::zeros(), |&[x, y, z]| Vector3::new(x, y, z))
    }

    /// The edges (a, b) of face k, counter-clockwise about its outward normal: the last
    /// corner to the first, then each corner to the next (no modulo per edge).
    fn face_edges(&self, k: usize) -> impl Iterator<Item = (Vector3<T>, Vector3<T>)> + '_ {
        let face = self.face(k);
        let mut a = face.last().map_or(Vector3::zeros(), |&i| self.corner(i));
        face.iter().map(move |&ib| {
            let b = self.corner(ib);
            (core::mem::replace(&mut a, b), b)
        })
    }

    /// Whether `q`, on the plane of face k (normal `n`), lies inside the face polygon: on the
    /// inner side of every edge, n . ((b - a) x (q - a)) >= 0.
    ///
    /// In the plane that drops n's largest component: for a, b, q on the face's plane
    /// (b - a) x (q - a) is parallel to n, so the test is the sign of that one component of
    /// the cross product (times the sign of n's), a 2-D cross product per edge.
    fn inside_face(&self, k: usize, n: &Vector3<T>, q: &Vector3<T>) -> bool {
        let (ax, ay, az) = (n.x.abs(), n.y.abs(), n.z.abs());
        if ax >= ay && ax >= az {
            self.inside_flat::<1, 2>(k, n.x, q)
        } else if ay >= az {
            self.inside_flat::<2, 0>(k, n.y, q)
        } else {
            self.inside_flat::<0, 1>(k, n.z, q)
        }
    }

    /// [`Self::inside_face`] in the (U, V) plane, `n_dominant` the normal's other component.
    fn inside_flat<const U: usize, const V: usize>(
        &self,
        k: usize,
        n_dominant: T,
        q: &Vector3<T>,
    ) -> bool {
        let flat = |i: u16| {
            self.vertices
                .get(usize::from(i))
                .map_or((T::zero(), T::zero()), |c| (c[U], c[V]))
        };
        let (qu, qv) = (q[U], q[V]);
        let face = self.face(k);
        let mut a = face.last().map_or((T::zero(), T::zero()), |&i| flat(i));
        let mut inside = true;
        for &i in face {
            let b = flat(i);
            let cross = (b.0 - a.0) * (qv - a.1) - (b.1 - a.1) * (qu - a.0);
            inside &= cross * n_dominant >= T::zero();
            a = b;
        }
        inside
    }
}

/// The nearest point to `p` on the segments `edges` and its squared distance, if nearer than
/// `best` (a point and its squared distance; else `best`).
fn nearest_on_edges<T: Real>(
    p: &Vector3<T>,
    edges: impl Iterator<Item = (Vector3<T>, Vector3<T>)>,
    mut best: (Vector3<T>, T),
) -> (Vector3<T>, T) {
    for (a, b) in edges {
        let ab = b - a;
        let len2 = ab.norm_squared();
        let t = if len2 > T::zero() {
            ((p - a).dot(&ab) / len2).max(T::zero()).min(T::one())
        } else {
            T::zero()
        };
        let s = a + ab * t;
        let d2 = (s - p).norm_squared();
        if d2 < best.1 {
            best = (s, d2);
        }
    }
    best
}
