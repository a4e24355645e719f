//! The contact models of grasp-force analysis (section 7.1): which cones carry the squeeze.
//! Shared by the closed forms ([`super::closed_form`]) and the linear program of the
//! cylinder grasp ([`super::cylinder`]), so neither depends on the other for it.

use crate::patch::PressureProfile;
use crate::theta_max::ContactModel;

/// The contact models of grasp-force analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ForceModel {
    /// One Coulomb cone at the arc centre (eq. 30).
    Centre,
    /// The thesis's resultant cone: the intersection of the arc's cones, half-angle α − ω
    /// about the arc-centre normal (eq. 28–29).
    Resultant,
    /// One cone per patch point, normal pressure prescribed by the profile.
    SetOfCones(PressureProfile),
    /// One cone per patch point, pressure distribution free (least squeeze over all).
    SetOfConesFree,
}

impl ForceModel {
    /// Parses `"centre"` (alias `"center"`), `"resultant"`, `"set_of_cones"` (uniform
    /// pressure), `"set_of_cones_uniform"`, `"set_of_cones_hertz"`, `"set_of_cones_winkler"`
    /// and `"set_of_cones_free"`.
    pub fn parse(name: &str) -> Option<Self> {
        // The centre's spellings are the closed forms' (one alias list).
        if ContactModel::parse(name) == Some(ContactModel::Centre) {
            return Some(Self::Centre);
        }
        Some(match name {
            "resultant" => Self::Resultant,
            "set_of_cones" | "set_of_cones_uniform" => Self::SetOfCones(PressureProfile::Uniform),
            "set_of_cones_hertz" => Self::SetOfCones(PressureProfile::Hertz),
            "set_of_cones_winkler" => Self::SetOfCones(PressureProfile::Winkler),
            "set_of_cones_free" => Self::SetOfConesFree,
            _ => return None,
        })
    }

    /// Every model name [`ForceModel::parse`] accepts (canonical spellings).
    pub const NAMES: [&'static str; 6] = [
        "centre",
        "resultant",
        "set_of_cones",
        "set_of_cones_hertz",
        "set_of_cones_winkler",
        "set_of_cones_free",
    ];
}
