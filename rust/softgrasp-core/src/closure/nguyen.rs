//! Nguyen's two-contact test (planar): the thesis's figure 8, case (i).

use nalgebra::Vector2;

use crate::error::{Error, Result, fmt_num};

/// Nguyen's planar two-finger force-closure condition for hard point contacts with friction.
///
/// The grasp is in force closure iff the segment joining the contacts lies strictly inside both
/// friction cones (figure 8 (i); the convex-hull test of eq. 7–8 gives the same answer): the
/// angle between `p2 − p1` and `n1`, and between `p1 − p2` and `n2`, are both `< atan μ`.
///
/// # Arguments
/// * `p1`, `p2` – contact points (any length unit).
/// * `n1`, `n2` – inward surface normals at the contacts (need not be unit length).
/// * `mu` – coefficient of static friction, `μ ≥ 0`.
///
/// The hull test is symmetric under `w → −w`, so the mirror case (both cones holding the line
/// pointing *away* from the other contact: an expanding, internal grasp) is force closure too
/// and is included; it cannot occur with inward normals on a convex object.
///
/// # Returns
/// `Ok(true)` iff both strict angle conditions hold (squeezing or expanding); `Ok(false)` for
/// `μ = 0` (a frictionless pair is never in planar force closure). An [`Error::Argument`]
/// naming the argument for a non-finite input, a zero normal, `μ < 0` or coincident points.
///
/// # Example
/// ```
/// use nalgebra::Vector2;
/// use softgrasp_core::nguyen_two_contacts;
/// let (p1, n1) = (Vector2::new(-1.0, 0.2), Vector2::new(1.0, 0.0));
/// let (p2, n2) = (Vector2::new(1.0, 0.0), Vector2::new(-1.0, 0.0));
/// assert!(nguyen_two_contacts(p1, n1, p2, n2, 0.2).unwrap()); // atan(0.1) < atan(0.2)
/// assert!(!nguyen_two_contacts(p1, n1, p2, n2, 0.05).unwrap());
/// assert!(nguyen_two_contacts(p1, n1, p1, n2, 0.2).is_err()); // coincident points
/// ```
pub fn nguyen_two_contacts(
    p1: Vector2<f64>,
    n1: Vector2<f64>,
    p2: Vector2<f64>,
    n2: Vector2<f64>,
    mu: f64,
) -> Result<bool> {
    check_nguyen_args(p1, n1, p2, n2, mu)?;
    let d = p2 - p1;
    // Strictly inside the cone around n: the angle φ to n has tan φ < μ, i.e.
    // |n × d| < μ (n · d) with n · d > 0 (no trigonometry, exact on the boundary).
    let inside = |n: Vector2<f64>, d: Vector2<f64>| {
        let along = n.dot(&d);
        let across = (n.x * d.y - n.y * d.x).abs();
        along > 0.0 && across < mu * along
    };
    let squeeze = inside(n1, d) && inside(n2, -d);
    let expand = inside(n1, -d) && inside(n2, d);
    Ok(mu > 0.0 && (squeeze || expand))
}

/// The argument checks of [`nguyen_two_contacts`], with the messages the user sees.
fn check_nguyen_args(
    p1: Vector2<f64>,
    n1: Vector2<f64>,
    p2: Vector2<f64>,
    n2: Vector2<f64>,
    mu: f64,
) -> Result<()> {
    for (name, v, normal) in [
        ("p1", p1, false),
        ("n1", n1, true),
        ("p2", p2, false),
        ("n2", n2, true),
    ] {
        if !(v.x.is_finite() && v.y.is_finite()) {
            return Err(Error::argument(
                name,
                format!("{name} must be finite, got ({}, {})", v.x, v.y),
            ));
        }
        if normal && v == Vector2::zeros() {
            return Err(Error::argument(
                name,
                format!("{name} must be a non-zero normal vector"),
            ));
        }
    }
    if !mu.is_finite() {
        return Err(Error::argument(
            "mu",
            format!("mu must be finite, got {}", fmt_num(mu)),
        ));
    }
    if mu < 0.0 {
        return Err(Error::argument(
            "mu",
            format!("mu must be >= 0, got {}", fmt_num(mu)),
        ));
    }
    if p1 == p2 {
        return Err(Error::argument(
            "p1",
            "p1 and p2 must be distinct contact points",
        ));
    }
    Ok(())
}

/// [`nguyen_two_contacts`] on plain `[x, y]` arrays (for callers without nalgebra).
pub fn nguyen_two_contacts_xy(
    p1: [f64; 2],
    n1: [f64; 2],
    p2: [f64; 2],
    n2: [f64; 2],
    mu: f64,
) -> Result<bool> {
    let v = |a: [f64; 2]| Vector2::new(a[0], a[1]);
    nguyen_two_contacts(v(p1), v(n1), v(p2), v(n2), mu)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(p1: Vector2<f64>, n1: Vector2<f64>, p2: Vector2<f64>, n2: Vector2<f64>, mu: f64) -> bool {
        nguyen_two_contacts(p1, n1, p2, n2, mu).unwrap()
    }

    #[test]
    fn antipodal_pair_needs_any_friction() {
        let (p1, n1) = (Vector2::new(-1.0, 0.0), Vector2::new(1.0, 0.0));
        let (p2, n2) = (Vector2::new(1.0, 0.0), Vector2::new(-1.0, 0.0));
        assert!(ok(p1, n1, p2, n2, 1e-6));
        assert!(!ok(p1, n1, p2, n2, 0.0));
    }

    #[test]
    fn exactly_on_the_cone_edge_is_not_force_closure() {
        // Contacts on the unit circle at angle a: the segment makes angle a with each normal.
        let a: f64 = 0.5;
        let p1 = Vector2::new(-a.cos(), a.sin());
        let p2 = Vector2::new(a.cos(), a.sin());
        let (n1, n2) = (-p1, -p2);
        assert!(!ok(p1, n1, p2, n2, 0.5_f64.tan() * (1.0 - 1e-12)));
        assert!(ok(p1, n1, p2, n2, 0.5_f64.tan() * (1.0 + 1e-12)));
    }

    #[test]
    fn only_one_cone_containing_the_segment_is_not_enough() {
        // Figure 8 (ii).
        let (p1, n1) = (Vector2::new(0.0, 0.0), Vector2::new(1.0, 0.0));
        let (p2, n2) = (Vector2::new(1.0, 0.1), Vector2::new(-1.0, 1.0));
        assert!(!ok(p1, n1, p2, n2, 0.3));
    }

    #[test]
    fn bad_input_is_an_error_naming_the_argument() {
        let (p1, n1) = (Vector2::new(-1.0, 0.0), Vector2::new(1.0, 0.0));
        let (p2, n2) = (Vector2::new(1.0, 0.0), Vector2::new(-1.0, 0.0));
        let msg = |r: Result<bool>| r.unwrap_err().to_string();
        assert_eq!(
            msg(nguyen_two_contacts(p1, n1, p1, n2, 1.0)),
            "p1 and p2 must be distinct contact points"
        );
        assert_eq!(
            msg(nguyen_two_contacts(p1, Vector2::zeros(), p2, n2, 1.0)),
            "n1 must be a non-zero normal vector"
        );
        assert_eq!(
            msg(nguyen_two_contacts(p1, n1, p2, n2, f64::NAN)),
            "mu must be finite, got NaN"
        );
        assert_eq!(
            msg(nguyen_two_contacts(p1, n1, p2, n2, -1.0)),
            "mu must be >= 0, got -1"
        );
        let nan = Vector2::new(f64::NAN, 0.0);
        assert!(msg(nguyen_two_contacts(p1, n1, nan, n2, 1.0)).starts_with("p2 must be finite"));
        assert!(!ok(p1, n1, p2, n2, 0.0));
    }
}
