//! The first touch of a ball swept along a line with a triangle mesh, in closed form.
//!
//! A ball of radius `r` whose centre moves along `c(t) = c₀ + t·d` (`d` a unit vector) first
//! touches a triangle when `c(t)` enters the triangle's Minkowski sum with the ball: the slab
//! of the triangle's face offset by `±r`, the cylinders of radius `r` around its edges and the
//! balls of radius `r` at its vertices. Each is a linear or quadratic equation in `t`; the
//! earliest root over the triangles, found best-first in the BVH, is the touch. (parry's
//! general shape cast does the same by iteration and is several times slower on meshes.)

use nalgebra::Vector3;
use parry3d_f64::partitioning::BvhNode;
use parry3d_f64::query::Ray;
use parry3d_f64::shape::TriMesh;

use crate::convert::{vector3_from_parry, vector3_to_parry};
use crate::object::ray::loosened_entry;

/// The earliest touch `(t, point on the mesh)` with `0 ≤ t ≤ max_t`, if any; `t = 0` if the
/// ball starts overlapping a triangle. A best-first BVH search: a node's cost is the time the
/// centre's ray enters the node's box loosened by `r`, so nodes beyond the best touch so far
/// are never opened.
pub(super) fn ball_sweep(
    mesh: &TriMesh,
    c0: &Vector3<f64>,
    d: &Vector3<f64>,
    r: f64,
    max_t: f64,
) -> Option<(f64, Vector3<f64>)> {
    let origin = vector3_to_parry(c0);
    let ray = Ray::new(origin, vector3_to_parry(d));
    let verts = mesh.vertices();
    // Solid: a box the centre starts in is entered at t = 0.
    let node_cost = |node: &BvhNode, best: f64| loosened_entry(node, r, &ray, best);
    let leaf_cost = |tri: u32, best: f64| -> Option<(f64, Vector3<f64>)> {
        let idx = mesh.indices().get(tri as usize)?;
        let v = idx.map(|k| vector3_from_parry(verts[k as usize]));
        sweep_triangle(c0, d, r, &v, best)
    };
    mesh.bvh()
        .find_best(max_t, node_cost, leaf_cost)
        .map(|(_, hit)| hit)
}

/// Earliest touch with one triangle no later than `max_t`.
fn sweep_triangle(
    c0: &Vector3<f64>,
    d: &Vector3<f64>,
    r: f64,
    [a, b, c]: &[Vector3<f64>; 3],
    max_t: f64,
) -> Option<(f64, Vector3<f64>)> {
    let mut best: Option<(f64, Vector3<f64>)> = None;
    let mut offer = |t: f64, q: Vector3<f64>| {
        if t >= 0.0 && t <= max_t && best.is_none_or(|b| t < b.0) {
            best = Some((t, q));
        }
    };
    // Already overlapping: distance from c0 to the triangle below r.
    let q0 = closest_on_triangle(c0, a, b, c);
    if (q0 - c0).norm() < r {
        return Some((0.0, q0));
    }
    // Face: the centre crosses the plane offset by r on its side, inside the triangle.
    let n = (b - a).cross(&(c - a));
    let nn = n.norm();
    if nn > 0.0 {
        let n = n / nn;
        let dn = d.dot(&n);
        if dn != 0.0 {
            let h = (c0 - a).dot(&n);
            let side = h.signum();
            let t = (side * r - h) / dn;
            let x = c0 + d * t - n * (side * r);
            if inside_triangle(&x, a, b, c, &n) {
                offer(t, x);
            }
        }
    }
    // Edges: the centre reaches distance r from the segment's line, between its ends.
    for (p, q) in [(a, b), (b, c), (c, a)] {
        let e = q - p;
        let ee = e.norm_squared();
        if ee == 0.0 {
            continue;
        }
        let w = c0 - p;
        let dp = d - e * (d.dot(&e) / ee);
        let wp = w - e * (w.dot(&e) / ee);
        if let Some(t) = first_root(
            dp.norm_squared(),
            2.0 * dp.dot(&wp),
            wp.norm_squared() - r * r,
        ) {
            let s = (w + d * t).dot(&e) / ee;
            if (0.0..=1.0).contains(&s) {
                offer(t, p + e * s);
            }
        }
    }
    // Vertices.
    for p in [a, b, c] {
        let w = c0 - p;
        if let Some(t) = first_root(1.0, 2.0 * d.dot(&w), w.norm_squared() - r * r) {
            offer(t, *p);
        }
    }
    best
}

/// Smaller root of `a t² + b t + c = 0` (`a > 0`), if real.
fn first_root(a: f64, b: f64, c: f64) -> Option<f64> {
    if a <= 0.0 {
        return None;
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    // The numerically stable form of the smaller root.
    let sq = disc.sqrt();
    let t = if b >= 0.0 {
        (2.0 * c) / (-b - sq)
    } else {
        (-b - sq) / (2.0 * a)
    };
    t.is_finite().then_some(t)
}

fn inside_triangle(
    x: &Vector3<f64>,
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    c: &Vector3<f64>,
    n: &Vector3<f64>,
) -> bool {
    (b - a).cross(&(x - a)).dot(n) >= 0.0
        && (c - b).cross(&(x - b)).dot(n) >= 0.0
        && (a - c).cross(&(x - c)).dot(n) >= 0.0
}

/// Closest point of triangle `abc` to `p` (Ericson, *Real-Time Collision Detection*, 5.1.5).
fn closest_on_triangle(
    p: &Vector3<f64>,
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    c: &Vector3<f64>,
) -> Vector3<f64> {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ball_dropped_on_a_triangle_touches_its_face_edge_or_vertex() {
        let tri = [Vector3::zeros(), Vector3::x(), Vector3::y()];
        let down = -Vector3::z();
        let sweep = |c: Vector3<f64>| sweep_triangle(&c, &down, 1.0, &tri, 100.0);
        // Over the face.
        let (t, q) = sweep(Vector3::new(0.2, 0.2, 5.0)).unwrap();
        assert!((t - 4.0).abs() < 1e-12 && (q - Vector3::new(0.2, 0.2, 0.0)).norm() < 1e-12);
        // Beside the edge x = 0, 0.6 away: it meets the edge 0.8 above the plane.
        let (t, q) = sweep(Vector3::new(-0.6, 0.5, 5.0)).unwrap();
        assert!((t - 4.2).abs() < 1e-12, "{t}");
        assert!((q - Vector3::new(0.0, 0.5, 0.0)).norm() < 1e-12);
        // Beyond the vertex at the origin.
        let (t, q) = sweep(Vector3::new(-0.6, -0.6, 5.0)).unwrap();
        assert!((t - (5.0 - 0.28f64.sqrt())).abs() < 1e-12 && q.norm() < 1e-12);
        // Misses, and starts overlapping.
        assert!(sweep(Vector3::new(3.0, 3.0, 5.0)).is_none());
        assert_eq!(sweep(Vector3::new(0.2, 0.2, 0.5)).unwrap().0, 0.0);
    }
}
