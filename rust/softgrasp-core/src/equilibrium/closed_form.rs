//! Closed forms of the symmetric two-finger cylinder grasp under a vertical load (eq. 28–30).
//!
//! Every point-cone model of the symmetric grasp reduces to one cone of half-angle β about
//! the arc-centre normal of each finger (see [`effective_half_angle`]). With the weight `W`
//! straight down, each finger carries `W/2` and the least squeeze force per finger is
//!
//! ```text
//! N(θ) = (W/2) · cos β / sin(β − θ)          (θ < β)
//!      = (W/2) / (tan β · cos θ − sin θ)
//! ```
//!
//! - β = α = atan μ: eq. 30, `W + N sin θ = μ N cos θ`, with `W` replaced by `W/2` — the
//!   thesis prints eq. 30 for one finger carrying the whole weight, but its numbers
//!   (0.251 N and 0.198 N of section 7.1) are for two fingers sharing it;
//! - β = α − ω: eq. 28–29, `R = W/(2 sin(α − ω − θ))`, `N = R cos(α − ω)`;
//! - β = α + ω: the free-pressure set of cones (the finger force may lie anywhere in the
//!   Minkowski sum of the point cones, whose outermost edge is the bottom point's).
//!
//! The force along the cone edge is `R = (W/2)/sin(β − θ)` (eq. 28). Solving `N(θ) = N` for θ
//! gives the slip angle `θ = β − asin(W cos β/(2N))`; with `N = 0.251 N`, μ = 1.1509 and
//! `W = 0.2502 N` this is the thesis's 29.9° (section 7.1).
//!
//! Why the cone edge: minimising `a·F` over `F` in a cone of half-angle β about `a` subject to
//! `F_y = W/2`, with `F` at angle γ from `a`, gives `N(γ) = (W/2) cos γ / sin(γ − θ)`, whose
//! derivative in γ is `−(W/2) cos θ / sin²(γ − θ) < 0`; so γ = β, the upper edge.

use crate::error::{Result, check_non_negative, check_positive};
use crate::model::{Contact, ForceModel};

/// Half-angle β of the one cone that stands for `model` in the symmetric grasp: α = atan μ
/// (centre), α − ω (resultant, eq. 28) or α + ω (free set of cones), with ω = s/(2R).
///
/// # Returns
/// `None` for a prescribed-pressure set of cones, which has no closed form here.
pub fn effective_half_angle(
    model: ForceModel,
    mu: f64,
    arc_length: f64,
    radius: f64,
) -> Result<Option<f64>> {
    check_non_negative("mu", mu)?;
    check_non_negative("arc_length", arc_length)?;
    check_positive("radius", radius)?;
    let alpha = mu.atan();
    let omega = arc_length / (2.0 * radius);
    Ok(match model.contact {
        Contact::Point => Some(alpha),
        Contact::Resultant => Some(alpha - omega),
        Contact::SetOfCones => Some(alpha + omega),
        _ => None,
    })
}

/// Least squeeze force per finger `N = (W/2) cos β / sin(β − θ)` (eq. 29–30), in newtons.
///
/// # Arguments
/// * `weight` – `W` ≥ 0 in newtons, straight down, shared by the two fingers.
/// * `beta` – the effective half-angle (radians), see [`effective_half_angle`].
/// * `theta` – contact angle θ (radians) above the horizontal, |θ| < π/2.
///
/// # Returns
/// `+∞` when θ ≥ β or β < 0 (no squeeze holds the object), `0` when `W = 0` or when the
/// cone reaches past the finger-axis normal plane (cos β ≤ 0).
///
/// # Example
/// ```
/// use softgrasp_core::equilibrium::min_normal_force_closed_form;
/// // Thesis section 7.1, 30A fingertip: μ = 0.8310, θ = 17.2°, W = 0.0255 kg · 9.81 m/s².
/// let n = min_normal_force_closed_form(0.0255 * 9.81, 0.8310_f64.atan(), 17.2_f64.to_radians());
/// assert!((n - 0.251).abs() < 5e-4);
/// ```
pub fn min_normal_force_closed_form(weight: f64, beta: f64, theta: f64) -> f64 {
    if weight == 0.0 {
        return 0.0;
    }
    if beta < 0.0 || theta >= beta {
        return f64::INFINITY;
    }
    let c = beta.cos();
    if c <= 0.0 {
        return 0.0;
    }
    0.5 * weight * c / (beta - theta).sin()
}

/// Force per finger along the limiting cone edge, `R = W/(2 sin(β − θ))` (eq. 28), newtons;
/// `+∞` when θ ≥ β or β < 0.
pub fn resultant_force_closed_form(weight: f64, beta: f64, theta: f64) -> f64 {
    if weight == 0.0 {
        return 0.0;
    }
    if beta < 0.0 || theta >= beta {
        return f64::INFINITY;
    }
    0.5 * weight / (beta - theta).sin()
}

/// Slip angle `θ = β − asin(W cos β /(2N))` (radians) at squeeze `N` per finger.
///
/// # Returns
/// `None` when `W cos β > 2N` (no contact angle holds) or β < 0 (empty cone). When
/// cos β ≤ 0 or `W = 0`, every θ < β holds and β is returned.
pub fn slip_angle_closed_form(weight: f64, beta: f64, normal_force: f64) -> Option<f64> {
    if beta < 0.0 {
        return None;
    }
    let x = (weight * beta.cos() / (2.0 * normal_force)).max(0.0);
    if x > 1.0 {
        return None;
    }
    Some(beta - x.asin())
}

#[cfg(test)]
mod tests {
    use super::*;

    const W: f64 = 0.0255 * 9.81;

    #[test]
    fn thesis_section_7_1_numbers() {
        // Table 5 (resultant cone) and the 0.251 / 0.198 N of the centre-point cone.
        let cases = [
            (0.8310, 0.399, 17.2, 0.390, 0.316, 0.251),
            (1.1509, 0.634, 24.5, 0.395, 0.289, 0.198),
        ];
        for (mu, s, th, r_t5, n_t5, n_c) in cases {
            let th = f64::to_radians(th);
            let b = effective_half_angle(ForceModel::RESULTANT, mu, s, 3.0)
                .unwrap()
                .unwrap();
            assert!((resultant_force_closed_form(W, b, th) - r_t5).abs() < 5e-4);
            assert!((min_normal_force_closed_form(W, b, th) - n_t5).abs() < 5e-4);
            let a = effective_half_angle(ForceModel::CENTRE, mu, s, 3.0)
                .unwrap()
                .unwrap();
            assert!((min_normal_force_closed_form(W, a, th) - n_c).abs() < 5e-4);
        }
        // "approximately 29.9 degrees" for the 15A fingertip squeezed at 0.251 N.
        let a = 1.1509_f64.atan();
        let t = slip_angle_closed_form(W, a, 0.251).unwrap();
        assert!((t.to_degrees() - 29.9).abs() < 0.05, "{}", t.to_degrees());
    }

    #[test]
    fn eq_30_with_two_fingers() {
        // W/2 + N sin θ = μ N cos θ.
        for &(mu, th) in &[(0.3, 0.1), (0.8, 0.5), (2.0, 1.0)] {
            let n = min_normal_force_closed_form(W, f64::atan(mu), th);
            assert!((0.5 * W + n * th.sin() - mu * n * th.cos()).abs() < 1e-15);
        }
    }

    #[test]
    fn slip_angle_inverts_the_force() {
        for &(b, th) in &[(0.7, 0.2), (0.7, -0.4), (1.2, 1.0)] {
            let n = min_normal_force_closed_form(W, b, th);
            let t = slip_angle_closed_form(W, b, n).unwrap();
            assert!((t - th).abs() < 1e-12, "{t} vs {th}");
        }
        assert!(slip_angle_closed_form(W, 0.5, 1e-6).is_none());
        assert!(min_normal_force_closed_form(W, 0.5, 0.5).is_infinite());
        assert!(min_normal_force_closed_form(W, -0.1, -1.0).is_infinite());
    }
}
