//! Triangle meshes as objects: checked, lightly repaired, and measured.
//!
//! [`build`] accepts any triangle soup (vertices `(V, 3)`, faces `(F, 3)` of vertex indices)
//! and
//! - refuses non-finite vertices, indices outside `[0, V)`, and meshes with no area;
//! - drops degenerate faces (repeated indices or zero area; counted in [`MeshReport`]);
//! - decides whether the mesh is *closed and consistently oriented* — after merging vertices
//!   at identical positions (mesh files repeat vertices along texture seams), every edge is
//!   shared by exactly two faces that traverse it in opposite directions;
//! - for a closed mesh computes the enclosed volume and the centroid (the centre of mass of a
//!   uniform solid) by the divergence theorem, and orients the faces outwards;
//! - otherwise (an open, non-manifold or inconsistently oriented mesh) needs the centre from
//!   the user.
//!
//! The result is a parry [`TriMesh`] (with its BVH, used by ray and shape casts), and smooth
//! *corner normals*: at each corner of each face, the area-weighted mean of the normals of the
//! faces around that vertex (merged by position) that lie within [`CREASE_ANGLE`] of the
//! face's own — so curved surfaces get continuous normals while the sharp edges of boxes and
//! cylinder rims stay sharp. A patch sample's normal interpolates them barycentrically.

use nalgebra::Vector3;
use parry3d_f64::shape::TriMesh;
use std::collections::HashMap;

use super::max_distance;

/// Faces meeting at a vertex at a larger angle than this (radians, 45°) are not smoothed
/// together: the edge between them is a crease.
pub const CREASE_ANGLE: f64 = std::f64::consts::FRAC_PI_4;
use crate::convert::vector3_to_parry;
use crate::error::{Error, Result};

/// What [`build`] found in a mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshReport {
    /// Faces kept (after dropping degenerate ones).
    pub n_faces: usize,
    /// Degenerate faces dropped (repeated vertex indices or zero area).
    pub dropped_faces: usize,
    /// Closed and consistently oriented (every edge shared by two opposite faces).
    pub closed: bool,
    /// The faces were oriented inwards and have been flipped (closed meshes only).
    pub flipped: bool,
    /// Enclosed volume of a closed mesh (length unit cubed).
    pub volume: Option<f64>,
    /// Total area of the kept faces (length unit squared).
    pub area: f64,
}

/// A checked mesh, ready to be an [`super::Object`].
pub struct BuiltMesh {
    /// The parry mesh (faces oriented outwards when closed).
    pub trimesh: TriMesh,
    /// The centre: the user's, or the centroid of a closed mesh.
    pub centre: Vector3<f64>,
    /// Largest distance from the centre to a vertex.
    pub length: f64,
    /// What was found.
    pub report: MeshReport,
    /// Unit smooth normals at the three corners of every kept face (outwards for a closed
    /// mesh; along the faces' winding otherwise).
    pub corner_normals: Vec<[Vector3<f64>; 3]>,
}

impl std::fmt::Debug for BuiltMesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BuiltMesh")
            .field("centre", &self.centre)
            .field("length", &self.length)
            .field("report", &self.report)
            .finish()
    }
}

/// Checks, repairs and measures a triangle mesh (see the module docs).
///
/// # Errors
/// No vertices or faces, NaN/∞ vertices, indices out of range, zero total area, a
/// non-finite `centre`, or an open mesh without `centre`.
pub fn build(
    vertices: &[Vector3<f64>],
    faces: &[[i64; 3]],
    centre: Option<Vector3<f64>>,
) -> Result<BuiltMesh> {
    let nv = vertices.len();
    if nv < 3 || faces.is_empty() {
        return Err(Error::invalid(
            "mesh",
            format!(
                "needs at least 3 vertices and 1 face, got {nv} vertices and {} faces",
                faces.len()
            ),
        ));
    }
    if nv > u32::MAX as usize {
        return Err(Error::TooLarge(format!(
            "{nv} vertices: at most {} are supported",
            u32::MAX
        )));
    }
    if let Some(i) = vertices
        .iter()
        .position(|p| !p.iter().all(|c| c.is_finite()))
    {
        return Err(Error::invalid(
            "vertices",
            format!("must be finite, got NaN or inf in row {i}"),
        ));
    }
    if let Some(c) = centre
        && !c.iter().all(|x| x.is_finite())
    {
        return Err(Error::invalid("centre", "must be finite, got NaN or inf"));
    }
    let mut kept: Vec<[u32; 3]> = Vec::with_capacity(faces.len());
    let mut area = 0.0;
    for (i, f) in faces.iter().enumerate() {
        for &k in f {
            if k < 0 || k as usize >= nv {
                return Err(Error::invalid(
                    "faces",
                    format!("face {i} refers to vertex {k}, but indices must be in [0, {nv})"),
                ));
            }
        }
        let t = [f[0] as u32, f[1] as u32, f[2] as u32];
        let a = triangle_area(vertices, t);
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || a.is_nan() || a <= 0.0 {
            continue;
        }
        area += a;
        kept.push(t);
    }
    if kept.is_empty() || !(area > 0.0 && area.is_finite()) {
        return Err(Error::invalid(
            "mesh",
            "has zero area: every face is degenerate (repeated vertices or collinear points)",
        ));
    }
    let dropped_faces = faces.len() - kept.len();

    let canon = canonical_vertices(vertices);
    let closed = is_closed_oriented(&kept, &canon);
    let mut flipped = false;
    let mut volume = None;
    let mut centroid = None;
    if closed {
        let (v, c) = volume_and_centroid(vertices, &kept);
        let scale = max_distance(vertices, &c).max(f64::MIN_POSITIVE);
        if v.abs() > 1e-12 * scale.powi(3) && v.is_finite() {
            if v < 0.0 {
                kept.iter_mut().for_each(|t| t.swap(1, 2));
                flipped = true;
            }
            volume = Some(v.abs());
            centroid = Some(c);
        }
    }
    let centre = match (centre, centroid) {
        (Some(c), _) => c,
        (None, Some(c)) => c,
        (None, None) => {
            return Err(Error::invalid(
                "centre",
                "the mesh is open, non-manifold or not consistently oriented, so it has no \
                 well-defined centre of mass: pass centre=(x, y, z), the reference point of \
                 the grasp wrenches",
            ));
        }
    };
    let used: Vec<Vector3<f64>> = {
        let mut seen = vec![false; nv];
        kept.iter().flatten().for_each(|&k| seen[k as usize] = true);
        (0..nv).filter(|&k| seen[k]).map(|k| vertices[k]).collect()
    };
    let length = max_distance(&used, &centre);
    if !(length > 0.0 && length.is_finite()) {
        return Err(Error::invalid(
            "mesh",
            "its size overflows the floating-point range; rescale the vertices",
        ));
    }
    let n_faces = kept.len();
    let corner_normals = corner_normals(vertices, &kept, &canon);
    let trimesh = TriMesh::new(vertices.iter().map(vector3_to_parry).collect(), kept)
        .map_err(|e| Error::invalid("mesh", format!("parry refused it: {e:?}")))?;
    Ok(BuiltMesh {
        trimesh,
        centre,
        length,
        corner_normals,
        report: MeshReport {
            n_faces,
            dropped_faces,
            closed: volume.is_some(),
            flipped,
            volume,
            area,
        },
    })
}

fn triangle_area(v: &[Vector3<f64>], t: [u32; 3]) -> f64 {
    let (a, b, c) = (v[t[0] as usize], v[t[1] as usize], v[t[2] as usize]);
    0.5 * (b - a).cross(&(c - a)).norm()
}

/// Smooth normals at the corners of `faces` (see the module docs).
fn corner_normals(v: &[Vector3<f64>], faces: &[[u32; 3]], canon: &[u32]) -> Vec<[Vector3<f64>; 3]> {
    // Area-weighted face normals (the cross product is twice the area along the normal).
    let scaled: Vec<Vector3<f64>> = faces
        .iter()
        .map(|t| {
            let (a, b, c) = (v[t[0] as usize], v[t[1] as usize], v[t[2] as usize]);
            (b - a).cross(&(c - a))
        })
        .collect();
    let unit: Vec<Vector3<f64>> = scaled.iter().map(|n| n.normalize()).collect();
    let mut around: HashMap<u32, Vec<u32>> = HashMap::with_capacity(v.len());
    for (f, t) in faces.iter().enumerate() {
        for &k in t {
            around.entry(canon[k as usize]).or_default().push(f as u32);
        }
    }
    let cos_crease = CREASE_ANGLE.cos();
    faces
        .iter()
        .enumerate()
        .map(|(f, t)| {
            t.map(|k| {
                let sum = around[&canon[k as usize]]
                    .iter()
                    .filter(|&&g| unit[g as usize].dot(&unit[f]) >= cos_crease)
                    .fold(Vector3::zeros(), |s, &g| s + scaled[g as usize]);
                let n = sum.norm();
                if n > 0.0 && n.is_finite() {
                    sum / n
                } else {
                    unit[f]
                }
            })
        })
        .collect()
}

/// For each vertex, the index of the first vertex at the same position.
fn canonical_vertices(v: &[Vector3<f64>]) -> Vec<u32> {
    let mut first: HashMap<[u64; 3], u32> = HashMap::with_capacity(v.len());
    v.iter()
        .enumerate()
        .map(|(i, p)| {
            // +0.0 and −0.0 are one position.
            let key = [p.x + 0.0, p.y + 0.0, p.z + 0.0].map(f64::to_bits);
            *first.entry(key).or_insert(i as u32)
        })
        .collect()
}

/// Every directed edge used once and its reverse used once.
fn is_closed_oriented(faces: &[[u32; 3]], canon: &[u32]) -> bool {
    let mut directed: HashMap<(u32, u32), u32> = HashMap::with_capacity(3 * faces.len());
    for t in faces {
        let t = t.map(|k| canon[k as usize]);
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return false;
        }
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            *directed.entry((a, b)).or_insert(0) += 1;
        }
    }
    directed
        .iter()
        .all(|(&(a, b), &n)| n == 1 && directed.get(&(b, a)) == Some(&1))
}

/// Signed volume and centroid of a closed mesh (divergence theorem, about the mean vertex).
fn volume_and_centroid(v: &[Vector3<f64>], faces: &[[u32; 3]]) -> (f64, Vector3<f64>) {
    let o = faces
        .iter()
        .flatten()
        .fold(Vector3::zeros(), |s, &k| s + v[k as usize])
        / (3 * faces.len()) as f64;
    let mut vol = 0.0;
    let mut moment = Vector3::zeros();
    for t in faces {
        let (a, b, c) = (
            v[t[0] as usize] - o,
            v[t[1] as usize] - o,
            v[t[2] as usize] - o,
        );
        let dv = a.dot(&b.cross(&c)) / 6.0;
        vol += dv;
        moment += (a + b + c) * (dv / 4.0);
    }
    let c = if vol != 0.0 { o + moment / vol } else { o };
    (vol, c)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The unit cube `[0, 1]³` as 12 outward triangles, each face with its own 4 vertices
    /// (as mesh files store them).
    pub(crate) fn cube() -> (Vec<Vector3<f64>>, Vec<[i64; 3]>) {
        let mut v = Vec::new();
        let mut f = Vec::new();
        for axis in 0..3 {
            for side in [0.0, 1.0] {
                let (u, w) = ((axis + 1) % 3, (axis + 2) % 3);
                let base = v.len() as i64;
                for (a, b) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    let mut p = Vector3::zeros();
                    p[axis] = side;
                    p[u] = a;
                    p[w] = b;
                    v.push(p);
                }
                if side == 1.0 {
                    f.push([base, base + 1, base + 2]);
                    f.push([base, base + 2, base + 3]);
                } else {
                    f.push([base, base + 2, base + 1]);
                    f.push([base, base + 3, base + 2]);
                }
            }
        }
        (v, f)
    }

    #[test]
    fn a_closed_cube_has_its_volume_and_centroid() {
        let (v, f) = cube();
        let m = build(&v, &f, None).unwrap();
        assert!(m.report.closed && !m.report.flipped);
        assert!((m.report.volume.unwrap() - 1.0).abs() < 1e-12);
        assert!((m.centre - Vector3::repeat(0.5)).norm() < 1e-12);
        assert!((m.report.area - 6.0).abs() < 1e-12);
        // Inward-oriented: flipped, same volume.
        let inward: Vec<_> = f.iter().map(|t| [t[0], t[2], t[1]]).collect();
        let m = build(&v, &inward, None).unwrap();
        assert!(m.report.flipped && (m.report.volume.unwrap() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn an_open_mesh_needs_a_centre() {
        let (v, f) = cube();
        let e = build(&v, &f[1..], None).unwrap_err().to_string();
        assert!(e.contains("centre"), "{e}");
        let m = build(&v, &f[1..], Some(Vector3::zeros())).unwrap();
        assert!(!m.report.closed && m.report.volume.is_none());
    }

    #[test]
    fn bad_meshes_are_refused() {
        let (mut v, f) = cube();
        let e = build(&v, &[[0, 1, 99]], None).unwrap_err().to_string();
        assert!(e.contains("[0, 24)"), "{e}");
        assert!(build(&v, &[[0, -1, 2]], None).is_err());
        assert!(
            build(&v, &[[0, 0, 1]], None)
                .unwrap_err()
                .to_string()
                .contains("zero area")
        );
        v[3].x = f64::NAN;
        assert!(
            build(&v, &f, None)
                .unwrap_err()
                .to_string()
                .contains("row 3")
        );
        let line: Vec<_> = (0..3).map(|i| Vector3::new(i as f64, 0.0, 0.0)).collect();
        assert!(build(&line, &[[0, 1, 2]], Some(Vector3::zeros())).is_err());
    }
}
