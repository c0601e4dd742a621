//! Workspace (paper section 6): build time of the paper's grid hull for each step h and of the
//! boundary-sampling hull (FPK of the joint box's faces), their volumes printed in the same
//! run for the accuracy comparison; runtime `contains` and `project` latency of the committed
//! conservative hull, and each reference's projection time (`each`: p50, p99, max). Run:
//! `cargo bench -p tac-benches --bench workspace`.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
use parry3d_f64::math::Vector3 as PVec;
use parry3d_f64::transformation::try_convex_hull;
use std::hint::black_box;
use std::time::Instant;
use tac_benches::POSES;
use tac_kinematics::TacGeometry;
use tac_kinematics::workspace::table4;
use tac_workspace::{ConservativeParams, boundary_samples, conservative_hull, grid_hull};

fn faces_hull(g: &TacGeometry<f64>, n: usize) -> usize {
    let s = boundary_samples(g, n).map(|b| b.points).unwrap_or_default();
    let pts: Vec<PVec> = s.iter().map(|p| PVec::new(p.x, p.y, p.z)).collect();
    try_convex_hull(&pts).map(|(v, _)| v.len()).unwrap_or(0)
}

fn build(c: &mut Criterion) {
    let g = TacGeometry::<f64>::table4();
    // Accuracy, once: the hull volume each method finds (the true convex hull of the workspace
    // is the limit; the exact reachable volume is about 253 m^3).
    for h in [0.2, 0.1, 0.05] {
        if let Ok(hull) = grid_hull(&g, h) {
            println!(
                "accuracy: paper grid h = {h} m: hull volume {:.2} m^3, {} vertices",
                hull.volume,
                hull.vertices.len()
            );
        }
    }
    let mut group = c.benchmark_group("workspace_build");
    group.sample_size(10);
    for h in [0.2, 0.1, 0.05] {
        group.bench_function(format!("paper_grid_h{h}"), |b| {
            b.iter(|| grid_hull(black_box(&g), h).map(|h| h.volume))
        });
    }
    for n in [50, 100] {
        group.bench_function(format!("boundary_faces_{n}_per_edge"), |b| {
            b.iter(|| faces_hull(black_box(&g), n))
        });
    }
    group.bench_function("conservative_table4", |b| {
        b.iter(|| {
            conservative_hull(black_box(&g), &ConservativeParams::table4())
                .map(|h| h.polytope.volume())
        })
    });
    group.finish();
}

/// `POSES` points on rays from the home in fixed pseudo-random directions, at `scale(k)`
/// times the hull's radius along the ray plus `offset(k)` m.
fn ray_points(scale: impl Fn(f64) -> f64, offset: impl Fn(f64) -> f64) -> Vec<Vector3<f64>> {
    let hull = table4::hull();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    (0..POSES)
        .map(|k| {
            let u = (k as f64 + 0.5) / POSES as f64;
            // Fibonacci sphere directions.
            let z = 1.0 - 2.0 * u;
            let phi = 2.399_963_229_728_653 * k as f64;
            let dir = Vector3::new(
                z,
                (1.0 - z * z).sqrt() * phi.cos(),
                (1.0 - z * z).sqrt() * phi.sin(),
            );
            home + dir * (hull.ray_exit(&home, &dir) * scale(u) + offset(u))
        })
        .collect()
}

fn runtime(c: &mut Criterion) {
    let hull = table4::hull();
    let hull32 = table4::hull_f32();
    // Mixed: 0.5 .. 1.5 of the radius (about half inside); near: 0 .. 0.3 m outside (a
    // saturated reference); far: 0.5 .. 3 m outside.
    let mixed = ray_points(|u| 0.5 + (97.0 * u).fract(), |_| 0.0);
    let near = ray_points(|_| 1.0, |u| 1e-6 + 0.3 * (89.0 * u).fract());
    let far = ray_points(|_| 1.0, |u| 0.5 + 2.5 * (83.0 * u).fract());
    let inside = mixed.iter().filter(|p| hull.contains(p)).count();
    println!("runtime inputs: mixed {inside} of {POSES} inside; near and far all outside");
    let mixed32: Vec<Vector3<f32>> = mixed.iter().map(|p| p.map(|x| x as f32)).collect();
    let near32: Vec<Vector3<f32>> = near.iter().map(|p| p.map(|x| x as f32)).collect();
    let mut i = 0;
    let mut next = move || {
        i = (i + 1) & (POSES - 1);
        i
    };
    let mut group = c.benchmark_group("workspace_runtime");
    group.bench_function("contains_f64", |b| {
        b.iter(|| hull.contains(black_box(&mixed[next()])))
    });
    group.bench_function("contains_f32", |b| {
        b.iter(|| hull32.contains(black_box(&mixed32[next()])))
    });
    group.bench_function("signed_distance_mixed_f64", |b| {
        b.iter(|| hull.signed_distance(black_box(&mixed[next()])))
    });
    group.bench_function("project_near_f64", |b| {
        b.iter(|| hull.project(black_box(&near[next()])))
    });
    group.bench_function("project_near_f32", |b| {
        b.iter(|| hull32.project(black_box(&near32[next()])))
    });
    group.bench_function("project_far_f64", |b| {
        b.iter(|| hull.project(black_box(&far[next()])))
    });
    group.bench_function("baseline_load", |b| b.iter(|| black_box(mixed[next()])));
    group.finish();
}

/// Every reference on its own (issue 19: projection within 500 ns for every reference): each
/// reference's time is the median over 101 rounds of 16 calls; prints p50, p99 and max over
/// the near and the far set.
fn each(_: &mut Criterion) {
    let hull = table4::hull();
    let near = ray_points(|_| 1.0, |u| 1e-6 + 0.3 * (89.0 * u).fract());
    let far = ray_points(|_| 1.0, |u| 0.5 + 2.5 * (83.0 * u).fract());
    for (name, set) in [("near", &near), ("far", &far)] {
        let mut per: Vec<f64> = set
            .iter()
            .map(|p| {
                let mut rounds: Vec<f64> = (0..101)
                    .map(|_| {
                        let t0 = Instant::now();
                        for _ in 0..16 {
                            black_box(hull.project(black_box(p)));
                        }
                        t0.elapsed().as_nanos() as f64 / 16.0
                    })
                    .collect();
                rounds.sort_by(f64::total_cmp);
                rounds[50]
            })
            .collect();
        per.sort_by(f64::total_cmp);
        let at = |q: f64| per[((per.len() - 1) as f64 * q) as usize];
        println!(
            "project_{name}_f64 per reference over {}: p50 {:.0} ns, p99 {:.0} ns, max {:.0} ns",
            per.len(),
            at(0.5),
            at(0.99),
            at(1.0)
        );
    }
}

criterion_group!(benches, build, runtime, each);
criterion_main!(benches);
