//! Bindings of the closed-form θ_max models (eq. 19, 21, 22, 31, 32).

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use softgrasp_core::{theta_max_asymmetric, theta_max_symmetric};

use crate::convert::mu_arc_pairs;
use crate::errors::to_py_err;
use crate::models;

/// θ_max in radians for each (μ, s) pair (1-D float64 arrays of equal length).
#[pyfunction]
#[pyo3(signature = (mu, arc_length, radius, model, asymmetric = false))]
pub fn theta_max_closed_form<'py>(
    py: Python<'py>,
    mu: PyReadonlyArray1<'py, f64>,
    arc_length: PyReadonlyArray1<'py, f64>,
    radius: f64,
    model: &str,
    asymmetric: bool,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let model = models::closed_form(model)?;
    let (mu, s) = mu_arc_pairs(&mu, &arc_length)?;
    let f = if asymmetric {
        theta_max_asymmetric
    } else {
        theta_max_symmetric
    };
    let out: Vec<f64> = py
        .detach(|| {
            mu.iter()
                .zip(s)
                .map(|(&m, &a)| f(model, m, a, radius))
                .collect::<softgrasp_core::Result<Vec<f64>>>()
        })
        .map_err(to_py_err)?;
    Ok(out.into_pyarray(py))
}
