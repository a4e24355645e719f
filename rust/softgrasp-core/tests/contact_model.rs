//! Invariants of the soft-contact models (proptest): torsion and limit surfaces do not depend
//! on where the patch is or how it is turned, scale with μN, and stay within their bounds.

use nalgebra::{Rotation3, Vector3};
use proptest::prelude::*;
use softgrasp_core::contact_model::{limit_surface, max_torsion};
use softgrasp_core::patch::{
    PressureProfile, SpatialPatch, cylinder_patch_from_depth, sphere_patch_from_depth,
};

const PROFILES: [PressureProfile; 3] = [
    PressureProfile::Uniform,
    PressureProfile::Hertz,
    PressureProfile::Winkler,
];

fn moved(p: &SpatialPatch, rot: &Rotation3<f64>, shift: Vector3<f64>) -> SpatialPatch {
    SpatialPatch {
        points: p.points.iter().map(|x| rot * x + shift).collect(),
        normals: p.normals.iter().map(|n| rot * n).collect(),
        weights: p.weights.clone(),
        area: p.area,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn torsion_is_invariant_and_scales_with_mu_n(
        depth in 0.02..0.8f64, theta in -3.0..3.0f64, k in 0usize..3, cyl in any::<bool>(),
        axis in prop::array::uniform3(-1.0..1.0f64), angle in -3.0..3.0f64,
        shift in prop::array::uniform3(-10.0..10.0f64),
        mu in 0.05..1.5f64, n in 0.01..100.0f64,
    ) {
        let p = if cyl {
            cylinder_patch_from_depth(3.0, 5.0, 1.0, theta, depth, 9, 5, PROFILES[k]).unwrap()
        } else {
            sphere_patch_from_depth(3.0, 1.0, theta, depth, 4, 8, PROFILES[k]).unwrap()
        };
        let t = max_torsion(&p, mu, n).unwrap();
        let axis = Vector3::from(axis);
        prop_assume!(axis.norm() > 1e-3);
        let rot = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle);
        let q = moved(&p, &rot, Vector3::from(shift));
        let tq = max_torsion(&q, mu, n).unwrap();
        prop_assert!((t.tau_max - tq.tau_max).abs() <= 1e-9 * t.tau_max, "{} {}", t.tau_max, tq.tau_max);
        // Linear in μN (so monotone in both), bounded by μN × the largest lever.
        let t2 = max_torsion(&p, 2.0 * mu, 3.0 * n).unwrap();
        prop_assert!((t2.tau_max / t.tau_max - 6.0).abs() < 1e-9);
        let reach = p.points.iter().map(|x| (x - t.frame.centre).norm()).fold(0.0, f64::max);
        prop_assert!(t.tau_max > 0.0 && t.tau_max <= mu * n * reach * (1.0 + 1e-12));
        // The limit surface's fit is invariant too.
        let a = limit_surface(&p, mu, n, 32).unwrap();
        let b = limit_surface(&q, mu, n, 32).unwrap();
        prop_assert!((a.torque_max / b.torque_max - 1.0).abs() < 1e-7);
        prop_assert!((a.force_max / b.force_max - 1.0).abs() < 1e-7);
        prop_assert!((a.fit_error - b.fit_error).abs() < 1e-7);
        // Every sample's force is within Coulomb's μN.
        for s in &a.samples {
            prop_assert!(s[0].hypot(s[1]) <= mu * n * (1.0 + 1e-12));
        }
    }
}
