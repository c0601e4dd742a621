//! One recorded sample, as the view reads it: the columns of `tac_sim::SERIES` that place the
//! bodies and fill the readout. Readers of a series file build these a row at a time, so a
//! long run is never held whole.

use tac_control::Mode;
use tac_sim::Series;

/// One row of a run's series (SI, frames as in `tac_sim::SERIES`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time since the start of the run, s.
    pub t: f64,
    /// Vessel position (m) and zyx Euler angles (rad) of {b} in {n}.
    pub eta: [f64; 6],
    /// TAC joint angles, rad.
    pub alpha: [f64; 3],
    /// Crane joint angles (slew, luff, jib), rad.
    pub beta: [f64; 3],
    /// TCP from the joint angles (FPK), in {t}, m.
    pub p_c_t: [f64; 3],
    /// TCP in {n}, m.
    pub p_c_n: [f64; 3],
    /// Uncompensated TCP in {n}, m.
    pub p_s_n: [f64; 3],
    /// TCP target in {n}, m.
    pub p_d_n: [f64; 3],
    /// Load position in {n} (zero without a load), m.
    pub load_n: [f64; 3],
    /// Compensated error e_c (eq. 61), m.
    pub e_c: f64,
    /// Uncompensated error e_s (eq. 61), m.
    pub e_s: f64,
    /// The controller's mode.
    pub mode: Mode,
    /// The fault bits (`tac_control::Faults`).
    pub faults: u16,
    /// Whether the reference was moved back into the workspace.
    pub saturated: bool,
}

impl Sample {
    /// The first column holding a number that is not finite, if any.
    pub fn non_finite(&self) -> Option<&'static str> {
        let vectors: [(&'static str, &[f64]); 9] = [
            ("eta", &self.eta),
            ("alpha", &self.alpha),
            ("beta", &self.beta),
            ("p_c_t", &self.p_c_t),
            ("p_c_n", &self.p_c_n),
            ("p_s_n", &self.p_s_n),
            ("p_d_n", &self.p_d_n),
            ("load_n", &self.load_n),
            ("t, e_c, e_s", &[self.t, self.e_c, self.e_s]),
        ];
        vectors
            .into_iter()
            .find(|(_, v)| v.iter().any(|x| !x.is_finite()))
            .map(|(name, _)| name)
    }

    /// Row `i` of `s`, if it has one.
    pub fn from_series(s: &Series, i: usize) -> Option<Self> {
        Some(Self {
            t: *s.t.get(i)?,
            eta: *s.eta.get(i)?,
            alpha: *s.alpha.get(i)?,
            beta: *s.beta.get(i)?,
            p_c_t: *s.p_c_t.get(i)?,
            p_c_n: *s.p_c_n.get(i)?,
            p_s_n: *s.p_s_n.get(i)?,
            p_d_n: *s.p_d_n.get(i)?,
            load_n: *s.load_n.get(i)?,
            e_c: *s.e_c.get(i)?,
            e_s: *s.e_s.get(i)?,
            mode: *s.mode.get(i)?,
            faults: *s.faults.get(i)?,
            saturated: *s.saturated.get(i)?,
        })
    }
}
