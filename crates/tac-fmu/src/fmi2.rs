//! The FMI 2.0 co-simulation C API (fmi2Functions.h): every function FMI 2.0 declares for
//! co-simulation is exported; those the model description does not offer (FMU state,
//! derivatives, asynchronous steps) log and return fmi2Error. The sequence counters are
//! Integers here (their 32 bits, wrapping). Every entry point runs under the panic guard.

use crate::instance::{self, DISCARD, ERROR, FATAL, Instance, Log, Logger2, OK, guard, text};
use crate::model::{Phase, Stepped};
use crate::vars::Ty;
use std::ffi::{c_char, c_void};

/// fmi2CallbackFunctions.
#[repr(C)]
pub struct Callbacks {
    /// The logger.
    pub logger: Option<Logger2>,
    /// Memory allocation (not used: canNotUseMemoryManagementFunctions).
    pub allocate_memory: *mut c_void,
    /// Memory release (not used).
    pub free_memory: *mut c_void,
    /// Asynchronous step end (not used).
    pub step_finished: *mut c_void,
    /// Passed back to the logger.
    pub component_environment: *mut c_void,
}

/// fmi2CoSimulation.
const CO_SIMULATION: i32 = 1;
/// fmi2StatusKind: fmi2LastSuccessfulTime.
const LAST_SUCCESSFUL_TIME: i32 = 2;
/// fmi2StatusKind: fmi2Terminated.
const TERMINATED: i32 = 3;

/// `fmi2GetTypesPlatform`: "default".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`: logging of non-error messages on or off (categories ignored).
///
/// # Safety
/// `c` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: *mut c_void,
    logging_on: i32,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(c, |i| {
            i.logging = logging_on != 0;
            OK
        })
    }
}

/// `fmi2Instantiate` (co-simulation only): NULL, and a message through the logger, if the
/// GUID is not these resources' or the scenario there is refused.
///
/// # Safety
/// The strings NULL or NUL-terminated; `functions` NULL or a valid fmi2CallbackFunctions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: i32,
    fmu_guid: *const c_char,
    fmu_resource_location: *const c_char,
    functions: *const Callbacks,
    _visible: i32,
    logging_on: i32,
) -> *mut c_void {
    guard(std::ptr::null_mut(), || {
        // SAFETY: the caller's contract.
        let cb = unsafe { functions.as_ref() };
        let log = Log::V2(
            cb.and_then(|c| c.logger),
            cb.map_or(std::ptr::null_mut(), |c| c.component_environment),
        );
        // SAFETY: the caller's contract.
        let name = unsafe { text(instance_name) }.unwrap_or("tac");
        let fail = |m: &str| {
            instance::log_to(log, c"tac", true, ERROR, &format!("{name}: {m}"));
            std::ptr::null_mut()
        };
        if fmu_type != CO_SIMULATION {
            return fail("only co-simulation (fmi2CoSimulation) is provided");
        }
        // SAFETY: the caller's contract.
        let (Some(guid), Some(location)) = (unsafe { text(fmu_guid) }, unsafe {
            text(fmu_resource_location)
        }) else {
            return fail("GUID or resource location missing");
        };
        match Instance::new(
            name,
            guid,
            &crate::model::resources_path(location),
            log,
            logging_on != 0,
        ) {
            Ok(i) => instance::into_raw(i),
            Err(e) => fail(&e),
        }
    })
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` NULL or this library's, not used again.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    // SAFETY: the caller's contract.
    guard((), || unsafe { instance::free(c) })
}

/// `fmi2SetupExperiment`: the start and stop time for initialisation.
///
/// # Safety
/// `c` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: *mut c_void,
    _tolerance_defined: i32,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: i32,
    stop_time: f64,
) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(c, |i| {
            if i.model.phase() != Phase::Instantiated {
                i.log(ERROR, "fmi2SetupExperiment after initialisation");
                return ERROR;
            }
            i.experiment = (start_time, (stop_time_defined != 0).then_some(stop_time));
            OK
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(c, |i| {
            let (start, stop) = i.experiment;
            let r = i.model.enter_initialization(start, stop);
            i.status(r)
        })
    }
}

/// `fmi2ExitInitializationMode`: the model is built from the scenario and its parameters.
///
/// # Safety
/// `c` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(c, |i| {
            let r = i.model.exit_initialization();
            i.status(r)
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(c, |i| {
            let r = i.model.terminate();
            i.status(r)
        })
    }
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(c, |i| {
            i.model.reset();
            i.experiment = (0.0, None);
            OK
        })
    }
}

/// `fmi2DoStep`: one communication step; past the plant's scenario fmi2Discard (and
/// `fmi2GetBooleanStatus(fmi2Terminated)` true).
///
/// # Safety
/// `c` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: *mut c_void,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior: i32,
) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(c, |i| {
            match i
                .model
                .step(current_communication_point, communication_step_size)
            {
                Ok(Stepped::Done) => OK,
                Ok(Stepped::Ended) => {
                    i.log(DISCARD, "the scenario's duration ended within this step");
                    DISCARD
                }
                Err(e) => {
                    i.log(ERROR, &e);
                    ERROR
                }
            }
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// `c` NULL or this library's; `vr` and `value` valid for `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
) -> i32 {
    // SAFETY: the caller's contract.
    unsafe { instance::get_values(c, vr, nvr, value, Ty::Real, |x| x) }
}

/// `fmi2GetInteger` (the counters as their 32 bits).
///
/// # Safety
/// As `fmi2GetReal`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut i32,
) -> i32 {
    // SAFETY: the caller's contract; counters are stored as u32 values.
    unsafe {
        instance::get_values(c, vr, nvr, value, Ty::Int, |x| {
            if x >= 0.0 { x as u32 as i32 } else { x as i32 }
        })
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// As `fmi2GetReal`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut i32,
) -> i32 {
    // SAFETY: the caller's contract.
    unsafe { instance::get_values(c, vr, nvr, value, Ty::Bool, |x| i32::from(x != 0.0)) }
}

/// `fmi2SetReal` (inputs may be NaN: the controller's fault checks see them).
///
/// # Safety
/// As `fmi2GetReal`, `value` readable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const f64,
) -> i32 {
    // SAFETY: the caller's contract.
    unsafe { instance::set_values(c, vr, nvr, value, Ty::Real, |x| x) }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// As `fmi2SetReal`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const i32,
) -> i32 {
    // SAFETY: the caller's contract. An Integer set into a counter keeps its 32 bits (model.rs
    // reads counters as u32); into mode or command its value.
    unsafe { instance::set_values(c, vr, nvr, value, Ty::Int, f64::from) }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// As `fmi2SetReal`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const i32,
) -> i32 {
    // SAFETY: the caller's contract.
    unsafe { instance::set_values(c, vr, nvr, value, Ty::Bool, |b| f64::from(u8::from(b != 0))) }
}

/// `fmi2GetString`: no String variables (OK for none, else Error).
///
/// # Safety
/// `c` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: *mut c_void,
    _vr: *const u32,
    nvr: usize,
    _value: *mut *const c_char,
) -> i32 {
    if nvr == 0 {
        return OK;
    }
    // SAFETY: the caller's contract.
    unsafe { instance::unsupported(c, "fmi2GetString: no String variables") }
}

/// `fmi2SetString`: no String variables (OK for none, else Error).
///
/// # Safety
/// `c` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: *mut c_void,
    _vr: *const u32,
    nvr: usize,
    _value: *const *const c_char,
) -> i32 {
    if nvr == 0 {
        return OK;
    }
    // SAFETY: the caller's contract.
    unsafe { instance::unsupported(c, "fmi2SetString: no String variables") }
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime.
///
/// # Safety
/// `c` NULL or this library's; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: *mut c_void, kind: i32, value: *mut f64) -> i32 {
    guard(FATAL, || {
        // SAFETY: the caller's contract.
        let (Some(i), Some(v)) = (unsafe { instance::get(c) }, unsafe { value.as_mut() }) else {
            return ERROR;
        };
        if kind != LAST_SUCCESSFUL_TIME {
            i.log(ERROR, "fmi2GetRealStatus: only fmi2LastSuccessfulTime");
            return ERROR;
        }
        *v = i.model.get(0, Ty::Real).unwrap_or(f64::NAN);
        OK
    })
}

/// `fmi2GetBooleanStatus`: fmi2Terminated (the plant's scenario ended).
///
/// # Safety
/// `c` NULL or this library's; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: *mut c_void, kind: i32, value: *mut i32) -> i32 {
    guard(FATAL, || {
        // SAFETY: the caller's contract.
        let (Some(i), Some(v)) = (unsafe { instance::get(c) }, unsafe { value.as_mut() }) else {
            return ERROR;
        };
        if kind != TERMINATED {
            i.log(ERROR, "fmi2GetBooleanStatus: only fmi2Terminated");
            return ERROR;
        }
        *v = i32::from(i.model.phase() == Phase::Terminated);
        OK
    })
}

/// Entry points these FMUs do not provide: logged, fmi2Error.
macro_rules! unsupported {
    ($($name:ident($($arg:ident: $t:ty),*);)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: not provided by these FMUs (see their model description); fmi2Error.")]
        ///
        /// # Safety
        /// `c` NULL or this library's.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: *mut c_void $(, $arg: $t)*) -> i32 {
            $(let _ = $arg;)*
            // SAFETY: the caller's contract.
            unsafe { instance::unsupported(c, stringify!($name)) }
        }
    )*};
}

unsupported! {
    fmi2CancelStep();
    fmi2GetStatus(kind: i32, value: *mut i32);
    fmi2GetIntegerStatus(kind: i32, value: *mut i32);
    fmi2GetStringStatus(kind: i32, value: *mut *const c_char);
    fmi2GetFMUstate(state: *mut *mut c_void);
    fmi2SetFMUstate(state: *mut c_void);
    fmi2FreeFMUstate(state: *mut *mut c_void);
    fmi2SerializedFMUstateSize(state: *mut c_void, size: *mut usize);
    fmi2SerializeFMUstate(state: *mut c_void, serialized: *mut c_char, size: usize);
    fmi2DeSerializeFMUstate(serialized: *const c_char, size: usize, state: *mut *mut c_void);
    fmi2GetDirectionalDerivative(unknown: *const u32, n_unknown: usize, known: *const u32, n_known: usize, dv_known: *const f64, dv_unknown: *mut f64);
    fmi2SetRealInputDerivatives(vr: *const u32, nvr: usize, order: *const i32, value: *const f64);
    fmi2GetRealOutputDerivatives(vr: *const u32, nvr: usize, order: *const i32, value: *mut f64);
}
