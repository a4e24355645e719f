//! A small dense linear-programming solver: the two-phase simplex method.
//!
//! Solves
//!
//! ```text
//! minimise    cᵀx
//! subject to  A_eq x  = b_eq
//!             A_le x ≤ b_le
//!             x ≥ 0
//! ```
//!
//! for the few-hundred-variable problems of grasp equilibrium (one variable per friction-cone
//! edge). The tableau is dense; pivoting uses Dantzig's rule and falls back to Bland's rule
//! (which cannot cycle) after a run of degenerate pivots; outside Bland's rule the leaving row
//! is chosen by Harris's two-pass ratio test (the largest pivot among near-ties). At the end
//! of each phase the tableau is rebuilt from the original matrix for the final basis and the
//! phase resumed if round-off had hidden an improving column (a tableau with no pivot since its
//! last rebuild is not rebuilt again). At the optimum the basic variables are recomputed from
//! the *original* constraint matrix (`B x_B = b`: the rebuild's refined `B⁻¹b`, or an LU solve
//! after later pivots), so the returned point satisfies the constraints to rounding error
//! rather than to the accumulated error of the tableau updates.
//!
//! `benchmarks/lp` compares this solver with `microlp` and `clarabel` on the package's
//! squeeze-force programs (README, "The linear program").
//!
//! Tolerances: a pivot element must exceed [`PIVOT_TOL`] in magnitude; a reduced cost counts
//! as negative below `−`[`COST_TOL`]; the problem is declared infeasible when the phase-1
//! optimum (the sum of the artificial variables) exceeds [`FEAS_TOL`] × (1 + ‖b‖∞).

use nalgebra::{DMatrix, DVector};

use crate::error::{Error, Result};

/// Smallest magnitude of a usable pivot element (at 1e-11, pivots on round-off-sized entries
/// let phase 1 stall on degenerate set-of-cones programs and report "infeasible").
pub const PIVOT_TOL: f64 = 1e-9;
/// A reduced cost below `−COST_TOL` lets its column enter the basis.
pub const COST_TOL: f64 = 1e-11;
/// Relative tolerance of the phase-1 feasibility decision.
pub const FEAS_TOL: f64 = 1e-9;
/// Rounds of "iterate, then rebuild the tableau from the original matrix" per phase.
const REFRESH_ROUNDS: usize = 4;
/// Upper bound on simplex pivots (over both phases) before giving up.
pub const MAX_PIVOTS: usize = 100_000;

/// The outcome of [`LinearProgram::solve`].
#[derive(Debug, Clone, PartialEq)]
pub enum LpOutcome {
    /// An optimal vertex `x` with objective value `cᵀx`.
    Optimal {
        /// The optimal point (length = number of variables).
        x: Vec<f64>,
        /// `cᵀx`.
        objective: f64,
    },
    /// No `x ≥ 0` satisfies the constraints.
    Infeasible,
    /// The objective is unbounded below on the feasible set.
    Unbounded,
}

/// The relation of a constraint row to its right-hand side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// `row · x = rhs`.
    Eq,
    /// `row · x ≤ rhs`.
    Le,
}

/// A linear program in the form `min cᵀx, A_eq x = b_eq, A_le x ≤ b_le, x ≥ 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearProgram {
    c: Vec<f64>,
    rows: Vec<(Vec<f64>, Relation, f64)>,
}

impl LinearProgram {
    /// A program with objective coefficients `c` (one per variable) and no constraints yet.
    pub fn new(c: Vec<f64>) -> Self {
        Self {
            c,
            rows: Vec::new(),
        }
    }

    /// The objective coefficients and the constraints `(row, relation, rhs)` in the order
    /// they were added (for the LP benchmark's other solvers).
    #[cfg(feature = "internals")]
    pub fn parts(&self) -> (&[f64], &[(Vec<f64>, Relation, f64)]) {
        (&self.c, &self.rows)
    }

    /// Adds the equality `row · x = rhs`.
    pub fn add_eq(&mut self, row: Vec<f64>, rhs: f64) -> Result<()> {
        self.push(row, Relation::Eq, rhs)
    }

    /// Adds the inequality `row · x ≤ rhs`.
    pub fn add_le(&mut self, row: Vec<f64>, rhs: f64) -> Result<()> {
        self.push(row, Relation::Le, rhs)
    }

    fn push(&mut self, row: Vec<f64>, rel: Relation, rhs: f64) -> Result<()> {
        if row.len() != self.c.len() {
            return Err(Error::invalid(
                "row",
                format!(
                    "has {} coefficients, the program has {} variables",
                    row.len(),
                    self.c.len()
                ),
            ));
        }
        if !rhs.is_finite() || row.iter().any(|v| !v.is_finite()) {
            return Err(Error::invalid(
                "row",
                "coefficients and right-hand side must be finite",
            ));
        }
        self.rows.push((row, rel, rhs));
        Ok(())
    }

    /// Solves the program with the two-phase simplex method.
    ///
    /// # Returns
    /// [`LpOutcome::Optimal`], [`LpOutcome::Infeasible`] or [`LpOutcome::Unbounded`]; an
    /// error only for a non-finite objective or if [`MAX_PIVOTS`] is exceeded.
    pub fn solve(&self) -> Result<LpOutcome> {
        if self.c.iter().any(|v| !v.is_finite()) {
            return Err(Error::invalid("c", "objective coefficients must be finite"));
        }
        Tableau::build(self).run(self)
    }
}

/// Dense simplex tableau over the standardised columns `[x | slacks | artificials]`.
struct Tableau {
    m: usize,
    n: usize,
    n_cols: usize,
    first_art: usize,
    /// Row-major `m × (n_cols + 1)`; the last column is the right-hand side.
    t: Vec<f64>,
    /// Reduced-cost row (length `n_cols + 1`; last entry is −objective).
    z: Vec<f64>,
    basis: Vec<usize>,
    /// Standardised original matrix (`m × n_cols`, column-major via nalgebra) and rhs.
    a0: DMatrix<f64>,
    b0: DVector<f64>,
    /// The nonzeros `(row, value)` of each column of `a0` (its columns are sparse: a slack or
    /// an artificial is one entry, a point-force edge a handful).
    a0_cols: Vec<Vec<(usize, f64)>>,
    /// `B⁻¹b` of the current basis while the tableau is the one [`Tableau::reinvert`] rebuilt
    /// (no pivot since); `None` otherwise.
    fresh: Option<DVector<f64>>,
    pivots: usize,
    /// Phase 2 has started (artificials are at zero and must stay there).
    phase2: bool,
}

impl Tableau {
    fn build(lp: &LinearProgram) -> Self {
        let m = lp.rows.len();
        let n = lp.c.len();
        let n_slack = lp.rows.iter().filter(|r| r.1 == Relation::Le).count();
        // A row needs an artificial unless it is `≤` with rhs ≥ 0 (its slack starts basic).
        let needs_art: Vec<bool> = lp
            .rows
            .iter()
            .map(|(_, rel, b)| !(*rel == Relation::Le && *b >= 0.0))
            .collect();
        let n_art = needs_art.iter().filter(|&&x| x).count();
        let first_art = n + n_slack;
        let n_cols = first_art + n_art;
        let w = n_cols + 1;
        let mut t = vec![0.0; m * w];
        let mut a0 = DMatrix::zeros(m, n_cols);
        let mut b0 = DVector::zeros(m);
        let mut basis = vec![0; m];
        let (mut slack, mut art) = (n, first_art);
        for (i, (row, rel, rhs)) in lp.rows.iter().enumerate() {
            let sign = if *rhs < 0.0 { -1.0 } else { 1.0 };
            for (j, &v) in row.iter().enumerate() {
                t[i * w + j] = sign * v;
            }
            if *rel == Relation::Le {
                t[i * w + slack] = sign;
                if !needs_art[i] {
                    basis[i] = slack;
                }
                slack += 1;
            }
            if needs_art[i] {
                t[i * w + art] = 1.0;
                basis[i] = art;
                art += 1;
            }
            t[i * w + n_cols] = sign * rhs;
            for j in 0..n_cols {
                a0[(i, j)] = t[i * w + j];
            }
            b0[i] = t[i * w + n_cols];
        }
        // Phase-1 reduced costs: minimise the sum of artificials.
        let mut z = vec![0.0; w];
        for i in 0..m {
            if basis[i] >= first_art {
                for j in 0..w {
                    z[j] -= t[i * w + j];
                }
            }
        }
        z[first_art..n_cols].fill(0.0);
        let a0_cols = (0..n_cols)
            .map(|j| {
                (0..m)
                    .filter(|&i| a0[(i, j)] != 0.0)
                    .map(|i| (i, a0[(i, j)]))
                    .collect()
            })
            .collect();
        Self {
            m,
            n,
            n_cols,
            first_art,
            t,
            z,
            basis,
            a0,
            b0,
            a0_cols,
            fresh: None,
            pivots: 0,
            phase2: false,
        }
    }

    #[inline]
    fn w(&self) -> usize {
        self.n_cols + 1
    }

    fn pivot(&mut self, r: usize, c: usize) {
        let w = self.w();
        // Row slices (no index arithmetic in the inner loops, which then vectorise); the same
        // operations in the same order as the textbook element-wise update.
        let (above, rest) = self.t.split_at_mut(r * w);
        let (prow, below) = rest.split_at_mut(w);
        let p = prow[c];
        for v in prow.iter_mut() {
            *v /= p;
        }
        prow[c] = 1.0;
        let prow = &*prow;
        let eliminate = |row: &mut [f64]| {
            let f = row[c];
            if f != 0.0 {
                for (v, &pv) in row.iter_mut().zip(prow) {
                    *v -= f * pv;
                }
                row[c] = 0.0;
            }
        };
        above.chunks_exact_mut(w).for_each(eliminate);
        below.chunks_exact_mut(w).for_each(eliminate);
        eliminate(&mut self.z);
        self.basis[r] = c;
        self.pivots += 1;
        self.fresh = None;
    }

    /// Runs simplex iterations on columns `< col_limit`. Returns `false` if unbounded.
    fn iterate(&mut self, col_limit: usize) -> Result<bool> {
        let mut degenerate_run = 0usize;
        loop {
            if self.pivots > MAX_PIVOTS {
                return Err(Error::Geometry(format!(
                    "linear program did not converge in {MAX_PIVOTS} pivots"
                )));
            }
            let bland = degenerate_run > 50;
            let mut enter = None;
            let mut best = -COST_TOL;
            for j in 0..col_limit {
                let r = self.z[j];
                if r < best {
                    enter = Some(j);
                    if bland {
                        break;
                    }
                    best = r;
                }
            }
            let Some(c) = enter else { return Ok(true) };
            let leave = if bland {
                self.ratio_test_bland(c)
            } else {
                self.ratio_test_harris(c, col_limit)
            };
            let Some((r, ratio)) = leave else {
                return Ok(false);
            };
            degenerate_run = if ratio == 0.0 { degenerate_run + 1 } else { 0 };
            self.pivot(r, c);
        }
    }

    /// Leaving row of entering column `c` by the textbook ratio test, ties to the lowest basic
    /// index (Bland's rule, which cannot cycle).
    fn ratio_test_bland(&self, c: usize) -> Option<(usize, f64)> {
        let w = self.w();
        let mut leave: Option<(usize, f64)> = None;
        for i in 0..self.m {
            let a = self.t[i * w + c];
            if a > PIVOT_TOL {
                let ratio = self.t[i * w + self.n_cols].max(0.0) / a;
                match leave {
                    None => leave = Some((i, ratio)),
                    Some((li, lr)) => {
                        let tie = (ratio - lr).abs() <= 1e-14 * (1.0 + lr.abs());
                        if ratio < lr && !tie || tie && self.basis[i] < self.basis[li] {
                            leave = Some((i, ratio));
                        }
                    }
                }
            }
        }
        leave
    }

    /// Leaving row of entering column `c` by Harris's two-pass ratio test: among the rows
    /// whose ratio is within a small feasibility tolerance of the minimum, the largest pivot
    /// element (tiny pivots blow up the tableau's round-off). In phase 2 (`col_limit` below
    /// the artificials) a row whose basic variable is an artificial left at zero by phase 1
    /// leaves first whenever the column touches it, so the artificial stays at zero.
    fn ratio_test_harris(&self, c: usize, col_limit: usize) -> Option<(usize, f64)> {
        let w = self.w();
        if self.phase2 && col_limit <= self.first_art {
            let art = (0..self.m)
                .filter(|&i| self.basis[i] >= self.first_art)
                .filter(|&i| self.t[i * w + c].abs() > PIVOT_TOL)
                .max_by(|&i, &j| self.t[i * w + c].abs().total_cmp(&self.t[j * w + c].abs()));
            if let Some(i) = art
                && self.t[i * w + self.n_cols].abs() <= FEAS_TOL * (1.0 + self.b0.amax())
            {
                return Some((i, 0.0));
            }
        }
        let delta = FEAS_TOL * (1.0 + self.b0.amax());
        let mut bound = f64::INFINITY;
        for i in 0..self.m {
            let a = self.t[i * w + c];
            if a > PIVOT_TOL {
                bound = bound.min((self.t[i * w + self.n_cols].max(0.0) + delta) / a);
            }
        }
        if bound == f64::INFINITY {
            return None;
        }
        let mut leave: Option<(usize, f64, f64)> = None;
        for i in 0..self.m {
            let a = self.t[i * w + c];
            if a > PIVOT_TOL {
                let ratio = self.t[i * w + self.n_cols].max(0.0) / a;
                if ratio <= bound && leave.is_none_or(|(_, _, la)| a > la) {
                    leave = Some((i, ratio, a));
                }
            }
        }
        leave.map(|(i, ratio, _)| (i, ratio))
    }

    fn run(mut self, lp: &LinearProgram) -> Result<LpOutcome> {
        let w = self.w();
        // Phase 1.
        if self.first_art < self.n_cols {
            let phase1: Vec<f64> = (0..self.n_cols)
                .map(|j| if j >= self.first_art { 1.0 } else { 0.0 })
                .collect();
            // Phase 1 cannot be unbounded (its objective is >= 0): a `false` here is round-off,
            // and the infeasibility test below decides.
            self.iterate_refreshed(&phase1)?;
            let infeas = -self.z[self.n_cols];
            let scale = 1.0 + self.b0.amax();
            if infeas > FEAS_TOL * scale && self.refined_infeasibility() > FEAS_TOL * scale {
                return Ok(LpOutcome::Infeasible);
            }
            // Drive artificials (at level 0) out of the basis where possible.
            for r in 0..self.m {
                if self.basis[r] >= self.first_art {
                    let col = (0..self.first_art)
                        .filter(|&j| self.t[r * w + j].abs() > 1e-9)
                        .max_by(|&a, &b| {
                            self.t[r * w + a].abs().total_cmp(&self.t[r * w + b].abs())
                        });
                    if let Some(j) = col {
                        self.pivot(r, j);
                    } // else: a redundant row; its artificial stays basic at zero.
                }
            }
        }
        self.phase2 = true;
        // Phase 2 reduced costs.
        let mut cost = vec![0.0; self.n_cols];
        cost[..self.n].copy_from_slice(&lp.c);
        self.reduced_costs(&cost);
        if !self.iterate_refreshed(&cost)? {
            return Ok(LpOutcome::Unbounded);
        }
        let mut xs = vec![0.0; self.n_cols];
        for i in 0..self.m {
            xs[self.basis[i]] = self.t[i * w + self.n_cols].max(0.0);
        }
        self.refine(&mut xs);
        let x: Vec<f64> = xs[..self.n].to_vec();
        let objective = x.iter().zip(&lp.c).map(|(a, b)| a * b).sum();
        Ok(LpOutcome::Optimal { x, objective })
    }

    /// Simplex iterations with cost `cost`, then a fresh tableau and reduced costs computed
    /// from the original matrix for the final basis ([`Tableau::reinvert`]); if round-off had
    /// hidden an improving column, iterate again (at most a few rounds). Returns `false` if
    /// unbounded.
    fn iterate_refreshed(&mut self, cost: &[f64]) -> Result<bool> {
        for _ in 0..REFRESH_ROUNDS {
            if !self.iterate(self.first_art)? {
                return Ok(false);
            }
            // A tableau rebuilt with no pivot since needs only its reduced costs for `cost`.
            let rebuilt = if self.fresh.is_some() {
                self.reduced_costs(cost);
                true
            } else {
                self.reinvert(cost)
            };
            if !rebuilt || self.z[..self.first_art].iter().all(|&r| r >= -COST_TOL) {
                break;
            }
        }
        Ok(true)
    }

    /// The basis matrix `B`: the columns of the original matrix of the basic variables.
    fn basis_matrix(&self) -> DMatrix<f64> {
        let mut bm = DMatrix::zeros(self.m, self.m);
        for (k, &j) in self.basis.iter().enumerate() {
            bm.set_column(k, &self.a0.column(j));
        }
        bm
    }

    /// Rebuilds the tableau `B⁻¹[A | b]` and reduced costs `c − c_Bᵀ B⁻¹A` of the current
    /// basis from the original matrix, discarding the round-off accumulated by the pivots:
    /// `B⁻¹` by Gauss–Jordan elimination ([`invert`]), applied to the sparse columns of `A`
    /// (`m` × the nonzeros of `A` products, against `m²` × columns for a dense solve: a
    /// quarter of the cost on a 71-row prescribed-pressure program), and `B⁻¹b` refined once
    /// against `B`. Returns `false` (tableau unchanged) if the basis matrix is singular.
    fn reinvert(&mut self, cost: &[f64]) -> bool {
        let w = self.w();
        let m = self.m;
        // The basis matrix, row by row.
        let mut bm = vec![0.0; m * m];
        for (k, &j) in self.basis.iter().enumerate() {
            for &(i, v) in &self.a0_cols[j] {
                bm[i * m + k] = v;
            }
        }
        let Some(binv) = invert(&bm, m) else {
            return false;
        };
        // B⁻¹b, with one step of iterative refinement (x += B⁻¹(b − Bx)).
        let apply = |mat: &[f64], v: &[f64]| -> Vec<f64> {
            (0..m)
                .map(|i| {
                    mat[i * m..(i + 1) * m]
                        .iter()
                        .zip(v)
                        .map(|(a, b)| a * b)
                        .sum()
                })
                .collect()
        };
        let b0 = self.b0.as_slice();
        let mut xb = apply(&binv, b0);
        let resid: Vec<f64> = apply(&bm, &xb).iter().zip(b0).map(|(a, b)| b - a).collect();
        for (x, d) in xb.iter_mut().zip(apply(&binv, &resid)) {
            *x += d;
        }
        if binv.iter().chain(&xb).any(|v| !v.is_finite()) {
            return false;
        }
        let xb = DVector::from_vec(xb);
        // Row i of the tableau is (row i of B⁻¹)·A: each entry a short sum over the nonzeros
        // of one column of A.
        for (i, row) in self.t.chunks_exact_mut(w).enumerate() {
            let b = &binv[i * m..(i + 1) * m];
            for (t, nz) in row.iter_mut().zip(&self.a0_cols) {
                *t = nz.iter().map(|&(k, v)| b[k] * v).sum();
            }
        }
        for (i, &x) in xb.iter().enumerate() {
            self.t[i * w + self.n_cols] = x;
        }
        // The basic columns are exactly the unit vectors.
        for (k, &j) in self.basis.iter().enumerate() {
            for i in 0..self.m {
                self.t[i * w + j] = if i == k { 1.0 } else { 0.0 };
            }
        }
        self.fresh = Some(xb);
        self.reduced_costs(cost);
        true
    }

    /// Reduced costs `c − c_Bᵀ T` of the tableau `T` for the cost `cost`.
    fn reduced_costs(&mut self, cost: &[f64]) {
        let w = self.w();
        self.z = vec![0.0; w];
        self.z[..self.n_cols].copy_from_slice(cost);
        for i in 0..self.m {
            let cb = cost[self.basis[i]];
            if cb != 0.0 {
                for j in 0..w {
                    self.z[j] -= cb * self.t[i * w + j];
                }
            }
        }
        for &j in &self.basis {
            self.z[j] = 0.0;
        }
    }

    /// The phase-1 objective (sum of the artificials) at the current basis, with the basic
    /// variables recomputed from the original matrix: the tableau's own value drifts by the
    /// round-off of many pivots, which must not turn a feasible program into an infeasible one.
    fn refined_infeasibility(&self) -> f64 {
        let w = self.w();
        let mut xs = vec![0.0; self.n_cols];
        for i in 0..self.m {
            xs[self.basis[i]] = self.t[i * w + self.n_cols].max(0.0);
        }
        self.refine(&mut xs);
        let resid = {
            let v = DVector::from_column_slice(&xs);
            (&self.a0 * v - &self.b0).amax()
        };
        xs[self.first_art..].iter().sum::<f64>() + resid
    }

    /// Recomputes the basic variables from the original matrix: `B x_B = b`.
    fn refine(&self, xs: &mut [f64]) {
        if self.m == 0 {
            return;
        }
        let solved;
        let sol = match &self.fresh {
            Some(xb) => xb,
            None => {
                let Some(x) = self.basis_matrix().lu().solve(&self.b0) else {
                    return;
                };
                solved = x;
                &solved
            }
        };
        let tol = 1e-9 * (1.0 + self.b0.amax());
        if sol.iter().any(|v| !v.is_finite() || *v < -tol) {
            return;
        }
        // Accept only if it does not worsen the residual.
        let resid = |x: &[f64]| {
            let v = DVector::from_column_slice(x);
            (&self.a0 * v - &self.b0).amax()
        };
        let mut cand = xs.to_vec();
        for (k, &j) in self.basis.iter().enumerate() {
            cand[j] = sol[k].max(0.0);
        }
        if resid(&cand) <= resid(xs) {
            xs.copy_from_slice(&cand);
        }
    }
}

/// The inverse of the `m × m` matrix `a` (row-major), by Gauss–Jordan elimination with
/// partial pivoting; `None` if a pivot column is exactly zero (a singular matrix).
fn invert(a: &[f64], m: usize) -> Option<Vec<f64>> {
    // The augmented rows [A | I], 2m wide.
    let w = 2 * m;
    let mut g = vec![0.0; m * w];
    for i in 0..m {
        g[i * w..i * w + m].copy_from_slice(&a[i * m..(i + 1) * m]);
        g[i * w + m + i] = 1.0;
    }
    for k in 0..m {
        let p = (k..m).max_by(|&i, &j| g[i * w + k].abs().total_cmp(&g[j * w + k].abs()))?;
        if g[p * w + k] == 0.0 {
            return None;
        }
        if p != k {
            for j in 0..w {
                g.swap(p * w + j, k * w + j);
            }
        }
        let (before, rest) = g.split_at_mut(k * w);
        let (pivot_row, after) = rest.split_at_mut(w);
        let inv = 1.0 / pivot_row[k];
        for v in &mut pivot_row[k..] {
            *v *= inv;
        }
        // Columns < k of the pivot row are zero: eliminate over columns k.. only.
        for row in before.chunks_exact_mut(w).chain(after.chunks_exact_mut(w)) {
            let f = row[k];
            if f != 0.0 {
                for (v, &pv) in row[k..].iter_mut().zip(&pivot_row[k..]) {
                    *v -= f * pv;
                }
            }
        }
    }
    Some(
        (0..m)
            .flat_map(|i| g[i * w + m..(i + 1) * w].iter().copied())
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn optimal(out: LpOutcome) -> (Vec<f64>, f64) {
        match out {
            LpOutcome::Optimal { x, objective } => (x, objective),
            other => panic!("expected optimal, got {other:?}"),
        }
    }

    #[test]
    fn textbook_maximisation() {
        // max 3x + 5y, x ≤ 4, 2y ≤ 12, 3x + 2y ≤ 18  → (2, 6), 36.
        let mut lp = LinearProgram::new(vec![-3.0, -5.0]);
        lp.add_le(vec![1.0, 0.0], 4.0).unwrap();
        lp.add_le(vec![0.0, 2.0], 12.0).unwrap();
        lp.add_le(vec![3.0, 2.0], 18.0).unwrap();
        let (x, f) = optimal(lp.solve().unwrap());
        assert!((f + 36.0).abs() < 1e-12);
        assert!((x[0] - 2.0).abs() < 1e-12 && (x[1] - 6.0).abs() < 1e-12);
    }

    #[test]
    fn equalities_and_negative_rhs() {
        // min x + y, x − y = −1, x + y ≥ 3 (−x − y ≤ −3) → x = 1, y = 2.
        let mut lp = LinearProgram::new(vec![1.0, 1.0]);
        lp.add_eq(vec![1.0, -1.0], -1.0).unwrap();
        lp.add_le(vec![-1.0, -1.0], -3.0).unwrap();
        let (x, f) = optimal(lp.solve().unwrap());
        assert!((f - 3.0).abs() < 1e-12, "{x:?}");
        assert!((x[0] - x[1] + 1.0).abs() < 1e-12);
    }

    #[test]
    fn infeasible_and_unbounded() {
        let mut lp = LinearProgram::new(vec![1.0]);
        lp.add_eq(vec![1.0], -1.0).unwrap();
        assert_eq!(lp.solve().unwrap(), LpOutcome::Infeasible);
        let mut lp = LinearProgram::new(vec![-1.0, 0.0]);
        lp.add_le(vec![1.0, -1.0], 1.0).unwrap();
        assert_eq!(lp.solve().unwrap(), LpOutcome::Unbounded);
    }

    #[test]
    fn redundant_equalities() {
        // The same equality twice, and a degenerate vertex.
        let mut lp = LinearProgram::new(vec![1.0, 2.0, 0.0]);
        lp.add_eq(vec![1.0, 1.0, 1.0], 1.0).unwrap();
        lp.add_eq(vec![2.0, 2.0, 2.0], 2.0).unwrap();
        lp.add_le(vec![0.0, 0.0, 1.0], 0.0).unwrap();
        let (x, f) = optimal(lp.solve().unwrap());
        assert!((f - 1.0).abs() < 1e-12, "{x:?}");
    }

    #[test]
    fn no_constraints() {
        let (x, f) = optimal(LinearProgram::new(vec![1.0, 0.0]).solve().unwrap());
        assert_eq!((x, f), (vec![0.0, 0.0], 0.0));
        assert_eq!(
            LinearProgram::new(vec![-1.0]).solve().unwrap(),
            LpOutcome::Unbounded
        );
    }

    #[test]
    fn bad_rows_are_rejected() {
        let mut lp = LinearProgram::new(vec![1.0, 1.0]);
        assert!(lp.add_eq(vec![1.0], 1.0).is_err());
        assert!(lp.add_le(vec![1.0, f64::NAN], 1.0).is_err());
        assert!(LinearProgram::new(vec![f64::INFINITY]).solve().is_err());
    }

    #[test]
    fn gauss_jordan_inverse() {
        // A permuted, badly scaled 4 × 4 (partial pivoting needed: a zero leading entry).
        let a = [
            0.0, 2.0, 1.0, 0.0, //
            1e-3, 0.0, 0.0, 1.0, //
            3.0, 1.0, 0.0, 0.0, //
            0.0, 0.0, 5e3, 1.0,
        ];
        let inv = invert(&a, 4).unwrap();
        for i in 0..4 {
            for j in 0..4 {
                let p: f64 = (0..4).map(|k| a[i * 4 + k] * inv[k * 4 + j]).sum();
                let expect = if i == j { 1.0 } else { 0.0 };
                assert!((p - expect).abs() < 1e-12, "({i}, {j}): {p}");
            }
        }
        // Two equal rows: singular.
        assert!(invert(&[1.0, 2.0, 1.0, 2.0], 2).is_none());
        assert_eq!(invert(&[], 0), Some(vec![]));
    }

    #[test]
    fn many_zero_rhs_equalities() {
        // The prescribed-pressure shape: x_i + y_i = w_i P for many i (artificials at zero in
        // phase 1), Σ x_i − Σ y_i = 1, minimise P. With Σ w_i = 1, x_i = w_i P, y_i = 0 at
        // P = 1.
        let k = 40;
        let n = 2 * k + 1;
        let mut lp = LinearProgram::new((0..n).map(|j| f64::from(j == n - 1)).collect());
        let weights: Vec<f64> = (0..k)
            .map(|i| (i + 1) as f64 / (k * (k + 1) / 2) as f64)
            .collect();
        for (i, w) in weights.iter().enumerate() {
            let mut r = vec![0.0; n];
            r[2 * i] = 1.0;
            r[2 * i + 1] = 1.0;
            r[n - 1] = -w;
            lp.add_eq(r, 0.0).unwrap();
        }
        let r: Vec<f64> = (0..n)
            .map(|j| {
                if j == n - 1 {
                    0.0
                } else if j % 2 == 0 {
                    1.0
                } else {
                    -1.0
                }
            })
            .collect();
        lp.add_eq(r, 1.0).unwrap();
        let (x, f) = optimal(lp.solve().unwrap());
        assert!((f - 1.0).abs() < 1e-12, "{f}");
        for (i, w) in weights.iter().enumerate() {
            assert!((x[2 * i] - w).abs() < 1e-12 && x[2 * i + 1].abs() < 1e-12);
        }
    }

    proptest! {
        /// Weak duality on random bounded problems: min cᵀx, Ax ≤ b, x ≤ 1 with c ≥ 0
        /// has optimum 0 at x = 0 when b ≥ 0; with c of any sign the optimum is
        /// feasible and no worse than any feasible random point.
        #[test]
        fn optimum_beats_random_feasible_points(
            c in proptest::collection::vec(-1.0f64..1.0, 4),
            a in proptest::collection::vec(-1.0f64..1.0, 12),
            probe in proptest::collection::vec(0.0f64..1.0, 4),
        ) {
            let mut lp = LinearProgram::new(c.clone());
            let mut rows = Vec::new();
            for k in 0..3 {
                let row: Vec<f64> = a[4 * k..4 * k + 4].to_vec();
                // rhs chosen so that `probe` is feasible.
                let rhs: f64 = row.iter().zip(&probe).map(|(r, p)| r * p).sum::<f64>() + 0.1;
                lp.add_le(row.clone(), rhs).unwrap();
                rows.push((row, rhs));
            }
            for j in 0..4 {
                let mut e = vec![0.0; 4];
                e[j] = 1.0;
                lp.add_le(e, 1.0).unwrap();
            }
            let (x, f) = optimal(lp.solve().unwrap());
            let fp: f64 = c.iter().zip(&probe).map(|(a, b)| a * b).sum();
            prop_assert!(f <= fp + 1e-9);
            for (row, rhs) in rows {
                let v: f64 = row.iter().zip(&x).map(|(a, b)| a * b).sum();
                prop_assert!(v <= rhs + 1e-9);
            }
            prop_assert!(x.iter().all(|&v| (-1e-12..=1.0 + 1e-9).contains(&v)));
        }
    }
}
