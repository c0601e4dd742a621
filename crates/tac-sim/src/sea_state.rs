//! The `[sea]` of a scenario made into a sea state: every spectrum kind from its keys, checked
//! by the tac-sea constructors with the scenario key named, the steepness check, and the
//! discretisation.

use crate::scenario::{Sea, SpectrumKind, SteepnessCheck};
use crate::validate::{ScenarioError, sea_error};
use std::sync::Arc;
use tac_sea::{
    CosTwoS, DirectionalTable, Discretisation, OchiHubblePeak, SeaState, Spectrum, SpectrumTable,
};

/// The words for a sea steeper than DNV's limit.
pub(crate) fn steepness_message(s: f64, limit: f64) -> String {
    format!(
        "the sea's steepness 2 pi H_s / (g T_z^2) = 1/{:.1} is above DNV-RP-C205's limit 1/{:.1} \
         at its T_z: such waves break, and linear wave theory (the RAOs) does not hold; \
         `sea.steepness = \"ignore\"` runs it anyway",
        1.0 / s,
        1.0 / limit
    )
}

impl Sea {
    /// The spectrum kind as the scenario spells it.
    pub fn kind_name(&self) -> &'static str {
        match self.spectrum {
            SpectrumKind::Jonswap => "jonswap",
            SpectrumKind::PiersonMoskowitz => "pierson-moskowitz",
            SpectrumKind::Torsethaugen => "torsethaugen",
            SpectrumKind::OchiHubble => "ochi-hubble",
            SpectrumKind::Table => "table",
        }
    }

    /// Whether `hs` and `tp` set the spectrum (false for Ochi-Hubble and tables, whose own
    /// keys do): sweeps and operability studies over H_s and T_p need it.
    pub fn parametric(&self) -> bool {
        matches!(
            self.spectrum,
            SpectrumKind::Jonswap | SpectrumKind::PiersonMoskowitz | SpectrumKind::Torsethaugen
        )
    }

    /// A warning for a sea steeper than DNV's limit when `steepness = "warn"`.
    pub fn steepness_warning(&self) -> Option<String> {
        if self.steepness != SteepnessCheck::Warn {
            return None;
        }
        let (s, limit) = self.sea_state().ok()?.spectrum.steepness();
        (s > limit).then(|| format!("sea: {}", steepness_message(s, limit)))
    }

    /// The sea state: spectrum, direction and spreading, checked by their constructors.
    pub fn sea_state(&self) -> Result<SeaState, ScenarioError> {
        let needs = |what: &str| {
            ScenarioError::new(
                format!("sea.{what}"),
                format!("spectrum = \"{}\" needs `[sea.{what}]`", self.kind_name()),
            )
        };
        if self.gamma.is_some() && self.spectrum != SpectrumKind::Jonswap {
            return Err(ScenarioError::new(
                "sea.gamma",
                "only for spectrum = \"jonswap\"",
            ));
        }
        let top = |e| sea_error("sea.", e);
        let spectrum = match self.spectrum {
            SpectrumKind::Jonswap => {
                Spectrum::jonswap(self.hs, self.tp, self.gamma).map_err(top)?
            }
            SpectrumKind::PiersonMoskowitz => {
                Spectrum::pierson_moskowitz(self.hs, self.tp).map_err(top)?
            }
            SpectrumKind::Torsethaugen => Spectrum::torsethaugen(self.hs, self.tp).map_err(top)?,
            SpectrumKind::OchiHubble => {
                let o = self.ochi_hubble.ok_or_else(|| needs("ochi_hubble"))?;
                let peak = |i: usize| {
                    OchiHubblePeak::new(o.hs[i], o.tp[i], o.lambda[i])
                        .map_err(|e| sea_error("sea.ochi_hubble.", e))
                };
                Spectrum::ochi_hubble(peak(0)?, peak(1)?)
            }
            SpectrumKind::Table => {
                let t = self.table.as_ref().ok_or_else(|| needs("table"))?;
                let table = |e| sea_error("sea.table.", e);
                match &t.theta_deg {
                    None => Spectrum::Table(Arc::new(
                        SpectrumTable::new(t.omega.clone(), t.density.clone()).map_err(table)?,
                    )),
                    Some(theta) => Spectrum::Directional(Arc::new(
                        DirectionalTable::new(
                            t.omega.clone(),
                            theta.iter().map(|d| d.to_radians()).collect(),
                            t.density.clone(),
                        )
                        .map_err(table)?,
                    )),
                }
            }
        };
        if self.steepness == SteepnessCheck::Error {
            let (s, limit) = spectrum.steepness();
            if s > limit {
                return Err(ScenarioError::new(
                    "sea.steepness",
                    steepness_message(s, limit),
                ));
            }
        }
        let spreading = self
            .spreading_s
            .map(CosTwoS::new)
            .transpose()
            .map_err(|e| sea_error("sea.", e))?;
        Ok(SeaState {
            spectrum,
            heading: self.heading_deg.to_radians(),
            spreading,
        })
    }

    /// The discretisation into wave components, checked.
    pub fn discretisation(&self) -> Result<Discretisation, ScenarioError> {
        let d = Discretisation {
            frequencies: self.frequencies,
            directions: self.directions,
            ..Discretisation::default()
        };
        d.check(self.spreading_s.is_some())
            .map_err(|e| sea_error("sea.", e))?;
        Ok(d)
    }
}
