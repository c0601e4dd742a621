//! Sweeps: one scenario varied over significant wave heights, peak periods, headings and seeds,
//! run in parallel on the machine's cores (rayon), and the search for the H_s at which the
//! workspace saturates.

use super::scenario::Scenario;
use crate::error::SimError;
use crate::record::Metrics;
use crate::scenario::ScenarioError;
use crate::simulate::simulate_until;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// The values to vary; an empty list keeps the scenario's value.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SweepSpec {
    /// Significant wave heights, m.
    pub hs: Vec<f64>,
    /// Peak periods, s.
    pub tp: Vec<f64>,
    /// Wave directions in {n}, degrees (as `sea.heading_deg`).
    pub heading_deg: Vec<f64>,
    /// Seeds.
    pub seeds: Vec<u64>,
}

impl SweepSpec {
    /// Every combination, as scenarios derived from `base` (time series off). H_s and T_p
    /// lists need a spectrum they set (not Ochi-Hubble's peaks or a table).
    pub fn scenarios(&self, base: &Scenario) -> Result<Vec<Scenario>, ScenarioError> {
        if (!self.hs.is_empty() || !self.tp.is_empty()) && !base.sea.parametric() {
            return Err(ScenarioError::new(
                "sea.spectrum",
                format!(
                    "\"{}\" is not set by hs and tp: a sweep over them needs jonswap, \
                     pierson-moskowitz or torsethaugen",
                    base.sea.spectrum.as_str()
                ),
            ));
        }
        let or = |v: &Vec<f64>, d: f64| if v.is_empty() { vec![d] } else { v.clone() };
        let seeds = if self.seeds.is_empty() {
            vec![base.seed]
        } else {
            self.seeds.clone()
        };
        let mut out = Vec::new();
        for &heading in &or(&self.heading_deg, base.sea.heading_deg) {
            for &tp in &or(&self.tp, base.sea.tp) {
                for &seed in &seeds {
                    for &hs in &or(&self.hs, base.sea.hs) {
                        let mut s = base.clone();
                        s.sea.hs = hs;
                        s.sea.tp = tp;
                        s.sea.heading_deg = heading;
                        s.seed = seed;
                        s.output.series_hz = 0.0;
                        out.push(s);
                    }
                }
            }
        }
        Ok(out)
    }
}

/// A pool of `threads` workers (at least one; `None`: one per core) to run sweeps on with
/// `pool.install(|| ...)`.
pub fn thread_pool(
    threads: Option<usize>,
) -> Result<rayon::ThreadPool, rayon::ThreadPoolBuildError> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        b = b.num_threads(n.max(1));
    }
    b.build()
}

/// Runs every scenario on the current rayon pool; `done` is called with (finished, total)
/// after each run. Results keep the input order. Setting `stop` ends every run soon after
/// ([`SimError::Stopped`]).
pub fn run_all(
    scenarios: &[Scenario],
    done: &(dyn Fn(usize, usize) + Sync),
    stop: &AtomicBool,
) -> Result<Vec<Metrics>, SimError> {
    let finished = AtomicUsize::new(0);
    scenarios
        .par_iter()
        .map(|s| {
            let r = simulate_until(s, &mut |_| {}, stop).map(|r| r.metrics);
            done(
                finished.fetch_add(1, Ordering::Relaxed) + 1,
                scenarios.len(),
            );
            r
        })
        .collect()
}

/// A line saying how many of `runs` used their RAO table beyond its data and what the first
/// of them met ([`Metrics::rao_notice`]); none when every run stayed inside it.
pub fn beyond_table_warning(runs: &[Metrics]) -> Option<String> {
    let mut beyond = runs.iter().filter_map(|m| m.rao_notice.as_ref());
    let first = beyond.next()?;
    Some(format!(
        "{} of {} runs used the RAO table beyond its data (each run's `rao_notice`); the \
         first: {first}",
        1 + beyond.count(),
        runs.len()
    ))
}

/// The result of [`saturation_onset`].
#[derive(Debug, Clone, PartialEq)]
pub struct Onset {
    /// (largest H_s without saturation, smallest H_s with), m; `None` if no run saturated.
    pub bracket: Option<(f64, f64)>,
    /// Every run made, sorted by H_s.
    pub runs: Vec<Metrics>,
}

/// The H_s at which saturation starts for `base` (its period, heading and seed): the smallest
/// H_s in `hs` (increasing) whose run saturates, refined by bisection against the largest one
/// below it that does not, to `tolerance` m. `stop` as for [`run_all`].
pub fn saturation_onset(
    base: &Scenario,
    hs: &[f64],
    tolerance: f64,
    done: &(dyn Fn(usize, usize) + Sync),
    stop: &AtomicBool,
) -> Result<Onset, SimError> {
    let spec = SweepSpec {
        hs: hs.to_vec(),
        ..SweepSpec::default()
    };
    let mut runs = run_all(&spec.scenarios(base)?, done, stop)?;
    let Some(first) = runs.iter().position(|m| m.saturated_time > 0.0) else {
        return Ok(Onset {
            bracket: None,
            runs,
        });
    };
    let mut hi = runs[first].hs;
    let mut lo = if first == 0 { 0.0 } else { runs[first - 1].hs };
    // Bisection, two probes at a time (one per core) to use the pool.
    while hi - lo > tolerance {
        let probes = [lo + (hi - lo) / 3.0, lo + 2.0 * (hi - lo) / 3.0];
        let spec = SweepSpec {
            hs: probes.to_vec(),
            ..SweepSpec::default()
        };
        let r = run_all(&spec.scenarios(base)?, done, stop)?;
        match (r[0].saturated_time > 0.0, r[1].saturated_time > 0.0) {
            (true, _) => hi = probes[0],
            (false, true) => {
                lo = probes[0];
                hi = probes[1];
            }
            (false, false) => lo = probes[1],
        }
        runs.extend(r);
    }
    runs.sort_by(|a, b| a.hs.total_cmp(&b.hs));
    Ok(Onset {
        bracket: Some((lo, hi)),
        runs,
    })
}
