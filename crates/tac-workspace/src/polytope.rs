//! A convex polytope built from half-spaces: vertices, ordered faces, volume, and the tables
//! of [`tac_kinematics::workspace::ConvexHull`].

use super::error::WorkspaceError;
use nalgebra::Vector3;
use tac_kinematics::workspace::{ConvexHull, Planes};

/// Owned tables of a convex polytope in the layout of [`ConvexHull`].
#[derive(Debug, Clone, PartialEq)]
pub struct Polytope {
    /// `[n_x, n_y, n_z, d]` per face, unit outward normals; only planes that carry a face.
    planes: Vec<[f64; 4]>,
    /// The same planes as columns n_x, n_y, n_z, d (the runtime layout).
    columns: [Vec<f64>; 4],
    /// Corners, m.
    vertices: Vec<[f64; 3]>,
    /// Face k's corners are `face_vertices[face_start[k]..face_start[k + 1]]`.
    face_start: Vec<u16>,
    /// Corner indices, counter-clockwise about each face's outward normal.
    face_vertices: Vec<u16>,
    /// The face across each face's edge from its corner j - 1 to its corner j.
    face_across: Vec<u16>,
}

/// Tolerance for a point to lie on a plane, m.
const ON_PLANE: f64 = 1e-7;

impl Polytope {
    /// The polytope {p : n_k . p <= d_k}, with `planes[k] = (n_k, d_k)` (n_k unit); must be
    /// bounded and have an interior. Planes that carry no face are dropped.
    pub fn from_planes(planes: &[(Vector3<f64>, f64)]) -> Result<Self, WorkspaceError> {
        let feasible = |v: &Vector3<f64>| planes.iter().all(|(n, d)| n.dot(v) - d <= ON_PLANE);
        // Vertices: feasible intersections of three planes.
        let mut vertices: Vec<Vector3<f64>> = Vec::new();
        for i in 0..planes.len() {
            for j in i + 1..planes.len() {
                for k in j + 1..planes.len() {
                    let ((a, da), (b, db), (c, dc)) = (planes[i], planes[j], planes[k]);
                    let det = a.dot(&b.cross(&c));
                    if det.abs() < 1e-10 {
                        continue;
                    }
                    let v = (b.cross(&c) * da + c.cross(&a) * db + a.cross(&b) * dc) / det;
                    if feasible(&v) && !vertices.iter().any(|w| (w - v).norm() < 10.0 * ON_PLANE) {
                        vertices.push(v);
                    }
                }
            }
        }
        if vertices.len() < 4 {
            return Err(WorkspaceError::Hull(
                "fewer than 4 vertices: empty or unbounded",
            ));
        }
        let mut out = Polytope {
            planes: Vec::new(),
            columns: Default::default(),
            vertices: vertices.iter().map(|v| [v.x, v.y, v.z]).collect(),
            face_start: vec![0],
            face_vertices: Vec::new(),
            face_across: Vec::new(),
        };
        for (n, d) in planes {
            let mut on: Vec<usize> = (0..vertices.len())
                .filter(|&i| (n.dot(&vertices[i]) - d).abs() <= ON_PLANE)
                .collect();
            if on.len() < 3 {
                continue;
            }
            // Order counter-clockwise about n: basis (u, w = n x u, n) is right-handed.
            let centre = on.iter().map(|&i| vertices[i]).sum::<Vector3<f64>>() / on.len() as f64;
            let u = (vertices[on[0]] - centre).normalize();
            let w = n.cross(&u);
            let angle = |i: usize| {
                let r = vertices[i] - centre;
                r.dot(&w).atan2(r.dot(&u))
            };
            on.sort_by(|&a, &b| angle(a).total_cmp(&angle(b)));
            out.planes.push([n.x, n.y, n.z, *d]);
            for i in on {
                out.face_vertices
                    .push(u16::try_from(i).map_err(|_| WorkspaceError::Hull("too many vertices"))?);
            }
            out.face_start.push(
                u16::try_from(out.face_vertices.len())
                    .map_err(|_| WorkspaceError::Hull("too many face corners"))?,
            );
        }
        if out.planes.len() < 4 {
            return Err(WorkspaceError::Hull("fewer than 4 faces"));
        }
        out.columns = [0, 1, 2, 3].map(|c| out.planes.iter().map(|p| p[c]).collect());
        out.face_across = out.across()?;
        Ok(out)
    }

    /// The face planes `[n_x, n_y, n_z, d]`.
    pub fn planes(&self) -> &[[f64; 4]] {
        &self.planes
    }

    /// The corners, m.
    pub fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }

    /// Face k's corners are `face_vertices()[face_start()[k]..face_start()[k + 1]]`.
    pub fn face_start(&self) -> &[u16] {
        &self.face_start
    }

    /// Corner indices of every face, counter-clockwise about its outward normal.
    pub fn face_vertices(&self) -> &[u16] {
        &self.face_vertices
    }

    /// The face across each face's edge from its corner j - 1 to its corner j, in the layout
    /// of [`Self::face_vertices`].
    pub fn face_across(&self) -> &[u16] {
        &self.face_across
    }

    /// [`Self::face_across`] from the faces: each edge a -> b of one face is b -> a in
    /// exactly one other.
    fn across(&self) -> Result<Vec<u16>, WorkspaceError> {
        let mut face_of = std::collections::HashMap::new();
        let edges = |k: usize| {
            let corners = &self.face_vertices
                [usize::from(self.face_start[k])..usize::from(self.face_start[k + 1])];
            (0..corners.len())
                .map(move |j| (corners[(j + corners.len() - 1) % corners.len()], corners[j]))
        };
        for k in 0..self.planes.len() {
            for e in edges(k) {
                if face_of.insert(e, k).is_some() {
                    return Err(WorkspaceError::Hull("an edge twice in one direction"));
                }
            }
        }
        let mut across = Vec::with_capacity(self.face_vertices.len());
        for k in 0..self.planes.len() {
            for (a, b) in edges(k) {
                let g = face_of
                    .get(&(b, a))
                    .ok_or(WorkspaceError::Hull("an edge with one face"))?;
                across.push(u16::try_from(*g).map_err(|_| WorkspaceError::Hull("too many faces"))?);
            }
        }
        Ok(across)
    }

    /// The runtime view of these tables.
    pub fn hull(&self) -> Result<ConvexHull<'_, f64>, WorkspaceError> {
        let [n_x, n_y, n_z, d] = &self.columns;
        let planes = Planes { n_x, n_y, n_z, d };
        Ok(ConvexHull::new(
            planes,
            &self.vertices,
            &self.face_start,
            &self.face_vertices,
            &self.face_across,
        )?)
    }

    /// Volume, m^3, by the divergence theorem: V = (1/3) sum_k d_k A_k.
    pub fn volume(&self) -> f64 {
        self.faces()
            .map(|(plane, corners)| {
                let n = Vector3::new(plane[0], plane[1], plane[2]);
                let mut twice_area = Vector3::zeros();
                for (j, a) in corners.iter().enumerate() {
                    let b = corners[(j + 1) % corners.len()];
                    twice_area += a.cross(&b);
                }
                plane[3] * 0.5 * n.dot(&twice_area) / 3.0
            })
            .sum()
    }

    /// Each face's plane and its corners in order.
    pub fn faces(&self) -> impl Iterator<Item = ([f64; 4], Vec<Vector3<f64>>)> + '_ {
        self.planes
            .iter()
            .zip(self.face_start.windows(2))
            .map(|(plane, w)| {
                let corners = self.face_vertices[usize::from(w[0])..usize::from(w[1])]
                    .iter()
                    .map(|&i| Vector3::from(self.vertices[usize::from(i)]))
                    .collect();
                (*plane, corners)
            })
    }
}
