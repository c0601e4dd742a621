//! TSS1 (Teledyne TSS): a fixed 27-byte ASCII frame of accelerations, heave, roll and pitch.
//!
//! `:XXAAAA MHHHHQMRRRRSMPPPP<CR><LF>` (Teledyne TSS; NovAtel OEM7 "TSS1" log; Norwegian
//! Subsea API documentation "TSS1"): XX horizontal acceleration, unsigned hex, 3.83 cm/s^2 per
//! bit; AAAA vertical acceleration, 16-bit two's complement hex, 0.0625 cm/s^2 per bit,
//! positive up; M a sign (space or `-`); HHHH heave in cm, positive up (above datum); Q the
//! status (`U`/`u` unaided, `G`/`g` speed aided, `H`/`h` heading aided, `F`/`f` fully aided;
//! capital settled, small settling); RRRR roll in 0.01 deg, positive port side up, measured
//! from the horizontal plane (the TSS convention, [`RollConvention::Horizontal`]); PPPP pitch
//! in 0.01 deg, positive bow up. TSS1 carries no heading and no checksum: a frame is accepted
//! only if every one of its 27 bytes is of its field's form.

use crate::number::{digits, hex};
use crate::sample::{Counters, DEG, Decoder, Framed, MotionSample, Quality, RollConvention};

/// Length of a frame, CR LF included.
pub const FRAME_LEN: usize = 27;

/// The streaming TSS1 decoder.
#[derive(Debug, Clone)]
pub struct Tss1 {
    frame: Framed<FRAME_LEN>,
    counters: Counters,
}

impl Default for Tss1 {
    fn default() -> Self {
        Self::new()
    }
}

impl Tss1 {
    /// A decoder waiting for a `:`.
    pub fn new() -> Self {
        Self {
            frame: Framed::new(),
            counters: Counters::default(),
        }
    }
}

fn signed(sign: u8, magnitude: &[u8]) -> Option<f64> {
    let v = f64::from(digits(magnitude)?);
    match sign {
        // TSS1's sign is a space or a minus: a `+` is not of the format (a corrupted byte).
        b' ' => Some(v),
        b'-' => Some(-v),
        _ => None,
    }
}

/// Decodes one whole frame (27 bytes from the `:` to the LF).
pub fn decode(frame: &[u8; FRAME_LEN]) -> Option<MotionSample> {
    if frame[0] != b':' || frame[7] != b' ' || frame[19] != b' ' || frame[25..] != *b"\r\n" {
        return None;
    }
    let _horizontal = hex(&frame[1..3])?;
    let vertical = hex(&frame[3..7])? as u16 as i16;
    let heave_cm = signed(frame[8], &frame[9..13])?;
    let quality = match frame[13] {
        b'U' | b'G' | b'H' | b'F' => Quality::Good,
        b'u' | b'g' | b'h' | b'f' => Quality::Reduced,
        _ => return None,
    };
    let roll = signed(frame[14], &frame[15..19])?;
    let pitch = signed(frame[20], &frame[21..25])?;
    let sample = MotionSample {
        roll: Some(roll * 0.01 * DEG),
        pitch: Some(pitch * 0.01 * DEG),
        heading: None,
        heave_up: Some(heave_cm * 0.01),
        accel_up: Some(f64::from(vertical) * 0.0625e-2),
        quality,
        roll_convention: RollConvention::Horizontal,
        ..MotionSample::default()
    };
    sample.plausible().then_some(sample)
}

/// Writes a frame for heave (m, up), roll and pitch (rad, TSS convention), status `U`,
/// vertical acceleration (m/s^2, up; the horizontal one 0); values beyond the format's range
/// are clamped to it (+-99.99 m, +-99.99 deg, +-20.48 m/s^2).
pub fn encode(heave_up: f64, roll: f64, pitch: f64, accel_up: f64) -> [u8; FRAME_LEN] {
    let mut f = *b":00AAAA SHHHHUSRRRR SPPPP\r\n";
    let accel = libm::round(accel_up / 0.0625e-2).clamp(-32768.0, 32767.0) as i16 as u16;
    put_hex(&mut f[3..7], u32::from(accel));
    put_signed(&mut f[8..13], heave_up * 100.0);
    put_signed(&mut f[14..19], roll / DEG * 100.0);
    put_signed(&mut f[20..25], pitch / DEG * 100.0);
    f
}

fn put_hex(out: &mut [u8], v: u32) {
    const HEX: &[u8; 16] = b"0123456789ABCDEF";
    let n = out.len();
    for (i, o) in out.iter_mut().enumerate() {
        *o = HEX[((v >> (4 * (n - 1 - i))) & 0xf) as usize];
    }
}

/// A sign byte then four digits of |x| rounded, clamped to 9999.
fn put_signed(out: &mut [u8], x: f64) {
    let v = libm::round(x).clamp(-9999.0, 9999.0);
    if let Some((sign, rest)) = out.split_first_mut() {
        *sign = if v < 0.0 { b'-' } else { b' ' };
        let mut m = v.abs() as u32;
        for o in rest.iter_mut().rev() {
            *o = b'0' + (m % 10) as u8;
            m /= 10;
        }
    }
}

impl Decoder for Tss1 {
    fn push(&mut self, byte: u8) -> Option<MotionSample> {
        if !self.frame.take(byte, b':', &mut self.counters) || self.frame.len < FRAME_LEN {
            return None;
        }
        self.frame.len = 0;
        let s = decode(&self.frame.buf);
        self.counters.outcome(s)
    }

    fn counters(&self) -> Counters {
        self.counters
    }
}
