//! Many parallel rays through a small window of a mesh: the rays a patch casts along a
//! fingertip's approach.
//!
//! The window is the square `[−f, f]²` of a *view frame* (a rotation and an origin; the rays
//! run along its +z, from `z_lo` to `z_hi`). Once per window, the triangles in the box it
//! sweeps (one BVH query) are projected into the view frame and binned on a `G × G` grid by
//! their footprint; each ray is then a point `(u, v)` of the plane, and crossing a triangle is
//! a 2-D barycentric test with the same tolerance as [`super::ray::crossing`] (watertight at
//! shared edges), its depth the plane's `z` there. The cost of a ray is that of the few
//! triangles in its cell, whatever the mesh's size.

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
use parry3d_f64::bounding_volume::Aabb;

use super::ray::{BARY_TOL, MAX_FACES, MeshRays, TIE_TOL, tie_normal};
use crate::convert::{vector3_from_parry, vector3_to_parry};

/// Fewest and most cells per side of the grid (chosen for about [`PER_CELL`] triangles a
/// cell).
const MIN_BINS: usize = 4;
const MAX_BINS: usize = 32;
/// Triangles a cell aims at.
const PER_CELL: usize = 2;

/// A triangle seen in the view frame.
#[derive(Debug, Clone, Copy)]
struct Flat {
    tri: u32,
    /// First vertex's `(u, v)`.
    q0: Vector2<f64>,
    /// `(u, v) − q0` ↦ the barycentric coordinates of the second and third vertices.
    inv: Matrix2<f64>,
    /// The vertices' `z`.
    z: Vector3<f64>,
}

impl Flat {
    /// `(λ1, λ2, z)` at `uv` if it is inside the triangle widened by [`BARY_TOL`].
    #[inline]
    fn at(&self, uv: &Vector2<f64>) -> Option<(f64, f64, f64)> {
        let l = self.inv * (uv - self.q0);
        let (l1, l2) = (l.x, l.y);
        if l1 < -BARY_TOL || l2 < -BARY_TOL || l1 + l2 > 1.0 + BARY_TOL {
            return None;
        }
        let z = self.z.x + l1 * (self.z.y - self.z.x) + l2 * (self.z.z - self.z.x);
        Some((l1, l2, z))
    }
}

/// A hit of a window's ray.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowHit {
    /// Depth of the hit along the rays (view frame `z`).
    pub z: f64,
    /// Unit normal in the object's frame, oriented along the rays.
    pub normal: Vector3<f64>,
    /// Faces meeting at the hit (1 inside a face; see [`super::RayHit::faces`]).
    pub faces: usize,
}

/// Parallel rays through a window of a mesh (module docs).
pub struct Window<'a> {
    rays: MeshRays<'a>,
    /// The rays' direction in the object's frame.
    dir: Vector3<f64>,
    f: f64,
    /// Cells per side.
    bins: usize,
    z_lo: f64,
    z_hi: f64,
    tie: f64,
    /// Start of each cell's run in `cells` (`G² + 1` offsets).
    start: Vec<u32>,
    cells: Vec<u32>,
    flats: Vec<Flat>,
}

impl<'a> Window<'a> {
    /// The window `[−f, f]²` of the view frame `(rotation, origin)` (columns of `rotation`:
    /// the frame's axes in the object's frame), for rays from `z_lo` to `z_hi`.
    pub fn new(
        rays: MeshRays<'a>,
        rotation: &Matrix3<f64>,
        origin: &Vector3<f64>,
        f: f64,
        z_lo: f64,
        z_hi: f64,
    ) -> Self {
        let to_view = |p: &Vector3<f64>| rotation.transpose() * (p - origin);
        let mut lo = Vector3::repeat(f64::INFINITY);
        let mut hi = Vector3::repeat(f64::NEG_INFINITY);
        for corner in 0..8 {
            let sx = if corner & 1 == 0 { -f } else { f };
            let sy = if corner & 2 == 0 { -f } else { f };
            let sz = if corner & 4 == 0 { z_lo } else { z_hi };
            let q = rotation * Vector3::new(sx, sy, sz) + origin;
            lo = lo.inf(&q);
            hi = hi.sup(&q);
        }
        let pad = Vector3::repeat(1e-6 * (f + (z_hi - z_lo).abs()));
        let aabb = Aabb::new(vector3_to_parry(&(lo - pad)), vector3_to_parry(&(hi + pad)));
        let verts = rays.mesh.vertices();
        let candidates: Vec<u32> = rays.mesh.bvh().intersect_aabb(&aabb).collect();
        let bins = ((candidates.len() / PER_CELL) as f64)
            .sqrt()
            .ceil()
            .clamp(MIN_BINS as f64, MAX_BINS as f64) as usize;
        let cell = |x: f64| {
            (((x + f) / (2.0 * f)) * bins as f64)
                .floor()
                .clamp(0.0, (bins - 1) as f64) as usize
        };
        let mut flats = Vec::with_capacity(candidates.len());
        let mut spans = Vec::with_capacity(candidates.len());
        let mut count = vec![0u32; bins * bins + 1];
        for tri in candidates {
            let Some(idx) = rays.mesh.indices().get(tri as usize) else {
                continue;
            };
            let q = idx.map(|k| to_view(&vector3_from_parry(verts[k as usize])));
            let (lo_x, hi_x) = (
                q[0].x.min(q[1].x).min(q[2].x),
                q[0].x.max(q[1].x).max(q[2].x),
            );
            let (lo_y, hi_y) = (
                q[0].y.min(q[1].y).min(q[2].y),
                q[0].y.max(q[1].y).max(q[2].y),
            );
            if hi_x < -f || lo_x > f || hi_y < -f || lo_y > f {
                continue;
            }
            let (e1, e2) = (q[1] - q[0], q[2] - q[0]);
            let det = e1.x * e2.y - e1.y * e2.x;
            // Seen edge-on (as a ray parallel to its plane in `ray::crossing`): no crossing.
            if det.is_nan() || det.abs() <= 1e-14 * e1.norm() * e2.norm() {
                continue;
            }
            let inv = Matrix2::new(e2.y, -e2.x, -e1.y, e1.x) / det;
            // Binned by its footprint widened by the tolerance, so a ray through an edge
            // finds every triangle around it in its cell.
            let size = e1.norm().max(e2.norm()).max((q[2] - q[1]).norm());
            let m = 2.0 * BARY_TOL * size;
            let span = (
                cell(lo_x - m),
                cell(hi_x + m),
                cell(lo_y - m),
                cell(hi_y + m),
            );
            for i in span.0..=span.1 {
                for j in span.2..=span.3 {
                    count[i * bins + j + 1] += 1;
                }
            }
            spans.push(span);
            flats.push(Flat {
                tri,
                q0: q[0].xy(),
                inv,
                z: Vector3::new(q[0].z, q[1].z, q[2].z),
            });
        }
        for k in 1..count.len() {
            count[k] += count[k - 1];
        }
        let mut fill = count.clone();
        let mut cells = vec![0u32; count[bins * bins] as usize];
        for (k, span) in spans.into_iter().enumerate() {
            for i in span.0..=span.1 {
                for j in span.2..=span.3 {
                    let c = i * bins + j;
                    cells[fill[c] as usize] = k as u32;
                    fill[c] += 1;
                }
            }
        }
        let tie = TIE_TOL * rays.length;
        Self {
            rays,
            dir: rotation.column(2).into_owned(),
            f,
            bins,
            z_lo,
            z_hi,
            tie,
            start: count,
            cells,
            flats,
        }
    }

    /// The first hit of the ray at `uv` with `from ≤ z ≤ z_hi` (`from` ≥ the window's `z_lo`);
    /// `None` where it misses or `uv` is outside the window.
    pub fn cast(&self, uv: Vector2<f64>, from: f64) -> Option<WindowHit> {
        let z_lo = from.max(self.z_lo);
        let (f, g) = (self.f, self.bins as f64);
        if !(uv.x.abs() <= f && uv.y.abs() <= f) {
            return None;
        }
        let i = (((uv.x + f) / (2.0 * f)) * g).floor().clamp(0.0, g - 1.0) as usize;
        let j = (((uv.y + f) / (2.0 * f)) * g).floor().clamp(0.0, g - 1.0) as usize;
        let c = i * self.bins + j;
        let run = &self.cells[self.start[c] as usize..self.start[c + 1] as usize];
        // One pass: the crossings no deeper than the best so far plus the tie tolerance.
        let mut found = [(0.0f64, 0.0f64, 0.0f64, 0u32); MAX_FACES];
        let mut n = 0;
        let mut best = f64::INFINITY;
        for &k in run {
            let flat = &self.flats[k as usize];
            let Some((l1, l2, z)) = flat.at(&uv) else {
                continue;
            };
            if z < z_lo || z > self.z_hi || z > best + self.tie {
                continue;
            }
            if z < best {
                best = z;
                // Drop the crossings now too deep to tie with the best.
                let mut m = 0;
                for e in 0..n {
                    if found[e].0 <= best + self.tie {
                        found[m] = found[e];
                        m += 1;
                    }
                }
                n = m;
            }
            if n < MAX_FACES {
                found[n] = (z, l1, l2, flat.tri);
                n += 1;
            }
        }
        if n == 0 {
            return None;
        }
        let found = &mut found[..n];
        // The same sum whatever order the cell lists the faces in.
        found.sort_unstable_by_key(|e| e.3);
        let normals = found
            .iter()
            .map(|&(_, l1, l2, tri)| self.rays.normal_at(tri, 1.0 - l1 - l2, l1, l2));
        Some(WindowHit {
            z: best,
            normal: tie_normal(normals, &self.dir)?,
            faces: n,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::object::Object;

    #[test]
    fn window_rays_match_single_ray_casts() {
        let (v, f) = crate::object::mesh::tests::cube();
        let verts: Vec<Vector3<f64>> = v;
        let (obj, _) = Object::mesh(&verts, &f, None).unwrap();
        let rays = obj.mesh_rays().unwrap();
        // Looking down −z from above the cube, rotated about z.
        let (s, c) = (0.3f64.sin(), 0.3f64.cos());
        let rot = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
            * Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
        let origin = Vector3::new(0.5, 0.5, 3.0);
        let w = Window::new(rays, &rot, &origin, 0.45, 0.0, 6.0);
        for k in 0..50 {
            let uv = Vector2::new(-0.3 + 0.012 * k as f64, 0.3 - 0.012 * k as f64);
            let start = rot * Vector3::new(uv.x, uv.y, 0.0) + origin;
            let dir = rot.column(2).into_owned();
            let one = obj.cast_hit(&start, &dir, 6.0).unwrap();
            let hit = w.cast(uv, 0.0).unwrap();
            let p = rot * Vector3::new(uv.x, uv.y, hit.z) + origin;
            assert!((p - one.point).norm() < 1e-12, "{k}");
            assert!((hit.normal - one.normal).norm() < 1e-12, "{k}");
            assert_eq!(hit.faces, one.faces, "{k}");
        }
        assert!(w.cast(Vector2::new(0.5, 0.0), 0.0).is_none());
    }
}
