//! The predictor against the motion it predicts, computed independently (sums of sinusoids
//! evaluated in closed form), and against holding the latest sample.

use tac_io::{Predictor, PredictorConfig};

/// A JONSWAP-like irregular heave record: 60 components between 0.3 and 1.6 rad/s.
fn sea(t: f64) -> (f64, f64) {
    let (mut x, mut v) = (0.0, 0.0);
    for i in 0..60 {
        let w = 0.3 + 1.3 * (i as f64 + 0.5) / 60.0;
        let s = (-1.25 * (0.65f64 / w).powi(4)).exp() / w.powi(5);
        let a = (2.0 * s * 1.3 / 60.0).sqrt() * 0.6;
        let ph = (i as f64 * 2.399_963).rem_euclid(std::f64::consts::TAU);
        x += a * (w * t + ph).cos();
        v -= a * w * (w * t + ph).sin();
    }
    (x, v)
}

/// RMS error at 1 kHz ticks over [100, 400] s of the prediction and of holding the latest
/// sample, for samples every `every` ms, `latency` s late; rates sent or not.
fn errors(every: u64, latency: f64, rates: bool) -> (f64, f64, f64) {
    let mut p = Predictor::new(PredictorConfig::new(latency));
    let (mut e_p, mut e_h, mut e_v, mut n) = (0.0, 0.0, 0.0, 0.0);
    let mut held = 0.0;
    for k in 0..400_000u64 {
        let t = k as f64 * 1e-3;
        if k % every == 0 && t >= latency {
            let (x, v) = sea(t - latency);
            p.update(
                t,
                &[None, None, Some(x), None, None, None],
                &[None, None, rates.then_some(v), None, None, None],
            );
            held = x;
        }
        if t >= 100.0 {
            let (x, v) = sea(t);
            let est = p.predict(t);
            e_p += (est.eta[2] - x).powi(2);
            e_v += (est.eta_dot[2] - v).powi(2);
            e_h += (held - x).powi(2);
            n += 1.0;
        }
    }
    ((e_p / n).sqrt(), (e_h / n).sqrt(), (e_v / n).sqrt())
}

#[test]
fn bridges_20_ms_and_100_hz_in_an_irregular_sea() {
    let (hs, _) = (
        4.0 * (0..200_000)
            .map(|k| sea(k as f64 * 0.01).0.powi(2))
            .sum::<f64>()
            .div_euclid(1.0)
            .max(0.0)
            .sqrt()
            / (200_000f64).sqrt(),
        (),
    );
    let (pred, hold, vel) = errors(10, 0.020, false);
    eprintln!(
        "Hs {hs:.2} m: predicted {:.2} mm, held {:.2} mm RMS, rate {:.2} mm/s",
        pred * 1e3,
        hold * 1e3,
        vel * 1e3
    );
    assert!(
        pred < 0.05 * hold,
        "prediction {pred} against holding {hold}"
    );
    let (pred_r, _, vel_r) = errors(10, 0.020, true);
    assert!(
        pred_r <= pred * 1.05 && vel_r < vel,
        "rates help: {pred_r} {vel_r}"
    );
}

#[test]
fn learns_the_frequency_of_a_swell() {
    let w = 0.55;
    let mut p = Predictor::new(PredictorConfig::new(0.01));
    for k in 0..30_000 {
        let t = k as f64 * 0.01;
        let s = t - 0.01;
        p.update(
            t,
            &[None, None, None, Some(0.05 * (w * s).sin()), None, None],
            &[None; 6],
        );
    }
    // One period ahead is beyond the capped horizon; a quarter period inside it checks omega.
    let t = 300.0;
    let est = p.predict(t);
    assert!(
        (est.eta[3] - 0.05 * (w * t).sin()).abs() < 1e-4,
        "{} {}",
        est.eta[3],
        0.05 * (w * t).sin()
    );
    assert!((est.eta_dot[3] - 0.05 * w * (w * t).cos()).abs() < 1e-4);
}

#[test]
fn heading_through_north_stays_continuous() {
    let mut p = Predictor::new(PredictorConfig::new(0.0));
    let mut last = None;
    for k in 0..2000 {
        let t = k as f64 * 0.01;
        // Turning at 2 deg/s through north: 350 deg .. 30 deg.
        let psi = (350.0 + 2.0 * t).rem_euclid(360.0).to_radians();
        p.update(t, &[None, None, None, None, None, Some(psi)], &[None; 6]);
        let est = p.predict(t + 0.005);
        assert!(est.eta[5] >= -std::f64::consts::PI && est.eta[5] < std::f64::consts::PI);
        if k > 500 {
            assert!(
                (est.eta_dot[5] - 2f64.to_radians()).abs() < 0.2f64.to_radians(),
                "rate {} at {t}",
                est.eta_dot[5].to_degrees()
            );
        }
        last = Some(est);
    }
    assert!(last.is_some());
}

#[test]
fn stops_predicting_beyond_its_horizon() {
    let mut p = Predictor::new(PredictorConfig::new(0.0));
    for k in 0..1000 {
        let t = k as f64 * 0.01;
        p.update(
            t,
            &[Some((0.6 * t).sin()), None, None, None, None, None],
            &[None; 6],
        );
    }
    let a = p.predict(9.99 + 0.5);
    let b = p.predict(9.99 + 60.0);
    assert_eq!(a, b);
    assert!(
        !p.update(5.0, &[Some(0.0), None, None, None, None, None], &[None; 6]),
        "old samples ignored"
    );
}

#[test]
fn an_f32_predictor_keeps_its_horizon_after_hours() {
    // Regression: with times in f32, at t = 5 h the clock's resolution is 2 ms and a 5 ms
    // horizon came out as 4 or 6 ms. Times are f64 for every scalar type now.
    let mut p = Predictor::<f32>::new(PredictorConfig::new(0.0));
    let t0 = 5.0 * 3600.0;
    let w = 0.7f64;
    for k in 0..6000 {
        let t = t0 + k as f64 * 0.01;
        p.update(
            t,
            &[
                None,
                None,
                Some((0.8 * (w * t).sin()) as f32),
                None,
                None,
                None,
            ],
            &[None; 6],
        );
    }
    let t = t0 + 5999.0 * 0.01;
    let est = p.predict(t + 0.005);
    assert!(
        (est.horizon - 0.005).abs() < 1e-6,
        "horizon {}",
        est.horizon
    );
    let truth = 0.8 * (w * (t + 0.005)).sin();
    assert!(
        (f64::from(est.eta[2]) - truth).abs() < 5e-4,
        "{} against {truth}",
        est.eta[2]
    );
}
