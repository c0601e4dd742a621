//! Spectra given as numbers: a measured or hindcast S(omega), and a directional spectrum
//! E(omega, theta) (a buoy's or a wave model's, e.g. through wavespectra).

use super::spectrum::SeaStateError;
use core::f64::consts::PI;

fn axis_error(field: &'static str, value: f64) -> SeaStateError {
    SeaStateError::OutOfRange {
        field,
        value,
        min: 0.0,
        max: f64::INFINITY,
    }
}

/// Checks a frequency axis: at least two values, finite, > 0, strictly increasing.
fn check_omega(omega: &[f64]) -> Result<(), SeaStateError> {
    if omega.len() < 2 {
        return Err(axis_error(
            "omega (at least 2 frequencies)",
            omega.len() as f64,
        ));
    }
    if let Some(&w) = omega.iter().find(|w| !(w.is_finite() && **w > 0.0)) {
        return Err(axis_error("omega", w));
    }
    if let Some(w) = omega.windows(2).find(|w| w[1] <= w[0]) {
        return Err(axis_error("omega (strictly increasing)", w[1]));
    }
    Ok(())
}

fn check_density(field: &'static str, s: &[f64]) -> Result<(), SeaStateError> {
    match s.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
        Some(&x) => Err(axis_error(field, x)),
        None => Ok(()),
    }
}

/// Linear interpolation of `ys` over increasing `xs`; 0 outside.
fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    if !(x >= xs[0] && x <= xs[xs.len() - 1]) {
        return 0.0;
    }
    let i = xs.partition_point(|&v| v <= x).clamp(1, xs.len() - 1);
    let t = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
    ys[i - 1] + t * (ys[i] - ys[i - 1])
}

/// Trapezoidal integral of `ys` over `xs`.
fn trapezoid(xs: &[f64], ys: &[f64]) -> f64 {
    xs.windows(2)
        .zip(ys.windows(2))
        .map(|(x, y)| 0.5 * (y[0] + y[1]) * (x[1] - x[0]))
        .sum()
}

/// A tabulated S(omega): interpolated linearly, zero outside the table.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectrumTable {
    omega: Vec<f64>,
    density: Vec<f64>,
}

impl SpectrumTable {
    /// `omega` (rad/s, > 0, strictly increasing) and S (m^2 s / rad, >= 0, not all 0).
    pub fn new(omega: Vec<f64>, density: Vec<f64>) -> Result<Self, SeaStateError> {
        check_omega(&omega)?;
        if density.len() != omega.len() {
            return Err(axis_error(
                "density (one per frequency)",
                density.len() as f64,
            ));
        }
        check_density("density", &density)?;
        if density.iter().all(|&s| s == 0.0) {
            return Err(axis_error("density (all zero)", 0.0));
        }
        Ok(Self { omega, density })
    }

    /// The frequencies, rad/s.
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    /// S at the frequencies, m^2 s / rad.
    pub fn values(&self) -> &[f64] {
        &self.density
    }

    pub(crate) fn density(&self, omega: f64) -> f64 {
        interpolate(&self.omega, &self.density, omega)
    }

    pub(crate) fn m0(&self) -> f64 {
        trapezoid(&self.omega, &self.density)
    }

    pub(crate) fn peak(&self) -> f64 {
        let i = (0..self.density.len())
            .max_by(|&a, &b| self.density[a].total_cmp(&self.density[b]))
            .unwrap_or(0);
        self.omega[i]
    }
}

/// A directional spectrum E(omega, theta), m^2 s / rad^2, over frequencies and the directions
/// the waves travel towards in {n} (rad, 0 north, pi/2 east), sampled on its own grid.
#[derive(Debug, Clone, PartialEq)]
pub struct DirectionalTable {
    omega: Vec<f64>,
    theta: Vec<f64>,
    /// density[w * theta.len() + d].
    density: Vec<f64>,
    /// Each direction's d theta.
    widths: Vec<f64>,
    /// The frequency spectrum, integrated over the directions.
    frequency: SpectrumTable,
}

impl DirectionalTable {
    /// `omega` (rad/s, strictly increasing), `theta` (rad, strictly increasing within
    /// [0, 2 pi), evenly spaced over the circle or not), `density[w * theta.len() + d]`.
    pub fn new(omega: Vec<f64>, theta: Vec<f64>, density: Vec<f64>) -> Result<Self, SeaStateError> {
        check_omega(&omega)?;
        if theta.is_empty()
            || theta[0] < 0.0
            || theta[theta.len() - 1] >= 2.0 * PI
            || theta.windows(2).any(|t| t[1] <= t[0])
        {
            return Err(SeaStateError::OutOfRange {
                field: "theta (strictly increasing in [0, 2 pi))",
                value: theta.first().copied().unwrap_or(f64::NAN),
                min: 0.0,
                max: 2.0 * PI,
            });
        }
        if density.len() != omega.len() * theta.len() {
            return Err(axis_error(
                "density (frequencies x directions)",
                density.len() as f64,
            ));
        }
        check_density("density", &density)?;
        let widths = Self::widths(&theta);
        let frequency: Vec<f64> = density
            .chunks(theta.len())
            .map(|row| row.iter().zip(&widths).map(|(e, w)| e * w).sum())
            .collect();
        let frequency = SpectrumTable::new(omega.clone(), frequency)?;
        Ok(Self {
            omega,
            theta,
            density,
            widths,
            frequency,
        })
    }

    /// Each direction's share of the circle: half the gaps to its neighbours, wrapping.
    fn widths(theta: &[f64]) -> Vec<f64> {
        let n = theta.len();
        if n == 1 {
            return vec![1.0];
        }
        (0..n)
            .map(|i| {
                let next = (theta[(i + 1) % n] - theta[i]).rem_euclid(2.0 * PI);
                let prev = (theta[i] - theta[(i + n - 1) % n]).rem_euclid(2.0 * PI);
                0.5 * (next + prev)
            })
            .collect()
    }

    /// The frequencies, rad/s.
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    /// The directions, rad in {n}.
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }

    /// E at the grid points, `[w * theta.len() + d]`, m^2 s / rad^2.
    pub fn values(&self) -> &[f64] {
        &self.density
    }

    /// The frequency spectrum S(omega) = sum over theta of E d theta.
    pub fn frequency_spectrum(&self) -> &SpectrumTable {
        &self.frequency
    }

    /// E at frequency `omega` (linear in omega, zero outside) for direction index `d`, and the
    /// direction's width d theta.
    pub(crate) fn at(&self, omega: f64, d: usize) -> (f64, f64) {
        let nd = self.theta.len();
        if !(omega >= self.omega[0] && omega <= self.omega[self.omega.len() - 1]) {
            return (0.0, self.widths[d]);
        }
        let i = self
            .omega
            .partition_point(|&v| v <= omega)
            .clamp(1, self.omega.len() - 1);
        let t = (omega - self.omega[i - 1]) / (self.omega[i] - self.omega[i - 1]);
        let (lo, hi) = (self.density[(i - 1) * nd + d], self.density[i * nd + d]);
        (lo + t * (hi - lo), self.widths[d])
    }
}
