//! A simplicial polytope in `R^D` grown one vertex at a time (beneath–beyond), with facet
//! adjacency.
//!
//! It always holds a subset of the wrench points, so its facets give *inner* bounds of the
//! wrench hull: if the origin lies inside it at distance `δ` from every facet, the origin lies
//! at least `δ` deep in the hull too. Facets are `D` vertex indices, the `D` facets across their
//! ridges, an outward unit normal and an offset (`normal · x ≤ offset` inside).
//!
//! Adding a point removes the facets that see it (found by walking the adjacency from one
//! that does) and cones the horizon to it. A new facet on the horizon ridge between a removed
//! facet `F` and a kept facet `G` lies in the pencil of hyperplanes through that ridge, so its
//! plane is a non-negative combination of `F`'s and `G`'s: `O(D)` work instead of a `D × D`
//! solve, and a supporting plane of the old polytope even when the new point is within rounding
//! of the ridge (a sliver, whose plane through its vertices is noise). Only when that
//! combination cancels (normals more than about 150° apart: a very sharp ridge) is the plane
//! solved from the vertices.
//! The new facets are linked to each other through their shared `(D − 2)`-faces, matched in a
//! small hash table keyed by the faces' sorted vertex indices.

use nalgebra::SVector;

/// Relative degeneracy threshold (times the length scale of the points, see `unit`).
const DEGENERATE: f64 = 1e-14;

/// A pencil normal `a n_F + b n_G` (unit `n_F`, `n_G`) is used when its length is at least this
/// fraction of `|a| + |b|` (rounding then grows by at most `1/PENCIL_OK`); otherwise the
/// plane is solved from the vertices.
const PENCIL_OK: f64 = 0.25;

/// Offset of a removed facet (never the closest one).
const REMOVED: f64 = f64::INFINITY;

/// One facet: `D` vertex indices, the facet across each ridge (`neigh[k]` shares every vertex
/// but `verts[k]`), outward unit normal, offset from the origin.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Facet<const D: usize> {
    pub verts: [u32; D],
    pub neigh: [u32; D],
    pub normal: SVector<f64, D>,
    pub offset: f64,
}

impl<const D: usize> Facet<D> {
    /// Signed distance of `x` beyond this facet's plane.
    #[inline]
    fn dist(&self, x: &SVector<f64, D>) -> f64 {
        self.normal.dot(x) - self.offset
    }

    /// Whether this slot holds a live facet.
    #[inline]
    pub fn is_live(&self) -> bool {
        self.offset != REMOVED
    }
}

/// A new facet on the horizon: made from removed facet `from` by replacing its vertex
/// `slot` with the new point; `keep` is the kept facet across that ridge. `d_from > 0 ≥ d_keep`
/// are the distances of the new point beyond the two.
#[derive(Clone, Copy, Debug)]
struct HorizonRidge {
    from: u32,
    slot: usize,
    keep: u32,
    d_from: f64,
    d_keep: f64,
}

/// Reusable storage of a growing polytope (no allocation once warmed up).
#[derive(Debug)]
pub(crate) struct Polytope<const D: usize> {
    /// Facet slots; removed ones have offset [`REMOVED`] and are reused.
    pub facets: Vec<Facet<D>>,
    free: Vec<u32>,
    /// Visit stamp per facet slot (`== stamp`: seen to be visible in this step).
    mark: Vec<u32>,
    stamp: u32,
    /// Visible facets still to expand, with the new point's distance beyond them.
    stack: Vec<(u32, f64)>,
    visible: Vec<u32>,
    horizon: Vec<HorizonRidge>,
    /// Facets made in this step (freed again if the step is undone).
    created: Vec<u32>,
    /// Kept facets to relink to the new ones (facet, neighbour slot, new facet) once the step
    /// has succeeded.
    relink: Vec<(u32, usize, u32)>,
    /// Open-addressing table (key of a (D−2)-face of the horizon, new facet, slot, stamp) to
    /// link the new facets; a slot is occupied in this step iff its stamp is `stamp`.
    table: Vec<(u64, u32, u32, u32)>,
    /// The same when the vertex indices do not pack into a `u64`.
    wide_links: Vec<([u32; D], u32, u32)>,
    interior: SVector<f64, D>,
    /// Length scale of the points (the degeneracy thresholds are relative to it).
    unit: f64,
}

impl<const D: usize> Default for Polytope<D> {
    fn default() -> Self {
        Self {
            facets: Vec::new(),
            free: Vec::new(),
            mark: Vec::new(),
            stamp: 0,
            stack: Vec::new(),
            visible: Vec::new(),
            horizon: Vec::new(),
            created: Vec::new(),
            relink: Vec::new(),
            table: Vec::new(),
            wide_links: Vec::new(),
            interior: SVector::zeros(),
            unit: 1.0,
        }
    }
}

/// Why growing the polytope stopped being trustworthy (numerically degenerate facet).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Degenerate;

impl<const D: usize> Polytope<D> {
    /// Resets to the simplex on `simplex` (D + 1 affinely independent point indices); `unit`
    /// is the length scale of the points.
    pub fn reset_simplex(
        &mut self,
        pts: &[SVector<f64, D>],
        simplex: &[u32],
        unit: f64,
    ) -> Result<(), Degenerate> {
        debug_assert!(simplex.len() == D + 1 && D <= 6);
        self.facets.clear();
        self.free.clear();
        self.mark.clear();
        self.unit = unit;
        self.interior = simplex
            .iter()
            .map(|&i| pts[i as usize])
            .sum::<SVector<f64, D>>()
            / (D as f64 + 1.0);
        // Facet `skip` omits simplex vertex `skip`; across its ridge without simplex vertex `j`
        // lies facet `j`. Vertices in increasing order: sort the simplex once.
        let mut order = [(0u32, 0u32); 7];
        for (j, &v) in simplex.iter().enumerate() {
            order[j] = (v, j as u32);
        }
        order[..=D].sort_unstable();
        for skip in 0..=D {
            let mut verts = [0u32; D];
            let mut neigh = [0u32; D];
            let mut k = 0;
            for &(v, j) in &order[..=D] {
                if j as usize != skip {
                    verts[k] = v;
                    neigh[k] = j;
                    k += 1;
                }
            }
            let (normal, offset) = self.solve_plane(pts, &verts)?;
            self.facets.push(Facet {
                verts,
                neigh,
                normal,
                offset,
            });
            self.mark.push(0);
        }
        Ok(())
    }

    /// Index of the facet closest to the origin (smallest offset; negative if the origin is
    /// beyond it). Ties go to the lowest index, so the result is deterministic.
    pub fn closest_facet(&self) -> usize {
        let mut best = 0;
        let mut best_off = f64::INFINITY;
        for (i, f) in self.facets.iter().enumerate() {
            if f.offset < best_off {
                best_off = f.offset;
                best = i;
            }
        }
        best
    }

    /// Adds point `p`, which must lie beyond facet `start` by more than `vis_eps`: removes the
    /// facets that see it (the connected region around `start`) and cones the horizon to it.
    ///
    /// A facet sees `p` when `p` is beyond its plane by more than `δ = DEGENERATE·unit`, a bound
    /// on the rounding of that distance: facets `p` is on up to rounding (exact coplanarities,
    /// as in the generators of one contact patch) are all kept, not split by rounding noise
    /// into a region whose horizon is not a closed manifold. Each new facet's plane is then a
    /// non-negative combination of those of the removed and the kept facet across its horizon
    /// ridge (see [`Self::pencil_plane`]), so it supports the old polytope there however close
    /// `p` is to that ridge. (The threshold used to be `vis_eps`, 1e-13 and more: a kept facet
    /// `p` was up to that far beyond, next to a removed one `p` was barely beyond, put `p`
    /// within rounding of their ridge, and the plane through both cut deep into the polytope:
    /// ε 15 % low on wrench sets with points on a common flat up to ~1e-13.) On `Err` the
    /// polytope is as it was before the call.
    pub fn add_point(
        &mut self,
        pts: &[SVector<f64, D>],
        p: u32,
        start: usize,
        vis_eps: f64,
    ) -> Result<(), Degenerate> {
        let x = pts[p as usize];
        if !self.facets[start].is_live() || self.facets[start].dist(&x) <= vis_eps {
            return Err(Degenerate);
        }
        self.created.clear();
        self.relink.clear();
        let r = self.cone(pts, p, start);
        if r.is_err() {
            // Undo: free the facets made (nothing else was written).
            for i in 0..self.created.len() {
                let f = self.created[i];
                self.facets[f as usize].offset = REMOVED;
                self.free.push(f);
            }
        }
        r
    }

    /// The step of [`Self::add_point`]. Until it succeeds it only writes to the facets it makes
    /// (listed in `created`); then it relinks the kept facets and removes the visible ones.
    fn cone(&mut self, pts: &[SVector<f64, D>], p: u32, start: usize) -> Result<(), Degenerate> {
        let vis = DEGENERATE * self.unit;
        let x = pts[p as usize];
        let d_start = self.facets[start].dist(&x);
        self.next_stamp();
        let stamp = self.stamp;
        self.visible.clear();
        self.horizon.clear();
        self.stack.clear();
        self.stack.push((start as u32, d_start));
        self.mark[start] = stamp;
        while let Some((f, d_from)) = self.stack.pop() {
            self.visible.push(f);
            let neigh = self.facets[f as usize].neigh;
            for (slot, &g) in neigh.iter().enumerate() {
                if self.mark[g as usize] == stamp {
                    continue;
                }
                let d = self.facets[g as usize].dist(&x);
                if d > vis {
                    self.mark[g as usize] = stamp;
                    self.stack.push((g, d));
                } else {
                    self.horizon.push(HorizonRidge {
                        from: f,
                        slot,
                        keep: g,
                        d_from,
                        d_keep: d,
                    });
                }
            }
        }
        if self.horizon.len() < D {
            return Err(Degenerate);
        }
        // Cone the horizon to p. New facets take free slots, never a visible one (still read).
        self.wide_links.clear();
        let packable = D == 3 || (D <= 6 && pts.len() < (1 << 16));
        // Each (D−2)-face key is entered twice: a table at least twice that size.
        let entries = self.horizon.len() * (D - 1);
        let bits = (2 * entries).next_power_of_two().max(16).trailing_zeros();
        if self.table.len() < 1 << bits {
            self.table.resize(1 << bits, (0, 0, 0, 0));
        }
        let mut unmatched = 0usize;
        for h in 0..self.horizon.len() {
            let r = self.horizon[h];
            let (from, slot, keep) = (r.from, r.slot, r.keep);
            // The horizon ridge (sorted, as every facet's vertices are) with p merged in.
            let old = self.facets[from as usize].verts;
            let ridge: [u32; D] = std::array::from_fn(|j| {
                if j < slot {
                    old[j]
                } else {
                    old[(j + 1).min(D - 1)]
                }
            });
            // p's place: the number of ridge vertices below it (p itself on the ridge would be
            // a facet with a repeated vertex: numerical trouble).
            let at_p = ridge[..D - 1].iter().filter(|&&v| v < p).count();
            if at_p < D - 1 && ridge[at_p] == p {
                return Err(Degenerate);
            }
            let verts: [u32; D] = std::array::from_fn(|j| match j.cmp(&at_p) {
                std::cmp::Ordering::Less => ridge[j],
                std::cmp::Ordering::Equal => p,
                std::cmp::Ordering::Greater => ridge[j - 1],
            });
            let (normal, offset) = self.pencil_plane(pts, &verts, &r)?;
            let mut neigh = [u32::MAX; D];
            neigh[at_p] = keep;
            let id = self.alloc(Facet {
                verts,
                neigh,
                normal,
                offset,
            });
            self.created.push(id);
            // The kept facet will border the new one across the same ridge.
            let back = self.facets[keep as usize]
                .neigh
                .iter()
                .position(|&n| n == from)
                .ok_or(Degenerate)?;
            self.relink.push((keep, back, id));
            // Every other ridge of the new facet holds p and a (D−2)-face φ_m of the horizon
            // ridge (the ridge without its m-th vertex), shared with exactly one other new
            // facet: keyed by φ_m's sorted vertex indices, 16 bits each when they fit.
            let packed = ridge[..D - 1]
                .iter()
                .fold(0u128, |a, &v| (a << 16) | u128::from(v));
            for m in 0..D - 1 {
                let i = (if m < at_p { m } else { m + 1 }) as u32;
                if D == 3 {
                    unmatched = self.link(u64::from(ridge[1 - m]), id, i, bits, unmatched)?;
                } else if packable {
                    let low_bits = 16 * (D - 2 - m);
                    let high = (packed >> (low_bits + 16)) << low_bits;
                    let low = packed & ((1u128 << low_bits) - 1);
                    unmatched = self.link((high | low) as u64, id, i, bits, unmatched)?;
                } else {
                    let mut face = [u32::MAX; D];
                    for (t, j) in (0..D - 1).filter(|&j| j != m).enumerate() {
                        face[t] = ridge[j];
                    }
                    self.wide_links.push((face, id, i));
                }
            }
        }
        if packable {
            if unmatched != 0 {
                return Err(Degenerate);
            }
        } else {
            self.wide_links.sort_unstable_by_key(|l| l.0);
            link_pairs(&mut self.facets, &self.wide_links, |l| l.0)?;
        }
        for &(keep, back, id) in &self.relink {
            self.facets[keep as usize].neigh[back] = id;
        }
        for i in 0..self.visible.len() {
            let f = self.visible[i];
            self.facets[f as usize].offset = REMOVED;
            self.free.push(f);
        }
        Ok(())
    }

    /// Enters the (D−2)-face `key` of new facet `id`'s ridge `slot`: links it to the facet
    /// entered before with the same key, if any. Returns the updated count of faces seen once;
    /// a face seen a third time means the horizon is not a closed manifold.
    fn link(
        &mut self,
        key: u64,
        id: u32,
        slot: u32,
        bits: u32,
        unmatched: usize,
    ) -> Result<usize, Degenerate> {
        let mask = (1usize << bits) - 1;
        let mut h = (key.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - bits)) as usize;
        loop {
            let e = self.table[h];
            if e.3 != self.stamp {
                self.table[h] = (key, id, slot, self.stamp);
                return Ok(unmatched + 1);
            }
            if e.0 == key {
                if e.1 == u32::MAX {
                    return Err(Degenerate);
                }
                self.facets[e.1 as usize].neigh[e.2 as usize] = id;
                self.facets[id as usize].neigh[slot as usize] = e.1;
                self.table[h].1 = u32::MAX;
                return Ok(unmatched - 1);
            }
            h = (h + 1) & mask;
        }
    }

    /// Starts a new visit stamp (clearing the marks when the counter wraps).
    fn next_stamp(&mut self) {
        if self.stamp == u32::MAX {
            self.mark.iter_mut().for_each(|m| *m = 0);
            self.table.iter_mut().for_each(|e| e.3 = 0);
            self.stamp = 0;
        }
        self.stamp += 1;
    }

    /// Stores `f` in a free slot (or a new one) and returns its index.
    fn alloc(&mut self, f: Facet<D>) -> u32 {
        if let Some(i) = self.free.pop() {
            self.facets[i as usize] = f;
            i
        } else {
            self.facets.push(f);
            self.mark.push(0);
            (self.facets.len() - 1) as u32
        }
    }

    /// Plane through `verts` (= the ridge between removed facet `f` and kept facet `g`, plus
    /// the new point `x`) from the pencil of `f` and `g`: `(−d_g) f + d_f g` passes through `x`,
    /// where `d_f > δ ≥ d_g` are the distances of `x` beyond them (`δ` the visibility threshold
    /// of [`Self::add_point`]). For `d_g < 0` both weights are positive, so the plane supports
    /// the old polytope near the ridge; for `0 ≤ d_g ≤ δ` it is `g`'s plane. Solved from the
    /// vertices only when the combination cancels: also for `D = 3`, where the cross product
    /// is as cheap, since a new point within rounding of the ridge makes a sliver whose plane
    /// through the vertices is noise (it cut the planar hull of near-flat patch sets).
    fn pencil_plane(
        &self,
        pts: &[SVector<f64, D>],
        verts: &[u32; D],
        r: &HorizonRidge,
    ) -> Result<(SVector<f64, D>, f64), Degenerate> {
        let (f, g) = (&self.facets[r.from as usize], &self.facets[r.keep as usize]);
        if r.d_keep >= 0.0 {
            // `x` on the kept facet's plane, up to the visibility threshold: so is the new facet
            // (the plane through the vertices could cut into the polytope when `x` is also
            // that close to the removed facet's plane, i.e. to the ridge).
            return Ok((g.normal, g.offset));
        }
        let (a, b) = (-r.d_keep, r.d_from);
        let n = f.normal * a + g.normal * b;
        let len = n.norm();
        if len >= PENCIL_OK * (a + b) {
            let normal = n * (1.0 / len);
            let o = pts[verts[0] as usize];
            if normal.dot(&(o - self.interior)) > DEGENERATE * self.unit {
                // The same pencil for the offsets.
                return Ok((normal, (f.offset * a + g.offset * b) / len));
            }
        }
        self.solve_plane(pts, verts)
    }

    /// Plane through `verts` solved from the vertices, oriented away from the interior point.
    fn solve_plane(
        &self,
        pts: &[SVector<f64, D>],
        verts: &[u32; D],
    ) -> Result<(SVector<f64, D>, f64), Degenerate> {
        let o = pts[verts[0] as usize];
        let mut normal = hyperplane_normal(pts, verts, self.unit)?;
        let side = normal.dot(&(o - self.interior));
        if side.abs() <= DEGENERATE * self.unit {
            return Err(Degenerate);
        }
        if side < 0.0 {
            normal = -normal;
        }
        Ok((normal, offset_at_nearest(pts, verts, &normal)))
    }
}

/// The plane's offset `normal · v`, at its vertex `v` nearest the origin: rounding in `normal`
/// moves it least there (a facet near the origin may have a vertex a million times farther).
#[inline]
fn offset_at_nearest<const D: usize>(
    pts: &[SVector<f64, D>],
    verts: &[u32; D],
    normal: &SVector<f64, D>,
) -> f64 {
    let mut best = (f64::INFINITY, 0.0);
    for &v in verts {
        let p = &pts[v as usize];
        let r = p.norm_squared();
        if r < best.0 {
            best = (r, normal.dot(p));
        }
    }
    best.1
}

/// Links the new facets pairwise across the sorted `(key, facet, slot)` entries; a key seen
/// other than twice means the horizon is not a closed manifold (numerical trouble).
fn link_pairs<const D: usize, K: PartialEq + Copy>(
    facets: &mut [Facet<D>],
    links: &[(K, u32, u32)],
    key: impl Fn(&(K, u32, u32)) -> K,
) -> Result<(), Degenerate> {
    if !links.len().is_multiple_of(2) {
        return Err(Degenerate);
    }
    for (i, pair) in links.chunks_exact(2).enumerate() {
        let (a, b) = (pair[0], pair[1]);
        // Each key exactly twice: equal within the pair, different from the next pair.
        if key(&a) != key(&b) || links.get(2 * i + 2).is_some_and(|c| key(c) == key(&b)) {
            return Err(Degenerate);
        }
        facets[a.1 as usize].neigh[a.2 as usize] = b.1;
        facets[b.1 as usize].neigh[b.2 as usize] = a.1;
    }
    Ok(())
}

/// Unit normal of the hyperplane through the `D` points `verts` (sign arbitrary).
fn hyperplane_normal<const D: usize>(
    pts: &[SVector<f64, D>],
    verts: &[u32; D],
    unit: f64,
) -> Result<SVector<f64, D>, Degenerate> {
    if D == 3 {
        // The two shorter edges, from the vertex opposite the longest: a triangle with one
        // far vertex then never crosses two long, nearly parallel edges (whose cross product
        // would cancel: wrenches of very different sizes).
        let (p0, p1, p2) = (
            pts[verts[0] as usize],
            pts[verts[1] as usize],
            pts[verts[2] as usize],
        );
        let (l01, l02, l12) = (
            (p1 - p0).norm_squared(),
            (p2 - p0).norm_squared(),
            (p2 - p1).norm_squared(),
        );
        let (o, u, v) = if l12 >= l01 && l12 >= l02 {
            (p0, p1, p2)
        } else if l02 >= l01 {
            (p1, p0, p2)
        } else {
            (p2, p0, p1)
        };
        let (a, b) = (u - o, v - o);
        let mut n = SVector::<f64, D>::zeros();
        n[0] = a[1] * b[2] - a[2] * b[1];
        n[1] = a[2] * b[0] - a[0] * b[2];
        n[2] = a[0] * b[1] - a[1] * b[0];
        let len = n.norm();
        let scale = a.norm() * b.norm();
        if len <= DEGENERATE * scale.max(DEGENERATE * unit * unit) || len == 0.0 {
            return Err(Degenerate);
        }
        return Ok(n / len);
    }
    let o = pts[verts[0] as usize];
    // Null vector of the (D−1)×D edge matrix by Gaussian elimination with full pivoting.
    let mut m = [[0.0_f64; D]; D];
    for (row, &v) in m.iter_mut().zip(verts.iter().skip(1)) {
        let e = pts[v as usize] - o;
        row.copy_from_slice(e.as_slice());
    }
    let mut col_of = [0usize; D];
    let mut used = [false; D];
    for r in 0..D - 1 {
        let (mut pr, mut pc, mut pv) = (r, 0, -1.0);
        for (i, row) in m.iter().enumerate().take(D - 1).skip(r) {
            for (j, &x) in row.iter().enumerate() {
                if !used[j] && x.abs() > pv {
                    (pr, pc, pv) = (i, j, x.abs());
                }
            }
        }
        if pv <= DEGENERATE * unit {
            return Err(Degenerate);
        }
        m.swap(r, pr);
        used[pc] = true;
        col_of[r] = pc;
        let piv = m[r][pc];
        let pivot_row = m[r];
        for row in m.iter_mut().take(D - 1).skip(r + 1) {
            let f = row[pc] / piv;
            if f != 0.0 {
                for (x, &y) in row.iter_mut().zip(pivot_row.iter()) {
                    *x -= f * y;
                }
            }
        }
    }
    let free = (0..D).find(|&j| !used[j]).unwrap_or(D - 1);
    let mut n = SVector::<f64, D>::zeros();
    n[free] = 1.0;
    for r in (0..D - 1).rev() {
        let c = col_of[r];
        let mut acc = 0.0;
        for j in 0..D {
            if j != c {
                acc += m[r][j] * n[j];
            }
        }
        n[c] = -acc / m[r][c];
    }
    let len = n.norm();
    if !len.is_finite() || len == 0.0 {
        return Err(Degenerate);
    }
    Ok(n / len)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector3, Vector6};

    /// Adds point `i` from the facet it lies farthest beyond.
    fn add<const D: usize>(p: &mut Polytope<D>, pts: &[SVector<f64, D>], i: u32) {
        let x = pts[i as usize];
        let start = (0..p.facets.len())
            .filter(|&k| p.facets[k].is_live())
            .max_by(|&a, &b| p.facets[a].dist(&x).total_cmp(&p.facets[b].dist(&x)))
            .unwrap();
        p.add_point(pts, i, start, 1e-12).unwrap();
    }

    fn live<const D: usize>(p: &Polytope<D>) -> impl Iterator<Item = &Facet<D>> {
        p.facets.iter().filter(|f| f.is_live())
    }

    /// Every live facet: unit normal, all points on or below it, its vertices on it, and
    /// symmetric adjacency across ridges sharing `D − 1` vertices.
    fn check_hull<const D: usize>(p: &Polytope<D>, pts: &[SVector<f64, D>], tol: f64) {
        for (i, f) in p.facets.iter().enumerate().filter(|(_, f)| f.is_live()) {
            assert!((f.normal.norm() - 1.0).abs() < 1e-13);
            assert!(
                f.verts.windows(2).all(|w| w[0] < w[1]),
                "unsorted {:?}",
                f.verts
            );
            for x in pts {
                assert!(f.dist(x) <= tol, "point {} beyond facet {i}", f.dist(x));
            }
            for &v in &f.verts {
                assert!(f.dist(&pts[v as usize]).abs() <= tol);
            }
            for (k, &g) in f.neigh.iter().enumerate() {
                let g_f = &p.facets[g as usize];
                assert!(g_f.is_live(), "facet {i} borders a removed facet");
                assert!(g_f.neigh.contains(&(i as u32)));
                let shared = f.verts.iter().filter(|v| g_f.verts.contains(v)).count();
                assert_eq!(shared, D - 1);
                assert!(!g_f.verts.contains(&f.verts[k]));
            }
        }
    }

    /// Deterministic pseudo-random points in the cube `[-1, 1]^D`.
    fn cloud<const D: usize>(n: usize, seed: u64) -> Vec<SVector<f64, D>> {
        let mut x = seed;
        let mut next = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        (0..n).map(|_| SVector::from_fn(|_, _| next())).collect()
    }

    /// Grows the hull of `pts` from a simplex on its first `D + 1` points, adding every
    /// point outside, then checks it.
    fn grow_and_check<const D: usize>(pts: &[SVector<f64, D>]) -> Polytope<D> {
        let mut p = Polytope::<D>::default();
        let simplex: Vec<u32> = (0..=D as u32).collect();
        p.reset_simplex(pts, &simplex, 1.0).unwrap();
        for i in D as u32 + 1..pts.len() as u32 {
            let x = pts[i as usize];
            if live(&p).any(|f| f.dist(&x) > 1e-12) {
                add(&mut p, pts, i);
            }
        }
        check_hull(&p, pts, 1e-12);
        p
    }

    #[test]
    fn random_hulls_are_closed_convex_and_linked_3d() {
        for seed in 0..20 {
            let p = grow_and_check::<3>(&cloud::<3>(60, seed));
            // Euler: a simplicial 3-polytope with V vertices has 2V − 4 facets.
            let mut v: Vec<u32> = live(&p).flat_map(|f| f.verts).collect();
            v.sort_unstable();
            v.dedup();
            assert_eq!(live(&p).count(), 2 * v.len() - 4);
        }
    }

    #[test]
    fn random_hulls_are_closed_convex_and_linked_6d() {
        for seed in 0..10 {
            grow_and_check::<6>(&cloud::<6>(40, seed));
        }
    }

    #[test]
    fn pencil_planes_match_planes_solved_from_vertices() {
        let pts = cloud::<6>(40, 7);
        let p = grow_and_check::<6>(&pts);
        for f in live(&p) {
            let (n, off) = p.solve_plane(&pts, &f.verts).unwrap();
            assert!((n - f.normal).amax() < 1e-13, "{}", (n - f.normal).amax());
            assert!((off - f.offset).abs() < 1e-13);
        }
    }

    #[test]
    fn simplex_facets_are_outward_and_at_the_right_distance() {
        let (x, y, z) = (Vector3::x(), Vector3::y(), Vector3::z());
        let pts = vec![x, y, z, -(x + y + z)];
        let mut p = Polytope::<3>::default();
        p.reset_simplex(&pts, &[0, 1, 2, 3], 1.0).unwrap();
        assert_eq!(p.facets.len(), 4);
        for f in &p.facets {
            assert!((f.normal.norm() - 1.0).abs() < 1e-15);
            // Every vertex is on or below every facet.
            for x in &pts {
                assert!(f.normal.dot(x) <= f.offset + 1e-12);
            }
        }
        let c = p.facets[p.closest_facet()];
        // The face x + y + z = 1 is 1/sqrt(3) from the origin; the others are closer.
        assert!(c.offset < 1.0 / 3f64.sqrt());
        assert!(c.offset > 0.0);
    }

    #[test]
    fn adding_points_keeps_a_closed_convex_hull() {
        // Octahedron built from a simplex plus two points.
        let (x, y, z) = (Vector3::x(), Vector3::y(), Vector3::z());
        let pts = vec![x, y, z, -x, -y, -z];
        let mut p = Polytope::<3>::default();
        p.reset_simplex(&pts, &[0, 1, 2, 3], 1.0).unwrap();
        add(&mut p, &pts, 4);
        add(&mut p, &pts, 5);
        assert_eq!(live(&p).count(), 8);
        for f in live(&p) {
            assert!((f.offset - 1.0 / 3f64.sqrt()).abs() < 1e-14);
        }
    }

    #[test]
    fn six_dimensional_cross_polytope() {
        let mut pts = Vec::new();
        for j in 0..6 {
            let mut e = Vector6::zeros();
            e[j] = 1.0;
            pts.push(e);
            pts.push(-e);
        }
        // Simplex: +e0..+e5 and -e0 - ... (use -e0 as the seventh point).
        let mut p = Polytope::<6>::default();
        p.reset_simplex(&pts, &[0, 2, 4, 6, 8, 10, 1], 1.0).unwrap();
        for i in [3u32, 5, 7, 9, 11] {
            add(&mut p, &pts, i);
        }
        assert_eq!(live(&p).count(), 64);
        for f in live(&p) {
            assert!((f.offset - 1.0 / 6f64.sqrt()).abs() < 1e-13);
        }
    }
}
