//! What goes into and comes out of a step of the C ABI's controller: tac-control's `Inputs`,
//! `Outputs` and `Status` as plain C structs, with the codes of the command, the mode and the
//! fault bits (checked against tac-control's when the crate compiles).

use tac_control::Outputs;
use tac_kinematics::Real;

/// `TacInputs.command`: no compensation, the joints held.
pub const TAC_COMMAND_OFF: u32 = 0;
/// `TacInputs.command`: compensate, keeping the TCP where it was when this command began.
pub const TAC_COMMAND_HOLD_HERE: u32 = 1;
/// `TacInputs.command`: compensate, keeping the TCP at `target_n`.
pub const TAC_COMMAND_TRACK: u32 = 2;
/// `TacInputs.command`: compensate, keeping the TCP on `target_n` moving at
/// `target_velocity_n` (given every tick).
pub const TAC_COMMAND_FOLLOW: u32 = 3;

/// One tick's sensor data and command (tac-control's `Inputs`). Units SI, angles rad.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacInputsOf<T> {
    /// Vessel eta = [x y z phi theta psi] in {n} (eq. 35), m and rad.
    pub eta: [T; 6],
    /// Vessel nu = [u v w p q r] in {b}, m/s and rad/s.
    pub nu: [T; 6],
    /// Motion-sensor sample counter (unchanged for `stale_ticks` ticks: stale).
    pub mru_sequence: u32,
    /// Crane joint angles beta, rad.
    pub beta: [T; 3],
    /// Crane joint rates, rad/s.
    pub beta_dot: [T; 3],
    /// Measured TAC joint angles alpha, rad.
    pub alpha: [T; 3],
    /// Encoder sample counter.
    pub encoder_sequence: u32,
    /// One of `TAC_COMMAND_*`.
    pub command: u32,
    /// Target p_d^n, m (`TAC_COMMAND_TRACK`, `TAC_COMMAND_FOLLOW`).
    pub target_n: [T; 3],
    /// Target velocity v_d^n, m/s (`TAC_COMMAND_FOLLOW`).
    pub target_velocity_n: [T; 3],
    /// 1: a load hangs and `load_angles`, `load_length` are this tick's readings; 0: none.
    pub load_present: u8,
    /// Wire angles at the TCP, rad: from -x_t towards y_t and towards z_t.
    pub load_angles: [T; 2],
    /// Wire length, m.
    pub load_length: T,
}

/// `TacOutputs.mode`: not compensating; the commands hold the joints.
pub const TAC_MODE_IDLE: u8 = 0;
/// `TacOutputs.mode`: blending into compensation.
pub const TAC_MODE_ENGAGING: u8 = 1;
/// `TacOutputs.mode`: compensating.
pub const TAC_MODE_COMPENSATING: u8 = 2;
/// `TacOutputs.mode`: blending out of compensation.
pub const TAC_MODE_DISENGAGING: u8 = 3;
/// `TacOutputs.mode`: a sensor fault; the last good reference is held.
pub const TAC_MODE_FAULT_HOLD: u8 = 4;
/// `TacOutputs.mode`: sensors good again, blending back into compensation.
pub const TAC_MODE_RECOVERING: u8 = 5;

/// `TacOutputs.faults` bit: vessel data NaN or infinite.
pub const TAC_FAULT_MRU_NON_FINITE: u16 = 1;
/// Vessel data outside credible ranges.
pub const TAC_FAULT_MRU_RANGE: u16 = 1 << 1;
/// Vessel data not updated.
pub const TAC_FAULT_MRU_STALE: u16 = 1 << 2;
/// Joint angles NaN or infinite.
pub const TAC_FAULT_ENCODER_NON_FINITE: u16 = 1 << 3;
/// Joint angles not updated.
pub const TAC_FAULT_ENCODER_STALE: u16 = 1 << 4;
/// A joint reading beyond what the joint can move, or outside its travel.
pub const TAC_FAULT_ALPHA_JUMP: u16 = 1 << 5;
/// Crane angles or rates NaN, infinite or beyond the crane's limits.
pub const TAC_FAULT_CRANE: u16 = 1 << 6;
/// Tracking target NaN, infinite or beyond the credible ranges.
pub const TAC_FAULT_TARGET: u16 = 1 << 7;
/// The reference not reachable after saturation, or J near singular (compensation goes on).
pub const TAC_FAULT_KINEMATICS: u16 = 1 << 8;
/// A reading far from the motor model: a stuck or slipped encoder, or a jammed motor.
pub const TAC_FAULT_ENCODER_TRACKING: u16 = 1 << 9;
/// A joint not following its reference (tracking supervision; compensation goes on).
pub const TAC_FAULT_TRACKING: u16 = 1 << 10;

/// One tick's outputs (tac-control's `Outputs` and `Status`); every number finite.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacOutputsOf<T> {
    /// Motor commands u_alpha, rad, within the command limits.
    pub u_alpha: [T; 3],
    /// Joint reference alpha_ref (eq. 51), rad.
    pub alpha_ref: [T; 3],
    /// Joint-rate reference alpha_dot_ref (eq. 56), rad/s.
    pub alpha_dot_ref: [T; 3],
    /// TCP reference p_ref^t after saturation, m in {t}.
    pub p_ref_t: [T; 3],
    /// Crane joint-rate commands, rad/s (zero without the crane in the loop).
    pub beta_dot_cmd: [T; 3],
    /// Mode after this step, one of `TAC_MODE_*`.
    pub mode: u8,
    /// 1: the crane shares the compensation this tick.
    pub crane_active: u8,
    /// 1: the crane's rate or acceleration limit cut its command this tick.
    pub crane_limited: u8,
    /// Faults seen this step, `TAC_FAULT_*` bits (none latches: the fault contract).
    pub faults: u16,
    /// Signed distance of the unsaturated reference to the hull, m (negative inside).
    pub workspace_distance: T,
    /// How far the reference was moved back into the workspace, m.
    pub saturated_by: T,
    /// Per joint, how much the command was clipped, rad.
    pub command_clipped: [T; 3],
    /// Per joint PID terms of eq. (57), rad of command: proportional ...
    pub pid_p: [T; 3],
    /// ... integral ...
    pub pid_i: [T; 3],
    /// ... derivative ...
    pub pid_d: [T; 3],
    /// ... and model feed-forward.
    pub pid_ff: [T; 3],
    /// The anti-sway offset of the TCP target in {n}, m.
    pub sway_offset_n: [T; 3],
}

/// Inputs in double precision.
pub type TacInputs = TacInputsOf<f64>;
/// Inputs in single precision.
pub type TacInputsF32 = TacInputsOf<f32>;
/// Outputs in double precision.
pub type TacOutputs = TacOutputsOf<f64>;
/// Outputs in single precision.
pub type TacOutputsF32 = TacOutputsOf<f32>;

/// The C outputs of a step.
pub(crate) fn outputs<T: Real>(o: &Outputs<T>) -> TacOutputsOf<T> {
    let s = &o.status;
    TacOutputsOf {
        u_alpha: o.u_alpha,
        alpha_ref: o.alpha_ref,
        alpha_dot_ref: o.alpha_dot_ref,
        p_ref_t: o.p_ref_t,
        beta_dot_cmd: o.beta_dot_cmd,
        mode: s.mode.code(),
        crane_active: u8::from(s.crane.active),
        crane_limited: u8::from(s.crane.limited),
        faults: s.faults.bits(),
        workspace_distance: s.workspace_distance,
        saturated_by: s.saturated_by,
        command_clipped: s.command_clipped,
        pid_p: s.pid.map(|t| t.p),
        pid_i: s.pid.map(|t| t.i),
        pid_d: s.pid.map(|t| t.d),
        pid_ff: s.pid.map(|t| t.ff),
        sway_offset_n: s.sway_offset,
    }
}

// The header's codes are tac-control's (checked when this crate compiles).
const _: () = {
    use tac_control::{Faults, Mode};
    assert!(TAC_MODE_IDLE == Mode::Idle.code());
    assert!(TAC_MODE_ENGAGING == Mode::Engaging.code());
    assert!(TAC_MODE_COMPENSATING == Mode::Compensating.code());
    assert!(TAC_MODE_DISENGAGING == Mode::Disengaging.code());
    assert!(TAC_MODE_FAULT_HOLD == Mode::FaultHold.code());
    assert!(TAC_MODE_RECOVERING == Mode::Recovering.code());
    assert!(TAC_FAULT_MRU_NON_FINITE == Faults::MRU_NON_FINITE.bits());
    assert!(TAC_FAULT_MRU_RANGE == Faults::MRU_RANGE.bits());
    assert!(TAC_FAULT_MRU_STALE == Faults::MRU_STALE.bits());
    assert!(TAC_FAULT_ENCODER_NON_FINITE == Faults::ENCODER_NON_FINITE.bits());
    assert!(TAC_FAULT_ENCODER_STALE == Faults::ENCODER_STALE.bits());
    assert!(TAC_FAULT_ALPHA_JUMP == Faults::ALPHA_JUMP.bits());
    assert!(TAC_FAULT_CRANE == Faults::CRANE.bits());
    assert!(TAC_FAULT_TARGET == Faults::TARGET.bits());
    assert!(TAC_FAULT_KINEMATICS == Faults::KINEMATICS.bits());
    assert!(TAC_FAULT_ENCODER_TRACKING == Faults::ENCODER_TRACKING.bits());
    assert!(TAC_FAULT_TRACKING == Faults::TRACKING.bits());
    assert!(Faults::all().bits() == (1 << 11) - 1);
};
