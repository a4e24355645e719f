//! Spatial contact patches vs closed forms (sphere cap, cylinder-side patch) and parry.

use nalgebra::Vector3;
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::{Ray, RayCast};
use parry3d_f64::shape::{Ball, Cylinder};
use proptest::prelude::*;
use softgrasp_core::patch::{
    PressureProfile, cylinder_patch_extent, cylinder_patch_from_depth, sphere_patch_from_depth,
};
use std::f64::consts::{FRAC_PI_2, PI};

const PROFILES: [PressureProfile; 3] = [
    PressureProfile::Uniform,
    PressureProfile::Hertz,
    PressureProfile::Winkler,
];

/// Outward normal of a parry shape at `p`, from a ray cast towards `p` from outside.
fn parry_normal(
    shape: &dyn RayCast,
    pose: &Pose,
    p: &Vector3<f64>,
    out: &Vector3<f64>,
) -> Vector3<f64> {
    let from = p + out * 0.5;
    let ray = Ray::new(
        Vector::new(from.x, from.y, from.z),
        Vector::new(-out.x, -out.y, -out.z),
    );
    let hit = shape
        .cast_ray_and_get_normal(pose, &ray, 10.0, true)
        .expect("ray hits the object");
    Vector3::new(hit.normal.x, hit.normal.y, hit.normal.z)
}

proptest! {
    #[test]
    fn sphere_cap_matches_closed_form(
        r_obj in 0.5..8.0f64, r_tip in 0.2..3.0f64, theta in -3.0..3.0f64, frac in 0.01..1.0f64,
        rings in 0usize..6, sectors in 1usize..10, k in 0usize..3,
    ) {
        let depth = frac * (2.0 * r_tip).min(r_obj + r_tip - 1e-3);
        let p = sphere_patch_from_depth(r_obj, r_tip, theta, depth, rings, sectors, PROFILES[k]).unwrap();
        let d = r_obj + r_tip - depth;
        let cos_a = ((r_obj * r_obj + d * d - r_tip * r_tip) / (2.0 * r_obj * d)).clamp(-1.0, 1.0);
        prop_assert!((p.area - 2.0 * PI * r_obj * r_obj * (1.0 - cos_a)).abs() < 1e-9 * r_obj * r_obj);
        prop_assert_eq!(p.len(), 1 + rings * sectors);
        prop_assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        let u = Vector3::new(theta.cos(), theta.sin(), 0.0);
        let tip = u * d;
        let object = Ball::new(r_obj);
        for (q, n) in p.points.iter().zip(&p.normals) {
            prop_assert!((q.norm() - r_obj).abs() < 1e-10 * r_obj);
            prop_assert!((q - tip).norm() <= r_tip * (1.0 + 1e-9));
            // Normal points into the object and agrees with parry's.
            let pn = parry_normal(&object, &Pose::IDENTITY, q, &(-n));
            prop_assert!((pn + n).norm() < 1e-9);
            // Polar angle about the contact axis is at most α.
            prop_assert!((q / r_obj).dot(&u) >= cos_a - 1e-12);
        }
        // The centre sample is the contact point.
        prop_assert!((p.points[0] - u * r_obj).norm() < 1e-12 * r_obj);
    }

    #[test]
    fn cylinder_patch_matches_closed_form(
        theta in -3.0..3.0f64, depth in 0.02..1.5f64, n_angle in 1usize..12,
        n_axial in 1usize..8, k in 0usize..3,
    ) {
        let (r_obj, r_tip, h) = (3.0, 1.0, 4.0);
        let result = cylinder_patch_from_depth(r_obj, h, r_tip, theta, depth, n_angle, n_axial, PROFILES[k]);
        // With 2 columns or 2 rows every sample is on the patch's edge, where Hertz and
        // Winkler pressures vanish; the consistent loads ∫ p L_i dA still share the force.
        let p = result.unwrap();
        prop_assert!(p.weights.iter().all(|&w| w >= 0.0));
        let d = r_obj + r_tip - depth;
        let ext = cylinder_patch_extent(r_obj, r_tip, depth).unwrap();
        let cos_psi = (r_obj * r_obj + d * d - r_tip * r_tip) / (2.0 * r_obj * d);
        prop_assert!((ext.half_angle - cos_psi.acos()).abs() < 1e-12);
        prop_assert!((ext.half_height - (2.0 * r_tip * depth - depth * depth).sqrt()).abs() < 1e-12);
        let expected = if n_angle == 1 { n_axial } else if n_angle == 2 { 2 } else { 2 + (n_angle - 2) * n_axial };
        prop_assert_eq!(p.len(), expected);
        prop_assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        let tip = Vector3::new(theta.cos(), theta.sin(), 0.0) * d;
        let object = Cylinder::new(h, r_obj);
        let pose = Pose::rotation(Vector::new(FRAC_PI_2, 0.0, 0.0));
        for (q, n) in p.points.iter().zip(&p.normals) {
            prop_assert!(((q.x * q.x + q.y * q.y).sqrt() - r_obj).abs() < 1e-10);
            prop_assert!((q - tip).norm() <= r_tip * (1.0 + 1e-9));
            prop_assert!(q.z.abs() <= ext.half_height + 1e-12);
            let pn = parry_normal(&object, &pose, q, &(-n));
            prop_assert!((pn + n).norm() < 1e-9, "{:?} vs {:?}", pn, n);
        }
        if n_angle > 1 {
            // The end columns are the patch's angular ends, on the fingertip's boundary.
            let a = q_angle(&p.points[0]) - theta;
            prop_assert!((wrap(a) + ext.half_angle).abs() < 1e-9);
            prop_assert!(((p.points[0] - tip).norm() - r_tip).abs() < 1e-9);
        }
    }
}

fn q_angle(q: &Vector3<f64>) -> f64 {
    q.y.atan2(q.x)
}

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(2.0 * PI) - PI
}

#[test]
fn cylinder_area_matches_quadrature_of_the_closed_form() {
    // ∫ 2R z_h(ψ) dψ by a fine midpoint rule on the uniform ψ grid (independent of the
    // kernel's clustered Simpson rule).
    let (r_obj, r_tip, depth) = (3.0, 1.0, 0.5);
    let p = cylinder_patch_from_depth(
        r_obj,
        5.0,
        r_tip,
        0.3,
        depth,
        5,
        5,
        PressureProfile::Uniform,
    )
    .unwrap();
    let d: f64 = r_obj + r_tip - depth;
    let psi_max = ((r_obj * r_obj + d * d - r_tip * r_tip) / (2.0 * r_obj * d)).acos();
    let m = 2_000_000;
    let h = 2.0 * psi_max / m as f64;
    let area: f64 = (0..m)
        .map(|i| {
            let psi = -psi_max + (i as f64 + 0.5) * h;
            let zh2 = r_tip * r_tip - r_obj * r_obj - d * d + 2.0 * r_obj * d * psi.cos();
            2.0 * r_obj * zh2.max(0.0).sqrt() * h
        })
        .sum();
    assert!((p.area - area).abs() < 1e-7 * area, "{} vs {area}", p.area);
    // Small indentations: close to the ellipse of semi-axes (Rψ_max, z_max).
    let ext = cylinder_patch_extent(r_obj, r_tip, 0.01).unwrap();
    let small =
        cylinder_patch_from_depth(r_obj, 5.0, r_tip, 0.0, 0.01, 3, 3, PressureProfile::Uniform)
            .unwrap();
    let ellipse = PI * r_obj * ext.half_angle * ext.half_height;
    assert!((small.area - ellipse).abs() < 0.01 * ellipse);
}

#[test]
fn spatial_patches_reject_bad_input() {
    let u = PressureProfile::Uniform;
    assert!(sphere_patch_from_depth(3.0, 1.0, 0.0, 2.5, 2, 4, u).is_err());
    assert!(sphere_patch_from_depth(3.0, 1.0, 0.0, 0.1, 2, 0, u).is_err());
    assert!(sphere_patch_from_depth(-3.0, 1.0, 0.0, 0.1, 2, 4, u).is_err());
    assert!(cylinder_patch_from_depth(3.0, 5.0, 1.0, f64::NAN, 0.1, 3, 3, u).is_err());
    assert!(cylinder_patch_from_depth(3.0, 5.0, 1.0, 0.0, 0.1, 0, 3, u).is_err());
    assert!(cylinder_patch_from_depth(3.0, 5.0, 1.0, 0.0, 0.1, 3, 0, u).is_err());
    // A big fingertip enclosing the whole cross-section of a thin cylinder.
    assert!(cylinder_patch_from_depth(0.2, 5.0, 1.0, 0.0, 1.1, 3, 3, u).is_err());
}
