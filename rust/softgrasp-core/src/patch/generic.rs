//! A shape-generic planar patch sampler built only from parry queries, for convex objects
//! other than disks (and as an independent check of the disk fast path).
//!
//! The object's boundary is parameterised by the polar angle φ about the object's reference
//! point (its pose's translation, e.g. its centre of mass): the boundary point at φ is found
//! by a ray cast from outside towards the reference point, which also gives the outward
//! normal. The patch is the interval of φ around the deepest contact point whose boundary
//! points the undeformed fingertip contains; its ends are found by bisection on containment.

use nalgebra::Vector2;
use parry2d_f64::math::Pose;
use parry2d_f64::query::{self, Ray};
use parry2d_f64::shape::Shape;

use super::planar::{PlanarPatch, check_n_points, unit};
use super::pressure::{PressureProfile, arc_weights, sample_coordinate};
use crate::convert::{vector2_from_parry, vector2_to_parry};
use crate::error::{Error, Result};

/// Bisection steps for the arc ends (2⁻⁶⁰·π rad: far below f64 resolution of the boundary).
const BISECTION_STEPS: usize = 60;
/// Chords used to measure the arc length of the patch.
const ARC_LENGTH_CHORDS: usize = 512;

/// The contact patch of any convex fingertip indenting any convex object, from parry queries.
///
/// # Arguments
/// * `object`, `object_pose` – the object; it must be convex and contain its pose's
///   translation (the reference point about which the boundary is parameterised).
/// * `tip`, `tip_pose` – the undeformed fingertip, posed so that it overlaps the object.
/// * `n_points` ≥ 1 – samples evenly spaced in polar angle between the two arc ends,
///   both included, counter-clockwise.
/// * `profile` – pressure profile of the weights; Winkler's depth is the sample's distance
///   to the fingertip's boundary.
///
/// # Returns
/// The patch; `arc_length` is measured with 512 chords.
///
/// # Errors
/// [`Error::Geometry`] if the shapes do not overlap, parry cannot handle the pair, or a ray
/// misses the object (not star-shaped about its reference point).
pub fn convex_patch_planar(
    object: &dyn Shape,
    object_pose: &Pose,
    tip: &dyn Shape,
    tip_pose: &Pose,
    n_points: usize,
    profile: PressureProfile,
) -> Result<PlanarPatch> {
    check_n_points("n_points", n_points)?;
    let contact = query::contact(object_pose, object, tip_pose, tip, 0.0)
        .map_err(|_| Error::Geometry("parry does not support this shape pair".into()))?
        .filter(|c| c.dist < 0.0)
        .ok_or_else(|| Error::Geometry("the fingertip does not indent the object".into()))?;
    let centre = vector2_from_parry(object_pose.translation);
    let bs = object.compute_bounding_sphere(object_pose);
    let reach = 2.0 * ((vector2_from_parry(bs.center) - centre).norm() + bs.radius);
    let scale = bs.radius;

    // Boundary point and inward normal at polar angle φ.
    let boundary = |phi: f64| -> Result<(Vector2<f64>, Vector2<f64>)> {
        let u = unit(phi);
        let ray = Ray::new(
            vector2_to_parry(&(centre + u * reach)),
            vector2_to_parry(&-u),
        );
        let hit = object
            .cast_ray_and_get_normal(object_pose, &ray, f64::MAX, true)
            .ok_or_else(|| Error::Geometry(format!("no object boundary at polar angle {phi}")))?;
        let p = vector2_from_parry(ray.point_at(hit.time_of_impact));
        Ok((p, -vector2_from_parry(hit.normal)))
    };
    let tol = 1e-12 * scale;
    let inside = |phi: f64| -> Result<bool> {
        let (p, _) = boundary(phi)?;
        Ok(tip.distance_to_point(tip_pose, vector2_to_parry(&p), true) <= tol)
    };

    let d0 = vector2_from_parry(contact.point1) - centre;
    let phi0 = d0.y.atan2(d0.x);
    if !inside(phi0)? {
        return Err(Error::Geometry(
            "the deepest contact point is not inside the fingertip".into(),
        ));
    }
    let pi = std::f64::consts::PI;
    let (lo, hi) = if inside(phi0 + pi)? {
        (phi0 - pi, phi0 + pi)
    } else {
        let end = |dir: f64| -> Result<f64> {
            let (mut a, mut b) = (0.0, pi); // inside at a, outside at b
            for _ in 0..BISECTION_STEPS {
                let m = 0.5 * (a + b);
                if inside(phi0 + dir * m)? {
                    a = m
                } else {
                    b = m
                }
            }
            Ok(phi0 + dir * a)
        };
        (end(-1.0)?, end(1.0)?)
    };

    let mid = 0.5 * (lo + hi);
    let half = 0.5 * (hi - lo);
    let mut points = Vec::with_capacity(n_points);
    let mut normals = Vec::with_capacity(n_points);
    for i in 0..n_points {
        let (p, n) = boundary(mid + half * sample_coordinate(i, n_points))?;
        points.push(p);
        normals.push(n);
    }
    let mut arc_length = 0.0;
    let mut prev = boundary(lo)?.0;
    for k in 1..=ARC_LENGTH_CHORDS {
        let p = boundary(lo + (hi - lo) * k as f64 / ARC_LENGTH_CHORDS as f64)?.0;
        arc_length += (p - prev).norm();
        prev = p;
    }
    let mut weights = Vec::with_capacity(n_points);
    let winkler = |u: f64| match boundary(mid + half * u) {
        Ok((p, _)) => {
            let w = -tip.distance_to_point(tip_pose, vector2_to_parry(&p), false);
            if w > 1e3 * tol { w } else { 0.0 }
        }
        Err(_) => 0.0,
    };
    arc_weights(n_points, profile, hi == lo, winkler, &mut weights)?;
    Ok(PlanarPatch {
        points,
        normals,
        weights,
        arc_length,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry2d_f64::shape::{Ball, Cuboid};

    #[test]
    fn box_fingertip_on_a_box_gives_a_flat_patch() {
        // A 2×2 square object, a fingertip square pressed 0.1 into its top face.
        let object = Cuboid::new(parry2d_f64::math::Vector::new(1.0, 1.0));
        let tip = Ball::new(0.5);
        let tip_pose = Pose::from_translation(parry2d_f64::math::Vector::new(0.0, 1.4));
        let p = convex_patch_planar(
            &object,
            &Pose::IDENTITY,
            &tip,
            &tip_pose,
            5,
            PressureProfile::Uniform,
        )
        .unwrap();
        for (pt, n) in p.points.iter().zip(&p.normals) {
            assert!((pt.y - 1.0).abs() < 1e-12, "{pt:?}");
            assert!((n - Vector2::new(0.0, -1.0)).norm() < 1e-12);
        }
        // Chord of the tip circle at depth 0.1: half-width √(0.5² − 0.4²) = 0.3.
        assert!((p.arc_length - 0.6).abs() < 1e-9, "{}", p.arc_length);
    }
}
