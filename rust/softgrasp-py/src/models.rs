//! Every model and profile name the bindings accept, parsed by the core's name tables
//! ([`softgrasp_core::model`], [`softgrasp_core::profile::PROFILES`]): one call into the core
//! per concept, whose names, aliases and unknown-name errors are the core's.

use pyo3::prelude::*;
use softgrasp_core::equilibrium::ForceModel;
use softgrasp_core::model::{self, Cones, Contact};
use softgrasp_core::names::Names;
use softgrasp_core::profile::PROFILES;
use softgrasp_core::{PointContact, PressureProfile};

use crate::errors::to_py_err;

/// The value `table` gives `name`, or the core's error listing the allowed names.
fn parse<T: Copy + PartialEq>(table: &Names<T>, name: &str) -> PyResult<T> {
    table.parse(name).map_err(to_py_err)
}

/// A closed-form θ_max model (`"centre"`, `"top"`, `"bottom"`).
pub fn closed_form(name: &str) -> PyResult<Cones> {
    parse(&model::CLOSED_FORM, name)
}

/// A model of the squeeze-force bindings.
pub fn force(name: &str) -> PyResult<ForceModel> {
    parse(&model::FORCE, name)
}

/// A pressure profile (`"uniform"`, `"hertz"`, `"winkler"`).
pub fn profile(name: &str) -> PyResult<PressureProfile> {
    parse(&PROFILES, name)
}

/// How the contacts of a grasp on any object push (the grasp and batch bindings).
pub fn grasp(name: &str) -> PyResult<Contact> {
    parse(&model::GRASP, name)
}

/// A model of the thesis's planar two-finger grasp: which arc points carry cones, how they push.
pub fn planar_grasp(name: &str) -> PyResult<(Cones, Contact)> {
    parse(&model::PLANAR_GRASP, name)
}

/// A single-contact model of Table 1 with its torsion coefficient γ (checked by the core).
pub fn point_contact(name: &str, torsion: f64) -> PyResult<PointContact> {
    PointContact::from_name(name, torsion).map_err(to_py_err)
}
