//! Planar contact patches: invariants (proptest) and the parry-generic path vs the disk path.

use nalgebra::{Rotation2, Vector2};
use parry2d_f64::math::{Pose, Vector};
use parry2d_f64::shape::Ball;
use proptest::prelude::*;
use softgrasp_core::patch::{
    PlanarPatch, PressureProfile, convex_patch_planar, disk_patch_from_arc, disk_patch_from_depth,
};

const PROFILES: [PressureProfile; 3] = [
    PressureProfile::Uniform,
    PressureProfile::Hertz,
    PressureProfile::Winkler,
];

fn profile() -> impl Strategy<Value = PressureProfile> {
    (0usize..3).prop_map(|i| PROFILES[i])
}

/// Checks the invariants every disk patch centred at θ must satisfy.
fn check_disk_patch(p: &PlanarPatch, r: f64, theta: f64, beta: f64) -> Result<(), TestCaseError> {
    let n = p.len();
    prop_assert_eq!(p.normals.len(), n);
    prop_assert_eq!(p.weights.len(), n);
    let tol = 1e-10 * r.max(1.0);
    for (pt, nm) in p.points.iter().zip(&p.normals) {
        prop_assert!((pt.norm() - r).abs() < tol, "point off the circle");
        prop_assert!((nm.norm() - 1.0).abs() < 1e-12, "normal not unit");
        prop_assert!(
            (pt / r + nm).norm() < 1e-10,
            "normal not pointing into the disk"
        );
    }
    prop_assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    prop_assert!(p.weights.iter().all(|&w| w >= 0.0));
    prop_assert!((p.arc_length - 2.0 * r * beta).abs() < tol);
    let at = |phi: f64| Vector2::new(phi.cos(), phi.sin()) * r;
    if n == 1 {
        prop_assert!((p.points[0] - at(theta)).norm() < tol);
    } else {
        // Both arc ends are samples.
        prop_assert!((p.points[0] - at(theta - beta)).norm() < tol);
        prop_assert!((p.points[n - 1] - at(theta + beta)).norm() < tol);
    }
    // Symmetric about the centre ray: reflecting point i gives point n−1−i, same weight.
    let u = Vector2::new(theta.cos(), theta.sin());
    let reflect = |v: &Vector2<f64>| 2.0 * v.dot(&u) * u - v;
    for i in 0..n {
        let j = n - 1 - i;
        prop_assert!((reflect(&p.points[i]) - p.points[j]).norm() < tol);
        prop_assert!((p.weights[i] - p.weights[j]).abs() < 1e-10);
    }
    Ok(())
}

proptest! {
    #[test]
    fn arc_patches_satisfy_the_conventions(
        r in 0.1..10.0f64, theta in -4.0..4.0f64, frac in 0.0..1.0f64, n in 1usize..40,
        prof in profile(),
    ) {
        prop_assume!(n != 2 || prof == PressureProfile::Uniform);
        let s = frac * 2.0 * std::f64::consts::PI * r;
        let p = disk_patch_from_arc(r, theta, s, n, prof).unwrap();
        check_disk_patch(&p, r, theta, s / (2.0 * r))?;
    }

    #[test]
    fn depth_patches_satisfy_the_conventions(
        r_obj in 0.5..10.0f64, r_tip in 0.2..3.0f64, theta in -4.0..4.0f64,
        frac in 0.01..1.0f64, n in 1usize..30, prof in profile(),
    ) {
        prop_assume!(n != 2 || prof == PressureProfile::Uniform);
        let depth = frac * (2.0 * r_tip).min(r_obj + r_tip - 1e-3);
        let p = disk_patch_from_depth(r_obj, r_tip, theta, depth, n, prof).unwrap();
        let d = r_obj + r_tip - depth;
        let c = ((r_obj * r_obj + d * d - r_tip * r_tip) / (2.0 * r_obj * d)).clamp(-1.0, 1.0);
        check_disk_patch(&p, r_obj, theta, c.acos())?;
        // Every sample is inside the fingertip (closed disk), the ends on its boundary.
        let tip = Vector2::new(theta.cos(), theta.sin()) * d;
        for q in &p.points {
            prop_assert!((q - tip).norm() <= r_tip * (1.0 + 1e-9));
        }
        if n > 1 && c > -1.0 {
            prop_assert!(((p.points[0] - tip).norm() - r_tip).abs() < 1e-9 * r_tip.max(r_obj));
        }
    }

    #[test]
    fn patches_rotate_with_theta(
        theta in -3.0..3.0f64, alpha in -3.0..3.0f64, n in 1usize..20, prof in profile(),
    ) {
        prop_assume!(n != 2);
        let a = disk_patch_from_depth(3.0, 1.0, theta, 0.3, n, prof).unwrap();
        let b = disk_patch_from_depth(3.0, 1.0, theta + alpha, 0.3, n, prof).unwrap();
        let rot = Rotation2::new(alpha);
        for i in 0..n {
            prop_assert!((rot * a.points[i] - b.points[i]).norm() < 1e-9);
            prop_assert!((rot * a.normals[i] - b.normals[i]).norm() < 1e-9);
            prop_assert!((a.weights[i] - b.weights[i]).abs() < 1e-9);
        }
    }

    #[test]
    fn arc_and_depth_patches_agree_on_geometry(
        theta in -3.0..3.0f64, depth in 0.01..1.5f64, n in 1usize..20,
    ) {
        prop_assume!(n != 2);
        let a = disk_patch_from_depth(3.0, 1.0, theta, depth, n, PressureProfile::Hertz).unwrap();
        let b = disk_patch_from_arc(3.0, theta, a.arc_length, n, PressureProfile::Hertz).unwrap();
        for i in 0..n {
            prop_assert!((a.points[i] - b.points[i]).norm() < 1e-10);
        }
        // Hertz weights depend only on the patch coordinate, not on the fingertip.
        for i in 0..n {
            prop_assert!((a.weights[i] - b.weights[i]).abs() < 1e-12);
        }
    }

    #[test]
    fn parry_generic_path_reproduces_the_disk_path(
        theta in -3.0..3.0f64, depth in 0.02..1.5f64, n in 1usize..12, prof in profile(),
    ) {
        prop_assume!(n != 2);
        let (r_obj, r_tip) = (3.0, 1.0);
        let fast = disk_patch_from_depth(r_obj, r_tip, theta, depth, n, prof).unwrap();
        let d = r_obj + r_tip - depth;
        let tip_pose = Pose::from_translation(Vector::new(theta.cos() * d, theta.sin() * d));
        let generic = convex_patch_planar(
            &Ball::new(r_obj), &Pose::IDENTITY, &Ball::new(r_tip), &tip_pose, n, prof,
        ).unwrap();
        for i in 0..n {
            prop_assert!((fast.points[i] - generic.points[i]).norm() < 1e-8);
            prop_assert!((fast.normals[i] - generic.normals[i]).norm() < 1e-8);
            prop_assert!((fast.weights[i] - generic.weights[i]).abs() < 1e-7);
        }
        prop_assert!((fast.arc_length - generic.arc_length).abs() < 1e-5 * fast.arc_length);
    }
}

#[test]
fn thesis_fingertip_on_the_thesis_cylinder() {
    // R = 3 cm, 20 mm fingertip (r = 1 cm) pressed 2 mm: β from circle–circle intersection.
    let p = disk_patch_from_depth(3.0, 1.0, 0.5, 0.2, 5, PressureProfile::Uniform).unwrap();
    let d: f64 = 3.8;
    let beta = ((9.0 + d * d - 1.0) / (6.0 * d)).acos();
    assert!((p.arc_length - 6.0 * beta).abs() < 1e-12);
    // Uniform weights: every sample stands for an equal share of the arc.
    assert!(p.weights.iter().all(|&w| (w - 0.2).abs() < 1e-15));
}

#[test]
fn two_samples_without_pressure_are_rejected() {
    for prof in [PressureProfile::Hertz, PressureProfile::Winkler] {
        assert!(disk_patch_from_arc(3.0, 0.2, 1.0, 2, prof).is_err());
        assert!(disk_patch_from_depth(3.0, 1.0, 0.2, 0.1, 2, prof).is_err());
    }
    let p = disk_patch_from_arc(3.0, 0.2, 1.0, 2, PressureProfile::Uniform).unwrap();
    assert_eq!(p.weights, vec![0.5, 0.5]);
}

#[test]
fn zero_length_arc_collapses_to_the_centre() {
    for prof in PROFILES {
        let p = disk_patch_from_arc(3.0, 1.0, 0.0, 4, prof).unwrap();
        assert!(p.points.iter().all(|q| (q - p.points[0]).norm() == 0.0));
        assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }
}
