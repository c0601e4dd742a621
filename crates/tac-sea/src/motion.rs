//! 6-DOF wave-frequency vessel motion from a sea state and an RAO table, by superposition
//! with phasor recurrence (one complex multiply per component per step for the phasor, one per
//! DOF for the RAO product).
//!
//! Model. Each component travels at direction chi_i in {n}; relative to the vessel's mean
//! heading psi_0 it arrives at beta_i = chi_i - psi_0 and is met at the encounter frequency
//! omega_e = omega - k U cos(beta) (deep water, k = omega^2 / g). The table is evaluated at the
//! wave frequency (tables of zero speed, as the importers here give). The small motions
//! xi_k = Re[sum_i H_k(omega_i, beta_i) z_i(t)] about the vessel's mean path give
//! eta = [x_0 + U t cos psi_0 + (R_z(psi_0) xi_12)_x, ..., xi_3, xi_4, xi_5, psi_0 + xi_6],
//! and nu is computed from eta_dot exactly by Fossen's kinematics (v = R_b^n^T p_dot,
//! omega = T(Theta)^-1 Theta_dot), so the two are consistent to rounding.

use super::coverage::{Extrapolation, RaoNotice};
use super::rao::{C64, RaoTable};
use super::spectrum::SeaStateError;
use super::waves::{PhasorBank, WaveComponent};
use nalgebra::{Matrix3, Vector3, Vector6};
use tac_kinematics::frames::{r_b_n, rot_z, skew};

/// Gravity for the dispersion relation, m/s^2 (tac-kinematics' one value).
pub use tac_kinematics::vessel::G;

/// The vessel's motion state at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionState {
    /// Time, s.
    pub t: f64,
    /// eta = [x y z phi theta psi] in {n}, m and rad.
    pub eta: Vector6<f64>,
    /// nu = [u v w p q r] in {b}, m/s and rad/s.
    pub nu: Vector6<f64>,
    /// nu_dot, m/s^2 and rad/s^2.
    pub nu_dot: Vector6<f64>,
}

impl MotionState {
    /// Position (m, {n}) and velocity (m/s, {n}) of a point fixed on board at `r_b` (m, {b}),
    /// e.g. the crane base: p = p_o + R_b^n r_b, v = R_b^n (v_o + omega x r_b).
    pub fn point(&self, r_b: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let r = r_b_n(self.eta[3], self.eta[4], self.eta[5]);
        let p = Vector3::new(self.eta[0], self.eta[1], self.eta[2]) + r * r_b;
        let v_b = Vector3::new(self.nu[0], self.nu[1], self.nu[2]);
        let w_b = Vector3::new(self.nu[3], self.nu[4], self.nu[5]);
        (p, r * (v_b + w_b.cross(r_b)))
    }
}

/// A time-stepped wave-frequency motion source.
#[derive(Debug, Clone)]
pub struct VesselMotion {
    bank: PhasorBank,
    /// H_k(omega_i, beta_i) per component.
    h: Vec<[C64; 6]>,
    omega_e: Vec<f64>,
    heading: f64,
    speed: f64,
    notice: Option<RaoNotice>,
}

/// Why a motion source cannot be set up.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MotionError {
    /// A parameter is out of range.
    #[error(transparent)]
    Sea(#[from] SeaStateError),
    /// Components beyond the table's data under [`Extrapolation::Refuse`].
    #[error("{0}")]
    Beyond(RaoNotice),
}

impl VesselMotion {
    /// Motion for `components` (from [`super::components`]) through `table`, the vessel on mean
    /// heading `heading` (rad, {n}) at forward `speed` (m/s), stepping by `dt` (s); components
    /// beyond the table's frequencies or across a heading gap of it are treated by `policy`
    /// and reported ([`VesselMotion::notice`]).
    pub fn new(
        table: &RaoTable,
        components: &[WaveComponent],
        heading: f64,
        speed: f64,
        dt: f64,
        policy: Extrapolation,
    ) -> Result<Self, MotionError> {
        if !(heading.is_finite() && speed.is_finite() && speed.abs() <= 30.0) {
            return Err(SeaStateError::OutOfRange {
                field: "speed",
                value: speed,
                min: -30.0,
                max: 30.0,
            }
            .into());
        }
        let mut encountered = Vec::with_capacity(components.len());
        let mut h = Vec::with_capacity(components.len());
        let mut coverage = table.coverage(policy);
        for c in components {
            let beta = c.heading - heading;
            let k = c.omega * c.omega / G;
            encountered.push(WaveComponent {
                omega: c.omega - k * speed * beta.cos(),
                ..*c
            });
            coverage.query(c.omega, beta, 0.5 * c.amplitude * c.amplitude);
            h.push(table.interpolate_with(c.omega, beta, policy));
        }
        let notice = coverage.finish().map_err(MotionError::Beyond)?;
        let omega_e = encountered.iter().map(|c| c.omega).collect();
        Ok(Self {
            bank: PhasorBank::new(&encountered, dt)?,
            h,
            omega_e,
            heading,
            speed,
            notice,
        })
    }

    /// Where the components went beyond the table's data, and the policy that applied.
    pub fn notice(&self) -> Option<&RaoNotice> {
        self.notice.as_ref()
    }

    /// Advances by one time step.
    pub fn step(&mut self) {
        self.bank.step();
    }

    /// The small motions xi and their first two time derivatives, per DOF.
    fn xi(&self) -> ([f64; 6], [f64; 6], [f64; 6]) {
        let (mut x, mut xd, mut xdd) = ([0.0; 6], [0.0; 6], [0.0; 6]);
        for ((z, h), &we) in self.bank.phasors().iter().zip(&self.h).zip(&self.omega_e) {
            let z = C64::new(z.0, z.1);
            for k in 0..6 {
                let q = h[k] * z;
                x[k] += q.re;
                // d/dt Re[q e^{i we t}] = Re[i we q] = -we Im q.
                xd[k] -= we * q.im;
                xdd[k] -= we * we * q.re;
            }
        }
        (x, xd, xdd)
    }

    /// eta, nu and nu_dot now.
    pub fn state(&self) -> MotionState {
        let (x, xd, xdd) = self.xi();
        let t = self.bank.time();
        let r0 = rot_z(self.heading);
        let mean = Vector3::new(self.heading.cos(), self.heading.sin(), 0.0) * self.speed;
        let p = mean * t + r0 * Vector3::new(x[0], x[1], 0.0) + Vector3::new(0.0, 0.0, x[2]);
        let p_dot = mean + r0 * Vector3::new(xd[0], xd[1], 0.0) + Vector3::new(0.0, 0.0, xd[2]);
        let p_ddot = r0 * Vector3::new(xdd[0], xdd[1], 0.0) + Vector3::new(0.0, 0.0, xdd[2]);
        let (phi, theta, psi) = (x[3], x[4], self.heading + x[5]);
        let th_dot = Vector3::new(xd[3], xd[4], xd[5]);
        let th_ddot = Vector3::new(xdd[3], xdd[4], xdd[5]);
        let r = r_b_n(phi, theta, psi);
        let v = r.transpose() * p_dot;
        let (t_inv, dt_inv_dphi, dt_inv_dtheta) = euler_rate_inverse(phi, theta);
        let w = t_inv * th_dot;
        // d/dt (R^T p_dot) = R^T p_ddot - S(w) R^T p_dot; d/dt (T^-1 Theta_dot).
        let v_dot = r.transpose() * p_ddot - skew(&w) * v;
        let w_dot = t_inv * th_ddot + (dt_inv_dphi * th_dot.x + dt_inv_dtheta * th_dot.y) * th_dot;
        MotionState {
            t,
            eta: Vector6::new(p.x, p.y, p.z, phi, theta, psi),
            nu: Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z),
            nu_dot: Vector6::new(v_dot.x, v_dot.y, v_dot.z, w_dot.x, w_dot.y, w_dot.z),
        }
    }
}

/// T(Theta)^-1 (Fossen 2011, eq. 2.42: omega = T^-1 Theta_dot) and its partial derivatives by
/// phi and theta.
fn euler_rate_inverse(phi: f64, theta: f64) -> (Matrix3<f64>, Matrix3<f64>, Matrix3<f64>) {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let t_inv = Matrix3::new(1.0, 0.0, -st, 0.0, cf, ct * sf, 0.0, -sf, ct * cf);
    let d_phi = Matrix3::new(0.0, 0.0, 0.0, 0.0, -sf, ct * cf, 0.0, -cf, -ct * sf);
    let d_theta = Matrix3::new(0.0, 0.0, -ct, 0.0, 0.0, -st * sf, 0.0, 0.0, -st * cf);
    (t_inv, d_phi, d_theta)
}
