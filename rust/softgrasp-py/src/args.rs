//! The argument group the grasp bindings share (`grasp_wrenches`, `grasp_squeeze`,
//! `evaluate_grasps_into`, `min_friction_into`), passed as one tuple: the object, the
//! fingertip pressed `depth` into it, how its contacts push and how its patches are sampled,
//! converted once. The core checks every value; the poses, μ and each function's own options
//! are converted beside it.

use pyo3::prelude::*;
use softgrasp_core::fingertip::Fingertip;
use softgrasp_core::grasp::Grasp;
use softgrasp_core::grasp::batch::BatchSpec;
use softgrasp_core::model::Contact;
use softgrasp_core::object::Object;
use softgrasp_core::patch::PatchLayout;
use softgrasp_core::placement::TipPose;

use crate::convert::{count, name_arg, patch_layout, real};
use crate::grasp::{PyFingertip, PyObject3};
use crate::models;

/// `(obj, tip, depth, model, edges, rings, sectors)` of a grasp binding, converted.
pub struct GraspArgs<'a> {
    /// The object grasped.
    pub obj: &'a Object,
    /// The fingertip of every finger.
    pub tip: &'a Fingertip,
    /// Every fingertip's indentation into the object (length units).
    pub depth: f64,
    /// How each contact pushes: point, soft finger, set of cones or elastic patch.
    pub model: Contact,
    /// Friction-cone edges per contact point.
    pub edges: usize,
    /// The patch sampling (`rings` rings of `sectors` samples).
    pub layout: PatchLayout,
}

/// The group as the Python layer passes it, one tuple:
/// `(obj, tip, depth, model, edges, rings, sectors)`.
pub type GraspGroup<'py> = (
    Bound<'py, PyObject3>,
    Bound<'py, PyFingertip>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
);

impl<'a> GraspArgs<'a> {
    /// Converts the group from its Python tuple.
    pub fn parse(group: &'a GraspGroup<'_>) -> PyResult<Self> {
        let (obj, tip, depth, model, edges, rings, sectors) = group;
        Ok(Self {
            obj: obj.get().core(),
            tip: tip.get().core(),
            model: models::grasp(&name_arg(model, "model")?)?,
            edges: count(edges, "edges", 0)?,
            layout: patch_layout(rings, sectors)?,
            depth: real(depth, "depth")?,
        })
    }

    /// The grasp of the fingertip at `poses` (one per finger).
    pub fn grasp<'g>(&'g self, poses: &'g [TipPose]) -> Grasp<'g> {
        Grasp {
            object: self.obj,
            tip: self.tip,
            poses,
            depth: self.depth,
            layout: self.layout,
        }
    }

    /// The core's description of a batch of these grasps at friction `mu`, with or without ε.
    pub fn batch_spec(&self, mu: f64, epsilon: bool) -> BatchSpec {
        BatchSpec {
            model: self.model,
            mu,
            edges: self.edges,
            depth: self.depth,
            layout: self.layout,
            epsilon,
        }
    }
}
