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
    /// The geometry of the request is impossible (e.g. an indentation deeper than the fingertip).
    #[error("geometry error: {0}")]
    Geometry(String),
    /// A sweep or map would need more memory than allowed.
    #[error("too large: {0}")]
    TooLarge(String),
    /// A long computation was cancelled between chunks.
    #[error("cancelled")]
    Cancelled,
}

/// Result alias of the core crate.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::InvalidInput`].
    pub fn invalid(name: &'static str, message: impl Into<String>) -> Self {
        Self::InvalidInput { name, message: message.into() }
    }
}

/// Checks that `value` is finite and `>= 0`.
pub fn check_non_negative(name: &'static str, value: f64) -> Result<()> {
    if !value.is_finite() || value < 0.0 {
        return Err(Error::invalid(name, format!("must be finite and >= 0, got {value}")));
    }
    Ok(())
}

/// Checks that `value` is finite and `> 0`.
pub fn check_positive(name: &'static str, value: f64) -> Result<()> {
    if !value.is_finite() || value <= 0.0 {
        return Err(Error::invalid(name, format!("must be finite and > 0, got {value}")));
    }
    Ok(())
}

/// Checks that `value` is finite.
pub fn check_finite(name: &'static str, value: f64) -> Result<()> {
    if !value.is_finite() {
        return Err(Error::invalid(name, format!("must be finite, got {value}")));
    }
    Ok(())
}
