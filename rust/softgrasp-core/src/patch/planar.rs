//! Planar contact patches: the arc of a disk object covered by a soft fingertip (section 4).
//!
//! Conventions (the thesis's symmetric grasp, figure 19):
//! - the object is a disk of radius `R` centred at the origin (its centre of mass);
//! - a patch centred at polar angle `θ` has its centre point at `R(cos θ, sin θ)`; in the
//!   symmetric grasp the right finger's patch is centred at `θ`, the left finger's at `π − θ`
//!   (θ is the contact angle above the horizontal);
//! - the patch is the arc of half-angle `β = s/(2R)` around `θ`, sampled at `n` points evenly
//!   spaced in polar angle **including both arc ends**, in counter-clockwise order
//!   (`n = 1` ⇒ the centre point only);
//! - normals are unit vectors pointing **into** the object, `−(cos φ, sin φ)` at polar angle φ.

use nalgebra::Vector2;
use parry2d_f64::math::Pose;
use parry2d_f64::query::{self, PointQuery};
use parry2d_f64::shape::Ball;

use super::pressure::{PressureProfile, arc_weights, sample_coordinate};
use crate::convert::{vector2_from_parry, vector2_to_parry};
use crate::error::{Error, Result, check_finite, check_positive};

/// A planar contact patch: sample points on the object's boundary with their inward unit
/// normals and pressure weights (summing to 1).
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarPatch {
    /// Sample points on the object's boundary (same length unit as the object).
    pub points: Vec<Vector2<f64>>,
    /// Unit surface normals at `points`, pointing into the object.
    pub normals: Vec<Vector2<f64>>,
    /// Share of the patch's normal force carried by each point (sums to 1).
    pub weights: Vec<f64>,
    /// Length `s` of the contact arc.
    pub arc_length: f64,
}

impl PlanarPatch {
    /// Number of sample points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// `true` if the patch has no sample point.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The mirror image of the patch in the vertical axis (`x → −x`), e.g. the left finger's
    /// patch of a symmetric grasp from the right finger's. Point order is kept, so it becomes
    /// clockwise.
    pub fn mirrored(&self) -> Self {
        let flip = |v: &Vector2<f64>| Vector2::new(-v.x, v.y);
        Self {
            points: self.points.iter().map(flip).collect(),
            normals: self.normals.iter().map(flip).collect(),
            weights: self.weights.clone(),
            arc_length: self.arc_length,
        }
    }
}

/// Unit vector at polar angle `phi`.
#[inline]
pub(crate) fn unit(phi: f64) -> Vector2<f64> {
    let (s, c) = phi.sin_cos();
    Vector2::new(c, s)
}

/// Most samples a patch may have (about 2²⁰): beyond, memory use and run time get silly.
pub const MAX_PATCH_SAMPLES: usize = 1 << 20;

/// Checks `1 ≤ n_points ≤` [`MAX_PATCH_SAMPLES`].
pub(crate) fn check_n_points(name: &'static str, n: usize) -> Result<()> {
    if n == 0 {
        return Err(Error::invalid(
            name,
            "must be >= 1 (1 gives the centre point only), got 0",
        ));
    }
    check_sample_count(n)
}

/// Checks that a patch of `n` samples is not too large to build.
pub(crate) fn check_sample_count(n: usize) -> Result<()> {
    if n > MAX_PATCH_SAMPLES {
        return Err(Error::TooLarge(format!(
            "a patch of {n} samples (at most {MAX_PATCH_SAMPLES})"
        )));
    }
    Ok(())
}

/// Half-angle `β = s/(2R)` of a contact arc of length `s` on a disk of radius `R`.
///
/// # Errors
/// `R` not finite and positive, or `s` outside `[0, 2πR]`.
pub fn arc_half_angle(object_radius: f64, arc_length: f64) -> Result<f64> {
    check_positive("object_radius", object_radius)?;
    let full = 2.0 * std::f64::consts::PI * object_radius;
    if !arc_length.is_finite() || !(0.0..=full).contains(&arc_length) {
        return Err(Error::invalid(
            "arc_length",
            format!("must be finite and in [0, 2*pi*R] = [0, {full}], got {arc_length}"),
        ));
    }
    Ok(arc_length / (2.0 * object_radius))
}

/// Polar angle of sample `i` of `n` on the arc `[θ − β, θ + β]` (both ends included).
#[inline]
pub fn arc_sample_angle(theta: f64, half_angle: f64, i: usize, n: usize) -> f64 {
    theta + half_angle * sample_coordinate(i, n)
}

fn disk_patch(
    object_radius: f64,
    theta: f64,
    half_angle: f64,
    n_points: usize,
    weights: impl FnOnce(&mut Vec<f64>) -> Result<()>,
) -> Result<PlanarPatch> {
    let mut points = Vec::with_capacity(n_points);
    let mut normals = Vec::with_capacity(n_points);
    for i in 0..n_points {
        let u = unit(arc_sample_angle(theta, half_angle, i, n_points));
        points.push(u * object_radius);
        normals.push(-u);
    }
    let mut w = Vec::with_capacity(n_points);
    weights(&mut w)?;
    Ok(PlanarPatch {
        points,
        normals,
        weights: w,
        arc_length: 2.0 * object_radius * half_angle,
    })
}

/// The contact patch of given arc length on a disk (eq. 21–22's `s`).
///
/// # Arguments
/// * `object_radius` – disk radius `R` > 0.
/// * `theta` – polar angle of the patch centre (radians).
/// * `arc_length` – arc length `s`, `0 ≤ s ≤ 2πR` (same unit as `R`).
/// * `n_points` – number of samples ≥ 1, evenly spaced in angle, both arc ends included.
/// * `profile` – pressure profile of the weights, `w_i ∝ p(u_i)` (see [`super::pressure`];
///   Hertz and Winkler need `n_points ≠ 2`). Without a fingertip shape, Winkler uses the
///   overlap of a flat indenter whose face is the chord between the arc ends,
///   `w(φ) = R(cos(φ − θ) − cos β)` (the limit of a large fingertip).
///
/// # Returns
/// The patch, points in counter-clockwise order.
///
/// # Example
/// ```
/// use softgrasp_core::patch::{PressureProfile, disk_patch_from_arc};
/// let p = disk_patch_from_arc(3.0, 0.3, 1.2, 5, PressureProfile::Uniform).unwrap();
/// assert_eq!(p.len(), 5);
/// // The last point is the top end of the arc, at θ + s/(2R) = 0.5.
/// assert!((p.points[4] - 3.0 * nalgebra::Vector2::new(0.5f64.cos(), 0.5f64.sin())).norm() < 1e-14);
/// ```
pub fn disk_patch_from_arc(
    object_radius: f64,
    theta: f64,
    arc_length: f64,
    n_points: usize,
    profile: PressureProfile,
) -> Result<PlanarPatch> {
    check_finite("theta", theta)?;
    check_n_points("n_points", n_points)?;
    let beta = arc_half_angle(object_radius, arc_length)?;
    disk_patch(object_radius, theta, beta, n_points, |w| {
        // cos(uβ) − cos β without cancellation for small arcs.
        let flat = |u: f64| {
            2.0 * object_radius * (0.5 * beta * (1.0 + u)).sin() * (0.5 * beta * (1.0 - u)).sin()
        };
        arc_weights(n_points, profile, beta == 0.0, flat, w)
    })
}

/// Validated geometry of a disk fingertip indenting a disk object.
pub(crate) struct DiskIndentation {
    /// Distance `d = R + r − δ` from the object centre to the fingertip centre.
    pub centre_distance: f64,
    /// Cosine of the half-angle of the overlapped arc (circle–circle intersection), clamped.
    pub cos_half_angle: f64,
}

/// Validates `R, r, δ` of an indentation and returns the circle–circle intersection geometry:
/// `cos β = (R² + d² − r²)/(2Rd)` with `d = R + r − δ`.
pub(crate) fn disk_indentation(
    object_radius: f64,
    finger_radius: f64,
    depth: f64,
) -> Result<DiskIndentation> {
    check_positive("object_radius", object_radius)?;
    check_positive("finger_radius", finger_radius)?;
    if !depth.is_finite() || depth <= 0.0 || depth > 2.0 * finger_radius {
        return Err(Error::invalid(
            "depth",
            format!(
                "must be finite and in (0, 2r] = (0, {}] (r = finger_radius), got {depth}",
                2.0 * finger_radius
            ),
        ));
    }
    let d = object_radius + finger_radius - depth;
    if d == object_radius + finger_radius {
        return Err(Error::invalid(
            "depth",
            format!(
                "{depth} is below the floating-point resolution of R + r = {}",
                object_radius + finger_radius
            ),
        ));
    }
    if d <= 0.0 {
        return Err(Error::invalid(
            "depth",
            format!(
                "must be < R + r = {} so the fingertip centre stays off the object centre, got {depth}",
                object_radius + finger_radius
            ),
        ));
    }
    let (rr, r) = (object_radius, finger_radius);
    let cos_half_angle = ((rr * rr + d * d - r * r) / (2.0 * rr * d)).clamp(-1.0, 1.0);
    Ok(DiskIndentation {
        centre_distance: d,
        cos_half_angle,
    })
}

/// The contact patch of a disk fingertip of radius `r` pressed `depth` into a disk object of
/// radius `R`, computed with parry: the arc of the object's boundary inside the undeformed
/// fingertip.
///
/// The fingertip is posed with its centre at `(R + r − δ)(cos θ, sin θ)`, so it indents the
/// object by `δ` along the normal at `θ`. `parry::query::contact` gives the patch centre,
/// normal and depth (checked against `δ`); the arc ends come from the circle–circle
/// intersection `cos β = (R² + d² − r²)/(2Rd)` and are verified to lie on the fingertip's
/// boundary with parry's point queries, as is every sample's containment. Winkler depths are
/// parry's signed point-to-fingertip distances.
///
/// # Arguments
/// * `object_radius` – `R` > 0; `finger_radius` – `r` > 0 (thesis: 1 cm, a 20 mm fingertip).
/// * `theta` – polar angle of the contact centre (radians).
/// * `depth` – indentation `δ ∈ (0, 2r]`, and `δ < R + r`. A fingertip larger than the
///   object can swallow it (`R + d ≤ r`): the patch is then the whole circle, whose two
///   "ends" coincide at `θ ± π`.
/// * `n_points` ≥ 1, `profile` – as in [`disk_patch_from_arc`].
///
/// # Example
/// ```
/// use softgrasp_core::patch::{PressureProfile, disk_patch_from_depth};
/// let p = disk_patch_from_depth(3.0, 1.0, 0.2, 0.1, 9, PressureProfile::Hertz).unwrap();
/// assert!(p.arc_length > 0.0 && (p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
/// ```
pub fn disk_patch_from_depth(
    object_radius: f64,
    finger_radius: f64,
    theta: f64,
    depth: f64,
    n_points: usize,
    profile: PressureProfile,
) -> Result<PlanarPatch> {
    check_finite("theta", theta)?;
    check_n_points("n_points", n_points)?;
    let geo = disk_indentation(object_radius, finger_radius, depth)?;
    let scale = object_radius.max(finger_radius);
    let tol = 1e-9 * scale;

    let object = Ball::new(object_radius);
    let object_pose = Pose::IDENTITY;
    let tip = Ball::new(finger_radius);
    let u0 = unit(theta);
    let tip_pose = Pose::from_translation(vector2_to_parry(&(u0 * geo.centre_distance)));

    // Patch centre, normal and depth from parry.
    let contact = query::contact(&object_pose, &object, &tip_pose, &tip, 0.0)
        .map_err(|_| Error::Geometry("parry cannot compute a ball-ball contact".into()))?
        .ok_or_else(|| Error::Geometry("the fingertip does not touch the object".into()))?;
    let n0 = -vector2_from_parry(contact.normal1);
    if ((-contact.dist) - depth).abs() > tol || (n0 + u0).norm() > 1e-9 {
        return Err(Error::Geometry(format!(
            "parry's contact (depth {}, normal {n0:?}) disagrees with the posed indentation {depth}",
            -contact.dist
        )));
    }

    let beta = geo.cos_half_angle.acos();
    let inside = |p: &Vector2<f64>| tip.distance_to_point(&tip_pose, vector2_to_parry(p), true);
    // The arc ends lie on the fingertip boundary (unless the whole object is inside it).
    for end in [theta - beta, theta + beta] {
        let e = vector2_to_parry(&(unit(end) * object_radius));
        let on_boundary = tip.distance_to_point(&tip_pose, e, false).abs() <= tol;
        let swallowed = beta == std::f64::consts::PI && inside(&(unit(end) * object_radius)) <= tol;
        if !(on_boundary || swallowed) {
            return Err(Error::Geometry(format!(
                "arc end at angle {end} is not on the fingertip"
            )));
        }
    }

    let patch = disk_patch(object_radius, theta, beta, n_points, |w| {
        let winkler = |u: f64| {
            let p = vector2_to_parry(&(unit(theta + u * beta) * object_radius));
            // Round-off at the arc ends (exactly on the fingertip) is no overlap.
            let w = -tip.distance_to_point(&tip_pose, p, false);
            if w > tol { w } else { 0.0 }
        };
        arc_weights(n_points, profile, beta == 0.0, winkler, w)
    })?;
    if let Some(p) = patch.points.iter().find(|p| inside(p) > tol) {
        return Err(Error::Geometry(format!(
            "patch point {p:?} lies outside the fingertip"
        )));
    }
    Ok(patch)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn single_point_is_the_centre() {
        let p = disk_patch_from_arc(3.0, 0.4, 1.0, 1, PressureProfile::Hertz).unwrap();
        assert_eq!(p.len(), 1);
        assert!((p.points[0] - unit(0.4) * 3.0).norm() < 1e-15);
        assert!((p.normals[0] + unit(0.4)).norm() < 1e-15);
        assert_eq!(p.weights, vec![1.0]);
    }

    #[test]
    fn depth_patch_matches_circle_circle_intersection() {
        // R = 3, r = 1, δ = 0.5: d = 3.5, cos β = (9 + 12.25 − 1)/21.
        let p = disk_patch_from_depth(3.0, 1.0, 0.0, 0.5, 3, PressureProfile::Uniform).unwrap();
        let beta = (20.25f64 / 21.0).acos();
        assert!((p.arc_length - 6.0 * beta).abs() < 1e-12);
        assert!((p.points[2] - unit(beta) * 3.0).norm() < 1e-12);
        // The end point is at distance r from the fingertip centre.
        assert!(((p.points[2] - Vector2::new(3.5, 0.0)).norm() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn winkler_depth_peaks_at_the_centre_with_the_indentation() {
        let p = disk_patch_from_depth(3.0, 1.0, 1.0, 0.3, 21, PressureProfile::Winkler).unwrap();
        let w = &p.weights;
        assert!(w[10] > w[5] && w[5] > w[1] && w[1] > w[0]);
        assert!((w[3] - w[17]).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_input() {
        use PressureProfile::Uniform as U;
        assert!(disk_patch_from_depth(3.0, 1.0, 0.0, 0.0, 3, U).is_err());
        assert!(disk_patch_from_depth(3.0, 1.0, 0.0, 2.01, 3, U).is_err());
        assert!(disk_patch_from_depth(3.0, 1.0, 0.0, f64::NAN, 3, U).is_err());
        assert!(disk_patch_from_depth(3.0, 1.0, f64::INFINITY, 0.1, 3, U).is_err());
        assert!(disk_patch_from_depth(3.0, -1.0, 0.0, 0.1, 3, U).is_err());
        assert!(disk_patch_from_depth(3.0, 1.0, 0.0, 0.1, 0, U).is_err());
        // A fingertip bigger than the object pressed past its centre.
        assert!(disk_patch_from_depth(0.5, 1.0, 0.0, 1.6, 3, U).is_err());
        assert!(disk_patch_from_arc(3.0, 0.0, 6.0 * PI + 1e-9, 3, U).is_err());
        assert!(disk_patch_from_arc(0.0, 0.0, 0.0, 3, U).is_err());
        assert!(disk_patch_from_arc(3.0, 0.0, -0.1, 3, U).is_err());
    }

    #[test]
    fn full_depth_of_a_big_fingertip_swallows_a_small_disk() {
        // r = 1, R = 0.2, δ = 1.1: d = 0.1 ≤ r − R = 0.8, the whole disk is inside the tip.
        let p = disk_patch_from_depth(0.2, 1.0, 0.0, 1.1, 5, PressureProfile::Uniform).unwrap();
        assert!((p.arc_length - 2.0 * PI * 0.2).abs() < 1e-12);
    }
}
