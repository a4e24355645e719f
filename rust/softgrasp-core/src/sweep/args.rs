//! The arguments of a sweep or θ_max map request, checked once, here, for every caller (the
//! bindings, the Python layer's distributed path and Rust users): model name, patch size,
//! axes, tolerance, threads and output size, in this order, with the messages users see.

use crate::error::{Error, Result};
use crate::model::{Cones, Contact, SWEEP};

use super::grid::{Grid, check_output_size};
use super::set_of_cones::{SetOfCones, check_mu_supported, min_theta_tol};
use super::theta_max_map::check_map_axes;
use super::{chunk::resolve_threads, grid::py_float};

/// A sweep's or map's model, parsed from its name ([`SWEEP`]) with its patch size.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SweepModelArgs {
    /// Which arc points carry cones: a closed form (eq. 19, 21, 22) or, for
    /// [`Cones::Patch`], the rigorous test of the set of cones or of the elastic patch.
    pub cones: Cones,
    /// The rigorous test's model and patch size (the size is checked for every model, so that
    /// a call is valid or not whatever its model).
    pub patch: SetOfCones,
}

impl SweepModelArgs {
    /// Parses `model` (one of [`SWEEP`]'s names) and checks `n_points`.
    pub fn parse(model: &str, n_points: usize) -> Result<Self> {
        let (cones, contact) = SWEEP.parse(model)?;
        let patch = if contact == Contact::ElasticPatch {
            SetOfCones::elastic(n_points)?
        } else {
            SetOfCones::new(n_points)?
        };
        Ok(Self { cones, patch })
    }

    /// Whether this is the rigorous set-of-cones test.
    pub fn is_rigorous(&self) -> bool {
        self.cones == Cones::Patch
    }
}

/// A checked sweep request: its grid, model and thread count.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepArgs {
    /// The validated axes.
    pub grid: Grid,
    /// The parsed model.
    pub model: SweepModelArgs,
    /// Worker threads (resolved: all cores for `None`).
    pub threads: usize,
}

/// Checks every argument of a sweep (see [`super::sweep`]) and refuses, before anything is
/// allocated, an output `(len θ, len μ, len s)` of bools above `max_bytes`.
///
/// # Example
/// ```
/// use softgrasp_core::sweep::args::check_sweep_args;
/// let ok = check_sweep_args(&[0.1], &[0.5], &[0.2], 3.0, "bottom", 8, Some(1), 1 << 20);
/// assert!(ok.is_ok());
/// let e = check_sweep_args(&[0.1], &[0.5], &[0.2], 3.0, "set_of_cones", 1, None, 1 << 20);
/// assert_eq!(e.unwrap_err().to_string(), "n_points must be in [2, 4096], got 1");
/// ```
#[allow(clippy::too_many_arguments)]
pub fn check_sweep_args(
    theta: &[f64],
    mu: &[f64],
    arc_length: &[f64],
    radius: f64,
    model: &str,
    n_points: usize,
    n_threads: Option<usize>,
    max_bytes: u64,
) -> Result<SweepArgs> {
    let model = SweepModelArgs::parse(model, n_points)?;
    let grid = Grid::new(theta.to_vec(), mu.to_vec(), arc_length.to_vec(), radius)?;
    if model.is_rigorous() {
        check_mu_supported(mu)?;
    }
    let threads = resolve_threads(n_threads)?;
    check_output_size(&grid.shape(), 1, max_bytes)?;
    Ok(SweepArgs {
        grid,
        model,
        threads,
    })
}

/// A checked θ_max map request.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapArgs {
    /// The parsed model.
    pub model: SweepModelArgs,
    /// Worker threads (resolved).
    pub threads: usize,
}

/// Checks every argument of a θ_max map (see [`super::theta_max_map()`]): the axes, `tol > 0`
/// and, for `"set_of_cones"`, `μ ≤ MU_MAX` and `tol ≥ min_theta_tol(max μ)`; refuses an output
/// `(len μ, len s)` of float64 above `max_bytes`.
#[allow(clippy::too_many_arguments)]
pub fn check_map_args(
    mu: &[f64],
    arc_length: &[f64],
    radius: f64,
    model: &str,
    tol: f64,
    n_points: usize,
    n_threads: Option<usize>,
    max_bytes: u64,
) -> Result<MapArgs> {
    let model = SweepModelArgs::parse(model, n_points)?;
    check_map_axes(mu, arc_length, radius, tol)?;
    if model.is_rigorous() {
        check_mu_supported(mu)?;
        let mu_max = mu.iter().copied().fold(0.0, f64::max);
        let min_tol = min_theta_tol(mu_max);
        if tol < min_tol {
            return Err(Error::argument(
                "tol",
                format!(
                    "tol must be >= {min_tol:.3e} rad for model 'set_of_cones' with mu up to \
                     {} (16·mu·1e-15: the closure margin is resolved to ≈1e-15), got {}",
                    py_float(mu_max),
                    py_float(tol)
                ),
            ));
        }
    }
    let threads = resolve_threads(n_threads)?;
    check_output_size(&[mu.len(), arc_length.len()], 8, max_bytes)?;
    Ok(MapArgs { model, threads })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn n_points_is_checked_for_every_model_with_one_rule() {
        for model in SWEEP.names() {
            for n in [0, 1, 4097] {
                let e = check_sweep_args(&[0.1], &[0.5], &[0.1], 3.0, model, n, None, 1 << 20);
                assert!(
                    e.unwrap_err()
                        .to_string()
                        .starts_with("n_points must be in [2, 4096]")
                );
                let e = check_map_args(&[0.5], &[0.1], 3.0, model, 1e-6, n, None, 1 << 20);
                assert!(
                    e.unwrap_err()
                        .to_string()
                        .starts_with("n_points must be in [2, 4096]")
                );
            }
            assert!(check_sweep_args(&[0.1], &[0.5], &[0.1], 3.0, model, 2, None, 1 << 20).is_ok());
        }
    }

    #[test]
    fn unknown_models_and_small_tolerances_are_refused() {
        let e = check_map_args(&[0.5], &[0.1], 3.0, "middle", 1e-6, 8, None, 1 << 20);
        assert!(
            e.unwrap_err()
                .to_string()
                .starts_with("unknown model 'middle'")
        );
        let e = check_map_args(&[1e8], &[0.1], 3.0, "set_of_cones", 1e-7, 8, None, 1 << 20);
        assert!(
            e.unwrap_err()
                .to_string()
                .starts_with("tol must be >= 1.600e-6")
        );
        assert!(check_map_args(&[1e8], &[0.1], 3.0, "top", 1e-7, 8, None, 1 << 20).is_ok());
    }
}
