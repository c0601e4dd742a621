//! One flipped bit on the sensor link (issue 31): every bit of every byte of one frame, in each
//! protocol, against a twin stream without the flip. Before the decoders' envelope and the
//! predictor's gate, a TSS1 digit '0' -> '8' moved eta by 88 m and a KM Binary heave of 5 km by
//! 303 m, for about 10 s.

use tac_io::{
    MAX_FRAME, MotionInput, Mounting, NmeaSettings, PredictorConfig, RollConvention, Wire,
};

const RATE_HZ: f64 = 20.0;

/// The vessel's motion at t: an irregular-enough sea of three components per degree of freedom.
fn vessel(t: f64) -> ([f64; 6], [f64; 6]) {
    let w = [0.55, 0.71, 0.93];
    let amp = [0.6, 0.5, 1.2, 0.05, 0.03, 0.02];
    let mut eta = [0.0; 6];
    let mut rate = [0.0; 6];
    for k in 0..6 {
        for (i, wi) in w.iter().enumerate() {
            let ph = 0.7 * (k * 3 + i) as f64;
            eta[k] += amp[k] / 3.0 * (wi * t + ph).sin();
            rate[k] += amp[k] / 3.0 * wi * (wi * t + ph).cos();
        }
    }
    eta[5] += 0.4;
    // nu from eta_dot at these small angles: body rates ~ Euler rates to first order is not
    // good enough for KM Binary's rates, so take them exactly from the inverse of eq. (53).
    let nu = {
        use nalgebra::Vector3;
        use tac_kinematics::frames::{euler_rate_matrix_inverse, r_b_n};
        let v = r_b_n(eta[3], eta[4], eta[5]).transpose() * Vector3::new(rate[0], rate[1], rate[2]);
        let o = euler_rate_matrix_inverse(eta[3], eta[4]) * Vector3::new(rate[3], rate[4], rate[5]);
        [v.x, v.y, v.z, o.x, o.y, o.z]
    };
    (eta, nu)
}

fn frame(wire: &Wire, m: &Mounting, t: f64) -> Vec<u8> {
    let (eta, nu) = vessel(t);
    let mut out = [0u8; MAX_FRAME];
    let n = wire.encode(&m.sensor_view(&eta, &nu), 43_200.0 + t, &mut out);
    out[..n].to_vec()
}

/// Ticks at 100 Hz between frames; the largest |eta_a - eta_b| over them, position (m) and
/// angles (rad).
fn deviation(a: &MotionInput<f64>, b: &MotionInput<f64>, t: f64) -> (f64, f64) {
    let (mut dp, mut da) = (0.0f64, 0.0f64);
    for j in 0..5 {
        let tk = t + f64::from(j) * 0.01;
        let (ea, eb) = (a.tick(tk).eta, b.tick(tk).eta);
        for k in 0..6 {
            assert!(eb[k].is_finite());
            let d = if ea[k].is_nan() {
                0.0
            } else {
                (ea[k] - eb[k]).abs()
            };
            if k < 3 {
                dp = dp.max(d);
            } else {
                da = da.max(d);
            }
        }
    }
    (dp, da)
}

#[test]
fn one_flipped_bit_moves_the_vessel_estimate_by_at_most_the_gate() {
    let st = NmeaSettings::default();
    let wires = [
        Wire::Tss1,
        Wire::Em3000(RollConvention::TaitBryan),
        Wire::Pashr(st),
        Wire::Psxn23(st),
        Wire::KmBinary(RollConvention::TaitBryan),
    ];
    let m = Mounting::default();
    for wire in wires {
        let clean_input = || MotionInput::new(wire.decoder(), m, PredictorConfig::new(0.0), true);
        let mut twin = clean_input();
        // 60 s of clean data to fit the filter.
        let warm = (60.0 * RATE_HZ) as u32;
        for i in 0..warm {
            let t = f64::from(i) / RATE_HZ;
            twin.receive(t, &frame(&wire, &m, t));
        }
        let t_flip = f64::from(warm) / RATE_HZ;
        let hit = frame(&wire, &m, t_flip);
        let (mut worst_p, mut worst_a, mut refused) = (0.0f64, 0.0f64, 0u32);
        let mut after_twin = twin.clone();
        after_twin.receive(t_flip, &hit);
        for byte in 0..hit.len() {
            for bit in 0..8 {
                let mut flipped = hit.clone();
                flipped[byte] ^= 1 << bit;
                let (mut a, mut b) = (twin.clone(), after_twin.clone());
                a.receive(t_flip, &flipped);
                refused += u32::from(a.counters().frames == twin.counters().frames)
                    + a.predictor().rejected()
                    - twin.predictor().rejected();
                // 5 s after the flip.
                for i in 0..(5.0 * RATE_HZ) as u32 {
                    let t = t_flip + f64::from(i) / RATE_HZ;
                    let (dp, da) = deviation(&a, &b, t);
                    worst_p = worst_p.max(dp);
                    worst_a = worst_a.max(da);
                    let next = t + 1.0 / RATE_HZ;
                    let f = frame(&wire, &m, next);
                    a.receive(next, &f);
                    b.receive(next, &f);
                }
            }
        }
        println!(
            "{wire:?}: {} flips, {refused} refused; eta moved at most {:.1} mm, {:.4} deg",
            hit.len() * 8,
            worst_p * 1e3,
            worst_a.to_degrees()
        );
        // Measured: TSS1 and EM3000 27.2 mm (their 1 cm heave: a flip within the gate's five
        // standard deviations passes), 0.32 and 0.11 deg; the NMEA sentences (checksummed)
        // 1.6 mm and 0.0017 deg; KM Binary 16.0 mm and 0.058 deg.
        assert!(
            worst_p <= 0.04,
            "{wire:?}: a flipped bit moved eta by {worst_p} m"
        );
        assert!(
            worst_a <= 0.4f64.to_radians(),
            "{wire:?}: {} deg",
            worst_a.to_degrees()
        );
    }
}
