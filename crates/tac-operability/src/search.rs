//! The study's time-domain search: per column of the diagram, a bisection over its H_s bins
//! between the bounds the screen leaves, as a state machine any executor drives
//! ([`Search::pending`], [`Search::record`], [`Search::finish`]).

use crate::criteria::Predicted;
use crate::screen::Screen;
use crate::study::{Probe, Study, StudyError, invalid};
use crate::table::{CellResult, Operability, SeedStats, Source};
use std::collections::BTreeMap;
use tac_sim::Metrics;

/// The bisection over each column's H_s bins.
#[derive(Debug, Clone)]
pub struct Search {
    /// Per column (heading * period.len() + period): highest bin known to pass (-1: none)
    /// and lowest known to fail (hs.len(): none).
    bracket: Vec<(isize, isize)>,
    /// Per column, the screen's pass and fail bounds of H_s, m, and its limiting H_s (`None`:
    /// no criterion predicted; infinite: none limits it).
    bounds: Vec<(f64, f64)>,
    screen_limit_hs: Vec<Option<f64>>,
    /// The metrics of every simulated cell, one per seed.
    runs: BTreeMap<usize, Vec<Metrics>>,
}

impl Study {
    /// The search, started from the screen: per column, the bins the screen settles and the
    /// bracket left to simulate.
    pub fn search(&self, screen: &Screen) -> Search {
        let (nh, np) = (self.scatter.hs.len(), self.scatter.period.len());
        let (mut bracket, mut bounds, mut screen_limit_hs) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..self.headings_deg.len() {
            for j in 0..np {
                let (mut pass, mut fail, mut limit) = (f64::INFINITY, f64::INFINITY, None);
                for c in &self.criteria {
                    let lim = self.screen_limit(screen, k, j, c);
                    match c.quantity.predicted(&self.base) {
                        Predicted::Yes => {
                            pass = pass.min(lim / (1.0 + self.band));
                            fail = fail.min(lim * (1.0 + self.band));
                            limit = Some(limit.map_or(lim, |l: f64| l.min(lim)));
                        }
                        Predicted::PassOnly => {
                            pass = pass.min(lim / (1.0 + self.band));
                            limit = Some(limit.map_or(lim, |l: f64| l.min(lim)));
                        }
                        Predicted::No => pass = 0.0,
                    }
                }
                let hs = &self.scatter.hs;
                let lo = hs.iter().filter(|&&h| h <= pass).count() as isize - 1;
                let hi = hs.iter().position(|&h| h >= fail).unwrap_or(nh) as isize;
                bracket.push((lo, hi.max(lo + 1)));
                bounds.push((pass, fail));
                screen_limit_hs.push(limit);
            }
        }
        Search {
            bracket,
            bounds,
            screen_limit_hs,
            runs: BTreeMap::new(),
        }
    }
}

impl Search {
    /// The runs needed next (empty when the search is done): the middle bin of every open
    /// column bracket, in a fixed order, with its seeds not yet run. Unless the study is
    /// exhaustive, a cell's first seed goes alone and the others follow only if it did not
    /// stop early: a stopped run fails its cell whatever the other seeds would do, so they
    /// are not run (the same verdict, fewer runs).
    pub fn pending(&self, study: &Study) -> Vec<Probe> {
        let np = study.scatter.period.len();
        let mut out = Vec::new();
        for (col, &(lo, hi)) in self.bracket.iter().enumerate() {
            if hi - lo > 1 {
                let (k, j) = (col / np, col % np);
                let mid = ((lo + hi) / 2) as usize;
                let cell = study.cell_index(k, mid, j);
                let done = self.runs.get(&cell).map_or(0, Vec::len);
                let next = if done == 0 && !study.exhaustive {
                    &study.seeds[..1]
                } else {
                    &study.seeds[done.min(study.seeds.len())..]
                };
                out.extend(next.iter().map(|&seed| Probe { cell, seed }));
            }
        }
        out
    }

    /// Takes the metrics of `probes` (same order) and narrows their columns' brackets: a
    /// cell is judged once all its seeds are in or one of its runs stopped early.
    pub fn record(&mut self, study: &Study, probes: &[Probe], metrics: Vec<Metrics>) {
        for (p, m) in probes.iter().zip(metrics) {
            self.runs.entry(p.cell).or_default().push(m);
        }
        let np = study.scatter.period.len();
        let mut cells: Vec<usize> = probes.iter().map(|p| p.cell).collect();
        cells.dedup();
        for cell in cells {
            let (k, i, j) = study.cell_indices(cell);
            let Some(runs) = self.runs.get(&cell) else {
                continue;
            };
            let stopped = runs.iter().any(|m| study.stopped_early(m));
            if runs.len() < study.seeds.len() && !stopped {
                continue;
            }
            let b = &mut self.bracket[k * np + j];
            let i = i as isize;
            if i > b.0 && i < b.1 {
                if study.passes(runs) {
                    b.0 = i;
                } else {
                    b.1 = i;
                }
            }
        }
    }

    /// The table: every cell's verdict, where it came from, its governing criterion, and the
    /// figures of the screen and (where run) of the simulations.
    /// Refused while some column is still open ([`Self::pending`] not empty).
    pub fn finish(&self, study: &Study, screen: &Screen) -> Result<Operability, StudyError> {
        let open = self.bracket.iter().filter(|(lo, hi)| hi - lo > 1).count();
        if open > 0 {
            return Err(invalid(
                "search",
                format!("{open} columns are still open: run the pending probes first"),
            ));
        }
        let np = study.scatter.period.len();
        let probability = study.scatter.probabilities();
        let mut cells = Vec::with_capacity(study.cells());
        for c in 0..study.cells() {
            let (k, i, j) = study.cell_indices(c);
            let col = k * np + j;
            let lo = self.bracket[col].0;
            let runs = self.runs.get(&c);
            let screen_values: Vec<Option<f64>> = study
                .criteria
                .iter()
                .map(|cr| cr.quantity.of_prediction(&screen.predictions[c]))
                .collect();
            let simulated: Option<Vec<SeedStats>> = runs.map(|r| {
                study
                    .criteria
                    .iter()
                    .map(|cr| SeedStats::of(r.iter().map(|m| cr.quantity.of_run(m))))
                    .collect()
            });
            let ii = i as isize;
            let operable = ii <= lo;
            let (pass, fail) = self.bounds[col];
            let h = study.scatter.hs[i];
            let source = if runs.is_some() {
                Source::Simulated
            } else if h <= pass || h >= fail {
                Source::Screen
            } else {
                Source::Inferred
            };
            // Governing: the criterion nearest its limit, by the best figure at hand.
            let governing = study
                .criteria
                .iter()
                .enumerate()
                .filter_map(|(n, cr)| {
                    let v = simulated.as_ref().map(|s| s[n].mean).or(screen_values[n])?;
                    Some((n, cr.utilisation(v)))
                })
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(n, _)| n);
            cells.push(CellResult {
                operable,
                source,
                governing,
                stopped_early: runs.is_some_and(|r| r.iter().any(|m| study.stopped_early(m))),
                seeds_run: runs.map_or(0, Vec::len),
                screen_e_s_rms: screen.predictions[c].e_s_rms,
                screen: screen_values,
                simulated,
            });
        }
        let limit_hs = (0..study.headings_deg.len() * np)
            .map(|col| {
                let lo = self.bracket[col].0;
                (lo >= 0).then(|| study.scatter.hs[lo as usize])
            })
            .collect();
        Ok(Operability::new(
            study,
            screen,
            probability,
            cells,
            limit_hs,
            &self.screen_limit_hs,
            &self.runs.values().flatten().collect::<Vec<_>>(),
        ))
    }
}
