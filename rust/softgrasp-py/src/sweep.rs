//! Bindings of `softgrasp_core::sweep`: dense force-closure sweeps and θ_max maps that write
//! into a caller's NumPy array (so a memory-mapped file keeps finished chunks), release the GIL
//! for each chunk, and between chunks check Ctrl-C and call the progress callback.

use std::ops::Range;

use numpy::ndarray::{Dimension, Ix2, Ix3};
use numpy::{Element, PyArray, PyArrayMethods, PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyInt};
use softgrasp_core::sweep::{
    self, ClosedFormSweep, ClosedFormThetaMax, Grid, MapArgs, Plan, SetOfConesThetaMax, SweepArgs,
    SweepModel, ThetaMaxModel, check_map_args, check_sweep_args, thread_pool,
};

use crate::convert::{as_slice, count, shown, threads_arg, type_name};
use crate::errors::{to_py_err, type_error, value_error};

/// `max_bytes` as `u64`: TypeError unless an int, ValueError outside `[0, 2**64)`.
fn max_bytes_arg(ob: &Bound<'_, PyAny>) -> PyResult<u64> {
    if ob.is_instance_of::<PyBool>() || !ob.is_instance_of::<PyInt>() {
        return Err(type_error(format!(
            "max_bytes must be an int (bytes), got {}",
            type_name(ob)
        )));
    }
    ob.extract::<u64>().map_err(|_| {
        value_error(format!(
            "max_bytes must be in [0, 2**64) bytes, got {}",
            shown(ob)
        ))
    })
}

/// `progress` must be None or callable.
pub(crate) fn progress_arg<'a, 'py>(
    progress: Option<&'a Bound<'py, PyAny>>,
) -> PyResult<Option<&'a Bound<'py, PyAny>>> {
    match progress {
        Some(p) if p.is_none() => Ok(None),
        Some(p) if !p.is_callable() => Err(type_error(format!(
            "progress must be None or a callable progress(cells_done, cells_total), got {}",
            p.get_type().name()?
        ))),
        other => Ok(other),
    }
}

/// The options a sweep and a θ_max map share, converted (the core checks their ranges):
/// patch samples per finger, threads (None: all cores), the progress callback and the
/// output's byte budget.
struct RunOptions<'a, 'py> {
    n_points: usize,
    n_threads: Option<usize>,
    progress: Option<&'a Bound<'py, PyAny>>,
    max_bytes: u64,
}

impl<'a, 'py> RunOptions<'a, 'py> {
    /// Converts the options, and checks that `progress` is None or callable.
    fn parse(
        n_points: &Bound<'py, PyAny>,
        n_threads: Option<&Bound<'py, PyAny>>,
        progress: Option<&'a Bound<'py, PyAny>>,
        max_bytes: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Self> {
        Ok(Self {
            n_points: count(n_points, "n_points", 0)?,
            n_threads: threads_arg(n_threads)?,
            progress: progress_arg(progress)?,
            max_bytes: max_bytes.map_or(Ok(sweep::DEFAULT_MAX_BYTES), max_bytes_arg)?,
        })
    }

    /// The core's checked arguments of a sweep over `theta` × `mu` × `arc_length`.
    fn sweep(
        &self,
        theta: &PyReadonlyArray1<'_, f64>,
        mu: &PyReadonlyArray1<'_, f64>,
        arc_length: &PyReadonlyArray1<'_, f64>,
        radius: f64,
        model: &str,
    ) -> PyResult<SweepArgs> {
        check_sweep_args(
            as_slice("theta", theta)?,
            as_slice("mu", mu)?,
            as_slice("arc_length", arc_length)?,
            radius,
            model,
            self.n_points,
            self.n_threads,
            self.max_bytes,
        )
        .map_err(to_py_err)
    }

    /// The core's checked arguments of a θ_max map over `mu` × `arc_length`.
    fn map(
        &self,
        mu: &[f64],
        arc_length: &[f64],
        radius: f64,
        model: &str,
        tol: f64,
    ) -> PyResult<MapArgs> {
        check_map_args(
            mu,
            arc_length,
            radius,
            model,
            tol,
            self.n_points,
            self.n_threads,
            self.max_bytes,
        )
        .map_err(to_py_err)
    }
}

/// Borrows the caller's `out` array (`shape`, `dtype`, C-contiguous, writeable, not shared
/// with the inputs) and hands it to `run` as one flat slice; with `check_only`, `out` is only
/// checked (if not None) and `run` is not called.
fn fill<T: Element, D: Dimension>(
    out: &Bound<'_, PyAny>,
    shape: &[usize],
    dtype: &str,
    check_only: bool,
    run: impl FnOnce(&mut [T]) -> PyResult<()>,
) -> PyResult<()> {
    if check_only && out.is_none() {
        return Ok(());
    }
    let want = || {
        format!(
            "out must be a C-contiguous {dtype} array of shape {}",
            softgrasp_core::error::py_shape(shape)
        )
    };
    let out = out
        .cast::<PyArray<T, D>>()
        .map_err(|_| value_error(want()))?;
    if out.shape() != shape {
        return Err(value_error(format!(
            "{}, got shape {}",
            want(),
            softgrasp_core::error::py_shape(out.shape())
        )));
    }
    let mut guard = out.try_readwrite().map_err(|e| {
        value_error(format!(
            "out must be a writeable array not shared with the inputs: {e}"
        ))
    })?;
    let slice = guard.as_slice_mut().map_err(|_| {
        value_error(format!(
            "out must be a C-contiguous writeable {dtype} array"
        ))
    })?;
    if check_only { Ok(()) } else { run(slice) }
}

/// Reports `progress(done, total)` (if given), then checks for a pending Ctrl-C; in this order
/// so that a caller counting progress knows exactly which cells are finished when interrupted.
pub(crate) fn between(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    done: usize,
    total: usize,
) -> PyResult<()> {
    // Whatever stops us, tell the Python layer exactly how many cells are finished.
    let tag = |e: PyErr| {
        let _ = e.value(py).setattr("cells_done", done);
        e
    };
    if let Some(cb) = progress {
        cb.call1((done, total)).map_err(tag)?;
    }
    py.check_signals().map_err(tag)
}

/// Fills `out` chunk by chunk: `run(chunk, piece)` with the GIL released on the chunk's
/// `cells` of `out`, and [`between`] chunks the progress report and the Ctrl-C check.
fn run_chunks<T: Send, C: Sync>(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    out: &mut [T],
    chunks: impl IntoIterator<Item = (Range<usize>, C)>,
    run: impl Fn(&C, &mut [T]) + Sync,
) -> PyResult<()> {
    let total = out.len();
    between(py, progress, 0, total)?;
    for (cells, chunk) in chunks {
        let end = cells.end;
        let piece = &mut out[cells];
        py.detach(|| run(&chunk, piece));
        between(py, progress, end, total)?;
    }
    Ok(())
}

fn run_sweep<M: SweepModel>(
    py: Python<'_>,
    model: &M,
    grid: &Grid,
    threads: usize,
    out: &mut [bool],
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<()> {
    let pool = thread_pool(threads).map_err(to_py_err)?;
    let plan = Plan::new(grid, model.cell_cost_ns(), threads);
    let chunks = plan.chunks().map(|c| (c.cells.clone(), c));
    run_chunks(py, progress, out, chunks, |c, piece| {
        plan.run_chunk(model, grid, c, &pool, piece)
    })
}

/// Fills `out` (bool, C-contiguous, shape (len θ, len μ, len s)) with force closure; every
/// argument is checked by the core ([`check_sweep_args`]). With `check_only` nothing is run:
/// the arguments (and `out` unless None) are checked, for callers that split the grid (e.g.
/// across a Dask cluster) or allocate the output before running it.
#[pyfunction(name = "sweep")]
#[pyo3(signature = (out, theta, mu, arc_length, radius, model, n_points, n_threads = None, progress = None, max_bytes = None, check_only = false))]
#[allow(clippy::too_many_arguments)]
pub fn sweep_fill<'py>(
    py: Python<'py>,
    out: &Bound<'py, PyAny>,
    theta: PyReadonlyArray1<'py, f64>,
    mu: PyReadonlyArray1<'py, f64>,
    arc_length: PyReadonlyArray1<'py, f64>,
    radius: f64,
    model: &str,
    n_points: &Bound<'py, PyAny>,
    n_threads: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
    max_bytes: Option<&Bound<'py, PyAny>>,
    check_only: bool,
) -> PyResult<()> {
    let o = RunOptions::parse(n_points, n_threads, progress, max_bytes)?;
    let args = o.sweep(&theta, &mu, &arc_length, radius, model)?;
    let grid = &args.grid;
    fill::<bool, Ix3>(out, &grid.shape(), "bool", check_only, |slice| {
        let (threads, progress) = (args.threads, o.progress);
        if args.model.is_rigorous() {
            run_sweep(py, &args.model.patch, grid, threads, slice, progress)
        } else {
            let closed = ClosedFormSweep::new(args.model.cones, grid);
            run_sweep(py, &closed, grid, threads, slice, progress)
        }
    })
}

#[allow(clippy::too_many_arguments)]
fn run_map<M: ThetaMaxModel>(
    py: Python<'_>,
    model: &M,
    mu: &[f64],
    arc_length: &[f64],
    radius: f64,
    threads: usize,
    out: &mut [f64],
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<()> {
    let pool = thread_pool(threads).map_err(to_py_err)?;
    let per_chunk = sweep::theta_max_map::map_chunk_cells(model.cell_cost_ns(), threads);
    let chunks = sweep::chunk::flat_chunks(out.len(), per_chunk).map(|c| (c.clone(), c));
    run_chunks(py, progress, out, chunks, |cells, piece| {
        let c = cells.clone();
        sweep::theta_max_map::run_map_chunk(model, mu, arc_length, radius, c, &pool, piece)
    })
}

/// Fills `out` (float64, C-contiguous, shape (len μ, len s)) with θ_max in radians; every
/// argument is checked by the core ([`check_map_args`]); `check_only` as in [`sweep_fill`].
#[pyfunction]
#[pyo3(signature = (out, mu, arc_length, radius, model, tol, n_points, n_threads = None, progress = None, max_bytes = None, check_only = false))]
#[allow(clippy::too_many_arguments)]
pub fn theta_max_map<'py>(
    py: Python<'py>,
    out: &Bound<'py, PyAny>,
    mu: PyReadonlyArray1<'py, f64>,
    arc_length: PyReadonlyArray1<'py, f64>,
    radius: f64,
    model: &str,
    tol: f64,
    n_points: &Bound<'py, PyAny>,
    n_threads: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
    max_bytes: Option<&Bound<'py, PyAny>>,
    check_only: bool,
) -> PyResult<()> {
    let o = RunOptions::parse(n_points, n_threads, progress, max_bytes)?;
    let (mu, s) = (as_slice("mu", &mu)?, as_slice("arc_length", &arc_length)?);
    let args = o.map(mu, s, radius, model, tol)?;
    fill::<f64, Ix2>(out, &[mu.len(), s.len()], "float64", check_only, |slice| {
        let (threads, progress) = (args.threads, o.progress);
        if args.model.is_rigorous() {
            let model = SetOfConesThetaMax {
                model: args.model.patch,
                tol,
            };
            run_map(py, &model, mu, s, radius, threads, slice, progress)
        } else {
            let model = ClosedFormThetaMax(args.model.cones);
            run_map(py, &model, mu, s, radius, threads, slice, progress)
        }
    })
}

/// Refuses (TooLargeError naming `max_bytes`) an output of `shape` cells of `bytes_per_cell`
/// bytes above `max_bytes`: the kernel's own size check, for callers stacking several outputs.
#[pyfunction]
pub fn check_output_size(
    shape: Vec<usize>,
    bytes_per_cell: u64,
    max_bytes: u64,
) -> PyResult<usize> {
    sweep::check_output_size(&shape, bytes_per_cell, max_bytes).map_err(to_py_err)
}
