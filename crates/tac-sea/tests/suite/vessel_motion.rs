//! Vessel motion synthesis against finite differences and spectral integrals.

use nalgebra::{Vector3, Vector6};
use std::f64::consts::PI;
use std::path::PathBuf;
use tac_kinematics::frames::{euler_rate_matrix_inverse, r_b_n};
use tac_sea::*;

/// A smooth synthetic table: resonant heave, roll and pitch with phase lag, some surge, sway
/// and yaw, over 12 headings.
fn synthetic() -> RaoTable {
    let omega: Vec<f64> = (1..=60).map(|i| 0.05 * f64::from(i)).collect();
    let heading: Vec<f64> = (0..12).map(|j| f64::from(j) * PI / 6.0).collect();
    let mut values = Vec::new();
    for &b in &heading {
        for &w in &omega {
            let res = |wn: f64, zeta: f64| {
                C64::new(1.0, 0.0) / C64::new(1.0 - (w / wn).powi(2), 2.0 * zeta * w / wn)
            };
            values.push([
                C64::new(0.0, 0.3) * b.cos() / (1.0 + w * w),
                C64::new(0.0, -0.4) * b.sin() / (1.0 + w * w),
                -res(1.0, 0.3),
                res(0.6, 0.1) * 0.05 * b.sin(),
                res(1.1, 0.3) * 0.02 * b.cos(),
                C64::new(0.0, 0.01) * (2.0 * b).sin(),
            ]);
        }
    }
    RaoTable::new(omega, heading, values, 0.0, "synthetic".into()).unwrap()
}

fn sea(hs: f64, heading: f64) -> SeaState {
    SeaState {
        spectrum: Spectrum::jonswap(hs, 9.0, None).unwrap(),
        heading,
        spreading: None,
    }
}

/// nu from the state equals Fossen's kinematics applied to central differences of eta, and
/// nu_dot the central differences of nu.
#[test]
fn nu_is_the_time_derivative_of_eta() {
    let comps = components(
        &sea(3.0, 1.2),
        &Discretisation {
            frequencies: 60,
            ..Discretisation::default()
        },
        5,
    )
    .unwrap();
    let dt = 1e-3;
    let mut m = VesselMotion::new(&synthetic(), &comps, 0.3, 2.0, dt, Extrapolation::Hold).unwrap();
    let mut states = Vec::new();
    for _ in 0..6000 {
        states.push(m.state());
        m.step();
    }
    for i in [1000, 2500, 4321, 5998] {
        let (a, s, b) = (states[i - 1], states[i], states[i + 1]);
        let eta_dot = (b.eta - a.eta) / (2.0 * dt);
        let r = r_b_n(s.eta[3], s.eta[4], s.eta[5]);
        let v = r.transpose() * Vector3::new(eta_dot[0], eta_dot[1], eta_dot[2]);
        let w = euler_rate_matrix_inverse(s.eta[3], s.eta[4])
            * Vector3::new(eta_dot[3], eta_dot[4], eta_dot[5]);
        let nu_fd = Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z);
        assert!(
            (s.nu - nu_fd).amax() < 1e-5 * (1.0 + s.nu.amax()),
            "t {}: {} vs {}",
            s.t,
            s.nu,
            nu_fd
        );
        let nu_dot_fd = (b.nu - a.nu) / (2.0 * dt);
        assert!(
            (s.nu_dot - nu_dot_fd).amax() < 1e-4 * (1.0 + s.nu_dot.amax()),
            "t {}: {} vs {}",
            s.t,
            s.nu_dot,
            nu_dot_fd
        );
    }
    assert!(states[3000].nu.amax() > 0.1, "the vessel must move");
    // Mean path: 2 m/s along psi_0 = 0.3.
    let drift = states[5999].eta - states[0].eta;
    assert!((drift[0] / (5.999 * 2.0) - 0.3f64.cos()).abs() < 0.2);
}

/// The realised RMS of heave, roll and pitch over 3 hours is within 5 % of
/// sqrt(integral |H(omega, beta)|^2 S(omega) d omega), integrated independently on a fine grid.
fn rms_matches_spectrum(table: &RaoTable, wave_heading: f64, label: &str) {
    let state = sea(3.0, wave_heading);
    let d = Discretisation::default();
    let comps = components(&state, &d, 11).unwrap();
    let dt = 0.25;
    let mut m = VesselMotion::new(table, &comps, 0.0, 0.0, dt, Extrapolation::Hold).unwrap();
    let n = (3.0 * 3600.0 / dt) as usize;
    let mut sum2 = [0.0; 3];
    for _ in 0..n {
        let s = m.state();
        for (acc, k) in sum2.iter_mut().zip([2, 3, 4]) {
            *acc += s.eta[k] * s.eta[k];
        }
        m.step();
    }
    let wp = state.spectrum.omega_p();
    for (acc, k) in sum2.iter().zip([2usize, 3, 4]) {
        let realised = (acc / n as f64).sqrt();
        let steps = 20_000;
        let (lo, hi) = (d.omega_min * wp, d.omega_max * wp);
        let h = (hi - lo) / f64::from(steps);
        let expected = ((0..steps)
            .map(|i| {
                let w = lo + h * (f64::from(i) + 0.5);
                table.interpolate(w, wave_heading)[k].norm_sqr() * state.spectrum.density(w)
            })
            .sum::<f64>()
            * h)
            .sqrt();
        assert!(
            (realised / expected - 1.0).abs() < 0.05,
            "{label} DOF {k}: realised {realised}, spectral {expected}"
        );
    }
}

#[test]
fn realised_rms_matches_the_spectral_integral() {
    rms_matches_spectrum(&synthetic(), PI / 3.0, "synthetic");
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/rao/mss-supply/input.re1");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (_, tables) = parse_re1("input.re1", &text).unwrap();
    // Bow-quartering sea: heave, roll and pitch all excited.
    rms_matches_spectrum(&tables[0], 2.4, "VERES supply vessel");
}

#[test]
fn bad_motion_parameters_are_typed_errors() {
    let comps = components(&sea(1.0, 0.0), &Discretisation::default(), 1).unwrap();
    assert!(
        VesselMotion::new(
            &synthetic(),
            &comps,
            0.0,
            f64::NAN,
            0.1,
            Extrapolation::Hold
        )
        .is_err()
    );
    assert!(VesselMotion::new(&synthetic(), &comps, 0.0, 1.0, 0.0, Extrapolation::Hold).is_err());
}

/// A point on board moves with the vessel: its velocity is the time derivative of its position.
#[test]
fn points_on_board_move_rigidly() {
    let comps = components(
        &sea(3.0, 2.0),
        &Discretisation {
            frequencies: 50,
            ..Discretisation::default()
        },
        9,
    )
    .unwrap();
    let dt = 1e-3;
    let mut m = VesselMotion::new(&synthetic(), &comps, 0.1, 1.0, dt, Extrapolation::Hold).unwrap();
    let crane_base = Vector3::new(-20.7, 0.0, -6.0);
    let mut s = Vec::new();
    for _ in 0..3 {
        s.push(m.state());
        m.step();
    }
    let (p0, _) = s[0].point(&crane_base);
    let (_, v1) = s[1].point(&crane_base);
    let (p2, _) = s[2].point(&crane_base);
    assert!((v1 - (p2 - p0) / (2.0 * dt)).amax() < 1e-5);
}

#[test]
fn recorded_motion_replays_and_rejects_bad_files() {
    let csv = "# a test record\nt,x,y,z,phi,theta,psi,u,v,w,p,q,r\n0,0,0,0,0,0,0,1,0,0,0,0,0\n1,1,0,0.5,0.1,0,0,1,0,0,0,0,0\n3,3,0,-0.5,0,0,0,1,0,0,0,0,0\n";
    let rec = RecordedMotion::parse("rec.csv", csv).unwrap();
    assert_eq!(rec.span(), (0.0, 3.0));
    let (eta, nu) = rec.at(2.0).unwrap();
    assert!((eta[0] - 2.0).abs() < 1e-12 && eta[2].abs() < 1e-12 && (eta[3] - 0.05).abs() < 1e-12);
    assert_eq!(nu[0], 1.0);
    assert!(rec.at(3.5).is_none() && rec.at(f64::NAN).is_none());
    let bad = |text: &str| {
        RecordedMotion::parse("bad.csv", text)
            .unwrap_err()
            .to_string()
    };
    assert!(bad("t,x\n").contains("header"));
    assert!(bad("t,x,y,z,phi,theta,psi,u,v,w,p,q,r\n0,0,0,0,0,0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,0,0,0,0,0,0\n").contains("bad.csv:3: time 0 does not increase"));
    assert!(
        bad("t,x,y,z,phi,theta,psi,u,v,w,p,q,r\n0,0,0,0,0,0,0,0,0,0,0,0\n")
            .contains("expected 13 columns")
    );
    assert!(
        bad("t,x,y,z,phi,theta,psi,u,v,w,p,q,r\n0,0,0,a,0,0,0,0,0,0,0,0,0\n")
            .contains("not a number")
    );
    assert!(
        bad("t,x,y,z,phi,theta,psi,u,v,w,p,q,r\n0,0,0,0,0,0,0,0,0,0,0,0,0\n")
            .contains("two samples")
    );
    assert!(bad("").contains("empty"));
}
