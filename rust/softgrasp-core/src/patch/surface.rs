//! The contact patch of any fingertip pressed into any object: the part of the object's
//! surface inside the undeformed fingertip (section 4 of the thesis, on arbitrary shapes).
//!
//! Placement (see [`crate::placement`]): the fingertip moves from its pose along its approach
//! axis until it first touches the object, then `depth` further.
//!
//! Sampling: the patch is seen along the approach axis, in the fingertip's x–y plane, from
//! the projection of the first-touch point (its *centre*). Every sample is a ray cast along
//! the approach from the fingertip's back ([`Fingertip::back`]) onto the object's surface (on
//! a mesh: one window of parallel rays per patch, [`crate::object::window`]; watertight at
//! edges and vertices, [`crate::object::ray`]), kept if the hit lies inside the fingertip
//! (to [`INSIDE_TOL`] of its size). The layout is polar, like the thesis-geometry sphere
//! patch ([`super::sphere_patch_from_depth`]): the centre, then `rings` rings of `sectors`
//! points at azimuths `2πj/sectors` from the fingertip's x axis. Along each sector the
//! patch's edge is found by root finding, so the last ring lies on the patch's edge: the
//! patch's extremes are always samples, whatever the sample count. Ring `k` of sector `j` is
//! at radius `ρ_j·k/rings`, `ρ_j` the edge's radius.
//!
//! The centre is the first-touch point's sample; where the first touch is not well inside
//! the pressed fingertip (a pad touching with its rim, a ball grazing the surface), the
//! deepest sample between it and the fingertip's axis; for capsules and box pads, the
//! centroid of the edge points where that is far from it (a line or face contact first
//! touches anywhere). The patch must be star-shaped about its centre as seen along the
//! approach (true on convex objects, whose patch seen so is convex, and on smooth surfaces at
//! moderate depths); samples that miss the patch inside a sector are dropped with their
//! cells.
//!
//! Errors name what failed: a patch with no extent or no area (the fingertip touches along a
//! line or at a point, or slides past the object) is an error, never a zero-area answer.
//!
//! Normals are the object's surface normals at the samples, pointing into the object (on a
//! mesh: its smooth corner normals interpolated in the triangle hit, sharp edges kept; see
//! [`crate::object::mesh`]). Weights are consistent loads: along a sector of edge radius
//! `ρ`, sample `k` stands for the hat function `L_k` of the radial coordinate `t = r/ρ`, so
//! its area in the x–y plane is `ρ²Δφ ∫ L_k t dt` (on the surface: divided by `|n·a|`, `a` the
//! approach) and its load `∫ p L_k dA` with `p` the pressure: Hertz `√(1 − t²)` (zero on the
//! edge), Winkler the depth inside the undeformed fingertip (at the sample), uniform 1;
//! normalised to sum 1 ([`super::pressure`]). The patch's area is the sum of the sample areas.

use nalgebra::{Vector2, Vector3};

use super::pressure::{normalise, simpson};
use super::spatial::SpatialPatch;
use crate::error::{Error, Result, check_finite, fmt_num};
use crate::fingertip::{Fingertip, TipShape};
use crate::object::window::Window;
use crate::object::{Object, RayHit};
use crate::patch::{MAX_PATCH_SAMPLES, PressureProfile};
use crate::placement::{FirstTouch, TipPose, first_touch};

use std::f64::consts::PI;

/// Steps along a sector before the edge is bracketed.
const EDGE_STEPS: usize = 12;
/// Most root-finding steps on a sector's edge (it stops once within the tolerance of the
/// fingertip's boundary, typically after 4–8).
const EDGE_ITERATIONS: usize = 60;
/// Re-centre the layout when the edge points' centroid is this far (relative to the mean edge
/// radius) from the first-touch point.
const RECENTRE: f64 = 0.25;
/// Smallest `|n·a|` used in a cell's area (surfaces almost parallel to the approach).
const MIN_COS: f64 = 1e-3;
/// How far outside the fingertip (relative to its size) a sample may lie: the patch's edge
/// is found to this tolerance.
pub const INSIDE_TOL: f64 = 1e-12;
/// The patch's edge is found to this distance inside the fingertip's boundary (relative to
/// its size).
pub const EDGE_TOL: f64 = 1e-9;
/// Shallowest indentation, relative to the fingertip's thickness: below it, round-off in the
/// coordinates is comparable with the indentation and the patch is noise.
pub const MIN_DEPTH: f64 = 1e-9;
/// Sectors that measure the area of a patch sampled at its centre alone.
const AREA_SECTORS: usize = 8;
/// A centre this shallow (relative to the depth) is on the fingertip's rim: look deeper.
const SHALLOW: f64 = 0.1;
/// Samples between a shallow first touch and the fingertip's axis, at `1 − 2^−k` of the way
/// (`k = CENTRE_PROBES … 0`).
const CENTRE_PROBES: usize = 12;

/// The polar sample layout of a patch: its centre, then `rings` rings of `sectors` points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PatchLayout {
    /// Rings around the centre (0: the centre only); the last on the patch's edge.
    pub rings: usize,
    /// Points per ring (≥ 3 when `rings` ≥ 1).
    pub sectors: usize,
}

impl PatchLayout {
    /// A layout of `rings` rings of `sectors` points.
    ///
    /// # Errors
    /// `sectors < 3` with `rings ≥ 1`, or more than [`MAX_PATCH_SAMPLES`] samples.
    pub fn new(rings: usize, sectors: usize) -> Result<Self> {
        if rings > 0 && sectors < 3 {
            return Err(Error::invalid(
                "sectors",
                format!("must be >= 3 (points per ring), got {sectors}"),
            ));
        }
        let n = rings.saturating_mul(sectors).saturating_add(1);
        if n > MAX_PATCH_SAMPLES {
            return Err(Error::TooLarge(format!(
                "rings*sectors: a patch of {n} samples (at most {MAX_PATCH_SAMPLES})"
            )));
        }
        Ok(Self { rings, sectors })
    }

    /// The default bound on a patch's samples of the grasp API: the centre and 4 rings of 8
    /// ([`PatchLayout::from_max_points`]).
    pub const DEFAULT_MAX_POINTS: usize = 33;

    /// The layout with the most samples, at most `max_points` (≥ 1), whose cells are closest
    /// to square (`sectors ≈ π·rings`, 3 ≤ `sectors` ≤ 64). `max_points < 4`: the centre only.
    ///
    /// # Example
    /// ```
    /// use softgrasp_core::patch::PatchLayout;
    /// let l = PatchLayout::from_max_points(16).unwrap();
    /// assert_eq!((l.rings, l.sectors, l.len()), (3, 5, 16));
    /// ```
    pub fn from_max_points(max_points: usize) -> Result<Self> {
        if max_points == 0 {
            return Err(Error::invalid(
                "max_points",
                "must be >= 1 (1 gives the centre point only), got 0",
            ));
        }
        if max_points > MAX_PATCH_SAMPLES {
            return Err(Error::TooLarge(format!(
                "max_points: a patch of {max_points} samples (at most {MAX_PATCH_SAMPLES})"
            )));
        }
        let mut best = Self {
            rings: 0,
            sectors: 0,
        };
        let mut best_key = (0usize, f64::INFINITY);
        for sectors in 3..=64usize.min(max_points.saturating_sub(1)) {
            let rings = (max_points - 1) / sectors;
            if rings == 0 {
                continue;
            }
            let n = 1 + rings * sectors;
            let shape = (sectors as f64 / (PI * rings as f64)).ln().abs();
            if n > best_key.0 || (n == best_key.0 && shape < best_key.1) {
                best_key = (n, shape);
                best = Self { rings, sectors };
            }
        }
        Ok(best)
    }

    /// Number of samples, `1 + rings·sectors`.
    pub fn len(&self) -> usize {
        1 + self.rings * self.sectors
    }

    /// Never empty (the centre is always a sample).
    pub fn is_empty(&self) -> bool {
        false
    }
}

/// A fingertip's contact patch on an object, with its placement.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectPatch {
    /// Samples, inward normals, weights and area, in the object's frame.
    pub patch: SpatialPatch,
    /// The first-touch point and inward normal (the point-contact model).
    pub touch: FirstTouch,
    /// The fingertip's pose once pressed `depth` in.
    pub pressed: TipPose,
}

/// The patch of `tip`, placed at `pose` and pressed `depth` into `object` (module docs).
///
/// # Arguments
/// * `depth` – indentation past the first touch, `0 < depth <` the fingertip's thickness
///   along its approach ([`Fingertip::thickness`]).
/// * `layout` – the sample layout.
///
/// # Errors
/// Bad `depth`, a fingertip that misses or starts inside the object, or a degenerate patch.
pub fn object_patch(
    object: &Object,
    tip: &Fingertip,
    pose: &TipPose,
    depth: f64,
    layout: PatchLayout,
) -> Result<ObjectPatch> {
    check_depth(tip, depth)?;
    let touch = first_touch(object, tip, pose)?;
    let pressed = pose.advanced(touch.travel + depth);
    let sampler = Sampler::new(object, tip, &pressed, depth);
    let (mut centre_uv, mut centre) = centre_sample(&sampler, &touch, &pressed, depth)?;

    let (rings, sectors) = (layout.rings, layout.sectors);
    // A layout of the centre alone still measures the patch's area on its own sectors.
    let edge_sectors = if rings > 0 { sectors } else { AREA_SECTORS };
    let reach = tip.footprint_radius() + centre_uv.norm();
    let dphi = 2.0 * PI / edge_sectors as f64;
    // The sectors' unit directions in the fingertip's x–y plane.
    let dirs: Vec<Vector2<f64>> = (0..edge_sectors)
        .map(|j| {
            let (s, c) = (dphi * j as f64).sin_cos();
            Vector2::new(c, s)
        })
        .collect();
    // Per sector: the edge radius and the edge sample.
    // The first sector's guess: a ball pressed `d` (the centre's depth) into a flat surface
    // touches it over a disc of radius √(2rd − d²); the next sectors start from their
    // neighbour's edge.
    let first_guess = |s: &Sample| match tip.tip_shape() {
        TipShape::Ball { radius } => {
            let d = s.depth.min(radius);
            Some((2.0 * radius * d - d * d).sqrt()).filter(|g| *g > 0.0)
        }
        _ => None,
    };
    let find_edges = |c: Vector2<f64>, s: Sample| -> Vec<(f64, Sample)> {
        let mut out: Vec<(f64, Sample)> = Vec::with_capacity(edge_sectors);
        for &e in &dirs {
            let guess = out.last().map(|e| e.0).or_else(|| first_guess(&s));
            out.push(sampler.edge(c, e, reach, s, guess));
        }
        out
    };
    let mut edges = find_edges(centre_uv, centre);
    // A flat pad on a flat face, or a capsule along a cylinder, first touches at an arbitrary
    // point of a face or line contact, often its end: where that is far off the patch's
    // middle, re-centre the layout on the centroid of the edge points. (Ball fingertips keep
    // the first touch as the centre sample, so the patch's cones contain the point contact's.)
    {
        let k = edges.len() as f64;
        let mean_rho = edges.iter().map(|e| e.0).sum::<f64>() / k;
        let shift = edges
            .iter()
            .enumerate()
            .fold(Vector2::zeros(), |acc, (j, e)| acc + dirs[j] * (e.0 / k));
        if !matches!(tip.tip_shape(), TipShape::Ball { .. })
            && shift.norm() > RECENTRE * mean_rho
            && let Some(s) = sampler.sample(centre_uv + shift)
        {
            centre_uv += shift;
            centre = s;
            edges = find_edges(centre_uv, centre);
        }
    }
    let max_rho = edges.iter().map(|e| e.0).fold(0.0, f64::max);
    if max_rho.is_nan() || max_rho <= 1e-9 * tip.size() {
        return Err(Error::Geometry(format!(
            "degenerate patch: the surface inside the pressed fingertip has no extent at \
                 depth {} (a contact along a line or at a point)",
            fmt_num(depth)
        ))
        .because(crate::reason::Reason::EmptyPatch));
    }
    if rings == 0 {
        // The area of the one-ring layout on these sectors (consistent loads, below).
        let ((c0, _), (c1, _)) = (hat_moments(0, 1), hat_moments(1, 1));
        let area = edges
            .iter()
            .map(|(rho, e)| {
                rho * rho * dphi * (c0 / centre.cos.max(MIN_COS) + c1 / e.cos.max(MIN_COS))
            })
            .sum::<f64>();
        return finish(
            SpatialPatch {
                points: vec![centre.point],
                normals: vec![centre.normal],
                weights: vec![1.0],
                area,
            },
            touch,
            pressed,
        );
    }

    let mut points = Vec::with_capacity(layout.len());
    let mut normals = Vec::with_capacity(layout.len());
    let mut areas = Vec::with_capacity(layout.len());
    let mut hertz = Vec::with_capacity(layout.len());
    let mut depths = Vec::with_capacity(layout.len());
    // Consistent loads: along a sector of edge radius ρ, sample k stands for the hat function
    // L_k of the radial coordinate t = r/ρ (1 at t_k = k/rings, 0 at its neighbours), so its
    // area is ρ²Δφ ∫ L_k t dt and its Hertz load ρ²Δφ ∫ L_k t √(1 − t²) dt; the loads integrate
    // any pressure linear in t exactly (and a patch's torsion lever along each sector).
    let moments = layout_moments(rings);
    let mut push = |s: Sample, rho2_dphi: f64, k: usize| {
        let cos = s.cos.max(MIN_COS);
        points.push(s.point);
        normals.push(s.normal);
        areas.push(rho2_dphi * moments[k].0 / cos);
        hertz.push(rho2_dphi * moments[k].1 / cos);
        depths.push(s.depth);
    };
    push(
        centre,
        edges.iter().map(|e| e.0 * e.0).sum::<f64>() * dphi,
        0,
    );
    for k in 1..=rings {
        let t = k as f64 / rings as f64;
        for (j, &(rho, edge)) in edges.iter().enumerate() {
            let s = if k == rings {
                Some(edge)
            } else {
                sampler.sample(centre_uv + dirs[j] * (rho * t))
            };
            if let Some(s) = s {
                push(s, rho * rho * dphi, k);
            }
        }
    }
    let area: f64 = areas.iter().sum();
    let profile = tip.profile();
    let mut weights: Vec<f64> = match profile {
        PressureProfile::Uniform => areas.clone(),
        PressureProfile::Hertz => hertz,
        PressureProfile::Winkler => areas.iter().zip(&depths).map(|(a, d)| a * d).collect(),
    };
    if area.is_nan() || area <= 0.0 {
        return Err(Error::Geometry(format!(
            "degenerate patch: zero area inside the pressed fingertip at depth {}",
            fmt_num(depth)
        ))
        .because(crate::reason::Reason::EmptyPatch));
    }
    normalise(&mut weights, profile, "max_points", false, |i| areas[i])?;
    finish(
        SpatialPatch {
            points,
            normals,
            weights,
            area,
        },
        touch,
        pressed,
    )
}

/// The patch, checked to be finite.
fn finish(patch: SpatialPatch, touch: FirstTouch, pressed: TipPose) -> Result<ObjectPatch> {
    let finite = |v: &Vector3<f64>| v.iter().all(|c| c.is_finite());
    if !(patch.area.is_finite()
        && patch.points.iter().all(finite)
        && patch.weights.iter().all(|w| w.is_finite()))
    {
        return Err(Error::Geometry(
            "the patch left the floating-point range; rescale the lengths".into(),
        )
        .because(crate::reason::Reason::Overflow));
    }
    Ok(ObjectPatch {
        patch,
        touch,
        pressed,
    })
}

/// The patch's centre: the first-touch point's sample, seen along the approach. Where that
/// lies on an edge or vertex of the object its normal is the first touch's (defined by the
/// fingertip's geometry, [`first_touch`]). Where the first touch is not well inside the
/// pressed fingertip (it touched with its rim, or grazed the surface), the deepest of a few
/// samples between it and the fingertip's axis.
fn centre_sample(
    sampler: &Sampler<'_>,
    touch: &FirstTouch,
    pressed: &TipPose,
    depth: f64,
) -> Result<(Vector2<f64>, Sample)> {
    let uv = pressed.to_tip(&touch.point).xy();
    let mut best = sampler.sample(uv).map(|mut s| {
        if s.feature && (s.point - touch.point).norm() <= 1e-7 * sampler.scale {
            s.normal = touch.normal;
        }
        (uv, s)
    });
    if best.is_none_or(|(_, s)| s.depth < SHALLOW * depth)
        && let TipShape::Ball { radius } = sampler.tip.tip_shape()
    {
        // A grazing ball: its deepest point in the object is the surface point closest to
        // its centre, if that is inside it.
        let q = sampler.object.closest_point(&pressed.translation);
        if (q - pressed.translation).norm() >= radius {
            return Err(Error::Geometry(format!(
                "the fingertip slides past the object: it grazes it at the first touch and, \
                 pressed {} further along its approach, no longer overlaps it",
                fmt_num(depth)
            ))
            .because(crate::reason::Reason::SlidesPast));
        }
        let q_uv = pressed.to_tip(&q).xy();
        if let Some(s) = sampler.sample(q_uv)
            && best.is_none_or(|(_, b)| s.depth > b.depth)
        {
            best = Some((q_uv, s));
        }
    }
    if best.is_none_or(|(_, s)| s.depth < SHALLOW * depth) {
        // Geometrically spaced: a rim touch's patch may be a sliver next to it.
        for k in 0..=CENTRE_PROBES {
            let q = uv * (1.0 - 0.5f64.powi((CENTRE_PROBES - k) as i32));
            if let Some(s) = sampler.sample(q)
                && best.is_none_or(|(_, b)| s.depth > b.depth)
            {
                best = Some((q, s));
            }
        }
    }
    best.ok_or_else(|| {
        Error::Geometry(format!(
            "degenerate patch: no surface inside the pressed fingertip below its first touch \
                 (depth {})",
            fmt_num(depth)
        ))
        .because(crate::reason::Reason::DegeneratePatch)
    })
}

/// Ring counts whose [`hat_moments`] are tabulated once (larger ones are computed per call).
const TABULATED_RINGS: usize = 64;

/// [`hat_moments`] of every node of a `rings`-ring layout: from a table built once for up to
/// [`TABULATED_RINGS`] rings (no lock on the per-patch path), computed otherwise.
fn layout_moments(rings: usize) -> std::borrow::Cow<'static, [(f64, f64)]> {
    use std::borrow::Cow;
    use std::sync::OnceLock;
    let compute = |r: usize| -> Vec<(f64, f64)> { (0..=r).map(|k| hat_moments(k, r)).collect() };
    static TABLE: OnceLock<Vec<Vec<(f64, f64)>>> = OnceLock::new();
    if rings > TABULATED_RINGS {
        return Cow::Owned(compute(rings));
    }
    Cow::Borrowed(&TABLE.get_or_init(|| (0..=TABULATED_RINGS).map(compute).collect())[rings])
}

/// `(∫ L_k t dt, ∫ L_k t √(1 − t²) dt)` over `[0, 1]` for the hat function `L_k` of node
/// `t_k = k/rings` (composite Simpson; the element ending at `t = 1`, where √(1 − t²) has an
/// infinite slope, in the variable `u = √(1 − t)`). `rings = 0`: zero (the centre alone).
fn hat_moments(k: usize, rings: usize) -> (f64, f64) {
    if rings == 0 {
        return (0.0, 0.0);
    }
    let n = rings as f64;
    let tk = k as f64 / n;
    let hat = |t: f64| (1.0 - (t - tk).abs() * n).max(0.0);
    let mut area = 0.0;
    let mut load = 0.0;
    for (a, b) in [(tk - 1.0 / n, tk), (tk, tk + 1.0 / n)] {
        if a < -1e-12 || b > 1.0 + 1e-12 {
            continue;
        }
        let (a, b) = (a.max(0.0), b.min(1.0));
        area += simpson(|t| hat(t) * t, a, b, 8);
        if b < 1.0 - 1e-12 {
            load += simpson(|t| hat(t) * t * (1.0 - t * t).max(0.0).sqrt(), a, b, 16);
        } else {
            // t = 1 − u², dt = 2u du: smooth in u.
            let g = |u: f64| {
                let t = 1.0 - u * u;
                hat(t) * t * (u * u * (2.0 - u * u)).max(0.0).sqrt() * 2.0 * u
            };
            load += simpson(g, 0.0, (1.0 - a).sqrt(), 32);
        }
    }
    (area, load)
}

/// Checks `0 < depth < thickness`.
pub fn check_depth(tip: &Fingertip, depth: f64) -> Result<()> {
    check_finite("depth", depth)?;
    let t = tip.thickness();
    if depth > 0.0 && depth < MIN_DEPTH * t {
        return Err(Error::invalid(
            "depth",
            format!(
                "{} is below the patch's resolution: must be >= {} (1e-9 of the fingertip's \
                 thickness {})",
                fmt_num(depth),
                fmt_num(MIN_DEPTH * t),
                fmt_num(t)
            ),
        ));
    }
    if !(depth > 0.0 && depth < t) {
        return Err(Error::invalid(
            "depth",
            format!(
                "must be in (0, {}) (0 < depth < the fingertip's thickness along its \
                 approach), got {}",
                fmt_num(t),
                fmt_num(depth)
            ),
        ));
    }
    Ok(())
}

/// A sample of the surface inside the fingertip.
#[derive(Debug, Clone, Copy)]
struct Sample {
    point: Vector3<f64>,
    normal: Vector3<f64>,
    /// `|n·a|`: the cosine between the normal and the approach.
    cos: f64,
    /// Depth inside the fingertip's boundary (Winkler's overlap).
    depth: f64,
    /// On an edge or vertex of the object ([`crate::object::RayHit::on_feature`]).
    feature: bool,
}

/// Ray casts along the pressed fingertip's approach.
struct Sampler<'a> {
    object: &'a Object,
    tip: &'a Fingertip,
    pose: &'a TipPose,
    dir: Vector3<f64>,
    tol: f64,
    /// The edge search stops this close inside the fingertip's boundary.
    edge_tol: f64,
    /// The object's length (the scale of point comparisons).
    scale: f64,
    /// On a mesh: the rays' window ([`crate::object::window`]).
    window: Option<Window<'a>>,
}

impl<'a> Sampler<'a> {
    fn new(object: &'a Object, tip: &'a Fingertip, pose: &'a TipPose, depth: f64) -> Self {
        // Every ray runs from z = −t to z = +t in the fingertip's frame, within its footprint.
        let (t, f) = (tip.thickness(), tip.footprint_radius() * 1.001);
        Self {
            object,
            tip,
            pose,
            dir: pose.approach(),
            // Samples inside the fingertip to 1e-12 of its size (finer for shallow presses).
            tol: (INSIDE_TOL * tip.size()).min(1e-3 * depth),
            edge_tol: (EDGE_TOL * tip.size()).min(1e-6 * depth),
            scale: object.length().max(tip.size()),
            // The fingertip spans z ∈ [−t/2, t/2] and its rays start at its back.
            window: object
                .mesh_rays()
                .map(|rays| Window::new(rays, &pose.rotation, &pose.translation, f, -0.51 * t, t)),
        }
    }

    /// The surface point seen at `uv` (fingertip x–y coordinates), if inside the fingertip.
    fn sample(&self, uv: Vector2<f64>) -> Option<Sample> {
        self.probe(uv)?.1
    }

    /// Signed distance of the surface point seen at `uv` to the fingertip's boundary
    /// (negative inside), and the sample when inside; `None` where the ray misses.
    fn probe(&self, uv: Vector2<f64>) -> Option<(f64, Option<Sample>)> {
        let t = self.tip.thickness();
        // From the fingertip's back, so that any surface met inside it is a sample.
        let from = self.tip.back(uv.x, uv.y)? - self.tol;
        let hit = match &self.window {
            Some(w) => {
                let h = w.cast(uv, from)?;
                RayHit {
                    point: self.pose.to_object(&Vector3::new(uv.x, uv.y, h.z)),
                    normal: h.normal,
                    faces: h.faces,
                }
            }
            None => {
                let origin = self.pose.to_object(&Vector3::new(uv.x, uv.y, from));
                self.object.cast_hit(&origin, &self.dir, t - from)?
            }
        };
        let d = self.tip.signed_distance(&self.pose.to_tip(&hit.point));
        let s = (d <= self.tol).then(|| Sample {
            point: hit.point,
            normal: hit.normal,
            cos: hit.normal.dot(&self.dir).abs(),
            depth: if -d > self.tol { -d } else { 0.0 },
            feature: hit.on_feature(),
        });
        Some((d, s))
    }

    /// Along the direction `e` from `c`: the patch's edge radius and its sample, within the
    /// tolerance of the fingertip's boundary. The edge is bracketed by steps, then found by
    /// the Illinois variant of regula falsi on the signed distance (bisection where a ray
    /// misses the object).
    fn edge(
        &self,
        c: Vector2<f64>,
        e: Vector2<f64>,
        reach: f64,
        centre: Sample,
        guess: Option<f64>,
    ) -> (f64, Sample) {
        let step = reach / EDGE_STEPS as f64;
        let (mut lo, mut lo_s, mut f_lo) = (0.0, centre, -centre.depth);
        let (mut hi, mut f_hi) = (reach, None);
        // The neighbouring sector's edge radius usually brackets this one's.
        let mut bracketed = false;
        if let Some(g) = guess.filter(|&g| g > 0.0) {
            let r = (1.1 * g).min(reach);
            match self.probe(c + e * r) {
                Some((d, Some(s))) => (lo, lo_s, f_lo) = (r, s, d),
                other => {
                    (hi, f_hi, bracketed) = (r, other.map(|o| o.0), true);
                    if let Some((d, Some(s))) = self.probe(c + e * (0.9 * g)) {
                        (lo, lo_s, f_lo) = (0.9 * g, s, d);
                    }
                }
            }
        }
        let first = (lo / step).floor() as usize + 1;
        for i in first..=EDGE_STEPS {
            if bracketed {
                break;
            }
            let r = step * i as f64;
            match self.probe(c + e * r) {
                Some((d, Some(s))) => (lo, lo_s, f_lo) = (r, s, d),
                Some((d, None)) => {
                    (hi, f_hi) = (r, Some(d));
                    break;
                }
                None => {
                    (hi, f_hi) = (r, None);
                    break;
                }
            }
        }
        // Regula falsi on d(ρ) with Illinois's rule: when one end is kept twice in a row,
        // its value is halved (`w_lo`, `w_hi`), so the bracket shrinks from both sides.
        let (mut w_lo, mut w_hi) = (f_lo, f_hi);
        let mut last = 0i8; // −1: lo moved last, +1: hi moved last
        for _ in 0..EDGE_ITERATIONS {
            if f_lo >= -self.edge_tol || hi - lo <= 1e-13 * reach {
                break;
            }
            let x = match w_hi {
                Some(wh) if wh > w_lo => {
                    let x = lo + (hi - lo) * (-w_lo) / (wh - w_lo);
                    x.clamp(lo + 1e-3 * (hi - lo), hi - 1e-3 * (hi - lo))
                }
                _ => 0.5 * (lo + hi),
            };
            match self.probe(c + e * x) {
                Some((d, Some(s))) => {
                    (lo, lo_s, f_lo, w_lo) = (x, s, d, d);
                    if last == -1 {
                        w_hi = w_hi.map(|w| 0.5 * w);
                    }
                    last = -1;
                }
                Some((d, None)) => {
                    (hi, w_hi) = (x, Some(d));
                    if last == 1 {
                        w_lo *= 0.5;
                    }
                    last = 1;
                }
                None => (hi, w_hi, last) = (x, None, 0),
            }
        }
        (lo, lo_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patch::sphere_patch_from_depth;

    fn down(z: f64) -> TipPose {
        TipPose::from_matrix(&[
            1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, -1.0, z, 0.0, 0.0, 0.0, 1.0,
        ])
        .unwrap()
    }

    #[test]
    fn ball_on_sphere_matches_the_spherical_cap() {
        let (rr, r, delta) = (3.0, 1.0, 0.2);
        let obj = Object::sphere(rr).unwrap();
        let tip = Fingertip::ball(r, PressureProfile::Uniform).unwrap();
        let p = object_patch(
            &obj,
            &tip,
            &down(10.0),
            delta,
            PatchLayout::new(24, 32).unwrap(),
        )
        .unwrap();
        let cap =
            sphere_patch_from_depth(rr, r, 0.0, delta, 2, 4, PressureProfile::Uniform).unwrap();
        assert!(
            (p.patch.area / cap.area - 1.0).abs() < 2e-3,
            "{} vs {}",
            p.patch.area,
            cap.area
        );
        for (q, n) in p.patch.points.iter().zip(&p.patch.normals) {
            assert!((q.norm() - rr).abs() < 1e-9);
            assert!((n + q / rr).norm() < 1e-9);
        }
        // The edge ring is on the fingertip's boundary.
        let c = p.pressed.translation;
        let last = p.patch.points.last().unwrap();
        assert!(((last - c).norm() - r).abs() < 1e-9);
        assert!((p.patch.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn depth_outside_the_fingertip_is_refused() {
        let obj = Object::sphere(3.0).unwrap();
        let tip = Fingertip::ball(1.0, PressureProfile::Uniform).unwrap();
        let l = PatchLayout::new(2, 4).unwrap();
        for d in [0.0, -1.0, 2.0, f64::NAN] {
            assert!(object_patch(&obj, &tip, &down(10.0), d, l).is_err(), "{d}");
        }
    }

    #[test]
    fn hat_moments_integrate_the_area_and_hertz_load() {
        for rings in [1, 2, 3, 7, 16] {
            let (a, h): (f64, f64) = (0..=rings)
                .map(|k| hat_moments(k, rings))
                .fold((0.0, 0.0), |s, m| (s.0 + m.0, s.1 + m.1));
            assert!((a - 0.5).abs() < 1e-12, "{rings} {a}");
            assert!((h - 1.0 / 3.0).abs() < 1e-6, "{rings} {h}");
        }
    }

    #[test]
    fn torsion_of_flat_ball_patches_is_the_textbook_value() {
        // A ball pressed into a huge sphere: a flat disc of radius a = √(2rδ − δ²).
        let obj = Object::sphere(1e4).unwrap();
        let (r, delta) = (1.0, 0.1);
        let a = (2.0f64 * r * delta - delta * delta).sqrt();
        for (profile, want) in [
            (PressureProfile::Uniform, 2.0 / 3.0),
            (PressureProfile::Hertz, 3.0 * PI / 16.0),
        ] {
            let tip = Fingertip::ball(r, profile).unwrap();
            let pose = down(1e4 + 5.0);
            let p =
                object_patch(&obj, &tip, &pose, delta, PatchLayout::new(4, 8).unwrap()).unwrap();
            let t = crate::contact_model::max_torsion(&p.patch, 1.0, 1.0).unwrap();
            let got = t.gamma / a;
            assert!(
                (got / want - 1.0).abs() < 1e-2,
                "{profile:?}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn layouts_fill_max_points() {
        for m in [1, 3, 4, 9, 16, 33, 64, 100] {
            let l = PatchLayout::from_max_points(m).unwrap();
            assert!(
                l.len() <= m && (m < 4 || l.len() + 2 >= m * 9 / 10),
                "{m} {l:?}"
            );
        }
        assert!(PatchLayout::from_max_points(0).is_err());
        assert!(PatchLayout::new(2, 2).is_err());
    }
}
