//! Bindings of `softgrasp_core::patch`: planar and spatial contact patches.
//!
//! Each function returns a tuple `(points, normals, weights, size)` of numpy arrays
//! (`(n, 2)`/`(n, 3)`, `(n, 2)`/`(n, 3)`, `(n,)`) and the arc length or area; the Python
//! front (`softgrasp_rs.patch`) wraps it in a frozen dataclass. The GIL is released.

use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use softgrasp_core::PressureProfile;
use softgrasp_core::error::check_angle;
use softgrasp_core::patch::{
    self, PlanarPatch, SpatialPatch, cylinder_patch_extent as core_extent,
};

use crate::convert::{count, vectors};
use crate::errors::to_py_err;
use crate::models;

/// `(points, normals, weights, arc length or area)` as numpy arrays.
type PatchArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    f64,
);

/// A patch of either dimension as [`PatchArrays`].
trait IntoArrays {
    fn into_arrays(self, py: Python<'_>) -> PatchArrays<'_>;
}

impl IntoArrays for PlanarPatch {
    fn into_arrays(self, py: Python<'_>) -> PatchArrays<'_> {
        let (p, n) = (vectors(py, &self.points), vectors(py, &self.normals));
        (p, n, self.weights.into_pyarray(py), self.arc_length)
    }
}

impl IntoArrays for SpatialPatch {
    fn into_arrays(self, py: Python<'_>) -> PatchArrays<'_> {
        let (p, n) = (vectors(py, &self.points), vectors(py, &self.normals));
        (p, n, self.weights.into_pyarray(py), self.area)
    }
}

/// The patch `make` builds with the pressure profile named `profile`, run with the GIL
/// released, as numpy arrays.
fn patch_arrays<'py, P: IntoArrays + Send>(
    py: Python<'py>,
    profile: &str,
    make: impl FnOnce(PressureProfile) -> softgrasp_core::Result<P> + Send,
) -> PyResult<PatchArrays<'py>> {
    let profile = models::profile(profile)?;
    let p = py.detach(|| make(profile)).map_err(to_py_err)?;
    Ok(p.into_arrays(py))
}

/// The core's check of an angle in radians (the patch kernels take any finite θ; the API
/// refuses |θ| > 2π, most likely degrees).
fn angle(name: &'static str, value: f64) -> PyResult<()> {
    check_angle(name, value).map_err(to_py_err)
}

/// Planar patch of a disk fingertip pressed `depth` into a disk object (parry).
#[pyfunction]
#[pyo3(signature = (object_radius, finger_radius, theta, depth, n_points, profile = "uniform"))]
pub fn contact_patch_2d<'py>(
    py: Python<'py>,
    object_radius: f64,
    finger_radius: f64,
    theta: f64,
    depth: f64,
    n_points: &Bound<'_, PyAny>,
    profile: &str,
) -> PyResult<PatchArrays<'py>> {
    angle("theta", theta)?;
    let n_points = count(n_points, "n_points", 1)?;
    patch_arrays(py, profile, |prof| {
        patch::disk_patch_from_depth(object_radius, finger_radius, theta, depth, n_points, prof)
    })
}

/// Planar patch of given arc length on a disk.
#[pyfunction]
#[pyo3(signature = (object_radius, theta, arc_length, n_points, profile = "uniform"))]
pub fn contact_patch_arc<'py>(
    py: Python<'py>,
    object_radius: f64,
    theta: f64,
    arc_length: f64,
    n_points: &Bound<'_, PyAny>,
    profile: &str,
) -> PyResult<PatchArrays<'py>> {
    angle("theta", theta)?;
    let n_points = count(n_points, "n_points", 1)?;
    patch_arrays(py, profile, |prof| {
        patch::disk_patch_from_arc(object_radius, theta, arc_length, n_points, prof)
    })
}

/// Spherical-cap patch of a ball fingertip pressed into a sphere.
#[pyfunction]
#[pyo3(signature = (object_radius, finger_radius, theta, depth, rings, sectors, profile = "uniform"))]
#[allow(clippy::too_many_arguments)]
pub fn contact_patch_sphere<'py>(
    py: Python<'py>,
    object_radius: f64,
    finger_radius: f64,
    theta: f64,
    depth: f64,
    rings: &Bound<'_, PyAny>,
    sectors: &Bound<'_, PyAny>,
    profile: &str,
) -> PyResult<PatchArrays<'py>> {
    angle("theta", theta)?;
    let rings = count(rings, "rings", 0)?;
    let sectors = count(sectors, "sectors", 1)?;
    patch_arrays(py, profile, |prof| {
        let (big_r, r) = (object_radius, finger_radius);
        patch::sphere_patch_from_depth(big_r, r, theta, depth, rings, sectors, prof)
    })
}

/// Patch of a ball fingertip pressed into a cylinder's side (axis z, at mid-height).
#[pyfunction]
#[pyo3(signature = (
    object_radius, half_height, finger_radius, theta, depth, n_angle, n_axial, profile = "uniform"
))]
#[allow(clippy::too_many_arguments)]
pub fn contact_patch_cylinder<'py>(
    py: Python<'py>,
    object_radius: f64,
    half_height: f64,
    finger_radius: f64,
    theta: f64,
    depth: f64,
    n_angle: &Bound<'_, PyAny>,
    n_axial: &Bound<'_, PyAny>,
    profile: &str,
) -> PyResult<PatchArrays<'py>> {
    angle("theta", theta)?;
    let n_angle = count(n_angle, "n_angle", 1)?;
    let n_axial = count(n_axial, "n_axial", 1)?;
    patch_arrays(py, profile, |prof| {
        let (big_r, h, r) = (object_radius, half_height, finger_radius);
        patch::cylinder_patch_from_depth(big_r, h, r, theta, depth, n_angle, n_axial, prof)
    })
}

/// Closed-form `(half_angle, half_height)` of a ball fingertip's patch on a cylinder's side.
#[pyfunction]
pub fn cylinder_patch_extent(
    object_radius: f64,
    finger_radius: f64,
    depth: f64,
) -> PyResult<(f64, f64)> {
    let e = core_extent(object_radius, finger_radius, depth).map_err(to_py_err)?;
    Ok((e.half_angle, e.half_height))
}
