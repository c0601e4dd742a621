//! Why a simulation could not be set up or run.

use crate::scenario::ScenarioError;
use tac_control::ConfigError;
use tac_kinematics::KinematicsError;
use tac_kinematics::crane::CraneError;
use tac_sea::{ParseError, RaoError, SeaStateError, TextFileError};

/// Why a simulation could not run. File errors name the file (and the line).
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The scenario is invalid.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A file named by the scenario could not be read.
    #[error("{path}: {error}")]
    Io {
        /// The path.
        path: String,
        /// The OS error.
        #[source]
        error: std::io::Error,
    },
    /// An RAO file was refused.
    #[error(transparent)]
    Rao(#[from] RaoError),
    /// A recorded-motion file was refused, or a file named by the scenario is not text
    /// (file and line).
    #[error(transparent)]
    MotionFile(#[from] ParseError),
    /// The sea state was refused.
    #[error("sea state: {0}")]
    Sea(#[from] SeaStateError),
    /// The controller configuration was refused.
    #[error("controller configuration: {0}")]
    Config(#[from] ConfigError),
    /// The home point is not reachable.
    #[error("{context}: {source}")]
    Kinematics {
        /// Where: `home point`.
        context: String,
        /// The kinematics' own error.
        #[source]
        source: KinematicsError,
    },
    /// A crane pose is outside the crane's joint limits or singular.
    #[error("{context}: {source}")]
    Crane {
        /// Where: `crane pose`, `crane path at t = 12.5 s`.
        context: String,
        /// The crane kinematics' own error.
        #[source]
        source: CraneError,
    },
    /// The run was asked to stop (its stop flag was set) before it finished.
    #[error("stopped before the end of the run")]
    Stopped,
    /// A recorded motion does not cover the simulated time.
    #[error(
        "vessel.motion_file covers t = {} .. {} s; the run needs 0 .. {duration} s",
        record.0,
        record.1
    )]
    MotionSpan {
        /// Start and end of the record, s.
        record: (f64, f64),
        /// Simulated duration, s.
        duration: f64,
    },
}

impl SimError {
    /// A kinematics error with where it happened.
    pub fn kinematics(context: impl Into<String>) -> impl FnOnce(KinematicsError) -> Self {
        let context = context.into();
        move |source| SimError::Kinematics { context, source }
    }

    /// A crane kinematics error with where it happened.
    pub fn crane(context: impl Into<String>) -> impl FnOnce(CraneError) -> Self {
        let context = context.into();
        move |source| SimError::Crane { context, source }
    }
}

impl From<TextFileError> for SimError {
    fn from(e: TextFileError) -> Self {
        match e {
            TextFileError::Io { file, source } => SimError::Io {
                path: file,
                error: source,
            },
            TextFileError::NotText(p) => SimError::MotionFile(p),
        }
    }
}
