//! Spatial contact patches: a ball fingertip pressed into a sphere or into a cylinder's side
//! (the thesis's real experiment, section 5), computed with parry3d.
//!
//! Conventions: the object is centred at the origin; a cylinder's axis is the z axis; the
//! contact direction lies in the x–y cross-section at polar angle `θ`, `u = (cos θ, sin θ, 0)`,
//! so the 3-D patches reduce to the planar ones in the `z = 0` section. The fingertip ball of
//! radius `r` is centred at `(R + r − δ)u`; the patch is the part of the object's surface inside
//! the undeformed fingertip. Normals are unit vectors pointing **into** the object. Weights are
//! each sample's share of the normal force, summing to 1: its *consistent load*
//! `w_i ∝ ∫ p L_i dA` with `L_i` the piecewise-linear hat of sample `i` in the patch's sampling
//! coordinates (see `pressure::hat_rule`), integrated by Gauss–Legendre rules to
//! round-off. The loads sum to `∫ p dA` exactly, so an edge sample (zero pressure, but half a
//! cell of pressure next to it) no longer biases the resultant as `p(x_i)·A_i` did (3–7 % at
//! the default sample counts). Sums `Σ w_i g(x_i)` are `∫ p ĝ dA / ∫ p dA` with `ĝ` the linear
//! interpolant of `g`: second order, and exact on a sphere's cap for the torsion lever
//! `R sin a`'s linear part. On a cylinder's grid the lever `|r|` is a cone, not bilinear in
//! the grid coordinates, so the weights are moment-fitted to integrate it exactly too
//! (`fit_first_moment`).

use nalgebra::Vector3;
use parry3d_f64::math::{Pose, Vector as PVector};
use parry3d_f64::query::{self, PointQuery};
use parry3d_f64::shape::{Ball, Cylinder, Shape};

use super::planar::{check_sample_count, disk_indentation, out_of_range};
use super::pressure::{
    MANY_CELLS, PressureProfile, hat_rule, normalise, sample_coordinate, simpson,
};
use crate::convert::{vector3_from_parry, vector3_to_parry};
use crate::error::{Error, Result, check_finite, check_positive, fmt_num};

use std::f64::consts::{FRAC_PI_2, PI};

/// Sub-intervals (halved) of the Simpson rule for a cylinder patch's area.
const AREA_SIMPSON: usize = 256;

/// A spatial contact patch: sample points on the object's surface, inward unit normals,
/// pressure weights (summing to 1) and the patch's area.
#[derive(Debug, Clone, PartialEq)]
pub struct SpatialPatch {
    /// Sample points on the object's surface.
    pub points: Vec<Vector3<f64>>,
    /// Unit surface normals at `points`, pointing into the object.
    pub normals: Vec<Vector3<f64>>,
    /// Share of the patch's normal force carried by each point (sums to 1).
    pub weights: Vec<f64>,
    /// Area of the patch (length unit squared).
    pub area: f64,
}

impl SpatialPatch {
    /// Number of sample points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// `true` if the patch has no sample point.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }
}

/// A ball fingertip posed against an object, with parry's view of the contact checked.
struct Indenter {
    tip: Ball,
    tip_pose: Pose,
    tol: f64,
}

impl Indenter {
    fn new(
        object: &dyn Shape,
        object_pose: &Pose,
        finger_radius: f64,
        u: Vector3<f64>,
        centre_distance: f64,
        depth: f64,
        scale: f64,
    ) -> Result<Self> {
        let tip = Ball::new(finger_radius);
        let tip_pose = Pose::from_translation(vector3_to_parry(&(u * centre_distance)));
        let tol = 1e-9 * scale;
        let c = query::contact(object_pose, object, &tip_pose, &tip, 0.0)
            .map_err(|_| Error::Geometry("parry does not support this shape pair".into()))?
            .ok_or_else(|| Error::Geometry("the fingertip does not touch the object".into()))?;
        let n0 = -vector3_from_parry(c.normal1);
        // With the fingertip's centre on the object's surface (δ = r) parry's normal is
        // arbitrary (the ball–convex degenerate case): only the depth is checked then.
        let centre = vector3_to_parry(&(u * centre_distance));
        let centre_on_surface = object.distance_to_point(object_pose, centre, false).abs() <= tol;
        if ((-c.dist) - depth).abs() > tol || (!centre_on_surface && (n0 + u).norm() > 1e-9) {
            return Err(Error::Geometry(format!(
                "parry's contact (depth {}, normal {}) disagrees with the posed indentation {}",
                fmt_num(-c.dist),
                fmt_vec(&n0),
                fmt_num(depth)
            )));
        }
        Ok(Self { tip, tip_pose, tol })
    }

    /// Distance from `p` to the fingertip (0 inside).
    fn outside_by(&self, p: &Vector3<f64>) -> f64 {
        self.tip
            .distance_to_point(&self.tip_pose, vector3_to_parry(p), true)
    }

    /// Winkler overlap depth at `p`: its distance inside the fingertip's boundary.
    fn overlap(&self, p: &Vector3<f64>) -> f64 {
        // Round-off at the patch edge (exactly on the fingertip) is no overlap.
        let w = -self
            .tip
            .distance_to_point(&self.tip_pose, vector3_to_parry(p), false);
        if w > self.tol { w } else { 0.0 }
    }

    /// Checks that every sample is inside the fingertip (within tolerance).
    fn check_inside(&self, points: &[Vector3<f64>]) -> Result<()> {
        match points.iter().find(|p| self.outside_by(p) > self.tol) {
            Some(p) => Err(Error::Geometry(format!(
                "patch point {} lies outside the fingertip",
                fmt_vec(p)
            ))),
            None => Ok(()),
        }
    }

    /// Checks that `p` is on the fingertip's boundary (within tolerance).
    fn check_on_boundary(&self, p: &Vector3<f64>) -> Result<()> {
        let d = self
            .tip
            .distance_to_point(&self.tip_pose, vector3_to_parry(p), false);
        if d.abs() > self.tol {
            return Err(Error::Geometry(format!(
                "patch edge {} is {} off the fingertip",
                fmt_vec(p),
                fmt_num(d)
            )));
        }
        Ok(())
    }
}

/// `(x, y, z)` with [`fmt_num`] components, for messages.
fn fmt_vec(v: &Vector3<f64>) -> String {
    format!("({}, {}, {})", fmt_num(v.x), fmt_num(v.y), fmt_num(v.z))
}

fn check_common(theta: f64, profile_rings: (&'static str, usize)) -> Result<()> {
    check_finite("theta", theta)?;
    if profile_rings.1 == 0 {
        return Err(Error::invalid(profile_rings.0, "must be >= 1, got 0"));
    }
    Ok(())
}

/// Orthonormal frame `(u, e2, e3)` of a contact at polar angle `θ` in the x–y section.
fn section_frame(theta: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let (s, c) = theta.sin_cos();
    (
        Vector3::new(c, s, 0.0),
        Vector3::new(-s, c, 0.0),
        Vector3::z(),
    )
}

/// The spherical-cap patch of a ball fingertip pressed into a sphere.
///
/// The cap's half-angle α (about the object centre) is the circle–circle intersection
/// `cos α = (R² + d² − r²)/(2Rd)`, `d = R + r − δ`; its area is `2πR²(1 − cos α)`. Samples:
/// the cap centre, then `rings` rings at polar angles `α·k/rings` (`k = 1..rings`, the last on
/// the cap's edge), each with `sectors` points at azimuths `2πj/sectors` measured from the
/// x–y section's tangent `(−sin θ, cos θ, 0)` towards `+z`. `rings = 0` gives the centre only.
///
/// # Arguments
/// * `object_radius` `R` > 0, `finger_radius` `r` > 0, `theta` polar angle of the contact
///   in the x–y plane (radians), `depth` `δ ∈ (0, 2r]` with `δ < R + r`.
/// * `rings` ≥ 0, `sectors` ≥ 1, `profile` – pressure profile of the weights (Hertz in the
///   cap coordinate `a/α`, Winkler from parry point distances).
///
/// # Example
/// ```
/// use softgrasp_core::patch::{PressureProfile, sphere_patch_from_depth};
/// let p = sphere_patch_from_depth(3.0, 1.0, 0.0, 0.2, 4, 8, PressureProfile::Uniform).unwrap();
/// assert_eq!(p.len(), 1 + 4 * 8);
/// ```
pub fn sphere_patch_from_depth(
    object_radius: f64,
    finger_radius: f64,
    theta: f64,
    depth: f64,
    rings: usize,
    sectors: usize,
    profile: PressureProfile,
) -> Result<SpatialPatch> {
    check_common(theta, ("sectors", sectors))?;
    check_sample_count(
        "rings*sectors",
        rings.saturating_mul(sectors).saturating_add(1),
    )?;
    let geo = disk_indentation(object_radius, finger_radius, depth)?;
    if object_radius != 1.0 {
        // Scale-invariant: computed for R = 1 and scaled back (see `scaled`).
        let k = object_radius;
        let unit = sphere_patch_from_depth(
            1.0,
            finger_radius / k,
            theta,
            depth / k,
            rings,
            sectors,
            profile,
        )?;
        return scaled(unit, k);
    }
    let alpha = geo.half_angle;
    let (u, e2, e3) = section_frame(theta);
    let object = Ball::new(object_radius);
    let ind = Indenter::new(
        &object,
        &Pose::IDENTITY,
        finger_radius,
        u,
        geo.centre_distance,
        depth,
        object_radius.max(finger_radius),
    )?;

    let rr = object_radius;
    let at = |a: f64, psi: f64| -> Vector3<f64> {
        let (sa, ca) = a.sin_cos();
        let (sp, cp) = psi.sin_cos();
        (u * ca + (e2 * cp + e3 * sp) * sa) * rr
    };
    let mut points = Vec::with_capacity(1 + rings * sectors);
    let h = if rings == 0 {
        alpha
    } else {
        alpha / rings as f64
    };
    points.push(at(0.0, 0.0));
    for k in 1..=rings {
        let a = h * k as f64;
        for j in 0..sectors {
            points.push(at(a, 2.0 * PI * j as f64 / sectors as f64));
        }
    }
    let normals = points.iter().map(|p| -p / rr).collect();

    ind.check_inside(&points)?;
    if rings > 0 && alpha < PI {
        ind.check_on_boundary(points.last().expect("rings > 0"))?;
    }

    // Consistent loads (see `hat_rule`): ring k carries ∫ p(a) L_k(a) 2πR² sin a da, with L_k
    // the piecewise-linear hat of ring k in the polar angle a, split evenly among its sectors
    // (the pressure depends on a alone). In units of 2πR²; Hertz's √(1 − (a/α)²) is smooth
    // after the square-root map of the edge cell.
    let nodes: Vec<f64> = (0..=rings).map(|k| h * k as f64).collect();
    let coarse = rings > MANY_CELLS;
    let mut loads = vec![0.0; rings + 1];
    let mut areas = vec![0.0; rings + 1];
    for (a, q, hats) in hat_rule(&nodes, 0.0, alpha, false, true, coarse) {
        let rho = if alpha > 0.0 { a / alpha } else { 0.0 };
        let dens = profile.density(rho * rho, || ind.overlap(&at(a, 0.0)));
        let da = q * a.sin();
        for (k, l) in hats {
            loads[k] += da * l * dens;
            areas[k] += da * l;
        }
    }
    let spread = |v: &[f64]| -> Vec<f64> {
        std::iter::once(v[0])
            .chain((1..=rings).flat_map(|k| std::iter::repeat_n(v[k] / sectors as f64, sectors)))
            .collect()
    };
    let mut weights = spread(&loads);
    let areas = spread(&areas);
    normalise(&mut weights, profile, "rings", false, |i| areas[i])?;
    let area = 2.0 * PI * rr * rr * geo.one_minus_cos;
    finite_patch(points, normals, weights, area, object_radius)
}

/// Cells per direction of the fine rule behind [`fit_first_moment`] on a cylinder patch
/// (even, so that the patch centre, where the lever `|r|` has its kink, is a cell corner).
const FIT_CELLS: usize = 16;

/// Moment fitting: tilts normalised weights `w` to `w_k (1 + λ (g_k − ḡ))`, `ḡ = Σ w g`, so
/// that they keep summing to 1 and reproduce `target = ∫ p g dA / ∫ p dA` exactly. `g` is the
/// lever of the torsion integral, which the hats integrate only to `O(h²)` on a cylinder
/// patch's grid (the cone `|r|` is not bilinear in the grid coordinates: 2–4 % at 9 × 5). Left
/// as is if the tilt would change a weight by more than 50 % (too few samples to fit; never at
/// the default sample counts).
fn fit_first_moment(w: &mut [f64], g: &[f64], target: f64) {
    let mean: f64 = w.iter().zip(g).map(|(w, g)| w * g).sum();
    let var: f64 = w
        .iter()
        .zip(g)
        .map(|(w, g)| w * (g - mean) * (g - mean))
        .sum();
    if !(var > 0.0 && target.is_finite()) {
        return;
    }
    let lambda = (target - mean) / var;
    // A tilt of more than ±50 % means too few samples to fit (e.g. all on one lever).
    if g.iter().any(|&gk| (lambda * (gk - mean)).abs() > 0.5) {
        return;
    }
    w.iter_mut()
        .zip(g)
        .for_each(|(wk, &gk)| *wk *= 1.0 + lambda * (gk - mean));
    let total: f64 = w.iter().sum();
    w.iter_mut().for_each(|wk| *wk /= total);
}

/// The patch computed for `R = 1`, scaled to `R = k`: points by `k`, the area by `k²`. The
/// patches are scale-invariant, and parry's queries, tolerances and squared lengths are
/// only reliable near unit scale (at `R = 1e-100` or `1e200` they fail).
fn scaled(mut unit: SpatialPatch, k: f64) -> Result<SpatialPatch> {
    unit.points.iter_mut().for_each(|p| *p *= k);
    finite_patch(
        unit.points,
        unit.normals,
        unit.weights,
        unit.area * k * k,
        k,
    )
}

/// The patch of these parts, or the out-of-range error (on an object of radius
/// `object_radius`) if a length overflowed or underflowed into NaN/∞.
fn finite_patch(
    points: Vec<Vector3<f64>>,
    normals: Vec<Vector3<f64>>,
    weights: Vec<f64>,
    area: f64,
    object_radius: f64,
) -> Result<SpatialPatch> {
    let patch = SpatialPatch {
        points,
        normals,
        weights,
        area,
    };
    let finite = |v: &Vector3<f64>| v.iter().all(|c| c.is_finite());
    let ok = patch.area.is_finite()
        && patch.points.iter().all(finite)
        && patch.normals.iter().all(finite)
        && patch.weights.iter().all(|w| w.is_finite());
    if ok {
        Ok(patch)
    } else {
        Err(out_of_range(object_radius))
    }
}

/// Extents of a ball fingertip's patch on a cylinder's side (closed forms).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CylinderPatchExtent {
    /// Half-angle ψ_max of the patch around the axis: `cos ψ_max = (R² + d² − r²)/(2Rd)`.
    pub half_angle: f64,
    /// Half-extent along the axis at the patch centre: `√(r² − (d − R)²) = √(2rδ − δ²)`.
    pub half_height: f64,
}

/// The patch of a ball fingertip pressed into the side of a cylinder (axis z) at mid-height.
///
/// A surface point at angle `θ + ψ` and height `z` is in the patch iff it lies within `r` of
/// the fingertip centre: `|z| ≤ z_h(ψ) = √(r² − R² − d² + 2Rd cos ψ)`, `|ψ| ≤ ψ_max`. Samples
/// form a deterministic grid of `n_angle` columns at `ψ_i = ψ_max sin(π/2 · u_i)` (`u_i`
/// evenly spaced in [−1, 1], both ends included; this clusters columns towards the patch's
/// ends, where it narrows), each with `n_axial` points at `z = z_h(ψ_i) v_j` (`v_j` evenly
/// spaced in [−1, 1], ends included); the two end columns, where `z_h = 0`, are one point each.
/// The area is `∫ 2R z_h(ψ) dψ` (Simpson, 512 sub-intervals in the clustered coordinate).
///
/// # Arguments
/// * `object_radius` `R` > 0, `half_height` of the cylinder (must exceed the patch's axial
///   half-extent), `finger_radius` `r` > 0, `theta` polar angle of the contact (radians),
///   `depth` `δ ∈ (0, 2r]` with `δ < R + r` and the fingertip not enclosing the cross-section.
/// * `n_angle` ≥ 1, `n_axial` ≥ 1 (both 1 ⇒ the centre point only), `profile` – pressure
///   profile. Hertz: `√(1 − ρ²)`, `ρ² = s² + v²(1 − s²)` with `s = ψ/ψ_max`, `v = z/z_h(ψ)`:
///   the semi-ellipsoid over the ellipse of the patch's extents, mapped to vanish on the
///   patch's actual edge. Winkler: parry point distances.
///
/// # Example
/// ```
/// use softgrasp_core::patch::{PressureProfile, cylinder_patch_from_depth};
/// let p = cylinder_patch_from_depth(3.0, 5.0, 1.0, 0.5, 0.2, 7, 5, PressureProfile::Hertz).unwrap();
/// assert_eq!(p.len(), 2 + 5 * 5);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn cylinder_patch_from_depth(
    object_radius: f64,
    half_height: f64,
    finger_radius: f64,
    theta: f64,
    depth: f64,
    n_angle: usize,
    n_axial: usize,
    profile: PressureProfile,
) -> Result<SpatialPatch> {
    check_common(theta, ("n_angle", n_angle))?;
    check_common(theta, ("n_axial", n_axial))?;
    check_sample_count("n_angle*n_axial", n_angle.saturating_mul(n_axial))?;
    check_positive("half_height", half_height)?;
    let ext = cylinder_patch_extent(object_radius, finger_radius, depth)?;
    if ext.half_height > half_height {
        return Err(Error::invalid(
            "half_height",
            format!(
                "the patch reaches {} along the axis, beyond the cylinder's half-height {}",
                fmt_num(ext.half_height),
                fmt_num(half_height)
            ),
        ));
    }
    if object_radius != 1.0 {
        // Scale-invariant: computed for R = 1 and scaled back (see `scaled`).
        let k = object_radius;
        let unit = cylinder_patch_from_depth(
            1.0,
            half_height / k,
            finger_radius / k,
            theta,
            depth / k,
            n_angle,
            n_axial,
            profile,
        )?;
        return scaled(unit, k);
    }
    let (rr, r) = (object_radius, finger_radius);
    let d = rr + r - depth;
    let psi_max = ext.half_angle;
    // z_h² = r² − R² − d² + 2Rd cos ψ = δ(2r − δ) − 4Rd sin²(ψ/2), without cancellation;
    // z_h = h_0 √(1 − sin²(ψ/2)/sin²(ψ_max/2)) with h_0 = √(δ(2r − δ)).
    let s_max = (0.5 * psi_max).sin();
    let zr = |psi: f64| {
        if s_max == 0.0 {
            return 0.0;
        }
        let q = (0.5 * psi).sin() / s_max;
        (1.0 - q * q).max(0.0).sqrt()
    };
    let zh = |psi: f64| ext.half_height * zr(psi);
    let at = |psi: f64, z: f64| {
        let (s, c) = (theta + psi).sin_cos();
        Vector3::new(rr * c, rr * s, z)
    };

    let object = Cylinder::new(half_height, rr);
    // parry's cylinder axis is y; turn it onto z.
    let object_pose = Pose::rotation(PVector::new(FRAC_PI_2, 0.0, 0.0));
    let (u, _, _) = section_frame(theta);
    let ind = Indenter::new(&object, &object_pose, r, u, d, depth, rr.max(r))?;

    // Clustered column coordinate t ∈ [−π/2, π/2], ψ = ψ_max sin t; dA = R ψ_max cos t dt dz.
    let is_end = |i: usize| n_angle > 1 && (i == 0 || i == n_angle - 1);
    let t_nodes: Vec<f64> = (0..n_angle)
        .map(|i| FRAC_PI_2 * sample_coordinate(i, n_angle))
        .collect();
    let v_nodes: Vec<f64> = (0..n_axial)
        .map(|j| sample_coordinate(j, n_axial))
        .collect();
    let mut points = Vec::new();
    let mut index = Vec::with_capacity(n_angle * n_axial); // sample of grid node (i, j)
    for (i, &t) in t_nodes.iter().enumerate() {
        let psi = psi_max * t.sin();
        if is_end(i) {
            index.extend(std::iter::repeat_n(points.len(), n_axial));
            points.push(at(psi, 0.0));
            continue;
        }
        for &v in &v_nodes {
            index.push(points.len());
            points.push(at(psi, zh(psi) * v));
        }
    }
    let normals = points
        .iter()
        .map(|p| -Vector3::new(p.x, p.y, 0.0) / rr)
        .collect();
    ind.check_inside(&points)?;
    if n_angle > 1 {
        ind.check_on_boundary(&points[0])?;
        ind.check_on_boundary(points.last().expect("n_angle > 1"))?;
    }

    // Consistent loads (see `hat_rule`): grid node (i, j) carries ∫∫ p L_i(t) L_j(v) dA with
    // bilinear hats in (t, v) and dA = R h_0 ψ_max cos t · z_r(ψ) dt dv (in units of R·h_0, so
    // that tiny or huge lengths do not underflow or overflow the normalised weights); an end
    // column's nodes are one point and pool their loads. In (t, v) Hertz's profile is
    // cos t·√(1 − v²): its square-root zero at v = ±1 is mapped away.
    let coarse = n_angle.saturating_mul(n_axial) > MANY_CELLS;
    let rule_t = hat_rule(&t_nodes, -FRAC_PI_2, FRAC_PI_2, false, false, coarse);
    let rule_v = hat_rule(&v_nodes, -1.0, 1.0, true, true, coarse);
    let mut weights = vec![0.0; points.len()];
    let mut areas = vec![0.0; points.len()];
    for &(t, qt, hats_t) in &rule_t {
        let s = t.sin();
        let psi = psi_max * s;
        let jac = qt * psi_max * t.cos() * zr(psi);
        for &(v, qv, hats_v) in &rule_v {
            let dens = profile.density(s * s + v * v * (1.0 - s * s), || {
                ind.overlap(&at(psi, zh(psi) * v))
            });
            let da = jac * qv;
            for (ni, li) in hats_t {
                for (nj, lj) in hats_v {
                    let k = index[ni * n_axial + nj];
                    weights[k] += da * li * lj * dens;
                    areas[k] += da * li * lj;
                }
            }
        }
    }
    normalise(&mut weights, profile, "n_axial", false, |i| areas[i])?;
    if !coarse {
        // The torsion integrand: the tangential lever of a point about the contact normal.
        let lever = |p: &Vector3<f64>| {
            let n = -Vector3::new(p.x, p.y, 0.0) / rr;
            let t = (-u).cross(&(p - u * rr));
            (t - n * n.dot(&t)).norm()
        };
        let fine_t: Vec<f64> = (0..=FIT_CELLS)
            .map(|i| FRAC_PI_2 * sample_coordinate(i, FIT_CELLS + 1))
            .collect();
        let fine_v: Vec<f64> = (0..=FIT_CELLS)
            .map(|j| sample_coordinate(j, FIT_CELLS + 1))
            .collect();
        let fine_v = hat_rule(&fine_v, -1.0, 1.0, true, true, false);
        let (mut force, mut moment) = (0.0, 0.0);
        for (t, qt, _) in hat_rule(&fine_t, -FRAC_PI_2, FRAC_PI_2, false, false, false) {
            let s = t.sin();
            let psi = psi_max * s;
            let jac = qt * psi_max * t.cos() * zr(psi);
            for &(v, qv, _) in &fine_v {
                let q = at(psi, zh(psi) * v);
                let dens =
                    jac * qv * profile.density(s * s + v * v * (1.0 - s * s), || ind.overlap(&q));
                force += dens;
                moment += dens * lever(&q);
            }
        }
        let levers: Vec<f64> = points.iter().map(lever).collect();
        fit_first_moment(&mut weights, &levers, moment / force);
    }
    let area = 2.0
        * rr
        * ext.half_height
        * simpson(
            |t| psi_max * t.cos() * zr(psi_max * t.sin()),
            -FRAC_PI_2,
            FRAC_PI_2,
            AREA_SIMPSON,
        );
    finite_patch(points, normals, weights, area, object_radius)
}

/// Closed-form extents of a ball fingertip's patch on a cylinder's side (see
/// [`cylinder_patch_from_depth`]).
///
/// # Errors
/// Bad `R`, `r`, `δ` (as for [`sphere_patch_from_depth`]), or a fingertip so deep that it
/// encloses the whole cross-section (`ψ_max = π`).
pub fn cylinder_patch_extent(
    object_radius: f64,
    finger_radius: f64,
    depth: f64,
) -> Result<CylinderPatchExtent> {
    let geo = disk_indentation(object_radius, finger_radius, depth)?;
    if geo.one_minus_cos >= 2.0 {
        return Err(Error::Geometry(
            "the fingertip encloses the cylinder's whole cross-section".into(),
        ));
    }
    // r² − (d − R)² = δ(2r − δ), the product formed without squaring a length.
    Ok(CylinderPatchExtent {
        half_angle: geo.half_angle,
        half_height: depth.sqrt() * (2.0 * finger_radius - depth).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_cap_matches_closed_form() {
        let (rr, r, delta) = (3.0, 1.0, 0.3);
        let p =
            sphere_patch_from_depth(rr, r, 0.7, delta, 6, 12, PressureProfile::Uniform).unwrap();
        let d: f64 = rr + r - delta;
        let cos_a = (rr * rr + d * d - r * r) / (2.0 * rr * d);
        assert!((p.area - 2.0 * PI * rr * rr * (1.0 - cos_a)).abs() < 1e-12);
        assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        for (pt, n) in p.points.iter().zip(&p.normals) {
            assert!((pt.norm() - rr).abs() < 1e-12 && (n.norm() - 1.0).abs() < 1e-12);
            assert!((pt + n * rr).norm() < 1e-12);
        }
    }

    #[test]
    fn cylinder_patch_extents_match_closed_form() {
        let (rr, r, delta) = (3.0, 1.0, 0.4);
        let ext = cylinder_patch_extent(rr, r, delta).unwrap();
        assert!((ext.half_height - (2.0 * r * delta - delta * delta).sqrt()).abs() < 1e-12);
        let p = cylinder_patch_from_depth(rr, 5.0, r, 0.2, delta, 9, 7, PressureProfile::Winkler)
            .unwrap();
        let zmax = p.points.iter().map(|q| q.z.abs()).fold(0.0, f64::max);
        assert!((zmax - ext.half_height).abs() < 1e-12);
        assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        // Points lie on the cylinder's side.
        for q in &p.points {
            assert!(((q.x * q.x + q.y * q.y).sqrt() - rr).abs() < 1e-12);
        }
    }

    #[test]
    fn fingertip_centre_on_the_surface_is_handled() {
        // δ = r puts the ball's centre on the object's surface, where parry's contact normal
        // is arbitrary; the patch is still the closed form.
        let p = cylinder_patch_from_depth(3.0, 5.0, 1.0, 0.35, 1.0, 5, 3, PressureProfile::Uniform)
            .unwrap();
        let ext = cylinder_patch_extent(3.0, 1.0, 1.0).unwrap();
        assert!((ext.half_height - 1.0).abs() < 1e-12);
        assert!(p.points.iter().all(|q| q.z.abs() <= 1.0 + 1e-12));
        sphere_patch_from_depth(3.0, 1.0, 0.35, 1.0, 2, 4, PressureProfile::Hertz).unwrap();
    }

    #[test]
    fn huge_patches_are_refused() {
        let u = PressureProfile::Uniform;
        let big = matches!(
            sphere_patch_from_depth(3.0, 1.0, 0.0, 0.2, 1 << 20, 1 << 20, u),
            Err(Error::TooLarge(_))
        );
        assert!(big);
        let big = cylinder_patch_from_depth(3.0, 5.0, 1.0, 0.0, 0.2, usize::MAX, 2, u);
        assert!(matches!(big, Err(Error::TooLarge(_))));
    }

    #[test]
    fn cylinder_cap_overlap_is_rejected() {
        assert!(
            cylinder_patch_from_depth(3.0, 0.1, 1.0, 0.0, 0.5, 3, 3, PressureProfile::Uniform)
                .is_err()
        );
    }

    #[test]
    fn full_depth_is_a_point_with_uniform_weights() {
        // δ = 2r with r < R: the fingertip touches the object at one point from inside.
        let sum_is_one = |p: &SpatialPatch| (p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12;
        for profile in [PressureProfile::Uniform, PressureProfile::Hertz] {
            let p = sphere_patch_from_depth(3.0, 1.0, 0.2, 2.0, 2, 4, profile).unwrap();
            assert!(p.weights.iter().all(|w| w.is_finite()) && sum_is_one(&p));
            assert_eq!(p.area, 0.0);
            let q = cylinder_patch_from_depth(3.0, 5.0, 1.0, 0.2, 2.0, 3, 3, profile).unwrap();
            assert!(q.weights.iter().all(|w| w.is_finite()) && sum_is_one(&q));
        }
    }

    #[test]
    fn shallow_sphere_cap_area_keeps_its_digits() {
        // 2πR²(1 − cos α) with 1 − cos α = δ(2r − δ)/(2Rd): ≈ πRδ(2r − δ)/d.
        let (rr, r, delta) = (3.0, 1.0, 1e-12);
        let p = sphere_patch_from_depth(rr, r, 0.0, delta, 1, 4, PressureProfile::Uniform).unwrap();
        let exact = PI * rr * delta * (2.0 * r - delta) / (rr + r - delta);
        assert!(
            (p.area / exact - 1.0).abs() < 1e-12,
            "{} vs {exact}",
            p.area
        );
    }

    #[test]
    fn patches_are_scale_invariant_or_refused() {
        let w = PressureProfile::Winkler;
        for k in [1e-300, 1e-100, 1e100] {
            let unit = cylinder_patch_from_depth(1.0, 3.0, 0.5, 0.2, 0.3, 5, 3, w).unwrap();
            let p = cylinder_patch_from_depth(k, 3.0 * k, 0.5 * k, 0.2, 0.3 * k, 5, 3, w).unwrap();
            for (a, b) in p.weights.iter().zip(&unit.weights) {
                assert!((a - b).abs() < 1e-12, "{k}");
            }
            for (a, b) in p.points.iter().zip(&unit.points) {
                assert!((a / k - b).norm() < 1e-12, "{k}");
            }
        }
        // The cap's area R²·… overflows: a clear error, not ∞.
        let e = sphere_patch_from_depth(1e200, 1e200, 0.0, 1e200, 2, 4, w).unwrap_err();
        assert!(e.to_string().contains("floating-point range"), "{e}");
    }
}
