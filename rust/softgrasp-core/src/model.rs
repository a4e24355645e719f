//! The model vocabulary, in one place: how a contact pushes ([`Contact`]) and which of its
//! points carry cones ([`Cones`]), one enum each, and the name tables ([`Names`]) through
//! which every entry point reads its `model=` argument. Every "unknown model" error is
//! formatted from its table, so a name list is written once.
//!
//! Adding a contact model is one [`Contact`] variant, a row in the tables that accept it and
//! the function that builds its wrenches; the compiler lists every `match` that must learn it.
//!
//! It depends on [`crate::names`] and [`crate::profile`] only.

use crate::names::Names;
use crate::profile::PressureProfile;

/// How a contact pushes: the set of wrenches one contact can apply (Table 1 of the thesis and
/// the models built on a patch).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Contact {
    /// Frictionless point: the normal force only (Table 1).
    Frictionless,
    /// Point contact with friction (hard finger): the Coulomb cone (Table 1, eq. 1).
    Point,
    /// Soft finger: the Coulomb cone and torsion `|τ| ≤ γ f_n` (eq. 6), linearised exactly.
    SoftFinger,
    /// Soft finger with the torsion as two independent pure torques `±γ n`.
    SoftFingerDecoupled,
    /// The thesis's resultant cone: the intersection of the patch's cones, half-angle
    /// `α − ω` about the centre normal (eq. 28–29).
    Resultant,
    /// The set of cones: a Coulomb cone at every patch point, the pressure free (section 5).
    SetOfCones,
    /// The elastic patch: the pressure fixed by the patch's profile up to one magnitude, with
    /// Coulomb friction `|f_t,i| ≤ μ p_i` at every point.
    ElasticPatch,
}

impl Contact {
    /// Every contact model, in declaration order.
    pub const ALL: [Self; 7] = [
        Self::Frictionless,
        Self::Point,
        Self::SoftFinger,
        Self::SoftFingerDecoupled,
        Self::Resultant,
        Self::SetOfCones,
        Self::ElasticPatch,
    ];

    /// The model's canonical name (as the general grasp API spells it).
    pub fn name(self) -> &'static str {
        match self {
            Self::Frictionless => "frictionless",
            Self::Point => "point",
            Self::SoftFinger => "soft_finger",
            Self::SoftFingerDecoupled => "soft_finger_decoupled",
            Self::Resultant => "resultant",
            Self::SetOfCones => "set_of_cones",
            Self::ElasticPatch => "elastic_patch",
        }
    }
}

/// Which points of a contact arc carry cones in the thesis's two-finger disk grasp.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Cones {
    /// One cone at the centre of the arc (eq. 19).
    Centre,
    /// The cone at the arc's top end (eq. 21).
    Top,
    /// The cone at the arc's bottom end: the set-of-cones limit in closed form (eq. 22).
    Bottom,
    /// A cone at every sample of the arc: the set of cones, tested rigorously.
    Patch,
}

impl Cones {
    /// Sign of the `s/(2R)` term of the closed forms: −1 top, 0 centre, +1 bottom and the whole
    /// patch, whose closed-form limit is the bottom cone's (eq. 22).
    pub fn arc_sign(self) -> f64 {
        match self {
            Self::Centre => 0.0,
            Self::Top => -1.0,
            Self::Bottom | Self::Patch => 1.0,
        }
    }
}

/// A model of the thesis's grasp-force analysis (section 7.1): how the contacts push and, for
/// the elastic patch, the pressure profile that fixes its distribution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ForceModel {
    /// How the contacts push: [`Contact::Point`] (one cone at the arc centre, eq. 30),
    /// [`Contact::Resultant`] (eq. 28–29), [`Contact::ElasticPatch`] or
    /// [`Contact::SetOfCones`] (free pressure).
    pub contact: Contact,
    /// The elastic patch's pressure profile (ignored by the other models).
    pub profile: PressureProfile,
}

impl ForceModel {
    const fn new(contact: Contact, profile: PressureProfile) -> Self {
        Self { contact, profile }
    }

    /// The point contact at the arc centre (eq. 30).
    pub const CENTRE: Self = Self::new(Contact::Point, PressureProfile::Uniform);
    /// The thesis's resultant cone (eq. 28–29).
    pub const RESULTANT: Self = Self::new(Contact::Resultant, PressureProfile::Uniform);
    /// The set of cones with the pressure free (least squeeze over every distribution).
    pub const FREE: Self = Self::new(Contact::SetOfCones, PressureProfile::Uniform);

    /// The elastic patch with pressure profile `profile`.
    pub const fn elastic(profile: PressureProfile) -> Self {
        Self::new(Contact::ElasticPatch, profile)
    }
}

/// The one alias of the centre models.
const CENTER: (&str, &str) = ("center", "centre");

/// The general grasp API's models (`grasp_wrenches`, `evaluate_grasps`, `min_friction`,
/// `squeeze_forces`): how each fingertip's contact pushes.
pub const GRASP: Names<Contact> = Names {
    what: "grasp model",
    argument: "model",
    entries: &[
        ("point", Contact::Point),
        ("soft_finger", Contact::SoftFinger),
        ("set_of_cones", Contact::SetOfCones),
        ("elastic_patch", Contact::ElasticPatch),
    ],
    aliases: &[],
};

/// The single-contact models of Table 1 (`contact_wrenches`).
pub const POINT_CONTACT: Names<Contact> = Names {
    what: "contact model",
    argument: "model",
    entries: &[
        ("frictionless", Contact::Frictionless),
        ("point_with_friction", Contact::Point),
        ("soft_finger", Contact::SoftFinger),
        ("soft_finger_decoupled", Contact::SoftFingerDecoupled),
    ],
    aliases: &[],
};

/// The thesis's planar two-finger disk grasp (`grasp_wrenches_2d`): which arc points carry
/// cones, and how they push.
pub const PLANAR_GRASP: Names<(Cones, Contact)> = Names {
    what: "grasp model",
    argument: "model",
    entries: &[
        ("set_of_cones", (Cones::Patch, Contact::Point)),
        ("centre", (Cones::Centre, Contact::Point)),
        ("top", (Cones::Top, Contact::Point)),
        ("bottom", (Cones::Bottom, Contact::Point)),
        ("frictionless", (Cones::Centre, Contact::Frictionless)),
        ("elastic_patch", (Cones::Patch, Contact::ElasticPatch)),
    ],
    aliases: &[],
};

/// The closed forms of θ_max (eq. 19, 21, 22 and 31, 32).
pub const CLOSED_FORM: Names<Cones> = Names {
    what: "model",
    argument: "model",
    entries: &[
        ("centre", Cones::Centre),
        ("top", Cones::Top),
        ("bottom", Cones::Bottom),
    ],
    aliases: &[CENTER],
};

/// The models of the force-closure sweeps and θ_max maps: the closed forms and the rigorous
/// tests of the set of cones and of the elastic patch.
pub const SWEEP: Names<(Cones, Contact)> = Names {
    what: "model",
    argument: "model",
    entries: &[
        ("centre", (Cones::Centre, Contact::Point)),
        ("top", (Cones::Top, Contact::Point)),
        ("bottom", (Cones::Bottom, Contact::Point)),
        ("set_of_cones", (Cones::Patch, Contact::Point)),
        ("elastic_patch", (Cones::Patch, Contact::ElasticPatch)),
    ],
    aliases: &[CENTER],
};

/// The thesis's own models among [`SWEEP`]'s, in its order: rigid point cones at the arc's
/// centre (eq. 19), top (eq. 21), bottom (eq. 22) or at every patch point (the set of cones).
/// Its tables and figures use these; the elastic patch (issue 17) is this project's addition.
pub fn thesis_sweep_models() -> Vec<&'static str> {
    SWEEP
        .entries
        .iter()
        .filter(|(_, (_, contact))| *contact == Contact::Point)
        .map(|(name, _)| *name)
        .collect()
}

/// The models of grasp-force analysis (`min_normal_force`, `slip_angle`, `contact_forces`).
/// The thesis's prescribed-pressure set of cones (section 7.1, `set_of_cones[_<profile>]`)
/// is the elastic patch, which these names therefore also accept as `elastic_patch[_<profile>]`;
/// `set_of_cones_free` is the general grasp API's set of cones.
pub const FORCE: Names<ForceModel> = Names {
    what: "model",
    argument: "model",
    entries: &[
        ("centre", ForceModel::CENTRE),
        ("resultant", ForceModel::RESULTANT),
        (
            "set_of_cones",
            ForceModel::elastic(PressureProfile::Uniform),
        ),
        (
            "set_of_cones_hertz",
            ForceModel::elastic(PressureProfile::Hertz),
        ),
        (
            "set_of_cones_winkler",
            ForceModel::elastic(PressureProfile::Winkler),
        ),
        ("set_of_cones_free", ForceModel::FREE),
    ],
    aliases: &[
        CENTER,
        ("set_of_cones_uniform", "set_of_cones"),
        ("elastic_patch", "set_of_cones"),
        ("elastic_patch_uniform", "set_of_cones"),
        ("elastic_patch_hertz", "set_of_cones_hertz"),
        ("elastic_patch_winkler", "set_of_cones_winkler"),
    ],
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contact_names_are_distinct() {
        let mut names: Vec<_> = Contact::ALL.iter().map(|c| c.name()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), Contact::ALL.len());
    }

    #[test]
    fn the_thesis_sweeps_its_four_models_and_not_the_elastic_patch() {
        let thesis = thesis_sweep_models();
        assert_eq!(thesis, ["centre", "top", "bottom", "set_of_cones"]);
        assert!(thesis.iter().all(|name| SWEEP.get(name).is_some()));
        assert_eq!(SWEEP.names().len(), thesis.len() + 1);
    }
}
