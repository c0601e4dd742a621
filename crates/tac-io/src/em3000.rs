//! Kongsberg EM Attitude 3000: a fixed 10-byte binary datagram of roll, pitch, heave and
//! heading (Kongsberg Maritime, EM series and Simrad EK80/ES80/ST90 reference manuals,
//! "Kongsberg EM Attitude 3000 datagram format").
//!
//! | byte | content |
//! |---|---|
//! | 0 | sync byte 1 = 00h, or the sensor status: 90h full accuracy, 91h-99h reduced accuracy, 9Ah-9Fh not valid (normal operation, e.g. calibration), A0h-AFh sensor error |
//! | 1 | sync byte 2 = 90h |
//! | 2-3 | roll, i16 little endian, 0.01 deg, positive port side up, +-179.99 deg |
//! | 4-5 | pitch, i16, 0.01 deg, positive bow up, +-179.99 deg |
//! | 6-7 | heave, i16, 1 cm, positive up, +-9.99 m |
//! | 8-9 | heading, u16, 0.01 deg, clockwise, 0 to 359.99 deg |
//!
//! The format has no checksum: a datagram is accepted when both sync bytes are of their form
//! and every value inside its valid range ("a value outside the valid range is non-valid, and
//! rejected", in Kongsberg's words). Roll may be sent in either convention (a setting of the
//! sensor): the decoder is told which.

use crate::sample::{Counters, DEG, Decoder, MotionSample, Quality, RollConvention};

/// Length of a datagram.
pub const FRAME_LEN: usize = 10;

/// The streaming EM3000 decoder: a sliding 10-byte window, so that after lost or extra bytes it
/// locks onto the next datagram that passes the checks.
#[derive(Debug, Clone)]
pub struct Em3000 {
    buf: [u8; FRAME_LEN],
    len: usize,
    roll_convention: RollConvention,
    counters: Counters,
}

impl Em3000 {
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

fn is_sync(b0: u8, b1: u8) -> bool {
    (b0 == 0x00 || (0x90..=0xaf).contains(&b0)) && b1 == 0x90
}

/// Decodes one datagram; `None` if a sync byte or a value is out of its range.
pub fn decode(f: &[u8; FRAME_LEN], roll_convention: RollConvention) -> Option<MotionSample> {
    if !is_sync(f[0], f[1]) {
        return None;
    }
    let roll = i16::from_le_bytes([f[2], f[3]]);
    let pitch = i16::from_le_bytes([f[4], f[5]]);
    let heave = i16::from_le_bytes([f[6], f[7]]);
    let heading = u16::from_le_bytes([f[8], f[9]]);
    if roll.unsigned_abs() > 17999 || pitch.unsigned_abs() > 17999 || heave.unsigned_abs() > 999 {
        return None;
    }
    if heading > 35999 {
        return None;
    }
    let quality = match f[0] {
        0x00 | 0x90 => Quality::Good,
        0x91..=0x99 => Quality::Reduced,
        _ => Quality::Invalid,
    };
    let sample = MotionSample {
        roll: Some(f64::from(roll) * 0.01 * DEG),
        pitch: Some(f64::from(pitch) * 0.01 * DEG),
        heading: Some(f64::from(heading) * 0.01 * DEG),
        heave_up: Some(f64::from(heave) * 0.01),
        accel_up: None,
        quality,
        roll_convention,
        ..MotionSample::default()
    };
    sample.plausible().then_some(sample)
}

/// Writes a datagram (status 90h) for roll, pitch (rad), heave (m, up) and heading (rad);
/// values are rounded to the format's resolution and clamped to its valid ranges, the heading
/// wrapped into [0, 360) deg.
pub fn encode(roll: f64, pitch: f64, heave_up: f64, heading: f64) -> [u8; FRAME_LEN] {
    let angle =
        |x: f64| (libm::round(x / DEG * 100.0).clamp(-17999.0, 17999.0) as i16).to_le_bytes();
    let r = angle(roll);
    let p = angle(pitch);
    let h = (libm::round(heave_up * 100.0).clamp(-999.0, 999.0) as i16).to_le_bytes();
    let hd = crate::number::wrap(libm::round(heading / DEG * 100.0), 36000.0);
    let hd = (hd.clamp(0.0, 35999.0) as u16).to_le_bytes();
    [0x90, 0x90, r[0], r[1], p[0], p[1], h[0], h[1], hd[0], hd[1]]
}

impl Decoder for Em3000 {
    fn push(&mut self, byte: u8) -> Option<MotionSample> {
        if self.len == FRAME_LEN {
            // The window did not hold a datagram: drop its oldest byte.
            self.buf.copy_within(1.., 0);
            self.len -= 1;
            self.counters.skipped_bytes += 1;
        }
        if let Some(slot) = self.buf.get_mut(self.len) {
            *slot = byte;
            self.len += 1;
        }
        if self.len == 2 && !is_sync(self.buf[0], self.buf[1]) {
            self.buf[0] = self.buf[1];
            self.len = 1;
            self.counters.skipped_bytes += 1;
            return None;
        }
        if self.len < FRAME_LEN {
            return None;
        }
        match decode(&self.buf, self.roll_convention) {
            Some(s) => {
                self.len = 0;
                self.counters.frames += 1;
                Some(s)
            }
            None => {
                // Synced but a value out of range: refused. Either way the window slides on.
                if is_sync(self.buf[0], self.buf[1]) {
                    self.counters.bad_frames += 1;
                }
                None
            }
        }
    }

    fn counters(&self) -> Counters {
        self.counters
    }
}
