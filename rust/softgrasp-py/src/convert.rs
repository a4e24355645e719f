//! numpy ↔ Rust conversions and argument parsing, kept in one place.

use numpy::ndarray::Dimension;
use numpy::{PyReadonlyArray, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyOverflowError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBool;
use softgrasp_core::{ContactModel, PressureProfile};

/// A count argument (`n_points`, `edges`, `n_threads`, ...) as `usize`: a Python int of at
/// least `min` (TypeError if not an int; ValueError naming the argument and its minimum if
/// negative, below `min` or too large for the machine), so that no negative value surfaces as
/// PyO3's OverflowError. Larger limits are checked by the core with its own messages.
pub fn count(ob: &Bound<'_, PyAny>, name: &str, min: usize) -> PyResult<usize> {
    if ob.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!(
            "{name} must be an int, got bool"
        )));
    }
    let shown = || {
        ob.repr()
            .map_or_else(|_| "?".to_string(), |r| r.to_string())
    };
    let below =
        || PyValueError::new_err(format!("invalid {name}: must be >= {min}, got {}", shown()));
    let too_large = || PyValueError::new_err(format!("invalid {name}: too large, got {}", shown()));
    match ob.extract::<i64>() {
        Ok(v) if v < 0 => Err(below()),
        Ok(v) => match usize::try_from(v) {
            Ok(n) if n >= min => Ok(n),
            Ok(_) => Err(below()),
            Err(_) => Err(too_large()),
        },
        Err(e) if e.is_instance_of::<PyOverflowError>(ob.py()) => {
            Err(if ob.lt(0)? { below() } else { too_large() })
        }
        Err(_) => Err(PyTypeError::new_err(format!(
            "{name} must be an int, got {}",
            ob.get_type().name()?
        ))),
    }
}

/// Borrows a float64 array as a contiguous slice, or explains why it cannot.
pub fn as_slice<'a, D: Dimension>(
    name: &str,
    a: &'a PyReadonlyArray<'_, f64, D>,
) -> PyResult<&'a [f64]> {
    // numpy's `as_slice` also accepts Fortran order, whose flat order is not row-major.
    let err = || PyValueError::new_err(format!("{name} must be a C-contiguous float64 array"));
    if !a.is_c_contiguous() {
        return Err(err());
    }
    a.as_slice().map_err(|_| err())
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
            "unknown model '{name}': expected one of ('centre', 'top', 'bottom')"
        ))
    })
}

/// A pressure profile by name (`"uniform"`, `"hertz"`, `"winkler"`), or the ValueError users see.
pub fn profile(name: &str) -> PyResult<PressureProfile> {
    PressureProfile::parse(name).ok_or_else(|| {
        PyValueError::new_err(format!(
            "unknown profile '{name}': expected one of ('uniform', 'hertz', 'winkler')"
        ))
    })
}
