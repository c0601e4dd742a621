//! A run's results, `tac.SimResult`: metrics, series and the scenario that made them, pickled
//! exactly, and labelled (`to_xarray`, `to_pandas`, in `python/tac/labels.py`) from the one
//! description of the series (`tac_sim::SERIES`) and of the metrics' units
//! (`tac_sim::METRIC_UNITS`), which `series_quantities` and `_metric_units` hand to Python.

use crate::err;
use crate::sim::{Scenario, metrics_dict};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList};
use std::path::PathBuf;
use tac_control::{Faults, Mode};
use tac_sim::{METRIC_UNITS, Metrics, SERIES, Scenario as Core, Series, Values};

/// A run's results: `metrics` (from `settle` on), `series` (from t = 0), the `scenario`.
#[pyclass(module = "tac._tac", name = "SimResult", frozen)]
pub struct SimResult {
    metrics: Metrics,
    series: Series,
    scenario: Core,
}

impl SimResult {
    pub(crate) fn new(metrics: Metrics, series: Series, scenario: Core) -> Self {
        Self {
            metrics,
            series,
            scenario,
        }
    }
}

/// The series as a dict of numpy arrays, one per quantity of `tac_sim::SERIES`.
fn series_dict<'py>(py: Python<'py>, s: &Series) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for q in &SERIES {
        match (q.values)(s) {
            Values::Scalar(x) => d.set_item(q.name, Array1::from(x.to_vec()).into_pyarray(py))?,
            Values::Vec3(x) => d.set_item(q.name, rows(py, x))?,
            Values::Vec6(x) => d.set_item(q.name, rows(py, x))?,
            Values::Mode(x) => {
                let modes: Vec<&str> = x.iter().map(|m| m.as_str()).collect();
                d.set_item(q.name, PyList::new(py, modes)?)?
            }
            Values::Bits(x) => d.set_item(q.name, Array1::from(x.to_vec()).into_pyarray(py))?,
            Values::Flag(x) => d.set_item(q.name, Array1::from(x.to_vec()).into_pyarray(py))?,
        }
    }
    Ok(d)
}

fn rows<'py, const N: usize>(py: Python<'py>, v: &[[f64; N]]) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((v.len(), N), |(i, k)| v[i][k]).into_pyarray(py)
}

#[pymethods]
impl SimResult {
    /// The metrics (eq. 61 and the workspace, saturation and fault figures) as a dict; units
    /// in `tac.metric_units()`.
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        metrics_dict(py, &self.metrics)
    }

    /// The time series as a dict of numpy arrays (see `units`), from t = 0.
    #[getter]
    fn series<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        series_dict(py, &self.series)
    }

    /// The scenario the run was made from.
    #[getter]
    fn scenario(&self) -> Scenario {
        Scenario {
            s: self.scenario.clone(),
        }
    }

    /// Time the metrics start at, s (the series start at 0).
    #[getter]
    fn settle(&self) -> f64 {
        self.scenario.settle
    }

    /// Units of each series (per component, e.g. eta's "m, m, m, rad, rad, rad", with its
    /// frame) and of the metrics.
    #[getter]
    fn units<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for q in &SERIES {
            let frame = if q.frame.is_empty() {
                String::new()
            } else {
                format!(" in {}", q.frame)
            };
            let units = if q.units.is_empty() {
                q.description.to_string()
            } else {
                format!("{}{frame}: {}", q.units.join(", "), q.description)
            };
            d.set_item(q.name, units)?;
        }
        d.set_item("metrics", "see tac.metric_units()")?;
        Ok(d)
    }

    /// The series as an `xarray.Dataset`: a `time` coordinate, one variable per quantity with
    /// dimensions named for its axes and frame (`axis_n`, `axis_t`, `joint`, `crane_joint`),
    /// CF `units` and `long_name` on every variable, `in_metrics` marking t >= settle, and the
    /// scenario (TOML), version and metrics (JSON) in the attributes. Needs xarray.
    fn to_xarray<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        crate::python(slf.py(), "tac.labels", "sim_to_xarray", (slf,))
    }

    /// The series as a flat `pandas.DataFrame` indexed by time, one column per component
    /// (named as in `series.csv`: `p_c_n_x_m`), `mode` as strings; `attrs` hold the units,
    /// settle time, scenario and version. Needs pandas.
    fn to_pandas<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        crate::python(slf.py(), "tac.labels", "sim_to_pandas", (slf,))
    }

    /// The run in 3D as one self-contained HTML page (tac-view; `tac.view` writes or shows
    /// it): `at` is where it opens (`"start"`, `"worst-e_c"`, `"first-saturation"` or a time
    /// in seconds as text), `frame_hz` the frames per second of run time it keeps.
    #[pyo3(signature = (at = "start", frame_hz = 25.0))]
    fn view_html(&self, py: Python<'_>, at: &str, frame_hz: f64) -> PyResult<String> {
        let at = at.parse::<tac_view::At>().map_err(err)?;
        let opts = tac_view::ViewOptions { at, frame_hz };
        py.detach(|| {
            tac_view::html_of_series(&self.scenario, &self.series, Some(&self.metrics), &opts)
        })
        .map_err(err)
    }

    /// Rebuilds a result from its pickled state.
    #[staticmethod]
    fn _from_state(
        toml: &str,
        base_dir: String,
        metrics_json: &str,
        series: &[u8],
    ) -> PyResult<Self> {
        let mut scenario = Core::from_toml("<pickle>", toml).map_err(err)?;
        scenario.base_dir = PathBuf::from(base_dir);
        Ok(Self {
            metrics: serde_json::from_str(metrics_json).map_err(err)?,
            series: postcard::from_bytes(series).map_err(err)?,
            scenario,
        })
    }

    /// Pickles exactly: the scenario as TOML, the metrics as JSON (floats round-trip), the
    /// series as postcard bytes (8 bytes a float, no text).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        (String, String, String, Bound<'py, PyBytes>),
    )> {
        let me = slf.get();
        let series = postcard::to_stdvec(&me.series).map_err(err)?;
        Ok((
            slf.get_type().getattr("_from_state")?,
            (
                me.scenario.to_toml(),
                me.scenario.base_dir.to_string_lossy().into_owned(),
                serde_json::to_string(&me.metrics).map_err(err)?,
                PyBytes::new(slf.py(), &series),
            ),
        ))
    }

    /// Equal when the scenario, metrics and every sample are.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| {
            let o = o.get();
            o.scenario == self.scenario && o.metrics == self.metrics && o.series == self.series
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "SimResult({}: e_c RMS {:.4} m, e_s RMS {:.4} m, saturated {:.2} s, {} samples)",
            self.metrics.name,
            self.metrics.e_c.norm.rms,
            self.metrics.e_s.norm.rms,
            self.metrics.saturated_time,
            self.series.t.len()
        )
    }
}

/// The description of every series quantity (`tac_sim::SERIES`): name, symbol, description,
/// frame, components, units, CSV columns, the dimension its components span (`dim`), kind
/// (scalar, vec3, vec6, mode, bits, flag), and its parts when its components mix units (eta:
/// `name`, `dim`, `start`, `end`, `components`, `unit`, `description`).
#[pyfunction]
fn series_quantities<'py>(py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let empty = Series::default();
    SERIES
        .iter()
        .map(|q| {
            let d = PyDict::new(py);
            d.set_item("name", q.name)?;
            d.set_item("symbol", q.symbol)?;
            d.set_item("description", q.description)?;
            d.set_item("frame", q.frame)?;
            d.set_item("components", q.components.to_vec())?;
            d.set_item("units", q.units.to_vec())?;
            d.set_item("columns", q.columns())?;
            d.set_item("dim", q.dim())?;
            let parts = q
                .parts
                .iter()
                .map(|p| {
                    let pd = PyDict::new(py);
                    pd.set_item("name", p.name)?;
                    pd.set_item("dim", p.dim)?;
                    pd.set_item("start", p.start)?;
                    pd.set_item("end", p.end)?;
                    pd.set_item("components", q.components[p.start..p.end].to_vec())?;
                    pd.set_item("unit", p.unit)?;
                    pd.set_item("description", p.description)?;
                    Ok(pd)
                })
                .collect::<PyResult<Vec<_>>>()?;
            d.set_item("parts", parts)?;
            let kind = match (q.values)(&empty) {
                Values::Scalar(_) => "scalar",
                Values::Vec3(_) => "vec3",
                Values::Vec6(_) => "vec6",
                Values::Mode(_) => "mode",
                Values::Bits(_) => "bits",
                Values::Flag(_) => "flag",
            };
            d.set_item("kind", kind)?;
            Ok(d)
        })
        .collect()
}

/// Units of the metrics: {key or key prefix: (unit, description)}, keys dotted for nested
/// fields (`e_c` covers `e_c.norm.rms`); UDUNITS spellings (`1` a ratio or count).
#[pyfunction]
fn metric_units<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for u in &METRIC_UNITS {
        d.set_item(u.key, (u.unit, u.description))?;
    }
    Ok(d)
}

/// (unit, description) of a dotted metric key (`e_c.norm.rms`), from the longest entry of
/// `metric_units()` that is the key or its prefix (`tac_sim::metric_unit`); KeyError for a
/// key the metrics do not have.
#[pyfunction]
fn metric_unit(key: &str) -> PyResult<(&'static str, &'static str)> {
    tac_sim::metric_unit(key)
        .map(|u| (u.unit, u.description))
        .ok_or_else(|| {
            pyo3::exceptions::PyKeyError::new_err(format!(
                "{key}: not a metric of tac (see tac.metric_units())"
            ))
        })
}

/// The controller's modes in code order (a mode's code in labelled outputs is its index).
#[pyfunction]
fn mode_names() -> Vec<&'static str> {
    Mode::ALL.iter().map(|m| m.as_str()).collect()
}

/// The fault bits as (name, bit value) pairs, names in lower case as `Controller.step` reports them.
#[pyfunction]
fn fault_bits() -> Vec<(String, u16)> {
    Faults::all()
        .iter_names()
        .map(|(n, f)| (n.to_ascii_lowercase(), f.bits()))
        .collect()
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<SimResult>()?;
    m.add_function(wrap_pyfunction!(series_quantities, m)?)?;
    m.add_function(wrap_pyfunction!(metric_units, m)?)?;
    m.add_function(wrap_pyfunction!(metric_unit, m)?)?;
    m.add_function(wrap_pyfunction!(mode_names, m)?)?;
    m.add_function(wrap_pyfunction!(fault_bits, m)?)
}
