//! What goes into and comes out of one control step.

use crate::crane_loop::CraneCommand;
use crate::faults::Faults;
use crate::sway::LoadInput;

/// What the operator asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Command<T> {
    /// No compensation: the joints hold where they were when compensation ended (or, at start,
    /// where they are).
    Off,
    /// Compensate, keeping the TCP where it was in {n} when this command began ("hold where
    /// you are now").
    HoldHere,
    /// Compensate, keeping the TCP at p_d^n (m, NED). A new point blends over to it.
    Track([T; 3]),
    /// Compensate, keeping the TCP on a moving target: p_d^n (m) and its velocity v_d^n (m/s),
    /// both in {n}, given every tick (e.g. the calm-water TCP of a slewing crane). Successive
    /// Follow commands are one command: the target moves without new blends.
    Follow {
        /// Target position p_d^n, m.
        p_d_n: [T; 3],
        /// Target velocity v_d^n, m/s.
        v_d_n: [T; 3],
    },
}

/// One tick's sensor data and command. Units SI, angles rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs<T> {
    /// Vessel eta = [x y z phi theta psi] in {n} (paper eq. 35), m and rad.
    pub eta: [T; 6],
    /// Vessel nu = [u v w p q r] in {b}, m/s and rad/s.
    pub nu: [T; 6],
    /// Motion-sensor sample counter: a value unchanged for `stale_ticks` ticks means stale.
    pub mru_sequence: u32,
    /// Crane joint angles beta, rad.
    pub beta: [T; 3],
    /// Crane joint rates beta_dot, rad/s.
    pub beta_dot: [T; 3],
    /// Measured TAC joint angles alpha, rad.
    pub alpha: [T; 3],
    /// Encoder sample counter.
    pub encoder_sequence: u32,
    /// What to do.
    pub command: Command<T>,
    /// The load sensors (wire angle, payout), when a load hangs from the TCP; used by the
    /// load-aware mode.
    pub load: Option<LoadInput<T>>,
}

/// The controller's mode after a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(u8)]
pub enum Mode {
    /// Not compensating; commands hold the joints.
    Idle,
    /// Blending from the held joints into compensation.
    Engaging,
    /// Compensating.
    Compensating,
    /// Blending out of compensation to held joints.
    Disengaging,
    /// A sensor fault: the last good joint reference is held.
    FaultHold,
    /// Sensors good again: blending from the held reference back into compensation.
    Recovering,
}

impl Mode {
    /// Every mode, in the order of their codes (0 = idle) in labelled outputs.
    pub const ALL: [Mode; 6] = [
        Mode::Idle,
        Mode::Engaging,
        Mode::Compensating,
        Mode::Disengaging,
        Mode::FaultHold,
        Mode::Recovering,
    ];

    /// The mode's code in labelled outputs and datagrams: its place in [`Mode::ALL`]
    /// (0 = idle).
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The mode's name in snake case, as written in series files and given to Python:
    /// `idle`, `engaging`, `compensating`, `disengaging`, `fault_hold`, `recovering`.
    pub const fn as_str(self) -> &'static str {
        match self {
            Mode::Idle => "idle",
            Mode::Engaging => "engaging",
            Mode::Compensating => "compensating",
            Mode::Disengaging => "disengaging",
            Mode::FaultHold => "fault_hold",
            Mode::Recovering => "recovering",
        }
    }
}

// Every mode's code is its place in `Mode::ALL` (checked when the crate compiles).
const _: () = {
    let mut i = 0;
    while i < Mode::ALL.len() {
        assert!(Mode::ALL[i].code() as usize == i);
        i += 1;
    }
};

/// One joint's PID contributions (eq. 57), rad of command.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PidTerms<T> {
    /// K_p (alpha_ref - alpha).
    pub p: T,
    /// K_i integral of (alpha_ref - alpha).
    pub i: T,
    /// K_d (alpha_dot_ref - alpha_dot).
    pub d: T,
    /// Model feed-forward.
    pub ff: T,
}

/// Why and how much the step limited its outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Status<T> {
    /// Mode after this step.
    pub mode: Mode,
    /// Faults seen this step.
    pub faults: Faults,
    /// Signed distance of the unsaturated reference to the hull boundary, m (negative inside:
    /// minus the margin left).
    pub workspace_distance: T,
    /// How far the reference was moved back into the workspace, m (0 if not saturated).
    pub saturated_by: T,
    /// Per joint: how much the command was clipped by u_min/u_max or the rate limit, rad.
    pub command_clipped: [T; 3],
    /// Per joint PID contributions.
    pub pid: [PidTerms<T>; 3],
    /// The crane's share: active, limited.
    pub crane: CraneCommand<T>,
    /// The anti-sway offset of the TCP target in {n}, m (zero without the load-aware mode).
    pub sway_offset: [T; 3],
}

/// One tick's outputs; every number is finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs<T> {
    /// Motor commands u_alpha, rad, within the command limits.
    pub u_alpha: [T; 3],
    /// Joint reference alpha_ref = IPK(p_ref^t) (eq. 51), rad.
    pub alpha_ref: [T; 3],
    /// Joint-rate reference alpha_dot_ref = J^-1 v_ref^t (eq. 56), rad/s.
    pub alpha_dot_ref: [T; 3],
    /// TCP reference p_ref^t after saturation, m in {t}: always inside the hull.
    pub p_ref_t: [T; 3],
    /// Crane joint-rate commands beta_dot (rad/s, within the crane's rate and acceleration
    /// limits) when the crane is in the loop; zero otherwise.
    pub beta_dot_cmd: [T; 3],
    /// Mode, faults, limits, PID terms.
    pub status: Status<T>,
}
