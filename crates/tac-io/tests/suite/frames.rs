//! Frames of each protocol decoded and written by hand: the documented examples, bytes
//! worked out by hand, the CRC check value.

use tac_io::{Quality, RollConvention, datagram, em3000, nmea, tss1};

const DEG: f64 = std::f64::consts::PI / 180.0;

#[test]
fn novatel_example_frame() {
    // NovAtel's example, ":00FFCA -0003F-0325  0319", with the status F.
    let f: &[u8; tss1::FRAME_LEN] = b":00FFCA -0003F-0325  0319\r\n";
    let s = tss1::decode(f).expect("the documented example decodes");
    assert!((s.heave_up.unwrap() + 0.03).abs() < 1e-12);
    assert!((s.roll.unwrap() + 3.25 * DEG).abs() < 1e-12);
    assert!((s.pitch.unwrap() - 3.19 * DEG).abs() < 1e-12);
    // 0xFFCA = -54 bits of 0.0625 cm/s^2.
    assert!((s.accel_up.unwrap() + 54.0 * 0.0625e-2).abs() < 1e-12);
    assert_eq!(s.quality, Quality::Good);
}

#[test]
fn bytes_by_hand() {
    // Roll -3.25 deg (-325 = 0xFEBB), pitch 3.19 deg (319 = 0x013F), heave 0.42 m up,
    // heading 270.5 deg (27050 = 0x69AA), reduced accuracy.
    let f = [0x93, 0x90, 0xbb, 0xfe, 0x3f, 0x01, 42, 0, 0xaa, 0x69];
    let s = em3000::decode(&f, RollConvention::TaitBryan).unwrap();
    assert!((s.roll.unwrap() + 3.25 * DEG).abs() < 1e-12);
    assert!((s.pitch.unwrap() - 3.19 * DEG).abs() < 1e-12);
    assert!((s.heave_up.unwrap() - 0.42).abs() < 1e-12);
    assert!((s.heading.unwrap() - 270.5 * DEG).abs() < 1e-12);
    assert_eq!(s.quality, Quality::Reduced);
    assert_eq!(
        em3000::encode(-3.25 * DEG, 3.19 * DEG, 0.42, 270.5 * DEG)[2..],
        f[2..]
    );
    // Heave 10 m is beyond the format's range: refused.
    let mut g = f;
    g[6..8].copy_from_slice(&1000i16.to_le_bytes());
    assert_eq!(em3000::decode(&g, RollConvention::TaitBryan), None);
}

#[test]
fn documented_examples() {
    let st = nmea::NmeaSettings::default();
    // NovAtel's PASHR example.
    let s = nmea::decode(
        b"$PASHR,163029.000,158.09,T,-0.30,+0.31,+0.01,0.029,0.029,0.059,1,1*3B\r\n",
        &st,
    )
    .expect("NovAtel's example decodes");
    assert!((s.heading.unwrap() - 158.09 * DEG).abs() < 1e-12);
    assert!((s.roll.unwrap() + 0.30 * DEG).abs() < 1e-12);
    assert!((s.pitch.unwrap() - 0.31 * DEG).abs() < 1e-12);
    assert!((s.heave_up.unwrap() - 0.01).abs() < 1e-12);
    assert!((s.time_of_day.unwrap() - (16.0 * 3600.0 + 30.0 * 60.0 + 29.0)).abs() < 1e-9);
    // Seapath's PSXN,23 example (UHDAS documentation), heave positive down.
    let s = nmea::decode(b"$PSXN,23,0.05,0.05,89.40,0.00*0D", &st).unwrap();
    assert!((s.heading.unwrap() - 89.4 * DEG).abs() < 1e-12);
    let s = nmea::decode(b"$INHDT,235.18,T*18", &st).unwrap();
    assert!((s.heading.unwrap() - 235.18 * DEG).abs() < 1e-12);
    assert_eq!(
        nmea::decode(b"$INHDT,235.18,T*19", &st),
        None,
        "wrong checksum"
    );
}

#[test]
fn framing_writes_the_checksum() {
    let mut out = [0; nmea::MAX_LEN];
    let n = nmea::frame(format_args!("INHDT,235.18,T"), &mut out).unwrap();
    assert_eq!(&out[..n], b"$INHDT,235.18,T*18\r\n");
}

#[test]
fn crc_check_value() {
    assert_eq!(datagram::crc16(b"123456789"), 0x29b1);
}

/// Regression (CI of stop 24): a heading of 359.9996 deg went out as `360.000` and the
/// decoder refused it. A unit that rounds prints the same: 360 reads as north, above it is bad,
/// and the writer rounds before it wraps.
#[test]
fn heading_of_360_deg_is_north() {
    let st = nmea::NmeaSettings::default();
    let sentence = |body: &str| {
        let mut out = [0; nmea::MAX_LEN];
        let n = nmea::frame(format_args!("{body}"), &mut out).unwrap();
        nmea::decode(&out[..n], &st)
    };
    assert_eq!(sentence("INHDT,360.000,T").unwrap().heading, Some(0.0));
    assert_eq!(
        sentence("PSXN,23,1.0,2.0,360.00,0.10").unwrap().heading,
        Some(0.0)
    );
    assert_eq!(sentence("INHDT,360.001,T"), None);

    let view = tac_io::SensorView {
        attitude: [0.0, 0.0, -0.0004 * DEG],
        heave_up: 0.0,
        lat_lon: [0.0; 2],
        velocity_ned: [0.0; 3],
        rates: [0.0; 3],
    };
    let mut out = [0u8; tac_io::MAX_FRAME];
    for wire in [tac_io::Wire::Psxn23(st), tac_io::Wire::Pashr(st)] {
        let n = wire.encode(&view, 0.0, &mut out);
        let text = core::str::from_utf8(&out[..n]).unwrap();
        let field = if matches!(wire, tac_io::Wire::Psxn23(_)) {
            4
        } else {
            2
        };
        assert_eq!(text.split(',').nth(field), Some("0.000"), "{text}");
    }
}
