//! Set-of-cones wrenches from patches, checked against force closure and the closed forms.

use nalgebra::{Vector2, Vector3};
use proptest::prelude::*;
use softgrasp_core::patch::{PressureProfile, disk_patch_from_arc, sphere_patch_from_depth};
use softgrasp_core::wrench::{
    set_of_cones_wrenches_planar, set_of_cones_wrenches_spatial, symmetric_grasp_planar,
};
use softgrasp_core::{force_closure_planar, force_closure_spatial};

proptest! {
    #[test]
    fn wrench_rows_are_the_cone_edges_about_the_centre(
        theta in -3.0..3.0f64, s in 0.0..5.0f64, n in 1usize..10, mu in 0.0..2.0f64,
        cx in -1.0..1.0f64, cy in -1.0..1.0f64, l in 0.1..5.0f64,
    ) {
        let p = disk_patch_from_arc(3.0, theta, s, n, PressureProfile::Uniform).unwrap();
        let c = Vector2::new(cx, cy);
        let mut w = Vec::new();
        set_of_cones_wrenches_planar(&[&p], mu, c, l, &mut w).unwrap();
        prop_assert_eq!(w.len(), 2 * n);
        for (i, (q, nm)) in p.points.iter().zip(&p.normals).enumerate() {
            let t = Vector2::new(-nm.y, nm.x);
            for (k, sign) in [1.0, -1.0].into_iter().enumerate() {
                let f = nm + t * (sign * mu);
                let r = q - c;
                let row = Vector3::new(f.x, f.y, (r.x * f.y - r.y * f.x) / l);
                prop_assert!((w[2 * i + k] - row).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn centre_point_model_matches_eq_19(
        theta in 0.0..1.4f64, mu in 0.05..2.0f64,
    ) {
        // n_points = 1: hard point contacts, force closure iff θ < atan μ (eq. 19).
        prop_assume!((theta - mu.atan()).abs() > 1e-6);
        let mut w = Vec::new();
        symmetric_grasp_planar(3.0, theta, 1.0, 1, mu, 3.0, &mut w).unwrap();
        prop_assert_eq!(force_closure_planar(&w), theta < mu.atan());
    }

    #[test]
    fn set_of_cones_matches_the_bottom_point_limit_eq_22(
        theta in 0.0..1.5f64, mu in 0.05..1.5f64, s in 0.05..2.0f64,
    ) {
        // With arc-end samples included, the set of cones is in force closure iff the bottom
        // point's cones still see each other: θ < atan μ + s/(2R) (eq. 22).
        let limit = mu.atan() + s / 6.0;
        prop_assume!((theta - limit).abs() > 1e-6);
        let mut w = Vec::new();
        symmetric_grasp_planar(3.0, theta, s, 9, mu, 3.0, &mut w).unwrap();
        prop_assert_eq!(force_closure_planar(&w), theta < limit);
    }
}

#[test]
fn spatial_soft_patches_on_a_sphere_reach_force_closure() {
    // Two ball fingertips pressed into a sphere at ±x (θ = 0 and π): with friction and
    // distributed patches the grasp resists every wrench; frictionless it cannot.
    let a = sphere_patch_from_depth(3.0, 1.0, 0.0, 0.3, 2, 6, PressureProfile::Uniform).unwrap();
    let b = sphere_patch_from_depth(
        3.0,
        1.0,
        std::f64::consts::PI,
        0.3,
        2,
        6,
        PressureProfile::Uniform,
    )
    .unwrap();
    let mut w = Vec::new();
    set_of_cones_wrenches_spatial(&[&a, &b], 0.5, 8, 0.0, Vector3::zeros(), 3.0, &mut w).unwrap();
    assert_eq!(w.len(), 2 * 13 * 8);
    assert!(force_closure_spatial(&w));
    w.clear();
    set_of_cones_wrenches_spatial(&[&a, &b], 0.0, 8, 0.0, Vector3::zeros(), 3.0, &mut w).unwrap();
    assert!(!force_closure_spatial(&w));
}
