//! Wave spectra of DNV-RP-C205 (section 3.5): Pierson-Moskowitz and JONSWAP, and the cos-2s
//! directional spreading.

use core::f64::consts::PI;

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

fn check(field: &'static str, value: f64, min: f64, max: f64) -> Result<f64, SeaStateError> {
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
#[derive(Debug, Clone, Copy, PartialEq)]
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

    /// Significant wave height H_s, m.
    pub fn hs(&self) -> f64 {
        match *self {
            Spectrum::PiersonMoskowitz { hs, .. } | Spectrum::Jonswap { hs, .. } => hs,
        }
    }

    /// Peak frequency omega_p = 2 pi / T_p, rad/s.
    pub fn omega_p(&self) -> f64 {
        match *self {
            Spectrum::PiersonMoskowitz { tp, .. } | Spectrum::Jonswap { tp, .. } => 2.0 * PI / tp,
        }
    }

    /// S(omega), m^2 s / rad (0 for omega <= 0).
    pub fn density(&self, omega: f64) -> f64 {
        if !(omega > 0.0) {
            return 0.0;
        }
        let wp = self.omega_p();
        let hs = self.hs();
        // DNV-RP-C205 eq. (3.5.5.1).
        let pm = 5.0 / 16.0
            * hs
            * hs
            * wp.powi(4)
            * omega.powi(-5)
            * (-1.25 * (omega / wp).powi(-4)).exp();
        match *self {
            Spectrum::PiersonMoskowitz { .. } => pm,
            Spectrum::Jonswap { gamma, .. } => {
                // eq. (3.5.5.4): A_gamma = 1 - 0.287 ln(gamma), sigma 0.07 / 0.09.
                let sigma = if omega <= wp { 0.07 } else { 0.09 };
                let a_gamma = 1.0 - 0.287 * gamma.ln();
                let peak = (-0.5 * ((omega - wp) / (sigma * wp)).powi(2)).exp();
                a_gamma * pm * gamma.powf(peak)
            }
        }
    }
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
