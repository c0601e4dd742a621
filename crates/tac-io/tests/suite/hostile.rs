//! Regressions of issue 31 in the decoders: a cut KM Binary datagram no longer poisons the next
//! one, and values beyond the physical envelope (`tac_io::envelope`) are refused in every
//! protocol.

use tac_io::kmbinary::{self, KmBinary, KmFields};
use tac_io::{Decoder, MotionSample, Nmea, NmeaSettings, RollConvention, Tss1, envelope, nmea};

fn fields(i: u32) -> KmFields {
    let s = f64::from(i);
    KmFields {
        utc_s: 1.7e9 + 0.01 * s,
        lat_lon: [1.07, 0.077],
        attitude: [0.02 * (s * 0.3).sin(), 0.01 * (s * 0.2).cos(), 1.2],
        heave_up: 1.5 * (s * 0.1).sin(),
        rates: [0.01, -0.02, 0.003],
        velocity_ned: [2.0, -0.5, 0.3 * (s * 0.1).cos()],
        status: 0,
    }
}

fn run<D: Decoder>(d: &mut D, bytes: &[u8]) -> Vec<MotionSample> {
    bytes.iter().filter_map(|&b| d.push(b)).collect()
}

/// The first `cut` bytes of datagram A, then datagram B whole, then C: B and C come out as
/// sent, and nothing mixing A's bytes with B's (regression: with the first 60 bytes of A, the
/// decoder read A's head and B's head as one "good" datagram, pitch rate 51.3 deg/s, north
/// velocity 6.3e22 m/s, and lost B).
#[test]
fn a_cut_datagram_does_not_poison_the_next() {
    let rc = RollConvention::TaitBryan;
    let [a, b, c] = [1, 2, 3].map(|i| kmbinary::encode(&fields(i)));
    let [da, db, dc] = [a, b, c].map(|f| kmbinary::decode(&f, rc).unwrap());
    for cut in 0..kmbinary::FRAME_LEN {
        let mut stream = a[..cut].to_vec();
        stream.extend_from_slice(&b);
        stream.extend_from_slice(&c);
        let mut d = KmBinary::new(rc);
        let out = run(&mut d, &stream);
        assert!(
            out.len() >= 2 && out[out.len() - 2..] == [db, dc],
            "cut at {cut}: {out:?}"
        );
        // A cut in its last bytes leaves A's numbers whole (only the delayed heave, which is
        // not read, is lost): it may pass as A; nothing else may.
        assert!(
            out.iter().all(|s| *s == da || *s == db || *s == dc),
            "cut at {cut}: {out:?}"
        );
        if (8..kmbinary::FRAME_LEN - 7).contains(&cut) {
            assert_eq!(out.len(), 2, "cut at {cut}");
            assert_eq!(d.counters().bad_frames, 1, "cut at {cut}");
        }
    }
}

fn km_with(edit: impl Fn(&mut KmFields)) -> Option<MotionSample> {
    let mut f = fields(1);
    edit(&mut f);
    let mut d = KmBinary::new(RollConvention::TaitBryan);
    run(&mut d, &kmbinary::encode(&f)).pop()
}

/// KM Binary accepted a heave of 1e30 m and 5 km, a north velocity of 1e30 m/s and a roll rate
/// of 1e30 deg/s: every value beyond the envelope is refused, and the values at it pass.
#[test]
fn km_binary_refuses_values_beyond_the_envelope() {
    assert!(km_with(|_| {}).is_some());
    assert!(km_with(|f| f.heave_up = 1e30).is_none());
    assert!(km_with(|f| f.heave_up = 5000.0).is_none());
    assert!(km_with(|f| f.heave_up = -(envelope::HEAVE + 0.1)).is_none());
    assert!(km_with(|f| f.heave_up = envelope::HEAVE - 0.1).is_some());
    assert!(km_with(|f| f.velocity_ned[0] = 1e30).is_none());
    assert!(km_with(|f| f.velocity_ned[1] = envelope::VELOCITY_HORIZONTAL + 1.0).is_none());
    assert!(km_with(|f| f.velocity_ned[2] = envelope::VELOCITY_VERTICAL + 1.0).is_none());
    assert!(km_with(|f| f.rates[0] = 1e30_f64.to_radians()).is_none());
    assert!(km_with(|f| f.rates[2] = envelope::RATE * 1.01).is_none());
    assert!(km_with(|f| f.attitude[0] = envelope::ROLL * 1.01).is_none());
    assert!(km_with(|f| f.attitude[1] = envelope::PITCH * 1.01).is_none());
}

fn psxn(body: &str) -> Option<MotionSample> {
    let mut out = [0u8; nmea::MAX_LEN];
    let n = nmea::frame(format_args!("{body}"), &mut out).unwrap();
    let st = NmeaSettings::default();
    let streamed = run(&mut Nmea::new(st), &out[..n]).pop();
    assert_eq!(streamed, nmea::decode(&out[..n], &st));
    streamed
}

/// `$PSXN,23` accepted a heave of 1e8 m.
#[test]
fn psxn_refuses_a_heave_beyond_the_envelope() {
    assert!(psxn("PSXN,23,1.00,-0.50,120.00,1.50").is_some());
    assert!(psxn("PSXN,23,1.00,-0.50,120.00,100000000").is_none());
    assert!(psxn("PSXN,23,1.00,-0.50,120.00,25.0").is_none());
    assert!(psxn("PSXN,23,75.00,-0.50,120.00,1.50").is_none());
}

/// TSS1 accepted a `+` heave sign, which its format does not have; a flipped digit that puts a
/// value beyond the envelope is refused (heave 1.23 m with '0' -> '8' in the metres' tens:
/// 81.23 m).
#[test]
fn tss1_refuses_a_plus_sign_and_values_beyond_the_envelope() {
    let frame = tac_io::tss1::encode(1.23, 0.01, -0.02, 0.1);
    assert!(run(&mut Tss1::new(), &frame).pop().is_some());
    let mut plus = frame;
    assert_eq!(plus[8], b' ');
    plus[8] = b'+';
    assert!(run(&mut Tss1::new(), &plus).pop().is_none());
    let mut flipped = frame;
    assert_eq!(&flipped[9..13], b"0123");
    flipped[9] = b'8';
    assert!(run(&mut Tss1::new(), &flipped).pop().is_none());
    let mut d = Tss1::new();
    run(&mut d, &flipped);
    assert_eq!(d.counters().bad_frames, 1);
}
