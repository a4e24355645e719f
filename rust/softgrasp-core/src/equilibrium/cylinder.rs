//! The thesis's symmetric two-finger grasp of a cylinder (section 7.1, appendix 3): least
//! squeeze force, slip angle and contact forces under each contact model.
//!
//! See the [module conventions](super) for frames, signs and what "squeeze force" means.

use std::f64::consts::FRAC_PI_2;

use nalgebra::Vector2;

use super::closed_form::{
    effective_half_angle, min_normal_force_closed_form, slip_angle_closed_form,
};
use super::planar::{ContactForces, FingerContact, Load, least_squeeze};
use crate::error::{Error, Result, check_angle, check_non_negative, check_positive};
pub use crate::model::ForceModel;
use crate::model::{Contact, FORCE};
use crate::patch::{PressureProfile, arc_half_angle, disk_patch_from_arc};

/// Patch points per finger of the set-of-cones force models by default: enough to resolve
/// the pressure along the arc (force closure needs only the arc ends, see
/// [`crate::sweep::DEFAULT_N_POINTS`]).
pub const DEFAULT_N_POINTS: usize = 33;

/// The symmetric two-finger grasp of a cylinder, without its contact angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CylinderGrasp {
    /// Object weight `W` ≥ 0, newtons.
    pub weight: f64,
    /// Direction ψ of the weight, radians from `+x` (straight down: −π/2).
    pub load_angle: f64,
    /// Coefficient of static friction μ ≥ 0 between fingertip and object.
    pub mu: f64,
    /// Contact arc length `s` ≥ 0 of each finger (same unit as `radius`).
    pub arc_length: f64,
    /// Cylinder radius `R` > 0.
    pub radius: f64,
    /// Patch points per finger for the set-of-cones models (≥ 1; odd keeps the centre).
    pub n_points: usize,
}

impl CylinderGrasp {
    /// A grasp with the weight straight down and 33 patch points per finger.
    pub fn new(weight: f64, mu: f64, arc_length: f64, radius: f64) -> Self {
        Self {
            weight,
            load_angle: -FRAC_PI_2,
            mu,
            arc_length,
            radius,
            n_points: DEFAULT_N_POINTS,
        }
    }

    /// Validates the grasp; returns the arc half-angle ω = s/(2R).
    pub fn check(&self) -> Result<f64> {
        check_non_negative("weight", self.weight)?;
        check_angle("load_angle", self.load_angle)?;
        check_non_negative("mu", self.mu)?;
        check_positive("radius", self.radius)?;
        let omega = arc_half_angle(self.radius, self.arc_length)?;
        if omega >= FRAC_PI_2 {
            return Err(Error::invalid(
                "arc_length",
                format!(
                    "must be < pi*R = {} so the two arcs do not meet, got {}",
                    std::f64::consts::PI * self.radius,
                    self.arc_length
                ),
            ));
        }
        if self.n_points == 0 {
            return Err(Error::invalid("n_points", "must be >= 1"));
        }
        Ok(omega)
    }

    /// Range `(−(π/2 − ω), π/2 − ω)` of contact angles at which the two arcs do not overlap.
    pub fn theta_range(&self) -> Result<(f64, f64)> {
        let omega = self.check()?;
        Ok((-(FRAC_PI_2 - omega), FRAC_PI_2 - omega))
    }

    fn check_theta(&self, theta: f64) -> Result<f64> {
        let omega = self.check()?;
        check_angle("theta", theta)?;
        if theta.abs() + omega >= FRAC_PI_2 {
            return Err(Error::invalid(
                "theta",
                format!(
                    "|theta| + s/(2R) must be < pi/2 radians (the two arcs would meet), got \
                     |{theta}| + {omega}"
                ),
            ));
        }
        Ok(omega)
    }

    /// The weight acts straight down (to rounding of −π/2).
    pub fn is_vertical(&self) -> bool {
        self.load_angle.cos().abs() < 1e-15 && self.load_angle.sin() < 0.0
    }

    /// The load on the object.
    pub fn load(&self) -> Load {
        Load::weight(self.weight, self.load_angle)
    }

    /// The two fingers' contacts under `model` at contact angle `theta` (right finger first).
    ///
    /// # Returns
    /// `None` for the resultant model when α < ω (the intersection cone is empty).
    pub fn fingers(&self, model: ForceModel, theta: f64) -> Result<Option<[FingerContact; 2]>> {
        let omega = self.check_theta(theta)?;
        let axis = -Vector2::new(theta.cos(), theta.sin());
        let right = match model.contact {
            Contact::Point | Contact::Resultant => {
                let mu = if model.contact == Contact::Point {
                    self.mu
                } else {
                    let beta = self.mu.atan() - omega;
                    if beta < 0.0 {
                        return Ok(None);
                    }
                    beta.tan()
                };
                FingerContact {
                    points: vec![-axis * self.radius],
                    normals: vec![axis],
                    weights: None,
                    mu,
                    axis,
                }
            }
            Contact::ElasticPatch | Contact::SetOfCones => {
                let elastic = model.contact == Contact::ElasticPatch;
                let profile = if elastic {
                    model.profile
                } else {
                    PressureProfile::Uniform
                };
                let p = disk_patch_from_arc(
                    self.radius,
                    theta,
                    self.arc_length,
                    self.n_points,
                    profile,
                )?;
                let weights = elastic.then_some(p.weights);
                FingerContact {
                    points: p.points,
                    normals: p.normals,
                    weights,
                    mu: self.mu,
                    axis,
                }
            }
            other => {
                return Err(Error::argument(
                    "model",
                    format!(
                        "contact model '{}' is not a grasp-force model: expected one of {}",
                        other.name(),
                        FORCE.expected()
                    ),
                ));
            }
        };
        let flip = |v: &Vector2<f64>| Vector2::new(-v.x, v.y);
        let left = FingerContact {
            points: right.points.iter().map(flip).collect(),
            normals: right.normals.iter().map(flip).collect(),
            weights: right.weights.clone(),
            mu: right.mu,
            axis: flip(&right.axis),
        };
        Ok(Some([right, left]))
    }
}

/// Contact forces of the thesis's grasp: the contacts and an optimal equilibrium on them.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspForces {
    /// The two fingers' contacts (right finger first).
    pub fingers: [FingerContact; 2],
    /// The equilibrium with the least squeeze force.
    pub forces: ContactForces,
}

/// Least squeeze force per finger (newtons) that holds the object at contact angle `theta`.
///
/// Uses the closed form (eq. 28–30, [`super::closed_form`]) for the centre and resultant
/// models under a vertical load, and the linear program ([`least_squeeze`]) otherwise.
///
/// # Returns
/// `+∞` when no squeeze force holds the object.
///
/// # Example
/// ```
/// use softgrasp_core::equilibrium::{CylinderGrasp, ForceModel, min_normal_force};
/// // Table 5, 15A fingertip: W = 0.2502 N, μ = 1.1509, s = 0.634 cm, R = 3 cm, θ = 24.5°.
/// let g = CylinderGrasp::new(0.0255 * 9.81, 1.1509, 0.634, 3.0);
/// let n = min_normal_force(ForceModel::RESULTANT, &g, 24.5_f64.to_radians()).unwrap();
/// assert!((n - 0.289).abs() < 5e-4);
/// ```
pub fn min_normal_force(model: ForceModel, grasp: &CylinderGrasp, theta: f64) -> Result<f64> {
    grasp.check_theta(theta)?;
    if grasp.is_vertical() && model.contact == Contact::Point {
        // Eq. 30 in μ itself, (W/2)/(μ cos θ − sin θ) = (W/2) cos β/sin(β − θ): β = atan μ
        // rounds to π/2 for μ > 1e16, where cos β would be 6e-17 instead of 1/μ.
        let den = grasp.mu * theta.cos() - theta.sin();
        return Ok(if grasp.weight == 0.0 {
            0.0
        } else if den > 0.0 {
            0.5 * grasp.weight / den
        } else {
            f64::INFINITY
        });
    }
    if grasp.is_vertical() && matches!(model.contact, Contact::Point | Contact::Resultant) {
        let beta =
            effective_half_angle(model, grasp.mu, grasp.arc_length, grasp.radius)?.unwrap_or(0.0);
        return Ok(min_normal_force_closed_form(grasp.weight, beta, theta));
    }
    Ok(contact_forces(model, grasp, theta)?.map_or(f64::INFINITY, |g| g.forces.min_squeeze))
}

/// Contact forces of the least-squeeze equilibrium at contact angle `theta`, always from the
/// linear program ([`least_squeeze`]); `None` when no squeeze force holds the object.
pub fn contact_forces(
    model: ForceModel,
    grasp: &CylinderGrasp,
    theta: f64,
) -> Result<Option<GraspForces>> {
    let Some(fingers) = grasp.fingers(model, theta)? else {
        return Ok(None);
    };
    Ok(least_squeeze(&fingers, &grasp.load())?.map(|forces| GraspForces { fingers, forces }))
}

/// Grid cells of the slip-angle scan before bisection.
const SLIP_SCAN: usize = 48;
/// Bisection steps after the scan (cell width / 2^40 ≈ 1e-13 rad).
const SLIP_BISECT: usize = 40;

/// Largest contact angle θ (radians) at which a squeeze of `normal_force` per finger still
/// holds the object — the slip angle.
///
/// Closed form ([`slip_angle_closed_form`]) for the centre and resultant models under a
/// vertical load; otherwise a scan of [`min_normal_force`] over the admissible range
/// ([`CylinderGrasp::theta_range`]), from the top, in 48 cells, then bisection to ~1e-13 rad
/// in the highest cell whose lower end holds.
///
/// # Returns
/// The slip angle, capped at the geometric limit `π/2 − ω` if the object holds up to it.
///
/// # Errors
/// Invalid inputs, or a squeeze too small to hold the object at any admissible angle.
pub fn slip_angle(model: ForceModel, grasp: &CylinderGrasp, normal_force: f64) -> Result<f64> {
    check_positive("normal_force", normal_force)?;
    let (lo, hi) = grasp.theta_range()?;
    if grasp.weight == 0.0 {
        return Ok(hi);
    }
    let too_weak = || {
        Error::Geometry(format!(
            "a squeeze of {normal_force} N per finger cannot hold a weight of {} N at any contact angle",
            grasp.weight
        ))
    };
    if grasp.is_vertical() && matches!(model.contact, Contact::Point | Contact::Resultant) {
        let beta =
            effective_half_angle(model, grasp.mu, grasp.arc_length, grasp.radius)?.unwrap_or(0.0);
        let theta =
            slip_angle_closed_form(grasp.weight, beta, normal_force).ok_or_else(too_weak)?;
        if theta <= lo {
            return Err(too_weak());
        }
        return Ok(theta.min(hi));
    }
    let holds = |t: f64| -> Result<bool> {
        Ok(min_normal_force(model, grasp, t)? <= normal_force * (1.0 + 1e-12))
    };
    let top = hi - 1e-9 * (hi - lo);
    if holds(top)? {
        return Ok(hi);
    }
    let at = |j: usize| lo + (hi - lo) * j as f64 / SLIP_SCAN as f64;
    let mut fail = top;
    let mut ok = None;
    for j in (1..SLIP_SCAN).rev() {
        let t = at(j);
        if holds(t)? {
            ok = Some(t);
            break;
        }
        fail = t;
    }
    let Some(mut ok) = ok else {
        return Err(too_weak());
    };
    for _ in 0..SLIP_BISECT {
        let mid = 0.5 * (ok + fail);
        if holds(mid)? {
            ok = mid;
        } else {
            fail = mid;
        }
    }
    Ok(0.5 * (ok + fail))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::equilibrium::closed_form::resultant_force_closed_form;

    const W: f64 = 0.0255 * 9.81;

    fn lp_force(model: ForceModel, g: &CylinderGrasp, th: f64) -> f64 {
        contact_forces(model, g, th)
            .unwrap()
            .map_or(f64::INFINITY, |f| f.forces.min_squeeze)
    }

    #[test]
    fn lp_reproduces_the_closed_forms() {
        for &(mu, s, th) in &[
            (0.831, 0.399, 0.3),
            (1.1509, 0.634, 0.43),
            (0.5, 1.0, -0.3),
            (0.3, 0.0, 0.1),
        ] {
            let g = CylinderGrasp::new(W, mu, s, 3.0);
            for model in [ForceModel::CENTRE, ForceModel::RESULTANT, ForceModel::FREE] {
                let beta = effective_half_angle(model, mu, s, 3.0).unwrap().unwrap();
                let cf = min_normal_force_closed_form(W, beta, th);
                let lp = lp_force(model, &g, th);
                assert!(
                    (lp - cf).abs() <= 1e-12 * cf,
                    "{model:?} {mu} {s} {th}: {lp} vs {cf}"
                );
            }
        }
    }

    #[test]
    fn free_never_needs_more_than_prescribed_and_centre_is_between() {
        let g = CylinderGrasp::new(W, 0.9, 0.8, 3.0);
        for th in [-0.5, 0.0, 0.3, 0.6] {
            let free = lp_force(ForceModel::FREE, &g, th);
            for p in [
                PressureProfile::Uniform,
                PressureProfile::Hertz,
                PressureProfile::Winkler,
            ] {
                let pres = lp_force(ForceModel::elastic(p), &g, th);
                assert!(free <= pres * (1.0 + 1e-12), "{p:?} {th}: {free} > {pres}");
            }
            let res = min_normal_force(ForceModel::RESULTANT, &g, th).unwrap();
            let cen = min_normal_force(ForceModel::CENTRE, &g, th).unwrap();
            assert!(free <= cen && cen <= res);
        }
    }

    #[test]
    fn equilibrium_and_cones_hold() {
        let mut g = CylinderGrasp::new(W, 0.9, 0.8, 3.0);
        g.load_angle = -1.2;
        for model in FORCE.entries.iter().map(|(_, m)| *m) {
            let out = contact_forces(model, &g, 0.3).unwrap().unwrap();
            let r = out.forces.residual(&out.fingers, &g.load());
            assert!(r.iter().all(|x| x.abs() < 1e-12), "{model:?}: {r:?}");
            for (f, (n, t)) in out
                .fingers
                .iter()
                .zip(out.forces.normal.iter().zip(&out.forces.tangential))
            {
                for (ni, ti) in n.iter().zip(t) {
                    assert!(*ni >= 0.0 && ti.abs() <= f.mu * ni * (1.0 + 1e-12) + 1e-15);
                }
            }
            let max = out.forces.squeeze.iter().cloned().fold(f64::MIN, f64::max);
            assert!((max - out.forces.min_squeeze).abs() < 1e-12, "{model:?}");
        }
    }

    #[test]
    fn slip_angle_scan_matches_closed_form() {
        let mut g = CylinderGrasp::new(W, 0.831, 0.399, 3.0);
        g.n_points = 9;
        for n in [0.2, 0.316, 1.0] {
            let beta = effective_half_angle(ForceModel::FREE, g.mu, g.arc_length, 3.0)
                .unwrap()
                .unwrap();
            let cf = slip_angle_closed_form(W, beta, n).unwrap();
            let scan = slip_angle(ForceModel::FREE, &g, n).unwrap();
            assert!((scan - cf).abs() < 1e-10, "{n}: {scan} vs {cf}");
            // The closed-form models, and their resultant forces.
            let t = slip_angle(ForceModel::RESULTANT, &g, n).unwrap();
            let b = g.mu.atan() - g.arc_length / 6.0;
            assert!((min_normal_force(ForceModel::RESULTANT, &g, t).unwrap() - n).abs() < 1e-12);
            assert!(resultant_force_closed_form(W, b, t) > n);
        }
        assert!(slip_angle(ForceModel::CENTRE, &g, 1e-4).is_err());
        assert!(slip_angle(ForceModel::FREE, &g, 1e-4).is_err());
    }

    #[test]
    fn bad_grasps_are_rejected() {
        let g = CylinderGrasp::new(W, 0.8, 0.4, 3.0);
        assert!(min_normal_force(ForceModel::CENTRE, &g, 1.6).is_err());
        assert!(min_normal_force(ForceModel::CENTRE, &g, f64::NAN).is_err());
        for bad in [
            CylinderGrasp { weight: -1.0, ..g },
            CylinderGrasp { mu: f64::NAN, ..g },
            CylinderGrasp { radius: 0.0, ..g },
            CylinderGrasp {
                arc_length: 10.0,
                ..g
            },
            CylinderGrasp { n_points: 0, ..g },
        ] {
            assert!(
                min_normal_force(ForceModel::FREE, &bad, 0.1).is_err(),
                "{bad:?}"
            );
        }
        assert!(slip_angle(ForceModel::CENTRE, &g, 0.0).is_err());
        assert!(FORCE.get("hertz").is_none());
    }

    #[test]
    fn centre_model_keeps_its_digits_for_huge_friction() {
        // N = (W/2)/(μ cos θ − sin θ) ≈ W/(2μ cos θ): not the rounding of cos(atan μ).
        let th = 0.2_f64;
        for mu in [1e3, 1e17, 1e160] {
            let g = CylinderGrasp::new(1.0, mu, 0.1, 3.0);
            let n = min_normal_force(ForceModel::CENTRE, &g, th).unwrap();
            let want = 0.5 / (mu * th.cos() - th.sin());
            assert!((n / want - 1.0).abs() < 1e-14, "{mu}: {n} vs {want}");
        }
    }
}
