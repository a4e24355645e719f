//! The tolerance at work: sets exactly on the boundary, just inside, just outside, and
//! degenerate sets (flat, one-sided, duplicated, zero, tiny and huge).

use nalgebra::{SVector, Vector3, Vector6};
use softgrasp_core::closure::{
    closure_margin_planar, closure_margin_spatial, force_closure_planar_with_margin,
};
use softgrasp_core::{
    FC_TOL, epsilon_planar, epsilon_spatial, force_closure_planar, force_closure_spatial,
};

/// Unit wrenches whose hull has the origin exactly `t` above its bottom facet: a cross-polytope
/// of radius `sqrt(1 − t²)` in the hyperplane `x_D = −t` (many coplanar points) plus the apex
/// `e_D`. The other facets are far, so the closure margin is exactly `t` for small `t ≥ 0`.
fn bipyramid<const D: usize>(t: f64) -> Vec<SVector<f64, D>> {
    let r = (1.0 - t * t).sqrt();
    let mut w = Vec::new();
    for j in 0..D - 1 {
        for s in [-1.0, 1.0] {
            let mut v = SVector::<f64, D>::zeros();
            v[j] = s * r;
            v[D - 1] = -t;
            w.push(v);
        }
    }
    let mut apex = SVector::<f64, D>::zeros();
    apex[D - 1] = 1.0;
    w.push(apex);
    w
}

/// The band around FC_TOL on the bipyramids, for the kernel's force closure, margin and ε in
/// `D` dimensions.
fn boundary_band<const D: usize>(
    fc: fn(&[SVector<f64, D>]) -> bool,
    margin: fn(&[SVector<f64, D>]) -> f64,
    eps: fn(&[SVector<f64, D>]) -> f64,
) {
    assert!(!fc(&bipyramid::<D>(0.0)), "origin on a facet");
    assert!(!fc(&bipyramid::<D>(-1e-12)));
    assert!(!fc(&bipyramid::<D>(0.5 * FC_TOL)));
    assert!(fc(&bipyramid::<D>(1.01 * FC_TOL)));
    assert!(fc(&bipyramid::<D>(2.0 * FC_TOL)));
    for t in [1e-8, 1e-6, 1e-3, 0.1] {
        let m = margin(&bipyramid::<D>(t));
        assert!((m - t).abs() < 1e-13, "D = {D}, t = {t}: margin {m}");
        assert!((eps(&bipyramid::<D>(t)) - t).abs() < 1e-13);
    }
    assert_eq!(eps(&bipyramid::<D>(0.0)), 0.0);
}

#[test]
fn planar_boundary_band() {
    boundary_band::<3>(force_closure_planar, closure_margin_planar, epsilon_planar);
}

#[test]
fn spatial_boundary_band() {
    boundary_band::<6>(
        force_closure_spatial,
        closure_margin_spatial,
        epsilon_spatial,
    );
}

#[test]
fn margin_is_scale_free() {
    let w = bipyramid::<3>(1e-4);
    for s in [1e-200, 1e-9, 1.0, 1e9, 1e200] {
        let v: Vec<_> = w.iter().map(|x| x * s).collect();
        assert!(
            (closure_margin_planar(&v) - 1e-4).abs() < 1e-13,
            "scale {s}"
        );
        assert!(force_closure_planar(&v));
        assert!((epsilon_planar(&v) / s - 1e-4).abs() < 1e-12, "scale {s}");
    }
}

#[test]
fn degenerate_sets_are_not_force_closure() {
    let e = |i: usize, s: f64| {
        let mut v = Vector3::zeros();
        v[i] = s;
        v
    };
    // Empty, too few, zero wrenches.
    assert!(!force_closure_planar(&[]));
    assert_eq!(epsilon_planar(&[]), 0.0);
    assert!(!force_closure_planar(&[e(0, 1.0), e(1, 1.0), e(2, 1.0)]));
    assert!(!force_closure_planar(&[Vector3::zeros(); 10]));
    // Rank 2: a full ring in the plane z = 0 (the origin is inside the flat hull).
    let ring: Vec<_> = (0..12)
        .map(|k| {
            let a = f64::from(k) * std::f64::consts::TAU / 12.0;
            Vector3::new(a.cos(), a.sin(), 0.0)
        })
        .collect();
    assert!(!force_closure_planar(&ring));
    // One-sided: everything with x > 0.
    let one_sided: Vec<_> = (0..20)
        .map(|k| Vector3::new(1.0, f64::from(k) - 10.0, (f64::from(k) * 0.7).sin()))
        .collect();
    assert!(!force_closure_planar(&one_sided));
    // Duplicates of a non-FC set stay non-FC; zero rows change nothing.
    let mut dup = ring.clone();
    dup.extend_from_slice(&ring);
    dup.push(Vector3::zeros());
    assert!(!force_closure_planar(&dup));
    // Adding ±e_z makes the ring FC; duplicates and zero rows keep it.
    dup.push(e(2, 1.0));
    dup.push(e(2, -1.0));
    assert!(force_closure_planar(&dup));
    // A non-finite entry is never FC (the bindings reject it before).
    let mut bad = dup.clone();
    bad.push(Vector3::new(f64::NAN, 0.0, 0.0));
    assert!(!force_closure_planar(&bad));
    assert_eq!(epsilon_planar(&bad), 0.0);
    // Mixed huge and tiny wrenches: directions alone decide.
    let mixed: Vec<_> = [
        e(0, 1e300),
        e(0, -1e-300),
        e(1, 1e-200),
        e(1, -1e250),
        e(2, 1.0),
        e(2, -1e-100),
    ]
    .to_vec();
    assert!(force_closure_planar(&mixed));
}

#[test]
fn spatial_rank_five_is_not_force_closure() {
    // The cross-polytope of R^5 embedded in R^6 (rank 5), plus duplicates.
    let mut w = Vec::new();
    for j in 0..5 {
        for s in [-1.0, 1.0] {
            let mut v = Vector6::zeros();
            v[j] = s;
            w.push(v);
            w.push(v * 2.0);
        }
    }
    assert!(!force_closure_spatial(&w));
    let mut v = Vector6::zeros();
    v[5] = 1.0;
    w.push(v);
    assert!(
        !force_closure_spatial(&w),
        "one-sided in the sixth direction"
    );
    w.push(-v);
    assert!(force_closure_spatial(&w));
    // Hull vertices ±2e_j (j < 5), ±e_6: facets x·(±½, …, ±½, ±1) = 1 at distance 2/3.
    assert!((epsilon_spatial(&w) - 2.0 / 3.0).abs() < 1e-12);
}

#[test]
fn large_sets_use_the_unpacked_ridge_path_correctly() {
    // 70 000 small interior wrenches first, then the cross-polytope ±e_j (indices ≥ 2^16, too
    // large for the packed keys): the hull, hence ε = 1/√6, is the cross-polytope's.
    let mut w: Vec<Vector6<f64>> = (0..70_000)
        .map(|k| {
            let t = f64::from(k);
            Vector6::new(
                t.sin(),
                (1.3 * t).cos(),
                (0.7 * t).sin(),
                (2.1 * t).cos(),
                (0.3 * t).sin(),
                t.cos(),
            ) * 0.01
        })
        .collect();
    for j in 0..6 {
        for s in [-1.0, 1.0] {
            let mut v = Vector6::zeros();
            v[j] = s;
            w.push(v);
        }
    }
    assert!(force_closure_spatial(&w));
    assert!((epsilon_spatial(&w) - 1.0 / 6f64.sqrt()).abs() < 1e-12);
}

#[test]
fn a_smaller_margin_threshold_accepts_thinner_sets() {
    for t in [2e-13, 1e-11, 5e-10] {
        let w = bipyramid::<3>(t);
        assert!(!force_closure_planar(&w), "{t}: below FC_TOL");
        assert!(force_closure_planar_with_margin(&w, 0.5 * t), "{t}");
        assert!(!force_closure_planar_with_margin(&w, 2.0 * t), "{t}");
    }
    // The default threshold is FC_TOL, and larger thresholds are clamped to it.
    let w = bipyramid::<3>(2.0 * FC_TOL);
    assert!(force_closure_planar_with_margin(&w, 1.0));
    assert!(!force_closure_planar_with_margin(&bipyramid::<3>(0.0), 0.0));
}

#[test]
fn epsilon_survives_a_row_whose_norm_overflows() {
    let far = Vector3::new(-1.49e308, 0.0, 1e308);
    let base = [
        Vector3::new(0.0, 1.0, 0.0),
        Vector3::new(0.0, -1.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.0, 0.0, -1.0),
    ];
    let mut w = base.to_vec();
    w.push(far);
    assert!(force_closure_planar(&w));
    let eps = epsilon_planar(&w);
    // The same set with the far wrench at 1e9 along its direction: ε grows with that length
    // and converges like 1/length, so the two agree to ≈1e-8.
    let dir = far / far.amax();
    let mut near = base.to_vec();
    near.push(dir / dir.norm() * 1e9);
    let reference = epsilon_planar(&near);
    assert!(eps.is_finite() && eps > 0.0);
    assert!((eps - reference).abs() < 1e-7, "{eps} vs {reference}");
}
