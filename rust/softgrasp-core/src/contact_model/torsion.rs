//! The largest torque about the patch normal that a patch's set of cones resists with no net
//! tangential force, and the torsional coefficient `γ = τ_max / N` of the thesis's Table 1
//! soft-finger model (eq. 6, `|τ| ≤ γ f_n`).
//!
//! With the notation of [`super`], the friction forces `f_i ⊥ n_i`, `|f_i| ≤ μ N w_i`, that
//! cancel tangentially (`Σ e_k · f_i = 0`, k = 1, 2) carry at most
//!
//! ```text
//! τ_max = max Σ t_i · f_i = min_λ∈ℝ² μN Σ w_i |P_i (t_i − λ_1 e_1 − λ_2 e_2)|
//! ```
//!
//! (Lagrangian duality of a convex program; `t_i = n̄ × (x_i − c)`). The minimiser `λ*` moves
//! the slip's centre of rotation to `c + n̄ × λ*`; on a patch symmetric about its normal
//! `λ* = 0` and `τ_max = μN Σ w_i |P_i t_i|`, the familiar `μ Σ p_i r_i` on a flat patch. On a
//! curved patch `|P_i t_i|` is the lever's length in the local tangent plane: a point whose
//! normal tilts towards the lever's direction has a shorter effective lever.
//!
//! Textbook values on a flat circular patch of radius `a` (Johnson, *Contact Mechanics*, §5.8):
//! uniform pressure `(2/3) μNa`, Hertz `(3π/16) μNa`, paraboloidal (Winkler on a sphere)
//! `(8/15) μNa`.
//!
//! The minimisation is convex in two variables: Newton's method on the smoothed
//! `Σ w_i √(|P_i(t_i − λ)|² + ε²)` with ε shrunk from `10⁻² ℓ` to `10⁻¹² ℓ` (ℓ the patch's
//! size), with a backtracking line search; the returned value is the unsmoothed sum at the
//! final `λ` (an upper bound within `10⁻¹² μNℓ` of the minimum). Every loop is bounded (six
//! stages of at most 100 Newton steps of at most 40 line-search halvings), and the work is in
//! units of `ℓ`, so any patch within the crate's coordinate bounds converges the same way.

use nalgebra::{Matrix2, Vector2, Vector3};

use super::{Checkpoint, Discs, PatchFrame, check_load, check_scale};
use crate::error::Result;
use crate::patch::SpatialPatch;

/// The torsion a patch resists (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torsion {
    /// `τ_max` (N × length unit).
    pub tau_max: f64,
    /// The torsional coefficient `γ = τ_max / N` (a length; MuJoCo's torsional friction).
    pub gamma: f64,
    /// Where the patch slips about when twisted to `τ_max`: `c + n̄ × λ*`.
    pub centre_of_rotation: Vector3<f64>,
    /// The patch's frame (centre of pressure, mean normal, tangents).
    pub frame: PatchFrame,
}

/// The largest torque about the patch's mean normal that its set of cones resists at normal
/// force `normal_force` with zero net tangential force.
///
/// # Arguments
/// * `patch` – a spatial patch (points, inward unit normals, weights ≥ 0).
/// * `mu` ≥ 0 – Coulomb friction coefficient; `normal_force` `N` > 0 (newtons).
///
/// # Errors
/// [`crate::Error::InvalidInput`] for an empty or malformed patch, `μ < 0`, `N ≤ 0`, or NaN.
///
/// # Example
/// ```
/// use softgrasp_core::contact_model::max_torsion;
/// use softgrasp_core::patch::{PressureProfile, sphere_patch_from_depth};
/// let p = sphere_patch_from_depth(3.0, 1.0, 0.0, 0.2, 4, 8, PressureProfile::Hertz).unwrap();
/// let t = max_torsion(&p, 0.5, 2.0).unwrap();
/// assert!((t.gamma - t.tau_max / 2.0).abs() < 1e-15 && t.tau_max > 0.0);
/// ```
pub fn max_torsion(patch: &SpatialPatch, mu: f64, normal_force: f64) -> Result<Torsion> {
    max_torsion_with(patch, mu, normal_force, &mut Checkpoint::none())
}

/// [`max_torsion`], calling `checkpoint` as it goes (to stop it, e.g. on Ctrl-C).
///
/// # Errors
/// As [`max_torsion`], a patch spanning less than [`crate::error::MIN_LENGTH`] (but more
/// than one point), `μN × size` overflowing, and the checkpoint's error.
pub fn max_torsion_with(
    patch: &SpatialPatch,
    mu: f64,
    normal_force: f64,
    checkpoint: &mut Checkpoint<'_>,
) -> Result<Torsion> {
    check_load(mu, normal_force)?;
    let discs = Discs::new(patch)?;
    check_scale(discs.scale, mu, normal_force)?;
    let (value, lambda) = minimise(&discs, checkpoint)?;
    let f = discs.frame;
    let shift = f.e1 * lambda.x + f.e2 * lambda.y;
    let tau_max = mu * normal_force * value;
    Ok(Torsion {
        tau_max,
        gamma: mu * value,
        centre_of_rotation: f.centre + f.normal.cross(&shift),
        frame: f,
    })
}

/// The smoothing lengths `ε` of the successive Newton solves, per unit patch size `ℓ`.
const EPS_STAGES: [f64; 6] = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12];
/// Most Newton steps per smoothing stage.
const MAX_NEWTON_STEPS: usize = 100;
/// Most halvings of a Newton step in its line search (`2⁻⁴⁰ ≈ 10⁻¹²`).
const MAX_HALVINGS: usize = 40;

/// `(min φ, λ*)` of `φ(λ) = Σ w_i |P_i(t_i − λ_1 e_1 − λ_2 e_2)|` (per unit `μN`).
///
/// Solved in units of the patch's size `ℓ` (levers `t_i / ℓ`, so every intermediate is of
/// order 1 whatever the length unit) and scaled back. Bounded: at most
/// `6 × 100 × (1 + 40)` evaluations of `φ` (stages × Newton steps × line-search trials).
pub(crate) fn minimise(d: &Discs, checkpoint: &mut Checkpoint<'_>) -> Result<(f64, Vector2<f64>)> {
    let scale = d.scale;
    if scale == 0.0 {
        return Ok((0.0, Vector2::zeros()));
    }
    let (e1, e2) = (d.frame.e1, d.frame.e2);
    let levers: Vec<Vector3<f64>> = d.levers.iter().map(|t| t / scale).collect();
    let n = levers.len();
    // Value, gradient and Hessian of the smoothed φ (unit size) at λ.
    let eval = |lam: &Vector2<f64>, eps: f64, with_derivatives: bool| {
        let shift = e1 * lam.x + e2 * lam.y;
        let (mut f, mut g, mut h) = (0.0, Vector2::zeros(), Matrix2::zeros());
        for ((w, n), t) in d.weights.iter().zip(&d.normals).zip(&levers) {
            let v = t - shift;
            let pv = v - n * n.dot(&v);
            let s = (pv.norm_squared() + eps * eps).sqrt();
            f += w * s;
            if with_derivatives && s > 0.0 {
                // ∂(P v)/∂λ = −P B, B = [e1 e2].
                let m1 = e1 - n * n.dot(&e1);
                let m2 = e2 - n * n.dot(&e2);
                let mv = Vector2::new(m1.dot(&pv), m2.dot(&pv));
                let mm = Matrix2::new(m1.dot(&m1), m1.dot(&m2), m2.dot(&m1), m2.dot(&m2));
                g -= mv * (w / s);
                h += (mm / s - mv * mv.transpose() / (s * s * s)) * *w;
            }
        }
        (f, g, h)
    };
    let mut lam = Vector2::zeros();
    for eps in EPS_STAGES {
        for _ in 0..MAX_NEWTON_STEPS {
            checkpoint.tick(n)?;
            let (f0, g, h) = eval(&lam, eps, true);
            let reg = 1e-12 * (h.trace().abs() + 1.0);
            let h = h + Matrix2::identity() * reg;
            let step = match h.cholesky() {
                Some(c) => -c.solve(&g),
                None => -g,
            };
            let slope = g.dot(&step);
            if slope.is_nan() || slope >= 0.0 {
                break; // NaN or not a descent direction: converged
            }
            let mut t = 1.0;
            let mut moved = false;
            for _ in 0..MAX_HALVINGS {
                let cand = lam + step * t;
                if eval(&cand, eps, false).0 <= f0 + 1e-4 * t * slope {
                    lam = cand;
                    moved = true;
                    break;
                }
                t *= 0.5;
            }
            checkpoint.tick(n * MAX_HALVINGS)?;
            if !moved || (step * t).norm() < 1e-15 {
                break;
            }
        }
    }
    Ok((eval(&lam, 0.0, false).0 * scale, lam * scale))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patch::PressureProfile;
    use crate::patch::sphere_patch_from_depth;

    /// A flat disc patch: a cap on a sphere so large (R = 10³ r) that its curvature is
    /// negligible; returns the patch and its radius `a`.
    fn flat_disc(profile: PressureProfile, rings: usize, sectors: usize) -> (SpatialPatch, f64) {
        flat_disc_at(profile, rings, sectors, 0.19)
    }

    fn flat_disc_at(
        profile: PressureProfile,
        rings: usize,
        sectors: usize,
        delta: f64,
    ) -> (SpatialPatch, f64) {
        let (rr, r) = (1e3, 1.0);
        let p = sphere_patch_from_depth(rr, r, 0.3, delta, rings, sectors, profile).unwrap();
        let d: f64 = rr + r - delta;
        let cos_a = (rr * rr + d * d - r * r) / (2.0 * rr * d);
        (p, rr * (1.0 - cos_a * cos_a).sqrt())
    }

    /// `τ_max/(μNa)` of a ball of radius 1 pressed `δ` into a flat face, Winkler: the overlap
    /// `w(ρ) = 1 − √((1 − δ)² + ρ²)`, a paraboloid only as δ → 0 (then 8/15).
    fn winkler_ball_on_flat(delta: f64) -> f64 {
        let a = (delta * (2.0 - delta)).sqrt();
        let w = |rho: f64| 1.0 - ((1.0 - delta) * (1.0 - delta) + rho * rho).sqrt();
        let m1 = crate::patch::pressure::simpson(|x| w(x) * x * x, 0.0, a, 20_000);
        let m0 = crate::patch::pressure::simpson(|x| w(x) * x, 0.0, a, 20_000);
        m1 / m0 / a
    }

    #[test]
    fn flat_disc_matches_the_textbook_constants() {
        use std::f64::consts::PI;
        for (profile, k) in [
            (PressureProfile::Uniform, 2.0 / 3.0),
            (PressureProfile::Hertz, 3.0 * PI / 16.0),
            (PressureProfile::Winkler, winkler_ball_on_flat(0.19)),
        ] {
            for rings in [1, 2, 4, 16] {
                let (p, a) = flat_disc(profile, rings, 16);
                let t = max_torsion(&p, 0.4, 3.0).unwrap();
                let exact = k * 0.4 * 3.0 * a;
                // The consistent loads integrate the pressure to round-off and the lever is
                // linear along a ring's radius: exact up to the cap's curvature, a/R ≈ 6e-4.
                let rel = t.tau_max / exact - 1.0;
                assert!(rel.abs() < 1e-4, "{profile:?} {rings}: {rel}");
            }
        }
        // Winkler's ball profile tends to the paraboloid's 8/15 as δ → 0.
        let k = winkler_ball_on_flat(1e-4);
        assert!((k / (8.0 / 15.0) - 1.0).abs() < 1e-4, "{k}");
        let (p, a) = flat_disc_at(PressureProfile::Winkler, 4, 16, 0.01);
        let rel = max_torsion(&p, 1.0, 1.0).unwrap().tau_max / a / (8.0 / 15.0) - 1.0;
        assert!(rel.abs() < 1e-3, "{rel}");
    }

    #[test]
    fn lopsided_patches_slip_about_a_shifted_centre() {
        // One sector: every ring point on one side; the centre of rotation leaves c.
        let (p, _) = flat_disc(PressureProfile::Uniform, 4, 1);
        let t = max_torsion(&p, 1.0, 1.0).unwrap();
        let naive: f64 = {
            let d = Discs::new(&p).unwrap();
            d.weights
                .iter()
                .zip(&d.levers)
                .map(|(w, l)| w * l.norm())
                .sum()
        };
        assert!(t.tau_max < naive * (1.0 - 1e-3), "{} vs {naive}", t.tau_max);
        assert!((t.centre_of_rotation - t.frame.centre).norm() > 1e-3);
    }

    #[test]
    fn one_point_has_no_torsion() {
        let p =
            sphere_patch_from_depth(3.0, 1.0, 0.0, 0.2, 0, 1, PressureProfile::Uniform).unwrap();
        assert_eq!(max_torsion(&p, 0.5, 1.0).unwrap().tau_max, 0.0);
    }

    fn scaled(p: &SpatialPatch, s: f64) -> SpatialPatch {
        let mut q = p.clone();
        q.points.iter_mut().for_each(|x| *x *= s);
        q
    }

    #[test]
    fn huge_or_tiny_patches_are_errors_or_scale_exactly() {
        let (p, _) = flat_disc(PressureProfile::Hertz, 2, 6);
        let base = max_torsion(&p, 0.5, 2.0).unwrap().tau_max;
        // Patches beyond ~1e155 used to loop forever (an infinite scale in the ε loop).
        for s in [1e51, 1e156, 1e300] {
            let e = max_torsion(&scaled(&p, s), 0.5, 2.0)
                .unwrap_err()
                .to_string();
            assert!(e.contains("MAX_COORDINATE"), "{e}");
        }
        let e = max_torsion(&scaled(&p, 1e-60), 0.5, 2.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("MIN_LENGTH"), "{e}");
        // Solved in units of the patch's size: the same answer in every unit.
        for s in [1e-45, 1e-10, 1e10, 1e45] {
            let t = max_torsion(&scaled(&p, s), 0.5, 2.0).unwrap().tau_max;
            assert!((t / (base * s) - 1.0).abs() < 1e-9, "{s}: {t}");
        }
        let e = max_torsion(&scaled(&p, 1e45), 1e8, 1e300)
            .unwrap_err()
            .to_string();
        assert!(e.contains("overflows"), "{e}");
    }

    #[test]
    fn a_checkpoint_can_stop_the_solver() {
        // A patch of 2²⁰ points: the checkpoint is called within the first Newton step.
        let (p, _) = flat_disc(PressureProfile::Uniform, 4, 8);
        let mut q = p.clone();
        for _ in 0..15 {
            q.points.extend_from_within(..);
            q.normals.extend_from_within(..);
            q.weights.extend_from_within(..);
        }
        let mut calls = 0;
        let mut stop = || {
            calls += 1;
            Err(crate::Error::Cancelled)
        };
        let r = max_torsion_with(&q, 0.5, 1.0, &mut Checkpoint::new(&mut stop));
        assert_eq!(r.unwrap_err(), crate::Error::Cancelled);
        assert_eq!(calls, 1);
        let mut count = 0;
        let mut go = || {
            count += 1;
            Ok(())
        };
        let t = max_torsion_with(&q, 0.5, 1.0, &mut Checkpoint::new(&mut go)).unwrap();
        let t0 = max_torsion(&p, 0.5, 1.0).unwrap();
        assert!((t.tau_max / t0.tau_max - 1.0).abs() < 1e-9 && count > 0);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let (p, _) = flat_disc(PressureProfile::Uniform, 2, 4);
        assert!(max_torsion(&p, -0.1, 1.0).is_err());
        assert!(max_torsion(&p, f64::NAN, 1.0).is_err());
        assert!(max_torsion(&p, 0.5, 0.0).is_err());
        let mut q = p.clone();
        q.points.clear();
        q.normals.clear();
        q.weights.clear();
        assert!(max_torsion(&q, 0.5, 1.0).is_err());
        let mut q = p.clone();
        q.weights[0] = f64::NAN;
        assert!(max_torsion(&q, 0.5, 1.0).is_err());
    }
}
