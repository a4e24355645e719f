//! A simplicial polytope in `R^D` grown one vertex at a time (beneath–beyond).
//!
//! It always holds a subset of the wrench points, so its facets give *inner* bounds of the
//! wrench hull: if the origin lies inside it at distance `δ` from every facet, the origin lies
//! at least `δ` deep in the hull too. Facets are `D` vertex indices (kept sorted), an outward
//! unit normal and an offset (`normal · x ≤ offset` inside).

use nalgebra::SVector;

/// Relative degeneracy threshold (times the length scale of the points, see `unit`).
const DEGENERATE: f64 = 1e-14;

/// One facet: `D` sorted vertex indices, outward unit normal, offset from the origin.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Facet<const D: usize> {
    pub verts: [u32; D],
    pub normal: SVector<f64, D>,
    pub offset: f64,
}

/// Reusable storage of a growing polytope (no allocation once warmed up).
#[derive(Debug)]
pub(crate) struct Polytope<const D: usize> {
    pub facets: Vec<Facet<D>>,
    ridges: Vec<[u32; D]>,
    keys: Vec<u64>,
    interior: SVector<f64, D>,
    /// Length scale of the points (the degeneracy thresholds are relative to it).
    unit: f64,
}

impl<const D: usize> Default for Polytope<D> {
    fn default() -> Self {
        Self {
            facets: Vec::new(),
            ridges: Vec::new(),
            keys: Vec::new(),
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
        debug_assert_eq!(simplex.len(), D + 1);
        self.facets.clear();
        self.unit = unit;
        self.interior = simplex
            .iter()
            .map(|&i| pts[i as usize])
            .sum::<SVector<f64, D>>()
            / (D as f64 + 1.0);
        for skip in 0..=D {
            let mut verts = [0u32; D];
            let mut k = 0;
            for (j, &v) in simplex.iter().enumerate() {
                if j != skip {
                    verts[k] = v;
                    k += 1;
                }
            }
            verts.sort_unstable();
            let f = self.make_facet(pts, verts)?;
            self.facets.push(f);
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

    /// Adds point `p` (which must lie beyond at least one facet by more than `vis_eps`):
    /// removes every facet that sees it and cones the horizon to it.
    pub fn add_point(
        &mut self,
        pts: &[SVector<f64, D>],
        p: u32,
        vis_eps: f64,
    ) -> Result<(), Degenerate> {
        let x = pts[p as usize];
        self.ridges.clear();
        let mut i = 0;
        while i < self.facets.len() {
            let f = self.facets[i];
            if f.normal.dot(&x) - f.offset > vis_eps {
                for skip in 0..D {
                    let mut r = [u32::MAX; D];
                    let mut k = 0;
                    for (j, &v) in f.verts.iter().enumerate() {
                        if j != skip {
                            r[k] = v;
                            k += 1;
                        }
                    }
                    self.ridges.push(r);
                }
                self.facets.swap_remove(i);
            } else {
                i += 1;
            }
        }
        if self.ridges.is_empty() {
            return Err(Degenerate);
        }
        // Sort the ridges to pair them up: as packed u64 keys when the indices fit (fast),
        // else as arrays. A ridge seen once is on the horizon; twice, inside the visible region.
        let bits = (64 / (D - 1)).min(32);
        let packable = bits >= 32 || pts.len() < (1usize << bits);
        let mut horizon = 0;
        if packable {
            self.keys.clear();
            for r in &self.ridges {
                self.keys.push(
                    r[..D - 1]
                        .iter()
                        .fold(0u64, |k, &v| (k << bits) | u64::from(v)),
                );
            }
            self.keys.sort_unstable();
            let mask = if bits >= 64 {
                u64::MAX
            } else {
                (1u64 << bits) - 1
            };
            let n = self.keys.len();
            let mut start = 0;
            while start < n {
                let mut end = start + 1;
                while end < n && self.keys[end] == self.keys[start] {
                    end += 1;
                }
                match end - start {
                    1 => {
                        let mut key = self.keys[start];
                        let mut verts = [p; D];
                        for j in (0..D - 1).rev() {
                            verts[j] = (key & mask) as u32;
                            key >>= bits;
                        }
                        verts.sort_unstable();
                        let f = self.make_facet(pts, verts)?;
                        self.facets.push(f);
                        horizon += 1;
                    }
                    2 => {}
                    _ => return Err(Degenerate),
                }
                start = end;
            }
            return if horizon < D { Err(Degenerate) } else { Ok(()) };
        }
        self.ridges.sort_unstable();
        let mut start = 0;
        let n = self.ridges.len();
        while start < n {
            let mut end = start + 1;
            while end < n && self.ridges[end] == self.ridges[start] {
                end += 1;
            }
            match end - start {
                1 => {
                    let mut verts = self.ridges[start];
                    verts[D - 1] = p;
                    verts.sort_unstable();
                    let f = self.make_facet(pts, verts)?;
                    self.facets.push(f);
                    horizon += 1;
                }
                2 => {}
                _ => return Err(Degenerate),
            }
            start = end;
        }
        if horizon < D { Err(Degenerate) } else { Ok(()) }
    }

    /// Hyperplane through `verts`, oriented away from the interior point.
    fn make_facet(&self, pts: &[SVector<f64, D>], verts: [u32; D]) -> Result<Facet<D>, Degenerate> {
        let o = pts[verts[0] as usize];
        let mut normal = hyperplane_normal(pts, &verts, self.unit)?;
        let side = normal.dot(&(o - self.interior));
        if side.abs() <= DEGENERATE * self.unit {
            return Err(Degenerate);
        }
        if side < 0.0 {
            normal = -normal;
        }
        let offset = verts
            .iter()
            .map(|&v| normal.dot(&pts[v as usize]))
            .sum::<f64>()
            / D as f64;
        Ok(Facet {
            verts,
            normal,
            offset,
        })
    }
}

/// Unit normal of the hyperplane through the `D` points `verts` (sign arbitrary).
fn hyperplane_normal<const D: usize>(
    pts: &[SVector<f64, D>],
    verts: &[u32; D],
    unit: f64,
) -> Result<SVector<f64, D>, Degenerate> {
    let o = pts[verts[0] as usize];
    if D == 3 {
        let a = pts[verts[1] as usize] - o;
        let b = pts[verts[2] as usize] - o;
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

    #[test]
    fn simplex_facets_are_outward_and_at_the_right_distance() {
        let pts = vec![
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, 1.0, 0.0),
            Vector3::new(0.0, 0.0, 1.0),
            Vector3::new(-1.0, -1.0, -1.0),
        ];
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
        let pts = vec![
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, 1.0, 0.0),
            Vector3::new(0.0, 0.0, 1.0),
            Vector3::new(-1.0, 0.0, 0.0),
            Vector3::new(0.0, -1.0, 0.0),
            Vector3::new(0.0, 0.0, -1.0),
        ];
        let mut p = Polytope::<3>::default();
        p.reset_simplex(&pts, &[0, 1, 2, 3], 1.0).unwrap();
        p.add_point(&pts, 4, 1e-12).unwrap();
        p.add_point(&pts, 5, 1e-12).unwrap();
        assert_eq!(p.facets.len(), 8);
        for f in &p.facets {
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
            p.add_point(&pts, i, 1e-12).unwrap();
        }
        assert_eq!(p.facets.len(), 64);
        for f in &p.facets {
            assert!((f.offset - 1.0 / 6f64.sqrt()).abs() < 1e-13);
        }
    }
}
