//! Bindings of `softgrasp_core::grasp::batch`: labels and least friction of grasp batches,
//! filled chunk by chunk into caller-owned numpy arrays (finished chunks survive Ctrl-C).
//! The driver (chunks, threads) is the core's; this layer converts and reports progress.

use numpy::{PyReadonlyArray4, PyReadwriteArray1, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use softgrasp_core::Error;
use softgrasp_core::grasp::batch::{self, BatchSpec, poses_from_matrices};
use softgrasp_core::model::GRASP;
use softgrasp_core::patch::PatchLayout;
use softgrasp_core::placement::TipPose;
use softgrasp_core::reason::Reason;
use softgrasp_core::sweep::chunk::resolve_threads;

use crate::convert::count;
use crate::errors::to_py_err;
use crate::grasp::{PyFingertip, PyObject3};
use crate::sweep::{between, progress_arg};

/// The `(B, F)` of a `(B, F, 4, 4)` pose array and its poses, each checked and converted
/// once (errors name the grasp and fingertip).
fn batch_poses(a: &PyReadonlyArray4<'_, f64>) -> PyResult<(usize, Vec<TipPose>)> {
    let s = a.shape();
    if s[2] != 4 || s[3] != 4 {
        return Err(PyValueError::new_err(format!(
            "poses must have shape (B, F, 4, 4) (B grasps of F fingertip transforms), got {s:?}"
        )));
    }
    let poses = match a.as_slice() {
        Ok(flat) => poses_from_matrices(flat, s[1]),
        Err(_) => poses_from_matrices(&a.as_array().iter().copied().collect::<Vec<_>>(), s[1]),
    };
    Ok((s[1], poses.map_err(to_py_err)?))
}

#[allow(clippy::too_many_arguments)]
fn spec(
    model: &str,
    mu: f64,
    edges: &Bound<'_, PyAny>,
    depth: f64,
    rings: &Bound<'_, PyAny>,
    sectors: &Bound<'_, PyAny>,
    epsilon: bool,
) -> PyResult<BatchSpec> {
    Ok(BatchSpec {
        model: GRASP.parse(model).map_err(to_py_err)?,
        mu,
        edges: count(edges, "edges", 0)?,
        depth,
        layout: PatchLayout::new(count(rings, "rings", 0)?, count(sectors, "sectors", 0)?)
            .map_err(to_py_err)?,
        epsilon,
    })
}

fn threads(n: Option<&Bound<'_, PyAny>>) -> PyResult<usize> {
    let n = n.map(|n| count(n, "n_threads", 0)).transpose()?;
    resolve_threads(n).map_err(to_py_err)
}

fn contiguous<'a, T: numpy::Element>(
    a: &'a mut PyReadwriteArray1<'_, T>,
    name: &str,
    b: usize,
) -> PyResult<&'a mut [T]> {
    let s = a
        .as_slice_mut()
        .map_err(|_| PyValueError::new_err(format!("{name} must be contiguous")))?;
    if s.len() != b {
        return Err(PyValueError::new_err(format!(
            "outputs must have shape ({b},)"
        )));
    }
    Ok(s)
}

/// Runs a core batch driver with the GIL released; its `between(done, total)` hook calls
/// `progress` and checks Ctrl-C with the GIL held, and a Python error raised there stops the
/// driver (as [`Error::Cancelled`]) and is re-raised here.
fn run_detached(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    total: usize,
    driver: impl FnOnce(
        &mut dyn FnMut(usize) -> softgrasp_core::Result<()>,
    ) -> softgrasp_core::Result<()>
    + Send,
) -> PyResult<()> {
    between(py, progress, 0, total)?;
    let progress = progress.map(|p| p.clone().unbind());
    let (r, failed) = py.detach(|| {
        let mut failed: Option<PyErr> = None;
        let r = driver(&mut |done| {
            Python::attach(|py| {
                let p = progress.as_ref().map(|p| p.bind(py));
                between(py, p, done, total)
            })
            .map_err(|e| {
                failed = Some(e);
                Error::Cancelled
            })
        });
        (r, failed)
    });
    if let Some(e) = failed {
        return Err(e);
    }
    r.map_err(to_py_err)
}

/// Fills `valid`, `force_closure`, `epsilon` (each `(B,)`) and, if given, `reason` (`(B,)`
/// `uint8` codes, indices into `REASON_CODES`) with the labels of `poses`.
#[pyfunction]
#[pyo3(signature = (valid, force_closure, epsilon, obj, tip, poses, depth, mu, model, edges, rings, sectors, with_epsilon, n_threads = None, progress = None, reason = None))]
#[allow(clippy::too_many_arguments)]
pub fn evaluate_grasps_into(
    py: Python<'_>,
    mut valid: PyReadwriteArray1<'_, bool>,
    mut force_closure: PyReadwriteArray1<'_, bool>,
    mut epsilon: PyReadwriteArray1<'_, f64>,
    obj: &PyObject3,
    tip: &PyFingertip,
    poses: PyReadonlyArray4<'_, f64>,
    depth: f64,
    mu: f64,
    model: &str,
    edges: &Bound<'_, PyAny>,
    rings: &Bound<'_, PyAny>,
    sectors: &Bound<'_, PyAny>,
    with_epsilon: bool,
    n_threads: Option<Bound<'_, PyAny>>,
    progress: Option<Bound<'_, PyAny>>,
    reason: Option<PyReadwriteArray1<'_, u8>>,
) -> PyResult<()> {
    let sp = spec(model, mu, edges, depth, rings, sectors, with_epsilon)?;
    batch::check_batch_mu(mu).map_err(to_py_err)?;
    let s = poses.shape();
    let b = batch::check_batch(s[0] * s[1], s[1], &sp, tip.core()).map_err(to_py_err)?;
    let (fingers, ps) = batch_poses(&poses)?;
    let v = contiguous(&mut valid, "valid", b)?;
    let f = contiguous(&mut force_closure, "force_closure", b)?;
    let e = contiguous(&mut epsilon, "epsilon", b)?;
    let mut reason = reason;
    let mut r = match reason.as_mut() {
        Some(a) => Some(contiguous(a, "reason", b)?),
        None => None,
    };
    let n = threads(n_threads.as_ref())?;
    let progress = progress_arg(progress.as_ref())?;
    let (o, t) = (obj.core(), tip.core());
    run_detached(py, progress, b, |between| {
        batch::evaluate_batch(o, t, &ps, fingers, &sp, n, |range, labels| {
            for (k, l) in range.clone().zip(labels) {
                v[k] = l.valid;
                f[k] = l.force_closure;
                e[k] = l.epsilon;
                if let Some(r) = r.as_deref_mut() {
                    r[k] = Reason::code_of(l.reason);
                }
            }
            between(range.end)
        })
    })
}

/// Fills `out` `(B,)` with the least friction coefficient for force closure of each grasp.
#[pyfunction]
#[pyo3(signature = (out, obj, tip, poses, depth, model, edges, rings, sectors, mu_max, tol, n_threads = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub fn min_friction_into(
    py: Python<'_>,
    mut out: PyReadwriteArray1<'_, f64>,
    obj: &PyObject3,
    tip: &PyFingertip,
    poses: PyReadonlyArray4<'_, f64>,
    depth: f64,
    model: &str,
    edges: &Bound<'_, PyAny>,
    rings: &Bound<'_, PyAny>,
    sectors: &Bound<'_, PyAny>,
    mu_max: f64,
    tol: f64,
    n_threads: Option<Bound<'_, PyAny>>,
    progress: Option<Bound<'_, PyAny>>,
) -> PyResult<()> {
    let sp = spec(model, 0.0, edges, depth, rings, sectors, false)?;
    batch::check_friction_search(mu_max, tol).map_err(to_py_err)?;
    let s = poses.shape();
    let b = batch::check_batch(s[0] * s[1], s[1], &sp, tip.core()).map_err(to_py_err)?;
    let (fingers, ps) = batch_poses(&poses)?;
    let o = out
        .as_slice_mut()
        .map_err(|_| PyValueError::new_err("out must be contiguous"))?;
    if o.len() != b {
        return Err(PyValueError::new_err(format!("out must have shape ({b},)")));
    }
    let n = threads(n_threads.as_ref())?;
    let progress = progress_arg(progress.as_ref())?;
    let (ob, t) = (obj.core(), tip.core());
    run_detached(py, progress, b, |between| {
        batch::min_friction_into(ob, t, &ps, fingers, &sp, mu_max, tol, n, o, |done, _| {
            between(done)
        })
    })
}
