//! The study's frequency-domain screen: every cell's linear prediction ([`crate::LinearModel`]
//! over the cell's spectrum), where its RAO queries went beyond the table, and the screen's
//! limiting H_s per column and criterion, from which the search starts.

use crate::criteria::Criterion;
use crate::linear::{LinearModel, Prediction, log_grid};
use crate::study::{Study, StudyError};
use rayon::prelude::*;
use tac_sea::{RaoNotice, Spectrum};
use tac_sim::{ScenarioError, SimError};

/// The screen: every cell's linear prediction.
#[derive(Debug, Clone)]
pub struct Screen {
    /// Per cell (same index as [`Probe::cell`](crate::Probe::cell)).
    pub predictions: Vec<Prediction>,
    /// Per cell, the peak period used, s.
    pub tp: Vec<f64>,
    /// Per heading: where the screen's queries went beyond the RAO table's data (shares of
    /// the waves' variance weighted by the sea states' probabilities), and the policy.
    pub rao_notices: Vec<Option<RaoNotice>>,
    /// Screen time, s (wall clock).
    pub seconds: f64,
}

impl Study {
    /// The frequency-domain screen of every cell (headings in parallel on the current rayon
    /// pool).
    pub fn screen(&self) -> Result<Screen, StudyError> {
        let start = std::time::Instant::now();
        let model = LinearModel::new(&self.base)?;
        let (nh, np) = (self.scatter.hs.len(), self.scatter.period.len());
        let tp: Vec<f64> = (0..self.cells())
            .map(|c| {
                let (_, i, j) = self.cell_indices(c);
                self.scatter.tp(i, j, self.conversion_gamma())
            })
            .collect();
        // Each cell's spectrum (the same at every heading), and the band they span.
        let spectra: Vec<Spectrum> = (0..nh * np)
            .map(|c| {
                let (_, i, _) = self.cell_indices(c);
                let mut sea = self.base.sea.clone();
                (sea.hs, sea.tp) = (self.scatter.hs[i], tp[c]);
                let (state, _) = sea
                    .build()
                    .map_err(|e| SimError::from(ScenarioError::from(e)))?;
                Ok(state.spectrum)
            })
            .collect::<Result<_, SimError>>()?;
        let (lo, hi) = spectra.iter().fold((f64::INFINITY, 0.0f64), |(a, b), sp| {
            let (l, h) = sp.band(0.5, 4.0);
            (a.min(l), b.max(h))
        });
        let grid = log_grid(lo, hi, 0.004);
        let rao_notices = self.rao_notices(&model, &spectra, &grid)?;
        let per_heading: Vec<Vec<Prediction>> = self
            .headings_deg
            .par_iter()
            .map(|h| {
                let transfer = model.transfer(h.to_radians(), &grid);
                spectra
                    .iter()
                    .map(|sp| model.predict(&transfer, sp.band(0.5, 4.0), |w| sp.density(w)))
                    .collect()
            })
            .collect();
        Ok(Screen {
            predictions: per_heading.into_iter().flatten().collect(),
            tp,
            rao_notices,
            seconds: start.elapsed().as_secs_f64(),
        })
    }

    /// Per heading, where the screen's RAO queries on `grid` go beyond the table: each
    /// frequency weighted by the sea states' spectra, each normalised to unit variance and
    /// weighted by its probability (so the shares are of the site's waves).
    fn rao_notices(
        &self,
        model: &LinearModel,
        spectra: &[Spectrum],
        grid: &[f64],
    ) -> Result<Vec<Option<RaoNotice>>, StudyError> {
        let probability = self.scatter.probabilities();
        let n = grid.len();
        let weight: Vec<f64> = (0..n)
            .map(|g| {
                let d_omega = 0.5 * (grid[(g + 1).min(n - 1)] - grid[g.saturating_sub(1)]);
                let density: f64 = spectra
                    .iter()
                    .zip(&probability)
                    .filter(|(sp, _)| sp.hs() > 0.0)
                    .map(|(sp, p)| p * sp.density(grid[g]) * 16.0 / (sp.hs() * sp.hs()))
                    .sum();
                density * d_omega
            })
            .collect();
        self.headings_deg
            .iter()
            .map(|h| {
                model
                    .rao_coverage(h.to_radians(), grid, &weight)
                    .map_err(|notice| {
                        StudyError::Sim(SimError::Scenario(ScenarioError::new(
                            "vessel.rao_extrapolation",
                            format!("at relative heading {h} deg: {notice}"),
                        )))
                    })
            })
            .collect()
    }

    /// The screen's limiting H_s of one criterion in one column: where the utilisation
    /// crosses 1, interpolated between bins; beyond the bins, by proportion for the error
    /// figures (they scale with H_s), else 0 (fails at every bin) or infinity (passes).
    pub(crate) fn screen_limit(&self, screen: &Screen, k: usize, j: usize, c: &Criterion) -> f64 {
        let hs = &self.scatter.hs;
        let u: Vec<f64> = (0..hs.len())
            .map(|i| {
                let p = &screen.predictions[self.cell_index(k, i, j)];
                c.quantity
                    .of_prediction(p)
                    .map_or(f64::INFINITY, |v| c.utilisation(v))
            })
            .collect();
        let proportional = c.quantity.scales_with_hs();
        if u[0] > 1.0 {
            return if proportional { hs[0] / u[0] } else { 0.0 };
        }
        for i in 1..hs.len() {
            if u[i] > 1.0 {
                let t = (1.0 - u[i - 1]) / (u[i] - u[i - 1]);
                return hs[i - 1] + t * (hs[i] - hs[i - 1]);
            }
        }
        let last = hs.len() - 1;
        if proportional && u[last] > 0.0 {
            hs[last] / u[last]
        } else {
            f64::INFINITY
        }
    }
}
