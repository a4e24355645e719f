//! The rigorous force-closure test and the Ferrari–Canny ε quality, planar and spatial.
//!
//! A grasp with primitive wrenches `W = {w_i}` is in force closure iff the origin lies strictly
//! inside `conv(W)`, i.e. `W` positively spans the wrench space (thesis eq. 7–8). Both questions
//! are answered by the bracketed depth of [`super::depth`], on the *direction-normalised*
//! wrenches for force closure (scale-free, see [`FC_TOL`]) and on the raw wrenches for ε.

use std::cell::RefCell;

use nalgebra::{SVector, Vector3, Vector6};
use rayon::prelude::*;

use super::depth::{Extremes, Stop, Workspace, depth, depth_on};
use crate::error::{Error, Result};

/// Tolerance of the rigorous force-closure test.
///
/// Every non-zero wrench is first scaled to unit length (this never changes force closure,
/// which only depends on directions), giving `ŵ_i = w_i/‖w_i‖`; zero wrenches are dropped.
/// The *closure margin* `m̂` is the radius of the largest origin-centred ball inside
/// `conv{ŵ_i}` (0 or negative if the origin is not inside). The grasp is reported in force
/// closure iff `m̂ > FC_TOL`.
///
/// So the test is invariant under rotations of wrench space, under any positive scaling (of
/// the whole set or of single wrenches) and under duplicates. A set whose hull has the origin on
/// a facet (`m̂ = 0`), is flat, or is all on one side is never in force closure. `m̂` is
/// a unit-free angle-like margin: every unit wrench can be tilted by less than `m̂` (in norm)
/// without losing force closure. The decision is exact up to rounding (≈1e-14) outside the
/// band `|m̂ − FC_TOL| ≤ 1e-13`.
pub const FC_TOL: f64 = 1e-9;

/// Convergence tolerance of the depth loop (on unit-scaled points).
const DEPTH_TOL: f64 = 1e-13;

/// Smallest threshold accepted by [`force_closure_planar_with_margin`] (rounding on
/// unit-scaled wrenches is ≈1e-16).
pub const MIN_MARGIN: f64 = 1e-15;

/// The fast pass on raw (scaled) wrenches is used only when every non-zero wrench is at least
/// this fraction of the largest; wider ranges make hull facets needle-thin near the origin, so
/// those sets are decided on the unit directions only.
const WELL_SCALED: f64 = 1e-6;

/// Batches smaller than this many values run on the calling thread.
const PARALLEL_MIN_VALUES: usize = 1 << 17;

thread_local! {
    static WS3: RefCell<Workspace<3>> = RefCell::default();
    static WS6: RefCell<Workspace<6>> = RefCell::default();
}

/// Loads the direction-normalised non-zero wrenches. `None` if any entry is not finite.
fn load_directions<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> Option<()> {
    ws.pts.clear();
    for x in w {
        let n2 = x.norm_squared();
        if n2.is_finite() && n2 > 1e-280 {
            ws.pts.push(x / n2.sqrt());
        } else {
            // Zero, tiny or huge (or not finite): rescale by the largest entry first.
            if x.iter().any(|v| !v.is_finite()) {
                return None;
            }
            let a = x.amax();
            if a == 0.0 {
                continue;
            }
            let y = x / a;
            ws.pts.push(y / y.norm());
        }
    }
    ws.ext = Extremes::of(&ws.pts);
    Some(())
}

/// Loads the wrenches scaled by `1/max‖w_i‖`; returns that scale (0 if all zero).
fn load_scaled<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> Option<f64> {
    let mut a = 0.0_f64;
    for x in w {
        if x.iter().any(|v| !v.is_finite()) {
            return None;
        }
        a = a.max(x.amax());
    }
    if a == 0.0 {
        return Some(0.0);
    }
    ws.pts.clear();
    ws.pts.extend(w.iter().map(|x| x / a));
    let s = ws.pts.iter().map(|p| p.norm()).fold(0.0_f64, f64::max);
    for p in &mut ws.pts {
        *p /= s;
    }
    ws.ext = Extremes::of(&ws.pts);
    Some(a * s)
}

/// What [`load_raw`] found: bounds on the non-zero norms (in the units of the points used),
/// the length scale of those points, the factor back to the caller's units, the extreme
/// points, and whether the points used are a rescaled copy in the workspace.
#[derive(Debug, Clone, Copy)]
struct Loaded<const D: usize> {
    r_min: f64,
    r_max: f64,
    unit: f64,
    to_caller: f64,
    ext: Extremes<D>,
    copied: bool,
}

/// One read-only pass over the wrenches (NaN/inf check, largest entry `a`, extreme points).
/// They are used in place, unless `a` is far from 1 (dot products could overflow or
/// underflow): then a copy scaled by `1/a` goes to the workspace.
///
/// `None` if some entry is not finite, every wrench is zero, or the wrench sizes span more than
/// 250 decades (precision could be lost).
fn load_raw<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> Option<Loaded<D>> {
    // A 1-cycle `or` per value for the NaN/inf check (not a chain of dependent additions).
    // Values first, then the first index of each extreme value: the same extremes as folding
    // `Extremes::update` over the rows in order. The value pass is branch-free and runs on
    // pairs of rows (two independent accumulators per coordinate, so it vectorises and no
    // dependency chain runs over every row).
    let (mut bad, mut row_min) = (false, f64::INFINITY);
    let (mut amax, mut vmax, mut vmin) = ([0.0_f64; D], [f64::NEG_INFINITY; D], [f64::INFINITY; D]);
    let (mut amax2, mut vmax2, mut vmin2) = (amax, vmax, vmin);
    let row_norm = |c: &[f64; D]| {
        let mut m = 0.0_f64;
        for v in c {
            let av = v.abs();
            m = if av > m { av } else { m };
        }
        m
    };
    let pairs = w.chunks_exact(2);
    let rest = pairs.remainder();
    for pair in pairs {
        let (c, d): ([f64; D], [f64; D]) = (pair[0].data.0[0], pair[1].data.0[0]);
        for j in 0..D {
            let (u, v) = (c[j], d[j]);
            bad |= !u.is_finite() | !v.is_finite();
            let (au, av) = (u.abs(), v.abs());
            amax[j] = if au > amax[j] { au } else { amax[j] };
            amax2[j] = if av > amax2[j] { av } else { amax2[j] };
            vmax[j] = if u > vmax[j] { u } else { vmax[j] };
            vmax2[j] = if v > vmax2[j] { v } else { vmax2[j] };
            vmin[j] = if u < vmin[j] { u } else { vmin[j] };
            vmin2[j] = if v < vmin2[j] { v } else { vmin2[j] };
        }
        let (mc, md) = (row_norm(&c), row_norm(&d));
        let mc = if mc > 0.0 { mc } else { f64::INFINITY };
        let md = if md > 0.0 { md } else { f64::INFINITY };
        let m = if md < mc { md } else { mc };
        row_min = if m < row_min { m } else { row_min };
    }
    for x in rest {
        let c: [f64; D] = x.data.0[0];
        for j in 0..D {
            let u = c[j];
            bad |= !u.is_finite();
            amax[j] = amax[j].max(u.abs());
            vmax[j] = vmax[j].max(u);
            vmin[j] = vmin[j].min(u);
        }
        let m = row_norm(&c);
        if m > 0.0 && m < row_min {
            row_min = m;
        }
    }
    let mut a = 0.0_f64;
    for j in 0..D {
        a = a.max(amax[j]).max(amax2[j]);
        vmax[j] = vmax[j].max(vmax2[j]);
        vmin[j] = vmin[j].min(vmin2[j]);
    }
    if bad || a == 0.0 || a > row_min * 1e250 {
        return None;
    }
    let mut ext = Extremes::<D>::default();
    for j in 0..D {
        ext.vmax[j] = vmax[j];
        ext.vmin[j] = vmin[j];
        ext.imax[j] = w.iter().position(|x| x[j] == vmax[j]).unwrap_or(0) as u32;
        ext.imin[j] = w.iter().position(|x| x[j] == vmin[j]).unwrap_or(0) as u32;
    }
    // Every non-zero row has ‖·‖_∞ ≥ row_min, so its norm is in [row_min, √D·a].
    let sqrt_d = (D as f64).sqrt();
    if (1e-100..=1e100).contains(&a) {
        return Some(Loaded {
            r_min: row_min,
            r_max: sqrt_d * a,
            unit: a,
            to_caller: 1.0,
            ext,
            copied: false,
        });
    }
    let inv = 1.0 / a;
    if !inv.is_finite() {
        return None;
    }
    ws.pts.clear();
    ws.pts.extend(w.iter().map(|x| x * inv));
    ext.vmax *= inv;
    ext.vmin *= inv;
    Some(Loaded {
        r_min: row_min * inv,
        r_max: sqrt_d,
        unit: 1.0,
        to_caller: a,
        ext,
        copied: true,
    })
}

/// Depth of the origin in the hull of the points [`load_raw`] settled on.
fn depth_loaded<const D: usize>(
    ws: &mut Workspace<D>,
    w: &[SVector<f64, D>],
    l: &Loaded<D>,
    stop: Stop,
) -> super::depth::Bracket {
    let pts = if l.copied { &ws.pts[..] } else { w };
    depth_on(&mut ws.poly, pts, &l.ext, stop)
}

fn fc_generic<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> bool {
    fc_above(ws, w, FC_TOL, DEPTH_TOL)
}

/// Is the closure margin `m̂` of `w` above `tau`? The depth bracket is resolved to `depth_tol`
/// (absolute, on unit-scaled points) when the thresholds do not settle it earlier.
fn fc_above<const D: usize>(
    ws: &mut Workspace<D>,
    w: &[SVector<f64, D>],
    tau: f64,
    depth_tol: f64,
) -> bool {
    // Fast pass on the wrenches as given (norms in [r_min, r_max]; see `load_raw`):
    // * a ball of radius ρ in their hull puts one of radius ρ/r_max in the directions' hull;
    // * a direction u with every u·w_i ≤ δ has every u·ŵ_i ≤ δ/r_min.
    // So both stops below settle "margin > tau" for the unit directions exactly.
    if w.len() > D
        && let Some(l) = load_raw(ws, w)
        && l.r_min > WELL_SCALED * l.unit
    {
        let (above, below) = (tau * l.r_max, tau * l.r_min);
        let tol = depth_tol * l.unit;
        let b = depth_loaded(
            ws,
            w,
            &l,
            Stop {
                above,
                below,
                tol,
                unit: l.unit,
            },
        );
        if b.lo > above {
            return true;
        }
        if b.hi <= below {
            return false;
        }
    }
    // Undecided (thin margin, or very different wrench sizes): decide on the directions.
    if load_directions(ws, w).is_none() || ws.pts.len() <= D {
        return false;
    }
    let b = depth(
        ws,
        Stop {
            above: tau,
            below: tau,
            tol: depth_tol,
            unit: 1.0,
        },
    );
    b.lo > tau
}

fn margin_generic<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> f64 {
    if load_directions(ws, w).is_none() || ws.pts.len() <= D {
        return 0.0;
    }
    let b = depth(
        ws,
        Stop {
            above: f64::INFINITY,
            below: 0.0,
            tol: DEPTH_TOL,
            unit: 1.0,
        },
    );
    b.lo.max(0.0)
}

fn epsilon_generic<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> f64 {
    if w.len() <= D {
        return 0.0;
    }
    let Some(l) = load_raw(ws, w) else {
        return epsilon_wide_range(ws, w);
    };
    if l.r_min < WIDE_RANGE * l.unit {
        // Products of the small rows would underflow in the hull steps.
        return epsilon_wide_range(ws, w);
    }
    // The same certificates as in `fc_generic` settle force closure along the way.
    let below = FC_TOL * l.r_min;
    let tol = DEPTH_TOL * l.unit;
    let b = depth_loaded(
        ws,
        w,
        &l,
        Stop {
            above: f64::INFINITY,
            below,
            tol,
            unit: l.unit,
        },
    );
    if b.hi <= below {
        return 0.0;
    }
    let eps = if b.lo > FC_TOL * l.r_max || fc_generic(ws, w) {
        b.lo.max(0.0) * l.to_caller
    } else {
        return 0.0;
    };
    if b.lo <= UNRESOLVED * l.unit && l.r_max > CLIP_STEP * l.r_min {
        resolved_or(epsilon_clipped(ws, w), eps)
    } else {
        eps
    }
}

/// ε for sets whose wrench sizes span hundreds of decades (or hold NaN / only zeros).
fn epsilon_wide_range<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> f64 {
    let Some(scale) = load_scaled(ws, w) else {
        return 0.0;
    };
    if scale == 0.0 {
        return 0.0;
    }
    let b = depth(
        ws,
        Stop {
            above: f64::INFINITY,
            below: 0.0,
            tol: DEPTH_TOL,
            unit: 1.0,
        },
    );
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
            let b = depth_loaded(
                ws,
                &clipped,
                &l,
                Stop {
                    above: f64::INFINITY,
                    below: 0.0,
                    tol: DEPTH_TOL * l.unit,
                    unit: l.unit,
                },
            );
            if b.lo <= UNRESOLVED * l.unit {
                break; // ε is below this level's resolution: higher levels only get worse
            }
            best = best.max(b.lo * l.to_caller);
        }
        level *= CLIP_STEP;
    }
    best
}

fn with3<R>(f: impl FnOnce(&mut Workspace<3>) -> R) -> R {
    WS3.with(|ws| f(&mut ws.borrow_mut()))
}

fn with6<R>(f: impl FnOnce(&mut Workspace<6>) -> R) -> R {
    WS6.with(|ws| f(&mut ws.borrow_mut()))
}

/// Rigorous planar force-closure test: do the wrenches `(f_x, f_y, τ)` positively span `R^3`?
///
/// # Arguments
/// * `wrenches` – primitive wrenches, e.g. the edges of every friction cone of the grasp, each
///   turned into `(f_x, f_y, τ)` about a reference point (any consistent torque scale).
///
/// # Returns
/// `true` iff the closure margin exceeds [`FC_TOL`] (see there). Empty sets, sets with fewer than
/// 4 non-zero wrenches and sets holding NaN or infinity give `false`.
///
/// Allocation-free after the first call on a thread (thread-local scratch), deterministic and
/// thread-safe; cost is linear in the number of wrenches times a few hull steps.
///
/// # Example
/// ```
/// use nalgebra::Vector3;
/// use softgrasp_core::force_closure_planar;
/// // Two antipodal point contacts with friction on the unit disk (μ = 0.5).
/// let w = [
///     Vector3::new(1.0, 0.5, -0.5), Vector3::new(1.0, -0.5, 0.5),
///     Vector3::new(-1.0, 0.5, 0.5), Vector3::new(-1.0, -0.5, -0.5),
/// ];
/// assert!(force_closure_planar(&w));
/// assert!(!force_closure_planar(&w[..3]));
/// ```
pub fn force_closure_planar(wrenches: &[Vector3<f64>]) -> bool {
    with3(|ws| fc_generic(ws, wrenches))
}

/// Planar force-closure test with a caller-chosen margin: is the closure margin `m̂` (see
/// [`FC_TOL`]) of the wrenches `(f_x, f_y, τ)` above `min_margin`?
///
/// [`force_closure_planar`] is this with `min_margin = FC_TOL`. A smaller margin suits a
/// problem whose margins are known to be small, e.g. a grasp whose friction cones are nearly
/// half-planes (μ ≫ 1: `m̂ ≲ 1/μ`, see [`crate::sweep::SetOfCones::theta_max_tol`]).
///
/// # Arguments
/// * `wrenches` – primitive wrenches, as in [`force_closure_planar`].
/// * `min_margin` – threshold on `m̂`, clamped to `[1e-15, FC_TOL]`: the depth is resolved to
///   a quarter of it (and never coarser than 1e-13), so the answer is exact up to rounding
///   (≈1e-16 on unit-scaled wrenches) outside that band around the threshold.
///
/// # Returns
/// `true` iff `m̂ > min_margin`; sets with NaN/inf or too few wrenches give `false`.
///
/// # Example
/// ```
/// use nalgebra::Vector3;
/// use softgrasp_core::closure::force_closure_planar_with_margin;
/// let w = [
///     Vector3::new(1.0, 0.5, -0.5), Vector3::new(1.0, -0.5, 0.5),
///     Vector3::new(-1.0, 0.5, 0.5), Vector3::new(-1.0, -0.5, -0.5),
/// ];
/// assert!(force_closure_planar_with_margin(&w, 1e-12));
/// ```
pub fn force_closure_planar_with_margin(wrenches: &[Vector3<f64>], min_margin: f64) -> bool {
    let tau = if min_margin.is_nan() {
        FC_TOL
    } else {
        min_margin.clamp(MIN_MARGIN, FC_TOL)
    };
    with3(|ws| fc_above(ws, wrenches, tau, DEPTH_TOL.min(0.25 * tau)))
}

/// Rigorous spatial force-closure test: do the wrenches `(f, τ)` positively span `R^6`?
///
/// Same semantics, tolerance and cost notes as [`force_closure_planar`]; at least 7 non-zero
/// wrenches are needed.
pub fn force_closure_spatial(wrenches: &[Vector6<f64>]) -> bool {
    with6(|ws| fc_generic(ws, wrenches))
}

/// Ferrari–Canny ε of planar wrenches: radius of the largest origin-centred ball inside
/// `conv(W)`, in the wrenches' own units; `0` when [`force_closure_planar`] is `false`.
///
/// Exact (the minimum facet distance of the hull, to ≈1e-13 relative to the largest wrench),
/// computed without building the whole hull. Known limit: when the wrench sizes span more
/// than about six decades and the small wrenches shape the hull near the origin, its facets
/// there are needle-thin and ε may be off by up to ~1e-9 of the largest wrench.
///
/// A force-closure set whose ε is below 1e-10 of the largest wrench (e.g. one wrench is
/// 1e300 times the others, or a tiny one is essential) gets a positive lower bound instead:
/// the largest ε of the set with its longest wrenches shortened to `r_min·10^(3k)`
/// (`k = 1, 2, …` while resolved), within 1e-4 relative of ε in our tests (8e-5 at worst
/// over 3000 random sets spanning 200 decades). Row norms are
/// taken as `max|x_j|·‖x/max|x_j|‖`, so no finite input overflows to NaN or infinity.
///
/// # Example
/// ```
/// use nalgebra::Vector3;
/// use softgrasp_core::epsilon_planar;
/// let mut w = Vec::new();
/// for s in [-1.0, 1.0] {
///     w.push(Vector3::new(s, 0.0, 0.0));
///     w.push(Vector3::new(0.0, s, 0.0));
///     w.push(Vector3::new(0.0, 0.0, s));
/// }
/// assert!((epsilon_planar(&w) - 1.0 / 3f64.sqrt()).abs() < 1e-12);
/// ```
pub fn epsilon_planar(wrenches: &[Vector3<f64>]) -> f64 {
    with3(|ws| epsilon_generic(ws, wrenches))
}

/// Ferrari–Canny ε of spatial wrenches (6-D hull, exact); `0` when not in force closure.
pub fn epsilon_spatial(wrenches: &[Vector6<f64>]) -> f64 {
    with6(|ws| epsilon_generic(ws, wrenches))
}

/// Closure margin `m̂` of planar wrenches (see [`FC_TOL`]): the depth of the origin in the hull of
/// the unit-scaled wrenches, or `0` if the origin is not inside.
pub fn closure_margin_planar(wrenches: &[Vector3<f64>]) -> f64 {
    with3(|ws| margin_generic(ws, wrenches))
}

/// Closure margin `m̂` of spatial wrenches (see [`FC_TOL`]).
pub fn closure_margin_spatial(wrenches: &[Vector6<f64>]) -> f64 {
    with6(|ws| margin_generic(ws, wrenches))
}

/// What to compute for a flat wrench array.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ClosureQuery {
    /// [`force_closure_planar`] / [`force_closure_spatial`] (1.0 or 0.0).
    ForceClosure,
    /// [`epsilon_planar`] / [`epsilon_spatial`].
    Epsilon,
    /// [`closure_margin_planar`] / [`closure_margin_spatial`].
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

/// Evaluates `q` on one row-major wrench array (`dim` = 3 or 6), after [`check_wrench_array`].
pub fn closure_query(flat: &[f64], dim: usize, q: ClosureQuery) -> Result<f64> {
    check_wrench_array(flat, dim)?;
    Ok(if dim == 3 {
        with3(|ws| query_generic(ws, flat, q))
    } else {
        with6(|ws| query_generic(ws, flat, q))
    })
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
    fn load_raw_extremes_match_the_row_by_row_fold() {
        // Coarse grid values: many ties, zeros and sign changes; odd and even row counts.
        let mut x = 7u64;
        let mut next = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((x >> 33) % 7) as f64 - 3.0
        };
        for n in 1..=30 {
            for _ in 0..20 {
                let w: Vec<Vector3<f64>> = (0..n)
                    .map(|_| Vector3::new(next(), next(), next()))
                    .collect();
                let mut ws = Workspace::<3>::default();
                let want = Extremes::of(&w);
                let a = w.iter().map(|r| r.amax()).fold(0.0, f64::max);
                match load_raw(&mut ws, &w) {
                    None => assert_eq!(a, 0.0),
                    Some(l) => {
                        assert_eq!(l.ext.vmax, want.vmax);
                        assert_eq!(l.ext.vmin, want.vmin);
                        assert_eq!(l.ext.imax, want.imax);
                        assert_eq!(l.ext.imin, want.imin);
                        assert_eq!(l.unit, a);
                        let row_min = w
                            .iter()
                            .map(|r| r.amax())
                            .filter(|&m| m > 0.0)
                            .fold(f64::INFINITY, f64::min);
                        assert_eq!(l.r_min, row_min);
                    }
                }
            }
        }
        let mut ws = Workspace::<3>::default();
        let bad = [
            Vector3::new(1.0, f64::NAN, 0.0),
            Vector3::new(-1.0, 0.0, 1.0),
        ];
        assert!(load_raw(&mut ws, &bad).is_none());
    }
}
