//! From what the sensor reports to the vessel's eta (paper eq. 35): the roll convention, the
//! sensor's mounting rotation and its lever arm from the vessel's origin.
//!
//! The sensor measures the attitude of its own axes {s} in {n}, R_s^n, and the heave of its own
//! location. Mounted with R_s^b (its axes in {b}) at r_s^b from the origin of {b}:
//! R_b^n = R_s^n (R_s^b)^T, and the origin's vertical position in {n} (z down)
//! z_b = r_z - heave_up - (R_b^n r_s^b)_z, zero in calm water. None of these protocols carries
//! surge or sway: x and y are left unmeasured (`None`).

use crate::sample::{MotionSample, Quality, RollConvention};
use nalgebra::{Matrix3, Vector3};
use tac_kinematics::frames::r_b_n;

/// The sensor's placement on the vessel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mounting {
    /// The sensor's position in {b} (x forward, y starboard, z down from the vessel's origin), m.
    pub lever_arm_b: [f64; 3],
    /// The sensor's axes in {b} as zyx angles (roll, pitch, yaw), rad: R_s^b = R_z R_y R_x.
    pub angles_b: [f64; 3],
    /// The vessel's heading (rad) used while the stream carries none (TSS1 alone).
    pub heading_fallback: f64,
}

impl Default for Mounting {
    /// At the vessel's origin, aligned with {b}, heading north.
    fn default() -> Self {
        Self {
            lever_arm_b: [0.0; 3],
            angles_b: [0.0; 3],
            heading_fallback: 0.0,
        }
    }
}

/// Tait-Bryan roll from roll measured from the horizontal plane: sin(roll_h) = sin(phi) cos(theta).
pub fn tait_bryan_roll(roll_horizontal: f64, pitch: f64) -> f64 {
    let c = libm::cos(pitch);
    if c.abs() < 1e-9 {
        return 0.0;
    }
    libm::asin((libm::sin(roll_horizontal) / c).clamp(-1.0, 1.0))
}

/// zyx Euler angles [phi theta psi] of a rotation matrix R_b^n (inverse of eq. 37's zyx form).
pub fn euler_zyx(r: &Matrix3<f64>) -> [f64; 3] {
    [
        libm::atan2(r[(2, 1)], r[(2, 2)]),
        libm::asin((-r[(2, 0)]).clamp(-1.0, 1.0)),
        libm::atan2(r[(1, 0)], r[(0, 0)]),
    ]
}

impl Mounting {
    /// The vessel's eta (m, rad; x and y unmeasured) from one sample with roll and pitch;
    /// `None` if the sample has no attitude or says it is not valid. The heading is the
    /// sample's if it has one, else [`Mounting::heading_fallback`]; z is `None` without heave.
    pub fn vessel_eta(&self, s: &MotionSample) -> Option<[Option<f64>; 6]> {
        if s.quality == Quality::Invalid {
            return None;
        }
        let (roll, pitch) = (s.roll?, s.pitch?);
        let phi = match s.roll_convention {
            RollConvention::TaitBryan => roll,
            RollConvention::Horizontal => tait_bryan_roll(roll, pitch),
        };
        let psi = s.heading.unwrap_or(self.heading_fallback);
        let [a, b, c] = self.angles_b;
        let r_s_n = r_b_n(phi, pitch, psi);
        let r_b_n_ = r_s_n * r_b_n(a, b, c).transpose();
        let [phi_b, theta_b, psi_b] = euler_zyx(&r_b_n_);
        let r = Vector3::from(self.lever_arm_b);
        let z = s.heave_up.map(|h| r.z - h - (r_b_n_ * r).z);
        Some([None, None, z, Some(phi_b), Some(theta_b), Some(psi_b)])
    }
}
