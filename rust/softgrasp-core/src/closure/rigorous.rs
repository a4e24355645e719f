//! The rigorous force-closure test and the Ferrari–Canny ε quality, planar and spatial.
//!
//! A grasp with primitive wrenches `W = {w_i}` is in force closure iff the origin lies strictly
//! inside `conv(W)`, i.e. `W` positively spans the wrench space (thesis eq. 7–8). Both questions
//! are answered by the bracketed depth of [`super::depth`], on the *direction-normalised*
//! wrenches for force closure (scale-free, see [`FC_TOL`]) and on the raw wrenches for ε.

use std::cell::RefCell;

use nalgebra::{SVector, Vector3, Vector6};

use super::depth::{Stop, Workspace, depth, depth_on};
use super::epsilon::{closure_epsilon_generic, epsilon_generic};
use super::load::{Loaded, load_directions, load_raw};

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
pub(super) const DEPTH_TOL: f64 = 1e-13;

/// Smallest threshold accepted by [`force_closure_planar_with_margin`] (rounding on
/// unit-scaled wrenches is ≈1e-16).
pub const MIN_MARGIN: f64 = 1e-15;

/// The fast pass on raw (scaled) wrenches is used only when every non-zero wrench is at least
/// this fraction of the largest; wider ranges make hull facets needle-thin near the origin, so
/// those sets are decided on the unit directions only.
pub(super) const WELL_SCALED: f64 = 1e-6;

thread_local! {
    static WS3: RefCell<Workspace<3>> = RefCell::default();
    static WS6: RefCell<Workspace<6>> = RefCell::default();
}

/// Depth of the origin in the hull of the points [`load_raw`] settled on.
pub(super) fn depth_loaded<const D: usize>(
    ws: &mut Workspace<D>,
    w: &[SVector<f64, D>],
    l: &Loaded<D>,
    stop: Stop,
) -> super::depth::Bracket {
    let pts = if l.copied { &ws.pts[..] } else { w };
    depth_on(&mut ws.poly, pts, &l.ext, stop)
}

/// Force closure of `w` with the tolerance [`FC_TOL`].
pub(super) fn fc_generic<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> bool {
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

/// The closure margin `m̂` of `w` (see [`FC_TOL`]), 0 if the origin is not inside.
pub(super) fn margin_generic<const D: usize>(ws: &mut Workspace<D>, w: &[SVector<f64, D>]) -> f64 {
    if load_directions(ws, w).is_none() || ws.pts.len() <= D {
        return 0.0;
    }
    let b = depth(ws, Stop::converge(DEPTH_TOL, 1.0));
    b.lo.max(0.0)
}

/// Runs `f` on this thread's planar workspace.
pub(super) fn with3<R>(f: impl FnOnce(&mut Workspace<3>) -> R) -> R {
    WS3.with(|ws| f(&mut ws.borrow_mut()))
}

/// Runs `f` on this thread's spatial workspace.
pub(super) fn with6<R>(f: impl FnOnce(&mut Workspace<6>) -> R) -> R {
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

/// Force closure ([`force_closure_spatial`]) and ε ([`epsilon_spatial`]) of spatial
/// wrenches in one pass over their hull: the depth ε needs also certifies force closure,
/// except within rounding of [`FC_TOL`], where the force-closure test runs as well. The pair
/// is `(force_closure_spatial(w), epsilon_spatial(w))` (ε is 0 when not in closure).
///
/// # Example
/// ```
/// use nalgebra::Vector6;
/// use softgrasp_core::closure::closure_and_epsilon_spatial;
/// let w: Vec<Vector6<f64>> = (0..12)
///     .map(|k| {
///         let mut v = Vector6::zeros();
///         v[k / 2] = if k % 2 == 0 { 1.0 } else { -1.0 };
///         v
///     })
///     .collect();
/// let (fc, eps) = closure_and_epsilon_spatial(&w);
/// assert!(fc && (eps - 1.0 / 6f64.sqrt()).abs() < 1e-12);
/// ```
pub fn closure_and_epsilon_spatial(wrenches: &[Vector6<f64>]) -> (bool, f64) {
    with6(|ws| {
        let (fc, eps) = closure_epsilon_generic(ws, wrenches, true);
        (fc, if fc { eps } else { 0.0 })
    })
}

/// Force closure and ε of planar wrenches in one pass (see [`closure_and_epsilon_spatial`]).
pub fn closure_and_epsilon_planar(wrenches: &[Vector3<f64>]) -> (bool, f64) {
    with3(|ws| {
        let (fc, eps) = closure_epsilon_generic(ws, wrenches, true);
        (fc, if fc { eps } else { 0.0 })
    })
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

#[cfg(test)]
mod tests {
    use super::super::depth::Extremes;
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
