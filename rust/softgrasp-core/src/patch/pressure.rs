//! Pressure profiles over a contact patch and the weights they give each patch point.
//!
//! A weight is the share of the patch's normal force carried by a sample, `w_i ∝ p(x_i)·A_i`,
//! normalised to sum 1, with `p` the pressure profile and `A_i` the piece of the patch the
//! sample stands for. Planar arc samples are evenly spaced in angle and stand for equal
//! lengths, so there `w_i ∝ p(u_i)` (the convention of `softgrasp_rs.reference.patch`);
//! spatial samples carry their *consistent load* `w_i ∝ ∫ p L_i dA` (see `hat_rule` and
//! [`super::spatial`]), so that the weights integrate the pressure exactly.
//!
//! Profiles (section 2.6 of the thesis):
//! - [`PressureProfile::Uniform`]: constant pressure.
//! - [`PressureProfile::Hertz`]: Hertz's semi-elliptic distribution (eq. 14–15),
//!   `p(u) = p_max·√(1 − u²)` with `u` the patch coordinate running from −1 to 1 between the
//!   patch ends (`p_max = 3F/(2πa²)` for two spheres, eq. 15; only the shape matters here since
//!   weights are normalised). It vanishes at the ends. The patch is the *geometric* overlap of
//!   the undeformed bodies.
//! - [`PressureProfile::Winkler`]: Winkler's elastic foundation (eq. 16, `q = k·w`): the
//!   fingertip's surface layer is a bed of springs normal to its surface, so the pressure is
//!   proportional to the local overlap depth `w`: how far the object's surface point lies
//!   inside the undeformed fingertip, i.e. its distance to the fingertip's boundary (for a
//!   ball fingertip `w = r − |p − c|`; `δ` at the patch centre, 0 at its edge).
//!
//! A zero-size patch (all samples at one point, e.g. at the full depth `δ = 2r` of a fingertip
//! no larger than the object), or one so small that its overlap depths
//! round to zero, gets uniform weights. A patch whose samples all lie on its edge (planar
//! `n = 2`: just the two ends) carries no Hertz or Winkler pressure at all: an error (use
//! `n = 1` or `n ≥ 3`).

use crate::error::{Error, Result};

pub use crate::profile::PressureProfile;

/// Patch coordinate `u_i ∈ [−1, 1]` of sample `i` of `n` evenly spaced samples that include
/// both ends (`n = 1` gives the centre, `u = 0`).
#[inline]
pub fn sample_coordinate(i: usize, n: usize) -> f64 {
    if n <= 1 {
        0.0
    } else {
        -1.0 + 2.0 * i as f64 / (n - 1) as f64
    }
}

/// The cell `[a, b] ⊂ [−1, 1]` of sample `i` of `n` (see [`sample_coordinate`]): the points
/// closer to it than to its neighbours.
#[inline]
pub fn sample_cell(i: usize, n: usize) -> (f64, f64) {
    if n <= 1 {
        return (-1.0, 1.0);
    }
    let u = sample_coordinate(i, n);
    let h = 1.0 / (n - 1) as f64;
    ((u - h).max(-1.0), (u + h).min(1.0))
}

/// Composite Simpson rule of `f` on `[a, b]` with `2k` sub-intervals.
pub(crate) fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, k: usize) -> f64 {
    let m = 2 * k.max(1);
    let h = (b - a) / m as f64;
    let mut s = f(a) + f(b);
    for j in 1..m {
        s += f(a + j as f64 * h) * if j % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

/// Gauss–Legendre rule with 6 points on `[−1, 1]`: `(node, weight)`.
const GAUSS6: [(f64, f64); 6] = [
    (-0.932_469_514_203_152, 0.171_324_492_379_170_4),
    (-0.661_209_386_466_264_5, 0.360_761_573_048_138_6),
    (-0.238_619_186_083_196_9, 0.467_913_934_572_691),
    (0.238_619_186_083_196_9, 0.467_913_934_572_691),
    (0.661_209_386_466_264_5, 0.360_761_573_048_138_6),
    (0.932_469_514_203_152, 0.171_324_492_379_170_4),
];
/// Gauss–Legendre rule with 3 points on `[−1, 1]` (for patches with very many cells).
const GAUSS3: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 0.555_555_555_555_555_6),
    (0.0, 0.888_888_888_888_889),
    (0.774_596_669_241_483_4, 0.555_555_555_555_555_6),
];

/// Cells above which [`hat_rule`] uses 3 Gauss points per cell instead of 6.
pub(crate) const MANY_CELLS: usize = 4096;

/// One quadrature point of a [`hat_rule`]: its coordinate, its weight, and the (up to two)
/// hat functions that do not vanish there, as `(node index, value)`.
pub(crate) type HatPoint = (f64, f64, [(usize, f64); 2]);

/// A quadrature of `[lo, hi]` for the *consistent loads* of piecewise-linear hat functions
/// on `nodes` (sorted, `nodes[0] = lo`, last = `hi`; one node ⇒ its hat is 1 everywhere):
/// `Σ_q q·L_k(x_q)·f(x_q) ≈ ∫ f L_k dx` for every node `k`. Each cell gets Gauss–Legendre
/// points (6, or 3 with `coarse`); with `sqrt_lo` / `sqrt_hi` the end cells are mapped by
/// `x = end ∓ ℓ s²`, which makes an integrand with a square-root zero at that end (Hertz's
/// `√(1 − ρ²)` at the patch's edge) smooth, so it is integrated to round-off too.
///
/// Since the hats sum to 1, the loads sum to the rule for `∫ f`: weights `w_k ∝ ∫ p L_k dA`
/// integrate the pressure exactly, and `Σ w_k g(x_k)` is `∫ p·ĝ dA` with `ĝ` the linear
/// interpolant of `g` (exact for `g` linear along the coordinate, e.g. `|r|` on a flat disc).
pub(crate) fn hat_rule(
    nodes: &[f64],
    lo: f64,
    hi: f64,
    sqrt_lo: bool,
    sqrt_hi: bool,
    coarse: bool,
) -> Vec<HatPoint> {
    let gauss: &[(f64, f64)] = if coarse { &GAUSS3 } else { &GAUSS6 };
    let mut out = Vec::with_capacity(gauss.len() * nodes.len().max(2));
    // Points of `[x0, x1]`, with the square-root map towards an end if asked.
    let mut cell =
        |x0: f64, x1: f64, s_lo: bool, s_hi: bool, hats: &dyn Fn(f64) -> [(usize, f64); 2]| {
            let len = x1 - x0;
            if len <= 0.0 {
                return;
            }
            for &(g, q) in gauss {
                let s = 0.5 * (1.0 + g);
                let (x, dx) = if s_hi && !s_lo {
                    (x1 - len * s * s, len * s * q)
                } else if s_lo && !s_hi {
                    (x0 + len * s * s, len * s * q)
                } else {
                    (x0 + len * s, 0.5 * len * q)
                };
                out.push((x, dx, hats(x)));
            }
        };
    if nodes.len() <= 1 {
        let one = |_: f64| [(0, 1.0), (0, 0.0)];
        let mid = 0.5 * (lo + hi);
        if sqrt_lo || sqrt_hi {
            cell(lo, mid, sqrt_lo, false, &one);
            cell(mid, hi, false, sqrt_hi, &one);
        } else {
            cell(lo, hi, false, false, &one);
        }
        return out;
    }
    let last = nodes.len() - 2;
    for k in 0..=last {
        let (x0, x1) = (
            if k == 0 { lo } else { nodes[k] },
            if k == last { hi } else { nodes[k + 1] },
        );
        let hats = |x: f64| {
            let l1 = ((x - x0) / (x1 - x0)).clamp(0.0, 1.0);
            [(k, 1.0 - l1), (k + 1, l1)]
        };
        cell(x0, x1, sqrt_lo && k == 0, sqrt_hi && k == last, &hats);
    }
    out
}

/// Scales `w` to sum 1. If every sample lies on the patch's edge (`all_on_edge`), a
/// profile that vanishes there leaves no pressure at all: an error naming `name`. Otherwise
/// an all-zero `w` can only come from overlap depths rounding to zero on a vanishingly small
/// patch, which falls back to the weights `fallback(i)` (the uniform ones).
pub(crate) fn normalise(
    w: &mut [f64],
    profile: PressureProfile,
    name: &'static str,
    all_on_edge: bool,
    fallback: impl Fn(usize) -> f64,
) -> Result<()> {
    let total: f64 = w.iter().sum();
    if !(total > 0.0 && total.is_finite()) {
        if all_on_edge {
            return Err(Error::invalid(
                name,
                format!(
                    "every sample is on the patch's edge, where the {} pressure is zero: use 1 \
                     or >= 3 samples",
                    profile.name()
                ),
            ));
        }
        w.iter_mut().enumerate().for_each(|(i, x)| *x = fallback(i));
        let t: f64 = w.iter().sum();
        if t > 0.0 && t.is_finite() {
            w.iter_mut().for_each(|x| *x /= t);
        } else {
            // A zero-size patch (e.g. the full depth δ = 2r, where the fingertip touches the
            // object at one point from inside): every cell has zero area, so uniform weights,
            // as for a zero-size planar arc.
            let u = 1.0 / w.len() as f64;
            w.iter_mut().for_each(|x| *x = u);
        }
        return Ok(());
    }
    w.iter_mut().for_each(|x| *x /= total);
    Ok(())
}

/// Weights of `n` arc samples (see [`sample_coordinate`]) under `profile`, appended to `out`:
/// `w_i ∝ p(u_i)`. `overlap(u)` is the local overlap depth at `u` (Winkler only);
/// `zero_size` patches get uniform weights.
pub(crate) fn arc_weights(
    n: usize,
    profile: PressureProfile,
    zero_size: bool,
    overlap: impl Fn(f64) -> f64,
    out: &mut Vec<f64>,
) -> Result<()> {
    let profile = if zero_size {
        PressureProfile::Uniform
    } else {
        profile
    };
    let start = out.len();
    out.extend((0..n).map(|i| {
        let u = sample_coordinate(i, n);
        profile.density(u * u, || overlap(u))
    }));
    normalise(&mut out[start..], profile, "n_points", n == 2, |_| 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_tile_the_patch() {
        for n in 1..10 {
            let total: f64 = (0..n).map(|i| sample_cell(i, n)).map(|(a, b)| b - a).sum();
            assert!((total - 2.0).abs() < 1e-14, "n = {n}");
            assert_eq!(sample_coordinate(0, n), if n == 1 { 0.0 } else { -1.0 });
        }
    }

    #[test]
    fn weights_sum_to_one_and_favour_the_centre() {
        for profile in [
            PressureProfile::Uniform,
            PressureProfile::Hertz,
            PressureProfile::Winkler,
        ] {
            let mut w = Vec::new();
            arc_weights(9, profile, false, |u| 1.0 - u * u, &mut w).unwrap();
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            if profile == PressureProfile::Uniform {
                assert!(w.iter().all(|&x| x == 1.0 / 9.0));
            } else {
                assert!(w[4] > w[1] && w[1] > w[0], "{profile:?}: {w:?}");
                assert_eq!(w[0], 0.0);
            }
        }
    }

    #[test]
    fn hertz_is_semi_elliptic() {
        let mut w = Vec::new();
        arc_weights(5, PressureProfile::Hertz, false, |_| 0.0, &mut w).unwrap();
        let raw = [0.0, 0.75f64.sqrt(), 1.0, 0.75f64.sqrt(), 0.0];
        let total: f64 = raw.iter().sum();
        for (a, b) in w.iter().zip(raw) {
            assert!((a - b / total).abs() < 1e-15);
        }
    }

    #[test]
    fn vanishing_overlaps_fall_back_to_uniform() {
        let mut w = Vec::new();
        arc_weights(1, PressureProfile::Winkler, false, |_| 0.0, &mut w).unwrap();
        assert_eq!(w, vec![1.0]);
        w.clear();
        arc_weights(4, PressureProfile::Winkler, false, |_| 0.0, &mut w).unwrap();
        assert_eq!(w, vec![0.25; 4]);
    }

    #[test]
    fn two_end_samples_without_pressure_are_an_error() {
        let mut w = Vec::new();
        assert!(arc_weights(2, PressureProfile::Hertz, false, |_| 0.0, &mut w).is_err());
        w.clear();
        arc_weights(2, PressureProfile::Hertz, true, |_| 0.0, &mut w).unwrap();
        assert_eq!(w, vec![0.5, 0.5]);
    }

    #[test]
    fn hat_rule_gives_consistent_loads() {
        // ∫_0^1 √(1 − x) L_k dx over nodes 0, ½, 1 (closed forms), with the square-root end.
        let rule = hat_rule(&[0.0, 0.5, 1.0], 0.0, 1.0, false, true, false);
        let mut w = [0.0; 3];
        for (x, q, hats) in rule {
            for (k, l) in hats {
                w[k] += q * l * (1.0 - x).sqrt();
            }
        }
        let total: f64 = w.iter().sum();
        assert!((total - 2.0 / 3.0).abs() < 1e-10, "{total}");
        // The last hat: ∫_½^1 √(1 − x)(2x − 1) dx = (2/15)·2^{-1/2}.
        let last = 2.0 / 15.0 * 0.5f64.sqrt();
        assert!((w[2] - last).abs() < 1e-10, "{} vs {last}", w[2]);
        // Exact for polynomials (3 Gauss points per cell).
        let rule = hat_rule(&[-1.0, 0.0, 1.0], -1.0, 1.0, false, false, true);
        let mut m = [0.0; 3];
        for (x, q, hats) in rule {
            for (k, l) in hats {
                m[k] += q * l * x * x;
            }
        }
        // ∫_{-1}^{0} x²(−x) dx = 1/4, ∫ x²(1 − |x|) = 2·(1/3 − 1/4) = 1/6.
        assert!((m[0] - 0.25).abs() < 1e-14 && (m[1] - 1.0 / 6.0).abs() < 1e-14);
        assert!((m[2] - 0.25).abs() < 1e-14);
        // One node: its hat is 1 over the whole domain, square-root ends on both sides.
        let one: f64 = hat_rule(&[0.0], -1.0, 1.0, true, true, false)
            .iter()
            .map(|(x, q, h)| q * h[0].1 * (1.0 - x * x).sqrt())
            .sum();
        assert!((one - std::f64::consts::FRAC_PI_2).abs() < 1e-7, "{one}");
    }

    #[test]
    fn simpson_is_exact_for_cubics() {
        let v = simpson(|x| x * x * x - 2.0 * x + 1.0, -1.0, 2.0, 1);
        assert!((v - 3.75).abs() < 1e-13);
    }
}
