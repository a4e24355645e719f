//! numpy ↔ Rust conversions and argument parsing, kept in one place.

use numpy::ndarray::Dimension;
use numpy::{PyReadonlyArray, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use softgrasp_core::ContactModel;

/// Borrows a float64 array as a contiguous slice, or explains why it cannot.
pub fn as_slice<'a, D: Dimension>(
    name: &str,
    a: &'a PyReadonlyArray<'_, f64, D>,
) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|_| PyValueError::new_err(format!("{name} must be a C-contiguous float64 array")))
}

/// Borrows an `(n, dim)` C-contiguous float64 array as a flat row-major slice.
pub fn as_rows<'a>(
    name: &str,
    a: &'a PyReadonlyArray2<'_, f64>,
    dim: usize,
) -> PyResult<&'a [f64]> {
    if a.shape()[1] != dim {
        return Err(PyValueError::new_err(format!(
            "{name} must have shape (n, {dim}), got {:?}",
            a.shape()
        )));
    }
    as_slice(name, a)
}

/// `Ok` if every argument has the same `what` (e.g. "length"), else a ValueError
/// "a, b and c must have the same {what}, got 1, 2 and 3".
pub fn same_len(what: &str, args: &[(&str, usize)]) -> PyResult<()> {
    let Some(&(_, first)) = args.first() else {
        return Ok(());
    };
    if args.iter().all(|&(_, n)| n == first) {
        return Ok(());
    }
    let names: Vec<&str> = args.iter().map(|&(name, _)| name).collect();
    let lens: Vec<String> = args.iter().map(|&(_, n)| n.to_string()).collect();
    Err(PyValueError::new_err(format!(
        "{} must have the same {what}, got {}",
        and_list(&names),
        and_list(&lens)
    )))
}

/// `a`, `a and b`, `a, b and c`, …
fn and_list<S: AsRef<str>>(items: &[S]) -> String {
    match items {
        [] => String::new(),
        [one] => one.as_ref().to_string(),
        [init @ .., last] => {
            let init: Vec<&str> = init.iter().map(AsRef::as_ref).collect();
            format!("{} and {}", init.join(", "), last.as_ref())
        }
    }
}

/// Parses a closed-form model name.
pub fn closed_form_model(name: &str) -> PyResult<ContactModel> {
    ContactModel::parse(name).ok_or_else(|| {
        PyValueError::new_err(format!(
            "unknown model {name:?}: expected one of 'centre', 'top', 'bottom'"
        ))
    })
}
