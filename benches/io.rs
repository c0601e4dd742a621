//! Live sensor input (tac-io): decoding a frame of each protocol byte by byte, and the
//! predictor's work per tick (`MotionInput::tick`: predict to the tick, eta_dot to nu) in f64
//! and f32, beside the leanest hold a user would write (copy the newest sample, no rates).
//! Run: `cargo bench -p tac-benches --bench io`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tac_io::{Decoder, MAX_FRAME, MotionInput, Mounting, PredictorConfig, RollConvention, Wire};
use tac_kinematics::Real;

/// 64 vessel poses, written as `wire` frames.
fn frames(wire: Wire) -> Vec<Vec<u8>> {
    let m = Mounting {
        lever_arm_b: [8.0, 3.0, -10.0],
        ..Mounting::default()
    };
    (0..64)
        .map(|i| {
            let t = f64::from(i) * 0.1;
            let eta = [
                0.3 * t.sin(),
                0.2 * t.cos(),
                0.8 * (0.6 * t).sin(),
                0.03 * t.sin(),
                0.02 * t.cos(),
                0.4,
            ];
            let nu = [0.1, 0.05, 0.5 * (0.6 * t).cos(), 0.01, 0.01, 0.0];
            let mut out = [0u8; MAX_FRAME];
            let n = wire.encode(&m.sensor_view(&eta, &nu), 43_200.0 + t, &mut out);
            out[..n].to_vec()
        })
        .collect()
}

fn decode(c: &mut Criterion) {
    let mut g = c.benchmark_group("io_decode");
    for (name, wire) in [
        ("tss1", Wire::Tss1),
        ("em3000", Wire::Em3000(RollConvention::TaitBryan)),
        ("psxn23", Wire::Psxn23(tac_io::NmeaSettings::default())),
        ("kmbinary", Wire::KmBinary(RollConvention::TaitBryan)),
    ] {
        let fs = frames(wire);
        let mut d = wire.decoder();
        let mut i = 0;
        g.bench_function(name, |b| {
            b.iter(|| {
                i = (i + 1) % fs.len();
                let mut s = None;
                for &byte in black_box(&fs[i]) {
                    s = d.push(byte).or(s);
                }
                s
            })
        });
    }
    g.finish();
}

/// A MotionInput fed 100 Hz KM Binary frames; `tick` timed at 1 kHz in between.
fn input<T: Real>() -> (MotionInput<T>, Vec<f64>) {
    let wire = Wire::KmBinary(RollConvention::TaitBryan);
    let m = Mounting {
        lever_arm_b: [8.0, 3.0, -10.0],
        ..Mounting::default()
    };
    let c = |x: f64| nalgebra::convert::<f64, T>(x);
    let mut input = MotionInput::new(wire.decoder(), m, PredictorConfig::new(c(0.01)), true);
    for (k, f) in frames(wire).iter().enumerate() {
        input.receive(k as f64 * 0.01, f);
    }
    let times = (0..1024).map(|k| 0.63 + k as f64 * 1e-5).collect();
    (input, times)
}

fn tick(c: &mut Criterion) {
    let mut g = c.benchmark_group("io_tick");
    let (in64, t64) = input::<f64>();
    let mut i = 0;
    g.bench_function("predict_f64", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(&in64).tick(black_box(t64[i]))
        })
    });
    let (in32, t32) = input::<f32>();
    g.bench_function("predict_f32", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(&in32).tick(black_box(t32[i]))
        })
    });
    // The leanest alternative: the newest sample held, as a user without a predictor would.
    let held = [0.1f64, 0.2, 0.3, 0.01, 0.02, 0.4];
    g.bench_function("baseline_hold", |b| b.iter(|| black_box(held)));
    g.finish();
}

criterion_group!(benches, decode, tick);
criterion_main!(benches);
