//! One control tick as the loop produced it ([`Tick`]), and the plant's half of it
//! ([`Sensed`]), SI, frames in the names. The recorded columns are read from a [`Tick`] by the
//! one column table, [`SERIES`](crate::SERIES).

use nalgebra::Vector3;
use tac_control::{Inputs, Status};

/// Everything one tick produced, SI, frames in the names.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tick {
    /// Tick number k.
    pub k: u64,
    /// Time t_k = k dt, s.
    pub t: f64,
    /// True vessel eta, m and rad.
    pub eta: [f64; 6],
    /// TCP reference p_ref^t after saturation, m.
    pub p_ref_t: [f64; 3],
    /// Joint reference alpha_ref (eq. 51), rad.
    pub alpha_ref: [f64; 3],
    /// Joint-rate reference alpha_dot_ref (eq. 56), rad/s.
    pub alpha_dot_ref: [f64; 3],
    /// TCP p_c^t (FPK of the joint angles), m.
    pub p_c_t: [f64; 3],
    /// TCP p_c^n, m.
    pub p_c_n: [f64; 3],
    /// Uncompensated TCP p_s^n (joints at home), m.
    pub p_s_n: [f64; 3],
    /// Target p_d^n, m.
    pub p_d_n: [f64; 3],
    /// p_d^n - p_c^n, m.
    pub e_c_n: [f64; 3],
    /// p_d^n - p_s^n, m.
    pub e_s_n: [f64; 3],
    /// e_c = |p_d^n - p_c^n| (eq. 61), m.
    pub e_c: f64,
    /// e_s = |p_d^n - p_s^n| (eq. 61), m.
    pub e_s: f64,
    /// Joint angles alpha, rad.
    pub alpha: [f64; 3],
    /// Motor commands u_alpha, rad.
    pub u: [f64; 3],
    /// Crane joint angles beta (slew, luff, jib), rad.
    pub beta: [f64; 3],
    /// Crane joint rates, rad/s.
    pub beta_dot: [f64; 3],
    /// Crane joint-rate commands (zero unless the crane is in the loop), rad/s.
    pub beta_dot_cmd: [f64; 3],
    /// Largest |crane joint acceleration| during the step that led here, rad/s^2.
    pub beta_ddot: [f64; 3],
    /// The hanging load, if there is one.
    pub load: Option<LoadTick>,
    /// The controller's status.
    pub status: Status<f64>,
    /// Whether the command and the reference were finite.
    pub finite: bool,
    /// Whether the reference lay in the hull and the command in the joint range.
    pub reachable: bool,
}

/// The plant's half of a tick ([`Simulation::sense`](crate::Simulation::sense)): the truth and
/// the controller's inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sensed {
    /// Tick number k.
    pub k: u64,
    /// Time t_k = k dt, s.
    pub t: f64,
    /// True vessel eta, m and rad.
    pub eta: [f64; 6],
    /// TCP p_c^t (FPK of the joint angles), m.
    pub p_c_t: [f64; 3],
    /// TCP p_c^n, m.
    pub p_c_n: [f64; 3],
    /// Uncompensated TCP p_s^n, m.
    pub p_s_n: [f64; 3],
    /// Target p_d^n, m.
    pub p_d_n: [f64; 3],
    /// True TAC joint angles, rad.
    pub alpha: [f64; 3],
    /// What the sensors give the controller this tick.
    pub inputs: Inputs<f64>,
}

impl Sensed {
    /// p_d^n - p_c^n, m.
    pub fn e_c_n(&self) -> Vector3<f64> {
        Vector3::from(self.p_d_n) - Vector3::from(self.p_c_n)
    }

    /// p_d^n - p_s^n, m.
    pub fn e_s_n(&self) -> Vector3<f64> {
        Vector3::from(self.p_d_n) - Vector3::from(self.p_s_n)
    }
}

/// The load's part of a tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadTick {
    /// Load position x^n, m.
    pub x_n: [f64; 3],
    /// Load position against where it should hang (straight below the target p_d^n by the
    /// wire length), m in {n}.
    pub error_n: [f64; 3],
    /// The wire's angle from the vertical, rad.
    pub sway: f64,
}

impl Tick {
    /// Whether the reference was moved back into the workspace.
    pub fn saturated(&self) -> bool {
        self.status.saturated_by > 0.0
    }
}
