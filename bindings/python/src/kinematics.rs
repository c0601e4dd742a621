//! `tac.Geometry`: TAC dimensions, IPK, FPK and the Jacobians, scalar and batch.

use crate::Pair;
use crate::{array, err, vec3};
use nalgebra::Vector3;
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use rayon::prelude::*;
use tac_kinematics::{DEFAULT_SINGULARITY_THRESHOLD, TacGeometry, VelocityFactors};

/// Below this many rows a batch runs on the calling thread (threads cost more than they save).
const PARALLEL_ROWS: usize = 4096;

/// The dimensions of a TAC (paper Table 1) and its kinematics.
///
/// Lengths in m, angles in rad except where the name says `_deg`. Frames as in the paper:
/// `p_c_t` is the TCP p_c in the TAC base frame {t} (x_t along the axis, away from the base).
#[pyclass(module = "tac._tac", name = "Geometry", frozen, from_py_object)]
#[derive(Clone, Copy)]
pub struct Geometry {
    pub(crate) g: TacGeometry<f64>,
}

/// Runs a batch kernel over the rows of `input` (an (N, 3) array-like) without the GIL, on all
/// cores for large N, straight from the numpy buffer when it is contiguous. Returns the
/// (N, 3) result and the (N,) mask as numpy arrays.
fn batch<'py, F>(
    py: Python<'py>,
    name: &str,
    input: &Bound<'py, PyAny>,
    kernel: F,
) -> PyResult<Pair<'py, PyArray2<f64>, PyArray1<bool>>>
where
    F: Fn(&[[f64; 3]], &mut [[f64; 3]], &mut [bool]) + Sync,
{
    let arr = array(name, input, &[None, Some(3)])?;
    let view = arr.as_array();
    let owned;
    let flat: &[f64] = match view.as_slice() {
        Some(s) => s,
        None => {
            owned = view.iter().copied().collect::<Vec<f64>>();
            &owned
        }
    };
    let rows = flat.as_chunks::<3>().0;
    let n = rows.len();
    let mut out = vec![0.0; 3 * n];
    let mut ok = vec![false; n];
    py.detach(|| {
        let out_rows = out.as_chunks_mut::<3>().0;
        if n >= PARALLEL_ROWS {
            rows.par_chunks(1024)
                .zip(out_rows.par_chunks_mut(1024))
                .zip(ok.par_chunks_mut(1024))
                .for_each(|((i, o), k)| kernel(i, o, k));
        } else {
            kernel(rows, out_rows, &mut ok);
        }
    });
    let out = Array2::from_shape_vec((n, 3), out).map_err(|e| err(e.to_string()))?;
    Ok((out.into_pyarray(py), Array1::from(ok).into_pyarray(py)))
}

pub(crate) fn matrix<'py>(
    py: Python<'py>,
    m: &nalgebra::Matrix3<f64>,
) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((3, 3), |(i, j)| m[(i, j)]).into_pyarray(py)
}

#[pymethods]
impl Geometry {
    /// A TAC with knee offset `l_k`, upper arm `l_a`, rods `l_r`, platform radius `l_p` (m)
    /// and joint limits in degrees. Raises `TacError` naming a bad field.
    #[new]
    #[pyo3(signature = (l_k, l_a, l_r, l_p, alpha_min_deg, alpha_max_deg))]
    fn new(
        l_k: f64,
        l_a: f64,
        l_r: f64,
        l_p: f64,
        alpha_min_deg: f64,
        alpha_max_deg: f64,
    ) -> PyResult<Self> {
        TacGeometry::new(
            l_k,
            l_a,
            l_r,
            l_p,
            alpha_min_deg.to_radians(),
            alpha_max_deg.to_radians(),
        )
        .map(|g| Self { g })
        .map_err(err)
    }

    /// Rebuilds a geometry from its lengths (m) and joint limits (rad): the pickle's state.
    #[staticmethod]
    fn _from_state(
        l_k: f64,
        l_a: f64,
        l_r: f64,
        l_p: f64,
        alpha_min: f64,
        alpha_max: f64,
    ) -> PyResult<Self> {
        TacGeometry::new(l_k, l_a, l_r, l_p, alpha_min, alpha_max)
            .map(|g| Self { g })
            .map_err(err)
    }

    /// Pickles as its lengths and joint limits (exact: radians, no degree round trip).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (f64, f64, f64, f64, f64, f64))> {
        let g = slf.get().g;
        Ok((
            slf.get_type().getattr("_from_state")?,
            (
                g.l_k(),
                g.l_a(),
                g.l_r(),
                g.l_p(),
                g.alpha_min(),
                g.alpha_max(),
            ),
        ))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| o.get().g == self.g)
    }

    /// The paper's TAC (Table 4): l_k 2.00, l_a 3.25, l_r 7.00, l_p 1.25 m, alpha -40..70 deg.
    #[staticmethod]
    fn table4() -> Self {
        Self {
            g: TacGeometry::table4(),
        }
    }

    /// Knee offset l_k, m.
    #[getter]
    fn l_k(&self) -> f64 {
        self.g.l_k()
    }
    /// Upper-arm length l_a, m.
    #[getter]
    fn l_a(&self) -> f64 {
        self.g.l_a()
    }
    /// Rod length l_r, m.
    #[getter]
    fn l_r(&self) -> f64 {
        self.g.l_r()
    }
    /// Platform radius l_p, m.
    #[getter]
    fn l_p(&self) -> f64 {
        self.g.l_p()
    }
    /// Lower joint limit, degrees.
    #[getter]
    fn alpha_min_deg(&self) -> f64 {
        self.g.alpha_min().to_degrees()
    }
    /// Upper joint limit, degrees.
    #[getter]
    fn alpha_max_deg(&self) -> f64 {
        self.g.alpha_max().to_degrees()
    }

    fn __repr__(&self) -> String {
        format!(
            "Geometry(l_k={}, l_a={}, l_r={}, l_p={}, alpha_min_deg={}, alpha_max_deg={})",
            self.g.l_k(),
            self.g.l_a(),
            self.g.l_r(),
            self.g.l_p(),
            self.g.alpha_min().to_degrees(),
            self.g.alpha_max().to_degrees()
        )
    }

    /// Inverse kinematics (eqs. 7-16): joint angles alpha (rad, shape (3,)) that put the TCP
    /// at `p_c_t` (m, {t}). Raises `TacError` if the point is unreachable (which arm, why).
    fn ipk<'py>(
        &self,
        py: Python<'py>,
        p_c_t: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = vec3("p_c_t", p_c_t)?;
        let a = self.g.ipk(&Vector3::from(p)).map_err(err)?;
        Ok(Array1::from(vec![a.x, a.y, a.z]).into_pyarray(py))
    }

    /// Forward kinematics: the TCP p_c^t (m, shape (3,)) for joint angles `alpha` (rad).
    /// Raises `TacError` if the arms cannot close.
    fn fpk<'py>(
        &self,
        py: Python<'py>,
        alpha: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let a = vec3("alpha", alpha)?;
        let p = self.g.fpk(&Vector3::from(a)).map_err(err)?;
        Ok(Array1::from(vec![p.x, p.y, p.z]).into_pyarray(py))
    }

    /// IPK of every row of `points` (shape (N, 3), m in {t}), without the GIL and in parallel
    /// for large N. Returns (alpha (N, 3) rad, ok (N,) bool): unreachable rows are NaN with
    /// ok False.
    fn ipk_batch<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Pair<'py, PyArray2<f64>, PyArray1<bool>>> {
        let g = self.g;
        batch(py, "points", points, |p, a, ok| g.ipk_many(p, a, ok))
    }

    /// FPK of every row of `alpha` (shape (N, 3), rad), as `ipk_batch`: returns (p_c_t (N, 3)
    /// m, ok (N,)).
    fn fpk_batch<'py>(
        &self,
        py: Python<'py>,
        alpha: &Bound<'py, PyAny>,
    ) -> PyResult<Pair<'py, PyArray2<f64>, PyArray1<bool>>> {
        let g = self.g;
        batch(py, "alpha", alpha, |a, p, ok| g.fpk_many(a, p, ok))
    }

    /// The Jacobian J (eq. 32, p_c_t_dot = J alpha_dot), shape (3, 3), at the consistent pair
    /// (`p_c_t`, `alpha`). Raises `TacError` near a singularity (normalised measure below
    /// `threshold`).
    #[pyo3(signature = (p_c_t, alpha, threshold = DEFAULT_SINGULARITY_THRESHOLD))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        p_c_t: &Bound<'py, PyAny>,
        alpha: &Bound<'py, PyAny>,
        threshold: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.velocity_matrix(py, p_c_t, alpha, |f| f.jacobian(threshold))
    }

    /// J^-1 (eq. 56, alpha_dot = J^-1 p_c_t_dot), as `jacobian`.
    #[pyo3(signature = (p_c_t, alpha, threshold = DEFAULT_SINGULARITY_THRESHOLD))]
    fn inverse_jacobian<'py>(
        &self,
        py: Python<'py>,
        p_c_t: &Bound<'py, PyAny>,
        alpha: &Bound<'py, PyAny>,
        threshold: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.velocity_matrix(py, p_c_t, alpha, |f| f.inverse_jacobian(threshold))
    }
}

impl Geometry {
    /// J or J^-1 from the velocity factors at (`p_c_t`, `alpha`).
    fn velocity_matrix<'py>(
        &self,
        py: Python<'py>,
        p_c_t: &Bound<'py, PyAny>,
        alpha: &Bound<'py, PyAny>,
        which: impl Fn(
            &VelocityFactors<f64>,
        ) -> Result<nalgebra::Matrix3<f64>, tac_kinematics::KinematicsError>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (p, a) = (vec3("p_c_t", p_c_t)?, vec3("alpha", alpha)?);
        let factors = self
            .g
            .velocity_factors(&Vector3::from(p), &Vector3::from(a));
        Ok(matrix(py, &which(&factors).map_err(err)?))
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Geometry>()
}
