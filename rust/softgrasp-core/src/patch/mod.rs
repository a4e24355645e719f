//! Contact patches on curved surfaces, computed with parry: sample points on the object's
//! surface that the undeformed fingertip overlaps, with unit normals pointing into the object
//! and pressure weights (uniform, Hertz eq. 14–15, Winkler eq. 16).
//!
//! parry's contact manifolds give a single point on curved shapes; the patch sampling is ours,
//! with parry's `contact`, point and ray queries for the geometry.
//!
//! - [`planar`]: the thesis's 2-D model, an arc of a disk ([`disk_patch_from_arc`],
//!   [`disk_patch_from_depth`]);
//! - [`generic`]: the same from parry queries alone, for any convex object/fingertip pair;
//! - [`spatial`]: a ball fingertip on a sphere or a cylinder's side (the experiment);
//! - [`surface`]: any fingertip on any object (parry primitives, triangle meshes);
//! - [`pressure`]: the pressure profiles and how weights follow from them.

pub mod generic;
pub mod planar;
pub mod pressure;
pub mod spatial;
pub mod surface;

pub use generic::convex_patch_planar;
pub use planar::{
    MAX_PATCH_SAMPLES, PlanarPatch, arc_half_angle, arc_sample_angle, disk_patch_from_arc,
    disk_patch_from_depth,
};
pub use pressure::PressureProfile;
pub use spatial::{
    CylinderPatchExtent, SpatialPatch, cylinder_patch_extent, cylinder_patch_from_depth,
    sphere_patch_from_depth,
};
pub use surface::{ObjectPatch, PatchLayout, object_patch};
