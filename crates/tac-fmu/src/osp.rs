//! `OspSystemStructure.xml` for the Open Simulation Platform's libcosim (DNV, Kongsberg,
//! NTNU, SINTEF): the two FMUs, each plant sensor output connected to the controller input of
//! its name and each controller command to the plant input of its name, a fixed step of the
//! control period. libcosim's fixed-step algorithm steps the simulators side by side and then
//! moves the values (Jacobi), so each direction carries one step of delay more than the
//! Gauss-Seidel master of `examples/fmu_cosimulation.py`.

use crate::vars::{COMMANDS, SIGNALS};
use std::fmt::Write;

/// The system structure of `controller.fmu` and `plant.fmu` (paths relative to the XML) at the
/// control period `step`, s.
pub fn system_structure(step: f64, controller: &str, plant: &str) -> String {
    let mut out = format!(
        "<?xml version=\"1.0\" encoding=\"utf-8\" ?>\n\
         <OspSystemStructure xmlns=\"http://opensimulationplatform.com/MSMI/OSPSystemStructure\" version=\"0.1\">\n\
         \x20   <StartTime>0.0</StartTime>\n\
         \x20   <BaseStepSize>{step:?}</BaseStepSize>\n\
         \x20   <Algorithm>fixedStep</Algorithm>\n\
         \x20   <Simulators>\n\
         \x20       <Simulator name=\"controller\" source=\"{controller}\" stepSize=\"{step:?}\"/>\n\
         \x20       <Simulator name=\"plant\" source=\"{plant}\" stepSize=\"{step:?}\"/>\n\
         \x20   </Simulators>\n\
         \x20   <Connections>\n"
    );
    let links = SIGNALS
        .iter()
        .map(|s| ("plant", "controller", s.0))
        .chain(COMMANDS.iter().map(|c| ("controller", "plant", c.0)));
    for (from, to, name) in links {
        let _ = writeln!(
            out,
            "        <VariableConnection>\n            <Variable simulator=\"{from}\" name=\"{name}\"/>\n            <Variable simulator=\"{to}\" name=\"{name}\"/>\n        </VariableConnection>"
        );
    }
    out.push_str("    </Connections>\n</OspSystemStructure>\n");
    out
}
