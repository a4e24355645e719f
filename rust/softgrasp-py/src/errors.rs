//! The one place where errors become Python exceptions: every one the bindings raise is a
//! `softgrasp_rs.errors.SoftgraspError` (and the built-in class it refines).

use pyo3::exceptions::{PyKeyboardInterrupt, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;
use softgrasp_core::Error;

/// `ArgumentError(SoftgraspError, ValueError)`, `ArgumentTypeError(SoftgraspError, TypeError)`
/// and `TooLargeError(ArgumentError, MemoryError)`, looked up on first use: the classes are
/// defined once, in Python (`softgrasp_rs.errors`), so that `except` clauses, the aliases and
/// the kernel name the same classes.
static ARGUMENT: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static ARGUMENT_TYPE: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static TOO_LARGE: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// An exception of class `softgrasp_rs.errors.{class}` with `message`; if the class cannot be
/// imported (the package half-installed), the built-in `fallback` with the same message.
fn raise(
    cell: &'static PyOnceLock<Py<PyType>>,
    class: &str,
    message: String,
    fallback: fn(String) -> PyErr,
) -> PyErr {
    Python::attach(|py| {
        let ty = cell.get_or_try_init(py, || {
            let ty = py.import("softgrasp_rs.errors")?.getattr(class)?;
            Ok::<_, PyErr>(ty.cast_into::<PyType>()?.unbind())
        });
        match ty {
            Ok(ty) => PyErr::from_type(ty.bind(py).clone(), message),
            Err(_) => fallback(message),
        }
    })
}

/// A bad argument value: `softgrasp_rs.errors.ArgumentError` (a `ValueError`). The message
/// says which argument, what was wrong and what is allowed.
pub fn value_error(message: impl Into<String>) -> PyErr {
    raise(&ARGUMENT, "ArgumentError", message.into(), |m| {
        PyValueError::new_err(m)
    })
}

/// An argument of the wrong type: `softgrasp_rs.errors.ArgumentTypeError` (a `TypeError`).
pub fn type_error(message: impl Into<String>) -> PyErr {
    raise(&ARGUMENT_TYPE, "ArgumentTypeError", message.into(), |m| {
        PyTypeError::new_err(m)
    })
}

/// A request refused up front because its output would be too large:
/// `softgrasp_rs.errors.TooLargeError` (a `ValueError` and a `MemoryError`).
pub fn too_large_error(message: impl Into<String>) -> PyErr {
    raise(&TOO_LARGE, "TooLargeError", message.into(), |m| {
        PyValueError::new_err(m)
    })
}

/// Maps a core error to the Python exception a user expects.
pub fn to_py_err(e: Error) -> PyErr {
    match e {
        Error::InvalidInput { .. } | Error::Argument { .. } | Error::Geometry(_) => {
            value_error(e.to_string())
        }
        Error::TooLarge(_) => too_large_error(e.to_string()),
        Error::Cancelled => PyKeyboardInterrupt::new_err("sweep cancelled"),
        Error::Tagged { error, .. } => to_py_err(*error),
    }
}
