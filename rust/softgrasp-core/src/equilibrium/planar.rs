//! Planar grasp equilibrium with a Coulomb cone at every contact point: the least squeeze
//! force as a linear program (appendix 3's `G f + w = 0` with cone constraints).
//!
//! Each point force is written on its two unit cone edges, `f = a e₊ + b e₋` with
//! `e± = (ν ± μτ)/√(1 + μ²)` and `a, b ≥ 0`, so that `n = (a + b)/√(1 + μ²)` and
//! `t = μ(a − b)/√(1 + μ²)` satisfy Coulomb (eq. 4–5) exactly. Unit edges keep the program
//! well scaled for any μ (with `ν ± μτ`, μ = 1e200 made phase 1 fail). With prescribed
//! pressures the rows `a + b = w P` then hold `P = P_k √(1 + μ²)`. The program is
//!
//! ```text
//! minimise   N*
//! subject to Σ_k Σ_i f_ki + f_ext = 0,   Σ_k Σ_i p_ki × f_ki + τ_ext = 0    (3 rows)
//!            a_k · Σ_i f_ki ≤ N*                           (squeeze of finger k)
//!            a_ki + b_ki = w_ki P_k                         (prescribed pressure only)
//!            a, b, P, N* ≥ 0
//! ```
//!
//! solved by [`crate::lp`]. The load is scaled to unit size and lengths to the largest
//! contact distance before solving, and the answer scaled back, so tolerances are relative:
//! a least squeeze below about `1e-11 · |load|` (e.g. one point per finger with μ ≳ 1e11,
//! where `N ≈ W/(2μ cos θ)`) is resolved only to that absolute accuracy and may come out 0.

use nalgebra::Vector2;

use crate::error::{Error, Result, check_finite, check_non_negative};
use crate::lp::{LinearProgram, LpOutcome};

/// One finger's contact: patch points with inward unit normals, friction and squeeze axis.
#[derive(Debug, Clone, PartialEq)]
pub struct FingerContact {
    /// Contact points (object frame, any length unit).
    pub points: Vec<Vector2<f64>>,
    /// Unit normals into the object, one per point.
    pub normals: Vec<Vector2<f64>>,
    /// Prescribed pressure shares `w_i` (≥ 0, summing to 1): `n_i = w_i P`. `None` leaves the
    /// pressure distribution free.
    pub weights: Option<Vec<f64>>,
    /// Coefficient of static friction μ ≥ 0 (eq. 4).
    pub mu: f64,
    /// Unit squeeze axis `a` (the inward normal at the arc centre): squeeze `N = a · Σ f`.
    pub axis: Vector2<f64>,
}

/// The external wrench on the object (its weight and any applied torque), about the origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Load {
    /// External force (newtons).
    pub force: Vector2<f64>,
    /// External torque about the origin (newton × length unit), counter-clockwise positive.
    pub torque: f64,
}

impl Load {
    /// A weight `w` (newtons) acting at the origin in direction `psi` (radians from `+x`;
    /// `−π/2` is straight down).
    pub fn weight(w: f64, psi: f64) -> Self {
        Self {
            force: Vector2::new(w * psi.cos(), w * psi.sin()),
            torque: 0.0,
        }
    }
}

/// Contact forces of an equilibrium found by [`least_squeeze`].
#[derive(Debug, Clone, PartialEq)]
pub struct ContactForces {
    /// The least squeeze force `N*` (newtons): no finger squeezes harder than this.
    pub min_squeeze: f64,
    /// Squeeze of each finger, `a_k · F_k` (newtons).
    pub squeeze: Vec<f64>,
    /// Total normal pressure of each finger, `P_k = Σ_i n_ki` (newtons).
    pub pressure: Vec<f64>,
    /// Normal force `n_ki ≥ 0` of every point, per finger.
    pub normal: Vec<Vec<f64>>,
    /// Tangential force `t_ki` (along the normal turned +90°), `|t| ≤ μ n`, per finger.
    pub tangential: Vec<Vec<f64>>,
    /// The force `f_ki` on the object at every point, per finger.
    pub forces: Vec<Vec<Vector2<f64>>>,
}

impl ContactForces {
    /// The residual wrench `Σ f + f_ext`, `Σ p × f + τ_ext` (should be ≈ 0).
    pub fn residual(&self, fingers: &[FingerContact], load: &Load) -> [f64; 3] {
        let mut r = [load.force.x, load.force.y, load.torque];
        for (finger, forces) in fingers.iter().zip(&self.forces) {
            for (p, f) in finger.points.iter().zip(forces) {
                r[0] += f.x;
                r[1] += f.y;
                r[2] += p.x * f.y - p.y * f.x;
            }
        }
        r
    }
}

fn check_finger(k: usize, f: &FingerContact) -> Result<()> {
    check_non_negative("mu", f.mu)?;
    let n = f.points.len();
    if n == 0 {
        return Err(Error::invalid(
            "points",
            format!("finger {k} has no contact points"),
        ));
    }
    if f.normals.len() != n {
        return Err(Error::invalid(
            "normals",
            format!("finger {k}: {} normals for {n} points", f.normals.len()),
        ));
    }
    let unit = |v: &Vector2<f64>| v.iter().all(|c| c.is_finite()) && (v.norm() - 1.0).abs() < 1e-9;
    if f.points.iter().any(|p| !p.iter().all(|c| c.is_finite())) {
        return Err(Error::invalid(
            "points",
            format!("finger {k}: coordinates must be finite"),
        ));
    }
    if !f.normals.iter().all(unit) || !unit(&f.axis) {
        return Err(Error::invalid(
            "normals",
            format!("finger {k}: normals and axis must be unit vectors"),
        ));
    }
    if let Some(w) = &f.weights {
        if w.len() != n {
            return Err(Error::invalid(
                "weights",
                format!("finger {k}: {} weights for {n} points", w.len()),
            ));
        }
        if w.iter().any(|x| !x.is_finite() || *x < 0.0)
            || (w.iter().sum::<f64>() - 1.0).abs() > 1e-9
        {
            return Err(Error::invalid(
                "weights",
                format!("finger {k}: must be >= 0 and sum to 1"),
            ));
        }
    }
    Ok(())
}

/// The checked least-squeeze program of [`least_squeeze`], at unit load and unit length.
struct SqueezeProgram {
    lp: LinearProgram,
    /// The load's scale: `N* = objective × scale`.
    scale: f64,
    /// The column of `N*`.
    s_var: usize,
}

/// The linear program of [`least_squeeze`] (`None` for a zero load, held by no force).
fn squeeze_program(fingers: &[FingerContact], load: &Load) -> Result<Option<SqueezeProgram>> {
    if fingers.is_empty() {
        return Err(Error::invalid("fingers", "need at least one finger"));
    }
    for (k, f) in fingers.iter().enumerate() {
        check_finger(k, f)?;
    }
    check_finite("load", load.force.x)?;
    check_finite("load", load.force.y)?;
    check_finite("load", load.torque)?;
    // The LP is solved at unit load and unit length, then scaled back (N* is linear in the
    // load): hypot, not a sum of squares, so that huge loads or lengths do not overflow.
    let length = fingers
        .iter()
        .flat_map(|f| f.points.iter().map(|p| p.x.hypot(p.y)))
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let scale = load
        .force
        .x
        .hypot(load.force.y)
        .max(load.torque.abs() / length);
    if scale == 0.0 {
        return Ok(None);
    }
    // Variable layout: [a_ki, b_ki for every point] [P_k for prescribed fingers] [N*].
    let n_edge: usize = fingers.iter().map(|f| 2 * f.points.len()).sum();
    let n_press = fingers.iter().filter(|f| f.weights.is_some()).count();
    let nv = n_edge + n_press + 1;
    let s_var = nv - 1;
    let mut c = vec![0.0; nv];
    c[s_var] = 1.0;
    let mut lp = LinearProgram::new(c);
    let mut rows = [vec![0.0; nv], vec![0.0; nv], vec![0.0; nv]];
    let mut squeeze_rows = Vec::with_capacity(fingers.len());
    let mut pressure_rows = Vec::new();
    let (mut col, mut pcol) = (0usize, n_edge);
    for f in fingers {
        // Unit cone edges `(ν ± μτ)/√(1 + μ²)`, so that a huge μ keeps the LP well scaled;
        // the normal force of a point is then `(a + b)·c`, its friction `(a − b)·s`.
        let (c, s) = cone_cos_sin(f.mu);
        let mut sq = vec![0.0; nv];
        sq[s_var] = -1.0;
        for (i, (p, nu)) in f.points.iter().zip(&f.normals).enumerate() {
            let tau = Vector2::new(-nu.y, nu.x);
            let p = p / length;
            for (e, sign) in [(col, 1.0), (col + 1, -1.0)] {
                let edge = nu * c + tau * (sign * s);
                rows[0][e] = edge.x;
                rows[1][e] = edge.y;
                rows[2][e] = p.x * edge.y - p.y * edge.x;
                sq[e] = f.axis.dot(&edge);
            }
            if let Some(w) = &f.weights {
                let mut r = vec![0.0; nv];
                r[col] = 1.0;
                r[col + 1] = 1.0;
                r[pcol] = -w[i];
                pressure_rows.push(r);
            }
            col += 2;
        }
        if f.weights.is_some() {
            pcol += 1;
        }
        squeeze_rows.push(sq);
    }
    let rhs = [
        -load.force.x / scale,
        -load.force.y / scale,
        -load.torque / (scale * length),
    ];
    for (r, b) in rows.into_iter().zip(rhs) {
        lp.add_eq(r, b)?;
    }
    for r in pressure_rows {
        lp.add_eq(r, 0.0)?;
    }
    for r in squeeze_rows {
        lp.add_le(r, 0.0)?;
    }
    Ok(Some(SqueezeProgram { lp, scale, s_var }))
}

/// [`least_squeeze`]'s program and load scale, for the repository's LP benchmark.
#[cfg(feature = "internals")]
#[doc(hidden)]
pub fn squeeze_program_parts(
    fingers: &[FingerContact],
    load: &Load,
) -> Result<Option<(LinearProgram, f64)>> {
    Ok(squeeze_program(fingers, load)?.map(|p| (p.lp, p.scale)))
}

/// The least squeeze force that holds the object, and one equilibrium attaining it.
///
/// # Arguments
/// * `fingers` – the contacts (at least one), each with its points, normals, μ, axis and
///   optional prescribed pressure shares.
/// * `load` – the external wrench on the object (e.g. [`Load::weight`]).
///
/// # Returns
/// `Ok(None)` if no squeeze force, however large, holds the object (the LP is infeasible);
/// otherwise the contact forces of an optimal equilibrium. With a zero load the answer is
/// zero force everywhere.
///
/// # Example
/// ```
/// use nalgebra::Vector2;
/// use softgrasp_core::equilibrium::{FingerContact, Load, least_squeeze};
/// // Two point contacts on the horizontal diameter of a unit disk, μ = 0.5, weight 1 N:
/// // each finger carries 0.5 N by friction, so N* = 0.5/μ = 1 N.
/// let finger = |x: f64| FingerContact {
///     points: vec![Vector2::new(x, 0.0)],
///     normals: vec![Vector2::new(-x.signum(), 0.0)],
///     weights: None,
///     mu: 0.5,
///     axis: Vector2::new(-x.signum(), 0.0),
/// };
/// let fingers = [finger(1.0), finger(-1.0)];
/// let out = least_squeeze(&fingers, &Load::weight(1.0, -std::f64::consts::FRAC_PI_2)).unwrap().unwrap();
/// assert!((out.min_squeeze - 1.0).abs() < 1e-12);
/// ```
pub fn least_squeeze(fingers: &[FingerContact], load: &Load) -> Result<Option<ContactForces>> {
    let Some(SqueezeProgram { lp, scale, s_var }) = squeeze_program(fingers, load)? else {
        let zeros =
            |v: f64| -> Vec<Vec<f64>> { fingers.iter().map(|f| vec![v; f.points.len()]).collect() };
        return Ok(Some(ContactForces {
            min_squeeze: 0.0,
            squeeze: vec![0.0; fingers.len()],
            pressure: vec![0.0; fingers.len()],
            normal: zeros(0.0),
            tangential: zeros(0.0),
            forces: fingers
                .iter()
                .map(|f| vec![Vector2::zeros(); f.points.len()])
                .collect(),
        }));
    };
    let x = match lp.solve()? {
        LpOutcome::Optimal { x, .. } => x,
        LpOutcome::Infeasible => return Ok(None),
        LpOutcome::Unbounded => {
            return Err(Error::Geometry(
                "squeeze force unbounded below (cannot happen: N* >= 0)".into(),
            ));
        }
    };
    let mut out = ContactForces {
        min_squeeze: x[s_var] * scale,
        squeeze: Vec::new(),
        pressure: Vec::new(),
        normal: Vec::new(),
        tangential: Vec::new(),
        forces: Vec::new(),
    };
    let mut col = 0;
    for f in fingers {
        let (c, s) = cone_cos_sin(f.mu);
        let (mut nn, mut tt, mut ff) = (Vec::new(), Vec::new(), Vec::new());
        let mut total = Vector2::zeros();
        for nu in &f.normals {
            let (a, b) = (x[col] * scale, x[col + 1] * scale);
            let tau = Vector2::new(-nu.y, nu.x);
            let (n, t) = ((a + b) * c, (a - b) * s);
            let force = nu * n + tau * t;
            total += force;
            nn.push(n);
            tt.push(t);
            ff.push(force);
            col += 2;
        }
        out.squeeze.push(f.axis.dot(&total));
        out.pressure.push(nn.iter().sum());
        out.normal.push(nn);
        out.tangential.push(tt);
        out.forces.push(ff);
    }
    Ok(Some(out))
}

/// `(cos α, sin α)` of the cone half-angle α = atan μ, as `(1, μ)/√(1 + μ²)` (exact for
/// huge μ, where `cos(atan μ)` would round to `6e-17` instead of `1/μ`).
fn cone_cos_sin(mu: f64) -> (f64, f64) {
    let h = 1.0_f64.hypot(mu);
    (1.0 / h, mu / h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn point_finger(angle: f64, mu: f64) -> FingerContact {
        let p = Vector2::new(angle.cos(), angle.sin());
        FingerContact {
            points: vec![p],
            normals: vec![-p],
            weights: None,
            mu,
            axis: -p,
        }
    }

    #[test]
    fn symmetric_point_grasp_matches_eq_30() {
        let (mu, th, w) = (0.8, 0.3_f64, 2.0);
        let fingers = [
            point_finger(th, mu),
            point_finger(std::f64::consts::PI - th, mu),
        ];
        let load = Load::weight(w, -FRAC_PI_2);
        let out = least_squeeze(&fingers, &load).unwrap().unwrap();
        let expect = 0.5 * w / (mu * th.cos() - th.sin());
        assert!(
            (out.min_squeeze - expect).abs() < 1e-12 * expect,
            "{} vs {expect}",
            out.min_squeeze
        );
        assert!(
            out.residual(&fingers, &load)
                .iter()
                .all(|r| r.abs() < 1e-12)
        );
        for k in 0..2 {
            assert!(out.tangential[k][0].abs() <= mu * out.normal[k][0] * (1.0 + 1e-12));
        }
    }

    #[test]
    fn beyond_the_cone_nothing_holds() {
        let (mu, th) = (0.5, 0.6_f64); // atan 0.5 = 0.4636 < θ
        let fingers = [
            point_finger(th, mu),
            point_finger(std::f64::consts::PI - th, mu),
        ];
        assert!(
            least_squeeze(&fingers, &Load::weight(1.0, -FRAC_PI_2))
                .unwrap()
                .is_none()
        );
    }

    #[test]
    fn zero_load_needs_no_force() {
        let fingers = [point_finger(0.2, 0.5), point_finger(2.9, 0.5)];
        let out = least_squeeze(&fingers, &Load::weight(0.0, 0.0))
            .unwrap()
            .unwrap();
        assert_eq!(out.min_squeeze, 0.0);
    }

    #[test]
    fn bad_contacts_are_rejected() {
        let mut f = point_finger(0.2, 0.5);
        f.mu = -1.0;
        assert!(least_squeeze(&[f], &Load::weight(1.0, 0.0)).is_err());
        let mut f = point_finger(0.2, 0.5);
        f.normals[0] *= 2.0;
        assert!(least_squeeze(&[f], &Load::weight(1.0, 0.0)).is_err());
        let mut f = point_finger(0.2, 0.5);
        f.weights = Some(vec![0.5]);
        assert!(least_squeeze(&[f], &Load::weight(1.0, 0.0)).is_err());
        assert!(least_squeeze(&[], &Load::weight(1.0, 0.0)).is_err());
        let f = point_finger(0.2, 0.5);
        assert!(least_squeeze(&[f], &Load::weight(f64::NAN, 0.0)).is_err());
    }

    #[test]
    fn huge_loads_and_friction_stay_finite() {
        let fingers = |mu: f64| {
            [
                point_finger(0.3, mu),
                point_finger(std::f64::consts::PI - 0.3, mu),
            ]
        };
        // N* is linear in the load: |load|² would overflow for W > 1e154.
        let unit = least_squeeze(&fingers(0.8), &Load::weight(1.0, -FRAC_PI_2))
            .unwrap()
            .unwrap()
            .min_squeeze;
        let big = least_squeeze(&fingers(0.8), &Load::weight(1e200, -FRAC_PI_2))
            .unwrap()
            .unwrap();
        assert!((big.min_squeeze / (1e200 * unit) - 1.0).abs() < 1e-9);
        assert!(big.normal.iter().flatten().all(|n| n.is_finite()));
        // Huge μ: eq. 30's (W/2)/(μ cos θ − sin θ), about 0.5/(0.955 μ).
        for mu in [1e6, 1e200, 1e300] {
            let out = least_squeeze(&fingers(mu), &Load::weight(1.0, -FRAC_PI_2))
                .unwrap()
                .expect("a huge friction holds the object");
            let expect = 0.5 / (mu * 0.3f64.cos() - 0.3f64.sin());
            assert!(out.min_squeeze.is_finite());
            assert!((out.min_squeeze - expect).abs() <= 1e-9 * expect.max(1e-300) + 1e-12);
        }
    }
}
