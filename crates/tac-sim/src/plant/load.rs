//! The suspended load: a point mass on a wire hanging from the TCP (paper section 11's
//! "the model must be upgraded to include the suspended load").
//!
//! Exact nonlinear spherical pendulum with a moving suspension point and a wire length L(t)
//! paid out by a winch, in {n} (NED, z down). With r = x - p the wire vector from the TCP p to
//! the load x, the inextensible wire is the constraint |r| = L, held by the tension T along
//! -r / L:
//!
//!   m x_ddot = m g e_z - T r / L + F_wind,
//!   T = m (r . (g e_z + F_wind / m - p_ddot) + |r_dot|^2 - L L_ddot - L_dot^2) / L,
//!
//! the tension that keeps d^2/dt^2 (|r|^2 - L^2) = 0 (a slack wire, T < 0, is not modelled:
//! the load is lifted, so the wire stays taut). With `elastic`, the wire is instead a spring
//! along r of axial stiffness E A / L and damping (T = k (|r| - L) + c d|r|/dt, only in
//! tension). Integrated by classical Runge-Kutta (order 4) over fixed substeps, the suspension
//! point moving with constant acceleration over each control tick; an inextensible wire is
//! projected back onto |r| = L after each substep (drift of order h^4 only).

use nalgebra::Vector3;

/// Gravity, m/s^2 (the same as the sea's).
const G: f64 = tac_sea::G;

/// The wire's material when it stretches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elastic {
    /// Axial stiffness E A, N.
    pub ea: f64,
    /// Damping ratio of the axial mode.
    pub zeta: f64,
}

/// What drives the load over one tick: the suspension point, the wire, the wind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// Suspension point at the start of the tick, m in {n}.
    pub p: Vector3<f64>,
    /// Its velocity at the start, m/s.
    pub v: Vector3<f64>,
    /// Its acceleration over the tick, m/s^2.
    pub a: Vector3<f64>,
    /// Wire length at the start, m; its rate and (constant) acceleration over the tick.
    pub length: (f64, f64, f64),
    /// Wind force on the load, N in {n} (constant over the tick).
    pub wind: Vector3<f64>,
}

impl Drive {
    fn at(&self, s: f64) -> (Vector3<f64>, Vector3<f64>, f64, f64) {
        let (l, ld, ldd) = self.length;
        (
            self.p + self.v * s + self.a * (0.5 * s * s),
            self.v + self.a * s,
            l + ld * s + 0.5 * ldd * s * s,
            ld + ldd * s,
        )
    }
}

/// The load's state: position and velocity in {n}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pendulum {
    /// Load position, m in {n}.
    pub x: Vector3<f64>,
    /// Load velocity, m/s in {n}.
    pub v: Vector3<f64>,
    /// Mass, kg.
    pub mass: f64,
    /// The wire's stretch model; `None`: inextensible.
    pub elastic: Option<Elastic>,
}

impl Pendulum {
    /// A load hanging at rest from `p` (m, {n}) on `length` (m), swung out by `sway` (rad)
    /// towards north and east (the wire turned from the vertical by these angles), at rest.
    pub fn hanging(p: Vector3<f64>, length: f64, sway: [f64; 2], mass: f64) -> Self {
        let dir = Vector3::new(sway[0].tan(), sway[1].tan(), 1.0).normalize();
        Self {
            x: p + dir * length,
            v: Vector3::zeros(),
            mass,
            elastic: None,
        }
    }

    /// The wire tension, N, for the load at (x, v) with the suspension at (p, pv, pa) and the
    /// wire at (l, ld, ldd).
    fn tension(
        &self,
        x: &Vector3<f64>,
        v: &Vector3<f64>,
        d: &Drive,
        s: f64,
    ) -> (Vector3<f64>, f64) {
        let (p, pv, l, ld) = d.at(s);
        let ldd = d.length.2;
        let r = x - p;
        let r_dot = v - pv;
        let n = r.norm();
        if n <= 0.0 {
            return (Vector3::zeros(), 0.0);
        }
        let t = match self.elastic {
            Some(e) => {
                let k = e.ea / l.max(1e-3);
                let c = 2.0 * e.zeta * (k * self.mass).sqrt();
                let stretch = n - l;
                let rate = r.dot(&r_dot) / n - ld;
                (k * stretch + c * rate).max(0.0)
            }
            None => {
                let gz = Vector3::new(0.0, 0.0, G);
                self.mass
                    * (r.dot(&(gz + d.wind / self.mass - d.a)) + r_dot.norm_squared()
                        - l * ldd
                        - ld * ld)
                    / l
            }
        };
        (r / n, t)
    }

    fn accel(&self, x: &Vector3<f64>, v: &Vector3<f64>, d: &Drive, s: f64) -> Vector3<f64> {
        let (u, t) = self.tension(x, v, d, s);
        Vector3::new(0.0, 0.0, G) + (d.wind - u * t) / self.mass
    }

    /// Advances `dt` seconds in `substeps` RK4 steps under `drive`.
    pub fn step(&mut self, drive: &Drive, dt: f64, substeps: u32) {
        let n = substeps.max(1);
        let h = dt / f64::from(n);
        for i in 0..n {
            let s = f64::from(i) * h;
            let (x, v) = (self.x, self.v);
            let k1 = (v, self.accel(&x, &v, drive, s));
            let (x2, v2) = (x + k1.0 * (h / 2.0), v + k1.1 * (h / 2.0));
            let k2 = (v2, self.accel(&x2, &v2, drive, s + h / 2.0));
            let (x3, v3) = (x + k2.0 * (h / 2.0), v + k2.1 * (h / 2.0));
            let k3 = (v3, self.accel(&x3, &v3, drive, s + h / 2.0));
            let (x4, v4) = (x + k3.0 * h, v + k3.1 * h);
            let k4 = (v4, self.accel(&x4, &v4, drive, s + h));
            self.x = x + (k1.0 + (k2.0 + k3.0) * 2.0 + k4.0) * (h / 6.0);
            self.v = v + (k1.1 + (k2.1 + k3.1) * 2.0 + k4.1) * (h / 6.0);
            if self.elastic.is_none() {
                self.project(drive, s + h);
            }
        }
    }

    /// Back onto the constraint: |r| = L, and the radial velocity the winch's.
    fn project(&mut self, d: &Drive, s: f64) {
        let (p, pv, l, ld) = d.at(s);
        let r = self.x - p;
        let n = r.norm();
        if n > 0.0 {
            let u = r / n;
            self.x = p + u * l;
            let rel = self.v - pv;
            self.v = pv + rel - u * (rel.dot(&u) - ld);
        }
    }

    /// The wire's angle from the vertical, rad.
    pub fn sway(&self, p: &Vector3<f64>) -> f64 {
        let r = self.x - p;
        (r.x.hypot(r.y)).atan2(r.z)
    }

    /// Kinetic plus potential energy (z down: -m g z), J.
    pub fn energy(&self) -> f64 {
        0.5 * self.mass * self.v.norm_squared() - self.mass * G * self.x.z
    }
}

/// The winch paying out wire towards a target length within its rate and acceleration limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Winch {
    /// Wire length, m.
    pub length: f64,
    /// Its rate, m/s.
    pub rate: f64,
    /// Largest payout rate, m/s.
    pub rate_max: f64,
    /// Largest payout acceleration, m/s^2.
    pub accel_max: f64,
}

impl Winch {
    /// The acceleration this tick towards `target` (m): full acceleration, then braking to stop
    /// there, within the rate limit; returns (length, rate, acceleration) at the tick's start.
    pub fn plan(&self, target: f64, dt: f64) -> (f64, f64, f64) {
        let to_go = target - self.length;
        let brake = (2.0 * self.accel_max * to_go.abs())
            .sqrt()
            .min(self.rate_max);
        let want = brake.copysign(to_go);
        let a = ((want - self.rate) / dt).clamp(-self.accel_max, self.accel_max);
        (self.length, self.rate, a)
    }

    /// Applies a planned acceleration over `dt`.
    pub fn advance(&mut self, accel: f64, dt: f64) {
        self.length += self.rate * dt + 0.5 * accel * dt * dt;
        self.rate += accel * dt;
    }
}

/// Air density for the wind drag, kg/m^3.
const RHO_AIR: f64 = 1.225;

/// The load in a run: the pendulum, the winch, and the suspension point's last positions
/// (its velocity and acceleration over a tick are their differences).
#[derive(Debug, Clone)]
pub struct LoadRig {
    /// The load.
    pub pendulum: Pendulum,
    /// The winch.
    pub winch: Winch,
    target_length: f64,
    /// Suspension point at the last two ticks, m in {n}.
    history: Option<(Vector3<f64>, Option<Vector3<f64>>)>,
    /// Wind velocity, m/s in {n}, and the drag area C_d A, m^2.
    wind: (Vector3<f64>, f64),
}

impl LoadRig {
    /// The scenario's load hanging from `p` (m, {n}) at t = 0.
    pub fn new(load: &crate::scenario::Load, p: Vector3<f64>) -> Self {
        let sway = load.initial_sway_deg.map(f64::to_radians);
        let mut pendulum = Pendulum::hanging(p, load.length_m, sway, load.mass_kg);
        pendulum.elastic = load.elastic.then_some(Elastic {
            ea: load.wire_ea_n,
            zeta: load.wire_damping,
        });
        let to = load.wind_to_deg.to_radians();
        Self {
            pendulum,
            winch: Winch {
                length: load.length_m,
                rate: 0.0,
                rate_max: load.winch_rate_m_s,
                accel_max: load.winch_accel_m_s2,
            },
            target_length: load.target_length_m.unwrap_or(load.length_m),
            history: None,
            wind: (
                Vector3::new(to.cos(), to.sin(), 0.0) * load.wind_speed_m_s,
                load.drag_area_m2,
            ),
        }
    }

    /// Advances from the last tick to this one, the suspension point now at `p` (m, {n}),
    /// `dt` s later; `substeps` RK4 steps.
    pub fn advance(&mut self, p: Vector3<f64>, dt: f64, substeps: u32) {
        let Some((last, before)) = self.history else {
            self.history = Some((p, None));
            return;
        };
        // Constant acceleration through the last three positions (zero at the first tick).
        let a = before.map_or(Vector3::zeros(), |b| (p - last * 2.0 + b) / (dt * dt));
        let v0 = (p - last) / dt - a * (0.5 * dt);
        let (l, ld, ldd) = self.winch.plan(self.target_length, dt);
        let (w, cda) = self.wind;
        let rel = w - self.pendulum.v;
        let drive = Drive {
            p: last,
            v: v0,
            a,
            length: (l, ld, ldd),
            wind: rel * (0.5 * RHO_AIR * cda * rel.norm()),
        };
        self.pendulum.step(&drive, dt, substeps);
        self.winch.advance(ldd, dt);
        self.history = Some((p, Some(last)));
    }
}
