//! numpy ↔ Rust conversions and argument parsing, kept in one place.

use numpy::PyReadonlyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use softgrasp_core::ContactModel;

/// Borrows a 1-D float64 array as a contiguous slice, or explains why it cannot.
pub fn as_slice<'a>(name: &str, a: &'a PyReadonlyArray1<'_, f64>) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|_| PyValueError::new_err(format!("{name} must be a C-contiguous float64 array")))
}

/// Parses a closed-form model name.
pub fn closed_form_model(name: &str) -> PyResult<ContactModel> {
    ContactModel::parse(name).ok_or_else(|| {
        PyValueError::new_err(format!(
            "unknown model {name:?}: expected one of 'centre', 'top', 'bottom'"
        ))
    })
}
