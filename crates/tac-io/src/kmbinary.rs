//! Kongsberg KM Binary (`#KMB`, version 1): position, attitude, heave, rates, velocities and
//! accelerations in one little-endian datagram (Kongsberg Maritime, EK80 and SY50 reference
//! manuals, "KM Binary datagram format"). Of the protocols here, the only one with the
//! horizontal motion (position of the sensor's reference point) and the rates a controller
//! needs.
//!
//! | offset | field | type |
//! |---|---|---|
//! | 0 | start ID `#KMB` | 4 chars |
//! | 4 | datagram length (132) | u16 |
//! | 6 | datagram version (1) | u16 |
//! | 8, 12 | UTC seconds since 1970, nanoseconds | u32, u32 |
//! | 16 | status: bit 0 horizontal position and velocity invalid, 1 roll and pitch invalid, 3 heave and vertical velocity invalid, 4 acceleration invalid, 5 delayed heave invalid; bits 16-21 the same, reduced performance | u32 |
//! | 20, 28 | latitude, longitude, deg (south and west negative) | f64 |
//! | 36 | ellipsoid height, m | f32 |
//! | 40, 44, 48 | roll (port up), pitch (bow up), heading (true), deg | f32 |
//! | 52 | heave, m, positive down, at the sensor reference point | f32 |
//! | 56, 60, 64 | roll, pitch, yaw rate, deg/s | f32 |
//! | 68, 72, 76 | north, east, down velocity, m/s | f32 |
//! | 80-104 | RMS errors of latitude, longitude, height (m), roll, pitch, heading (deg), heave (m) | f32 |
//! | 108, 112, 116 | north, east, down acceleration, m/s^2 | f32 |
//! | 120, 124, 128 | delayed heave: UTC seconds, nanoseconds, heave m | u32, u32, f32 |
//!
//! No checksum: a datagram is accepted when its start ID, length and version are right, every
//! number finite, angles in range and every value within the physical envelope
//! ([`MotionSample::plausible`]). Without a checksum a datagram cut short by a lost packet or
//! a serial dropout would otherwise be completed by the next one's bytes and decoded as one
//! sample mixing both (and the next one lost): the decoder watches for the eight bytes of a
//! datagram's header (start ID, length 132, version 1) inside the one it is reading and starts
//! again there, counting the cut one as a bad frame; a header that begins in the last bytes of a
//! complete datagram is carried over as the start of the next. The rates are read as body rates of the sensor's axes
//! (the manual names them only "roll rate", "pitch rate", "yaw rate"; at a working vessel's
//! angles the difference to Euler-angle rates is second order).

use crate::sample::{Counters, DEG, Decoder, MotionSample, Quality, RollConvention};

/// Length of a version-1 datagram.
pub const FRAME_LEN: usize = 132;

const START: &[u8; 4] = b"#KMB";

/// A version-1 datagram's first eight bytes: start ID, length 132 (u16 LE), version 1 (u16 LE).
const HEADER: [u8; 8] = [b'#', b'K', b'M', b'B', FRAME_LEN as u8, 0, 1, 0];

/// The streaming KM Binary decoder.
#[derive(Debug, Clone)]
pub struct KmBinary {
    buf: [u8; FRAME_LEN],
    len: usize,
    roll_convention: RollConvention,
    counters: Counters,
}

impl KmBinary {
    /// A decoder for a sensor that sends roll in `roll_convention`.
    pub fn new(roll_convention: RollConvention) -> Self {
        Self {
            buf: [0; FRAME_LEN],
            len: 0,
            roll_convention,
            counters: Counters::default(),
        }
    }
}

fn f32_at(f: &[u8; FRAME_LEN], at: usize) -> f64 {
    let mut b = [0u8; 4];
    if let Some(s) = f.get(at..at + 4) {
        b.copy_from_slice(s);
    }
    f64::from(f32::from_le_bytes(b))
}

fn f64_at(f: &[u8; FRAME_LEN], at: usize) -> f64 {
    let mut b = [0u8; 8];
    if let Some(s) = f.get(at..at + 8) {
        b.copy_from_slice(s);
    }
    f64::from_le_bytes(b)
}

fn u32_at(f: &[u8; FRAME_LEN], at: usize) -> u32 {
    let mut b = [0u8; 4];
    if let Some(s) = f.get(at..at + 4) {
        b.copy_from_slice(s);
    }
    u32::from_le_bytes(b)
}

/// Decodes one datagram.
pub fn decode(f: &[u8; FRAME_LEN], roll_convention: RollConvention) -> Option<MotionSample> {
    if f[..4] != *START
        || u16::from_le_bytes([f[4], f[5]]) as usize != FRAME_LEN
        || u16::from_le_bytes([f[6], f[7]]) != 1
    {
        return None;
    }
    let status = u32_at(f, 16);
    let (lat, lon) = (f64_at(f, 20), f64_at(f, 28));
    let floats: [f64; 12] = core::array::from_fn(|i| f32_at(f, 40 + 4 * i));
    let [roll, pitch, heading, heave_down, p, q, r, vn, ve, vd, _, _] = floats;
    if !floats.iter().all(|x| x.is_finite()) || !lat.is_finite() || !lon.is_finite() {
        return None;
    }
    if roll.abs() > 180.0 || pitch.abs() > 90.0 || !(0.0..=360.0).contains(&heading) {
        return None;
    }
    if lat.abs() > 90.0 || lon.abs() > 180.0 || u32_at(f, 12) >= 1_000_000_000 {
        return None;
    }
    let bit = |k: u32| status & (1 << k) != 0;
    let quality = if bit(1) {
        Quality::Invalid
    } else if (16..22).any(bit) {
        Quality::Reduced
    } else {
        Quality::Good
    };
    let horizontal = !bit(0);
    let vertical = !bit(3);
    let t = f64::from(u32_at(f, 8) % 86_400) + f64::from(u32_at(f, 12)) * 1e-9;
    let sample = MotionSample {
        roll: Some(roll * DEG),
        pitch: Some(pitch * DEG),
        heading: Some(crate::number::wrap(heading, 360.0) * DEG),
        heave_up: vertical.then_some(-heave_down),
        time_of_day: Some(t),
        lat_lon: horizontal.then_some([lat * DEG, lon * DEG]),
        velocity_ned: horizontal.then_some([vn, ve, if vertical { vd } else { f64::NAN }]),
        rates: Some([p * DEG, q * DEG, r * DEG]),
        quality,
        roll_convention,
        ..MotionSample::default()
    };
    sample.plausible().then_some(sample)
}

/// What a KM Binary datagram carries, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct KmFields {
    /// UTC time since 1970, s.
    pub utc_s: f64,
    /// Latitude and longitude, rad.
    pub lat_lon: [f64; 2],
    /// Roll, pitch, heading, rad.
    pub attitude: [f64; 3],
    /// Heave, m, positive up (written positive down).
    pub heave_up: f64,
    /// Body rates of the sensor, rad/s.
    pub rates: [f64; 3],
    /// Velocity north, east, down, m/s.
    pub velocity_ned: [f64; 3],
    /// The status word.
    pub status: u32,
}

/// Writes a datagram.
pub fn encode(k: &KmFields) -> [u8; FRAME_LEN] {
    let mut f = [0u8; FRAME_LEN];
    f[..4].copy_from_slice(START);
    f[4..6].copy_from_slice(&(FRAME_LEN as u16).to_le_bytes());
    f[6..8].copy_from_slice(&1u16.to_le_bytes());
    let secs = libm::floor(k.utc_s.max(0.0));
    f[8..12].copy_from_slice(&(secs as u32).to_le_bytes());
    let ns = libm::round((k.utc_s - secs) * 1e9).clamp(0.0, 999_999_999.0) as u32;
    f[12..16].copy_from_slice(&ns.to_le_bytes());
    f[16..20].copy_from_slice(&k.status.to_le_bytes());
    f[20..28].copy_from_slice(&(k.lat_lon[0] / DEG).to_le_bytes());
    f[28..36].copy_from_slice(&(k.lat_lon[1] / DEG).to_le_bytes());
    let heading = crate::number::wrap(k.attitude[2] / DEG, 360.0);
    let floats = [
        0.0,
        k.attitude[0] / DEG,
        k.attitude[1] / DEG,
        heading,
        -k.heave_up,
        k.rates[0] / DEG,
        k.rates[1] / DEG,
        k.rates[2] / DEG,
        k.velocity_ned[0],
        k.velocity_ned[1],
        k.velocity_ned[2],
    ];
    for (i, x) in floats.iter().enumerate() {
        let at = 36 + 4 * i;
        f[at..at + 4].copy_from_slice(&(*x as f32).to_le_bytes());
    }
    // RMS error fields -1, the format's value for errors a sensor does not report;
    // accelerations and delayed heave zero.
    for at in (80..108).step_by(4) {
        f[at..at + 4].copy_from_slice(&(-1.0f32).to_le_bytes());
    }
    f
}

impl KmBinary {
    /// Moves to the front of the buffer the bytes from the first position at or after `from`
    /// that can begin a datagram (what follows it there is a prefix of [`HEADER`]); returns how
    /// many bytes went before it.
    fn restart_from(&mut self, from: usize) -> usize {
        let len = self.len.min(FRAME_LEN);
        let starts_here = |p: usize| {
            let n = (len - p).min(HEADER.len());
            self.buf.get(p..p + n) == HEADER.get(..n)
        };
        let at = (from..len).find(|&p| starts_here(p)).unwrap_or(len);
        // Element by element: no slice operation that could panic (the firmware link check).
        let mut kept = 0;
        for i in at..len {
            if let Some(b) = self.buf.get(i).copied()
                && let Some(slot) = self.buf.get_mut(kept)
            {
                *slot = b;
                kept += 1;
            }
        }
        self.len = kept;
        at
    }
}

impl Decoder for KmBinary {
    fn push(&mut self, byte: u8) -> Option<MotionSample> {
        if self.len < START.len() {
            // Matching the start ID (no proper prefix of `#KMB` is also a suffix, so a
            // mismatch restarts the match at this byte).
            if START.get(self.len) == Some(&byte) {
                self.buf[self.len] = byte;
                self.len += 1;
            } else if byte == START[0] {
                self.counters.skipped_bytes += self.len as u32;
                self.buf[0] = byte;
                self.len = 1;
            } else {
                self.counters.skipped_bytes += self.len as u32 + 1;
                self.len = 0;
            }
            return None;
        }
        if let Some(slot) = self.buf.get_mut(self.len) {
            *slot = byte;
            self.len += 1;
        }
        if self.len == HEADER.len() && self.buf[..HEADER.len()] != HEADER {
            // Not a version-1 datagram: refused now rather than after 132 bytes; a datagram
            // that starts inside these eight bytes is kept.
            self.counters.bad_frames += 1;
            self.counters.skipped_bytes += self.restart_from(1) as u32;
            return None;
        }
        if self.len >= 2 * HEADER.len()
            && self.buf.get(self.len - HEADER.len()..self.len) == Some(&HEADER[..])
        {
            // A new datagram's header inside this one: this one was cut short.
            self.counters.bad_frames += 1;
            self.counters.skipped_bytes += self.restart_from(self.len - HEADER.len()) as u32;
            return None;
        }
        if self.len < FRAME_LEN {
            return None;
        }
        let s = decode(&self.buf, self.roll_convention);
        // A header beginning in the last bytes is the next datagram's start.
        self.restart_from(FRAME_LEN - HEADER.len() + 1);
        self.counters.outcome(s)
    }

    fn counters(&self) -> Counters {
        self.counters
    }
}
