//! The result of a study: per cell the verdict, where it came from and the figures behind it;
//! per heading and period the limiting H_s; per heading the time operable, weighted by the
//! scatter diagram's probabilities. Written as long CSV tables and JSON.

use crate::criteria::Criterion;
use crate::screen::Screen;
use crate::study::Study;
use serde::Serialize;
use std::fmt::Write as _;
use tac_sim::Metrics;

/// (heading, hs, period) indices of cell `cell` among `nh` H_s bins and `np` periods: cells
/// run `(heading * nh + hs) * np + period`.
pub(crate) fn cell_indices(cell: usize, nh: usize, np: usize) -> (usize, usize, usize) {
    (cell / (nh * np), (cell / np) % nh, cell % np)
}

/// How a cell's verdict was reached.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Source {
    /// The frequency-domain screen, clear of its band of trust.
    Screen,
    /// Time-domain simulation with every seed.
    Simulated,
    /// Between simulated cells of its column (the criteria worsen with H_s).
    Inferred,
}

impl Source {
    /// The name in tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Screen => "screen",
            Self::Simulated => "simulated",
            Self::Inferred => "inferred",
        }
    }
}

/// A figure over the seeds of a simulated cell.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeedStats {
    /// Mean over the seeds (what the criterion judges).
    pub mean: f64,
    /// Smallest.
    pub min: f64,
    /// Largest.
    pub max: f64,
}

impl SeedStats {
    /// Of the values (at least one).
    pub fn of(values: impl Iterator<Item = f64>) -> Self {
        let (mut n, mut sum, mut min, mut max) = (0usize, 0.0, f64::INFINITY, f64::NEG_INFINITY);
        for v in values {
            n += 1;
            sum += v;
            min = min.min(v);
            max = max.max(v);
        }
        Self {
            mean: sum / n.max(1) as f64,
            min,
            max,
        }
    }
}

/// One cell's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CellResult {
    /// Whether every criterion holds.
    pub operable: bool,
    /// How that was decided.
    pub source: Source,
    /// Index of the criterion nearest (or furthest over) its limit, by the best figure at
    /// hand (simulated, else screened).
    pub governing: Option<usize>,
    /// The screen's RMS of the uncompensated error e_s (eq. 61), m: what the TAC has to take
    /// out.
    pub screen_e_s_rms: f64,
    /// The screen's figure per criterion (`None`: not predicted).
    pub screen: Vec<Option<f64>>,
    /// The simulations' figures per criterion, where the cell was run.
    pub simulated: Option<Vec<SeedStats>>,
    /// Whether a run of the cell stopped once the cell was certain to fail (its figures
    /// then cover the ticks run; `Study::exhaustive` runs every one to its end).
    pub stopped_early: bool,
    /// How many of the study's seeds were run (0: not simulated; fewer than the seeds when
    /// the first stopped early and failed the cell, so the others were not needed).
    pub seeds_run: usize,
}

/// The operability of a scenario at a site.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Operability {
    /// The base scenario's name.
    pub scenario: String,
    /// The base scenario in full, as TOML (what re-runs the study).
    pub scenario_toml: String,
    /// The scatter diagram's source.
    pub site: String,
    /// `tp_s` or `tz_s`: what `period` is.
    pub period_kind: &'static str,
    /// Relative wave headings, degrees.
    pub headings_deg: Vec<f64>,
    /// H_s bins, m.
    pub hs: Vec<f64>,
    /// Period bins, s.
    pub period: Vec<f64>,
    /// The criteria.
    pub criteria: Vec<Criterion>,
    /// The unit of each criterion's quantity (`m`, `degree`, `1`).
    pub units: Vec<&'static str>,
    /// Seeds of the simulations.
    pub seeds: Vec<u64>,
    /// Band of trust of the screen.
    pub band: f64,
    /// Operation duration judged (duration - settle), s.
    pub duration: f64,
    /// Peak period per cell, s (index as `cells`).
    pub tp: Vec<f64>,
    /// Probability of each (hs, period) bin, summing to 1: `i * period.len() + j`.
    pub probability: Vec<f64>,
    /// Per cell: `(heading * hs.len() + hs) * period.len() + period`.
    pub cells: Vec<CellResult>,
    /// Per heading and period (`heading * period.len() + period`): the largest operable H_s
    /// bin (`None`: not even the first).
    pub limit_hs: Vec<Option<f64>>,
    /// The same from the screen alone, interpolated between bins and clipped to the last
    /// (`None`: none of the criteria is predicted by the screen).
    pub screen_limit_hs: Vec<Option<f64>>,
    /// Whether the screen's limit lies beyond the last H_s bin (its value is then the last
    /// bin, a lower bound: the diagram does not reach the limit).
    pub screen_limit_beyond: Vec<bool>,
    /// Per heading: where the screen's RAO queries went beyond the table's data, and the
    /// policy that applied (`vessel.rao_extrapolation`).
    pub rao_notices: Vec<Option<tac_sea::RaoNotice>>,
    /// Per heading: percentage of time operable (probability-weighted).
    pub percent_operable: Vec<f64>,
    /// Time-domain runs made.
    pub runs: usize,
    /// Of them, the runs stopped once their cell was certain to fail.
    pub runs_stopped_early: usize,
    /// Simulated time of all the runs (settling included), s.
    pub simulated_seconds: f64,
    /// Control rate of the runs, Hz (`Study::search_rate`: the scenario's unless the study
    /// set a lower one).
    pub search_rate_hz: f64,
    /// Wall-clock time of the screen, s.
    pub screen_seconds: f64,
}

impl Operability {
    /// Assembles the table (the search's output).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        study: &Study,
        screen: &Screen,
        probability: Vec<f64>,
        cells: Vec<CellResult>,
        limit_hs: Vec<Option<f64>>,
        screen_limit_hs: &[Option<f64>],
        runs: &[&Metrics],
    ) -> Self {
        let last = study.scatter.hs[study.scatter.hs.len() - 1];
        let screen_limit_beyond = screen_limit_hs
            .iter()
            .map(|l| l.is_some_and(|l| l > last))
            .collect();
        let screen_limit_hs = screen_limit_hs
            .iter()
            .map(|l| l.map(|l| l.min(last)))
            .collect();
        let per_heading = probability.len();
        let percent_operable = cells
            .chunks(per_heading)
            .map(|c| {
                100.0
                    * c.iter()
                        .zip(&probability)
                        .filter(|(c, _)| c.operable)
                        .map(|(_, p)| p)
                        .sum::<f64>()
            })
            .collect();
        Self {
            scenario: study.base.name.clone(),
            scenario_toml: study.base.to_toml(),
            site: study.scatter.source.clone(),
            period_kind: study.scatter.kind.column(),
            headings_deg: study.headings_deg.clone(),
            hs: study.scatter.hs.clone(),
            period: study.scatter.period.clone(),
            criteria: study.criteria.clone(),
            units: study.criteria.iter().map(|c| c.quantity.unit()).collect(),
            seeds: study.seeds.clone(),
            band: study.band,
            search_rate_hz: study.search_rate(),
            duration: study.base.duration - study.base.settle,
            tp: screen.tp.clone(),
            probability,
            cells,
            limit_hs,
            screen_limit_hs,
            screen_limit_beyond,
            rao_notices: screen.rao_notices.clone(),
            percent_operable,
            runs: runs.len(),
            runs_stopped_early: runs.iter().filter(|m| study.stopped_early(m)).count(),
            simulated_seconds: runs.iter().map(|m| m.evaluated + study.base.settle).sum(),
            screen_seconds: screen.seconds,
        }
    }

    /// (heading, hs, period) indices of a cell.
    pub fn indices(&self, cell: usize) -> (usize, usize, usize) {
        cell_indices(cell, self.hs.len(), self.period.len())
    }

    /// Every cell as a row: heading, H_s, period, the spectrum's T_p, probability, verdict, source, governing
    /// criterion, then per criterion its screened figure and the simulations' mean, min, max
    /// (empty where not available).
    pub fn cells_csv(&self) -> String {
        let mut out = format!(
            "heading_deg,hs_m,{},spectrum_tp_s,probability,operable,source,governing,\
             stopped_early,seeds_run,e_s_rms_screen",
            self.period_kind
        );
        for c in &self.criteria {
            let n = c.quantity.name();
            write!(out, ",{n}_screen,{n}_mean,{n}_min,{n}_max").ok();
        }
        out.push('\n');
        let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.6e}"));
        for (c, r) in self.cells.iter().enumerate() {
            let (k, i, j) = self.indices(c);
            write!(
                out,
                "{},{},{},{:.3},{:.6e},{},{},{},{},{},{:.6e}",
                self.headings_deg[k],
                self.hs[i],
                self.period[j],
                self.tp[c],
                self.probability[i * self.period.len() + j],
                r.operable,
                r.source.name(),
                r.governing.map_or("", |g| self.criteria[g].quantity.name()),
                r.stopped_early,
                r.seeds_run,
                r.screen_e_s_rms
            )
            .ok();
            for (n, s) in r.screen.iter().enumerate() {
                let sim = r.simulated.as_ref().map(|v| v[n]);
                write!(
                    out,
                    ",{},{},{},{}",
                    opt(*s),
                    opt(sim.map(|x| x.mean)),
                    opt(sim.map(|x| x.min)),
                    opt(sim.map(|x| x.max))
                )
                .ok();
            }
            out.push('\n');
        }
        out
    }

    /// The limiting H_s per heading and period (simulated where the search ran, and the
    /// screen's own estimate).
    pub fn limits_csv(&self) -> String {
        let mut out = format!(
            "heading_deg,{},limit_hs_m,screen_limit_hs_m,screen_limit_beyond\n",
            self.period_kind
        );
        let np = self.period.len();
        for (col, (l, s)) in self.limit_hs.iter().zip(&self.screen_limit_hs).enumerate() {
            writeln!(
                out,
                "{},{},{},{},{}",
                self.headings_deg[col / np],
                self.period[col % np],
                l.map_or(String::new(), |h| h.to_string()),
                s.map_or(String::new(), |h| format!("{h:.3}")),
                self.screen_limit_beyond[col]
            )
            .ok();
        }
        out
    }

    /// A short text report: the criteria, the percentage operable per heading, runs made.
    pub fn summary(&self) -> String {
        let crit: Vec<String> = self.criteria.iter().map(ToString::to_string).collect();
        let mut out = format!(
            "operability of `{}` at {}\n  criteria: {} over {} s; seeds {:?}\n",
            self.scenario,
            self.site,
            crit.join(", "),
            self.duration,
            self.seeds
        );
        for (h, p) in self.headings_deg.iter().zip(&self.percent_operable) {
            writeln!(
                out,
                "  heading {h:>5.1} deg: {p:5.1} % of the time operable"
            )
            .ok();
        }
        for (h, n) in self.headings_deg.iter().zip(&self.rao_notices) {
            if let Some(n) = n {
                writeln!(out, "  heading {h:>5.1} deg: {n}").ok();
            }
        }
        let simulated = self
            .cells
            .iter()
            .filter(|c| c.source == Source::Simulated)
            .count();
        write!(
            out,
            "  {} cells: screened in {:.3} s; {simulated} simulated ({} runs at {} Hz, {:.0} s \
             simulated, {} runs stopped once their cell was certain to fail)",
            self.cells.len(),
            self.screen_seconds,
            self.runs,
            self.search_rate_hz,
            self.simulated_seconds,
            self.runs_stopped_early
        )
        .ok();
        out
    }
}
