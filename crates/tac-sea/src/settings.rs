//! A sea state as settings: the keys a scenario's `[sea]` table holds (spectrum family and its
//! parameters, direction, spreading, discretisation, steepness check), and the one place they
//! become a checked [`SeaState`] and [`Discretisation`] ([`SeaSettings::build`]). Every bound is
//! the constructor's (`Spectrum`, `OchiHubblePeak`, `SpectrumTable`, `CosTwoS`,
//! `Discretisation::check`); an error names the key it came from ([`SeaSettingsError::key`]).
//!
//! With the `serde` feature the settings read and write the TOML/JSON keys of their fields.

use crate::{
    CosTwoS, DirectionalTable, Discretisation, OchiHubblePeak, SeaState, SeaStateError, Spectrum,
    SpectrumTable,
};
use std::sync::Arc;

#[cfg(feature = "serde")]
use serde::{Deserialize, Serialize};

/// Spectrum family.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum SpectrumKind {
    /// JONSWAP (DNV-RP-C205 3.5.5).
    Jonswap,
    /// Pierson-Moskowitz (DNV-RP-C205 3.5.5).
    PiersonMoskowitz,
    /// Torsethaugen's wind sea and swell from `hs` and `tp` (DNV-RP-C205 3.5.6).
    Torsethaugen,
    /// Ochi-Hubble's two peaks, from `ochi_hubble` (`hs`, `tp` unused).
    OchiHubble,
    /// A tabulated spectrum, from `table` (`hs`, `tp`, heading and spreading unused for a
    /// directional table).
    Table,
}

impl SpectrumKind {
    /// The kind as the settings spell it (`jonswap`, `pierson-moskowitz`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            SpectrumKind::Jonswap => "jonswap",
            SpectrumKind::PiersonMoskowitz => "pierson-moskowitz",
            SpectrumKind::Torsethaugen => "torsethaugen",
            SpectrumKind::OchiHubble => "ochi-hubble",
            SpectrumKind::Table => "table",
        }
    }
}

/// Ochi-Hubble's two peaks (any order).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct OchiHubblePeaks {
    /// H_s of each peak, m.
    pub hs: [f64; 2],
    /// T_p of each peak, s.
    pub tp: [f64; 2],
    /// Shape lambda of each peak.
    pub lambda: [f64; 2],
}

/// A tabulated spectrum: S(omega), or with `theta_deg` a directional E(omega, theta).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SpectrumTableSettings {
    /// Frequencies, rad/s, increasing.
    pub omega: Vec<f64>,
    /// Directions the waves travel towards in {n}, degrees, increasing in [0, 360) (absent:
    /// a frequency spectrum spread by `spreading_s` about `heading_deg`).
    pub theta_deg: Option<Vec<f64>>,
    /// S(omega) in m^2 s / rad, or E(omega, theta) in m^2 s / rad^2 row by row (all the
    /// directions of the first frequency, then the second's ...).
    pub density: Vec<f64>,
}

/// What to do with a sea steeper than DNV's limit (see [`Spectrum::steepness`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum SteepnessCheck {
    /// Run, with a warning ([`SeaSettings::steepness_warning`]).
    Warn,
    /// Refuse the settings.
    Error,
    /// Run silently (e.g. an operability study's improbable cells).
    Ignore,
}

/// The sea state as settings; [`SeaSettings::build`] checks them and makes the sea state.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct SeaSettings {
    /// Spectrum family.
    pub spectrum: SpectrumKind,
    /// Significant wave height H_s, m.
    pub hs: f64,
    /// Peak period T_p, s.
    pub tp: f64,
    /// JONSWAP peak enhancement; absent: the DNV rule from T_p / sqrt(H_s).
    pub gamma: Option<f64>,
    /// Direction the waves travel towards in {n}, degrees (0 north, 90 east). Relative to a
    /// vessel, beta = heading_deg - vessel heading: 180 head sea, 90 waves running to
    /// starboard (from port), 0 following sea.
    pub heading_deg: f64,
    /// cos-2s spreading exponent s; absent: long-crested.
    pub spreading_s: Option<f64>,
    /// Frequency components.
    pub frequencies: usize,
    /// Direction components (short-crested only).
    pub directions: usize,
    /// A sea steeper than DNV's limit: `warn` (the default), `error` or `ignore`.
    pub steepness: SteepnessCheck,
    /// The peaks of `spectrum = "ochi-hubble"`.
    pub ochi_hubble: Option<OchiHubblePeaks>,
    /// The table of `spectrum = "table"`.
    pub table: Option<SpectrumTableSettings>,
}

impl Default for SeaSettings {
    /// Sea state 5 of the open ocean as the TAC paper's case uses it: JONSWAP, H_s 3.0 m,
    /// T_p 9.7 s (the most probable modal period of sea state 5 in Price & Bishop's North
    /// Atlantic table, reproduced by Fossen 2011; also DNV's mean T_p(H_s) of wind seas and
    /// inside JONSWAP's range 3.6 < T_p / sqrt(H_s) < 5), waves travelling towards 135 deg,
    /// long-crested, 200 frequencies (24 directions if spread).
    fn default() -> Self {
        let d = Discretisation::default();
        Self {
            spectrum: SpectrumKind::Jonswap,
            hs: 3.0,
            tp: 9.7,
            gamma: None,
            heading_deg: 135.0,
            spreading_s: None,
            frequencies: d.frequencies,
            directions: d.directions,
            steepness: SteepnessCheck::Warn,
            ochi_hubble: None,
            table: None,
        }
    }
}

/// Settings that do not make a sea state: the key (relative to the settings: `hs`,
/// `ochi_hubble.tp`, `table.omega`) and what is wrong with it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key}: {message}")]
pub struct SeaSettingsError {
    /// The key, dotted, relative to the settings.
    pub key: String,
    /// What is wrong, with the bound.
    pub message: String,
}

impl SeaSettingsError {
    fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            message: message.into(),
        }
    }

    /// A constructor's error, under the settings table `prefix` (`""`, `ochi_hubble.`).
    fn of(prefix: &str, e: SeaStateError) -> Self {
        let SeaStateError::OutOfRange { field, .. } = e;
        Self::new(format!("{prefix}{field}"), e.to_string())
    }
}

/// The words for a sea steeper than DNV's limit (`s` its steepness, `limit` DNV's at its T_z,
/// from [`Spectrum::steepness`]).
pub fn steepness_message(s: f64, limit: f64) -> String {
    format!(
        "the sea's steepness 2 pi H_s / (g T_z^2) = 1/{:.1} is above DNV-RP-C205's limit 1/{:.1} \
         at its T_z: such waves break, and linear wave theory (the RAOs) does not hold; \
         `sea.steepness = \"ignore\"` runs it anyway",
        1.0 / s,
        1.0 / limit
    )
}

impl SeaSettings {
    /// Whether `hs` and `tp` set the spectrum (false for Ochi-Hubble and tables, whose own
    /// keys do): sweeps and operability studies over H_s and T_p need it.
    pub fn parametric(&self) -> bool {
        matches!(
            self.spectrum,
            SpectrumKind::Jonswap | SpectrumKind::PiersonMoskowitz | SpectrumKind::Torsethaugen
        )
    }

    /// The checked sea state and its discretisation into wave components. The only place the
    /// settings become a [`SeaState`]: every bound is its constructor's; `heading_deg` must lie
    /// in [-360, 360].
    pub fn build(&self) -> Result<(SeaState, Discretisation), SeaSettingsError> {
        let needs = |what: &str| {
            SeaSettingsError::new(
                what,
                format!(
                    "spectrum = \"{}\" needs `[sea.{what}]`",
                    self.spectrum.as_str()
                ),
            )
        };
        if self.gamma.is_some() && self.spectrum != SpectrumKind::Jonswap {
            return Err(SeaSettingsError::new(
                "gamma",
                "only for spectrum = \"jonswap\"",
            ));
        }
        let top = |e| SeaSettingsError::of("", e);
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
                        .map_err(|e| SeaSettingsError::of("ochi_hubble.", e))
                };
                Spectrum::ochi_hubble(peak(0)?, peak(1)?)
            }
            SpectrumKind::Table => {
                let t = self.table.as_ref().ok_or_else(|| needs("table"))?;
                let table = |e| SeaSettingsError::of("table.", e);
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
                return Err(SeaSettingsError::new(
                    "steepness",
                    steepness_message(s, limit),
                ));
            }
        }
        let h = self.heading_deg;
        if !(h.is_finite() && (-360.0..=360.0).contains(&h)) {
            return Err(SeaSettingsError::new(
                "heading_deg",
                format!("{h} is outside [-360, 360]"),
            ));
        }
        let spreading = self
            .spreading_s
            .map(CosTwoS::new)
            .transpose()
            .map_err(top)?;
        let discretisation = Discretisation {
            frequencies: self.frequencies,
            directions: self.directions,
            ..Discretisation::default()
        };
        discretisation.check(spreading.is_some()).map_err(top)?;
        let state = SeaState {
            spectrum,
            heading: h.to_radians(),
            spreading,
        };
        Ok((state, discretisation))
    }

    /// A warning for a sea steeper than DNV's limit when `steepness = "warn"` (the sea state
    /// built by [`SeaSettings::build`]).
    pub fn steepness_warning(&self, state: &SeaState) -> Option<String> {
        if self.steepness != SteepnessCheck::Warn {
            return None;
        }
        let (s, limit) = state.spectrum.steepness();
        (s > limit).then(|| format!("sea: {}", steepness_message(s, limit)))
    }

    /// The settings of a sea state built elsewhere (a Python `SeaState`, a fitted spectrum),
    /// with `self`'s discretisation and steepness check: any spectrum kind, its direction and
    /// spreading (a directional table brings its own directions: heading 0, no spreading).
    pub fn with_state(&self, state: &SeaState) -> Self {
        let mut o = Self {
            gamma: None,
            ochi_hubble: None,
            table: None,
            heading_deg: state.heading.to_degrees(),
            spreading_s: state.spreading.map(|c| c.s()),
            ..self.clone()
        };
        match &state.spectrum {
            Spectrum::Jonswap { hs, tp, gamma } => {
                (o.spectrum, o.hs, o.tp, o.gamma) = (SpectrumKind::Jonswap, *hs, *tp, Some(*gamma));
            }
            Spectrum::PiersonMoskowitz { hs, tp } => {
                (o.spectrum, o.hs, o.tp) = (SpectrumKind::PiersonMoskowitz, *hs, *tp);
            }
            Spectrum::Torsethaugen { hs, tp } => {
                (o.spectrum, o.hs, o.tp) = (SpectrumKind::Torsethaugen, *hs, *tp);
            }
            Spectrum::OchiHubble(p) => {
                o.spectrum = SpectrumKind::OchiHubble;
                o.ochi_hubble = Some(OchiHubblePeaks {
                    hs: [p[0].hs, p[1].hs],
                    tp: [p[0].tp, p[1].tp],
                    lambda: [p[0].lambda, p[1].lambda],
                });
            }
            Spectrum::Table(t) => {
                o.spectrum = SpectrumKind::Table;
                o.table = Some(SpectrumTableSettings {
                    omega: t.omega().to_vec(),
                    theta_deg: None,
                    density: t.values().to_vec(),
                });
            }
            Spectrum::Directional(t) => {
                o.spectrum = SpectrumKind::Table;
                o.heading_deg = 0.0;
                o.spreading_s = None;
                o.table = Some(SpectrumTableSettings {
                    omega: t.omega().to_vec(),
                    theta_deg: Some(t.theta().iter().map(|t| t.to_degrees()).collect()),
                    density: t.values().to_vec(),
                });
            }
        }
        o
    }
}
