//! Two-peaked spectra of DNV-RP-C205 (2010) section 3.5.6: Torsethaugen (wind sea and swell
//! from H_s and T_p alone) and Ochi-Hubble (two generalised Gamma peaks, six parameters).

use super::spectrum::{SeaStateError, check};
use core::f64::consts::PI;

const G: f64 = 9.81;

/// One peak of a Torsethaugen spectrum: H_s, T_p and peak enhancement of a JONSWAP-like shape
/// with N = M = 4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TorsethaugenPeak {
    pub(crate) hs: f64,
    pub(crate) tp: f64,
    pub(crate) gamma: f64,
}

/// The two peaks of the simplified Torsethaugen spectrum (Torsethaugen and Haver 2004, as
/// DNV-RP-C205 eqs. 3.5.6.1-3.5.6.10 give it): T_f = 6.6 H_s^(1/3) divides wind-dominated
/// (T_p <= T_f) from swell-dominated seas. Primary peak first.
pub(crate) fn torsethaugen_peaks(hs: f64, tp: f64) -> [TorsethaugenPeak; 2] {
    let tf = 6.6 * hs.cbrt();
    if tp <= tf {
        // Wind dominated: eps_l = (T_f - T_p) / (T_f - T_l), T_l = 2 sqrt(H_s).
        let tl = 2.0 * hs.sqrt();
        let eps = ((tf - tp) / (tf - tl)).clamp(0.0, 1.0);
        let r = 0.7 + 0.3 * (-(2.0 * eps).powi(2)).exp();
        let h1 = r * hs;
        let gamma = (35.0 * (2.0 * PI * h1 / (G * tp * tp)).powf(0.857)).max(1.0);
        [
            TorsethaugenPeak { hs: h1, tp, gamma },
            TorsethaugenPeak {
                hs: (1.0 - r * r).sqrt() * hs,
                tp: tf + 2.0,
                gamma: 1.0,
            },
        ]
    } else {
        // Swell dominated: eps_u = (T_p - T_f) / (T_u - T_f), T_u = 25 s.
        let eps = ((tp - tf) / (25.0 - tf)).clamp(0.0, 1.0);
        let r = 0.6 + 0.4 * (-(eps / 0.3).powi(2)).exp();
        let gamma_f = 35.0 * (2.0 * PI * hs / (G * tf * tf)).powf(0.857);
        let h2 = (1.0 - r * r).sqrt() * hs;
        [
            TorsethaugenPeak {
                hs: r * hs,
                tp,
                gamma: (gamma_f * (1.0 + 6.0 * eps)).max(1.0),
            },
            TorsethaugenPeak {
                hs: h2,
                tp: (6.6 * h2.cbrt()).max(1.0),
                gamma: 1.0,
            },
        ]
    }
}

/// S(omega) of one Torsethaugen peak, m^2 s / rad: E S_n(omega T_p / 2 pi) / (2 pi) with
/// E = H^2 T_p / 16 and S_n = G_0 A_gamma f^-4 exp(-f^-4) gamma^exp(-(f-1)^2 / 2 sigma^2),
/// G_0 = 3.26 (N = M = 4), A_gamma = (1 + 1.1 ln(gamma)^1.19) / gamma (DNV-RP-C205 eq.
/// 3.5.6.11-3.5.6.13).
pub(crate) fn torsethaugen_density(p: &TorsethaugenPeak, omega: f64) -> f64 {
    if p.hs <= 0.0 {
        return 0.0;
    }
    let f = omega * p.tp / (2.0 * PI);
    let g0 = 1.0 / (0.25 * libm::tgamma(0.75));
    let a_gamma = (1.0 + 1.1 * p.gamma.ln().powf(1.19)) / p.gamma;
    let sigma = if f < 1.0 { 0.07 } else { 0.09 };
    let enhance = p
        .gamma
        .powf((-(f - 1.0).powi(2) / (2.0 * sigma * sigma)).exp());
    let shape = f.powi(-4) * (-f.powi(-4)).exp();
    p.hs * p.hs * p.tp / 16.0 * g0 * a_gamma * shape * enhance / (2.0 * PI)
}

/// One peak of an Ochi-Hubble spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OchiHubblePeak {
    /// Significant wave height of the peak, m.
    pub hs: f64,
    /// Peak period, s.
    pub tp: f64,
    /// Shape lambda (larger is narrower; 1 is Pierson-Moskowitz-like).
    pub lambda: f64,
}

impl OchiHubblePeak {
    /// A peak with H_s (m, 0 .. 30), T_p (s, 1 .. 40) and lambda (0.1 .. 20).
    pub fn new(hs: f64, tp: f64, lambda: f64) -> Result<Self, SeaStateError> {
        Ok(Self {
            hs: check("hs", hs, 0.0, 30.0)?,
            tp: check("tp", tp, 1.0, 40.0)?,
            lambda: check("lambda", lambda, 0.1, 20.0)?,
        })
    }

    /// S_j(omega) = 1/4 ((4 lambda + 1) / 4 omega_p^4)^lambda / Gamma(lambda) H^2 /
    /// omega^(4 lambda + 1) exp(-(4 lambda + 1) / 4 (omega_p / omega)^4), m^2 s / rad
    /// (DNV-RP-C205 eq. 3.5.6.14).
    pub(crate) fn density(&self, omega: f64) -> f64 {
        if self.hs <= 0.0 {
            return 0.0;
        }
        let wp = 2.0 * PI / self.tp;
        let a = (4.0 * self.lambda + 1.0) / 4.0;
        // In logarithms: (a wp^4)^lambda / omega^(4 lambda + 1) overflows for narrow peaks.
        let log = self.lambda * (a * wp.powi(4)).ln()
            - libm::lgamma(self.lambda)
            - (4.0 * self.lambda + 1.0) * omega.ln()
            - a * (wp / omega).powi(4);
        0.25 * self.hs * self.hs * log.exp()
    }
}
