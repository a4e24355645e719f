//! Bindings of `softgrasp_core::contact_model`: torsion, limit surfaces and MuJoCo
//! coefficients of a spatial patch, and the limit curve of a planar one, given as numpy arrays
//! `(points, normals, weights)`.
//! The GIL is released; Ctrl-C stops a long call (see [`interruptible`]).

use nalgebra::Vector3;
use numpy::{PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use softgrasp_core::contact_model::{self, Checkpoint, PatchFrame};
use softgrasp_core::{Error, PlanarPatch, SpatialPatch};

use crate::convert::{Rows, count, flat_rows, point_rows};
use crate::errors::to_py_err;

/// Runs `f` with the GIL released, handing it a [`Checkpoint`] that checks for a pending
/// Ctrl-C (taking the GIL for a moment, every `CHECK_EVERY` sample evaluations): a long call
/// stops with the `KeyboardInterrupt`.
pub(crate) fn interruptible<T: Send>(
    py: Python<'_>,
    f: impl FnOnce(&mut Checkpoint<'_>) -> softgrasp_core::Result<T> + Send,
) -> PyResult<T> {
    let mut pending: Option<PyErr> = None;
    let result = py.detach(|| {
        let mut check = || {
            Python::attach(|py| py.check_signals()).map_err(|e| {
                pending = Some(e);
                Error::Cancelled
            })
        };
        f(&mut Checkpoint::new(&mut check))
    });
    result.map_err(|e| match (e, pending.take()) {
        (Error::Cancelled, Some(interrupt)) => interrupt,
        (e, _) => to_py_err(e),
    })
}

/// A 3-vector as a Python tuple.
type Vec3 = (f64, f64, f64);
/// `(centre, normal, e1, e2)` of a patch frame.
type Frame = (Vec3, Vec3, Vec3, Vec3);

fn vec3(v: &Vector3<f64>) -> Vec3 {
    (v.x, v.y, v.z)
}

fn frame(f: &PatchFrame) -> Frame {
    (vec3(&f.centre), vec3(&f.normal), vec3(&f.e1), vec3(&f.e2))
}

/// A patch's `(points, normals, weights)` arrays, as the Python layer passes them.
type PatchRows<'py> = (
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray1<'py, f64>,
);

/// The checked rows of a patch's arrays.
fn rows<const D: usize>((points, normals, weights): &PatchRows<'_>) -> PyResult<Rows<D>> {
    point_rows(points, normals, Some(weights))
}

fn spatial(patch: &PatchRows<'_>) -> PyResult<SpatialPatch> {
    let r = rows(patch)?;
    Ok(SpatialPatch {
        points: r.points,
        normals: r.normals,
        weights: r.weights,
        area: 0.0,
    })
}

/// `(tau_max, gamma, centre_of_rotation, (centre, normal, e1, e2))` of a patch.
#[pyfunction]
pub fn max_torsion(
    py: Python<'_>,
    patch: PatchRows<'_>,
    mu: f64,
    normal_force: f64,
) -> PyResult<(f64, f64, Vec3, Frame)> {
    let p = spatial(&patch)?;
    let t = interruptible(py, |cp| {
        contact_model::max_torsion_with(&p, mu, normal_force, cp)
    })?;
    Ok((
        t.tau_max,
        t.gamma,
        vec3(&t.centre_of_rotation),
        frame(&t.frame),
    ))
}

/// `(samples (K, 3), force_max, torque_max, fit_error, tau_max, frame)` of a patch.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn limit_surface<'py>(
    py: Python<'py>,
    patch: PatchRows<'py>,
    mu: f64,
    normal_force: f64,
    n_directions: &Bound<'_, PyAny>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, f64, f64, f64, f64, Frame)> {
    let k = count(n_directions, "n_directions", 0)?;
    let p = spatial(&patch)?;
    let ls = interruptible(py, |cp| {
        contact_model::limit_surface_with(&p, mu, normal_force, k, cp)
    })?;
    Ok((
        flat_rows::<3>(py, ls.samples.as_flattened().to_vec()),
        ls.force_max,
        ls.torque_max,
        ls.fit_error,
        ls.tau_max,
        frame(&ls.frame),
    ))
}

/// MuJoCo `(sliding, torsional, rolling)` friction of a patch.
#[pyfunction]
pub fn mujoco_friction(py: Python<'_>, patch: PatchRows<'_>, mu: f64) -> PyResult<(f64, f64, f64)> {
    let p = spatial(&patch)?;
    let m = interruptible(py, |cp| contact_model::mujoco_friction_with(&p, mu, cp))?;
    Ok((m.sliding, m.torsional, m.rolling))
}

/// `(samples (K, 2), force_max, torque_max, fit_error, tau_max, centre, normal)` of a planar
/// patch's limit curve.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn limit_curve<'py>(
    py: Python<'py>,
    patch: PatchRows<'py>,
    mu: f64,
    normal_force: f64,
    n_directions: &Bound<'_, PyAny>,
) -> PyResult<(
    Bound<'py, PyArray2<f64>>,
    f64,
    f64,
    f64,
    f64,
    (f64, f64),
    (f64, f64),
)> {
    let k = count(n_directions, "n_directions", 0)?;
    let r = rows(&patch)?;
    let patch = PlanarPatch {
        points: r.points,
        normals: r.normals,
        weights: r.weights,
        arc_length: 0.0,
    };
    let c = interruptible(py, |cp| {
        contact_model::limit_curve_with(&patch, mu, normal_force, k, cp)
    })?;
    Ok((
        flat_rows::<2>(py, c.samples.as_flattened().to_vec()),
        c.force_max,
        c.torque_max,
        c.fit_error,
        c.tau_max,
        (c.centre.x, c.centre.y),
        (c.normal.x, c.normal.y),
    ))
}
