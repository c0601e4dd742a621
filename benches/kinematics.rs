//! Latency of IPK, FPK, J and J^-1 (Table 4 geometry), in f64 and f32, ns per call.
//! Run: `cargo bench -p tac-benches --bench kinematics`; results and machine in RESULTS.md.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
use std::hint::black_box;
use tac_benches::{POSES, poses};
use tac_kinematics::{Arm, Real, TacGeometry};

/// The leanest IPK a user would write from eqs. (12)-(15): per arm, the point in the arm's
/// plane, the quadratic's coefficients, one square root and one arctangent of the knee-out
/// half-angle tangent; no reachability, limit or assembly-mode checks. Same math library as
/// the crate (nalgebra's, `libm`), so the ratio is the checks' and the robust forms' cost.
struct LeanIpk<T: Real> {
    /// (cos, sin) of each arm frame's angle, from R_{t_i}^t.
    arms: [(T, T); 3],
    a: T,
    l_a: T,
    l_r: T,
}

impl<T: Real> LeanIpk<T> {
    fn new(g: &TacGeometry<T>) -> Self {
        let cs = |arm| {
            let r = g.r_ti_t(arm);
            (r[(1, 1)], r[(2, 1)])
        };
        Self {
            arms: [cs(Arm::One), cs(Arm::Two), cs(Arm::Three)],
            a: g.a(),
            l_a: g.l_a(),
            l_r: g.l_r(),
        }
    }

    #[inline(always)]
    fn ipk(&self, p: &Vector3<T>) -> Vector3<T> {
        let two: T = nalgebra::convert(2.0);
        let arm = |(co, si): (T, T)| {
            let dy = co * p.y + si * p.z - self.a;
            let z = -si * p.y + co * p.z;
            let (e, f) = (two * self.l_a * dy, -two * self.l_a * p.x);
            let g = p.x * p.x + dy * dy + z * z + self.l_a * self.l_a - self.l_r * self.l_r;
            two * ((-f - (e * e + f * f - g * g).sqrt()) / (g - e)).atan()
        };
        Vector3::new(arm(self.arms[0]), arm(self.arms[1]), arm(self.arms[2]))
    }

    /// The lean IPK with the assembly-mode test a user would add to it.
    #[inline(always)]
    fn ipk_assembled(&self, p: &Vector3<T>) -> Option<Vector3<T>> {
        let alpha = self.ipk(p);
        self.in_tac_mode(p, &alpha).then_some(alpha)
    }

    /// Whether `p` is the TAC's point of the knees at `alpha` (three sin_cos), not the mirror
    /// one: det[c_i - p] of the opposite sign to det[(y_i, z_i, 1)].
    #[inline(always)]
    fn in_tac_mode(&self, p: &Vector3<T>, alpha: &Vector3<T>) -> bool {
        let knee = |(co, si): (T, T), a: T| {
            let (s, c) = a.sin_cos();
            let r = self.a - self.l_a * c;
            Vector3::new(self.l_a * s, co * r, si * r)
        };
        let k = [
            knee(self.arms[0], alpha.x),
            knee(self.arms[1], alpha.y),
            knee(self.arms[2], alpha.z),
        ];
        let det = |a: Vector3<T>, b: Vector3<T>, c: Vector3<T>| a.dot(&b.cross(&c));
        let d = det(k[0] - p, k[1] - p, k[2] - p);
        let one = T::one();
        let w = det(
            Vector3::new(k[0].y, k[0].z, one),
            Vector3::new(k[1].y, k[1].z, one),
            Vector3::new(k[2].y, k[2].z, one),
        );
        d * w <= T::zero()
    }
}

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
    let lean = LeanIpk::new(&g);
    // The lean form divides by g - e, which cancels near some poses: in f32 it is off by up
    // to about 5e-4 rad there (the crate takes the other, equal quotient for that reason), so
    // the check only asks that it computes the same function.
    let tol = T::default_epsilon().sqrt() * nalgebra::convert::<f64, T>(30.0);
    for p in &points {
        let (want, got) = (g.ipk(p).expect("poses are reachable"), lean.ipk(p));
        assert!(
            (want - got).amax() < tol,
            "the baseline computes IPK at {p:?}"
        );
    }
    group.bench_function("baseline_lean_ipk", |b| {
        b.iter(|| lean.ipk(black_box(&points[next()])))
    });
    for p in &points {
        let alpha = g.ipk(p).expect("reachable");
        assert!(
            lean.ipk_assembled(p).is_some(),
            "the poses are in the TAC's mode: {p:?}"
        );
        // The mirror of the TCP through the knees' plane meets the same knees: the test must
        // tell it apart.
        let k: Vec<Vector3<T>> = [Arm::One, Arm::Two, Arm::Three]
            .into_iter()
            .zip(alpha.iter())
            .map(|(arm, &a)| g.knee_t(arm, a))
            .collect();
        let n = (k[1] - k[0]).cross(&(k[2] - k[0])).normalize();
        let mirror = p - n * (nalgebra::convert::<f64, T>(2.0) * n.dot(&(p - k[0])));
        assert!(
            !lean.in_tac_mode(&mirror, &alpha),
            "the mirror of {p:?} is refused"
        );
    }

    group.bench_function("baseline_lean_ipk_assembly", |b| {
        b.iter(|| lean.ipk_assembled(black_box(&points[next()])))
    });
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

/// The batch IPK per point beside the scalar one on the same 1024 points, in one run (item
/// "batch IPK >= 2.5x faster per point"): each iteration solves all 1024.
fn bench_batch(c: &mut Criterion) {
    let g = TacGeometry::<f64>::table4();
    let (_, points) = poses(&g);
    let rows: Vec<[f64; 3]> = points.iter().map(|p| (*p).into()).collect();
    let (mut alpha, mut ok) = (vec![[0.0; 3]; POSES], vec![false; POSES]);
    g.ipk_many(&rows, &mut alpha, &mut ok);
    assert!(ok.iter().all(|&k| k), "poses are reachable");
    let mut group = c.benchmark_group("kinematics_batch_f64");
    group.throughput(criterion::Throughput::Elements(POSES as u64));
    group.bench_function("ipk_many_1024", |b| {
        b.iter(|| g.ipk_many(black_box(&rows), &mut alpha, &mut ok))
    });
    group.bench_function("ipk_scalar_1024", |b| {
        b.iter(|| {
            for (p, a) in rows.iter().zip(alpha.iter_mut()) {
                if let Ok(v) = g.ipk(&Vector3::from(*black_box(p))) {
                    *a = v.into();
                }
            }
        })
    });
    group.finish();
}

fn kinematics(c: &mut Criterion) {
    bench_float::<f64>(c, "f64");
    bench_float::<f32>(c, "f32");
    bench_batch(c);
}

criterion_group!(benches, kinematics);
criterion_main!(benches);
