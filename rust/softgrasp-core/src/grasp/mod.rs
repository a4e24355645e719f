//! Grasps of any object by any fingertips: `F` fingertip poses → patches → primitive wrenches
//! about the object's centre → force closure, ε, and the least squeeze under a load.
//!
//! Contact models per grasp ([`GRASP`]'s names of [`Contact`]):
//! - `"point"`: a point contact with friction at each fingertip's first-touch point (the model
//!   of Dex-Net and graspnetAPI; Table 1's hard finger);
//! - `"soft_finger"`: the same point plus torsion about its normal, `|τ_n| ≤ γ f_n` (Table 1,
//!   eq. 6), with γ taken from the fingertip's patch ([`torsion_coefficient`]);
//! - `"set_of_cones"`: a Coulomb cone at every patch sample (section 4 of the thesis).
//!
//! Wrenches are rows `(f, (p − c) × f / L)` with `c` the object's centre and `L` the torque
//! scale (default: the object's characteristic length, [`Object::length`]). Each linearised
//! cone's first edge points along its fingertip's x axis, so the answers do not depend on
//! the frame the grasp is described in. Every edge has a
//! unit normal component, so a non-negative combination's coefficients sum to the total
//! normal force.

pub mod batch;

pub use crate::reason::{self, Reason};

use nalgebra::{Vector3, Vector6};

use crate::cone::tangent_directions;
use crate::error::{Error, Result, check_finite, check_non_negative, check_positive};
use crate::fingertip::Fingertip;
use crate::lp::{LinearProgram, LpOutcome};
use crate::model::{Contact, GRASP};
use crate::object::Object;
use crate::patch::surface::check_depth;
use crate::patch::{ObjectPatch, PatchLayout, object_patch};
use crate::placement::{TipPose, first_touch};
use crate::wrench::{PointContact, TorqueFrame, contact_wrenches_spatial_along};

/// One grasp: an object, a fingertip shape shared by all fingers, their poses and depth.
#[derive(Debug, Clone, Copy)]
pub struct Grasp<'a> {
    /// The object.
    pub object: &'a Object,
    /// The fingertip (every finger's).
    pub tip: &'a Fingertip,
    /// The fingertips' starting poses (`F` ≥ 1).
    pub poses: &'a [TipPose],
    /// Each fingertip's indentation past its first touch.
    pub depth: f64,
    /// The patches' sample layout.
    pub layout: PatchLayout,
}

/// The contacts of a grasp under a model: per fingertip, points, inward normals and the
/// torsion coefficient.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspContacts {
    /// Per fingertip: its contact points (1 for the point models).
    pub points: Vec<Vec<Vector3<f64>>>,
    /// Per fingertip: unit normals into the object at `points`.
    pub normals: Vec<Vec<Vector3<f64>>>,
    /// Per fingertip: γ of the soft-finger model (0 otherwise).
    pub torsion: Vec<f64>,
    /// Per fingertip: its x axis, the direction of its cones' first edges.
    pub tangent: Vec<Vector3<f64>>,
    /// Per fingertip: the patch's fixed pressure weights (`"elastic_patch"`; empty otherwise,
    /// where every point carries its own cone).
    pub weights: Vec<Vec<f64>>,
}

/// The torsion coefficient γ of a patch at friction `mu` (a length): the largest torque about
/// the patch's normal per unit normal force that its set of cones resists with no net
/// tangential force (Table 1's soft finger, `τ_max = γN`; exact, see
/// [`crate::contact_model::max_torsion`]). On a flat circular patch of radius `a` it is
/// `(2/3)μa` under uniform pressure and `(3π/16)μa` under Hertz's.
pub fn torsion_coefficient(patch: &ObjectPatch, mu: f64) -> Result<f64> {
    Ok(crate::contact_model::max_torsion(&patch.patch, mu, 1.0)?.gamma)
}

/// Refuses a contact model the grasp API does not build (one outside [`GRASP`]).
pub(crate) fn check_grasp_model(model: Contact) -> Result<()> {
    match GRASP.name_of(model) {
        Some(_) => Ok(()),
        None => Err(not_a_grasp_model(model)),
    }
}

fn not_a_grasp_model(model: Contact) -> Error {
    Error::argument(
        "model",
        format!(
            "contact model '{}' is not a grasp model: expected one of {}",
            model.name(),
            GRASP.expected()
        ),
    )
}

/// The contacts of a grasp under `model` (see the module docs).
pub fn grasp_contacts(g: &Grasp<'_>, model: Contact, mu: f64) -> Result<GraspContacts> {
    check_poses(g.poses)?;
    check_non_negative("mu", mu)?;
    check_depth(g.tip, g.depth)?;
    contacts_checked(g, model, mu)
}

/// [`grasp_contacts`] of a grasp whose poses, μ and depth are already checked (a batch's).
pub(crate) fn contacts_checked(g: &Grasp<'_>, model: Contact, mu: f64) -> Result<GraspContacts> {
    let mut out = GraspContacts {
        points: Vec::with_capacity(g.poses.len()),
        normals: Vec::with_capacity(g.poses.len()),
        torsion: Vec::with_capacity(g.poses.len()),
        tangent: Vec::with_capacity(g.poses.len()),
        weights: Vec::with_capacity(g.poses.len()),
    };
    for pose in g.poses {
        out.tangent.push(pose.rotation.column(0).into_owned());
        // (points, normals, torsion γ, fixed pressure weights) of this fingertip's contact.
        let (points, normals, torsion, weights) = match model {
            Contact::Point => {
                let t = first_touch(g.object, g.tip, pose)?;
                (vec![t.point], vec![t.normal], 0.0, Vec::new())
            }
            Contact::SoftFinger => {
                let patch = object_patch(g.object, g.tip, pose, g.depth, g.layout)?;
                let gamma = torsion_coefficient(&patch, mu)?;
                (
                    vec![patch.touch.point],
                    vec![patch.touch.normal],
                    gamma,
                    Vec::new(),
                )
            }
            Contact::SetOfCones => {
                let p = object_patch(g.object, g.tip, pose, g.depth, g.layout)?.patch;
                (p.points, p.normals, 0.0, Vec::new())
            }
            Contact::ElasticPatch => {
                let p = object_patch(g.object, g.tip, pose, g.depth, g.layout)?.patch;
                (p.points, p.normals, 0.0, p.weights)
            }
            Contact::Frictionless | Contact::SoftFingerDecoupled | Contact::Resultant => {
                return Err(not_a_grasp_model(model));
            }
        };
        out.points.push(points);
        out.normals.push(normals);
        out.torsion.push(torsion);
        out.weights.push(weights);
    }
    Ok(out)
}

/// Wrenches and, per fingertip, the range of its rows.
pub type FingerWrenches = (Vec<Vector6<f64>>, Vec<std::ops::Range<usize>>);

/// Primitive wrenches of `contacts` with `edges` cone edges per point, about the object's
/// centre with torque scale `torque_scale` (default [`Object::length`]). Returns the wrenches
/// and, per fingertip, the range of its rows.
pub fn contact_set_wrenches(
    object: &Object,
    contacts: &GraspContacts,
    mu: f64,
    edges: usize,
    torque_scale: Option<f64>,
) -> Result<FingerWrenches> {
    let l = match torque_scale {
        Some(l) => {
            check_positive("torque_scale", l)?;
            l
        }
        None => object.length(),
    };
    let c = object.centre();
    let at = TorqueFrame {
        centre: c,
        scale: l,
    };
    crate::cone::check_cone_edge_count(edges)?;
    let mut n_wrenches = 0usize;
    for ((pts, &g), w) in contacts
        .points
        .iter()
        .zip(&contacts.torsion)
        .zip(&contacts.weights)
    {
        let per_point = if g > 0.0 { 2 * edges } else { edges };
        n_wrenches = n_wrenches.saturating_add(if w.is_empty() {
            crate::cone::check_wrench_count(pts.len(), per_point)?
        } else {
            edges + 2
        });
    }
    crate::cone::check_wrench_count(n_wrenches, 1)?;
    let mut out = Vec::with_capacity(n_wrenches);
    let mut ranges = Vec::with_capacity(contacts.points.len());
    for ((((pts, ns), &g), t), w) in contacts
        .points
        .iter()
        .zip(&contacts.normals)
        .zip(&contacts.torsion)
        .zip(&contacts.tangent)
        .zip(&contacts.weights)
    {
        let start = out.len();
        if !w.is_empty() {
            elastic_generators((pts, ns, w), t, mu, edges, &at, &mut out)?;
            ranges.push(start..out.len());
            continue;
        }
        let kind = PointContact::soft_finger(g)?;
        for (p, n) in pts.iter().zip(ns) {
            contact_wrenches_spatial_along(p, n, t, kind, mu, edges, &c, l, &mut out)?;
        }
        ranges.push(start..out.len());
    }
    Ok((out, ranges))
}

/// The generators of an elastic patch's wrench cone (`model = "elastic_patch"`): the
/// pressure is fixed by the fingertip's elasticity (the patch's weights `w_j`, summing to 1),
/// so the contact's wrenches are one magnitude `λ ≥ 0` times the patch's *limit set*
/// `{Σ_j w_j (n_j + μ u_j), Σ_j w_j r_j × (n_j + μ u_j) : u_j ⊥ n_j, |u_j| ≤ 1}` (per-point
/// Coulomb discs of radius `μ w_j`; `r_j` about the frame's centre `c`, torques divided by its
/// scale `L`; the samples `(points, normals, weights)` of the patch). Its exact support
/// point in a wrench direction `(d_f, d_τ)` takes every `u_j` along the tangential part of
/// `d_f + d_τ × r_j`. The generators are the support points of `edges` pure tangential-force
/// directions (at angles `2πk/edges` from the fingertip's x axis `t`, in the plane normal to
/// the patch's mean normal) and of the two pure torsions about that normal: points of the limit
/// set, so their cone is inside the exact one, and inside the set of cones' (each term lies in
/// its point's cone). On a flat patch the tangential ones are the point cone at the pressure's
/// centroid.
pub fn elastic_generators(
    (points, normals, weights): (&[Vector3<f64>], &[Vector3<f64>], &[f64]),
    t: &Vector3<f64>,
    mu: f64,
    edges: usize,
    at: &TorqueFrame<Vector3<f64>>,
    out: &mut Vec<Vector6<f64>>,
) -> Result<()> {
    let mean: Vector3<f64> = normals.iter().zip(weights).map(|(n, w)| n * *w).sum();
    let nrm = mean.norm();
    if !(nrm > 0.0 && nrm.is_finite()) {
        return Err(Error::Geometry(
            "elastic patch: its normals cancel (no mean normal)".into(),
        ));
    }
    let n0 = mean / nrm;
    let x = t - n0 * t.dot(&n0);
    let x = if x.norm() > 1e-9 {
        x.normalize()
    } else {
        crate::cone::tangent_basis(&n0).0
    };
    let y = n0.cross(&x);
    let support = |dir: &dyn Fn(&Vector3<f64>) -> Vector3<f64>| -> Vector6<f64> {
        let mut f = Vector3::zeros();
        let mut tau = Vector3::zeros();
        for ((p, n), w) in points.iter().zip(normals).zip(weights) {
            let g = dir(p);
            let u = g - n * g.dot(n);
            let un = u.norm();
            let u = if un > 1e-12 * g.norm().max(f64::MIN_POSITIVE) {
                u / un
            } else {
                Vector3::zeros()
            };
            let fj = (n + u * mu) * *w;
            f += fj;
            tau += (p - at.centre).cross(&fj);
        }
        let tau = tau / at.scale;
        Vector6::new(f.x, f.y, f.z, tau.x, tau.y, tau.z)
    };
    for d in tangent_directions((x, y), edges) {
        out.push(support(&|_| d));
    }
    for sign in [1.0, -1.0] {
        // Torsion about n0: d_τ = ±n0, so u_j along n0 × r_j (r_j about the patch's centroid).
        let centroid: Vector3<f64> = points.iter().zip(weights).map(|(p, w)| p * *w).sum();
        out.push(support(&|p| n0.cross(&(p - centroid)) * sign));
    }
    if out
        .iter()
        .rev()
        .take(edges + 2)
        .any(|w| !w.iter().all(|v| v.is_finite()))
    {
        return Err(Error::Geometry("elastic patch: wrenches not finite".into()));
    }
    Ok(())
}

/// The primitive wrenches of a grasp under `model` (rows `(f, τ/L)`, fingertip by fingertip).
///
/// # Errors
/// Bad arguments, a fingertip that misses or starts inside the object, a degenerate patch.
pub fn grasp_wrenches(
    g: &Grasp<'_>,
    mu: f64,
    model: Contact,
    edges: usize,
    torque_scale: Option<f64>,
) -> Result<Vec<Vector6<f64>>> {
    let contacts = grasp_contacts(g, model, mu)?;
    Ok(contact_set_wrenches(g.object, &contacts, mu, edges, torque_scale)?.0)
}

/// The least-squeeze contact forces of a grasp under an external wrench.
#[derive(Debug, Clone, PartialEq)]
pub struct SqueezeForces {
    /// The least total normal force (newtons) that balances the load.
    pub total: f64,
    /// Each fingertip's share of it.
    pub per_finger: Vec<f64>,
    /// The coefficient of every primitive wrench (its normal force).
    pub coefficients: Vec<f64>,
}

/// The least total normal force with which the grasp's contacts balance `load` (a force and a
/// torque about the object's centre, newtons and newton·length): the linear program
/// `min Σλ_k` s.t. `Σ λ_k w_k = −load`, `λ ≥ 0`, over the primitive wrenches `w_k` (each
/// edge of unit normal force). `None` when no contact forces balance it.
pub fn squeeze_forces(
    g: &Grasp<'_>,
    mu: f64,
    model: Contact,
    edges: usize,
    load: &Vector6<f64>,
) -> Result<Option<SqueezeForces>> {
    load.iter().try_for_each(|&x| check_finite("load", x))?;
    let contacts = grasp_contacts(g, model, mu)?;
    let l = g.object.length();
    let (w, ranges) = contact_set_wrenches(g.object, &contacts, mu, edges, Some(l))?;
    let mut lp = LinearProgram::new(vec![1.0; w.len()]);
    for r in 0..6 {
        let rhs = if r < 3 { -load[r] } else { -load[r] / l };
        lp.add_eq(w.iter().map(|x| x[r]).collect(), rhs)?;
    }
    match lp.solve()? {
        LpOutcome::Optimal { x, objective } => Ok(Some(SqueezeForces {
            total: objective,
            per_finger: ranges.iter().map(|r| x[r.clone()].iter().sum()).collect(),
            coefficients: x,
        })),
        LpOutcome::Infeasible | LpOutcome::Unbounded => Ok(None),
    }
}

fn check_poses(poses: &[TipPose]) -> Result<()> {
    if poses.is_empty() {
        return Err(Error::invalid(
            "poses",
            "need at least one fingertip pose, got 0",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patch::PressureProfile;
    use crate::{epsilon_spatial, force_closure_spatial};

    /// A fingertip at `(x, 0, 0)` approaching the origin along −x sign(x).
    fn side(x: f64) -> TipPose {
        let s = x.signum();
        // z → −s·x̂, y → ŷ, x → z × y … keep right-handed: x = y × z.
        let z = Vector3::new(-s, 0.0, 0.0);
        let y = Vector3::y();
        let xx = y.cross(&z);
        TipPose {
            rotation: nalgebra::Matrix3::from_columns(&[xx, y, z]),
            translation: Vector3::new(x, 0.0, 0.0),
        }
    }

    #[test]
    fn an_antipodal_pinch_of_a_sphere_closes_with_friction_only() {
        let obj = Object::sphere(3.0).unwrap();
        let tip = Fingertip::ball(1.0, PressureProfile::Hertz).unwrap();
        let poses = [side(10.0), side(-10.0)];
        let g = Grasp {
            object: &obj,
            tip: &tip,
            poses: &poses,
            depth: 0.2,
            layout: PatchLayout::new(3, 8).unwrap(),
        };
        // A contact model outside the grasp API's is refused, not built.
        let e = grasp_wrenches(&g, 0.5, Contact::Resultant, 8, None).unwrap_err();
        assert!(e.to_string().contains("not a grasp model"), "{e}");
        // Two point contacts never resist torsion about the grasp axis; patches do.
        let point = grasp_wrenches(&g, 0.5, Contact::Point, 8, None).unwrap();
        assert_eq!(point.len(), 16);
        assert!(!force_closure_spatial(&point));
        for model in [Contact::SoftFinger, Contact::SetOfCones] {
            let w = grasp_wrenches(&g, 0.5, model, 8, None).unwrap();
            assert!(force_closure_spatial(&w), "{model:?}");
            assert!(epsilon_spatial(&w) > 0.0);
        }
        assert!(!force_closure_spatial(
            &grasp_wrenches(&g, 0.0, Contact::SetOfCones, 8, None).unwrap()
        ));
        // Holding a 1 N weight (−z) needs 1/μ N of squeeze in all.
        let load = Vector6::new(0.0, 0.0, -1.0, 0.0, 0.0, 0.0);
        let f = squeeze_forces(&g, 0.5, Contact::Point, 8, &load)
            .unwrap()
            .unwrap();
        assert!((f.total - 2.0).abs() < 1e-6, "{}", f.total);
        assert!((f.per_finger[0] - 1.0).abs() < 1e-6);
    }

    #[test]
    fn torsion_of_a_flat_uniform_patch_is_two_thirds_mu_a() {
        // A ball pressed into a huge sphere: a nearly flat disc of radius a = √(2rδ − δ²).
        let obj = Object::sphere(1e4).unwrap();
        let tip = Fingertip::ball(1.0, PressureProfile::Uniform).unwrap();
        let mut pose = side(1e4 + 5.0);
        pose.translation.x = 1e4 + 5.0;
        let p = object_patch(&obj, &tip, &pose, 0.1, PatchLayout::new(40, 64).unwrap()).unwrap();
        let a = (2.0f64 * 0.1 - 0.01).sqrt();
        let g = torsion_coefficient(&p, 1.0).unwrap();
        assert!(
            (g / (2.0 / 3.0 * a) - 1.0).abs() < 5e-3,
            "{g} vs {}",
            2.0 / 3.0 * a
        );
    }

    #[test]
    fn models_parse_and_print() {
        for &(name, m) in GRASP.entries {
            assert_eq!(GRASP.parse(name).unwrap(), m);
            assert_eq!(m.name(), name, "the grasp API spells models canonically");
        }
        assert_eq!(
            GRASP.parse("hard").unwrap_err().to_string(),
            "unknown grasp model 'hard': expected one of ('point', 'soft_finger', \
             'set_of_cones', 'elastic_patch')"
        );
    }
}
