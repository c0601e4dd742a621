//! What every function returns ([`TacStatus`]) and, where a setting or an input was refused,
//! which one and why ([`TacError`]).

use core::ffi::{CStr, c_char};
use tac_control::{ConfigError, CraneLoopField};
use tac_io::SettingError;
use tac_kinematics::{Arm, GeometryError, KinematicsError, Limit, Singularity};

/// What a call did. `TAC_STATUS_OK` is 0; every other value means the call wrote none of its
/// outputs (but the `TacError` it was given).
#[repr(i32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TacStatus {
    /// Done.
    Ok = 0,
    /// A pointer the call needs was NULL.
    NullPointer = 1,
    /// The handle was not set up by its `_init` (or by the other precision's): zeroed or
    /// garbage storage is refused, never read as a controller.
    NotInitialised = 2,
    /// A code or flag outside its documented values (a command, a protocol, a flag not 0 or 1).
    InvalidArgument = 3,
    /// A setting or input is NaN or infinite (`TacError.field` names it).
    NonFinite = 4,
    /// A setting or input is outside `[TacError.min, TacError.max]`.
    OutOfRange = 5,
    /// The crane loop's home point `[x_d, 0, 0]` is outside the workspace hull.
    HomeOutsideHull = 6,
    /// Kinematics: the point is out of reach, needs a joint beyond its limits or the lower
    /// assembly; or the rods cannot meet at these angles.
    Unreachable = 7,
    /// Kinematics: at or near a singularity (`TacError.value` the measure, `min` the
    /// threshold; `arm` the arm of a serial singularity).
    Singular = 8,
}

/// Longest field name in `TacError.field`, with its terminating NUL.
pub const TAC_FIELD_LEN: usize = 48;

/// Why a setting or an input was refused (written by the calls that take one, when the pointer
/// is not NULL).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacError {
    /// The call's status.
    pub status: TacStatus,
    /// The field as named in the header's structs (`gains.kp`, `faults.stale_ticks`,
    /// `crane_loop.rate_max[1]`, `alpha0[2]`, `p_c_t`), NUL-terminated; empty when none.
    pub field: [c_char; TAC_FIELD_LEN],
    /// The value refused (NaN where there is none).
    pub value: f64,
    /// Smallest allowed value (NaN where there is none).
    pub min: f64,
    /// Largest allowed value (NaN where there is none).
    pub max: f64,
    /// The arm concerned (1, 2, 3), 0 for none.
    pub arm: i32,
}

/// The error of a refused call, before it is written out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Refusal {
    pub(crate) status: TacStatus,
    /// Field name in parts: `crane_loop.` + `rate_max` + `[1]`.
    pub(crate) prefix: &'static str,
    pub(crate) field: &'static str,
    pub(crate) index: Option<u8>,
    pub(crate) value: f64,
    pub(crate) min: f64,
    pub(crate) max: f64,
    pub(crate) arm: i32,
}

impl Refusal {
    /// A refusal with a field and no bounds.
    pub(crate) const fn new(status: TacStatus, field: &'static str) -> Self {
        Self {
            status,
            prefix: "",
            field,
            index: None,
            value: f64::NAN,
            min: f64::NAN,
            max: f64::NAN,
            arm: 0,
        }
    }

    /// A value outside `[min, max]`, or non-finite.
    pub(crate) fn bound(field: &'static str, value: f64, min: f64, max: f64) -> Self {
        let status = if value.is_finite() {
            TacStatus::OutOfRange
        } else {
            TacStatus::NonFinite
        };
        Self {
            value,
            min,
            max,
            ..Self::new(status, field)
        }
    }

    /// A code or flag outside its documented set `min..=max`.
    pub(crate) fn code(field: &'static str, value: u32, min: u32, max: u32) -> Self {
        Self {
            value: f64::from(value),
            min: f64::from(min),
            max: f64::from(max),
            ..Self::new(TacStatus::InvalidArgument, field)
        }
    }

    /// Writes this refusal to `out` unless it is NULL; its status.
    pub(crate) fn report(self, out: *mut TacError) -> TacStatus {
        let mut e = TacError {
            status: self.status,
            field: [0; TAC_FIELD_LEN],
            value: self.value,
            min: self.min,
            max: self.max,
            arm: self.arm,
        };
        let mut at = 0;
        let mut push = |s: &[u8]| {
            for &b in s {
                // Keep the last byte for the NUL.
                if let Some(slot) = e.field.get_mut(at).filter(|_| at + 1 < TAC_FIELD_LEN) {
                    *slot = b as c_char;
                    at += 1;
                }
            }
        };
        push(self.prefix.as_bytes());
        push(self.field.as_bytes());
        if let Some(k) = self.index {
            push(&[b'[', b'0' + k % 10, b']']);
        }
        // SAFETY: `out` is NULL or points to a writable TacError (the header's contract);
        // `as_mut` takes care of NULL.
        if let Some(out) = unsafe { out.as_mut() } {
            *out = e;
        }
        self.status
    }
}

/// The status alone, written to `out` unless it is NULL.
pub(crate) fn report(status: TacStatus, field: &'static str, out: *mut TacError) -> TacStatus {
    Refusal::new(status, field).report(out)
}

impl From<ConfigError> for Refusal {
    fn from(e: ConfigError) -> Self {
        match e {
            ConfigError::NonFinite { field } => Refusal::new(TacStatus::NonFinite, field),
            ConfigError::OutOfRange {
                field,
                value,
                min,
                max,
            } => Refusal::bound(field, value, min, max),
            ConfigError::CraneLoop {
                field,
                value,
                min,
                max,
            } => {
                let (name, index) = match field {
                    CraneLoopField::RateMax(k) => ("rate_max", Some(k)),
                    CraneLoopField::AccelMax(k) => ("accel_max", Some(k)),
                    CraneLoopField::BetaMin(k) => ("beta_min", Some(k)),
                    CraneLoopField::BetaMax(k) => ("beta_max", Some(k)),
                    CraneLoopField::RateDamping => ("rate_damping", None),
                    CraneLoopField::RecentreTime => ("recentre_time", None),
                };
                Refusal {
                    prefix: "crane_loop.",
                    index: index.map(|k| k as u8),
                    ..Refusal::bound(name, value, min, max)
                }
            }
            ConfigError::HomeOutsideHull { x_d } => Refusal {
                value: x_d,
                ..Refusal::new(TacStatus::HomeOutsideHull, "crane_loop.x_d")
            },
            // tac-control may add kinds; any of them is a refused setting.
            _ => Refusal::new(TacStatus::OutOfRange, "config"),
        }
    }
}

impl From<SettingError> for Refusal {
    fn from(e: SettingError) -> Self {
        Refusal::bound(e.field, e.value, e.min, e.max)
    }
}

impl From<GeometryError> for Refusal {
    fn from(e: GeometryError) -> Self {
        match e {
            GeometryError::NonFinite { field } => Refusal::new(TacStatus::NonFinite, field),
            GeometryError::NonPositive { field, value } => {
                Refusal::bound(field, value, 0.0, f64::INFINITY)
            }
            GeometryError::LimitOutOfRange { field, value } => {
                let pi = core::f64::consts::PI;
                Refusal::bound(field, value, -pi, pi)
            }
            GeometryError::InvertedLimits {
                alpha_min,
                alpha_max,
            } => Refusal::bound("alpha_min", alpha_min, -core::f64::consts::PI, alpha_max),
            GeometryError::RodTooShort { l_r, needed } => {
                Refusal::bound("l_r", l_r, needed, f64::INFINITY)
            }
            _ => Refusal::new(TacStatus::OutOfRange, "geometry"),
        }
    }
}

fn arm_number(arm: Arm) -> i32 {
    arm.index() as i32 + 1
}

impl From<KinematicsError> for Refusal {
    fn from(e: KinematicsError) -> Self {
        let nan = f64::NAN;
        match e {
            KinematicsError::NonFinite { field } => Refusal::new(TacStatus::NonFinite, field),
            KinematicsError::NoRealSolution { arm, discriminant } => Refusal {
                value: discriminant,
                min: 0.0,
                arm: arm_number(arm),
                ..Refusal::new(TacStatus::Unreachable, "p_c_t")
            },
            KinematicsError::OutsideJointLimits {
                arm,
                alpha,
                limit,
                bound,
            } => {
                let (min, max) = match limit {
                    Limit::Min => (bound, nan),
                    Limit::Max => (nan, bound),
                };
                Refusal {
                    value: alpha,
                    min,
                    max,
                    arm: arm_number(arm),
                    ..Refusal::new(TacStatus::Unreachable, "alpha")
                }
            }
            KinematicsError::LowerAssembly => Refusal::new(TacStatus::Unreachable, "p_c_t"),
            KinematicsError::SpheresDoNotMeet { deficit } => Refusal {
                value: deficit,
                min: 0.0,
                ..Refusal::new(TacStatus::Unreachable, "alpha")
            },
            KinematicsError::DegenerateArm { arm } => Refusal {
                arm: arm_number(arm),
                ..Refusal::new(TacStatus::Singular, "p_c_t")
            },
            KinematicsError::CollinearKnees => Refusal::new(TacStatus::Singular, "alpha"),
            KinematicsError::NearSingular {
                kind,
                measure,
                threshold,
            } => Refusal {
                value: measure,
                min: threshold,
                arm: match kind {
                    Singularity::Serial(arm) => arm_number(arm),
                    Singularity::Parallel => 0,
                },
                ..Refusal::new(TacStatus::Singular, "")
            },
            _ => Refusal::new(TacStatus::Singular, ""),
        }
    }
}

/// A status's name (`"TAC_STATUS_OUT_OF_RANGE"`), a static NUL-terminated string; any value not
/// a status gives `"TAC_STATUS_UNKNOWN"`.
#[unsafe(no_mangle)]
pub extern "C" fn tac_status_name(status: i32) -> *const c_char {
    let name: &'static CStr = match status {
        0 => c"TAC_STATUS_OK",
        1 => c"TAC_STATUS_NULL_POINTER",
        2 => c"TAC_STATUS_NOT_INITIALISED",
        3 => c"TAC_STATUS_INVALID_ARGUMENT",
        4 => c"TAC_STATUS_NON_FINITE",
        5 => c"TAC_STATUS_OUT_OF_RANGE",
        6 => c"TAC_STATUS_HOME_OUTSIDE_HULL",
        7 => c"TAC_STATUS_UNREACHABLE",
        8 => c"TAC_STATUS_SINGULAR",
        _ => c"TAC_STATUS_UNKNOWN",
    };
    name.as_ptr()
}
