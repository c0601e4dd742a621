//! The closed loop (paper sections 9-10, Fig. 6), one tick at a time: vessel motion -> MRU ->
//! controller at its fixed rate -> motors (eq. 58) -> TAC (FPK) -> TCP in {n}, with the errors
//! of eq. (61).
//!
//! Timing per control tick k (t_k = k dt): the vessel pose and the joint angles at t_k give the
//! TCP p_c^n(t_k) and the uncompensated p_s^n(t_k) (joints held at the home angles); the MRU
//! reading and encoders at t_k go to the controller, whose command is held by the motors over
//! [t_k, t_k+1). The target p_d^n is the home TCP [x_d, 0, 0]^t with the vessel in calm water
//! at its mean position: fixed for a parked crane (`Command::Track`), moving with the crane's
//! pose along a path (`Command::Follow`, with its velocity from the crane Jacobian).

use crate::error::SimError;
use crate::plant::load::LoadRig;
use crate::plant::{
    CranePath, CraneServo, Encoders, MotionSource, Motors, Mru, MruLink, SwaySensor,
};
use crate::record::{MetricsRecorder, SeriesRecorder};
use crate::scenario::Load;
use crate::tick::{LoadTick, Sensed, Tick};
use nalgebra::{Matrix3, Vector3};
use tac_control::{Command, Inputs, LoadInput, Prepared, State};
use tac_kinematics::Transform;
use tac_kinematics::frames::r_b_n;

/// RK4 substeps of the load per control tick.
const LOAD_SUBSTEPS: u32 = 2;

/// A resolved scenario, ready to run or to step: the motion source, the controller, the plant
/// and the sensors built once from a validated [`Scenario`](crate::Scenario)
/// ([`Scenario::resolve`](crate::Scenario::resolve)); it keeps no scenario and converts no
/// units in the tick.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The run's duration, s.
    pub(crate) duration: f64,
    pub(crate) source: MotionSource,
    pub(crate) controller: Prepared<'static, f64>,
    pub(crate) state: State<f64>,
    pub(crate) motors: Motors,
    pub(crate) mru: Mru,
    /// The MRU's protocol and the predictor between it and the controller.
    pub(crate) mru_link: MruLink,
    pub(crate) encoders: Encoders,
    /// The crane's joints when it is in the loop.
    pub(crate) crane_servo: Option<CraneServo>,
    /// The crane's parked pose and path.
    pub(crate) path: CranePath,
    /// The hanging load's settings and its wire-angle sensor, if there is a load.
    pub(crate) load_settings: Option<(Load, SwaySensor)>,
    /// The hanging load, once the run has started.
    pub(crate) load: Option<LoadRig>,
    /// A fresh metrics recorder for the run (label, settle, the crane's limits).
    pub(crate) metrics: MetricsRecorder,
    /// Ticks between series samples (none: no series).
    pub(crate) series_every: Option<u64>,
    pub(crate) home_t: Vector3<f64>,
    /// The radius of the largest ball about the home inside the controller's hull (m): a
    /// reference within it needs no plane-by-plane check.
    pub(crate) home_ball: f64,
    pub(crate) r_calm: Matrix3<f64>,
    /// The crane's actual pose (moving with the crane in the loop).
    pub(crate) t_t_b: Transform<f64>,
    /// The crane's parked or path pose: where the uncompensated TCP p_s is.
    pub(crate) t_t_b_nominal: Transform<f64>,
    pub(crate) p_d_n: Vector3<f64>,
    pub(crate) v_d_n: Vector3<f64>,
    pub(crate) dt: f64,
    pub(crate) k: u64,
    pub(crate) ticks: u64,
}

impl Simulation {
    /// The target p_d^n now (m): the calm-water TCP of the crane's pose (fixed for a parked
    /// crane).
    pub fn target_n(&self) -> [f64; 3] {
        self.p_d_n.into()
    }

    /// The control period, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Control ticks in the run, and ticks done.
    pub fn progress(&self) -> (u64, u64) {
        (self.k, self.ticks)
    }

    /// A metrics recorder for this run (from `settle` on).
    pub fn metrics_recorder(&self) -> MetricsRecorder {
        self.metrics.clone()
    }

    /// A series recorder at the scenario's `output.series_hz` (none at 0).
    pub fn series_recorder(&self) -> SeriesRecorder {
        SeriesRecorder::new(self.series_every)
    }

    /// The crane's pose (from its servos when in the loop, else parked or on its path) and the
    /// target p_d^n, v_d^n at t (the calm-water TCP of the path's pose).
    fn crane_and_target(&mut self, t: f64) -> Result<(Vector3<f64>, Vector3<f64>), SimError> {
        let (beta_path, beta_dot_path) = self.path.at(t);
        let crane = self.controller.config().crane;
        if !self.path.is_empty() {
            let (tb, jac) = crane
                .forward_and_jacobian(&beta_path)
                .map_err(SimError::crane(format!("crane path at t = {t} s")))?;
            self.t_t_b_nominal = tb;
            self.p_d_n = self.r_calm * tb.apply(&self.home_t);
            // d/dt (o_t^b + R_t^b p_home) = v_t^b + w_t^b x (R_t^b p_home), [v; w] = J beta_dot.
            let tw = jac * beta_dot_path;
            let (v, w) = (tw.fixed_rows::<3>(0), tw.fixed_rows::<3>(3));
            self.v_d_n = self.r_calm * (v + w.cross(&(tb.r * self.home_t)));
        }
        let Some(servo) = &self.crane_servo else {
            self.t_t_b = self.t_t_b_nominal;
            return Ok((beta_path, beta_dot_path));
        };
        let (beta, beta_dot) = (Vector3::from(servo.beta()), Vector3::from(servo.beta_dot()));
        self.t_t_b = crane
            .forward(&beta)
            .map_err(SimError::crane(format!("crane in the loop at t = {t} s")))?;
        Ok((beta, beta_dot))
    }

    /// The load's step to this tick (hanging from the TCP at `p_c_n`, created on the first
    /// tick) and its sensors' reading.
    fn load_step(&mut self, p_c_n: &Vector3<f64>, r_t_n: &Matrix3<f64>) -> Option<LoadInput<f64>> {
        let (settings, sensor) = self.load_settings.as_mut()?;
        let rig = self
            .load
            .get_or_insert_with(|| LoadRig::new(settings, *p_c_n));
        rig.advance(*p_c_n, self.dt, LOAD_SUBSTEPS);
        Some(LoadInput {
            angles: sensor.read(&(rig.pendulum.x - p_c_n), r_t_n),
            length: rig.winch.length,
        })
    }

    /// Whether p^t is in the controller's hull (to 1e-9 m): at once within the home's ball,
    /// else plane by plane. The same answer as the hull's signed distance alone.
    fn inside_hull(&self, p_t: &Vector3<f64>) -> bool {
        (p_t - self.home_t).norm_squared() < self.home_ball * self.home_ball
            || self.controller.config().hull.signed_distance(p_t) <= 1e-9
    }

    /// The plant's half of a tick: the vessel, crane and TAC now, and what the sensors give
    /// the controller; `None` once the scenario's duration is done. [`Simulation::actuate`]
    /// with the commands completes the tick (a rig drives the plant so, with the controller
    /// elsewhere); [`Simulation::step`] does both with the scenario's controller.
    pub fn sense(&mut self) -> Result<Option<Sensed>, SimError> {
        if self.k >= self.ticks {
            return Ok(None);
        }
        let (k, t) = (self.k, self.k as f64 * self.dt);
        let truth = self.source.at(t).ok_or(SimError::MotionSpan {
            record: (0.0, t),
            duration: self.duration,
        })?;
        let (beta, beta_dot) = self.crane_and_target(t)?;
        // True TCP and uncompensated TCP in {n}.
        let r = r_b_n(truth.eta[3], truth.eta[4], truth.eta[5]);
        let o_b_n = Vector3::new(truth.eta[0], truth.eta[1], truth.eta[2]);
        let o_t_n = r * self.t_t_b.o + o_b_n;
        let r_t_n = r * self.t_t_b.r;
        let alpha = self.motors.alpha();
        let g = self.controller.config().geometry;
        let p_c_t = g.fpk(&Vector3::from(alpha)).unwrap_or(self.home_t);
        let p_c_n = o_t_n + r_t_n * p_c_t;
        // Uncompensated: TAC at home on the parked (or path) crane.
        let p_s_n = r * self.t_t_b_nominal.apply(&self.home_t) + o_b_n;

        let load_input = self.load_step(&p_c_n, &r_t_n);
        let reading = self.mru_link.process(t, self.mru.read(k, t, truth));
        let (alpha_read, encoder_sequence) = self.encoders.read(t, alpha);
        let command = if self.path.is_empty() {
            Command::Track(self.p_d_n.into())
        } else {
            Command::Follow {
                p_d_n: self.p_d_n.into(),
                v_d_n: self.v_d_n.into(),
            }
        };
        Ok(Some(Sensed {
            k,
            t,
            eta: truth.eta.into(),
            p_c_t: p_c_t.into(),
            p_c_n: p_c_n.into(),
            p_s_n: p_s_n.into(),
            p_d_n: self.p_d_n.into(),
            inputs: Inputs {
                eta: reading.eta,
                nu: reading.nu,
                mru_sequence: reading.sequence,
                beta: beta.into(),
                beta_dot: beta_dot.into(),
                alpha: alpha_read,
                encoder_sequence,
                command,
                load: load_input,
            },
            alpha,
        }))
    }

    /// The other half of a tick: the motors and the crane's servos take the commands over
    /// [t_k, t_k+1).
    pub fn actuate(&mut self, u_alpha: &[f64; 3], beta_dot_cmd: &[f64; 3]) {
        self.motors.step(u_alpha);
        if let Some(servo) = &mut self.crane_servo {
            servo.step(beta_dot_cmd);
        }
        self.k += 1;
    }

    /// Advances one control tick with the scenario's controller; `None` once the scenario's
    /// duration is done.
    pub fn step(&mut self) -> Result<Option<Tick>, SimError> {
        let Some(sensed) = self.sense()? else {
            return Ok(None);
        };
        let out = self.controller.process(&mut self.state, &sensed.inputs);
        let (e_c, e_s) = (sensed.e_c_n(), sensed.e_s_n());
        let Sensed {
            k,
            t,
            eta,
            p_c_t,
            p_c_n,
            p_s_n,
            p_d_n,
            alpha,
            inputs,
            ..
        } = sensed;
        let g = self.controller.config().geometry;
        let (a_lo, a_hi) = (g.alpha_min(), g.alpha_max());
        let tick = Tick {
            k,
            t,
            eta,
            p_ref_t: out.p_ref_t,
            alpha_ref: out.alpha_ref,
            alpha_dot_ref: out.alpha_dot_ref,
            p_c_t,
            p_c_n,
            p_s_n,
            p_d_n,
            e_c_n: e_c.into(),
            e_s_n: e_s.into(),
            e_c: e_c.norm(),
            e_s: e_s.norm(),
            alpha,
            u: out.u_alpha,
            beta: inputs.beta,
            beta_dot: inputs.beta_dot,
            beta_dot_cmd: out.beta_dot_cmd,
            beta_ddot: self
                .crane_servo
                .as_ref()
                .map_or([0.0; 3], CraneServo::accel),
            load: self.load.as_ref().map(|rig| {
                let x = rig.pendulum.x;
                let hang = self.p_d_n + Vector3::new(0.0, 0.0, rig.winch.length);
                LoadTick {
                    x_n: x.into(),
                    error_n: (x - hang).into(),
                    sway: rig.pendulum.sway(&Vector3::from(p_c_n)),
                }
            }),
            status: out.status,
            finite: out
                .u_alpha
                .iter()
                .chain(&out.p_ref_t)
                .all(|x| x.is_finite()),
            reachable: out.u_alpha.iter().all(|&u| (a_lo..=a_hi).contains(&u))
                && self.inside_hull(&Vector3::from(out.p_ref_t)),
        };
        self.actuate(&out.u_alpha, &out.beta_dot_cmd);
        Ok(Some(tick))
    }
}
