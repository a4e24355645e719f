//! The friction limit surface of a patch: the boundary of the set of friction loads
//! `(f_x, f_y, τ_n)` its set of cones carries at normal force `N` (notation of [`super`]),
//! and the ellipsoid `(f_x² + f_y²)/F² + τ_n²/T² = 1` of the soft-finger literature (eq. 9 of
//! the thesis; Howe & Cutkosky, "Practical force-motion models for sliding manipulation",
//! IJRR 1996; Xydas & Kao, IJRR 1999) fitted to it.
//!
//! The set is the Minkowski sum of each sample's friction disc of radius `μ N w_i`, mapped to
//! `(f_x, f_y, τ_n)`; its support function is `h(d) = μN Σ w_i |P_i g_i(d)|` and the surface
//! point in direction `d` is the load of the friction forces `f_i ∥ P_i g_i(d)` at their
//! discs' rims (the gradient of `h`): every sample is exact, on the surface.
//!
//! Directions: `K` points of a Fibonacci lattice on the unit sphere of the *scaled* loads
//! `(f_x / μN, f_y / μN, τ_n / τ_max)`, so the samples spread over the whole surface.
//!
//! Fit: the axisymmetric ellipsoid that minimises the largest relative radial error
//! `|ρ_k − 1|`, `ρ_k = √((f_x² + f_y²)/F² + τ²/T²)` at sample `k` (the sample's distance from
//! the origin over the ellipsoid's along the same ray, minus 1). For a given aspect `F/T`
//! the best scale balances the largest and smallest `ρ_k`; the aspect is found by a
//! golden-section search on its logarithm.

use super::torsion::minimise;
use super::{Checkpoint, Discs, PatchFrame, check_load, check_scale};
use crate::error::{Error, Result};
use crate::patch::SpatialPatch;

/// Fewest directions of a limit surface.
pub const MIN_DIRECTIONS: usize = 4;
/// Most directions of a limit surface.
pub const MAX_DIRECTIONS: usize = 1 << 20;

/// Checks a limit surface's (or curve's) `n_directions` ∈ [[`MIN_DIRECTIONS`],
/// [`MAX_DIRECTIONS`]].
pub(crate) fn check_directions(n_directions: usize) -> Result<()> {
    if !(MIN_DIRECTIONS..=MAX_DIRECTIONS).contains(&n_directions) {
        return Err(Error::invalid(
            "n_directions",
            format!("must be in [{MIN_DIRECTIONS}, {MAX_DIRECTIONS}], got {n_directions}"),
        ));
    }
    Ok(())
}

/// A patch's limit surface (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct LimitSurface {
    /// Loads `[f_x, f_y, τ_n]` on the surface (N, N, N × length), in the patch frame.
    pub samples: Vec<[f64; 3]>,
    /// The fitted ellipsoid's force semi-axis `F` (N).
    pub force_max: f64,
    /// The fitted ellipsoid's torque semi-axis `T` (N × length).
    pub torque_max: f64,
    /// The largest relative radial error of the fit over the samples.
    pub fit_error: f64,
    /// The exact `τ_max` at zero tangential force (see [`super::torsion`]).
    pub tau_max: f64,
    /// The patch's frame (the axes of `f_x`, `f_y` and `τ_n`).
    pub frame: PatchFrame,
}

/// Unit vector `k` of a `K`-point Fibonacci lattice on the sphere; the third component runs
/// from near +1 to near −1.
pub fn fibonacci_direction(k: usize, count: usize) -> [f64; 3] {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let z = 1.0 - (2 * k + 1) as f64 / count as f64;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let (s, c) = (golden * k as f64).sin_cos();
    [r * c, r * s, z]
}

/// The limit surface of `patch` at friction `mu` and normal force `normal_force`, sampled in
/// `n_directions` directions, with its fitted ellipsoid.
///
/// # Errors
/// As [`super::max_torsion`], and `n_directions` outside `[4, 2²⁰]`.
pub fn limit_surface(
    patch: &SpatialPatch,
    mu: f64,
    normal_force: f64,
    n_directions: usize,
) -> Result<LimitSurface> {
    limit_surface_with(
        patch,
        mu,
        normal_force,
        n_directions,
        &mut Checkpoint::none(),
    )
}

/// [`limit_surface`], calling `checkpoint` as it goes (to stop it, e.g. on Ctrl-C).
///
/// # Errors
/// As [`super::max_torsion_with`], and `n_directions` outside `[4, 2²⁰]`.
pub fn limit_surface_with(
    patch: &SpatialPatch,
    mu: f64,
    normal_force: f64,
    n_directions: usize,
    checkpoint: &mut Checkpoint<'_>,
) -> Result<LimitSurface> {
    check_load(mu, normal_force)?;
    check_directions(n_directions)?;
    let discs = Discs::new(patch)?;
    check_scale(discs.scale, mu, normal_force)?;
    let k = mu * normal_force;
    let (torsion, _) = minimise(&discs, checkpoint)?;
    // Scaled directions: force per μN, torque per τ_max (or per μN·ℓ on a one-point patch,
    // which carries no torque).
    // (A torsion below 1e-12 of the patch's size is the minimiser's round-off: no torque.)
    let t_scale = if torsion > 1e-12 * discs.scale {
        torsion
    } else {
        discs.scale.max(1.0)
    };
    let n = discs.weights.len();
    let mut samples: Vec<[f64; 3]> = Vec::with_capacity(n_directions);
    for i in 0..n_directions {
        checkpoint.tick(n)?;
        let u = fibonacci_direction(i, n_directions);
        let (_, load) = discs.support([u[0], u[1], u[2] / t_scale]);
        samples.push([k * load[0], k * load[1], k * load[2]]);
    }
    let (force_max, torque_max, fit_error) = fit_ellipsoid(&samples, k, k * torsion);
    Ok(LimitSurface {
        samples,
        force_max,
        torque_max,
        fit_error,
        tau_max: k * torsion,
        frame: discs.frame,
    })
}

/// The minimax axisymmetric ellipsoid `(F, T, error)` through `samples`, from the guesses
/// `F ≈ f0`, `T ≈ t0` (see the module docs). A degenerate surface (`μ = 0`, or no torque on
/// a one-point patch) gives zero axes and the error of the non-degenerate part.
///
/// Fitted in units of the guesses (`f / f0`, `τ / t0`), where every value is of order 1,
/// and scaled back: no square overflows whatever the loads' units. Bounded: 80
/// golden-section steps.
pub(crate) fn fit_ellipsoid(samples: &[[f64; 3]], f0: f64, t0: f64) -> (f64, f64, f64) {
    if f0.is_nan() || f0 <= 0.0 {
        return (0.0, 0.0, 0.0);
    }
    let unit: Vec<[f64; 3]> = samples
        .iter()
        .map(|s| [s[0] / f0, s[1] / f0, if t0 > 0.0 { s[2] / t0 } else { 0.0 }])
        .collect();
    // A torque guess so small that the samples' torques overflow in its units is no torque.
    let t0 = if unit.iter().all(|u| u[2].abs() <= 1e150) {
        t0
    } else {
        0.0
    };
    let (f, t, e) = fit_unit(&unit, t0 > 0.0);
    (f * f0, if t0 > 0.0 { t * t0 } else { 0.0 }, e)
}

/// [`fit_ellipsoid`] of samples in units of the guesses (guesses `F = T = 1`).
fn fit_unit(samples: &[[f64; 3]], with_torque: bool) -> (f64, f64, f64) {
    if !with_torque {
        // No torque: a disc of force. Fit its radius alone.
        let r: Vec<f64> = samples.iter().map(|s| s[0].hypot(s[1])).collect();
        let (lo, hi) = min_max(&r);
        let f = 0.5 * (lo + hi);
        return (f, 0.0, if f > 0.0 { (hi - lo) / (hi + lo) } else { 0.0 });
    }
    // For aspect κ = F/T: ρ_k ∝ g_k = √(f² + κ²τ²); best scale F = (max g + min g)/2.
    let spread = |log_kappa: f64| -> (f64, f64, f64) {
        let kappa = log_kappa.exp();
        let g: Vec<f64> = samples
            .iter()
            .map(|s| (s[0] * s[0] + s[1] * s[1] + kappa * kappa * s[2] * s[2]).sqrt())
            .collect();
        let (lo, hi) = min_max(&g);
        let f = 0.5 * (lo + hi);
        (f, f / kappa, (hi - lo) / (hi + lo))
    };
    let (mut a, mut b) = (-1.0, 1.0);
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - phi * (b - a), a + phi * (b - a));
    let (mut e1, mut e2) = (spread(x1).2, spread(x2).2);
    for _ in 0..80 {
        if e1 <= e2 {
            b = x2;
            x2 = x1;
            e2 = e1;
            x1 = b - phi * (b - a);
            e1 = spread(x1).2;
        } else {
            a = x1;
            x1 = x2;
            e1 = e2;
            x2 = a + phi * (b - a);
            e2 = spread(x2).2;
        }
    }
    spread(0.5 * (a + b))
}

fn min_max(v: &[f64]) -> (f64, f64) {
    v.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &x| {
        (lo.min(x), hi.max(x))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact_model::max_torsion;
    use crate::patch::{PressureProfile, cylinder_patch_from_depth, sphere_patch_from_depth};

    #[test]
    fn samples_lie_on_the_surface_and_bound_it() {
        let p = cylinder_patch_from_depth(3.0, 5.0, 1.0, 0.4, 0.3, 9, 5, PressureProfile::Winkler)
            .unwrap();
        let ls = limit_surface(&p, 0.5, 2.0, 64).unwrap();
        let d = Discs::new(&p).unwrap();
        // Each sample attains the support function in its own direction, so no sample lies
        // beyond another's supporting plane.
        for i in 0..64 {
            let u = fibonacci_direction(i, 64);
            let dir = [u[0], u[1], u[2] / (ls.tau_max / 1.0)];
            let (h, _) = d.support(dir);
            for s in &ls.samples {
                let dot = s[0] * dir[0] + s[1] * dir[1] + s[2] * dir[2];
                assert!(dot <= h * 1.0 * (1.0 + 1e-12) + 1e-15);
            }
            let si = ls.samples[i];
            let own = si[0] * dir[0] + si[1] * dir[1] + si[2] * dir[2];
            assert!((own - h).abs() <= 1e-12 * h.abs().max(1.0));
        }
        let t = max_torsion(&p, 0.5, 2.0).unwrap();
        assert!((ls.tau_max - t.tau_max).abs() < 1e-14 * t.tau_max);
        // The ellipsoid's axes are near μN and τ_max, and it fits to a few per cent.
        assert!((ls.force_max / 1.0 - 1.0).abs() < 0.1, "{}", ls.force_max);
        assert!((ls.torque_max / t.tau_max - 1.0).abs() < 0.1);
        assert!(ls.fit_error > 0.0 && ls.fit_error < 0.1, "{}", ls.fit_error);
    }

    #[test]
    fn pure_force_reaches_coulomb_on_a_flat_patch() {
        let p = sphere_patch_from_depth(1e4, 1.0, 0.0, 0.2, 4, 8, PressureProfile::Hertz).unwrap();
        let d = Discs::new(&p).unwrap();
        let (h, load) = d.support([1.0, 0.0, 0.0]);
        assert!((h - 1.0).abs() < 1e-6 && (load[0] - 1.0).abs() < 1e-6);
    }

    #[test]
    fn bad_direction_counts_are_errors() {
        let p =
            sphere_patch_from_depth(3.0, 1.0, 0.0, 0.2, 2, 4, PressureProfile::Uniform).unwrap();
        assert!(limit_surface(&p, 0.5, 1.0, 3).is_err());
        assert!(limit_surface(&p, 0.5, 1.0, MAX_DIRECTIONS + 1).is_err());
        let zero = limit_surface(&p, 0.0, 1.0, 8).unwrap();
        assert_eq!((zero.force_max, zero.torque_max), (0.0, 0.0));
    }
}
