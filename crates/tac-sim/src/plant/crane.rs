//! The crane's motion: its hydraulic joints (slew, luff, jib) as velocity servos with rate and
//! acceleration limits, driven by the crane loop's joint-rate commands, and its prescribed path.

use nalgebra::Vector3;
use tac_control::smoothstep;

/// The crane's three hydraulic joints (slew, luff, jib): per joint a first-order velocity
/// servo, beta_ddot = (beta_dot_cmd - beta_dot) / T_s, clipped to the acceleration limit, the
/// rate clipped to the rate limit (valves and pumps at their maximum), integrated over
/// substeps (trapezoidal in the angle).
#[derive(Debug, Clone)]
pub struct CraneServo {
    beta: [f64; 3],
    beta_dot: [f64; 3],
    /// Largest |beta_ddot| of the last step per joint, rad/s^2.
    accel: [f64; 3],
    servo_time: f64,
    rate_max: [f64; 3],
    accel_max: [f64; 3],
    h: f64,
    substeps: u32,
}

impl CraneServo {
    /// Joints at rest at `beta` (rad); limits in rad/s and rad/s^2; `dt` the control period in
    /// `substeps`.
    pub fn new(
        beta: [f64; 3],
        servo_time: f64,
        rate_max: [f64; 3],
        accel_max: [f64; 3],
        dt: f64,
        substeps: u32,
    ) -> Self {
        let substeps = substeps.max(1);
        Self {
            beta,
            beta_dot: [0.0; 3],
            accel: [0.0; 3],
            servo_time,
            rate_max,
            accel_max,
            h: dt / f64::from(substeps),
            substeps,
        }
    }

    /// Joint angles, rad.
    pub fn beta(&self) -> [f64; 3] {
        self.beta
    }

    /// Joint rates, rad/s.
    pub fn beta_dot(&self) -> [f64; 3] {
        self.beta_dot
    }

    /// Largest |acceleration| per joint during the last step, rad/s^2.
    pub fn accel(&self) -> [f64; 3] {
        self.accel
    }

    /// Advances one control period with the rate command `cmd` (rad/s) held.
    pub fn step(&mut self, cmd: &[f64; 3]) {
        self.accel = [0.0; 3];
        let tau = self.servo_time.max(self.h);
        for _ in 0..self.substeps {
            for (k, &c) in cmd.iter().enumerate() {
                let v = self.beta_dot[k];
                let a = ((c - v) / tau).clamp(-self.accel_max[k], self.accel_max[k]);
                let next = (v + a * self.h).clamp(-self.rate_max[k], self.rate_max[k]);
                self.accel[k] = self.accel[k].max(((next - v) / self.h).abs());
                self.beta[k] += 0.5 * (v + next) * self.h;
                self.beta_dot[k] = next;
            }
        }
    }
}

/// The crane's prescribed motion in radians: the parked pose, then the path's points blended
/// by the controller's quintic smoothstep (converted from the scenario's degrees once).
#[derive(Debug, Clone, PartialEq)]
pub struct CranePath {
    parked: Vector3<f64>,
    points: Vec<(f64, Vector3<f64>)>,
}

impl CranePath {
    /// From the scenario's `[crane]` (`beta_deg` and `path`, degrees).
    pub fn new(crane: &crate::scenario::Crane) -> Self {
        let rad = |b: [f64; 3]| Vector3::from(b.map(f64::to_radians));
        Self {
            parked: rad(crane.beta_deg),
            points: crane.path.iter().map(|p| (p.t, rad(p.beta_deg))).collect(),
        }
    }

    /// Whether the crane stays parked.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// beta(t) and beta_dot(t), rad and rad/s.
    pub fn at(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let mut prev = (0.0, self.parked);
        for &next in &self.points {
            if t < next.0 {
                let span = next.0 - prev.0;
                if span <= 0.0 {
                    return (next.1, Vector3::zeros());
                }
                let (s, ds) = smoothstep((t - prev.0) / span);
                let d = next.1 - prev.1;
                return (prev.1 + d * s, d * (ds / span));
            }
            prev = next;
        }
        (prev.1, Vector3::zeros())
    }
}
