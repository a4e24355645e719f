//! The one error type of the core crate. Every public entry point validates its inputs and
//! returns [`Error`] instead of panicking, so the bindings can turn it into a Python exception.

use thiserror::Error as ThisError;

/// Everything that can go wrong in the core crate.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum Error {
    /// An argument is outside its allowed domain (NaN, negative friction, ...).
    #[error("invalid {name}: {message}")]
    InvalidInput {
        /// Name of the offending argument, as the user spells it.
        name: &'static str,
        /// What was wrong and what is allowed.
        message: String,
    },
    /// An argument is outside its allowed domain, with a message that reads on its own and
    /// starts with (or names) the argument: `"mu must be >= 0, got -1"`.
    #[error("{message}")]
    Argument {
        /// Name of the offending argument, as the user spells it.
        name: &'static str,
        /// The whole message: the argument, what was wrong and what is allowed.
        message: String,
    },
    /// The geometry of the request is impossible (e.g. an indentation deeper than the fingertip).
    #[error("geometry error: {0}")]
    Geometry(String),
    /// A sweep or map would need more memory than allowed.
    #[error("too large: {0}")]
    TooLarge(String),
    /// A long computation was cancelled between chunks.
    #[error("cancelled")]
    Cancelled,
    /// Another error tagged with the reason a grasp fails for it (see
    /// [`crate::reason`]); it reads, and maps to Python, as the error it wraps.
    #[error("{error}")]
    Tagged {
        /// Why a grasp that meets this error is not valid.
        reason: crate::reason::Reason,
        /// The error itself (never itself tagged).
        error: Box<Error>,
    },
}

/// Result alias of the core crate.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::InvalidInput`].
    pub fn invalid(name: &'static str, message: impl Into<String>) -> Self {
        Self::InvalidInput {
            name,
            message: message.into(),
        }
    }

    /// Shorthand for [`Error::Argument`]: `message` is shown as it is.
    pub fn argument(name: &'static str, message: impl Into<String>) -> Self {
        Self::Argument {
            name,
            message: message.into(),
        }
    }

    /// Why a grasp whose evaluation raised this error is not valid: its tag if it has one,
    /// [`Reason::Overflow`](crate::reason::Reason::Overflow) for a too-large request, else
    /// [`Reason::Other`](crate::reason::Reason::Other).
    pub fn reason(&self) -> crate::reason::Reason {
        use crate::reason::Reason;
        match self {
            Self::Tagged { reason, .. } => *reason,
            Self::TooLarge(_) => Reason::Overflow,
            _ => Reason::Other,
        }
    }

    /// The error tagged with the reason a grasp fails for it (one line at the error's
    /// construction site, see [`crate::reason`]); a tagged error is re-tagged.
    pub fn because(self, reason: crate::reason::Reason) -> Self {
        let error = match self {
            Self::Tagged { error, .. } => error,
            e => Box::new(e),
        };
        Self::Tagged { reason, error }
    }

    /// The error without its reason tag.
    pub fn untagged(&self) -> &Self {
        match self {
            Self::Tagged { error, .. } => error,
            e => e,
        }
    }
}

/// A float as Python's `repr` shows it (`1.0`, `0.25`, `1e+20`, `nan`), for messages that
/// read the same whichever layer raised them.
pub fn py_float(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.into();
    }
    let a = x.abs();
    if a != 0.0 && !(1e-4..1e16).contains(&a) {
        let e = format!("{x:e}");
        let (mantissa, exp) = e.split_once('e').unwrap_or((&e, "0"));
        let exp: i32 = exp.parse().unwrap_or(0);
        return format!(
            "{mantissa}e{}{:02}",
            if exp < 0 { '-' } else { '+' },
            exp.abs()
        );
    }
    let s = format!("{x}");
    if s.contains('.') { s } else { format!("{s}.0") }
}

/// A shape as Python prints a tuple: `(3,)`, `(2, 4, 3)`, `()`.
///
/// # Example
/// ```
/// use softgrasp_core::error::py_shape;
/// assert_eq!(py_shape(&[3]), "(3,)");
/// assert_eq!(py_shape(&[2, 4, 3]), "(2, 4, 3)");
/// ```
pub fn py_shape(shape: &[usize]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => {
            let parts: Vec<String> = shape.iter().map(usize::to_string).collect();
            format!("({})", parts.join(", "))
        }
    }
}

/// Formats a float for an error message: the shortest round-trip decimal for moderate
/// magnitudes, scientific notation beyond (`1e308`, not a 309-digit integer).
///
/// # Example
/// ```
/// use softgrasp_core::error::fmt_num;
/// assert_eq!(fmt_num(0.25), "0.25");
/// assert_eq!(fmt_num(1e308), "1e308");
/// assert_eq!(fmt_num(-2.5e-300), "-2.5e-300");
/// ```
pub fn fmt_num(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || !a.is_finite() || (1e-4..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `Ok` if `ok`, else an [`Error::Argument`] naming `name` with the message `message()`
/// (built only on failure): the one shape of the `check_*` functions below. Inlined, with
/// them, so that a check in a hot loop (every patch sample's coordinates) costs a compare.
#[inline(always)]
fn ensure(name: &'static str, ok: bool, message: impl FnOnce() -> String) -> Result<()> {
    if ok {
        Ok(())
    } else {
        Err(failed(name, message))
    }
}

/// The error of a failed [`ensure`], out of line (the cold path).
#[cold]
#[inline(never)]
fn failed(name: &'static str, message: impl FnOnce() -> String) -> Error {
    Error::argument(name, message())
}

/// Checks that `value` is finite and `>= 0`.
#[inline]
pub fn check_non_negative(name: &'static str, value: f64) -> Result<()> {
    check_finite(name, value)?;
    ensure(name, value >= 0.0, || {
        format!("{name} must be >= 0, got {}", fmt_num(value))
    })
}

/// Checks that `value` is finite and `> 0`.
#[inline]
pub fn check_positive(name: &'static str, value: f64) -> Result<()> {
    check_finite(name, value)?;
    ensure(name, value > 0.0, || {
        format!("{name} must be > 0, got {}", fmt_num(value))
    })
}

/// Largest magnitude of an angle the radian API takes: 2π. A larger one is almost surely in
/// degrees (the CLI's unit), so [`check_angle`] refuses it.
pub const MAX_ANGLE: f64 = std::f64::consts::TAU;

/// Checks that `value` is a finite angle in radians, `|value| <= 2π` ([`MAX_ANGLE`]); the
/// message says "radians" (and what the value would be if it was meant in degrees). The one
/// check of every angle argument (θ, ψ, ...) where it enters the API.
#[inline]
pub fn check_angle(name: &'static str, value: f64) -> Result<()> {
    check_finite(name, value)?;
    ensure(name, value.abs() <= MAX_ANGLE, || {
        format!(
            "{name} must be an angle in radians, |{name}| <= 2*pi, got {} (if meant in \
             degrees, that is {} radians)",
            fmt_num(value),
            fmt_num(value.to_radians())
        )
    })
}

/// Checks that `value` is finite.
#[inline]
pub fn check_finite(name: &'static str, value: f64) -> Result<()> {
    ensure(name, value.is_finite(), || {
        format!("{name} must be finite, got {}", fmt_num(value))
    })
}

/// Largest magnitude of any coordinate or size the crate accepts (object vertices and sizes,
/// centres, fingertip poses' translations, patch points): `10⁵⁰` (length unit). Squares,
/// cubes and fifth powers of lengths (areas, volumes, a hull's inertia) then stay finite in
/// `f64`, so no quantity derived from accepted input overflows.
pub const MAX_COORDINATE: f64 = 1e50;

/// Smallest size of an object (a radius, a half-extent, a hull's or mesh's length): `10⁻⁵⁰`
/// (length unit), so that the same powers stay normal floats (no underflow to 0).
pub const MIN_LENGTH: f64 = 1e-50;

/// Checks that `value` is finite and `|value| ≤` [`MAX_COORDINATE`].
#[inline]
pub fn check_coordinate(name: &'static str, value: f64) -> Result<()> {
    check_finite(name, value)?;
    ensure(name, value.abs() <= MAX_COORDINATE, || {
        format!(
            "{name} must have |coordinates| <= {} (MAX_COORDINATE), got {}",
            fmt_num(MAX_COORDINATE),
            fmt_num(value)
        )
    })
}

/// Checks every component of every row of `rows` with [`check_coordinate`]; the message
/// names the row.
pub fn check_coordinate_rows<'a, I>(name: &'static str, rows: I) -> Result<()>
where
    I: IntoIterator<Item = &'a nalgebra::Vector3<f64>>,
{
    for (i, r) in rows.into_iter().enumerate() {
        if let Some(&x) = r
            .iter()
            .find(|x| !(x.is_finite() && x.abs() <= MAX_COORDINATE))
        {
            return Err(Error::argument(
                name,
                format!(
                    "{name} must be finite with |coordinates| <= {} (MAX_COORDINATE), got {} \
                     in row {i}",
                    fmt_num(MAX_COORDINATE),
                    fmt_num(x)
                ),
            ));
        }
    }
    Ok(())
}

/// Checks that a size is finite and in `[`[`MIN_LENGTH`]`, `[`MAX_COORDINATE`]`]`.
#[inline]
pub fn check_length(name: &'static str, value: f64) -> Result<()> {
    check_positive(name, value)?;
    ensure(name, (MIN_LENGTH..=MAX_COORDINATE).contains(&value), || {
        format!(
            "{name} must be in [{}, {}] (MIN_LENGTH, MAX_COORDINATE), got {}",
            fmt_num(MIN_LENGTH),
            fmt_num(MAX_COORDINATE),
            fmt_num(value)
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_beyond_two_pi_are_refused_as_not_radians() {
        assert!(check_angle("theta", -MAX_ANGLE).is_ok());
        assert!(check_angle("theta", 0.3).is_ok());
        let e = check_angle("theta", 30.0).unwrap_err().to_string();
        assert!(
            e.contains("radians") && e.contains("theta") && e.contains("30"),
            "{e}"
        );
        assert!(check_angle("theta", f64::NAN).is_err());
        assert!(check_angle("psi", -7.0).is_err());
    }

    #[test]
    fn messages_of_extreme_values_stay_short() {
        for x in [1e308, -1e308, 5e-324, f64::MAX, f64::MIN_POSITIVE] {
            let e = check_non_negative("x", -x.abs()).unwrap_err().to_string();
            assert!(e.len() < 70, "{e}");
        }
        assert_eq!(fmt_num(3.0), "3");
        assert_eq!(fmt_num(f64::NAN), "NaN");
        assert_eq!(fmt_num(1.5e20), "1.5e20");
    }

    #[test]
    fn coordinates_and_lengths_are_bounded() {
        for x in [0.0, -0.0, 5e-324, -1e50, 1e50, 3.0] {
            assert!(check_coordinate("x", x).is_ok(), "{x}");
        }
        for x in [f64::NAN, f64::INFINITY, -1.1e50, 1e308] {
            let e = check_coordinate("x", x).unwrap_err().to_string();
            assert!(e.starts_with("x must"), "{e}");
        }
        for x in [1e-50, 1.0, 1e50] {
            assert!(check_length("r", x).is_ok(), "{x}");
        }
        for x in [0.0, -0.0, 5e-324, 1e-51, 2e50, f64::NAN, -1.0] {
            assert!(check_length("r", x).is_err(), "{x}");
        }
        let rows = [
            nalgebra::Vector3::new(1.0, 2.0, 3.0),
            nalgebra::Vector3::new(0.0, 1e60, 0.0),
        ];
        let e = check_coordinate_rows("points", &rows)
            .unwrap_err()
            .to_string();
        assert!(e.contains("row 1") && e.contains("1e60"), "{e}");
    }

    #[test]
    fn tags_keep_the_message_and_give_the_reason() {
        use crate::reason::Reason;
        let plain = Error::invalid("pose", "misses");
        let tagged = plain.clone().because(Reason::Miss);
        assert_eq!(tagged.to_string(), plain.to_string());
        assert_eq!(tagged.reason(), Reason::Miss);
        assert_eq!(plain.reason(), Reason::Other);
        assert_eq!(Error::TooLarge("x".into()).reason(), Reason::Overflow);
        // Tagging twice keeps the innermost error and the latest reason.
        let twice = tagged.because(Reason::Other);
        assert_eq!(twice.reason(), Reason::Other);
        assert_eq!(twice.untagged(), &plain);
    }
}
