//! Reading and checking a scenario. Each bound lives with what it bounds: the controller's in
//! `ControllerConfig::validate`, the sea's in the spectrum, spreading and discretisation
//! constructors of tac-sea, the plant motor's in `MotorModel::validate`; only what belongs to
//! the scenario itself (duration, vessel, crane path, sensors, faults, output) is checked here.
//! Every error names the dotted key (`sea.hs`, `control.gains.kp`, `faults[2].bias`).

use super::error::num;
use super::{Crane, Fault, FaultKind, Scenario, ScenarioError};
use std::path::Path;
use tac_control::{
    ConfigError, ControllerConfig, CraneActuators, CraneLoop, CraneLoopField, Prepared,
};
use tac_kinematics::workspace::table4;
use tac_sea::{Discretisation, RaoTable, SeaState, rao_from_csv};

/// A scenario's settings built into the typed parts a run needs ([`Scenario::build`]).
#[derive(Debug, Clone)]
pub struct Built {
    /// The sea state (tac-sea's, checked by its constructors).
    pub sea: SeaState,
    /// Its discretisation into wave components.
    pub discretisation: Discretisation,
    /// The prepared controller.
    pub controller: Prepared<'static, f64>,
    /// The RAO table the scenario carries (`vessel.rao_csv`), parsed.
    pub rao: Option<RaoTable>,
}

/// The field a controller configuration error names ("" for none).
fn config_field(e: &ConfigError) -> &'static str {
    match *e {
        ConfigError::NonFinite { field } | ConfigError::OutOfRange { field, .. } => field,
        _ => "",
    }
}

/// `prefix.field` for a controller configuration error.
fn config_error(prefix: &str, e: ConfigError) -> ScenarioError {
    ScenarioError::new(format!("{prefix}{}", config_field(&e)), e.to_string())
}

/// The scenario key of a `ControllerConfig` field: dt comes from `control.rate_hz`, the motor
/// model is the plant's `[motor.model]`, the rest sits under `[control]` (the crane loop's
/// errors are typed: [`Crane::loop_error`]).
fn controller_key(field: &str) -> String {
    match (field, field.strip_prefix("motor.")) {
        ("dt", _) => "control.rate_hz".into(),
        (_, Some(m)) => format!("motor.model.{m}"),
        (f, None) => format!("control.{f}"),
    }
}

impl Crane {
    /// The crane loop's settings in tac-control's type and unit (rad, rad/s, rad/s^2).
    pub fn loop_config(&self) -> CraneLoop<f64> {
        CraneLoop {
            actuators: CraneActuators {
                rate_max: self.rate_limit_deg_s.map(f64::to_radians),
                accel_max: self.accel_limit_deg_s2.map(f64::to_radians),
                beta_min: self.loop_min_deg.map(f64::to_radians),
                beta_max: self.loop_max_deg.map(f64::to_radians),
            },
            recentre_time: self.recentre_time,
            rate_damping: self.rate_damping,
            x_d: table4::X_D,
        }
    }

    /// A crane-loop error of tac-control named by its `[crane]` key, with the value as given
    /// there and the bounds in the key's unit (degrees for the `_deg` keys).
    fn loop_error(&self, e: ConfigError) -> ScenarioError {
        use CraneLoopField as F;
        let ConfigError::CraneLoop {
            field, min, max, ..
        } = e
        else {
            return ScenarioError::new("crane", e.to_string());
        };
        let (key, value) = match field {
            F::RateMax(j) => (format!("rate_limit_deg_s[{j}]"), self.rate_limit_deg_s[j]),
            F::AccelMax(j) => (
                format!("accel_limit_deg_s2[{j}]"),
                self.accel_limit_deg_s2[j],
            ),
            F::BetaMin(j) => (format!("loop_min_deg[{j}]"), self.loop_min_deg[j]),
            F::BetaMax(j) => (format!("loop_max_deg[{j}]"), self.loop_max_deg[j]),
            F::RateDamping => ("rate_damping".into(), self.rate_damping),
            F::RecentreTime => ("recentre_time".into(), self.recentre_time),
        };
        let unit = |x: f64| {
            if field.is_angular() {
                x.to_degrees()
            } else {
                x
            }
        };
        ScenarioError::new(
            format!("crane.{key}"),
            format!(
                "{} is outside [{}, {}]",
                num(value),
                num(unit(min)),
                num(unit(max))
            ),
        )
    }
}

/// `key` finite and within [lo, hi].
fn range(key: &str, v: f64, lo: f64, hi: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(ScenarioError::new(
            key,
            format!("{} is outside [{}, {}]", num(v), num(lo), num(hi)),
        ))
    }
}

impl Scenario {
    /// Parses a TOML scenario (`name`, the file, for messages) and validates it. A type error
    /// names the key's full path and the line: ``scenario key `sea.hs`: my.toml:4:6: invalid
    /// type: string "3", expected f64``.
    pub fn from_toml(name: &str, text: &str) -> Result<Self, ScenarioError> {
        let de = toml::Deserializer::parse(text).map_err(|e| {
            ScenarioError::new("", format!("TOML syntax: {}", e.message().trim_end())).at(
                name,
                text,
                e.span(),
            )
        })?;
        let s: Scenario = serde_path_to_error::deserialize(de).map_err(|e| {
            let key = e.path().to_string();
            let inner = e.into_inner();
            let key = if key == "." { String::new() } else { key };
            ScenarioError::new(key, inner.message().trim_end()).at(name, text, inner.span())
        })?;
        s.validate().map_err(|e| e.at(name, text, None))?;
        Ok(s)
    }

    /// Reads and validates a TOML file; relative file paths in it start from its folder.
    pub fn from_file(path: &Path) -> Result<Self, crate::SimError> {
        let text = tac_sea::read_text(path)?;
        let mut s = Self::from_toml(&path.display().to_string(), &text)?;
        s.base_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Ok(s)
    }

    /// The scenario as TOML (every key, so that a run can be reproduced from it).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_else(|e| format!("# not serialisable: {e}\n"))
    }

    /// The MRU's sample interval in control ticks (1: a sample every tick).
    pub fn mru_every(&self) -> u64 {
        self.sensors
            .mru_rate_hz
            .map_or(1, |r| ((self.control.rate_hz / r).round() as u64).max(1))
    }

    /// The series' sample interval in control ticks (`None` at `output.series_hz = 0`: no
    /// series).
    pub fn series_every(&self) -> Option<u64> {
        let hz = self.output.series_hz;
        (hz > 0.0).then(|| ((self.control.rate_hz / hz).round() as u64).max(1))
    }

    /// The MRU's wire (`sensors.protocol`), the sensor's mounting and the predictor's set-up,
    /// as `tac run` reads them; `None` for the ideal MRU.
    pub fn mru_wire(
        &self,
    ) -> Option<(tac_io::Wire, tac_io::Mounting, tac_io::PredictorConfig<f64>)> {
        crate::plant::wire_setup(&self.sensors, self.vessel.heading_deg.to_radians())
    }

    /// The controller of the scenario: Table 4 TAC, crane and committed hull with the
    /// scenario's rate, gains, limits, fault thresholds and feed-forward, validated.
    pub fn controller(&self) -> Result<Prepared<'static, f64>, ScenarioError> {
        let c = &self.control;
        let mut cfg = ControllerConfig::table4(1.0 / c.rate_hz, table4::hull());
        cfg.gains = c.gains;
        cfg.motor = self.motor.model;
        cfg.feedforward = c.feedforward;
        cfg.ramp_time = c.ramp_time;
        cfg.limits = c.limits;
        cfg.faults = c.faults;
        cfg.sway = c.anti_sway.then_some(c.sway);
        cfg.crane_loop = self.crane.in_loop.then(|| self.crane.loop_config());
        // The MRU's own sample interval is not staleness.
        let every = u32::try_from(self.mru_every()).unwrap_or(u32::MAX);
        cfg.faults.stale_ticks = cfg.faults.stale_ticks.max(every.saturating_mul(3));
        cfg.prepare().map_err(|e| match e {
            ConfigError::CraneLoop { .. } => self.crane.loop_error(e),
            e => {
                let key = controller_key(config_field(&e));
                let message = if key == "control.rate_hz" {
                    format!("gives the controller's {e}")
                } else {
                    e.to_string()
                };
                ScenarioError::new(key, message)
            }
        })
    }

    /// Checks every value and builds the typed parts a run needs (the sea state, its
    /// discretisation, the prepared controller): the one place a scenario's settings become
    /// them. The error names the first bad key and its bound.
    pub fn build(&self) -> Result<Built, ScenarioError> {
        self.validate_own()?;
        let (sea, discretisation) = self.sea.build()?;
        self.motor
            .model
            .validate()
            .map_err(|e| config_error("motor.model.", e))?;
        let rao = self
            .vessel
            .rao_csv
            .as_deref()
            .map(|text| rao_from_csv("vessel.rao_csv", text))
            .transpose()
            .map_err(|e| ScenarioError::new("vessel.rao_csv", e.to_string()))?;
        Ok(Built {
            sea,
            discretisation,
            controller: self.controller()?,
            rao,
        })
    }

    /// Checks every value ([`Scenario::build`], its parts dropped).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        self.build().map(drop)
    }

    /// A warning for a sea steeper than DNV's limit when `sea.steepness = "warn"` (none for
    /// a scenario that does not build).
    pub fn steepness_warning(&self) -> Option<String> {
        let (state, _) = self.sea.build().ok()?;
        self.sea.steepness_warning(&state)
    }

    /// The checks of the scenario's own keys (those no constructor elsewhere checks).
    fn validate_own(&self) -> Result<(), ScenarioError> {
        self.validate_times()?;
        self.validate_vessel()?;
        self.validate_crane()?;
        self.validate_load()?;
        self.validate_path()?;
        self.validate_rate_and_motor()?;
        self.validate_sensors()?;
        self.validate_faults_and_output()
    }

    /// `duration` and `settle`.
    fn validate_times(&self) -> Result<(), ScenarioError> {
        range("duration", self.duration, 0.0, 1e6)?;
        range("settle", self.settle, 0.0, 1e6)?;
        if self.settle > self.duration {
            // Regression (issue 31): `--duration 5` blamed `settle`, a key never set.
            return Err(ScenarioError::new(
                "duration",
                format!(
                    "{} s is shorter than the settle time, {} s (`settle`: the time before the \
                     metrics start); give a longer duration or a shorter settle",
                    num(self.duration),
                    num(self.settle)
                ),
            ));
        }
        Ok(())
    }

    /// The `[vessel]` keys.
    fn validate_vessel(&self) -> Result<(), ScenarioError> {
        let v = &self.vessel;
        if let Some(ulen) = v.wamit_ulen {
            range("vessel.wamit_ulen", ulen, 1e-3, 1e3)?;
        }
        range("vessel.heading_deg", v.heading_deg, -360.0, 360.0)?;
        range("vessel.speed", v.speed, -15.0, 15.0)?;
        range("vessel.motion_rate_hz", v.motion_rate_hz, 1.0, 1e4)?;
        if v.rao_file.is_some() && v.motion_file.is_some() {
            return Err(ScenarioError::new(
                "vessel.motion_file",
                "give either rao_file or motion_file, not both",
            ));
        }
        if v.rao_csv.is_some() && (v.rao_file.is_some() || v.motion_file.is_some()) {
            return Err(ScenarioError::new(
                "vessel.rao_csv",
                "give one of rao_csv, rao_file and motion_file",
            ));
        }
        Ok(())
    }

    /// The parked pose, the crane loop's bounds (tac-control's) and the servos.
    fn validate_crane(&self) -> Result<(), ScenarioError> {
        for (j, b) in self.crane.beta_deg.iter().enumerate() {
            range(&format!("crane.beta_deg[{j}]"), *b, -360.0, 360.0)?;
        }
        let cr = &self.crane;
        // The loop's own bounds are tac-control's (`CraneLoop::validate`, in radians), checked
        // whether or not the crane is in the loop; the parked pose must lie within them.
        cr.loop_config().validate().map_err(|e| cr.loop_error(e))?;
        for j in 0..3 {
            if cr.in_loop {
                let b = self.crane.beta_deg[j];
                range(
                    &format!("crane.beta_deg[{j}]"),
                    b,
                    cr.loop_min_deg[j],
                    cr.loop_max_deg[j],
                )?;
            }
        }
        range("crane.servo_time", cr.servo_time, 0.0, 10.0)?;
        Ok(())
    }

    /// The crane's path: times increasing, angles within a turn.
    fn validate_path(&self) -> Result<(), ScenarioError> {
        let mut last = f64::NEG_INFINITY;
        for (i, p) in self.crane.path.iter().enumerate() {
            range(&format!("crane.path[{i}].t"), p.t, 0.0, 1e6)?;
            if p.t <= last {
                return Err(ScenarioError::new(
                    format!("crane.path[{i}].t"),
                    format!("{} must be later than the previous point's {last}", p.t),
                ));
            }
            last = p.t;
            for (j, b) in p.beta_deg.iter().enumerate() {
                range(&format!("crane.path[{i}].beta_deg[{j}]"), *b, -360.0, 360.0)?;
            }
        }
        Ok(())
    }

    /// The control rate and the plant's motors.
    fn validate_rate_and_motor(&self) -> Result<(), ScenarioError> {
        let count =
            |key: &str, v: usize, lo: usize, hi: usize| range(key, v as f64, lo as f64, hi as f64);
        let c = &self.control;
        // Bounds of rate_hz itself are the controller's (its dt); it must be positive here
        // because the sensors and the output are set against it.
        if !(c.rate_hz.is_finite() && c.rate_hz > 0.0) {
            return Err(ScenarioError::new(
                "control.rate_hz",
                format!(
                    "{} Hz: the control rate must be a positive number",
                    num(c.rate_hz)
                ),
            ));
        }
        let m = &self.motor;
        if let Some(r) = m.rate_limit {
            range("motor.rate_limit", r, 1e-3, 1e3)?;
        }
        count("motor.substeps", m.substeps as usize, 1, 1000)?;
        Ok(())
    }

    /// The MRU's rate, delay, noise, lever arm and mounting.
    fn validate_sensors(&self) -> Result<(), ScenarioError> {
        let c = &self.control;
        let s = &self.sensors;
        if let Some(r) = s.mru_rate_hz {
            range("sensors.mru_rate_hz", r, 0.1, c.rate_hz)?;
        }
        range("sensors.delay", s.delay, 0.0, 10.0)?;
        let n = &s.noise;
        range("sensors.noise.horizontal_m", n.horizontal_m, 0.0, 10.0)?;
        range("sensors.noise.heave_m", n.heave_m, 0.0, 10.0)?;
        range("sensors.noise.roll_pitch_deg", n.roll_pitch_deg, 0.0, 10.0)?;
        range("sensors.noise.yaw_deg", n.yaw_deg, 0.0, 10.0)?;
        range("sensors.noise.velocity_m_s", n.velocity_m_s, 0.0, 10.0)?;
        range("sensors.noise.rate_deg_s", n.rate_deg_s, 0.0, 100.0)?;
        for (i, &x) in s.mru_lever_arm_m.iter().enumerate() {
            range(&format!("sensors.mru_lever_arm_m[{i}]"), x, -500.0, 500.0)?;
        }
        for (i, &x) in s.mru_mounting_deg.iter().enumerate() {
            range(&format!("sensors.mru_mounting_deg[{i}]"), x, -180.0, 180.0)?;
        }
        Ok(())
    }

    /// Each fault event, and what is recorded.
    fn validate_faults_and_output(&self) -> Result<(), ScenarioError> {
        let c = &self.control;
        for (i, f) in self.faults.iter().enumerate() {
            range(&format!("faults[{i}].start"), f.start, 0.0, 1e6)?;
            range(&format!("faults[{i}].duration"), f.duration, 0.0, 1e6)?;
            f.check(&format!("faults[{i}]"))?;
        }
        range("output.series_hz", self.output.series_hz, 0.0, c.rate_hz)?;
        if let Some([a, b]) = self.output.plot_window {
            range("output.plot_window[0]", a, 0.0, self.duration)?;
            range("output.plot_window[1]", b, a, self.duration)?;
        }
        Ok(())
    }
}

impl Fault {
    /// The fields each kind needs, and no others; `at` is its key (`faults[2]`).
    fn check(&self, at: &str) -> Result<(), ScenarioError> {
        let err =
            |field: &str, message: &str| Err(ScenarioError::new(format!("{at}.{field}"), message));
        let k = self.kind;
        if !k.is_encoder() {
            if self.joint.is_some() || self.offset_deg.is_some() {
                let field = if self.joint.is_some() {
                    "joint"
                } else {
                    "offset_deg"
                };
                return err(
                    field,
                    "joint and offset_deg belong to the encoder-* faults only",
                );
            }
            return match (k, self.channel, self.bias) {
                (FaultKind::Bias, Some(_), Some(b)) => range(&format!("{at}.bias"), b, -1e3, 1e3),
                (FaultKind::Bias, None, _) => err(
                    "channel",
                    "a bias fault needs a channel (x, y, z, roll, pitch, yaw)",
                ),
                (FaultKind::Bias, _, None) => err("bias", "a bias fault needs a bias value"),
                (_, Some(_), _) | (_, _, Some(_)) => {
                    err("channel", "channel and bias belong to bias faults only")
                }
                _ => Ok(()),
            };
        }
        if self.channel.is_some() || self.bias.is_some() {
            return err("channel", "channel and bias belong to bias faults only");
        }
        match (k, self.joint) {
            (FaultKind::EncoderDropout, Some(_)) => {
                return err(
                    "joint",
                    "an encoder dropout freezes all three joints (one sample counter): no joint",
                );
            }
            (_, Some(j)) if !(1..=3).contains(&j) => {
                return err("joint", &format!("joint = {j}: must be 1, 2 or 3"));
            }
            _ => {}
        }
        let needs_offset = matches!(k, FaultKind::EncoderOffset | FaultKind::EncoderSpike);
        match (needs_offset, self.offset_deg) {
            (true, Some(o)) => range(&format!("{at}.offset_deg"), o, -1e6, 1e6),
            (true, None) => err(
                "offset_deg",
                "this encoder fault needs offset_deg (degrees)",
            ),
            (false, Some(_)) => err(
                "offset_deg",
                "offset_deg belongs to encoder-offset and encoder-spike only",
            ),
            (false, None) => Ok(()),
        }
    }
}

impl Scenario {
    /// The `[load]` keys, the wire-angle sensor's, and that anti-sway has a load to damp.
    fn validate_load(&self) -> Result<(), ScenarioError> {
        let s = &self.sensors;
        range("sensors.sway_noise_deg", s.sway_noise_deg, 0.0, 10.0)?;
        range("sensors.sway_delay", s.sway_delay, 0.0, 1.0)?;
        let Some(l) = &self.load else {
            if self.control.anti_sway {
                return Err(ScenarioError::new(
                    "control.anti_sway",
                    "the load-aware mode needs a [load] to damp",
                ));
            }
            return Ok(());
        };
        range("load.mass_kg", l.mass_kg, 1.0, 1e6)?;
        range("load.length_m", l.length_m, 0.5, 300.0)?;
        if let Some(t) = l.target_length_m {
            range("load.target_length_m", t, 0.5, 300.0)?;
        }
        for (j, a) in l.initial_sway_deg.iter().enumerate() {
            range(&format!("load.initial_sway_deg[{j}]"), *a, -60.0, 60.0)?;
        }
        range("load.winch_rate_m_s", l.winch_rate_m_s, 1e-3, 10.0)?;
        range("load.winch_accel_m_s2", l.winch_accel_m_s2, 1e-3, 10.0)?;
        range("load.wire_ea_n", l.wire_ea_n, 1e3, 1e11)?;
        range("load.wire_damping", l.wire_damping, 0.0, 1.0)?;
        range("load.wind_speed_m_s", l.wind_speed_m_s, 0.0, 60.0)?;
        range("load.wind_to_deg", l.wind_to_deg, -360.0, 360.0)?;
        range("load.drag_area_m2", l.drag_area_m2, 0.0, 1e3)
    }
}
