//! Thin PyO3 bindings of `softgrasp-core`: the `softgrasp_rs._core` extension module.
//!
//! This crate only converts (numpy ↔ slices, strings ↔ enums, core errors ↔ Python
//! exceptions) and calls the core; all numerics live in `softgrasp-core`.

mod args;
mod batch;
mod closure;
mod contact_model;
mod convert;
mod errors;
mod forces;
mod grasp;
mod models;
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
    use super::contact_model::{limit_curve, limit_surface, max_torsion, mujoco_friction};
    #[pymodule_export]
    use super::forces::{
        contact_forces, effective_half_angle_array, min_normal_force_array, slip_angle_array,
    };
    #[pymodule_export]
    use super::grasp::{
        PyFingertip, PyObject3, cast_rays, contact_patch, grasp_squeeze, grasp_wrenches,
        patch_layout, pose_array,
    };
    #[pymodule_export]
    use super::patch::{
        contact_patch_2d, contact_patch_arc, contact_patch_cylinder, contact_patch_sphere,
        cylinder_patch_extent,
    };
    #[pymodule_export]
    use super::sweep::{check_output_size, sweep_fill, theta_max_map};
    #[pymodule_export]
    use super::theta_max::theta_max_closed_form;
    #[pymodule_export]
    use super::wrench::{
        cone_edges_2d, cone_edges_3d, contact_wrenches_2d, contact_wrenches_3d, grasp_wrenches_2d,
        symmetric_grasp_2d, tangent_basis,
    };

    use super::*;

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        m.add("__version__", env!("CARGO_PKG_VERSION"))?;
        constants(m)
    }

    /// The kernel's constants and model names, read by the Python layer (one source).
    fn constants(m: &Bound<'_, PyModule>) -> PyResult<()> {
        use pyo3::types::PyTuple;
        use softgrasp_core::{equilibrium, grasp, model, sweep};
        m.add("FC_TOL", softgrasp_core::FC_TOL)?;
        m.add("MAX_CONE_EDGES", softgrasp_core::cone::MAX_CONE_EDGES)?;
        m.add("MAX_WRENCHES", softgrasp_core::cone::MAX_WRENCHES)?;
        m.add("MAX_COORDINATE", softgrasp_core::error::MAX_COORDINATE)?;
        m.add("MIN_LENGTH", softgrasp_core::error::MIN_LENGTH)?;
        m.add("MIN_FRICTION_REL_TOL", grasp::batch::MIN_FRICTION_REL_TOL)?;
        m.add("MAX_FRICTION", grasp::batch::MAX_FRICTION)?;
        m.add(
            "MAX_PATCH_SAMPLES",
            softgrasp_core::patch::MAX_PATCH_SAMPLES,
        )?;
        m.add(
            "FORCE_DEFAULT_N_POINTS",
            equilibrium::cylinder::DEFAULT_N_POINTS,
        )?;
        m.add(
            "DEFAULT_MAX_POINTS",
            softgrasp_core::patch::PatchLayout::DEFAULT_MAX_POINTS,
        )?;
        m.add("SWEEP_DEFAULT_N_POINTS", sweep::DEFAULT_N_POINTS)?;
        m.add("SWEEP_MIN_N_POINTS", sweep::MIN_N_POINTS)?;
        m.add("SWEEP_MAX_N_POINTS", sweep::MAX_N_POINTS)?;
        m.add("SWEEP_DEFAULT_TOL", sweep::DEFAULT_TOL)?;
        m.add("SWEEP_DEFAULT_MAX_BYTES", sweep::DEFAULT_MAX_BYTES)?;
        m.add("SET_OF_CONES_MU_MAX", sweep::MU_MAX)?;
        m.add("OBJECT_KINDS", super::grasp::object_kind_names())?;
        // Each tuple of names, from the core's name tables.
        let name_lists = [
            ("PATCH_PROFILES", softgrasp_core::profile::PROFILES.names()),
            ("CONTACT_MODELS", model::POINT_CONTACT.names()),
            ("GRASP_MODELS", model::PLANAR_GRASP.names()),
            ("CLOSED_FORM_MODELS", model::CLOSED_FORM.names()),
            ("FORCE_MODELS", model::FORCE.names()),
            ("SWEEP_MODELS", model::SWEEP.names()),
            ("SWEEP_THESIS_MODELS", model::thesis_sweep_models()),
            ("GRASP_CONTACT_MODELS", model::GRASP.names()),
            ("REASON_CODES", grasp::Reason::CODES.to_vec()),
        ];
        for (name, list) in name_lists {
            m.add(name, PyTuple::new(m.py(), list.iter().copied())?)?;
        }
        // The force models' other spellings (`"center"`, `"elastic_patch[_profile]"`, ...).
        let aliases = pyo3::types::PyDict::new(m.py());
        for (alias, canonical) in model::FORCE.aliases {
            aliases.set_item(alias, canonical)?;
        }
        m.add("FORCE_MODEL_ALIASES", aliases)?;
        Ok(())
    }
}
