//! The frequency-domain model of a scenario: its linearisation about calm water, evaluated per
//! wave frequency, so that a sea state's e_s and e_c statistics and the chance that the
//! reference leaves the workspace come from spectral moments instead of a simulation.
//!
//! - **Kinematics** (eqs. 35-49 linearised): the uncompensated TCP error e_s^n = L_s xi and the
//!   TCP reference in {t}, delta p_ref^t = L_r xi, for the vessel's small motions xi (surge,
//!   sway in the vessel's mean heading frame, heave, roll, pitch, yaw, as `tac_sea` synthesises
//!   them), by central differences of the exact maps at xi = 0 with the crane in its parked
//!   pose (the first pose of a path).
//! - **Control loop** (eqs. 51, 56-58): per joint, the discrete PID of `tac-control` with its
//!   filtered rate and optional feed-forward on the exact zero-order-hold motor lag, at
//!   z = e^{i omega_e dt}: T = P (C_pi + i omega K_d + F) / (1 + P (C_pi + K_d D)), where
//!   P = (1 - phi) K z^-1 / (1 - phi z^-1), C_pi = K_p + K_i dt / (1 - z^-1), D the filtered
//!   difference, F = (1 + c i omega) / K_DC with feed-forward. The MRU adds its delay and, when
//!   slower than the control rate, the phase-averaged hold over its interval:
//!   M = e^{-i omega tau} (1/m) sum_k e^{-i omega k dt}. All joints share gains and motors, so
//!   the TCP follows its reference through the same G = T M on every axis (the IPK and FPK
//!   Jacobians cancel to first order) and e_c^n = R_t^n (1 - G) L_r xi.
//! - **Statistics:** with the wave spectrum S and cos-2s spreading D, each response's
//!   covariance is Sum_theta D dtheta Int Re(H H^*) S domega over the simulator's band
//!   (0.5 .. 4 omega_p); e_c's norm's p95 by Patnaik's two-moment chi-square with the
//!   Wilson-Hilferty quantile; its most probable maximum in the evaluated duration T from its
//!   principal axis, sqrt(lambda_1 2 ln(nu_1 T) + lambda_2 + lambda_3); the reference leaves the
//!   hull across face k at Rice's up-crossing rate nu_k exp(-m_k^2 / 2 sigma_k^2) (m_k the home
//!   point's distance to the face), so the chance within T is 1 - exp(-T Sum_k ...) and the
//!   time outside about Sum_k Q(m_k / sigma_k) (Poisson crossings, faces as a union bound).
//!
//! What it leaves out: rotation terms of second order (H_s of several metres keeps them below
//! 1 %), saturation itself (the model says when it starts, not what follows), sensor noise,
//! motor speed and command limits (a 100 Hz MRU's steps drive the paper's command slew limit:
//! at H_s 2.5 m the model's e_c RMS is then 36 % short of the simulated, 15.3 against
//! 23.9 mm, so the test of the MRU hold lifts the limit), the crane in the loop and
//! the load (what the screen can say of them: [`crate::Predicted`]).

use nalgebra::{Complex, Matrix3, Matrix3x6, Vector3, Vector6};
use tac_control::JointLoop;
use tac_kinematics::frames::rot_z;
use tac_kinematics::vessel::tac_base_motion;
use tac_kinematics::workspace::table4;
use tac_sea::{C64, Extrapolation, G, RaoNotice, RaoTable};
use tac_sim::{Scenario, ScenarioError, SimError};

/// The linear model of one scenario (its sea ignored: supplied per cell).
#[derive(Debug, Clone)]
pub struct LinearModel {
    table: RaoTable,
    /// What frequencies beyond the table get (`vessel.rao_extrapolation`).
    policy: Extrapolation,
    /// e_s^n = l_s xi.
    l_s: Matrix3x6<f64>,
    /// delta p_ref^t = l_r xi.
    l_r: Matrix3x6<f64>,
    /// R_t^n in calm water.
    r_t_n: Matrix3<f64>,
    /// Hull faces: unit outward normal in {t} and the home point's distance to the face, m.
    faces: Vec<(Vector3<f64>, f64)>,
    /// The joint loop as tac-control runs it.
    pid: JointLoop,
    /// MRU delay, s, and sample interval in ticks.
    delay: f64,
    every: u32,
    speed: f64,
    /// Variance of the TCP's response to the MRU hold's sawtooth per unit variance of the
    /// reference's rate, s^2 (0 with an MRU sample every tick).
    hold_residual: f64,
    /// cos-2s exponent, if short-crested, and direction bins.
    spreading: Option<(tac_sea::CosTwoS, usize)>,
    /// Evaluated duration (duration - settle), s.
    duration: f64,
}

/// Covariances (m^2) of a response's three components and of their time derivatives
/// (m^2/s^2), upper triangles xx, xy, xz, yy, yz, zz.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Moments {
    /// Zeroth moments: the covariance.
    m0: [f64; 6],
    /// Second moments: the covariance of the rate.
    m2: [f64; 6],
}

impl Moments {
    /// Adds `w` times `other`.
    fn accumulate(&mut self, w: f64, other: &Moments) {
        for (a, b) in self.m0.iter_mut().zip(&other.m0) {
            *a += w * b;
        }
        for (a, b) in self.m2.iter_mut().zip(&other.m2) {
            *a += w * b;
        }
    }
}

/// One sea state's linear prediction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prediction {
    /// e_s^n: RMS of the norm, m.
    pub e_s_rms: f64,
    /// e_c^n: RMS of the norm, m.
    pub e_c_rms: f64,
    /// 95th percentile of |e_c|, m.
    pub e_c_p95: f64,
    /// Most probable maximum of |e_c| in the evaluated duration, m.
    pub e_c_max: f64,
    /// Chance that the reference leaves the workspace in the evaluated duration.
    pub exit_probability: f64,
    /// Expected fraction of time the reference is outside the workspace.
    pub saturated_fraction: f64,
    /// Most probable smallest distance of the reference inside the hull in the evaluated
    /// duration, m: the level a whose expected crossings over all faces,
    /// Sum_k nu_k T exp(-(m_k - a)^2 / 2 sigma_k^2), is one (negative: outside).
    pub min_margin: f64,
}

/// Per frequency and one relative heading: the spreading-weighted Re(H H^*) of e_s^n, e_c^n
/// and delta p_ref^t (m0 weights) and omega_e^2 times them (m2 weights), on a frequency grid.
#[derive(Debug, Clone)]
pub struct Transfer {
    omega: Vec<f64>,
    /// Trapezoid weights of the grid, rad/s.
    d_omega: Vec<f64>,
    w: Vec<[Moments; 3]>,
}

fn sym(a: &Vector3<C64>) -> [f64; 6] {
    let c = |i: usize, j: usize| (a[i] * a[j].conj()).re;
    [c(0, 0), c(0, 1), c(0, 2), c(1, 1), c(1, 2), c(2, 2)]
}

fn full(s: &[f64; 6]) -> Matrix3<f64> {
    Matrix3::new(s[0], s[1], s[2], s[1], s[3], s[4], s[2], s[4], s[5])
}

/// Standard normal upper tail Q(x).
fn q_tail(x: f64) -> f64 {
    0.5 * libm::erfc(x / core::f64::consts::SQRT_2)
}

impl LinearModel {
    /// The model of `sc` (validated; a recorded-motion scenario has no sea to linearise).
    pub fn new(sc: &Scenario) -> Result<Self, SimError> {
        sc.validate()?;
        if sc.vessel.motion_file.is_some() {
            return Err(SimError::Scenario(tac_sim::ScenarioError::new(
                "vessel.motion_file",
                "a recorded motion has no spectrum: the frequency-domain screen needs waves",
            )));
        }
        let table = tac_sim::rao_table(sc)?;
        let prepared = sc.controller()?;
        let cfg = prepared.config();
        let home_t = cfg.home(table4::X_D).map_err(SimError::from)?;
        let beta = Vector3::from(sc.crane.beta_deg.map(f64::to_radians));
        let t_t_b = cfg
            .crane
            .forward(&beta)
            .map_err(SimError::crane("crane pose"))?;
        let psi0 = sc.vessel.heading_deg.to_radians();
        // The exact maps of xi (eq. 49 with the vessel motion of tac_sea::VesselMotion: surge
        // and sway in the mean heading's frame, the yaw about the mean heading).
        let pose = |xi: &Vector6<f64>| {
            let xy = rot_z(psi0) * Vector3::new(xi[0], xi[1], 0.0);
            let eta = Vector6::new(xy.x, xy.y, xi[2], xi[3], xi[4], psi0 + xi[5]);
            let zero = Vector3::zeros();
            let base = tac_base_motion(&eta, &Vector6::zeros(), &t_t_b, &zero, &zero);
            (base.r_t_n, base.o_t_n)
        };
        let (r0, o0) = pose(&Vector6::zeros());
        let p_d = o0 + r0 * home_t;
        let e_s = |xi: &Vector6<f64>| {
            let (r, o) = pose(xi);
            p_d - (o + r * home_t)
        };
        let p_ref = |xi: &Vector6<f64>| {
            let (r, o) = pose(xi);
            r.transpose() * (p_d - o)
        };
        let h = 1e-6;
        let mut l_s = Matrix3x6::zeros();
        let mut l_r = Matrix3x6::zeros();
        for k in 0..6 {
            let mut d = Vector6::zeros();
            d[k] = h;
            l_s.set_column(k, &((e_s(&d) - e_s(&-d)) / (2.0 * h)));
            l_r.set_column(k, &((p_ref(&d) - p_ref(&-d)) / (2.0 * h)));
        }
        let planes = cfg.hull.planes();
        let faces = (0..planes.len())
            .filter_map(|k| planes.get(k))
            .map(|(n, d)| (n, d - n.dot(&home_t)))
            .collect();
        let pid = prepared.joint_loop();
        let dt = pid.dt;
        let every = u32::try_from(sc.mru_every()).unwrap_or(u32::MAX);
        let spreading = sc
            .sea
            .build()
            .map_err(ScenarioError::from)?
            .0
            .spreading
            .map(|s| (s, sc.sea.directions));
        let mut model = Self {
            table,
            policy: sc.vessel.rao_extrapolation,
            l_s,
            l_r,
            r_t_n: r0,
            faces,
            pid,
            delay: (sc.sensors.delay / dt).round() * dt,
            every,
            speed: sc.vessel.speed,
            hold_residual: 0.0,
            spreading,
            duration: sc.duration - sc.settle,
        };
        model.hold_residual = model.hold_residual();
        Ok(model)
    }

    /// The MRU hold beyond its mean delay: over an interval of m ticks the held reference
    /// lags the true one by (k - (m-1)/2) dt x its rate at tick k, a sawtooth at the harmonics
    /// omega_n = 2 pi n / (m dt) of the sample rate with DFT coefficients c_n. The wave motion
    /// being slow beside them, the TCP's share is dt^2 Sum_n |c_n|^2 |T_p(omega_n)|^2 times the
    /// rate's variance, T_p the loop's response to a reference that moves without a rate
    /// reference (the held rate does not follow the sawtooth).
    fn hold_residual(&self) -> f64 {
        let m = self.every.max(1) as usize;
        let dt = self.pid.dt;
        let pi = core::f64::consts::PI;
        // c_n = (1/m) Sum_k (k - (m-1)/2) w^k with w = e^{-2 pi i n / m}: since Sum_k w^k = 0
        // and Sum_k k w^k = m / (w - 1), c_n = 1 / (w - 1) and |c_n|^2 = 1 / (4 sin^2(pi n / m)).
        (1..m)
            .map(|n| {
                let c2 = 0.25 / (pi * n as f64 / m as f64).sin().powi(2);
                let omega = 2.0 * pi * n as f64 / (m as f64 * dt);
                c2 * self.loop_response(omega, false).norm_sqr()
            })
            .sum::<f64>()
            * dt
            * dt
    }

    /// The joint loop's T(omega): with its rate reference (`with_rate`: the reference's own
    /// derivative i omega r goes to the D term and the feed-forward) or without.
    fn loop_response(&self, omega_e: f64, with_rate: bool) -> C64 {
        let p = &self.pid;
        let i = Complex::i();
        let z_inv = (-i * omega_e * p.dt).exp();
        let one = C64::new(1.0, 0.0);
        let phi = p.motor_pole;
        let plant = z_inv * ((1.0 - phi) * p.k_dc) / (one - z_inv * phi);
        let c_pi = p.kp + p.ki * p.dt / (one - z_inv);
        let d = (one - z_inv) * (p.rate_alpha / p.dt) / (one - z_inv * (1.0 - p.rate_alpha));
        let rate = if with_rate {
            i * omega_e
        } else {
            C64::new(0.0, 0.0)
        };
        let ff = p
            .feedforward
            .map_or(C64::new(0.0, 0.0), |(c, k)| (one + rate * c) * k);
        plant * (c_pi + rate * p.kd + ff) / (one + plant * (c_pi + d * p.kd))
    }

    /// The reference-to-TCP transfer G(omega_e) = T M of the joint loop and the MRU.
    pub fn tracking(&self, omega_e: f64) -> C64 {
        let (p, i) = (&self.pid, Complex::i());
        let t = self.loop_response(omega_e, true);
        let m = f64::from(self.every.max(1));
        let hold = (0..self.every.max(1))
            .map(|k| (-i * omega_e * p.dt * f64::from(k)).exp())
            .sum::<C64>()
            / m;
        t * hold * (-i * omega_e * self.delay).exp()
    }

    /// The relative directions of the spreading (rad) and their weights (summing to 1): one
    /// of weight 1 when long-crested.
    fn directions(&self) -> Vec<(f64, f64)> {
        match self.spreading {
            None => vec![(0.0, 1.0)],
            Some((s, n)) => {
                let dth = 2.0 * core::f64::consts::PI / n as f64;
                let raw: Vec<(f64, f64)> = (0..n)
                    .map(|j| {
                        let rel = -core::f64::consts::PI + (j as f64 + 0.5) * dth;
                        (rel, s.density(rel) * dth)
                    })
                    .collect();
                let total: f64 = raw.iter().map(|d| d.1).sum();
                raw.into_iter().map(|(r, w)| (r, w / total)).collect()
            }
        }
    }

    /// Where the queries of [`LinearModel::transfer`] at relative `heading` (rad) on `omega`
    /// go beyond the RAO table, each frequency weighted by `weight` (the wave variance there);
    /// under `refuse` a notice is the error.
    pub fn rao_coverage(
        &self,
        heading: f64,
        omega: &[f64],
        weight: &[f64],
    ) -> Result<Option<RaoNotice>, RaoNotice> {
        let mut coverage = self.table.coverage(self.policy);
        let dirs = self.directions();
        for (&om, &w) in omega.iter().zip(weight) {
            for &(rel, dw) in &dirs {
                coverage.query(om, heading + rel, w * dw);
            }
        }
        coverage.finish()
    }

    /// The weights of one relative wave heading (rad; pi is head seas) on `omega` (rad/s,
    /// increasing).
    pub fn transfer(&self, heading: f64, omega: &[f64]) -> Transfer {
        let dirs = self.directions();
        let w = omega
            .iter()
            .map(|&om| {
                let mut acc = [Moments::default(); 3];
                for &(rel, weight) in &dirs {
                    let beta = heading + rel;
                    let omega_e = om - om * om / G * self.speed * beta.cos();
                    let rao = Vector6::from(self.table.interpolate_with(om, beta, self.policy));
                    let lift = |l: &Matrix3x6<f64>| -> Vector3<C64> {
                        Vector3::from_fn(|r, _| (0..6).map(|k| rao[k] * l[(r, k)]).sum())
                    };
                    let (es, r) = (lift(&self.l_s), lift(&self.l_r));
                    let ec = self.r_t_n.map(|x| C64::new(x, 0.0))
                        * (r * (C64::new(1.0, 0.0) - self.tracking(omega_e)));
                    for (a, v) in acc.iter_mut().zip([es, ec, r]) {
                        let m0 = sym(&v);
                        let m2 = m0.map(|x| x * omega_e * omega_e);
                        a.accumulate(weight, &Moments { m0, m2 });
                    }
                }
                acc
            })
            .collect();
        let n = omega.len();
        let d_omega = (0..n)
            .map(|k| {
                let lo = omega[k.saturating_sub(1)];
                let hi = omega[(k + 1).min(n - 1)];
                0.5 * (hi - lo)
            })
            .collect();
        Transfer {
            omega: omega.to_vec(),
            d_omega,
            w,
        }
    }

    /// The prediction for the spectrum `density` (m^2 s/rad, a function of omega) over the
    /// simulator's band of it (`Spectrum::band(0.5, 4.0)`: 0.5 .. 4 omega_p for one peak),
    /// through `transfer`.
    pub fn predict(
        &self,
        transfer: &Transfer,
        band: (f64, f64),
        density: impl Fn(f64) -> f64,
    ) -> Prediction {
        let (lo, hi) = band;
        let mut m = [Moments::default(); 3];
        for ((&om, &dw), w) in transfer
            .omega
            .iter()
            .zip(&transfer.d_omega)
            .zip(&transfer.w)
        {
            if om < lo || om > hi {
                continue;
            }
            let s = density(om) * dw;
            for (acc, wk) in m.iter_mut().zip(w) {
                acc.accumulate(s, wk);
            }
        }
        self.statistics(m)
    }

    /// The figures of [`Prediction`] from the moments of e_s, e_c and delta p_ref.
    fn statistics(&self, mut m: [Moments; 3]) -> Prediction {
        let trace = |s: &[f64; 6]| (s[0] + s[3] + s[5]).max(0.0);
        let t = self.duration.max(0.0);
        let hold = self.r_t_n * full(&m[2].m2) * self.r_t_n.transpose() * self.hold_residual;
        for (k, (r, c)) in [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)]
            .iter()
            .enumerate()
        {
            m[1].m0[k] += hold[(*r, *c)];
        }
        let (e_c_p95, e_c_max) = error_extremes(&m[1], t);
        let (outside, min_margin, exits) = self.workspace_figures(&m[2], t);
        Prediction {
            e_s_rms: trace(&m[0].m0).sqrt(),
            e_c_rms: trace(&m[1].m0).sqrt(),
            e_c_p95,
            e_c_max,
            exit_probability: 1.0 - (-exits).exp(),
            saturated_fraction: outside.min(1.0),
            min_margin,
        }
    }

    /// The reference's excursions towards the hull's faces over the duration `t` (from the
    /// moments of delta p_ref): the expected fraction of time outside, the most probable
    /// smallest margin and the expected number of exits (Rice's up-crossings per face).
    fn workspace_figures(&self, m: &Moments, t: f64) -> (f64, f64, f64) {
        let (r0, r2) = (full(&m.m0), full(&m.m2));
        // Per face: (margin, sigma, zero up-crossing rate) of the reference's projection.
        let faces: Vec<(f64, f64, f64)> = self
            .faces
            .iter()
            .map(|(n, margin)| {
                let var = (n.transpose() * r0 * n)[(0, 0)].max(0.0);
                let var_rate = (n.transpose() * r2 * n)[(0, 0)].max(0.0);
                let nu = if var > 0.0 {
                    (var_rate / var).sqrt() / (2.0 * core::f64::consts::PI)
                } else {
                    0.0
                };
                (*margin, var.sqrt(), nu)
            })
            .collect();
        // Expected crossings, within T, of the level at distance `a` inside every face.
        let crossings = |a: f64| -> f64 {
            faces
                .iter()
                .filter(|f| f.1 > 0.0)
                .map(|&(m, sigma, nu)| {
                    let z = (m - a) / sigma;
                    nu * t * (-0.5 * z * z).exp()
                })
                .sum()
        };
        let outside: f64 = faces
            .iter()
            .filter(|f| f.1 > 0.0)
            .map(|&(m, sigma, _)| q_tail(m / sigma))
            .sum();
        // The most probable smallest margin: the level crossed once on average in T (between
        // the closest face, crossed for sure, and far outside), by bisection to 12 sigma / 2^32.
        let closest = faces.iter().map(|f| f.0).fold(f64::INFINITY, f64::min);
        let spread = faces.iter().map(|f| f.1).fold(0.0, f64::max);
        let min_margin = if crossings(closest) <= 1.0 {
            closest
        } else {
            let (mut lo, mut hi) = (closest - 12.0 * spread, closest);
            for _ in 0..32 {
                let mid = 0.5 * (lo + hi);
                if crossings(mid) > 1.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            0.5 * (lo + hi)
        };
        let exits = crossings(0.0);
        (outside, min_margin, exits)
    }
}

/// The p95 and the expected maximum over the duration `t` of |e_c| from its moments: Patnaik's
/// chi-squared fit of |e|^2 for the p95, Rice's up-crossings of the principal axis for the
/// maximum.
fn error_extremes(m: &Moments, t: f64) -> (f64, f64) {
    let (c0, c2) = (full(&m.m0), full(&m.m2));
    let eig = c0.symmetric_eigen();
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let lam: Vec<f64> = order.iter().map(|&k| eig.eigenvalues[k].max(0.0)).collect();
    let (sum, sum_sq) = (
        lam.iter().sum::<f64>(),
        lam.iter().map(|l| l * l).sum::<f64>(),
    );
    // Patnaik: |e|^2 ~ c chi^2_nu with c = sum l^2 / sum l, nu = (sum l)^2 / sum l^2.
    let e_c_p95 = if sum > 0.0 {
        let (c, nu) = (sum_sq / sum, sum * sum / sum_sq);
        let a = 2.0 / (9.0 * nu);
        let q = nu * (1.0 - a + 1.644_853_626_951_472_2 * a.sqrt()).powi(3);
        (c * q.max(0.0)).sqrt()
    } else {
        0.0
    };
    let u = eig.eigenvectors.column(order[0]).into_owned();
    let (l1, l1_rate) = (lam[0], (u.transpose() * c2 * u)[(0, 0)].max(0.0));
    let crossings = if l1 > 0.0 {
        t * (l1_rate / l1).sqrt() / (2.0 * core::f64::consts::PI)
    } else {
        0.0
    };
    let e_c_max = (l1 * 2.0 * crossings.max(1.0).ln() + lam[1] + lam[2]).sqrt();
    (e_c_p95, e_c_max)
}

/// A log-spaced frequency grid from `lo` to `hi` rad/s with relative spacing `step`.
pub fn log_grid(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let n = ((hi / lo).ln() / (1.0 + step).ln()).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| lo * (hi / lo).powf(k as f64 / n as f64))
        .collect()
}
