//! θ_max maps: for every (μ, s) the largest contact angle θ still in force closure.
//!
//! Closed forms are exact (eq. 19, 21, 22; the top form may be negative: no θ ≥ 0 is in
//! force closure then). A rigorous model is searched by [`largest_in_closure`]: bracketing
//! and bisection on θ ∈ [0, π/2], under the assumption (checked on coarse scans in the tests)
//! that the force-closure set in θ is an interval starting at 0.

use std::f64::consts::FRAC_PI_2;
use std::ops::Range;

use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::model::Cones;
use crate::theta_max::theta_max_symmetric;

use super::grid::{check_arc_axis, check_mu_axis, check_non_empty, check_radius, py_float};

/// Default tolerance of bisected θ_max values, in radians (about 6e-5 degrees).
pub const DEFAULT_TOL: f64 = 1e-6;

/// A model whose θ_max can be computed cell by cell.
pub trait ThetaMaxModel: Sync {
    /// Per-thread working memory.
    type Scratch: Send;

    /// Fresh working memory for one worker thread.
    fn scratch(&self) -> Self::Scratch;

    /// θ_max (radians) at `(mu, arc_length, radius)`; NaN when no θ ≥ 0 is in closure.
    fn theta_max(&self, mu: f64, arc_length: f64, radius: f64, scratch: &mut Self::Scratch) -> f64;

    /// Rough cost of one cell in nanoseconds; sizes chunks only.
    fn cell_cost_ns(&self) -> f64;
}

/// The exact closed forms of the symmetric grasp, eq. 19, 21 and 22 (not clipped).
#[derive(Debug, Clone, Copy)]
pub struct ClosedFormThetaMax(pub Cones);

impl ThetaMaxModel for ClosedFormThetaMax {
    type Scratch = ();

    fn scratch(&self) -> Self::Scratch {}

    fn theta_max(&self, mu: f64, arc_length: f64, radius: f64, _: &mut ()) -> f64 {
        // The axes were validated up front, so this cannot fail.
        theta_max_symmetric(self.0, mu, arc_length, radius).unwrap_or(f64::NAN)
    }

    fn cell_cost_ns(&self) -> f64 {
        20.0
    }
}

/// The largest θ in `[0, π/2]` with `in_closure(θ)`, to within `tol`, assuming the set
/// `{θ : in_closure(θ)}` is an interval starting at 0.
///
/// `guess` (e.g. a closed form) only speeds the search up: `guess ∓ tol/2` are evaluated
/// first (two evaluations settle a good guess); otherwise a bracket `[lo, hi]` with
/// `in_closure(lo)` and `!in_closure(hi)` is grown geometrically from there, then bisected
/// until `hi − lo ≤ tol`. Every bound is an actual evaluation of `in_closure`.
///
/// # Returns
/// `lo`, the largest θ found in closure (so `θ_max − tol ≤ lo ≤ θ_max`); `π/2` if `π/2`
/// is in closure; NaN if even θ = 0 is not.
///
/// # Example
/// ```
/// use softgrasp_core::sweep::largest_in_closure;
/// let t = largest_in_closure(|th| th < 0.7, 0.5, 1e-9);
/// assert!((t - 0.7).abs() <= 1e-9);
/// assert!(largest_in_closure(|_| false, 0.5, 1e-9).is_nan());
/// ```
pub fn largest_in_closure(mut in_closure: impl FnMut(f64) -> bool, guess: f64, tol: f64) -> f64 {
    let (top, tol) = (FRAC_PI_2, tol.max(f64::EPSILON));
    let guess = if guess.is_finite() {
        guess.clamp(0.0, top)
    } else {
        0.5 * top
    };
    // A good guess is settled by two evaluations, a tolerance apart around it.
    let a = (guess - 0.5 * tol).max(0.0);
    let b = (guess + 0.5 * tol).min(top);
    let (mut lo, mut hi);
    let mut step = tol;
    if in_closure(a) {
        if b > a && !in_closure(b) {
            return a;
        }
        if b >= top {
            return top;
        }
        lo = b;
        loop {
            let next = (lo + step).min(top);
            if !in_closure(next) {
                hi = next;
                break;
            }
            if next >= top {
                return top;
            }
            lo = next;
            step *= 4.0;
        }
    } else {
        if a <= 0.0 {
            return f64::NAN;
        }
        hi = a;
        loop {
            let next = (hi - step).max(0.0);
            if in_closure(next) {
                lo = next;
                break;
            }
            if next <= 0.0 {
                return f64::NAN;
            }
            hi = next;
            step *= 4.0;
        }
    }
    while hi - lo > tol {
        let mid = 0.5 * (lo + hi);
        if in_closure(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// Validates the axes of a θ_max map and the tolerance.
pub fn check_map_axes(mu: &[f64], arc_length: &[f64], radius: f64, tol: f64) -> Result<()> {
    check_non_empty("mu", mu)?;
    check_non_empty("arc_length", arc_length)?;
    check_radius(radius)?;
    check_mu_axis(mu)?;
    check_arc_axis(arc_length, radius)?;
    check_tol(tol)
}

/// The θ_max tolerance: finite and > 0 (radians).
pub fn check_tol(tol: f64) -> Result<()> {
    if !tol.is_finite() || tol <= 0.0 {
        return Err(Error::argument(
            "tol",
            format!(
                "tol must be finite and > 0 (radians), got {}",
                py_float(tol)
            ),
        ));
    }
    Ok(())
}

/// Cells per parallel task of a map, from the model's cost (≈ 0.2 ms of work).
pub fn map_tile_cells(cell_cost_ns: f64) -> usize {
    (super::chunk::TILE_WORK_NS / cell_cost_ns.max(1e-3)).clamp(1.0, 1e6) as usize
}

/// Cells per chunk of a map (≈ 40 ms of work per thread).
pub fn map_chunk_cells(cell_cost_ns: f64, n_threads: usize) -> usize {
    (super::chunk::CHUNK_WORK_NS * n_threads.max(1) as f64 / cell_cost_ns.max(1e-3)).max(1.0)
        as usize
}

/// Fills `out[c]` for the flat cells `cells` of the C-ordered `(len μ, len s)` map.
pub fn run_map_chunk<M: ThetaMaxModel>(
    model: &M,
    mu: &[f64],
    arc_length: &[f64],
    radius: f64,
    cells: Range<usize>,
    pool: &rayon::ThreadPool,
    out: &mut [f64],
) {
    let ns = arc_length.len();
    let tile = map_tile_cells(model.cell_cost_ns());
    pool.install(|| {
        out.par_chunks_mut(tile).enumerate().for_each_init(
            || model.scratch(),
            |scratch, (t, piece)| {
                let first = cells.start + t * tile;
                for (c, cell) in piece.iter_mut().enumerate() {
                    let flat = first + c;
                    *cell = model.theta_max(mu[flat / ns], arc_length[flat % ns], radius, scratch);
                }
            },
        );
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_finds_interval_ends() {
        for end in [0.0, 1e-7, 0.1, 0.7, 1.2, 1.5] {
            for guess in [0.0, 0.3, end, 1.5, f64::NAN] {
                let t = largest_in_closure(|th| th <= end, guess, 1e-9);
                assert!(t <= end && end - t <= 1e-9, "end {end} guess {guess}: {t}");
            }
        }
        assert_eq!(largest_in_closure(|_| true, 0.2, 1e-9), FRAC_PI_2);
        assert!(largest_in_closure(|_| false, 0.2, 1e-9).is_nan());
    }

    #[test]
    fn bisection_is_cheap_near_a_good_guess() {
        let mut calls = 0;
        let _ = largest_in_closure(
            |th| {
                calls += 1;
                th < 0.8
            },
            0.8 + 1e-7,
            1e-6,
        );
        assert!(calls <= 2, "{calls} evaluations");
    }
}
