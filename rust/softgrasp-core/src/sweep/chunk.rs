//! Tiles and chunks: how a sweep's output is cut into pieces of bounded work.
//!
//! The output is C-ordered `(len θ, len μ, len s)`. A **tile** is a fixed θ index and a block
//! of consecutive μ indices, with every s: a contiguous piece of the output that one thread
//! fills (so a set-of-cones patch for `(θ, s)` is built once per tile and reused across its
//! μ block). A **chunk** is a run of consecutive tiles: the unit between which progress is
//! reported and cancellation is checked. Tiles are sized from the model's per-cell cost so a
//! chunk takes about [`CHUNK_WORK_NS`] of work per thread; since every cell is a pure function
//! of its indices, the cutting changes nothing in the output, whatever the thread count.

use std::ops::Range;

use rayon::prelude::*;

use crate::error::{Error, Result};

use super::grid::Grid;
use super::model::SweepModel;

/// Target work of one tile, in nanoseconds (about 2 ms: enough μ values per tile that a
/// set-of-cones patch, built once per `(θ, s)` and tile, is reused across many of them).
pub const TILE_WORK_NS: f64 = 2.0e6;
/// Upper bound on the cells of one tile (64 Ki), so that a chunk holds many tiles.
pub const MAX_TILE_CELLS: usize = 1 << 16;
/// Target work of one chunk per thread, in nanoseconds (about 40 ms), so that progress
/// callbacks and Ctrl-C are served many times a second.
pub const CHUNK_WORK_NS: f64 = 4.0e7;
/// Upper bound on the cells of one chunk (4 Mi), whatever the model's cost.
pub const MAX_CHUNK_CELLS: usize = 1 << 22;
/// Upper bound on `n_threads`.
pub const MAX_THREADS: usize = 1024;

/// One tile: θ index, μ block, and the flat output cells it covers.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Tile {
    /// θ index.
    pub i_theta: usize,
    /// μ indices of the block.
    pub mus: Range<usize>,
    /// Flat output indices `[(i nμ + j0) ns, (i nμ + j1) ns)`.
    pub cells: Range<usize>,
}

/// One chunk: a run of tiles and the contiguous flat output cells they cover.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Chunk {
    /// Tile indices.
    pub tiles: Range<usize>,
    /// Flat output indices.
    pub cells: Range<usize>,
}

/// How a sweep over a grid is cut into tiles and chunks.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plan {
    shape: [usize; 3],
    mu_block: usize,
    blocks_per_theta: usize,
    tiles_per_chunk: usize,
}

impl Plan {
    /// A plan for `grid` with a model whose cells cost about `cell_cost_ns` each, run on
    /// `n_threads` threads (the thread count only sizes chunks, never changes results).
    pub fn new(grid: &Grid, cell_cost_ns: f64, n_threads: usize) -> Self {
        let cost = cell_cost_ns.max(1e-3);
        let [nt, nm, ns] = grid.shape();
        let tile_cells = (TILE_WORK_NS / cost).clamp(1.0, MAX_TILE_CELLS as f64) as usize;
        let mu_block = (tile_cells / ns.max(1)).clamp(1, nm.max(1));
        let blocks_per_theta = nm.div_ceil(mu_block);
        let tile_cost = cost * (mu_block * ns) as f64;
        let per_chunk = (CHUNK_WORK_NS * n_threads.max(1) as f64 / tile_cost)
            .min((MAX_CHUNK_CELLS / (mu_block * ns).max(1)) as f64)
            .max(1.0) as usize;
        let n_tiles = nt * blocks_per_theta;
        Self {
            shape: [nt, nm, ns],
            mu_block,
            blocks_per_theta,
            tiles_per_chunk: per_chunk.min(n_tiles).max(1),
        }
    }

    /// Total number of tiles.
    pub fn n_tiles(&self) -> usize {
        self.shape[0] * self.blocks_per_theta
    }

    /// μ values per tile (the last block of each θ may hold fewer).
    pub fn mu_block(&self) -> usize {
        self.mu_block
    }

    /// Total number of output cells.
    pub fn n_cells(&self) -> usize {
        self.shape.iter().product()
    }

    /// The tile of index `t` (`t < n_tiles()`).
    pub fn tile(&self, t: usize) -> Tile {
        let [_, nm, ns] = self.shape;
        let i_theta = t / self.blocks_per_theta;
        let b = t % self.blocks_per_theta;
        let mus = b * self.mu_block..((b + 1) * self.mu_block).min(nm);
        let cells = (i_theta * nm + mus.start) * ns..(i_theta * nm + mus.end) * ns;
        Tile {
            i_theta,
            mus,
            cells,
        }
    }

    /// The chunks, in output order; together they cover every cell exactly once.
    pub fn chunks(&self) -> impl Iterator<Item = Chunk> + '_ {
        let n = self.n_tiles();
        (0..n).step_by(self.tiles_per_chunk).map(move |t0| {
            let t1 = (t0 + self.tiles_per_chunk).min(n);
            Chunk {
                tiles: t0..t1,
                cells: self.tile(t0).cells.start..self.tile(t1 - 1).cells.end,
            }
        })
    }

    /// Fills `out`, the slice of the output covering `chunk.cells`, on `pool`.
    pub fn run_chunk<M: SweepModel>(
        &self,
        model: &M,
        grid: &Grid,
        chunk: &Chunk,
        pool: &rayon::ThreadPool,
        out: &mut [bool],
    ) {
        debug_assert_eq!(out.len(), chunk.cells.len());
        let mut pieces = Vec::with_capacity(chunk.tiles.len());
        let mut rest = out;
        for t in chunk.tiles.clone() {
            let tile = self.tile(t);
            let (head, tail) = rest.split_at_mut(tile.cells.len());
            pieces.push((tile, head));
            rest = tail;
        }
        pool.install(|| {
            pieces.into_par_iter().for_each_init(
                || model.scratch(),
                |scratch, (tile, piece)| {
                    model.fill_tile(grid, tile.i_theta, tile.mus, scratch, piece)
                },
            );
        });
    }
}

/// The number of threads to use: `None` means every available core.
pub fn resolve_threads(n_threads: Option<usize>) -> Result<usize> {
    match n_threads {
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
        Some(0) => Err(Error::argument(
            "n_threads",
            "n_threads must be >= 1 (or None for all cores), got 0",
        )),
        Some(n) if n > MAX_THREADS => Err(Error::argument(
            "n_threads",
            format!("n_threads must be <= {MAX_THREADS} (or None for all cores), got {n}"),
        )),
        Some(n) => Ok(n),
    }
}

/// A rayon pool of exactly `n_threads` threads.
pub fn thread_pool(n_threads: usize) -> Result<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n_threads)
        .thread_name(|i| format!("softgrasp-sweep-{i}"))
        .build()
        .map_err(|e| {
            Error::invalid(
                "n_threads",
                format!("cannot start {n_threads} threads: {e}"),
            )
        })
}

/// Cuts `0..total` into consecutive ranges of `chunk` items (the last may be shorter).
pub fn flat_chunks(total: usize, chunk: usize) -> impl Iterator<Item = Range<usize>> {
    let chunk = chunk.max(1);
    (0..total)
        .step_by(chunk)
        .map(move |a| a..(a + chunk).min(total))
}

/// Fills `out[k] = item(k)` in parallel on `pool` (each item a pure function of its index,
/// so the result does not depend on the thread count).
pub fn fill_par<T: Send>(
    out: &mut [T],
    pool: &rayon::ThreadPool,
    item: impl Fn(usize) -> T + Sync,
) {
    pool.install(|| {
        out.par_iter_mut()
            .enumerate()
            .for_each(|(k, slot)| *slot = item(k));
    });
}

/// The flat chunked driver of batches: fills `out[i] = item(i)` on `pool`, `per_chunk` items
/// at a time ([`flat_chunks`], [`fill_par`]), calling `between(done, total)` after each chunk;
/// an error from `between` (e.g. [`Error::Cancelled`]) stops the run, leaving the finished
/// chunks in `out`.
///
/// # Errors
/// The error of `between`.
pub fn run_flat<T: Send>(
    out: &mut [T],
    per_chunk: usize,
    pool: &rayon::ThreadPool,
    item: impl Fn(usize) -> T + Sync,
    mut between: impl FnMut(usize, usize) -> Result<()>,
) -> Result<()> {
    let total = out.len();
    for r in flat_chunks(total, per_chunk) {
        let start = r.start;
        fill_par(&mut out[r.clone()], pool, |k| item(start + k));
        between(r.end, total)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(nt: usize, nm: usize, ns: usize) -> Grid {
        let ax = |n: usize, hi: f64| (0..n).map(|i| hi * i as f64 / n as f64).collect::<Vec<_>>();
        Grid::new(ax(nt, 1.5), ax(nm, 1.5), ax(ns, 1.0), 3.0).unwrap()
    }

    #[test]
    fn chunks_cover_every_cell_once_in_order() {
        for (nt, nm, ns, cost) in [
            (3, 5, 7, 1e4),
            (1, 2000, 3, 1e3),
            (50, 1, 1, 0.5),
            (4, 9, 1000, 800.0),
        ] {
            let g = grid(nt, nm, ns);
            for threads in [1, 2, 7] {
                let plan = Plan::new(&g, cost, threads);
                let mut next = 0;
                for c in plan.chunks() {
                    assert_eq!(c.cells.start, next);
                    let mut inner = c.cells.start;
                    for t in c.tiles.clone() {
                        let tile = plan.tile(t);
                        assert_eq!(tile.cells.start, inner);
                        assert_eq!(tile.cells.len(), tile.mus.len() * ns);
                        inner = tile.cells.end;
                    }
                    assert_eq!(inner, c.cells.end);
                    next = c.cells.end;
                }
                assert_eq!(next, nt * nm * ns);
            }
        }
    }

    #[test]
    fn chunks_bound_the_work() {
        let g = grid(100, 2000, 2000);
        let plan = Plan::new(&g, 0.5, 2);
        let max = plan.chunks().map(|c| c.cells.len()).max().unwrap();
        assert!(max <= MAX_CHUNK_CELLS, "{max}");
        assert!(plan.chunks().count() > 1);
        // Rigorous cells: tiles of many μ values, chunks of many tiles.
        let g = grid(91, 146, 101);
        let plan = Plan::new(&g, 630.0, 2);
        assert!(plan.mu_block() >= 20, "{}", plan.mu_block());
        let c = plan.chunks().next().unwrap();
        assert!(c.tiles.len() >= 8, "{:?}", c.tiles);
    }

    #[test]
    fn thread_counts() {
        assert!(resolve_threads(Some(0)).is_err());
        assert!(resolve_threads(Some(MAX_THREADS + 1)).is_err());
        assert!(resolve_threads(None).unwrap() >= 1);
        assert_eq!(
            flat_chunks(10, 4).collect::<Vec<_>>(),
            vec![0..4, 4..8, 8..10]
        );
    }

    #[test]
    fn the_flat_driver_fills_in_order_and_stops_when_asked() {
        let pool = thread_pool(2).unwrap();
        let mut out = vec![0usize; 10];
        let mut seen = Vec::new();
        run_flat(
            &mut out,
            4,
            &pool,
            |i| i * i,
            |d, t| {
                seen.push((d, t));
                Ok(())
            },
        )
        .unwrap();
        assert_eq!(out, (0..10).map(|i| i * i).collect::<Vec<_>>());
        assert_eq!(seen, vec![(4, 10), (8, 10), (10, 10)]);
        let mut out = vec![0usize; 10];
        let r = run_flat(
            &mut out,
            4,
            &pool,
            |i| i + 1,
            |d, _| {
                if d >= 4 {
                    Err(Error::Cancelled)
                } else {
                    Ok(())
                }
            },
        );
        assert_eq!(r, Err(Error::Cancelled));
        assert_eq!(&out[..4], &[1, 2, 3, 4]);
        assert!(out[4..].iter().all(|&x| x == 0));
    }
}
