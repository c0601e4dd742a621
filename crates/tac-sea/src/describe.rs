//! A sea state in one line, for summaries and reprs: the spectrum with its parameters, where
//! JONSWAP's peak enhancement gamma came from (DNV's rule, or given: tools differ here, and
//! wavespectra and most users assume 3.3), the spreading and the direction.

use crate::spectrum::{Spectrum, dnv_gamma};
use crate::waves::SeaState;
use core::f64::consts::PI;

impl SeaState {
    /// E.g. `JONSWAP H_s 3 m, T_p 9.7 s, gamma 1.38 (DNV-RP-C205's rule from T_p / sqrt(H_s)),
    /// long-crested, travelling towards 45 deg in {n}`.
    pub fn describe(&self) -> String {
        let sp = &self.spectrum;
        let (hs, tp) = (sp.hs(), 2.0 * PI / sp.omega_p());
        let kind = match sp {
            Spectrum::Jonswap { hs, tp, gamma } => format!(
                "JONSWAP H_s {hs} m, T_p {tp} s, gamma {gamma:.3} ({})",
                gamma_source(*hs, *tp, *gamma)
            ),
            Spectrum::PiersonMoskowitz { hs, tp } => {
                format!("Pierson-Moskowitz H_s {hs} m, T_p {tp} s (JONSWAP gamma 1)")
            }
            Spectrum::Torsethaugen { hs, tp } => {
                format!("Torsethaugen H_s {hs} m, T_p {tp} s (wind sea and swell)")
            }
            Spectrum::OchiHubble(_) => format!("Ochi-Hubble H_s {hs:.3} m, T_p {tp:.3} s"),
            Spectrum::Table(_) => format!("tabulated spectrum, H_s {hs:.3} m, T_p {tp:.3} s"),
            Spectrum::Directional(_) => {
                return format!(
                    "tabulated directional spectrum, H_s {hs:.3} m, T_p {tp:.3} s, its own \
                     directions"
                );
            }
        };
        let spread = self.spreading.map_or("long-crested".to_string(), |c| {
            format!("cos-2s spreading s = {}", c.s())
        });
        format!(
            "{kind}, {spread}, travelling towards {} deg in {{n}}",
            self.heading.to_degrees()
        )
    }
}

/// Where a JONSWAP gamma came from: DNV's rule (eq. 3.5.5.5) when it equals the rule's value
/// for this H_s and T_p, else given.
pub fn gamma_source(hs: f64, tp: f64, gamma: f64) -> &'static str {
    if (gamma - dnv_gamma(hs, tp)).abs() <= 1e-12 * gamma.abs().max(1.0) {
        "DNV-RP-C205's rule from T_p / sqrt(H_s)"
    } else {
        "given"
    }
}
