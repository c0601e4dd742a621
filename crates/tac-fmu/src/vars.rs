//! The FMUs' variables, in one table per model: their value references are their places in it
//! (0 is `time`). The model description (`description.rs`) and the running model (`model.rs`)
//! both read this table, so the XML and the library cannot disagree.
//!
//! Between the two FMUs: the plant's sensor outputs are the controller's inputs, one for one
//! and in the same order ([`SIGNALS`]: tac-control's `Inputs`), and the controller's command
//! outputs are the plant's inputs ([`COMMANDS`]).

use tac_sim::Scenario;

/// Which FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The controller (tac-control's step, the scenario's settings).
    Controller,
    /// The plant (tac-sim: sea, vessel, crane, the TAC's motors, load, sensors).
    Plant,
}

impl Kind {
    /// The FMU's model identifier (its shared library's name).
    pub fn model_identifier(self) -> &'static str {
        match self {
            Kind::Controller => "tac_controller",
            Kind::Plant => "tac_plant",
        }
    }

    /// The model's name.
    pub fn model_name(self) -> &'static str {
        match self {
            Kind::Controller => "tac-controller",
            Kind::Plant => "tac-plant",
        }
    }
}

/// A variable's type (FMI 2.0 / 3.0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    /// Real / Float64.
    Real,
    /// Integer / Int32.
    Int,
    /// Integer (wrapping) / UInt32: the sensors' sequence counters.
    Counter,
    /// Boolean.
    Bool,
}

/// A variable's causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// The independent variable, time.
    Independent,
    /// A fixed parameter: set before the model is built (initialisation mode at the latest).
    Parameter,
    /// An input.
    Input,
    /// An output.
    Output,
}

/// One variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Var {
    /// Its name (a scenario key for parameters).
    pub name: &'static str,
    /// Type.
    pub ty: Ty,
    /// Causality.
    pub causality: Causality,
    /// SI unit (`""` for none).
    pub unit: &'static str,
    /// Start value (parameters and inputs).
    pub start: f64,
    /// What it is.
    pub description: &'static str,
}

/// (name, type, unit, description) of a signal or command.
type Entry = (&'static str, Ty, &'static str, &'static str);

/// tac-control's `Inputs`, flattened: the plant's sensor outputs and the controller's inputs.
pub const SIGNALS: [Entry; 34] = [
    (
        "eta_x",
        Ty::Real,
        "m",
        "vessel position x in {n} as the MRU link gives it (eq. 35)",
    ),
    ("eta_y", Ty::Real, "m", "vessel position y in {n}"),
    (
        "eta_z",
        Ty::Real,
        "m",
        "vessel position z (heave, down) in {n}",
    ),
    ("eta_phi", Ty::Real, "rad", "vessel roll"),
    ("eta_theta", Ty::Real, "rad", "vessel pitch"),
    ("eta_psi", Ty::Real, "rad", "vessel heading"),
    ("nu_u", Ty::Real, "m/s", "vessel surge velocity in {b}"),
    ("nu_v", Ty::Real, "m/s", "vessel sway velocity in {b}"),
    ("nu_w", Ty::Real, "m/s", "vessel heave velocity in {b}"),
    ("nu_p", Ty::Real, "rad/s", "vessel roll rate in {b}"),
    ("nu_q", Ty::Real, "rad/s", "vessel pitch rate in {b}"),
    ("nu_r", Ty::Real, "rad/s", "vessel yaw rate in {b}"),
    (
        "mru_sequence",
        Ty::Counter,
        "",
        "MRU sample counter (unchanged: stale)",
    ),
    ("beta_1", Ty::Real, "rad", "crane slew angle"),
    ("beta_2", Ty::Real, "rad", "crane boom (luff) angle"),
    ("beta_3", Ty::Real, "rad", "crane jib angle"),
    ("beta_dot_1", Ty::Real, "rad/s", "crane slew rate"),
    ("beta_dot_2", Ty::Real, "rad/s", "crane boom rate"),
    ("beta_dot_3", Ty::Real, "rad/s", "crane jib rate"),
    (
        "alpha_1",
        Ty::Real,
        "rad",
        "TAC joint 1 angle as the encoder reads it",
    ),
    (
        "alpha_2",
        Ty::Real,
        "rad",
        "TAC joint 2 angle as the encoder reads it",
    ),
    (
        "alpha_3",
        Ty::Real,
        "rad",
        "TAC joint 3 angle as the encoder reads it",
    ),
    (
        "encoder_sequence",
        Ty::Counter,
        "",
        "encoder sample counter",
    ),
    (
        "command",
        Ty::Int,
        "",
        "0 off, 1 hold here, 2 track p_d_n, 3 follow p_d_n at v_d_n",
    ),
    ("p_d_n_x", Ty::Real, "m", "TCP target x in {n}"),
    ("p_d_n_y", Ty::Real, "m", "TCP target y in {n}"),
    ("p_d_n_z", Ty::Real, "m", "TCP target z in {n}"),
    (
        "v_d_n_x",
        Ty::Real,
        "m/s",
        "TCP target velocity x in {n} (follow)",
    ),
    ("v_d_n_y", Ty::Real, "m/s", "TCP target velocity y in {n}"),
    ("v_d_n_z", Ty::Real, "m/s", "TCP target velocity z in {n}"),
    (
        "load_present",
        Ty::Bool,
        "",
        "a load hangs and the wire sensors read it",
    ),
    (
        "load_angle_y",
        Ty::Real,
        "rad",
        "wire angle at the TCP from -x_t towards y_t",
    ),
    (
        "load_angle_z",
        Ty::Real,
        "rad",
        "wire angle at the TCP from -x_t towards z_t",
    ),
    ("load_length", Ty::Real, "m", "wire length (winch payout)"),
];

/// The controller's commands: its outputs and the plant's inputs.
pub const COMMANDS: [Entry; 6] = [
    (
        "u_alpha_1",
        Ty::Real,
        "rad",
        "motor command of TAC joint 1 (eq. 57)",
    ),
    ("u_alpha_2", Ty::Real, "rad", "motor command of TAC joint 2"),
    ("u_alpha_3", Ty::Real, "rad", "motor command of TAC joint 3"),
    (
        "beta_dot_cmd_1",
        Ty::Real,
        "rad/s",
        "crane slew rate command (crane in the loop)",
    ),
    (
        "beta_dot_cmd_2",
        Ty::Real,
        "rad/s",
        "crane boom rate command",
    ),
    (
        "beta_dot_cmd_3",
        Ty::Real,
        "rad/s",
        "crane jib rate command",
    ),
];

/// The controller's status outputs.
pub const STATUS: [Entry; 11] = [
    (
        "mode",
        Ty::Int,
        "",
        "0 idle, 1 engaging, 2 compensating, 3 disengaging, 4 fault hold, 5 recovering",
    ),
    (
        "faults",
        Ty::Int,
        "",
        "fault bits of this step (tac-control's Faults; none latches)",
    ),
    (
        "saturated_by",
        Ty::Real,
        "m",
        "how far the reference was moved back into the workspace",
    ),
    (
        "workspace_distance",
        Ty::Real,
        "m",
        "signed distance of the unsaturated reference to the hull",
    ),
    ("alpha_ref_1", Ty::Real, "rad", "joint 1 reference (eq. 51)"),
    ("alpha_ref_2", Ty::Real, "rad", "joint 2 reference"),
    ("alpha_ref_3", Ty::Real, "rad", "joint 3 reference"),
    (
        "p_ref_t_x",
        Ty::Real,
        "m",
        "TCP reference x in {t} after saturation",
    ),
    ("p_ref_t_y", Ty::Real, "m", "TCP reference y in {t}"),
    ("p_ref_t_z", Ty::Real, "m", "TCP reference z in {t}"),
    (
        "crane_active",
        Ty::Bool,
        "",
        "the crane shares the compensation this step",
    ),
];

/// The plant's truth outputs (the metrics' quantities, eq. 61).
pub const TRUTH: [Entry; 11] = [
    (
        "e_c",
        Ty::Real,
        "m",
        "compensated error |p_d^n - p_c^n| (eq. 61)",
    ),
    (
        "e_s",
        Ty::Real,
        "m",
        "uncompensated error |p_d^n - p_s^n| (eq. 61)",
    ),
    ("p_c_n_x", Ty::Real, "m", "true TCP x in {n}"),
    ("p_c_n_y", Ty::Real, "m", "true TCP y in {n}"),
    ("p_c_n_z", Ty::Real, "m", "true TCP z in {n}"),
    (
        "p_s_n_x",
        Ty::Real,
        "m",
        "uncompensated TCP (joints at home) x in {n}",
    ),
    ("p_s_n_y", Ty::Real, "m", "uncompensated TCP y in {n}"),
    ("p_s_n_z", Ty::Real, "m", "uncompensated TCP z in {n}"),
    ("alpha_true_1", Ty::Real, "rad", "true TAC joint 1 angle"),
    ("alpha_true_2", Ty::Real, "rad", "true TAC joint 2 angle"),
    ("alpha_true_3", Ty::Real, "rad", "true TAC joint 3 angle"),
];

/// A scenario key that is an FMU parameter: its current value in the scenario.
type Key = (
    &'static str,
    Ty,
    &'static str,
    &'static str,
    fn(&Scenario) -> f64,
);

/// The controller's parameters (scenario keys).
pub const CONTROLLER_PARAMETERS: [Key; 8] = [
    (
        "control.gains.kp",
        Ty::Real,
        "1",
        "PID proportional gain (eq. 57)",
        |s| s.control.gains.kp,
    ),
    (
        "control.gains.ki",
        Ty::Real,
        "1/s",
        "PID integral gain",
        |s| s.control.gains.ki,
    ),
    (
        "control.gains.kd",
        Ty::Real,
        "s",
        "PID derivative gain",
        |s| s.control.gains.kd,
    ),
    (
        "control.feedforward",
        Ty::Bool,
        "",
        "motor-model feed-forward",
        |s| f64::from(u8::from(s.control.feedforward)),
    ),
    (
        "control.ramp_time",
        Ty::Real,
        "s",
        "engage, disengage and recovery blends",
        |s| s.control.ramp_time,
    ),
    (
        "control.limits.u_min",
        Ty::Real,
        "rad",
        "smallest motor command",
        |s| s.control.limits.u_min,
    ),
    (
        "control.limits.u_max",
        Ty::Real,
        "rad",
        "largest motor command",
        |s| s.control.limits.u_max,
    ),
    (
        "control.limits.rate",
        Ty::Real,
        "rad/s",
        "largest command slew rate",
        |s| s.control.limits.rate,
    ),
];

/// The plant's parameters (scenario keys).
pub const PLANT_PARAMETERS: [Key; 5] = [
    ("sea.hs", Ty::Real, "m", "significant wave height", |s| {
        s.sea.hs
    }),
    ("sea.tp", Ty::Real, "s", "spectral peak period", |s| {
        s.sea.tp
    }),
    (
        "sea.heading_deg",
        Ty::Real,
        "deg",
        "direction the waves travel towards in {n}, degrees",
        |s| s.sea.heading_deg,
    ),
    (
        "seed",
        Ty::Int,
        "",
        "seed of the waves and the sensor noise",
        |s| s.seed as f64,
    ),
    (
        "vessel.speed",
        Ty::Real,
        "m/s",
        "vessel speed through the water",
        |s| s.vessel.speed,
    ),
];

/// Where each group of a model's variables starts in its table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// The controller's inputs or the plant's outputs ([`SIGNALS`]).
    pub signals: usize,
    /// The controller's outputs or the plant's inputs ([`COMMANDS`]).
    pub commands: usize,
    /// The controller's [`STATUS`] or the plant's [`TRUTH`].
    pub extra: usize,
    /// The parameters.
    pub parameters: usize,
}

/// The layout of a model's table.
pub fn layout(kind: Kind) -> Layout {
    match kind {
        Kind::Controller => Layout {
            signals: 1,
            commands: 1 + SIGNALS.len(),
            extra: 1 + SIGNALS.len() + COMMANDS.len(),
            parameters: 1 + SIGNALS.len() + COMMANDS.len() + STATUS.len(),
        },
        Kind::Plant => Layout {
            commands: 1,
            signals: 1 + COMMANDS.len(),
            extra: 1 + COMMANDS.len() + SIGNALS.len(),
            parameters: 1 + COMMANDS.len() + SIGNALS.len() + TRUTH.len(),
        },
    }
}

/// The parameters of a model.
pub fn parameters(kind: Kind) -> &'static [Key] {
    match kind {
        Kind::Controller => &CONTROLLER_PARAMETERS,
        Kind::Plant => &PLANT_PARAMETERS,
    }
}

/// A model's variables, value reference = index, start values from `scenario` (the
/// controller's joint inputs start at `alpha_home`, its commands' at rest).
pub fn variables(kind: Kind, scenario: &Scenario, alpha_home: [f64; 3]) -> Vec<Var> {
    let var = |(name, ty, unit, description): Entry, causality, start| Var {
        name,
        ty,
        causality,
        unit,
        start,
        description,
    };
    let mut v = vec![Var {
        name: "time",
        ty: Ty::Real,
        causality: Causality::Independent,
        unit: "s",
        start: 0.0,
        description: "simulation time",
    }];
    let signal_start = |k: usize| match k {
        19..=21 => alpha_home[k - 19],
        23 => 2.0,
        _ => 0.0,
    };
    let (signals, commands, extra) = match kind {
        Kind::Controller => (Causality::Input, Causality::Output, &STATUS[..]),
        Kind::Plant => (Causality::Output, Causality::Input, &TRUTH[..]),
    };
    let command_start = |k: usize| if k < 3 { alpha_home[k] } else { 0.0 };
    let s: Vec<Var> = SIGNALS
        .iter()
        .enumerate()
        .map(|(k, &e)| var(e, signals, signal_start(k)))
        .collect();
    let c: Vec<Var> = COMMANDS
        .iter()
        .enumerate()
        .map(|(k, &e)| var(e, commands, command_start(k)))
        .collect();
    match kind {
        Kind::Controller => {
            v.extend(s);
            v.extend(c);
        }
        Kind::Plant => {
            v.extend(c);
            v.extend(s);
        }
    }
    v.extend(extra.iter().map(|&e| var(e, Causality::Output, 0.0)));
    v.extend(parameters(kind).iter().map(|&(name, ty, unit, d, get)| {
        var((name, ty, unit, d), Causality::Parameter, get(scenario))
    }));
    v
}
