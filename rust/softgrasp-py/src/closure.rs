//! Bindings of `softgrasp_core::closure`: the rigorous force-closure test, Ferrari–Canny ε,
//! the closure margin and Nguyen's two-contact test. The GIL is released during the work.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray2, PyReadonlyArray3, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use softgrasp_core::closure::{ClosureQuery, closure_query, closure_query_batch};

use crate::errors::to_py_err;

fn one(py: Python<'_>, w: &PyReadonlyArray2<'_, f64>, q: ClosureQuery) -> PyResult<f64> {
    let dim = w.shape()[1];
    let flat = w
        .as_slice()
        .map_err(|_| PyValueError::new_err("wrenches must be a C-contiguous float64 array"))?;
    py.detach(|| closure_query(flat, dim, q)).map_err(to_py_err)
}

fn batch(py: Python<'_>, w: &PyReadonlyArray3<'_, f64>, q: ClosureQuery) -> PyResult<Vec<f64>> {
    let [b, m, dim] = [w.shape()[0], w.shape()[1], w.shape()[2]];
    let flat = w
        .as_slice()
        .map_err(|_| PyValueError::new_err("wrenches must be a C-contiguous float64 array"))?;
    let mut out = vec![0.0; b];
    if b == 0 {
        return Ok(out);
    }
    py.detach(|| closure_query_batch(flat, m, dim, q, &mut out))
        .map_err(to_py_err)?;
    Ok(out)
}

/// Rigorous force-closure test of one wrench set, shape (M, 3) or (M, 6).
#[pyfunction]
pub fn force_closure(py: Python<'_>, wrenches: PyReadonlyArray2<'_, f64>) -> PyResult<bool> {
    Ok(one(py, &wrenches, ClosureQuery::ForceClosure)? != 0.0)
}

/// Ferrari–Canny ε of one wrench set (0 when not in force closure).
#[pyfunction]
pub fn epsilon_quality(py: Python<'_>, wrenches: PyReadonlyArray2<'_, f64>) -> PyResult<f64> {
    one(py, &wrenches, ClosureQuery::Epsilon)
}

/// Scale-free closure margin of one wrench set (force closure iff margin > FC_TOL).
#[pyfunction]
pub fn closure_margin(py: Python<'_>, wrenches: PyReadonlyArray2<'_, f64>) -> PyResult<f64> {
    one(py, &wrenches, ClosureQuery::Margin)
}

/// Force closure of each of B wrench sets, shape (B, M, 3) or (B, M, 6).
#[pyfunction]
pub fn force_closure_batch<'py>(
    py: Python<'py>,
    wrenches: PyReadonlyArray3<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    let v = batch(py, &wrenches, ClosureQuery::ForceClosure)?;
    Ok(v.into_iter()
        .map(|x| x != 0.0)
        .collect::<Vec<bool>>()
        .into_pyarray(py))
}

/// Ferrari–Canny ε of each of B wrench sets, shape (B, M, 3) or (B, M, 6).
#[pyfunction]
pub fn epsilon_quality_batch<'py>(
    py: Python<'py>,
    wrenches: PyReadonlyArray3<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    Ok(batch(py, &wrenches, ClosureQuery::Epsilon)?.into_pyarray(py))
}

/// Closure margin of each of B wrench sets.
#[pyfunction]
pub fn closure_margin_batch<'py>(
    py: Python<'py>,
    wrenches: PyReadonlyArray3<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    Ok(batch(py, &wrenches, ClosureQuery::Margin)?.into_pyarray(py))
}

/// The tolerance `FC_TOL` of the rigorous test (see the core crate's docs).
#[pyfunction]
pub fn closure_tolerance() -> f64 {
    softgrasp_core::FC_TOL
}

/// Checks one (x, y) argument of [`nguyen_two_contacts`]: finite, and non-zero for a normal.
fn check_xy(name: &str, v: [f64; 2], normal: bool) -> PyResult<()> {
    if !(v[0].is_finite() && v[1].is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{name} must be finite, got ({}, {})",
            v[0], v[1]
        )));
    }
    if normal && v == [0.0, 0.0] {
        return Err(PyValueError::new_err(format!(
            "{name} must be a non-zero normal vector"
        )));
    }
    Ok(())
}

/// Nguyen's planar two-contact test: points and inward normals as (x, y) pairs, μ ≥ 0.
///
/// Raises ValueError for non-finite input, a zero normal, μ < 0 or equal points.
#[pyfunction]
pub fn nguyen_two_contacts(
    p1: [f64; 2],
    n1: [f64; 2],
    p2: [f64; 2],
    n2: [f64; 2],
    mu: f64,
) -> PyResult<bool> {
    check_xy("p1", p1, false)?;
    check_xy("n1", n1, true)?;
    check_xy("p2", p2, false)?;
    check_xy("n2", n2, true)?;
    softgrasp_core::error::check_non_negative("mu", mu).map_err(to_py_err)?;
    if p1 == p2 {
        return Err(PyValueError::new_err(
            "p1 and p2 must be distinct contact points",
        ));
    }
    Ok(softgrasp_core::closure::nguyen_two_contacts_xy(
        p1, n1, p2, n2, mu,
    ))
}
