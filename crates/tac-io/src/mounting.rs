//! From what the sensor reports to the vessel's eta and its rate (paper eqs. 35, 53): the roll
//! convention, the sensor's mounting rotation and its lever arm from the vessel's origin, and
//! for positions the local flat-earth frame at a reference point.
//!
//! The sensor measures the attitude of its own axes {s} in {n}, R_s^n, and the motion of its
//! own location. Mounted with R_s^b (its axes in {b}) at r = r_s^b from the origin of {b}:
//! R_b^n = R_s^n (R_s^b)^T; the origin at p_s^n - R_b^n r, whose vertical part, heave being
//! measured from the sensor's mean height, is z_b = r_z - heave_up - (R_b^n r)_z (zero in calm
//! water); omega_b = R_s^b omega_s and v_b^n = v_s^n - R_b^n (omega_b x r). Horizontal position
//! only from latitude and longitude (KM Binary), north and east of `reference_lat_lon` on the
//! WGS-84 ellipsoid's local radii (flat earth: within 1e-6 over the few metres of wave motion).

use crate::sample::{MotionSample, Quality, RollConvention};
use nalgebra::{Matrix3, Vector3};
use tac_kinematics::Real;
use tac_kinematics::frames::{euler_rate_matrix, r_b_n};

/// WGS-84 semi-major axis, m, and first eccentricity squared.
const WGS84_A: f64 = 6_378_137.0;
const WGS84_E2: f64 = 6.694_379_990_14e-3;

/// The sensor's placement on the vessel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mounting {
    /// The sensor's position in {b} (x forward, y starboard, z down from the vessel's origin), m.
    pub lever_arm_b: [f64; 3],
    /// The sensor's axes in {b} as zyx angles (roll, pitch, yaw), rad: R_s^b = R_z R_y R_x.
    pub angles_b: [f64; 3],
    /// The vessel's heading (rad) taken while the stream carries none (TSS1 alone).
    pub heading_fallback: f64,
    /// Latitude and longitude (rad) of the origin of {n}: the vessel's mean position, where
    /// eta's x and y are zero.
    pub reference_lat_lon: [f64; 2],
}

impl Default for Mounting {
    /// At the vessel's origin, aligned with {b}, heading north, {n} at 0 deg N 0 deg E.
    fn default() -> Self {
        Self {
            lever_arm_b: [0.0; 3],
            angles_b: [0.0; 3],
            heading_fallback: 0.0,
            reference_lat_lon: [0.0; 2],
        }
    }
}

/// The vessel's motion channel by channel; `None` where the protocol does not carry it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionChannels<T = f64> {
    /// eta = [x y z phi theta psi] in {n}, m and rad.
    pub eta: [Option<T>; 6],
    /// d eta / dt, m/s and rad/s.
    pub eta_dot: [Option<T>; 6],
}

/// Tait-Bryan roll from roll measured from the horizontal plane: sin(roll_h) = sin(phi) cos(theta).
pub fn tait_bryan_roll<T: Real>(roll_horizontal: T, pitch: T) -> T {
    let c = pitch.sin_cos_fast().1;
    if c.abs() < nalgebra::convert(1e-9) {
        return T::zero();
    }
    unit_clamp(roll_horizontal.sin_cos_fast().0 / c).asin()
}

/// zyx Euler angles [phi theta psi] of a rotation matrix R_b^n (inverse of eq. 37's zyx form).
pub fn euler_zyx<T: Real>(r: &Matrix3<T>) -> [T; 3] {
    [
        r[(2, 1)].atan2(r[(2, 2)]),
        unit_clamp(-r[(2, 0)]).asin(),
        r[(1, 0)].atan2(r[(0, 0)]),
    ]
}

/// x clamped to [-1, 1], NaN kept (a NaN attitude must not become +-pi/2).
fn unit_clamp<T: Real>(x: T) -> T {
    if x > T::one() {
        T::one()
    } else if x < -T::one() {
        -T::one()
    } else {
        x
    }
}

/// Metres per radian of latitude and of longitude at latitude `lat` (WGS-84 meridional and
/// prime-vertical radii, the latter times cos(lat)).
pub(crate) fn metres_per_rad(lat: f64) -> [f64; 2] {
    let s = libm::sin(lat);
    let w = 1.0 - WGS84_E2 * s * s;
    let n = WGS84_A / libm::sqrt(w);
    [n * (1.0 - WGS84_E2) / w, n * libm::cos(lat)]
}

fn wrap_pi(a: f64) -> f64 {
    let t = core::f64::consts::TAU;
    a - t * libm::floor((a + core::f64::consts::PI) / t)
}

impl Mounting {
    /// Checks the placement: the lever arm within 1000 m of the vessel's origin per axis, the
    /// mounting angles and the heading fallback within +-2 pi rad, the reference latitude within
    /// +-pi/2 and longitude within +-pi rad.
    pub fn validate(&self) -> Result<(), crate::SettingError> {
        use crate::setting::within;
        use core::f64::consts::{FRAC_PI_2, PI};
        const ARM: [&str; 3] = ["lever_arm_b[0]", "lever_arm_b[1]", "lever_arm_b[2]"];
        const ANGLE: [&str; 3] = ["angles_b[0]", "angles_b[1]", "angles_b[2]"];
        for (field, &arm) in ARM.into_iter().zip(&self.lever_arm_b) {
            within(field, arm, -1e3, 1e3)?;
        }
        for (field, &angle) in ANGLE.into_iter().zip(&self.angles_b) {
            within(field, angle, -2.0 * PI, 2.0 * PI)?;
        }
        within(
            "heading_fallback",
            self.heading_fallback,
            -2.0 * PI,
            2.0 * PI,
        )?;
        within(
            "reference_lat_lon[0]",
            self.reference_lat_lon[0],
            -FRAC_PI_2,
            FRAC_PI_2,
        )?;
        within("reference_lat_lon[1]", self.reference_lat_lon[1], -PI, PI)
    }

    /// R_s^b.
    pub(crate) fn r_s_b<T: Real>(&self) -> Matrix3<T> {
        let [a, b, c] = self.angles_b.map(nalgebra::convert::<f64, T>);
        r_b_n(a, b, c)
    }

    /// The vessel's motion from one sample with roll and pitch; `None` if the sample has no
    /// attitude or says it is not valid. The vessel's heading follows from the sample's if it
    /// has one, else it is [`Mounting::heading_fallback`].
    pub fn vessel_motion(&self, s: &MotionSample) -> Option<MotionChannels> {
        self.vessel_motion_as::<f64>(s)
    }

    /// [`Mounting::vessel_motion`] in `T`: the sample's numbers are taken into `T` first and
    /// the rotations computed in `T` (f32 on a Cortex-M4F, whose FPU has no double precision),
    /// but for latitude and longitude, whose differences from the reference point are taken
    /// in f64 (in f32 a latitude near 1 rad rounds by about 0.4 m).
    pub fn vessel_motion_as<T: Real>(&self, s: &MotionSample) -> Option<MotionChannels<T>> {
        if s.quality == Quality::Invalid {
            return None;
        }
        let to_t = nalgebra::convert::<f64, T>;
        let (roll, pitch) = (to_t(s.roll?), to_t(s.pitch?));
        let phi = match s.roll_convention {
            RollConvention::TaitBryan => roll,
            RollConvention::Horizontal => tait_bryan_roll(roll, pitch),
        };
        let r_s_b = self.r_s_b::<T>();
        let r_n = r_b_n(phi, pitch, to_t(s.heading.unwrap_or(0.0))) * r_s_b.transpose();
        let [phi_b, theta_b, mut psi_b] = euler_zyx(&r_n);
        // Without a heading the vessel's (not the sensor's) is the fallback: a turn about the
        // vertical changes neither roll nor pitch.
        let r_n = match s.heading {
            Some(_) => r_n,
            None => {
                psi_b = to_t(self.heading_fallback);
                r_b_n(phi_b, theta_b, psi_b)
            }
        };
        let r = Vector3::from(self.lever_arm_b.map(to_t));
        let arm_n = r_n * r;
        let mut m = MotionChannels {
            eta: [None; 6],
            eta_dot: [None; 6],
        };
        m.eta[2] = s.heave_up.map(|h| r.z - to_t(h) - arm_n.z);
        m.eta[3..].copy_from_slice(&[Some(phi_b), Some(theta_b), Some(psi_b)]);
        if let Some([lat, lon]) = s.lat_lon {
            let [lat0, lon0] = self.reference_lat_lon;
            let [k_lat, k_lon] = metres_per_rad(lat0);
            m.eta[0] = Some(to_t((lat - lat0) * k_lat) - arm_n.x);
            m.eta[1] = Some(to_t(wrap_pi(lon - lon0) * k_lon) - arm_n.y);
        }
        if let Some(w_s) = s.rates {
            let w_b = r_s_b * Vector3::from(w_s.map(to_t));
            if let Ok(t) = euler_rate_matrix(phi_b, theta_b) {
                let d = t * w_b;
                m.eta_dot[3..].copy_from_slice(&[Some(d.x), Some(d.y), Some(d.z)]);
            }
            if let Some(v_s) = s.velocity_ned {
                let v = Vector3::from(v_s.map(to_t)) - r_n * w_b.cross(&r);
                for k in 0..3 {
                    m.eta_dot[k] = Some(v[k]).filter(|x| x.is_finite());
                }
            }
        }
        Some(m)
    }

    /// [`Mounting::vessel_motion`]'s eta, in f64.
    pub fn vessel_eta(&self, s: &MotionSample) -> Option<[Option<f64>; 6]> {
        self.vessel_motion(s).map(|m| m.eta)
    }
}
