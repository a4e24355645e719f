//! Bindings of `softgrasp_core::patch`: planar and spatial contact patches.
//!
//! Each function returns a tuple `(points, normals, weights, size)` of numpy arrays
//! (`(n, 2)`/`(n, 3)`, `(n, 2)`/`(n, 3)`, `(n,)`) and the arc length or area; the Python
//! front (`softgrasp_rs.patch`) wraps it in a frozen dataclass. The GIL is released.

use nalgebra::{Vector2, Vector3};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use softgrasp_core::patch::{
    self, PlanarPatch, SpatialPatch, cylinder_patch_extent as core_extent,
};

use crate::convert::{self, count};
use softgrasp_core::error::check_angle;

use crate::errors::to_py_err;

/// `(points, normals, weights, arc length or area)` as numpy arrays.
type PatchArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    f64,
);

fn rows2<'py>(py: Python<'py>, v: &[Vector2<f64>]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = v.iter().flat_map(|p| [p.x, p.y]).collect();
    Array2::from_shape_vec((v.len(), 2), flat)
        .expect("n × 2")
        .into_pyarray(py)
}

fn rows3<'py>(py: Python<'py>, v: &[Vector3<f64>]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = v.iter().flat_map(|p| [p.x, p.y, p.z]).collect();
    Array2::from_shape_vec((v.len(), 3), flat)
        .expect("n × 3")
        .into_pyarray(py)
}

fn planar(py: Python<'_>, p: PlanarPatch) -> PatchArrays<'_> {
    let arc = p.arc_length;
    (
        rows2(py, &p.points),
        rows2(py, &p.normals),
        p.weights.into_pyarray(py),
        arc,
    )
}

fn spatial(py: Python<'_>, p: SpatialPatch) -> PatchArrays<'_> {
    let area = p.area;
    (
        rows3(py, &p.points),
        rows3(py, &p.normals),
        p.weights.into_pyarray(py),
        area,
    )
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
    let prof = convert::profile(profile)?;
    let p = py
        .detach(|| {
            patch::disk_patch_from_depth(object_radius, finger_radius, theta, depth, n_points, prof)
        })
        .map_err(to_py_err)?;
    Ok(planar(py, p))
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
    let prof = convert::profile(profile)?;
    let p = py
        .detach(|| patch::disk_patch_from_arc(object_radius, theta, arc_length, n_points, prof))
        .map_err(to_py_err)?;
    Ok(planar(py, p))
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
    let prof = convert::profile(profile)?;
    let p = py
        .detach(|| {
            patch::sphere_patch_from_depth(
                object_radius,
                finger_radius,
                theta,
                depth,
                rings,
                sectors,
                prof,
            )
        })
        .map_err(to_py_err)?;
    Ok(spatial(py, p))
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
    let prof = convert::profile(profile)?;
    let p = py
        .detach(|| {
            patch::cylinder_patch_from_depth(
                object_radius,
                half_height,
                finger_radius,
                theta,
                depth,
                n_angle,
                n_axial,
                prof,
            )
        })
        .map_err(to_py_err)?;
    Ok(spatial(py, p))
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
