//! A running FMU, whatever the FMI version: the variables' values, the phase of the FMI state
//! machine, and the model behind them, built from the scenario in the FMU's resources with its
//! parameters applied (by the scenario's own checks, so a bad parameter is named as a scenario
//! key is).
//!
//! - **Controller**: tac-control's prepared controller and state. It starts idle, holding the
//!   joints at the home pose (as `tac simulate` does). A step of `dt` (the scenario's control
//!   period; no other step is accepted) runs one control tick on the inputs set at the step's
//!   start; its outputs are the commands for the step.
//! - **Plant**: tac-sim's `Simulation` driven by halves (`sense`, then `actuate` with the
//!   commands). Its outputs at a communication point are the sensors and the truth there; a
//!   step of n `dt` applies the commands set at its start for n ticks.
//!
//! So a master that steps the controller, then gives its commands to the plant and steps it
//! (Gauss-Seidel, step `dt`), runs the loop of `tac simulate` tick for tick.

use crate::vars::{self, Causality, Kind, Ty, Var};
use std::path::{Path, PathBuf};
use tac_control::{Command, Inputs, LoadInput, Prepared, State};
use tac_kinematics::workspace::table4;
use tac_sim::{Scenario, Sensed, Simulation};

/// Where a model is in the FMI state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Instantiated: parameters and inputs may be set.
    Instantiated,
    /// Initialisation mode.
    Initialization,
    /// Stepping.
    Step,
    /// Terminated (or the plant's scenario ran out).
    Terminated,
}

enum Runtime {
    Controller {
        prepared: Box<Prepared<'static, f64>>,
        state: Box<State<f64>>,
    },
    Plant(Box<Simulation>),
}

/// The outcome of a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stepped {
    /// Done.
    Done,
    /// The plant's scenario ended before the step did (its outputs are the last tick's).
    Ended,
}

/// One instance of an FMU.
pub struct Model {
    kind: Kind,
    scenario: Scenario,
    vars: Vec<Var>,
    values: Vec<f64>,
    phase: Phase,
    runtime: Option<Runtime>,
    /// The control period, s.
    dt: f64,
    time: f64,
    stop_time: Option<f64>,
}

/// The scenario in an FMU's resources folder (`scenario.toml`), its relative files (RAO
/// tables) read from there.
pub fn scenario_in(resources: &Path) -> Result<Scenario, String> {
    Scenario::from_file(&resources.join("scenario.toml")).map_err(|e| e.to_string())
}

/// The joint angles at the home pose p_h^t = [x_d, 0, 0] (where `tac simulate` starts them).
pub fn alpha_home(scenario: &Scenario) -> Result<[f64; 3], String> {
    let prepared = scenario.controller().map_err(|e| e.to_string())?;
    let cfg = prepared.config();
    let home = cfg.home(table4::X_D).map_err(|e| e.to_string())?;
    Ok(cfg.geometry.ipk(&home).map_err(|e| e.to_string())?.into())
}

impl Model {
    /// A model of `kind` from the scenario in `resources`.
    pub fn new(kind: Kind, resources: &Path) -> Result<Self, String> {
        let scenario = scenario_in(resources)?;
        let vars = vars::variables(kind, &scenario, alpha_home(&scenario)?);
        let values = vars.iter().map(|v| v.start).collect();
        Ok(Self {
            kind,
            dt: 1.0 / scenario.control.rate_hz,
            scenario,
            vars,
            values,
            phase: Phase::Instantiated,
            runtime: None,
            time: 0.0,
            stop_time: None,
        })
    }

    /// Its phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The variable behind a value reference, if it has the type asked for.
    fn var(&self, vr: u32, ty: Ty) -> Result<&Var, String> {
        let v = self
            .vars
            .get(vr as usize)
            .ok_or_else(|| format!("no variable with value reference {vr}"))?;
        let same = v.ty == ty || (v.ty == Ty::Counter && ty == Ty::Int);
        if same {
            Ok(v)
        } else {
            Err(format!(
                "{} (value reference {vr}) is {:?}, not {ty:?}",
                v.name, v.ty
            ))
        }
    }

    /// The value of `vr` (a plant asked in initialisation mode is built first, so that its
    /// outputs are those at the start).
    pub fn get(&mut self, vr: u32, ty: Ty) -> Result<f64, String> {
        self.var(vr, ty)?;
        if self.kind == Kind::Plant && self.phase == Phase::Initialization && self.runtime.is_none()
        {
            self.build()?;
        }
        Ok(if vr == 0 {
            self.time
        } else {
            self.values[vr as usize]
        })
    }

    /// Sets `vr`: a parameter until the model is built, an input until it terminates. An
    /// input may be NaN (the controller's fault checks see it); a parameter must be finite,
    /// an integer or boolean whole.
    pub fn set(&mut self, vr: u32, ty: Ty, value: f64) -> Result<(), String> {
        let v = self.var(vr, ty)?;
        match v.causality {
            Causality::Parameter if self.runtime.is_some() || self.phase == Phase::Terminated => {
                return Err(format!(
                    "{} is a fixed parameter: set it before the model is built (initialisation mode)",
                    v.name
                ));
            }
            Causality::Parameter if !value.is_finite() => {
                return Err(format!("{} = {value}: must be finite", v.name));
            }
            Causality::Input if self.phase == Phase::Terminated => {
                return Err(format!("{}: the model has terminated", v.name));
            }
            Causality::Parameter | Causality::Input => {}
            Causality::Output | Causality::Independent => {
                return Err(format!(
                    "{} is an {:?}: it cannot be set",
                    v.name, v.causality
                ));
            }
        }
        // A counter set as FMI 2.0's Integer keeps its 32 bits.
        let value = if v.ty == Ty::Counter && value < 0.0 {
            value + 4_294_967_296.0
        } else {
            value
        };
        self.values[vr as usize] = value;
        Ok(())
    }

    /// Enters initialisation mode at `start_time` (s), the run to end at `stop_time`.
    pub fn enter_initialization(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), String> {
        if self.phase != Phase::Instantiated {
            return Err(format!("initialisation mode entered from {:?}", self.phase));
        }
        if !start_time.is_finite() || stop_time.is_some_and(|s| !(s > start_time)) {
            return Err(format!(
                "start time {start_time} s, stop time {stop_time:?}: not a run"
            ));
        }
        self.time = start_time;
        self.stop_time = stop_time;
        self.phase = Phase::Initialization;
        Ok(())
    }

    /// Leaves initialisation mode: the model is built (if it was not yet).
    pub fn exit_initialization(&mut self) -> Result<(), String> {
        if self.phase != Phase::Initialization {
            return Err(format!("initialisation mode left from {:?}", self.phase));
        }
        if self.runtime.is_none() {
            self.build()?;
        }
        self.phase = Phase::Step;
        Ok(())
    }

    /// The scenario with the parameters' values, checked as a scenario file is.
    fn parametrised(&self) -> Result<Scenario, String> {
        let mut table: toml::Table =
            toml::from_str(&self.scenario.to_toml()).map_err(|e| e.to_string())?;
        let first = vars::layout(self.kind).parameters;
        for (k, &(key, ty, ..)) in vars::parameters(self.kind).iter().enumerate() {
            let x = self.values[first + k];
            let value = match ty {
                Ty::Bool => toml::Value::Boolean(x != 0.0),
                Ty::Int | Ty::Counter => {
                    if x.fract() != 0.0 || x < 0.0 {
                        return Err(format!("{key} = {x}: a whole number >= 0"));
                    }
                    toml::Value::Integer(x as i64)
                }
                Ty::Real => toml::Value::Float(x),
            };
            let mut parts: Vec<&str> = key.split('.').collect();
            let last = parts.pop().unwrap_or_default();
            let mut t = &mut table;
            for p in parts {
                t = t
                    .get_mut(p)
                    .and_then(toml::Value::as_table_mut)
                    .ok_or_else(|| format!("{key}: no table `{p}` in the scenario"))?;
            }
            t.insert(last.to_string(), value);
        }
        if let (Kind::Plant, Some(stop)) = (self.kind, self.stop_time) {
            // The run lasts to the stop time (the master's), a tick past it; the settle time
            // (before tac-sim's metrics start, which the FMU does not report) within it.
            let duration = stop - self.time + self.dt;
            table.insert("duration".into(), toml::Value::Float(duration));
            let settle = table
                .get("settle")
                .and_then(toml::Value::as_float)
                .unwrap_or(0.0);
            table.insert("settle".into(), toml::Value::Float(settle.min(duration)));
        }
        let text = toml::to_string(&table).map_err(|e| e.to_string())?;
        let mut s =
            Scenario::from_toml("the FMU's parameters", &text).map_err(|e| e.to_string())?;
        s.base_dir = self.scenario.base_dir.clone();
        Ok(s)
    }

    fn build(&mut self) -> Result<(), String> {
        let s = self.parametrised()?;
        let l = vars::layout(self.kind);
        match self.kind {
            Kind::Controller => {
                let prepared = s.controller().map_err(|e| e.to_string())?;
                let state = prepared
                    .state_at(alpha_home(&s)?)
                    .map_err(|e| e.to_string())?;
                self.values[l.commands..l.commands + 3].copy_from_slice(&state.last_command());
                self.runtime = Some(Runtime::Controller {
                    prepared: Box::new(prepared),
                    state: Box::new(state),
                });
            }
            Kind::Plant => {
                let mut sim = s.resolve().map_err(|e| e.to_string())?;
                let first = sim.sense().map_err(|e| e.to_string())?;
                let first = first.ok_or("the scenario has no tick")?;
                self.put_sensed(&first);
                self.runtime = Some(Runtime::Plant(Box::new(sim)));
            }
        }
        Ok(())
    }

    /// A step from `t` (the current time, to 1e-9 s) of `h` s.
    pub fn step(&mut self, t: f64, h: f64) -> Result<Stepped, String> {
        if self.phase != Phase::Step {
            return Err(format!("a step in {:?}", self.phase));
        }
        if !((t - self.time).abs() <= 1e-9 * t.abs().max(1.0)) {
            return Err(format!(
                "a step from t = {t} s, but the model is at {} s",
                self.time
            ));
        }
        let n = (h / self.dt).round();
        if !(n >= 1.0 && (n * self.dt - h).abs() <= 1e-9 * h.max(self.dt))
            || (self.kind == Kind::Controller && n != 1.0)
        {
            return Err(format!(
                "a step of {h} s: the {} steps by {} s{}",
                self.kind.model_name(),
                self.dt,
                if self.kind == Kind::Plant {
                    " or a whole number of them"
                } else {
                    " (its control period)"
                }
            ));
        }
        let l = vars::layout(self.kind);
        let mut ended = false;
        match self.runtime.as_mut() {
            Some(Runtime::Controller { prepared, state }) => {
                let inputs = inputs_of(&self.values[l.signals..l.signals + vars::SIGNALS.len()])?;
                let out = prepared.process(state, &inputs);
                let c = &mut self.values[l.commands..l.commands + 6];
                c[..3].copy_from_slice(&out.u_alpha);
                c[3..].copy_from_slice(&out.beta_dot_cmd);
                let s = &out.status;
                let x = &mut self.values[l.extra..l.extra + vars::STATUS.len()];
                x[0] = f64::from(s.mode.code());
                x[1] = f64::from(s.faults.bits());
                x[2] = s.saturated_by;
                x[3] = s.workspace_distance;
                x[4..7].copy_from_slice(&out.alpha_ref);
                x[7..10].copy_from_slice(&out.p_ref_t);
                x[10] = f64::from(u8::from(s.crane.active));
            }
            Some(Runtime::Plant(sim)) => {
                let c = &self.values[l.commands..l.commands + 6];
                let (u, bd) = ([c[0], c[1], c[2]], [c[3], c[4], c[5]]);
                let mut last = None;
                for _ in 0..n as u64 {
                    sim.actuate(&u, &bd);
                    match sim.sense().map_err(|e| e.to_string())? {
                        Some(s) => last = Some(s),
                        None => {
                            ended = true;
                            break;
                        }
                    }
                }
                if let Some(s) = last {
                    self.put_sensed(&s);
                }
            }
            None => return Err("the model was not built".into()),
        }
        self.time = t + h;
        if ended {
            self.phase = Phase::Terminated;
            return Ok(Stepped::Ended);
        }
        Ok(Stepped::Done)
    }

    /// The plant's outputs from a tick's sensing.
    fn put_sensed(&mut self, s: &Sensed) {
        let l = vars::layout(Kind::Plant);
        put_inputs(
            &mut self.values[l.signals..l.signals + vars::SIGNALS.len()],
            &s.inputs,
        );
        let x = &mut self.values[l.extra..l.extra + vars::TRUTH.len()];
        x[0] = s.e_c_n().norm();
        x[1] = s.e_s_n().norm();
        x[2..5].copy_from_slice(&s.p_c_n);
        x[5..8].copy_from_slice(&s.p_s_n);
        x[8..11].copy_from_slice(&s.alpha);
    }

    /// Ends the run.
    pub fn terminate(&mut self) -> Result<(), String> {
        match self.phase {
            Phase::Step | Phase::Terminated => {
                self.phase = Phase::Terminated;
                Ok(())
            }
            p => Err(format!("terminate in {p:?}")),
        }
    }

    /// Back to the state after instantiation: every value at its start, the model unbuilt.
    pub fn reset(&mut self) {
        self.values = self.vars.iter().map(|v| v.start).collect();
        self.runtime = None;
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        self.stop_time = None;
    }
}

/// The resources folder of an FMU from FMI 2.0's URI (`file:///path`, `file:/path`, with
/// %-escapes) or FMI 3.0's path.
pub fn resources_path(location: &str) -> PathBuf {
    let Some(rest) = location.strip_prefix("file:") else {
        return PathBuf::from(location);
    };
    let rest = rest.strip_prefix("//localhost").unwrap_or(rest);
    let rest = rest.strip_prefix("//").unwrap_or(rest);
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match (
            bytes[i],
            bytes.get(i + 1).copied().and_then(hex),
            bytes.get(i + 2).copied().and_then(hex),
        ) {
            (b'%', Some(h), Some(l)) => {
                out.push((h * 16 + l) as u8);
                i += 3;
            }
            (b, ..) => {
                out.push(b);
                i += 1;
            }
        }
    }
    PathBuf::from(String::from_utf8_lossy(&out).into_owned())
}

/// The controller's inputs from the signals' values.
fn inputs_of(v: &[f64]) -> Result<Inputs<f64>, String> {
    let three = |i: usize| [v[i], v[i + 1], v[i + 2]];
    let code = v[23];
    let command = match (code == code.trunc()).then_some(code as i64) {
        Some(0) => Command::Off,
        Some(1) => Command::HoldHere,
        Some(2) => Command::Track(three(24)),
        Some(3) => Command::Follow {
            p_d_n: three(24),
            v_d_n: three(27),
        },
        _ => {
            return Err(format!(
                "command = {code}: one of 0 off, 1 hold here, 2 track, 3 follow"
            ));
        }
    };
    Ok(Inputs {
        eta: [v[0], v[1], v[2], v[3], v[4], v[5]],
        nu: [v[6], v[7], v[8], v[9], v[10], v[11]],
        mru_sequence: v[12] as u32,
        beta: three(13),
        beta_dot: three(16),
        alpha: three(19),
        encoder_sequence: v[22] as u32,
        command,
        load: (v[30] != 0.0).then_some(LoadInput {
            angles: [v[31], v[32]],
            length: v[33],
        }),
    })
}

/// The signals' values from the controller's inputs (the plant's sensor outputs).
fn put_inputs(v: &mut [f64], i: &Inputs<f64>) {
    v[..6].copy_from_slice(&i.eta);
    v[6..12].copy_from_slice(&i.nu);
    v[12] = f64::from(i.mru_sequence);
    v[13..16].copy_from_slice(&i.beta);
    v[16..19].copy_from_slice(&i.beta_dot);
    v[19..22].copy_from_slice(&i.alpha);
    v[22] = f64::from(i.encoder_sequence);
    let zero = [0.0; 3];
    let (code, p, vel) = match i.command {
        Command::Off => (0.0, zero, zero),
        Command::HoldHere => (1.0, zero, zero),
        Command::Track(p) => (2.0, p, zero),
        Command::Follow { p_d_n, v_d_n } => (3.0, p_d_n, v_d_n),
    };
    v[23] = code;
    v[24..27].copy_from_slice(&p);
    v[27..30].copy_from_slice(&vel);
    match i.load {
        Some(l) => {
            v[30] = 1.0;
            v[31..33].copy_from_slice(&l.angles);
            v[33] = l.length;
        }
        None => v[30..34].copy_from_slice(&[0.0; 4]),
    }
}
