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
use crate::load::LoadRig;
use crate::mru_link::MruLink;
use crate::plant::{CraneServo, Motors};
use crate::record::{FollowingBound, MetricsRecorder, RunLabel, SeriesRecorder};
use crate::scenario::Scenario;
use crate::sensors::{Encoders, Mru, SwaySensor};
use crate::setup::{crane_at, motion_source};
use crate::source::MotionSource;
use nalgebra::{Matrix3, Vector3};
use tac_control::{Command, Inputs, LoadInput, Prepared, State, Status};
use tac_kinematics::Transform;
use tac_kinematics::frames::r_b_n;
use tac_kinematics::workspace::table4;

/// Everything one tick produced, SI, frames in the names.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tick {
    /// Tick number k.
    pub k: u64,
    /// Time t_k = k dt, s.
    pub t: f64,
    /// True vessel eta, m and rad.
    pub eta: [f64; 6],
    /// TCP reference p_ref^t after saturation, m.
    pub p_ref_t: [f64; 3],
    /// Joint reference alpha_ref (eq. 51), rad.
    pub alpha_ref: [f64; 3],
    /// Joint-rate reference alpha_dot_ref (eq. 56), rad/s.
    pub alpha_dot_ref: [f64; 3],
    /// TCP p_c^t (FPK of the joint angles), m.
    pub p_c_t: [f64; 3],
    /// TCP p_c^n, m.
    pub p_c_n: [f64; 3],
    /// Uncompensated TCP p_s^n (joints at home), m.
    pub p_s_n: [f64; 3],
    /// Target p_d^n, m.
    pub p_d_n: [f64; 3],
    /// p_d^n - p_c^n, m.
    pub e_c_n: [f64; 3],
    /// p_d^n - p_s^n, m.
    pub e_s_n: [f64; 3],
    /// e_c = |p_d^n - p_c^n| (eq. 61), m.
    pub e_c: f64,
    /// e_s = |p_d^n - p_s^n| (eq. 61), m.
    pub e_s: f64,
    /// Joint angles alpha, rad.
    pub alpha: [f64; 3],
    /// Motor commands u_alpha, rad.
    pub u: [f64; 3],
    /// Crane joint angles beta (slew, luff, jib), rad.
    pub beta: [f64; 3],
    /// Crane joint rates, rad/s.
    pub beta_dot: [f64; 3],
    /// Crane joint-rate commands (zero unless the crane is in the loop), rad/s.
    pub beta_dot_cmd: [f64; 3],
    /// Largest |crane joint acceleration| during the step that led here, rad/s^2.
    pub beta_ddot: [f64; 3],
    /// The hanging load, if there is one.
    pub load: Option<LoadTick>,
    /// The controller's status.
    pub status: Status<f64>,
    /// Whether the command and the reference were finite.
    pub finite: bool,
    /// Whether the reference lay in the hull and the command in the joint range.
    pub reachable: bool,
}

/// The plant's half of a tick ([`Simulation::sense`]): the truth and the controller's inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sensed {
    /// Tick number k.
    pub k: u64,
    /// Time t_k = k dt, s.
    pub t: f64,
    /// True vessel eta, m and rad.
    pub eta: [f64; 6],
    /// TCP p_c^t (FPK of the joint angles), m.
    pub p_c_t: [f64; 3],
    /// TCP p_c^n, m.
    pub p_c_n: [f64; 3],
    /// Uncompensated TCP p_s^n, m.
    pub p_s_n: [f64; 3],
    /// Target p_d^n, m.
    pub p_d_n: [f64; 3],
    /// True TAC joint angles, rad.
    pub alpha: [f64; 3],
    /// What the sensors give the controller this tick.
    pub inputs: Inputs<f64>,
}

impl Sensed {
    /// p_d^n - p_c^n, m.
    pub fn e_c_n(&self) -> Vector3<f64> {
        Vector3::from(self.p_d_n) - Vector3::from(self.p_c_n)
    }

    /// p_d^n - p_s^n, m.
    pub fn e_s_n(&self) -> Vector3<f64> {
        Vector3::from(self.p_d_n) - Vector3::from(self.p_s_n)
    }
}

/// The load's part of a tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadTick {
    /// Load position x^n, m.
    pub x_n: [f64; 3],
    /// Load position against where it should hang (straight below the target p_d^n by the
    /// wire length), m in {n}.
    pub error_n: [f64; 3],
    /// The wire's angle from the vertical, rad.
    pub sway: f64,
}

/// RK4 substeps of the load per control tick.
const LOAD_SUBSTEPS: u32 = 2;

impl Tick {
    /// Whether the reference was moved back into the workspace.
    pub fn saturated(&self) -> bool {
        self.status.saturated_by > 0.0
    }
}

/// A resolved scenario, ready to run or to step: the motion source, the controller, the plant
/// and the sensors built once from a validated [`Scenario`].
#[derive(Debug, Clone)]
pub struct Simulation {
    scenario: Scenario,
    source: MotionSource,
    controller: Prepared<'static, f64>,
    state: State<f64>,
    motors: Motors,
    mru: Mru,
    /// The MRU's protocol and the predictor between it and the controller.
    mru_link: MruLink,
    encoders: Encoders,
    /// The crane's joints when it is in the loop.
    crane_servo: Option<CraneServo>,
    /// The hanging load and its wire-angle sensor, once the run has started.
    load: Option<(LoadRig, SwaySensor)>,
    home_t: Vector3<f64>,
    /// The radius of the largest ball about the home inside the controller's hull (m): a
    /// reference within it needs no plane-by-plane check.
    home_ball: f64,
    r_calm: Matrix3<f64>,
    /// The crane's actual pose (moving with the crane in the loop).
    t_t_b: Transform<f64>,
    /// The crane's parked or path pose: where the uncompensated TCP p_s is.
    t_t_b_nominal: Transform<f64>,
    p_d_n: Vector3<f64>,
    v_d_n: Vector3<f64>,
    dt: f64,
    k: u64,
    ticks: u64,
}

impl Scenario {
    /// Validates the scenario once, reads its files (relative to `base_dir`) and builds the
    /// simulation.
    pub fn resolve(&self) -> Result<Simulation, SimError> {
        self.validate()?;
        let source = motion_source(self)?;
        let controller = self.controller()?;
        let dt = controller.config().dt;
        let (geometry, crane) = (controller.config().geometry, controller.config().crane);
        let home_t = controller.config().home(table4::X_D)?;
        let alpha_home: [f64; 3] = geometry
            .ipk(&home_t)
            .map_err(SimError::kinematics("home point"))?
            .into();
        let state = controller.state_at(alpha_home)?;
        let m = &self.motor;
        let motors = Motors::new(
            alpha_home,
            m.model.k_dc,
            m.model.t_dc,
            dt,
            m.substeps,
            m.rate_limit,
            m.angle_limits
                .then_some((geometry.alpha_min(), geometry.alpha_max())),
        );
        let mru = Mru::new(
            self.mru_every(),
            (self.sensors.delay / dt).round() as usize,
            &self.sensors.noise,
            self.seed,
            &self.faults,
        );
        let encoders = Encoders::new(alpha_home, self.seed, &self.faults);
        let beta_0 = crane_at(self, 0.0).0;
        let t_t_b = crane
            .forward(&beta_0)
            .map_err(SimError::crane("crane pose"))?;
        let c = &self.crane;
        let deg = |v: [f64; 3]| v.map(f64::to_radians);
        let crane_servo = c.in_loop.then(|| {
            CraneServo::new(
                beta_0.into(),
                c.servo_time,
                deg(c.rate_limit_deg_s),
                deg(c.accel_limit_deg_s2),
                dt,
                m.substeps,
            )
        });
        let r_calm = r_b_n(0.0, 0.0, self.vessel.heading_deg.to_radians());
        // Inside, the plane distance is minus the distance to the nearest plane.
        let home_ball = (-controller.config().hull.plane_distance(&home_t)).max(0.0);
        Ok(Simulation {
            p_d_n: r_calm * t_t_b.apply(&home_t),
            v_d_n: Vector3::zeros(),
            scenario: self.clone(),
            source,
            controller,
            state,
            motors,
            mru,
            mru_link: MruLink::new(&self.sensors, self.vessel.heading_deg.to_radians()),
            encoders,
            crane_servo,
            load: None,
            home_t,
            home_ball,
            r_calm,
            t_t_b,
            t_t_b_nominal: t_t_b,
            dt,
            k: 0,
            ticks: (self.duration / dt).round() as u64,
        })
    }
}

impl Simulation {
    /// The scenario it runs.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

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
        let sc = &self.scenario;
        // Ochi-Hubble and tables: H_s and the primary peak's T_p of the spectrum itself.
        let (hs, tp) = match sc.sea.sea_state() {
            Ok(st) if !sc.sea.parametric() => (
                st.spectrum.hs(),
                2.0 * core::f64::consts::PI / st.spectrum.omega_p(),
            ),
            _ => (sc.sea.hs, sc.sea.tp),
        };
        let label = RunLabel {
            name: sc.name.clone(),
            hs,
            tp,
            relative_heading_deg: (sc.sea.heading_deg - sc.vessel.heading_deg).rem_euclid(360.0),
            seed: sc.seed,
        };
        let c = &sc.crane;
        let limits = c.in_loop.then(|| {
            (
                c.rate_limit_deg_s.map(f64::to_radians),
                c.accel_limit_deg_s2.map(f64::to_radians),
            )
        });
        let cfg = self.controller.config();
        let following = FollowingBound {
            max_error: cfg.faults.max_following_error,
            t_dc: cfg.motor.t_dc,
            ticks: (cfg.faults.following_time / self.dt).ceil() as u64,
        };
        let settle = (sc.settle / self.dt).round() as u64;
        MetricsRecorder::new(label, self.dt, settle, limits, following)
    }

    /// A series recorder at the scenario's `output.series_hz` (none at 0).
    pub fn series_recorder(&self) -> SeriesRecorder {
        let sc = &self.scenario;
        SeriesRecorder::new(
            (sc.output.series_hz > 0.0)
                .then(|| ((sc.control.rate_hz / sc.output.series_hz).round() as u64).max(1)),
        )
    }

    /// The crane's pose (from its servos when in the loop, else parked or on its path) and the
    /// target p_d^n, v_d^n at t (the calm-water TCP of the path's pose).
    fn crane_and_target(&mut self, t: f64) -> Result<(Vector3<f64>, Vector3<f64>), SimError> {
        let (beta_path, beta_dot_path) = crane_at(&self.scenario, t);
        let crane = self.controller.config().crane;
        if !self.scenario.crane.path.is_empty() {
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
        let cfg = self.scenario.load?;
        let (dt, delay) = (self.dt, self.scenario.sensors.sway_delay);
        let (noise, seed) = (self.scenario.sensors.sway_noise_deg, self.scenario.seed);
        let (rig, sensor) = self.load.get_or_insert_with(|| {
            (
                LoadRig::new(&cfg, *p_c_n),
                SwaySensor::new(noise, (delay / dt).round() as usize, seed),
            )
        });
        rig.advance(*p_c_n, dt, LOAD_SUBSTEPS);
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
            duration: self.scenario.duration,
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
        let command = if self.scenario.crane.path.is_empty() {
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
            load: self.load.as_ref().map(|(rig, _)| {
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
