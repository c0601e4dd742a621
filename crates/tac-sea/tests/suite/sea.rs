//! Sea states against closed forms and independent evaluations.

use std::f64::consts::PI;
use tac_sea::*;

/// Trapezoid integral of f over [a, b] with n intervals.
fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    (0..=n)
        .map(|i| f(a + h * i as f64) * if i == 0 || i == n { 0.5 } else { 1.0 })
        .sum::<f64>()
        * h
}

#[test]
fn spectra_have_the_right_energy_and_peak() {
    // Pierson-Moskowitz: m0 = Hs^2 / 16 exactly.
    let pm = Spectrum::pierson_moskowitz(3.0, 9.0).unwrap();
    let m0 = integrate(|w| pm.density(w), 1e-3, 20.0, 200_000);
    assert!((m0 / (9.0 / 16.0) - 1.0).abs() < 1e-3, "{m0}");
    // JONSWAP: A_gamma normalises to within a few percent (DNV's approximation).
    for gamma in [1.0, 2.0, 3.3, 5.0] {
        let j = Spectrum::jonswap(3.0, 9.0, Some(gamma)).unwrap();
        let m0 = integrate(|w| j.density(w), 1e-3, 20.0, 200_000);
        assert!(
            (m0 / (9.0 / 16.0) - 1.0).abs() < 0.03,
            "gamma {gamma}: {m0}"
        );
        // The peak is at omega_p.
        let wp = j.omega_p();
        let (best, _) = (1..4000)
            .map(|i| wp * (0.5 + i as f64 / 4000.0))
            .map(|w| (w, j.density(w)))
            .fold((0.0, 0.0), |b, c| if c.1 > b.1 { c } else { b });
        assert!(
            (best / wp - 1.0).abs() < 0.01,
            "gamma {gamma}: peak at {best}, omega_p {wp}"
        );
    }
    assert_eq!(pm.density(0.0), 0.0);
    assert_eq!(pm.density(-1.0), 0.0);
}

#[test]
fn dnv_gamma_rule() {
    // phi = Tp / sqrt(Hs).
    assert_eq!(dnv_gamma(4.0, 6.0), 5.0); // phi 3.0
    assert!((dnv_gamma(4.0, 8.6) - (5.75f64 - 1.15 * 4.3).exp()).abs() < 1e-12); // phi 4.3
    assert_eq!(dnv_gamma(4.0, 12.0), 1.0); // phi 6.0
    match Spectrum::jonswap(4.0, 8.6, None).unwrap() {
        Spectrum::Jonswap { gamma, .. } => assert!((gamma - 2.2365).abs() < 1e-3),
        other => panic!("{other:?}"),
    }
}

#[test]
fn spreading_integrates_to_one() {
    for s in [1.0, 2.0, 4.0, 15.0, 60.0] {
        let d = CosTwoS::new(s).unwrap();
        let total = integrate(|t| d.density(t), -PI, PI, 100_000);
        assert!((total - 1.0).abs() < 1e-6, "s {s}: {total}");
        assert!(
            d.density(0.0) > d.density(0.5)
                && (d.density(2.0 * PI + 0.3) - d.density(0.3)).abs() < 1e-12
        );
    }
}

/// Over a 3-hour record the realised 4 sqrt(m0) is within 3 % of Hs, long- and short-crested.
#[test]
fn realised_significant_height() {
    for spreading in [None, Some(CosTwoS::new(8.0).unwrap())] {
        let sea = SeaState {
            spectrum: Spectrum::jonswap(3.0, 9.0, None).unwrap(),
            heading: 0.3,
            spreading,
        };
        let d = Discretisation {
            directions: 12,
            ..Discretisation::default()
        };
        let comps = components(&sea, &d, 42).unwrap();
        let mut bank = PhasorBank::new(&comps, 0.5).unwrap();
        let n = 3 * 3600 * 2;
        let (mut sum, mut sum2) = (0.0, 0.0);
        for _ in 0..n {
            let z = bank.elevation();
            sum += z;
            sum2 += z * z;
            bank.step();
        }
        let mean = sum / n as f64;
        let var = sum2 / n as f64 - mean * mean;
        let hs = 4.0 * var.sqrt();
        assert!(
            (hs / 3.0 - 1.0).abs() < 0.03,
            "{spreading:?}: realised Hs {hs}"
        );
    }
}

#[test]
fn records_are_reproducible_from_their_seed() {
    let sea = SeaState {
        spectrum: Spectrum::pierson_moskowitz(2.0, 8.0).unwrap(),
        heading: 0.0,
        spreading: Some(CosTwoS::new(4.0).unwrap()),
    };
    let d = Discretisation::default();
    let (a, b, c) = (
        components(&sea, &d, 7).unwrap(),
        components(&sea, &d, 7).unwrap(),
        components(&sea, &d, 8).unwrap(),
    );
    assert_eq!(a, b);
    assert_ne!(a, c);
    // Frequencies lie inside their bins and are not equally spaced.
    let wp = sea.spectrum.omega_p();
    let dw = (4.0 - 0.5) * wp / 200.0;
    let f: Vec<f64> = a.iter().step_by(24).map(|c| c.omega).collect();
    for (i, w) in f.iter().enumerate() {
        assert!(*w >= 0.5 * wp + dw * i as f64 && *w <= 0.5 * wp + dw * (i + 1) as f64);
    }
    let gaps: Vec<f64> = f.windows(2).map(|w| w[1] - w[0]).collect();
    assert!(gaps.iter().any(|g| (g - gaps[0]).abs() > 1e-3 * dw));
}

/// The recurrence equals direct evaluation of a cos(omega t + phase) after 10^5 steps.
#[test]
fn phasor_recurrence_matches_direct_evaluation() {
    let sea = SeaState {
        spectrum: Spectrum::jonswap(3.0, 9.0, Some(3.3)).unwrap(),
        heading: 0.0,
        spreading: None,
    };
    let comps = components(&sea, &Discretisation::default(), 3).unwrap();
    let dt = 0.01;
    let mut bank = PhasorBank::new(&comps, dt).unwrap();
    for _ in 0..100_000 {
        bank.step();
    }
    let t = bank.time();
    let direct: f64 = comps
        .iter()
        .map(|c| c.amplitude * (c.omega * t + c.phase).cos())
        .sum();
    let scale: f64 = comps.iter().map(|c| c.amplitude).sum();
    assert!(
        (bank.elevation() - direct).abs() < 1e-9 * scale,
        "{} vs {direct}",
        bank.elevation()
    );
}

#[test]
fn bad_sea_states_are_typed_errors() {
    assert!(matches!(
        Spectrum::jonswap(-1.0, 9.0, None),
        Err(SeaStateError::OutOfRange { field: "hs", .. })
    ));
    assert!(matches!(
        Spectrum::jonswap(3.0, f64::NAN, None),
        Err(SeaStateError::OutOfRange { field: "tp", .. })
    ));
    assert!(matches!(
        Spectrum::jonswap(3.0, 9.0, Some(0.5)),
        Err(SeaStateError::OutOfRange { field: "gamma", .. })
    ));
    assert!(matches!(
        CosTwoS::new(0.0),
        Err(SeaStateError::OutOfRange {
            field: "spreading_s",
            ..
        })
    ));
    let sea = SeaState {
        spectrum: Spectrum::pierson_moskowitz(1.0, 8.0).unwrap(),
        heading: 0.0,
        spreading: None,
    };
    let bad = Discretisation {
        frequencies: 0,
        ..Discretisation::default()
    };
    assert!(matches!(
        components(&sea, &bad, 1),
        Err(SeaStateError::OutOfRange {
            field: "frequencies",
            ..
        })
    ));
    assert!(matches!(
        PhasorBank::new(&[], 0.0),
        Err(SeaStateError::OutOfRange { field: "dt", .. })
    ));
    assert!(
        Spectrum::jonswap(3.0, 9.0, Some(0.5))
            .unwrap_err()
            .to_string()
            .contains("gamma")
    );
}
