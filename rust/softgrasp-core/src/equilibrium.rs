//! Grasp-force analysis: equilibrium, least squeeze force and slip angle (eq. 28–30,
//! appendix 3), for the centre-point cone, the thesis's resultant cone and the set of cones.
//!
//! # Conventions
//! - **Frame** (appendix 3): the object's centre of mass at the origin, `x` to the right, `y`
//!   up. Torques are about the origin, counter-clockwise positive. Wrenches are `(f_x, f_y, τ)`.
//! - **The thesis's grasp**: a cylinder (planar section, a disk of radius `R`) held by two
//!   fingers whose contact arcs, of length `s`, are centred at `R(±cos θ, sin θ)` (finger 1
//!   on the right, finger 2 on the left); θ > 0 puts the fingers above the horizontal
//!   diameter. The half-angle of an arc seen from the object centre is `ω = s/(2R)` (eq. 28).
//! - **Normals** point into the object; the tangent of a point is its normal turned +90°.
//! - **Load**: the object's weight `W` (newtons) acts at the origin in a direction `ψ`
//!   (radians from `+x`; straight down is `ψ = −π/2`, the default), plus an optional torque.
//! - **Coulomb at each point** (eq. 4–5): the force the finger puts on the object at a patch
//!   point is `f = n ν + t τ` with `n ≥ 0` and `|t| ≤ μ n`.
//! - **Squeeze force** of a finger (the "normal force per finger" of eq. 29–30 and the
//!   reading of appendix 8's scale): `N = a · F`, the component of the finger's total contact
//!   force `F = Σ f` along the finger's axis `a`, the inward normal at the centre of its arc.
//!   For one point cone this is the normal force itself; for the resultant cone it is
//!   eq. 29's `N = R cos(α − ω)`. The total normal pressure `P = Σ n` is reported beside it.
//! - **Least squeeze force**: the smallest `N*` such that some equilibrium has every finger's
//!   squeeze `N_k ≤ N*` and every point force inside its own cone (min–max over fingers; a
//!   linear program). For the symmetric grasp under a vertical load the optimum is symmetric,
//!   `N_1 = N_2 = N*`, so `N*` is the thesis's force per finger.
//! - **Slip angle** at squeeze `N`: the largest contact angle θ at which the object is still
//!   held with squeeze at most `N` (the thesis's θ_max "before slipping", section 7.1).
//!
//! # Contact models ([`ForceModel`])
//! - `Centre`: one Coulomb cone (half-angle α = atan μ) at the arc centre. Vertical load:
//!   eq. 30 with the two-finger factor, `N = (W/2)/(μ cos θ − sin θ)`.
//! - `Resultant`: the thesis's resultant cone (eq. 28–29): the force must lie in the cone of
//!   *every* arc point, i.e. in their intersection, a cone of half-angle `α − ω` about the
//!   arc-centre normal. Vertical load: `R = W/(2 sin(α − ω − θ))`, `N = R cos(α − ω)`.
//! - `SetOfCones(profile)`: one cone per patch point with the normal pressure prescribed,
//!   `n_i = w_i P` (weights of [`crate::patch::PressureProfile`], summing to 1).
//! - `SetOfConesFree`: one cone per patch point, pressures free (`n_i ≥ 0`). Its force set
//!   is the Minkowski sum of the point cones: for a vertical load the bound is the cone of
//!   half-angle `α + ω`, `N = (W/2) cos(α + ω)/sin(α + ω − θ)` ([`closed_form`]).
//!
//! Every model is solved by the same linear program ([`planar::least_squeeze`]); for
//! vertical loads the point-cone models also have closed forms ([`closed_form`]), which the
//! thesis-grasp functions use when they apply.

pub mod batch;
pub mod closed_form;
pub mod cylinder;
pub mod planar;

pub use crate::model::ForceModel;
pub use batch::{min_normal_force_batch, slip_angle_batch};
pub use closed_form::{
    effective_half_angle, min_normal_force_closed_form, resultant_force_closed_form,
    slip_angle_closed_form,
};
pub use cylinder::{CylinderGrasp, GraspForces, contact_forces, min_normal_force, slip_angle};
pub use planar::{ContactForces, FingerContact, Load, least_squeeze};
