//! The `[sensors]` section of a scenario: the MRU's noise, rate, delay, protocol, mounting and
//! predictor, and the wire-angle sensor's noise and delay.

use serde::{Deserialize, Serialize};

/// Standard deviations of white measurement noise on eta and nu.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Noise {
    /// Horizontal position x, y, m.
    pub horizontal_m: f64,
    /// Heave z, m.
    pub heave_m: f64,
    /// Roll and pitch, degrees.
    pub roll_pitch_deg: f64,
    /// Yaw, degrees.
    pub yaw_deg: f64,
    /// Linear velocities u, v, w, m/s.
    pub velocity_m_s: f64,
    /// Angular rates p, q, r, degrees/s.
    pub rate_deg_s: f64,
}

/// The motion sensor as sampled by the controller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Sensors {
    /// MRU sample rate, Hz; absent: one sample per control tick.
    pub mru_rate_hz: Option<f64>,
    /// Transport delay of the MRU data, s.
    pub delay: f64,
    /// Measurement noise.
    pub noise: Noise,
    /// Noise of the wire-angle sensor at the TCP (standard deviation per axis), degrees.
    pub sway_noise_deg: f64,
    /// Delay of the wire-angle sensor, s.
    pub sway_delay: f64,
    /// What the MRU sends the controller (`tac_sim::mru_link`): `"ideal"` (eta and nu in full,
    /// every channel) or a real protocol, `"tss1"`, `"em3000"`, `"pashr"`, `"psxn23"`,
    /// `"kmbinary"`, written and read byte by byte by `tac-io` (its resolution, its channels:
    /// only KM Binary has surge and sway, and TSS1 no heading: the vessel's mean heading stands
    /// in).
    pub protocol: MruProtocol,
    /// Predict the MRU's motion to each control tick (`tac_io::Predictor`, bridging `delay`
    /// and the sample period); otherwise the newest sample is used as it is (ideal) or as
    /// filtered at its own time (protocols, whose rates only the filter gives).
    pub predictor: bool,
    /// The MRU's position in {b} (x forward, y starboard, z down), m: the protocols report the
    /// heave of that point.
    pub mru_lever_arm_m: [f64; 3],
    /// The MRU's axes in {b} (roll, pitch, yaw; zyx), degrees.
    pub mru_mounting_deg: [f64; 3],
}

/// The MRU's output format in the simulator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MruProtocol {
    /// eta and nu as numbers, all six degrees of freedom.
    #[default]
    Ideal,
    /// TSS1: heave (1 cm), roll from the horizontal and pitch (0.01 deg).
    Tss1,
    /// Kongsberg EM Attitude 3000: roll, pitch, heading (0.01 deg), heave (1 cm).
    Em3000,
    /// NMEA `$PASHR`: heading, roll, pitch, heave (as written here: 0.001 deg, 1 mm).
    Pashr,
    /// NMEA `$PSXN,23`: roll, pitch, heading, heave (0.001 deg, 1 mm).
    Psxn23,
    /// Kongsberg KM Binary: position, attitude, heave, rates, velocities (f32 and f64).
    Kmbinary,
}

impl MruProtocol {
    /// Every protocol.
    pub const ALL: [MruProtocol; 6] = [
        MruProtocol::Ideal,
        MruProtocol::Tss1,
        MruProtocol::Em3000,
        MruProtocol::Pashr,
        MruProtocol::Psxn23,
        MruProtocol::Kmbinary,
    ];

    /// The name in a scenario file.
    pub fn as_str(self) -> &'static str {
        match self {
            MruProtocol::Ideal => "ideal",
            MruProtocol::Tss1 => "tss1",
            MruProtocol::Em3000 => "em3000",
            MruProtocol::Pashr => "pashr",
            MruProtocol::Psxn23 => "psxn23",
            MruProtocol::Kmbinary => "kmbinary",
        }
    }
}

impl std::str::FromStr for MruProtocol {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|p| p.as_str() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|p| p.as_str()).collect();
                format!("`{s}` is not a protocol: one of {}", names.join(", "))
            })
    }
}

impl Default for Noise {
    fn default() -> Self {
        Self {
            horizontal_m: 0.0,
            heave_m: 0.0,
            roll_pitch_deg: 0.0,
            yaw_deg: 0.0,
            velocity_m_s: 0.0,
            rate_deg_s: 0.0,
        }
    }
}

impl Default for Sensors {
    fn default() -> Self {
        Self {
            mru_rate_hz: None,
            delay: 0.0,
            noise: Noise::default(),
            sway_noise_deg: 0.0,
            sway_delay: 0.0,
            protocol: MruProtocol::Ideal,
            predictor: false,
            mru_lever_arm_m: [0.0; 3],
            mru_mounting_deg: [0.0; 3],
        }
    }
}
