//! Invariants of the rigorous test and ε: rotation, scaling, duplicates, adding wrenches.

#[path = "closure_common/mod.rs"]
mod common;

use common::orthogonal;
use nalgebra::{SVector, Vector3};
use proptest::prelude::*;
use softgrasp_core::closure::{closure_margin_planar, closure_margin_spatial};
use softgrasp_core::{
    FC_TOL, epsilon_planar, epsilon_spatial, force_closure_planar, force_closure_spatial,
};

fn rows<const D: usize>(k: std::ops::Range<usize>) -> impl Strategy<Value = Vec<SVector<f64, D>>> {
    prop::collection::vec(prop::collection::vec(-1.0..1.0f64, D), k).prop_map(|r| {
        r.into_iter()
            .map(|v| SVector::<f64, D>::from_column_slice(&v))
            .collect()
    })
}

/// Far enough from the tolerance that rounding cannot flip the answer.
fn clear(m: f64) -> bool {
    (m - FC_TOL).abs() > 1e-10 && m > 2e-10 || m == 0.0
}

/// The kernel's force closure, closure margin and ε in `D` dimensions.
type Kernel<const D: usize> = (
    fn(&[SVector<f64, D>]) -> bool,
    fn(&[SVector<f64, D>]) -> f64,
    fn(&[SVector<f64, D>]) -> f64,
);

const PLANAR: Kernel<3> = (force_closure_planar, closure_margin_planar, epsilon_planar);
const SPATIAL: Kernel<6> = (
    force_closure_spatial,
    closure_margin_spatial,
    epsilon_spatial,
);

/// Rotating wrench space by the orthogonal matrix from `seed` and scaling by `10^s` keeps
/// force closure (away from the tolerance) and the margin, and scales ε.
fn rotation_and_scaling_invariance<const D: usize>(
    w: &[SVector<f64, D>],
    seed: &[f64],
    s: f64,
    (fc, margin, eps): Kernel<D>,
) -> Result<(), TestCaseError> {
    let q = orthogonal::<D>(seed);
    let scale = 10f64.powf(s);
    let v: Vec<SVector<f64, D>> = w.iter().map(|x| q * x * scale).collect();
    let m = margin(w);
    if clear(m) {
        prop_assert_eq!(fc(w), fc(&v));
    }
    let (e, f) = (eps(w), eps(&v));
    prop_assert!(
        (f - e * scale).abs() <= 1e-10 * scale,
        "{} vs {}",
        e * scale,
        f
    );
    prop_assert!((margin(&v) - m).abs() <= 1e-11);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// One rotation seed serves both spaces: the planar matrix takes its first 9 entries.
    #[test]
    fn rotation_and_scaling_invariance_in_the_plane_and_in_space(
        w in rows::<3>(4..40),
        w6 in rows::<6>(7..24),
        seed in prop::collection::vec(-1.0..1.0f64, 36),
        s in -8.0..8.0f64,
    ) {
        rotation_and_scaling_invariance(&w, &seed[..9], s, PLANAR)?;
        rotation_and_scaling_invariance(&w6, &seed, s, SPATIAL)?;
    }

    #[test]
    fn row_order_does_not_matter(
        (w, v) in rows::<3>(4..40).prop_flat_map(|w| (Just(w.clone()), Just(w).prop_shuffle())),
        (w6, v6) in rows::<6>(7..24).prop_flat_map(|w| (Just(w.clone()), Just(w).prop_shuffle())),
    ) {
        // The hull is grown in another order (another simplex, other facets on the way): the
        // answers agree to rounding.
        if clear(closure_margin_planar(&w)) {
            prop_assert_eq!(force_closure_planar(&w), force_closure_planar(&v));
        }
        if clear(closure_margin_spatial(&w6)) {
            prop_assert_eq!(force_closure_spatial(&w6), force_closure_spatial(&v6));
        }
        let (e, f) = (epsilon_planar(&w), epsilon_planar(&v));
        prop_assert!((e - f).abs() <= 1e-14, "{} vs {}", e, f);
        let (e, f) = (epsilon_spatial(&w6), epsilon_spatial(&v6));
        prop_assert!((e - f).abs() <= 1e-14, "{} vs {}", e, f);
    }

    #[test]
    fn per_wrench_scaling_and_duplicates_keep_force_closure(
        w in rows::<3>(4..30), k in prop::collection::vec(1e-6..1e6f64, 30)
    ) {
        let mut v: Vec<Vector3<f64>> = w.iter().zip(&k).map(|(x, s)| x * *s).collect();
        v.extend_from_slice(&w[..w.len() / 2]);
        v.push(Vector3::zeros());
        if clear(closure_margin_planar(&w)) {
            prop_assert_eq!(force_closure_planar(&w), force_closure_planar(&v));
        }
    }

    #[test]
    fn adding_wrenches_never_destroys_closure_and_eps_is_monotone(
        w in rows::<3>(4..20), extra in rows::<3>(1..10)
    ) {
        let mut v = w.clone();
        v.extend_from_slice(&extra);
        if force_closure_planar(&w) {
            prop_assert!(force_closure_planar(&v));
        }
        prop_assert!(epsilon_planar(&v) >= epsilon_planar(&w) - 1e-12);
        prop_assert!(closure_margin_planar(&v) >= closure_margin_planar(&w) - 1e-12);
    }

    #[test]
    fn spatial_adding_wrenches_is_monotone(w in rows::<6>(7..14), extra in rows::<6>(1..8)) {
        let mut v = w.clone();
        v.extend_from_slice(&extra);
        if force_closure_spatial(&w) {
            prop_assert!(force_closure_spatial(&v));
        }
        prop_assert!(epsilon_spatial(&v) >= epsilon_spatial(&w) - 1e-12);
    }

    #[test]
    fn results_do_not_depend_on_the_thread(w in rows::<6>(7..20)) {
        let here = (force_closure_spatial(&w), epsilon_spatial(&w).to_bits());
        let w2 = w.clone();
        let there = std::thread::spawn(move || (force_closure_spatial(&w2), epsilon_spatial(&w2).to_bits()))
            .join()
            .unwrap();
        prop_assert_eq!(here, there);
    }
}
