//! Scenarios and the closed-loop simulation: `tac.Scenario`, `tac.simulate`, `tac.sweep`,
//! `tac.saturation_onset`.

use crate::rao::RaoTable;
use crate::result::SimResult;
use crate::sea::SeaState;
use crate::{err, interruptible};
use numpy::IntoPyArray;
use numpy::ndarray::Array1;
use pyo3::exceptions::PyKeyError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use tac_sea::rao_to_csv;
use tac_sim::{
    Metrics, MetricsRecorder, SERIES, Scenario as Core, SeriesRecorder,
    Simulation as CoreSimulation, SweepSpec, Tick, Value, run_all, saturation_onset as onset,
    simulate_until as run, thread_pool,
};

/// A simulation set-up (TOML keys as printed by `to_toml`; see the project README). Values
/// are validated: an unknown key or an out-of-range value raises `TacError` naming the key.
#[pyclass(module = "tac._tac", name = "Scenario", frozen)]
#[derive(Clone)]
pub struct Scenario {
    pub(crate) s: Core,
}

fn json_to_py<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

pub(crate) fn metrics_dict<'py>(py: Python<'py>, m: &Metrics) -> PyResult<Bound<'py, PyAny>> {
    json_to_py(py, &serde_json::to_string(m).map_err(err)?)
}

#[pymethods]
impl Scenario {
    /// The paper's scenario (section 10): Table 4 TAC, crane and PID, eq. (60) pose, the
    /// built-in supply vessel, JONSWAP Hs 3.0 m, Tp 9.7 s, waves at 135 deg, 20 min at 1 kHz.
    #[staticmethod]
    fn paper() -> Self {
        Self { s: Core::paper() }
    }

    /// Parses TOML text (keys not given keep the paper's values).
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<Self> {
        Core::from_toml("<string>", text)
            .map(|s| Self { s })
            .map_err(err)
    }

    /// Reads a TOML file; relative file paths in it start from the file's folder.
    #[staticmethod]
    fn from_file(path: PathBuf) -> PyResult<Self> {
        match Core::from_file(&path) {
            Ok(s) => Ok(Self { s }),
            Err(e @ tac_sim::SimError::Io { .. }) => {
                Err(pyo3::exceptions::PyOSError::new_err(e.to_string()))
            }
            Err(e) => Err(err(e)),
        }
    }

    /// Every key as TOML.
    fn to_toml(&self) -> String {
        self.s.to_toml()
    }

    /// Rebuilds a scenario from its TOML and the folder its file paths start from: the
    /// pickle's state.
    #[staticmethod]
    fn _from_state(toml: &str, base_dir: String) -> PyResult<Self> {
        let mut s = Core::from_toml("<pickle>", toml).map_err(err)?;
        s.base_dir = PathBuf::from(base_dir);
        Ok(Self { s })
    }

    /// Pickles as its TOML and base folder (a worker on another machine needs the scenario's
    /// files at the same paths). The folder goes as text: pathlib would turn "" into ".".
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String, String))> {
        let s = &slf.get().s;
        Ok((
            slf.get_type().getattr("_from_state")?,
            (s.to_toml(), s.base_dir.to_string_lossy().into_owned()),
        ))
    }

    /// Equal when every key and the base folder are.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| o.get().s == self.s)
    }

    /// Every key as a (nested) dict.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_to_py(py, &serde_json::to_string(&self.s).map_err(err)?)
    }

    /// A copy with dotted keys replaced, e.g. `{"sea.hs": 3.5, "duration": 60.0}`; validated
    /// like a file.
    fn replace(&self, changes: &Bound<'_, PyDict>) -> PyResult<Self> {
        let text = self.s.to_toml();
        let mut table: toml::Table = toml::from_str(&text).map_err(err)?;
        for (k, v) in changes.iter() {
            let key: String = k.extract()?;
            let value = py_to_toml(&key, &v)?;
            let mut parts: Vec<&str> = key.split('.').collect();
            let last = parts.pop().unwrap_or_default();
            let mut t = &mut table;
            for p in parts {
                t = t
                    .get_mut(p)
                    .and_then(toml::Value::as_table_mut)
                    .ok_or_else(|| PyKeyError::new_err(format!("{key}: no table `{p}`")))?;
            }
            t.insert(last.to_string(), value);
        }
        let text = toml::to_string(&table).map_err(err)?;
        // The TOML is built here: its line numbers mean nothing to the caller, the key does.
        let mut s = Core::from_toml("<replace>", &text).map_err(|mut e| {
            e.file.clear();
            e.line = None;
            err(format!("Scenario.replace: {e}"))
        })?;
        s.base_dir = self.s.base_dir.clone();
        Ok(Self { s })
    }

    /// A copy that carries the RAO table `table` itself (`vessel.rao_csv`, in this project's
    /// CSV layout): pickled with the scenario to Dask workers and written into every result's
    /// TOML, so no file is needed anywhere; `vessel.rao_file` and `vessel.motion_file` are
    /// cleared. `rao_extrapolation` (`"hold"`, `"zero"`, `"refuse"`; None keeps the
    /// scenario's) says what waves beyond the table's frequencies get.
    #[pyo3(signature = (table, rao_extrapolation = None))]
    fn with_rao(&self, table: &RaoTable, rao_extrapolation: Option<&str>) -> PyResult<Self> {
        let mut s = self.s.clone();
        s.vessel.rao_csv = Some(rao_to_csv(&table.t));
        (s.vessel.rao_file, s.vessel.motion_file, s.vessel.wamit_ulen) = (None, None, None);
        if let Some(p) = rao_extrapolation {
            s.vessel.rao_extrapolation = crate::rao::policy(p)?;
        }
        s.validate().map_err(err)?;
        Ok(Self { s })
    }

    /// The scenario a result was made from, out of its `attrs["scenario_toml"]`: an
    /// `xarray.Dataset` (or a DataFrame) from `SimResult.to_xarray`, `Operability.to_xarray`
    /// or `sweep_to_xarray`, or one read back from netCDF or Parquet. Re-running it gives the
    /// same metrics (a scenario that names files needs them at the same paths; one that
    /// carries its RAO table, `with_rao`, needs none).
    #[staticmethod]
    fn from_dataset(dataset: &Bound<'_, PyAny>) -> PyResult<Self> {
        let attrs = dataset.getattr("attrs").map_err(|_| {
            err("from_dataset: expected an xarray.Dataset or a pandas.DataFrame (with attrs)")
        })?;
        let toml: String = attrs
            .get_item("scenario_toml")
            .and_then(|v| v.extract())
            .map_err(|_| {
                err(
                    "from_dataset: the dataset has no attrs[\"scenario_toml\"] (the scenario \
                     TOML tac writes into every result)",
                )
            })?;
        Core::from_toml("attrs[\"scenario_toml\"]", &toml)
            .map(|s| Self { s })
            .map_err(err)
    }

    /// A copy whose `[sea]` is `sea` (any kind: parametric, Ochi-Hubble, a table, a
    /// directional spectrum), its direction and spreading; the discretisation and the
    /// steepness check stay the scenario's.
    fn with_sea(&self, sea: &SeaState) -> PyResult<Self> {
        let mut s = self.s.clone();
        s.sea = s.sea.with_state(&sea.s);
        s.validate().map_err(err)?;
        Ok(Self { s })
    }

    /// Scenario name.
    #[getter]
    fn name(&self) -> String {
        self.s.name.clone()
    }

    /// Simulated time, s.
    #[getter]
    fn duration(&self) -> f64 {
        self.s.duration
    }

    fn __repr__(&self) -> String {
        let sea = match self.s.sea.build() {
            Ok((sea, _)) => sea.describe(),
            Err(e) => format!("sea not built: {e}"),
        };
        let rao = match (&self.s.vessel.rao_file, &self.s.vessel.rao_csv) {
            (Some(f), _) => format!("RAO table {f}"),
            (None, Some(_)) => "RAO table carried".into(),
            (None, None) => "the built-in vessel".into(),
        };
        format!(
            "Scenario(name={:?}, duration={} s, {sea}; {rao}, rao_extrapolation={}; rate_hz={})",
            self.s.name,
            self.s.duration,
            self.s.vessel.rao_extrapolation.name(),
            self.s.control.rate_hz
        )
    }
}

fn py_to_toml(key: &str, v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if let Ok(b) = v.extract::<bool>() {
        return Ok(toml::Value::Boolean(b));
    }
    if v.is_instance_of::<pyo3::types::PyInt>() {
        return Ok(toml::Value::Integer(v.extract::<i64>()?));
    }
    if let Ok(f) = v.extract::<f64>() {
        return Ok(toml::Value::Float(f));
    }
    if let Ok(s) = v.extract::<String>() {
        return Ok(toml::Value::String(s));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, x) in d.iter() {
            let k: String = k.extract()?;
            t.insert(k.clone(), py_to_toml(&format!("{key}.{k}"), &x)?);
        }
        return Ok(toml::Value::Table(t));
    }
    if let Ok(items) = v.try_iter() {
        let mut out = Vec::new();
        for (i, x) in items.enumerate() {
            out.push(py_to_toml(&format!("{key}[{i}]"), &x?)?);
        }
        return Ok(toml::Value::Array(out));
    }
    Err(pyo3::exceptions::PyTypeError::new_err(format!(
        "{key}: cannot use a {} as a scenario value",
        v.get_type()
            .name()
            .map_or_else(|_| "?".into(), |n| n.to_string())
    )))
}

fn scenario_of(s: Option<&Scenario>) -> Core {
    s.map_or_else(Core::paper, |s| s.s.clone())
}

/// The scenario with its relative file paths starting from `base_dir`, if given.
fn with_base(mut s: Core, base_dir: Option<PathBuf>) -> Core {
    if let Some(dir) = base_dir {
        s.base_dir = dir;
    }
    s
}

/// Runs a scenario (default: the paper's) without the GIL; file paths in it are relative to
/// `base_dir`. `progress`, if given, is called with the fraction done (0..1) at least a hundred
/// times; an exception it raises ends the run and is raised here. Ctrl-C stops the run
/// (KeyboardInterrupt) within about 10 ms of simulation.
#[pyfunction]
#[pyo3(signature = (scenario = None, base_dir = None, progress = None))]
fn simulate(
    py: Python<'_>,
    scenario: Option<&Scenario>,
    base_dir: Option<PathBuf>,
    progress: Option<Py<PyAny>>,
) -> PyResult<SimResult> {
    let s = with_base(scenario_of(scenario), base_dir);
    steepness_warning(py, &s)?;
    let stop = AtomicBool::new(false);
    let raised: Mutex<Option<PyErr>> = Mutex::new(None);
    let r = interruptible(py, &stop, || {
        let mut report = |f: f64| {
            if let Some(cb) = &progress {
                Python::attach(|py| {
                    if let Err(e) = cb.call1(py, (f,)) {
                        if let Ok(mut slot) = raised.lock() {
                            slot.get_or_insert(e);
                        }
                        stop.store(true, Ordering::Relaxed);
                    }
                });
            }
        };
        run(&s, &mut report, &stop)
    })?;
    if let Some(e) = raised.into_inner().ok().flatten() {
        return Err(e);
    }
    let r = r.map_err(err)?;
    rao_warning(py, &r.metrics)?;
    Ok(SimResult::new(r.metrics, r.series, s))
}

/// Warns (`tac.TacWarning`) when a run used its RAO table beyond the table's data.
pub(crate) fn rao_warning(py: Python<'_>, m: &Metrics) -> PyResult<()> {
    match &m.rao_notice {
        Some(n) => crate::warn(py, &n.to_string()),
        None => Ok(()),
    }
}

/// Warns (`tac.TacWarning`) when the scenario's sea is steeper than DNV's limit.
fn steepness_warning(py: Python<'_>, s: &Core) -> PyResult<()> {
    match s.steepness_warning() {
        Some(w) => crate::warn(py, &format!("H_s {} m, T_p {} s: {w}", s.sea.hs, s.sea.tp)),
        None => Ok(()),
    }
}

/// The values of a sweep argument: None keeps the scenario's; an empty list is refused.
fn values<T>(name: &str, v: Option<Vec<T>>) -> PyResult<Vec<T>> {
    match v {
        Some(v) if v.is_empty() => Err(crate::TacError::new_err(format!(
            "{name}: an empty list; give at least one value, or None to keep the scenario's"
        ))),
        v => Ok(v.unwrap_or_default()),
    }
}

/// The worker pool for `threads` (None: one per core; at least 1).
pub(crate) fn worker_pool(threads: Option<usize>) -> PyResult<rayon::ThreadPool> {
    if threads == Some(0) {
        return Err(crate::TacError::new_err(
            "threads = 0: give at least 1, or None for one per core",
        ));
    }
    thread_pool(threads).map_err(err)
}

/// Runs `scenario` (default the paper's) for every combination of the given significant wave
/// heights `hs` (m), peak periods `tp_s`, sea directions `heading_deg` (the direction the
/// waves travel in {n}, the scenario's `sea.heading_deg`: not relative to the vessel, as
/// `tac.operability.run`'s `relative_headings_deg` are) and seeds, in parallel on `threads`
/// cores (default all), without the GIL. Returns one metrics dict per run, in order (heading,
/// period, seed, then Hs). `tp` is the former name of `tp_s` (deprecated).
#[pyfunction]
#[pyo3(signature = (scenario = None, hs = None, tp_s = None, heading_deg = None, seeds = None,
                    threads = None, base_dir = None, *, tp = None))]
#[allow(clippy::too_many_arguments)]
fn sweep<'py>(
    py: Python<'py>,
    scenario: Option<&Scenario>,
    hs: Option<Vec<f64>>,
    tp_s: Option<Vec<f64>>,
    heading_deg: Option<Vec<f64>>,
    seeds: Option<Vec<u64>>,
    threads: Option<usize>,
    base_dir: Option<PathBuf>,
    tp: Option<Vec<f64>>,
) -> PyResult<Vec<Bound<'py, PyAny>>> {
    let base = with_base(scenario_of(scenario), base_dir);
    let tp_s = match (tp_s, tp) {
        (None, None) => None,
        (new, old) => Some(crate::renamed(py, "sweep", ("tp_s", new), ("tp", old))?),
    };
    let spec = SweepSpec {
        hs: values("hs", hs)?,
        tp: values("tp_s", tp_s)?,
        heading_deg: values("heading_deg", heading_deg)?,
        seeds: values("seeds", seeds)?,
    };
    let runs = spec.scenarios(&base).map_err(err)?;
    for s in &runs {
        s.validate().map_err(err)?;
        steepness_warning(py, s)?;
    }
    let pool = worker_pool(threads)?;
    let stop = AtomicBool::new(false);
    let out = interruptible(py, &stop, || {
        pool.install(|| run_all(&runs, &|_, _| {}, &stop))
    })?
    .map_err(err)?;
    if let Some(w) = tac_sim::beyond_table_warning(&out) {
        crate::warn(py, &w)?;
    }
    out.iter().map(|m| metrics_dict(py, m)).collect()
}

/// The H_s (m) at which the workspace starts to saturate for `scenario`: runs the `hs` list
/// (increasing) and bisects between the last clean and the first saturated run to
/// `tolerance` m. Returns a dict: `bracket` (clean, saturated) or None, `runs` (metrics dicts).
#[pyfunction]
#[pyo3(signature = (scenario = None, hs = None, tolerance = 0.05, threads = None, base_dir = None))]
fn saturation_onset<'py>(
    py: Python<'py>,
    scenario: Option<&Scenario>,
    hs: Option<Vec<f64>>,
    tolerance: f64,
    threads: Option<usize>,
    base_dir: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let base = with_base(scenario_of(scenario), base_dir);
    let hs = match hs {
        Some(v) => values("hs", Some(v))?,
        None => (1..=10).map(|i| 0.5 * f64::from(i)).collect(),
    };
    if !(tolerance > 0.0 && tolerance.is_finite()) {
        return Err(crate::TacError::new_err(format!(
            "tolerance = {tolerance} m must be > 0"
        )));
    }
    if hs.windows(2).any(|w| w[1] <= w[0]) {
        return Err(crate::TacError::new_err("hs must be strictly increasing"));
    }
    let pool = worker_pool(threads)?;
    let stop = AtomicBool::new(false);
    let o = interruptible(py, &stop, || {
        pool.install(|| onset(&base, &hs, tolerance, &|_, _| {}, &stop))
    })?
    .map_err(err)?;
    let d = PyDict::new(py);
    d.set_item("bracket", o.bracket)?;
    let runs: PyResult<Vec<_>> = o.runs.iter().map(|m| metrics_dict(py, m)).collect();
    d.set_item("runs", runs?)?;
    Ok(d)
}

/// A scenario resolved once (files read, controller prepared), stepped tick by tick:
/// `step()` returns one tick's values as a dict (None at the end), `finish()` the metrics and
/// series of the ticks stepped so far.
#[pyclass(module = "tac._tac", name = "Simulation")]
pub struct Simulation {
    scenario: Core,
    sim: CoreSimulation,
    metrics: MetricsRecorder,
    series: SeriesRecorder,
}

fn tick_dict<'py>(py: Python<'py>, k: &Tick) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("k", k.k)?;
    for c in &SERIES {
        let arr = |v: &[f64]| Array1::from(v.to_vec()).into_pyarray(py).into_any();
        let v = match (c.value)(k) {
            Value::Scalar(x) => x.into_pyobject(py)?.into_any(),
            Value::Vec3(x) => arr(&x),
            Value::Vec6(x) => arr(&x),
            Value::Mode(m) => m.as_str().into_pyobject(py)?.into_any(),
            Value::Bits(b) => b.into_pyobject(py)?.into_any(),
            Value::Flag(f) => f.into_pyobject(py)?.to_owned().into_any(),
        };
        d.set_item(c.name, v)?;
    }
    Ok(d)
}

#[pymethods]
impl Simulation {
    /// Resolves `scenario` (default the paper's); relative file paths start from `base_dir`
    /// if given, else from the scenario file's folder.
    #[new]
    #[pyo3(signature = (scenario = None, base_dir = None))]
    fn new(
        py: Python<'_>,
        scenario: Option<&Scenario>,
        base_dir: Option<PathBuf>,
    ) -> PyResult<Self> {
        let sc = with_base(scenario_of(scenario), base_dir);
        steepness_warning(py, &sc)?;
        sc.check_series_budget().map_err(err)?;
        let sim = sc.resolve().map_err(err)?;
        Ok(Self {
            metrics: sim.metrics_recorder(),
            series: sim.series_recorder(),
            sim,
            scenario: sc,
        })
    }

    /// Advances one control tick and records it; the tick's values, or None when done.
    fn step<'py>(&mut self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        match self.sim.step().map_err(err)? {
            Some(tick) => {
                self.metrics.record(&tick);
                self.series.record(&tick);
                tick_dict(py, &tick).map(Some)
            }
            None => Ok(None),
        }
    }

    /// (ticks done, ticks in the run).
    #[getter]
    fn progress(&self) -> (u64, u64) {
        self.sim.progress()
    }

    /// Rebuilds a simulation `ticks` ticks into `scenario`: resolved afresh and stepped there
    /// (runs are deterministic, so the state is the pickled one's exactly).
    #[staticmethod]
    fn _from_state(py: Python<'_>, scenario: &Scenario, ticks: u64) -> PyResult<Self> {
        let mut me = Self::new(py, Some(scenario), None)?;
        let stop = AtomicBool::new(false);
        let Self {
            sim,
            metrics,
            series,
            ..
        } = &mut me;
        interruptible(py, &stop, || -> Result<(), tac_sim::SimError> {
            while sim.progress().0 < ticks {
                match sim.step()? {
                    Some(tick) => {
                        metrics.record(&tick);
                        series.record(&tick);
                    }
                    None => break,
                }
            }
            Ok(())
        })?
        .map_err(err)?;
        Ok(me)
    }

    /// Pickles as its scenario and the ticks done; unpickling replays them (deterministic),
    /// so a worker can carry on from the same state.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (Scenario, u64))> {
        let me = slf.borrow();
        Ok((
            slf.get_type().getattr("_from_state")?,
            (
                Scenario {
                    s: me.scenario.clone(),
                },
                me.sim.progress().0,
            ),
        ))
    }

    /// Equal when the scenarios and the ticks done are (the state follows from them) and the
    /// recorded series agree.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| {
            let o = o.borrow();
            o.scenario == self.scenario
                && o.sim.progress() == self.sim.progress()
                && o.series.clone().finish() == self.series.clone().finish()
        })
    }

    /// The metrics and series of the ticks stepped so far.
    fn finish(&self, py: Python<'_>) -> PyResult<SimResult> {
        let metrics = self.metrics.finish();
        rao_warning(py, &metrics)?;
        Ok(SimResult::new(
            metrics,
            self.series.clone().finish(),
            self.scenario.clone(),
        ))
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Scenario>()?;
    m.add_class::<Simulation>()?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(saturation_onset, m)?)
}
