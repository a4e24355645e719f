#![warn(missing_docs)]
//! # softgrasp-core
//!
//! Pure-Rust kernel of `softgrasp_rs`: the *set-of-cones* soft-finger grasp model of
//! "Incorporating contact area in soft finger grasp models" (the thesis).
//!
//! A soft fingertip touches a curved object over a contact *patch*. The thesis models the
//! patch as a set of Coulomb friction cones, one per patch point, each along the local surface
//! normal, and derives from it new force-closure limits (eq. 19–22, 31–32).
//!
//! Units: angles in radians, lengths in any consistent unit (the thesis uses cm), forces in
//! newtons. Nothing in this crate depends on Python.

pub mod closure;
pub mod cone;
pub mod contact_model;
pub(crate) mod convert;
pub mod equilibrium;
pub mod error;
pub mod fingertip;
pub mod grasp;
#[cfg(feature = "internals")]
#[doc(hidden)]
pub mod lp;
#[cfg(not(feature = "internals"))]
pub(crate) mod lp;
pub mod model;
pub mod names;
pub mod object;
pub mod patch;
pub mod placement;
pub mod profile;
pub mod reason;
pub mod sweep;
pub mod theta_max;
pub mod wrench;

pub use closure::{
    FC_TOL, epsilon_planar, epsilon_spatial, force_closure_planar, force_closure_spatial,
    nguyen_two_contacts,
};
pub use cone::{cone_edges, cone_edges_into, planar_cone_edges, tangent_basis};
pub use error::{Error, Result};
pub use model::{Cones, Contact};
pub use patch::{
    PlanarPatch, PressureProfile, SpatialPatch, convex_patch_planar, cylinder_patch_from_depth,
    disk_patch_from_arc, disk_patch_from_depth, sphere_patch_from_depth,
};
pub use theta_max::{theta_max_asymmetric, theta_max_symmetric};
pub use wrench::{
    PointContact, contact_wrenches_planar, contact_wrenches_spatial, set_of_cones_wrenches_planar,
    set_of_cones_wrenches_spatial, symmetric_grasp_planar,
};
