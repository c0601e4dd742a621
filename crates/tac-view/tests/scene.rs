//! The view's bodies against the run's series and the kinematics' own invariants: the TCP
//! drawn where the simulator put it, the closed chains closed, the frames at their rate with
//! the moments asked for among them, and the page's data decoding to the scene.

use base64::Engine as _;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use proptest::prelude::*;
use tac_sim::{Scenario, SimResult, simulate};
use tac_view::*;

fn run(duration: f64, series_hz: f64, edit: impl FnOnce(&mut Scenario)) -> (Scenario, SimResult) {
    let mut sc = Scenario::paper();
    sc.duration = duration;
    sc.settle = duration.min(20.0) / 2.0;
    sc.output.series_hz = series_hz;
    edit(&mut sc);
    let r = simulate(&sc, &mut |_| {}).expect("the run");
    (sc, r)
}

fn v(f: &[f32; FRAME], at: usize) -> Vector3<f64> {
    Vector3::new(f[at] as f64, f[at + 1] as f64, f[at + 2] as f64)
}

fn q(f: &[f32; FRAME], at: usize) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(
        f[at + 3] as f64,
        f[at] as f64,
        f[at + 1] as f64,
        f[at + 2] as f64,
    ))
}

#[test]
fn the_bodies_are_where_the_run_put_them_and_the_chains_close() {
    let (sc, r) = run(40.0, 50.0, |_| {});
    let scene = scene_of_series(&sc, &r.series, &ViewOptions::default()).unwrap();
    let fixed = &scene.fixed;
    let (l_a, l_r) = (fixed.l_a, fixed.l_r);
    assert!(scene.frames.len() > 900, "{} frames", scene.frames.len());
    for (k, (f, &row)) in scene.frames.iter().zip(&scene.rows).enumerate() {
        // The drawn TCP: the plate centre in {t} placed by the drawn {t} pose, against the
        // simulator's p_c^n (f32 frames: 1e-4 m at tens of metres).
        let p_c_t = v(f, F_P_C_T);
        let drawn = v(f, F_O_T_N) + q(f, F_Q_T_N) * p_c_t;
        let p_c_n = Vector3::from(r.series.p_c_n[row]);
        assert!(
            (drawn - p_c_n).norm() < 1e-4,
            "frame {k}: {drawn} vs {p_c_n}"
        );
        assert!((p_c_t - Vector3::from(r.series.p_c_t[row])).norm() < 1e-5);
        // The crane's DH chain ends at the TAC base: {b}'s jib tip placed by the vessel's pose.
        let tip_n = v(f, F_O_B_N) + q(f, F_Q_B_N) * v(f, F_CRANE_B + 9);
        assert!(
            (tip_n - v(f, F_O_T_N)).norm() < 1e-4,
            "frame {k}: jib tip {tip_n}"
        );
        for i in 0..3 {
            let knee = v(f, F_KNEES_T + 3 * i);
            let pivot = Vector3::from(fixed.pivots_t[i]);
            let joint = p_c_t + Vector3::from(fixed.rod_offsets_t[i]);
            assert!(((knee - pivot).norm() - l_a).abs() < 1e-5, "arm {i} length");
            assert!(
                ((knee - joint).norm() - l_r).abs() < 1e-4,
                "rod {i}: {}",
                (knee - joint).norm()
            );
            // The arm turns about its joint axis: the knee stays in the plane through the
            // pivot normal to it.
            assert!((knee - pivot).dot(&Vector3::from(fixed.axes_t[i])).abs() < 1e-5);
        }
        let s = &scene.samples[k];
        assert_eq!(s.t, r.series.t[row]);
        assert_eq!(
            v(f, F_P_D_N),
            Vector3::from(r.series.p_d_n[row]).map(|x| x as f32 as f64)
        );
    }
}

#[test]
fn frames_keep_the_rate_the_peaks_and_the_moment_asked_for() {
    let (sc, r) = run(60.0, 100.0, |_| {});
    let opts = |at| ViewOptions { at, frame_hz: 20.0 };
    let scene = scene_of_series(&sc, &r.series, &opts(At::Start)).unwrap();
    assert_eq!(scene.stride, 5);
    assert_eq!(scene.start, 0);
    assert!(scene.rows.iter().all(|row| row % 5 == 0));
    // Each frame's peak is the largest e_c over its rows.
    for (k, &row) in scene.rows.iter().enumerate() {
        let end = scene.rows.get(k + 1).copied().unwrap_or(r.series.len());
        let max = r.series.e_c[row..end]
            .iter()
            .copied()
            .fold(0.0f64, f64::max);
        assert_eq!(scene.peaks[k][0], max as f32, "frame {k}");
    }
    // The worst e_c from the settle time on is a frame of its own, and the view opens there.
    let worst = scene_of_series(&sc, &r.series, &opts(At::WorstEc)).unwrap();
    let (row, e) = (0..r.series.len())
        .filter(|&i| r.series.t[i] >= sc.settle)
        .map(|i| (i, r.series.e_c[i]))
        .fold((0, -1.0), |a, b| if b.1 > a.1 { b } else { a });
    assert_eq!(worst.rows[worst.start], row);
    assert_eq!(worst.samples[worst.start].e_c, e);
    // A time opens at the nearest frame.
    let at = scene_of_series(&sc, &r.series, &opts(At::Time(31.02))).unwrap();
    assert!((at.samples[at.start].t - 31.0).abs() < 1e-9);
    // The paper's run never saturates in its first minute: the view says so and opens at 0.
    let sat = scene_of_series(&sc, &r.series, &opts(At::FirstSaturation)).unwrap();
    assert_eq!(sat.start, 0);
    assert!(
        sat.notes.iter().any(|n| n.contains("never saturated")),
        "{:?}",
        sat.notes
    );
}

#[test]
fn the_first_saturation_is_found_in_a_rough_sea() {
    let (sc, r) = run(120.0, 50.0, |sc| sc.sea.hs = 4.5);
    let first = r
        .series
        .saturated
        .iter()
        .position(|&s| s)
        .expect("saturates at H_s 4.5 m");
    let scene = scene_of_series(
        &sc,
        &r.series,
        &ViewOptions {
            at: At::FirstSaturation,
            ..ViewOptions::default()
        },
    )
    .unwrap();
    assert_eq!(scene.rows[scene.start], first);
    assert!(scene.samples[scene.start].saturated);
}

/// The JSON data of a page.
fn page_data(html: &str) -> serde_json::Value {
    let open = "<script type=\"application/json\" id=\"tac-data\">";
    let start = html.find(open).unwrap() + open.len();
    let end = start + html[start..].find("</script>").unwrap();
    serde_json::from_str(&html[start..end]).unwrap()
}

fn decode(v: &serde_json::Value) -> Vec<u8> {
    base64::engine::general_purpose::STANDARD
        .decode(v.as_str().unwrap())
        .unwrap()
}

#[test]
fn the_page_carries_the_scene_and_no_run_text_can_close_its_script() {
    let (sc, r) = run(20.0, 50.0, |sc| {
        sc.name = "</script><script>alert(1)</script> & \"quotes\"".into();
    });
    let scene = scene_of_series(&sc, &r.series, &ViewOptions::default()).unwrap();
    let html = html(&scene, Some(&r.metrics));
    assert!(!html.contains("<script>alert(1)"));
    assert!(html.contains("<title>tac view: &lt;/script&gt;"));
    assert!(!html.contains("{{DATA}}") && !html.contains("/*{{VIEW}}*/"));
    let d = page_data(&html);
    assert_eq!(d["name"], sc.name.as_str());
    let frames: Vec<f32> = decode(&d["frames"])
        .chunks(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    assert_eq!(
        frames,
        scene.frames.iter().flatten().copied().collect::<Vec<_>>()
    );
    let t: Vec<f64> = decode(&d["t"])
        .chunks(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
        .collect();
    assert_eq!(t, scene.samples.iter().map(|s| s.t).collect::<Vec<_>>());
    assert_eq!(d["count"], scene.frames.len());
    assert_eq!(d["layout"]["end"], FRAME);
    assert!(
        d["figures"]
            .as_array()
            .unwrap()
            .iter()
            .any(|f| f[0] == "e_c RMS")
    );
}

#[test]
fn a_twenty_minute_run_at_50_hz_stays_under_20_mb() {
    let (sc, r) = run(1200.0, 50.0, |_| {});
    let html = html_of_series(&sc, &r.series, Some(&r.metrics), &ViewOptions::default()).unwrap();
    assert!(html.len() < 20_000_000, "{} bytes", html.len());
    // 25 Hz of 20 minutes, not the series' 50 Hz.
    assert_eq!(page_data(&html)["count"], 30_000);
}

#[test]
fn bad_options_and_series_are_refused_by_name() {
    let (mut sc, r) = run(5.0, 50.0, |_| {});
    let bad = ViewOptions {
        frame_hz: 0.0,
        ..ViewOptions::default()
    };
    let e = scene_of_series(&sc, &r.series, &bad).unwrap_err();
    assert!(
        matches!(
            e,
            ViewError::Option {
                field: "frame_hz",
                ..
            }
        ),
        "{e}"
    );
    let mut back = r.series.clone();
    back.t.swap(3, 4);
    let e = scene_of_series(&sc, &back, &ViewOptions::default()).unwrap_err();
    assert!(matches!(e, ViewError::Series { row: 4, .. }), "{e}");
    let mut nan = r.series.clone();
    nan.alpha[7][1] = f64::NAN;
    let e = scene_of_series(&sc, &nan, &ViewOptions::default()).unwrap_err();
    assert_eq!(e.to_string(), "series row 7: alpha: a value is not finite");
    sc.output.series_hz = 0.0;
    let e = scene_of_series(&sc, &r.series, &ViewOptions::default()).unwrap_err();
    assert_eq!(e, ViewError::NoSeries);
    for s in ["worst", "-1", "nan", "inf", ""] {
        assert!(s.parse::<At>().is_err(), "{s}");
    }
}

proptest! {
    #[test]
    fn a_time_parses_to_itself(t in 0.0f64..1e7) {
        prop_assert_eq!(t.to_string().parse::<At>().unwrap(), At::Time(t));
    }
}

/// zeta(x, y, t) of the drawn sea.
fn zeta(sea: &SeaSurface, x: f64, y: f64, t: f64) -> f64 {
    sea.components
        .iter()
        .map(|[a, w, kx, ky, ph]| a * (w * t - kx * x - ky * y + ph).cos())
        .sum()
}

#[test]
fn the_drawn_sea_is_the_one_the_vessel_rides() {
    // A long swell: the vessel's heave follows the surface at its origin (heave RAO near 1,
    // in phase), so the drawn sea and the run's motion must agree in sign, phase and place.
    for speed in [0.0, 3.0] {
        let (sc, r) = run(200.0, 10.0, |sc| {
            sc.sea.hs = 2.0;
            sc.sea.tp = 16.0;
            sc.vessel.speed = speed;
        });
        let scene = scene_of_series(&sc, &r.series, &ViewOptions::default()).unwrap();
        let sea = scene.fixed.sea.as_ref().expect("a synthesised sea");
        assert!(sea.variance_share > 0.99, "{}", sea.variance_share);
        let (mut up, mut z) = (Vec::new(), Vec::new());
        for s in &scene.samples {
            up.push(-s.eta[2]);
            z.push(zeta(sea, s.eta[0], s.eta[1], s.t));
        }
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let corr = dot(&up, &z) / (dot(&up, &up) * dot(&z, &z)).sqrt();
        let ratio = (dot(&up, &up) / dot(&z, &z)).sqrt();
        // 0.976 at rest and 0.947 at 3 m/s here; the wrong sign of the encounter shift gives
        // -0.21, a sea drawn at the wave frequency at speed no better.
        assert!(
            corr > 0.9,
            "speed {speed}: heave against the drawn sea: correlation {corr}"
        );
        assert!(
            (0.8..1.2).contains(&ratio),
            "speed {speed}: heave / zeta RMS {ratio}"
        );
    }
}
