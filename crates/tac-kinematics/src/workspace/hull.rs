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
    /// `face_across` is not as long as `face_vertices`, or an edge's entry does not name the
    /// other face of that edge (the face holding it in the opposite direction, whose entry
    /// names this face back).
    Across {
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
            HullError::Across { face } => write!(
                f,
                "hull face {face}: face_across does not name the face across an edge"
            ),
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
/// - `vertices`: the polytope's corners.
/// - face k's corners are `face_vertices[face_start[k]..face_start[k + 1]]`, ordered
///   counter-clockwise seen from outside (about n_k).
/// - `face_across[face_start[k] + j]` is the face on the other side of face k's edge from
///   its corner j - 1 (the last for j = 0) to its corner j: the surface is closed, every edge
///   between two faces.
///
/// Work per call is bounded by the table sizes: [`Self::contains`] is one dot product per
/// plane, [`Self::project`] one pass over the planes, then a walk over at most 8 faces (a
/// polygon search on each) or, should it give up, a search of every violated face's edges.
/// Every index is read with a checked `get`, so a malformed table cannot panic (tables are
/// validated once by [`Self::new`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvexHull<'a, T: Real = f64> {
    pub(super) planes: Planes<'a, T>,
    pub(super) vertices: &'a [[T; 3]],
    face_start: &'a [u16],
    face_vertices: &'a [u16],
    face_across: &'a [u16],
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
        face_across: &'a [u16],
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
        let hull = Self {
            planes,
            vertices,
            face_start,
            face_vertices,
            face_across,
        };
        if face_across.len() != face_vertices.len() {
            return Err(HullError::Across { face: 0 });
        }
        for face in 0..n {
            let twinned = hull.edges_of(face).all(|(a, b, g)| {
                // Face g holds the edge as b -> a and names this face across it.
                g != face && hull.edges_of(g).any(|e| e == (b, a, face))
            });
            if !twinned {
                return Err(HullError::Across { face });
            }
        }
        Ok(hull)
    }

    /// Face k's edges as (corner from, corner to, face across), in the order of its corners:
    /// the last corner to the first, then each to the next.
    pub(super) fn edges_of(&self, k: usize) -> impl Iterator<Item = (u16, u16, usize)> + '_ {
        let (face, across) = self.face_with_across(k);
        let mut from = face.last().copied().unwrap_or(0);
        face.iter()
            .zip(across)
            .map(move |(&to, &g)| (core::mem::replace(&mut from, to), to, usize::from(g)))
    }

    /// Face k's corners and the faces across its edges (see the type's docs); empty for a
    /// face index out of range.
    pub(super) fn face_with_across(&self, k: usize) -> (&'a [u16], &'a [u16]) {
        let range = self.face_start.get(k).zip(self.face_start.get(k + 1));
        range
            .map(|(&s, &e)| usize::from(s)..usize::from(e))
            .and_then(|r| Some((self.face_vertices.get(r.clone())?, self.face_across.get(r)?)))
            .unwrap_or((&[], &[]))
    }

    /// Tables known to be valid (generated ones, checked by a test calling [`Self::new`]).
    pub(crate) const fn from_tables_unchecked(
        planes: Planes<'a, T>,
        vertices: &'a [[T; 3]],
        face_start: &'a [u16],
        face_vertices: &'a [u16],
        face_across: &'a [u16],
    ) -> Self {
        Self {
            planes,
            vertices,
            face_start,
            face_vertices,
            face_across,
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
        self.face_with_across(k).0
    }

    /// The plane columns cut to one length, each as chunks of four and the rest: the loops
    /// over planes run four lanes at a time. Forced inline and written out: a form mapping
    /// over the four columns without `inline(always)` measured 43 against 34 ns for
    /// `contains`.
    #[inline(always)]
    pub(super) fn chunked_columns(&self) -> [(&'a [[T; 4]], &'a [T]); 4] {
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

    /// How far from `origin` (m, {t}, inside) the ray along `dir` leaves the polytope, in
    /// units of |dir| (m for a unit `dir`): min over the planes `dir` points out of of
    /// (d_k - n_k . origin) / (n_k . dir); infinite if it points out of none.
    pub fn ray_exit(&self, origin: &Vector3<T>, dir: &Vector3<T>) -> T {
        let mut exit = T::one() / T::zero();
        for (n, d) in self.planes.iter() {
            let rate = n.dot(dir);
            if rate > T::zero() {
                exit = exit.min((d - n.dot(origin)) / rate);
            }
        }
        exit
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
}
