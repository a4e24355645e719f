//! The pressure profiles of a contact patch: how the normal pressure is distributed over it
//! (section 4 of the thesis, eq. 14–16). The one registry of profile names: fingertips carry
//! one, patches weight their samples by it ([`crate::patch`]).

use crate::names::Names;

/// How the normal pressure is distributed over a contact patch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum PressureProfile {
    /// Constant pressure over the patch.
    #[default]
    Uniform,
    /// Hertz's semi-elliptic profile `√(1 − u²)` (eq. 14–15).
    Hertz,
    /// Winkler's foundation: proportional to the local overlap depth (eq. 16).
    Winkler,
}

/// The profiles' names (`profile=` arguments).
pub const PROFILES: Names<PressureProfile> = Names {
    what: "profile",
    argument: "profile",
    entries: &[
        ("uniform", PressureProfile::Uniform),
        ("hertz", PressureProfile::Hertz),
        ("winkler", PressureProfile::Winkler),
    ],
    aliases: &[],
};

impl PressureProfile {
    /// Parses one of [`PROFILES`]' names.
    pub fn parse(name: &str) -> Option<Self> {
        PROFILES.get(name)
    }

    /// The lower-case name accepted by [`PressureProfile::parse`].
    pub fn name(self) -> &'static str {
        PROFILES.name_of(self).unwrap_or_default()
    }

    /// Relative pressure at a sample: `rho2` is its squared elliptic patch coordinate
    /// (Hertz), `overlap` its local overlap depth (Winkler).
    #[inline]
    pub(crate) fn density(self, rho2: f64, overlap: impl FnOnce() -> f64) -> f64 {
        match self {
            Self::Uniform => 1.0,
            Self::Hertz => (1.0 - rho2).max(0.0).sqrt(),
            Self::Winkler => overlap().max(0.0),
        }
    }
}
