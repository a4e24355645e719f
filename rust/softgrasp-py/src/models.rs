//! Every model and profile name the bindings accept, parsed into the core's enum by one call
//! into the core each: the names, and the allowed names in the error messages, are the core's.

use pyo3::prelude::*;
use softgrasp_core::equilibrium::ForceModel;
use softgrasp_core::grasp::GraspModel;
use softgrasp_core::wrench::{self, ContactKind};
use softgrasp_core::{ContactModel, PressureProfile};

use crate::errors::{to_py_err, value_error};

/// Names as a Python tuple literal, `('a', 'b', 'c')`: the allowed values of an error message,
/// formatted from the core's name list.
pub fn py_tuple(names: &[&str]) -> String {
    format!("('{}')", names.join("', '"))
}

/// `parsed`, or the ValueError "unknown {what} '{name}': expected one of ('a', 'b')".
fn known<T>(what: &str, name: &str, names: &[&str], parsed: Option<T>) -> PyResult<T> {
    parsed.ok_or_else(|| {
        value_error(format!(
            "unknown {what} '{name}': expected one of {}",
            py_tuple(names)
        ))
    })
}

/// A closed-form θ_max model (`"centre"`, `"top"`, `"bottom"`).
pub fn closed_form(name: &str) -> PyResult<ContactModel> {
    known(
        "model",
        name,
        &ContactModel::NAMES,
        ContactModel::parse(name),
    )
}

/// A force model of the squeeze-force bindings.
pub fn force(name: &str) -> PyResult<ForceModel> {
    known("model", name, &ForceModel::NAMES, ForceModel::parse(name))
}

/// A pressure profile (`"uniform"`, `"hertz"`, `"winkler"`).
pub fn profile(name: &str) -> PyResult<PressureProfile> {
    known(
        "profile",
        name,
        &PressureProfile::NAMES,
        PressureProfile::parse(name),
    )
}

/// How the contacts of a grasp on any object push (the grasp and batch bindings).
pub fn grasp(name: &str) -> PyResult<GraspModel> {
    GraspModel::parse(name).map_err(to_py_err)
}

/// A grasp model of the thesis's planar symmetric grasp.
pub fn planar_grasp(name: &str) -> PyResult<wrench::GraspModel> {
    wrench::GraspModel::parse(name).map_err(to_py_err)
}

/// A contact model of Table 1, with its torsion coefficient γ (checked by the core).
pub fn contact_kind(name: &str, torsion: f64) -> PyResult<ContactKind> {
    ContactKind::from_name(name, torsion).map_err(to_py_err)
}
