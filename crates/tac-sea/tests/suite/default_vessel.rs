//! The built-in supply vessel (closed-form strip model) against the VERES table of the same
//! ship (`data/rao/mss-supply/input.re1`), against wave kinematics at
//! long waves, and the speed interpolation of RAO tables.

use std::f64::consts::PI;
use std::path::PathBuf;
use tac_sea::*;

fn shipx() -> RaoTable {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/rao/mss-supply/input.re1");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    parse_re1("input.re1", &text).unwrap().1.remove(0)
}

fn model(omega: &[f64]) -> RaoTable {
    ShipParticulars::supply_vessel()
        .rao_table(0.0, omega, 10.0)
        .unwrap()
}

/// Natural periods within 10 % of those computed from the VERES data of this ship (decoupled,
/// at the centre of gravity: heave 6.4 s, pitch 6.1 s, roll 10.5 s; data/rao/README.md).
#[test]
fn natural_periods_within_ten_percent_of_veres() {
    let p = ShipParticulars::supply_vessel().natural_periods().unwrap();
    for (name, mine, veres) in [
        ("heave", p.heave, 6.4),
        ("pitch", p.pitch, 6.1),
        ("roll", p.roll, 10.5),
    ] {
        let rel = mine / veres - 1.0;
        eprintln!(
            "{name}: {mine:.2} s vs VERES {veres} s ({:+.1} %)",
            100.0 * rel
        );
        assert!(rel.abs() < 0.10, "{name}");
    }
    let m = ShipParticulars::supply_vessel().displacement();
    assert!((m / 6362e3 - 1.0).abs() < 0.01, "displacement {m} kg");
}

/// |H| of heave (head and beam seas) and pitch (head seas) within 20 % of the VERES peak of that
/// RAO over 0.3-1.5 rad/s; the beam-sea roll peak within 30 %.
#[test]
fn magnitudes_against_veres() {
    let veres = shipx();
    let omega = veres.omega().to_vec();
    let mine = model(&omega);
    for (name, dof, beta, tol) in [
        ("heave, head sea", 2, PI, 0.20),
        ("heave, beam sea", 2, PI / 2.0, 0.20),
        ("pitch, head sea", 4, PI, 0.20),
    ] {
        let peak = omega
            .iter()
            .map(|&w| veres.interpolate(w, beta)[dof].norm())
            .fold(0.0, f64::max);
        let worst = omega
            .iter()
            .filter(|&&w| (0.3..=1.5).contains(&w))
            .map(|&w| {
                (mine.interpolate(w, beta)[dof].norm() - veres.interpolate(w, beta)[dof].norm())
                    .abs()
            })
            .fold(0.0, f64::max);
        eprintln!(
            "{name}: worst |difference| / VERES peak = {:.3}",
            worst / peak
        );
        assert!(worst / peak < tol, "{name}: {}", worst / peak);
    }
    let roll_peak = |t: &RaoTable| {
        omega
            .iter()
            .map(|&w| t.interpolate(w, PI / 2.0)[3].norm())
            .fold(0.0, f64::max)
    };
    let ratio = roll_peak(&mine) / roll_peak(&veres);
    eprintln!("beam-sea roll peak: model / VERES = {ratio:.3}");
    assert!((ratio - 1.0).abs() < 0.30, "{ratio}");
}

/// Roll in oblique seas: the roll RMS in the paper's sea (JONSWAP H_s 3 m, T_p 9.7 s,
/// long-crested) at 45 and 135 deg within 30 % of the VERES table's, and at 30 .. 150 deg
/// within 35 %. The model's roll moment averages the wave slope over the length weighted by
/// each section's share of the roll restoring (b^3/12 + S (KB(x) - KG)); with a uniform
/// average it gave 0.71 and 0.78 of VERES at 45 and 135 deg (regression).
#[test]
fn oblique_roll_against_veres() {
    let veres = shipx();
    let omega: Vec<f64> = (0..4000)
        .map(|i| 0.324 + 2.268 * f64::from(i) / 3999.0)
        .collect();
    let mine = model(&omega);
    let sea = Spectrum::jonswap(3.0, 9.7, None).unwrap();
    let rms = |t: &RaoTable, beta: f64| {
        let dw = omega[1] - omega[0];
        omega
            .iter()
            .map(|&w| t.interpolate(w, beta)[3].norm_sqr() * sea.density(w) * dw)
            .sum::<f64>()
            .sqrt()
    };
    for (deg, tol) in [
        (45.0, 0.30),
        (135.0, 0.30),
        (30.0, 0.35),
        (60.0, 0.35),
        (150.0, 0.35),
    ] {
        let beta = f64::to_radians(deg);
        let ratio = rms(&mine, beta) / rms(&veres, beta);
        eprintln!("roll RMS at {deg} deg: model / VERES = {ratio:.3}");
        assert!((ratio - 1.0).abs() < tol, "{deg} deg: {ratio}");
    }
}

/// At long waves the hull follows the water surface and particles: heave -> -1 (z down, in
/// phase with the crest), pitch -> the surface slope dzeta/dx, roll -> -dzeta/dy, surge and
/// sway -> the particles' horizontal displacement (a sin(omega t), along the travel direction)
/// and yaw -> its rotation, for every heading.
#[test]
fn long_waves_follow_the_surface() {
    let w = 0.02;
    let k = w * w / 9.81;
    let t = model(&[w, 0.1]);
    let i = C64::new(0.0, 1.0);
    for j in 0..36 {
        let beta = f64::from(j) * PI / 18.0;
        let h = t.interpolate(w, beta);
        let expect = [
            -i * beta.cos(),
            -i * beta.sin(),
            C64::new(-1.0, 0.0),
            i * k * beta.sin(),
            -i * k * beta.cos(),
            // The particles' horizontal displacement field turns at -k sin(beta) cos(beta).
            C64::new(-k * beta.sin() * beta.cos(), 0.0),
        ];
        for dof in 0..6 {
            let scale = if dof >= 3 { k } else { 1.0 };
            assert!(
                (h[dof] - expect[dof]).norm() < 0.03 * scale,
                "beta {beta} dof {dof}: {} vs {}",
                h[dof],
                expect[dof]
            );
        }
    }
}

/// Port and starboard headings mirror (sway, roll and yaw change sign), and the model's table
/// at beam sea has no pitch or surge from the symmetric hull.
#[test]
fn symmetric_hull_mirrors() {
    let omega: Vec<f64> = (1..=30).map(|i| 0.05 * f64::from(i)).collect();
    let t = model(&omega);
    for &w in &omega {
        for deg in [20.0_f64, 60.0, 90.0, 135.0] {
            let (a, b) = (
                t.interpolate(w, deg.to_radians()),
                t.interpolate(w, (360.0 - deg).to_radians()),
            );
            for k in 0..6 {
                assert!((a[k] - b[k] * MIRROR[k]).norm() < 1e-9 * (1.0 + a[k].norm()));
            }
        }
        let beam = t.interpolate(w, PI / 2.0);
        assert!(beam[0].norm() < 1e-9 && beam[4].norm() < 1e-9);
    }
}

/// Bad particulars are refused with the field named.
#[test]
fn bad_particulars_name_the_field() {
    let mut p = ShipParticulars::supply_vessel();
    p.gm_t = -1.0;
    let e = p.natural_periods().unwrap_err().to_string();
    assert!(e.contains("gm_t"), "{e}");
    let mut p = ShipParticulars::supply_vessel();
    p.cb = f64::NAN;
    assert!(
        p.rao_table(0.0, &[0.5], 10.0)
            .unwrap_err()
            .to_string()
            .contains("cb")
    );
    let p = ShipParticulars::supply_vessel();
    assert!(
        p.rao_table(40.0, &[0.5], 10.0)
            .unwrap_err()
            .to_string()
            .contains("speed")
    );
}

/// Speed interpolation: between the model's own tables at 0 and 6 m/s the interpolated table
/// at 2 m/s is their Re/Im blend, close to the model evaluated at 2 m/s; outside, the end
/// tables; mismatched grids refused.
#[test]
fn interpolation_across_speeds() {
    let p = ShipParticulars::supply_vessel();
    let omega: Vec<f64> = (2..=30).map(|i| 0.05 * f64::from(i)).collect();
    let t0 = p.rao_table(0.0, &omega, 15.0).unwrap();
    let t6 = p.rao_table(6.0, &omega, 15.0).unwrap();
    let t2 = p.rao_table(2.0, &omega, 15.0).unwrap();
    let set = RaoSpeeds::new(vec![t6.clone(), t0.clone()]).unwrap();
    assert_eq!(set.speeds(), vec![0.0, 6.0]);
    let mid = set.at_speed(2.0);
    assert_eq!(mid.speed, 2.0);
    let mut worst = 0.0_f64;
    for h in 0..t0.headings().len() {
        for w in 0..omega.len() {
            let (a, b, m, exact) = (
                t0.at(h, w).unwrap(),
                t6.at(h, w).unwrap(),
                mid.at(h, w).unwrap(),
                t2.at(h, w).unwrap(),
            );
            for k in 0..6 {
                assert!((m[k] - (a[k] * (2.0 / 3.0) + b[k] / 3.0)).norm() < 1e-12);
                worst = worst.max((m[k] - exact[k]).norm() / (1.0 + exact[k].norm()));
            }
        }
    }
    // Linear in speed is an approximation; it stays within 0.35 of a unit RAO here.
    assert!(worst < 0.35, "{worst}");
    assert_eq!(set.at_speed(-1.0), t0);
    assert_eq!(set.at_speed(9.0), t6);
    let other = p.rao_table(3.0, &omega[1..], 15.0).unwrap();
    assert!(RaoSpeeds::new(vec![t0, other]).is_err());
}
