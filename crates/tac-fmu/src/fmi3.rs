//! The FMI 3.0 co-simulation C API (fmi3Functions.h): every function FMI 3.0 declares is
//! exported (tools bind them all); those the model description does not offer (model exchange,
//! scheduled execution, event mode, clocks, FMU state, derivatives, configuration mode) log
//! and return fmi3Error. Booleans arrive as bytes (C `bool`), so no bit pattern is undefined
//! behaviour; every entry point runs under the panic guard.

use crate::instance::{self, DISCARD, ERROR, Instance, Log, Logger3, OK, guard, text};
use crate::model::Stepped;
use crate::vars::Ty;
use std::ffi::{c_char, c_void};

/// `fmi3GetVersion`: "3.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`: logging of non-error messages on or off (categories ignored).
///
/// # Safety
/// `instance` NULL or this library's, not used elsewhere meanwhile.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: *mut c_void,
    logging_on: u8,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(instance, |i| {
            i.logging = logging_on != 0;
            OK
        })
    }
}

/// `fmi3InstantiateCoSimulation`: NULL (and a message through `log_message`) if the token is
/// not these resources' or the scenario there is refused.
///
/// # Safety
/// The strings NULL or NUL-terminated; `log_message` NULL or a function of that type.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: u8,
    logging_on: u8,
    event_mode_used: u8,
    _early_return_allowed: u8,
    _required_intermediate_variables: *const u32,
    _n_required_intermediate_variables: usize,
    instance_environment: *mut c_void,
    log_message: Option<Logger3>,
    _intermediate_update: *mut c_void,
) -> *mut c_void {
    guard(std::ptr::null_mut(), || {
        let log = Log::V3(log_message, instance_environment);
        // SAFETY: the caller's contract.
        let name = unsafe { text(instance_name) }.unwrap_or("tac");
        let fail = |m: &str| {
            instance::log_to(log, c"tac", true, ERROR, &format!("{name}: {m}"));
            std::ptr::null_mut()
        };
        if event_mode_used != 0 {
            return fail("event mode is not supported (hasEventMode=\"false\")");
        }
        // SAFETY: the caller's contract.
        let (Some(token), Some(path)) = (unsafe { text(instantiation_token) }, unsafe {
            text(resource_path)
        }) else {
            return fail("instantiation token or resource path missing");
        };
        match Instance::new(
            name,
            token,
            &crate::model::resources_path(path),
            log,
            logging_on != 0,
        ) {
            Ok(i) => instance::into_raw(i),
            Err(e) => fail(&e),
        }
    })
}

/// `fmi3InstantiateModelExchange`: not provided (NULL).
#[unsafe(no_mangle)]
pub extern "C" fn fmi3InstantiateModelExchange(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: u8,
    _logging_on: u8,
    _instance_environment: *mut c_void,
    _log_message: Option<Logger3>,
) -> *mut c_void {
    std::ptr::null_mut()
}

/// `fmi3InstantiateScheduledExecution`: not provided (NULL).
#[unsafe(no_mangle)]
pub extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: u8,
    _logging_on: u8,
    _instance_environment: *mut c_void,
    _log_message: Option<Logger3>,
    _clock_update: *mut c_void,
    _lock_preemption: *mut c_void,
    _unlock_preemption: *mut c_void,
) -> *mut c_void {
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `instance` NULL or this library's, not used again.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: *mut c_void) {
    // SAFETY: the caller's contract.
    guard((), || unsafe { instance::free(instance) })
}

/// `fmi3EnterInitializationMode`.
///
/// # Safety
/// `instance` NULL or this library's, not used elsewhere meanwhile.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: *mut c_void,
    _tolerance_defined: u8,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: u8,
    stop_time: f64,
) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(instance, |i| {
            let stop = (stop_time_defined != 0).then_some(stop_time);
            let r = i.model.enter_initialization(start_time, stop);
            i.status(r)
        })
    }
}

/// `fmi3ExitInitializationMode`: the model is built from the scenario and its parameters.
///
/// # Safety
/// `instance` NULL or this library's, not used elsewhere meanwhile.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: *mut c_void) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(instance, |i| {
            let r = i.model.exit_initialization();
            i.status(r)
        })
    }
}

/// `fmi3Terminate`.
///
/// # Safety
/// `instance` NULL or this library's, not used elsewhere meanwhile.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: *mut c_void) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(instance, |i| {
            let r = i.model.terminate();
            i.status(r)
        })
    }
}

/// `fmi3Reset`: back to the instantiated state.
///
/// # Safety
/// `instance` NULL or this library's, not used elsewhere meanwhile.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: *mut c_void) -> i32 {
    // SAFETY: the caller's contract.
    unsafe {
        instance::with(instance, |i| {
            i.model.reset();
            OK
        })
    }
}

/// `fmi3DoStep`: one communication step (the controller: its control period; the plant: a
/// whole number of them). Past the plant's scenario: fmi3Discard and `terminateSimulation`.
///
/// # Safety
/// `instance` NULL or this library's; the four out-pointers NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: *mut c_void,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior: u8,
    event_handling_needed: *mut u8,
    terminate_simulation: *mut u8,
    early_return: *mut u8,
    last_successful_time: *mut f64,
) -> i32 {
    let step = |i: &mut Instance| {
        let r = i
            .model
            .step(current_communication_point, communication_step_size);
        let (status, ended) = match r {
            Ok(Stepped::Done) => (OK, false),
            Ok(Stepped::Ended) => {
                i.log(DISCARD, "the scenario's duration ended within this step");
                (DISCARD, true)
            }
            Err(e) => {
                i.log(ERROR, &e);
                (ERROR, false)
            }
        };
        let time = i
            .model
            .get(0, Ty::Real)
            .unwrap_or(current_communication_point);
        // SAFETY: each out-pointer NULL or writable (the caller's contract).
        unsafe {
            for (p, v) in [
                (event_handling_needed, 0),
                (terminate_simulation, u8::from(ended)),
                (early_return, 0),
            ] {
                if let Some(p) = p.as_mut() {
                    *p = v;
                }
            }
            if let Some(p) = last_successful_time.as_mut() {
                *p = time;
            }
        }
        status
    };
    // SAFETY: the caller's contract.
    unsafe { instance::with(instance, step) }
}

/// The getters and setters of the types these FMUs have variables of: one value per value
/// reference (no arrays), converted to and from the stored f64.
macro_rules! values_of {
    ($($get:ident, $set:ident, $t:ty, $ty:expr, $to:expr, $from:expr, $what:literal;)*) => {$(
        #[doc = concat!("`", stringify!($get), "`: ", $what, ".")]
        ///
        /// # Safety
        /// `instance` NULL or this library's; `value_references` and `values` readable and
        /// writable for `n_value_references` (`n_values` must equal it).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: *mut c_void,
            value_references: *const u32,
            n_value_references: usize,
            values: *mut $t,
            n_values: usize,
        ) -> i32 {
            if n_values != n_value_references {
                // SAFETY: the caller's contract.
                return unsafe { instance::unsupported(instance, ARRAYS) };
            }
            // SAFETY: the caller's contract.
            unsafe {
                instance::get_values(instance, value_references, n_value_references, values, $ty, $to)
            }
        }

        #[doc = concat!("`", stringify!($set), "`: ", $what, ".")]
        ///
        /// # Safety
        /// As the getter, `values` readable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: *mut c_void,
            value_references: *const u32,
            n_value_references: usize,
            values: *const $t,
            n_values: usize,
        ) -> i32 {
            if n_values != n_value_references {
                // SAFETY: the caller's contract.
                return unsafe { instance::unsupported(instance, ARRAYS) };
            }
            // SAFETY: the caller's contract.
            unsafe {
                instance::set_values(instance, value_references, n_value_references, values, $ty, $from)
            }
        }
    )*};
}

/// Why a call with `nValues != nValueReferences` is refused.
const ARRAYS: &str = "an array value (nValues != nValueReferences): these FMUs have scalars only";

values_of! {
    fmi3GetFloat64, fmi3SetFloat64, f64, Ty::Real, |x| x, |x| x,
        "Float64 (inputs may be NaN: the controller's fault checks see them)";
    fmi3GetInt32, fmi3SetInt32, i32, Ty::Int, |x| x as i32, f64::from, "Int32 (mode, faults, command)";
    fmi3GetUInt32, fmi3SetUInt32, u32, Ty::Counter, |x| x as u32, f64::from,
        "UInt32 (the sequence counters)";
    fmi3GetBoolean, fmi3SetBoolean, u8, Ty::Bool, |x| u8::from(x != 0.0), |b| f64::from(u8::from(b != 0)),
        "Boolean as C `bool` bytes (any non-zero byte is true)";
}

/// Getters and setters of types these FMUs have no variables of: fmi3OK for none, else
/// fmi3Error naming the type.
macro_rules! no_variables_of {
    ($($get:ident, $set:ident, $t:ty, $what:literal;)*) => {$(
        #[doc = concat!("`", stringify!($get), "`: no ", $what, " variables (OK for none, else Error).")]
        ///
        /// # Safety
        /// `instance` NULL or this library's.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: *mut c_void,
            _value_references: *const u32,
            n_value_references: usize,
            _values: *mut $t,
            _n_values: usize,
        ) -> i32 {
            if n_value_references == 0 {
                return OK;
            }
            // SAFETY: the caller's contract.
            unsafe { instance::unsupported(instance, concat!(stringify!($get), ": no ", $what, " variables")) }
        }

        #[doc = concat!("`", stringify!($set), "`: no ", $what, " variables (OK for none, else Error).")]
        ///
        /// # Safety
        /// `instance` NULL or this library's.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: *mut c_void,
            _value_references: *const u32,
            n_value_references: usize,
            _values: *const $t,
            _n_values: usize,
        ) -> i32 {
            if n_value_references == 0 {
                return OK;
            }
            // SAFETY: the caller's contract.
            unsafe { instance::unsupported(instance, concat!(stringify!($set), ": no ", $what, " variables")) }
        }
    )*};
}

no_variables_of! {
    fmi3GetFloat32, fmi3SetFloat32, f32, "Float32";
    fmi3GetInt8, fmi3SetInt8, i8, "Int8";
    fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8";
    fmi3GetInt16, fmi3SetInt16, i16, "Int16";
    fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16";
    fmi3GetInt64, fmi3SetInt64, i64, "Int64";
    fmi3GetUInt64, fmi3SetUInt64, u64, "UInt64";
    fmi3GetString, fmi3SetString, *const c_char, "String";
}

/// `fmi3GetBinary`: no Binary variables (OK for none, else Error).
///
/// # Safety
/// `instance` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: *mut c_void,
    _value_references: *const u32,
    n_value_references: usize,
    _value_sizes: *mut usize,
    _values: *mut *const u8,
    _n_values: usize,
) -> i32 {
    if n_value_references == 0 {
        return OK;
    }
    // SAFETY: the caller's contract.
    unsafe { instance::unsupported(instance, "fmi3GetBinary: no Binary variables") }
}

/// `fmi3SetBinary`: no Binary variables (OK for none, else Error).
///
/// # Safety
/// `instance` NULL or this library's.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: *mut c_void,
    _value_references: *const u32,
    n_value_references: usize,
    _value_sizes: *const usize,
    _values: *const *const u8,
    _n_values: usize,
) -> i32 {
    if n_value_references == 0 {
        return OK;
    }
    // SAFETY: the caller's contract.
    unsafe { instance::unsupported(instance, "fmi3SetBinary: no Binary variables") }
}

/// Entry points these FMUs do not provide: logged, fmi3Error.
macro_rules! unsupported {
    ($($name:ident($($arg:ident: $t:ty),*);)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: not provided by these FMUs (see their model description); fmi3Error.")]
        ///
        /// # Safety
        /// `instance` NULL or this library's.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: *mut c_void $(, $arg: $t)*) -> i32 {
            $(let _ = $arg;)*
            // SAFETY: the caller's contract.
            unsafe { instance::unsupported(instance, stringify!($name)) }
        }
    )*};
}

unsupported! {
    fmi3EnterEventMode();
    fmi3EnterStepMode();
    fmi3EnterConfigurationMode();
    fmi3ExitConfigurationMode();
    fmi3EnterContinuousTimeMode();
    fmi3EvaluateDiscreteStates();
    fmi3ActivateModelPartition(clock_reference: u32, activation_time: f64);
    fmi3CompletedIntegratorStep(no_set: u8, enter_event_mode: *mut u8, terminate: *mut u8);
    fmi3GetFMUState(state: *mut *mut c_void);
    fmi3SetFMUState(state: *mut c_void);
    fmi3FreeFMUState(state: *mut *mut c_void);
    fmi3SerializedFMUStateSize(state: *mut c_void, size: *mut usize);
    fmi3SerializeFMUState(state: *mut c_void, serialized: *mut u8, size: usize);
    fmi3DeserializeFMUState(serialized: *const u8, size: usize, state: *mut *mut c_void);
    fmi3GetDirectionalDerivative(unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize);
    fmi3GetAdjointDerivative(unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize);
    fmi3GetOutputDerivatives(value_references: *const u32, n: usize, orders: *const i32, values: *mut f64, n_values: usize);
    fmi3GetNumberOfVariableDependencies(value_reference: u32, n: *mut usize);
    fmi3GetVariableDependencies(dependent: u32, element_indices_of_dependent: *mut usize, independents: *mut u32, element_indices_of_independents: *mut usize, dependency_kinds: *mut i32, n: usize);
    fmi3GetClock(value_references: *const u32, n: usize, values: *mut u8);
    fmi3SetClock(value_references: *const u32, n: usize, values: *const u8);
    fmi3GetIntervalDecimal(value_references: *const u32, n: usize, intervals: *mut f64, qualifiers: *mut i32);
    fmi3GetIntervalFraction(value_references: *const u32, n: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32);
    fmi3GetShiftDecimal(value_references: *const u32, n: usize, shifts: *mut f64);
    fmi3GetShiftFraction(value_references: *const u32, n: usize, counters: *mut u64, resolutions: *mut u64);
    fmi3SetIntervalDecimal(value_references: *const u32, n: usize, intervals: *const f64);
    fmi3SetIntervalFraction(value_references: *const u32, n: usize, counters: *const u64, resolutions: *const u64);
    fmi3SetShiftDecimal(value_references: *const u32, n: usize, shifts: *const f64);
    fmi3SetShiftFraction(value_references: *const u32, n: usize, counters: *const u64, resolutions: *const u64);
    fmi3UpdateDiscreteStates(discrete_states_need_update: *mut u8, terminate: *mut u8, nominals_changed: *mut u8, values_changed: *mut u8, next_event_time_defined: *mut u8, next_event_time: *mut f64);
    fmi3SetTime(time: f64);
    fmi3SetContinuousStates(states: *const f64, n: usize);
    fmi3GetContinuousStateDerivatives(derivatives: *mut f64, n: usize);
    fmi3GetEventIndicators(indicators: *mut f64, n: usize);
    fmi3GetContinuousStates(states: *mut f64, n: usize);
    fmi3GetNominalsOfContinuousStates(nominals: *mut f64, n: usize);
    fmi3GetNumberOfEventIndicators(n: *mut usize);
    fmi3GetNumberOfContinuousStates(n: *mut usize);
}
