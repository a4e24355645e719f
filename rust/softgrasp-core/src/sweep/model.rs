//! Per-cell force-closure models of a sweep: the thesis's closed forms (eq. 19, 21, 22)
//! and, once the patch and closure kernels are in, the rigorous set-of-cones test.
//!
//! A model fills one *tile*: a fixed θ, a block of consecutive μ and every s. Each cell it
//! writes is a pure function of the grid values at its indices, so the sweep's output does not
//! depend on how cells are grouped into tiles, chunks or threads.

use std::ops::Range;

use crate::model::Cones;

use super::grid::Grid;

/// A force-closure model the sweep engine can evaluate on tiles of a [`Grid`].
pub trait SweepModel: Sync {
    /// Per-thread working memory (patch points, wrench buffers, ...).
    type Scratch: Send;

    /// Fresh working memory for one worker thread.
    fn scratch(&self) -> Self::Scratch;

    /// Fills `out`, the C-ordered `(mus.len(), len s)` block of the output at θ index
    /// `i_theta`, with the force-closure verdict of each cell.
    fn fill_tile(
        &self,
        grid: &Grid,
        i_theta: usize,
        mus: Range<usize>,
        scratch: &mut Self::Scratch,
        out: &mut [bool],
    );

    /// Rough cost of one cell in nanoseconds; used only to size tiles and chunks.
    fn cell_cost_ns(&self) -> f64;
}

/// The closed forms on a grid: a cell is in force closure iff `θ < θ_max(μ, s, R)` with
/// θ_max of eq. 19 (centre, `atan μ`), 21 (top, `atan μ − s/2R`) or 22 (bottom,
/// `atan μ + s/2R`), bit for bit as [`crate::theta_max_symmetric`] computes it.
///
/// Floating-point addition is monotone, so along a row (fixed θ, μ) the verdict
/// `θ < atan μ + o_k` is monotone in the arc term `o_k`: the row is a run of `false` then a run
/// of `true` in the order of increasing `o_k`. A row is therefore filled from one binary
/// search (the exact predicate at `log₂(len s)` probes) and two `fill`s — exactly the cells
/// the per-cell formula gives, at memory speed.
#[derive(Debug, Clone)]
pub struct ClosedFormSweep {
    model: Cones,
    /// `atan μ` per μ index.
    alpha: Vec<f64>,
    /// `sign · s / (2R)` per s index (sign −1 top, 0 centre, +1 bottom).
    offset: Vec<f64>,
    /// s indices by increasing `offset`.
    order: Vec<usize>,
    /// `offset` in increasing order.
    sorted: Vec<f64>,
    /// How `order` relates to the axis: the identity, its reverse, or neither.
    layout: Layout,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Layout {
    Increasing,
    Decreasing,
    Permuted,
}

impl ClosedFormSweep {
    /// Precomputes `atan μ` and the arc term of `model` for every axis value of `grid`.
    pub fn new(model: Cones, grid: &Grid) -> Self {
        let sign = model.arc_sign();
        let alpha = grid.mu.iter().map(|m| m.atan()).collect();
        let offset: Vec<f64> = grid
            .arc_length
            .iter()
            .map(|s| sign * s / (2.0 * grid.radius))
            .collect();
        let n = offset.len();
        let layout = if offset.windows(2).all(|w| w[0] <= w[1]) {
            Layout::Increasing
        } else if offset.windows(2).all(|w| w[0] >= w[1]) {
            Layout::Decreasing
        } else {
            Layout::Permuted
        };
        let order: Vec<usize> = match layout {
            Layout::Increasing => (0..n).collect(),
            Layout::Decreasing => (0..n).rev().collect(),
            Layout::Permuted => {
                let mut order: Vec<usize> = (0..n).collect();
                order.sort_by(|&a, &b| offset[a].total_cmp(&offset[b]).then(a.cmp(&b)));
                order
            }
        };
        let sorted = order.iter().map(|&k| offset[k]).collect();
        Self {
            model,
            alpha,
            offset,
            order,
            sorted,
            layout,
        }
    }

    /// The contact model these closed forms belong to.
    pub fn model(&self) -> Cones {
        self.model
    }
}

impl SweepModel for ClosedFormSweep {
    type Scratch = ();

    fn scratch(&self) -> Self::Scratch {}

    fn fill_tile(
        &self,
        grid: &Grid,
        i_theta: usize,
        mus: Range<usize>,
        _: &mut (),
        out: &mut [bool],
    ) {
        let theta = grid.theta[i_theta];
        let ns = self.offset.len();
        for (row, &alpha) in out.chunks_exact_mut(ns).zip(&self.alpha[mus]) {
            // First rank (by increasing offset) in force closure: the verdict is monotone.
            let first = self
                .sorted
                .partition_point(|&offset| theta >= alpha + offset); // finite: = !(θ < α + o)
            match self.layout {
                Layout::Increasing => {
                    row[..first].fill(false);
                    row[first..].fill(true);
                }
                Layout::Decreasing => {
                    row[..ns - first].fill(true);
                    row[ns - first..].fill(false);
                }
                Layout::Permuted => {
                    for (rank, &k) in self.order.iter().enumerate() {
                        row[k] = rank >= first;
                    }
                }
            }
        }
    }

    fn cell_cost_ns(&self) -> f64 {
        0.2
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::theta_max_symmetric;

    #[test]
    fn closed_form_tile_matches_theta_max_symmetric() {
        for s in [
            vec![0.0, 0.399, 0.634, 2.0],
            vec![2.0, 0.634, 0.399, 0.0],
            vec![0.634, 0.0, 2.0, 0.399],
            vec![0.4, 0.4, 0.0, 0.4],
        ] {
            check_tiles(s);
        }
    }

    fn check_tiles(s: Vec<f64>) {
        let grid = Grid::new(
            vec![0.0, 0.3, 0.7, 0.76, 0.8, 1.2],
            vec![0.0, 0.1, 0.831, 1.1509],
            s,
            3.0,
        )
        .unwrap();
        for model in [Cones::Centre, Cones::Top, Cones::Bottom] {
            let m = ClosedFormSweep::new(model, &grid);
            for (i, &theta) in grid.theta.iter().enumerate() {
                let mut out = vec![false; 4 * 4];
                m.fill_tile(&grid, i, 0..4, &mut (), &mut out);
                for (j, &mu) in grid.mu.iter().enumerate() {
                    for (k, &s) in grid.arc_length.iter().enumerate() {
                        let t = theta_max_symmetric(model, mu, s, 3.0).unwrap();
                        assert_eq!(out[j * 4 + k], theta < t, "{model:?} {theta} {mu} {s}");
                    }
                }
            }
        }
    }
}
