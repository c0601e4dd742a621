//! NMEA 0183 motion and heading sentences: `$PASHR` (attitude), `$PSXN,23` (Kongsberg Seapath
//! roll, pitch, heading, heave) and `$--HDT` (true heading, any talker).
//!
//! Framing (NMEA 0183): `$`, at most 82 bytes up to and including CR LF, fields separated by
//! commas, `*hh` the XOR of the bytes between `$` and `*` in hex. A sentence without its
//! checksum is refused (all three always carry one).
//!
//! - `$PASHR,hhmmss.sss,HHH.HH,T,RRR.RR,PPP.PP,xHHH.HH,a.aaa,b.bbb,c.ccc,d[,e]*hh` (Trimble,
//!   NovAtel OEM7 "PASHR", Applanix POS MV "$PASHR"): UTC time, true heading, roll, pitch,
//!   heave (m; an empty or reserved field on some units), accuracies, aiding flags. POS MV
//!   sends roll in either convention (a setting); the sign of heave is not fixed by the public
//!   documents: both are decoder settings ([`NmeaSettings`]).
//! - `$PSXN,23,roll,pitch,heading,heave*hh` (Kongsberg Seapath): roll positive port side up,
//!   pitch bow up, heading true, heave m; other `$PSXN` numbers are counted as ignored.
//! - `$--HDT,x.x,T*hh`: true heading, deg.
//!
//! A heading of exactly 360 deg (a rounded 359.9996) is read as 0; above 360 is bad.
//!
//! Every angle arrives in degrees and leaves in rad; any other well-formed sentence is counted
//! as ignored, not bad.

use crate::number::{decimal, digits, hex_digit, wrap};
use crate::sample::{
    Counters, DEG, Decoder, Framed, HeaveSign, MotionSample, Quality, RollConvention,
};

/// Longest sentence, `$` to LF (NMEA 0183).
pub const MAX_LEN: usize = 82;

/// What the public documents leave to the unit's configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NmeaSettings {
    /// Roll convention of `$PASHR` and `$PSXN,23`.
    pub roll_convention: RollConvention,
    /// Sign of `$PASHR`'s heave.
    pub pashr_heave: HeaveSign,
    /// Sign of `$PSXN,23`'s heave.
    pub psxn_heave: HeaveSign,
}

impl Default for NmeaSettings {
    /// Tait-Bryan roll; heave positive up in `$PASHR` (as TSS1, which POS MV's "PASHR-TSS"
    /// variant follows) and positive down in `$PSXN,23` (as Seapath's own KM Binary). Neither
    /// sign is stated in the public descriptions of these sentences found here: check both
    /// against the unit's configuration.
    fn default() -> Self {
        Self {
            roll_convention: RollConvention::TaitBryan,
            pashr_heave: HeaveSign::Up,
            psxn_heave: HeaveSign::Down,
        }
    }
}

/// The streaming NMEA decoder.
#[derive(Debug, Clone)]
pub struct Nmea {
    frame: Framed<MAX_LEN>,
    settings: NmeaSettings,
    counters: Counters,
}

impl Nmea {
    /// A decoder with these settings, waiting for a `$`.
    pub fn new(settings: NmeaSettings) -> Self {
        Self {
            frame: Framed::new(),
            settings,
            counters: Counters::default(),
        }
    }
}

/// Outcome of one sentence.
enum Sentence {
    Sample(MotionSample),
    Ignored,
    Bad,
}

/// The fields of a sentence body (between `$` and `*`), at most 16.
fn fields(body: &[u8]) -> ([&[u8]; 16], usize) {
    let mut out: [&[u8]; 16] = [&[]; 16];
    let mut n = 0;
    for f in body.split(|&b| b == b',') {
        if let Some(slot) = out.get_mut(n) {
            *slot = f;
        }
        n += 1;
    }
    (out, n)
}

fn degrees(f: &[u8]) -> Option<f64> {
    decimal(f).map(|d| d * DEG)
}

fn heave(f: &[u8], sign: HeaveSign) -> Option<f64> {
    decimal(f).map(|h| match sign {
        HeaveSign::Up => h,
        HeaveSign::Down => -h,
    })
}

/// hhmmss[.sss] as seconds of the day.
fn time_of_day(f: &[u8]) -> Option<f64> {
    let h = f64::from(digits(f.get(0..2)?)?);
    let m = f64::from(digits(f.get(2..4)?)?);
    let s = decimal(f.get(4..)?)?;
    (h < 24.0 && m < 60.0 && s < 61.0).then_some(h * 3600.0 + m * 60.0 + s)
}

/// A true heading in [0, 360] deg, wrapped into [0, 360) as KM Binary's: a unit that rounds
/// 359.9996 deg to the sentence's resolution prints `360.000`, north.
fn heading_in_range(h: f64) -> Option<f64> {
    (0.0..=360.0 * DEG)
        .contains(&h)
        .then(|| wrap(h, 360.0 * DEG))
}

fn parse(body: &[u8], s: &NmeaSettings) -> Sentence {
    let (f, n) = fields(body);
    let id = f[0];
    if id == b"PASHR" {
        pashr(&f, n, s)
    } else if id == b"PSXN" {
        psxn(&f, n, s)
    } else if id.len() == 5 && id[2..] == *b"HDT" && id[..2].iter().all(u8::is_ascii_uppercase) {
        hdt(&f, n, s)
    } else {
        Sentence::Ignored
    }
}

/// The fields of a sentence (the rest empty).
type Fields<'a> = [&'a [u8]; 16];

/// A sample of what a sentence carries.
fn sample(
    s: &NmeaSettings,
    attitude: Option<(f64, f64)>,
    heading: Option<f64>,
    heave_up: Option<f64>,
    time_of_day: Option<f64>,
) -> MotionSample {
    MotionSample {
        roll: attitude.map(|a| a.0),
        pitch: attitude.map(|a| a.1),
        heading,
        heave_up,
        accel_up: None,
        time_of_day,
        quality: Quality::Good,
        roll_convention: s.roll_convention,
        ..MotionSample::default()
    }
}

/// Roll and pitch, if both are given and within +-180 and +-90 degrees.
fn attitude(roll: Option<f64>, pitch: Option<f64>) -> Option<(f64, f64)> {
    roll.zip(pitch)
        .filter(|(r, p)| r.abs() <= 180.0 * DEG && p.abs() <= 90.0 * DEG)
}

/// `$PASHR,hhmmss.ss,HHH.HH,T,RRR.RR,PPP.PP,heave,...`.
fn pashr(f: &Fields<'_>, n: usize, s: &NmeaSettings) -> Sentence {
    if !(11..=12).contains(&n) {
        return if f[1] == b"ATT" || f[1] == b"AT2" {
            Sentence::Ignored
        } else {
            Sentence::Bad
        };
    }
    let Some(att) = attitude(degrees(f[4]), degrees(f[5])) else {
        return Sentence::Bad;
    };
    let heading = if f[2].is_empty() {
        None
    } else {
        match degrees(f[2]).and_then(heading_in_range) {
            Some(h) => Some(h),
            None => return Sentence::Bad,
        }
    };
    if f[3] != b"T" && !f[3].is_empty() {
        return Sentence::Bad;
    }
    let time = if f[1].is_empty() {
        None
    } else {
        match time_of_day(f[1]) {
            Some(t) => Some(t),
            None => return Sentence::Bad,
        }
    };
    Sentence::Sample(sample(
        s,
        Some(att),
        heading,
        heave(f[6], s.pashr_heave),
        time,
    ))
}

/// `$PSXN,23,roll,pitch,heading,heave`.
fn psxn(f: &Fields<'_>, n: usize, s: &NmeaSettings) -> Sentence {
    if f[1] != b"23" {
        return Sentence::Ignored;
    }
    if n != 6 {
        return Sentence::Bad;
    }
    let Some(att) = attitude(degrees(f[2]), degrees(f[3])) else {
        return Sentence::Bad;
    };
    let Some(heading) = degrees(f[4]).and_then(heading_in_range) else {
        return Sentence::Bad;
    };
    let Some(h) = heave(f[5], s.psxn_heave) else {
        return Sentence::Bad;
    };
    Sentence::Sample(sample(s, Some(att), Some(heading), Some(h), None))
}

/// `$--HDT,heading,T`.
fn hdt(f: &Fields<'_>, n: usize, s: &NmeaSettings) -> Sentence {
    if n != 3 || f[2] != b"T" {
        return Sentence::Bad;
    }
    match degrees(f[1]).and_then(heading_in_range) {
        Some(h) => Sentence::Sample(sample(s, None, Some(h), None, None)),
        None => Sentence::Bad,
    }
}

/// The XOR checksum of a sentence body.
pub fn checksum(body: &[u8]) -> u8 {
    body.iter().fold(0, |a, b| a ^ b)
}

/// Checks framing and checksum of a whole sentence (`$` .. `*hh`, CR LF or LF stripped) and
/// returns the body.
fn body(sentence: &[u8]) -> Option<&[u8]> {
    let (&first, rest) = sentence.split_first()?;
    if first != b'$' || rest.len() < 3 {
        return None;
    }
    let (body, tail) = rest.split_at(rest.len() - 3);
    if tail[0] != b'*' {
        return None;
    }
    let sum = (hex_digit(tail[1])? << 4) | hex_digit(tail[2])?;
    if body
        .iter()
        .any(|&b| !(0x20..0x7f).contains(&b) || b == b'$' || b == b'*')
    {
        return None;
    }
    (checksum(body) == sum).then_some(body)
}

/// Decodes one whole sentence (with or without its CR LF); `None` for a bad or an ignored one.
pub fn decode(sentence: &[u8], settings: &NmeaSettings) -> Option<MotionSample> {
    let s = sentence.strip_suffix(b"\n").unwrap_or(sentence);
    let s = s.strip_suffix(b"\r").unwrap_or(s);
    match parse(body(s)?, settings) {
        Sentence::Sample(x) if x.plausible() => Some(x),
        _ => None,
    }
}

impl Decoder for Nmea {
    fn push(&mut self, byte: u8) -> Option<MotionSample> {
        if !self.frame.take(byte, b'$', &mut self.counters) || byte != b'\n' {
            return None;
        }
        let line = self.frame.finish();
        let line = line.strip_suffix(b"\n").unwrap_or(line);
        let line = line.strip_suffix(b"\r").unwrap_or(line);
        let parsed = body(line).map(|b| parse(b, &self.settings));
        match parsed {
            Some(Sentence::Sample(x)) if x.plausible() => {
                self.counters.frames += 1;
                Some(x)
            }
            Some(Sentence::Ignored) => {
                self.counters.ignored += 1;
                None
            }
            Some(Sentence::Bad | Sentence::Sample(_)) | None => {
                self.counters.bad_frames += 1;
                None
            }
        }
    }

    fn counters(&self) -> Counters {
        self.counters
    }
}

/// A fixed buffer that `core::fmt` writes a sentence into.
struct Line {
    buf: [u8; MAX_LEN],
    len: usize,
}

impl core::fmt::Write for Line {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        let end = self.len + s.len();
        self.buf
            .get_mut(self.len..end)
            .ok_or(core::fmt::Error)?
            .copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// Frames a body (`PSXN,23,...`) as a sentence with its checksum and CR LF into `out`;
/// returns the length, or `None` if it would exceed [`MAX_LEN`].
pub fn frame(body: core::fmt::Arguments<'_>, out: &mut [u8; MAX_LEN]) -> Option<usize> {
    use core::fmt::Write;
    let mut line = Line {
        buf: [0; MAX_LEN],
        len: 1,
    };
    line.buf[0] = b'$';
    line.write_fmt(body).ok()?;
    let sum = checksum(line.buf.get(1..line.len)?);
    write!(line, "*{sum:02X}\r\n").ok()?;
    *out = line.buf;
    Some(line.len)
}
