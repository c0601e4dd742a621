//! Motion RAO tables in one internal convention, interpolated in Re/Im.
//!
//! Convention (all importers convert to it):
//! - Axes: Fossen's body frame {b}: x forward, y starboard, z down; DOFs surge, sway, heave
//!   (m per m of wave amplitude), roll, pitch, yaw (rad per m), about the table's reference
//!   point (the importer says which point that is).
//! - Heading beta: the direction the waves travel, measured from +x_b towards +y_b (positive
//!   about z_b): 0 following sea, pi/2 waves travelling to starboard (from port), pi head sea.
//! - Phase: with the wave elevation at the reference point zeta(t) = a cos(omega t + phi), DOF k
//!   moves as Re[H_k a e^{i(omega t + phi)}].

use crate::table_text::ParseError;
use core::f64::consts::PI;
use nalgebra::Complex;

/// A complex RAO value.
pub type C64 = Complex<f64>;

/// Why a table was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RaoError {
    /// A table dimension is empty or the values do not fill it.
    #[error("RAO table shape: {0}")]
    Shape(String),
    /// Frequencies or headings are not strictly increasing, or out of range.
    #[error("RAO table axis: {0}")]
    Axis(String),
    /// A value is NaN or infinite.
    #[error("RAO table value not finite: {0}")]
    NonFinite(String),
    /// A file could not be read or parsed (file, line and what was wrong).
    #[error("{file}:{line}: {what}")]
    Parse {
        /// The file.
        file: String,
        /// 1-based line number.
        line: usize,
        /// What was wrong.
        what: String,
    },
    /// A WAMIT `.4` table without its length scale.
    #[error(
        "{file}: a WAMIT .4 table is non-dimensional: give WAMIT's length scale ULEN in m (the \
         first number on the second line of the run's .gdf): `vessel.wamit_ulen` in a \
         scenario, `ulen=` in Python, or put the .gdf beside the .4 with the same stem"
    )]
    NeedsUlen {
        /// The file.
        file: String,
    },
    /// The file name's extension is none of .re1, .4, .csv.
    #[error("{file}: unknown format (expected .re1, .4 or .csv)")]
    UnknownFormat {
        /// The file.
        file: String,
    },
}

impl From<ParseError> for RaoError {
    fn from(e: ParseError) -> Self {
        RaoError::Parse {
            file: e.file,
            line: e.line,
            what: e.what,
        }
    }
}

/// A table H_k(omega, beta) for one forward speed.
#[derive(Debug, Clone, PartialEq)]
pub struct RaoTable {
    omega: Vec<f64>,
    heading: Vec<f64>,
    /// values[h * omega.len() + w][k].
    values: Vec<[C64; 6]>,
    /// Forward speed the table was computed for, m/s.
    pub speed: f64,
    /// Where the reference point is and where the data came from.
    pub description: String,
}

/// Sign of each DOF under the mirror y -> -y (port <-> starboard): sway, roll, yaw flip.
pub const MIRROR: [f64; 6] = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0];

impl RaoTable {
    /// A table over strictly increasing `omega` (rad/s, > 0) and `heading` (rad, in
    /// [0, 2 pi)), with `values[h * omega.len() + w]` the six RAOs at (`omega[w]`, `heading[h]`).
    pub fn new(
        omega: Vec<f64>,
        heading: Vec<f64>,
        values: Vec<[C64; 6]>,
        speed: f64,
        description: String,
    ) -> Result<Self, RaoError> {
        if omega.is_empty() || heading.is_empty() || values.len() != omega.len() * heading.len() {
            return Err(RaoError::Shape(format!(
                "{} frequencies x {} headings need {} entries, got {}",
                omega.len(),
                heading.len(),
                omega.len() * heading.len(),
                values.len()
            )));
        }
        let increasing = |v: &[f64]| v.windows(2).all(|w| w[1] > w[0]);
        if !(increasing(&omega) && omega[0] > 0.0 && omega.iter().all(|w| w.is_finite())) {
            return Err(RaoError::Axis(
                "frequencies must be finite, > 0 and strictly increasing".into(),
            ));
        }
        if !(increasing(&heading) && heading[0] >= 0.0 && heading[heading.len() - 1] < 2.0 * PI) {
            return Err(RaoError::Axis(
                "headings must be strictly increasing in [0, 2 pi)".into(),
            ));
        }
        if let Some(i) = values
            .iter()
            .position(|v| v.iter().any(|c| !(c.re.is_finite() && c.im.is_finite())))
        {
            return Err(RaoError::NonFinite(format!("entry {i}")));
        }
        if !speed.is_finite() {
            return Err(RaoError::NonFinite("speed".into()));
        }
        Ok(Self {
            omega,
            heading,
            values,
            speed,
            description,
        })
    }

    /// Completes a table given for one side by the port-starboard mirror:
    /// H(2 pi - beta) = MIRROR . H(beta), for every heading whose image the table lacks (0 and
    /// pi are their own). The vessel must be symmetric about its centre plane, as every
    /// importer here assumes.
    pub fn mirrored(self) -> Result<Self, RaoError> {
        let nw = self.omega.len();
        // (heading, source row, mirrored?), sorted by heading.
        let mut rows: Vec<(f64, usize, bool)> = self
            .heading
            .iter()
            .enumerate()
            .map(|(h, &b)| (b, h, false))
            .collect();
        for (h, &beta) in self.heading.iter().enumerate() {
            let image = wrap_2pi(2.0 * PI - beta);
            if !self.heading.iter().any(|&g| same_direction(g, image)) {
                rows.push((image, h, true));
            }
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        let heading = rows.iter().map(|r| r.0).collect();
        let values = rows
            .iter()
            .flat_map(|&(_, h, mirror)| {
                self.values[h * nw..(h + 1) * nw].iter().map(move |v| {
                    core::array::from_fn(|k| if mirror { v[k] * MIRROR[k] } else { v[k] })
                })
            })
            .collect();
        Self::new(self.omega, heading, values, self.speed, self.description)
    }

    /// The frequencies, rad/s.
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    /// The headings, rad.
    pub fn headings(&self) -> &[f64] {
        &self.heading
    }

    /// The tabulated value at grid point (heading index, frequency index).
    pub fn at(&self, h: usize, w: usize) -> Option<[C64; 6]> {
        self.values.get(h * self.omega.len() + w).copied()
    }

    /// H(omega, beta), interpolated linearly in Re and Im: in omega (held at the end values
    /// outside the table) and in beta, periodically over the circle.
    pub fn interpolate(&self, omega: f64, beta: f64) -> [C64; 6] {
        let (w0, w1, tw) = bracket(&self.omega, omega);
        let beta = beta.rem_euclid(2.0 * PI);
        let nh = self.heading.len();
        // Periodic bracket of beta among the headings.
        let h1 = self.heading.iter().position(|&h| h > beta).unwrap_or(nh) % nh;
        let h0 = (h1 + nh - 1) % nh;
        let span = (self.heading[h1] - self.heading[h0]).rem_euclid(2.0 * PI);
        let th = if span > 0.0 {
            (beta - self.heading[h0]).rem_euclid(2.0 * PI) / span
        } else {
            0.0
        };
        let v = |h: usize, w: usize| self.values[h * self.omega.len() + w];
        core::array::from_fn(|k| {
            let lo = v(h0, w0)[k] * (1.0 - tw) + v(h0, w1)[k] * tw;
            let hi = v(h1, w0)[k] * (1.0 - tw) + v(h1, w1)[k] * tw;
            lo * (1.0 - th) + hi * th
        })
    }
}

/// An angle wrapped into [0, 2 pi) (+ 0.0 turns -0.0 into 0.0; rem_euclid may round a tiny
/// negative up to 2 pi itself).
pub(crate) fn wrap_2pi(a: f64) -> f64 {
    let a = a.rem_euclid(2.0 * PI) + 0.0;
    if a >= 2.0 * PI { 0.0 } else { a }
}

/// Whether two headings are one direction (within 1e-9 rad, modulo 2 pi).
pub(crate) fn same_direction(a: f64, b: f64) -> bool {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d) < 1e-9
}

/// Indices and weight of x among increasing xs, clamped to the ends.
fn bracket(xs: &[f64], x: f64) -> (usize, usize, f64) {
    let n = xs.len();
    if n == 1 || x <= xs[0] {
        return (0, 0, 0.0);
    }
    if x >= xs[n - 1] {
        return (n - 1, n - 1, 0.0);
    }
    let i = xs.partition_point(|&v| v <= x).saturating_sub(1).min(n - 2);
    (i, i + 1, (x - xs[i]) / (xs[i + 1] - xs[i]))
}
