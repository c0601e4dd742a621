//! RAOs given in another code's convention, converted into this crate's ([`super::rao`]).
//!
//! Three things differ between hydrodynamics codes and each is stated, never guessed:
//! - the time factor: e^{+i omega t} (WAMIT, ShipX/VERES, this crate: motion
//!   Re[H a e^{i omega t}]) or e^{-i omega t} (Nemoh, Capytaine: Re[X a e^{-i omega t}]); the
//!   same physical motion has H = conj(X);
//! - the axes: Fossen's body frame (x forward, y starboard, z down, this crate's) or x forward,
//!   y port, z up (WAMIT, Nemoh, Capytaine): a rotation by pi about x, so sway, heave, pitch
//!   and yaw change sign and the heading (direction of travel, from +x towards +y) turns from
//!   beta to -beta;
//! - units: headings in degrees or radians; rotations per metre of wave amplitude in degrees
//!   or radians.

use super::rao::{C64, RaoError, RaoTable, same_direction, wrap_2pi};
use core::f64::consts::PI;

/// Sign of each DOF under the rotation by pi about x (y and z flip).
const Z_UP_SIGNS: [f64; 6] = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];

/// The time factor of the complex amplitudes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// e^{+i omega t}: this crate, WAMIT, ShipX/VERES.
    PlusIOmegaT,
    /// e^{-i omega t}: Nemoh, Capytaine.
    MinusIOmegaT,
}

/// The axes of the body frame the RAOs are given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axes {
    /// x forward, y starboard, z down (Fossen; this crate).
    ZDown,
    /// x forward, y port, z up (WAMIT, Nemoh, Capytaine).
    ZUp,
}

/// Degrees or radians.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AngleUnit {
    /// Radians.
    Rad,
    /// Degrees.
    Deg,
}

impl AngleUnit {
    fn to_rad(self) -> f64 {
        match self {
            AngleUnit::Rad => 1.0,
            AngleUnit::Deg => PI / 180.0,
        }
    }
}

/// The convention a table is given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Convention {
    /// Time factor.
    pub phase: Phase,
    /// Body axes (and with them the sense of the heading).
    pub axes: Axes,
    /// Unit of the headings.
    pub heading_unit: AngleUnit,
    /// Unit of the rotations (per metre of wave amplitude).
    pub rotation_unit: AngleUnit,
}

impl Convention {
    /// This crate's own: e^{+i omega t}, z down, radians.
    pub const TAC: Self = Self {
        phase: Phase::PlusIOmegaT,
        axes: Axes::ZDown,
        heading_unit: AngleUnit::Rad,
        rotation_unit: AngleUnit::Rad,
    };
    /// Capytaine's (and Nemoh's): e^{-i omega t}, z up, radians.
    pub const CAPYTAINE: Self = Self {
        phase: Phase::MinusIOmegaT,
        axes: Axes::ZUp,
        heading_unit: AngleUnit::Rad,
        rotation_unit: AngleUnit::Rad,
    };
    /// Dimensional WAMIT-style tables: e^{+i omega t}, z up, headings in degrees, rotations in
    /// radians per metre.
    pub const WAMIT: Self = Self {
        phase: Phase::PlusIOmegaT,
        axes: Axes::ZUp,
        heading_unit: AngleUnit::Deg,
        rotation_unit: AngleUnit::Rad,
    };

    /// OrcaFlex's own (its vessel conventions page, the defaults): x forward, y port, z up;
    /// the wave direction the waves travel, from +x towards +y (0 from astern, 90 from
    /// starboard, 180 head seas); headings and rotations in degrees; with amplitude R and
    /// phase lag phi (degrees) against the wave crest at the phase origin, motion
    /// R a cos(omega t - phi), i.e. H = R e^{-i phi} for e^{+i omega t}
    /// ([`from_amplitude_phase`] takes R and phi as they are).
    pub const ORCAFLEX: Self = Self {
        phase: Phase::PlusIOmegaT,
        axes: Axes::ZUp,
        heading_unit: AngleUnit::Deg,
        rotation_unit: AngleUnit::Deg,
    };

    /// One value in this crate's convention.
    fn convert(&self, v: [C64; 6]) -> [C64; 6] {
        core::array::from_fn(|k| {
            let mut c = v[k];
            if self.phase == Phase::MinusIOmegaT {
                c = c.conj();
            }
            if k >= 3 {
                c *= self.rotation_unit.to_rad();
            }
            if self.axes == Axes::ZUp {
                c *= Z_UP_SIGNS[k];
            }
            c
        })
    }

    /// A heading in this crate's convention, rad in [0, 2 pi).
    fn heading(&self, h: f64) -> f64 {
        let h = h * self.heading_unit.to_rad();
        wrap_2pi(if self.axes == Axes::ZUp { -h } else { h })
    }
}

/// A table from arrays in `convention`: `omega` strictly increasing (rad/s, > 0), `headings`
/// in the convention's unit and sense, `values[h][w]` the six RAOs (surge, sway, heave m/m;
/// roll, pitch, yaw per m in the convention's rotation unit). The headings are converted,
/// wrapped into [0, 2 pi) and sorted; two that land on the same direction are refused. With
/// `mirror`, a heading's port-starboard image 2 pi - beta is added where the table lacks it
/// (for a hull symmetric about its centre plane, given over one side).
pub fn from_convention(
    omega: Vec<f64>,
    headings: &[f64],
    values: &[Vec<[C64; 6]>],
    convention: Convention,
    mirror: bool,
    speed: f64,
    description: String,
) -> Result<RaoTable, RaoError> {
    if values.len() != headings.len() || values.iter().any(|row| row.len() != omega.len()) {
        return Err(RaoError::Shape(format!(
            "values must be (headings {}, frequencies {}, 6), got {} rows of lengths {:?}",
            headings.len(),
            omega.len(),
            values.len(),
            values.iter().map(Vec::len).collect::<Vec<_>>()
        )));
    }
    if let Some(h) = headings.iter().find(|h| !h.is_finite()) {
        return Err(RaoError::Axis(format!("heading {h} is not finite")));
    }
    // Regression (issue 35): headings in degrees read as radians were taken silently
    // ([0, 180] became 0 and 233.24 deg). No table needs more than one turn either way.
    let turn = 2.0 * PI / convention.heading_unit.to_rad();
    if let Some(h) = headings.iter().find(|h| h.abs() > turn * (1.0 + 1e-12)) {
        let (unit, other) = match convention.heading_unit {
            AngleUnit::Rad => ("rad", "degrees, give the heading unit \"deg\""),
            AngleUnit::Deg => ("deg", "radians, give the heading unit \"rad\""),
        };
        return Err(RaoError::Axis(format!(
            "heading {h} {unit} is more than a turn ({turn:.6} {unit}): if the headings are in \
             {other}"
        )));
    }
    let mut rows: Vec<(f64, Vec<[C64; 6]>)> = headings
        .iter()
        .zip(values)
        .map(|(&h, row)| {
            (
                convention.heading(h),
                row.iter().map(|&v| convention.convert(v)).collect(),
            )
        })
        .collect();
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    if let Some(w) = rows.windows(2).find(|w| same_direction(w[0].0, w[1].0)) {
        return Err(RaoError::Axis(format!(
            "two headings give the same direction, {:.6} rad in this crate's convention",
            w[0].0
        )));
    }
    if rows.len() > 1 && same_direction(rows[0].0, rows[rows.len() - 1].0) {
        return Err(RaoError::Axis(
            "two headings give the same direction, 0 and 2 pi".into(),
        ));
    }
    let heading = rows.iter().map(|r| r.0).collect();
    let values = rows.into_iter().flat_map(|r| r.1).collect();
    let table = RaoTable::new(omega, heading, values, speed, description)?;
    if mirror { table.mirrored() } else { Ok(table) }
}

/// Whether a tabulated phase angle is a lag (motion R a cos(omega t - phi): OrcaFlex's
/// default, most BEM reports) or a lead (R a cos(omega t + phi)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhaseSense {
    /// R a cos(omega t - phi).
    Lag,
    /// R a cos(omega t + phi).
    Lead,
}

/// A table from amplitudes and phases against wave periods, the way OrcaFlex and most BEM
/// reports tabulate RAOs: `period_s` (s, > 0, any order: the table sorts them by frequency),
/// `headings` in the convention's unit and sense, `amplitude[h][p]` (>= 0; rotations in the
/// convention's unit per metre) and `phase_deg[h][p]` (degrees, a lag or a lead by `sense`,
/// against the wave crest at the reference point) of the six DOFs. With the convention's
/// e^{+i omega t} time factor H = R e^{-+i phi}; then as [`from_convention`].
#[allow(clippy::too_many_arguments)]
pub fn from_amplitude_phase(
    period_s: &[f64],
    headings: &[f64],
    amplitude: &[Vec<[f64; 6]>],
    phase_deg: &[Vec<[f64; 6]>],
    sense: PhaseSense,
    convention: Convention,
    mirror: bool,
    speed: f64,
    description: String,
) -> Result<RaoTable, RaoError> {
    if let Some(t) = period_s.iter().find(|t| !(t.is_finite() && **t > 0.0)) {
        return Err(RaoError::Axis(format!(
            "period {t} s: must be finite and > 0"
        )));
    }
    let shape_ok = |a: &[Vec<[f64; 6]>]| {
        a.len() == headings.len() && a.iter().all(|row| row.len() == period_s.len())
    };
    if !(shape_ok(amplitude) && shape_ok(phase_deg)) {
        return Err(RaoError::Shape(format!(
            "amplitude and phase must both be (headings {}, periods {}, 6)",
            headings.len(),
            period_s.len()
        )));
    }
    let bad = |a: &[Vec<[f64; 6]>], ok: fn(f64) -> bool| {
        a.iter().flatten().flatten().copied().find(|&v| !ok(v))
    };
    if let Some(v) = bad(amplitude, |v| v.is_finite() && v >= 0.0) {
        return Err(RaoError::NonFinite(format!(
            "amplitude {v}: must be finite and >= 0"
        )));
    }
    if let Some(v) = bad(phase_deg, f64::is_finite) {
        return Err(RaoError::NonFinite(format!("phase {v} deg")));
    }
    let mut order: Vec<usize> = (0..period_s.len()).collect();
    order.sort_by(|&a, &b| period_s[b].total_cmp(&period_s[a]));
    let omega = order.iter().map(|&i| 2.0 * PI / period_s[i]).collect();
    let sign = match sense {
        PhaseSense::Lag => -1.0,
        PhaseSense::Lead => 1.0,
    };
    let values: Vec<Vec<[C64; 6]>> = amplitude
        .iter()
        .zip(phase_deg)
        .map(|(a, p)| {
            order
                .iter()
                .map(|&i| {
                    core::array::from_fn(|k| C64::from_polar(a[i][k], sign * p[i][k].to_radians()))
                })
                .collect()
        })
        .collect();
    from_convention(
        omega,
        headings,
        &values,
        convention,
        mirror,
        speed,
        description,
    )
}
