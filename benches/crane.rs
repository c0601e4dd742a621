//! Latency of the crane's forward kinematics T_t^b and geometric Jacobian J_beta (Table 4
//! crane), f64, ns per call. Run: `cargo bench -p tac-benches --bench crane`.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
use std::hint::black_box;
use tac_benches::POSES;
use tac_kinematics::Real;
use tac_kinematics::crane::ElbowCrane;

fn crane(c: &mut Criterion) {
    let crane = ElbowCrane::<f64>::table4();
    // Poses spread around the eq. (60) pose: slew +-1 rad, luff and jib +-0.5 rad.
    let betas: Vec<Vector3<f64>> = (0..POSES)
        .map(|k| {
            let u = k as f64 / POSES as f64;
            ElbowCrane::eq60_pose()
                + Vector3::new(
                    (7.0 * u).sin(),
                    0.5 * (11.0 * u).sin(),
                    0.5 * (13.0 * u).cos(),
                )
        })
        .collect();
    let mut i = 0;
    let mut next = move || {
        i = (i + 1) & (POSES - 1);
        i
    };
    let mut group = c.benchmark_group("crane_f64");
    group.bench_function("forward", |b| {
        b.iter(|| crane.forward(black_box(&betas[next()])))
    });
    group.bench_function("jacobian", |b| {
        b.iter(|| crane.jacobian(black_box(&betas[next()])))
    });
    // The pose and Jacobian the control step takes, closed form, against the generic DH
    // chain's products it replaced (same crane, same poses).
    group.bench_function("forward_and_jacobian", |b| {
        b.iter(|| crane.forward_and_jacobian(black_box(&betas[next()])))
    });
    group.bench_function("forward_and_jacobian_dh_chain", |b| {
        b.iter(|| {
            crane
                .chain()
                .forward_and_jacobian(black_box(&betas[next()]))
        })
    });
    group.bench_function("baseline_load", |b| b.iter(|| black_box(betas[next()])));
    // The floor: the three sin_cos any closed-form FK of three revolute joints needs.
    group.bench_function("baseline_3_sin_cos", |b| {
        b.iter(|| black_box(betas[next()]).map(|x| x.sin_cos()))
    });
    // The same with libm's sincos, which the closed form calls in f64 (`Real::sin_cos_fast`).
    group.bench_function("baseline_3_sin_cos_libm", |b| {
        b.iter(|| black_box(betas[next()]).map(Real::sin_cos_fast))
    });
    group.finish();
}

criterion_group!(benches, crane);
criterion_main!(benches);
