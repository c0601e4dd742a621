//! Sea states, RAO tables (the built-in supply vessel or a file) and 6-DOF vessel motion.

use crate::Pair;
use crate::{array, err};
use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{Complex64, IntoPyArray, PyArray1, PyArray2, PyArray3};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tac_sea::{
    CosTwoS, Discretisation, PhasorBank, RaoTable as Table, SeaState as State, ShipParticulars,
    Spectrum, VesselMotion, components, rao_to_csv, read_rao,
};

/// A sea state: a DNV-RP-C205 spectrum, the direction the waves travel towards in {n}
/// (`heading_deg`, 0 north, 90 east) and, if short-crested, a cos-2s spreading exponent.
#[pyclass(module = "tac._tac", name = "SeaState", frozen)]
#[derive(Clone, Copy)]
pub struct SeaState {
    pub(crate) s: State,
}

#[pymethods]
impl SeaState {
    /// `spectrum` is "jonswap" (gamma `None`: the DNV rule from Tp / sqrt(Hs)) or
    /// "pierson-moskowitz"; `hs` m, `tp` s.
    #[new]
    #[pyo3(signature = (hs, tp, heading_deg = 0.0, spectrum = "jonswap", gamma = None, spreading_s = None))]
    fn new(
        hs: f64,
        tp: f64,
        heading_deg: f64,
        spectrum: &str,
        gamma: Option<f64>,
        spreading_s: Option<f64>,
    ) -> PyResult<Self> {
        let spectrum = match spectrum {
            "jonswap" => Spectrum::jonswap(hs, tp, gamma).map_err(err)?,
            "pierson-moskowitz" => {
                if gamma.is_some() {
                    return Err(PyValueError::new_err(
                        "gamma: only for spectrum=\"jonswap\"",
                    ));
                }
                Spectrum::pierson_moskowitz(hs, tp).map_err(err)?
            }
            other => {
                return Err(PyValueError::new_err(format!(
                    "spectrum: expected \"jonswap\" or \"pierson-moskowitz\", got {other:?}"
                )));
            }
        };
        if !heading_deg.is_finite() {
            return Err(crate::TacError::new_err("heading_deg must be finite"));
        }
        Ok(Self {
            s: State {
                spectrum,
                heading: heading_deg.to_radians(),
                spreading: spreading_s.map(CosTwoS::new).transpose().map_err(err)?,
            },
        })
    }

    /// Rebuilds a sea state: spectrum (`"jonswap"` with its gamma, or `"pierson-moskowitz"`),
    /// H_s (m), T_p (s), heading (rad) and spreading exponent: the pickle's state.
    #[staticmethod]
    fn _from_state(
        spectrum: &str,
        hs: f64,
        tp: f64,
        gamma: f64,
        heading: f64,
        spreading_s: Option<f64>,
    ) -> PyResult<Self> {
        let spectrum = match spectrum {
            "jonswap" => Spectrum::jonswap(hs, tp, Some(gamma)),
            _ => Spectrum::pierson_moskowitz(hs, tp),
        }
        .map_err(err)?;
        Ok(Self {
            s: State {
                spectrum,
                heading,
                spreading: spreading_s.map(CosTwoS::new).transpose().map_err(err)?,
            },
        })
    }

    /// Pickles exactly (the heading in radians: no degree round trip).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        (&'static str, f64, f64, f64, f64, Option<f64>),
    )> {
        let st = slf.get().s;
        let (kind, hs, tp, gamma) = match st.spectrum {
            Spectrum::Jonswap { hs, tp, gamma } => ("jonswap", hs, tp, gamma),
            Spectrum::PiersonMoskowitz { hs, tp } => ("pierson-moskowitz", hs, tp, 1.0),
        };
        Ok((
            slf.get_type().getattr("_from_state")?,
            (kind, hs, tp, gamma, st.heading, st.spreading.map(|c| c.s())),
        ))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| o.get().s == self.s)
    }

    /// Significant wave height, m.
    #[getter]
    fn hs(&self) -> f64 {
        self.s.spectrum.hs()
    }

    /// Peak period, s.
    #[getter]
    fn tp(&self) -> f64 {
        2.0 * core::f64::consts::PI / self.s.spectrum.omega_p()
    }

    /// JONSWAP peak enhancement (1 for Pierson-Moskowitz).
    #[getter]
    fn gamma(&self) -> f64 {
        match self.s.spectrum {
            Spectrum::Jonswap { gamma, .. } => gamma,
            Spectrum::PiersonMoskowitz { .. } => 1.0,
        }
    }

    /// S(omega), m^2 s / rad, for an array of frequencies (rad/s).
    fn density<'py>(
        &self,
        py: Python<'py>,
        omega: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let w = array("omega", omega, &[None])?;
        Ok(
            Array1::from_iter(w.as_array().iter().map(|&w| self.s.spectrum.density(w)))
                .into_pyarray(py),
        )
    }

    /// The seeded wave components: a dict of arrays `omega` (rad/s), `heading` (rad, {n}),
    /// `amplitude` (m), `phase` (rad).
    #[pyo3(signature = (seed = 0, frequencies = 200, directions = 24))]
    fn components<'py>(
        &self,
        py: Python<'py>,
        seed: u64,
        frequencies: usize,
        directions: usize,
    ) -> PyResult<Bound<'py, PyDict>> {
        let c = components(&self.s, &disc(frequencies, directions), seed).map_err(err)?;
        let d = PyDict::new(py);
        let col = |f: fn(&tac_sea::WaveComponent) -> f64| {
            Array1::from_iter(c.iter().map(f)).into_pyarray(py)
        };
        d.set_item("omega", col(|c| c.omega))?;
        d.set_item("heading", col(|c| c.heading))?;
        d.set_item("amplitude", col(|c| c.amplitude))?;
        d.set_item("phase", col(|c| c.phase))?;
        Ok(d)
    }

    /// The wave elevation at the origin of {n}: (t (N,) s, zeta (N,) m), N = duration / dt.
    #[pyo3(signature = (duration, dt = 0.1, seed = 0, frequencies = 200, directions = 24))]
    fn elevation<'py>(
        &self,
        py: Python<'py>,
        duration: f64,
        dt: f64,
        seed: u64,
        frequencies: usize,
        directions: usize,
    ) -> PyResult<Pair<'py, PyArray1<f64>, PyArray1<f64>>> {
        let n = steps(duration, dt)?;
        let c = components(&self.s, &disc(frequencies, directions), seed).map_err(err)?;
        let mut bank = PhasorBank::new(&c, dt).map_err(err)?;
        let z: Vec<f64> = py.detach(|| {
            (0..n)
                .map(|_| {
                    let z = bank.elevation();
                    bank.step();
                    z
                })
                .collect()
        });
        let t = Array1::from_iter((0..n).map(|i| i as f64 * dt));
        Ok((t.into_pyarray(py), Array1::from(z).into_pyarray(py)))
    }

    fn __repr__(&self) -> String {
        format!(
            "SeaState(hs={}, tp={}, heading_deg={}, gamma={:.3}, spreading_s={:?})",
            self.hs(),
            self.tp(),
            self.s.heading.to_degrees(),
            self.gamma(),
            self.s.spreading.map(|s| s.s())
        )
    }
}

fn disc(frequencies: usize, directions: usize) -> Discretisation {
    Discretisation {
        frequencies,
        directions,
        ..Discretisation::default()
    }
}

fn steps(duration: f64, dt: f64) -> PyResult<usize> {
    if !(duration.is_finite() && duration >= 0.0 && dt > 0.0 && dt.is_finite()) {
        return Err(crate::TacError::new_err(format!(
            "duration = {duration} s and dt = {dt} s must be finite, duration >= 0 and dt > 0"
        )));
    }
    let n = (duration / dt).round();
    if n > 5e7 {
        return Err(crate::TacError::new_err(format!(
            "duration / dt = {n} samples is more than 5e7"
        )));
    }
    Ok(n as usize + 1)
}

/// Motion RAOs H_k(omega, beta) of a vessel in the project's convention: Fossen body axes
/// (x forward, y starboard, z down), beta the waves' direction of travel from +x_b towards
/// +y_b (180 deg head sea), motion Re[H a e^{i omega t}]; DOFs surge, sway, heave (m/m),
/// roll, pitch, yaw (rad/m).
#[pyclass(module = "tac._tac", name = "RaoTable", frozen)]
pub struct RaoTable {
    pub(crate) t: Table,
}

#[pymethods]
impl RaoTable {
    /// The built-in supply vessel (Lpp 82.8 m, B 19.2 m, T 6.0 m, 6362 t, GM_T 2.144 m) from
    /// closed-form sectional expressions, at forward `speed` (m/s).
    #[staticmethod]
    #[pyo3(signature = (speed = 0.0))]
    fn supply_vessel(speed: f64) -> PyResult<Self> {
        ShipParticulars::supply_vessel()
            .standard_table(speed)
            .map(|t| Self { t })
            .map_err(err)
    }

    /// Reads a table: ShipX/VERES `.re1` (the table nearest `speed`), WAMIT `.4` (with its
    /// length scale `ulen`, m) or this project's `.csv` layout.
    #[staticmethod]
    #[pyo3(signature = (path, ulen = 1.0, speed = 0.0))]
    fn from_file(path: std::path::PathBuf, ulen: f64, speed: f64) -> PyResult<Self> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(&path)
            .map_err(|e| pyo3::exceptions::PyOSError::new_err(format!("{name}: {e}")))?;
        let t = read_rao(&name, &text, ulen, speed).map_err(err)?;
        Ok(Self { t })
    }

    /// Rebuilds a table from frequencies (rad/s), headings (rad), the real and imaginary parts
    /// in the layout of `values` flattened, speed and description: the pickle's state.
    #[staticmethod]
    fn _from_state(
        omega: Vec<f64>,
        heading: Vec<f64>,
        re: Vec<f64>,
        im: Vec<f64>,
        speed: f64,
        description: String,
    ) -> PyResult<Self> {
        if re.len() != im.len() || !re.len().is_multiple_of(6) {
            return Err(err(
                "RaoTable state: re and im must have the same length, a multiple of 6",
            ));
        }
        let values = re
            .chunks(6)
            .zip(im.chunks(6))
            .map(|(r, i)| core::array::from_fn(|k| Complex64::new(r[k], i[k])))
            .collect();
        Table::new(omega, heading, values, speed, description)
            .map(|t| Self { t })
            .map_err(err)
    }

    /// Pickles as its axes, values, speed and description (exact).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, f64, String),
    )> {
        let t = &slf.get().t;
        let (nh, nw) = (t.headings().len(), t.omega().len());
        let (mut re, mut im) = (
            Vec::with_capacity(6 * nh * nw),
            Vec::with_capacity(6 * nh * nw),
        );
        for h in 0..nh {
            for w in 0..nw {
                for c in t.at(h, w).unwrap_or_default() {
                    re.push(c.re);
                    im.push(c.im);
                }
            }
        }
        Ok((
            slf.get_type().getattr("_from_state")?,
            (
                t.omega().to_vec(),
                t.headings().to_vec(),
                re,
                im,
                t.speed,
                t.description.clone(),
            ),
        ))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| o.get().t == self.t)
    }

    /// Frequencies, rad/s.
    #[getter]
    fn omega<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from(self.t.omega().to_vec()).into_pyarray(py)
    }

    /// Headings beta, degrees.
    #[getter]
    fn headings_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from_iter(self.t.headings().iter().map(|h| h.to_degrees())).into_pyarray(py)
    }

    /// Forward speed, m/s.
    #[getter]
    fn speed(&self) -> f64 {
        self.t.speed
    }

    /// Where the data came from and the reference point.
    #[getter]
    fn description(&self) -> String {
        self.t.description.clone()
    }

    /// The tabulated values, complex, shape (headings, frequencies, 6).
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<Complex64>> {
        let (nh, nw) = (self.t.headings().len(), self.t.omega().len());
        Array3::from_shape_fn((nh, nw, 6), |(h, w, k)| {
            self.t
                .at(h, w)
                .map_or(Complex64::new(f64::NAN, f64::NAN), |v| v[k])
        })
        .into_pyarray(py)
    }

    /// H(omega, beta) interpolated in Re/Im, complex (N, 6), for frequencies `omega` (N,) rad/s
    /// at heading `beta_deg` degrees.
    fn interpolate<'py>(
        &self,
        py: Python<'py>,
        omega: &Bound<'py, PyAny>,
        beta_deg: f64,
    ) -> PyResult<Bound<'py, PyArray2<Complex64>>> {
        let w = array("omega", omega, &[None])?;
        let w = w.as_array();
        let beta = beta_deg.to_radians();
        let rows: Vec<[Complex64; 6]> = w.iter().map(|&w| self.t.interpolate(w, beta)).collect();
        Ok(Array2::from_shape_fn((rows.len(), 6), |(i, k)| rows[i][k]).into_pyarray(py))
    }

    /// The table in this project's CSV layout.
    fn to_csv(&self) -> String {
        rao_to_csv(&self.t)
    }

    fn __repr__(&self) -> String {
        format!(
            "RaoTable({} frequencies x {} headings, speed {} m/s: {})",
            self.t.omega().len(),
            self.t.headings().len(),
            self.t.speed,
            self.t.description
        )
    }
}

/// Natural periods (s) of the built-in supply vessel's model: dict heave, roll, pitch.
#[pyfunction]
fn supply_vessel_periods(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let p = ShipParticulars::supply_vessel()
        .natural_periods()
        .map_err(err)?;
    let d = PyDict::new(py);
    d.set_item("heave", p.heave)?;
    d.set_item("roll", p.roll)?;
    d.set_item("pitch", p.pitch)?;
    Ok(d)
}

/// 6-DOF wave-frequency motion of a vessel with RAO `table` in `sea`, on mean heading
/// `vessel_heading_deg` at `speed` (m/s), sampled every `dt` s for `duration` s. Returns a
/// dict of arrays: `t` (N,) s, `eta` (N, 6) [x y z phi theta psi] in {n} (m, rad), `nu`
/// (N, 6) [u v w p q r] in {b} (m/s, rad/s), `nu_dot` (N, 6). The GIL is released.
#[pyfunction]
#[pyo3(signature = (table, sea, duration, dt = 0.1, seed = 0, vessel_heading_deg = 0.0, speed = 0.0, frequencies = 200, directions = 24))]
#[allow(clippy::too_many_arguments)]
fn vessel_motion<'py>(
    py: Python<'py>,
    table: &RaoTable,
    sea: &SeaState,
    duration: f64,
    dt: f64,
    seed: u64,
    vessel_heading_deg: f64,
    speed: f64,
    frequencies: usize,
    directions: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let n = steps(duration, dt)?;
    let c = components(&sea.s, &disc(frequencies, directions), seed).map_err(err)?;
    let mut m =
        VesselMotion::new(&table.t, &c, vessel_heading_deg.to_radians(), speed, dt).map_err(err)?;
    let states = py.detach(|| {
        (0..n)
            .map(|_| {
                let s = m.state();
                m.step();
                s
            })
            .collect::<Vec<_>>()
    });
    let six = |f: &dyn Fn(&tac_sea::MotionState) -> nalgebra::Vector6<f64>| {
        Array2::from_shape_fn((n, 6), |(i, k)| f(&states[i])[k]).into_pyarray(py)
    };
    let d = PyDict::new(py);
    d.set_item(
        "t",
        Array1::from_iter(states.iter().map(|s| s.t)).into_pyarray(py),
    )?;
    d.set_item("eta", six(&|s| s.eta))?;
    d.set_item("nu", six(&|s| s.nu))?;
    d.set_item("nu_dot", six(&|s| s.nu_dot))?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<SeaState>()?;
    m.add_class::<RaoTable>()?;
    m.add_function(wrap_pyfunction!(supply_vessel_periods, m)?)?;
    m.add_function(wrap_pyfunction!(vessel_motion, m)?)
}
