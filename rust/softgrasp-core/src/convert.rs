//! The one boundary between parry's glam vectors and nalgebra.
//!
//! parry 0.31 speaks glam (`DVec2`/`DVec3` through glamx); the rest of the crate speaks
//! nalgebra (`Vector2`, `Vector3`, wrench vectors). Every conversion between the two goes
//! through this module, so no other file needs both vocabularies.

use nalgebra::{Vector2, Vector3};

/// A parry 2-D vector (`glam::DVec2`).
pub type ParryVector2 = parry2d_f64::math::Vector;
/// A parry 3-D vector (`glam::DVec3`).
pub type ParryVector3 = parry3d_f64::math::Vector;

/// parry 2-D vector → nalgebra.
#[inline]
pub fn vector2_from_parry(v: ParryVector2) -> Vector2<f64> {
    Vector2::new(v.x, v.y)
}

/// nalgebra 2-D vector → parry.
#[inline]
pub fn vector2_to_parry(v: &Vector2<f64>) -> ParryVector2 {
    ParryVector2::new(v.x, v.y)
}

/// parry 3-D vector → nalgebra.
#[inline]
pub fn vector3_from_parry(v: ParryVector3) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

/// nalgebra 3-D vector → parry.
#[inline]
pub fn vector3_to_parry(v: &Vector3<f64>) -> ParryVector3 {
    ParryVector3::new(v.x, v.y, v.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_are_exact() {
        let a = Vector2::new(0.1, -3.5e7);
        assert_eq!(vector2_from_parry(vector2_to_parry(&a)), a);
        let b = Vector3::new(-0.0, 1e-300, 42.25);
        assert_eq!(vector3_from_parry(vector3_to_parry(&b)), b);
    }
}
