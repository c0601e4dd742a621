//! Projection onto the polytope (saturation, paper section 6): the nearest point, exact, in
//! bounded time and without allocation.

use super::hull::{ConvexHull, Projection};
use crate::scalar::{Real, c};
use nalgebra::Vector3;

/// Faces [`ConvexHull::project`] walks across before it searches every edge.
const WALK: usize = 8;

/// Where on a face's edges the nearest point lies.
#[derive(Debug, Clone, Copy)]
enum Boundary {
    /// Inside an edge, between the face and the face `across`.
    Edge { across: usize },
    /// At a corner (vertex index).
    Corner(u16),
}

/// A corner's normal cone against p - v.
#[derive(Debug, Clone, Copy)]
enum Cone {
    /// p - v lies in it: v is the nearest point.
    Holds,
    /// p - v climbs along the edge between these two faces.
    Leaves(usize, usize),
    /// The faces about the corner do not close (impossible for validated tables).
    Broken,
}

impl<T: Real> ConvexHull<'_, T> {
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

    /// The nearest point of the polytope to `p` (saturation, paper section 6), exact.
    ///
    /// The nearest point s is where p - s lies in the normal cone of the polytope: on a face
    /// (p - s along its normal), inside an edge (between its two faces' normals) or at a
    /// corner (its faces' normals). Each candidate is proven by that condition, locally,
    /// from the face-adjacency table: the foot on the most violated plane when it lies inside
    /// its face; else a walk from that face across edges and corners to the feature whose
    /// cone holds (see `walk`); only if the walk gives up (for none of 200 000 references
    /// 1e-6 to 3 m outside, in random directions), every edge of every violated face is
    /// searched. A non-finite `p` is returned as the polytope's first vertex at infinite
    /// distance.
    pub fn project(&self, p: &Vector3<T>) -> Projection<T> {
        if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
            return Projection {
                point: self.corner(0),
                distance: T::one() / T::zero(),
            };
        }
        let (k_max, g_max) = self.most_violated(p);
        if g_max <= T::zero() {
            return Projection {
                point: *p,
                distance: T::zero(),
            };
        }
        // Every point of the polytope is at least g_k from p for every k, so a foot inside
        // face k (at distance g_k) is the answer only where g_k is the largest violation.
        if let Some((n, _)) = self.planes.get(k_max) {
            let q = p - n * g_max;
            if self.inside_face(k_max, &n, &q) {
                return Projection {
                    point: q,
                    distance: g_max,
                };
            }
        }
        match self.walk(p, k_max) {
            Some(found) => found,
            None => self.search_all(p, g_max),
        }
    }

    /// The search the walk falls back on, complete on its own: the feet of the planes as
    /// violated as the most violated one (`g_max`) to rounding, then every edge of every
    /// violated face.
    #[cold]
    fn search_all(&self, p: &Vector3<T>, g_max: T) -> Projection<T> {
        let tol = T::default_epsilon() * c(64.0) * (g_max + p.norm() + T::one());
        for (k, (n, d)) in self.planes.iter().enumerate() {
            if n.dot(p) - d >= g_max - tol
                && let Some(foot) = self.foot_inside(p, k)
            {
                return foot;
            }
        }
        let violated = self.planes.iter().enumerate();
        let violated = violated.filter(|(_, (n, d))| n.dot(p) - *d > T::zero());
        let (point, d2) = violated.fold((*p, T::one() / T::zero()), |best, (k, _)| {
            let (s, d2, _) = self.nearest_on_face(p, k);
            if d2 < best.1 { (s, d2) } else { best }
        });
        Projection {
            point,
            distance: d2.sqrt(),
        }
    }

    /// From face `k`, whose foot lies outside it, from face to face: on each, the nearest
    /// point s of its edges is the answer when p - s lies in the normal cone there. Inside
    /// an edge that is the cone of the edge's two faces f and g; it holds whenever f is the
    /// most violated face: r = p - s is normal to the edge, s nearest on f puts r on g's side
    /// of n_f, and n_f . r >= n_g . r (s lies on both planes, so these are the violations):
    /// r lies between n_f and n_g. So it is refused only after a corner, where the walk
    /// stops. At a corner,
    /// where the cone is of the faces about it, the walk goes on to the more violated face of
    /// the edge that p - s climbs along most steeply, whose foot is the answer when it lies
    /// inside it. `None` where it stops, or after [`WALK`] faces.
    fn walk(&self, p: &Vector3<T>, mut k: usize) -> Option<Projection<T>> {
        for _ in 0..WALK {
            let (s, d2, at) = self.nearest_on_face(p, k);
            let found = Projection {
                point: s,
                distance: d2.sqrt(),
            };
            match at {
                Boundary::Edge { across } => {
                    return self.edge_cone_holds(p, &s, k, across).then_some(found);
                }
                Boundary::Corner(v) => match self.corner_cone(p, v, k) {
                    Cone::Holds => return Some(found),
                    Cone::Leaves(a, b) => {
                        let g = |f: usize| self.planes.get(f).map(|(n, d)| n.dot(p) - d);
                        k = if g(b) > g(a) { b } else { a };
                        if let Some(foot) = self.foot_inside(p, k) {
                            return Some(foot);
                        }
                    }
                    Cone::Broken => return None,
                },
            }
        }
        None
    }

    /// The foot of `p` on face k's plane when `p` violates it and the foot lies inside the
    /// face: then the nearest point, as (p - q) . (y - q) = g (n_k . y - d_k) <= 0 for every
    /// y of the polytope.
    fn foot_inside(&self, p: &Vector3<T>, k: usize) -> Option<Projection<T>> {
        let (n, d) = self.planes.get(k)?;
        let g = n.dot(p) - d;
        let q = p - n * g;
        (g > T::zero() && self.inside_face(k, &n, &q)).then_some(Projection {
            point: q,
            distance: g,
        })
    }

    /// The nearest point s of face k's edges to `p`, its squared distance and where it lies.
    fn nearest_on_face(&self, p: &Vector3<T>, k: usize) -> (Vector3<T>, T, Boundary) {
        let mut best = (*p, T::one() / T::zero(), Boundary::Corner(0));
        for (ia, ib, across) in self.edges_of(k) {
            let (a, b) = (self.corner(ia), self.corner(ib));
            let ab = b - a;
            let len2 = ab.norm_squared();
            let t = if len2 > T::zero() {
                (p - a).dot(&ab) / len2
            } else {
                T::zero()
            };
            let (s, at) = if t <= T::zero() {
                (a, Boundary::Corner(ia))
            } else if t >= T::one() {
                (b, Boundary::Corner(ib))
            } else {
                (a + ab * t, Boundary::Edge { across })
            };
            let d2 = (s - p).norm_squared();
            if d2 < best.1 {
                best = (s, d2, at);
            }
        }
        best
    }

    /// Whether p - s, for s inside the edge between faces f and g, lies in the edge's normal
    /// cone: p - s = l_f n_f + l_g n_g with l_f, l_g >= 0 (to rounding), the optimality
    /// condition there. p - s, n_f and n_g are normal to the edge, so with m = n_f x n_g,
    /// (p - s) x n_g = l_f m and n_f x (p - s) = l_g m.
    fn edge_cone_holds(&self, p: &Vector3<T>, s: &Vector3<T>, f: usize, g: usize) -> bool {
        let (Some((n_f, _)), Some((n_g, _))) = (self.planes.get(f), self.planes.get(g)) else {
            return false;
        };
        let r = p - s;
        let m = n_f.cross(&n_g);
        // A cone refused by rounding only costs the search after the walk.
        let tol = T::default_epsilon() * c(64.0) * (r.norm() + T::one()) * m.norm_squared();
        r.cross(&n_g).dot(&m) >= -tol && n_f.cross(&r).dot(&m) >= -tol
    }

    /// Whether p - v, for corner v of face k, lies in v's normal cone: (p - v) . (w - v) <= 0
    /// for every corner w joined to v by an edge (to rounding), the optimality condition at a
    /// vertex of a convex polytope; if not, the two faces of the edge along which p - v
    /// climbs most steeply. The edges out of v are found face by face about v: each face
    /// holds one edge leaving v, and the face across it holds the next.
    fn corner_cone(&self, p: &Vector3<T>, v: u16, k: usize) -> Cone {
        let at = self.corner(v);
        let r = p - at;
        let tol = T::default_epsilon() * c(64.0) * r.norm();
        let mut steepest = (tol, Cone::Holds);
        let mut face = k;
        // A corner of a validated table has at most as many faces as the polytope.
        for _ in 0..self.planes.len() {
            let Some((_, w, across)) = self.edges_of(face).find(|e| e.0 == v) else {
                return Cone::Broken;
            };
            let edge = self.corner(w) - at;
            let climb = r.dot(&edge) / edge.norm();
            if climb > steepest.0 {
                steepest = (climb, Cone::Leaves(face, across));
            }
            face = across;
            if face == k {
                return steepest.1;
            }
        }
        Cone::Broken
    }

    /// Vertex i, or the origin for an index out of range (impossible for validated tables).
    #[inline]
    fn corner(&self, i: u16) -> Vector3<T> {
        self.vertices
            .get(usize::from(i))
            .map_or(Vector3::zeros(), |&[x, y, z]| Vector3::new(x, y, z))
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

#[cfg(test)]
mod tests {
    use crate::workspace::table4;
    use nalgebra::Vector3;
    use proptest::prelude::*;

    proptest! {
        /// The search the walk falls back on (which no reference of the tests reaches
        /// through `project`) finds what the foot and the walk find: `project` itself is checked against
        /// an independent exhaustive search in tac-workspace's tests.
        #[test]
        fn the_fallback_search_agrees_with_the_walk(
            z in -1.0f64..1.0,
            phi in 0.0f64..core::f64::consts::TAU,
            log_out in -6.0f64..0.5,
        ) {
            let hull = table4::hull();
            let home = Vector3::new(table4::X_D, 0.0, 0.0);
            let dir = Vector3::new(z, (1.0 - z * z).sqrt() * phi.cos(), (1.0 - z * z).sqrt() * phi.sin());
            let p = home + dir * (hull.ray_exit(&home, &dir) + 10f64.powf(log_out));
            let (_, g_max) = hull.most_violated(&p);
            let (walk, all) = (hull.project(&p), hull.search_all(&p, g_max));
            prop_assert!((walk.distance - all.distance).abs() <= 1e-12 * (1.0 + all.distance));
            prop_assert!((walk.point - all.point).norm() <= 1e-9);
        }
    }
}
