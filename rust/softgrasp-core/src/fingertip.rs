//! Fingertips: the undeformed shape of a soft finger's tip, in its own frame, and the pressure
//! profile of its patches.
//!
//! Frame convention: the fingertip approaches the object along its **+z** axis (the pose's
//! third column); its *front* is its +z side. Shapes:
//! - [`TipShape::Ball`] of radius `r` centred at the frame's origin (a round fingertip);
//! - [`TipShape::Capsule`]: the points within `r` of the segment `x ∈ [−h, h]` on the
//!   frame's x axis (a finger lying across the approach, touching with its side);
//! - [`TipShape::Box`] with half-extents `(a, b, c)` centred at the origin: a parallel-jaw pad
//!   whose contact face is `z = +c`.
//!
//! Lengths in the object's unit.

use nalgebra::Vector3;
use parry3d_f64::math::Vector as PVector;
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Shape, SharedShape};

use crate::convert::vector3_to_parry;
use crate::error::{Result, check_non_negative, check_positive};
use crate::profile::PressureProfile;

/// The undeformed shape of a fingertip (see the module docs for its frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TipShape {
    /// A ball of radius `radius` at the origin.
    Ball {
        /// Radius `r` > 0.
        radius: f64,
    },
    /// A capsule around the segment `x ∈ [−half_length, half_length]`.
    Capsule {
        /// Radius `r` > 0.
        radius: f64,
        /// Half-length `h` ≥ 0 of the axis segment.
        half_length: f64,
    },
    /// A box (a parallel-jaw pad); its contact face is `z = +half_extents[2]`.
    Box {
        /// Half-extents `(a, b, c)`, each > 0.
        half_extents: [f64; 3],
    },
}

/// A fingertip: its shape and the pressure profile of its contact patches.
#[derive(Clone)]
pub struct Fingertip {
    shape: TipShape,
    profile: PressureProfile,
    parry: SharedShape,
}

impl std::fmt::Debug for Fingertip {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fingertip")
            .field("shape", &self.shape)
            .field("profile", &self.profile)
            .finish()
    }
}

impl Fingertip {
    /// A ball fingertip of radius `radius` > 0.
    pub fn ball(radius: f64, profile: PressureProfile) -> Result<Self> {
        check_positive("radius", radius)?;
        Ok(Self::new(TipShape::Ball { radius }, profile))
    }

    /// A capsule fingertip: radius `radius` > 0 around an x-axis segment of half-length
    /// `half_length` ≥ 0.
    pub fn capsule(radius: f64, half_length: f64, profile: PressureProfile) -> Result<Self> {
        check_positive("radius", radius)?;
        check_non_negative("half_length", half_length)?;
        Ok(Self::new(
            TipShape::Capsule {
                radius,
                half_length,
            },
            profile,
        ))
    }

    /// A box pad with half-extents `half_extents` (each > 0); contact face `z = +c`.
    pub fn cuboid(half_extents: [f64; 3], profile: PressureProfile) -> Result<Self> {
        for h in half_extents {
            check_positive("half_extents", h)?;
        }
        Ok(Self::new(TipShape::Box { half_extents }, profile))
    }

    fn new(shape: TipShape, profile: PressureProfile) -> Self {
        let parry = match shape {
            TipShape::Ball { radius } => SharedShape::new(Ball::new(radius)),
            TipShape::Capsule {
                radius,
                half_length,
            } => SharedShape::new(Capsule::new(
                PVector::new(-half_length, 0.0, 0.0),
                PVector::new(half_length, 0.0, 0.0),
                radius,
            )),
            TipShape::Box {
                half_extents: [a, b, c],
            } => SharedShape::new(Cuboid::new(PVector::new(a, b, c))),
        };
        Self {
            shape,
            profile,
            parry,
        }
    }

    /// The shape.
    pub fn tip_shape(&self) -> TipShape {
        self.shape
    }

    /// The pressure profile of its patches.
    pub fn profile(&self) -> PressureProfile {
        self.profile
    }

    /// The parry shape, in the fingertip's frame.
    pub fn parry_shape(&self) -> &dyn Shape {
        self.parry.as_ref()
    }

    /// Thickness along the approach axis z: `2r` (ball, capsule) or `2c` (box). An indentation
    /// must be smaller.
    pub fn thickness(&self) -> f64 {
        match self.shape {
            TipShape::Ball { radius } | TipShape::Capsule { radius, .. } => 2.0 * radius,
            TipShape::Box { half_extents } => 2.0 * half_extents[2],
        }
    }

    /// Radius about the z axis of the fingertip's footprint: every point of the fingertip is
    /// within it of the z axis.
    pub fn footprint_radius(&self) -> f64 {
        match self.shape {
            TipShape::Ball { radius } => radius,
            TipShape::Capsule {
                radius,
                half_length,
            } => radius + half_length,
            TipShape::Box {
                half_extents: [a, b, _],
            } => a.hypot(b),
        }
    }

    /// Largest distance of a fingertip point from its origin.
    pub fn size(&self) -> f64 {
        match self.shape {
            TipShape::Box {
                half_extents: [a, b, c],
            } => (a * a + b * b + c * c).sqrt(),
            // A ball's or capsule's farthest points lie on its footprint's rim.
            TipShape::Ball { .. } | TipShape::Capsule { .. } => self.footprint_radius(),
        }
    }

    /// The fingertip's back at `(u, v)`: the smallest `z` of its points on the line through
    /// `(u, v)` along the approach (`None` outside its footprint). A patch's rays start there,
    /// so every surface they meet before leaving the fingertip is inside it.
    pub fn back(&self, u: f64, v: f64) -> Option<f64> {
        let depth2 = match self.shape {
            TipShape::Ball { radius } => radius * radius - u * u - v * v,
            TipShape::Capsule {
                radius,
                half_length,
            } => {
                let a = (u.abs() - half_length).max(0.0);
                radius * radius - a * a - v * v
            }
            TipShape::Box {
                half_extents: [a, b, c],
            } => return (u.abs() <= a && v.abs() <= b).then_some(-c),
        };
        (depth2 >= 0.0).then(|| -depth2.sqrt())
    }

    /// Distance from the local point `p` to the fingertip's boundary, negative inside.
    pub fn signed_distance(&self, p: &Vector3<f64>) -> f64 {
        // parry's non-solid distance is already negative inside.
        self.parry
            .distance_to_local_point(vector3_to_parry(p), false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signed_distances_are_negative_inside() {
        let u = PressureProfile::Uniform;
        let b = Fingertip::ball(1.0, u).unwrap();
        assert!((b.signed_distance(&Vector3::new(0.0, 0.0, 0.25)) + 0.75).abs() < 1e-12);
        assert!((b.signed_distance(&Vector3::new(0.0, 2.0, 0.0)) - 1.0).abs() < 1e-12);
        let c = Fingertip::capsule(0.5, 2.0, u).unwrap();
        assert!((c.signed_distance(&Vector3::new(1.9, 0.0, 0.4)) + 0.1).abs() < 1e-12);
        assert_eq!(c.footprint_radius(), 2.5);
        let p = Fingertip::cuboid([1.0, 2.0, 0.5], u).unwrap();
        assert!((p.signed_distance(&Vector3::new(0.0, 0.0, 0.4)) + 0.1).abs() < 1e-12);
        assert_eq!(p.thickness(), 1.0);
        assert!(Fingertip::ball(0.0, u).is_err() && Fingertip::capsule(1.0, -1.0, u).is_err());
    }
}
