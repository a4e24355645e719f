//! Wrenches: the contact models of Table 1 and the set-of-cones wrench sets of section 4.
//!
//! A primitive wrench is a cone edge `f` applied at a contact point `p`, taken about a
//! reference point `c` (the object's centre of mass by default):
//! - planar rows `(f_x, f_y, τ/L)` with `τ = (p − c) × f = (p−c)_x f_y − (p−c)_y f_x`;
//! - spatial rows `(f, (p − c) × f / L)`.
//!
//! `L` is the *torque scale* (default: the object's characteristic length, e.g. its radius),
//! which makes torques commensurate with forces, so force-closure margins and ε qualities are
//! unit-free. Edge forces have unit normal component (see [`crate::cone`]).
//!
//! Contact models (Table 1, [`PointContact`]):
//! - frictionless point: the normal alone (`f₁ ≥ 0`);
//! - point with friction: the Coulomb cone's edges (the centre-point cone of eq. 19);
//! - soft finger: the Coulomb cone plus torsion about the normal, `|f₄| ≤ γ f₃` (eq. 6), with
//!   `γ` the torsional friction coefficient (a length, same unit as the geometry). Its exact
//!   linearisation pairs every edge with both torsions, `(f_k, (p−c)×f_k/L ± γn/L)`: 2m wrenches.
//!   [`Contact::SoftFingerDecoupled`] is the looser model common in grasp libraries: the
//!   `m` edges plus two pure torques `(0, ±γn/L)` (it admits torsion without normal force).
//!   In the plane the torsion acts about the in-plane normal, outside the `(f_x, f_y, τ_z)`
//!   wrench space, so both soft-finger kinds reduce to the point with friction there.
//!
//! The set-of-cones model is a point with friction at every sample of a contact patch.

use nalgebra::{SVector, Vector2, Vector3, Vector6};

use crate::cone::{check_cone_edge_count, planar_cone_edges, tangent_basis, tangent_directions};
use crate::error::{Error, Result, check_angle, check_finite, check_non_negative, check_positive};
use crate::model::{Cones, Contact, PLANAR_GRASP, POINT_CONTACT};
use crate::patch::{
    PlanarPatch, PressureProfile::Uniform, SpatialPatch, arc_half_angle, arc_sample_angle,
    disk_patch_from_arc,
};

/// A point contact's law: its model (one of [`POINT_CONTACT`]'s) and, for the soft fingers,
/// the torsional friction coefficient γ ≥ 0 (a length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointContact {
    /// How the contact pushes: [`Contact::Frictionless`], [`Contact::Point`],
    /// [`Contact::SoftFinger`] or [`Contact::SoftFingerDecoupled`].
    pub model: Contact,
    /// Torsional friction coefficient γ ≥ 0 (length unit; used by the soft fingers only).
    pub torsion: f64,
}

impl PointContact {
    /// The frictionless point.
    pub const FRICTIONLESS: Self = Self {
        model: Contact::Frictionless,
        torsion: 0.0,
    };
    /// The point with friction (hard finger).
    pub const POINT: Self = Self {
        model: Contact::Point,
        torsion: 0.0,
    };

    /// A point contact of model `model` with torsion `torsion`, checking γ ≥ 0 (for every
    /// model, so that a call is valid or not whatever its model) and that the model is one
    /// of a single point.
    pub fn new(model: Contact, torsion: f64) -> Result<Self> {
        check_non_negative("torsion", torsion)?;
        if POINT_CONTACT.name_of(model).is_none() {
            return Err(Error::argument(
                "model",
                format!(
                    "contact model '{}' is not a point contact: expected one of {}",
                    model.name(),
                    POINT_CONTACT.expected()
                ),
            ));
        }
        Ok(Self { model, torsion })
    }

    /// The soft finger with torsion coefficient γ = `torsion` ≥ 0.
    pub fn soft_finger(torsion: f64) -> Result<Self> {
        Self::new(Contact::SoftFinger, torsion)
    }

    /// Parses `name` (one of [`POINT_CONTACT`]'s names) after checking `torsion` γ ≥ 0.
    pub fn from_name(name: &str, torsion: f64) -> Result<Self> {
        check_non_negative("torsion", torsion)?;
        // Every model of the table is a point contact: nothing left for `new` to check.
        let model = POINT_CONTACT.parse(name)?;
        Ok(Self { model, torsion })
    }

    fn check(self) -> Result<()> {
        Self::new(self.model, self.torsion).map(|_| ())
    }

    /// Most spatial primitive wrenches of one contact point with `m` cone edges: 1
    /// (frictionless), `m` (point with friction), `2m` (soft finger), `m + 2` (decoupled).
    pub fn max_spatial_wrenches(self, m: usize) -> usize {
        match self.model {
            Contact::Frictionless => 1,
            Contact::SoftFinger => m.saturating_mul(2),
            Contact::SoftFingerDecoupled => m.saturating_add(2),
            _ => m,
        }
    }
}

/// The planar wrench `(f_x, f_y, ((p − c) × f)/L)` of force `force` applied at `point`.
#[inline]
pub fn planar_wrench(
    point: &Vector2<f64>,
    force: &Vector2<f64>,
    centre: &Vector2<f64>,
    torque_scale: f64,
) -> Vector3<f64> {
    let r = point - centre;
    Vector3::new(
        force.x,
        force.y,
        (r.x * force.y - r.y * force.x) / torque_scale,
    )
}

/// The spatial wrench `(f, ((p − c) × f)/L)` of force `force` applied at `point`.
#[inline]
pub fn spatial_wrench(
    point: &Vector3<f64>,
    force: &Vector3<f64>,
    centre: &Vector3<f64>,
    torque_scale: f64,
) -> Vector6<f64> {
    let t = (point - centre).cross(force) / torque_scale;
    Vector6::new(force.x, force.y, force.z, t.x, t.y, t.z)
}

/// What a wrench's torque is taken about: the reference point `c` and the torque scale `L`
/// it is divided by (see the module docs), in the plane (`V = Vector2`) or in space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorqueFrame<V> {
    /// Reference point `c`.
    pub centre: V,
    /// Torque scale `L` > 0.
    pub scale: f64,
}

impl TorqueFrame<Vector2<f64>> {
    /// The [`planar_wrench`] of `force` applied at `point`.
    #[inline]
    pub fn wrench(&self, point: &Vector2<f64>, force: &Vector2<f64>) -> Vector3<f64> {
        planar_wrench(point, force, &self.centre, self.scale)
    }
}

impl TorqueFrame<Vector3<f64>> {
    /// The [`spatial_wrench`] of `force` applied at `point`.
    #[inline]
    pub fn wrench(&self, point: &Vector3<f64>, force: &Vector3<f64>) -> Vector6<f64> {
        spatial_wrench(point, force, &self.centre, self.scale)
    }
}

/// The torques' frame about `centre` at scale `torque_scale`, after checking them and μ ≥ 0.
fn checked_frame<const D: usize>(
    mu: f64,
    centre: SVector<f64, D>,
    torque_scale: f64,
) -> Result<TorqueFrame<SVector<f64, D>>> {
    check_non_negative("mu", mu)?;
    check_positive("torque_scale", torque_scale)?;
    centre.iter().try_for_each(|&c| check_finite("centre", c))?;
    Ok(TorqueFrame {
        centre,
        scale: torque_scale,
    })
}

#[inline]
fn check_contact<const D: usize>(point: &SVector<f64, D>, normal: &SVector<f64, D>) -> Result<()> {
    // (over slices: nalgebra's strided matrix iterator costs a third of a sweep's cell)
    let normal = normal.as_slice();
    point
        .as_slice()
        .iter()
        .try_for_each(|&c| check_finite("points", c))?;
    normal
        .iter()
        .try_for_each(|&c| check_finite("normals", c))?;
    let len2: f64 = normal.iter().map(|c| c * c).sum();
    if (len2.sqrt() - 1.0).abs() > 1e-6 {
        return Err(Error::argument(
            "normals",
            format!(
                "normals must be unit vectors (to 1e-6), got one of length {}",
                len2.sqrt()
            ),
        ));
    }
    Ok(())
}

#[inline]
fn push_planar_point(
    p: &Vector2<f64>,
    n: &Vector2<f64>,
    kind: PointContact,
    mu: f64,
    at: &TorqueFrame<Vector2<f64>>,
    out: &mut Vec<Vector3<f64>>,
) {
    match kind.model {
        Contact::Frictionless => out.push(at.wrench(p, n)),
        _ => push_planar_cone_point(p, n, mu, at, out),
    }
}

/// Appends the two cone-edge wrenches of a planar point with friction (one point of a
/// set-of-cones patch).
#[inline]
fn push_planar_cone_point(
    p: &Vector2<f64>,
    n: &Vector2<f64>,
    mu: f64,
    at: &TorqueFrame<Vector2<f64>>,
    out: &mut Vec<Vector3<f64>>,
) {
    out.extend(planar_cone_edges(*n, mu).map(|f| at.wrench(p, &f)));
}

/// Calls `visit` on every `(point, normal)` of a patch, after checking the pair (finite, unit
/// normal); an error if `points` and `normals` differ in length.
fn for_each_sample<const D: usize>(
    points: &[SVector<f64, D>],
    normals: &[SVector<f64, D>],
    mut visit: impl FnMut(&SVector<f64, D>, &SVector<f64, D>),
) -> Result<()> {
    if points.len() != normals.len() {
        return Err(Error::invalid(
            "patches",
            "points and normals differ in length",
        ));
    }
    for (p, n) in points.iter().zip(normals) {
        check_contact(p, n)?;
        visit(p, n);
    }
    Ok(())
}

/// Appends the planar primitive wrenches of one contact of kind `kind` to `out`: 1 for a
/// frictionless point, the 2 cone edges otherwise (see the module docs for soft fingers).
///
/// # Arguments
/// * `point`, `normal` – contact point and unit inward normal.
/// * `kind`, `mu` – contact model and friction coefficient μ ≥ 0.
/// * `centre`, `torque_scale` – reference point `c` and torque scale `L` > 0.
///
/// # Errors
/// Non-finite input, μ < 0, `L ≤ 0`, a normal that is not of unit length.
pub fn contact_wrenches_planar(
    point: &Vector2<f64>,
    normal: &Vector2<f64>,
    kind: PointContact,
    mu: f64,
    centre: &Vector2<f64>,
    torque_scale: f64,
    out: &mut Vec<Vector3<f64>>,
) -> Result<()> {
    let at = checked_frame(mu, *centre, torque_scale)?;
    kind.check()?;
    check_contact(point, normal)?;
    push_planar_point(point, normal, kind, mu, &at, out);
    Ok(())
}

/// Appends the spatial primitive wrenches of one contact to `out`: 1 (frictionless), `m`
/// (point with friction), `2m` (soft finger) or `m + 2` (decoupled soft finger).
///
/// # Errors
/// As [`contact_wrenches_planar`], and `m < 3`, γ < 0.
#[allow(clippy::too_many_arguments)]
pub fn contact_wrenches_spatial(
    point: &Vector3<f64>,
    normal: &Vector3<f64>,
    kind: PointContact,
    mu: f64,
    m: usize,
    centre: &Vector3<f64>,
    torque_scale: f64,
    out: &mut Vec<Vector6<f64>>,
) -> Result<()> {
    let law = check_spatial_contact(point, normal, kind, mu, m, centre, torque_scale)?;
    push_spatial_point(point, normal, tangent_basis(normal), &law, out);
    Ok(())
}

/// A spatial contact's law: its model, μ, the cone's `m` edges and the torques' frame.
struct SpatialLaw {
    kind: PointContact,
    mu: f64,
    m: usize,
    at: TorqueFrame<Vector3<f64>>,
}

/// The checks of one spatial contact (see [`contact_wrenches_spatial`]); its law.
fn check_spatial_contact(
    point: &Vector3<f64>,
    normal: &Vector3<f64>,
    kind: PointContact,
    mu: f64,
    m: usize,
    centre: &Vector3<f64>,
    torque_scale: f64,
) -> Result<SpatialLaw> {
    let at = checked_frame(mu, *centre, torque_scale)?;
    check_cone_edge_count(m)?;
    kind.check()?;
    check_contact(point, normal)?;
    Ok(SpatialLaw { kind, mu, m, at })
}

/// As [`contact_wrenches_spatial`], with the cone's first edge towards `tangent` (projected
/// onto the contact's tangent plane) instead of [`tangent_basis`]'s fixed choice: cones
/// attached to a frame that moves with the grasp (a fingertip's x axis), so that linearised
/// cones, and every answer built on them, are invariant under rigid motions of the grasp.
/// Falls back to [`tangent_basis`] when `tangent` is (nearly) parallel to the normal.
///
/// # Errors
/// As [`contact_wrenches_spatial`], and a non-finite `tangent`.
#[allow(clippy::too_many_arguments)]
pub fn contact_wrenches_spatial_along(
    point: &Vector3<f64>,
    normal: &Vector3<f64>,
    tangent: &Vector3<f64>,
    kind: PointContact,
    mu: f64,
    m: usize,
    centre: &Vector3<f64>,
    torque_scale: f64,
    out: &mut Vec<Vector6<f64>>,
) -> Result<()> {
    let law = check_spatial_contact(point, normal, kind, mu, m, centre, torque_scale)?;
    tangent
        .iter()
        .try_for_each(|&x| check_finite("tangent", x))?;
    let t = tangent - normal * tangent.dot(normal);
    let basis = if t.norm() > 1e-6 * tangent.norm() {
        let t1 = t.normalize();
        (t1, normal.cross(&t1))
    } else {
        tangent_basis(normal)
    };
    push_spatial_point(point, normal, basis, &law, out);
    Ok(())
}

/// Appends the primitive wrenches of one spatial contact at `p` with normal `n`, its cone's
/// first edge along `basis.0` (see [`contact_wrenches_spatial`]).
#[inline]
fn push_spatial_point(
    p: &Vector3<f64>,
    n: &Vector3<f64>,
    basis: (Vector3<f64>, Vector3<f64>),
    &SpatialLaw { kind, mu, m, at }: &SpatialLaw,
    out: &mut Vec<Vector6<f64>>,
) {
    if kind.model == Contact::Frictionless {
        out.push(at.wrench(p, n));
        return;
    }
    let torsion = |g: f64| Vector6::new(0.0, 0.0, 0.0, n.x, n.y, n.z) * (g / at.scale);
    for d in tangent_directions(basis, m) {
        let w = at.wrench(p, &(n + d * mu));
        if kind.model == Contact::SoftFinger && kind.torsion > 0.0 {
            out.push(w + torsion(kind.torsion));
            out.push(w - torsion(kind.torsion));
        } else {
            out.push(w);
        }
    }
    if kind.model == Contact::SoftFingerDecoupled {
        out.push(torsion(kind.torsion));
        out.push(-torsion(kind.torsion));
    }
}

/// Appends the set-of-cones wrenches of planar patches to `out`: the 2 cone edges
/// `n ± μt` of every patch point, as planar wrenches about `centre` (patch by patch, point
/// by point, `+μ` edge first). `out` is not cleared, so calls compose.
///
/// # Arguments
/// * `patches` – the contact patches (e.g. both fingers' of a grasp).
/// * `mu` – friction coefficient μ ≥ 0; `centre` – reference point `c`;
///   `torque_scale` – `L` > 0 (default choice: the object radius).
///
/// # Example
/// ```
/// use nalgebra::Vector2;
/// use softgrasp_core::patch::{PressureProfile, disk_patch_from_arc};
/// use softgrasp_core::wrench::set_of_cones_wrenches_planar;
/// let right = disk_patch_from_arc(3.0, 0.2, 1.0, 8, PressureProfile::Uniform).unwrap();
/// let left = right.mirrored();
/// let mut w = Vec::new();
/// set_of_cones_wrenches_planar(&[&right, &left], 0.5, Vector2::zeros(), 3.0, &mut w).unwrap();
/// assert_eq!(w.len(), 2 * 2 * 8);
/// ```
pub fn set_of_cones_wrenches_planar(
    patches: &[&PlanarPatch],
    mu: f64,
    centre: Vector2<f64>,
    torque_scale: f64,
    out: &mut Vec<Vector3<f64>>,
) -> Result<()> {
    let at = checked_frame(mu, centre, torque_scale)?;
    out.reserve(patches.iter().map(|p| 2 * p.len()).sum());
    for patch in patches {
        for_each_sample(&patch.points, &patch.normals, |p, n| {
            push_planar_cone_point(p, n, mu, &at, out)
        })?;
    }
    Ok(())
}

/// Most points per patch of a planar elastic patch ([`elastic_patch_wrenches_planar`]): its
/// wrench cone has up to `n² − n + 2` generators, found in `O(n³)`.
pub const MAX_ELASTIC_POINTS: usize = 64;

/// Refuses more than [`MAX_ELASTIC_POINTS`] points per planar elastic patch.
pub(crate) fn check_elastic_points(n: usize) -> Result<()> {
    if n > MAX_ELASTIC_POINTS {
        return Err(Error::argument(
            "n_points",
            format!(
                "n_points must be <= {MAX_ELASTIC_POINTS} for model 'elastic_patch' (its wrench \
                 cone has n² − n + 2 generators), got {n}"
            ),
        ));
    }
    Ok(())
}

/// Appends the generators of the planar *elastic-patch* wrench cones of `patches` to `out`:
/// the pressure is fixed by each patch's weights `w_i` (summing to 1) up to one magnitude per
/// patch, and every point has Coulomb friction `|f_t,i| ≤ μ w_i`. One patch's wrenches are
/// that magnitude times its *limit set*, the zonotope
/// `Z = Σ_i w_i ŵ(p_i, n_i) + Σ_i [−1, 1] μ w_i ŵ(p_i, t_i)` (`ŵ` the planar wrench about
/// `centre`, [`planar_wrench`]), so the cone is generated by the vertices of `Z`: for every
/// pair of friction generators `(g_i, g_j)`, the four corners of the faces of `Z` normal to
/// `±(g_i × g_j)`, and the two vertices with every friction force at one sign (which are also
/// the whole set when the points coincide). Extra points of `Z` never change the cone, so
/// duplicates are harmless. `out` is not cleared.
///
/// # Errors
/// Non-finite input, μ < 0, `L ≤ 0`, non-unit normals, weights that are negative or do not
/// match the points, more than [`MAX_ELASTIC_POINTS`] points in a patch.
pub fn elastic_patch_wrenches_planar(
    patches: &[&PlanarPatch],
    mu: f64,
    centre: Vector2<f64>,
    torque_scale: f64,
    out: &mut Vec<Vector3<f64>>,
) -> Result<()> {
    let at = checked_frame(mu, centre, torque_scale)?;
    for patch in patches {
        let n = patch.len();
        if patch.normals.len() != n || patch.weights.len() != n {
            return Err(Error::invalid(
                "patches",
                "points, normals and weights differ in length",
            ));
        }
        check_elastic_points(n)?;
        let mut base = Vector3::zeros();
        let mut gens = Vec::with_capacity(n);
        for ((p, nrm), &w) in patch.points.iter().zip(&patch.normals).zip(&patch.weights) {
            check_contact(p, nrm)?;
            check_non_negative("weights", w)?;
            let t = Vector2::new(-nrm.y, nrm.x);
            base += at.wrench(p, nrm) * w;
            gens.push(at.wrench(p, &t) * (mu * w));
        }
        out.reserve(4 * n * n.saturating_sub(1) + 2);
        let all: Vector3<f64> = gens.iter().sum();
        out.push(base + all);
        out.push(base - all);
        for i in 0..n {
            for j in i + 1..n {
                let d = gens[i].cross(&gens[j]);
                if d.norm_squared() == 0.0 {
                    continue;
                }
                // The face normal to +d; the one normal to −d has every sign flipped.
                let rest: Vector3<f64> = (0..n)
                    .filter(|&k| k != i && k != j)
                    .map(|k| gens[k] * d.dot(&gens[k]).signum())
                    .sum();
                for (si, sj) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                    let corner = gens[i] * si + gens[j] * sj;
                    out.push(base + rest + corner);
                    out.push(base - rest + corner);
                }
            }
        }
    }
    Ok(())
}

/// Appends the set-of-cones wrenches of spatial patches to `out`: per patch point, the `m`
/// cone edges, each paired with torsions `±γn` when `torsion` γ > 0 (then `2m` wrenches per
/// point; see [`Contact::SoftFinger`]). `out` is not cleared.
///
/// # Errors
/// Non-finite input, μ < 0, γ < 0, `m < 3`, `L ≤ 0`, non-unit normals.
#[allow(clippy::too_many_arguments)]
pub fn set_of_cones_wrenches_spatial(
    patches: &[&SpatialPatch],
    mu: f64,
    m: usize,
    torsion: f64,
    centre: Vector3<f64>,
    torque_scale: f64,
    out: &mut Vec<Vector6<f64>>,
) -> Result<()> {
    let at = checked_frame(mu, centre, torque_scale)?;
    check_cone_edge_count(m)?;
    let kind = PointContact::soft_finger(torsion)?;
    let per_point = if torsion > 0.0 { 2 * m } else { m };
    let points = patches
        .iter()
        .fold(0usize, |n, p| n.saturating_add(p.len()));
    out.reserve(crate::cone::check_wrench_count(points, per_point)?);
    let law = SpatialLaw { kind, mu, m, at };
    for patch in patches {
        for_each_sample(&patch.points, &patch.normals, |p, n| {
            push_spatial_point(p, n, tangent_basis(n), &law, out)
        })?;
    }
    Ok(())
}

/// Clears `out` and fills it with the set-of-cones wrenches of the thesis's symmetric
/// two-finger grasp of a disk (figure 19), about the disk's centre.
///
/// The right finger's arc is centred at polar angle `θ`, the left finger's at `π − θ`, both of
/// length `s`, each sampled at `n_points` evenly spaced angles including the arc ends
/// (`n_points = 1`: the centre-point model of eq. 19). Order: the right finger's points
/// counter-clockwise, then the left finger's counter-clockwise, each point's `+μ` edge first;
/// `4·n_points` wrenches in all. This is the per-cell kernel of the `(θ, s)` sweeps: it does
/// not allocate once `out` has capacity. Its output is bit-for-bit that of
/// [`set_of_cones_wrenches_planar`] on the two [`crate::patch::disk_patch_from_arc`] patches
/// (centred at θ and π − θ) about the origin, so sweeps may reuse patches across μ.
///
/// # Arguments
/// * `object_radius` – `R` > 0; `theta` – contact angle above the horizontal (radians).
/// * `arc_length` – `s ∈ [0, 2πR]`; `n_points` ≥ 1; `mu` ≥ 0; `torque_scale` – `L` > 0.
///
/// # Example
/// ```
/// use softgrasp_core::wrench::symmetric_grasp_planar;
/// let mut w = Vec::new();
/// symmetric_grasp_planar(3.0, 0.3, 1.0, 16, 0.5, 3.0, &mut w).unwrap();
/// assert_eq!(w.len(), 64);
/// ```
pub fn symmetric_grasp_planar(
    object_radius: f64,
    theta: f64,
    arc_length: f64,
    n_points: usize,
    mu: f64,
    torque_scale: f64,
    out: &mut Vec<Vector3<f64>>,
) -> Result<()> {
    check_angle("theta", theta)?;
    crate::patch::planar::check_n_points("n_points", n_points)?;
    let at = checked_frame(mu, Vector2::zeros(), torque_scale)?;
    let beta = arc_half_angle(object_radius, arc_length)?;
    out.clear();
    out.reserve(4 * n_points);
    for mid in [theta, std::f64::consts::PI - theta] {
        for i in 0..n_points {
            let (s, c) = arc_sample_angle(mid, beta, i, n_points).sin_cos();
            let n = Vector2::new(-c, -s);
            let p = n * -object_radius;
            push_planar_cone_point(&p, &n, mu, &at, out);
        }
    }
    Ok(())
}

/// Clears `out` and fills it with the planar primitive wrenches of the thesis's symmetric
/// two-finger grasp of a disk (figure 19), about the disk's centre: cones at the arc points
/// `cones` names, each pushing as `contact` does (one of [`PLANAR_GRASP`]'s models).
///
/// The right finger's arc is centred at `R (cos θ, sin θ)`, the left finger's at
/// `R (−cos θ, sin θ)`, both of length `s` (half-angle `β = s/2R`):
/// * [`Cones::Patch`] – [`symmetric_grasp_planar`] with `n_points` ≥ 1 samples per arc
///   (`4·n_points` wrenches);
/// * [`Cones::Centre`] – the same with one sample (eq. 19);
/// * [`Cones::Top`] / [`Cones::Bottom`] – one cone at polar angles `θ ± β` and `π − θ ∓ β`
///   (eq. 21 / 22; 4 wrenches);
/// * [`Contact::Frictionless`] – the normals alone (2 wrenches at the centres);
/// * [`Contact::ElasticPatch`] on [`Cones::Patch`] – uniform pressure over `n_points`
///   samples per arc (1 ≤ `n_points` ≤ [`MAX_ELASTIC_POINTS`]) and per-point friction:
///   [`elastic_patch_wrenches_planar`] of both arcs.
///
/// In the plane a soft finger's torsion acts outside the `(f_x, f_y, τ_z)` wrench space, so
/// the soft fingers are not planar models here.
///
/// # Arguments
/// * `object_radius` – `R` > 0; `theta` – contact angle above the horizontal (radians).
/// * `arc_length` – `s ∈ [0, 2πR]`; `mu` ≥ 0.
/// * `torque_scale` – `L` > 0, or `None` for `R`.
///
/// # Example
/// ```
/// use softgrasp_core::model::{Cones, Contact};
/// use softgrasp_core::wrench::grasp_wrenches_planar;
/// let mut w = Vec::new();
/// let bottom = (Cones::Bottom, Contact::Point);
/// grasp_wrenches_planar(bottom, 3.0, 0.3, 1.0, 1, 0.5, None, &mut w).unwrap();
/// assert_eq!(w.len(), 4);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn grasp_wrenches_planar(
    (cones, contact): (Cones, Contact),
    object_radius: f64,
    theta: f64,
    arc_length: f64,
    n_points: usize,
    mu: f64,
    torque_scale: Option<f64>,
    out: &mut Vec<Vector3<f64>>,
) -> Result<()> {
    check_angle("theta", theta)?;
    check_non_negative("mu", mu)?;
    check_positive("radius", object_radius)?;
    if PLANAR_GRASP.name_of((cones, contact)).is_none() {
        return Err(Error::argument(
            "model",
            format!(
                "no planar grasp model of {cones:?} cones pushing as '{}': expected one of {}",
                contact.name(),
                PLANAR_GRASP.expected()
            ),
        ));
    }
    let scale = torque_scale.unwrap_or(object_radius);
    if contact == Contact::ElasticPatch {
        let arc = |mid| disk_patch_from_arc(object_radius, mid, arc_length, n_points, Uniform);
        let (right, left) = (arc(theta)?, arc(std::f64::consts::PI - theta)?);
        out.clear();
        return elastic_patch_wrenches_planar(&[&right, &left], mu, Vector2::zeros(), scale, out);
    }
    let kind = PointContact::new(contact, 0.0)?;
    if contact == Contact::Point && matches!(cones, Cones::Patch | Cones::Centre) {
        let n = if cones == Cones::Centre { 1 } else { n_points };
        return symmetric_grasp_planar(object_radius, theta, arc_length, n, mu, scale, out);
    }
    let beta = arc_half_angle(object_radius, arc_length)?;
    let at = checked_frame(mu, Vector2::zeros(), scale)?;
    let offset = match cones {
        Cones::Top => beta,
        Cones::Bottom => -beta,
        _ => 0.0,
    };
    out.clear();
    for angle in [theta + offset, std::f64::consts::PI - theta - offset] {
        let radial = Vector2::new(angle.cos(), angle.sin());
        let (p, n) = (radial * object_radius, -radial);
        push_planar_point(&p, &n, kind, mu, &at, out);
    }
    Ok(())
}

/// The default torque scale `L` of a set of contacts: the largest `|p − c|` over the `dim`-D
/// points (row-major in `points`) about `centre` (the radius R for contacts on a disk,
/// sphere or cylinder centred at c), computed without squaring (no overflow below
/// `f64::MAX`).
///
/// # Errors
/// Non-finite points or centre; every contact at the reference point (no characteristic
/// length); a distance that overflows.
pub fn default_torque_scale(points: &[f64], dim: usize, centre: &[f64]) -> Result<f64> {
    if !(points.iter().all(|x| x.is_finite()) && centre.iter().all(|x| x.is_finite())) {
        return Err(Error::argument(
            "points",
            "points and centre must be finite (got NaN or inf)",
        ));
    }
    let mut reach = 0.0_f64;
    for p in points.chunks_exact(dim.max(1)) {
        let d: Vec<f64> = p.iter().zip(centre).map(|(a, c)| a - c).collect();
        let big = d.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        if big > 0.0 {
            let r = big * d.iter().map(|x| (x / big) * (x / big)).sum::<f64>().sqrt();
            reach = reach.max(r);
        }
    }
    if !reach.is_finite() {
        return Err(Error::argument(
            "points",
            "points are too far from the centre: |p − c| overflows the floating-point range; \
             rescale the lengths or pass torque_scale",
        ));
    }
    if reach <= 0.0 {
        return Err(Error::argument(
            "torque_scale",
            "torque_scale: every contact is at the reference point, so there is no \
             characteristic length; pass torque_scale > 0",
        ));
    }
    Ok(reach)
}

/// The two planar cone edges `[n + μt, n − μt]` of [`planar_cone_edges`], after checking
/// `μ ≥ 0` and that `normal` is a finite unit vector (to 1e-6).
pub fn planar_cone_edges_checked(normal: Vector2<f64>, mu: f64) -> Result<[Vector2<f64>; 2]> {
    check_non_negative("mu", mu)?;
    check_contact(&Vector2::zeros(), &normal)?;
    Ok(planar_cone_edges(normal, mu))
}

/// Checks that computed wrenches (flat) are finite: finite inputs can still overflow, e.g. a
/// torque `|p − c|·μ/L` for μ near `f64::MAX`.
///
/// # Errors
/// An [`Error::InvalidInput`] naming `mu`, which says how to avoid it.
pub fn check_finite_wrenches(flat: &[f64], mu: f64) -> Result<()> {
    if flat.iter().all(|x| x.is_finite()) {
        return Ok(());
    }
    Err(Error::invalid(
        "mu",
        format!(
            "the wrenches overflow the floating-point range (mu = {}, or points far from the \
             centre for the torque scale): use a smaller mu or rescale the lengths",
            crate::error::fmt_num(mu)
        ),
    )
    .because(crate::reason::Reason::Overflow))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patch::{PressureProfile, disk_patch_from_arc};

    #[test]
    fn symmetric_grasp_equals_two_patches() {
        let (r, theta, s, n, mu) = (3.0, 0.35, 1.3, 7, 0.6);
        let mut fast = Vec::new();
        symmetric_grasp_planar(r, theta, s, n, mu, r, &mut fast).unwrap();
        let right = disk_patch_from_arc(r, theta, s, n, PressureProfile::Uniform).unwrap();
        let left = disk_patch_from_arc(
            r,
            std::f64::consts::PI - theta,
            s,
            n,
            PressureProfile::Uniform,
        )
        .unwrap();
        let mut slow = Vec::new();
        set_of_cones_wrenches_planar(&[&right, &left], mu, Vector2::zeros(), r, &mut slow).unwrap();
        assert_eq!(fast, slow, "bit-for-bit");
    }

    #[test]
    fn disk_torques_are_plus_minus_mu() {
        // On a disk about its centre, n ± μt has torque ∓μR: τ/L = ∓μ when L = R.
        let mut w = Vec::new();
        symmetric_grasp_planar(2.0, 0.1, 0.5, 3, 0.4, 2.0, &mut w).unwrap();
        for pair in w.chunks(2) {
            assert!((pair[0].z + 0.4).abs() < 1e-14 && (pair[1].z - 0.4).abs() < 1e-14);
        }
    }

    #[test]
    fn soft_finger_counts_and_torsion() {
        let (p, n, c) = (Vector3::new(1.0, 0.0, 0.0), -Vector3::x(), Vector3::zeros());
        let mut w = Vec::new();
        let soft = PointContact::soft_finger(0.2).unwrap();
        contact_wrenches_spatial(&p, &n, soft, 0.5, 6, &c, 1.0, &mut w).unwrap();
        assert_eq!(w.len(), 12);
        // Torque about the normal through p is ±γ (the lever arm is along n).
        for (k, x) in w.iter().enumerate() {
            let tn = Vector3::new(x[3], x[4], x[5]).dot(&n);
            assert!((tn - if k % 2 == 0 { 0.2 } else { -0.2 }).abs() < 1e-14);
        }
        w.clear();
        let dec = PointContact::new(Contact::SoftFingerDecoupled, 0.2).unwrap();
        contact_wrenches_spatial(&p, &n, dec, 0.5, 6, &c, 1.0, &mut w).unwrap();
        assert_eq!(w.len(), 8);
        assert_eq!(w[7].fixed_rows::<3>(0).norm(), 0.0);
        w.clear();
        contact_wrenches_spatial(&p, &n, PointContact::FRICTIONLESS, 0.5, 6, &c, 1.0, &mut w)
            .unwrap();
        assert_eq!(w, vec![Vector6::new(-1.0, 0.0, 0.0, 0.0, 0.0, 0.0)]);
    }

    #[test]
    fn rejects_bad_input() {
        let mut w = Vec::new();
        assert!(symmetric_grasp_planar(3.0, 0.1, 1.0, 0, 0.5, 3.0, &mut w).is_err());
        assert!(symmetric_grasp_planar(3.0, 0.1, 1.0, 3, -0.5, 3.0, &mut w).is_err());
        assert!(symmetric_grasp_planar(3.0, 0.1, 1.0, 3, 0.5, 0.0, &mut w).is_err());
        assert!(symmetric_grasp_planar(3.0, f64::NAN, 1.0, 3, 0.5, 3.0, &mut w).is_err());
        assert!(symmetric_grasp_planar(3.0, 0.1, 19.0, 3, 0.5, 3.0, &mut w).is_err());
        let (p, n) = (Vector2::new(1.0, 0.0), Vector2::new(-2.0, 0.0));
        let pwf = PointContact::POINT;
        let c = Vector2::zeros();
        assert!(contact_wrenches_planar(&p, &n, pwf, 0.5, &c, 1.0, &mut w).is_err());
        let soft = PointContact {
            model: Contact::SoftFinger,
            torsion: -1.0,
        };
        let (p3, n3) = (Vector3::x(), -Vector3::x());
        let c3 = Vector3::zeros();
        assert!(
            contact_wrenches_spatial(&p3, &n3, soft, 0.5, 4, &c3, 1.0, &mut Vec::new()).is_err()
        );
    }
}
