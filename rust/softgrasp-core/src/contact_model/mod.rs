//! Soft-contact models computed from a contact patch: the torsion a patch resists
//! ([`torsion`]), its friction limit surface ([`mod@limit_surface`]; planar patches: the curve of
//! [`mod@limit_curve`]), and the coefficients that simulators take for it ([`simulator`]).
//!
//! Every result comes from the patch's set of cones (section 4 of the thesis) at a normal
//! force `N`: sample `i` at `x_i`, with inward unit normal `n_i` and weight `w_i` (`Σ w = 1`),
//! carries the normal load `p_i = N w_i` along `n_i` and a friction force `f_i` in its tangent
//! plane (`f_i · n_i = 0`) inside its Coulomb disc `|f_i| ≤ μ p_i` (the cross-section of its
//! cone at that load). The patch's generalised friction load is taken in its
//! [`PatchFrame`]: the centre of pressure `c = Σ w_i x_i`, the mean normal
//! `n̄ = Σ w_i n_i / |Σ w_i n_i|` and a tangent basis `(e_1, e_2)` of `n̄`:
//!
//! ```text
//! f_x = Σ e_1 · f_i,   f_y = Σ e_2 · f_i,   τ_n = Σ n̄ · ((x_i − c) × f_i) = Σ t_i · f_i,
//! t_i = n̄ × (x_i − c)
//! ```
//!
//! The set of reachable `(f_x, f_y, τ_n)` is the Minkowski sum of the discs' images, a convex
//! body with support function `h(d) = Σ μ p_i |P_i (d_x e_1 + d_y e_2 + d_τ t_i)|`,
//! `P_i = I − n_i n_iᵀ` (each disc contributes its radius times the length of the direction
//! projected on its plane): Goyal, Ruina & Papadopoulos's limit surface ("Planar sliding with
//! dry friction", Wear 1991), here over a curved 3-D patch. The friction components along `n̄`
//! (non-zero where the normals tilt away from `n̄`) are left free: they change the normal
//! resultant `N·|Σ w n|` by second-order amounts and do not enter the three loads.

pub mod limit_curve;
pub mod limit_surface;
pub mod simulator;
pub mod torsion;

pub use limit_curve::{LimitCurve, limit_curve, limit_curve_with};
pub use limit_surface::{LimitSurface, limit_surface, limit_surface_with};
pub use simulator::{MujocoFriction, mujoco_friction, mujoco_friction_with};
pub use torsion::{Torsion, max_torsion, max_torsion_with};

use nalgebra::{SVector, Vector3};

use crate::cone::tangent_basis;
use crate::error::{
    Error, MAX_COORDINATE, MIN_LENGTH, Result, check_non_negative, check_positive, fmt_num,
};
use crate::patch::SpatialPatch;

/// Work (sample evaluations) between two calls of a [`Checkpoint`]'s check: a few
/// milliseconds.
pub const CHECK_EVERY: usize = 1 << 20;

/// A cancellation check for the long contact-model computations (`*_with` functions): called
/// about every [`CHECK_EVERY`] sample evaluations; an error it returns (e.g.
/// [`Error::Cancelled`]) stops the computation and is returned. The bindings pass one that
/// checks for Ctrl-C.
pub struct Checkpoint<'a> {
    check: Option<&'a mut dyn FnMut() -> Result<()>>,
    work: usize,
}

impl<'a> Checkpoint<'a> {
    /// A checkpoint calling `check`.
    pub fn new(check: &'a mut dyn FnMut() -> Result<()>) -> Self {
        Self {
            check: Some(check),
            work: 0,
        }
    }

    /// A checkpoint that never stops the computation.
    pub fn none() -> Self {
        Self {
            check: None,
            work: 0,
        }
    }

    /// Counts `work` sample evaluations; calls the check once [`CHECK_EVERY`] have
    /// accumulated.
    pub(crate) fn tick(&mut self, work: usize) -> Result<()> {
        self.work = self.work.saturating_add(work);
        if self.work >= CHECK_EVERY {
            self.work = 0;
            if let Some(check) = self.check.as_mut() {
                check()?;
            }
        }
        Ok(())
    }
}

/// Checks that every coordinate of a patch's points is finite and within
/// `±`[`MAX_COORDINATE`] (the crate's bound on coordinates), with the offending value.
pub(crate) fn check_patch_points<'a>(points: impl IntoIterator<Item = &'a [f64]>) -> Result<()> {
    for (i, p) in points.into_iter().enumerate() {
        if let Some(&x) = p.iter().find(|x| !x.is_finite()) {
            return Err(Error::invalid(
                "patch",
                format!("points must be finite, got {} in row {i}", fmt_num(x)),
            ));
        }
        if let Some(&x) = p.iter().find(|x| x.abs() > MAX_COORDINATE) {
            return Err(Error::invalid(
                "patch",
                format!(
                    "points must have |coordinates| <= {} (MAX_COORDINATE), got {} in row {i}",
                    fmt_num(MAX_COORDINATE),
                    fmt_num(x)
                ),
            ));
        }
    }
    Ok(())
}

/// Checks that a patch spanning `scale` (largest distance of a point from its centre of
/// pressure) is 0 (one point) or at least [`MIN_LENGTH`], and that the loads `μN` and
/// torques `μN × scale` are finite.
pub(crate) fn check_scale(scale: f64, mu: f64, normal_force: f64) -> Result<()> {
    if scale > 0.0 && scale < MIN_LENGTH {
        return Err(Error::invalid(
            "patch",
            format!(
                "its points span {} (largest distance from the centre of pressure), below \
                 {} (MIN_LENGTH): use a smaller length unit",
                fmt_num(scale),
                fmt_num(MIN_LENGTH)
            ),
        ));
    }
    let k = mu * normal_force;
    if !(k * scale.max(1.0)).is_finite() {
        return Err(Error::invalid(
            "normal_force",
            format!(
                "mu × normal_force × the patch's size overflows (mu = {}, normal_force = {}, \
                 size {}): the loads must stay below about 1.8e308",
                fmt_num(mu),
                fmt_num(normal_force),
                fmt_num(scale)
            ),
        ));
    }
    Ok(())
}

/// Checks that a patch has a sample point and as many normals and weights as points.
pub(crate) fn check_patch_lengths(points: usize, normals: usize, weights: usize) -> Result<()> {
    if points == 0 {
        return Err(Error::invalid("patch", "has no sample point"));
    }
    if normals != points || weights != points {
        return Err(Error::invalid(
            "patch",
            format!(
                "points, normals and weights differ in length ({points}, {normals}, {weights})"
            ),
        ));
    }
    Ok(())
}

/// Checks that a patch's weights are finite and ≥ 0, with the offending value.
pub(crate) fn check_weights(weights: &[f64]) -> Result<()> {
    match weights.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
        Some(w) => Err(Error::invalid(
            "patch",
            format!("weights must be finite and >= 0, got {}", fmt_num(*w)),
        )),
        None => Ok(()),
    }
}

/// A checked patch's weights normalised to `Σ w = 1`, its centre of pressure `c = Σ w_i x_i`
/// and its weighted normal `Σ w_i n_i` (not normalised: its length is the normal share), in
/// the plane (`D = 2`) or in space (`D = 3`).
///
/// # Errors
/// Weights that are all zero or whose sum overflows.
pub(crate) fn pressure_centre<const D: usize>(
    points: &[SVector<f64, D>],
    normals: &[SVector<f64, D>],
    weights: &[f64],
) -> Result<(Vec<f64>, SVector<f64, D>, SVector<f64, D>)> {
    let total: f64 = weights.iter().sum();
    if !(total > 0.0 && total.is_finite()) {
        return Err(Error::invalid("patch", "weights must not all be zero"));
    }
    let weights: Vec<f64> = weights.iter().map(|w| w / total).collect();
    let weighted = |xs: &[SVector<f64, D>]| {
        xs.iter()
            .zip(&weights)
            .fold(SVector::zeros(), |acc, (x, w)| acc + x * *w)
    };
    let (centre, mean) = (weighted(points), weighted(normals));
    Ok((weights, centre, mean))
}

/// The frame in which a patch's friction loads are measured (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatchFrame {
    /// Centre of pressure `c = Σ w_i x_i` (the torque's reference point).
    pub centre: Vector3<f64>,
    /// Unit mean normal `n̄`, into the object (the torsion axis).
    pub normal: Vector3<f64>,
    /// First tangent `e_1 ⊥ n̄`, towards the first sample off the axis.
    pub e1: Vector3<f64>,
    /// Second tangent `e_2 = n̄ × e_1`.
    pub e2: Vector3<f64>,
    /// `|Σ w_i n_i|` ≤ 1: the normal resultant per unit `N` (1 on a flat patch).
    pub normal_share: f64,
}

/// A validated patch with its frame: the disc radii per unit `μN` and each sample's lever.
#[derive(Debug, Clone)]
pub(crate) struct Discs {
    pub frame: PatchFrame,
    /// Normalised weights `w_i` (sum 1).
    pub weights: Vec<f64>,
    pub normals: Vec<Vector3<f64>>,
    /// Torsion levers `t_i = n̄ × (x_i − c)`.
    pub levers: Vec<Vector3<f64>>,
    /// Length scale of the patch, `max |x_i − c|` (0 for a one-point patch).
    pub scale: f64,
}

impl Discs {
    /// Checks `patch` and builds its frame. Errors name what is wrong: an empty patch,
    /// mismatched lengths, non-finite values, negative or all-zero weights, non-unit
    /// normals, or normals that cancel.
    pub(crate) fn new(patch: &SpatialPatch) -> Result<Self> {
        check_patch_lengths(patch.points.len(), patch.normals.len(), patch.weights.len())?;
        let finite = |v: &Vector3<f64>| v.iter().all(|c| c.is_finite());
        check_patch_points(patch.points.iter().map(|p| p.as_slice()))?;
        if !patch.normals.iter().all(finite) {
            return Err(Error::invalid("patch", "normals must be finite"));
        }
        check_weights(&patch.weights)?;
        if let Some(m) = patch
            .normals
            .iter()
            .map(|v| v.norm())
            .find(|m| (m - 1.0).abs() > 1e-6)
        {
            return Err(Error::invalid(
                "patch",
                format!(
                    "normals must be unit vectors, got one of length {}",
                    fmt_num(m)
                ),
            ));
        }
        let (weights, centre, mean) =
            pressure_centre(&patch.points, &patch.normals, &patch.weights)?;
        let normal_share = mean.norm();
        if normal_share < 1e-9 {
            return Err(Error::invalid(
                "patch",
                "its normals cancel (no mean normal to twist about)",
            ));
        }
        let normal = mean / normal_share;
        let scale = patch
            .points
            .iter()
            .map(|x| (x - centre).norm())
            .fold(0.0, f64::max);
        // e_1 towards the first sample off the axis: tied to the patch, so that the frame
        // (and the limit surface's samples) turn with the patch.
        let (e1, e2) = patch
            .points
            .iter()
            .map(|x| {
                let r = x - centre;
                r - normal * normal.dot(&r)
            })
            .find(|r| r.norm() > 1e-9 * scale)
            .map(|r| {
                let e1 = r.normalize();
                (e1, normal.cross(&e1))
            })
            .unwrap_or_else(|| tangent_basis(&normal));
        let levers: Vec<Vector3<f64>> = patch
            .points
            .iter()
            .map(|x| normal.cross(&(x - centre)))
            .collect();
        Ok(Self {
            frame: PatchFrame {
                centre,
                normal,
                e1,
                e2,
                normal_share,
            },
            weights,
            normals: patch.normals.clone(),
            levers,
            scale,
        })
    }

    /// Support function per unit `μN` and its maximiser: `h(d) = Σ w_i |P_i g_i|` with
    /// `g_i = d_x e_1 + d_y e_2 + d_τ t_i`, and the load `(f_x, f_y, τ_n)` (per unit `μN`) of
    /// the friction forces `f_i = w_i P_i g_i / |P_i g_i|` that attain it.
    pub(crate) fn support(&self, d: [f64; 3]) -> (f64, [f64; 3]) {
        let base = self.frame.e1 * d[0] + self.frame.e2 * d[1];
        let (mut h, mut load) = (0.0, [0.0; 3]);
        for ((w, n), t) in self.weights.iter().zip(&self.normals).zip(&self.levers) {
            let g = base + t * d[2];
            let pg = g - n * n.dot(&g);
            let m = pg.norm();
            if m > 0.0 {
                h += w * m;
                let f = pg * (w / m);
                load[0] += self.frame.e1.dot(&f);
                load[1] += self.frame.e2.dot(&f);
                load[2] += t.dot(&f);
            }
        }
        (h, load)
    }
}

/// Checks `μ ≥ 0` and `N > 0` (finite).
pub(crate) fn check_load(mu: f64, normal_force: f64) -> Result<()> {
    check_non_negative("mu", mu)?;
    check_positive("normal_force", normal_force)
}
