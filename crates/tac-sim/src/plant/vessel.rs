//! The vessel's true motion at any control tick: wave synthesis at a coarse rate with cubic
//! Hermite interpolation in between, or a recorded time series.

use nalgebra::{Vector3, Vector6};
use tac_kinematics::frames::{euler_rate_matrix, r_b_n, skew};
use tac_sea::{MotionState, RaoNotice, RecordedMotion, VesselMotion};

/// eta (in {n}) and nu (in {b}) at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// eta = [x y z phi theta psi], m and rad.
    pub eta: Vector6<f64>,
    /// nu = [u v w p q r], m/s and rad/s.
    pub nu: Vector6<f64>,
}

/// A sample with the derivatives the interpolation needs.
#[derive(Debug, Clone, Copy)]
struct Knot {
    t: f64,
    eta: Vector6<f64>,
    eta_dot: Vector6<f64>,
    nu: Vector6<f64>,
    nu_dot: Vector6<f64>,
}

/// Converts a synthesised state to the seakeeping frame (the mean path U t [cos psi0, sin psi0]
/// removed from the position, and the mean velocity from the linear velocity) and adds
/// eta_dot (Fossen: p_dot = R v, Theta_dot = T(Theta) omega).
fn knot(s: &MotionState, mean_velocity_n: &Vector3<f64>) -> Knot {
    let r = r_b_n(s.eta[3], s.eta[4], s.eta[5]);
    let w = Vector3::new(s.nu[3], s.nu[4], s.nu[5]);
    let mean_b = r.transpose() * mean_velocity_n;
    let v = Vector3::new(s.nu[0], s.nu[1], s.nu[2]) - mean_b;
    // d/dt (R^T m) = -S(w) R^T m, so the relative acceleration gains + S(w) R^T m.
    let v_dot = Vector3::new(s.nu_dot[0], s.nu_dot[1], s.nu_dot[2]) + skew(&w) * mean_b;
    let p = Vector3::new(s.eta[0], s.eta[1], s.eta[2]) - mean_velocity_n * s.t;
    let p_dot = r * v;
    // |theta| < pi/2 always holds for wave-frequency motion; keep rates otherwise.
    let th_dot = euler_rate_matrix(s.eta[3], s.eta[4]).map_or(w, |t| t * w);
    Knot {
        t: s.t,
        eta: Vector6::new(p.x, p.y, p.z, s.eta[3], s.eta[4], s.eta[5]),
        eta_dot: Vector6::new(p_dot.x, p_dot.y, p_dot.z, th_dot.x, th_dot.y, th_dot.z),
        nu: Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z),
        nu_dot: Vector6::new(
            v_dot.x,
            v_dot.y,
            v_dot.z,
            s.nu_dot[3],
            s.nu_dot[4],
            s.nu_dot[5],
        ),
    }
}

/// Cubic Hermite between (y0, d0) at 0 and (y1, d1) at h, evaluated at s = tau / h.
fn hermite(
    y0: &Vector6<f64>,
    d0: &Vector6<f64>,
    y1: &Vector6<f64>,
    d1: &Vector6<f64>,
    s: f64,
    h: f64,
) -> Vector6<f64> {
    let s2 = s * s;
    let s3 = s2 * s;
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    y0 * h00 + d0 * (h10 * h) + y1 * h01 + d1 * (h11 * h)
}

/// Wave synthesis stepped at the knot rate, with the two knots around the current time.
#[derive(Debug, Clone)]
pub struct Synthesised {
    motion: VesselMotion,
    mean_velocity_n: Vector3<f64>,
    k0: Knot,
    k1: Knot,
}

/// Where the motion comes from.
#[derive(Debug, Clone)]
pub enum MotionSource {
    /// Wave synthesis, interpolated between knots.
    Synthesised(Box<Synthesised>),
    /// A recorded series (linear interpolation inside; the run must lie inside its span).
    Recorded(Box<RecordedMotion>),
}

impl MotionSource {
    /// Where the synthesised components went beyond the RAO table's data.
    pub fn rao_notice(&self) -> Option<&RaoNotice> {
        match self {
            Self::Synthesised(s) => s.motion.notice(),
            Self::Recorded(_) => None,
        }
    }

    /// A synthesised source: `motion` must be at t = 0; its step is the knot spacing. The
    /// vessel's mean path runs at `speed` (m/s) along `heading` (rad, {n}).
    pub fn synthesised(mut motion: VesselMotion, heading: f64, speed: f64) -> Self {
        let mean_velocity_n = Vector3::new(heading.cos(), heading.sin(), 0.0) * speed;
        let k0 = knot(&motion.state(), &mean_velocity_n);
        motion.step();
        let k1 = knot(&motion.state(), &mean_velocity_n);
        Self::Synthesised(Box::new(Synthesised {
            motion,
            mean_velocity_n,
            k0,
            k1,
        }))
    }

    /// The pose at time `t` (s); times must not decrease between calls for a synthesised
    /// source. `None` outside a recorded series.
    pub fn at(&mut self, t: f64) -> Option<Pose> {
        match self {
            Self::Synthesised(s) => {
                while t > s.k1.t {
                    s.motion.step();
                    s.k0 = s.k1;
                    s.k1 = knot(&s.motion.state(), &s.mean_velocity_n);
                }
                let (a, b) = (&s.k0, &s.k1);
                let h = b.t - a.t;
                let tau = ((t - a.t) / h).clamp(0.0, 1.0);
                Some(Pose {
                    eta: hermite(&a.eta, &a.eta_dot, &b.eta, &b.eta_dot, tau, h),
                    nu: hermite(&a.nu, &a.nu_dot, &b.nu, &b.nu_dot, tau, h),
                })
            }
            Self::Recorded(r) => r.at(t).map(|(eta, nu)| Pose { eta, nu }),
        }
    }
}
