//! The fault bits a step reports, and which of them stop compensation.

bitflags::bitflags! {
    /// Sensor and computation faults seen this tick (a bit set).
    ///
    /// Every bit is judged afresh each tick: none latches. What the controller does while a bit
    /// is set, and how compensation resumes, is the fault contract in the crate documentation.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
    pub struct Faults: u16 {
        /// Vessel data NaN or infinite.
        const MRU_NON_FINITE = 1;
        /// Vessel data outside credible ranges.
        const MRU_RANGE = 1 << 1;
        /// Vessel data not updated.
        const MRU_STALE = 1 << 2;
        /// Joint angles NaN or infinite.
        const ENCODER_NON_FINITE = 1 << 3;
        /// Joint angles not updated.
        const ENCODER_STALE = 1 << 4;
        /// A joint angle farther from the last accepted reading than the joint can move
        /// (`max_joint_rate`, `alpha_tolerance`), or outside the joint's travel.
        const ALPHA_JUMP = 1 << 5;
        /// Crane angles or rates NaN, infinite or outside the crane's limits.
        const CRANE = 1 << 6;
        /// Tracking target NaN, infinite or beyond the credible ranges.
        const TARGET = 1 << 7;
        /// The TCP reference was not reachable after saturation, or J near singular.
        const KINEMATICS = 1 << 8;
        /// A joint angle farther than `max_tracking_error` from the motor model driven by the
        /// commands: a stuck or slipped encoder, or a jammed motor.
        const ENCODER_TRACKING = 1 << 9;
        /// A joint has been farther from its reference than `max_following_error` plus its
        /// lag (T_DC |alpha_dot_ref|) for longer than `following_time`: the loop is not
        /// following (tracking supervision). Reported; compensation goes on.
        const TRACKING = 1 << 10;
    }
}

impl Faults {
    /// The faults that make the measured joint angles unusable this tick.
    pub const ENCODER: Faults = Faults::ENCODER_NON_FINITE
        .union(Faults::ENCODER_STALE)
        .union(Faults::ALPHA_JUMP)
        .union(Faults::ENCODER_TRACKING);

    /// The faults that make the live reference (eqs. 49-55) unusable this tick.
    pub const REFERENCE: Faults = Faults::MRU_NON_FINITE
        .union(Faults::MRU_RANGE)
        .union(Faults::MRU_STALE)
        .union(Faults::CRANE);

    /// The faults that are reported while compensation goes on: the kinematics flag (the
    /// last reachable reference is held) and the tracking supervision's.
    pub const REPORTED: Faults = Faults::KINEMATICS.union(Faults::TRACKING);

    /// Faults that stop compensation: all but [`Faults::REPORTED`].
    pub fn blocks_compensation(self) -> bool {
        !self.difference(Faults::REPORTED).is_empty()
    }
}
