//! Sea states and 6-DOF vessel motion (RAO tables are `rao.rs`'s).

use crate::Pair;
use crate::rao::RaoTable;
use crate::{array, err};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tac_sea::{
    CosTwoS, Discretisation, PhasorBank, SeaState as State, ShipParticulars, Spectrum,
    VesselMotion, components,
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
    m.add_function(wrap_pyfunction!(supply_vessel_periods, m)?)?;
    m.add_function(wrap_pyfunction!(vessel_motion, m)?)
}
