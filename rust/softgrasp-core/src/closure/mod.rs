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
//! (module `depth`, on the hull of module `polytope`), stopping as soon as the question is
//! settled. Modules by concept: `load` reads a set into the workspace, `rigorous` decides force
//! closure and the margin, `epsilon` computes ε, `query` serves flat arrays and batches (the
//! bindings' entry points, with the argument checks), `nguyen` the two-contact test.

mod depth;
mod epsilon;
mod load;
mod nguyen;
mod polytope;
mod query;
mod rigorous;

pub use nguyen::{nguyen_two_contacts, nguyen_two_contacts_xy};
pub use query::{
    ClosureQuery, check_wrench_array, check_wrench_shape, closure_query, closure_query_batch,
};
pub use rigorous::{
    FC_TOL, MIN_MARGIN, closure_and_epsilon_planar, closure_and_epsilon_spatial,
    closure_margin_planar, closure_margin_spatial, epsilon_planar, epsilon_spatial,
    force_closure_planar, force_closure_planar_with_margin, force_closure_spatial,
};
