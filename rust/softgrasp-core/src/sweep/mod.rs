//! Dense parallel force-closure sweeps over θ × μ × s grids, and θ_max maps over μ × s.
//!
//! - [`sweep`] fills a C-contiguous `bool` array of shape `(len θ, len μ, len s)` for one
//!   object radius R: `true` where the symmetric two-finger grasp is in force closure.
//! - [`theta_max_map()`] fills a `(len μ, len s)` array of the largest θ in closure.
//!
//! Both run on a rayon pool of `n_threads` threads in *chunks* (see [`chunk`]); between
//! chunks a callback receives `(cells done, cells total)` and may return
//! [`Error::Cancelled`] to stop. Each cell is a pure function of its indices, so the output
//! is bit-identical for any thread count and any chunking. A grid whose output would exceed
//! `max_bytes` is refused before anything is allocated.

pub mod args;
pub mod chunk;
pub mod grid;
pub mod model;
pub mod set_of_cones;
pub mod theta_max_map;

pub use args::{MapArgs, SweepArgs, SweepModelArgs, check_map_args, check_sweep_args};
pub use chunk::{Chunk, Plan, Tile, resolve_threads, thread_pool};
pub use grid::{DEFAULT_MAX_BYTES, Grid, check_output_size};
pub use model::{ClosedFormSweep, SweepModel};
pub use set_of_cones::{
    DEFAULT_N_POINTS, MAX_N_POINTS, MIN_N_POINTS, MU_MAX, SetOfCones, SetOfConesThetaMax,
    check_mu_supported, min_theta_tol,
};
pub use theta_max_map::{ClosedFormThetaMax, DEFAULT_TOL, ThetaMaxModel, largest_in_closure};

use crate::error::{Error, Result};

/// Options shared by sweeps and maps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SweepOptions {
    /// Worker threads; `None` uses every available core.
    pub n_threads: Option<usize>,
    /// Ceiling on the output's size in bytes ([`DEFAULT_MAX_BYTES`] by default).
    pub max_bytes: u64,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            n_threads: None,
            max_bytes: DEFAULT_MAX_BYTES,
        }
    }
}

/// Fills `out` (length `grid.n_cells()`, C order `(θ, μ, s)`) with `model`'s verdicts.
///
/// # Arguments
/// * `model` – the per-cell model, e.g. [`ClosedFormSweep`].
/// * `grid` – validated axes.
/// * `options` – threads and size limit.
/// * `between` – called after each chunk with `(cells done, cells total)`; returning an error
///   (e.g. [`Error::Cancelled`]) stops the sweep, leaving the finished chunks in `out`.
///
/// # Returns
/// `Ok(())` when every cell was filled.
pub fn sweep_into<M: SweepModel>(
    model: &M,
    grid: &Grid,
    options: &SweepOptions,
    out: &mut [bool],
    mut between: impl FnMut(usize, usize) -> Result<()>,
) -> Result<()> {
    let n = check_output_size(&grid.shape(), 1, options.max_bytes)?;
    let (threads, pool) = output_and_pool(n, out.len(), options)?;
    let plan = Plan::new(grid, model.cell_cost_ns(), threads);
    for c in plan.chunks() {
        plan.run_chunk(model, grid, &c, &pool, &mut out[c.cells.clone()]);
        between(c.cells.end, n)?;
    }
    Ok(())
}

/// Checks that an output of `len` cells holds the `n` cells of the request, and builds the
/// thread pool of `options`.
fn output_and_pool(
    n: usize,
    len: usize,
    options: &SweepOptions,
) -> Result<(usize, rayon::ThreadPool)> {
    if len != n {
        return Err(Error::invalid(
            "out",
            format!("must hold {n} cells, got {len}"),
        ));
    }
    let threads = resolve_threads(options.n_threads)?;
    Ok((threads, thread_pool(threads)?))
}

/// Allocates and fills a sweep's output; see [`sweep_into`].
///
/// # Example
/// ```
/// use softgrasp_core::Cones;
/// use softgrasp_core::sweep::{ClosedFormSweep, Grid, SweepOptions, sweep};
/// let grid = Grid::new(vec![0.0, 0.7, 0.8], vec![0.831], vec![0.0, 0.4], 3.0).unwrap();
/// let model = ClosedFormSweep::new(Cones::Bottom, &grid);
/// let fc = sweep(&model, &grid, &SweepOptions::default()).unwrap();
/// // atan(0.831) = 0.6934, + 0.4/6 = 0.7600: θ = 0.7 holds only with the arc.
/// assert_eq!(fc, vec![true, true, false, true, false, false]);
/// ```
pub fn sweep<M: SweepModel>(model: &M, grid: &Grid, options: &SweepOptions) -> Result<Vec<bool>> {
    let n = check_output_size(&grid.shape(), 1, options.max_bytes)?;
    let mut out = vec![false; n];
    sweep_into(model, grid, options, &mut out, |_, _| Ok(()))?;
    Ok(out)
}

/// Fills `out` (length `len μ · len s`, C order `(μ, s)`) with θ_max of `model`.
///
/// # Arguments
/// * `mu`, `arc_length`, `radius` – the map's axes (μ ≥ 0, 0 ≤ s ≤ 2πR, R > 0; any order).
/// * `between` – as in [`sweep_into`].
pub fn theta_max_map_into<M: ThetaMaxModel>(
    model: &M,
    mu: &[f64],
    arc_length: &[f64],
    radius: f64,
    options: &SweepOptions,
    out: &mut [f64],
    mut between: impl FnMut(usize, usize) -> Result<()>,
) -> Result<()> {
    theta_max_map::check_map_axes(mu, arc_length, radius, 1.0)?;
    let n = check_output_size(&[mu.len(), arc_length.len()], 8, options.max_bytes)?;
    let (threads, pool) = output_and_pool(n, out.len(), options)?;
    let per_chunk = theta_max_map::map_chunk_cells(model.cell_cost_ns(), threads);
    for cells in chunk::flat_chunks(n, per_chunk) {
        let piece = &mut out[cells.clone()];
        theta_max_map::run_map_chunk(model, mu, arc_length, radius, cells.clone(), &pool, piece);
        between(cells.end, n)?;
    }
    Ok(())
}

/// Allocates and fills a θ_max map; see [`theta_max_map_into`].
pub fn theta_max_map<M: ThetaMaxModel>(
    model: &M,
    mu: &[f64],
    arc_length: &[f64],
    radius: f64,
    options: &SweepOptions,
) -> Result<Vec<f64>> {
    let n = check_output_size(&[mu.len(), arc_length.len()], 8, options.max_bytes)?;
    let mut out = vec![f64::NAN; n];
    theta_max_map_into(model, mu, arc_length, radius, options, &mut out, |_, _| {
        Ok(())
    })?;
    Ok(out)
}
