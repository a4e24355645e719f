//! The planar analogue of [`mod@super::limit_surface`]: the friction loads `(f_t, τ_z)` a planar
//! patch (the thesis's 2-D model, [`PlanarPatch`]) carries at normal force `N`.
//!
//! Sample `i` at `x_i` with inward unit normal `n_i` carries `p_i = N w_i` and a friction
//! force `s_i t_i` along its tangent `t_i = (−n_{i,y}, n_{i,x})`, `|s_i| ≤ μ p_i`. In the frame
//! of the centre of pressure `c = Σ w_i x_i` and the mean normal `n̄` (tangent `ē`), the loads
//! are `f_t = Σ s_i a_i` and `τ_z = Σ s_i m_i` with `a_i = ē · t_i` and `m_i = (x_i − c) × t_i`
//! (the moment about the out-of-plane axis through `c`): a zonotope, a convex polygon with
//! support function `h(d) = μN Σ w_i |d_f a_i + d_τ m_i|`. On a flat patch `m_i = 0`: straight
//! friction carries no in-plane moment, the curve is the segment `|f_t| ≤ μN`; the moment of a
//! curved arc comes from its curvature (`τ_max = O(μN R β²)` on a disk, whose arc slides about
//! the disk's centre: `f_t` and `τ_z` are coupled, and the axis-aligned ellipse of the 3-D
//! literature fits this slanted sliver badly — `fit_error` says how badly).
//!
//! The largest `τ_z` at `f_t = 0` is `min_λ μN Σ w_i |m_i − λ a_i|`, a weighted median: exact.
//! The friction components along `n̄` are left free, as in 3-D.

use nalgebra::Vector2;

use super::limit_surface::{check_directions, fit_ellipsoid};
use super::{
    Checkpoint, check_load, check_patch_lengths, check_patch_points, check_scale, check_weights,
    pressure_centre,
};
use crate::error::{Error, Result};
use crate::patch::PlanarPatch;

/// A planar patch's friction limit curve (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct LimitCurve {
    /// Loads `[f_t, τ_z]` on the curve (N, N × length).
    pub samples: Vec<[f64; 2]>,
    /// The fitted ellipse's force semi-axis (N).
    pub force_max: f64,
    /// The fitted ellipse's moment semi-axis (N × length).
    pub torque_max: f64,
    /// The largest relative radial error of the fit.
    pub fit_error: f64,
    /// The exact largest `τ_z` at `f_t = 0`.
    pub tau_max: f64,
    /// Centre of pressure `c`.
    pub centre: Vector2<f64>,
    /// Mean inward normal `n̄`.
    pub normal: Vector2<f64>,
}

/// The limit curve of a planar patch at friction `mu`, normal force `normal_force`, sampled in
/// `n_directions` directions evenly spaced on the circle of scaled loads
/// `(f_t/μN, τ_z/τ_max)`, with its minimax ellipse.
///
/// # Errors
/// An empty or malformed patch (non-finite values, negative weights, non-unit or cancelling
/// normals), `μ < 0`, `N ≤ 0`, NaN, `n_directions` outside `[4, 2²⁰]`.
pub fn limit_curve(
    patch: &PlanarPatch,
    mu: f64,
    normal_force: f64,
    n_directions: usize,
) -> Result<LimitCurve> {
    limit_curve_with(
        patch,
        mu,
        normal_force,
        n_directions,
        &mut Checkpoint::none(),
    )
}

/// [`limit_curve`], calling `checkpoint` as it goes (to stop it, e.g. on Ctrl-C).
///
/// # Errors
/// As [`limit_curve`], points beyond `±`[`crate::error::MAX_COORDINATE`], a patch spanning
/// less than [`crate::error::MIN_LENGTH`] (but more than one point), `μN × size`
/// overflowing, and the checkpoint's error.
pub fn limit_curve_with(
    patch: &PlanarPatch,
    mu: f64,
    normal_force: f64,
    n_directions: usize,
    checkpoint: &mut Checkpoint<'_>,
) -> Result<LimitCurve> {
    check_load(mu, normal_force)?;
    check_directions(n_directions)?;
    let n = patch.points.len();
    check_patch_lengths(n, patch.normals.len(), patch.weights.len())?;
    let finite = |v: &Vector2<f64>| v.x.is_finite() && v.y.is_finite();
    if !(patch.points.iter().all(finite) && patch.normals.iter().all(finite)) {
        return Err(Error::invalid("patch", "points and normals must be finite"));
    }
    check_patch_points(patch.points.iter().map(|p| p.as_slice()))?;
    check_weights(&patch.weights)?;
    if patch.normals.iter().any(|v| (v.norm() - 1.0).abs() > 1e-6) {
        return Err(Error::invalid("patch", "normals must be unit vectors"));
    }
    let (w, centre, mean) = pressure_centre(&patch.points, &patch.normals, &patch.weights)?;
    if mean.norm() < 1e-9 {
        return Err(Error::invalid("patch", "its normals cancel"));
    }
    let nbar = mean.normalize();
    let scale = patch
        .points
        .iter()
        .map(|x| (x - centre).norm())
        .fold(0.0, f64::max);
    check_scale(scale, mu, normal_force)?;
    let ebar = Vector2::new(-nbar.y, nbar.x);
    let (a, m): (Vec<f64>, Vec<f64>) = patch
        .points
        .iter()
        .zip(&patch.normals)
        .map(|(x, nn)| {
            let t = Vector2::new(-nn.y, nn.x);
            let r = x - centre;
            (ebar.dot(&t), r.x * t.y - r.y * t.x)
        })
        .unzip();
    let k = mu * normal_force;
    checkpoint.tick(n)?;
    let torsion = weighted_median_min(&w, &a, &m);
    if !torsion.is_finite() {
        return Err(Error::invalid(
            "patch",
            "its normals are too close to perpendicular to their mean (no finite torsion)",
        ));
    }
    let support = |df: f64, dt: f64| -> [f64; 2] {
        let (mut f, mut t) = (0.0, 0.0);
        for i in 0..n {
            let g = df * a[i] + dt * m[i];
            let s = if g > 0.0 {
                w[i]
            } else if g < 0.0 {
                -w[i]
            } else {
                0.0
            };
            f += s * a[i];
            t += s * m[i];
        }
        [k * f, k * t]
    };
    let t_scale = if torsion > 0.0 { torsion } else { 1.0 };
    let mut samples: Vec<[f64; 2]> = Vec::with_capacity(n_directions);
    for j in 0..n_directions {
        checkpoint.tick(n)?;
        let phi = 2.0 * std::f64::consts::PI * (j as f64 + 0.5) / n_directions as f64;
        samples.push(support(phi.cos(), phi.sin() / t_scale));
    }
    let as3: Vec<[f64; 3]> = samples.iter().map(|s| [s[0], 0.0, s[1]]).collect();
    let (force_max, torque_max, fit_error) = fit_ellipsoid(&as3, k, k * torsion);
    Ok(LimitCurve {
        samples,
        force_max,
        torque_max,
        fit_error,
        tau_max: k * torsion,
        centre,
        normal: nbar,
    })
}

/// `min_λ Σ w_i |m_i − λ a_i|` (a weighted median of the breakpoints `m_i / a_i`).
fn weighted_median_min(w: &[f64], a: &[f64], m: &[f64]) -> f64 {
    let mut pts: Vec<(f64, f64)> = (0..w.len())
        .filter(|&i| a[i] != 0.0 && w[i] > 0.0)
        .map(|i| (m[i] / a[i], w[i] * a[i].abs()))
        .collect();
    pts.sort_by(|x, y| x.0.total_cmp(&y.0));
    let half = 0.5 * pts.iter().map(|p| p.1).sum::<f64>();
    let mut acc = 0.0;
    let lambda = pts
        .iter()
        .find(|p| {
            acc += p.1;
            acc >= half
        })
        .map_or(0.0, |p| p.0);
    (0..w.len())
        .map(|i| w[i] * (m[i] - lambda * a[i]).abs())
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patch::{PressureProfile, disk_patch_from_depth};

    #[test]
    fn arc_on_a_disk_has_a_moment_from_its_curvature() {
        let p = disk_patch_from_depth(3.0, 1.0, 0.3, 0.2, 33, PressureProfile::Hertz).unwrap();
        let c = limit_curve(&p, 0.5, 2.0, 64).unwrap();
        // Friction along an arc resists a twist about c only through the arc's deviation from
        // a rotation about the disk's centre: τ_max = O(μN R β²), and f_t and τ_z are coupled
        // (the curve is a slanted sliver, which no axis-aligned ellipse fits).
        let beta = p.arc_length / 6.0;
        assert!(
            c.tau_max > 0.0 && c.tau_max < 0.5 * 2.0 * 3.0 * beta * beta,
            "{}",
            c.tau_max
        );
        assert!(c.fit_error.is_finite());
        for s in &c.samples {
            assert!(s[0].abs() <= 0.5 * 2.0 * (1.0 + 1e-12));
        }
    }

    #[test]
    fn weighted_median_is_the_minimum() {
        let w = [0.2, 0.5, 0.3];
        let a = [1.0, -0.5, 0.8];
        let m = [0.3, 0.1, -0.4];
        let v = weighted_median_min(&w, &a, &m);
        let brute = (0..=200_000)
            .map(|j| {
                let lam = -3.0 + 6.0 * j as f64 / 200_000.0;
                (0..3)
                    .map(|i| w[i] * (m[i] - lam * a[i]).abs())
                    .sum::<f64>()
            })
            .fold(f64::INFINITY, f64::min);
        assert!(v <= brute + 1e-12 && brute - v < 1e-5, "{v} vs {brute}");
    }

    #[test]
    fn bad_inputs_are_errors() {
        let p = disk_patch_from_depth(3.0, 1.0, 0.3, 0.2, 5, PressureProfile::Uniform).unwrap();
        assert!(limit_curve(&p, -1.0, 1.0, 8).is_err());
        assert!(limit_curve(&p, 0.5, 0.0, 8).is_err());
        assert!(limit_curve(&p, 0.5, 1.0, 2).is_err());
        let mut q = p.clone();
        q.points.clear();
        assert!(limit_curve(&q, 0.5, 1.0, 8).is_err());
    }
}
