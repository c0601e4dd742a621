//! Wave spectra of DNV-RP-C205 (section 3.5): Pierson-Moskowitz and JONSWAP, the two-peaked
//! Torsethaugen and Ochi-Hubble (`bimodal.rs`), tabulated and directional spectra
//! (`tabulated.rs`); the cos-2s directional spreading; the steepness limit.

use super::bimodal::{OchiHubblePeak, torsethaugen_density, torsethaugen_peaks};
use super::tabulated::{DirectionalTable, SpectrumTable};
use core::f64::consts::PI;
use std::sync::Arc;

/// Why a sea state cannot be built.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum SeaStateError {
    /// The named parameter is outside its range.
    #[error("{field} = {value} is outside [{min}, {max}]")]
    OutOfRange {
        /// Parameter name (`hs`, `tp`, `gamma`, `spreading_s`, ...).
        field: &'static str,
        /// The value given.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
}

pub(crate) fn check(
    field: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<f64, SeaStateError> {
    if value.is_finite() && (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(SeaStateError::OutOfRange {
            field,
            value,
            min,
            max,
        })
    }
}

/// A one-sided wave spectrum S(omega), m^2 s / rad.
#[derive(Debug, Clone, PartialEq)]
pub enum Spectrum {
    /// Pierson-Moskowitz, DNV-RP-C205 eq. (3.5.5.1).
    PiersonMoskowitz {
        /// Significant wave height H_s, m.
        hs: f64,
        /// Peak period T_p, s.
        tp: f64,
    },
    /// JONSWAP, DNV-RP-C205 eq. (3.5.5.4), with peak enhancement gamma.
    Jonswap {
        /// Significant wave height H_s, m.
        hs: f64,
        /// Peak period T_p, s.
        tp: f64,
        /// Peak enhancement factor gamma (1 = Pierson-Moskowitz).
        gamma: f64,
    },
    /// Torsethaugen's two-peaked wind sea and swell from H_s and T_p (DNV-RP-C205 3.5.6,
    /// the simplified form of Torsethaugen and Haver 2004).
    Torsethaugen {
        /// Significant wave height H_s, m.
        hs: f64,
        /// Peak period of the primary peak T_p, s.
        tp: f64,
    },
    /// Ochi-Hubble: two generalised Gamma peaks, the lower-frequency one first (DNV-RP-C205
    /// eq. 3.5.6.14).
    OchiHubble([OchiHubblePeak; 2]),
    /// A tabulated S(omega) (measured, hindcast), zero outside its frequencies.
    Table(Arc<SpectrumTable>),
    /// A directional spectrum E(omega, theta) on its own directions: the sea state's heading
    /// and spreading are not used.
    Directional(Arc<DirectionalTable>),
}

impl Spectrum {
    /// Pierson-Moskowitz with H_s (m, 0 .. 30) and T_p (s, 1 .. 40).
    pub fn pierson_moskowitz(hs: f64, tp: f64) -> Result<Self, SeaStateError> {
        Ok(Spectrum::PiersonMoskowitz {
            hs: check("hs", hs, 0.0, 30.0)?,
            tp: check("tp", tp, 1.0, 40.0)?,
        })
    }

    /// JONSWAP with H_s (m), T_p (s) and gamma (1 .. 10); `None` takes the DNV rule
    /// (DNV-RP-C205 eq. 3.5.5.5): with phi = T_p / sqrt(H_s), gamma = 5 for phi <= 3.6,
    /// exp(5.75 - 1.15 phi) for 3.6 < phi < 5, and 1 for phi >= 5.
    pub fn jonswap(hs: f64, tp: f64, gamma: Option<f64>) -> Result<Self, SeaStateError> {
        let hs = check("hs", hs, 0.0, 30.0)?;
        let tp = check("tp", tp, 1.0, 40.0)?;
        let gamma = match gamma {
            Some(g) => check("gamma", g, 1.0, 10.0)?,
            None => dnv_gamma(hs, tp),
        };
        Ok(Spectrum::Jonswap { hs, tp, gamma })
    }

    /// Torsethaugen with H_s (m, 0 .. 30) and T_p (s, 1 .. 40).
    pub fn torsethaugen(hs: f64, tp: f64) -> Result<Self, SeaStateError> {
        Ok(Spectrum::Torsethaugen {
            hs: check("hs", hs, 0.0, 30.0)?,
            tp: check("tp", tp, 1.0, 40.0)?,
        })
    }

    /// Ochi-Hubble from its two peaks (any order: the lower-frequency one is put first).
    pub fn ochi_hubble(a: OchiHubblePeak, b: OchiHubblePeak) -> Self {
        if a.tp >= b.tp {
            Spectrum::OchiHubble([a, b])
        } else {
            Spectrum::OchiHubble([b, a])
        }
    }

    /// Significant wave height H_s = 4 sqrt(m_0), m (of the parameters where they give it,
    /// else of the table).
    pub fn hs(&self) -> f64 {
        match self {
            Spectrum::PiersonMoskowitz { hs, .. }
            | Spectrum::Jonswap { hs, .. }
            | Spectrum::Torsethaugen { hs, .. } => *hs,
            Spectrum::OchiHubble(p) => p[0].hs.hypot(p[1].hs),
            Spectrum::Table(t) => 4.0 * t.m0().sqrt(),
            Spectrum::Directional(d) => 4.0 * d.frequency_spectrum().m0().sqrt(),
        }
    }

    /// Peak frequency omega_p = 2 pi / T_p, rad/s: of the primary peak (Torsethaugen's T_p,
    /// Ochi-Hubble's more energetic peak, a table's largest value).
    pub fn omega_p(&self) -> f64 {
        match self {
            Spectrum::PiersonMoskowitz { tp, .. }
            | Spectrum::Jonswap { tp, .. }
            | Spectrum::Torsethaugen { tp, .. } => 2.0 * PI / tp,
            Spectrum::OchiHubble(p) => {
                let main = if p[0].hs >= p[1].hs { p[0] } else { p[1] };
                2.0 * PI / main.tp
            }
            Spectrum::Table(t) => t.peak(),
            Spectrum::Directional(d) => d.frequency_spectrum().peak(),
        }
    }

    /// The band wave components are drawn from, rad/s: `min` times the lowest peak frequency
    /// to `max` times the highest (one peak: `min` .. `max` omega_p, as for JONSWAP), or a
    /// table's own frequencies.
    pub fn band(&self, min: f64, max: f64) -> (f64, f64) {
        let (lo, hi) = match self {
            Spectrum::Torsethaugen { hs, tp } => {
                let [a, b] = torsethaugen_peaks(*hs, *tp);
                let (wa, wb) = (2.0 * PI / a.tp, 2.0 * PI / b.tp);
                (wa.min(wb), wa.max(wb))
            }
            Spectrum::OchiHubble(p) => (2.0 * PI / p[0].tp, 2.0 * PI / p[1].tp),
            Spectrum::Table(t) => return (t.omega()[0], t.omega()[t.omega().len() - 1]),
            Spectrum::Directional(d) => {
                let w = d.omega();
                return (w[0], w[w.len() - 1]);
            }
            _ => (self.omega_p(), self.omega_p()),
        };
        (min * lo, max * hi)
    }

    /// S(omega), m^2 s / rad (0 for omega <= 0).
    pub fn density(&self, omega: f64) -> f64 {
        if !(omega > 0.0) {
            return 0.0;
        }
        match self {
            Spectrum::PiersonMoskowitz { hs, tp } => jonswap(*hs, *tp, 1.0, omega),
            Spectrum::Jonswap { hs, tp, gamma } => jonswap(*hs, *tp, *gamma, omega),
            Spectrum::Torsethaugen { hs, tp } => torsethaugen_peaks(*hs, *tp)
                .iter()
                .map(|p| torsethaugen_density(p, omega))
                .sum(),
            Spectrum::OchiHubble(p) => p[0].density(omega) + p[1].density(omega),
            Spectrum::Table(t) => t.density(omega),
            Spectrum::Directional(d) => d.frequency_spectrum().density(omega),
        }
    }

    /// The zero-crossing period T_z = 2 pi sqrt(m_0 / m_2), s: the trapezoidal rule on a
    /// logarithmic grid over 0.2 .. 50 times the peaks (the omega^-5 tail beyond 8 omega_p
    /// still holds 2 % of m_2), or over a table's frequencies.
    pub fn tz(&self) -> f64 {
        let (lo, hi) = match self {
            Spectrum::Table(_) | Spectrum::Directional(_) => self.band(1.0, 1.0),
            _ => self.band(0.2, 50.0),
        };
        let n = 8000;
        let ratio = (hi / lo).powf(1.0 / n as f64);
        let (mut m0, mut m2) = (0.0, 0.0);
        let mut w0 = lo;
        for _ in 0..n {
            let w1 = w0 * ratio;
            let (s0, s1) = (self.density(w0), self.density(w1));
            m0 += 0.5 * (s0 + s1) * (w1 - w0);
            m2 += 0.5 * (s0 * w0 * w0 + s1 * w1 * w1) * (w1 - w0);
            w0 = w1;
        }
        if m2 > 0.0 {
            2.0 * PI * (m0 / m2).sqrt()
        } else {
            f64::INFINITY
        }
    }

    /// The sea's steepness S_s = 2 pi H_s / (g T_z^2) and DNV's limit for it at this T_z:
    /// 1/10 for T_z <= 6 s, 1/15 for T_z >= 12 s, linear between (DNV-RP-C205 3.5.5, the
    /// limiting steepness of a short-term sea state). Seas
    /// above the limit break: linear wave theory, and with it the RAOs, does not hold there.
    pub fn steepness(&self) -> (f64, f64) {
        let tz = self.tz();
        let s = 2.0 * PI * self.hs() / (9.81 * tz * tz);
        let limit = if tz <= 6.0 {
            1.0 / 10.0
        } else if tz >= 12.0 {
            1.0 / 15.0
        } else {
            1.0 / 10.0 + (tz - 6.0) / 6.0 * (1.0 / 15.0 - 1.0 / 10.0)
        };
        (s, limit)
    }
}

/// JONSWAP, DNV-RP-C205 eqs. (3.5.5.1) and (3.5.5.4) (gamma 1: Pierson-Moskowitz).
fn jonswap(hs: f64, tp: f64, gamma: f64, omega: f64) -> f64 {
    let wp = 2.0 * PI / tp;
    // eq. (3.5.5.1).
    let pm =
        5.0 / 16.0 * hs * hs * wp.powi(4) * omega.powi(-5) * (-1.25 * (omega / wp).powi(-4)).exp();
    if gamma == 1.0 {
        return pm;
    }
    // eq. (3.5.5.4): A_gamma = 1 - 0.287 ln(gamma), sigma 0.07 / 0.09.
    let sigma = if omega <= wp { 0.07 } else { 0.09 };
    let a_gamma = 1.0 - 0.287 * gamma.ln();
    let peak = (-0.5 * ((omega - wp) / (sigma * wp)).powi(2)).exp();
    a_gamma * pm * gamma.powf(peak)
}

/// The DNV-RP-C205 rule for gamma from T_p (s) and H_s (m).
pub fn dnv_gamma(hs: f64, tp: f64) -> f64 {
    if hs <= 0.0 {
        return 1.0;
    }
    let phi = tp / hs.sqrt();
    if phi <= 3.6 {
        5.0
    } else if phi < 5.0 {
        (5.75 - 1.15 * phi).exp()
    } else {
        1.0
    }
}

/// Directional spreading D(theta - theta_0) = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2))
/// cos^(2s)((theta - theta_0) / 2), |theta - theta_0| <= pi (DNV-RP-C205 eq. 3.5.8.4); it
/// integrates to 1 over the circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CosTwoS {
    s: f64,
    norm: f64,
}

impl CosTwoS {
    /// Spreading exponent s (1 .. 100; larger is narrower; DNV suggests 4 .. 15 for wind sea).
    pub fn new(s: f64) -> Result<Self, SeaStateError> {
        let s = check("spreading_s", s, 1.0, 100.0)?;
        let norm = (libm::lgamma(s + 1.0) - libm::lgamma(s + 0.5)).exp() / (2.0 * PI.sqrt());
        Ok(Self { s, norm })
    }

    /// The exponent s.
    pub fn s(&self) -> f64 {
        self.s
    }

    /// D at `dtheta` = theta - theta_0, rad, wrapped into [-pi, pi].
    pub fn density(&self, dtheta: f64) -> f64 {
        let d = libm::remainder(dtheta, 2.0 * PI);
        self.norm * (0.5 * d).cos().abs().powf(2.0 * self.s)
    }
}
