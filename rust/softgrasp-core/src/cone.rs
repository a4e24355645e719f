//! Friction cones: Coulomb's cone (eq. 4–5) and its linearised edges.
//!
//! Edges are forces with unit normal component, `f = n + μ·(tangential unit vector)`:
//! - planar: 2 edges `n ± μt`, `t` the normal rotated by +90°;
//! - spatial: `m` edges `n + μ(cos φ_k t₁ + sin φ_k t₂)`, `φ_k = 2πk/m`, with the tangent
//!   basis `(t₁, t₂)` of [`tangent_basis`]. The `m`-gon is inscribed in the circular cone.
//!
//! The soft-finger torsion limit `|f₄| ≤ γ f₃` (eq. 6) is added to the edges in
//! [`crate::wrench`], since it lives in the torque part of the wrench.

use nalgebra::{Vector2, Vector3};

use crate::error::{Error, Result, check_non_negative, fmt_num};

/// The two edges `n + μt`, `n − μt` of the planar Coulomb cone at a contact with unit inward
/// normal `normal` (`t` = `normal` rotated by +90°).
///
/// # Example
/// ```
/// use nalgebra::Vector2;
/// use softgrasp_core::cone::planar_cone_edges;
/// let [a, b] = planar_cone_edges(Vector2::new(0.0, -1.0), 0.5);
/// assert_eq!(a, Vector2::new(0.5, -1.0));
/// assert_eq!(b, Vector2::new(-0.5, -1.0));
/// ```
#[inline]
pub fn planar_cone_edges(normal: Vector2<f64>, mu: f64) -> [Vector2<f64>; 2] {
    let t = Vector2::new(-normal.y, normal.x) * mu;
    [normal + t, normal - t]
}

/// A right-handed orthonormal tangent basis `(t₁, t₂)` of a unit normal `n` (`t₁ × t₂ = n`).
///
/// Rule (deterministic, the same as `softgrasp_rs.reference.cones.tangent_basis`): take the
/// coordinate axis `e_k` where `|n_k|` is smallest (lowest `k` on ties),
/// `t₁ = normalise(e_k − (e_k·n) n)`, `t₂ = n × t₁`.
#[inline]
pub fn tangent_basis(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let a = n.map(f64::abs);
    let k = if a.x <= a.y && a.x <= a.z {
        0
    } else if a.y <= a.z {
        1
    } else {
        2
    };
    let e = Vector3::ith(k, 1.0);
    let t1 = (e - n * n[k]).normalize();
    (t1, n.cross(&t1))
}

/// Most edges of a linearised spatial cone. The inscribed `m`-gon's radius is `cos(π/m)` of
/// the circle's, so at this bound it is within `3·10⁻⁷` of Coulomb's cone: more edges only cost
/// memory and time.
pub const MAX_CONE_EDGES: usize = 4096;

/// Most primitive wrenches one wrench set may hold (fingers × points per patch × wrenches per
/// point; 48 bytes each, so 192 MiB at the bound). Checked before the set is allocated.
pub const MAX_WRENCHES: usize = 1 << 22;

/// Checks the number of edges of a linearised spatial cone (`3 ≤ m ≤` [`MAX_CONE_EDGES`]).
pub fn check_cone_edge_count(m: usize) -> Result<()> {
    if !(3..=MAX_CONE_EDGES).contains(&m) {
        let bound = if m < 3 {
            ">= 3".to_string()
        } else {
            format!("<= {MAX_CONE_EDGES} (MAX_CONE_EDGES)")
        };
        return Err(Error::argument(
            "edges",
            format!("edges must be {bound}: edges of a spatial friction cone, got {m}"),
        ));
    }
    Ok(())
}

/// The size of a wrench set of `contacts` contact points (fingers × points per patch), each
/// with `per_point` primitive wrenches (e.g. `m` cone edges, `2m` for a soft finger), after
/// checking it is at most [`MAX_WRENCHES`] (without overflow).
///
/// # Errors
/// [`Error::TooLarge`] beyond the bound; the message says what to reduce.
///
/// # Example
/// ```
/// use softgrasp_core::cone::{MAX_WRENCHES, check_wrench_count};
/// assert_eq!(check_wrench_count(2 * 64, 8).unwrap(), 1024);
/// assert!(check_wrench_count(MAX_WRENCHES, 2).is_err());
/// ```
pub fn check_wrench_count(contacts: usize, per_point: usize) -> Result<usize> {
    match contacts.checked_mul(per_point) {
        Some(n) if n <= MAX_WRENCHES => Ok(n),
        _ => Err(Error::TooLarge(format!(
            "{contacts} contact points × {per_point} wrenches each is more than \
             {MAX_WRENCHES} primitive wrenches in one set (MAX_WRENCHES); use fewer edges, \
             patch points or fingers"
        ))),
    }
}

/// Checks that `normal` is a finite unit vector (to 1e-6).
pub fn check_unit_normal(normal: &Vector3<f64>) -> Result<()> {
    let len = normal.norm();
    if !len.is_finite() || (len - 1.0).abs() > 1e-6 {
        return Err(Error::argument(
            "normal",
            format!(
                "normal must be a finite unit vector (normals are unit vectors, to 1e-6), got \
                 ({}, {}, {}) of length {}",
                fmt_num(normal.x),
                fmt_num(normal.y),
                fmt_num(normal.z),
                fmt_num(len)
            ),
        ));
    }
    Ok(())
}

/// Appends the `m` edges of the linearised spatial Coulomb cone at a contact with unit inward
/// normal `normal` to `out` (no other allocation).
///
/// # Errors
/// `mu` not finite and ≥ 0, `m` outside `[3,` [`MAX_CONE_EDGES`]`]`, or `normal` not a finite
/// unit vector (all checked before anything is allocated).
pub fn cone_edges_into(
    normal: &Vector3<f64>,
    mu: f64,
    m: usize,
    out: &mut Vec<Vector3<f64>>,
) -> Result<()> {
    check_non_negative("mu", mu)?;
    check_cone_edge_count(m)?;
    check_unit_normal(normal)?;
    out.reserve(m);
    out.extend(tangent_directions(tangent_basis(normal), m).map(|d| normal + d * mu));
    Ok(())
}

/// The `m` unit tangent directions `t1 cos φ_k + t2 sin φ_k`, `φ_k = 2πk/m`, of the tangent
/// basis `(t1, t2)`: the directions of a linearised cone's `m` edges (`t1` the first).
pub fn tangent_directions(
    (t1, t2): (Vector3<f64>, Vector3<f64>),
    m: usize,
) -> impl Iterator<Item = Vector3<f64>> {
    (0..m).map(move |k| {
        let (s, c) = (2.0 * std::f64::consts::PI * k as f64 / m as f64).sin_cos();
        t1 * c + t2 * s
    })
}

/// The `m` edges of the linearised spatial Coulomb cone (see [`cone_edges_into`]).
///
/// # Example
/// ```
/// use nalgebra::Vector3;
/// use softgrasp_core::cone::cone_edges;
/// let e = cone_edges(&Vector3::z(), 0.5, 4).unwrap();
/// assert_eq!(e.len(), 4);
/// assert!(e.iter().all(|f| (f.z - 1.0).abs() < 1e-15 && (f.xy().norm() - 0.5).abs() < 1e-15));
/// ```
pub fn cone_edges(normal: &Vector3<f64>, mu: f64, m: usize) -> Result<Vec<Vector3<f64>>> {
    check_cone_edge_count(m)?;
    let mut out = Vec::with_capacity(m);
    cone_edges_into(normal, mu, m, &mut out)?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn tangent_basis_is_orthonormal_and_right_handed(
            theta in 0.0..std::f64::consts::PI, phi in -3.2..3.2f64,
        ) {
            let n = Vector3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos());
            let (t1, t2) = tangent_basis(&n);
            prop_assert!((t1.norm() - 1.0).abs() < 1e-12 && (t2.norm() - 1.0).abs() < 1e-12);
            prop_assert!(t1.dot(&n).abs() < 1e-12 && t2.dot(&n).abs() < 1e-12);
            prop_assert!((t1.cross(&t2) - n).norm() < 1e-12);
        }

        #[test]
        fn spatial_edges_lie_on_the_cone(
            theta in 0.0..std::f64::consts::PI, phi in -3.2..3.2f64, mu in 0.0..3.0f64,
            m in 3usize..16,
        ) {
            let n = Vector3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos());
            let e = cone_edges(&n, mu, m).unwrap();
            for f in &e {
                prop_assert!((f.dot(&n) - 1.0).abs() < 1e-12);
                prop_assert!(((f - n).norm() - mu).abs() < 1e-12);
            }
            // Edges are evenly spaced: their mean is the normal.
            let mean = e.iter().sum::<Vector3<f64>>() / m as f64;
            prop_assert!((mean - n).norm() < 1e-12);
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert!(cone_edges(&Vector3::z(), -0.1, 4).is_err());
        assert!(cone_edges(&Vector3::z(), f64::NAN, 4).is_err());
        assert!(cone_edges(&Vector3::z(), 0.5, 2).is_err());
        // Huge edge counts are refused before anything is allocated (2³¹ used to abort).
        for m in [MAX_CONE_EDGES + 1, 1 << 31, usize::MAX] {
            let e = cone_edges(&Vector3::z(), 0.5, m).unwrap_err().to_string();
            assert!(e.contains("edges must be <= 4096"), "{e}");
        }
        assert_eq!(
            cone_edges(&Vector3::z(), 0.5, MAX_CONE_EDGES)
                .unwrap()
                .len(),
            4096
        );
        assert!(cone_edges(&(Vector3::z() * 2.0), 0.5, 4).is_err());
        assert!(cone_edges(&Vector3::new(f64::NAN, 0.0, 1.0), 0.5, 4).is_err());
        let e = cone_edges(&Vector3::new(0.0, 0.0, 1e308), 0.5, 4)
            .unwrap_err()
            .to_string();
        assert!(e.len() < 150 && e.contains("1e308"), "{e}");
    }

    #[test]
    fn wrench_counts_are_bounded_without_overflow() {
        assert_eq!(check_wrench_count(3, 8).unwrap(), 24);
        assert_eq!(check_wrench_count(MAX_WRENCHES, 1).unwrap(), MAX_WRENCHES);
        assert!(matches!(
            check_wrench_count(MAX_WRENCHES / 8 + 1, 8),
            Err(Error::TooLarge(_))
        ));
        assert!(matches!(
            check_wrench_count(usize::MAX, 2),
            Err(Error::TooLarge(_))
        ));
    }

    #[test]
    fn planar_edges_make_the_friction_angle() {
        let n = Vector2::new(0.6, 0.8);
        let mu = 0.7;
        for e in planar_cone_edges(n, mu) {
            let angle = (e.dot(&n) / e.norm()).acos();
            assert!((angle - mu.atan()).abs() < 1e-14);
        }
    }
}
