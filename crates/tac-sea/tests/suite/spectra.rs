//! The two-peaked, tabulated and directional spectra against independent figures: their
//! zeroth moments against H_s^2 / 16, Ochi-Hubble with lambda = 1 against Pierson-Moskowitz,
//! tables sampled from JONSWAP against JONSWAP, and the steepness limit at hand-worked points.

use core::f64::consts::PI;
use std::sync::Arc;
use tac_sea::*;

fn m0(s: &Spectrum) -> f64 {
    let (lo, hi) = (0.02, 12.0);
    let n = 200_000;
    let dw = (hi - lo) / n as f64;
    (0..n)
        .map(|i| s.density(lo + (i as f64 + 0.5) * dw) * dw)
        .sum()
}

#[test]
fn torsethaugen_holds_its_hs_in_wind_and_swell_seas() {
    // T_f = 6.6 Hs^(1/3): 11.4 s at Hs 5 m. Wind dominated at 8 s, swell dominated at 16 s.
    for (hs, tp) in [
        (5.0, 8.0),
        (5.0, 11.0),
        (5.0, 16.0),
        (2.0, 5.0),
        (8.0, 20.0),
    ] {
        let s = Spectrum::torsethaugen(hs, tp).unwrap();
        let got = 4.0 * m0(&s).sqrt();
        assert!(
            (got / hs - 1.0).abs() < 0.03,
            "Hs {hs} Tp {tp}: 4 sqrt(m0) = {got}"
        );
        assert_eq!(s.hs(), hs);
        // The primary peak is where the spectrum is largest.
        let wp = 2.0 * PI / tp;
        let at = |w: f64| s.density(w);
        assert!(
            at(wp) > at(0.9 * wp) && at(wp) > at(1.1 * wp),
            "Hs {hs} Tp {tp}"
        );
        let (lo, hi) = s.band(0.5, 4.0);
        assert!(lo <= 0.5 * wp && hi >= 4.0 * wp);
    }
}

#[test]
fn ochi_hubble_with_lambda_one_is_pierson_moskowitz() {
    let pm = Spectrum::pierson_moskowitz(3.0, 9.0).unwrap();
    let oh = Spectrum::ochi_hubble(
        OchiHubblePeak::new(3.0, 9.0, 1.0).unwrap(),
        OchiHubblePeak::new(0.0, 5.0, 2.0).unwrap(),
    );
    for w in [0.3, 0.6, 0.7, 1.0, 2.0] {
        let (a, b) = (pm.density(w), oh.density(w));
        assert!((a - b).abs() <= 1e-12 * a.max(1e-30), "{w}: {a} vs {b}");
    }
    // Two peaks: m0 = (H1^2 + H2^2) / 16; the swell (longer period) peak is first.
    let two = Spectrum::ochi_hubble(
        OchiHubblePeak::new(2.0, 6.0, 2.5).unwrap(),
        OchiHubblePeak::new(3.0, 14.0, 3.0).unwrap(),
    );
    assert!(
        (m0(&two) * 16.0 / 13.0 - 1.0).abs() < 0.01,
        "{}",
        m0(&two) * 16.0
    );
    assert!((two.hs() - 13f64.sqrt()).abs() < 1e-12);
    let Spectrum::OchiHubble(p) = &two else {
        unreachable!()
    };
    assert_eq!(p[0].tp, 14.0);
    assert!((two.omega_p() - 2.0 * PI / 14.0).abs() < 1e-12);
    assert!(OchiHubblePeak::new(2.0, 6.0, 0.0).is_err());
}

#[test]
fn a_table_of_jonswap_synthesises_as_jonswap() {
    let j = Spectrum::jonswap(2.5, 8.0, Some(3.3)).unwrap();
    let omega: Vec<f64> = (0..400).map(|i| 0.3 + 0.01 * i as f64).collect();
    let density: Vec<f64> = omega.iter().map(|&w| j.density(w)).collect();
    let t = Spectrum::Table(Arc::new(
        SpectrumTable::new(omega.clone(), density).unwrap(),
    ));
    assert_eq!(t.density(0.1), 0.0);
    assert!((t.density(0.785) / j.density(0.785) - 1.0).abs() < 1e-2);
    assert!((t.hs() / j.hs() - 1.0).abs() < 0.01, "{}", t.hs());
    let variance = |s: Spectrum| {
        let sea = SeaState {
            spectrum: s,
            heading: 0.0,
            spreading: None,
        };
        let c = components(&sea, &Discretisation::default(), 7).unwrap();
        c.iter()
            .map(|c| c.amplitude * c.amplitude / 2.0)
            .sum::<f64>()
    };
    let (a, b) = (variance(t), variance(j));
    assert!((a / b - 1.0).abs() < 0.02, "{a} vs {b}");
    for bad in [
        SpectrumTable::new(vec![0.5], vec![1.0]),
        SpectrumTable::new(vec![0.5, 0.4], vec![1.0, 1.0]),
        SpectrumTable::new(vec![0.5, 0.6], vec![1.0, -1.0]),
        SpectrumTable::new(vec![0.5, 0.6], vec![0.0, 0.0]),
        SpectrumTable::new(vec![0.5, 0.6], vec![1.0]),
    ] {
        assert!(bad.is_err());
    }
}

/// JONSWAP x cos-2s on a grid, as a directional table: the same variance and mean direction
/// as the parametric sea.
#[test]
fn a_directional_table_matches_spectrum_times_spreading() {
    let j = Spectrum::jonswap(3.0, 9.0, None).unwrap();
    let spread = CosTwoS::new(6.0).unwrap();
    let heading = 0.75 * PI;
    let omega: Vec<f64> = (0..300).map(|i| 0.3 + 0.008 * i as f64).collect();
    let theta: Vec<f64> = (0..72).map(|d| d as f64 * 2.0 * PI / 72.0).collect();
    let mut e = Vec::new();
    for &w in &omega {
        for &t in &theta {
            e.push(j.density(w) * spread.density(t - heading));
        }
    }
    let d = DirectionalTable::new(omega.clone(), theta.clone(), e).unwrap();
    let s = Spectrum::Directional(Arc::new(d));
    assert!((s.density(0.7) / j.density(0.7) - 1.0).abs() < 1e-6);
    let sea = SeaState {
        spectrum: s,
        heading: 0.0,
        spreading: None,
    };
    let c = components(&sea, &Discretisation::default(), 3).unwrap();
    assert_eq!(c.len(), 200 * 72);
    let var: f64 = c.iter().map(|c| c.amplitude * c.amplitude / 2.0).sum();
    let (sx, sy) = c.iter().fold((0.0, 0.0), |(x, y), c| {
        let a2 = c.amplitude * c.amplitude;
        (x + a2 * c.heading.cos(), y + a2 * c.heading.sin())
    });
    assert!((var / m0(&j) - 1.0).abs() < 0.02, "{var}");
    assert!((sy.atan2(sx) - heading).abs() < 1e-3);
    assert!(DirectionalTable::new(omega, vec![0.0, 7.0], vec![1.0; 600]).is_err());
}

/// 2 pi H_s / (g T_z^2) against DNV's 1/10 .. 1/15: H_s 6 m at T_p 6 s (T_z about 4.7 s) is
/// above it, the paper's 3 m at 9.7 s well below.
#[test]
fn steepness_limit() {
    let steep = Spectrum::jonswap(6.0, 6.0, None).unwrap();
    let (s, limit) = steep.steepness();
    assert_eq!(limit, 0.1);
    assert!(s > limit, "{s}");
    let tz = steep.tz();
    assert!((s - 2.0 * PI * 6.0 / (9.81 * tz * tz)).abs() < 1e-12);
    // PM: T_z / T_p = (5/4)^(-1/4) / sqrt(Gamma(1/2)) = 0.7104 from its moments in closed form.
    let pm = Spectrum::pierson_moskowitz(3.0, 9.7).unwrap();
    let exact = 1.25f64.powf(-0.25) / PI.sqrt().sqrt();
    assert!(
        (pm.tz() / 9.7 / exact - 1.0).abs() < 1e-3,
        "{}",
        pm.tz() / 9.7
    );
    let (s, limit) = pm.steepness();
    assert!(s < 0.5 * limit, "{s} {limit}");
    let long = Spectrum::pierson_moskowitz(3.0, 20.0).unwrap();
    assert_eq!(long.steepness().1, 1.0 / 15.0);
}
