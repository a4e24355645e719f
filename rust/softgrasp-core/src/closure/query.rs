//! Force closure, ε and the closure margin of wrench sets given as flat row-major arrays (one
//! set or a batch), as the bindings pass them: shape and value checks with the messages users
//! see, then the typed kernels of [`super::rigorous`].

use nalgebra::SVector;
use rayon::prelude::*;

use super::depth::Workspace;
use super::epsilon::epsilon_generic;
use super::rigorous::{fc_generic, margin_generic, with3, with6};
use crate::error::{Error, Result};

/// Batches smaller than this many values run on the calling thread.
const PARALLEL_MIN_VALUES: usize = 1 << 17;

/// What to compute for a flat wrench array.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ClosureQuery {
    /// [`force_closure_planar`](super::force_closure_planar) /
    /// [`force_closure_spatial`](super::force_closure_spatial) (1.0 or 0.0).
    ForceClosure,
    /// [`epsilon_planar`](super::epsilon_planar) / [`epsilon_spatial`](super::epsilon_spatial).
    Epsilon,
    /// [`closure_margin_planar`](super::closure_margin_planar) /
    /// [`closure_margin_spatial`](super::closure_margin_spatial).
    Margin,
}

/// Checks the shape of a wrench array as the user passed it: one set `(M, 3)` / `(M, 6)`,
/// or (`batched`) a batch `(B, M, 3)` / `(B, M, 6)`, with `M ≥ 1`.
///
/// # Returns
/// `(M, d)`, or an [`Error::Argument`] naming `wrenches`, the shape expected and the one given.
///
/// # Example
/// ```
/// use softgrasp_core::closure::check_wrench_shape;
/// assert_eq!(check_wrench_shape(&[8, 3], false).unwrap(), (8, 3));
/// assert!(check_wrench_shape(&[8, 4], false).is_err());
/// assert!(check_wrench_shape(&[2, 0, 6], true).is_err());
/// ```
pub fn check_wrench_shape(shape: &[usize], batched: bool) -> Result<(usize, usize)> {
    let (ndim, want) = if batched {
        (3, "(B, M, 3) or (B, M, 6)")
    } else {
        (2, "(M, 3) or (M, 6)")
    };
    if shape.len() != ndim {
        return Err(Error::argument(
            "wrenches",
            format!(
                "wrenches must have shape {want}, got an array of shape {}",
                crate::error::py_shape(shape)
            ),
        ));
    }
    let (rows, dim) = (shape[ndim - 2], shape[ndim - 1]);
    if dim != 3 && dim != 6 {
        return Err(Error::argument(
            "wrenches",
            format!(
                "wrenches must have shape {want}: rows of 3 (planar f_x, f_y, τ) or 6 (spatial \
                 f, τ) entries, got {dim}"
            ),
        ));
    }
    if rows == 0 {
        return Err(Error::argument(
            "wrenches",
            "wrenches is an empty wrench set (M = 0): need at least one wrench",
        ));
    }
    Ok((rows, dim))
}

/// Checks a row-major wrench array of `len / dim` rows: `dim` is 3 or 6, at least one row,
/// every entry finite.
pub fn check_wrench_array(flat: &[f64], dim: usize) -> Result<()> {
    if dim != 3 && dim != 6 {
        return Err(Error::argument(
            "wrenches",
            format!(
                "wrenches must have rows of 3 (planar f_x, f_y, τ) or 6 (spatial f, τ) \
                 entries, got {dim}"
            ),
        ));
    }
    if flat.is_empty() {
        return Err(Error::argument(
            "wrenches",
            "wrenches is an empty wrench set (M = 0): need at least one wrench",
        ));
    }
    if !flat.len().is_multiple_of(dim) {
        return Err(Error::argument(
            "wrenches",
            format!(
                "wrenches of {dim} entries per row: length {} is not a multiple of {dim}",
                flat.len()
            ),
        ));
    }
    // A branch-free fold (vectorises); the search runs only on failure.
    let all_finite = flat.iter().fold(true, |acc, v| acc & v.is_finite());
    if !all_finite && let Some(i) = flat.iter().position(|v| !v.is_finite()) {
        return Err(Error::argument(
            "wrenches",
            format!(
                "wrenches must be finite, got {} in row {}",
                flat[i],
                i / dim
            ),
        ));
    }
    Ok(())
}

fn query_generic<const D: usize>(ws: &mut Workspace<D>, flat: &[f64], q: ClosureQuery) -> f64 {
    // A row-major (M, D) float64 array is exactly a slice of `SVector<f64, D>` (no copy; the
    // callers check that the length is a multiple of D, and f64 alignment is all it needs).
    let Ok(w) = bytemuck::try_cast_slice::<f64, SVector<f64, D>>(flat) else {
        return 0.0;
    };
    match q {
        ClosureQuery::ForceClosure => f64::from(u8::from(fc_generic(ws, w))),
        ClosureQuery::Epsilon => epsilon_generic(ws, w),
        ClosureQuery::Margin => margin_generic(ws, w),
    }
}

/// Evaluates `q` on one row-major wrench array (`dim` = 3 or 6), with the checks of
/// [`check_wrench_array`] (same errors).
///
/// The shape is checked first; finiteness only when the answer is 0 (a non-finite entry always
/// gives 0, never force closure), so a valid set is read once, as in [`closure_query_batch`].
pub fn closure_query(flat: &[f64], dim: usize, q: ClosureQuery) -> Result<f64> {
    check_wrench_array(&flat[..flat.len().min(dim)], dim)?;
    if !flat.len().is_multiple_of(dim) {
        return check_wrench_array(flat, dim).map(|()| 0.0);
    }
    let out = if dim == 3 {
        with3(|ws| query_generic(ws, flat, q))
    } else {
        with6(|ws| query_generic(ws, flat, q))
    };
    if !(out > 0.0 && out.is_finite()) {
        check_wrench_array(flat, dim)?;
    }
    Ok(out)
}

/// Evaluates `q` on a batch of `flat.len() / (rows·dim)` wrench sets of `rows` rows each,
/// in parallel (rayon; results are identical for any thread count), writing one value per set.
pub fn closure_query_batch(
    flat: &[f64],
    rows: usize,
    dim: usize,
    q: ClosureQuery,
    out: &mut [f64],
) -> Result<()> {
    if rows == 0 {
        return Err(Error::argument(
            "wrenches",
            "wrenches is an empty wrench set (M = 0): need at least one wrench",
        ));
    }
    // Shape first; finiteness is checked per set right before it is used (one pass over
    // memory instead of two), and the first bad set (lowest index) is reported.
    if out.is_empty() {
        return Ok(());
    }
    check_wrench_array(&flat[..flat.len().min(dim)], dim)?;
    let per = rows * dim;
    if flat.len() != per * out.len() {
        return Err(Error::argument(
            "wrenches",
            format!(
                "wrenches: expected {} sets of {rows}×{dim}, got {} values",
                out.len(),
                flat.len()
            ),
        ));
    }
    let first_bad = std::sync::atomic::AtomicUsize::new(usize::MAX);
    let eval = |(k, (set, o)): (usize, (&[f64], &mut f64))| {
        *o = if dim == 3 {
            with3(|ws| query_generic(ws, set, q))
        } else {
            with6(|ws| query_generic(ws, set, q))
        };
        // A non-finite entry always gives 0 (never FC), so only zeros need the check.
        if *o == 0.0 && !set.iter().fold(true, |acc, v| acc & v.is_finite()) {
            first_bad.fetch_min(k, std::sync::atomic::Ordering::Relaxed);
            *o = f64::NAN;
        }
    };
    // Threads only pay off for big batches (waking a worker costs tens of µs on a busy box).
    if rayon::current_num_threads() == 1 || flat.len() < PARALLEL_MIN_VALUES {
        flat.chunks_exact(per)
            .zip(out.iter_mut())
            .enumerate()
            .for_each(eval);
    } else {
        flat.par_chunks_exact(per)
            .zip(out.par_iter_mut())
            .enumerate()
            .with_min_len(16)
            .for_each(eval);
    }
    let bad = first_bad.into_inner();
    if bad != usize::MAX {
        let set = &flat[bad * per..(bad + 1) * per];
        let i = set.iter().position(|v| !v.is_finite()).unwrap_or(0);
        return Err(Error::argument(
            "wrenches",
            format!(
                "wrenches must be finite, got {} in set {bad}, row {}",
                set[i],
                i / dim
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_set_errors_are_those_of_the_full_check() {
        // A force-closure set with one bad entry: refused, naming the row, for every query.
        let mut w = vec![
            1.0, 0.5, -0.5, 1.0, -0.5, 0.5, -1.0, 0.5, 0.5, -1.0, -0.5, -0.5,
        ];
        assert_eq!(
            closure_query(&w, 3, ClosureQuery::ForceClosure).unwrap(),
            1.0
        );
        for bad in [f64::NAN, f64::INFINITY] {
            w[7] = bad;
            for q in [
                ClosureQuery::ForceClosure,
                ClosureQuery::Epsilon,
                ClosureQuery::Margin,
            ] {
                let e = closure_query(&w, 3, q).unwrap_err().to_string();
                assert_eq!(e, format!("wrenches must be finite, got {bad} in row 2"));
            }
        }
        assert!(closure_query(&w[..11], 3, ClosureQuery::Epsilon).is_err());
        assert!(closure_query(&[], 3, ClosureQuery::Epsilon).is_err());
        assert!(closure_query(&w[..12], 4, ClosureQuery::Epsilon).is_err());
    }
}
