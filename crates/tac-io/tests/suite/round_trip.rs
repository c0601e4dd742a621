//! The sending side and the receiving side are inverses: for any vessel motion and mounting,
//! what the sensor reports, written in each protocol and read back, gives the motion to the
//! protocol's resolution.

#![allow(clippy::needless_range_loop)] // parallel arrays indexed by degree of freedom

use proptest::prelude::*;
use tac_io::{Decoder, MAX_FRAME, Mounting, NmeaSettings, RollConvention, Wire};

fn eta() -> impl Strategy<Value = [f64; 6]> {
    (
        prop::array::uniform3(-2.0f64..2.0),
        -0.2f64..0.2,
        -0.15f64..0.15,
        -3.1f64..3.1,
    )
        .prop_map(|([x, y, z], phi, theta, psi)| [x, y, z, phi, theta, psi])
}

fn nu() -> impl Strategy<Value = [f64; 6]> {
    (
        prop::array::uniform3(-1.5f64..1.5),
        prop::array::uniform3(-0.1f64..0.1),
    )
        .prop_map(|(v, w)| [v[0], v[1], v[2], w[0], w[1], w[2]])
}

fn mounting() -> impl Strategy<Value = Mounting> {
    (
        prop::array::uniform3(-15.0f64..15.0),
        prop::array::uniform3(-0.05f64..0.05),
    )
        .prop_map(|(lever_arm_b, angles_b)| Mounting {
            lever_arm_b,
            angles_b,
            heading_fallback: 0.0,
            reference_lat_lon: [61.2f64.to_radians(), 4.4f64.to_radians()],
        })
}

fn angle_diff(a: f64, b: f64) -> f64 {
    (a - b + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 4000, ..ProptestConfig::default() })]

    #[test]
    fn view_then_conversion_is_identity(e in eta(), n in nu(), m in mounting()) {
        let v = m.sensor_view(&e, &n);
        let s = tac_io::MotionSample {
            roll: Some(v.attitude[0]),
            pitch: Some(v.attitude[1]),
            heading: Some(v.attitude[2].rem_euclid(std::f64::consts::TAU)),
            heave_up: Some(v.heave_up),
            lat_lon: Some(v.lat_lon),
            velocity_ned: Some(v.velocity_ned),
            rates: Some(v.rates),
            ..Default::default()
        };
        let back = m.vessel_motion(&s).unwrap();
        for k in 0..3 {
            prop_assert!((back.eta[k].unwrap() - e[k]).abs() < 1e-7, "eta[{}]", k);
        }
        for k in 3..6 {
            prop_assert!(angle_diff(back.eta[k].unwrap(), e[k]).abs() < 1e-9);
        }
        // The rates against eqs. 35 and 53 applied directly (R_b^n v, T(Theta) omega).
        let d = tac_io::predict::eta_dot(&e, &n).unwrap();
        for k in 0..6 {
            prop_assert!((back.eta_dot[k].unwrap() - d[k]).abs() < 1e-9, "eta_dot[{}]", k);
        }
    }

    /// The conversion in f32 (what the Cortex-M4F firmware runs) gives the f64 one's motion
    /// to f32's rounding, with either roll convention and with or without a heading.
    #[test]
    fn the_conversion_in_f32_agrees_with_f64(
        e in eta(), n in nu(), m in mounting(), horizontal in any::<bool>(), heading in any::<bool>(),
    ) {
        let v = m.sensor_view(&e, &n);
        let s = tac_io::MotionSample {
            roll: Some(v.attitude[0]),
            pitch: Some(v.attitude[1]),
            heading: heading.then(|| v.attitude[2].rem_euclid(std::f64::consts::TAU)),
            heave_up: Some(v.heave_up),
            lat_lon: Some(v.lat_lon),
            velocity_ned: Some(v.velocity_ned),
            rates: Some(v.rates),
            roll_convention: if horizontal { RollConvention::Horizontal } else { RollConvention::TaitBryan },
            ..Default::default()
        };
        let (wide, narrow) = (m.vessel_motion(&s).unwrap(), m.vessel_motion_as::<f32>(&s).unwrap());
        for k in 0..6 {
            // Metres through a 15 m lever arm, radians, m/s and rad/s.
            let tol = if k < 3 { 2e-5 } else { 1e-6 };
            let (a, b) = (wide.eta[k].unwrap(), f64::from(narrow.eta[k].unwrap()));
            let diff = if k < 3 { a - b } else { angle_diff(a, b) };
            prop_assert!(diff.abs() < tol, "eta[{}]: {} against {}", k, b, a);
            let (a, b) = (wide.eta_dot[k].unwrap(), f64::from(narrow.eta_dot[k].unwrap()));
            prop_assert!((a - b).abs() < 1e-5, "eta_dot[{}]: {} against {}", k, b, a);
        }
    }

    #[test]
    fn every_protocol_round_trips_to_its_resolution(e in eta(), n in nu(), m in mounting(), t in 0.0f64..86_000.0) {
        let st = NmeaSettings::default();
        for (wire, heading, z_tol, a_tol) in [
            (Wire::Tss1, false, 0.0051, 0.0051),
            (Wire::Em3000(RollConvention::Horizontal), true, 0.0051, 0.0051),
            (Wire::Pashr(st), true, 0.00051, 0.00051),
            (Wire::Psxn23(st), true, 0.00051, 0.00051),
            (Wire::KmBinary(RollConvention::TaitBryan), true, 1e-6, 1e-5),
        ] {
            let mut out = [0u8; MAX_FRAME];
            let len = wire.encode(&m.sensor_view(&e, &n), t, &mut out);
            let mut d = wire.decoder();
            let s = out[..len].iter().find_map(|&b| d.push(b));
            prop_assert!(s.is_some(), "{wire:?} frame not decoded: {:?}", String::from_utf8_lossy(&out[..len]));
            let mut m2 = m;
            m2.heading_fallback = e[5];
            let motion = m2.vessel_motion(&s.unwrap()).unwrap();
            let back = motion.eta;
            // Angles to half a unit of the last digit (deg), heave 1 cm / 1 mm, through the
            // lever arm's rotation (15 m x the angle rounding).
            let deg = std::f64::consts::PI / 180.0;
            prop_assert!((back[2].unwrap() - e[2]).abs() < z_tol + 15.0 * 3.0 * a_tol * deg, "{wire:?} z {:?} {}", back[2], e[2]);
            for k in 3..5 {
                prop_assert!(angle_diff(back[k].unwrap(), e[k]).abs() < 3.0 * a_tol * deg, "{wire:?} {k}");
            }
            if let Wire::KmBinary(_) = wire {
                // Position in f64 degrees; angles (through the lever arm), velocities and rates
                // in f32.
                let want = tac_io::predict::eta_dot(&e, &n).unwrap();
                for k in 0..2 {
                    prop_assert!((back[k].unwrap() - e[k]).abs() < 2e-5, "eta[{k}]");
                }
                for k in 0..6 {
                    prop_assert!((motion.eta_dot[k].unwrap() - want[k]).abs() < 1e-5, "eta_dot[{k}]");
                }
            }
            if heading {
                prop_assert!(angle_diff(back[5].unwrap(), e[5]).abs() < 3.0 * a_tol * deg, "{wire:?} heading");
            }
        }
    }
}
