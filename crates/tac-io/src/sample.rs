//! What a motion sensor reports, protocol-neutral: angles in rad, heave in m positive up, each
//! channel present only if the protocol carries it; and the counters every decoder keeps.

/// How the sensor defines roll (the part of the attitude where MRU conventions differ).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RollConvention {
    /// Euler (Tait-Bryan, zyx) roll: the rotation about the pitched x axis, as tac's
    /// Theta = [phi theta psi] (paper eq. 37, Fossen's zyx).
    #[default]
    TaitBryan,
    /// Roll measured from the horizontal plane: the angle of the sensor's y axis below the
    /// horizon, sin(roll) = sin(phi) cos(theta) (the TSS or "Hippy 120" convention; Kongsberg
    /// EM series and Applanix POS MV manuals).
    Horizontal,
}

/// Which way the protocol's heave is positive.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HeaveSign {
    /// Positive up (TSS1, EM3000).
    Up,
    /// Positive down.
    Down,
}

/// The sensor's own statement of its data.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Quality {
    /// Valid, full accuracy.
    #[default]
    Good,
    /// Valid, reduced accuracy or still settling.
    Reduced,
    /// Not valid (calibration, alignment, sensor error): not to be used.
    Invalid,
}

/// One decoded message. Angles rad (roll and pitch positive port up and bow up in every
/// protocol here; heading clockwise from true north), heave m positive up at the sensor.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionSample {
    /// Roll, rad, in [`MotionSample::roll_convention`].
    pub roll: Option<f64>,
    /// Pitch, rad, bow up.
    pub pitch: Option<f64>,
    /// True heading, rad, clockwise from north, in [0, 2 pi).
    pub heading: Option<f64>,
    /// Heave at the sensor, m, positive up (the decoder has applied the protocol's sign).
    pub heave_up: Option<f64>,
    /// Vertical acceleration, m/s^2, positive up (TSS1).
    pub accel_up: Option<f64>,
    /// UTC time of day of the data, s (the protocols that carry it).
    pub time_of_day: Option<f64>,
    /// Latitude and longitude of the sensor's reference point, rad (KM Binary).
    pub lat_lon: Option<[f64; 2]>,
    /// Velocity of the sensor's reference point in {n} (north, east, down), m/s (KM Binary;
    /// the vertical part absent when heave is flagged invalid).
    pub velocity_ned: Option<[f64; 3]>,
    /// The sensor's angular rates about its own axes (roll, pitch, yaw rate), rad/s (KM Binary).
    pub rates: Option<[f64; 3]>,
    /// The sensor's status.
    pub quality: Quality,
    /// How [`MotionSample::roll`] is defined.
    pub roll_convention: RollConvention,
}

/// The physical envelope of a vessel's motion at its sensor: a decoded value beyond it is not
/// a measurement (a flipped bit, a corrupted or misread field) and its frame is refused, counted
/// in [`Counters::bad_frames`]. The bounds are those of a vessel afloat, with margin, not of any
/// one sensor's range (which may be wider: a KM Binary heave is an f32, TSS1's goes to 99.99 m).
/// Values inside the envelope but unlike the motion so far are the predictor's to refuse
/// (its innovation gate, [`crate::predict`]).
pub mod envelope {
    use super::DEG;

    /// |heave| at the sensor, m: a 40 m wave from crest to trough and more.
    pub const HEAVE: f64 = 20.0;
    /// |roll|, rad (60 deg: a vessel beyond it has capsized).
    pub const ROLL: f64 = 60.0 * DEG;
    /// |pitch|, rad (45 deg).
    pub const PITCH: f64 = 45.0 * DEG;
    /// |angular rate| about each axis, rad/s (90 deg/s: a 30-degree roll at a 2 s period).
    pub const RATE: f64 = 90.0 * DEG;
    /// |north| and |east velocity|, m/s (40 m/s, 78 knots).
    pub const VELOCITY_HORIZONTAL: f64 = 40.0;
    /// |down velocity|, m/s (an 8 m heave amplitude at a 3 s period).
    pub const VELOCITY_VERTICAL: f64 = 15.0;
    /// |vertical acceleration|, m/s^2 (3 g).
    pub const ACCEL: f64 = 30.0;
}

impl MotionSample {
    /// Every value present is finite and within the physical [`envelope`] (the heading in
    /// [0, 2 pi], latitude and longitude on the globe).
    pub fn plausible(&self) -> bool {
        use envelope as e;
        let within = |x: Option<f64>, bound: f64| x.is_none_or(|v| v.abs() <= bound);
        let velocity_ok = self.velocity_ned.is_none_or(|[n, e_, d]| {
            n.abs() <= e::VELOCITY_HORIZONTAL
                && e_.abs() <= e::VELOCITY_HORIZONTAL
                // NaN: the vertical part absent (heave flagged invalid).
                && (d.is_nan() || d.abs() <= e::VELOCITY_VERTICAL)
        });
        let lat_lon_ok = self
            .lat_lon
            .is_none_or(|[la, lo]| la.abs() <= 90.0 * DEG && lo.abs() <= 180.0 * DEG);
        within(self.heave_up, e::HEAVE)
            && within(self.roll, e::ROLL)
            && within(self.pitch, e::PITCH)
            && self
                .heading
                .is_none_or(|h| (0.0..=360.0 * DEG).contains(&h))
            && within(self.accel_up, e::ACCEL)
            && self
                .rates
                .is_none_or(|r| r.iter().all(|v| v.abs() <= e::RATE))
            && velocity_ok
            && lat_lon_ok
            && self.time_of_day.is_none_or(f64::is_finite)
    }
}

/// What a decoder has seen: frames decoded, frames refused, bytes skipped looking for a start.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Counters {
    /// Frames decoded into samples.
    pub frames: u32,
    /// Frames refused: bad checksum, wrong length, a field out of its format or range.
    pub bad_frames: u32,
    /// Well-formed frames of a kind not decoded (e.g. other NMEA sentences).
    pub ignored: u32,
    /// Bytes dropped while looking for the start of a frame.
    pub skipped_bytes: u32,
}

impl Counters {
    /// Counts a whole frame's outcome: decoded, or refused.
    pub(crate) fn outcome(&mut self, s: Option<MotionSample>) -> Option<MotionSample> {
        if s.is_some() {
            self.frames += 1;
        } else {
            self.bad_frames += 1;
        }
        s
    }
}

/// The buffer of a frame that a start byte opens (TSS1's `:`, NMEA's `$`).
#[derive(Debug, Clone)]
pub(crate) struct Framed<const N: usize> {
    pub(crate) buf: [u8; N],
    pub(crate) len: usize,
}

impl<const N: usize> Framed<N> {
    pub(crate) const fn new() -> Self {
        Self {
            buf: [0; N],
            len: 0,
        }
    }

    /// Takes a byte: the start byte opens a new frame (a frame left unfinished is counted
    /// bad), a byte outside any frame is skipped, a frame longer than N is refused; true when
    /// the byte was added to an open frame.
    pub(crate) fn take(&mut self, byte: u8, start: u8, c: &mut Counters) -> bool {
        if byte == start {
            if self.len > 0 {
                c.bad_frames += 1;
            }
            self.buf[0] = byte;
            self.len = 1;
            return false;
        }
        if self.len == 0 {
            c.skipped_bytes += 1;
            return false;
        }
        match self.buf.get_mut(self.len) {
            Some(slot) => {
                *slot = byte;
                self.len += 1;
                true
            }
            None => {
                c.bad_frames += 1;
                self.len = 0;
                false
            }
        }
    }

    /// The frame so far, and the buffer emptied for the next.
    pub(crate) fn finish(&mut self) -> &[u8] {
        let end = core::mem::replace(&mut self.len, 0);
        self.buf.get(..end).unwrap_or(&[])
    }
}

/// A byte-by-byte streaming decoder of one protocol. Each byte costs bounded work; a bad
/// frame is counted and skipped and the decoder resynchronises on the next frame start.
pub trait Decoder {
    /// Feeds one byte; a complete, valid frame gives its sample.
    fn push(&mut self, byte: u8) -> Option<MotionSample>;
    /// What has been seen so far.
    fn counters(&self) -> Counters;
}

pub(crate) const DEG: f64 = core::f64::consts::PI / 180.0;
