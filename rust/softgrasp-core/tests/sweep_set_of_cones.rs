//! Set-of-cones sweeps and θ_max maps: per-cell agreement with the wrench and closure kernels,
//! bit-identical output for any thread count, and the interval assumption of the bisection.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::Vector2;
use softgrasp_core::closure::force_closure_planar;
use softgrasp_core::patch::{PressureProfile, disk_patch_from_arc};
use softgrasp_core::sweep::{
    Grid, MU_MAX, SetOfCones, SetOfConesThetaMax, SweepOptions, check_mu_supported, min_theta_tol,
    sweep, theta_max_map,
};
use softgrasp_core::wrench::{set_of_cones_wrenches_planar, symmetric_grasp_planar};
use softgrasp_core::{Cones, theta_max_symmetric};

fn axis(n: usize, lo: f64, hi: f64) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect()
}

/// A grid on a disk of radius 3: `n_theta` angles over `[0, π/2]`, `n_mu` friction
/// coefficients over `[0, mu_max]`, `n_s` arc lengths over `[0, s_max]`.
fn grid(n_theta: usize, (n_mu, mu_max): (usize, f64), (n_s, s_max): (usize, f64)) -> Grid {
    let theta = axis(n_theta, 0.0, FRAC_PI_2);
    Grid::new(theta, axis(n_mu, 0.0, mu_max), axis(n_s, 0.0, s_max), 3.0).unwrap()
}

fn threads(n: usize) -> SweepOptions {
    SweepOptions {
        n_threads: Some(n),
        ..Default::default()
    }
}

fn per_cell(theta: f64, mu: f64, s: f64, r: f64, n: usize) -> bool {
    let mut w = Vec::new();
    symmetric_grasp_planar(r, theta, s, n, mu, r, &mut w).unwrap();
    force_closure_planar(&w)
}

#[test]
fn reused_patches_give_the_kernels_wrenches_bit_for_bit() {
    for (theta, s, n, mu) in [(0.3, 0.4, 8, 0.8), (1.2, 1.0, 5, 0.05), (0.0, 0.0, 2, 1.5)] {
        let mut fast = Vec::new();
        symmetric_grasp_planar(3.0, theta, s, n, mu, 3.0, &mut fast).unwrap();
        let right = disk_patch_from_arc(3.0, theta, s, n, PressureProfile::Uniform).unwrap();
        let left = disk_patch_from_arc(3.0, PI - theta, s, n, PressureProfile::Uniform).unwrap();
        let mut reused = Vec::new();
        set_of_cones_wrenches_planar(&[&right, &left], mu, Vector2::zeros(), 3.0, &mut reused)
            .unwrap();
        assert_eq!(fast, reused);
    }
}

#[test]
fn sweep_equals_per_cell_kernel_calls() {
    let g = grid(31, (17, 1.5), (7, 1.0));
    let [nt, nm, ns] = g.shape();
    for n in [2, 8] {
        let fc = sweep(&SetOfCones::new(n).unwrap(), &g, &SweepOptions::default()).unwrap();
        assert!(fc.iter().any(|&x| x) && fc.iter().any(|&x| !x));
        for i in 0..nt {
            for j in 0..nm {
                for k in 0..ns {
                    let want = per_cell(g.theta[i], g.mu[j], g.arc_length[k], 3.0, n);
                    assert_eq!(fc[(i * nm + j) * ns + k], want, "cell {i} {j} {k}, n = {n}");
                }
            }
        }
    }
}

#[test]
fn sweep_is_identical_for_one_two_and_four_threads() {
    let g = grid(46, (40, 1.5), (11, 1.0));
    let m = SetOfCones::new(8).unwrap();
    let one = sweep(&m, &g, &threads(1)).unwrap();
    assert_eq!(sweep(&m, &g, &threads(2)).unwrap(), one);
    assert_eq!(sweep(&m, &g, &threads(4)).unwrap(), one);
}

#[test]
fn force_closure_in_theta_is_an_interval_from_zero() {
    // The bisection's assumption, on a coarse scan of the thesis's range (and beyond).
    let g = grid(181, (31, 2.0), (11, 2.0));
    let fc = sweep(&SetOfCones::new(8).unwrap(), &g, &SweepOptions::default()).unwrap();
    let [nt, nm, ns] = g.shape();
    for j in 0..nm {
        for k in 0..ns {
            let column: Vec<bool> = (0..nt).map(|i| fc[(i * nm + j) * ns + k]).collect();
            let first_out = column.iter().position(|&x| !x).unwrap_or(nt);
            assert!(
                column[first_out..].iter().all(|&x| !x),
                "mu {} s {}",
                g.mu[j],
                g.arc_length[k]
            );
            if g.mu[j] > 0.0 {
                assert!(column[0], "theta = 0 holds for mu > 0");
            }
        }
    }
}

#[test]
fn theta_max_map_brackets_the_rigorous_limit() {
    let mu = axis(23, 0.0, 1.5);
    let s = axis(9, 0.0, 1.0);
    let tol = 1e-7;
    let model = SetOfConesThetaMax {
        model: SetOfCones::new(8).unwrap(),
        tol,
    };
    let map = theta_max_map(&model, &mu, &s, 3.0, &threads(1)).unwrap();
    let map2 = theta_max_map(&model, &mu, &s, 3.0, &threads(2)).unwrap();
    assert_eq!(
        map.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        map2.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    for (j, &m) in mu.iter().enumerate() {
        for (k, &a) in s.iter().enumerate() {
            let t = map[j * s.len() + k];
            if m == 0.0 {
                assert!(t.is_nan(), "frictionless: never in force closure");
                continue;
            }
            assert!(
                per_cell(t, m, a, 3.0, 8),
                "the returned angle is in force closure"
            );
            assert!(!per_cell(t + tol, m, a, 3.0, 8), "tol above it is not");
            // The rigorous limit is the bottom-point closed form, eq. 22.
            let bottom = theta_max_symmetric(Cones::Bottom, m, a, 3.0).unwrap();
            assert!(
                (t - bottom).abs() <= 2.0 * tol,
                "mu {m} s {a}: {t} vs eq. 22 {bottom}"
            );
        }
    }
}

#[test]
fn bad_patch_size_is_refused() {
    assert!(SetOfCones::new(0).is_err());
    assert!(SetOfCones::new(5000).is_err());
}

#[test]
fn theta_max_keeps_its_tolerance_for_large_mu() {
    // s = 0: the limit is atan μ exactly (eq. 19); the fixed FC_TOL would fall 2·FC_TOL·μ short.
    let cones = SetOfCones::new(3).unwrap();
    let mut buf = Vec::new();
    for mu in [0.3, 1.0, 1e3, 1e5, 1e7, MU_MAX] {
        for tol in [1e-6, 1e-9] {
            if tol < min_theta_tol(mu) {
                continue;
            }
            let got = cones.theta_max_tol(mu, 0.0, 3.0, tol, &mut buf);
            let exact = mu.atan();
            assert!(
                exact - tol <= got && got <= exact,
                "mu {mu} tol {tol}: {}",
                exact - got
            );
        }
    }
}

#[test]
fn set_of_cones_mu_range() {
    assert!(check_mu_supported(&[0.0, 1.0, MU_MAX]).is_ok());
    let err = check_mu_supported(&[0.5, 1.01 * MU_MAX])
        .unwrap_err()
        .to_string();
    assert!(err.contains("mu"), "{err}");
    assert!(check_mu_supported(&[f64::NAN]).is_err());
    assert!(min_theta_tol(MU_MAX) <= 2e-6 && min_theta_tol(0.5) == 1e-12);
}

/// The elastic patch's θ_max is eq. 19's `atan μ` for every arc (docs, "the elastic patch"):
/// with the pressure fixed and symmetric about the arc's centre, the patch's support function
/// is at least `C` times a centre point's (`C = Σ w_i cos δ_i > 0`), so it closes wherever the
/// centre points do, and the pure upward push `u = (0, 1)` separates it from θ = atan μ on.
#[test]
fn elastic_patch_theta_max_is_atan_mu_for_every_arc() {
    let mu = [0.2, 0.8, 1.5];
    let s = [0.0, 0.1, 0.6, 2.0];
    let tol = 1e-8;
    for n in [2, 5, 8] {
        let model = SetOfConesThetaMax {
            model: SetOfCones::elastic(n).unwrap(),
            tol,
        };
        let map = theta_max_map(&model, &mu, &s, 3.0, &threads(2)).unwrap();
        for (j, &m) in mu.iter().enumerate() {
            for (k, &a) in s.iter().enumerate() {
                let t = map[j * s.len() + k];
                assert!(
                    (t - m.atan()).abs() <= 2.0 * tol,
                    "n {n} mu {m} s {a}: {t} vs atan mu {}",
                    m.atan()
                );
            }
        }
        // The sweep agrees with the map on each side of the limit, and is never wider than
        // the set of cones.
        let grid = Grid::new(vec![0.5, 0.9], mu.to_vec(), s.to_vec(), 3.0).unwrap();
        let elastic = sweep(&SetOfCones::elastic(n).unwrap(), &grid, &threads(1)).unwrap();
        let cones = sweep(&SetOfCones::new(n).unwrap(), &grid, &threads(1)).unwrap();
        for (i, &th) in grid.theta.iter().enumerate() {
            for (j, &m) in mu.iter().enumerate() {
                for k in 0..s.len() {
                    let c = (i * mu.len() + j) * s.len() + k;
                    assert_eq!(elastic[c], th < m.atan() - 1e-6, "θ {th} μ {m}");
                    assert!(!elastic[c] || cones[c]);
                }
            }
        }
    }
    assert!(SetOfCones::elastic(65).is_err());
}
