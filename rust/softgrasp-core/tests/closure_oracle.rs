//! The rigorous test and ε against a brute-force facet enumeration on tiny random sets.

#[path = "closure_common/mod.rs"]
mod common;

use common::{brute_depth, directions, orthogonal};
use nalgebra::{SVector, Vector3, Vector6};
use proptest::prelude::*;
use softgrasp_core::closure::closure_and_epsilon_spatial;
use softgrasp_core::{
    FC_TOL, epsilon_planar, epsilon_spatial, force_closure_planar, force_closure_spatial,
};

/// Outside this band around FC_TOL the answer must match the oracle exactly.
const BAND: f64 = 1e-10;

fn vecs<const D: usize>(
    k: std::ops::Range<usize>,
    bias: f64,
) -> impl Strategy<Value = Vec<SVector<f64, D>>> {
    prop::collection::vec(prop::collection::vec(-1.0..1.0f64, D), k).prop_map(move |rows| {
        rows.into_iter()
            .map(|r| {
                let mut v = SVector::<f64, D>::from_column_slice(&r);
                v[0] += bias;
                v
            })
            .collect()
    })
}

/// [`check`] of the kernel (`fc`, `eps`) on `w` and on `w` biased by `bias` along the first
/// axis, as [`vecs`] biases its rows.
fn check_as_is_and_biased<const D: usize>(
    w: &[SVector<f64, D>],
    bias: f64,
    fc: fn(&[SVector<f64, D>]) -> bool,
    eps: fn(&[SVector<f64, D>]) -> f64,
) -> Result<(), TestCaseError> {
    let mut biased = w.to_vec();
    biased.iter_mut().for_each(|v| v[0] += bias);
    for w in [w, &biased] {
        check(w, fc(w), eps(w))?;
    }
    Ok(())
}

fn check<const D: usize>(w: &[SVector<f64, D>], fc: bool, eps: f64) -> Result<(), TestCaseError> {
    let m = brute_depth(&directions(w)).unwrap_or(f64::NEG_INFINITY);
    if (m - FC_TOL).abs() > BAND {
        prop_assert_eq!(fc, m > FC_TOL, "margin {}", m);
    }
    if fc {
        let e = brute_depth(w).unwrap();
        let scale = w.iter().map(|p| p.norm()).fold(0.0, f64::max);
        prop_assert!(
            (eps - e).abs() <= 1e-11 * scale,
            "eps {} vs brute {}",
            eps,
            e
        );
    } else {
        prop_assert_eq!(eps, 0.0);
    }
    Ok(())
}

/// A spatial wrench set of two contact patches, as the generators of an elastic patch are:
/// each patch's rows lie on a random 3-flat (near the origin) up to a thickness `10^t`,
/// `t ∈ [−14, −11]`, so a new hull vertex is within rounding of many facets' planes at once.
fn patch_set() -> impl Strategy<Value = Vec<Vector6<f64>>> {
    let patch = (
        prop::collection::vec(-1.0..1.0f64, 36),
        prop::collection::vec(-0.05..0.05f64, 6),
        prop::collection::vec(prop::collection::vec(-1.0..1.0f64, 6), 8..12),
        -14.0..-11.0f64,
    )
        .prop_map(|(seed, centre, coef, t)| {
            let q = orthogonal::<6>(&seed);
            let centre = Vector6::from_column_slice(&centre);
            coef.iter()
                .map(|c| {
                    let thick = if c[5] < 0.0 { -1.0 } else { 1.0 } * 10f64.powf(t);
                    let mut x = centre;
                    for j in 0..6 {
                        let a = if j < 3 { c[j] } else { thick * c[j - 3] };
                        x += q.column(j) * a;
                    }
                    x
                })
                .collect::<Vec<_>>()
        });
    (patch.clone(), patch).prop_map(|(mut a, b)| {
        a.extend(b);
        a
    })
}

/// The duck's elastic-patch sets of `tests/closure/patch_sets_duck.txt` (name, rows).
fn duck_patch_sets() -> Vec<(String, Vec<Vector6<f64>>)> {
    read_sets(include_str!("../../../tests/closure/patch_sets_duck.txt"))
}

/// Named 6-D wrench sets in the format of `tests/closure/patch_sets_duck.txt`.
fn read_sets(text: &str) -> Vec<(String, Vec<Vector6<f64>>)> {
    let mut sets: Vec<(String, Vec<Vector6<f64>>)> = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        if let Some(name) = line.strip_prefix("set ") {
            sets.push((name.to_owned(), Vec::new()));
        } else {
            let row: Vec<f64> = line
                .split_whitespace()
                .map(|x| x.parse().unwrap())
                .collect();
            sets.last_mut()
                .unwrap()
                .1
                .push(Vector6::from_column_slice(&row));
        }
    }
    sets
}

/// The four cone-edge wrenches (eq. 8) of two planar point contacts.
fn two_contact_wrenches(p: [[f64; 2]; 2], n: [[f64; 2]; 2], mu: f64) -> Vec<Vector3<f64>> {
    let mut w = Vec::new();
    for (p, n) in p.iter().zip(&n) {
        let len = n[0].hypot(n[1]);
        let (nx, ny) = (n[0] / len, n[1] / len);
        for s in [-1.0, 1.0] {
            let (fx, fy) = (nx - s * mu * ny, ny + s * mu * nx);
            w.push(Vector3::new(fx, fy, p[0] * fy - p[1] * fx));
        }
    }
    w
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn nguyen_matches_the_hull_test(
        c in prop::collection::vec(-2.0..2.0f64, 8), mu in 0.01..2.0f64
    ) {
        let (p1, n1, p2, n2) = ([c[0], c[1]], [c[2], c[3]], [c[4], c[5]], [c[6], c[7]]);
        prop_assume!(n1[0].hypot(n1[1]) > 0.1 && n2[0].hypot(n2[1]) > 0.1);
        prop_assume!((p1[0] - p2[0]).hypot(p1[1] - p2[1]) > 0.1);
        let w = two_contact_wrenches([p1, p2], [n1, n2], mu);
        let m = brute_depth(&directions(&w)).unwrap_or(f64::NEG_INFINITY);
        prop_assume!((m - FC_TOL).abs() > 1e-8);
        let ng = softgrasp_core::closure::nguyen_two_contacts_xy(p1, n1, p2, n2, mu).unwrap();
        prop_assert_eq!(ng, force_closure_planar(&w));
        prop_assert_eq!(ng, m > FC_TOL);
    }

    #[test]
    fn planar_matches_facet_enumeration(w in vecs::<3>(3..11, 0.0)) {
        check_as_is_and_biased(&w, 0.6, force_closure_planar, epsilon_planar)?;
    }

    #[test]
    fn spatial_matches_facet_enumeration(w in vecs::<6>(7..11, 0.0)) {
        check_as_is_and_biased(&w, 0.3, force_closure_spatial, epsilon_spatial)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Near-flat patches used to break the expanding polytope (a horizon that is not a
    /// closed manifold), leaving ε at an unconverged lower bound.
    #[test]
    fn spatial_patch_sets_match(w in patch_set()) {
        let fc = force_closure_spatial(&w);
        check(&w, fc, epsilon_spatial(&w))?;
    }
}

/// A planar near-flat patch set (`patch_sets(default_rng(1707), 3, 20)[10]` of
/// tests/closure/test_closure_oracles.py): a new vertex within rounding of a ridge made a
/// sliver whose plane through its vertices cut the hull, and ε came out 0.
const PLANAR_SLIVER: [[f64; 3]; 14] = [
    [0.507676837862471, -1.8844969023573757, 0.6701618207865234],
    [-0.3783265292469665, 1.4501051089552233, -0.5439299898510371],
    [
        -0.0038512335579946985,
        0.04071309020421438,
        -0.030785901849425017,
    ],
    [
        0.12052527175267541,
        -0.42739590369548613,
        0.13964741944422293,
    ],
    [-1.129849487982739, 0.4982899166539393, 0.6940869925407579],
    [-1.0223565611676473, 0.44199123165027543, 0.6238262315870727],
    [-1.044822044394213, 0.4537573747919916, 0.6385103786603709],
    [-0.9181346717986832, 0.38740573013011576, 0.5557035236837882],
    [
        -0.5023612533204417,
        0.16964724672710105,
        0.28394092839368673,
    ],
    [
        0.09738020869436646,
        0.04449854331637608,
        -0.01124807974203074,
    ],
    [
        -0.2185647511939087,
        0.20827643018915243,
        -0.12881983147591805,
    ],
    [-1.3145829506090605, 0.7764245808504364, -0.53667814857281],
    [1.3810571028835616, -0.6209271347044643, 0.466443164848441],
    [
        -0.5289627753954969,
        0.36917892572028044,
        -0.24432741688352655,
    ],
];

#[test]
fn a_planar_patch_set_with_a_sliver_has_the_facet_enumeration_epsilon() {
    let w: Vec<Vector3<f64>> = PLANAR_SLIVER.iter().map(|r| Vector3::from(*r)).collect();
    assert!(force_closure_planar(&w));
    let (eps, brute) = (epsilon_planar(&w), brute_depth(&w).unwrap());
    // The oracle's own tolerance, as in `check` (it takes planes with points up to 1e-12 beyond
    // for facets); tests/closure checks this set against exact rational arithmetic to 1e-12.
    let scale = w.iter().map(|p| p.norm()).fold(0.0, f64::max);
    assert!(
        (eps - brute).abs() <= 1e-11 * scale,
        "eps {eps} vs brute {brute}"
    );
}

#[test]
fn the_ducks_patch_sets_have_the_facet_enumeration_epsilon_in_both_frames() {
    let sets = duck_patch_sets();
    assert_eq!(sets.len(), 4);
    for (name, w) in &sets {
        assert_eq!(w.len(), 20, "{name}");
        let eps = epsilon_spatial(w);
        let brute = brute_depth(w).unwrap();
        assert!(
            (eps - brute).abs() <= 1e-12 * brute,
            "{name}: eps {eps} vs brute {brute}"
        );
        assert_eq!(closure_and_epsilon_spatial(w), (true, eps), "{name}");
    }
    // The two frames of one grasp: the same ε up to rounding.
    for pair in sets.chunks(2) {
        let (a, b) = (epsilon_spatial(&pair[0].1), epsilon_spatial(&pair[1].1));
        assert!((a - b).abs() <= 1e-12 * a, "{}: {a} vs {b}", pair[1].0);
    }
}

#[test]
fn patch_sets_whose_first_hull_step_is_degenerate_have_the_facet_enumeration_epsilon() {
    let sets = read_sets(include_str!(
        "../../../tests/closure/patch_sets_degenerate.txt"
    ));
    assert_eq!(sets.len(), 2);
    for (name, w) in &sets {
        let brute = brute_depth(w).unwrap();
        assert!(brute > 1e-3, "{name}: brute {brute}");
        let eps = epsilon_spatial(w);
        assert!(
            (eps - brute).abs() <= 1e-12 * brute,
            "{name}: eps {eps} vs brute {brute}"
        );
        assert_eq!(closure_and_epsilon_spatial(w), (true, eps), "{name}");
        assert!(force_closure_spatial(w), "{name}");
    }
}

#[test]
fn planar_two_point_contacts_agree_with_nguyen() {
    // P1 of force_closure_baselines.md: contacts at ±a on a disk of radius 3, edges n ± μ t.
    let r = 3.0;
    for ia in 1..60 {
        let a = f64::from(ia) * 1.5f64.to_radians();
        for im in 1..40 {
            let mu = f64::from(im) * 0.05;
            let mut w = Vec::new();
            for p in [
                nalgebra::Vector2::new(-r * a.cos(), r * a.sin()),
                nalgebra::Vector2::new(r * a.cos(), r * a.sin()),
            ] {
                let n = -p / r;
                let t = nalgebra::Vector2::new(-n.y, n.x);
                for s in [-1.0, 1.0] {
                    let f = n + t * (s * mu);
                    w.push(Vector3::new(f.x, f.y, p.x * f.y - p.y * f.x));
                }
            }
            let p1 = nalgebra::Vector2::new(-r * a.cos(), r * a.sin());
            let p2 = nalgebra::Vector2::new(r * a.cos(), r * a.sin());
            let ng = softgrasp_core::nguyen_two_contacts(p1, -p1 / r, p2, -p2 / r, mu).unwrap();
            if (a - mu.atan()).abs() > 1e-6 {
                assert_eq!(force_closure_planar(&w), ng, "a = {a}, mu = {mu}");
                assert_eq!(ng, a < mu.atan());
            }
        }
    }
}

#[test]
fn spatial_hard_contacts_are_never_force_closure_but_soft_ones_can_be() {
    // P3: two contacts in the z = 0 section of a cylinder (R = 3), 8-edge pyramids; soft adds ±γn.
    let r = 3.0;
    let (a, mu) = (0.3f64, 0.5f64);
    let mut hard = Vec::new();
    let mut soft = Vec::new();
    for p in [
        Vector3::new(-r * a.cos(), r * a.sin(), 0.0),
        Vector3::new(r * a.cos(), r * a.sin(), 0.0),
    ] {
        let n = -p / r;
        let z = Vector3::z();
        let b = n.cross(&z);
        for j in 0..8 {
            let phi = f64::from(j) * std::f64::consts::TAU / 8.0;
            let f = n + (z * phi.cos() + b * phi.sin()) * mu;
            let w = Vector6::new(f.x, f.y, f.z, 0.0, 0.0, 0.0);
            let t = p.cross(&f);
            let w = Vector6::new(w[0], w[1], w[2], t.x, t.y, t.z);
            hard.push(w);
            soft.push(w);
        }
        let gamma = std::f64::consts::PI * 0.25 * mu;
        for s in [-1.0, 1.0] {
            soft.push(Vector6::new(
                0.0,
                0.0,
                0.0,
                s * gamma * n.x,
                s * gamma * n.y,
                s * gamma * n.z,
            ));
        }
    }
    assert!(!force_closure_spatial(&hard));
    assert_eq!(epsilon_spatial(&hard), 0.0);
    assert!(force_closure_spatial(&soft));
    assert!(epsilon_spatial(&soft) > 0.0);
}
