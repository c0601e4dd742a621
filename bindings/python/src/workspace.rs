//! `tac.Workspace`: convex runtime workspace hulls (the committed Table 4 hull, or one built for
//! a geometry), and the paper's grid-and-hull method.

use crate::Pair;
use crate::kinematics::Geometry;
use crate::{err, interruptible, rows3};
use nalgebra::Vector3;
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use std::sync::atomic::AtomicBool;
use tac_kinematics::workspace::{ConvexHull, table4};
use tac_workspace::{ConservativeParams, Polytope, conservative_hull_until, grid_hull};

/// A convex polytope in {t} (m): every point inside is reachable for the conservative hulls.
#[pyclass(module = "tac._tac", name = "Workspace", frozen)]
pub struct Workspace {
    polytope: Polytope,
    /// The home point x_d on the x_t axis, m.
    x_d: f64,
}

impl Workspace {
    fn hull(&self) -> PyResult<ConvexHull<'_, f64>> {
        self.polytope.hull().map_err(err)
    }

    fn each<'py, T: Send, F>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
        f: F,
    ) -> PyResult<Vec<T>>
    where
        F: Fn(&ConvexHull<'_, f64>, &Vector3<f64>) -> T + Sync,
    {
        let rows = rows3("points", points)?;
        if let Some(i) = rows.iter().position(|p| p.iter().any(|x| !x.is_finite())) {
            return Err(err(format!("points: row {i} is {:?}, not finite", rows[i])));
        }
        let hull = self.hull()?;
        Ok(py.detach(|| rows.iter().map(|p| f(&hull, &Vector3::from(*p))).collect()))
    }
}

fn flat<'py>(py: Python<'py>, rows: Vec<[f64; 3]>) -> Bound<'py, PyArray2<f64>> {
    let n = rows.len();
    Array2::from_shape_vec((n, 3), rows.into_iter().flatten().collect())
        .unwrap_or_else(|_| Array2::zeros((n, 3)))
        .into_pyarray(py)
}

#[pymethods]
impl Workspace {
    /// The conservative runtime hull of the Table 4 TAC committed in the firmware crate
    /// (67 planes, 200.7 m^3, x_d = 6.9934 m).
    #[staticmethod]
    fn table4() -> PyResult<Self> {
        let planes: Vec<(Vector3<f64>, f64)> = (0..table4::D.len())
            .map(|k| {
                (
                    Vector3::new(table4::N_X[k], table4::N_Y[k], table4::N_Z[k]),
                    table4::D[k],
                )
            })
            .collect();
        Ok(Self {
            polytope: Polytope::from_planes(&planes).map_err(err)?,
            x_d: table4::X_D,
        })
    }

    /// Builds the conservative hull for `geometry` (the Table 4 parameters of the growth, a few
    /// seconds for a Table 4-sized TAC; the GIL is released meanwhile, and Ctrl-C stops it
    /// with KeyboardInterrupt within a stage of the build, a few tenths of a second).
    #[staticmethod]
    fn build(py: Python<'_>, geometry: &Geometry) -> PyResult<Self> {
        let g = geometry.g;
        let stop = AtomicBool::new(false);
        let hull = interruptible(py, &stop, || {
            conservative_hull_until(&g, &ConservativeParams::table4(), &stop)
        })?
        .map_err(err)?;
        Ok(Self {
            x_d: hull.home.x_d,
            polytope: hull.polytope,
        })
    }

    /// Rebuilds a workspace from its planes ([n_x, n_y, n_z, d] rows: n . p <= d) and home
    /// point: the pickle's state.
    #[staticmethod]
    fn _from_state(planes: Vec<[f64; 4]>, x_d: f64) -> PyResult<Self> {
        let planes: Vec<(Vector3<f64>, f64)> = planes
            .iter()
            .map(|p| (Vector3::new(p[0], p[1], p[2]), p[3]))
            .collect();
        Ok(Self {
            polytope: Polytope::from_planes(&planes).map_err(err)?,
            x_d,
        })
    }

    /// Pickles as its planes and home point (the vertices and faces follow from the planes).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Vec<[f64; 4]>, f64))> {
        let me = slf.get();
        Ok((
            slf.get_type().getattr("_from_state")?,
            (me.polytope.planes().to_vec(), me.x_d),
        ))
    }

    /// Equal when the polytopes and home points are.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Self>()
            .is_ok_and(|o| o.get().polytope == self.polytope && o.get().x_d == self.x_d)
    }

    /// Volume, m^3.
    #[getter]
    fn volume(&self) -> f64 {
        self.polytope.volume()
    }

    /// The home point's x_t (the point of the x_t axis farthest inside), m.
    #[getter]
    fn x_d(&self) -> f64 {
        self.x_d
    }

    /// Corners, shape (M, 3), m in {t}.
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        flat(py, self.polytope.vertices().to_vec())
    }

    /// Faces: a list of index arrays into `vertices`, counter-clockwise seen from outside.
    #[getter]
    fn faces<'py>(&self, py: Python<'py>) -> Vec<Bound<'py, PyArray1<u32>>> {
        let (start, idx) = (self.polytope.face_start(), self.polytope.face_vertices());
        start
            .windows(2)
            .map(|w| {
                let s = idx.get(usize::from(w[0])..usize::from(w[1])).unwrap_or(&[]);
                Array1::from_iter(s.iter().map(|&i| u32::from(i))).into_pyarray(py)
            })
            .collect()
    }

    /// Face planes: (normals (K, 3) unit outward, offsets (K,) m) with n . p <= d inside.
    #[getter]
    fn planes<'py>(&self, py: Python<'py>) -> Pair<'py, PyArray2<f64>, PyArray1<f64>> {
        let p = self.polytope.planes();
        (
            flat(py, p.iter().map(|r| [r[0], r[1], r[2]]).collect()),
            Array1::from_iter(p.iter().map(|r| r[3])).into_pyarray(py),
        )
    }

    /// Whether each row of `points` (N, 3) lies inside: bool (N,).
    fn contains<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let v = self.each(py, points, |h, p| h.contains(p))?;
        Ok(Array1::from(v).into_pyarray(py))
    }

    /// Signed distance of each row to the boundary, m (negative inside): (N,).
    fn signed_distance<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let v = self.each(py, points, |h, p| h.signed_distance(p))?;
        Ok(Array1::from(v).into_pyarray(py))
    }

    /// The nearest point of the hull to each row (itself when inside): (points (N, 3), distance
    /// moved (N,) m).
    fn project<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Pair<'py, PyArray2<f64>, PyArray1<f64>>> {
        let v = self.each(py, points, |h, p| {
            let r = h.project(p);
            ([r.point.x, r.point.y, r.point.z], r.distance)
        })?;
        let (pts, d): (Vec<[f64; 3]>, Vec<f64>) = v.into_iter().unzip();
        Ok((flat(py, pts), Array1::from(d).into_pyarray(py)))
    }

    fn __repr__(&self) -> String {
        format!(
            "Workspace({} planes, {} vertices, {:.2} m^3, x_d = {:.4} m)",
            self.polytope.planes().len(),
            self.polytope.vertices().len(),
            self.polytope.volume(),
            self.x_d
        )
    }
}

/// The paper's workspace method (section 6): the convex hull of the reachable points of a grid
/// with step `h` (m). Returns a dict: `vertices` (M, 3), `triangles` (T, 3) indices, `volume`
/// m^3, `tested`, `reachable` counts. Note that the paper's hull contains unreachable points
/// (about a quarter of its volume for Table 4): use `Workspace` for a runtime check.
#[pyfunction]
#[pyo3(signature = (geometry, h = 0.2))]
fn paper_grid_hull<'py>(
    py: Python<'py>,
    geometry: &Geometry,
    h: f64,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    let g = geometry.g;
    let hull = py.detach(|| grid_hull(&g, h)).map_err(err)?;
    let d = pyo3::types::PyDict::new(py);
    d.set_item(
        "vertices",
        flat(py, hull.vertices.iter().map(|v| [v.x, v.y, v.z]).collect()),
    )?;
    let n = hull.triangles.len();
    let tri = Array2::from_shape_vec((n, 3), hull.triangles.into_iter().flatten().collect())
        .unwrap_or_else(|_| Array2::zeros((n, 3)));
    d.set_item("triangles", tri.into_pyarray(py))?;
    d.set_item("volume", hull.volume)?;
    d.set_item("tested", hull.tested)?;
    d.set_item("reachable", hull.reachable)?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Workspace>()?;
    m.add_function(wrap_pyfunction!(paper_grid_hull, m)?)
}
