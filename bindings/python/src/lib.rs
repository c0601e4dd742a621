//! The native part of the Python module `tac` (`tac._tac`): thin wrappers over the Rust
//! crates, numpy arrays in and out, Rust errors as `tac.TacError` (a `ValueError`) with the
//! same message, the GIL released during batch work.

use numpy::{AllowTypeChange, PyArrayLikeDyn, PyUntypedArrayMethods};
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

mod control;
mod crane;
mod kinematics;
mod operability;
mod rao;
mod result;
mod sea;
mod sim;
mod workspace;

create_exception!(
    tac,
    TacError,
    PyValueError,
    "A value the TAC software refused: out of range, unreachable, malformed. The message is the \
     Rust error's, naming the field and the bound."
);

create_exception!(
    tac,
    TacWarning,
    pyo3::exceptions::PyUserWarning,
    "A value the TAC software accepted but doubts: a sea steeper than DNV's limit, where linear \
     wave theory does not hold; an RAO table used beyond its data."
);

/// Emits `message` as a `tac.TacWarning`.
pub(crate) fn warn(py: Python<'_>, message: &str) -> PyResult<()> {
    let category = py.get_type::<TacWarning>();
    let message = std::ffi::CString::new(message).unwrap_or_default();
    PyErr::warn(py, &category, &message, 1)
}

/// The value of an argument that was renamed: the new name's, or the old one's with a
/// `DeprecationWarning`; both or neither is a `TypeError`.
pub(crate) fn renamed<T>(
    py: Python<'_>,
    call: &str,
    new: (&str, Option<T>),
    old: (&str, Option<T>),
) -> PyResult<T> {
    match (new.1, old.1) {
        (Some(v), None) => Ok(v),
        (None, Some(v)) => {
            let category = py.get_type::<pyo3::exceptions::PyDeprecationWarning>();
            let message = format!(
                "{call}({}=...) is deprecated: the argument is {}",
                old.0, new.0
            );
            let message = std::ffi::CString::new(message).unwrap_or_default();
            PyErr::warn(py, &category, &message, 1)?;
            Ok(v)
        }
        (Some(_), Some(_)) => Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "{call}: give {} or its former name {}, not both",
            new.0, old.0
        ))),
        (None, None) => Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "{call}: missing the argument {}",
            new.0
        ))),
    }
}

/// Two arrays returned together.
pub(crate) type Pair<'py, A, B> = (Bound<'py, A>, Bound<'py, B>);

/// Maps any displayable Rust error to `TacError` with its message.
pub(crate) fn err<E: core::fmt::Display>(e: E) -> PyErr {
    TacError::new_err(e.to_string())
}

/// A text file: `OSError` when the OS refuses it, `TacError` (with the file and line) when it
/// is not UTF-8 text.
pub(crate) fn read_text(path: &std::path::Path) -> PyResult<String> {
    tac_sea::read_text(path).map_err(|e| match e {
        tac_sea::TextFileError::Io { .. } => pyo3::exceptions::PyOSError::new_err(e.to_string()),
        tac_sea::TextFileError::NotText(p) => err(p),
    })
}

/// Runs `work` on a thread of its own while the calling (Python) thread waits without the
/// GIL, looking for signals every 20 ms: when a signal handler raises (Ctrl-C:
/// KeyboardInterrupt), `stop` is set, the work (which must look at `stop`) is awaited and the
/// exception raised. So long calls stop within a poll interval of the work.
pub(crate) fn interruptible<T: Send>(
    py: Python<'_>,
    stop: &AtomicBool,
    work: impl FnOnce() -> T + Send,
) -> PyResult<T> {
    std::thread::scope(|scope| {
        let handle = scope.spawn(work);
        while !handle.is_finished() {
            if let Err(e) = py.check_signals() {
                stop.store(true, Ordering::Relaxed);
                let _ = py.detach(|| handle.join());
                return Err(e);
            }
            py.detach(|| std::thread::sleep(Duration::from_millis(20)));
        }
        py.detach(|| handle.join())
            .map_err(|_| PyRuntimeError::new_err("the computation's thread panicked"))
    })
}

/// Refuses an object array (or nested sequence) holding anything but numbers: numpy would turn
/// None into NaN.
fn only_numbers(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<()> {
    let py = obj.py();
    let np = py.import("numpy")?;
    let a = np.call_method1("asarray", (obj,))?;
    if a.getattr("dtype")?.getattr("kind")?.extract::<String>()? != "O" {
        return Ok(());
    }
    let numbers = py.import("numbers")?.getattr("Number")?;
    for (i, x) in a.call_method0("ravel")?.try_iter()?.enumerate() {
        let x = x?;
        if x.is_none() || !x.is_instance(&numbers)? {
            return Err(PyTypeError::new_err(format!(
                "{name}: element {i} (flattened) is {}, expected a float",
                x.repr().map_or_else(|_| "?".to_string(), |r| r.to_string())
            )));
        }
    }
    Ok(())
}

/// Whether `obj` is a pint quantity (a magnitude with units that converts).
fn is_quantity(obj: &Bound<'_, PyAny>) -> bool {
    ["magnitude", "units", "to", "to_base_units"]
        .iter()
        .all(|a| obj.hasattr(*a).unwrap_or(false))
}

/// The unit an argument's name states: `..._deg`, `..._rad_s`, `..._rad`, `..._s`, `..._m`.
fn unit_of_name(name: &str) -> Option<&'static str> {
    [
        ("_deg", "degree"),
        ("_rad_s", "radian / second"),
        ("_rad", "radian"),
        ("_s", "second"),
        ("_m", "meter"),
    ]
    .into_iter()
    .find(|(suffix, _)| name.ends_with(suffix))
    .map(|(_, unit)| unit)
}

/// The magnitude of a pint quantity in `unit` (None: SI base units, angles in radians), or
/// `obj` itself when it is not a quantity; a quantity of the wrong dimension is a `TypeError`
/// naming the argument.
pub(crate) fn magnitude<'py>(
    name: &str,
    obj: &Bound<'py, PyAny>,
    unit: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    if !is_quantity(obj) {
        return Ok(obj.clone());
    }
    let units = obj
        .getattr("units")
        .map_or_else(|_| String::new(), |u| u.to_string());
    // pint takes radians as dimensionless: 1 Hz would become 1 rad/s, not 2 pi.
    let per_time = obj
        .call_method1("check", ("1/[time]",))
        .and_then(|c| c.extract::<bool>())
        .unwrap_or(false);
    if unit == Some("radian / second") && per_time && !units.contains("radian") {
        return Err(PyTypeError::new_err(format!(
            "{name}: an angular frequency, in rad/s; a quantity in {units} (cycles) would be \
             taken as rad/s: multiply it by 2 pi rad first"
        )));
    }
    let converted = match unit {
        Some(u) => obj.call_method1("to", (u,)),
        None => obj.call_method0("to_base_units"),
    }
    .map_err(|e| {
        PyTypeError::new_err(format!(
            "{name}: a quantity in {units} cannot be taken as {} ({e})",
            unit.unwrap_or("SI base units")
        ))
    })?;
    converted.getattr("magnitude")
}

/// A float array of any shape from an array-like (or a pint quantity, converted to the unit
/// the argument's name states, else to SI base units), with its shape checked against `shape`
/// (`None`: any length on that axis). Wrong element types give `TypeError`, wrong shapes
/// `ValueError`, both naming the argument.
pub(crate) fn array<'py>(
    name: &str,
    obj: &Bound<'py, PyAny>,
    shape: &[Option<usize>],
) -> PyResult<PyArrayLikeDyn<'py, f64, AllowTypeChange>> {
    let obj = &magnitude(name, obj, unit_of_name(name))?;
    only_numbers(name, obj)?;
    let a: PyArrayLikeDyn<'py, f64, AllowTypeChange> = obj.extract().map_err(|e: PyErr| {
        PyTypeError::new_err(format!(
            "{name}: expected an array of floats, got {} ({e})",
            obj.get_type()
                .name()
                .map_or_else(|_| "?".to_string(), |n| n.to_string())
        ))
    })?;
    shape_mismatch(name, a.shape(), shape).map_or(Ok(a), |m| Err(PyValueError::new_err(m)))
}

/// A one-dimensional float array, copied ([`array`] of any length).
pub(crate) fn floats(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    Ok(array(name, obj, &[None])?
        .as_array()
        .iter()
        .copied()
        .collect())
}

/// The message when an array's shape `got` is not `shape` (None: any length), or None.
pub(crate) fn shape_mismatch(name: &str, got: &[usize], shape: &[Option<usize>]) -> Option<String> {
    let fits = got.len() == shape.len()
        && got
            .iter()
            .zip(shape)
            .all(|(g, w)| w.is_none_or(|w| *g == w));
    if fits {
        return None;
    }
    let want: Vec<String> = shape
        .iter()
        .map(|w| w.map_or_else(|| "N".to_string(), |w| w.to_string()))
        .collect();
    Some(format!(
        "{name}: expected shape ({}), got {got:?}",
        want.join(", ")
    ))
}

/// Calls `module.function(*args)` of the package's Python part (labelling with xarray,
/// Capytaine and wavespectra readers live there, beside the libraries they use).
pub(crate) fn python<'py>(
    py: Python<'py>,
    module: &str,
    function: &str,
    args: impl pyo3::call::PyCallArgs<'py>,
) -> PyResult<Bound<'py, PyAny>> {
    py.import(module)?.call_method1(function, args)
}

/// Three floats from an array-like of shape (3,).
pub(crate) fn vec3(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<[f64; 3]> {
    let a = array(name, obj, &[Some(3)])?;
    let v = a.as_array();
    Ok([v[[0]], v[[1]], v[[2]]])
}

/// Six floats from an array-like of shape (6,).
pub(crate) fn vec6(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<[f64; 6]> {
    let a = array(name, obj, &[Some(6)])?;
    let v = a.as_array();
    Ok(core::array::from_fn(|i| v[[i]]))
}

/// Rows of an (N, 3) array-like, copied (so that work on them can run without the GIL).
pub(crate) fn rows3(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<[f64; 3]>> {
    let a = array(name, obj, &[None, Some(3)])?;
    let v = a.as_array();
    Ok((0..v.shape()[0])
        .map(|i| [v[[i, 0]], v[[i, 1]], v[[i, 2]]])
        .collect())
}

/// The TAC crane-head software: kinematics, workspace, crane, sea states and vessels, the
/// controller and the closed-loop simulator.
#[pymodule]
fn _tac(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("TacError", m.py().get_type::<TacError>())?;
    m.add("TacWarning", m.py().get_type::<TacWarning>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    kinematics::register(m)?;
    workspace::register(m)?;
    crane::register(m)?;
    rao::register(m)?;
    sea::register(m)?;
    control::register(m)?;
    sim::register(m)?;
    result::register(m)?;
    operability::register(m)?;
    Ok(())
}
