//! Ray casts on meshes that agree at shared edges and vertices.
//!
//! A ray through a mesh edge or vertex crosses every triangle around it, yet a ray–triangle
//! test evaluated on each triangle alone can reject all of them by a rounding error (~1e-16):
//! the ray slips through the surface. Here a triangle counts as crossed when the ray's
//! barycentric coordinates are all ≥ −[`BARY_TOL`] (a band of 1e-9 of the triangle's size
//! around it, the same in every frame and unit), so every ray through an edge or vertex hits
//! the triangles around it and no ray slips through a closed mesh.
//!
//! The normal of a hit is then defined by the geometry, not by which triangle rounding
//! picks: the triangles crossed within [`TIE_TOL`] (relative to the object's length) of the
//! first crossing — all those around the edge or vertex the ray passes through — are the
//! hit's *faces*, and its normal is the normalised sum of their smooth normals at the hit
//! point. A hit inside one triangle has one face; [`RayHit::on_feature`] tells the others.

use nalgebra::Vector3;
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::partitioning::BvhNode;
use parry3d_f64::query::{Ray, RayCast};
use parry3d_f64::shape::TriMesh;

use crate::convert::{vector3_from_parry, vector3_to_parry};

/// How far outside a triangle, in barycentric coordinates, a ray still crosses it.
pub const BARY_TOL: f64 = 1e-9;
/// Crossings this close to the first one (times the object's length) are the same hit.
pub const TIE_TOL: f64 = 1e-9;
/// Most faces a hit gathers (a vertex of higher valence keeps the first ones found).
pub(crate) const MAX_FACES: usize = 32;

/// The cost of a BVH node in a best-first ray search: the `t ≤ max_t` at which `ray` enters
/// the node's box loosened by `margin` (solid: 0 from inside it), `f64::MAX` if it misses.
#[inline]
pub(crate) fn loosened_entry(node: &BvhNode, margin: f64, ray: &Ray, max_t: f64) -> f64 {
    node.aabb()
        .loosened(margin)
        .cast_local_ray(ray, max_t, true)
        .unwrap_or(f64::MAX)
}

/// Where a ray first meets an object's surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayHit {
    /// The hit point.
    pub point: Vector3<f64>,
    /// The unit surface normal there, oriented along the ray (into the object, as seen
    /// from the ray's side).
    pub normal: Vector3<f64>,
    /// Faces that meet at the hit: 1 inside a face, 2 on an edge, more at a vertex (for
    /// primitives: 1, or 2 on a rim or box edge).
    pub faces: usize,
}

impl RayHit {
    /// The ray meets the surface at an edge or vertex, where no single face's normal is the
    /// surface's.
    pub fn on_feature(&self) -> bool {
        self.faces > 1
    }
}

/// The normal of a hit on several faces: the normalised sum of their normals (`None` where a
/// face has none), each oriented along `dir`; where they cancel (a sheet seen edge-on), the
/// first face's. Give the faces in a fixed order (by index) so the sum is the same in every
/// frame.
pub(crate) fn tie_normal(
    normals: impl Iterator<Item = Option<Vector3<f64>>>,
    dir: &Vector3<f64>,
) -> Option<Vector3<f64>> {
    let mut sum = Vector3::zeros();
    let mut first = None;
    for n in normals.flatten() {
        let n = if n.dot(dir) < 0.0 { -n } else { n };
        first.get_or_insert(n);
        sum += n;
    }
    let first = first?;
    let len = sum.norm();
    Some(if len > 1e-6 { sum / len } else { first })
}

/// The ray parameter `t ∈ [0, max_t]` where `origin + t·dir` crosses the triangle `abc`
/// (either side) widened by [`BARY_TOL`] (Möller–Trumbore), if it does.
pub fn crossing(
    origin: &Vector3<f64>,
    dir: &Vector3<f64>,
    [a, b, c]: &[Vector3<f64>; 3],
    max_t: f64,
) -> Option<f64> {
    let (e1, e2) = (b - a, c - a);
    let p = dir.cross(&e2);
    let det = e1.dot(&p);
    if det.abs() <= 1e-14 * e1.norm() * e2.norm() || det.is_nan() {
        // The ray is parallel to the triangle's plane (or the triangle degenerate).
        return None;
    }
    let inv = 1.0 / det;
    let s = origin - a;
    let u = s.dot(&p) * inv;
    if u < -BARY_TOL {
        return None;
    }
    let q = s.cross(&e1);
    let v = dir.dot(&q) * inv;
    if v < -BARY_TOL || u + v > 1.0 + BARY_TOL {
        return None;
    }
    let t = e2.dot(&q) * inv;
    (t >= 0.0 && t <= max_t).then_some(t)
}

/// A mesh with its smooth corner normals, for ray casts.
pub struct MeshRays<'a> {
    /// The mesh.
    pub mesh: &'a TriMesh,
    /// Unit smooth normals at the corners of every face.
    pub corners: &'a [[Vector3<f64>; 3]],
    /// The object's characteristic length (the scale of [`TIE_TOL`]).
    pub length: f64,
}

impl MeshRays<'_> {
    fn triangle(&self, tri: u32) -> Option<[Vector3<f64>; 3]> {
        let idx = self.mesh.indices().get(tri as usize)?;
        let v = self.mesh.vertices();
        Some(idx.map(|k| vector3_from_parry(v[k as usize])))
    }

    fn tie(&self) -> f64 {
        TIE_TOL * self.length
    }

    /// First hit of the ray `origin + t·dir`, `0 ≤ t ≤ max_t` (`dir` a unit vector), over the
    /// whole mesh: a best-first search of its BVH, then the hit's faces.
    pub fn cast(&self, origin: &Vector3<f64>, dir: &Vector3<f64>, max_t: f64) -> Option<RayHit> {
        let ray = Ray::new(vector3_to_parry(origin), vector3_to_parry(dir));
        // Boxes loosened by the tie tolerance, so a ray along a box's face still enters it.
        let loose = self.tie();
        let node_cost = |node: &BvhNode, best: f64| loosened_entry(node, loose, &ray, best);
        let leaf_cost = |tri: u32, best: f64| -> Option<f64> {
            crossing(origin, dir, &self.triangle(tri)?, best)
        };
        let (_, t) = self.mesh.bvh().find_best(max_t, node_cost, leaf_cost)?;
        let p = origin + dir * t;
        let pad = vector3_to_parry(&Vector3::repeat(2.0 * loose));
        let around = Aabb::new(vector3_to_parry(&p) - pad, vector3_to_parry(&p) + pad);
        let mut faces = [0u32; MAX_FACES];
        let mut n = 0;
        for tri in self.mesh.bvh().intersect_aabb(&around) {
            if n == MAX_FACES {
                break;
            }
            if self.ties(tri, origin, dir, t, max_t) {
                faces[n] = tri;
                n += 1;
            }
        }
        self.hit(&faces[..n], p, dir)
    }

    /// Face `tri` is crossed within the tie tolerance of `t`.
    fn ties(
        &self,
        tri: u32,
        origin: &Vector3<f64>,
        dir: &Vector3<f64>,
        t: f64,
        max_t: f64,
    ) -> bool {
        let tie = self.tie();
        self.triangle(tri)
            .and_then(|v| crossing(origin, dir, &v, (t + tie).min(max_t.max(t))))
            .is_some_and(|s| s >= t - tie)
    }

    /// The hit at `p` on `faces` (sorted, so the sum is the same whatever the order found).
    fn hit(&self, faces: &[u32], p: Vector3<f64>, dir: &Vector3<f64>) -> Option<RayHit> {
        let mut sorted = faces.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        let normal = tie_normal(sorted.iter().map(|&tri| self.face_normal(tri, &p)), dir)?;
        Some(RayHit {
            point: p,
            normal,
            faces: sorted.len(),
        })
    }

    /// The smooth normal of face `tri` at `p` ([`Self::normal_at`] of its barycentric
    /// coordinates).
    fn face_normal(&self, tri: u32, p: &Vector3<f64>) -> Option<Vector3<f64>> {
        let [a, b, c] = self.triangle(tri)?;
        let n = (b - a).cross(&(c - a));
        let nn = n.norm_squared();
        if !(nn > 0.0 && nn.is_finite()) {
            return None;
        }
        let la = (c - b).cross(&(p - b)).dot(&n) / nn;
        let lb = (a - c).cross(&(p - c)).dot(&n) / nn;
        self.normal_at(tri, la, lb, 1.0 - la - lb)
    }

    /// The smooth normal of face `tri` at barycentric coordinates `(la, lb, lc)` (its corner
    /// normals interpolated, the coordinates clamped to the face), or its plane's normal where
    /// that is not defined.
    pub fn normal_at(&self, tri: u32, la: f64, lb: f64, lc: f64) -> Option<Vector3<f64>> {
        let corners = self.corners.get(tri as usize);
        if let Some([na, nb, nc]) = corners {
            let s = na * la.clamp(0.0, 1.0) + nb * lb.clamp(0.0, 1.0) + nc * lc.clamp(0.0, 1.0);
            let len = s.norm();
            if len > 0.0 && len.is_finite() {
                return Some(s / len);
            }
        }
        let [a, b, c] = self.triangle(tri)?;
        let n = (b - a).cross(&(c - a));
        let len = n.norm();
        (len > 0.0 && len.is_finite()).then(|| n / len)
    }
}

/// First hit of the ray `origin + t·dir` (`dir` a unit vector, `0 ≤ t ≤ max_t`) with the
/// surface of the solid cylinder `x² + y² ≤ r²`, `|z| ≤ h`, in closed form; on the rim (side
/// and cap within the tie tolerance) both faces, with the sum of their normals.
pub fn cylinder(
    r: f64,
    h: f64,
    origin: &Vector3<f64>,
    dir: &Vector3<f64>,
    max_t: f64,
) -> Option<RayHit> {
    let tie = TIE_TOL * r.hypot(h);
    let mut best: Option<(f64, Vector3<f64>)> = None;
    let mut offer = |t: f64, n: Vector3<f64>| {
        if t >= 0.0 && t <= max_t && best.is_none_or(|b| t < b.0) {
            best = Some((t, n));
        }
    };
    // Side: |(o + t d)_xy|² = r².
    let (a, b, c) = (
        dir.x * dir.x + dir.y * dir.y,
        origin.x * dir.x + origin.y * dir.y,
        origin.x * origin.x + origin.y * origin.y - r * r,
    );
    if a > 0.0 {
        let disc = b * b - a * c;
        if disc >= 0.0 {
            let sq = disc.sqrt();
            // Stable roots of a t² + 2 b t + c.
            let q = -(b + b.signum() * sq);
            let roots = if q != 0.0 { [q / a, c / q] } else { [0.0, 0.0] };
            for t in roots {
                let p = origin + dir * t;
                if p.z.abs() <= h + tie {
                    offer(t, Vector3::new(p.x, p.y, 0.0) / r);
                }
            }
        }
    }
    // Caps.
    if dir.z != 0.0 {
        for s in [-1.0, 1.0] {
            let t = (s * h - origin.z) / dir.z;
            let p = origin + dir * t;
            if p.x * p.x + p.y * p.y <= (r + tie) * (r + tie) {
                offer(t, Vector3::new(0.0, 0.0, s));
            }
        }
    }
    let (t, n) = best?;
    let p = origin + dir * t;
    let orient = |n: Vector3<f64>| if n.dot(dir) < 0.0 { -n } else { n };
    let mut normal = orient(n);
    let rho = p.x.hypot(p.y);
    let on_rim = (rho - r).abs() <= tie && (p.z.abs() - h).abs() <= tie;
    let mut faces = 1;
    if on_rim && rho > 0.0 {
        let side = Vector3::new(p.x / rho, p.y / rho, 0.0);
        let cap = Vector3::new(0.0, 0.0, p.z.signum());
        normal = (orient(side) + orient(cap)).normalize();
        faces = 2;
    } else if n.z == 0.0 {
        // The side's normal from the hit point itself (unit to round-off).
        normal = orient(Vector3::new(p.x / rho, p.y / rho, 0.0));
    }
    Some(RayHit {
        point: p,
        normal,
        faces,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_through_a_shared_edge_crosses_both_triangles() {
        let a = Vector3::new(0.0, 0.0, 0.0);
        let b = Vector3::new(1.0, 0.0, 0.0);
        let c = Vector3::new(0.0, 1.0, 0.0);
        let d = Vector3::new(1.0, 1.0, 0.0);
        let down = -Vector3::z();
        // Points on the diagonal b–c, perturbed by rounding-sized amounts.
        for k in 0..1000 {
            let s = k as f64 / 1000.0;
            let o = Vector3::new(1.0 - s, s, 1.0) + Vector3::new(1e-17, -1e-17, 0.0) * k as f64;
            let t1 = crossing(&o, &down, &[a, b, c], 10.0);
            let t2 = crossing(&o, &down, &[b, d, c], 10.0);
            assert!(t1.is_some() && t2.is_some(), "{s}");
        }
        // Far outside: no crossing.
        let o = Vector3::new(0.7, 0.7, 1.0);
        assert!(crossing(&o, &down, &[a, b, c], 10.0).is_none());
    }

    #[test]
    fn cylinder_rays_match_the_closed_form() {
        let (r, h) = (2.0, 3.0);
        let hit = cylinder(r, h, &Vector3::new(10.0, 0.0, 1.0), &-Vector3::x(), 100.0).unwrap();
        assert!((hit.point.x - 2.0).abs() < 1e-12 && hit.faces == 1);
        assert!((hit.normal + Vector3::x()).norm() < 1e-12);
        let hit = cylinder(r, h, &Vector3::new(0.5, 0.0, 9.0), &-Vector3::z(), 100.0).unwrap();
        assert!((hit.point.z - 3.0).abs() < 1e-12 && (hit.normal + Vector3::z()).norm() < 1e-12);
        // From inside: the exit point.
        let hit = cylinder(r, h, &Vector3::zeros(), &Vector3::x(), 100.0).unwrap();
        assert!((hit.point.x - 2.0).abs() < 1e-12);
        // Through the rim: both faces, the normal between them.
        let dir = Vector3::new(-1.0, 0.0, -1.0).normalize();
        let hit = cylinder(
            r,
            h,
            &(Vector3::new(2.0, 0.0, 3.0) - dir * 5.0),
            &dir,
            100.0,
        )
        .unwrap();
        assert_eq!(hit.faces, 2);
        assert!((hit.normal - dir).norm() < 1e-9);
        assert!(cylinder(r, h, &Vector3::new(10.0, 0.0, 5.0), &-Vector3::x(), 100.0).is_none());
    }
}
