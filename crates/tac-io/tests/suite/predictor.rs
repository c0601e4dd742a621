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

/// Worst and RMS prediction error at 1 kHz ticks over [100, 400] s of a pitch-like channel
/// (the irregular sea scaled to about 1 deg) from a precise sensor (KM Binary's resolution:
/// angles to 5e-8 rad, rates to 1e-5 rad/s) at 100 Hz, 10 ms late, whose samples reach the
/// predictor `late(k)` s after their nominal arrival.
fn pitch_errors(late: impl Fn(u64) -> f64) -> (f64, f64) {
    let cfg = PredictorConfig {
        sigma_angle: 5e-8,
        sigma_rate: 1e-5,
        ..PredictorConfig::new(0.01)
    };
    let mut p = Predictor::new(cfg);
    let (mut worst, mut sum, mut n) = (0.0f64, 0.0, 0.0);
    let mut k = 0u64;
    for tick in 0..400_000u64 {
        let t = tick as f64 * 1e-3;
        // Every sample whose arrival falls in this tick, in order.
        while (k as f64) * 0.01 + 0.01 + late(k) <= t {
            let (x, v) = sea(k as f64 * 0.01);
            let arrival = k as f64 * 0.01 + 0.01 + late(k);
            p.update(
                arrival,
                &[None, None, None, None, Some(0.02 * x), None],
                &[None, None, None, None, Some(0.02 * v), None],
            );
            k += 1;
        }
        if t >= 100.0 {
            let e = p.predict(t).eta[4] - 0.02 * sea(t).0;
            worst = worst.max(e.abs());
            sum += e * e;
            n += 1.0;
        }
    }
    (worst, (sum / n).sqrt())
}

#[test]
fn a_precise_sensor_s_samples_bunched_by_the_link_do_not_derail_the_prediction() {
    // Regression (the live runner against the rig on a loaded host, KM Binary): a sample
    // delayed by the link arrives 0.2 ms before the next one; with the arrival taken as
    // exact, the 10 ms of motion between the two looked like 0.2 ms of it, the position's
    // gain turned it into a rate of 0.3-0.4 rad/s, the gate then refused the sensor's true
    // rate and every sample after it for the second before re-acquisition, and the TAC,
    // "compensating", followed a pitch 0.2 rad off: e_c RMS 0.13-1.3 m against 10 mm.
    let on_time = pitch_errors(|_| 0.0);
    // Every 37th sample 9.8 ms late, the others up to 1.5 ms late (the scheduler's jitter).
    let bunched = pitch_errors(|k| {
        if k % 37 == 0 {
            0.0098
        } else {
            0.0015 * ((k as f64 * 0.618_034).fract())
        }
    });
    assert!(on_time.0 < 2e-4, "on time: worst {} rad", on_time.0);
    assert!(
        bunched.0 < 1e-3 && bunched.1 < 2.0 * on_time.1 + 5e-5,
        "bunched: worst {} rad, RMS {} (on time: RMS {})",
        bunched.0,
        bunched.1,
        on_time.1
    );
}
