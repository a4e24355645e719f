//! Placing a fingertip on an object: rigid poses, and the first touch along the approach.
//!
//! A fingertip's pose is a 4 × 4 homogeneous rigid transform `[R t; 0 1]` from the fingertip's
//! frame to the object's; its third column `R e_z` is the approach direction. The fingertip
//! moves along it until it first touches the object (a parry shape cast); the first-touch
//! point and the object's surface normal there are the point contact of every point-contact
//! grasp tool (Dex-Net, graspnetAPI, GraspIt!).

mod ball_sweep;

use nalgebra::{Matrix3, Vector3};
use parry3d_f64::math::{Matrix, Pose, Rotation, Vector as PVector};
use parry3d_f64::query::{self, ShapeCastOptions, ShapeCastStatus};

use crate::convert::{vector3_from_parry, vector3_to_parry};
use crate::error::{Error, Result, fmt_num};
use crate::fingertip::{Fingertip, TipShape};
use crate::object::Object;

/// How far a pose's rotation block may be from orthonormal (`‖RᵀR − I‖_max`).
pub const RIGID_TOL: f64 = 1e-6;

/// A rigid pose of a fingertip in the object's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TipPose {
    /// Rotation (columns: the fingertip's x, y, z axes in the object's frame).
    pub rotation: Matrix3<f64>,
    /// Position of the fingertip's origin in the object's frame.
    pub translation: Vector3<f64>,
}

impl TipPose {
    /// The pose of a row-major 4 × 4 homogeneous matrix.
    ///
    /// # Errors
    /// Non-finite entries, a last row other than `(0, 0, 0, 1)`, or a rotation block that is
    /// not orthonormal with determinant +1 (within [`RIGID_TOL`]). A rotation block accepted
    /// within the tolerance is replaced by its nearest rotation (the polar factor, to
    /// round-off), so every length the fingertip defines is exact in the object's frame.
    pub fn from_matrix(m: &[f64; 16]) -> Result<Self> {
        if !m.iter().all(|x| x.is_finite()) {
            return Err(Error::invalid("pose", "must be finite, got NaN or inf"));
        }
        if m[12] != 0.0 || m[13] != 0.0 || m[14] != 0.0 || m[15] != 1.0 {
            return Err(Error::invalid(
                "pose",
                format!(
                    "is not a homogeneous transform: its last row must be (0, 0, 0, 1), got \
                     ({}, {}, {}, {})",
                    fmt_num(m[12]),
                    fmt_num(m[13]),
                    fmt_num(m[14]),
                    fmt_num(m[15])
                ),
            ));
        }
        let r = Matrix3::new(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]);
        let err = (r.transpose() * r - Matrix3::identity()).abs().max();
        if err > RIGID_TOL || r.determinant() <= 0.0 {
            return Err(Error::invalid(
                "pose",
                format!(
                    "is not a rigid transform: its rotation block must be orthonormal with \
                     determinant +1 (|RᵀR − I| = {}, det = {}; no scaling or mirroring)",
                    fmt_num(err),
                    fmt_num(r.determinant())
                ),
            ));
        }
        Ok(Self {
            rotation: orthonormalised(r),
            translation: Vector3::new(m[3], m[7], m[11]),
        })
    }

    /// The approach direction: the fingertip's z axis in the object's frame.
    pub fn approach(&self) -> Vector3<f64> {
        self.rotation.column(2).into_owned()
    }

    /// The pose moved by `d` along its approach direction.
    pub fn advanced(&self, d: f64) -> Self {
        Self {
            rotation: self.rotation,
            translation: self.translation + self.approach() * d,
        }
    }

    /// A point of the fingertip's frame in the object's frame.
    pub fn to_object(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.rotation * p + self.translation
    }

    /// A point of the object's frame in the fingertip's frame.
    pub fn to_tip(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.rotation.transpose() * (p - self.translation)
    }

    /// The pose as parry's.
    pub fn to_parry(&self) -> Pose {
        let c = |j: usize| vector3_to_parry(&self.rotation.column(j).into_owned());
        let rot = Rotation::from_mat3(&Matrix::from_cols(c(0), c(1), c(2))).normalize();
        Pose::from_parts(vector3_to_parry(&self.translation), rot)
    }
}

/// The nearest rotation to `r` (within [`RIGID_TOL`] of one): Newton–Schulz steps
/// `R ← R (3I − RᵀR)/2` towards the polar factor, which converge quadratically (an error of
/// 1e-6 is at round-off after two) and commute with rotations of the frame, so a rigidly moved
/// pose gets the rigidly moved rotation.
fn orthonormalised(mut r: Matrix3<f64>) -> Matrix3<f64> {
    for _ in 0..3 {
        let e = r.transpose() * r - Matrix3::identity();
        if e.abs().max() <= 4.0 * f64::EPSILON {
            break;
        }
        r -= r * e * 0.5;
    }
    r
}

/// Where a fingertip moving along its approach first touches an object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FirstTouch {
    /// The first-touch point on the object's surface.
    pub point: Vector3<f64>,
    /// The object's unit surface normal there, pointing into the object.
    pub normal: Vector3<f64>,
    /// Distance travelled along the approach until the touch.
    pub travel: f64,
}

/// Moves `tip` from `pose` along its approach until it touches `object`.
///
/// # Errors
/// The fingertip already overlaps the object at `pose`, or it never touches it.
pub fn first_touch(object: &Object, tip: &Fingertip, pose: &TipPose) -> Result<FirstTouch> {
    let (shape, shape_pose) = object.shape();
    let dir = pose.approach();
    let mut reach =
        (pose.translation - object.centre()).norm() + 2.0 * (object.length() + tip.size());
    if let (Some(mesh), TipShape::Ball { radius }) = (object.trimesh(), tip.tip_shape()) {
        return ball_touch(object, mesh, pose, &dir, radius, reach);
    }
    // The fingertip's front point on its axis reaches the surface where the axis does, so the
    // touch comes no later: a cheap ray cast bounds the shape cast (on a mesh it prunes the
    // BVH to the triangles just ahead of the fingertip).
    let half = 0.5 * tip.thickness();
    if let Some((p, _)) = object.cast_ray(&pose.translation, &dir, reach) {
        let axis_hit = (p - pose.translation).dot(&dir);
        if axis_hit > half {
            // (with slack for the shape cast's iterative tolerance)
            reach = axis_hit - half + 0.01 * tip.size();
        }
    }
    let opts = ShapeCastOptions {
        max_time_of_impact: reach,
        stop_at_penetration: true,
        ..Default::default()
    };
    let hit = query::cast_shapes(
        shape_pose,
        PVector::ZERO,
        shape,
        &pose.to_parry(),
        vector3_to_parry(&dir),
        tip.parry_shape(),
        opts,
    )
    .map_err(|_| {
        Error::Geometry("parry cannot cast this fingertip against this object".into())
            .because(crate::reason::Reason::CastFailed)
    })?
    .ok_or_else(misses)?;
    if hit.status == ShapeCastStatus::PenetratingOrWithinTargetDist || hit.time_of_impact <= 0.0 {
        return Err(overlaps());
    }
    if hit.status == ShapeCastStatus::Failed {
        return Err(
            Error::Geometry("parry's shape cast failed to converge".into())
                .because(crate::reason::Reason::CastFailed),
        );
    }
    let mut point = vector3_from_parry(shape_pose.transform_point(hit.witness1));
    let mut normal = -vector3_from_parry(shape_pose.transform_vector(hit.normal1));
    // The cast stops within its own tolerance of the touch (~1e-3 of a pad's size on a ball);
    // a contact query at the touching pose pins the witness point down to round-off.
    let at = pose.advanced(hit.time_of_impact).to_parry();
    if let Ok(Some(c)) =
        query::contact(shape_pose, shape, &at, tip.parry_shape(), 1e-3 * tip.size())
    {
        point = vector3_from_parry(c.point1);
        normal = vector3_from_parry(c.normal1) * -1.0;
    }
    let norm = normal.norm();
    let fallback = (norm > 0.0 && norm.is_finite()).then(|| normal / norm);
    let touching = pose.advanced(hit.time_of_impact);
    let touch = refine(
        object,
        &dir,
        0.5 * tip.thickness(),
        point,
        geometric_normal(tip, &touching, &point),
        fallback,
        hit.time_of_impact,
    );
    touch.ok_or_else(|| {
        Error::Geometry("no surface normal at the first touch".into())
            .because(crate::reason::Reason::NoNormal)
    })
}

/// [`first_touch`] of a ball fingertip on a mesh, in closed form ([`ball_sweep`]).
fn ball_touch(
    object: &Object,
    mesh: &parry3d_f64::shape::TriMesh,
    pose: &TipPose,
    dir: &Vector3<f64>,
    radius: f64,
    reach: f64,
) -> Result<FirstTouch> {
    let (t, point) =
        ball_sweep::ball_sweep(mesh, &pose.translation, dir, radius, reach).ok_or_else(misses)?;
    if t <= 0.0 {
        return Err(overlaps());
    }
    let centre = pose.translation + dir * t;
    let normal = (point - centre).normalize();
    refine(object, dir, radius, point, Some(normal), Some(normal), t).ok_or_else(|| {
        Error::Geometry("no surface normal at the first touch".into())
            .because(crate::reason::Reason::NoNormal)
    })
}

fn misses() -> Error {
    Error::invalid(
        "pose",
        "the fingertip misses the object: moving along its approach (+z) it never touches it",
    )
    .because(crate::reason::Reason::Miss)
}

fn overlaps() -> Error {
    Error::invalid(
        "pose",
        "the fingertip already overlaps the object at its pose: start it outside, approaching \
         along +z",
    )
    .because(crate::reason::Reason::StartsInside)
}

/// The normal a round fingertip defines at a touch: from the ball's centre, or the closest
/// point of the capsule's segment, to the touch point (`touching` is the fingertip's pose at
/// the touch). `None` for a flat pad.
fn geometric_normal(
    tip: &Fingertip,
    touching: &TipPose,
    point: &Vector3<f64>,
) -> Option<Vector3<f64>> {
    let q = touching.to_tip(point);
    let axis = match tip.tip_shape() {
        TipShape::Ball { .. } => Vector3::zeros(),
        TipShape::Capsule { half_length, .. } => {
            Vector3::new(q.x.clamp(-half_length, half_length), 0.0, 0.0)
        }
        TipShape::Box { .. } => return None,
    };
    let n = touching.rotation * (q - axis);
    let len = n.norm();
    (len > 0.0 && len.is_finite()).then(|| n / len)
}

/// The touch with the object's own surface normal at `point` (smooth on meshes, exact on
/// primitives): the same ray a patch's centre sample casts, back along the approach. At an
/// edge or vertex of the object no face's normal is the surface's: there the normal is the
/// one the fingertip's geometry defines (`geometric`, see [`geometric_normal`]), or for a
/// flat pad that of all the faces meeting there ([`crate::object::ray`]); `fallback` (the
/// shape cast's) where the ray does not confirm the point.
fn refine(
    object: &Object,
    dir: &Vector3<f64>,
    size: f64,
    point: Vector3<f64>,
    geometric: Option<Vector3<f64>>,
    fallback: Option<Vector3<f64>>,
    travel: f64,
) -> Option<FirstTouch> {
    let back = (2.0 * size).min(travel);
    let hit = object
        .cast_hit(&(point - dir * back), dir, 2.0 * back)
        .filter(|h| (h.point - point).norm() <= 1e-7 * object.length().max(size));
    let normal = match (hit, geometric) {
        (Some(h), Some(g)) if h.on_feature() => g,
        (Some(h), _) => h.normal,
        (None, g) => g.or(fallback)?,
    };
    Some(FirstTouch {
        point,
        normal,
        travel,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patch::PressureProfile;

    fn looking_down(z: f64) -> [f64; 16] {
        // x → x, y → −y, z → −z: approach −z from above.
        [
            1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, -1.0, z, 0.0, 0.0, 0.0, 1.0,
        ]
    }

    #[test]
    fn a_ball_dropped_on_a_sphere_touches_its_top() {
        let obj = Object::sphere(3.0).unwrap();
        let tip = Fingertip::ball(1.0, PressureProfile::Uniform).unwrap();
        let pose = TipPose::from_matrix(&looking_down(10.0)).unwrap();
        let t = first_touch(&obj, &tip, &pose).unwrap();
        assert!((t.travel - 6.0).abs() < 1e-9, "{}", t.travel);
        assert!((t.point - Vector3::new(0.0, 0.0, 3.0)).norm() < 1e-9);
        assert!((t.normal + Vector3::z()).norm() < 1e-9);
        let inside = TipPose::from_matrix(&looking_down(3.5)).unwrap();
        assert!(first_touch(&obj, &tip, &inside).is_err());
        let mut away = looking_down(10.0);
        away[3] = 10.0;
        let away = TipPose::from_matrix(&away).unwrap();
        let e = first_touch(&obj, &tip, &away).unwrap_err().to_string();
        assert!(e.contains("misses"), "{e}");
    }

    #[test]
    fn non_rigid_poses_are_refused() {
        // (entry of the matrix, its new value, what the refusal says); -1 at [0] is a mirror.
        for (i, x, says) in [(0, 2.0, "rigid"), (0, -1.0, ""), (14, 1.0, "last row")] {
            let mut m = looking_down(1.0);
            m[i] = x;
            let e = TipPose::from_matrix(&m).unwrap_err().to_string();
            assert!(e.contains(says), "{e}");
        }
        let p = TipPose::from_matrix(&looking_down(1.0)).unwrap();
        let q = Vector3::new(0.3, -0.2, 0.7);
        assert!((p.to_tip(&p.to_object(&q)) - q).norm() < 1e-15);
        let pp = p.to_parry();
        let a = vector3_from_parry(pp.transform_point(vector3_to_parry(&q)));
        assert!((a - p.to_object(&q)).norm() < 1e-12);
    }
}
