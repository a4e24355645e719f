//! Force closure: Nguyen's two-contact test (eq. 7–8, figure 8), the rigorous positive-span
//! test and the Ferrari–Canny ε quality, planar `(f_x, f_y, τ)` and spatial `(f, τ)`.
//!
//! * [`nguyen_two_contacts`] – the classic two-finger condition (hard point contacts).
//! * [`force_closure_planar`], [`force_closure_spatial`] – origin strictly inside the convex
//!   hull of the primitive wrenches, decided with the scale-free tolerance [`FC_TOL`].
//! * [`epsilon_planar`], [`epsilon_spatial`] – the exact Ferrari–Canny ε (largest origin-centred
//!   ball in the hull), `0` when not in force closure.
//!
//! All are computed by one expanding-polytope algorithm with rigorous two-sided bounds
//! (module `depth`), stopping as soon as the question is settled.

mod depth;
mod nguyen;
mod polytope;
mod rigorous;

pub use nguyen::{nguyen_two_contacts, nguyen_two_contacts_xy};
pub use rigorous::{
    ClosureQuery, FC_TOL, MIN_MARGIN, check_wrench_array, check_wrench_shape,
    closure_margin_planar, closure_margin_spatial, closure_query, closure_query_batch,
    epsilon_planar, epsilon_spatial, force_closure_planar, force_closure_planar_with_margin,
    force_closure_spatial,
};
