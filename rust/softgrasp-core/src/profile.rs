//! The pressure profiles of a contact patch: how the normal pressure is distributed over it
//! (section 4 of the thesis, eq. 14–16). The one registry of profile names: fingertips carry
//! one, patches weight their samples by it ([`crate::patch`]).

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

impl PressureProfile {
    /// The names [`PressureProfile::parse`] accepts.
    pub const NAMES: [&'static str; 3] = ["uniform", "hertz", "winkler"];

    /// Parses `"uniform"`, `"hertz"` or `"winkler"`.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "uniform" => Some(Self::Uniform),
            "hertz" => Some(Self::Hertz),
            "winkler" => Some(Self::Winkler),
            _ => None,
        }
    }

    /// The lower-case name accepted by [`PressureProfile::parse`].
    pub fn name(self) -> &'static str {
        match self {
            Self::Uniform => "uniform",
            Self::Hertz => "hertz",
            Self::Winkler => "winkler",
        }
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
