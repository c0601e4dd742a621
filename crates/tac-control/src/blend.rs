//! The smooth blend used wherever one motion hands over to another (engage, disengage,
//! recovery, a new target; the simulator's crane paths).

use crate::pid::clamp;
use nalgebra::convert;
use tac_kinematics::Real;

/// Quintic smootherstep s(tau) = tau^3 (10 - 15 tau + 6 tau^2) and its derivative ds/dtau, with
/// tau clamped to [0, 1] (NaN counts as 0): zero slope and zero curvature at both ends, so a
/// blend adds no step to the velocity reference nor to its rate (a cubic smoothstep leaves a
/// kink in the command that the derivative gain amplifies).
pub fn smoothstep<T: Real>(tau: T) -> (T, T) {
    let t = clamp(tau, T::zero(), T::one());
    let (six, ten, fifteen, thirty): (T, T, T, T) =
        (convert(6.0), convert(10.0), convert(15.0), convert(30.0));
    let one_minus = T::one() - t;
    (
        t * t * t * (ten - fifteen * t + six * t * t),
        thirty * t * t * one_minus * one_minus,
    )
}
