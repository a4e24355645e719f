//! The Ferrari–Canny ε quality of a wrench set: the radius of the largest origin-centred ball
//! in the hull of the wrenches as given, with the wide-range and clipped passes that keep it
//! rigorous when the wrench sizes span many decades.

use nalgebra::SVector;

use super::depth::{Stop, Workspace, depth};
use super::load::{load_raw, load_scaled};
use super::rigorous::{DEPTH_TOL, FC_TOL, WELL_SCALED, depth_loaded, fc_generic};

/// Ferrari–Canny ε of `w` (0 when not in force closure), see [`super::epsilon_planar`].
pub(super) fn epsilon_generic<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> f64 {
    closure_epsilon_generic(ws, w, false).1
}

/// ε of `w` and, when `want_fc`, its force closure with the semantics of [`fc_generic`]
/// (otherwise `false`), from one depth computation on the raw wrenches: its bracket is the
/// same certificate the force-closure test's fast pass looks for, so force closure costs
/// nothing more unless the bracket is too close to [`FC_TOL`] to settle it.
pub(super) fn closure_epsilon_generic<const D: usize>(
    ws: &mut Workspace<D>,
    w: &[SVector<f64, D>],
    want_fc: bool,
) -> (bool, f64) {
    if w.len() <= D {
        return (false, 0.0);
    }
    let wide = |ws: &mut Workspace<D>| {
        let eps = epsilon_wide_range(ws, w);
        (want_fc && fc_generic(ws, w), eps)
    };
    let Some(l) = load_raw(ws, w) else {
        return wide(ws);
    };
    if l.r_min < WIDE_RANGE * l.unit {
        // Products of the small rows would underflow in the hull steps.
        return wide(ws);
    }
    // The same certificates as in `fc_generic` settle force closure along the way.
    let below = FC_TOL * l.r_min;
    let tol = DEPTH_TOL * l.unit;
    let b = depth_loaded(
        ws,
        w,
        &l,
        Stop {
            below,
            ..Stop::converge(tol, l.unit)
        },
    );
    // `fc_generic` trusts the raw bracket only on well-scaled sets.
    let trusted = l.r_min > WELL_SCALED * l.unit;
    if b.hi <= below {
        return (want_fc && !trusted && fc_generic(ws, w), 0.0);
    }
    let certain = b.lo > FC_TOL * l.r_max;
    let (fc, eps) = if certain || fc_generic(ws, w) {
        let fc = !want_fc || trusted || !certain || fc_generic(ws, w);
        (fc, b.lo.max(0.0) * l.to_caller)
    } else {
        return (false, 0.0);
    };
    let eps = if b.lo <= UNRESOLVED * l.unit && l.r_max > CLIP_STEP * l.r_min {
        resolved_or(epsilon_clipped(ws, w), eps)
    } else {
        eps
    };
    (want_fc && fc, eps)
}

/// ε for sets whose wrench sizes span hundreds of decades (or hold NaN / only zeros).
fn epsilon_wide_range<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> f64 {
    let Some(scale) = load_scaled(ws, w) else {
        return 0.0;
    };
    if scale == 0.0 {
        return 0.0;
    }
    let b = depth(ws, Stop::converge(DEPTH_TOL, 1.0));
    // Norms are ≤ 1 here, so a ball of radius `b.lo` lies in the directions' hull too.
    if b.hi > -DEPTH_TOL && (b.lo > FC_TOL || fc_generic(ws, w)) {
        let eps = b.lo.max(0.0) * scale;
        if b.lo <= UNRESOLVED {
            resolved_or(epsilon_clipped(ws, w), eps)
        } else {
            eps
        }
    } else {
        0.0
    }
}

/// The clipped lower bound when it was resolved (> 0), else the unresolved plain value.
fn resolved_or(clipped: f64, plain: f64) -> f64 {
    if clipped > 0.0 { clipped } else { plain }
}

/// Below this depth (relative to the largest wrench) ε is not resolved by the plain pass.
const UNRESOLVED: f64 = 1e3 * DEPTH_TOL;

/// Sets whose smallest non-zero wrench is below this fraction of the largest entry go to
/// [`epsilon_wide_range`].
const WIDE_RANGE: f64 = 1e-50;

/// Clip levels of [`epsilon_clipped`] grow by this factor.
const CLIP_STEP: f64 = 1e3;

/// A rigorous lower bound on ε for a force-closure set in which ε is tiny next to the largest
/// wrench (e.g. sizes spanning 300 decades): the largest ε over the sets with every wrench
/// longer than `R` shortened to length `R` (same direction), for `R = r_min·1e3, r_min·1e6, …`
/// up to the largest norm, while ε stays resolved at that level (above `UNRESOLVED·R`).
/// Shortening keeps force closure and shrinks the hull, so each of these is at most ε (up to
/// rounding); a far wrench shapes the facets near the origin only through its direction, so
/// the last level, ≈1e10·ε, gives ε to about the size of the wrenches that matter over `R`.
fn epsilon_clipped<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> f64 {
    // Rows as (largest entry a, unit direction, ‖x/a‖ ∈ [1, √D]): never overflows.
    let rows: Vec<(f64, SVector<f64, D>, f64)> = w
        .iter()
        .filter_map(|x| {
            let a = x.amax();
            (a > 0.0 && a.is_finite()).then(|| {
                let y = x / a;
                let n = y.norm();
                (a, y / n, n)
            })
        })
        .collect();
    if rows.len() <= D {
        return 0.0;
    }
    let r_min = rows.iter().map(|r| r.0 * r.2).fold(f64::INFINITY, f64::min);
    let a_max = rows.iter().map(|r| r.0).fold(0.0, f64::max);
    let mut best = 0.0_f64;
    let mut level = r_min * CLIP_STEP;
    let mut clipped = Vec::with_capacity(rows.len());
    // Stop once no row is longer than the level (that set is the one already measured).
    while level.is_finite() && level < a_max {
        clipped.clear();
        clipped.extend(rows.iter().map(|&(a, u, n)| {
            if n > level / a {
                u * level
            } else {
                u * (a * n)
            }
        }));
        if let Some(l) = load_raw(ws, &clipped) {
            let b = depth_loaded(ws, &clipped, &l, Stop::converge(DEPTH_TOL * l.unit, l.unit));
            if b.lo <= UNRESOLVED * l.unit {
                break; // ε is below this level's resolution: higher levels only get worse
            }
            best = best.max(b.lo * l.to_caller);
        }
        level *= CLIP_STEP;
    }
    best
}
