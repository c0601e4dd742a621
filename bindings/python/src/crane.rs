//! `tac.Crane`: the elbow crane carrying the TAC (paper section 7, Table 3), as in Table 4 or
//! from a user's dimensions or DH table.

use crate::Pair;
use crate::kinematics::matrix;
use crate::{array, err, vec3};
use nalgebra::Vector3;
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use tac_kinematics::crane::{DhChain, DhLink, Elbow, ElbowCrane};

/// An elbow crane: a fixed link from the vessel origin to the slewing base, then slew beta_0,
/// luff beta_1 and jib beta_2 (rad). Frames: {b} the vessel body frame (x forward, y
/// starboard, z down), {t} the TAC base at the jib tip.
#[pyclass(module = "tac._tac", name = "Crane", frozen)]
pub struct Crane {
    pub(crate) c: ElbowCrane<f64>,
}

fn beta3(beta: &Bound<'_, PyAny>) -> PyResult<Vector3<f64>> {
    Ok(Vector3::from(vec3("beta", beta)?))
}

#[pymethods]
impl Crane {
    /// The paper's crane (Table 4): L_sx -20.70, L_sz 3.00, L_0 3.00, L_1 19.20, L_2 9.60 m.
    #[staticmethod]
    fn table4() -> Self {
        Self {
            c: ElbowCrane::table4(),
        }
    }

    /// The Table 3 structure with other dimensions (m): base at x = `l_sx`, `l_sz` above
    /// the origin of {b}, column `l_0`, boom `l_1`, jib `l_2`.
    #[staticmethod]
    fn from_dimensions(l_sx: f64, l_sz: f64, l_0: f64, l_1: f64, l_2: f64) -> PyResult<Self> {
        ElbowCrane::new(l_sx, l_sz, l_0, l_1, l_2)
            .map(|c| Self { c })
            .map_err(err)
    }

    /// A crane from a DH table (eq. 38, A_j = Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)),
    /// shape (4, 4), rows [a (m), alpha (rad), d (m), theta (rad)]: row 0 a fixed link from
    /// the vessel origin to the base, rows 1-3 the revolute slew, luff and jib joints (their
    /// theta the joint offset). It must have the elbow structure (slew axis perpendicular to
    /// the planar luff-jib pair); otherwise `TacError` says why.
    #[staticmethod]
    fn from_dh(table: &Bound<'_, PyAny>) -> PyResult<Self> {
        let t = array("table", table, &[Some(4), Some(4)])?;
        let t = t.as_array();
        let row = |i: usize| (t[[i, 0]], t[[i, 1]], t[[i, 2]], t[[i, 3]]);
        let (a0, al0, d0, th0) = row(0);
        let links = [
            DhLink::fixed(a0, al0, d0, th0),
            {
                let (a, al, d, th) = row(1);
                DhLink::revolute(a, al, d, th)
            },
            {
                let (a, al, d, th) = row(2);
                DhLink::revolute(a, al, d, th)
            },
            {
                let (a, al, d, th) = row(3);
                DhLink::revolute(a, al, d, th)
            },
        ];
        let chain = DhChain::new(links).map_err(err)?;
        ElbowCrane::with_chain(chain)
            .map(|c| Self { c })
            .map_err(err)
    }

    /// Pickles as its DH table (exact: `from_dh` of it is this crane).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyArray2<f64>>,))> {
        let dh = slf.get().dh(slf.py());
        Ok((slf.get_type().getattr("from_dh")?, (dh,)))
    }

    /// Equal when the chains (and so every derived length) are.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| o.get().c == self.c)
    }

    /// The DH table, shape (4, 4), rows [a, alpha, d, theta].
    #[getter]
    fn dh<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let links = self.c.chain().links();
        Array2::from_shape_fn((4, 4), |(i, j)| {
            let l = &links[i];
            [l.a, l.alpha, l.d, l.theta][j]
        })
        .into_pyarray(py)
    }

    /// The paper's parked pose, eq. (60): beta = [-pi/2, -pi/4, -pi/4] rad.
    #[staticmethod]
    fn eq60_pose<'py>(py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let b = ElbowCrane::<f64>::eq60_pose();
        Array1::from(vec![b.x, b.y, b.z]).into_pyarray(py)
    }

    /// The TAC base pose for joint angles `beta` (rad): (R_t^b (3, 3), o_t^b (3,) m).
    fn forward<'py>(
        &self,
        py: Python<'py>,
        beta: &Bound<'py, PyAny>,
    ) -> PyResult<Pair<'py, PyArray2<f64>, PyArray1<f64>>> {
        let t = self.c.forward(&beta3(beta)?).map_err(err)?;
        Ok((
            matrix(py, &t.r),
            Array1::from(vec![t.o.x, t.o.y, t.o.z]).into_pyarray(py),
        ))
    }

    /// The geometric Jacobian (eqs. 45-48), shape (6, 3): [v_t^b; w_t^b] = J beta_dot.
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        beta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let j = self.c.jacobian(&beta3(beta)?).map_err(err)?;
        Ok(Array2::from_shape_fn((6, 3), |(i, k)| j[(i, k)]).into_pyarray(py))
    }

    /// Joint angles (rad) that put the jib tip o_t at `o_t_b` (m, {b}), eqs. (42)-(44);
    /// `elbow` is "up" or "down".
    #[pyo3(signature = (o_t_b, elbow = "up"))]
    fn inverse<'py>(
        &self,
        py: Python<'py>,
        o_t_b: &Bound<'py, PyAny>,
        elbow: &str,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let elbow = match elbow {
            "up" => Elbow::Up,
            "down" => Elbow::Down,
            other => {
                return Err(PyValueError::new_err(format!(
                    "elbow: expected \"up\" or \"down\", got {other:?}"
                )));
            }
        };
        let b = self
            .c
            .inverse(&Vector3::from(vec3("o_t_b", o_t_b)?), elbow)
            .map_err(err)?;
        Ok(Array1::from(vec![b.x, b.y, b.z]).into_pyarray(py))
    }

    fn __repr__(&self) -> String {
        let l = self.c.chain().links();
        format!(
            "Crane(dh=[{}])",
            l.iter()
                .map(|l| format!("[{}, {}, {}, {}]", l.a, l.alpha, l.d, l.theta))
                .collect::<Vec<_>>()
                .join(", ")
        )
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Crane>()
}
