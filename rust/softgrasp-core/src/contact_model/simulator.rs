//! Soft-contact coefficients for simulators, from a patch.
//!
//! MuJoCo's `condim = 4` contact adds torsional friction, `condim = 6` also rolling friction,
//! with a `friction` triple `(sliding, torsional, rolling)` per geom (or five per `<pair>`):
//! sliding is Coulomb's μ; torsional and rolling are *lengths*, the torque about the normal
//! (and about a tangent) per newton of normal force. With the elliptic cone
//! (`cone="elliptic"`) MuJoCo's friction set is `f_n ≥ √(f_1²/μ² + f_2²/μ² + τ_n²/μ_t²)` (for
//! condim 4): exactly the limit-surface ellipsoid with semi-axes `μN` and `μ_t N` (eq. 9 of
//! the thesis). The patch's τ_max at zero tangential force therefore maps to
//! `μ_t = τ_max / N = γ`; for the pyramidal cone MuJoCo approximates the same ellipsoid by the
//! pyramid over its axes, whose pure-torsion vertex is the same `μ_t N`.
//!
//! Rolling: the set of cones carries no moment about a tangent axis beyond that of its fixed
//! normal loads (and a ball rolling on an elastic surface meets only hysteresis losses, which
//! geometry does not give), so the exported rolling coefficient is 0 (MuJoCo clamps it to its
//! `mjMINMU = 1e-5`).

use super::Checkpoint;
use super::torsion::max_torsion_with;
use crate::error::Result;
use crate::patch::SpatialPatch;

/// MuJoCo friction coefficients of a patch (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MujocoFriction {
    /// Sliding friction μ (dimensionless).
    pub sliding: f64,
    /// Torsional friction `γ = τ_max / N` (length unit of the patch).
    pub torsional: f64,
    /// Rolling friction (length unit): 0, see the module docs.
    pub rolling: f64,
}

/// MuJoCo `friction` coefficients `(μ, γ, 0)` of a patch at friction coefficient `mu`.
///
/// `γ = τ_max / N` does not depend on `N` for a given patch (the loads scale with `N`); its
/// growth with the squeeze comes from the patch's growth (see the Python layer's load laws).
///
/// # Errors
/// As [`super::max_torsion`].
pub fn mujoco_friction(patch: &SpatialPatch, mu: f64) -> Result<MujocoFriction> {
    mujoco_friction_with(patch, mu, &mut Checkpoint::none())
}

/// [`mujoco_friction`], calling `checkpoint` as it goes (to stop it, e.g. on Ctrl-C).
///
/// # Errors
/// As [`max_torsion_with`].
pub fn mujoco_friction_with(
    patch: &SpatialPatch,
    mu: f64,
    checkpoint: &mut Checkpoint<'_>,
) -> Result<MujocoFriction> {
    let t = max_torsion_with(patch, mu, 1.0, checkpoint)?;
    Ok(MujocoFriction {
        sliding: mu,
        torsional: t.gamma,
        rolling: 0.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact_model::max_torsion;
    use crate::patch::{PressureProfile, cylinder_patch_from_depth};

    #[test]
    fn torsional_coefficient_is_gamma() {
        let p = cylinder_patch_from_depth(3.0, 5.0, 1.0, 0.0, 0.3, 9, 5, PressureProfile::Hertz)
            .unwrap();
        let m = mujoco_friction(&p, 0.6).unwrap();
        let t = max_torsion(&p, 0.6, 7.0).unwrap();
        assert_eq!(m.sliding, 0.6);
        assert!((m.torsional - t.tau_max / 7.0).abs() < 1e-12 * m.torsional);
        assert_eq!(m.rolling, 0.0);
    }
}
