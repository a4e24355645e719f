//! Bindings of `softgrasp_core::grasp::batch`: labels and least friction of grasp batches,
//! filled chunk by chunk into caller-owned numpy arrays (finished chunks survive Ctrl-C).
//! The driver (chunks, threads) is the core's; this layer converts and reports progress.

use numpy::{PyArrayMethods, PyReadwriteArray1, PyUntypedArrayMethods};
use pyo3::prelude::*;
use softgrasp_core::Error;
use softgrasp_core::grasp::batch::{self, BatchSpec, poses_from_matrices};
use softgrasp_core::placement::TipPose;
use softgrasp_core::reason::Reason;
use softgrasp_core::sweep::chunk::resolve_threads;

use crate::args::{GraspArgs, GraspGroup};
use crate::convert::{pose_array, real, threads_arg};
use crate::errors::{to_py_err, value_error};
use crate::sweep::{between, progress_arg};

/// A batch of grasps, checked and converted: `len` grasps of `fingers` fingertips each, their
/// poses grasp after grasp.
struct Batch {
    spec: BatchSpec,
    poses: Vec<TipPose>,
    fingers: usize,
    len: usize,
}

impl Batch {
    /// The grasps of `args` at `poses` `(B, F, 4, 4)` with friction `mu` (and ε if `epsilon`):
    /// the core sizes the batch before the poses are converted (errors name the grasp and
    /// fingertip).
    fn new(
        args: &GraspArgs<'_>,
        poses: &Bound<'_, PyAny>,
        mu: f64,
        epsilon: bool,
    ) -> PyResult<Self> {
        let spec = args.batch_spec(mu, epsilon);
        let a = pose_array(poses, "poses", true)?;
        let (b, fingers) = (a.shape()[0], a.shape()[1]);
        let len = batch::check_batch(b * fingers, fingers, &spec, args.tip).map_err(to_py_err)?;
        let poses = poses_from_matrices(a.readonly().as_slice()?, fingers).map_err(to_py_err)?;
        Ok(Self {
            spec,
            poses,
            fingers,
            len,
        })
    }
}

/// A caller's `(B,)` output array as a slice, or the ValueError saying what it must be.
fn contiguous<'a, T: numpy::Element>(
    a: &'a mut PyReadwriteArray1<'_, T>,
    name: &str,
    b: usize,
) -> PyResult<&'a mut [T]> {
    let s = a
        .as_slice_mut()
        .map_err(|_| value_error(format!("{name} must be contiguous")))?;
    if s.len() != b {
        return Err(value_error(format!("{name} must have shape ({b},)")));
    }
    Ok(s)
}

/// Runs a core batch driver on `n_threads` threads (None: all cores) with the GIL released;
/// its `between(done, total)` hook calls `progress` and checks Ctrl-C with the GIL held, and a
/// Python error raised there stops the driver (as [`Error::Cancelled`]) and is re-raised here.
fn run_detached(
    py: Python<'_>,
    n_threads: Option<&Bound<'_, PyAny>>,
    progress: Option<&Bound<'_, PyAny>>,
    total: usize,
    driver: impl FnOnce(
        usize,
        &mut dyn FnMut(usize) -> softgrasp_core::Result<()>,
    ) -> softgrasp_core::Result<()>
    + Send,
) -> PyResult<()> {
    let threads = resolve_threads(threads_arg(n_threads)?).map_err(to_py_err)?;
    let progress = progress_arg(progress)?;
    between(py, progress, 0, total)?;
    let progress = progress.map(|p| p.clone().unbind());
    let (r, failed) = py.detach(|| {
        let mut failed: Option<PyErr> = None;
        let r = driver(threads, &mut |done| {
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
#[pyo3(signature = (valid, force_closure, epsilon, grasp, poses, mu, with_epsilon, n_threads = None, progress = None, reason = None))]
#[allow(clippy::too_many_arguments)]
pub fn evaluate_grasps_into(
    py: Python<'_>,
    mut valid: PyReadwriteArray1<'_, bool>,
    mut force_closure: PyReadwriteArray1<'_, bool>,
    mut epsilon: PyReadwriteArray1<'_, f64>,
    grasp: GraspGroup<'_>,
    poses: &Bound<'_, PyAny>,
    mu: &Bound<'_, PyAny>,
    with_epsilon: bool,
    n_threads: Option<&Bound<'_, PyAny>>,
    progress: Option<&Bound<'_, PyAny>>,
    reason: Option<PyReadwriteArray1<'_, u8>>,
) -> PyResult<()> {
    let a = GraspArgs::parse(&grasp)?;
    let mu = real(mu, "mu")?;
    batch::check_batch_mu(mu).map_err(to_py_err)?;
    let bt = Batch::new(&a, poses, mu, with_epsilon)?;
    let v = contiguous(&mut valid, "valid", bt.len)?;
    let f = contiguous(&mut force_closure, "force_closure", bt.len)?;
    let e = contiguous(&mut epsilon, "epsilon", bt.len)?;
    let mut reason = reason;
    let mut r = match reason.as_mut() {
        Some(a) => Some(contiguous(a, "reason", bt.len)?),
        None => None,
    };
    let (ps, fingers, sp) = (&bt.poses, bt.fingers, &bt.spec);
    run_detached(py, n_threads, progress, bt.len, |n, between| {
        batch::evaluate_batch(a.obj, a.tip, ps, fingers, sp, n, |range, labels| {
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
#[pyo3(signature = (out, grasp, poses, mu_max, tol, n_threads = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub fn min_friction_into(
    py: Python<'_>,
    mut out: PyReadwriteArray1<'_, f64>,
    grasp: GraspGroup<'_>,
    poses: &Bound<'_, PyAny>,
    mu_max: f64,
    tol: f64,
    n_threads: Option<&Bound<'_, PyAny>>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<()> {
    let a = GraspArgs::parse(&grasp)?;
    batch::check_friction_search(mu_max, tol).map_err(to_py_err)?;
    let bt = Batch::new(&a, poses, 0.0, false)?;
    let o = contiguous(&mut out, "out", bt.len)?;
    let (ps, fingers, sp) = (&bt.poses, bt.fingers, &bt.spec);
    run_detached(py, n_threads, progress, bt.len, |n, between| {
        batch::min_friction_into(
            a.obj,
            a.tip,
            ps,
            fingers,
            sp,
            mu_max,
            tol,
            n,
            o,
            |done, _| between(done),
        )
    })
}
