//! The one place where core errors become Python exceptions.

use pyo3::PyErr;
use pyo3::exceptions::{PyKeyboardInterrupt, PyMemoryError, PyValueError};
use softgrasp_core::Error;

/// Maps a core error to the Python exception a user expects.
pub fn to_py_err(e: Error) -> PyErr {
    match e {
        Error::InvalidInput { .. } | Error::Geometry(_) => PyValueError::new_err(e.to_string()),
        Error::TooLarge(_) => PyMemoryError::new_err(e.to_string()),
        Error::Cancelled => PyKeyboardInterrupt::new_err("sweep cancelled"),
    }
}
