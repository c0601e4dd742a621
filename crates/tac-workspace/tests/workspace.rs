//! The workspace analysis (issue: paper section 6) against the exact test and independent
//! checks.

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tac_kinematics::TacGeometry;
use tac_kinematics::workspace::{ConvexHull, HullError, Planes, table4};
use tac_workspace::*;

fn g() -> TacGeometry<f64> {
    TacGeometry::table4()
}

fn aabb(vertices: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    vertices.iter().fold(
        ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
        |(mut lo, mut hi), v| {
            for i in 0..3 {
                lo[i] = lo[i].min(v[i]);
                hi[i] = hi[i].max(v[i]);
            }
            (lo, hi)
        },
    )
}

/// The committed table is what the generator produces now.
#[test]
fn committed_table4_hull_is_current() {
    let params = ConservativeParams::table4();
    let hull = conservative_hull(&g(), &params).unwrap();
    let text = rust_tables(
        &hull,
        &params,
        "cargo run --release --bin tac -- workspace --emit-rust crates/tac-kinematics/src/workspace/table4.rs",
    );
    let committed = include_str!("../../tac-kinematics/src/workspace/table4.rs");
    assert!(
        text == committed,
        "table4.rs is stale: regenerate it with the command in its header"
    );
}

/// Zero false-inside: of 10^6 uniform samples of the committed hull's bounding box, every one
/// it accepts is reachable by the exact test, in f64 and in f32.
#[test]
fn committed_hull_is_conservative() {
    let (hull, hull32) = (table4::hull(), table4::hull_f32());
    let (lo, hi) = aabb(&table4::VERTICES);
    let g = g();
    let mut rng = ChaCha8Rng::seed_from_u64(61);
    let (mut accepted, mut false_inside) = (0, 0);
    for _ in 0..1_000_000 {
        let p = Vector3::new(
            rng.random_range(lo[0]..hi[0]),
            rng.random_range(lo[1]..hi[1]),
            rng.random_range(lo[2]..hi[2]),
        );
        let in64 = hull.contains(&p);
        let in32 = hull32.contains(&p.map(|x| x as f32));
        if in64 || in32 {
            accepted += 1;
            if g.ipk(&p).is_err() {
                false_inside += 1;
            }
        }
    }
    assert_eq!(false_inside, 0);
    assert!(
        accepted > 300_000,
        "only {accepted} accepted: the test would say little"
    );
}

#[test]
fn committed_tables_validate() {
    let planes = committed_planes();
    let t = ConvexHull::new(
        planes,
        &table4::VERTICES,
        &table4::FACE_START,
        &table4::FACE_VERTICES,
        &table4::FACE_ACROSS,
    )
    .unwrap();
    assert_eq!(t, table4::hull());
    let planes32 = Planes {
        n_x: &table4::N_X_F32,
        n_y: &table4::N_Y_F32,
        n_z: &table4::N_Z_F32,
        d: &table4::D_F32,
    };
    assert!(
        ConvexHull::new(
            planes32,
            &table4::VERTICES_F32,
            &table4::FACE_START,
            &table4::FACE_VERTICES,
            &table4::FACE_ACROSS,
        )
        .is_ok()
    );
}

/// The f64 tables, as `table4::hull` builds them.
fn committed_planes() -> Planes<'static, f64> {
    Planes {
        n_x: &table4::N_X,
        n_y: &table4::N_Y,
        n_z: &table4::N_Z,
        d: &table4::D,
    }
}

#[test]
fn a_wrong_face_across_is_refused() {
    let planes = committed_planes();
    // An edge whose face across is wrong, or an across table of the wrong length.
    let mut across = table4::FACE_ACROSS;
    across.swap(0, 1);
    let hull_with = |across| {
        ConvexHull::new(
            planes,
            &table4::VERTICES,
            &table4::FACE_START,
            &table4::FACE_VERTICES,
            across,
        )
    };
    assert_eq!(hull_with(&across), Err(HullError::Across { face: 0 }));
    let mut across = table4::FACE_ACROSS;
    across[40] = 66;
    // Named from either side of the broken edge: the face holding slot 40, or the face across.
    let face_of_40 = table4::FACE_START.iter().rposition(|&s| s <= 40).unwrap();
    let sides = [face_of_40, usize::from(table4::FACE_ACROSS[40])];
    assert!(matches!(hull_with(&across), Err(HullError::Across { face }) if sides.contains(&face)));
    assert_eq!(
        hull_with(&table4::FACE_ACROSS[1..]),
        Err(HullError::Across { face: 0 })
    );
}

#[test]
fn non_finite_points_are_outside_and_the_home_inside() {
    let t = table4::hull();
    // Non-finite points are outside (regression: a NaN plane distance never won the maximum,
    // so contains(NaN) was true).
    assert!(!t.contains(&Vector3::new(f64::NAN, 0.0, 0.0)));
    assert!(!table4::hull_f32().contains(&Vector3::new(7.0, f32::NAN, 0.0)));
    assert!(
        t.plane_distance(&Vector3::new(7.0, f64::INFINITY, 0.0))
            .is_infinite()
    );
    // Home inside with the stated clearance; volume as built.
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    assert!(table4::hull().signed_distance(&home) < -2.0);
    const { assert!(table4::VOLUME > 190.0) };
}

#[test]
fn malformed_tables_are_typed_errors() {
    let (one, zero, d) = ([1.0; 4], [0.0; 4], [1.0; 4]);
    let planes = Planes {
        n_x: &one,
        n_y: &zero,
        n_z: &zero,
        d: &d,
    };
    let verts = [[0.0; 3]; 3];
    let faces = [0, 3, 6, 9, 12];
    let short = Planes {
        d: &d[..3],
        ..planes
    };
    assert_eq!(
        ConvexHull::new(short, &verts, &faces, &[0; 12], &[0; 12]),
        Err(HullError::Shape)
    );
    assert_eq!(
        ConvexHull::new(planes, &verts, &[0, 3, 6, 9], &[0; 9], &[0; 9]),
        Err(HullError::Shape)
    );
    let bad_index = [0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 5];
    assert_eq!(
        ConvexHull::new(planes, &verts, &faces, &bad_index, &bad_index),
        Err(HullError::VertexIndex { face: 3 })
    );
    assert_eq!(
        ConvexHull::new(planes, &verts, &[0, 3, 6, 9, 11], &[0; 11], &[0; 11]),
        Err(HullError::FaceRange { face: 3 })
    );
    let two = [1.0, 1.0, 2.0, 1.0];
    let not_unit = Planes {
        n_x: &two,
        ..planes
    };
    assert_eq!(
        ConvexHull::new(not_unit, &verts, &faces, &[0; 12], &[0; 12]),
        Err(HullError::NotUnit { plane: 2 })
    );
    let nan = [1.0, 1.0, f64::NAN, 1.0];
    let non_finite = Planes {
        n_x: &nan,
        ..planes
    };
    assert_eq!(
        ConvexHull::new(non_finite, &verts, &faces, &[0; 12], &[0; 12]),
        Err(HullError::NonFinite {
            table: "planes",
            row: 2
        })
    );
}

/// Projection (saturation) is exact: q is in the hull and p - q makes a non-acute angle with
/// every vertex direction v - q, the optimality condition of the nearest point of a convex
/// set, checked independently of how q was found. Inside points stay put.
#[test]
fn projection_is_the_nearest_point() {
    let hull = table4::hull();
    let verts: Vec<Vector3<f64>> = table4::VERTICES.iter().map(|v| Vector3::from(*v)).collect();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut outside = 0;
    for _ in 0..20_000 {
        let p = Vector3::new(
            rng.random_range(-2.0..14.0),
            rng.random_range(-9.0..9.0),
            rng.random_range(-9.0..9.0),
        );
        let proj = hull.project(&p);
        let q = proj.point;
        if hull.contains(&p) {
            assert_eq!((q, proj.distance), (p, 0.0));
            continue;
        }
        outside += 1;
        assert!(hull.plane_distance(&q) < 1e-9, "{q} not in the hull");
        assert!(((p - q).norm() - proj.distance).abs() < 1e-9);
        for v in &verts {
            assert!(
                (p - q).dot(&(v - q)) <= 1e-7 * (1.0 + proj.distance),
                "not nearest: {p} -> {q}"
            );
        }
        assert!((hull.signed_distance(&p) - proj.distance).abs() < 1e-12);
    }
    assert!(outside > 10_000);
    let nan = hull.project(&Vector3::new(f64::NAN, 0.0, 0.0));
    assert!(nan.distance.is_infinite() && nan.point.iter().all(|x| x.is_finite()));
}

/// A unit vector from a point drawn uniformly in the cube [-1, 1]^3 (`None` for the rare draw
/// too near the centre to normalise).
fn random_direction(rng: &mut ChaCha8Rng) -> Option<Vector3<f64>> {
    let u = Vector3::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    );
    (u.norm() >= 1e-3).then(|| u.normalize())
}

/// The nearest point by exhaustion: the feet inside every face and the nearest points of
/// every edge, whichever is nearest (no use of which planes are violated).
fn nearest_by_exhaustion(hull: &ConvexHull<'_, f64>, p: &Vector3<f64>) -> (Vector3<f64>, f64) {
    let corner = |i: u16| Vector3::from(hull.vertices()[usize::from(i)]);
    let mut best = (*p, f64::INFINITY);
    let mut consider = |q: Vector3<f64>| {
        if (q - p).norm() < best.1 {
            best = (q, (q - p).norm());
        }
    };
    for (k, (n, d)) in hull.planes().iter().enumerate() {
        let face: Vec<Vector3<f64>> = hull.face(k).iter().map(|&i| corner(i)).collect();
        let edges: Vec<(Vector3<f64>, Vector3<f64>)> = (0..face.len())
            .map(|j| (face[j], face[(j + 1) % face.len()]))
            .collect();
        let foot = p - n * (n.dot(p) - d);
        if edges
            .iter()
            .all(|(a, b)| n.dot(&(b - a).cross(&(foot - a))) >= 0.0)
        {
            consider(foot);
        }
        for (a, b) in edges {
            let t = ((p - a).dot(&(b - a)) / (b - a).norm_squared()).clamp(0.0, 1.0);
            consider(a + (b - a) * t);
        }
    }
    best
}

/// `project` (the walk from face to face, each answer proven by its normal cone) gives
/// what an exhaustive search of every face and edge gives, near the hull, far from it and on
/// the rays of the `workspace` bench's far set.
#[test]
fn projection_equals_an_exhaustive_search() {
    let (hull, hull32) = (table4::hull(), table4::hull_f32());
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut checked = 0;
    while checked < 5_000 {
        let Some(dir) = random_direction(&mut rng) else {
            continue;
        };
        let out = [1e-6, 1e-3, 0.1, 0.5, 1.0, 3.0][checked % 6];
        let p = beyond(&hull, &home, &dir, out);
        let d = assert_nearest(&hull, &p);
        // The f32 tables (rounded by < 1e-6 m) in f32 arithmetic.
        let proj32 = hull32.project(&p.map(|x| x as f32));
        assert!(
            (f64::from(proj32.distance) - d).abs() <= 2e-5 * (1.0 + d),
            "{p}: f32 {} against {d}",
            proj32.distance
        );
        checked += 1;
    }
}

/// `project` on polytopes of other shapes (planes touching an ellipsoid of axes 3, 1 and 0.2
/// in random directions), where the walk must cross edges and corners that the Table 4 hull's
/// references never make it cross, gives what the exhaustive search gives.
#[test]
fn projection_onto_other_polytopes_equals_an_exhaustive_search() {
    let mut rng = ChaCha8Rng::seed_from_u64(23);
    let axes = Vector3::new(3.0, 1.0, 0.2);
    for _ in 0..12 {
        // The support function of the ellipsoid: h(n) = |diag(axes) n|.
        let planes: Vec<(Vector3<f64>, f64)> = (0..40)
            .filter_map(|_| random_direction(&mut rng))
            .map(|n| (n, axes.component_mul(&n).norm()))
            .collect();
        let polytope = Polytope::from_planes(&planes).unwrap();
        let hull = polytope.hull().unwrap();
        for k in 0..400 {
            let Some(dir) = random_direction(&mut rng) else {
                continue;
            };
            let out = [1e-6, 1e-3, 0.05, 0.3, 1.0, 4.0][k % 6];
            assert_nearest(&hull, &beyond(&hull, &Vector3::zeros(), &dir, out));
        }
    }
}

/// The point `out` m beyond the boundary along the ray from `origin` (inside) along `dir`.
fn beyond(
    hull: &ConvexHull<'_, f64>,
    origin: &Vector3<f64>,
    dir: &Vector3<f64>,
    out: f64,
) -> Vector3<f64> {
    origin + dir * (hull.ray_exit(origin, dir) + out)
}

/// `ray_exit` against membership: the exit point is on the boundary (plane distance within
/// rounding of zero), a millimetre before it inside, a millimetre after outside.
#[test]
fn ray_exit_is_where_the_ray_leaves() {
    let hull = table4::hull();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let mut rng = ChaCha8Rng::seed_from_u64(29);
    for _ in 0..2_000 {
        let Some(dir) = random_direction(&mut rng) else {
            continue;
        };
        let t = hull.ray_exit(&home, &dir);
        assert!(
            hull.plane_distance(&(home + dir * t)).abs() < 1e-12,
            "{dir}"
        );
        assert!(hull.contains(&(home + dir * (t - 1e-3))));
        assert!(!hull.contains(&(home + dir * (t + 1e-3))));
    }
}

/// `hull.project(p)` against [`nearest_by_exhaustion`]: the distance to 1e-12 (relative),
/// the point to 1e-9 m. Returns the distance.
fn assert_nearest(hull: &ConvexHull<'_, f64>, p: &Vector3<f64>) -> f64 {
    let proj = hull.project(p);
    let (q, d) = nearest_by_exhaustion(hull, p);
    assert!(
        (proj.distance - d).abs() <= 1e-12 * (1.0 + d),
        "{p}: {} against {d}",
        proj.distance
    );
    assert!(
        (proj.point - q).norm() <= 1e-9,
        "{p}: {} against {q}",
        proj.point
    );
    d
}

/// Inside, the signed distance is minus the radius of the largest ball around p in the hull.
#[test]
fn signed_distance_inside_is_the_inscribed_radius() {
    let hull = table4::hull();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let mut checked = 0;
    while checked < 2_000 {
        let p = Vector3::new(
            rng.random_range(5.0..9.5),
            rng.random_range(-4.0..4.0),
            rng.random_range(-4.0..4.0),
        );
        let sd = hull.signed_distance(&p);
        if sd >= 0.0 {
            continue;
        }
        checked += 1;
        let r = -sd;
        for _ in 0..50 {
            if let Some(u) = random_direction(&mut rng) {
                assert!(hull.contains(&(p + u * r * (1.0 - 1e-9))));
            }
        }
        // Along the nearest face's normal the boundary is exactly r away.
        let planes = hull.planes();
        let (n, _) = (0..planes.len())
            .filter_map(|k| planes.get(k))
            .map(|(n, d)| (n, d - n.dot(&p)))
            .fold((Vector3::zeros(), f64::INFINITY), |b, c| {
                if c.1 < b.1 { c } else { b }
            });
        assert!(!hull.contains(&(p + n * r * (1.0 + 1e-6) + n * 1e-9)));
    }
}

/// The paper's grid hull converges towards the hull of the exactly sampled boundary as h
/// shrinks, and about a quarter of it is unreachable: the workspace is not convex. Regression:
/// an absolute-value volume sum and a NaN plane from a degenerate triangle once gave 407 m^3
/// and "0 % unreachable" at h = 0.05 m.
#[test]
fn grid_hull_volume_converges() {
    let g = g();
    let coarse = grid_hull(&g, 0.2).unwrap();
    let fine = grid_hull(&g, 0.1).unwrap();
    let faces = boundary_samples(&g, 60).unwrap();
    let outer = faces
        .points
        .iter()
        .map(|p| p.x)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(
        coarse.volume < fine.volume && fine.volume < 336.5,
        "{} {}",
        coarse.volume,
        fine.volume
    );
    assert!(fine.volume > 325.0);
    assert!(
        fine.vertices
            .iter()
            .all(|v| v.x <= outer + 1e-9 && g.ipk(v).is_ok())
    );
    assert!(
        fine.planes
            .iter()
            .all(|(n, d)| n.iter().all(|x| x.is_finite()) && d.is_finite())
    );
    let (lo, hi) = aabb(
        &fine
            .vertices
            .iter()
            .map(|v| [v.x, v.y, v.z])
            .collect::<Vec<_>>(),
    );
    let (unreachable, accepted) = unreachable_inside(&g, lo, hi, 200_000, 3, |p| fine.contains(p));
    assert!(accepted > 50_000);
    assert!((0.2..0.3).contains(&unreachable.value), "{unreachable:?}");
    // eq. (33) cube and eq. (34) counts.
    assert_eq!(search_cube(&g), ([0.0, -6.25, -6.25], [10.25, 6.25, 6.25]));
    assert_eq!(coarse.tested, 52 * 63 * 63);
}

/// x_d is where the clearance to the boundary peaks, and the clearance is real: a ball of that
/// radius about the home is reachable, and the boundary is that close.
#[test]
fn home_is_the_deepest_axis_point() {
    let g = g();
    let boundary = boundary_samples(&g, 200).unwrap();
    let home = home_on_axis(&boundary, 4.1162, 9.8019);
    assert!(
        (home.x_d - table4::X_D).abs() < 0.01
            && (home.margin - table4::HOME_CLEARANCE).abs() < 0.01
    );
    let clearance = |x: f64| {
        boundary
            .points
            .iter()
            .map(|q| (q - Vector3::new(x, 0.0, 0.0)).norm())
            .fold(f64::INFINITY, f64::min)
    };
    assert!(clearance(home.x_d - 0.05) < home.margin && clearance(home.x_d + 0.05) < home.margin);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let centre = Vector3::new(home.x_d, 0.0, 0.0);
    let mut outside = 0;
    for _ in 0..20_000 {
        let Some(u) = random_direction(&mut rng) else {
            continue;
        };
        assert!(g.ipk(&(centre + u * home.margin * 0.99)).is_ok());
        if g.ipk(&(centre + u * home.margin * 1.02)).is_err() {
            outside += 1;
        }
    }
    assert!(
        outside > 0,
        "the boundary is not within 2% of the clearance"
    );
}

/// The method on another geometry (shorter rods, narrower limits), coarse settings: still no
/// false inside.
#[test]
fn conservative_hull_of_another_geometry() {
    let g = TacGeometry::new(1.5, 2.5, 5.5, 1.0, -0.5, 1.1).unwrap();
    let params = ConservativeParams {
        rings: &[6, 9, 12, 12, 12, 9, 6],
        fit_samples_per_edge: 40,
        check_samples_per_edge: 160,
        jacobian_grid: 12,
        ..ConservativeParams::default()
    };
    let hull = conservative_hull(&g, &params).unwrap();
    let rt = hull.polytope.hull().unwrap();
    let (lo, hi) = aabb(hull.polytope.vertices());
    let (bad, accepted) = unreachable_inside(&g, lo, hi, 300_000, 8, |p| rt.contains(p));
    assert!(accepted > 50_000);
    assert_eq!(bad.value, 0.0);
    let reach = reachable_volume(&g, lo, hi, 300_000, 8);
    assert!(
        hull.polytope.volume() > 0.3 * reach.value,
        "{} of {}",
        hull.polytope.volume(),
        reach.value
    );
}

/// Sanity of the Monte Carlo estimator against a known volume (the hull's own, computed by the
/// divergence theorem).
#[test]
fn monte_carlo_matches_a_known_volume() {
    let hull = table4::hull();
    let (lo, hi) = aabb(&table4::VERTICES);
    let f = fraction(lo, hi, 400_000, 1, |p| hull.contains(p));
    let v = f.value * box_volume(lo, hi);
    assert!(
        (v - table4::VOLUME).abs() < 4.0 * f.std_error * box_volume(lo, hi),
        "{v} vs {}",
        table4::VOLUME
    );
}
