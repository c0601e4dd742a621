//! A sea state discretised into wave components, and their superposition in time by phasor
//! recurrence (one complex multiply per component per step).

use super::spectrum::{CosTwoS, SeaStateError, Spectrum};
use super::tabulated::DirectionalTable;
use core::f64::consts::PI;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A sea state: spectrum, main wave direction and, if short-crested, its spreading (a
/// directional spectrum brings its own directions: heading and spreading are then unused).
#[derive(Debug, Clone, PartialEq)]
pub struct SeaState {
    /// The frequency spectrum.
    pub spectrum: Spectrum,
    /// Direction the waves travel towards, rad in {n} (0 = north, pi/2 = east).
    pub heading: f64,
    /// cos-2s spreading about `heading`; `None` is long-crested.
    pub spreading: Option<CosTwoS>,
}

/// How a sea state is cut into components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discretisation {
    /// Frequency bins.
    pub frequencies: usize,
    /// Direction bins over the circle (ignored when long-crested).
    pub directions: usize,
    /// Lowest frequency, as a multiple of omega_p.
    pub omega_min: f64,
    /// Highest frequency, as a multiple of omega_p.
    pub omega_max: f64,
}

impl Default for Discretisation {
    /// 200 frequencies over 0.5 .. 4 omega_p (> 99 % of a JONSWAP's energy), 24 directions.
    fn default() -> Self {
        Self {
            frequencies: 200,
            directions: 24,
            omega_min: 0.5,
            omega_max: 4.0,
        }
    }
}

/// One regular wave: zeta = a cos(omega t - k . x + phase).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveComponent {
    /// Frequency, rad/s.
    pub omega: f64,
    /// Direction of travel, rad in {n}.
    pub heading: f64,
    /// Amplitude, m.
    pub amplitude: f64,
    /// Phase at t = 0, rad.
    pub phase: f64,
}

impl Discretisation {
    /// Checks the counts and the band; returns (frequency, direction) components to make, the
    /// directions only for a short-crested sea (`spread`).
    pub fn check(&self, spread: bool) -> Result<(usize, usize), SeaStateError> {
        let range = |field, v: usize, max| {
            if (1..=max).contains(&v) {
                Ok(v)
            } else {
                Err(SeaStateError::OutOfRange {
                    field,
                    value: v as f64,
                    min: 1.0,
                    max: max as f64,
                })
            }
        };
        let nf = range("frequencies", self.frequencies, 100_000)?;
        let nd = if spread {
            range("directions", self.directions, 3_600)?
        } else {
            1
        };
        if !(self.omega_min > 0.0 && self.omega_max > self.omega_min && self.omega_max.is_finite())
        {
            return Err(SeaStateError::OutOfRange {
                field: "omega_min",
                value: self.omega_min,
                min: 0.0,
                max: self.omega_max,
            });
        }
        Ok((nf, nd))
    }
}

/// Cuts `sea` into components. Each frequency bin's component sits at a random frequency
/// inside the bin (so the frequencies are incommensurate and the record does not repeat), each
/// direction bin's at a random direction inside it; amplitudes a = sqrt(2 S(omega) D(theta)
/// d_omega d_theta), phases uniform. Seeded: the same seed gives the same components.
pub fn components(
    sea: &SeaState,
    d: &Discretisation,
    seed: u64,
) -> Result<Vec<WaveComponent>, SeaStateError> {
    if let Spectrum::Directional(table) = &sea.spectrum {
        return directional_components(table, d, seed);
    }
    let (nf, nd) = d.check(sea.spreading.is_some())?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (lo, hi) = sea.spectrum.band(d.omega_min, d.omega_max);
    let dw = (hi - lo) / nf as f64;
    let dtheta = 2.0 * PI / nd as f64;
    let mut out = Vec::with_capacity(nf * nd);
    for i in 0..nf {
        let omega = lo + (i as f64 + rng.random::<f64>()) * dw;
        let s = sea.spectrum.density(omega) * dw;
        for j in 0..nd {
            let (heading, weight) = match sea.spreading {
                Some(spread) => {
                    let rel = -PI + (j as f64 + rng.random::<f64>()) * dtheta;
                    (sea.heading + rel, spread.density(rel) * dtheta)
                }
                None => (sea.heading, 1.0),
            };
            out.push(WaveComponent {
                omega,
                heading,
                amplitude: (2.0 * s * weight).sqrt(),
                phase: 2.0 * PI * rng.random::<f64>(),
            });
        }
    }
    Ok(out)
}

/// A directional spectrum's components: `d.frequencies` bins over the table's frequencies, one
/// component per bin and tabulated direction (at a random frequency inside the bin and the
/// tabulated direction), a = sqrt(2 E(omega, theta) d_omega d_theta).
fn directional_components(
    table: &DirectionalTable,
    d: &Discretisation,
    seed: u64,
) -> Result<Vec<WaveComponent>, SeaStateError> {
    let (nf, _) = d.check(false)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let w = table.omega();
    let (lo, hi) = (w[0], w[w.len() - 1]);
    let dw = (hi - lo) / nf as f64;
    let mut out = Vec::with_capacity(nf * table.theta().len());
    for i in 0..nf {
        let omega = lo + (i as f64 + rng.random::<f64>()) * dw;
        for (j, &heading) in table.theta().iter().enumerate() {
            let (e, dtheta) = table.at(omega, j);
            out.push(WaveComponent {
                omega,
                heading,
                amplitude: (2.0 * e * dw * dtheta).sqrt(),
                phase: 2.0 * PI * rng.random::<f64>(),
            });
        }
    }
    Ok(out)
}

/// The components' phasors a e^{i(omega t + phase)}, advanced by one complex multiply per
/// component per step, and renormalised to |a| every `RENORMALISE` steps so that rounding
/// does not let the amplitudes drift.
#[derive(Debug, Clone)]
pub struct PhasorBank {
    /// (re, im) of each phasor.
    z: Vec<(f64, f64)>,
    /// e^{i omega dt}.
    rotation: Vec<(f64, f64)>,
    amplitude: Vec<f64>,
    steps: u64,
    dt: f64,
}

/// Steps between renormalisations.
pub const RENORMALISE: u64 = 1024;

impl PhasorBank {
    /// Phasors of `components` at t = 0, stepping by `dt` (s, > 0).
    pub fn new(components: &[WaveComponent], dt: f64) -> Result<Self, SeaStateError> {
        if !(dt > 0.0 && dt <= 10.0) {
            return Err(SeaStateError::OutOfRange {
                field: "dt",
                value: dt,
                min: 0.0,
                max: 10.0,
            });
        }
        Ok(Self {
            z: components
                .iter()
                .map(|c| (c.amplitude * c.phase.cos(), c.amplitude * c.phase.sin()))
                .collect(),
            rotation: components
                .iter()
                .map(|c| ((c.omega * dt).cos(), (c.omega * dt).sin()))
                .collect(),
            amplitude: components.iter().map(|c| c.amplitude).collect(),
            steps: 0,
            dt,
        })
    }

    /// Time of the current phasors, s.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// The current phasors (re, im): Re is a cos(omega t + phase).
    pub fn phasors(&self) -> &[(f64, f64)] {
        &self.z
    }

    /// Sum of the real parts: the elevation at the origin for unit transfer, m.
    pub fn elevation(&self) -> f64 {
        self.z.iter().map(|z| z.0).sum()
    }

    /// Advances every phasor by dt.
    pub fn step(&mut self) {
        for (z, r) in self.z.iter_mut().zip(&self.rotation) {
            *z = (z.0 * r.0 - z.1 * r.1, z.0 * r.1 + z.1 * r.0);
        }
        self.steps += 1;
        if self.steps.is_multiple_of(RENORMALISE) {
            for (z, a) in self.z.iter_mut().zip(&self.amplitude) {
                let m = (z.0 * z.0 + z.1 * z.1).sqrt();
                if m > 0.0 {
                    *z = (z.0 * a / m, z.1 * a / m);
                }
            }
        }
    }
}
