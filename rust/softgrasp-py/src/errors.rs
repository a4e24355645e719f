//! The one place where core errors become Python exceptions.

use pyo3::exceptions::{PyKeyboardInterrupt, PyMemoryError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyTuple, PyType};
use softgrasp_core::Error;

/// `softgrasp_rs.TooLargeError(ValueError, MemoryError)`, created on first use.
static TOO_LARGE: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// The exception class of [`Error::TooLarge`]: a request refused up front because its output
/// would be too large. It derives from both `ValueError` (a bad argument, like
/// `contact_patch_2d(n_points > 2**20)` or `sweep.GridTooLargeError`) and `MemoryError`.
fn too_large_type(py: Python<'_>) -> PyResult<&Bound<'_, PyType>> {
    TOO_LARGE
        .get_or_try_init(py, || {
            let bases = PyTuple::new(
                py,
                [
                    py.get_type::<PyValueError>(),
                    py.get_type::<PyMemoryError>(),
                ],
            )?;
            let namespace = PyDict::new(py);
            namespace.set_item("__module__", "softgrasp_rs")?;
            namespace.set_item(
                "__doc__",
                "A request refused before allocating: its output (a patch, a grid) would be \
                 too large. Both a ValueError and a MemoryError.",
            )?;
            let ty = py.import("builtins")?.getattr("type")?.call1((
                "TooLargeError",
                bases,
                namespace,
            ))?;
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
    }
}
