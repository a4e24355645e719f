//! Sweeps of the closed forms: per-cell agreement with `theta_max_symmetric`, bit-identical
//! output for any thread count, cancellation between chunks, and up-front size refusal.

use softgrasp_core::sweep::{
    ClosedFormSweep, ClosedFormThetaMax, Grid, SweepModel, SweepOptions, sweep, sweep_into,
    theta_max_map,
};
use softgrasp_core::{Cones, Error, theta_max_symmetric};

fn axis(n: usize, lo: f64, hi: f64) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect()
}

fn thesis_grid(nt: usize, nm: usize, ns: usize) -> Grid {
    Grid::new(
        axis(nt, 0.0, std::f64::consts::FRAC_PI_2),
        axis(nm, 0.05, 1.5),
        axis(ns, 0.0, 1.0),
        3.0,
    )
    .unwrap()
}

const MODELS: [Cones; 3] = [Cones::Centre, Cones::Top, Cones::Bottom];

#[test]
fn sweep_equals_per_cell_closed_form() {
    let g = thesis_grid(37, 23, 11);
    let [nt, nm, ns] = g.shape();
    for model in MODELS {
        let fc = sweep(
            &ClosedFormSweep::new(model, &g),
            &g,
            &SweepOptions::default(),
        )
        .unwrap();
        for i in 0..nt {
            for j in 0..nm {
                for k in 0..ns {
                    let t = theta_max_symmetric(model, g.mu[j], g.arc_length[k], 3.0).unwrap();
                    assert_eq!(fc[(i * nm + j) * ns + k], g.theta[i] < t);
                }
            }
        }
    }
}

#[test]
fn sweep_is_identical_for_any_thread_count() {
    let g = thesis_grid(91, 150, 101);
    for model in MODELS {
        let m = ClosedFormSweep::new(model, &g);
        let one = sweep(
            &m,
            &g,
            &SweepOptions {
                n_threads: Some(1),
                ..Default::default()
            },
        )
        .unwrap();
        assert!(one.iter().any(|&x| x) && one.iter().any(|&x| !x));
        for threads in [2, 3, 4] {
            let opts = SweepOptions {
                n_threads: Some(threads),
                ..Default::default()
            };
            assert_eq!(sweep(&m, &g, &opts).unwrap(), one, "{threads} threads");
        }
    }
}

/// The closed forms, declared expensive so that a small grid spans many chunks.
struct Costly(ClosedFormSweep);

impl SweepModel for Costly {
    type Scratch = ();
    fn scratch(&self) {}
    fn fill_tile(
        &self,
        g: &Grid,
        i: usize,
        mus: std::ops::Range<usize>,
        s: &mut (),
        out: &mut [bool],
    ) {
        self.0.fill_tile(g, i, mus, s, out);
    }
    fn cell_cost_ns(&self) -> f64 {
        1e4
    }
}

#[test]
fn cancelled_sweep_keeps_finished_chunks() {
    let g = thesis_grid(60, 30, 30); // 54 000 cells of a declared 10 µs: many chunks
    let m = Costly(ClosedFormSweep::new(Cones::Bottom, &g));
    let full = sweep(&m, &g, &SweepOptions::default()).unwrap();
    let mut out = vec![false; g.n_cells()];
    let mut calls = Vec::new();
    let r = sweep_into(&m, &g, &SweepOptions::default(), &mut out, |done, total| {
        calls.push((done, total));
        if calls.len() == 2 {
            Err(Error::Cancelled)
        } else {
            Ok(())
        }
    });
    assert_eq!(r, Err(Error::Cancelled));
    assert_eq!(calls.len(), 2, "stopped right after the callback asked");
    let (done, total) = calls[1];
    assert!(done < total, "cancelled before the end");
    assert_eq!(out[..done], full[..done], "finished chunks are kept");
}

#[test]
fn oversize_grid_is_refused_up_front() {
    let g = thesis_grid(2000, 2000, 2000); // 8e9 cells
    let m = ClosedFormSweep::new(Cones::Centre, &g);
    let err = sweep(&m, &g, &SweepOptions::default()).unwrap_err();
    assert!(matches!(err, Error::TooLarge(_)));
    assert!(err.to_string().contains("7.5 GiB"), "{err}");
    let small = SweepOptions {
        max_bytes: 1000,
        ..Default::default()
    };
    let g2 = thesis_grid(10, 10, 11);
    assert!(matches!(sweep(&m, &g2, &small), Err(Error::TooLarge(_))));
}

#[test]
fn closed_form_map_is_exact_and_thread_independent() {
    let mu = axis(57, 0.0, 1.5);
    let s = axis(33, 0.0, 1.0);
    for model in MODELS {
        let one = theta_max_map(
            &ClosedFormThetaMax(model),
            &mu,
            &s,
            3.0,
            &SweepOptions {
                n_threads: Some(1),
                ..Default::default()
            },
        )
        .unwrap();
        let two = theta_max_map(
            &ClosedFormThetaMax(model),
            &mu,
            &s,
            3.0,
            &SweepOptions {
                n_threads: Some(2),
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(
            one.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            two.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        for (j, &m) in mu.iter().enumerate() {
            for (k, &a) in s.iter().enumerate() {
                assert_eq!(
                    one[j * s.len() + k],
                    theta_max_symmetric(model, m, a, 3.0).unwrap()
                );
            }
        }
    }
}

mod properties {
    use proptest::prelude::*;

    use super::*;

    fn sorted_unique(mut v: Vec<f64>) -> Vec<f64> {
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        /// Any axes (θ sorted, μ and s in any order with repeats), any thread count: every
        /// cell equals the closed form of its indices, and the plan covers each cell once.
        #[test]
        fn sweep_cells_are_pure_functions_of_their_indices(
            theta in prop::collection::vec(0.0..std::f64::consts::FRAC_PI_2, 1..12),
            mu in prop::collection::vec(0.0..3.0f64, 1..12),
            s in prop::collection::vec(0.0..5.0f64, 1..12),
            threads in 1usize..5,
            model in 0usize..3,
        ) {
            let g = Grid::new(sorted_unique(theta), mu, s, 3.0).unwrap();
            let model = MODELS[model];
            let opts = SweepOptions { n_threads: Some(threads), ..Default::default() };
            let fc = sweep(&ClosedFormSweep::new(model, &g), &g, &opts).unwrap();
            let [nt, nm, ns] = g.shape();
            for i in 0..nt {
                for j in 0..nm {
                    for k in 0..ns {
                        let t = theta_max_symmetric(model, g.mu[j], g.arc_length[k], 3.0).unwrap();
                        prop_assert_eq!(fc[(i * nm + j) * ns + k], g.theta[i] < t);
                    }
                }
            }
        }
    }
}
