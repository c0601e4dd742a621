//! RAOs from arrays in another code's convention, against values worked out by hand.

use core::f64::consts::PI;
use proptest::prelude::*;
use tac_sea::*;

fn c(re: f64, im: f64) -> C64 {
    C64::new(re, im)
}

/// Long head waves on a free-floating hull in Capytaine's convention (e^{-i omega t}, z up,
/// y port, waves travelling towards -x at wave_direction = pi): zeta = a cos(omega t + k x),
/// and the hull follows it. Heave (z up) is a cos(omega t): X = 1. Surge is the particles'
/// horizontal motion -a sin(omega t) = Re[X a e^{-i omega t}] with X = -i. Pitch about +y
/// (port) is bow down and follows minus the slope, +k a sin(omega t): X = i k (Capytaine gives
/// 1.025, -1.012 i and 1.024 i k for a 20 m barge at 0.2 rad/s). In this crate's convention
/// (e^{+i omega t}, z down, pitch bow up) the same motion is heave -a cos: H = -1; surge
/// -a sin: H = i; pitch the slope -k a sin: H = i k; at heading pi (head sea).
#[test]
fn capytaine_long_head_waves_by_hand() {
    let k = 0.004;
    let x = [
        c(0.0, -1.0),
        c(0.0, 0.0),
        c(1.0, 0.0),
        c(0.0, 0.0),
        c(0.0, k),
        c(0.0, 0.0),
    ];
    let t = from_convention(
        vec![0.2],
        &[PI],
        &[vec![x]],
        Convention::CAPYTAINE,
        false,
        0.0,
        String::new(),
    )
    .unwrap();
    assert_eq!(t.headings(), &[PI]);
    let h = t.at(0, 0).unwrap();
    let want = [
        c(0.0, 1.0),
        c(0.0, 0.0),
        c(-1.0, 0.0),
        c(0.0, 0.0),
        c(0.0, k),
        c(0.0, 0.0),
    ];
    for i in 0..6 {
        assert!(
            (h[i] - want[i]).norm() < 1e-15,
            "dof {i}: {} vs {}",
            h[i],
            want[i]
        );
    }
}

/// Waves travelling towards port (+y in z-up axes, 90 deg) travel towards -y_b in this
/// crate's axes: heading 3 pi / 2; degrees convert, for headings and for rotations.
#[test]
fn z_up_headings_turn_and_degrees_convert() {
    let one = vec![[c(1.0, 0.0); 6]];
    let t = from_convention(
        vec![0.5],
        &[90.0, 0.0],
        &[one.clone(), one.clone()],
        Convention::WAMIT,
        false,
        0.0,
        String::new(),
    )
    .unwrap();
    assert_eq!(t.headings(), &[0.0, 1.5 * PI]);
    let deg = Convention {
        rotation_unit: AngleUnit::Deg,
        ..Convention::TAC
    };
    let t = from_convention(vec![0.5], &[0.3], &[one], deg, false, 0.0, String::new()).unwrap();
    let h = t.at(0, 0).unwrap();
    assert_eq!(h[2], c(1.0, 0.0));
    assert!((h[4].re - PI / 180.0).abs() < 1e-15);
}

/// Mirroring completes one side; headings that land on one direction are refused.
#[test]
fn mirror_and_duplicate_headings() {
    let row = |x: f64| {
        vec![[
            c(x, 0.0),
            c(x, 1.0),
            c(x, 0.0),
            c(x, 1.0),
            c(x, 0.0),
            c(x, 1.0),
        ]]
    };
    let t = from_convention(
        vec![0.5],
        &[0.0, PI / 2.0, PI],
        &[row(1.0), row(2.0), row(3.0)],
        Convention::TAC,
        true,
        0.0,
        String::new(),
    )
    .unwrap();
    assert_eq!(t.headings().len(), 4);
    assert!((t.headings()[3] - 1.5 * PI).abs() < 1e-15);
    let image = t.at(3, 0).unwrap();
    assert_eq!(image[1], c(-2.0, -1.0));
    assert_eq!(image[2], c(2.0, 0.0));
    for dup in [[0.0, 360.0], [-170.0, 190.0]] {
        let e = from_convention(
            vec![0.5],
            &dup,
            &[row(1.0), row(1.0)],
            Convention::WAMIT,
            false,
            0.0,
            String::new(),
        )
        .unwrap_err();
        assert!(e.to_string().contains("same direction"), "{e}");
    }
    let e = from_convention(
        vec![0.5],
        &[0.0],
        &[vec![]],
        Convention::TAC,
        false,
        0.0,
        String::new(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("values must be"), "{e}");
}

proptest! {
    /// Converting out of Capytaine's convention and back by hand (conjugate, signs, -beta)
    /// returns the input; this crate's own convention is the identity.
    #[test]
    fn round_trips(re in prop::array::uniform6(-5.0..5.0f64), im in prop::array::uniform6(-5.0..5.0f64),
                   beta in 0.0..6.0f64) {
        let v: [C64; 6] = core::array::from_fn(|k| c(re[k], im[k]));
        let t = from_convention(vec![1.0], &[beta], &[vec![v]], Convention::TAC, false, 0.0, String::new()).unwrap();
        prop_assert_eq!(t.at(0, 0).unwrap(), v);
        let t = from_convention(vec![1.0], &[beta], &[vec![v]], Convention::CAPYTAINE, false, 0.0, String::new()).unwrap();
        let signs = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];
        let back: [C64; 6] = core::array::from_fn(|k| (t.at(0, 0).unwrap()[k] * signs[k]).conj());
        for k in 0..6 {
            prop_assert!((back[k] - v[k]).norm() <= 1e-15 * (1.0 + v[k].norm()));
        }
        let h = t.headings()[0];
        prop_assert!(((h + beta).rem_euclid(2.0 * PI)).min(2.0 * PI - (h + beta).rem_euclid(2.0 * PI)) < 1e-12);
    }
}
