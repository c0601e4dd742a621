//! The SIMD batch kernels against the scalar IPK and FPK (feature `batch`).
#![cfg(feature = "batch")]

use nalgebra::Vector3;
use proptest::prelude::*;
use tac_kinematics::TacGeometry;

fn check(g: &TacGeometry<f64>, points: &[[f64; 3]]) {
    let mut alpha = vec![[0.0; 3]; points.len()];
    let mut ok = vec![false; points.len()];
    g.ipk_many(points, &mut alpha, &mut ok);
    for (i, p) in points.iter().enumerate() {
        match g.ipk(&Vector3::from(*p)) {
            Ok(a) => {
                assert!(ok[i], "row {i} {p:?} rejected, scalar {a}");
                assert!((Vector3::from(alpha[i]) - a).amax() < 1e-12, "row {i}");
            }
            Err(e) => {
                assert!(!ok[i], "row {i} {p:?} accepted, scalar {e:?}");
                assert!(alpha[i].iter().all(|x| x.is_nan()));
            }
        }
    }
}

/// The AVX path (taken on CPUs with AVX2 and FMA) and the SSE2 path give the same bits, NaN
/// rows and flags included, on points in, around and far beyond the workspace.
#[test]
fn batch_paths_agree_bit_for_bit() {
    let g = TacGeometry::<f64>::table4();
    let mut points = Vec::new();
    for i in 0..60 {
        for j in 0..60 {
            let (u, v) = (i as f64 / 59.0, j as f64 / 59.0);
            points.push([1.0 + 10.0 * u, -7.0 + 14.0 * v, 7.0 - 14.0 * (u * v).sqrt()]);
        }
    }
    points.extend([
        [f64::NAN, 0.0, 0.0],
        [f64::INFINITY, 1.0, 2.0],
        [7.0, 0.0, 0.0],
    ]);
    type Kernel<'a> = &'a dyn Fn(&[[f64; 3]], &mut [[f64; 3]], &mut [bool]);
    let run = |f: Kernel| {
        let (mut a, mut ok) = (vec![[0.0; 3]; points.len()], vec![false; points.len()]);
        f(&points, &mut a, &mut ok);
        (
            a.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>(),
            ok,
        )
    };
    let fast = run(&|p, a, k| g.ipk_many(p, a, k));
    let sse2 = run(&|p, a, k| g.ipk_many_sse2(p, a, k));
    assert!(
        fast.1.iter().filter(|&&k| k).count() > 500,
        "some points are reachable"
    );
    assert_eq!(fast, sse2);
}

/// Joint-box angles (and some outside it), their FPK, points around and beyond the workspace,
/// non-finite rows and ragged lengths: the batch decides and computes as the scalar code.
#[test]
fn batch_matches_scalar() {
    let g = TacGeometry::<f64>::table4();
    let mut points = Vec::new();
    let mut alphas = Vec::new();
    let n = 21;
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let t = |m: usize| -1.0 + 2.6 * m as f64 / (n - 1) as f64;
                alphas.push([t(i), t(j), t(k)]);
            }
        }
    }
    let mut p = vec![[0.0; 3]; alphas.len()];
    let mut ok = vec![false; alphas.len()];
    g.fpk_many(&alphas, &mut p, &mut ok);
    for (i, a) in alphas.iter().enumerate() {
        let s = g.fpk(&Vector3::from(*a)).unwrap();
        assert!(
            ok[i] && (Vector3::from(p[i]) - s).amax() < 1e-12,
            "fpk row {i}"
        );
    }
    points.extend_from_slice(&p);
    for i in 0..40 {
        for j in 0..40 {
            points.push([
                2.0 + 0.25 * i as f64,
                -6.0 + 0.3 * j as f64,
                0.7 * j as f64 - 10.0,
            ]);
        }
    }
    points.push([f64::NAN, 0.0, 7.0]);
    points.push([f64::INFINITY, 0.0, 0.0]);
    points.push([1e200, 1e200, 0.0]);
    points.push([0.0, 0.0, 0.0]);
    for len in [points.len(), points.len() - 1, points.len() - 2, 3, 1, 0] {
        check(&g, &points[..len]);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// Random points in the search cube, in chunks of random length.
    #[test]
    fn batch_agrees_on_random_points(
        pts in prop::collection::vec(
            (0.0f64..10.25, -10.25f64..10.25, -10.25f64..10.25).prop_map(|(x, y, z)| [x, y, z]),
            1..9,
        )
    ) {
        check(&TacGeometry::table4(), &pts);
    }
}
