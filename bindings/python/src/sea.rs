//! Sea states and 6-DOF vessel motion (RAO tables are `rao.rs`'s).

use crate::Pair;
use crate::rao::RaoTable;
use crate::{array, err, floats};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;
use tac_sea::{
    CosTwoS, DirectionalTable, Discretisation, OchiHubblePeak, PhasorBank, SeaState as State,
    ShipParticulars, Spectrum, SpectrumTable, VesselMotion, components,
};

/// A sea state: a spectrum (DNV-RP-C205's JONSWAP, Pierson-Moskowitz, Torsethaugen or
/// Ochi-Hubble, a table, or a directional spectrum), the direction the waves travel towards in
/// {n} (`heading_deg`, 0 north, 90 east) and, if short-crested, a cos-2s spreading exponent.
#[pyclass(module = "tac._tac", name = "SeaState", frozen)]
#[derive(Clone)]
pub struct SeaState {
    pub(crate) s: State,
}

/// A `TacWarning` for a sea steeper than DNV's limit (regression, issue 35: only `simulate`
/// warned; a steep `SeaState` and `vessel_motion` with it were silent).
fn warn_if_steep(py: Python<'_>, sea: SeaState) -> PyResult<SeaState> {
    let (s, limit) = sea.s.spectrum.steepness();
    if s > limit {
        crate::warn(
            py,
            &format!("SeaState: {}", tac_sea::steepness_message(s, limit)),
        )?;
    }
    Ok(sea)
}

fn sea(spectrum: Spectrum, heading: f64, spreading_s: Option<f64>) -> PyResult<SeaState> {
    if !heading.is_finite() {
        return Err(crate::TacError::new_err("heading_deg must be finite"));
    }
    Ok(SeaState {
        s: State {
            spectrum,
            heading,
            spreading: spreading_s.map(CosTwoS::new).transpose().map_err(err)?,
        },
    })
}

/// The parameters of a parametric spectrum, for the pickle.
fn parameters(s: &Spectrum) -> (&'static str, Vec<f64>) {
    match s {
        Spectrum::Jonswap { hs, tp, gamma } => ("jonswap", vec![*hs, *tp, *gamma]),
        Spectrum::PiersonMoskowitz { hs, tp } => ("pierson-moskowitz", vec![*hs, *tp]),
        Spectrum::Torsethaugen { hs, tp } => ("torsethaugen", vec![*hs, *tp]),
        Spectrum::OchiHubble(p) => (
            "ochi-hubble",
            p.iter().flat_map(|p| [p.hs, p.tp, p.lambda]).collect(),
        ),
        Spectrum::Table(_) => ("table", vec![]),
        Spectrum::Directional(_) => ("directional", vec![]),
    }
}

#[pymethods]
impl SeaState {
    /// `spectrum` is "jonswap", "pierson-moskowitz" or "torsethaugen" (two peaks, wind sea
    /// and swell, from Hs and Tp); `hs` m, `tp_s` s (of the primary peak), `heading_deg` the
    /// direction the waves travel in {n}. JONSWAP's `gamma` is `"dnv"` (the default, also
    /// `None`: DNV-RP-C205's rule from T_p / sqrt(H_s), 1 for the paper's sea) or a number
    /// (wavespectra and most tools assume 3.3); `repr` and `gamma_source` say which applied.
    /// `tp` is the former name of `tp_s` (deprecated).
    #[new]
    #[pyo3(signature = (hs, tp_s = None, heading_deg = 0.0, spectrum = "jonswap", gamma = None,
                        spreading_s = None, *, tp = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        hs: f64,
        tp_s: Option<f64>,
        heading_deg: f64,
        spectrum: &str,
        gamma: Option<&Bound<'_, PyAny>>,
        spreading_s: Option<f64>,
        tp: Option<f64>,
    ) -> PyResult<Self> {
        let tp = crate::renamed(py, "SeaState", ("tp_s", tp_s), ("tp", tp))?;
        let gamma = match gamma {
            None => None,
            Some(g) if g.extract::<String>().is_ok_and(|v| v == "dnv") => None,
            Some(g) => Some(g.extract::<f64>().map_err(|_| {
                PyValueError::new_err(format!("gamma = {g}: expected \"dnv\" or a number"))
            })?),
        };
        if gamma.is_some() && spectrum != "jonswap" {
            return Err(PyValueError::new_err(
                "gamma: only for spectrum=\"jonswap\"",
            ));
        }
        let spectrum = match spectrum {
            "jonswap" => Spectrum::jonswap(hs, tp, gamma),
            "pierson-moskowitz" => Spectrum::pierson_moskowitz(hs, tp),
            "torsethaugen" => Spectrum::torsethaugen(hs, tp),
            other => {
                return Err(PyValueError::new_err(format!(
                    "spectrum: expected \"jonswap\", \"pierson-moskowitz\" or \"torsethaugen\" \
                     (Ochi-Hubble, tables and directional spectra have their own constructors), \
                     got {other:?}"
                )));
            }
        }
        .map_err(err)?;
        warn_if_steep(py, sea(spectrum, heading_deg.to_radians(), spreading_s)?)
    }

    /// Ochi-Hubble's two peaks: `hs` (m), `tp_s` (s) and shape `lam` of each (DNV-RP-C205
    /// 3.5.6); H_s of the sea is the root sum square of the two.
    #[staticmethod]
    #[pyo3(signature = (hs, tp_s, lam, heading_deg = 0.0, spreading_s = None))]
    fn ochi_hubble(
        py: Python<'_>,
        hs: (f64, f64),
        tp_s: (f64, f64),
        lam: (f64, f64),
        heading_deg: f64,
        spreading_s: Option<f64>,
    ) -> PyResult<Self> {
        let a = OchiHubblePeak::new(hs.0, tp_s.0, lam.0).map_err(err)?;
        let b = OchiHubblePeak::new(hs.1, tp_s.1, lam.1).map_err(err)?;
        let s = sea(
            Spectrum::ochi_hubble(a, b),
            heading_deg.to_radians(),
            spreading_s,
        )?;
        warn_if_steep(py, s)
    }

    /// A tabulated S(omega): `omega_rad_s` (increasing), `density` (m^2 s / rad); linear
    /// between the points, zero outside them (`density` warns when asked there).
    #[staticmethod]
    #[pyo3(signature = (omega_rad_s, density, heading_deg = 0.0, spreading_s = None))]
    fn from_table(
        py: Python<'_>,
        omega_rad_s: &Bound<'_, PyAny>,
        density: &Bound<'_, PyAny>,
        heading_deg: f64,
        spreading_s: Option<f64>,
    ) -> PyResult<Self> {
        let t = SpectrumTable::new(
            floats("omega_rad_s", omega_rad_s)?,
            floats("density", density)?,
        )
        .map_err(err)?;
        let s = sea(
            Spectrum::Table(Arc::new(t)),
            heading_deg.to_radians(),
            spreading_s,
        )?;
        warn_if_steep(py, s)
    }

    /// A directional spectrum E(omega, theta): `omega_rad_s` (increasing), `theta_deg` the
    /// directions the waves travel towards in {n} (degrees, 0 north, 90 east), `density`
    /// (omega, theta) in m^2 s / rad^2. `SeaState.from_wavespectra` converts a wavespectra
    /// array (Hz, coming-from degrees, m^2 / Hz / deg) into this.
    #[staticmethod]
    fn from_directional(
        py: Python<'_>,
        omega_rad_s: &Bound<'_, PyAny>,
        theta_deg: &Bound<'_, PyAny>,
        density: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let omega = floats("omega_rad_s", omega_rad_s)?;
        let theta: Vec<f64> = floats("theta_deg", theta_deg)?
            .iter()
            .map(|d| d.to_radians())
            .collect();
        let e = array("density", density, &[Some(omega.len()), Some(theta.len())])?;
        let e: Vec<f64> = e.as_array().iter().copied().collect();
        let t = DirectionalTable::new(omega, theta, e).map_err(err)?;
        warn_if_steep(py, sea(Spectrum::Directional(Arc::new(t)), 0.0, None)?)
    }

    /// A sea state from a wavespectra `efth` DataArray (over `freq` Hz and, if directional,
    /// `dir`: the nautical coming-from degrees; m^2 / Hz / deg): a directional spectrum, or
    /// with no `dir` a table spread by `spreading_s` about `heading_deg`. Other dimensions
    /// (time, site) must be selected first.
    #[staticmethod]
    #[pyo3(signature = (efth, heading_deg = 0.0, spreading_s = None))]
    fn from_wavespectra<'py>(
        py: Python<'py>,
        efth: &Bound<'py, PyAny>,
        heading_deg: f64,
        spreading_s: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        crate::python(
            py,
            "tac.spectra",
            "from_wavespectra",
            (efth, heading_deg, spreading_s),
        )
    }

    /// Rebuilds a sea state from the pickle's state: the spectrum's kind and parameters (or
    /// table), heading (rad) and spreading exponent.
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn _from_state(
        kind: &str,
        params: Vec<f64>,
        heading: f64,
        spreading_s: Option<f64>,
        omega: Vec<f64>,
        theta: Vec<f64>,
        density: Vec<f64>,
    ) -> PyResult<Self> {
        let p = |i: usize| params.get(i).copied().unwrap_or(f64::NAN);
        let spectrum = match kind {
            "jonswap" => Spectrum::jonswap(p(0), p(1), Some(p(2))),
            "pierson-moskowitz" => Spectrum::pierson_moskowitz(p(0), p(1)),
            "torsethaugen" => Spectrum::torsethaugen(p(0), p(1)),
            "ochi-hubble" => OchiHubblePeak::new(p(0), p(1), p(2)).and_then(|a| {
                OchiHubblePeak::new(p(3), p(4), p(5)).map(|b| Spectrum::OchiHubble([a, b]))
            }),
            "table" => SpectrumTable::new(omega, density).map(|t| Spectrum::Table(Arc::new(t))),
            _ => DirectionalTable::new(omega, theta, density)
                .map(|t| Spectrum::Directional(Arc::new(t))),
        }
        .map_err(err)?;
        sea(spectrum, heading, spreading_s)
    }

    /// Pickles exactly (the heading in radians: no degree round trip).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        (
            &'static str,
            Vec<f64>,
            f64,
            Option<f64>,
            Vec<f64>,
            Vec<f64>,
            Vec<f64>,
        ),
    )> {
        let st = &slf.get().s;
        let (kind, params) = parameters(&st.spectrum);
        let (omega, theta, density) = match &st.spectrum {
            Spectrum::Table(t) => (t.omega().to_vec(), vec![], t.values().to_vec()),
            Spectrum::Directional(t) => {
                (t.omega().to_vec(), t.theta().to_vec(), t.values().to_vec())
            }
            _ => (vec![], vec![], vec![]),
        };
        Ok((
            slf.get_type().getattr("_from_state")?,
            (
                kind,
                params,
                st.heading,
                st.spreading.map(|c| c.s()),
                omega,
                theta,
                density,
            ),
        ))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| o.get().s == self.s)
    }

    /// The spectrum's kind: "jonswap", "pierson-moskowitz", "torsethaugen", "ochi-hubble",
    /// "table" or "directional".
    #[getter]
    fn spectrum(&self) -> &'static str {
        parameters(&self.s.spectrum).0
    }

    /// (steepness 2 pi H_s / (g T_z^2), DNV's limit at this T_z): above the limit the sea
    /// breaks and linear theory does not hold (DNV-RP-C205 3.5.5).
    fn steepness(&self) -> (f64, f64) {
        self.s.spectrum.steepness()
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

    /// JONSWAP peak enhancement (1 for Pierson-Moskowitz; None for the other kinds).
    #[getter]
    fn gamma(&self) -> Option<f64> {
        match self.s.spectrum {
            Spectrum::Jonswap { gamma, .. } => Some(gamma),
            Spectrum::PiersonMoskowitz { .. } => Some(1.0),
            _ => None,
        }
    }

    /// Where JONSWAP's gamma came from: `"dnv"` (DNV-RP-C205's rule from T_p / sqrt(H_s)) or
    /// `"given"`; None for the other kinds.
    #[getter]
    fn gamma_source(&self) -> Option<&'static str> {
        match self.s.spectrum {
            Spectrum::Jonswap { hs, tp, gamma } => {
                Some(if tac_sea::gamma_source(hs, tp, gamma) == "given" {
                    "given"
                } else {
                    "dnv"
                })
            }
            _ => None,
        }
    }

    /// One line: the spectrum, its parameters and gamma's source, spreading and direction.
    fn describe(&self) -> String {
        self.s.describe()
    }

    /// S(omega), m^2 s / rad, for an array of frequencies `omega_rad_s`; a tabulated
    /// spectrum is zero outside its table, and says so (`tac.TacWarning`).
    fn density<'py>(
        &self,
        py: Python<'py>,
        omega_rad_s: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let w = array("omega_rad_s", omega_rad_s, &[None])?;
        let range = match &self.s.spectrum {
            Spectrum::Table(t) => Some(t.omega()),
            Spectrum::Directional(d) => Some(d.omega()),
            _ => None,
        };
        if let Some(r) = range {
            let (lo, hi) = (r[0], r[r.len() - 1]);
            let all = w.as_array();
            let outside = all.iter().filter(|&&x| x < lo || x > hi).count();
            if outside > 0 {
                crate::warn(
                    py,
                    &format!(
                        "SeaState.density: {outside} of {} frequencies lie outside the \
                         table's {lo} .. {hi} rad/s, where the density is zero",
                        all.len()
                    ),
                )?;
            }
        }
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
        let gamma = match (self.gamma(), self.gamma_source()) {
            (Some(g), Some(source)) => format!("{g:.4} ({source})"),
            (g, _) => format!("{g:?}"),
        };
        format!(
            "SeaState({}: hs={:.4}, tp_s={:.4}, heading_deg={}, gamma={gamma}, spreading_s={:?})",
            self.spectrum(),
            self.hs(),
            self.tp(),
            self.s.heading.to_degrees(),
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
/// (N, 6) [u v w p q r] in {b} (m/s, rad/s), `nu_dot` (N, 6). The GIL is released. Wave
/// components beyond the table's frequencies get `rao_extrapolation` (`"hold"` its end
/// values, `"zero"`, or `"refuse"`: `TacError`), and those or any across a heading gap of the
/// table are reported (`tac.TacWarning`).
#[pyfunction]
#[pyo3(signature = (table, sea, duration, dt = 0.1, seed = 0, vessel_heading_deg = 0.0, speed = 0.0, frequencies = 200, directions = 24, rao_extrapolation = "hold"))]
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
    rao_extrapolation: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let n = steps(duration, dt)?;
    let policy = crate::rao::policy(rao_extrapolation)?;
    let c = components(&sea.s, &disc(frequencies, directions), seed).map_err(err)?;
    let heading = vessel_heading_deg.to_radians();
    let mut m = VesselMotion::new(&table.t, &c, heading, speed, dt, policy).map_err(err)?;
    if let Some(notice) = m.notice() {
        crate::warn(py, &notice.to_string())?;
    }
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
