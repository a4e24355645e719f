//! Thin PyO3 bindings of `softgrasp-core`: the `softgrasp_rs._core` extension module.
//!
//! This crate only converts (numpy ↔ slices, strings ↔ enums, core errors ↔ Python
//! exceptions) and calls the core; all numerics live in `softgrasp-core`.

mod batch;
mod closure;
mod convert;
mod errors;
mod forces;
mod grasp;
mod patch;
mod sweep;
mod theta_max;
mod wrench;

use pyo3::prelude::*;

/// The compiled kernel of softgrasp_rs. Use the public API in `softgrasp_rs` instead.
#[pymodule(gil_used = false)]
mod _core {
    #[pymodule_export]
    use super::batch::{evaluate_grasps_into, min_friction_into};
    #[pymodule_export]
    use super::closure::{
        closure_margin, closure_margin_batch, closure_tolerance, epsilon_quality,
        epsilon_quality_batch, force_closure, force_closure_batch, nguyen_two_contacts,
    };
    #[pymodule_export]
    use super::forces::{contact_forces, min_normal_force_array, slip_angle_array};
    #[pymodule_export]
    use super::grasp::{
        PyFingertip, PyObject3, contact_patch, grasp_squeeze, grasp_wrenches, patch_layout,
    };
    #[pymodule_export]
    use super::patch::{
        contact_patch_2d, contact_patch_arc, contact_patch_cylinder, contact_patch_sphere,
        cylinder_patch_extent,
    };
    #[pymodule_export]
    use super::sweep::{sweep_into, theta_max_map_into};
    #[pymodule_export]
    use super::theta_max::theta_max_closed_form;
    #[pymodule_export]
    use super::wrench::{
        cone_edges_3d, contact_wrenches_2d, contact_wrenches_3d, symmetric_grasp_2d, tangent_basis,
    };

    use super::*;

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        m.add("__version__", env!("CARGO_PKG_VERSION"))?;
        m.add("GRASP_MODELS", super::grasp::grasp_model_names())?;
        m.add("OBJECT_KINDS", super::grasp::object_kind_names())?;
        Ok(())
    }
}
