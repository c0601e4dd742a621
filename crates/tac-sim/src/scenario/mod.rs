//! Scenarios: everything one simulation needs, readable from a TOML file whose keys mirror these
//! fields. A file states only what differs from the paper preset ([`Scenario::paper`]); unknown
//! keys and out-of-range values are errors that name the key.
//!
//! Units are SI and radians inside; fields in degrees say so in their name (`heading_deg`).

pub use error::ScenarioError;
pub use sensors::{MruProtocol, Noise, Sensors};
pub use tac_sea::{
    OchiHubblePeaks, SeaSettings, SpectrumKind, SpectrumTableSettings, SteepnessCheck,
};
pub use validate::Built;

mod error;
mod sensors;
mod validate;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use tac_control::{
    CRANE_ACCEL_DEG_S2, CRANE_LOOP_MAX_DEG, CRANE_LOOP_MIN_DEG, CRANE_RATE_DEG_S, CommandLimits,
    CraneLoop, FaultLimits, MotorModel, PidGains, SwayDamping,
};
use tac_sea::Extrapolation;

/// A complete simulation set-up.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// A label for outputs.
    pub name: String,
    /// Simulated time, s.
    pub duration: f64,
    /// Seed of the wave realisation and the sensor noise.
    pub seed: u64,
    /// Metrics are taken from this time on (after the engage blend), s.
    pub settle: f64,
    /// The sea state: tac-sea's own settings, checked by tac-sea ([`SeaSettings::build`]).
    pub sea: SeaSettings,
    /// The vessel and its motion source.
    pub vessel: Vessel,
    /// The crane carrying the TAC.
    pub crane: Crane,
    /// The controller.
    pub control: Control,
    /// The joint motors (plant).
    pub motor: Motor,
    /// The motion sensor (MRU) as the controller sees it.
    pub sensors: Sensors,
    /// Sensor faults injected during the run.
    pub faults: Vec<Fault>,
    /// A load hanging from the TCP (absent: none, as in the paper).
    pub load: Option<Load>,
    /// What is recorded.
    pub output: Output,
    /// The folder that relative file paths (`vessel.rao_file`, `vessel.motion_file`) start
    /// from: the scenario file's folder when read with [`Scenario::from_file`], else the
    /// working directory. Not part of the TOML.
    #[serde(skip)]
    pub base_dir: PathBuf,
}

/// The vessel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Vessel {
    /// RAO table file (`.re1` ShipX/VERES, `.4` WAMIT, `.csv` this project's layout); absent:
    /// the built-in supply vessel.
    pub rao_file: Option<String>,
    /// An RAO table carried in the scenario itself, in this project's CSV layout (what
    /// `tac.Scenario.with_rao` writes): no file needed wherever the scenario runs. Not with
    /// `rao_file` or `motion_file`.
    pub rao_csv: Option<String>,
    /// What wave components beyond the RAO table's frequencies get: `hold` its end values,
    /// `zero` no motion, or `refuse` the run (as for components inside a heading gap of the
    /// table, one over twice its median spacing, which `hold` and `zero` interpolate across).
    /// Whatever applied is reported in the metrics (`rao_notice`) and on the console.
    pub rao_extrapolation: Extrapolation,
    /// WAMIT length scale ULEN, m (only for `.4` files, which need it); absent: read from the
    /// `.gdf` of the same stem beside the `.4`, else the table is refused.
    pub wamit_ulen: Option<f64>,
    /// A recorded motion CSV (t, eta, nu) replayed instead of wave synthesis.
    pub motion_file: Option<String>,
    /// Mean heading in {n}, degrees.
    pub heading_deg: f64,
    /// Forward speed, m/s (encounter frequency; positions are then taken relative to the
    /// vessel's mean path, the seakeeping frame).
    pub speed: f64,
    /// Rate at which the wave-frequency motion is synthesised, Hz; the control ticks in between
    /// take cubic Hermite interpolation of eta and nu (error below 1e-5 of the motion at
    /// 20 Hz for waves up to 1.5 rad/s).
    pub motion_rate_hz: f64,
}

/// A crane pose at a time (a path point).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CranePoint {
    /// Time, s.
    pub t: f64,
    /// Joint angles beta_0..2, degrees.
    pub beta_deg: [f64; 3],
}

/// The crane: Table 4 geometry, parked or moving along a path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Crane {
    /// Parked joint angles, degrees (the paper's eq. (60): -90, -45, -45).
    pub beta_deg: [f64; 3],
    /// A path: joint angles at increasing times, blended smoothly (quintic) between points;
    /// before the first point the crane is at `beta_deg`, after the last it stays there. With
    /// the crane in the loop the path gives the target (the calm-water TCP of the path's pose),
    /// which the crane then follows while sharing the compensation.
    pub path: Vec<CranePoint>,
    /// The crane in the loop: its joints, driven by the controller, share the compensation
    /// (tac-control's `CraneLoop`); false: parked or on the prescribed path, the TAC alone
    /// compensates (the paper).
    pub in_loop: bool,
    /// Joint rate limits (slew, luff, jib), deg/s.
    pub rate_limit_deg_s: [f64; 3],
    /// Joint acceleration limits (slew, luff, jib), deg/s^2.
    pub accel_limit_deg_s2: [f64; 3],
    /// Time constant of each joint's hydraulic velocity servo, s.
    pub servo_time: f64,
    /// Time constant of the TAC's recentring by the crane, s.
    pub recentre_time: f64,
    /// How much of the motion the crane leaves to the TAC (tac-control's
    /// `CraneLoop::rate_damping`; 0: the crane takes all it can).
    pub rate_damping: f64,
    /// Smallest joint angles the loop may drive the crane to (slew, luff, jib), degrees.
    pub loop_min_deg: [f64; 3],
    /// Largest joint angles the loop may drive the crane to, degrees (the jib's keeps it off
    /// the straight arm, where the elbow branch would flip).
    pub loop_max_deg: [f64; 3],
}

/// The controller (tac-control) settings. The gains, command limits and fault thresholds are
/// tac-control's own types (`[control.gains]`, `[control.limits]`, `[control.faults]`), checked
/// by `ControllerConfig::validate`; the rest of the controller is the Table 4 preset.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Control {
    /// Control rate, Hz (the controller's dt = 1 / rate_hz).
    pub rate_hz: f64,
    /// Model feed-forward through the plant's motor model `[motor.model]` (not in the paper).
    pub feedforward: bool,
    /// Duration of the engage, disengage and recovery blends, s.
    pub ramp_time: f64,
    /// PID gains of eq. (57): K_p, K_i (1/s), K_d (s).
    pub gains: PidGains,
    /// Motor command limits: u_min, u_max (rad) and the slew rate (rad/s).
    pub limits: CommandLimits,
    /// Sensor fault thresholds (the stale limit is raised to three MRU sample intervals when
    /// the MRU is slower than the control rate).
    pub faults: FaultLimits,
    /// The load-aware mode: the TAC also damps the sway of the load (needs `[load]`).
    pub anti_sway: bool,
    /// Its settings (tac-control's `SwayDamping`).
    pub sway: SwayDamping,
}

/// The joint motors (plant): eq. (58), alpha / u = K_DC / (T_DC s + 1), per joint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Motor {
    /// Largest joint speed, rad/s; absent: unlimited.
    pub rate_limit: Option<f64>,
    /// Mechanical stops at the joint limits of Table 4.
    pub angle_limits: bool,
    /// Plant integration steps per control tick.
    pub substeps: u32,
    /// K_DC and T_DC (s) of eq. (58).
    pub model: MotorModel,
}

/// A load on a wire hanging from the TCP, paid out by a winch (the model in `tac_sim::load`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Load {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Wire length at the start, m.
    pub length_m: f64,
    /// Length the winch pays out to (absent: `length_m`), m.
    pub target_length_m: Option<f64>,
    /// Initial sway: the wire turned from the vertical towards north and towards east, degrees.
    pub initial_sway_deg: [f64; 2],
    /// Winch payout rate limit, m/s.
    pub winch_rate_m_s: f64,
    /// Winch acceleration limit, m/s^2.
    pub winch_accel_m_s2: f64,
    /// An elastic wire (axial stiffness `wire_ea_n / length`) instead of an inextensible one.
    pub elastic: bool,
    /// Axial stiffness E A of the wire, N (a 20 mm steel wire rope: about 2e7 N).
    pub wire_ea_n: f64,
    /// Damping ratio of the wire's axial mode.
    pub wire_damping: f64,
    /// Wind speed, m/s.
    pub wind_speed_m_s: f64,
    /// Direction the wind blows towards, degrees in {n} (0 north, 90 east).
    pub wind_to_deg: f64,
    /// Drag area C_d A of the load, m^2.
    pub drag_area_m2: f64,
}

impl Default for Load {
    /// 5 t on 20 m of wire (pendulum period 9.0 s), hanging straight, inextensible, no wind.
    fn default() -> Self {
        Self {
            mass_kg: 5000.0,
            length_m: 20.0,
            target_length_m: None,
            initial_sway_deg: [0.0, 0.0],
            winch_rate_m_s: 0.5,
            winch_accel_m_s2: 0.5,
            elastic: false,
            wire_ea_n: 2.0e7,
            wire_damping: 0.05,
            wind_speed_m_s: 0.0,
            wind_to_deg: 0.0,
            drag_area_m2: 4.0,
        }
    }
}

/// What goes wrong in a fault event.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FaultKind {
    /// The MRU stops updating (its sample counter and values freeze).
    Dropout,
    /// The MRU sends NaN in every channel.
    Nan,
    /// A constant bias on one channel of eta.
    Bias,
    /// The TAC encoders stop updating (their sample counter and every joint's value freeze).
    EncoderDropout,
    /// A joint's reading freezes at its value when the fault starts; the counter runs on.
    EncoderStuck,
    /// A joint's reading is off by `offset_deg` (a slip or re-zero; long for a lasting one).
    EncoderOffset,
    /// A joint's reading is NaN.
    EncoderNan,
    /// A joint's reading is off by a random amount within +-`offset_deg`, drawn afresh every
    /// tick (noise spikes; one tick long for a single spike).
    EncoderSpike,
}

impl FaultKind {
    /// Whether it is a fault of the TAC encoders (else of the MRU).
    pub fn is_encoder(self) -> bool {
        matches!(
            self,
            FaultKind::EncoderDropout
                | FaultKind::EncoderStuck
                | FaultKind::EncoderOffset
                | FaultKind::EncoderNan
                | FaultKind::EncoderSpike
        )
    }
}

/// A channel of eta.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EtaChannel {
    /// North position x.
    X,
    /// East position y.
    Y,
    /// Down position z (heave).
    Z,
    /// Roll phi.
    Roll,
    /// Pitch theta.
    Pitch,
    /// Yaw psi.
    Yaw,
}

impl EtaChannel {
    /// Index in eta.
    pub fn index(self) -> usize {
        self as usize
    }
}

/// A fault event.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fault {
    /// What happens.
    pub kind: FaultKind,
    /// Start time, s.
    pub start: f64,
    /// Duration, s.
    pub duration: f64,
    /// For `bias`: the channel.
    #[serde(default)]
    pub channel: Option<EtaChannel>,
    /// For `bias`: the bias, m for x, y, z and degrees for the angles.
    #[serde(default)]
    pub bias: Option<f64>,
    /// For the encoder faults but `encoder-dropout`: the joint, 1, 2 or 3; absent: all three.
    #[serde(default)]
    pub joint: Option<u8>,
    /// For `encoder-offset` and `encoder-spike`: the offset or the spikes' bound, degrees.
    #[serde(default)]
    pub offset_deg: Option<f64>,
}

/// What is recorded.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Output {
    /// Time-series rate, Hz (0: no time series).
    pub series_hz: f64,
    /// Window of the time-series figures, s from the start; absent: 120 s from `settle`.
    pub plot_window: Option<[f64; 2]>,
}

impl Default for Scenario {
    fn default() -> Self {
        Self::paper()
    }
}

impl Default for Vessel {
    fn default() -> Self {
        Self {
            rao_file: None,
            rao_csv: None,
            rao_extrapolation: Extrapolation::Hold,
            wamit_ulen: None,
            motion_file: None,
            heading_deg: 0.0,
            speed: 0.0,
            motion_rate_hz: 20.0,
        }
    }
}

/// Parked in the eq. (60) pose; in the loop with tac-control's `CraneLoop::defaults` (its
/// limits are assumptions, documented there).
impl Default for Crane {
    fn default() -> Self {
        let loop_defaults = CraneLoop::<f64>::defaults(0.0);
        Self {
            beta_deg: [-90.0, -45.0, -45.0],
            path: Vec::new(),
            in_loop: false,
            rate_limit_deg_s: CRANE_RATE_DEG_S,
            accel_limit_deg_s2: CRANE_ACCEL_DEG_S2,
            servo_time: 0.15,
            recentre_time: loop_defaults.recentre_time,
            rate_damping: loop_defaults.rate_damping,
            loop_min_deg: CRANE_LOOP_MIN_DEG,
            loop_max_deg: CRANE_LOOP_MAX_DEG,
        }
    }
}

impl Default for Control {
    fn default() -> Self {
        Self {
            rate_hz: 1000.0,
            gains: PidGains::default(),
            feedforward: false,
            ramp_time: 2.0,
            limits: CommandLimits::default(),
            faults: FaultLimits::default(),
            anti_sway: false,
            sway: SwayDamping::default(),
        }
    }
}

impl Default for Motor {
    fn default() -> Self {
        Self {
            model: MotorModel::default(),
            rate_limit: None,
            angle_limits: true,
            substeps: 1,
        }
    }
}

impl Default for Output {
    fn default() -> Self {
        Self {
            series_hz: 50.0,
            plot_window: None,
        }
    }
}

impl Scenario {
    /// The paper's scenario (section 10): Table 4 TAC, crane and PID, the crane parked in the
    /// eq. (60) pose, the built-in supply vessel at zero speed, tac-sea's default sea (sea state
    /// 5: JONSWAP, H_s 3.0 m, T_p 9.7 s); 20 minutes at a 1 kHz control rate, ideal sensors
    /// (the paper neglects noise).
    ///
    /// The paper gives neither the period nor the direction of its sea. T_p = 9.7 s is the
    /// most probable modal period of sea state 5 in the open ocean (Price & Bishop's North
    /// Atlantic table, reproduced by Fossen 2011, the paper's source for "sea state 5"); it
    /// also lies at the DNV mean T_p(H_s) of wind seas and inside the range where JONSWAP
    /// applies (3.6 < T_p / sqrt(H_s) < 5). Waves travel at 135 deg to the vessel
    /// (bow-quartering seas from port): supply vessels at an installation keep the weather
    /// within about 45 deg of the bow and work the crane on the lee side (here starboard,
    /// where the eq. (60) crane points); bow-quartering seas excite heave, roll and pitch
    /// together.
    pub fn paper() -> Self {
        Self {
            name: "paper".into(),
            duration: 1200.0,
            seed: 2016,
            settle: 10.0,
            sea: SeaSettings::default(),
            vessel: Vessel::default(),
            crane: Crane::default(),
            control: Control::default(),
            motor: Motor::default(),
            sensors: Sensors::default(),
            load: None,
            faults: Vec::new(),
            output: Output::default(),
            base_dir: PathBuf::new(),
        }
    }
}
