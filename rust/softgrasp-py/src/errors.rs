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

/// `softgrasp_rs.errors.InvalidInputError(SoftgraspError, ValueError)`, looked up on first use.
static INVALID_INPUT: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// The class `name` of `softgrasp_rs.errors`, cached in `cell`.
fn error_type<'py>(
    py: Python<'py>,
    cell: &'py PyOnceLock<Py<PyType>>,
    name: &str,
) -> PyResult<&'py Bound<'py, PyType>> {
    cell.get_or_try_init(py, || {
        let ty = py.import("softgrasp_rs.errors")?.getattr(name)?;
        Ok::<_, PyErr>(ty.cast_into::<PyType>()?.unbind())
    })
    .map(|t| t.bind(py))
}

/// The exception class of [`Error::TooLarge`]: a request refused up front because its output
/// would be too large, both a `ValueError` and a `MemoryError`.
fn too_large_type(py: Python<'_>) -> PyResult<&Bound<'_, PyType>> {
    error_type(py, &TOO_LARGE, "TooLargeError")
}

/// Maps a core error to the Python exception a user expects.
pub fn to_py_err(e: Error) -> PyErr {
    match e {
        Error::InvalidInput { .. } | Error::Argument { .. } | Error::Geometry(_) => Python::attach(
            |py| match error_type(py, &INVALID_INPUT, "InvalidInputError") {
                Ok(ty) => PyErr::from_type(ty.clone(), e.to_string()),
                Err(_) => PyValueError::new_err(e.to_string()),
            },
        ),
        Error::TooLarge(_) => Python::attach(|py| match too_large_type(py) {
            Ok(ty) => PyErr::from_type(ty.clone(), e.to_string()),
            Err(err) => err,
        }),
        Error::Cancelled => PyKeyboardInterrupt::new_err("sweep cancelled"),
    }
}
