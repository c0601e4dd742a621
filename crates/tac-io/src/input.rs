//! The receiving side in one piece: bytes from the sensor in, the vessel's eta and nu for the
//! controller out at every tick (decoder, [`Mounting`], [`Predictor`]).

use crate::predict::{PredictedMotion, Predictor, PredictorConfig};
use crate::{Counters, Decoder, Mounting, Protocol};
use tac_kinematics::Real;

/// What [`MotionInput::tick`] gives the controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion<T> {
    /// eta, m and rad.
    pub eta: [T; 6],
    /// nu, m/s and rad/s.
    pub nu: [T; 6],
    /// Counts the samples taken: the controller's `mru_sequence` (frozen when the stream stops,
    /// so its staleness check sees it).
    pub sequence: u32,
    /// How far past the newest sample the motion was predicted, s.
    pub horizon: T,
}

/// A motion sensor's byte stream turned into the controller's motion input.
#[derive(Debug, Clone)]
pub struct MotionInput<T> {
    decoder: Protocol,
    mounting: Mounting,
    predictor: Predictor<T>,
    /// Predict to the tick (true) or give the filtered motion at the newest sample (false).
    predict: bool,
    sequence: u32,
    invalid: u32,
}

impl<T: Real> MotionInput<T> {
    /// Bytes decoded by `decoder`, converted with `mounting`, and filtered (and, with
    /// `predict`, predicted to the tick) by a predictor set up with `cfg`.
    pub fn new(
        decoder: Protocol,
        mounting: Mounting,
        cfg: PredictorConfig<T>,
        predict: bool,
    ) -> Self {
        Self {
            decoder,
            mounting,
            predictor: Predictor::new(cfg),
            predict,
            sequence: 0,
            invalid: 0,
        }
    }

    /// Feeds bytes received at `t_arrival` (s, the clock of [`MotionInput::tick`]; f64 for
    /// every T, see [`Predictor::update`]).
    ///
    /// A sample the sensor marks not valid (or that has no attitude) is not a measurement: it
    /// is not taken and the sample counter does not move, so while the sensor says its data
    /// are not valid the controller's staleness check (`stale_ticks`) holds it, and a single
    /// such sample between valid ones (one flipped status bit) costs nothing (regression: it
    /// gave the controller NaN, a fault hold and a recovery blend of `ramp_time`, each time).
    pub fn receive(&mut self, t_arrival: f64, bytes: &[u8]) {
        for &b in bytes {
            let Some(sample) = self.decoder.push(b) else {
                continue;
            };
            match self.mounting.vessel_motion_as::<T>(&sample) {
                Some(m) => {
                    if self.predictor.update(t_arrival, &m.eta, &m.eta_dot) {
                        self.sequence = self.sequence.wrapping_add(1);
                    }
                }
                None => self.invalid = self.invalid.saturating_add(1),
            }
        }
    }

    /// Samples the sensor marked not valid so far.
    pub fn invalid_samples(&self) -> u32 {
        self.invalid
    }

    /// The motion at `t_now` (s).
    pub fn tick(&self, t_now: f64) -> Motion<T> {
        let e: PredictedMotion<T> = if self.predict {
            self.predictor.predict(t_now)
        } else {
            self.predictor.latest()
        };
        Motion {
            eta: e.eta,
            nu: e.nu(),
            sequence: self.sequence,
            horizon: e.horizon,
        }
    }

    /// The decoder's counters.
    pub fn counters(&self) -> Counters {
        self.decoder.counters()
    }

    /// The predictor (its outlier gate's counts: [`Predictor::rejected`],
    /// [`Predictor::resets`]).
    pub fn predictor(&self) -> &Predictor<T> {
        &self.predictor
    }
}
