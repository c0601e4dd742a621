//! An operability study: a scenario over a scatter diagram and a set of relative wave
//! headings, judged by criteria. The frequency-domain screen ([`crate::LinearModel`]) judges
//! every cell; per heading and period (a column of the diagram) the cells whose H_s lies within
//! the band of trust around the screen's limiting H_s, and every cell whose criteria the
//! screen cannot predict, are settled by time-domain simulation with several seeds, searched
//! by bisection over the column's H_s bins (the criteria are taken to worsen with H_s).
//!
//! The screen is [`crate::Screen`] (`screen.rs`), the search [`crate::Search`] (`search.rs`),
//! a state machine: [`Study::run`] drives it on this machine's cores, and any other executor
//! (the Python module's Dask client) can drive it the same way and gets the same table for the
//! same seeds.

use crate::criteria::Criterion;
use crate::linear::LinearModel;
use crate::table::{Operability, SeedStats, cell_indices};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use tac_sea::ScatterDiagram;
use tac_sim::{Metrics, Scenario, SimError, simulate_decided, simulate_until};

/// What to study.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// The scenario every cell derives from (its sea's H_s, T_p, direction and its seed are
    /// replaced per cell; its duration after `settle` is the operation's duration).
    pub base: Scenario,
    /// The site's sea states.
    pub scatter: ScatterDiagram,
    /// Wave directions relative to the vessel, degrees (180 head seas, 90 waves travelling
    /// towards starboard, as `Metrics::relative_heading_deg`).
    pub headings_deg: Vec<f64>,
    /// Every one must hold for a cell to be operable.
    pub criteria: Vec<Criterion>,
    /// Seeds of the time-domain runs (each simulated cell runs once per seed).
    pub seeds: Vec<u64>,
    /// Band of trust of the screen, relative in H_s: cells within a factor (1 + band) of the
    /// screen's limiting H_s are simulated.
    pub band: f64,
    /// Run every seed of every simulated cell to its end; false (the default): a run stops
    /// as soon as its cell is certain to fail ([`Study::fails_already`]) and a cell's other
    /// seeds run only if its first did not stop ([`crate::Search::pending`]), which changes
    /// no verdict.
    pub exhaustive: bool,
    /// The control rate of the search's runs, Hz; `None` (the default), or an exhaustive
    /// study: the scenario's own `control.rate_hz`. A run's work is proportional to its rate,
    /// so a study whose verdicts hold at a lower rate runs that much faster: the paper's TAC
    /// and the crane in the loop at 250 Hz instead of 1 kHz give the North Atlantic table of
    /// the 1 kHz study exactly (`docs/src/operability.md`); at 200 Hz the paper's scenario
    /// clips its commands most of the time. Whether the verdicts hold is the scenario's
    /// matter: compare once with the exhaustive study (`scripts/compare-operability.py`). Set
    /// it by [`Study::with_search_rate`], which checks it; the screen keeps the scenario's
    /// rate.
    pub search_rate_hz: Option<f64>,
}

/// One time-domain run the search needs: a cell (index into the study's cells) and a seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Probe {
    /// Cell index: (heading * hs.len() + hs) * period.len() + period.
    pub cell: usize,
    /// Seed.
    pub seed: u64,
}

/// Why a study was refused or could not finish.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// An argument of the study itself.
    #[error("study `{field}`: {message}")]
    Invalid {
        /// `headings_deg`, `criteria`, `seeds`, `band`, `search`.
        field: &'static str,
        /// What is wrong and the bound.
        message: String,
    },
    /// The scenario, a simulation or the screen.
    #[error(transparent)]
    Sim(#[from] SimError),
}

/// [`Study::fails_already`] for `criteria` judged over the means of `seeds` runs.
pub fn fails_already(criteria: &[Criterion], seeds: usize, so_far: &Metrics, done: f64) -> bool {
    let seeds = seeds.max(1) as f64;
    criteria.iter().any(|c| {
        !c.at_least()
            && c.quantity
                .lower_bound(so_far, done)
                .is_some_and(|lb| c.utilisation(lb / seeds) > 1.0)
    })
}

/// [`Study::simulate`] for a probe's scenario `sc` (what a worker of a distributed executor
/// runs): to its end when `exhaustive`, else until [`fails_already`].
pub fn simulate_probe(
    sc: &Scenario,
    criteria: &[Criterion],
    seeds: usize,
    exhaustive: bool,
    stop: &AtomicBool,
) -> Result<Metrics, SimError> {
    if exhaustive {
        return simulate_until(sc, &mut |_| {}, stop).map(|r| r.metrics);
    }
    simulate_decided(sc, &|m, done| fails_already(criteria, seeds, m, done), stop).map(|(m, _)| m)
}

pub(crate) fn invalid(field: &'static str, message: String) -> StudyError {
    StudyError::Invalid { field, message }
}

/// [`Study::with_search_rate`]'s checks.
fn check_search_rate(base: &Scenario, hz: f64) -> Result<(), StudyError> {
    let own = base.control.rate_hz;
    let bad = |message: String| Err(invalid("search_rate_hz", message));
    if !(hz.is_finite() && hz > 0.0 && hz <= own) {
        return bad(format!(
            "{hz} Hz must be above 0 and at most the scenario's control.rate_hz, {own} Hz"
        ));
    }
    let whole = |x: f64| (x - x.round()).abs() <= 1e-9 * x.abs().max(1.0);
    if let Some(mru) = base.sensors.mru_rate_hz
        && !whole(hz / mru)
    {
        return bad(format!(
            "{hz} Hz is not a whole multiple of sensors.mru_rate_hz, {mru} Hz: the search's MRU \
             would sample at another rate"
        ));
    }
    for (field, delay) in [
        ("sensors.delay", base.sensors.delay),
        ("sensors.sway_delay", base.sensors.sway_delay),
    ] {
        if !whole(delay * hz) {
            return bad(format!(
                "{field}, {delay} s, is not a whole number of the search's ticks (1 / {hz} Hz): \
                 its sensor would be late by another delay"
            ));
        }
    }
    let mut at = base.clone();
    at.control.rate_hz = hz;
    at.build()
        .map(|_| ())
        .or_else(|e| bad(format!("the scenario at {hz} Hz: {e}")))
}

impl Study {
    /// A study, checked: headings finite, at least one criterion and one seed, band in
    /// [0, 10], the base scenario valid with a sea to screen.
    pub fn new(
        base: Scenario,
        scatter: ScatterDiagram,
        headings_deg: Vec<f64>,
        criteria: Vec<Criterion>,
        seeds: Vec<u64>,
        band: f64,
    ) -> Result<Self, StudyError> {
        if headings_deg.is_empty() || headings_deg.iter().any(|h| !h.is_finite()) {
            return Err(invalid(
                "headings_deg",
                "give at least one finite relative heading".into(),
            ));
        }
        if criteria.is_empty() {
            return Err(invalid("criteria", "give at least one criterion".into()));
        }
        if seeds.is_empty() {
            return Err(invalid("seeds", "give at least one seed".into()));
        }
        if !(0.0..=10.0).contains(&band) {
            return Err(invalid("band", format!("{band} must be in 0 .. 10")));
        }
        if !base.sea.parametric() {
            return Err(invalid(
                "scenario",
                format!(
                    "sea.spectrum = \"{}\": a study sets H_s and T_p per cell, which needs \
                     jonswap, pierson-moskowitz or torsethaugen",
                    base.sea.spectrum.as_str()
                ),
            ));
        }
        LinearModel::new(&base)?;
        Ok(Self {
            base,
            scatter,
            headings_deg,
            criteria,
            seeds,
            band,
            exhaustive: false,
            search_rate_hz: None,
        })
    }

    /// The study with its search's runs at `rate_hz` (`None`: the scenario's rate), checked:
    /// positive and at most the scenario's `control.rate_hz`, the MRU's samples
    /// (`sensors.mru_rate_hz`) and the sensors' delays (`sensors.delay`, `sensors.sway_delay`)
    /// on whole ticks of it, as they are of the scenario's rate (else the search would sample
    /// or delay differently), and the scenario valid at that rate.
    pub fn with_search_rate(self, rate_hz: Option<f64>) -> Result<Self, StudyError> {
        if let Some(hz) = rate_hz {
            check_search_rate(&self.base, hz)?;
        }
        Ok(Self {
            search_rate_hz: rate_hz,
            ..self
        })
    }

    /// The control rate the search's runs use, Hz.
    pub fn search_rate(&self) -> f64 {
        match self.search_rate_hz {
            Some(hz) if !self.exhaustive => hz,
            _ => self.base.control.rate_hz,
        }
    }

    /// Number of cells: headings x H_s bins x periods.
    pub fn cells(&self) -> usize {
        self.headings_deg.len() * self.scatter.hs.len() * self.scatter.period.len()
    }

    /// (heading, hs, period) indices of a cell.
    pub fn cell_indices(&self, cell: usize) -> (usize, usize, usize) {
        cell_indices(cell, self.scatter.hs.len(), self.scatter.period.len())
    }

    pub(crate) fn cell_index(&self, k: usize, i: usize, j: usize) -> usize {
        (k * self.scatter.hs.len() + i) * self.scatter.period.len() + j
    }

    /// The scenario of a cell and seed: the base with the cell's sea, direction and the seed,
    /// no time series, at the search's control rate ([`Study::search_rate`]).
    pub fn scenario(&self, probe: Probe) -> Scenario {
        let (k, i, j) = self.cell_indices(probe.cell);
        let mut s = self.base.clone();
        s.sea.hs = self.scatter.hs[i];
        s.sea.tp = self.scatter.tp(i, j, self.conversion_gamma());
        s.sea.heading_deg =
            (s.vessel.heading_deg + self.headings_deg[k] + 360.0).rem_euclid(720.0) - 360.0;
        s.seed = probe.seed;
        s.output.series_hz = 0.0;
        s.control.rate_hz = self.search_rate();
        s
    }

    /// The peak factor that turns a T_z table into T_p: 1 for Pierson-Moskowitz, the
    /// scenario's JONSWAP gamma, or `None` (the DNV rule per cell; also for Torsethaugen,
    /// whose wind-sea peak that rule approximates).
    pub(crate) fn conversion_gamma(&self) -> Option<f64> {
        match self.base.sea.spectrum {
            tac_sim::SpectrumKind::PiersonMoskowitz => Some(1.0),
            tac_sim::SpectrumKind::Jonswap => self.base.sea.gamma,
            _ => None,
        }
    }

    /// Whether a run's metrics so far (`done`: the share of its evaluated time) make its cell
    /// fail whatever the rest of it and the other seeds do: some criterion's lower bound
    /// ([`crate::Quantity::lower_bound`]) over the seeds' mean, counting this seed alone (the
    /// others' figures are at least 0), is over its limit. `exit_probability <= 0.05` with
    /// three seeds fails at the first saturated tick of any of them.
    pub fn fails_already(&self, so_far: &Metrics, done: f64) -> bool {
        fails_already(&self.criteria, self.seeds.len(), so_far, done)
    }

    /// One probe's run: to its end when [`Study::exhaustive`], else until its cell is certain
    /// to fail. The metrics cover the ticks run (`evaluated` short of the operation's duration
    /// when it stopped early).
    pub fn simulate(&self, probe: Probe, stop: &AtomicBool) -> Result<Metrics, SimError> {
        simulate_probe(
            &self.scenario(probe),
            &self.criteria,
            self.seeds.len(),
            self.exhaustive,
            stop,
        )
    }

    /// Whether a run stopped before the operation's end (decided by
    /// [`Study::fails_already`]): more than half a tick of the search's rate short of it.
    pub fn stopped_early(&self, m: &Metrics) -> bool {
        let full = self.base.duration - self.base.settle;
        m.evaluated < full - 0.5 / self.search_rate()
    }

    /// Whether a simulated cell meets every criterion (seed means); a cell with a run stopped
    /// early does not (it stopped because it could not).
    pub(crate) fn passes(&self, runs: &[Metrics]) -> bool {
        if runs.iter().any(|m| self.stopped_early(m)) {
            return false;
        }
        self.criteria.iter().all(|c| {
            let mean = SeedStats::of(runs.iter().map(|m| c.quantity.of_run(m))).mean;
            c.utilisation(mean) <= 1.0
        })
    }

    /// Screens, then simulates what the search needs, round by round, on the current rayon
    /// pool. `stop` ends the runs soon after it is set ([`SimError::Stopped`] inside
    /// [`StudyError::Sim`]); `done` is called with (runs finished, runs in this round) after
    /// each run.
    pub fn run(
        &self,
        done: &(dyn Fn(usize, usize) + Sync),
        stop: &AtomicBool,
    ) -> Result<Operability, StudyError> {
        let screen = self.screen()?;
        let mut search = self.search(&screen);
        loop {
            let probes = search.pending(self);
            if probes.is_empty() {
                break;
            }
            let finished = AtomicUsize::new(0);
            let metrics = probes
                .par_iter()
                .map(|&p| {
                    let m = self.simulate(p, stop);
                    done(finished.fetch_add(1, Ordering::Relaxed) + 1, probes.len());
                    m
                })
                .collect::<Result<Vec<_>, _>>()?;
            search.record(self, &probes, metrics);
        }
        search.finish(self, &screen)
    }
}
