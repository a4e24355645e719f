//! Why a grasp of a batch is not valid: one short code per failure, from a fixed set.
//!
//! A batch never fails on one grasp's geometry: the grasp is marked not valid and its
//! [`Reason`] says why. Arguments shared by the batch (μ, edges, depth, layout) and malformed
//! poses (not finite, not rigid) fail the whole call instead, before any work, so they have
//! no code here.
//!
//! | code | meaning |
//! |---|---|
//! | `"miss"` | a fingertip moving along its approach (+z) never touches the object |
//! | `"starts_inside"` | a fingertip already overlaps the object at its starting pose |
//! | `"slides_past"` | a grazing first touch: pressed `depth` further along its approach, the fingertip no longer overlaps the object (a real geometric condition of the pose) |
//! | `"degenerate_patch"` | no surface inside the pressed fingertip below its first touch (not expected on any mesh; reported as a bug if seen) |
//! | `"empty_patch"` | the surface inside the pressed fingertip has no extent or no area (a contact along a line or at a point, e.g. a box pad on a box edge) |
//! | `"no_normal"` | the object has no surface normal at the first touch |
//! | `"cast_failed"` | the fingertip–object shape cast failed (parry cannot cast the pair or did not converge) |
//! | `"overflow"` | the patch or its wrenches left the floating-point range (rescale the lengths) |
//! | `"other"` | any other failure of the grasp's evaluation (reported as a bug if seen) |
//!
//! Core errors carry their reason when the code that raises them knows it: build the error
//! as usual and tag it, `Error::invalid("pose", "...").because(Reason::Miss)`. The tag does
//! not change the message or the Python exception; [`Error::reason`] reads it back.

/// Why a grasp is not valid (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Reason {
    /// A fingertip never touches the object along its approach.
    Miss = 1,
    /// A fingertip starts overlapping the object.
    StartsInside,
    /// The surface below the first touch is not inside the pressed fingertip.
    DegeneratePatch,
    /// The patch has no area or no positive weight.
    EmptyPatch,
    /// No surface normal at the first touch.
    NoNormal,
    /// The shape cast failed.
    CastFailed,
    /// The patch or its wrenches overflowed.
    Overflow,
    /// Any other failure.
    Other,
    /// A grazing touch: once pressed, the fingertip no longer overlaps the object.
    SlidesPast,
}

impl Reason {
    /// Every reason, in code order (code `k` is `ALL[k − 1]`; 0 means valid).
    pub const ALL: [Self; 9] = [
        Self::Miss,
        Self::StartsInside,
        Self::DegeneratePatch,
        Self::EmptyPatch,
        Self::NoNormal,
        Self::CastFailed,
        Self::Overflow,
        Self::Other,
        Self::SlidesPast,
    ];

    /// The codes' names indexed by code: `CODES[0] = ""` (valid), then [`Reason::ALL`]'s.
    pub const CODES: [&'static str; 10] = [
        "",
        "miss",
        "starts_inside",
        "degenerate_patch",
        "empty_patch",
        "no_normal",
        "cast_failed",
        "overflow",
        "other",
        "slides_past",
    ];

    /// The reason's small integer code (≥ 1; 0 is reserved for a valid grasp).
    pub fn code(self) -> u8 {
        self as u8
    }

    /// The reason's short name, e.g. `"miss"`.
    pub fn name(self) -> &'static str {
        Self::CODES[self as usize]
    }

    /// The code of an optional reason: 0 for `None` (a valid grasp).
    pub fn code_of(reason: Option<Self>) -> u8 {
        reason.map_or(0, Self::code)
    }
}

impl std::fmt::Display for Reason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_index_their_names() {
        assert_eq!(Reason::CODES.len(), Reason::ALL.len() + 1);
        for (k, r) in Reason::ALL.iter().enumerate() {
            assert_eq!(r.code() as usize, k + 1);
            assert_eq!(Reason::CODES[k + 1], r.name());
            assert!(!r.name().is_empty());
        }
        assert_eq!(Reason::code_of(None), 0);
    }
}
