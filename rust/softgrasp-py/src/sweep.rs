//! Bindings of `softgrasp_core::sweep`: dense force-closure sweeps and θ_max maps that write
//! into a caller's NumPy array (so a memory-mapped file keeps finished chunks), release the GIL
//! for each chunk, and between chunks check Ctrl-C and call the progress callback.

use numpy::ndarray::Dimension;
use numpy::{
    Element, PyArray, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadwriteArray,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use softgrasp_core::ContactModel;
use softgrasp_core::sweep::{
    self, ClosedFormSweep, ClosedFormThetaMax, Grid, Plan, SetOfCones, SetOfConesThetaMax,
    SweepModel, ThetaMaxModel, check_output_size, resolve_threads, thread_pool,
};

use crate::convert::{as_slice, count};
use crate::errors::to_py_err;

/// The models a sweep understands.
enum Model {
    Closed(ContactModel),
    SetOfCones,
}

fn parse_model(name: &str) -> PyResult<Model> {
    if let Some(m) = ContactModel::parse(name) {
        return Ok(Model::Closed(m));
    }
    if name == "set_of_cones" {
        return Ok(Model::SetOfCones);
    }
    Err(PyValueError::new_err(format!(
        "unknown model {name:?}: expected one of 'centre', 'top', 'bottom', 'set_of_cones'"
    )))
}

/// Borrows the caller's `out` array for writing, after checking its shape.
fn writeable_out<'py, T: Element, D: Dimension>(
    out: &Bound<'py, PyArray<T, D>>,
    shape: &[usize],
) -> PyResult<PyReadwriteArray<'py, T, D>> {
    if out.shape() != shape {
        return Err(PyValueError::new_err(format!(
            "out must have shape {shape:?}, got {:?}",
            out.shape()
        )));
    }
    out.try_readwrite().map_err(|e| {
        PyValueError::new_err(format!(
            "out must be a writeable array not shared with the inputs: {e}"
        ))
    })
}

/// The borrowed `out` as one flat slice (it must be C-contiguous).
fn contiguous<'a, T: Element, D: Dimension>(
    guard: &'a mut PyReadwriteArray<'_, T, D>,
    dtype: &str,
) -> PyResult<&'a mut [T]> {
    guard.as_slice_mut().map_err(|_| {
        PyValueError::new_err(format!(
            "out must be a C-contiguous writeable {dtype} array"
        ))
    })
}

/// Reports `progress(done, total)` (if given), then checks for a pending Ctrl-C; in this order
/// so that a caller counting progress knows exactly which cells are finished when interrupted.
fn between(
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
    let total = plan.n_cells();
    between(py, progress, 0, total)?;
    for c in plan.chunks() {
        let piece = &mut out[c.cells.clone()];
        py.detach(|| plan.run_chunk(model, grid, &c, &pool, piece));
        between(py, progress, c.cells.end, total)?;
    }
    Ok(())
}

/// Fills `out` (bool, C-contiguous, shape (len θ, len μ, len s)) with force closure.
#[pyfunction]
#[pyo3(signature = (out, theta, mu, arc_length, radius, model, n_points, n_threads = None, progress = None, max_bytes = sweep::DEFAULT_MAX_BYTES))]
#[allow(clippy::too_many_arguments)]
pub fn sweep_into<'py>(
    py: Python<'py>,
    out: &Bound<'py, PyArray3<bool>>,
    theta: PyReadonlyArray1<'py, f64>,
    mu: PyReadonlyArray1<'py, f64>,
    arc_length: PyReadonlyArray1<'py, f64>,
    radius: f64,
    model: &str,
    n_points: &Bound<'_, PyAny>,
    n_threads: Option<&Bound<'_, PyAny>>,
    progress: Option<Bound<'py, PyAny>>,
    max_bytes: u64,
) -> PyResult<()> {
    let n_points = count(n_points, "n_points", 1)?;
    let n_threads = n_threads.map(|t| count(t, "n_threads", 1)).transpose()?;
    let model = parse_model(model)?;
    let cones = SetOfCones::new(n_points).map_err(to_py_err)?;
    let grid = Grid::new(
        as_slice("theta", &theta)?.to_vec(),
        as_slice("mu", &mu)?.to_vec(),
        as_slice("arc_length", &arc_length)?.to_vec(),
        radius,
    )
    .map_err(to_py_err)?;
    if matches!(model, Model::SetOfCones) {
        sweep::check_mu_supported(&grid.mu).map_err(to_py_err)?;
    }
    check_output_size(&grid.shape(), 1, max_bytes).map_err(to_py_err)?;
    let mut guard = writeable_out(out, &grid.shape())?;
    let slice = contiguous(&mut guard, "bool")?;
    let threads = resolve_threads(n_threads).map_err(to_py_err)?;
    match model {
        Model::Closed(m) => run_sweep(
            py,
            &ClosedFormSweep::new(m, &grid),
            &grid,
            threads,
            slice,
            progress.as_ref(),
        ),
        Model::SetOfCones => run_sweep(py, &cones, &grid, threads, slice, progress.as_ref()),
    }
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
    let total = out.len();
    let per_chunk = sweep::theta_max_map::map_chunk_cells(model.cell_cost_ns(), threads);
    between(py, progress, 0, total)?;
    for cells in sweep::chunk::flat_chunks(total, per_chunk) {
        let piece = &mut out[cells.clone()];
        let c = cells.clone();
        py.detach(|| {
            sweep::theta_max_map::run_map_chunk(model, mu, arc_length, radius, c, &pool, piece)
        });
        between(py, progress, cells.end, total)?;
    }
    Ok(())
}

/// Fills `out` (float64, C-contiguous, shape (len μ, len s)) with θ_max in radians.
#[pyfunction]
#[pyo3(signature = (out, mu, arc_length, radius, model, tol, n_points, n_threads = None, progress = None, max_bytes = sweep::DEFAULT_MAX_BYTES))]
#[allow(clippy::too_many_arguments)]
pub fn theta_max_map_into<'py>(
    py: Python<'py>,
    out: &Bound<'py, PyArray2<f64>>,
    mu: PyReadonlyArray1<'py, f64>,
    arc_length: PyReadonlyArray1<'py, f64>,
    radius: f64,
    model: &str,
    tol: f64,
    n_points: &Bound<'_, PyAny>,
    n_threads: Option<&Bound<'_, PyAny>>,
    progress: Option<Bound<'py, PyAny>>,
    max_bytes: u64,
) -> PyResult<()> {
    let n_points = count(n_points, "n_points", 1)?;
    let n_threads = n_threads.map(|t| count(t, "n_threads", 1)).transpose()?;
    let model = parse_model(model)?;
    let cones = SetOfCones::new(n_points).map_err(to_py_err)?;
    let mu = as_slice("mu", &mu)?;
    let s = as_slice("arc_length", &arc_length)?;
    sweep::theta_max_map::check_map_axes(mu, s, radius, tol).map_err(to_py_err)?;
    if matches!(model, Model::SetOfCones) {
        sweep::check_mu_supported(mu).map_err(to_py_err)?;
        let mu_max = mu.iter().copied().fold(0.0, f64::max);
        let min_tol = sweep::min_theta_tol(mu_max);
        if tol < min_tol {
            return Err(PyValueError::new_err(format!(
                "tol must be >= {min_tol:.3e} rad for model 'set_of_cones' with mu up to \
                 {mu_max:e} (16·mu·1e-15: the closure margin is resolved to ≈1e-15), got {tol:e}"
            )));
        }
    }
    check_output_size(&[mu.len(), s.len()], 8, max_bytes).map_err(to_py_err)?;
    let mut guard = writeable_out(out, &[mu.len(), s.len()])?;
    let slice = contiguous(&mut guard, "float64")?;
    let threads = resolve_threads(n_threads).map_err(to_py_err)?;
    match model {
        Model::Closed(m) => run_map(
            py,
            &ClosedFormThetaMax(m),
            mu,
            s,
            radius,
            threads,
            slice,
            progress.as_ref(),
        ),
        Model::SetOfCones => {
            let model = SetOfConesThetaMax { model: cones, tol };
            run_map(py, &model, mu, s, radius, threads, slice, progress.as_ref())
        }
    }
}
