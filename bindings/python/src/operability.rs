//! Operability studies: `tac.ScatterDiagram`, `tac.OperabilityStudy` (the screen and the
//! time-domain search as a state machine any executor can drive) and
//! `tac.simulate_metrics_json` (one run's metrics, for workers of a distributed executor).

use crate::sim::Scenario;
use crate::{err, interruptible};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use pyo3::prelude::*;
use std::sync::atomic::AtomicBool;
use tac_operability::{Criterion, Probe, Screen, Search, Study, simulate_probe};
use tac_sea::{DnvJointModel, PeriodKind, ScatterDiagram as Core};
use tac_sim::{Metrics, simulate_until};

/// How often each sea state (H_s bin centre, period bin centre) occurs at a site; `kind` is
/// `"tp"` (peak periods) or `"tz"` (zero-crossing periods, converted to T_p for the spectrum
/// by DNV-RP-C205's JONSWAP relation). `occurrence` has shape (len(hs), len(period)), any
/// scale; it is normalised to probabilities where needed.
#[pyclass(module = "tac._tac", name = "ScatterDiagram", frozen)]
#[derive(Clone)]
pub struct ScatterDiagram {
    pub(crate) d: Core,
}

fn kind_of(kind: &str) -> PyResult<PeriodKind> {
    match kind {
        "tp" => Ok(PeriodKind::Peak),
        "tz" => Ok(PeriodKind::ZeroCrossing),
        _ => Err(err(format!("kind `{kind}`: give \"tp\" or \"tz\""))),
    }
}

fn kind_name(kind: PeriodKind) -> &'static str {
    match kind {
        PeriodKind::Peak => "tp",
        PeriodKind::ZeroCrossing => "tz",
    }
}

impl ScatterDiagram {
    /// The diagram of checked arrays.
    fn build(
        hs: Vec<f64>,
        period: Vec<f64>,
        occurrence: Vec<Vec<f64>>,
        kind: &str,
        source: &str,
    ) -> PyResult<Self> {
        if occurrence.len() != hs.len() || occurrence.iter().any(|r| r.len() != period.len()) {
            return Err(err(format!(
                "occurrence must have shape ({}, {}) = (len(hs), len(period))",
                hs.len(),
                period.len()
            )));
        }
        let flat = occurrence.into_iter().flatten().collect();
        Core::new(source, hs, period, kind_of(kind)?, flat)
            .map(|d| Self { d })
            .map_err(err)
    }
}

#[pymethods]
impl ScatterDiagram {
    /// `hs` (m) and `period_s` bin centres, `occurrence` of shape (len(hs), len(period_s)),
    /// `kind` `"tp"` or `"tz"`. `period` is the former name of `period_s` (deprecated).
    #[new]
    #[pyo3(signature = (hs, period_s = None, occurrence = None, kind = "tp", source = "user",
                        *, period = None))]
    fn new(
        py: Python<'_>,
        hs: Vec<f64>,
        period_s: Option<Vec<f64>>,
        occurrence: Option<Vec<Vec<f64>>>,
        kind: &str,
        source: &str,
        period: Option<Vec<f64>>,
    ) -> PyResult<Self> {
        let period = crate::renamed(
            py,
            "ScatterDiagram",
            ("period_s", period_s),
            ("period", period),
        )?;
        let occurrence = occurrence.ok_or_else(|| {
            pyo3::exceptions::PyTypeError::new_err(
                "ScatterDiagram: missing the argument occurrence",
            )
        })?;
        Self::build(hs, period, occurrence, kind, source)
    }
    /// Reads the long CSV layout: header `hs_m,tp_s,occurrence` or `hs_m,tz_s,occurrence`.
    #[staticmethod]
    fn from_csv(path: std::path::PathBuf) -> PyResult<Self> {
        let name = path.display().to_string();
        let text = crate::read_text(&path)?;
        Core::from_csv(&name, &text)
            .map(|d| Self { d })
            .map_err(err)
    }

    /// The DNV-RP-C205 joint model of the North Atlantic (Weibull H_s, log-normal T_z given
    /// H_s) on bins centred at `hs` (m) and `tz_s`; default 1 m x 1 s bins (H_s 0.5-16.5 m,
    /// T_z 3.5-18.5 s).
    #[staticmethod]
    #[pyo3(signature = (hs = None, tz_s = None))]
    fn dnv_north_atlantic(hs: Option<Vec<f64>>, tz_s: Option<Vec<f64>>) -> PyResult<Self> {
        let tz = tz_s;
        let (default_hs, default_tz) = DnvJointModel::north_atlantic_bins();
        let (hs, tz) = (hs.unwrap_or(default_hs), tz.unwrap_or(default_tz));
        DnvJointModel::north_atlantic()
            .diagram(hs, tz)
            .map(|d| Self { d })
            .map_err(err)
    }

    /// H_s bin centres, m.
    #[getter]
    fn hs(&self) -> Vec<f64> {
        self.d.hs.clone()
    }

    /// Period bin centres, s.
    #[getter]
    fn period(&self) -> Vec<f64> {
        self.d.period.clone()
    }

    /// `"tp"` or `"tz"`.
    #[getter]
    fn kind(&self) -> &'static str {
        kind_name(self.d.kind)
    }

    /// Where the table comes from.
    #[getter]
    fn source(&self) -> String {
        self.d.source.clone()
    }

    /// Occurrences, shape (len(hs), len(period)).
    #[getter]
    fn occurrence<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let shape = (self.d.hs.len(), self.d.period.len());
        Ok(Array2::from_shape_vec(shape, self.d.occurrence.clone())
            .map_err(err)?
            .into_pyarray(py))
    }

    /// The long CSV layout.
    fn to_csv(&self) -> String {
        self.d.to_csv()
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        (Vec<f64>, Vec<f64>, Vec<Vec<f64>>, &'static str, String),
    )> {
        // Positional: (hs, period_s, occurrence, kind, source).
        let d = &slf.get().d;
        let rows = d.occurrence.chunks(d.period.len()).map(<[f64]>::to_vec);
        Ok((
            slf.get_type().into_any(),
            (
                d.hs.clone(),
                d.period.clone(),
                rows.collect(),
                kind_name(d.kind),
                d.source.clone(),
            ),
        ))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| o.get().d == self.d)
    }

    fn __repr__(&self) -> String {
        format!(
            "ScatterDiagram({} hs x {} {} bins, source={:?})",
            self.d.hs.len(),
            self.d.period.len(),
            kind_name(self.d.kind),
            self.d.source
        )
    }
}

/// An operability study: `scenario` over `scatter` at relative wave `headings_deg` (180 head
/// seas), judged by `criteria` (`"quantity<=limit"` strings), simulated with `seeds` where the
/// screen is within its band of trust (`band`, relative in H_s) of a limit.
///
/// `run()` does everything on this machine's cores. A distributed executor drives it instead:
/// `screen()`, then while `pending()` is not empty, run `probe_scenario(cell, seed)` for each
/// pending probe anywhere (`simulate_metrics_json`), `record()` the results, and finally
/// `result_json()`: the same table as `run()` for the same seeds.
#[pyclass(module = "tac._tac", name = "OperabilityStudy")]
pub struct OperabilityStudy {
    study: Study,
    state: Option<(Screen, Search)>,
    /// What was recorded since the screen, for pickling by replay.
    records: Vec<Record>,
}

/// One `record` call: the probes (cell, seed) and their metrics as JSON.
type Record = (Vec<(usize, u64)>, Vec<String>);

fn criteria_of(texts: &[String]) -> PyResult<Vec<Criterion>> {
    texts
        .iter()
        .map(|t| Criterion::parse(t).map_err(err))
        .collect()
}

#[pymethods]
impl OperabilityStudy {
    /// `exhaustive`: run every simulation to its end (by default a run stops once its cell is
    /// certain to fail: no verdict changes) at the scenario's rate; `search_rate_hz`: the
    /// control rate of the search's runs (None: the scenario's; `Study::with_search_rate`).
    #[new]
    #[pyo3(signature = (scenario, scatter, headings_deg, criteria, seeds, band = 0.25,
                        exhaustive = false, search_rate_hz = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        scenario: &Scenario,
        scatter: &ScatterDiagram,
        headings_deg: Vec<f64>,
        criteria: Vec<String>,
        seeds: Vec<u64>,
        band: f64,
        exhaustive: bool,
        search_rate_hz: Option<f64>,
    ) -> PyResult<Self> {
        let study = Study {
            exhaustive,
            ..Study::new(
                scenario.s.clone(),
                scatter.d.clone(),
                headings_deg,
                criteria_of(&criteria)?,
                seeds,
                band,
            )
            .and_then(|s| s.with_search_rate(search_rate_hz))
            .map_err(err)?
        };
        Ok(Self {
            study,
            state: None,
            records: Vec::new(),
        })
    }

    /// Rebuilds a study from its arguments and replays its screen and records (the screen is
    /// deterministic): the pickle's state.
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn _from_state(
        py: Python<'_>,
        scenario: &Scenario,
        scatter: &ScatterDiagram,
        headings_deg: Vec<f64>,
        criteria: Vec<String>,
        seeds: Vec<u64>,
        band: f64,
        exhaustive: bool,
        search_rate_hz: Option<f64>,
        screened: bool,
        records: Vec<Record>,
    ) -> PyResult<Self> {
        let mut me = Self::new(
            scenario,
            scatter,
            headings_deg,
            criteria,
            seeds,
            band,
            exhaustive,
            search_rate_hz,
        )?;
        if screened {
            me.screen(py)?;
        }
        for (probes, metrics) in records {
            me.record(probes, metrics)?;
        }
        Ok(me)
    }

    /// Pickles as its arguments and what it recorded (a client can hand a study half done to
    /// another process).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        (
            Scenario,
            ScatterDiagram,
            Vec<f64>,
            Vec<String>,
            Vec<u64>,
            f64,
            bool,
            Option<f64>,
            bool,
            Vec<Record>,
        ),
    )> {
        let me = slf.borrow();
        let st = &me.study;
        Ok((
            slf.get_type().getattr("_from_state")?,
            (
                Scenario { s: st.base.clone() },
                ScatterDiagram {
                    d: st.scatter.clone(),
                },
                st.headings_deg.clone(),
                st.criteria.iter().map(ToString::to_string).collect(),
                st.seeds.clone(),
                st.band,
                st.exhaustive,
                st.search_rate_hz,
                me.state.is_some(),
                me.records.clone(),
            ),
        ))
    }

    /// Equal when made from the same arguments and fed the same records.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| {
            let o = o.borrow();
            o.study == self.study
                && o.state.is_some() == self.state.is_some()
                && o.records == self.records
        })
    }

    /// The one line tac-sea's `RaoNotice` prints, from its JSON (as the results carry it).
    #[staticmethod]
    fn _notice_text(notice_json: &str) -> PyResult<String> {
        serde_json::from_str::<tac_sea::RaoNotice>(notice_json)
            .map(|n| n.to_string())
            .map_err(err)
    }

    /// Number of cells (headings x H_s bins x periods).
    #[getter]
    fn cells(&self) -> usize {
        self.study.cells()
    }

    /// The frequency-domain screen of every cell (without the GIL); starts the search.
    fn screen(&mut self, py: Python<'_>) -> PyResult<()> {
        let study = &self.study;
        let screen = py.detach(|| study.screen()).map_err(err)?;
        let search = study.search(&screen);
        self.state = Some((screen, search));
        self.records.clear();
        Ok(())
    }

    /// The runs the search needs next, as (cell, seed) pairs; empty when it is done.
    fn pending(&self) -> PyResult<Vec<(usize, u64)>> {
        let (_, search) = self.started()?;
        Ok(search
            .pending(&self.study)
            .into_iter()
            .map(|p| (p.cell, p.seed))
            .collect())
    }

    /// What a worker runs for a probe: `simulate_probe_json(*study.probe_args(cell, seed))`
    /// (the probe's scenario, the criteria, the number of seeds, exhaustive).
    fn probe_args(&self, cell: usize, seed: u64) -> PyResult<(Scenario, Vec<String>, usize, bool)> {
        let scenario = self.probe_scenario(cell, seed)?;
        let criteria = self
            .study
            .criteria
            .iter()
            .map(ToString::to_string)
            .collect();
        Ok((
            scenario,
            criteria,
            self.study.seeds.len(),
            self.study.exhaustive,
        ))
    }

    /// The scenario of a cell and seed.
    fn probe_scenario(&self, cell: usize, seed: u64) -> PyResult<Scenario> {
        if cell >= self.study.cells() {
            return Err(err(format!(
                "cell {cell}: the study has {} cells",
                self.study.cells()
            )));
        }
        Ok(Scenario {
            s: self.study.scenario(Probe { cell, seed }),
        })
    }

    /// Takes back the metrics (JSON, as `simulate_metrics_json` returns) of the probes
    /// (same order).
    fn record(&mut self, probes: Vec<(usize, u64)>, metrics_json: Vec<String>) -> PyResult<()> {
        if probes.len() != metrics_json.len() {
            return Err(err(format!(
                "{} probes but {} results",
                probes.len(),
                metrics_json.len()
            )));
        }
        let metrics = metrics_json
            .iter()
            .map(|t| serde_json::from_str::<Metrics>(t).map_err(err))
            .collect::<PyResult<Vec<_>>>()?;
        let kept = (probes.clone(), metrics_json.clone());
        let probes: Vec<Probe> = probes
            .into_iter()
            .map(|(cell, seed)| Probe { cell, seed })
            .collect();
        let study = &self.study;
        let (_, search) = self
            .state
            .as_mut()
            .ok_or_else(|| err("call screen() first"))?;
        search.record(study, &probes, metrics);
        self.records.push(kept);
        Ok(())
    }

    /// The table as JSON, once the search is done.
    fn result_json(&self) -> PyResult<String> {
        let (screen, search) = self.started()?;
        let op = search.finish(&self.study, screen).map_err(err)?;
        serde_json::to_string(&op).map_err(err)
    }

    /// Screens and simulates on `threads` cores (None: all) without the GIL; returns the
    /// table as JSON. Ctrl-C stops it.
    #[pyo3(signature = (threads = None))]
    fn run_json(&self, py: Python<'_>, threads: Option<usize>) -> PyResult<String> {
        let pool = crate::sim::worker_pool(threads)?;
        let stop = AtomicBool::new(false);
        let study = &self.study;
        let op = interruptible(py, &stop, || pool.install(|| study.run(&|_, _| {}, &stop)))?
            .map_err(err)?;
        serde_json::to_string(&op).map_err(err)
    }
}

impl OperabilityStudy {
    fn started(&self) -> PyResult<&(Screen, Search)> {
        self.state
            .as_ref()
            .ok_or_else(|| err("call screen() first"))
    }
}

/// Runs `scenario` and returns its metrics as JSON (exact floats), without the GIL: the unit
/// of work a distributed executor's workers do for `OperabilityStudy`.
#[pyfunction]
fn simulate_metrics_json(py: Python<'_>, scenario: &Scenario) -> PyResult<String> {
    let s = scenario.s.clone();
    let stop = AtomicBool::new(false);
    let m = interruptible(py, &stop, || simulate_until(&s, &mut |_| {}, &stop))?
        .map_err(err)?
        .metrics;
    serde_json::to_string(&m).map_err(err)
}

/// One probe's run as a study makes it (`OperabilityStudy.probe_args`): to its end when
/// `exhaustive`, else until its cell is certain to fail; its metrics as JSON, without the GIL.
#[pyfunction]
#[pyo3(signature = (scenario, criteria, seeds, exhaustive = false))]
fn simulate_probe_json(
    py: Python<'_>,
    scenario: &Scenario,
    criteria: Vec<String>,
    seeds: usize,
    exhaustive: bool,
) -> PyResult<String> {
    let (s, criteria) = (scenario.s.clone(), criteria_of(&criteria)?);
    let stop = AtomicBool::new(false);
    let m = interruptible(py, &stop, || {
        simulate_probe(&s, &criteria, seeds, exhaustive, &stop)
    })?
    .map_err(err)?;
    serde_json::to_string(&m).map_err(err)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate_probe_json, m)?)?;
    m.add_class::<ScatterDiagram>()?;
    m.add_class::<OperabilityStudy>()?;
    m.add_function(wrap_pyfunction!(simulate_metrics_json, m)?)
}
