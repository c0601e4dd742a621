//! Operability criteria: an upper limit on one figure of a run, judged from the time-domain
//! metrics and, where the linear model can, predicted by the frequency-domain screen.

use crate::linear::Prediction;
use serde::{Deserialize, Serialize};
use tac_sim::{Metrics, Scenario};

/// A figure a criterion limits: at most the limit, except `min_margin` (at least).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// RMS of |e_c| (eq. 61), m.
    #[serde(rename = "e_c_rms")]
    EcRms,
    /// 95th percentile of |e_c|, m.
    #[serde(rename = "e_c_p95")]
    EcP95,
    /// Largest |e_c| in the operation (the screen: its most probable maximum), m.
    #[serde(rename = "e_c_max")]
    EcMax,
    /// Fraction of the operation with the reference saturated onto the hull.
    SaturatedFraction,
    /// Chance that the reference leaves the workspace during the operation (time domain:
    /// the fraction of seeds whose run saturated at all).
    ExitProbability,
    /// Smallest distance of the reference inside the workspace, m: at least the limit (the
    /// screen: its most probable smallest value over the operation).
    MinMargin,
    /// RMS of the load's wire angle, degrees.
    SwayRmsDeg,
    /// Largest wire angle, degrees.
    SwayMaxDeg,
    /// RMS of |load error| (where the load is against where it should hang), m.
    LoadErrorRms,
    /// Largest crane joint rate over its limit (1 = at the limit), the worst joint.
    CraneRateUse,
}

/// How far the screen's figure for a quantity can be trusted for a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Predicted {
    /// The linear model gives it (within its band of trust).
    Yes,
    /// A pass is trusted, a fail is not (the crane in the loop only adds reach).
    PassOnly,
    /// Only a simulation can tell.
    No,
}

impl Quantity {
    /// Every quantity, in the order of the names.
    pub const ALL: [Quantity; 10] = [
        Quantity::EcRms,
        Quantity::EcP95,
        Quantity::EcMax,
        Quantity::SaturatedFraction,
        Quantity::ExitProbability,
        Quantity::MinMargin,
        Quantity::SwayRmsDeg,
        Quantity::SwayMaxDeg,
        Quantity::LoadErrorRms,
        Quantity::CraneRateUse,
    ];

    /// The name used in criteria strings, CSV columns and Python.
    pub fn name(self) -> &'static str {
        match self {
            Self::EcRms => "e_c_rms",
            Self::EcP95 => "e_c_p95",
            Self::EcMax => "e_c_max",
            Self::SaturatedFraction => "saturated_fraction",
            Self::ExitProbability => "exit_probability",
            Self::MinMargin => "min_margin",
            Self::SwayRmsDeg => "sway_rms_deg",
            Self::SwayMaxDeg => "sway_max_deg",
            Self::LoadErrorRms => "load_error_rms",
            Self::CraneRateUse => "crane_rate_use",
        }
    }

    /// The unit of the figure (CF/UDUNITS spelling: `m`, `degree`, `1`).
    pub fn unit(self) -> &'static str {
        match self {
            Self::EcRms | Self::EcP95 | Self::EcMax | Self::LoadErrorRms | Self::MinMargin => "m",
            Self::SwayRmsDeg | Self::SwayMaxDeg => "degree",
            Self::SaturatedFraction | Self::ExitProbability | Self::CraneRateUse => "1",
        }
    }

    /// The quantity of a name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|q| q.name() == name)
    }

    /// Whether the screen's figure grows in proportion to H_s (the TCP errors: a linear
    /// response's statistics; the workspace figures do not).
    pub fn scales_with_hs(self) -> bool {
        matches!(self, Self::EcRms | Self::EcP95 | Self::EcMax)
    }

    /// The figure of one time-domain run.
    pub fn of_run(self, m: &Metrics) -> f64 {
        match self {
            Self::EcRms => m.e_c.norm.rms,
            Self::EcP95 => m.e_c.norm.p95,
            Self::EcMax => m.e_c.norm.max,
            Self::SaturatedFraction => m.saturated_fraction,
            Self::ExitProbability => f64::from(u8::from(m.saturated_time > 0.0)),
            Self::MinMargin => m.min_margin,
            Self::SwayRmsDeg => m.load.sway_deg.rms,
            Self::SwayMaxDeg => m.load.sway_deg.max,
            Self::LoadErrorRms => m.load.error.norm.rms,
            Self::CraneRateUse => m.crane.rate_use.iter().fold(0.0, |a, &b| a.max(b)),
        }
    }

    /// A lower bound of the run's final figure from its metrics so far (`done`: the share of
    /// the evaluated time they cover), for the quantities that have one: largest values only
    /// grow (`e_c_max`, `sway_max_deg`, `crane_rate_use`, `exit_probability`); an RMS over the
    /// whole run is at least the RMS so far times sqrt(done), a fraction at least the fraction
    /// so far times done. None for `e_c_p95` and `min_margin` (the rest of the run can move them
    /// either way, or only down where a lower bound would be needed).
    pub fn lower_bound(self, so_far: &Metrics, done: f64) -> Option<f64> {
        let done = done.clamp(0.0, 1.0);
        let v = self.of_run(so_far);
        match self {
            Self::EcMax | Self::SwayMaxDeg | Self::CraneRateUse | Self::ExitProbability => Some(v),
            Self::EcRms | Self::SwayRmsDeg | Self::LoadErrorRms => Some(v * done.sqrt()),
            Self::SaturatedFraction => Some(v * done),
            Self::EcP95 | Self::MinMargin => None,
        }
    }

    /// The screen's figure, if it has one.
    pub fn of_prediction(self, p: &Prediction) -> Option<f64> {
        match self {
            Self::EcRms => Some(p.e_c_rms),
            Self::EcP95 => Some(p.e_c_p95),
            Self::EcMax => Some(p.e_c_max),
            Self::SaturatedFraction => Some(p.saturated_fraction),
            Self::ExitProbability => Some(p.exit_probability),
            Self::MinMargin => Some(p.min_margin),
            _ => None,
        }
    }

    /// How far the screen can be trusted for this quantity in `sc`: the load's and the
    /// crane's own figures need a simulation. The crane in the loop takes the slow share of
    /// the motion, so a pass of the TAC alone stands and a fail does not: it extends the reach,
    /// and it lowers e_c (paper scenario, parked crane, 600 s: e_c RMS 2.13 against 4.92 mm
    /// at H_s 1 m, 5.33 against 12.30 mm at 2.5 m). The anti-sway offset moves the TCP on
    /// purpose and uses stroke: neither e_c nor the workspace is predicted with it.
    pub fn predicted(self, sc: &Scenario) -> Predicted {
        let linear = matches!(
            self,
            Self::SaturatedFraction
                | Self::ExitProbability
                | Self::MinMargin
                | Self::EcRms
                | Self::EcP95
                | Self::EcMax
        );
        let anti_sway = sc.load.is_some() && sc.control.anti_sway;
        match linear {
            false => Predicted::No,
            true if anti_sway => Predicted::No,
            true if sc.crane.in_loop => Predicted::PassOnly,
            true => Predicted::Yes,
        }
    }
}

/// An upper limit on a quantity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Criterion {
    /// What is limited.
    pub quantity: Quantity,
    /// The largest acceptable value (> 0), in the quantity's unit.
    pub limit: f64,
}

/// A criterion refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("criterion `{text}`: {why}")]
pub struct CriterionError {
    /// The criterion as given.
    pub text: String,
    /// What is wrong.
    pub why: String,
}

impl Criterion {
    /// A criterion, its limit checked (finite and > 0: a zero limit on a figure that the
    /// screen predicts as a smooth function cannot be met by any sea).
    pub fn new(quantity: Quantity, limit: f64) -> Result<Self, CriterionError> {
        if !(limit.is_finite() && limit > 0.0) {
            return Err(CriterionError {
                text: format!("{}: {limit}", quantity.name()),
                why: "the limit must be finite and > 0".into(),
            });
        }
        Ok(Self { quantity, limit })
    }

    /// Whether the limit is a lower bound (`>=`): only `min_margin`.
    pub fn at_least(&self) -> bool {
        self.quantity == Quantity::MinMargin
    }

    /// Parses `name<=limit` (spaces allowed), e.g. `e_c_max<=0.05`, or `min_margin>=limit`.
    pub fn parse(text: &str) -> Result<Self, CriterionError> {
        let err = |why: String| CriterionError {
            text: text.to_string(),
            why,
        };
        let (name, limit, at_least) = match (text.split_once("<="), text.split_once(">=")) {
            (Some((n, l)), None) => (n, l, false),
            (None, Some((n, l))) => (n, l, true),
            _ => {
                return Err(err(
                    "expected `quantity<=limit` or `min_margin>=limit`".into()
                ));
            }
        };
        let quantity = Quantity::from_name(name.trim()).ok_or_else(|| {
            let names: Vec<&str> = Quantity::ALL.iter().map(|q| q.name()).collect();
            err(format!(
                "unknown quantity `{}`; one of {}",
                name.trim(),
                names.join(", ")
            ))
        })?;
        if at_least != (quantity == Quantity::MinMargin) {
            let want = if quantity == Quantity::MinMargin {
                ">="
            } else {
                "<="
            };
            return Err(err(format!("`{}` takes `{want}`", quantity.name())));
        }
        let limit: f64 = limit
            .trim()
            .parse()
            .map_err(|e| err(format!("limit: {e}")))?;
        Self::new(quantity, limit).map_err(|e| err(e.why))
    }

    /// Utilisation, growing as the figure worsens and <= 1 when the criterion holds: value
    /// over limit, or for `min_margin` limit over value (infinite at or beyond the hull).
    pub fn utilisation(&self, value: f64) -> f64 {
        if self.at_least() {
            if value > 0.0 {
                self.limit / value
            } else {
                f64::INFINITY
            }
        } else {
            value / self.limit
        }
    }
}

impl core::fmt::Display for Criterion {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let op = if self.at_least() { ">=" } else { "<=" };
        write!(f, "{}{op}{}", self.quantity.name(), self.limit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_round_trip_and_errors() {
        for q in Quantity::ALL {
            let c = Criterion::new(q, 0.25).unwrap();
            assert_eq!(Criterion::parse(&c.to_string()).unwrap(), c);
        }
        assert_eq!(
            Criterion::parse(" e_c_max <= 0.05 ").unwrap(),
            Criterion::new(Quantity::EcMax, 0.05).unwrap()
        );
        let e = Criterion::parse("e_c<=1").unwrap_err().to_string();
        assert!(
            e.contains("unknown quantity `e_c`") && e.contains("e_c_rms"),
            "{e}"
        );
        assert!(Criterion::parse("e_c_rms<=0").is_err());
        assert!(Criterion::parse("e_c_rms<=nan").is_err());
        assert!(Criterion::parse("e_c_rms>0.1").is_err());
        assert!(Criterion::parse("min_margin<=0.1").is_err());
        assert!(Criterion::parse("e_c_rms>=0.1").is_err());
        let m = Criterion::parse("min_margin>=0.2").unwrap();
        assert!(m.utilisation(0.4) < 1.0 && m.utilisation(0.1) > 1.0);
        assert_eq!(m.utilisation(-0.1), f64::INFINITY);
    }
}
