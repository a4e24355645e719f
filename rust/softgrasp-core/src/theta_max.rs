//! The thesis's closed forms for the largest contact angle θ_max still in force closure
//! (Nguyen's two-finger condition applied to the centre, top or bottom cone of each arc).
//!
//! Symmetric two-finger grasp of a disk of radius `R` through its centre of mass, contact
//! arcs of length `s` centred at angle θ above the horizontal:
//! - centre point, eq. 19/37: θ_max = atan μ
//! - top point, eq. 21/39: θ_max = atan μ − s/(2R)
//! - bottom point (set of cones), eq. 22/38: θ_max = atan μ + s/(2R)
//!
//! Asymmetric grasp (one finger fixed on the horizontal, section 8, appendix 9):
//! - centre point, eq. 31/45: θ_max = 2 atan μ
//! - bottom point, eq. 32/46: θ_max = 2 atan μ + s/R

use crate::error::{Error, Result, check_non_negative, check_positive};
use crate::model::Cones;

fn check(mu: f64, arc_length: f64, radius: f64) -> Result<()> {
    check_non_negative("mu", mu)?;
    check_non_negative("arc_length", arc_length)?;
    check_positive("radius", radius)?;
    if arc_length > 2.0 * std::f64::consts::PI * radius {
        return Err(Error::invalid(
            "arc_length",
            format!(
                "must not exceed the circumference 2*pi*R = {}, got {arc_length}",
                2.0 * std::f64::consts::PI * radius
            ),
        ));
    }
    Ok(())
}

/// θ_max (radians) of the symmetric two-finger grasp, eq. 19, 21, 22.
///
/// # Arguments
/// * `mu` – coefficient of static friction, ≥ 0.
/// * `arc_length` – contact arc length `s` (same unit as `radius`), 0 ≤ s ≤ 2πR.
/// * `radius` – object radius `R` > 0.
///
/// # Example
/// ```
/// use softgrasp_core::{Cones, theta_max_symmetric};
/// let t = theta_max_symmetric(Cones::Bottom, 1.0, 0.0, 3.0).unwrap();
/// assert!((t - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
/// ```
pub fn theta_max_symmetric(model: Cones, mu: f64, arc_length: f64, radius: f64) -> Result<f64> {
    check(mu, arc_length, radius)?;
    Ok(mu.atan() + model.arc_sign() * arc_length / (2.0 * radius))
}

/// θ_max (radians) of the asymmetric grasp, eq. 31 (centre) and 32 (bottom); the top model
/// is the mirror image, 2 atan μ − s/R.
pub fn theta_max_asymmetric(model: Cones, mu: f64, arc_length: f64, radius: f64) -> Result<f64> {
    check(mu, arc_length, radius)?;
    Ok(2.0 * mu.atan() + model.arc_sign() * arc_length / radius)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_table_8_30a() {
        // Table 8, 30A fingertip: mu = 0.832 (atan -> 39.76 deg), s = 0.4 cm-ish; centre = atan mu.
        let c = theta_max_symmetric(Cones::Centre, 0.832, 0.4, 3.0).unwrap();
        assert!((c - 0.832f64.atan()).abs() < 1e-15);
        let b = theta_max_symmetric(Cones::Bottom, 0.832, 0.4, 3.0).unwrap();
        let t = theta_max_symmetric(Cones::Top, 0.832, 0.4, 3.0).unwrap();
        assert!((b - c - 0.4 / 6.0).abs() < 1e-15);
        assert!((c - t - 0.4 / 6.0).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_input() {
        assert!(theta_max_symmetric(Cones::Centre, -0.1, 0.0, 3.0).is_err());
        assert!(theta_max_symmetric(Cones::Centre, f64::NAN, 0.0, 3.0).is_err());
        assert!(theta_max_symmetric(Cones::Centre, 0.5, 100.0, 3.0).is_err());
        assert!(theta_max_symmetric(Cones::Centre, 0.5, 0.1, 0.0).is_err());
    }

    #[test]
    fn asymmetric_is_twice_alpha() {
        let a = theta_max_asymmetric(Cones::Centre, 0.2, 0.0, 3.0).unwrap();
        assert!((a - 2.0 * 0.2f64.atan()).abs() < 1e-15);
    }
}
