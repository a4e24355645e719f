//! The arguments of a sweep or θ_max map request, checked once, here, for every caller (the
//! bindings, the Python layer's distributed path and Rust users): model name, patch size,
//! axes, tolerance, threads and output size, in this order, with the messages users see.

use crate::error::{Error, Result};
use crate::theta_max::ContactModel;

use super::grid::{Grid, check_output_size};
use super::set_of_cones::{SetOfCones, check_mu_supported, min_theta_tol};
use super::theta_max_map::check_map_axes;
use super::{chunk::resolve_threads, grid::py_float};

/// The model names a sweep or map understands: the closed forms (eq. 19, 21, 22) and the
/// rigorous set-of-cones model.
pub const SWEEP_MODELS: [&str; 4] = ["centre", "top", "bottom", "set_of_cones"];

/// The contact model of a sweep or map, parsed from its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepModelKind {
    /// A closed form θ < θ_max (eq. 19, 21, 22).
    Closed(ContactModel),
    /// The rigorous set-of-cones test with its patch size.
    SetOfCones(SetOfCones),
}

impl SweepModelKind {
    /// Parses `model` (one of [`SWEEP_MODELS`]; `"center"` is an alias of `"centre"`) and
    /// checks `n_points` (used by `"set_of_cones"` only, checked for every model so that a
    /// call is valid or not whatever its model).
    pub fn parse(model: &str, n_points: usize) -> Result<Self> {
        let closed = ContactModel::parse(model);
        if closed.is_none() && model != "set_of_cones" {
            return Err(Error::argument(
                "model",
                format!(
                    "unknown model '{model}': expected one of ('centre', 'top', 'bottom', \
                     'set_of_cones')"
                ),
            ));
        }
        let cones = SetOfCones::new(n_points)?;
        Ok(match closed {
            Some(m) => Self::Closed(m),
            None => Self::SetOfCones(cones),
        })
    }
}

/// A checked sweep request: its grid, model and thread count.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepArgs {
    /// The validated axes.
    pub grid: Grid,
    /// The parsed model.
    pub model: SweepModelKind,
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
    let model = SweepModelKind::parse(model, n_points)?;
    let grid = Grid::new(theta.to_vec(), mu.to_vec(), arc_length.to_vec(), radius)?;
    if matches!(model, SweepModelKind::SetOfCones(_)) {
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
    pub model: SweepModelKind,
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
    let model = SweepModelKind::parse(model, n_points)?;
    check_map_axes(mu, arc_length, radius, tol)?;
    if matches!(model, SweepModelKind::SetOfCones(_)) {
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
        for model in SWEEP_MODELS {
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
