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
use crate::error::{Error, Result, check_finite, check_positive, fmt_num};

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
        return Err(Error::argument(
            name,
            format!("{name} must be >= 1 (1 gives the centre point only), got 0"),
        ));
    }
    check_sample_count(name, n)
}

/// Checks that a patch of `n` samples is not too large to build; `what` names the
/// arguments that set `n` (e.g. `"rings*sectors"`).
pub(crate) fn check_sample_count(what: &str, n: usize) -> Result<()> {
    if n > MAX_PATCH_SAMPLES {
        return Err(Error::TooLarge(format!(
            "{what}: a patch of {n} samples (at most {MAX_PATCH_SAMPLES})"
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
    // Compared as s/R ≤ 2π: 2πR itself overflows for R near f64::MAX.
    let turns = arc_length / object_radius;
    if !arc_length.is_finite() || arc_length < 0.0 || turns > 2.0 * std::f64::consts::PI {
        return Err(Error::argument(
            "arc_length",
            format!(
                "arc_length must be finite and in [0, 2πR] = [0, {}] (at most the \
                 circumference), got {}",
                fmt_num(2.0 * std::f64::consts::PI * object_radius),
                fmt_num(arc_length)
            ),
        ));
    }
    Ok(0.5 * turns)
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
    arc_length: f64,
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
    let patch = PlanarPatch {
        points,
        normals,
        weights: w,
        arc_length,
    };
    finite_planar(patch, object_radius)
}

/// `patch`, or the out-of-range error if a length overflowed or underflowed into NaN/∞.
fn finite_planar(patch: PlanarPatch, object_radius: f64) -> Result<PlanarPatch> {
    let finite = patch.arc_length.is_finite()
        && patch
            .points
            .iter()
            .all(|p| p.x.is_finite() && p.y.is_finite())
        && patch.weights.iter().all(|w| w.is_finite());
    if !finite {
        return Err(out_of_range(object_radius));
    }
    Ok(patch)
}

/// The error of a patch whose lengths leave the floating-point range (e.g. `2πR` or a
/// squared length overflows): the scale, not the shape, is the problem.
pub(crate) fn out_of_range(object_radius: f64) -> Error {
    Error::invalid(
        "object_radius",
        format!(
            "the patch's lengths are out of the floating-point range at this scale (R = {}): \
             rescale all lengths (e.g. to cm)",
            fmt_num(object_radius)
        ),
    )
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
    disk_patch(object_radius, theta, beta, arc_length, n_points, |w| {
        // (cos(uβ) − cos β)/2 without cancellation for small arcs; the overlap depth is R
        // times twice this, a constant factor the normalised weights do not need (and that
        // would overflow for R near f64::MAX).
        let flat = |u: f64| (0.5 * beta * (1.0 + u)).sin() * (0.5 * beta * (1.0 - u)).sin();
        arc_weights(n_points, profile, beta == 0.0, flat, w)
    })
}

/// Validated geometry of a disk fingertip indenting a disk object.
pub(crate) struct DiskIndentation {
    /// Distance `d = R + r − δ` from the object centre to the fingertip centre.
    pub centre_distance: f64,
    /// `1 − cos β` of the half-angle β of the overlapped arc (circle–circle intersection),
    /// `δ(2r − δ)/(2Rd)` without cancellation, clamped to `[0, 2]`.
    pub one_minus_cos: f64,
    /// The half-angle β itself, `2 asin √((1 − cos β)/2)` (accurate for shallow depths).
    pub half_angle: f64,
}

/// Validates `R, r, δ` of an indentation and returns the circle–circle intersection geometry:
/// `cos β = (R² + d² − r²)/(2Rd)` with `d = R + r − δ`, evaluated as
/// `1 − cos β = (r² − (d − R)²)/(2Rd) = δ(2r − δ)/(2Rd)`, which does not cancel for shallow
/// depths (the textbook form loses all digits below `δ ≈ 1e-16 R`).
pub(crate) fn disk_indentation(
    object_radius: f64,
    finger_radius: f64,
    depth: f64,
) -> Result<DiskIndentation> {
    check_positive("object_radius", object_radius)?;
    check_positive("finger_radius", finger_radius)?;
    let sum = object_radius + finger_radius;
    if !(2.0 * finger_radius).is_finite() || !sum.is_finite() {
        return Err(Error::invalid(
            "finger_radius",
            format!(
                "R + r and 2r must be finite: R = {}, r = {} are out of the floating-point range \
                 (rescale the lengths)",
                fmt_num(object_radius),
                fmt_num(finger_radius)
            ),
        ));
    }
    check_finite("depth", depth)?;
    if depth <= 0.0 || depth > 2.0 * finger_radius {
        return Err(Error::argument(
            "depth",
            format!(
                "depth must be in (0, 2r] = (0, {}] (r = finger_radius: the fingertip cannot \
                 indent by more than its diameter), got {}",
                fmt_num(2.0 * finger_radius),
                fmt_num(depth)
            ),
        ));
    }
    let d = sum - depth;
    if d == sum {
        return Err(Error::invalid(
            "depth",
            format!(
                "{} is below the floating-point resolution of R + r = {}",
                fmt_num(depth),
                fmt_num(sum)
            ),
        ));
    }
    if d <= 0.0 {
        return Err(Error::invalid(
            "depth",
            format!(
                "must be < R + r = {} so the fingertip centre stays off the object centre, got {}",
                fmt_num(sum),
                fmt_num(depth)
            ),
        ));
    }
    // δ(2r − δ)/(2Rd), ordered so that neither factor pair overflows nor underflows early.
    let one_minus_cos =
        ((depth / object_radius) * ((2.0 * finger_radius - depth) / d) / 2.0).clamp(0.0, 2.0);
    let half_angle = 2.0 * (0.5 * one_minus_cos).sqrt().min(1.0).asin();
    Ok(DiskIndentation {
        centre_distance: d,
        one_minus_cos,
        half_angle,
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
    if object_radius != 1.0 {
        // The patch is scale-invariant: compute it for R = 1 and scale back, so that parry's
        // queries and squared lengths stay in range at any scale (R = 1e-300 or 1e300).
        let k = object_radius;
        let mut unit =
            disk_patch_from_depth(1.0, finger_radius / k, theta, depth / k, n_points, profile)?;
        unit.points.iter_mut().for_each(|p| *p *= k);
        unit.arc_length *= k;
        return finite_planar(unit, object_radius);
    }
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
            "parry's contact (depth {}, normal ({}, {})) disagrees with the posed indentation {}",
            fmt_num(-contact.dist),
            fmt_num(n0.x),
            fmt_num(n0.y),
            fmt_num(depth)
        )));
    }

    let beta = geo.half_angle;
    let inside = |p: &Vector2<f64>| tip.distance_to_point(&tip_pose, vector2_to_parry(p), true);
    // The arc ends lie on the fingertip boundary (unless the whole object is inside it).
    for end in [theta - beta, theta + beta] {
        let e = vector2_to_parry(&(unit(end) * object_radius));
        let on_boundary = tip.distance_to_point(&tip_pose, e, false).abs() <= tol;
        let swallowed = beta == std::f64::consts::PI && inside(&(unit(end) * object_radius)) <= tol;
        if !(on_boundary || swallowed) {
            return Err(Error::Geometry(format!(
                "arc end at angle {} is not on the fingertip",
                fmt_num(end)
            )));
        }
    }

    let patch = disk_patch(
        object_radius,
        theta,
        beta,
        2.0 * object_radius * beta,
        n_points,
        |w| {
            let winkler = |u: f64| {
                let p = vector2_to_parry(&(unit(theta + u * beta) * object_radius));
                // Round-off at the arc ends (exactly on the fingertip) is no overlap.
                let w = -tip.distance_to_point(&tip_pose, p, false);
                if w > tol { w } else { 0.0 }
            };
            arc_weights(n_points, profile, beta == 0.0, winkler, w)
        },
    )?;
    if let Some(p) = patch.points.iter().find(|p| inside(p) > tol) {
        return Err(Error::Geometry(format!(
            "patch point ({}, {}) lies outside the fingertip",
            fmt_num(p.x),
            fmt_num(p.y)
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

    #[test]
    fn shallow_depths_keep_their_digits() {
        // 1 − cos β = δ(2r − δ)/(2Rd): the textbook cos β gave s = 0 at δ = 1e-15.
        for depth in [1e-15, 1e-12, 1e-6] {
            let p =
                disk_patch_from_depth(3.0, 1.0, 0.2, depth, 3, PressureProfile::Uniform).unwrap();
            let d = 4.0 - depth;
            let beta = 2.0 * (depth * (2.0 - depth) / (12.0 * d)).sqrt().asin();
            assert!((p.arc_length / (6.0 * beta) - 1.0).abs() < 1e-13, "{depth}");
        }
    }

    #[test]
    fn extreme_scales_are_finite_or_refused() {
        let u = PressureProfile::Winkler;
        // 2πR overflows at R = 1e308, s/R does not.
        let p = disk_patch_from_arc(1e308, 0.0, 1e308, 5, u).unwrap();
        assert_eq!(p.arc_length, 1e308);
        assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        // Depth patches are computed at unit scale: 1e-300 has the shape of 1.
        let tiny = disk_patch_from_depth(1e-300, 1e-300, 0.2, 5e-301, 5, u).unwrap();
        let unit = disk_patch_from_depth(1.0, 1.0, 0.2, 0.5, 5, u).unwrap();
        assert!((tiny.arc_length / 1e-300 - unit.arc_length).abs() < 1e-12);
        for (a, b) in tiny.weights.iter().zip(&unit.weights) {
            assert!((a - b).abs() < 1e-12);
        }
        // R + r overflows: refused with a short message.
        let e = disk_patch_from_depth(1e308, 1e308, 0.2, 1e308, 5, u).unwrap_err();
        assert!(e.to_string().len() < 200, "{e}");
    }
}
