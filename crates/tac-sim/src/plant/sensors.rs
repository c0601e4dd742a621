//! The motion sensor (MRU) as the controller receives it: sampled at its own rate, delayed,
//! noisy, and subject to injected faults (dropout, NaN burst, bias).

use super::Pose;
use crate::scenario::{Fault, FaultKind, Noise};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::VecDeque;

/// Standard normal by Box-Muller.
fn gauss(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (core::f64::consts::TAU * u2).cos()
}

/// One MRU reading: eta, nu and the sample counter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reading {
    /// eta, m and rad.
    pub eta: [f64; 6],
    /// nu, m/s and rad/s.
    pub nu: [f64; 6],
    /// Increments with every new sample (frozen in a dropout).
    pub sequence: u32,
}

/// The MRU model.
#[derive(Debug, Clone)]
pub struct Mru {
    every: u64,
    delay_ticks: usize,
    pipeline: VecDeque<Pose>,
    sigma: [f64; 12],
    rng: ChaCha8Rng,
    faults: Vec<Fault>,
    last: Reading,
}

impl Mru {
    /// An MRU read every control tick of `dt` (s): a new sample every `every` ticks, `delay_ticks`
    /// ticks late, with `noise`, seeded, and the given fault events.
    pub fn new(every: u64, delay_ticks: usize, noise: &Noise, seed: u64, faults: &[Fault]) -> Self {
        let deg = core::f64::consts::PI / 180.0;
        let (h, z, a, y, v, r) = (
            noise.horizontal_m,
            noise.heave_m,
            noise.roll_pitch_deg * deg,
            noise.yaw_deg * deg,
            noise.velocity_m_s,
            noise.rate_deg_s * deg,
        );
        Self {
            every: every.max(1),
            delay_ticks,
            pipeline: VecDeque::with_capacity(delay_ticks + 1),
            sigma: [h, h, z, a, a, y, v, v, v, r, r, r],
            rng: ChaCha8Rng::seed_from_u64(seed ^ 0x6d72_755f_6e6f_6973),
            faults: faults.to_vec(),
            last: Reading {
                eta: [0.0; 6],
                nu: [0.0; 6],
                sequence: 0,
            },
        }
    }

    /// The reading at control tick `tick` (time `t`, s), given the true pose now.
    pub fn read(&mut self, tick: u64, t: f64, truth: Pose) -> Reading {
        self.pipeline.push_back(truth);
        let delayed = if self.pipeline.len() > self.delay_ticks {
            self.pipeline.pop_front().unwrap_or(truth)
        } else {
            // Before the pipeline fills, the oldest pose known.
            self.pipeline.front().copied().unwrap_or(truth)
        };
        let faults = &self.faults;
        let active = |k: FaultKind| {
            faults
                .iter()
                .filter(move |f| f.kind == k && t >= f.start && t < f.start + f.duration)
        };
        let dropout = active(FaultKind::Dropout).next().is_some();
        if tick.is_multiple_of(self.every) && !dropout {
            let mut eta: [f64; 6] = delayed.eta.into();
            let mut nu: [f64; 6] = delayed.nu.into();
            for k in 0..12 {
                if self.sigma[k] > 0.0 {
                    let n = self.sigma[k] * gauss(&mut self.rng);
                    if k < 6 {
                        eta[k] += n;
                    } else {
                        nu[k - 6] += n;
                    }
                }
            }
            self.last = Reading {
                eta,
                nu,
                sequence: self.last.sequence.wrapping_add(1),
            };
        }
        let mut out = self.last;
        for f in active(FaultKind::Bias) {
            if let (Some(ch), Some(b)) = (f.channel, f.bias) {
                let k = ch.index();
                out.eta[k] += if k >= 3 { b.to_radians() } else { b };
            }
        }
        if active(FaultKind::Nan).next().is_some() {
            out.eta = [f64::NAN; 6];
            out.nu = [f64::NAN; 6];
        }
        out
    }
}

/// The TAC's joint encoders as the controller receives them: the true angles, a sample counter
/// that moves every tick, and the injected encoder faults (dropout, stuck, offset, NaN, spikes).
#[derive(Debug, Clone)]
pub struct Encoders {
    rng: ChaCha8Rng,
    faults: Vec<Fault>,
    last: [f64; 3],
    sequence: u32,
}

impl Encoders {
    /// Encoders of joints at `alpha` (rad), seeded, with the scenario's fault events (the
    /// encoder ones are used).
    pub fn new(alpha: [f64; 3], seed: u64, faults: &[Fault]) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed ^ 0x656e_636f_6465_7273),
            faults: faults
                .iter()
                .filter(|f| f.kind.is_encoder())
                .copied()
                .collect(),
            last: alpha,
            sequence: 0,
        }
    }

    /// The readings (rad) and the counter at time `t` (s), given the true joint angles.
    pub fn read(&mut self, t: f64, truth: [f64; 3]) -> ([f64; 3], u32) {
        let mut out = truth;
        let mut dropout = false;
        for f in self
            .faults
            .iter()
            .filter(|f| t >= f.start && t < f.start + f.duration)
        {
            let joints = f.joint.map_or(0..3, |j| {
                let k = usize::from(j.clamp(1, 3) - 1);
                k..k + 1
            });
            let offset = f.offset_deg.unwrap_or(0.0).to_radians();
            for k in joints {
                match f.kind {
                    FaultKind::EncoderDropout => dropout = true,
                    FaultKind::EncoderStuck => out[k] = self.last[k],
                    FaultKind::EncoderOffset => out[k] += offset,
                    FaultKind::EncoderNan => out[k] = f64::NAN,
                    FaultKind::EncoderSpike => out[k] += offset * self.rng.random_range(-1.0..=1.0),
                    _ => {}
                }
            }
        }
        if dropout {
            return (self.last, self.sequence);
        }
        self.sequence = self.sequence.wrapping_add(1);
        self.last = out;
        (out, self.sequence)
    }
}

/// The wire-angle sensor at the TCP (a gimbal encoder or inclinometer on the moving platform):
/// the wire's direction in {t} as two angles, with noise and a delay.
#[derive(Debug, Clone)]
pub struct SwaySensor {
    sigma: f64,
    pipeline: VecDeque<[f64; 2]>,
    delay_ticks: usize,
    rng: ChaCha8Rng,
}

impl SwaySensor {
    /// Noise `sigma_deg` (degrees, per axis), `delay_ticks` control ticks late, seeded.
    pub fn new(sigma_deg: f64, delay_ticks: usize, seed: u64) -> Self {
        Self {
            sigma: sigma_deg.to_radians(),
            pipeline: VecDeque::with_capacity(delay_ticks + 1),
            delay_ticks,
            rng: ChaCha8Rng::seed_from_u64(seed ^ 0x7377_6179_5f73_656e),
        }
    }

    /// The reading for the wire from the TCP to the load, `r_n` (m, {n}), with the platform at
    /// R_t^n `r_t_n`: angles from -x_t towards y_t and towards z_t, rad.
    pub fn read(
        &mut self,
        r_n: &nalgebra::Vector3<f64>,
        r_t_n: &nalgebra::Matrix3<f64>,
    ) -> [f64; 2] {
        let u = r_t_n.transpose() * r_n;
        let mut a = [u.y.atan2(-u.x), u.z.atan2(-u.x)];
        if self.sigma > 0.0 {
            for x in &mut a {
                *x += self.sigma * gauss(&mut self.rng);
            }
        }
        self.pipeline.push_back(a);
        if self.pipeline.len() > self.delay_ticks {
            self.pipeline.pop_front().unwrap_or(a)
        } else {
            self.pipeline.front().copied().unwrap_or(a)
        }
    }
}
