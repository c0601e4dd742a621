//! Reading and checking a scenario. Each bound lives with what it bounds: the controller's in
//! `ControllerConfig::validate`, the sea's in the spectrum, spreading and discretisation
//! constructors of tac-sea, the plant motor's in `MotorModel::validate`; only what belongs to
//! the scenario itself (duration, vessel, crane path, sensors, faults, output) is checked here.
//! Every error names the dotted key (`sea.hs`, `control.gains.kp`, `faults[2].bias`).

use crate::scenario::{Fault, FaultKind, Scenario};
use std::path::Path;
use tac_control::{ConfigError, ControllerConfig, CraneActuators, CraneLoop, Prepared};
use tac_kinematics::workspace::table4;
use tac_sea::SeaStateError;

/// Why a scenario was refused: where (the file and line, when it came from one), the key
/// (dotted path, e.g. `sea.hs`, `faults[2].bias`; empty for a syntax error) and what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    /// The scenario file, or empty for a scenario built in code.
    pub file: String,
    /// The 1-based line (and column) of the key in the file, when it is set there.
    pub line: Option<(usize, usize)>,
    /// The offending key; empty for a TOML syntax error.
    pub key: String,
    /// What is wrong, with the bound.
    pub message: String,
}

impl core::fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match (self.file.is_empty(), self.line) {
            (false, Some((l, c))) => write!(f, "{}:{l}:{c}: ", self.file)?,
            (false, None) => write!(f, "{}: ", self.file)?,
            (true, _) => {}
        }
        if self.key.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "scenario key `{}`: {}", self.key, self.message)
        }
    }
}

impl std::error::Error for ScenarioError {}

impl ScenarioError {
    /// An error of the scenario key `key` (e.g. `sea.hs`), without a file position.
    pub fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            file: String::new(),
            line: None,
            key: key.into(),
            message: message.into(),
        }
    }

    /// The error placed in the file `name` of text `text`: at `span` if known, else where its
    /// key is set (if it is).
    fn at(mut self, name: &str, text: &str, span: Option<core::ops::Range<usize>>) -> Self {
        self.file = name.to_string();
        self.line = span
            .map(|s| s.start)
            .or_else(|| key_offset(text, &self.key))
            .map(|o| line_col(text, o));
        self
    }
}

/// The byte offset where `key` (dotted, with `[i]` indices) is set in the TOML `text`, or,
/// for a key that is missing, where the deepest table holding it is.
fn key_offset(text: &str, key: &str) -> Option<usize> {
    use toml::de::{DeTable, DeValue};
    if key.is_empty() {
        return None;
    }
    let root = DeTable::parse(text).ok()?;
    let mut table = root.get_ref();
    let mut offset = None;
    let mut segments = key.split('.').peekable();
    while let Some(seg) = segments.next() {
        let (name, index) = match seg.split_once('[') {
            Some((n, rest)) => (n, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (seg, None),
        };
        let Some((k, mut v)) = table.iter().find(|(k, _)| k.get_ref().as_ref() == name) else {
            return offset;
        };
        offset = Some(k.span().start);
        if let Some(i) = index {
            let DeValue::Array(a) = v.get_ref() else {
                return offset;
            };
            let Some(item) = a.get(i) else {
                return offset;
            };
            v = item;
            offset = Some(v.span().start);
        }
        match v.get_ref() {
            DeValue::Table(t) if segments.peek().is_some() => table = t,
            _ => return offset,
        }
    }
    offset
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
/// model is the plant's `[motor.model]`, the rest sits under `[control]`.
fn controller_key(field: &str) -> String {
    let crane = |f: &str| {
        f.replace("crane_loop.rate_max", "crane.rate_limit_deg_s")
            .replace("crane_loop.accel_max", "crane.accel_limit_deg_s2")
            .replace("crane_loop.beta_min", "crane.loop_min_deg")
            .replace("crane_loop.beta_max", "crane.loop_max_deg")
            .replace("crane_loop.", "crane.")
    };
    match (field, field.strip_prefix("motor.")) {
        ("dt", _) => "control.rate_hz".into(),
        (_, Some(m)) => format!("motor.model.{m}"),
        (f, None) if f.starts_with("crane_loop.") => crane(f),
        (f, None) => format!("control.{f}"),
    }
}

pub(crate) fn sea_error(prefix: &str, e: SeaStateError) -> ScenarioError {
    let SeaStateError::OutOfRange { field, .. } = e;
    ScenarioError::new(format!("{prefix}{field}"), e.to_string())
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

/// A number for a message: plain where that is short, else in exponent form (regression:
/// `rate_hz = -5` printed its bounds as 300 digits each).
pub(crate) fn num(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e9).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The line (1-based) and column of a byte offset.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before
        .rfind('\n')
        .map_or(before.len(), |i| before.len() - i - 1)
        + 1;
    (line, col)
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

    /// The MRU's wire (`sensors.protocol`), the sensor's mounting and the predictor's set-up,
    /// as `tac run` reads them; `None` for the ideal MRU.
    pub fn mru_wire(
        &self,
    ) -> Option<(tac_io::Wire, tac_io::Mounting, tac_io::PredictorConfig<f64>)> {
        crate::mru_link::wire_setup(&self.sensors, self.vessel.heading_deg.to_radians())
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
        let cr = &self.crane;
        cfg.crane_loop = cr.in_loop.then(|| CraneLoop {
            actuators: CraneActuators {
                rate_max: cr.rate_limit_deg_s.map(f64::to_radians),
                accel_max: cr.accel_limit_deg_s2.map(f64::to_radians),
                beta_min: cr.loop_min_deg.map(f64::to_radians),
                beta_max: cr.loop_max_deg.map(f64::to_radians),
            },
            recentre_time: cr.recentre_time,
            rate_damping: cr.rate_damping,
            x_d: table4::X_D,
        });
        // The MRU's own sample interval is not staleness.
        let every = u32::try_from(self.mru_every()).unwrap_or(u32::MAX);
        cfg.faults.stale_ticks = cfg.faults.stale_ticks.max(every.saturating_mul(3));
        cfg.prepare().map_err(|e| {
            let key = controller_key(config_field(&e));
            let message = if key == "control.rate_hz" {
                format!("gives the controller's {e}")
            } else {
                e.to_string()
            };
            ScenarioError::new(key, message)
        })
    }

    /// Checks every value; the error names the first bad key and its bound.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        self.validate_own()?;
        self.sea.sea_state()?;
        self.sea.discretisation()?;
        self.motor
            .model
            .validate()
            .map_err(|e| config_error("motor.model.", e))?;
        self.controller()?;
        Ok(())
    }

    /// The checks of the scenario's own keys (those no constructor elsewhere checks).
    fn validate_own(&self) -> Result<(), ScenarioError> {
        let count =
            |key: &str, v: usize, lo: usize, hi: usize| range(key, v as f64, lo as f64, hi as f64);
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
        let sea = &self.sea;
        range("sea.heading_deg", sea.heading_deg, -360.0, 360.0)?;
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
        for (j, b) in self.crane.beta_deg.iter().enumerate() {
            range(&format!("crane.beta_deg[{j}]"), *b, -360.0, 360.0)?;
        }
        let cr = &self.crane;
        for j in 0..3 {
            range(
                &format!("crane.rate_limit_deg_s[{j}]"),
                cr.rate_limit_deg_s[j],
                1e-3,
                57.0,
            )?;
            range(
                &format!("crane.accel_limit_deg_s2[{j}]"),
                cr.accel_limit_deg_s2[j],
                1e-3,
                570.0,
            )?;
        }
        for j in 0..3 {
            range(
                &format!("crane.loop_min_deg[{j}]"),
                cr.loop_min_deg[j],
                -360.0,
                360.0,
            )?;
            range(
                &format!("crane.loop_max_deg[{j}]"),
                cr.loop_max_deg[j],
                cr.loop_min_deg[j] + 1e-3,
                360.0,
            )?;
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
        range("crane.recentre_time", cr.recentre_time, 0.05, 600.0)?;
        range("crane.rate_damping", cr.rate_damping, 0.0, 10.0)?;
        self.validate_load()?;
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
