//! Between the MRU and the controller: the sensor's output format and the motion predictor
//! (scenario keys `sensors.protocol`, `sensors.predictor`, `sensors.mru_lever_arm_m`,
//! `sensors.mru_mounting_deg`).
//!
//! - ideal, no predictor: the MRU's readings as they are (the paper's assumption);
//! - ideal with the predictor: every channel and its rate (d eta / dt from eta and nu, eq. 53)
//!   into `tac_io::Predictor`, predicted to the tick;
//! - a protocol: each new sample is what the MRU, mounted as given, reports of the vessel's
//!   motion (`tac_io::Mounting::sensor_view`), written in the protocol (`tac_io::Wire`), read
//!   back byte by byte and converted (`tac_io::MotionInput`, the code a runner uses), filtered
//!   and, with the predictor, predicted to the tick. Only KM Binary carries surge and sway
//!   (as latitude and longitude) and rates; TSS1 has no heading (the vessel's mean heading
//!   stands in). A NaN sample (a NaN fault) is
//!   not sent: the MRU falls silent and the controller's staleness check holds it.

use super::Reading;
use crate::scenario::{MruProtocol, Noise, Sensors};
use tac_io::predict::eta_dot;
use tac_io::{
    MAX_FRAME, MotionInput, Mounting, NmeaSettings, Predictor, PredictorConfig, RollConvention,
    Wire,
};

/// The MRU's link to the controller.
#[derive(Debug, Clone)]
pub(crate) enum MruLink {
    /// Readings as they are.
    Raw,
    /// Every channel with its rate, predicted to the tick.
    Predicted(Box<Predictor<f64>>, u32),
    /// Through a protocol.
    Wire {
        wire: Wire,
        mounting: Mounting,
        input: Box<MotionInput<f64>>,
        last: u32,
    },
}

/// The predictor's measurement noise: the MRU's own noise, not below the resolution of what
/// carries it (rounding error, resolution / sqrt 12).
fn predictor_config(s: &Sensors, resolution: (f64, f64)) -> PredictorConfig<f64> {
    let Noise {
        heave_m,
        roll_pitch_deg,
        velocity_m_s,
        rate_deg_s,
        ..
    } = s.noise;
    let root12 = 12f64.sqrt();
    PredictorConfig {
        sigma_position: heave_m.max(resolution.0 / root12),
        sigma_angle: roll_pitch_deg
            .to_radians()
            .max(resolution.1.to_radians() / root12),
        sigma_velocity: velocity_m_s.max(1e-3),
        sigma_rate: rate_deg_s.to_radians().max(1e-5),
        ..PredictorConfig::new(s.delay)
    }
}

/// The MRU's protocol as the runner and the simulator read it: the wire, the sensor's
/// mounting and the predictor's set-up; `None` for `sensors.protocol = "ideal"`.
pub(crate) fn wire_setup(
    s: &Sensors,
    heading: f64,
) -> Option<(Wire, Mounting, PredictorConfig<f64>)> {
    let nmea = NmeaSettings::default();
    let (wire, resolution) = match s.protocol {
        MruProtocol::Ideal => return None,
        MruProtocol::Tss1 => (Wire::Tss1, (0.01, 0.01)),
        MruProtocol::Em3000 => (Wire::Em3000(RollConvention::TaitBryan), (0.01, 0.01)),
        MruProtocol::Pashr => (Wire::Pashr(nmea), (0.001, 0.001)),
        MruProtocol::Psxn23 => (Wire::Psxn23(nmea), (0.001, 0.001)),
        MruProtocol::Kmbinary => (Wire::KmBinary(RollConvention::TaitBryan), (1e-4, 1e-5)),
    };
    let mounting = Mounting {
        lever_arm_b: s.mru_lever_arm_m,
        angles_b: s.mru_mounting_deg.map(f64::to_radians),
        heading_fallback: heading,
        ..Mounting::default()
    };
    Some((wire, mounting, predictor_config(s, resolution)))
}

impl MruLink {
    /// The link the scenario's sensors describe, for a vessel heading `heading` rad.
    pub(crate) fn new(s: &Sensors, heading: f64) -> Self {
        match wire_setup(s, heading) {
            Some((wire, mounting, cfg)) => {
                let input = MotionInput::new(wire.decoder(), mounting, cfg, s.predictor);
                MruLink::Wire {
                    wire,
                    mounting,
                    input: Box::new(input),
                    last: 0,
                }
            }
            None if s.predictor => {
                let p = Predictor::new(predictor_config(s, (1e-4, 1e-5)));
                MruLink::Predicted(Box::new(p), 0)
            }
            None => MruLink::Raw,
        }
    }

    /// What the controller receives at time `t` (s) when the MRU gives `r`.
    pub(crate) fn process(&mut self, t: f64, r: Reading) -> Reading {
        let finite = r.eta.iter().chain(&r.nu).all(|x| x.is_finite());
        match self {
            MruLink::Raw => r,
            MruLink::Predicted(p, last) => {
                if r.sequence != *last && finite {
                    let eta = r.eta.map(Some);
                    let rates = eta_dot(&r.eta, &r.nu).map_or([None; 6], |d| d.map(Some));
                    p.update(t, &eta, &rates);
                }
                *last = r.sequence;
                if !finite {
                    return r;
                }
                let e = p.predict(t);
                Reading {
                    eta: e.eta,
                    nu: e.nu(),
                    sequence: r.sequence,
                }
            }
            MruLink::Wire {
                wire,
                mounting,
                input,
                last,
            } => {
                if r.sequence != *last && finite {
                    let mut frame = [0u8; MAX_FRAME];
                    let n = wire.encode(&mounting.sensor_view(&r.eta, &r.nu), t, &mut frame);
                    input.receive(t, frame.get(..n).unwrap_or(&[]));
                }
                *last = r.sequence;
                let m = input.tick(t);
                Reading {
                    eta: m.eta,
                    nu: m.nu,
                    sequence: m.sequence,
                }
            }
        }
    }
}
