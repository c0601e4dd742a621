//! Streaming error statistics: RMS, 95th percentile (from a log-binned histogram) and maximum,
//! in constant memory however long the run.

use serde::{Deserialize, Serialize};

/// RMS, p95 and maximum of |x|.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Stat {
    /// Root mean square.
    pub rms: f64,
    /// 95th percentile of |x| (the upper edge of its histogram bin: at most 0.55 % high).
    pub p95: f64,
    /// Largest |x|.
    pub max: f64,
}

/// Bins per octave: 2^7, relative bin width 2^(1/128) - 1 = 0.54 %.
const SUB_BITS: u32 = 7;
/// Smallest resolved value 2^-30 (about 1e-9); larger than 2^10 (1024) goes to the last bin.
const MIN_EXP: i64 = -30;
const MAX_EXP: i64 = 10;
const BINS: usize = ((MAX_EXP - MIN_EXP) as usize) << SUB_BITS;

/// Accumulates |x| samples.
#[derive(Debug, Clone)]
pub struct Accumulator {
    n: u64,
    sum_sq: f64,
    max: f64,
    below: u64,
    bins: Vec<u64>,
}

impl Default for Accumulator {
    fn default() -> Self {
        Self {
            n: 0,
            sum_sq: 0.0,
            max: 0.0,
            below: 0,
            bins: vec![0; BINS],
        }
    }
}

impl Accumulator {
    /// Adds one sample (its magnitude; NaN counts as +infinity, into the top bin and max).
    pub fn add(&mut self, x: f64) {
        let a = if x.is_nan() { f64::INFINITY } else { x.abs() };
        self.n += 1;
        self.sum_sq += a * a;
        self.max = self.max.max(a);
        // Exponent and the top mantissa bits of a positive double order like its logarithm.
        let key = (a.to_bits() >> (52 - SUB_BITS)) as i64 - ((MIN_EXP + 1023) << SUB_BITS);
        if key < 0 {
            self.below += 1;
        } else {
            self.bins[(key as usize).min(BINS - 1)] += 1;
        }
    }

    /// Number of samples.
    pub fn count(&self) -> u64 {
        self.n
    }

    /// The statistics so far (zeros when empty).
    pub fn stat(&self) -> Stat {
        if self.n == 0 {
            return Stat {
                rms: 0.0,
                p95: 0.0,
                max: 0.0,
            };
        }
        let want = (0.95 * self.n as f64).ceil() as u64;
        let mut seen = self.below;
        let mut p95 = (MIN_EXP as f64).exp2();
        if seen < want {
            for (i, &c) in self.bins.iter().enumerate() {
                seen += c;
                if seen >= want {
                    // Upper edge of bin i.
                    let bits = ((i as u64 + 1) + (((MIN_EXP + 1023) as u64) << SUB_BITS))
                        << (52 - SUB_BITS);
                    p95 = f64::from_bits(bits);
                    break;
                }
            }
        }
        Stat {
            rms: (self.sum_sq / self.n as f64).sqrt(),
            p95: p95.min(self.max),
            max: self.max,
        }
    }
}
