//! Bindings of `softgrasp_core::{cone, wrench}`: friction-cone edges, the contact models of
//! Table 1 and set-of-cones wrench sets, as `(M, 3)` / `(M, 6)` float64 arrays. The GIL is
//! released during the work.

use nalgebra::{SVector, Vector2, Vector3};
use numpy::{PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;
use softgrasp_core::model::Contact;
use softgrasp_core::wrench::{
    contact_wrenches_planar, contact_wrenches_spatial, default_torque_scale, grasp_wrenches_planar,
    symmetric_grasp_planar,
};

use crate::convert::{Rows, count, point_rows, vectors};
use crate::errors::to_py_err;
use crate::models;

/// `(M, D)` array of the wrenches `build` writes with the GIL released, or the core's
/// ValueError naming `mu` if one overflowed.
fn wrench_array<'py, const D: usize>(
    py: Python<'py>,
    mu: f64,
    build: impl FnOnce(&mut Vec<SVector<f64, D>>) -> softgrasp_core::Result<()> + Send,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let w = py
        .detach(|| {
            let mut w = Vec::new();
            build(&mut w)?;
            let flat: Vec<f64> = w.iter().flat_map(|x| x.iter().copied()).collect();
            softgrasp_core::wrench::check_finite_wrenches(&flat, mu)?;
            Ok(w)
        })
        .map_err(to_py_err)?;
    Ok(vectors(py, &w))
}

/// The torque scale `L`: as given, or the core's default (the largest `|p − c|`).
fn torque_scale_or_default<const D: usize>(
    torque_scale: Option<f64>,
    points: &[SVector<f64, D>],
    centre: &SVector<f64, D>,
) -> PyResult<f64> {
    match torque_scale {
        Some(l) => Ok(l),
        None => {
            let flat: Vec<f64> = points.iter().flat_map(|p| p.iter().copied()).collect();
            default_torque_scale(&flat, D, centre.as_slice()).map_err(to_py_err)
        }
    }
}

/// Contacts `(points, normals)` as the Python layer passes them: two `(n, D)` arrays.
type Contacts<'py> = (PyReadonlyArray2<'py, f64>, PyReadonlyArray2<'py, f64>);

/// The checked points and normals of `contacts`.
fn rows<const D: usize>((points, normals): &Contacts<'_>) -> PyResult<Rows<D>> {
    point_rows(points, normals, None)
}

/// Planar primitive wrenches `(f_x, f_y, τ/L)` of `contacts`, the pair `(points, normals)`
/// (both `(n, 2)`, normals inward and unit), under contact model `model` (`torque_scale`
/// None: the largest `|p − c|`; `torsion` γ is checked, and does not enter planar wrenches).
#[pyfunction]
#[pyo3(signature = (contacts, mu, model, centre, torque_scale = None, torsion = 0.0))]
pub fn contact_wrenches_2d<'py>(
    py: Python<'py>,
    contacts: Contacts<'py>,
    mu: f64,
    model: &str,
    centre: (f64, f64),
    torque_scale: Option<f64>,
    torsion: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let k = models::point_contact(model, torsion)?;
    if !matches!(k.model, Contact::Frictionless | Contact::Point) {
        softgrasp_core::error::check_non_negative("torsion", torsion).map_err(to_py_err)?;
    }
    let k = models::point_contact(model, 0.0)?;
    let Rows {
        points: p,
        normals: n,
        ..
    } = rows::<2>(&contacts)?;
    let c = Vector2::new(centre.0, centre.1);
    let torque_scale = torque_scale_or_default(torque_scale, &p, &c)?;
    wrench_array(py, mu, |out| {
        out.reserve(p.len());
        for (pp, nn) in p.iter().zip(&n) {
            contact_wrenches_planar(pp, nn, k, mu, &c, torque_scale, out)?;
        }
        Ok(())
    })
}

/// Spatial primitive wrenches `(f, τ/L)` of `contacts`, the pair `(points, normals)` (both
/// `(n, 3)`, normals inward and unit), under contact model `model` (`edges` cone edges,
/// torsion coefficient γ).
#[pyfunction]
#[pyo3(signature = (contacts, mu, model, torsion, edges, centre, torque_scale = None))]
#[allow(clippy::too_many_arguments)]
pub fn contact_wrenches_3d<'py>(
    py: Python<'py>,
    contacts: Contacts<'py>,
    mu: f64,
    model: &str,
    torsion: f64,
    edges: &Bound<'_, PyAny>,
    centre: (f64, f64, f64),
    torque_scale: Option<f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let edges = count(edges, "edges", 1)?;
    let k = models::point_contact(model, torsion)?;
    let Rows {
        points: p,
        normals: n,
        ..
    } = rows::<3>(&contacts)?;
    let c = Vector3::new(centre.0, centre.1, centre.2);
    let torque_scale = torque_scale_or_default(torque_scale, &p, &c)?;
    // Sized before anything is allocated (edges × points could exceed memory).
    softgrasp_core::cone::check_cone_edge_count(edges).map_err(to_py_err)?;
    let n_wrenches =
        softgrasp_core::cone::check_wrench_count(p.len(), k.max_spatial_wrenches(edges))
            .map_err(to_py_err)?;
    wrench_array(py, mu, |out| {
        out.reserve(n_wrenches);
        for (pp, nn) in p.iter().zip(&n) {
            contact_wrenches_spatial(pp, nn, k, mu, edges, &c, torque_scale, out)?;
        }
        Ok(())
    })
}

/// Set-of-cones wrenches `(4·n_points, 3)` of the thesis's symmetric two-finger grasp.
#[pyfunction]
#[pyo3(signature = (object_radius, theta, arc_length, n_points, mu, torque_scale))]
pub fn symmetric_grasp_2d<'py>(
    py: Python<'py>,
    object_radius: f64,
    theta: f64,
    arc_length: f64,
    n_points: &Bound<'_, PyAny>,
    mu: f64,
    torque_scale: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n_points = count(n_points, "n_points", 1)?;
    wrench_array(py, mu, |w| {
        let (r, l) = (object_radius, torque_scale);
        symmetric_grasp_planar(r, theta, arc_length, n_points, mu, l, w)
    })
}

/// Planar primitive wrenches `(f_x, f_y, τ/L)` of the thesis's symmetric two-finger grasp of
/// a disk under grasp model `model` (see `softgrasp_core::wrench::grasp_wrenches_planar`).
#[pyfunction]
#[pyo3(signature = (model, object_radius, theta, arc_length, n_points, mu, torque_scale = None))]
#[allow(clippy::too_many_arguments)]
pub fn grasp_wrenches_2d<'py>(
    py: Python<'py>,
    model: &str,
    object_radius: f64,
    theta: f64,
    arc_length: f64,
    n_points: &Bound<'_, PyAny>,
    mu: f64,
    torque_scale: Option<f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let model = models::planar_grasp(model)?;
    let n_points = count(n_points, "n_points", 0)?; // the core checks the range
    wrench_array(py, mu, |w| {
        let (r, l) = (object_radius, torque_scale);
        grasp_wrenches_planar(model, r, theta, arc_length, n_points, mu, l, w)
    })
}

/// The two edges `[n + μt, n − μt]` of the planar Coulomb cone, `(2, 2)`.
#[pyfunction]
pub fn cone_edges_2d<'py>(
    py: Python<'py>,
    normal: (f64, f64),
    mu: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let e = softgrasp_core::wrench::planar_cone_edges_checked(Vector2::new(normal.0, normal.1), mu)
        .map_err(to_py_err)?;
    Ok(vectors(py, &e))
}

/// Edges of the linearised spatial Coulomb cone, `(m, 3)`.
#[pyfunction]
pub fn cone_edges_3d<'py>(
    py: Python<'py>,
    normal: (f64, f64, f64),
    mu: f64,
    edges: &Bound<'_, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let edges = count(edges, "edges", 1)?;
    let n = Vector3::new(normal.0, normal.1, normal.2);
    let e = softgrasp_core::cone::cone_edges(&n, mu, edges).map_err(to_py_err)?;
    Ok(vectors(py, &e))
}

/// A 3-vector as Python sees it.
type Triple = (f64, f64, f64);

/// Tangent basis `(t1, t2)` of a unit normal (the rule of `softgrasp_core::cone::tangent_basis`);
/// ValueError naming `normal` unless it is a finite unit vector (to 1e-6).
#[pyfunction]
pub fn tangent_basis(normal: Triple) -> PyResult<(Triple, Triple)> {
    let n = Vector3::new(normal.0, normal.1, normal.2);
    softgrasp_core::cone::check_unit_normal(&n).map_err(to_py_err)?;
    let (t1, t2) = softgrasp_core::cone::tangent_basis(&n);
    Ok(((t1.x, t1.y, t1.z), (t2.x, t2.y, t2.z)))
}
