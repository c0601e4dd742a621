//! Every convention against a frame worked out by hand: heave sign, roll definition, Euler
//! order, units, lever arm and mounting rotation.

use tac_io::{
    Decoder, Em3000, MotionSample, Mounting, Nmea, NmeaSettings, Quality, RollConvention, Tss1,
    em3000, euler_zyx, nmea, tss1,
};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn eta(m: &Mounting, s: &MotionSample) -> [f64; 6] {
    m.vessel_eta(s).unwrap().map(|x| x.unwrap_or(f64::NAN))
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn heave_up_on_the_wire_is_z_down_in_n() {
    // TSS1 heave " 0123" = +1.23 m, up: the vessel 1.23 m above its mean, z = -1.23 in {n}.
    let f: &[u8; 27] = b":000000  0123U 0000  0000\r\n";
    let s = tss1::decode(f).unwrap();
    assert_eq!(s.heave_up, Some(1.23));
    assert!(close(eta(&Mounting::default(), &s)[2], -1.23, 1e-12));
    // EM3000 heave -42 cm (positive up): z = +0.42.
    let s = em3000::decode(
        &em3000::encode(0.0, 0.0, -0.42, 0.0),
        RollConvention::TaitBryan,
    )
    .unwrap();
    assert!(close(eta(&Mounting::default(), &s)[2], 0.42, 1e-12));
    // PSXN,23 heave 0.50 (positive down by default): z = +0.50; PASHR +0.50 (up): z = -0.50.
    let st = NmeaSettings::default();
    let mut out = [0; nmea::MAX_LEN];
    let n = nmea::frame(format_args!("PSXN,23,0.00,0.00,10.00,0.50"), &mut out).unwrap();
    let s = nmea::decode(&out[..n], &st).unwrap();
    assert!(close(eta(&Mounting::default(), &s)[2], 0.5, 1e-12));
    let n = nmea::frame(
        format_args!("PASHR,000000.000,10.00,T,+0.00,+0.00,+0.50,0.1,0.1,0.1,1,1"),
        &mut out,
    )
    .unwrap();
    let s = nmea::decode(&out[..n], &st).unwrap();
    assert!(close(eta(&Mounting::default(), &s)[2], -0.5, 1e-12));
}

#[test]
fn units_are_hundredths_of_degrees_and_centimetres() {
    let f: &[u8; 27] = b":000000 -0001U-1000  0025\r\n";
    let s = tss1::decode(f).unwrap();
    assert_eq!(s.heave_up, Some(-0.01));
    assert!(close(s.roll.unwrap(), -10.0 * DEG, 1e-15));
    assert!(close(s.pitch.unwrap(), 0.25 * DEG, 1e-15));
    assert_eq!(s.roll_convention, RollConvention::Horizontal);
}

#[test]
fn horizontal_roll_becomes_tait_bryan() {
    // phi = 10 deg, theta = 20 deg: the sensor's y axis dips sin(phi) cos(theta) =
    // 0.173648 * 0.939693 = 0.163176 below the horizon: roll from the horizontal asin(0.163176)
    // = 9.391286 deg.
    let s = MotionSample {
        roll: Some(9.391286 * DEG),
        pitch: Some(20.0 * DEG),
        heading: Some(0.0),
        heave_up: None,
        roll_convention: RollConvention::Horizontal,
        ..MotionSample::default()
    };
    let e = eta(&Mounting::default(), &s);
    assert!(close(e[3], 10.0 * DEG, 2e-6), "phi {}", e[3] / DEG);
    assert!(close(e[4], 20.0 * DEG, 1e-12));
    // The same numbers as Tait-Bryan roll are taken as they are.
    let e = eta(
        &Mounting::default(),
        &MotionSample {
            roll_convention: RollConvention::TaitBryan,
            ..s
        },
    );
    assert!(close(e[3], 9.391286 * DEG, 1e-12));
}

#[test]
fn euler_order_is_zyx() {
    // Heading 90 deg (east), pitch 10 deg bow up: the bow points east and up, so x_b in {n}
    // (NED) is [0, cos 10, -sin 10] = [0, 0.984808, -0.173648].
    let r = tac_kinematics::frames::r_b_n(0.0, 10.0 * DEG, 90.0 * DEG);
    let x = r.column(0);
    assert!(close(x[0], 0.0, 1e-12) && close(x[1], 0.984808, 1e-6) && close(x[2], -0.173648, 1e-6));
    // Roll 5 deg then: the starboard axis dips by sin 5 cos 10 (z down positive).
    let r = tac_kinematics::frames::r_b_n(5.0 * DEG, 10.0 * DEG, 90.0 * DEG);
    assert!(close(r[(2, 1)], 0.087156 * 0.984808, 1e-6));
    let back = euler_zyx(&r);
    assert!(
        close(back[0], 5.0 * DEG, 1e-12)
            && close(back[1], 10.0 * DEG, 1e-12)
            && close(back[2], 90.0 * DEG, 1e-12)
    );
}

#[test]
fn lever_arm_removes_the_heave_of_pitch_and_roll() {
    // MRU 10 m forward, 5 m to starboard, 8 m above the origin: r = [10, 5, -8] in {b}. Vessel
    // origin 0.5 m down, pitch 2 deg bow up, no roll. The MRU's z in {n}:
    // 0.5 + (-sin 2) 10 + (cos 2)(-8) = 0.5 - 0.348995 - 7.995126 = -7.844121; at rest -8, so
    // it reads heave up = -7.844121 - (-8) negated = -0.155879 m (by hand).
    let m = Mounting {
        lever_arm_b: [10.0, 5.0, -8.0],
        ..Mounting::default()
    };
    let s = MotionSample {
        roll: Some(0.0),
        pitch: Some(2.0 * DEG),
        heading: Some(0.0),
        heave_up: Some(-0.155879),
        ..MotionSample::default()
    };
    assert!(close(eta(&m, &s)[2], 0.5, 1e-6));
    // Roll 3 deg (starboard down) as well: the MRU's z is
    // 0.5 - 0.348995 + 0.999391 * (0.052336 * 5 - 0.998630 * 8) = -7.571644.
    let z_mru = 0.5 - (2.0 * DEG).sin() * 10.0
        + (2.0 * DEG).cos() * ((3.0 * DEG).sin() * 5.0 - (3.0 * DEG).cos() * 8.0);
    assert!(close(z_mru, -7.571644, 1e-6));
    let s = MotionSample {
        roll: Some(3.0 * DEG),
        heave_up: Some(-(z_mru + 8.0)),
        ..s
    };
    assert!(close(eta(&m, &s)[2], 0.5, 1e-9));
}

#[test]
fn mounting_rotation_turns_the_sensor_axes_into_the_vessels() {
    // MRU mounted turned 90 deg to starboard (its x along the vessel's y). Vessel: roll 4 deg
    // (starboard down), heading 30 deg. The MRU's x axis (starboard) dips: it reads pitch -4
    // deg, roll 0, heading 120 deg.
    let m = Mounting {
        angles_b: [0.0, 0.0, 90.0 * DEG],
        ..Mounting::default()
    };
    let s = MotionSample {
        roll: Some(0.0),
        pitch: Some(-4.0 * DEG),
        heading: Some(120.0 * DEG),
        ..MotionSample::default()
    };
    let e = eta(&m, &s);
    assert!(close(e[3], 4.0 * DEG, 1e-12), "roll {}", e[3] / DEG);
    assert!(close(e[4], 0.0, 1e-12));
    assert!(close(e[5], 30.0 * DEG, 1e-12));
}

#[test]
fn stream_decoders_agree_with_frame_decoders_and_flag_quality() {
    let mut d = Em3000::new(RollConvention::TaitBryan);
    let mut f = em3000::encode(0.01, 0.02, 0.3, 1.0);
    f[0] = 0xa3; // sensor error
    let s = f.iter().find_map(|&b| d.push(b)).unwrap();
    assert_eq!(s.quality, Quality::Invalid);
    assert_eq!(
        Mounting::default().vessel_eta(&s),
        None,
        "invalid data give no eta"
    );
    let mut t = Tss1::new();
    let frame = tss1::encode(0.5, 0.01, -0.02, 0.0);
    assert_eq!(frame.iter().find_map(|&b| t.push(b)), tss1::decode(&frame));
    let mut n = Nmea::new(NmeaSettings::default());
    let s = b"junk$INHDT,235.18,T*18\r\n"
        .iter()
        .find_map(|&b| n.push(b))
        .unwrap();
    assert!(close(s.heading.unwrap(), 235.18 * DEG, 1e-12));
    assert_eq!(n.counters().skipped_bytes, 4);
}

#[test]
fn without_a_heading_the_fallback_is_the_vessels() {
    // Regression: a TSS1 sensor turned 2 deg in yaw made the fallback the sensor's heading,
    // turning the vessel 2 deg (0.7 m at a 20 m crane tip; e_c 1031 mm against 565 mm).
    let m = Mounting {
        angles_b: [0.0, 0.0, 2.0 * DEG],
        heading_fallback: 30.0 * DEG,
        ..Mounting::default()
    };
    let s = MotionSample {
        roll: Some(1.0 * DEG),
        pitch: Some(0.5 * DEG),
        heave_up: Some(0.0),
        ..MotionSample::default()
    };
    let e = eta(&m, &s);
    assert!(close(e[5], 30.0 * DEG, 1e-12), "heading {}", e[5] / DEG);
}

/// A NaN attitude stays NaN through the conversion, in f64 and in f32, so the controller sees
/// a non-finite reading (regression guard: clamping before the arcsine must not turn NaN into
/// +-pi/2, as `max`/`min` would).
#[test]
fn a_nan_attitude_stays_nan() {
    for convention in [RollConvention::TaitBryan, RollConvention::Horizontal] {
        let s = MotionSample {
            roll: Some(f64::NAN),
            pitch: Some(0.01),
            roll_convention: convention,
            ..Default::default()
        };
        let m = Mounting::default();
        assert!(m.vessel_motion(&s).unwrap().eta[3].unwrap().is_nan());
        assert!(
            m.vessel_motion_as::<f32>(&s).unwrap().eta[3]
                .unwrap()
                .is_nan()
        );
    }
}
