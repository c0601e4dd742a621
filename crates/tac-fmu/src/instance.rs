//! What the FMI 2.0 and 3.0 entry points share: an instance behind the opaque pointer (tagged,
//! so that NULL or a freed-and-zeroed pointer is refused), the environment's logger, the
//! instantiation token, and the guard that keeps a panic from crossing the C boundary.

use crate::model::Model;
use crate::vars::{Kind, Ty};
use std::ffi::{CStr, CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

/// fmi2OK / fmi3OK.
pub(crate) const OK: i32 = 0;
/// fmi2Discard / fmi3Discard: a step that ran out of scenario.
pub(crate) const DISCARD: i32 = 2;
/// fmi2Error / fmi3Error.
pub(crate) const ERROR: i32 = 3;
/// fmi2Fatal / fmi3Fatal.
pub(crate) const FATAL: i32 = 4;

/// FMI 2.0's logger (variadic: the message is a printf format; this library passes "%s").
pub(crate) type Logger2 =
    unsafe extern "C" fn(*mut c_void, *const c_char, i32, *const c_char, *const c_char, ...);

/// FMI 3.0's logMessage.
pub(crate) type Logger3 = unsafe extern "C" fn(*mut c_void, i32, *const c_char, *const c_char);

/// Where messages go.
#[derive(Clone, Copy)]
pub(crate) enum Log {
    V2(Option<Logger2>, *mut c_void),
    V3(Option<Logger3>, *mut c_void),
}

const TAG: u64 = 0x7461_632d_666d_7531;

/// One FMU instance.
pub(crate) struct Instance {
    tag: u64,
    name: CString,
    pub(crate) model: Model,
    log: Log,
    pub(crate) logging: bool,
    /// FMI 2.0's SetupExperiment: start and stop time.
    pub(crate) experiment: (f64, Option<f64>),
}

/// The instantiation token of `kind` with the scenario text `toml`: FNV-1a of both.
pub fn token(kind: Kind, toml: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in kind.model_name().bytes().chain([0]).chain(toml.bytes()) {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{{{}-{h:016x}}}", kind.model_name())
}

/// Runs `f`, turning a panic into `on_panic` (and a message on stderr): nothing unwinds
/// through the C ABI.
pub(crate) fn guard<R>(on_panic: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(on_panic)
}

/// A C string, or `None` for NULL or invalid UTF-8.
///
/// # Safety
/// `p` NULL or a NUL-terminated string.
pub(crate) unsafe fn text<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller's contract.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

impl Instance {
    /// A new instance, or why not (logged by the caller).
    pub(crate) fn new(
        name: &str,
        token_given: &str,
        resources: &Path,
        log: Log,
        logging: bool,
    ) -> Result<Box<Self>, String> {
        let kind = if token_given.starts_with(&format!("{{{}-", Kind::Controller.model_name())) {
            Kind::Controller
        } else if token_given.starts_with(&format!("{{{}-", Kind::Plant.model_name())) {
            Kind::Plant
        } else {
            return Err(format!(
                "instantiation token {token_given:?} is not a tac FMU's"
            ));
        };
        let text = std::fs::read_to_string(resources.join("scenario.toml")).map_err(|e| {
            format!(
                "{}: {e} (the FMU's resources)",
                resources.join("scenario.toml").display()
            )
        })?;
        let expected = token(kind, &text);
        if expected != token_given {
            return Err(format!(
                "instantiation token {token_given:?}, but these resources are {expected:?}"
            ));
        }
        Ok(Box::new(Self {
            tag: TAG,
            name: CString::new(name.replace('\0', "")).unwrap_or_default(),
            model: Model::new(kind, resources)?,
            log,
            logging,
            experiment: (0.0, None),
        }))
    }

    /// Writes a message through the environment's logger (errors always; others when
    /// logging is on).
    pub(crate) fn log(&self, status: i32, message: &str) {
        log_to(self.log, &self.name, self.logging, status, message);
    }

    /// `status` for a result, its error logged.
    pub(crate) fn status(&self, r: Result<(), String>) -> i32 {
        match r {
            Ok(()) => OK,
            Err(e) => {
                self.log(ERROR, &e);
                ERROR
            }
        }
    }
}

/// Writes a message through `log` (errors always; others when `logging` is on).
pub(crate) fn log_to(log: Log, name: &CStr, logging: bool, status: i32, message: &str) {
    if status < ERROR && !logging {
        return;
    }
    let category: &CStr = if status >= ERROR {
        c"logStatusError"
    } else {
        c"logEvents"
    };
    let Ok(msg) = CString::new(message.replace('\0', " ")) else {
        return;
    };
    match log {
        // SAFETY: the environment gave this function and its environment pointer for this
        // purpose; the format is "%s" with one string argument.
        Log::V2(Some(f), env) => unsafe {
            f(
                env,
                name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        },
        // SAFETY: as above; FMI 3.0's message is not a format.
        Log::V3(Some(f), env) => unsafe { f(env, status, category.as_ptr(), msg.as_ptr()) },
        _ => eprintln!("{}: {message}", name.to_string_lossy()),
    }
}

/// Puts an instance behind an opaque pointer.
pub(crate) fn into_raw(i: Box<Instance>) -> *mut c_void {
    Box::into_raw(i).cast()
}

/// The instance behind `p`, if it is one.
///
/// # Safety
/// `p` NULL or a pointer returned by this library's instantiate and not yet freed, not used
/// by another call at the same time.
pub(crate) unsafe fn get<'a>(p: *mut c_void) -> Option<&'a mut Instance> {
    let i = p.cast::<Instance>();
    // SAFETY: the caller's contract; the tag is checked before the rest is used.
    let i = unsafe { i.as_mut() }?;
    (i.tag == TAG).then_some(i)
}

/// Frees the instance behind `p` (NULL: nothing).
///
/// # Safety
/// As [`get`]; `p` is not used again.
pub(crate) unsafe fn free(p: *mut c_void) {
    // SAFETY: the caller's contract.
    if let Some(i) = unsafe { get(p) } {
        i.tag = 0;
        // SAFETY: `p` came from `into_raw` (the tag says so) and is freed once (the tag is
        // cleared first).
        drop(unsafe { Box::from_raw(p.cast::<Instance>()) });
    }
}

/// Runs `f` on the instance behind `p` under the panic guard; Error for NULL or a pointer that
/// is not one of this library's instances.
///
/// # Safety
/// As [`get`].
pub(crate) unsafe fn with(p: *mut c_void, f: impl FnOnce(&mut Instance) -> i32) -> i32 {
    guard(FATAL, || {
        // SAFETY: the caller's contract.
        match unsafe { get(p) } {
            Some(i) => f(i),
            None => ERROR,
        }
    })
}

/// Reads `n` value references.
///
/// # Safety
/// `vr` NULL or readable for `n`.
pub(crate) unsafe fn refs<'a>(vr: *const u32, n: usize) -> Option<&'a [u32]> {
    if n == 0 {
        return Some(&[]);
    }
    if vr.is_null() {
        return None;
    }
    // SAFETY: the caller's contract.
    Some(unsafe { std::slice::from_raw_parts(vr, n) })
}

/// Gets `n` values of type `ty` into `out`, converted by `conv`.
///
/// # Safety
/// `p` as [`get`]; `vr` and `out` NULL or valid for `n`.
pub(crate) unsafe fn get_values<T>(
    p: *mut c_void,
    vr: *const u32,
    n: usize,
    out: *mut T,
    ty: Ty,
    conv: fn(f64) -> T,
) -> i32 {
    guard(FATAL, || {
        // SAFETY: the caller's contract.
        let Some(inst) = (unsafe { get(p) }) else {
            return ERROR;
        };
        // SAFETY: the caller's contract.
        let Some(refs) = (unsafe { refs(vr, n) }) else {
            inst.log(ERROR, "value references: NULL");
            return ERROR;
        };
        if n > 0 && out.is_null() {
            inst.log(ERROR, "values: NULL");
            return ERROR;
        }
        for (k, &r) in refs.iter().enumerate() {
            match inst.model.get(r, ty) {
                // SAFETY: `out` is writable for `n` values, k < n.
                Ok(x) => unsafe { out.add(k).write(conv(x)) },
                Err(e) => {
                    inst.log(ERROR, &e);
                    return ERROR;
                }
            }
        }
        OK
    })
}

/// Sets `n` values of type `ty` from `values`, converted by `conv`.
///
/// # Safety
/// `p` as [`get`]; `vr` and `values` NULL or readable for `n`.
pub(crate) unsafe fn set_values<T: Copy>(
    p: *mut c_void,
    vr: *const u32,
    n: usize,
    values: *const T,
    ty: Ty,
    conv: fn(T) -> f64,
) -> i32 {
    guard(FATAL, || {
        // SAFETY: the caller's contract.
        let Some(inst) = (unsafe { get(p) }) else {
            return ERROR;
        };
        // SAFETY: the caller's contract.
        let Some(refs) = (unsafe { refs(vr, n) }) else {
            inst.log(ERROR, "value references: NULL");
            return ERROR;
        };
        if n > 0 && values.is_null() {
            inst.log(ERROR, "values: NULL");
            return ERROR;
        }
        for (k, &r) in refs.iter().enumerate() {
            // SAFETY: `values` is readable for `n` values, k < n.
            let x = conv(unsafe { values.add(k).read() });
            if let Err(e) = inst.model.set(r, ty, x) {
                inst.log(ERROR, &e);
                return ERROR;
            }
        }
        OK
    })
}

/// An entry point the FMUs do not provide (their model description says so): logged, Error.
///
/// # Safety
/// `p` as [`get`].
pub(crate) unsafe fn unsupported(p: *mut c_void, name: &str) -> i32 {
    guard(FATAL, || {
        // SAFETY: the caller's contract.
        if let Some(inst) = unsafe { get(p) } {
            inst.log(ERROR, &format!("{name} is not supported by this FMU"));
        }
        ERROR
    })
}
