//! One description of the time series: for each field of [`Series`], its name, meaning, frame,
//! components and units, and how to read it. The CSV header, the Python module's dict and its
//! units, and the figure labels are all made from [`SERIES`].

use crate::record::Series;
use tac_control::Mode;

/// The values of one quantity over a series, by kind.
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

/// One recorded quantity.
#[derive(Debug, Clone, Copy)]
pub struct Quantity {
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
    /// The values.
    pub values: fn(&Series) -> Values<'_>,
}

impl Quantity {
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

/// Every quantity of [`Series`], in the order of the CSV columns.
pub const SERIES: [Quantity; 21] = [
    Quantity {
        name: "t",
        symbol: "t",
        description: "time since the start of the run",
        frame: "",
        components: &[],
        units: &["s"],
        values: |s| Values::Scalar(&s.t),
    },
    Quantity {
        name: "eta",
        symbol: "eta",
        description: "true vessel position and Euler angles (zyx) of {b} in {n}",
        frame: "{n}",
        components: &["x", "y", "z", "phi", "theta", "psi"],
        units: &["m", "m", "m", "rad", "rad", "rad"],
        values: |s| Values::Vec6(&s.eta),
    },
    Quantity {
        name: "p_ref_t",
        symbol: "p_ref^t",
        description: "TCP reference after saturation onto the workspace hull",
        frame: "{t}",
        components: XYZ,
        units: &["m"],
        values: |s| Values::Vec3(&s.p_ref_t),
    },
    Quantity {
        name: "p_c_t",
        symbol: "p_c^t",
        description: "TCP from the measured joint angles (FPK)",
        frame: "{t}",
        components: XYZ,
        units: &["m"],
        values: |s| Values::Vec3(&s.p_c_t),
    },
    Quantity {
        name: "p_c_n",
        symbol: "p_c^n",
        description: "TCP, compensated",
        frame: "{n}",
        components: XYZ,
        units: &["m"],
        values: |s| Values::Vec3(&s.p_c_n),
    },
    Quantity {
        name: "p_s_n",
        symbol: "p_s^n",
        description: "TCP, uncompensated (joints held at home)",
        frame: "{n}",
        components: XYZ,
        units: &["m"],
        values: |s| Values::Vec3(&s.p_s_n),
    },
    Quantity {
        name: "p_d_n",
        symbol: "p_d^n",
        description: "TCP target",
        frame: "{n}",
        components: XYZ,
        units: &["m"],
        values: |s| Values::Vec3(&s.p_d_n),
    },
    Quantity {
        name: "e_c",
        symbol: "e_c",
        description: "compensated error |p_d^n - p_c^n| (eq. 61)",
        frame: "",
        components: &[],
        units: &["m"],
        values: |s| Values::Scalar(&s.e_c),
    },
    Quantity {
        name: "e_s",
        symbol: "e_s",
        description: "uncompensated error |p_d^n - p_s^n| (eq. 61)",
        frame: "",
        components: &[],
        units: &["m"],
        values: |s| Values::Scalar(&s.e_s),
    },
    Quantity {
        name: "alpha",
        symbol: "alpha",
        description: "measured TAC joint angles",
        frame: "",
        components: JOINTS,
        units: &["rad"],
        values: |s| Values::Vec3(&s.alpha),
    },
    Quantity {
        name: "u",
        symbol: "u_alpha",
        description: "motor commands (position commands, eq. 58)",
        frame: "",
        components: JOINTS,
        units: &["rad"],
        values: |s| Values::Vec3(&s.u),
    },
    Quantity {
        name: "beta",
        symbol: "beta",
        description: "crane joint angles (slew, luff, jib; eq. 41)",
        frame: "",
        components: CRANE_JOINTS,
        units: &["rad"],
        values: |s| Values::Vec3(&s.beta),
    },
    Quantity {
        name: "beta_dot",
        symbol: "beta_dot",
        description: "crane joint rates",
        frame: "",
        components: CRANE_JOINTS,
        units: &["rad/s"],
        values: |s| Values::Vec3(&s.beta_dot),
    },
    Quantity {
        name: "beta_dot_cmd",
        symbol: "beta_dot_cmd",
        description: "crane joint-rate commands (zero unless the crane is in the loop)",
        frame: "",
        components: CRANE_JOINTS,
        units: &["rad/s"],
        values: |s| Values::Vec3(&s.beta_dot_cmd),
    },
    Quantity {
        name: "load_n",
        symbol: "x_load^n",
        description: "load position (zero without a load)",
        frame: "{n}",
        components: XYZ,
        units: &["m"],
        values: |s| Values::Vec3(&s.load_n),
    },
    Quantity {
        name: "load_error_n",
        symbol: "e_load^n",
        description: "load position against where it should hang (below p_d^n by the wire length)",
        frame: "{n}",
        components: XYZ,
        units: &["m"],
        values: |s| Values::Vec3(&s.load_error_n),
    },
    Quantity {
        name: "sway",
        symbol: "theta_sway",
        description: "the wire's angle from the vertical",
        frame: "",
        components: &[],
        units: &["rad"],
        values: |s| Values::Scalar(&s.sway),
    },
    Quantity {
        name: "sway_offset_n",
        symbol: "delta^n",
        description: "anti-sway offset of the TCP target (zero without the load-aware mode)",
        frame: "{n}",
        components: XYZ,
        units: &["m"],
        values: |s| Values::Vec3(&s.sway_offset_n),
    },
    Quantity {
        name: "mode",
        symbol: "mode",
        description: "controller mode (idle, engaging, compensating, disengaging, fault_hold, recovering)",
        frame: "",
        components: &[],
        units: &[],
        values: |s| Values::Mode(&s.mode),
    },
    Quantity {
        name: "faults",
        symbol: "faults",
        description: "fault bit set (tac_control::Faults)",
        frame: "",
        components: &[],
        units: &[],
        values: |s| Values::Bits(&s.faults),
    },
    Quantity {
        name: "saturated",
        symbol: "saturated",
        description: "whether the reference was moved back into the workspace",
        frame: "",
        components: &[],
        units: &[],
        values: |s| Values::Flag(&s.saturated),
    },
];

/// The quantity of that name.
pub fn quantity(name: &str) -> Option<&'static Quantity> {
    SERIES.iter().find(|q| q.name == name)
}
