//! The TAC's controller and its plant as FMI co-simulation FMUs (FMI 3.0 and 2.0), so that
//! tools that speak FMI (FMPy, the Open Simulation Platform's libcosim, Simulink, Dymola,
//! OpenModelica) run them against their own models.
//!
//! One shared library (`libtac_fmu.so`, this crate's cdylib) implements both FMI versions'
//! C APIs for both models; `tac fmu controller|plant SCENARIO --out F.fmu` packages it with a
//! model description, the scenario and documentation ([`mod@package`]). Which model an instance
//! is comes from its instantiation token, which is checked against the scenario in the FMU's
//! resources.
//!
//! - [`vars`]: the variables of each model (one table: the description and the library read
//!   it). The plant's sensor outputs are the controller's inputs one for one; its inputs are
//!   the controller's commands.
//! - [`model`]: the running model (tac-control's step; tac-sim's `Simulation` in halves) and
//!   the FMI state machine. A Gauss-Seidel master at the control period runs `tac simulate`'s
//!   loop tick for tick.
//! - [`osp`]: `OspSystemStructure.xml`, the pair for libcosim.
//! - [`description`]: `modelDescription.xml`; `fmi2` and `fmi3`: the exported C functions,
//!   every one of them behind a panic guard (no panic crosses the FMU boundary; a panic would
//!   be `fmi2Fatal` / `fmi3Fatal`), NULL and foreign instances refused.

pub mod description;
mod fmi2;
mod fmi3;
mod instance;
pub mod model;
pub mod osp;
pub mod package;
pub mod vars;

pub use description::Fmi;
pub use instance::token;
pub use package::{Package, PackageError, package};
pub use vars::Kind;

/// The FMI entry points, for tests that call them without loading the library.
pub mod abi {
    pub use crate::fmi2::*;
    pub use crate::fmi3::*;
}
