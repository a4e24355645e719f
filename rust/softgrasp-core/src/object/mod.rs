//! Objects to grasp: parry primitives and triangle meshes, with the centre that wrenches are
//! taken about and the characteristic length that scales torques.
//!
//! An [`Object`] lives in its own frame (the frame of every fingertip pose). Primitives are
//! centred at the origin; cylinders and capsules have their axis along z (the thesis's
//! convention). Meshes are any triangle soup given as arrays — open or closed, convex or not —
//! held as a parry [`TriMesh`] with its BVH (see [`mesh`]). Lengths are in whatever unit the
//! geometry uses (many mesh files are in millimetres): every answer of the crate scales with
//! it.
//!
//! Sizes (radii, half-extents, a hull's or mesh's length) must lie in
//! `[`[`MIN_LENGTH`]`, `[`MAX_COORDINATE`]`]` and every coordinate within `±`[`MAX_COORDINATE`]
//! (`10⁻⁵⁰` to `10⁵⁰`), so that no area, volume or inertia derived from them overflows or
//! underflows: larger or smaller input is refused with an error saying so.

pub mod mesh;
pub mod ray;
pub mod window;

use nalgebra::Vector3;
use parry3d_f64::math::{Pose, Vector as PVector};
use parry3d_f64::query::Ray;
use parry3d_f64::shape::{
    Ball, Capsule, ConvexPolyhedron, Cuboid, Cylinder, Shape, SharedShape, TriMesh,
};

use crate::convert::{vector3_from_parry, vector3_to_parry};
use crate::error::{
    Error, MAX_COORDINATE, MIN_LENGTH, Result, check_coordinate, check_coordinate_rows,
    check_length, check_non_negative, fmt_num,
};

use std::f64::consts::FRAC_PI_2;

pub use mesh::MeshReport;
pub use ray::RayHit;

/// What an [`Object`] is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObjectKind {
    /// A ball of radius `R` centred at the origin.
    Sphere,
    /// A solid cylinder, axis z, centred at the origin.
    Cylinder,
    /// A box with the given half-extents, centred at the origin.
    Box,
    /// A capsule (segment of half-height `h` along z, radius `r`), centred at the origin.
    Capsule,
    /// The convex hull of a point set.
    ConvexHull,
    /// A triangle mesh (parry `TriMesh` with a BVH).
    Mesh,
}

impl ObjectKind {
    /// The lower-case name of the kind (`"sphere"`, …, `"mesh"`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Sphere => "sphere",
            Self::Cylinder => "cylinder",
            Self::Box => "box",
            Self::Capsule => "capsule",
            Self::ConvexHull => "convex_hull",
            Self::Mesh => "mesh",
        }
    }
}

/// An object to grasp: a parry shape in the object's frame, its centre (the reference point
/// of wrenches, normally the centre of mass), its volume when it encloses one, and a
/// characteristic length (the default torque scale).
#[derive(Clone)]
pub struct Object {
    shape: SharedShape,
    /// Pose of the parry shape in the object's frame (identity but for cylinders, whose parry
    /// axis is y).
    shape_pose: Pose,
    kind: ObjectKind,
    centre: Vector3<f64>,
    volume: Option<f64>,
    length: f64,
    /// Smooth corner normals of a mesh's faces (see [`mesh`]).
    corner_normals: Option<Vec<[Vector3<f64>; 3]>>,
}

impl std::fmt::Debug for Object {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Object")
            .field("kind", &self.kind)
            .field("centre", &self.centre)
            .field("volume", &self.volume)
            .field("length", &self.length)
            .finish()
    }
}

impl Object {
    /// A ball of radius `radius` > 0 at the origin.
    ///
    /// # Errors
    /// `radius` not finite or outside `[MIN_LENGTH, MAX_COORDINATE]`.
    pub fn sphere(radius: f64) -> Result<Self> {
        check_length("radius", radius)?;
        let volume = 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3);
        Ok(Self::primitive(
            SharedShape::new(Ball::new(radius)),
            Pose::IDENTITY,
            ObjectKind::Sphere,
            volume,
            radius,
        ))
    }

    /// A solid cylinder of radius `radius` > 0 and half-height `half_height` > 0, axis z.
    ///
    /// # Errors
    /// Either size not finite or outside `[MIN_LENGTH, MAX_COORDINATE]`.
    pub fn cylinder(radius: f64, half_height: f64) -> Result<Self> {
        check_length("radius", radius)?;
        check_length("half_height", half_height)?;
        let volume = std::f64::consts::PI * radius * radius * 2.0 * half_height;
        // parry's cylinder axis is y; turn it onto z.
        let pose = Pose::rotation(PVector::new(FRAC_PI_2, 0.0, 0.0));
        Ok(Self::primitive(
            SharedShape::new(Cylinder::new(half_height, radius)),
            pose,
            ObjectKind::Cylinder,
            volume,
            radius.hypot(half_height),
        ))
    }

    /// A box with half-extents `half_extents` (each > 0), centred at the origin.
    ///
    /// # Errors
    /// A half-extent not finite or outside `[MIN_LENGTH, MAX_COORDINATE]`.
    pub fn cuboid(half_extents: [f64; 3]) -> Result<Self> {
        for h in half_extents {
            check_length("half_extents", h)?;
        }
        let [a, b, c] = half_extents;
        Ok(Self::primitive(
            SharedShape::new(Cuboid::new(PVector::new(a, b, c))),
            Pose::IDENTITY,
            ObjectKind::Box,
            8.0 * a * b * c,
            (a * a + b * b + c * c).sqrt(),
        ))
    }

    /// A capsule: the points within `radius` > 0 of the segment `z ∈ [−h, h]`, `h` =
    /// `half_height` ≥ 0 (0: a ball).
    ///
    /// # Errors
    /// `radius` not finite or outside `[MIN_LENGTH, MAX_COORDINATE]`, `half_height` not
    /// finite, negative or above `MAX_COORDINATE`.
    pub fn capsule(radius: f64, half_height: f64) -> Result<Self> {
        check_length("radius", radius)?;
        check_coordinate("half_height", half_height)?;
        check_non_negative("half_height", half_height)?;
        let pi = std::f64::consts::PI;
        let volume = pi * radius * radius * (2.0 * half_height + 4.0 / 3.0 * radius);
        let a = PVector::new(0.0, 0.0, -half_height);
        let b = PVector::new(0.0, 0.0, half_height);
        Ok(Self::primitive(
            SharedShape::new(Capsule::new(a, b, radius)),
            Pose::IDENTITY,
            ObjectKind::Capsule,
            volume,
            half_height + radius,
        ))
    }

    /// The convex hull of `points` (at least 4, not all in a plane). The centre is the hull's
    /// centroid unless `centre` is given.
    ///
    /// # Errors
    /// Fewer than 4 points, a coordinate (of `points` or `centre`) not finite or beyond
    /// `±MAX_COORDINATE`, a flat hull, or a hull whose length (largest distance from the
    /// centre to a point) is below `MIN_LENGTH`.
    pub fn convex_hull(points: &[Vector3<f64>], centre: Option<Vector3<f64>>) -> Result<Self> {
        if points.len() < 4 {
            return Err(Error::invalid(
                "points",
                format!(
                    "a convex hull needs at least 4 points, got {}",
                    points.len()
                ),
            ));
        }
        check_coordinate_rows("points", points)?;
        if let Some(c) = &centre {
            check_centre(*c)?;
        }
        let pts: Vec<PVector> = points.iter().map(vector3_to_parry).collect();
        let hull = ConvexPolyhedron::from_convex_hull(&pts).ok_or_else(|| {
            Error::invalid(
                "points",
                "their convex hull is degenerate (all points on a plane, a line or one point)",
            )
        })?;
        let props = hull.mass_properties(1.0);
        let volume = if props.inv_mass > 0.0 {
            1.0 / props.inv_mass
        } else {
            0.0
        };
        if !(volume > 0.0 && volume.is_finite()) {
            return Err(Error::invalid(
                "points",
                "their convex hull has no volume (all points on a plane)",
            ));
        }
        let c = match centre {
            Some(c) => c,
            None => vector3_from_parry(props.local_com),
        };
        let length = check_object_length(max_distance(points, &c))?;
        Ok(Self {
            shape: SharedShape::new(hull),
            shape_pose: Pose::IDENTITY,
            kind: ObjectKind::ConvexHull,
            centre: c,
            volume: Some(volume),
            length,
            corner_normals: None,
        })
    }

    /// A triangle mesh from `vertices` and `faces` (indices into `vertices`). See
    /// [`mesh::build`] for what is checked, repaired and computed.
    pub fn mesh(
        vertices: &[Vector3<f64>],
        faces: &[[i64; 3]],
        centre: Option<Vector3<f64>>,
    ) -> Result<(Self, MeshReport)> {
        check_coordinate_rows("vertices", vertices)?;
        if let Some(c) = &centre {
            check_centre(*c)?;
        }
        let built = mesh::build(vertices, faces, centre)?;
        check_object_length(built.length)?;
        let obj = Self {
            shape: SharedShape::new(built.trimesh),
            shape_pose: Pose::IDENTITY,
            kind: ObjectKind::Mesh,
            centre: built.centre,
            volume: built.report.volume,
            length: built.length,
            corner_normals: Some(built.corner_normals),
        };
        Ok((obj, built.report))
    }

    fn primitive(
        shape: SharedShape,
        shape_pose: Pose,
        kind: ObjectKind,
        volume: f64,
        length: f64,
    ) -> Self {
        Self {
            shape,
            shape_pose,
            kind,
            centre: Vector3::zeros(),
            volume: Some(volume),
            length,
            corner_normals: None,
        }
    }

    /// What the object is.
    pub fn kind(&self) -> ObjectKind {
        self.kind
    }

    /// The reference point of wrenches (the centre of mass, for a closed mesh or a primitive).
    pub fn centre(&self) -> Vector3<f64> {
        self.centre
    }

    /// The enclosed volume (length unit cubed), `None` for an open or non-manifold mesh.
    pub fn volume(&self) -> Option<f64> {
        self.volume
    }

    /// The characteristic length: the largest distance from the centre to the object's
    /// surface points (vertices of a mesh or hull; the farthest point of a primitive).
    /// Invariant under rigid motions; the default torque scale of grasp wrenches.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The parry shape, and its pose in the object's frame.
    pub fn shape(&self) -> (&dyn Shape, &Pose) {
        (self.shape.as_ref(), &self.shape_pose)
    }

    /// The triangle mesh, for a mesh object.
    pub fn trimesh(&self) -> Option<&TriMesh> {
        self.shape.as_trimesh()
    }

    /// First hit of the ray `origin + t·dir`, `0 ≤ t ≤ max_t`, with the object's surface: the
    /// hit point and the unit surface normal there oriented along `dir` (into the object,
    /// as seen from the ray's side). `dir` must be a unit vector. See [`Object::cast_hit`].
    pub fn cast_ray(
        &self,
        origin: &Vector3<f64>,
        dir: &Vector3<f64>,
        max_t: f64,
    ) -> Option<(Vector3<f64>, Vector3<f64>)> {
        self.cast_hit(origin, dir, max_t)
            .map(|h| (h.point, h.normal))
    }

    /// [`Object::cast_ray`] with the faces the hit lies on: on a mesh the ray–triangle test
    /// is watertight and the normal at an edge or vertex is that of all the faces meeting
    /// there ([`ray`]); on a cylinder the cast is in closed form.
    pub fn cast_hit(
        &self,
        origin: &Vector3<f64>,
        dir: &Vector3<f64>,
        max_t: f64,
    ) -> Option<RayHit> {
        if let Some(rays) = self.mesh_rays() {
            // Meshes sit at the identity pose.
            return rays.cast(origin, dir, max_t);
        }
        if let Some(c) = self.shape.as_cylinder() {
            return ray::cylinder(c.radius, c.half_height, origin, dir, max_t);
        }
        let ray = Ray::new(vector3_to_parry(origin), vector3_to_parry(dir));
        let hit = self
            .shape
            .cast_ray_and_get_normal(&self.shape_pose, &ray, max_t, false)?;
        let p = origin + dir * hit.time_of_impact;
        let mut n = vector3_from_parry(hit.normal);
        let norm = n.norm();
        if !(norm > 0.0 && norm.is_finite()) {
            return None;
        }
        n /= norm;
        if n.dot(dir) < 0.0 {
            n = -n;
        }
        Some(RayHit {
            point: p,
            normal: n,
            faces: 1,
        })
    }

    /// The point of the object's surface closest to `p` (parry's point projection).
    pub fn closest_point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let proj = self
            .shape
            .project_point(&self.shape_pose, vector3_to_parry(p), false);
        vector3_from_parry(proj.point)
    }

    /// The mesh and its smooth normals, for ray casts ([`ray::MeshRays`]); `None` for
    /// primitives.
    pub fn mesh_rays(&self) -> Option<ray::MeshRays<'_>> {
        Some(ray::MeshRays {
            mesh: self.trimesh()?,
            corners: self.corner_normals.as_deref()?,
            length: self.length,
        })
    }
}

fn check_centre(c: Vector3<f64>) -> Result<Vector3<f64>> {
    if c.iter().all(|x| x.is_finite()) {
        c.iter().try_for_each(|&x| check_coordinate("centre", x))?;
        Ok(c)
    } else {
        Err(Error::invalid("centre", "must be finite, got NaN or inf"))
    }
}

/// An object's length (largest distance from its centre to its points), after checking it is
/// a size the crate computes with: finite and in `[MIN_LENGTH, MAX_COORDINATE]`·√12 at most
/// (the farthest two points within `±MAX_COORDINATE` can be).
fn check_object_length(length: f64) -> Result<f64> {
    if !(length.is_finite() && length >= MIN_LENGTH) {
        return Err(Error::invalid(
            "points",
            format!(
                "the object's size (largest distance from its centre to a point) must be \
                 finite and >= {} (MIN_LENGTH), got {}",
                fmt_num(MIN_LENGTH),
                fmt_num(length)
            ),
        ));
    }
    debug_assert!(length <= 4.0 * MAX_COORDINATE);
    Ok(length)
}

/// Largest `|p − c|` over `points` (0 for none).
pub(crate) fn max_distance(points: &[Vector3<f64>], c: &Vector3<f64>) -> f64 {
    points.iter().map(|p| (p - c).norm()).fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primitives_have_their_closed_form_volumes_and_lengths() {
        let s = Object::sphere(2.0).unwrap();
        assert!((s.volume().unwrap() - 32.0 / 3.0 * std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(s.length(), 2.0);
        let c = Object::cylinder(3.0, 4.0).unwrap();
        assert_eq!(c.length(), 5.0);
        // The cylinder's axis is z: a ray down the axis hits the top cap at z = 4.
        let (p, n) = c
            .cast_ray(&Vector3::new(0.0, 0.0, 10.0), &-Vector3::z(), 100.0)
            .unwrap();
        assert!((p.z - 4.0).abs() < 1e-12 && (n + Vector3::z()).norm() < 1e-12);
        let (p, _) = c
            .cast_ray(&Vector3::new(10.0, 0.0, 3.9), &-Vector3::x(), 100.0)
            .unwrap();
        assert!((p.x - 3.0).abs() < 1e-12);
        assert!(Object::capsule(1.0, -1.0).is_err());
        assert!(Object::cuboid([1.0, 0.0, 1.0]).is_err());
    }

    #[test]
    fn sizes_and_coordinates_are_bounded() {
        for bad in [1e51, 1e-51, 5e-324, -0.0, f64::NAN, f64::INFINITY, 1e308] {
            assert!(Object::sphere(bad).is_err(), "{bad}");
            assert!(Object::cylinder(1.0, bad).is_err(), "{bad}");
            assert!(Object::cuboid([1.0, bad, 1.0]).is_err(), "{bad}");
            assert!(Object::capsule(bad, 1.0).is_err(), "{bad}");
        }
        for good in [MIN_LENGTH, 1.0, MAX_COORDINATE] {
            let s = Object::sphere(good).unwrap();
            assert!(s.volume().unwrap().is_finite() && s.volume().unwrap() > 0.0);
        }
        let tet = [
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, 1.0, 0.0),
            Vector3::new(0.0, 0.0, 1.0),
        ];
        let scale = |s: f64| tet.iter().map(|p| p * s).collect::<Vec<_>>();
        // A hull of huge points had an infinite length (or 0: its centroid overflowed).
        for s in [1e100, 1.5e154, 1e300] {
            let e = Object::convex_hull(&scale(s), None)
                .unwrap_err()
                .to_string();
            assert!(e.contains("MAX_COORDINATE"), "{e}");
        }
        let e = Object::convex_hull(&scale(1e-60), Some(Vector3::zeros()))
            .unwrap_err()
            .to_string();
        assert!(e.contains("MIN_LENGTH"), "{e}");
        let one = Object::convex_hull(&tet, None).unwrap();
        for s in [1e-40, 1e40] {
            let h = Object::convex_hull(&scale(s), None).unwrap();
            assert!((h.length() / (one.length() * s) - 1.0).abs() < 1e-9, "{s}");
        }
        let faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        assert!(Object::mesh(&scale(1e200), &faces, None).is_err());
        assert!(Object::mesh(&scale(1e-60), &faces, None).is_err());
        assert!(Object::mesh(&tet, &faces, Some(Vector3::new(1e60, 0.0, 0.0))).is_err());
        assert!(Object::mesh(&scale(1e40), &faces, None).is_ok());
    }

    #[test]
    fn convex_hull_of_a_cube_is_the_box() {
        let pts: Vec<_> = (0..8)
            .map(|i| {
                Vector3::new(
                    if i & 1 == 0 { -1.0 } else { 1.0 },
                    if i & 2 == 0 { -1.0 } else { 1.0 },
                    if i & 4 == 0 { -1.0 } else { 1.0 },
                )
            })
            .collect();
        let h = Object::convex_hull(&pts, None).unwrap();
        assert!((h.volume().unwrap() - 8.0).abs() < 1e-9);
        assert!(h.centre().norm() < 1e-9);
        let flat: Vec<_> = pts.iter().map(|p| Vector3::new(p.x, p.y, 0.0)).collect();
        assert!(Object::convex_hull(&flat, None).is_err());
    }
}
