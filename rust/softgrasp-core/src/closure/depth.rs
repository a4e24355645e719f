//! The signed depth of the origin in the convex hull of a point set, bracketed.
//!
//! For a finite set `W ⊂ R^D` with hull `C`, the *depth* is
//! `m(W) = min_{‖u‖=1} h(u)`, with the support function `h(u) = max_i u·w_i`.
//! If the origin is inside `C`, `m` is the radius of the largest origin-centred ball in `C`
//! (the Ferrari–Canny ε of `W`); if it is outside, `m = −dist(0, C)`; on the boundary `m = 0`.
//!
//! The algorithm is an expanding polytope (as in EPA of collision detection, in any `D`):
//! a polytope `P ⊂ C` on points of `W` is grown by the support point of its facet closest to
//! the origin. Every step gives rigorous bounds:
//! * upper: `m ≤ h(n)` for every unit facet normal `n` tried (and for `±e_j`);
//! * lower: if every facet offset of `P` is positive, `m ≥ min offset` (`P ⊂ C`).
//!
//! When `h(n) − offset ≤ tol` for the closest facet, the bracket is `tol` wide and `P`'s closest
//! facet is (up to `tol`) a facet of `C`: the value is exact up to rounding. The loop stops early
//! as soon as the bracket settles a threshold question, which is what makes the force-closure
//! test fast.

use nalgebra::SVector;

use super::polytope::Polytope;

/// Rigorous bounds `lo ≤ m(W) ≤ hi` on the depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Bracket {
    pub lo: f64,
    pub hi: f64,
}

/// When the depth loop may stop.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Stop {
    /// Stop once `lo > above` (the answer to "is `m > above`?" is yes).
    pub above: f64,
    /// Stop once `hi ≤ below` (the answer to "is `m > below`?" is no).
    pub below: f64,
    /// Stop once `hi − lo ≤ tol` (converged).
    pub tol: f64,
    /// Length scale of the points (largest entry, say); all thresholds above are absolute.
    pub unit: f64,
}

impl Stop {
    /// Resolve the depth to `tol` (absolute; `unit` the points' length scale), stopping early
    /// only once the origin is known not to be inside (`hi ≤ 0`): what ε and the margin need.
    pub(crate) fn converge(tol: f64, unit: f64) -> Self {
        Self {
            above: f64::INFINITY,
            below: 0.0,
            tol,
            unit,
        }
    }
}

/// Scratch space reused across calls (no allocation once warmed up).
#[derive(Debug, Default)]
pub(crate) struct Workspace<const D: usize> {
    /// Scratch copy of the points when they must be transformed (unit directions, rescaled).
    pub pts: Vec<SVector<f64, D>>,
    /// Per coordinate: largest value, smallest value and their indices (see [`Extremes`]).
    pub ext: Extremes<D>,
    pub poly: Polytope<D>,
}

/// Extreme points along `±e_j`: candidates for the first simplex and `2D` upper bounds.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Extremes<const D: usize> {
    pub vmax: SVector<f64, D>,
    pub vmin: SVector<f64, D>,
    pub imax: [u32; D],
    pub imin: [u32; D],
}

impl<const D: usize> Default for Extremes<D> {
    fn default() -> Self {
        Self {
            vmax: SVector::repeat(f64::NEG_INFINITY),
            vmin: SVector::repeat(f64::INFINITY),
            imax: [0; D],
            imin: [0; D],
        }
    }
}

impl<const D: usize> Extremes<D> {
    /// Folds point `i` in.
    #[inline(always)]
    pub fn update(&mut self, i: usize, p: &SVector<f64, D>) {
        let c = &p.data.0[0];
        let (vmax, vmin) = (&mut self.vmax.data.0[0], &mut self.vmin.data.0[0]);
        for j in 0..D {
            if c[j] > vmax[j] {
                vmax[j] = c[j];
                self.imax[j] = i as u32;
            }
            if c[j] < vmin[j] {
                vmin[j] = c[j];
                self.imin[j] = i as u32;
            }
        }
    }

    /// Extremes of a whole point set.
    pub fn of(pts: &[SVector<f64, D>]) -> Self {
        let mut e = Self::default();
        for (i, p) in pts.iter().enumerate() {
            e.update(i, p);
        }
        e
    }
}

/// Index and value of `max_i u·w_i` (first index on ties).
///
/// Four independent running maxima (so the compares do not form one dependency chain), merged
/// at the end with the lowest index on ties: the same answer as a plain left-to-right scan.
#[inline]
fn support<const D: usize>(pts: &[SVector<f64, D>], u: &SVector<f64, D>) -> (u32, f64) {
    const L: usize = 4;
    let mut m = [f64::NEG_INFINITY; L];
    let mut idx = [u32::MAX; L];
    let chunks = pts.chunks_exact(L);
    let rest = chunks.remainder();
    for (c, block) in chunks.enumerate() {
        for k in 0..L {
            let h = u.dot(&block[k]);
            let gt = h > m[k];
            m[k] = if gt { h } else { m[k] };
            idx[k] = if gt { (c * L + k) as u32 } else { idx[k] };
        }
    }
    let base = pts.len() - rest.len();
    for (k, p) in rest.iter().enumerate() {
        let h = u.dot(p);
        if h > m[k] {
            m[k] = h;
            idx[k] = (base + k) as u32;
        }
    }
    let (mut best, mut best_h) = (u32::MAX, f64::NEG_INFINITY);
    for k in 0..L {
        if m[k] > best_h || (m[k] == best_h && idx[k] < best) {
            best_h = m[k];
            best = idx[k];
        }
    }
    (if best == u32::MAX { 0 } else { best }, best_h)
}

/// Greedy well-spread simplex: each new vertex maximises the distance to the affine hull of the
/// previous ones, searched first among `cand`, then among all points.
///
/// Returns the simplex, or the largest distance found when the set is flat (every point
/// within that distance of a hyperplane).
fn initial_simplex<const D: usize>(
    pts: &[SVector<f64, D>],
    cand: &[u32],
    flat_tol: f64,
    unit: f64,
    out: &mut [u32; 7],
) -> Result<(), f64> {
    let o = pts[cand[0] as usize];
    out[0] = cand[0];
    let mut q = [SVector::<f64, D>::zeros(); D];
    let dist2 = |q: &[SVector<f64, D>], p: &SVector<f64, D>| {
        let mut e = p - o;
        for ql in q {
            e -= ql * ql.dot(&e);
        }
        e
    };
    for j in 0..D {
        let mut best: Option<(u32, SVector<f64, D>, f64)> = None;
        for &i in cand {
            let e = dist2(&q[..j], &pts[i as usize]);
            let n = e.norm_squared();
            if best.is_none_or(|b| n > b.2) {
                best = Some((i, e, n));
            }
        }
        // Candidates too close to flat: look at every point.
        if best.is_none_or(|b| b.2.sqrt() <= 1e-3 * unit) {
            for (i, p) in pts.iter().enumerate() {
                let e = dist2(&q[..j], p);
                let n = e.norm_squared();
                if best.is_none_or(|b| n > b.2) {
                    best = Some((i as u32, e, n));
                }
            }
        }
        let (i, mut e, n) = best.expect("at least one point");
        let len = n.sqrt();
        if len <= flat_tol {
            return Err(len);
        }
        for ql in q.iter().take(j) {
            e -= ql * ql.dot(&e);
        }
        q[j] = e / e.norm();
        out[j + 1] = i;
    }
    Ok(())
}

/// Fallback of a hull step whose support point `skip` could not be added beyond facet `start`
/// (a numerically degenerate cone): adds instead another point beyond that facet by more
/// than `vis_eps`, trying them farthest first. Any such point keeps the polytope inside the
/// hull and removes `start`, so the bounds stay rigorous and the step makes progress. Returns
/// whether one was added (the polytope is unchanged otherwise).
#[cold]
#[inline(never)]
fn add_other_point<const D: usize>(
    poly: &mut Polytope<D>,
    pts: &[SVector<f64, D>],
    start: usize,
    skip: u32,
    vis_eps: f64,
) -> bool {
    let f = poly.facets[start];
    // Points beyond the facet by decreasing distance, ties by index: each tried once.
    let mut last: Option<(f64, u32)> = None;
    for _ in 0..pts.len() {
        let mut best: Option<(f64, u32)> = None;
        for (i, q) in pts.iter().enumerate() {
            let key = (f.normal.dot(q) - f.offset, i as u32);
            let after_last = last.is_none_or(|l| key.0 < l.0 || (key.0 == l.0 && key.1 > l.1));
            let before_best = best.is_none_or(|b| key.0 > b.0);
            if key.1 != skip && key.0 > vis_eps && after_last && before_best {
                best = Some(key);
            }
        }
        let Some(key) = best else {
            return false;
        };
        if poly.add_point(pts, key.1, start, vis_eps).is_ok() {
            return true;
        }
        last = Some(key);
    }
    false
}

/// Brackets the depth of the origin in `conv(ws.pts)`, stopping as `stop` allows.
///
/// The points must be finite and non-empty; every threshold in `stop` is absolute, and
/// `stop.unit` is the length scale of the points (their largest entry).
pub(crate) fn depth<const D: usize>(ws: &mut Workspace<D>, stop: Stop) -> Bracket {
    depth_on(&mut ws.poly, &ws.pts, &ws.ext, stop)
}

/// [`depth`] on a borrowed point set `pts` with its [`Extremes`] `ext`, growing `poly`.
pub(crate) fn depth_on<const D: usize>(
    poly: &mut Polytope<D>,
    pts: &[SVector<f64, D>],
    ext: &Extremes<D>,
    stop: Stop,
) -> Bracket {
    debug_assert!(!pts.is_empty() && D <= 6);
    // Extreme points along ±e_j (found while loading) give 2D candidates and upper bounds.
    let mut cand = [0u32; 12];
    let mut hi = f64::INFINITY;
    for j in 0..D {
        cand[2 * j] = ext.imax[j];
        cand[2 * j + 1] = ext.imin[j];
        hi = hi.min(ext.vmax[j]).min(-ext.vmin[j]);
    }
    let lo = f64::NEG_INFINITY;
    if hi <= stop.below {
        return Bracket { lo, hi };
    }
    let mut simplex = [0u32; 7];
    if let Err(width) = initial_simplex(
        pts,
        &cand[..2 * D],
        stop.tol.max(stop.below),
        stop.unit,
        &mut simplex,
    ) {
        // Flat set: every point within `width` of a hyperplane, so m ≤ width.
        return Bracket {
            lo,
            hi: hi.min(width),
        };
    }
    if poly.reset_simplex(pts, &simplex[..=D], stop.unit).is_err() {
        return Bracket { lo, hi };
    }
    // Each step adds a new vertex, so there are at most |W| steps.
    for _ in 0..pts.len() {
        let closest = poly.closest_facet();
        let f = poly.facets[closest];
        let lo = if f.offset >= 0.0 {
            f.offset
        } else {
            f64::NEG_INFINITY
        };
        if lo > stop.above {
            return Bracket { lo, hi };
        }
        let (p, h) = support(pts, &f.normal);
        hi = hi.min(h);
        if hi <= stop.below || h - f.offset <= stop.tol {
            return Bracket { lo, hi };
        }
        if poly.add_point(pts, p, closest, 0.5 * stop.tol).is_err()
            && !add_other_point(poly, pts, closest, p, 0.5 * stop.tol)
        {
            return Bracket { lo, hi };
        }
    }
    let f = poly.facets[poly.closest_facet()];
    Bracket {
        lo: if f.offset >= 0.0 {
            f.offset
        } else {
            f64::NEG_INFINITY
        },
        hi,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    const EXACT: Stop = Stop {
        above: f64::INFINITY,
        below: f64::NEG_INFINITY,
        tol: 1e-13,
        unit: 1.0,
    };

    fn run(pts: &[Vector3<f64>]) -> Bracket {
        let mut ws = Workspace::<3>::default();
        ws.pts.extend_from_slice(pts);
        ws.ext = Extremes::of(pts);
        depth(&mut ws, EXACT)
    }

    /// Points with many exact ties (coordinates on a coarse grid), `n` of them.
    fn grid_points(n: usize, seed: u64) -> Vec<Vector3<f64>> {
        let mut x = seed;
        let mut next = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((x >> 33) % 5) as f64 - 2.0
        };
        (0..n)
            .map(|_| Vector3::new(next(), next(), next()))
            .collect()
    }

    #[test]
    fn support_matches_a_plain_first_index_scan() {
        let dirs = [
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, -1.0, 0.0),
            Vector3::new(1.0, 1.0, 1.0),
            Vector3::new(0.3, -0.7, 0.2),
        ];
        for n in 1..=13 {
            for seed in 0..20 {
                let pts = grid_points(n, seed);
                for u in &dirs {
                    let (mut bi, mut bh) = (0u32, f64::NEG_INFINITY);
                    for (i, p) in pts.iter().enumerate() {
                        if u.dot(p) > bh {
                            (bi, bh) = (i as u32, u.dot(p));
                        }
                    }
                    assert_eq!(support(&pts, u), (bi, bh), "n = {n}, seed = {seed}");
                }
            }
        }
    }

    #[test]
    fn cube_depth_is_half_its_side() {
        let mut pts = Vec::new();
        for i in 0..8 {
            let c = |b: i32| if i & b != 0 { 0.5 } else { -0.5 };
            pts.push(Vector3::new(c(1), c(2), c(4)));
        }
        let b = run(&pts);
        assert!(
            (b.lo - 0.5).abs() < 1e-13 && (b.hi - 0.5).abs() < 1e-13,
            "{b:?}"
        );
    }

    #[test]
    fn shifted_cube_depth() {
        let mut pts = Vec::new();
        for i in 0..8 {
            let c = |b: i32, s: f64| if i & b != 0 { 0.5 + s } else { -0.5 + s };
            pts.push(Vector3::new(c(1, 0.2), c(2, -0.1), c(4, 0.05)));
        }
        let b = run(&pts);
        assert!((b.lo - 0.3).abs() < 1e-13, "{b:?}");
    }

    #[test]
    fn outside_gives_negative_upper_bound() {
        let pts = [
            Vector3::new(1.0, 0.1, 0.0),
            Vector3::new(1.0, -0.1, 0.2),
            Vector3::new(1.0, 0.0, -0.3),
        ];
        let b = run(&pts);
        assert!(b.hi < 0.0 && b.lo == f64::NEG_INFINITY);
    }
}
