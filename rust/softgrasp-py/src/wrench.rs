//! Bindings of `softgrasp_core::{cone, wrench}`: friction-cone edges, the contact models of
//! Table 1 and set-of-cones wrench sets, as `(M, 3)` / `(M, 6)` float64 arrays. The GIL is
//! released during the work.

use nalgebra::{Vector2, Vector3, Vector6};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;
use softgrasp_core::model::{Contact, PLANAR_GRASP};
use softgrasp_core::wrench::{
    PointContact, contact_wrenches_planar, contact_wrenches_spatial, default_torque_scale,
    grasp_wrenches_planar, symmetric_grasp_planar,
};

use crate::convert::{as_rows, count, same_len};
use crate::errors::to_py_err;

fn kind(name: &str, torsion: f64) -> PyResult<PointContact> {
    PointContact::from_name(name, torsion).map_err(to_py_err)
}

/// Checks that the flat `(n, dim)` rows of points and normals hold as many rows.
fn same_rows(p: &[f64], n: &[f64], dim: usize) -> PyResult<()> {
    same_len(
        "number of rows",
        &[("points", p.len() / dim), ("normals", n.len() / dim)],
    )
}

fn pack<const D: usize>(py: Python<'_>, flat: Vec<f64>) -> Bound<'_, PyArray2<f64>> {
    let m = flat.len() / D;
    Array2::from_shape_vec((m, D), flat)
        .expect("m × D")
        .into_pyarray(py)
}

/// The torque scale `L`: as given, or the core's default (the largest `|p − c|`).
fn torque_scale_or_default(
    torque_scale: Option<f64>,
    p: &[f64],
    dim: usize,
    c: &[f64],
) -> PyResult<f64> {
    match torque_scale {
        Some(l) => Ok(l),
        None => default_torque_scale(p, dim, c).map_err(to_py_err),
    }
}

/// Planar primitive wrenches `(f_x, f_y, τ/L)` of contacts at `points` with inward unit
/// `normals` (both `(n, 2)`) under contact model `model` (`torque_scale` None: the largest
/// `|p − c|`; `torsion` γ is checked, and does not enter planar wrenches).
#[pyfunction]
#[pyo3(signature = (points, normals, mu, model, centre, torque_scale = None, torsion = 0.0))]
#[allow(clippy::too_many_arguments)]
pub fn contact_wrenches_2d<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    normals: PyReadonlyArray2<'py, f64>,
    mu: f64,
    model: &str,
    centre: (f64, f64),
    torque_scale: Option<f64>,
    torsion: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let k = kind(model, torsion)?;
    if !matches!(k.model, Contact::Frictionless | Contact::Point) {
        softgrasp_core::error::check_non_negative("torsion", torsion).map_err(to_py_err)?;
    }
    let k = kind(model, 0.0)?;
    let (p, n) = (
        as_rows("points", &points, 2)?,
        as_rows("normals", &normals, 2)?,
    );
    same_rows(p, n, 2)?;
    let torque_scale = torque_scale_or_default(torque_scale, p, 2, &[centre.0, centre.1])?;
    let c = Vector2::new(centre.0, centre.1);
    let out = py
        .detach(|| {
            let mut out: Vec<Vector3<f64>> = Vec::with_capacity(p.len());
            for (pp, nn) in p.chunks_exact(2).zip(n.chunks_exact(2)) {
                let (pp, nn) = (Vector2::new(pp[0], pp[1]), Vector2::new(nn[0], nn[1]));
                contact_wrenches_planar(&pp, &nn, k, mu, &c, torque_scale, &mut out)?;
            }
            Ok(out
                .iter()
                .flat_map(|w| [w.x, w.y, w.z])
                .collect::<Vec<f64>>())
        })
        .map_err(to_py_err)?;
    let out = finite_wrenches(out, mu)?;
    Ok(pack::<3>(py, out))
}

/// Spatial primitive wrenches `(f, τ/L)` of contacts at `points` with inward unit `normals`
/// (both `(n, 3)`) under contact model `model` (`edges` cone edges, torsion coefficient γ).
#[pyfunction]
#[pyo3(signature = (points, normals, mu, model, torsion, edges, centre, torque_scale = None))]
#[allow(clippy::too_many_arguments)]
pub fn contact_wrenches_3d<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    normals: PyReadonlyArray2<'py, f64>,
    mu: f64,
    model: &str,
    torsion: f64,
    edges: &Bound<'_, PyAny>,
    centre: (f64, f64, f64),
    torque_scale: Option<f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let edges = count(edges, "edges", 1)?;
    let k = kind(model, torsion)?;
    let (p, n) = (
        as_rows("points", &points, 3)?,
        as_rows("normals", &normals, 3)?,
    );
    same_rows(p, n, 3)?;
    let torque_scale =
        torque_scale_or_default(torque_scale, p, 3, &[centre.0, centre.1, centre.2])?;
    let c = Vector3::new(centre.0, centre.1, centre.2);
    // Sized before anything is allocated (edges × points could exceed memory).
    softgrasp_core::cone::check_cone_edge_count(edges).map_err(to_py_err)?;
    let n_wrenches =
        softgrasp_core::cone::check_wrench_count(p.len() / 3, k.max_spatial_wrenches(edges))
            .map_err(to_py_err)?;
    let out = py
        .detach(|| {
            let mut out: Vec<Vector6<f64>> = Vec::with_capacity(n_wrenches);
            for (pp, nn) in p.chunks_exact(3).zip(n.chunks_exact(3)) {
                let pp = Vector3::new(pp[0], pp[1], pp[2]);
                let nn = Vector3::new(nn[0], nn[1], nn[2]);
                contact_wrenches_spatial(&pp, &nn, k, mu, edges, &c, torque_scale, &mut out)?;
            }
            Ok(out
                .iter()
                .flat_map(|w| w.iter().copied().collect::<Vec<f64>>())
                .collect::<Vec<f64>>())
        })
        .map_err(to_py_err)?;
    let out = finite_wrenches(out, mu)?;
    Ok(pack::<6>(py, out))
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
    let out = py
        .detach(|| {
            let mut w = Vec::new();
            symmetric_grasp_planar(
                object_radius,
                theta,
                arc_length,
                n_points,
                mu,
                torque_scale,
                &mut w,
            )?;
            Ok(w.iter().flat_map(|w| [w.x, w.y, w.z]).collect::<Vec<f64>>())
        })
        .map_err(to_py_err)?;
    let out = finite_wrenches(out, mu)?;
    Ok(pack::<3>(py, out))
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
    let model = PLANAR_GRASP.parse(model).map_err(to_py_err)?;
    let n_points = count(n_points, "n_points", 0)?; // the core checks the range
    let out = py
        .detach(|| {
            let mut w = Vec::new();
            grasp_wrenches_planar(
                model,
                object_radius,
                theta,
                arc_length,
                n_points,
                mu,
                torque_scale,
                &mut w,
            )?;
            Ok(w.iter().flat_map(|w| [w.x, w.y, w.z]).collect::<Vec<f64>>())
        })
        .map_err(to_py_err)?;
    let out = finite_wrenches(out, mu)?;
    Ok(pack::<3>(py, out))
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
    Ok(pack::<2>(py, e.iter().flat_map(|f| [f.x, f.y]).collect()))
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
    Ok(pack::<3>(
        py,
        e.iter().flat_map(|f| [f.x, f.y, f.z]).collect(),
    ))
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

/// `flat`, or the core's ValueError naming `mu` if a wrench overflowed.
fn finite_wrenches(flat: Vec<f64>, mu: f64) -> PyResult<Vec<f64>> {
    softgrasp_core::wrench::check_finite_wrenches(&flat, mu).map_err(to_py_err)?;
    Ok(flat)
}
