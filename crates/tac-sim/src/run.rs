//! The closed loop (paper sections 9-10, Fig. 6): vessel motion -> MRU -> controller at its
//! fixed rate -> motors (eq. 58) -> TAC (FPK) -> TCP in {n}, with the errors of eq. (61).
//!
//! Timing per control tick k (t_k = k dt): the vessel pose and the joint angles at t_k give the
//! TCP p_c^n(t_k) and the uncompensated p_s^n(t_k) (joints held at the home angles); the MRU
//! reading and encoders at t_k go to the controller, whose command is held by the motors over
//! [t_k, t_k+1). The target p_d^n is the home TCP [x_d, 0, 0]^t with the vessel in calm water
//! at its mean position: fixed for a parked crane (`Command::Track`), moving with the crane's
//! pose along a path (`Command::Follow`, with its velocity from the crane Jacobian).

use super::plant::Motors;
use super::scenario::{Scenario, ScenarioError, SpectrumKind};
use super::sensors::Mru;
use super::source::{MotionSource, Pose};
use super::stats::{Accumulator, Stat};
use tac_sea::{
    CosTwoS, Discretisation, RaoError, RaoTable, RecordedMotion, SeaState, SeaStateError,
    ShipParticulars, Spectrum, VesselMotion, components, read_rao,
};
use core::fmt;
use nalgebra::{Vector3, Vector6};
use serde::Serialize;
use std::path::Path;
use tac_control::{Command, ConfigError, Controller, ControllerConfig, Inputs, Mode, MotorModel};
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::frames::r_b_n;
use tac_kinematics::workspace::table4;
use tac_kinematics::{KinematicsError, TacGeometry};

/// Why a simulation could not run.
#[derive(Debug)]
pub enum SimError {
    /// The scenario is invalid.
    Scenario(ScenarioError),
    /// A file named by the scenario could not be read.
    Io {
        /// The path.
        path: String,
        /// The OS error.
        error: std::io::Error,
    },
    /// An RAO or motion file was refused.
    Rao(RaoError),
    /// The sea state was refused.
    Sea(SeaStateError),
    /// The controller configuration was refused.
    Config(ConfigError),
    /// The home point or the crane pose is not reachable.
    Kinematics(String),
    /// A recorded motion does not cover the simulated time.
    MotionSpan {
        /// Start and end of the record, s.
        record: (f64, f64),
        /// Simulated duration, s.
        duration: f64,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Scenario(e) => e.fmt(f),
            SimError::Io { path, error } => write!(f, "{path}: {error}"),
            SimError::Rao(e) => e.fmt(f),
            SimError::Sea(e) => write!(f, "sea state: {e}"),
            SimError::Config(e) => write!(f, "controller configuration: {e}"),
            SimError::Kinematics(e) => write!(f, "kinematics: {e}"),
            SimError::MotionSpan { record, duration } => write!(
                f,
                "vessel.motion_file covers t = {} .. {} s; the run needs 0 .. {duration} s",
                record.0, record.1
            ),
        }
    }
}

impl core::error::Error for SimError {}

impl From<ScenarioError> for SimError {
    fn from(e: ScenarioError) -> Self {
        SimError::Scenario(e)
    }
}
impl From<RaoError> for SimError {
    fn from(e: RaoError) -> Self {
        SimError::Rao(e)
    }
}
impl From<SeaStateError> for SimError {
    fn from(e: SeaStateError) -> Self {
        SimError::Sea(e)
    }
}
impl From<ConfigError> for SimError {
    fn from(e: ConfigError) -> Self {
        SimError::Config(e)
    }
}
impl From<KinematicsError> for SimError {
    fn from(e: KinematicsError) -> Self {
        SimError::Kinematics(e.to_string())
    }
}

/// Error statistics per axis of {n} and of the norm (eq. 61), m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ErrorStats {
    /// North component.
    pub x: Stat,
    /// East component.
    pub y: Stat,
    /// Down component.
    pub z: Stat,
    /// Norm: e_c or e_s of eq. (61).
    pub norm: Stat,
}

/// What one run measured (from `settle` on).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Metrics {
    /// Scenario name.
    pub name: String,
    /// H_s, m; T_p, s; relative wave heading, degrees; seed.
    pub hs: f64,
    /// Peak period, s.
    pub tp: f64,
    /// Wave direction relative to the vessel, degrees (180 head sea).
    pub relative_heading_deg: f64,
    /// Seed.
    pub seed: u64,
    /// Simulated time evaluated, s.
    pub evaluated: f64,
    /// Control ticks evaluated.
    pub ticks: u64,
    /// Compensated error p_d^n - p_c^n.
    pub e_c: ErrorStats,
    /// Uncompensated error p_d^n - p_s^n.
    pub e_s: ErrorStats,
    /// 100 (1 - rms e_c / rms e_s), percent.
    pub reduction_percent: f64,
    /// Smallest distance of the unsaturated reference inside the hull, m (negative: it
    /// was outside by that much).
    pub min_margin: f64,
    /// Time the reference was moved back into the workspace, s.
    pub saturated_time: f64,
    /// The same as a fraction of `evaluated`.
    pub saturated_fraction: f64,
    /// Time some motor command was clipped by the command limits, s.
    pub clipped_time: f64,
    /// Time the controller flagged a sensor fault, s.
    pub fault_time: f64,
    /// Time outside compensation (engaging, fault hold, recovering), s.
    pub not_compensating_time: f64,
    /// Ticks whose command or reference was not finite (must be 0).
    pub non_finite_commands: u64,
    /// Ticks whose reference lay outside the hull or whose command left the joint range (must
    /// be 0).
    pub unreachable_commands: u64,
    /// Vessel motion (true, at the origin of {b}): heave RMS m, roll and pitch RMS degrees.
    pub heave_rms: f64,
    /// Roll RMS, degrees.
    pub roll_rms_deg: f64,
    /// Pitch RMS, degrees.
    pub pitch_rms_deg: f64,
}

/// The recorded time series (SI; one row per output sample).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Series {
    /// Time, s.
    pub t: Vec<f64>,
    /// True vessel eta, m and rad.
    pub eta: Vec<[f64; 6]>,
    /// TCP reference p_ref^t, m.
    pub p_ref_t: Vec<[f64; 3]>,
    /// TCP p_c^t (FPK of the joint angles), m.
    pub p_c_t: Vec<[f64; 3]>,
    /// TCP p_c^n, m.
    pub p_c_n: Vec<[f64; 3]>,
    /// Uncompensated TCP p_s^n, m.
    pub p_s_n: Vec<[f64; 3]>,
    /// Target p_d^n, m.
    pub p_d_n: Vec<[f64; 3]>,
    /// e_c and e_s of eq. (61), m.
    pub e_c: Vec<f64>,
    /// Uncompensated error, m.
    pub e_s: Vec<f64>,
    /// Joint angles alpha, rad.
    pub alpha: Vec<[f64; 3]>,
    /// Motor commands u_alpha, rad.
    pub u: Vec<[f64; 3]>,
    /// Controller mode.
    pub mode: Vec<Mode>,
    /// Fault bits.
    pub faults: Vec<u16>,
    /// Whether the reference was saturated.
    pub saturated: Vec<bool>,
}

/// A run's metrics and time series.
#[derive(Debug, Clone)]
pub struct SimResult {
    /// The metrics.
    pub metrics: Metrics,
    /// The time series at `output.series_hz`.
    pub series: Series,
}

fn read(base: &Path, file: &str) -> Result<(String, String), SimError> {
    let path = base.join(file);
    let text = std::fs::read_to_string(&path).map_err(|error| SimError::Io {
        path: path.display().to_string(),
        error,
    })?;
    Ok((path.display().to_string(), text))
}

/// The RAO table the scenario names (file paths relative to `base`), at its speed.
pub fn rao_table(sc: &Scenario, base: &Path) -> Result<RaoTable, SimError> {
    let Some(file) = &sc.vessel.rao_file else {
        return Ok(ShipParticulars::supply_vessel().standard_table(sc.vessel.speed)?);
    };
    let (name, text) = read(base, file)?;
    read_rao(&name, &text, sc.vessel.wamit_ulen, sc.vessel.speed).map_err(|e| match e {
        RaoError::UnknownFormat { .. } => SimError::Scenario(ScenarioError {
            key: "vessel.rao_file".into(),
            message: e.to_string(),
        }),
        e => SimError::Rao(e),
    })
}

/// The vessel motion source of the scenario.
pub fn motion_source(sc: &Scenario, base: &Path) -> Result<MotionSource, SimError> {
    if let Some(file) = &sc.vessel.motion_file {
        let (name, text) = read(base, file)?;
        let rec = RecordedMotion::parse(&name, &text)?;
        let (t0, t1) = rec.span();
        if t0 > 0.0 || t1 < sc.duration {
            return Err(SimError::MotionSpan {
                record: (t0, t1),
                duration: sc.duration,
            });
        }
        return Ok(MotionSource::Recorded(Box::new(rec)));
    }
    let sea = &sc.sea;
    let spectrum = match sea.spectrum {
        SpectrumKind::Jonswap => Spectrum::jonswap(sea.hs, sea.tp, sea.gamma)?,
        SpectrumKind::PiersonMoskowitz => Spectrum::pierson_moskowitz(sea.hs, sea.tp)?,
    };
    let state = SeaState {
        spectrum,
        heading: sea.heading_deg.to_radians(),
        spreading: sea.spreading_s.map(CosTwoS::new).transpose()?,
    };
    let d = Discretisation {
        frequencies: sea.frequencies,
        directions: sea.directions,
        ..Discretisation::default()
    };
    let comps = components(&state, &d, sc.seed)?;
    let table = rao_table(sc, base)?;
    let heading = sc.vessel.heading_deg.to_radians();
    let motion = VesselMotion::new(
        &table,
        &comps,
        heading,
        sc.vessel.speed,
        1.0 / sc.vessel.motion_rate_hz,
    )?;
    Ok(MotionSource::synthesised(motion, heading, sc.vessel.speed))
}

/// Quintic smootherstep and its derivative.
fn smooth(tau: f64) -> (f64, f64) {
    let t = tau.clamp(0.0, 1.0);
    (
        t * t * t * (10.0 - 15.0 * t + 6.0 * t * t),
        30.0 * t * t * (1.0 - t) * (1.0 - t),
    )
}

/// beta(t) and beta_dot(t), rad and rad/s.
fn crane_at(sc: &Scenario, t: f64) -> (Vector3<f64>, Vector3<f64>) {
    let rad = |b: [f64; 3]| Vector3::from(b.map(f64::to_radians));
    let path = &sc.crane.path;
    let mut prev = (0.0, rad(sc.crane.beta_deg));
    for p in path {
        let next = (p.t, rad(p.beta_deg));
        if t < next.0 {
            let span = next.0 - prev.0;
            if span <= 0.0 {
                return (next.1, Vector3::zeros());
            }
            let (s, ds) = smooth((t - prev.0) / span);
            let d = next.1 - prev.1;
            return (prev.1 + d * s, d * (ds / span));
        }
        prev = next;
    }
    (prev.1, Vector3::zeros())
}

/// Runs the scenario (file paths relative to `base`); `progress` receives the fraction done
/// about a hundred times.
pub fn simulate(
    sc: &Scenario,
    base: &Path,
    progress: &mut dyn FnMut(f64),
) -> Result<SimResult, SimError> {
    sc.validate()?;
    let mut source = motion_source(sc, base)?;
    let dt = 1.0 / sc.control.rate_hz;
    let geometry = TacGeometry::<f64>::table4();
    let crane = ElbowCrane::<f64>::table4();
    let hull = table4::hull();
    let mut cfg = ControllerConfig::table4(dt, hull);
    cfg.gains.kp = sc.control.kp;
    cfg.gains.ki = sc.control.ki;
    cfg.gains.kd = sc.control.kd;
    cfg.feedforward = sc.control.feedforward.then_some(MotorModel {
        k_dc: sc.motor.k_dc,
        t_dc: sc.motor.t_dc,
    });
    cfg.ramp_time = sc.control.ramp_time;
    cfg.limits.rate = sc.control.command_rate;
    let mru_every = sc
        .sensors
        .mru_rate_hz
        .map_or(1, |r| ((sc.control.rate_hz / r).round() as u64).max(1));
    // The MRU's own sample interval is not staleness.
    cfg.faults.stale_ticks = cfg.faults.stale_ticks.max(3 * mru_every as u32);
    let home_t = cfg.home(table4::X_D)?;
    let alpha_home: [f64; 3] = geometry.ipk(&home_t)?.into();
    let mut controller = Controller::new(cfg, alpha_home)?;
    let mut motors = Motors::new(
        alpha_home,
        sc.motor.k_dc,
        sc.motor.t_dc,
        dt,
        sc.motor.substeps,
        sc.motor.rate_limit,
        sc.motor
            .angle_limits
            .then_some((geometry.alpha_min(), geometry.alpha_max())),
    );
    let mut mru = Mru::new(
        mru_every,
        (sc.sensors.delay / dt).round() as usize,
        &sc.sensors.noise,
        sc.seed,
        &sc.faults,
    );

    let psi0 = sc.vessel.heading_deg.to_radians();
    let calm = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, psi0);
    let parked = sc.crane.path.is_empty();
    let mut t_t_b = crane
        .forward(&crane_at(sc, 0.0).0)
        .map_err(|e| SimError::Kinematics(format!("crane pose: {e}")))?;
    let r_calm = r_b_n(calm[3], calm[4], calm[5]);
    let target = |t_t_b: &tac_kinematics::Transform<f64>| r_calm * t_t_b.apply(&home_t);
    let mut p_d_n = target(&t_t_b);
    let mut v_d_n = Vector3::zeros();

    let ticks = (sc.duration / dt).round() as u64;
    let settle_tick = (sc.settle / dt).round() as u64;
    let series_every = (sc.output.series_hz > 0.0)
        .then(|| ((sc.control.rate_hz / sc.output.series_hz).round() as u64).max(1));
    let mut series = Series::default();
    let mut acc_c: [Accumulator; 4] = Default::default();
    let mut acc_s: [Accumulator; 4] = Default::default();
    let (mut heave, mut roll, mut pitch) = (0.0, 0.0, 0.0);
    let (mut saturated, mut clipped, mut faulted, mut not_comp) = (0u64, 0u64, 0u64, 0u64);
    let (mut non_finite, mut unreachable) = (0u64, 0u64);
    let mut min_margin = f64::INFINITY;
    let progress_every = (ticks / 100).max(1);
    let (a_lo, a_hi) = (geometry.alpha_min(), geometry.alpha_max());

    for k in 0..ticks {
        let t = k as f64 * dt;
        let truth: Pose = source.at(t).ok_or(SimError::MotionSpan {
            record: (0.0, t),
            duration: sc.duration,
        })?;
        let (beta, beta_dot) = crane_at(sc, t);
        if !parked {
            let (tb, jac) = crane
                .forward_and_jacobian(&beta)
                .map_err(|e| SimError::Kinematics(format!("crane path at t = {t} s: {e}")))?;
            t_t_b = tb;
            p_d_n = target(&t_t_b);
            // d/dt (o_t^b + R_t^b p_home) = v_t^b + w_t^b x (R_t^b p_home), [v; w] = J beta_dot.
            let tw = jac * beta_dot;
            let (v, w) = (tw.fixed_rows::<3>(0), tw.fixed_rows::<3>(3));
            v_d_n = r_calm * (v + w.cross(&(t_t_b.r * home_t)));
        }
        // True TCP and uncompensated TCP in {n}.
        let r = r_b_n(truth.eta[3], truth.eta[4], truth.eta[5]);
        let o_t_n = r * t_t_b.o + Vector3::new(truth.eta[0], truth.eta[1], truth.eta[2]);
        let r_t_n = r * t_t_b.r;
        let alpha = motors.alpha();
        let p_c_t = geometry.fpk(&Vector3::from(alpha)).unwrap_or(home_t);
        let p_c_n = o_t_n + r_t_n * p_c_t;
        let p_s_n = o_t_n + r_t_n * home_t;
        let (e_c, e_s) = (p_d_n - p_c_n, p_d_n - p_s_n);

        let reading = mru.read(k, t, truth);
        let out = controller.step(&Inputs {
            eta: reading.eta,
            nu: reading.nu,
            mru_sequence: reading.sequence,
            beta: beta.into(),
            beta_dot: beta_dot.into(),
            alpha,
            encoder_sequence: k as u32,
            command: if parked {
                Command::Track(p_d_n.into())
            } else {
                Command::Follow {
                    p_d_n: p_d_n.into(),
                    v_d_n: v_d_n.into(),
                }
            },
        });
        let st = &out.status;
        let finite = out
            .u_alpha
            .iter()
            .chain(&out.p_ref_t)
            .all(|x| x.is_finite());
        let reachable = out.u_alpha.iter().all(|&u| (a_lo..=a_hi).contains(&u))
            && hull.signed_distance(&Vector3::from(out.p_ref_t)) <= 1e-9;
        let is_saturated = st.saturated_by > 0.0;
        if k >= settle_tick {
            for (i, acc) in acc_c.iter_mut().enumerate().take(3) {
                acc.add(e_c[i]);
                acc_s[i].add(e_s[i]);
            }
            acc_c[3].add(e_c.norm());
            acc_s[3].add(e_s.norm());
            heave += truth.eta[2] * truth.eta[2];
            roll += truth.eta[3] * truth.eta[3];
            pitch += truth.eta[4] * truth.eta[4];
            saturated += u64::from(is_saturated);
            clipped += u64::from(st.command_clipped.iter().any(|&c| c != 0.0));
            faulted += u64::from(st.faults.blocks_compensation());
            not_comp += u64::from(st.mode != Mode::Compensating);
            non_finite += u64::from(!finite);
            unreachable += u64::from(!reachable);
            if st.workspace_distance.is_finite() {
                min_margin = min_margin.min(-st.workspace_distance);
            }
        }
        if series_every.is_some_and(|e| k.is_multiple_of(e)) {
            series.t.push(t);
            series.eta.push(truth.eta.into());
            series.p_ref_t.push(out.p_ref_t);
            series.p_c_t.push(p_c_t.into());
            series.p_c_n.push(p_c_n.into());
            series.p_s_n.push(p_s_n.into());
            series.p_d_n.push(p_d_n.into());
            series.e_c.push(e_c.norm());
            series.e_s.push(e_s.norm());
            series.alpha.push(alpha);
            series.u.push(out.u_alpha);
            series.mode.push(st.mode);
            series.faults.push(st.faults.bits());
            series.saturated.push(is_saturated);
        }
        motors.step(&out.u_alpha);
        if k % progress_every == 0 {
            progress(k as f64 / ticks as f64);
        }
    }
    progress(1.0);

    let n = acc_c[3].count();
    let time = |c: u64| c as f64 * dt;
    let rms = |s: f64| if n > 0 { (s / n as f64).sqrt() } else { 0.0 };
    let stats = |a: &[Accumulator; 4]| ErrorStats {
        x: a[0].stat(),
        y: a[1].stat(),
        z: a[2].stat(),
        norm: a[3].stat(),
    };
    let (e_c, e_s) = (stats(&acc_c), stats(&acc_s));
    let metrics = Metrics {
        name: sc.name.clone(),
        hs: sc.sea.hs,
        tp: sc.sea.tp,
        relative_heading_deg: (sc.sea.heading_deg - sc.vessel.heading_deg).rem_euclid(360.0),
        seed: sc.seed,
        evaluated: time(n),
        ticks: n,
        reduction_percent: if e_s.norm.rms > 0.0 {
            100.0 * (1.0 - e_c.norm.rms / e_s.norm.rms)
        } else {
            0.0
        },
        e_c,
        e_s,
        min_margin: if min_margin.is_finite() {
            min_margin
        } else {
            0.0
        },
        saturated_time: time(saturated),
        saturated_fraction: if n > 0 {
            saturated as f64 / n as f64
        } else {
            0.0
        },
        clipped_time: time(clipped),
        fault_time: time(faulted),
        not_compensating_time: time(not_comp),
        non_finite_commands: non_finite,
        unreachable_commands: unreachable,
        heave_rms: rms(heave),
        roll_rms_deg: rms(roll).to_degrees(),
        pitch_rms_deg: rms(pitch).to_degrees(),
    };
    Ok(SimResult { metrics, series })
}
