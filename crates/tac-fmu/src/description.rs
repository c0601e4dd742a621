//! `modelDescription.xml` for FMI 2.0 and 3.0 from a model's variable table (`vars.rs`): units,
//! causality, variability, start values, the co-simulation step, the model structure.

use crate::vars::{Causality, Kind, Ty, Var};
use std::fmt::Write;

/// The FMI version of an FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi {
    /// FMI 2.0 (binaries in `linux64`).
    V2,
    /// FMI 3.0 (binaries in `x86_64-linux`).
    V3,
}

impl Fmi {
    /// The platform folder of this machine's binary.
    pub fn platform(self) -> &'static str {
        match self {
            Fmi::V2 => "linux64",
            Fmi::V3 => "x86_64-linux",
        }
    }
}

/// What the description says beside the variables.
#[derive(Debug, Clone, PartialEq)]
pub struct Header<'a> {
    /// Which model.
    pub kind: Kind,
    /// The instantiation token / GUID.
    pub token: &'a str,
    /// The co-simulation step (the control period), s.
    pub step: f64,
    /// The default experiment's stop time, s.
    pub stop_time: f64,
    /// One line on the model.
    pub description: &'a str,
    /// The generation date (ISO 8601, UTC).
    pub date: &'a str,
}

/// Units used by the variables: name and base units (SI exponents), with a factor for `deg`.
const UNITS: [(&str, &str); 8] = [
    ("1", ""),
    ("m", r#"m="1""#),
    ("s", r#"s="1""#),
    ("1/s", r#"s="-1""#),
    ("m/s", r#"m="1" s="-1""#),
    ("rad", r#"rad="1""#),
    ("rad/s", r#"rad="1" s="-1""#),
    ("deg", r#"rad="1" factor="0.017453292519943295""#),
];

/// `s` with `&`, `<`, `>` and `"` escaped for an attribute.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A start value as XML wants it.
fn start(v: &Var, fmi: Fmi) -> String {
    match v.ty {
        Ty::Bool => match fmi {
            Fmi::V2 | Fmi::V3 => (if v.start != 0.0 { "true" } else { "false" }).into(),
        },
        Ty::Int | Ty::Counter => format!("{}", v.start as i64),
        Ty::Real => format!("{:?}", v.start),
    }
}

fn variability(v: &Var, kind: Kind) -> &'static str {
    match (v.causality, v.ty) {
        (Causality::Parameter, _) => "fixed",
        (_, Ty::Real) if kind == Kind::Plant || v.causality == Causality::Independent => {
            "continuous"
        }
        _ => "discrete",
    }
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Independent => "independent",
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn units(out: &mut String, vars: &[Var]) {
    out.push_str("  <UnitDefinitions>\n");
    for (name, base) in UNITS {
        if vars.iter().any(|v| v.unit == name) {
            let _ = writeln!(
                out,
                "    <Unit name=\"{}\"><BaseUnit {base}/></Unit>",
                escape(name)
            );
        }
    }
    out.push_str("  </UnitDefinitions>\n");
}

/// The model description of `vars` in FMI version `fmi`.
pub fn model_description(fmi: Fmi, h: &Header<'_>, vars: &[Var]) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let id = h.kind.model_identifier();
    let common = format!(
        "modelName=\"{}\" description=\"{}\" generationTool=\"tac {}\" generationDateAndTime=\"{}\" variableNamingConvention=\"flat\"",
        h.kind.model_name(),
        escape(h.description),
        env!("CARGO_PKG_VERSION"),
        h.date
    );
    let step = format!("{:?}", h.step);
    match fmi {
        Fmi::V2 => {
            let _ = writeln!(
                out,
                "<fmiModelDescription fmiVersion=\"2.0\" {common} guid=\"{}\" numberOfEventIndicators=\"0\">",
                escape(h.token)
            );
            let _ = writeln!(
                out,
                "  <CoSimulation modelIdentifier=\"{id}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"false\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"false\" canSerializeFMUstate=\"false\" providesDirectionalDerivative=\"false\"/>"
            );
        }
        Fmi::V3 => {
            let _ = writeln!(
                out,
                "<fmiModelDescription fmiVersion=\"3.0\" {common} instantiationToken=\"{}\">",
                escape(h.token)
            );
            let _ = writeln!(
                out,
                "  <CoSimulation modelIdentifier=\"{id}\" needsExecutionTool=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"false\" canSerializeFMUState=\"false\" providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\" providesPerElementDependencies=\"false\" canHandleVariableCommunicationStepSize=\"false\" fixedInternalStepSize=\"{step}\" maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\" mightReturnEarlyFromDoStep=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\" hasEventMode=\"false\" providesEvaluateDiscreteStates=\"false\"/>"
            );
        }
    }
    units(&mut out, vars);
    let _ = writeln!(
        out,
        "  <DefaultExperiment startTime=\"0.0\" stopTime=\"{:?}\" stepSize=\"{step}\"/>",
        h.stop_time
    );
    out.push_str("  <ModelVariables>\n");
    // FMI 2.0's independent variable is optional, and FMI Library (libcosim's) wants a start
    // value for it that the standard forbids: it is left out there (its value reference 0
    // stays unused).
    let listed: Vec<(usize, &Var)> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| fmi == Fmi::V3 || v.causality != Causality::Independent)
        .collect();
    for &(vr, v) in &listed {
        let attrs = format!(
            "name=\"{}\" valueReference=\"{vr}\" causality=\"{}\" variability=\"{}\" description=\"{}\"",
            escape(v.name),
            causality(v.causality),
            variability(v, h.kind),
            escape(v.description)
        );
        let has_start = matches!(v.causality, Causality::Parameter | Causality::Input);
        let initial = match v.causality {
            Causality::Parameter => " initial=\"exact\"",
            _ => "",
        };
        let unit = if v.unit.is_empty() || v.ty != Ty::Real {
            String::new()
        } else {
            format!(" unit=\"{}\"", escape(v.unit))
        };
        let start_attr = if has_start {
            format!(" start=\"{}\"", start(v, fmi))
        } else {
            String::new()
        };
        match fmi {
            Fmi::V2 => {
                let element = match v.ty {
                    Ty::Real => "Real",
                    Ty::Int | Ty::Counter => "Integer",
                    Ty::Bool => "Boolean",
                };
                let _ = writeln!(
                    out,
                    "    <ScalarVariable {attrs}{initial}><{element}{start_attr}{unit}/></ScalarVariable>"
                );
            }
            Fmi::V3 => {
                let element = match v.ty {
                    Ty::Real => "Float64",
                    Ty::Int => "Int32",
                    Ty::Counter => "UInt32",
                    Ty::Bool => "Boolean",
                };
                let _ = writeln!(out, "    <{element} {attrs}{initial}{start_attr}{unit}/>");
            }
        }
    }
    out.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    // (1-based place in ModelVariables, value reference) of each output.
    let outputs: Vec<(usize, usize)> = listed
        .iter()
        .enumerate()
        .filter(|(_, (_, v))| v.causality == Causality::Output)
        .map(|(place, &(vr, _))| (place + 1, vr))
        .collect();
    match fmi {
        Fmi::V2 => {
            out.push_str("    <Outputs>\n");
            for &(index, _) in &outputs {
                let _ = writeln!(out, "      <Unknown index=\"{index}\"/>");
            }
            out.push_str("    </Outputs>\n    <InitialUnknowns>\n");
            for &(index, _) in &outputs {
                let _ = writeln!(out, "      <Unknown index=\"{index}\"/>");
            }
            out.push_str("    </InitialUnknowns>\n");
        }
        Fmi::V3 => {
            for &(_, vr) in &outputs {
                let _ = writeln!(out, "    <Output valueReference=\"{vr}\"/>");
            }
            for &(_, vr) in &outputs {
                let _ = writeln!(out, "    <InitialUnknown valueReference=\"{vr}\"/>");
            }
        }
    }
    out.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    out
}
