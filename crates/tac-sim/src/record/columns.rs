//! One description of a tick's recorded columns, in one table ([`columns!`] below): each
//! column's name, type, symbol, frame, components, units, its parts (eta's position and Euler
//! angles), what it is, and how it is read from a [`Tick`]. From it come the [`Series`] struct
//! (one `Vec` a column), the recorder's push, [`Series::append`], the bytes a row takes, and
//! [`SERIES`], from which the CSV header, the Parquet and netCDF schemas, the Python dicts,
//! their xarray and pandas forms and the figure labels are all made.
//!
//! A new column is one row of the table.

use crate::tick::Tick;
use serde::{Deserialize, Serialize};
use tac_control::Mode;

/// The values of one column over a series, by kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Values<'a> {
    /// One number per sample.
    Scalar(&'a [f64]),
    /// Three components per sample.
    Vec3(&'a [[f64; 3]]),
    /// Six components per sample.
    Vec6(&'a [[f64; 6]]),
    /// The controller's mode ([`Mode::as_str`] spells it).
    Mode(&'a [Mode]),
    /// A bit set (the controller's `Faults::bits`).
    Bits(&'a [u16]),
    /// A flag.
    Flag(&'a [bool]),
}

/// One column's value at one tick, by kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// One number.
    Scalar(f64),
    /// Three components.
    Vec3([f64; 3]),
    /// Six components.
    Vec6([f64; 6]),
    /// The controller's mode.
    Mode(Mode),
    /// A bit set.
    Bits(u16),
    /// A flag.
    Flag(bool),
}

/// A column's element type: how a run of them, and one of them, is seen.
trait Element: Copy + Sized {
    fn values(v: &[Self]) -> Values<'_>;
    fn value(self) -> Value;
}

macro_rules! element {
    ($($ty:ty => $kind:ident),* $(,)?) => {$(
        impl Element for $ty {
            fn values(v: &[Self]) -> Values<'_> {
                Values::$kind(v)
            }
            fn value(self) -> Value {
                Value::$kind(self)
            }
        }
    )*};
}

element!(f64 => Scalar, [f64; 3] => Vec3, [f64; 6] => Vec6, Mode => Mode, u16 => Bits, bool => Flag);

/// A part of a column that mixes units (eta: metres, then radians), labelled on its own in
/// netCDF and xarray.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Part {
    /// Variable name (`eta_position_n`).
    pub name: &'static str,
    /// The dimension its components span (`axis_n`, `euler_zyx`).
    pub dim: &'static str,
    /// The components of the column it takes, `start..end`.
    pub start: usize,
    /// End of its components (exclusive).
    pub end: usize,
    /// Its unit.
    pub unit: &'static str,
    /// What it is.
    pub description: &'static str,
}

/// One recorded column of a tick.
#[derive(Debug, Clone, Copy)]
pub struct Column {
    /// Field name, frames in it as everywhere (`p_c_n` is p_c in {n}).
    pub name: &'static str,
    /// The paper's symbol, as plain text (`p_c^n`).
    pub symbol: &'static str,
    /// What it is.
    pub description: &'static str,
    /// The frame its components are in (`{n}`, `{t}`), or "" for none.
    pub frame: &'static str,
    /// Component names (empty for a scalar).
    pub components: &'static [&'static str],
    /// Unit of each component (one entry for a scalar or when all share it; "" for none).
    pub units: &'static [&'static str],
    /// Its parts when its components mix units (empty: labelled whole).
    pub parts: &'static [Part],
    /// The values over a series.
    pub values: fn(&Series) -> Values<'_>,
    /// The value at one tick.
    pub value: fn(&Tick) -> Value,
}

impl Column {
    /// The unit of component `i` (the shared unit if there is one).
    pub fn unit(&self, i: usize) -> &'static str {
        self.units
            .get(i)
            .or(self.units.first())
            .copied()
            .unwrap_or("")
    }

    /// The CSV column names: `name_component_unit` (`p_c_n_x_m`, `eta_phi_rad`, `e_c_m`,
    /// `mode`).
    pub fn columns(&self) -> Vec<String> {
        let with_unit = |base: String, unit: &str| {
            if unit.is_empty() {
                base
            } else {
                format!("{base}_{unit}")
            }
        };
        if self.components.is_empty() {
            return vec![with_unit(self.name.to_string(), self.unit(0))];
        }
        self.components
            .iter()
            .enumerate()
            .map(|(i, c)| with_unit(format!("{}_{c}", self.name), self.unit(i)))
            .collect()
    }

    /// The name of the dimension its components span in labelled outputs (netCDF, xarray):
    /// `axis_n` / `axis_t` for a vector in {n} / {t}, `joint` for the TAC's joints,
    /// `crane_joint` for the crane's, `component` otherwise; "" for a scalar.
    pub fn dim(&self) -> &'static str {
        if self.components.is_empty() {
            ""
        } else if self.components == JOINTS {
            "joint"
        } else if self.components == CRANE_JOINTS {
            "crane_joint"
        } else {
            match self.frame {
                "{n}" => "axis_n",
                "{t}" => "axis_t",
                _ => "component",
            }
        }
    }

    /// A label for a figure axis: `e_c (m)`, `eta (m, m, m, rad, rad, rad)`.
    pub fn label(&self) -> String {
        let units = self.units.join(", ");
        if units.is_empty() {
            self.symbol.to_string()
        } else {
            format!("{} ({units})", self.symbol)
        }
    }
}

const XYZ: &[&str] = &["x", "y", "z"];
const JOINTS: &[&str] = &["1", "2", "3"];
const CRANE_JOINTS: &[&str] = &["slew", "luff", "jib"];
const M: &[&str] = &["m"];
const RAD: &[&str] = &["rad"];
const RAD_S: &[&str] = &["rad/s"];

/// eta mixes metres and radians: labelled as its position and its Euler angles.
const ETA_PARTS: &[Part] = &[
    Part {
        name: "eta_position_n",
        dim: "axis_n",
        start: 0,
        end: 3,
        unit: "m",
        description: "vessel position of {b} in {n}",
    },
    Part {
        name: "eta_euler",
        dim: "euler_zyx",
        start: 3,
        end: 6,
        unit: "rad",
        description: "vessel Euler angles (zyx: roll, pitch, yaw) of {b} in {n}",
    },
];

/// The table: `name: type = |k| value at tick k, "symbol", "frame", components, units, parts,
/// "description";`, in the order of the CSV columns.
macro_rules! columns {
    ($($name:ident: $ty:ty = $get:expr, $symbol:literal, $frame:literal, $comps:expr,
       $units:expr, $parts:expr, $desc:literal;)*) => {
        /// The recorded time series (SI; one row per output sample), a `Vec` per column of
        /// [`SERIES`].
        #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
        pub struct Series {
            $(#[doc = $desc] pub $name: Vec<$ty>,)*
        }

        impl Series {
            /// Bytes one sample takes in memory (every column of one row).
            pub const ROW_BYTES: usize = 0 $(+ core::mem::size_of::<$ty>())*;

            /// Appends tick `k`'s row.
            pub fn push(&mut self, k: &Tick) {
                $(self.$name.push(($get)(k));)*
            }

            /// Appends `other`'s samples after these.
            pub fn append(&mut self, other: Series) {
                $(self.$name.extend(other.$name);)*
            }
        }

        /// Every column of [`Series`], in the order of the CSV columns.
        pub const SERIES: [Column; [$(stringify!($name)),*].len()] = [$(
            Column {
                name: stringify!($name),
                symbol: $symbol,
                description: $desc,
                frame: $frame,
                components: $comps,
                units: $units,
                parts: $parts,
                values: |s| <$ty as Element>::values(&s.$name),
                value: |k| <$ty as Element>::value(($get)(k)),
            },
        )*];
    };
}

#[rustfmt::skip]
columns! {
    t: f64 = |k: &Tick| k.t, "t", "", &[], &["s"], &[], "time since the start of the run";
    eta: [f64; 6] = |k: &Tick| k.eta, "eta", "{n}", &["x", "y", "z", "phi", "theta", "psi"], &["m", "m", "m", "rad", "rad", "rad"], ETA_PARTS, "true vessel position and Euler angles (zyx) of {b} in {n}";
    p_ref_t: [f64; 3] = |k: &Tick| k.p_ref_t, "p_ref^t", "{t}", XYZ, M, &[], "TCP reference after saturation onto the workspace hull";
    p_c_t: [f64; 3] = |k: &Tick| k.p_c_t, "p_c^t", "{t}", XYZ, M, &[], "TCP from the measured joint angles (FPK)";
    p_c_n: [f64; 3] = |k: &Tick| k.p_c_n, "p_c^n", "{n}", XYZ, M, &[], "TCP, compensated";
    p_s_n: [f64; 3] = |k: &Tick| k.p_s_n, "p_s^n", "{n}", XYZ, M, &[], "TCP, uncompensated (joints held at home)";
    p_d_n: [f64; 3] = |k: &Tick| k.p_d_n, "p_d^n", "{n}", XYZ, M, &[], "TCP target";
    e_c: f64 = |k: &Tick| k.e_c, "e_c", "", &[], M, &[], "compensated error |p_d^n - p_c^n| (eq. 61)";
    e_s: f64 = |k: &Tick| k.e_s, "e_s", "", &[], M, &[], "uncompensated error |p_d^n - p_s^n| (eq. 61)";
    alpha: [f64; 3] = |k: &Tick| k.alpha, "alpha", "", JOINTS, RAD, &[], "measured TAC joint angles";
    u: [f64; 3] = |k: &Tick| k.u, "u_alpha", "", JOINTS, RAD, &[], "motor commands (position commands, eq. 58)";
    beta: [f64; 3] = |k: &Tick| k.beta, "beta", "", CRANE_JOINTS, RAD, &[], "crane joint angles (slew, luff, jib; eq. 41)";
    beta_dot: [f64; 3] = |k: &Tick| k.beta_dot, "beta_dot", "", CRANE_JOINTS, RAD_S, &[], "crane joint rates";
    beta_dot_cmd: [f64; 3] = |k: &Tick| k.beta_dot_cmd, "beta_dot_cmd", "", CRANE_JOINTS, RAD_S, &[], "crane joint-rate commands (zero unless the crane is in the loop)";
    load_n: [f64; 3] = |k: &Tick| k.load.map_or([0.0; 3], |l| l.x_n), "x_load^n", "{n}", XYZ, M, &[], "load position (zero without a load)";
    load_error_n: [f64; 3] = |k: &Tick| k.load.map_or([0.0; 3], |l| l.error_n), "e_load^n", "{n}", XYZ, M, &[], "load position against where it should hang (below p_d^n by the wire length)";
    sway: f64 = |k: &Tick| k.load.map_or(0.0, |l| l.sway), "theta_sway", "", &[], RAD, &[], "the wire's angle from the vertical";
    sway_offset_n: [f64; 3] = |k: &Tick| k.status.sway_offset, "delta^n", "{n}", XYZ, M, &[], "anti-sway offset of the TCP target (zero without the load-aware mode)";
    mode: Mode = |k: &Tick| k.status.mode, "mode", "", &[], &[], &[], "controller mode (idle, engaging, compensating, disengaging, fault_hold, recovering)";
    faults: u16 = |k: &Tick| k.status.faults.bits(), "faults", "", &[], &[], &[], "fault bit set (tac_control::Faults)";
    saturated: bool = |k: &Tick| k.saturated(), "saturated", "", &[], &[], &[], "whether the reference was moved back into the workspace";
}

/// The column of that name.
pub fn column(name: &str) -> Option<&'static Column> {
    SERIES.iter().find(|q| q.name == name)
}
