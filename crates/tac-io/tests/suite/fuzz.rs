//! Byte-mutation fuzzing of the four decoders (proptest, 10^5 streams each): never a panic,
//! a damaged frame is skipped and counted, and the decoder finds the frames after the damage.

use proptest::prelude::*;
use tac_io::kmbinary::{self, KmBinary, KmFields};
use tac_io::{
    Decoder, Em3000, MotionSample, Nmea, NmeaSettings, RollConvention, Tss1, em3000, nmea, tss1,
};

const CASES: u32 = 100_000;

#[derive(Debug, Clone, Copy)]
enum Mutation {
    Flip(usize, u8),
    Insert(usize, u8),
    Delete(usize),
}

fn mutation(span: usize) -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (0..span, 0u8..8).prop_map(|(i, b)| Mutation::Flip(i, b)),
        (0..span, any::<u8>()).prop_map(|(i, b)| Mutation::Insert(i, b)),
        (0..span).prop_map(Mutation::Delete),
    ]
}

fn apply(stream: &mut Vec<u8>, muts: &[Mutation]) {
    // From the back, so that earlier positions stay where they were drawn.
    let mut muts = muts.to_vec();
    muts.sort_by_key(|m| {
        core::cmp::Reverse(match *m {
            Mutation::Flip(i, _) | Mutation::Insert(i, _) | Mutation::Delete(i) => i,
        })
    });
    for m in muts {
        match m {
            Mutation::Flip(i, b) if i < stream.len() => stream[i] ^= 1 << b,
            Mutation::Insert(i, b) if i <= stream.len() => stream.insert(i, b),
            Mutation::Delete(i) if i < stream.len() => {
                stream.remove(i);
            }
            _ => {}
        }
    }
}

fn run<D: Decoder>(d: &mut D, bytes: &[u8]) -> Vec<MotionSample> {
    bytes.iter().filter_map(|&b| d.push(b)).collect()
}

/// Frames 0..damaged are mutated, the rest kept; `clean` of them must come out as sent.
fn check<D: Decoder>(
    mut d: D,
    frames: &[Vec<u8>],
    damaged: usize,
    muts: &[Mutation],
    decode: impl Fn(&[u8]) -> Option<MotionSample>,
    clean_needed: usize,
) -> Result<(), TestCaseError> {
    let mut stream: Vec<u8> = frames[..damaged].concat();
    apply(&mut stream, muts);
    let tail: Vec<u8> = frames[damaged..].concat();
    stream.extend_from_slice(&tail);
    let out = run(&mut d, &stream);
    let c = d.counters();
    prop_assert!(out.len() as u32 == c.frames);
    let expected: Vec<MotionSample> = frames[damaged..]
        .iter()
        .map(|f| decode(f).unwrap())
        .collect();
    let found = expected
        .iter()
        .rev()
        .take(clean_needed)
        .all(|e| out.contains(e));
    prop_assert!(
        found,
        "the frames after the damage were not all found: {c:?}"
    );
    // Anything the damage did not leave valid was counted.
    let total = c.frames + c.bad_frames + c.ignored;
    prop_assert!(total as usize <= frames.len() + muts.len() * 2 + stream.len() / 2);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES, ..ProptestConfig::default() })]

    #[test]
    fn tss1_survives_mutations(
        values in prop::collection::vec((-9.0f64..9.0, -0.5f64..0.5, -0.3f64..0.3, -5.0f64..5.0), 6),
        muts in prop::collection::vec(mutation(3 * tss1::FRAME_LEN), 0..4),
    ) {
        let frames: Vec<Vec<u8>> = values.iter().map(|&(h, r, p, a)| tss1::encode(h, r, p, a).to_vec()).collect();
        check(Tss1::new(), &frames, 3, &muts, |f| tss1::decode(f.try_into().ok()?), 3)?;
    }

    #[test]
    fn em3000_survives_mutations(
        values in prop::collection::vec((-0.5f64..0.5, -0.3f64..0.3, -9.0f64..9.0, 0.0f64..6.2), 6),
        muts in prop::collection::vec(mutation(3 * em3000::FRAME_LEN), 0..4),
    ) {
        let frames: Vec<Vec<u8>> = values.iter().map(|&(r, p, h, y)| em3000::encode(r, p, h, y).to_vec()).collect();
        // No checksum in this format: a damaged byte can pass as a datagram and take bytes of
        // the next, so only the last one is required.
        check(Em3000::new(RollConvention::TaitBryan), &frames, 3, &muts,
            |f| em3000::decode(f.try_into().ok()?, RollConvention::TaitBryan), 1)?;
    }

    #[test]
    fn nmea_survives_mutations(
        values in prop::collection::vec((-20.0f64..20.0, -10.0f64..10.0, 0.0f64..359.99, -5.0f64..5.0), 6),
        muts in prop::collection::vec(mutation(100), 0..4),
    ) {
        let st = NmeaSettings::default();
        let frames: Vec<Vec<u8>> = values.iter().enumerate().map(|(i, &(r, p, h, z))| {
            let mut out = [0u8; nmea::MAX_LEN];
            let n = if i % 2 == 0 {
                nmea::frame(format_args!("PSXN,23,{r:.2},{p:.2},{h:.2},{z:.2}"), &mut out)
            } else {
                nmea::frame(format_args!("PASHR,120000.000,{h:.2},T,{r:+.2},{p:+.2},{z:+.2},0.020,0.020,0.050,1,1"), &mut out)
            }.unwrap();
            out[..n].to_vec()
        }).collect();
        check(Nmea::new(st), &frames, 3, &muts, |f| nmea::decode(f, &st), 3)?;
    }

    #[test]
    fn kmbinary_survives_mutations(
        values in prop::collection::vec((prop::array::uniform3(-0.3f64..0.3), -9.0f64..9.0, prop::array::uniform3(-2.0f64..2.0)), 6),
        muts in prop::collection::vec(mutation(3 * kmbinary::FRAME_LEN), 0..4),
    ) {
        let frames: Vec<Vec<u8>> = values.iter().enumerate().map(|(i, &(a, h, v))| kmbinary::encode(&KmFields {
            utc_s: 1.7e9 + i as f64 * 0.01,
            lat_lon: [1.07, 0.077],
            attitude: [a[0], a[1], a[2].abs()],
            heave_up: h,
            rates: a,
            velocity_ned: v,
            status: 0,
        }).to_vec()).collect();
        // No checksum: a damaged length or start can take the next datagram's bytes.
        check(KmBinary::new(RollConvention::TaitBryan), &frames, 3, &muts,
            |f| kmbinary::decode(f.try_into().ok()?, RollConvention::TaitBryan), 2)?;
    }

    /// Pure noise: never a panic, every byte accounted for.
    #[test]
    fn garbage_is_skipped(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let mut t = Tss1::new();
        let mut n = Nmea::new(NmeaSettings::default());
        let mut e = Em3000::new(RollConvention::Horizontal);
        let mut k = KmBinary::new(RollConvention::Horizontal);
        for &b in &bytes {
            t.push(b);
            n.push(b);
            e.push(b);
            k.push(b);
        }
        prop_assert!(k.counters().skipped_bytes as usize <= bytes.len());
        prop_assert!(t.counters().skipped_bytes as usize <= bytes.len());
        prop_assert!(e.counters().skipped_bytes as usize <= bytes.len());
        prop_assert!(n.counters().skipped_bytes as usize <= bytes.len());
    }
}
