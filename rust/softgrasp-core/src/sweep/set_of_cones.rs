//! The rigorous set-of-cones model on a sweep: at each of `n_points` points of each finger's
//! arc (ends included) a linearised Coulomb cone with edges `n ± μt`, and force closure iff the
//! planar wrenches `(f_x, f_y, τ/R)` of all edges positively span the wrench space
//! ([`force_closure_planar`], thesis eq. 7–8).
//!
//! The wrenches are exactly those of [`symmetric_grasp_planar`] (torque scale `L = R`), so a
//! sweep cell equals the per-cell call `force_closure_planar(symmetric_grasp_planar(..))` bit
//! for bit; but the patches depend on `(θ, s)` only, so a sweep builds them once per `(θ, s)`
//! in each tile and forms only the edges per μ.

use std::f64::consts::PI;
use std::ops::Range;

use nalgebra::{Vector2, Vector3};

use crate::closure::{FC_TOL, MIN_MARGIN, force_closure_planar, force_closure_planar_with_margin};
use crate::error::{Error, Result, fmt_num};
use crate::model::{Cones, Contact};
use crate::patch::{PressureProfile, disk_patch_from_arc};
#[cfg(doc)]
use crate::wrench::MAX_ELASTIC_POINTS;
use crate::wrench::{
    check_elastic_points, elastic_patch_wrenches_planar, grasp_wrenches_planar,
    set_of_cones_wrenches_planar, symmetric_grasp_planar,
};

use super::grid::Grid;
use super::model::SweepModel;
use super::theta_max_map::{ThetaMaxModel, largest_in_closure};

/// Default patch points per finger (arc ends included).
pub const DEFAULT_N_POINTS: usize = 8;
/// Smallest accepted `n_points` of a sweep or map: both ends of each arc.
pub const MIN_N_POINTS: usize = 2;
/// Largest accepted `n_points`.
pub const MAX_N_POINTS: usize = 4096;

/// Largest μ accepted by the set-of-cones sweep and θ_max map.
///
/// The closure margin of the unit-scaled cone edges is only ≈ `1/(√2 μ)` even at θ = 0 (the
/// cones are nearly half-planes), and near θ_max it falls like `(θ_max − θ)/(2μ)`; with
/// rounding ≈1e-16 on unit-scaled wrenches, θ_max is resolved to ≈ `4μ·1e-16` at best.
/// Above `1e8` (cone half-angles within 1e-8 rad of π/2) even that best resolution exceeds
/// 1.6e-6 rad, so larger μ are refused ([`check_mu_supported`]).
pub const MU_MAX: f64 = 1e8;

/// Checks that every μ of a set-of-cones axis is at most [`MU_MAX`].
pub fn check_mu_supported(mu: &[f64]) -> Result<()> {
    if mu.iter().any(|m| m.is_nan() || *m > MU_MAX) {
        let top = mu.iter().copied().fold(
            f64::NEG_INFINITY,
            |a, m| if m.is_nan() { m } else { a.max(m) },
        );
        return Err(Error::argument(
            "mu",
            format!(
                "mu must be <= {MU_MAX:e} for model 'set_of_cones' (the cones are then within \
                 1e-8 rad of half-planes; use the closed forms), got max {}",
                fmt_num(top)
            ),
        ));
    }
    Ok(())
}

/// Smallest θ_max tolerance accepted for a set-of-cones map with friction up to `mu_max`:
/// `16 μ_max·MIN_MARGIN` (at least 1e-12 rad), see [`SetOfCones::theta_max_tol`].
pub fn min_theta_tol(mu_max: f64) -> f64 {
    (16.0 * mu_max.max(1.0) * MIN_MARGIN).max(1e-12)
}

/// The set-of-cones model of the symmetric grasp with `n_points` cones per finger, or its
/// elastic patch ([`SetOfCones::elastic`]): the same points under uniform fixed pressure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SetOfCones {
    n_points: usize,
    elastic: bool,
}

impl SetOfCones {
    /// # Arguments
    /// * `n_points` – cones per finger, `MIN_N_POINTS = 2 ≤ n_points ≤ MAX_N_POINTS = 4096`:
    ///   the arc's two ends are always sampled. (One cone per finger would be the arc's centre
    ///   only, which is the closed-form centre model, eq. 19: use that instead.)
    pub fn new(n_points: usize) -> Result<Self> {
        if !(MIN_N_POINTS..=MAX_N_POINTS).contains(&n_points) {
            return Err(Error::argument(
                "n_points",
                format!("n_points must be in [{MIN_N_POINTS}, {MAX_N_POINTS}], got {n_points}"),
            ));
        }
        Ok(Self {
            n_points,
            elastic: false,
        })
    }

    /// The elastic patch on the same `n_points` (at most [`MAX_ELASTIC_POINTS`]): uniform
    /// pressure fixed up to one magnitude per finger, Coulomb friction at every point
    /// ([`elastic_patch_wrenches_planar`]).
    pub fn elastic(n_points: usize) -> Result<Self> {
        let cones = Self::new(n_points)?;
        check_elastic_points(n_points)?;
        Ok(Self {
            elastic: true,
            ..cones
        })
    }

    /// Cones per finger.
    pub fn n_points(&self) -> usize {
        self.n_points
    }

    /// The rigorous verdict of one cell (validated inputs), through the wrench kernel.
    pub fn in_closure(
        &self,
        theta: f64,
        mu: f64,
        arc_length: f64,
        radius: f64,
        buf: &mut Vec<Vector3<f64>>,
    ) -> bool {
        // `force_closure_planar` is the test with the margin FC_TOL.
        self.in_closure_margin(theta, mu, arc_length, radius, FC_TOL, buf)
    }

    /// [`Self::in_closure`] with closure decided by `m̂ > min_margin` (see
    /// [`force_closure_planar_with_margin`]): `buf` filled with the cell's wrenches (torque
    /// scale `R`), false if they cannot be built (unreachable on a validated grid).
    fn in_closure_margin(
        &self,
        theta: f64,
        mu: f64,
        arc_length: f64,
        radius: f64,
        min_margin: f64,
        buf: &mut Vec<Vector3<f64>>,
    ) -> bool {
        let (n, s, r) = (self.n_points, arc_length, radius);
        let built = if self.elastic {
            let model = (Cones::Patch, Contact::ElasticPatch);
            grasp_wrenches_planar(model, r, theta, s, n, mu, Some(r), buf)
        } else {
            symmetric_grasp_planar(r, theta, s, n, mu, r, buf)
        };
        built.is_ok() && force_closure_planar_with_margin(buf, min_margin)
    }

    /// Cost estimate of one force-closure test in nanoseconds (chunk sizing only).
    fn test_cost_ns(&self) -> f64 {
        let n = self.n_points as f64;
        if self.elastic {
            150.0 + 60.0 * n * n + 2.0 * n * n * n
        } else {
            150.0 + 60.0 * n
        }
    }
}

impl SweepModel for SetOfCones {
    type Scratch = Vec<Vector3<f64>>;

    fn scratch(&self) -> Self::Scratch {
        Vec::with_capacity(4 * self.n_points)
    }

    fn fill_tile(
        &self,
        grid: &Grid,
        i_theta: usize,
        mus: Range<usize>,
        wrenches: &mut Self::Scratch,
        out: &mut [bool],
    ) {
        let (theta, r, ns) = (grid.theta[i_theta], grid.radius, grid.arc_length.len());
        let uniform = PressureProfile::Uniform;
        for (k, &s) in grid.arc_length.iter().enumerate() {
            // Built once per (θ, s): the right finger's arc at θ, the left one's at π − θ.
            let patches =
                disk_patch_from_arc(r, theta, s, self.n_points, uniform).and_then(|right| {
                    Ok((
                        right,
                        disk_patch_from_arc(r, PI - theta, s, self.n_points, uniform)?,
                    ))
                });
            for (jj, &mu) in grid.mu[mus.clone()].iter().enumerate() {
                out[jj * ns + k] = match &patches {
                    Ok((right, left)) => {
                        wrenches.clear();
                        let build = if self.elastic {
                            elastic_patch_wrenches_planar
                        } else {
                            set_of_cones_wrenches_planar
                        };
                        build(&[right, left], mu, Vector2::zeros(), r, wrenches).is_ok()
                            && force_closure_planar(wrenches)
                    }
                    Err(_) => false, // unreachable: the grid was validated
                };
            }
        }
    }

    fn cell_cost_ns(&self) -> f64 {
        self.test_cost_ns()
    }
}

impl SetOfCones {
    /// θ_max (radians) to within `tol`: bracketing and bisection ([`largest_in_closure`]) of
    /// the rigorous test, from the bottom-point closed form `atan μ + s/2R` (eq. 22) as the
    /// first guess. NaN if θ = 0 is not in closure (e.g. μ = 0).
    ///
    /// The margin `m̂` of the unit-scaled edges falls to 0 at θ_max like `(θ_max − θ)/(2μ)`
    /// for μ ≫ 1 (slope ≈ 1/2 for μ ≲ 1), so the fixed threshold [`FC_TOL`] would stop
    /// short by `2·FC_TOL·μ` (3e-6 rad at μ = 1e3). Here closure is decided by
    /// `m̂ > τ = tol/(8·max(1, μ))` (clamped to `[MIN_MARGIN, FC_TOL]`), which costs at most
    /// `tol/4`, and the bisection runs to `tol/2`: the result is in closure (for that τ) and
    /// within `tol` below the exact (τ → 0) limit. Valid for `μ ≤ MU_MAX` and
    /// `tol ≥ min_theta_tol(μ)` (the Python layer and the binding check both).
    pub fn theta_max_tol(
        &self,
        mu: f64,
        s: f64,
        r: f64,
        tol: f64,
        buf: &mut Vec<Vector3<f64>>,
    ) -> f64 {
        // Eq. 22 for the set of cones; atan μ (eq. 19) for the elastic patch, whose symmetric
        // fixed pressure does not widen the range (docs: the elastic patch).
        let guess = mu.atan() + if self.elastic { 0.0 } else { s / (2.0 * r) };
        let tau = (tol / (8.0 * mu.max(1.0))).clamp(MIN_MARGIN, FC_TOL);
        largest_in_closure(
            |theta| self.in_closure_margin(theta, mu, s, r, tau, buf),
            guess,
            0.5 * tol,
        )
    }
}

/// The set-of-cones θ_max map model at a given tolerance.
#[derive(Debug, Clone, Copy)]
pub struct SetOfConesThetaMax {
    /// The model.
    pub model: SetOfCones,
    /// Bisection tolerance in radians.
    pub tol: f64,
}

impl ThetaMaxModel for SetOfConesThetaMax {
    type Scratch = Vec<Vector3<f64>>;

    fn scratch(&self) -> Self::Scratch {
        Vec::with_capacity(4 * self.model.n_points)
    }

    fn theta_max(&self, mu: f64, s: f64, r: f64, buf: &mut Self::Scratch) -> f64 {
        self.model.theta_max_tol(mu, s, r, self.tol, buf)
    }

    fn cell_cost_ns(&self) -> f64 {
        3.0 * self.model.test_cost_ns()
    }
}
