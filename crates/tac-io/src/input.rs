//! The receiving side in one piece: bytes from the sensor in, the vessel's eta and nu for the
//! controller out at every tick (decoder, [`Mounting`], [`Predictor`]).

use crate::predict::{Estimate, Predictor, PredictorConfig};
use crate::{Counters, Decoder, Mounting, Protocol};
use tac_kinematics::Real;

/// What [`MotionInput::tick`] gives the controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion<T> {
    /// eta, m and rad (NaN while the sensor says its data are not valid).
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
    invalid: bool,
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
            invalid: false,
        }
    }

    /// Feeds bytes received at `t_arrival` (s, the clock of [`MotionInput::tick`]; f64 for
    /// every T, see [`Predictor::update`]).
    pub fn receive(&mut self, t_arrival: f64, bytes: &[u8]) {
        for &b in bytes {
            let Some(sample) = self.decoder.push(b) else {
                continue;
            };
            match self.mounting.vessel_motion_as::<T>(&sample) {
                Some(m) => {
                    if self.predictor.update(t_arrival, &m.eta, &m.eta_dot) {
                        self.sequence = self.sequence.wrapping_add(1);
                        self.invalid = false;
                    }
                }
                None => {
                    // The sensor says its data are not valid (or sent no attitude): the
                    // controller gets NaN and holds (MRU_NON_FINITE) until valid data return.
                    self.sequence = self.sequence.wrapping_add(1);
                    self.invalid = true;
                }
            }
        }
    }

    /// The motion at `t_now` (s).
    pub fn tick(&self, t_now: f64) -> Motion<T> {
        let e: Estimate<T> = if self.predict {
            self.predictor.predict(t_now)
        } else {
            self.predictor.latest()
        };
        let (eta, nu) = if self.invalid {
            let nan: T = nalgebra::convert(f64::NAN);
            ([nan; 6], [nan; 6])
        } else {
            (e.eta, e.nu())
        };
        Motion {
            eta,
            nu,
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
