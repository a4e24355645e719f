//! Bindings of `softgrasp_core::grasp::batch`: labels and least friction of grasp batches,
//! filled chunk by chunk into caller-owned numpy arrays (finished chunks survive Ctrl-C).

use numpy::{PyReadonlyArray4, PyReadwriteArray1, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use softgrasp_core::grasp::GraspModel;
use softgrasp_core::grasp::batch::{
    self, BatchSpec, GraspLabel, check_batch, check_friction_search,
};
use softgrasp_core::patch::PatchLayout;
use softgrasp_core::placement::TipPose;
use softgrasp_core::sweep::chunk::{resolve_threads, thread_pool};

use crate::convert::count;
use crate::errors::to_py_err;
use crate::grasp::{PyFingertip, PyObject3};
use crate::sweep::{between, progress_arg};

/// Grasps per thread in one chunk (progress and Ctrl-C are served between chunks).
const GRASPS_PER_THREAD: usize = 128;

/// The shape `(B, F)` of a `(B, F, 4, 4)` pose array.
fn pose_shape(a: &PyReadonlyArray4<'_, f64>) -> PyResult<(usize, usize)> {
    let s = a.shape();
    if s[2] != 4 || s[3] != 4 {
        return Err(PyValueError::new_err(format!(
            "poses must have shape (B, F, 4, 4) (B grasps of F fingertip transforms), got {s:?}"
        )));
    }
    Ok((s[0], s[1]))
}

/// The poses of grasps `range`, grasp by grasp; errors name the grasp and fingertip.
/// Converted chunk by chunk, so a batch costs no memory beyond its chunk's poses.
fn poses_of(
    a: &PyReadonlyArray4<'_, f64>,
    range: std::ops::Range<usize>,
) -> PyResult<Vec<TipPose>> {
    let fingers = a.shape()[1];
    let a = a.as_array();
    let mut out = Vec::with_capacity(range.len() * fingers);
    for b in range {
        for f in 0..fingers {
            let mut m = [0.0; 16];
            for (k, x) in m.iter_mut().enumerate() {
                *x = a[[b, f, k / 4, k % 4]];
            }
            let p = TipPose::from_matrix(&m)
                .map_err(|e| PyValueError::new_err(format!("grasp {b}, fingertip {f}: {e}")))?;
            out.push(p);
        }
    }
    Ok(out)
}

/// Checks every pose before any work (bad input fails the call, not a grasp).
fn check_poses(a: &PyReadonlyArray4<'_, f64>, b: usize) -> PyResult<()> {
    let step = 4096;
    (0..b)
        .step_by(step)
        .try_for_each(|s| poses_of(a, s..(s + step).min(b)).map(drop))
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
        model: GraspModel::parse(model).map_err(to_py_err)?,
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

/// Fills `valid`, `force_closure`, `epsilon` (each `(B,)`) with the labels of `poses`.
#[pyfunction]
#[pyo3(signature = (valid, force_closure, epsilon, obj, tip, poses, depth, mu, model, edges, rings, sectors, with_epsilon, n_threads = None, progress = None))]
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
) -> PyResult<()> {
    let sp = spec(model, mu, edges, depth, rings, sectors, with_epsilon)?;
    batch::check_batch_mu(mu).map_err(to_py_err)?;
    let (n, fingers) = pose_shape(&poses)?;
    let b = check_batch(n * fingers, fingers, &sp, tip.core()).map_err(to_py_err)?;
    check_poses(&poses, b)?;
    let (v, f, e) = (
        valid
            .as_slice_mut()
            .map_err(|_| PyValueError::new_err("valid must be contiguous"))?,
        force_closure
            .as_slice_mut()
            .map_err(|_| PyValueError::new_err("force_closure must be contiguous"))?,
        epsilon
            .as_slice_mut()
            .map_err(|_| PyValueError::new_err("epsilon must be contiguous"))?,
    );
    if v.len() != b || f.len() != b || e.len() != b {
        return Err(PyValueError::new_err(format!(
            "outputs must have shape ({b},)"
        )));
    }
    let n = threads(n_threads.as_ref())?;
    let pool = thread_pool(n).map_err(to_py_err)?;
    let chunk = GRASPS_PER_THREAD * n;
    let mut labels = vec![
        GraspLabel {
            valid: false,
            force_closure: false,
            epsilon: f64::NAN
        };
        chunk.min(b)
    ];
    let progress = progress_arg(progress.as_ref())?;
    between(py, progress, 0, b)?;
    let mut start = 0;
    while start < b {
        let end = (start + chunk).min(b);
        let out = &mut labels[..end - start];
        let ps = poses_of(&poses, start..end)?;
        py.detach(|| {
            batch::evaluate(
                obj.core(),
                tip.core(),
                &ps,
                fingers,
                0..end - start,
                &sp,
                &pool,
                out,
            )
        });
        for (k, l) in out.iter().enumerate() {
            v[start + k] = l.valid;
            f[start + k] = l.force_closure;
            e[start + k] = l.epsilon;
        }
        start = end;
        between(py, progress, end, b)?;
    }
    Ok(())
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
    check_friction_search(mu_max, tol).map_err(to_py_err)?;
    let (n, fingers) = pose_shape(&poses)?;
    let b = check_batch(n * fingers, fingers, &sp, tip.core()).map_err(to_py_err)?;
    check_poses(&poses, b)?;
    let o = out
        .as_slice_mut()
        .map_err(|_| PyValueError::new_err("out must be contiguous"))?;
    if o.len() != b {
        return Err(PyValueError::new_err(format!("out must have shape ({b},)")));
    }
    let n = threads(n_threads.as_ref())?;
    let pool = thread_pool(n).map_err(to_py_err)?;
    // (a least-μ search costs ~15 force-closure tests: smaller chunks keep Ctrl-C prompt)
    let chunk = (GRASPS_PER_THREAD / 2) * n;
    let progress = progress_arg(progress.as_ref())?;
    between(py, progress, 0, b)?;
    let mut start = 0;
    while start < b {
        let end = (start + chunk).min(b);
        let piece = &mut o[start..end];
        let ps = poses_of(&poses, start..end)?;
        py.detach(|| {
            batch::min_friction_batch(
                obj.core(),
                tip.core(),
                &ps,
                fingers,
                0..end - start,
                &sp,
                mu_max,
                tol,
                &pool,
                piece,
            )
        });
        start = end;
        between(py, progress, end, b)?;
    }
    Ok(())
}
