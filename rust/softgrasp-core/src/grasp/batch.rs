//! Many grasps of one object at once: force closure, ε and the least friction coefficient
//! for force closure, per grasp, in parallel and deterministically.
//!
//! A batch is `B` grasps of `F` fingertips each (poses row-major, grasp by grasp). Every
//! grasp is a pure function of its own poses, so the labels are the same bits whatever the
//! thread count or chunking. A grasp that cannot be evaluated (a fingertip that misses the
//! object or starts inside it, a pose that is not rigid, a degenerate patch) is marked not
//! valid and never fails the batch.

use std::ops::Range;

use super::{
    Grasp, GraspContacts, contact_set_wrenches, contacts_checked, grasp_contacts,
    torsion_coefficient,
};
use crate::error::{Error, Result, check_finite, check_positive, fmt_num};
use crate::fingertip::Fingertip;
use crate::force_closure_spatial;
use crate::model::Contact;
use crate::object::Object;
use crate::patch::{PatchLayout, object_patch};
use crate::placement::{TipPose, first_touch};
use crate::reason::Reason;
use crate::sweep::chunk::{fill_par, flat_chunks, run_flat, thread_pool};
use crate::wrench::PointContact;
use nalgebra::Vector6;

/// Most grasps a batch may hold (the caller cuts bigger jobs into batches).
pub const MAX_BATCH: usize = 1 << 26;

/// Grasps per thread in one chunk of [`evaluate_batch`] (progress and cancellation are
/// served between chunks: a few milliseconds of work per thread).
pub const GRASPS_PER_THREAD: usize = 128;

/// Grasps per thread in one chunk of [`min_friction_into`] (a least-μ search costs ~15
/// force-closure tests: smaller chunks keep Ctrl-C prompt).
pub const SEARCHES_PER_THREAD: usize = 64;

/// What to compute for every grasp of a batch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BatchSpec {
    /// The contact model.
    pub model: Contact,
    /// Friction coefficient μ ≥ 0 (for [`evaluate`]).
    pub mu: f64,
    /// Cone edges per contact point (≥ 3).
    pub edges: usize,
    /// Indentation of every fingertip.
    pub depth: f64,
    /// Patch sample layout.
    pub layout: PatchLayout,
    /// Also compute ε (Ferrari–Canny) for grasps in force closure.
    pub epsilon: bool,
}

impl BatchSpec {
    /// The grasp of `object` by `tip` at `poses` under this spec's depth and layout.
    fn grasp<'a>(&self, object: &'a Object, tip: &'a Fingertip, poses: &'a [TipPose]) -> Grasp<'a> {
        Grasp {
            object,
            tip,
            poses,
            depth: self.depth,
            layout: self.layout,
        }
    }
}

/// The poses of grasp `i` of a batch of `fingers`-finger grasps (`poses`: grasp by grasp).
fn grasp_poses(poses: &[TipPose], fingers: usize, i: usize) -> &[TipPose] {
    &poses[i * fingers..(i + 1) * fingers]
}

/// The label of one grasp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraspLabel {
    /// The grasp could be evaluated.
    pub valid: bool,
    /// In force closure (false when not valid).
    pub force_closure: bool,
    /// ε when in force closure, 0 when not, NaN when not valid or not asked for.
    pub epsilon: f64,
    /// Why the grasp is not valid (`None` exactly when `valid`).
    pub reason: Option<Reason>,
}

impl GraspLabel {
    /// The label of a grasp that could not be evaluated, for `reason`.
    pub const fn invalid(reason: Reason) -> Self {
        Self {
            valid: false,
            force_closure: false,
            epsilon: f64::NAN,
            reason: Some(reason),
        }
    }
}

/// Checks a batch's shape and the arguments shared by its grasps.
///
/// # Errors
/// `fingers` = 0, `n_poses` not a multiple of `fingers`, an empty or oversized batch, bad μ,
/// edge count or depth.
pub fn check_batch(
    n_poses: usize,
    fingers: usize,
    spec: &BatchSpec,
    tip: &Fingertip,
) -> Result<usize> {
    if fingers == 0 {
        return Err(Error::invalid(
            "poses",
            "need at least one fingertip per grasp (F >= 1)",
        ));
    }
    if !n_poses.is_multiple_of(fingers) {
        return Err(Error::invalid(
            "poses",
            format!("{n_poses} poses are not a whole number of {fingers}-finger grasps"),
        ));
    }
    let b = n_poses / fingers;
    if b == 0 {
        return Err(Error::invalid("poses", "the batch is empty (B = 0 grasps)"));
    }
    if b > MAX_BATCH {
        return Err(Error::TooLarge(format!(
            "{b} grasps in one batch (at most {MAX_BATCH}); evaluate it in parts"
        )));
    }
    crate::cone::check_cone_edge_count(spec.edges)?;
    // Each grasp's wrench set, sized before any is allocated.
    super::check_grasp_model(spec.model)?;
    let (points, per_point) = match spec.model {
        Contact::SetOfCones => (spec.layout.len(), spec.edges),
        Contact::ElasticPatch => (1, spec.edges + 2),
        // The single-point models (the grasp API's are the point and the soft finger).
        single => (
            1,
            PointContact::new(single, 0.0)?.max_spatial_wrenches(spec.edges),
        ),
    };
    crate::cone::check_wrench_count(fingers.saturating_mul(points), per_point)?;
    crate::patch::surface::check_depth(tip, spec.depth)?;
    Ok(b)
}

/// Checks the friction coefficient of a labelled batch: `μ > 0` (a dataset's friction;
/// frictionless grasps are the `model = "point"`, μ → 0 limit of [`min_friction`]), at most
/// [`MAX_FRICTION`].
pub fn check_batch_mu(mu: f64) -> Result<()> {
    check_positive("mu", mu)?;
    match above_max_friction(mu) {
        Some(m) => Err(Error::argument("mu", format!("mu must be {m}"))),
        None => Ok(()),
    }
}

/// `"<= MAX (MAX_FRICTION), got x"` when a friction coefficient `x` exceeds [`MAX_FRICTION`].
fn above_max_friction(x: f64) -> Option<String> {
    (x > MAX_FRICTION).then(|| {
        format!(
            "<= {} (MAX_FRICTION), got {}",
            fmt_num(MAX_FRICTION),
            fmt_num(x)
        )
    })
}

/// The poses of a batch from row-major 4 × 4 matrices (`16·B·F` numbers, grasp by grasp,
/// fingertip by fingertip), each checked and converted once ([`TipPose::from_matrix`]).
///
/// # Errors
/// A length that is not a whole number of matrices, memory for the poses that cannot be
/// had, or a bad pose (the message names its grasp and fingertip).
pub fn poses_from_matrices(flat: &[f64], fingers: usize) -> Result<Vec<TipPose>> {
    if !flat.len().is_multiple_of(16) {
        return Err(Error::invalid(
            "poses",
            format!(
                "{} numbers are not a whole number of 4 x 4 matrices",
                flat.len()
            ),
        ));
    }
    let n = flat.len() / 16;
    let mut out = Vec::new();
    out.try_reserve_exact(n)
        .map_err(|_| Error::TooLarge(format!("{n} fingertip poses do not fit in memory")))?;
    for (k, m) in flat.chunks_exact(16).enumerate() {
        let m: &[f64; 16] = m.try_into().expect("chunks of 16");
        let f = fingers.max(1);
        out.push(TipPose::from_matrix(m).map_err(|e| {
            Error::invalid(
                "poses",
                format!("grasp {}, fingertip {}: {e}", k / f, k % f),
            )
        })?);
    }
    Ok(out)
}

/// The label of one grasp (`poses` its `F` fingertip poses) under `spec`; the batch's
/// arguments are assumed checked ([`check_batch`]).
pub fn label(object: &Object, tip: &Fingertip, poses: &[TipPose], spec: &BatchSpec) -> GraspLabel {
    let g = spec.grasp(object, tip, poses);
    let wrenches = contacts_checked(&g, spec.model, spec.mu).and_then(|contacts| {
        contact_set_wrenches(object, &contacts, spec.mu, spec.edges, None).map(|(w, _)| w)
    });
    let w = match wrenches {
        Ok(w) => w,
        Err(e) => return GraspLabel::invalid(e.reason()),
    };
    let (fc, epsilon) = if spec.epsilon {
        let (fc, eps) = crate::closure::closure_and_epsilon_spatial(&w);
        (fc, if fc { eps } else { 0.0 })
    } else {
        (force_closure_spatial(&w), f64::NAN)
    };
    GraspLabel {
        valid: true,
        force_closure: fc,
        epsilon,
        reason: None,
    }
}

/// Labels grasps `range` of a batch (`poses` holds all `B·F` poses, grasp by grasp) into
/// `out` (one entry per grasp of `range`), on `pool`, in one parallel pass (no progress,
/// no cancellation: see [`evaluate_batch`]).
#[allow(clippy::too_many_arguments)]
pub fn evaluate(
    object: &Object,
    tip: &Fingertip,
    poses: &[TipPose],
    fingers: usize,
    range: Range<usize>,
    spec: &BatchSpec,
    pool: &rayon::ThreadPool,
    out: &mut [GraspLabel],
) {
    debug_assert_eq!(out.len(), range.len());
    let start = range.start;
    fill_par(out, pool, |k| {
        let i = start + k;
        label(object, tip, grasp_poses(poses, fingers, i), spec)
    });
}

/// Labels a whole batch: `poses` holds `B·F` poses ([`poses_from_matrices`]), grasp by
/// grasp. Runs on `n_threads` threads in chunks of [`GRASPS_PER_THREAD`] grasps per thread;
/// after each chunk `sink(grasps, labels)` receives the finished grasps' range and labels
/// and may return an error (e.g. [`Error::Cancelled`]) to stop. Every label is a pure
/// function of its grasp, so the labels do not depend on the thread count.
///
/// # Errors
/// Bad batch arguments ([`check_batch`], [`check_batch_mu`]), a thread pool that cannot
/// start, or the error of `sink`.
pub fn evaluate_batch(
    object: &Object,
    tip: &Fingertip,
    poses: &[TipPose],
    fingers: usize,
    spec: &BatchSpec,
    n_threads: usize,
    mut sink: impl FnMut(Range<usize>, &[GraspLabel]) -> Result<()>,
) -> Result<()> {
    check_batch_mu(spec.mu)?;
    let b = check_batch(poses.len(), fingers, spec, tip)?;
    let pool = thread_pool(n_threads)?;
    let chunk = GRASPS_PER_THREAD * n_threads;
    let mut labels = vec![GraspLabel::invalid(Reason::Other); chunk.min(b)];
    for r in flat_chunks(b, chunk) {
        let out = &mut labels[..r.len()];
        evaluate(object, tip, poses, fingers, r.clone(), spec, &pool, out);
        sink(r, out)?;
    }
    Ok(())
}

/// Smallest tolerance of the least-μ search relative to `mu_max`: `tol ≥ mu_max ×` this.
/// Near `mu_max` consecutive floats are `mu_max × 2⁻⁵²` (2.2e-16) apart, so a finer
/// bracket cannot be resolved; this leaves a few ulps of margin.
pub const MIN_FRICTION_REL_TOL: f64 = 1e-15;

/// Largest `mu_max` of the least-μ search (the bound of the sweeps' friction axis).
pub const MAX_FRICTION: f64 = crate::sweep::MU_MAX;

/// Most bisection steps of [`min_friction`]: `log2(1 / MIN_FRICTION_REL_TOL) < 50` are
/// enough for any accepted `tol`; the cap only guards against a bracket that stops shrinking.
pub const MAX_BISECTIONS: usize = 64;

/// Checks `mu_max × MIN_FRICTION_REL_TOL ≤ tol ≤ mu_max`, `0 < mu_max ≤ MAX_FRICTION` (all
/// finite).
pub fn check_friction_search(mu_max: f64, tol: f64) -> Result<()> {
    check_positive("mu_max", mu_max)?;
    check_positive("tol", tol)?;
    check_finite("mu_max", mu_max)?;
    if let Some(m) = above_max_friction(mu_max) {
        return Err(Error::invalid("mu_max", format!("must be {m}")));
    }
    if tol > mu_max {
        return Err(Error::invalid(
            "tol",
            format!(
                "must be <= mu_max ({}), got {}",
                fmt_num(mu_max),
                fmt_num(tol)
            ),
        ));
    }
    let least = mu_max * MIN_FRICTION_REL_TOL;
    if tol < least {
        return Err(Error::invalid(
            "tol",
            format!(
                "must be >= mu_max × {} = {} (finer than float64 resolves near mu_max), got {}",
                fmt_num(MIN_FRICTION_REL_TOL),
                fmt_num(least),
                fmt_num(tol)
            ),
        ));
    }
    Ok(())
}

/// The contacts of a grasp with the torsion lever of each soft-finger contact (γ = μ·lever).
struct Levered {
    contacts: GraspContacts,
    lever: Vec<f64>,
    /// The wrenches as `base + μ·slope` (built on first use; `None` inside if they cannot be).
    linear: Option<Option<LinearWrenches>>,
}

/// A grasp's wrenches as an affine function of μ, `w_k(μ) = base_k + μ slope_k`: every cone
/// edge is `n + μ d_k` and a soft finger's torsion `±μ·lever·n`, and a wrench is linear in
/// its force, so each bisection step costs one pass of multiply-adds instead of rebuilding
/// the cones.
struct LinearWrenches {
    base: Vec<Vector6<f64>>,
    slope: Vec<Vector6<f64>>,
    at: Vec<Vector6<f64>>,
}

fn levered(g: &Grasp<'_>, model: Contact) -> Result<Levered> {
    if model != Contact::SoftFinger {
        let contacts = grasp_contacts(g, model, 0.0)?;
        let lever = vec![0.0; contacts.points.len()];
        return Ok(Levered::new(contacts, lever));
    }
    let mut contacts = GraspContacts {
        points: Vec::new(),
        normals: Vec::new(),
        torsion: Vec::new(),
        tangent: Vec::new(),
        weights: Vec::new(),
    };
    let mut lever = Vec::new();
    for pose in g.poses {
        let p = object_patch(g.object, g.tip, pose, g.depth, g.layout)?;
        lever.push(torsion_coefficient(&p, 1.0)?);
        contacts.points.push(vec![p.touch.point]);
        contacts.normals.push(vec![p.touch.normal]);
        contacts.torsion.push(0.0);
        contacts.tangent.push(pose.rotation.column(0).into_owned());
        contacts.weights.push(Vec::new());
    }
    Ok(Levered::new(contacts, lever))
}

impl Levered {
    fn new(contacts: GraspContacts, lever: Vec<f64>) -> Self {
        Self {
            contacts,
            lever,
            linear: None,
        }
    }

    /// The wrenches at friction `mu` (soft-finger torsion `mu·lever`).
    fn wrenches(&mut self, object: &Object, mu: f64, edges: usize) -> Result<Vec<Vector6<f64>>> {
        for (t, l) in self.contacts.torsion.iter_mut().zip(&self.lever) {
            *t = mu * l;
        }
        Ok(contact_set_wrenches(object, &self.contacts, mu, edges, None)?.0)
    }

    /// `base` and `slope` from the wrenches at μ = 1 and μ = 2 (the same rows, torsion rows
    /// included wherever a lever is > 0).
    fn linear(&mut self, object: &Object, edges: usize) -> Option<LinearWrenches> {
        let one = self.wrenches(object, 1.0, edges).ok()?;
        let two = self.wrenches(object, 2.0, edges).ok()?;
        let slope: Vec<_> = two.iter().zip(&one).map(|(b, a)| b - a).collect();
        let base = one.iter().zip(&slope).map(|(a, d)| a - d).collect();
        let at = Vec::with_capacity(one.len());
        Some(LinearWrenches { base, slope, at })
    }

    fn closes(&mut self, object: &Object, mu: f64, edges: usize) -> bool {
        if self.linear.is_none() {
            self.linear = Some(self.linear(object, edges));
        }
        let Some(Some(l)) = self.linear.as_mut() else {
            return false;
        };
        l.at.clear();
        l.at.extend(l.base.iter().zip(&l.slope).map(|(a, d)| a + d * mu));
        force_closure_spatial(&l.at)
    }
}

/// The least friction coefficient for force closure of one grasp, to within `tol`, by
/// bisection on the monotone answer (the cones, and a soft finger's torsion γ = μ·lever,
/// only grow with μ): the returned `μ` is in force closure and `μ − tol` is not (0 if the
/// grasp closes without friction). `∞` when not in closure at `mu_max`; NaN when the grasp
/// is not valid. The patches are computed once.
pub fn min_friction(
    object: &Object,
    tip: &Fingertip,
    poses: &[TipPose],
    spec: &BatchSpec,
    mu_max: f64,
    tol: f64,
) -> f64 {
    let g = spec.grasp(object, tip, poses);
    let Ok(mut c) = levered(&g, spec.model) else {
        return f64::NAN;
    };
    if first_touch(object, tip, &poses[0]).is_err() {
        return f64::NAN;
    }
    if !c.closes(object, mu_max, spec.edges) {
        return f64::INFINITY;
    }
    let (mut lo, mut hi) = (0.0, mu_max);
    if c.closes(object, 0.0, spec.edges) {
        return 0.0;
    }
    // Bounded: the bracket halves each step, so `log2(mu_max / tol) < 50` steps reach `tol`
    // (see `check_friction_search`); the cap and the midpoint test stop it regardless.
    for _ in 0..MAX_BISECTIONS {
        if hi - lo <= tol {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if !(mid > lo && mid < hi) {
            break; // the bracket is two adjacent floats
        }
        if c.closes(object, mid, spec.edges) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// [`min_friction`] of a whole batch into `out` (`B` entries), on `n_threads` threads in
/// chunks of [`SEARCHES_PER_THREAD`] grasps per thread; after each chunk
/// `between(done, total)` may return an error to stop (the finished chunks stay in `out`).
///
/// # Errors
/// Bad batch or search arguments, `out` not of length `B`, a pool that cannot start, or
/// the error of `between`.
#[allow(clippy::too_many_arguments)]
pub fn min_friction_into(
    object: &Object,
    tip: &Fingertip,
    poses: &[TipPose],
    fingers: usize,
    spec: &BatchSpec,
    mu_max: f64,
    tol: f64,
    n_threads: usize,
    out: &mut [f64],
    between: impl FnMut(usize, usize) -> Result<()>,
) -> Result<()> {
    check_friction_search(mu_max, tol)?;
    let b = check_batch(poses.len(), fingers, spec, tip)?;
    if out.len() != b {
        return Err(Error::invalid("out", format!("must have shape ({b},)")));
    }
    let pool = thread_pool(n_threads)?;
    run_flat(
        out,
        SEARCHES_PER_THREAD * n_threads,
        &pool,
        |i| {
            min_friction(
                object,
                tip,
                grasp_poses(poses, fingers, i),
                spec,
                mu_max,
                tol,
            )
        },
        between,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patch::PressureProfile;
    use nalgebra::{Matrix3, Vector3};

    fn side(x: f64, y: f64) -> TipPose {
        let z = Vector3::new(-x.signum(), 0.0, 0.0);
        let yy = Vector3::y();
        TipPose {
            rotation: Matrix3::from_columns(&[yy.cross(&z), yy, z]),
            translation: Vector3::new(x, y, 0.0),
        }
    }

    /// The tests' object and fingertip: a sphere of radius 3, a Hertz ball of radius 1.
    fn sphere_and_ball() -> (Object, Fingertip) {
        let obj = Object::sphere(3.0).unwrap();
        (obj, Fingertip::ball(1.0, PressureProfile::Hertz).unwrap())
    }

    /// A spec of indentation 0.2, μ = 0 and no ε, with `edges` cone edges and patches of
    /// `rings` rings of `sectors` points.
    fn spec(model: Contact, edges: usize, (rings, sectors): (usize, usize)) -> BatchSpec {
        let layout = PatchLayout::new(rings, sectors).unwrap();
        BatchSpec {
            model,
            mu: 0.0,
            edges,
            depth: 0.2,
            layout,
            epsilon: false,
        }
    }

    #[test]
    fn batch_labels_are_the_single_grasp_labels_for_any_thread_count() {
        let (obj, tip) = sphere_and_ball();
        let poses: Vec<TipPose> = (0..40)
            .flat_map(|i| {
                let y = -4.5 + 0.25 * i as f64; // some miss (|y| > 4)
                [side(10.0, y), side(-10.0, -y)]
            })
            .collect();
        let spec = BatchSpec {
            mu: 0.3,
            epsilon: true,
            ..spec(Contact::SetOfCones, 6, (2, 6))
        };
        assert_eq!(check_batch(poses.len(), 2, &spec, &tip).unwrap(), 40);
        let mut outs = Vec::new();
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut out = vec![GraspLabel::invalid(Reason::Other); 40];
            evaluate(&obj, &tip, &poses, 2, 0..40, &spec, &pool, &mut out);
            outs.push(out);
        }
        let single: Vec<_> = (0..40)
            .map(|i| label(&obj, &tip, &poses[2 * i..2 * i + 2], &spec))
            .collect();
        for out in &outs {
            for (a, b) in out.iter().zip(&single) {
                assert_eq!(a.valid, b.valid);
                assert_eq!(a.force_closure, b.force_closure);
                assert_eq!(a.epsilon.to_bits(), b.epsilon.to_bits());
                assert_eq!(a.reason, b.reason);
            }
        }
        // The fingers aimed beside the sphere miss it (those that graze it may meet another
        // failure): each invalid grasp has a reason.
        assert!(single.iter().all(|l| l.reason.is_none() == l.valid));
        assert!(single.iter().any(|l| l.reason == Some(Reason::Miss)));
        assert!(single.iter().any(|l| !l.valid) && single.iter().any(|l| l.force_closure));
    }

    #[test]
    fn min_friction_brackets_the_closure_threshold() {
        let (obj, tip) = sphere_and_ball();
        // Offset fingers: the grasp line is oblique, so it needs friction.
        let poses = [side(10.0, 0.8), side(-10.0, -0.8)];
        for model in [Contact::SoftFinger, Contact::SetOfCones] {
            let spec = spec(model, 8, (2, 8));
            let tol = 1e-4;
            let m = min_friction(&obj, &tip, &poses, &spec, 2.0, tol);
            assert!(m > 0.0 && m < 2.0, "{model:?} {m}");
            let at = |mu: f64| label(&obj, &tip, &poses, &BatchSpec { mu, ..spec }).force_closure;
            assert!(at(m) && !at(m - tol), "{model:?} {m}");
        }
        let spec = spec(Contact::Point, 8, (2, 8));
        // Two point contacts never close a 3-D grasp.
        assert_eq!(
            min_friction(&obj, &tip, &poses, &spec, 2.0, 1e-4),
            f64::INFINITY
        );
        assert!(
            min_friction(
                &obj,
                &tip,
                &[side(10.0, 9.0), side(-10.0, 0.0)],
                &spec,
                2.0,
                1e-4
            )
            .is_nan()
        );
        assert!(
            check_friction_search(0.1, 1.0).is_err() && check_friction_search(1.0, 0.0).is_err()
        );
    }

    #[test]
    fn friction_search_tolerances_are_bounded() {
        // tol = 1e-30 used to bisect forever (the midpoint stops moving).
        let e = check_friction_search(2.0, 1e-30).unwrap_err().to_string();
        assert!(e.contains("tol") && e.contains("must be >= mu_max"), "{e}");
        assert!(check_friction_search(2.0, 2e-15).is_ok());
        assert!(check_friction_search(2.0, 1.9e-15).is_err());
        for bad in [f64::NAN, f64::INFINITY, 1e308, -0.0, 5e-324] {
            assert!(check_friction_search(bad, 1e-4).is_err(), "{bad}");
            assert!(check_friction_search(2.0, bad).is_err(), "{bad}");
        }
        // The least tolerance ends in a bracket of adjacent floats, in at most 64 steps.
        let (obj, tip) = sphere_and_ball();
        let poses = [side(10.0, 0.8), side(-10.0, -0.8)];
        let spec = spec(Contact::SetOfCones, 8, (1, 6));
        let m = min_friction(&obj, &tip, &poses, &spec, 2.0, 2.0 * MIN_FRICTION_REL_TOL);
        assert!(m > 0.0 && m < 2.0, "{m}");
        let at = |mu: f64| label(&obj, &tip, &poses, &BatchSpec { mu, ..spec }).force_closure;
        assert!(at(m) && !at(m - 4.0 * MIN_FRICTION_REL_TOL), "{m}");
    }
}
