//! Latency of IPK, FPK, J and J^-1 (Table 4 geometry), in f64 and f32, ns per call.
//! Run: `cargo bench -p tac-benches --bench kinematics`; results and machine in RESULTS.md.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tac_benches::{POSES, poses};
use tac_kinematics::{Real, TacGeometry};

fn bench_float<T: Real>(c: &mut Criterion, name: &str) {
    let g = TacGeometry::<T>::table4();
    let (alphas, points) = poses(&g);
    let mut group = c.benchmark_group(format!("kinematics_{name}"));
    let mut i = 0;
    let mut next = move || {
        i = (i + 1) & (POSES - 1);
        i
    };
    group.bench_function("ipk", |b| b.iter(|| g.ipk(black_box(&points[next()]))));
    group.bench_function("fpk", |b| b.iter(|| g.fpk(black_box(&alphas[next()]))));
    group.bench_function("jacobian", |b| {
        b.iter(|| {
            let k = next();
            g.jacobian(black_box(&points[k]), black_box(&alphas[k]))
        })
    });
    group.bench_function("inverse_jacobian", |b| {
        b.iter(|| {
            let k = next();
            g.inverse_jacobian(black_box(&points[k]), black_box(&alphas[k]))
        })
    });
    // Baseline in the same run: the cost of fetching an input and passing it through black_box.
    group.bench_function("baseline_load", |b| b.iter(|| black_box(points[next()])));
    group.finish();
}

fn kinematics(c: &mut Criterion) {
    bench_float::<f64>(c, "f64");
    bench_float::<f32>(c, "f32");
}

criterion_group!(benches, kinematics);
criterion_main!(benches);
