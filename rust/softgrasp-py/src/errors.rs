//! The one place where core errors become Python exceptions.

use pyo3::exceptions::{PyKeyboardInterrupt, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;
use softgrasp_core::Error;

/// `softgrasp_rs.errors.TooLargeError(SoftgraspError, ValueError, MemoryError)`, looked up on
/// first use (the class is defined once, in Python, so that `except` clauses and the
/// `GridTooLargeError` alias name the same class).
static TOO_LARGE: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// The exception class of [`Error::TooLarge`]: a request refused up front because its output
/// would be too large, both a `ValueError` and a `MemoryError`.
fn too_large_type(py: Python<'_>) -> PyResult<&Bound<'_, PyType>> {
    TOO_LARGE
        .get_or_try_init(py, || {
            let ty = py.import("softgrasp_rs.errors")?.getattr("TooLargeError")?;
            Ok::<_, PyErr>(ty.cast_into::<PyType>()?.unbind())
        })
        .map(|t| t.bind(py))
}

/// Maps a core error to the Python exception a user expects.
pub fn to_py_err(e: Error) -> PyErr {
    match e {
        Error::InvalidInput { .. } | Error::Argument { .. } | Error::Geometry(_) => {
            PyValueError::new_err(e.to_string())
        }
        Error::TooLarge(_) => Python::attach(|py| match too_large_type(py) {
            Ok(ty) => PyErr::from_type(ty.clone(), e.to_string()),
            Err(err) => err,
        }),
        Error::Cancelled => PyKeyboardInterrupt::new_err("sweep cancelled"),
        Error::Tagged { error, .. } => to_py_err(*error),
    }
}
