//! Bindings of `softgrasp_core::{object, fingertip, placement, patch::surface, grasp}`:
//! objects and fingertips as Python classes, patches and grasp wrenches on any object.
//!
//! Conversions only: numpy arrays to vectors and poses, names to enums, core errors to
//! Python exceptions. The GIL is released around the geometry.

use nalgebra::{Vector3, Vector6};
use numpy::ndarray::{Array1, Array2};
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyReadonlyArray2, PyReadonlyArray3, PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use softgrasp_core::fingertip::{Fingertip as CoreTip, TipShape};
use softgrasp_core::grasp::{self, Grasp, GraspModel};
use softgrasp_core::object::{Object as CoreObject, ObjectKind};
use softgrasp_core::patch::{PatchLayout, object_patch};
use softgrasp_core::placement::TipPose;

use crate::convert::{self, count};
use crate::errors::to_py_err;

fn vec3(name: &str, v: Vec<f64>) -> PyResult<Vector3<f64>> {
    match v.as_slice() {
        [x, y, z] => Ok(Vector3::new(*x, *y, *z)),
        _ => Err(PyValueError::new_err(format!(
            "{name} must have 3 components, got {}",
            v.len()
        ))),
    }
}

fn rows3(name: &str, a: &PyReadonlyArray2<'_, f64>) -> PyResult<Vec<Vector3<f64>>> {
    if a.shape()[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "{name} must have shape (n, 3), got {:?}",
            a.shape()
        )));
    }
    let a = a.as_array();
    Ok(a.rows()
        .into_iter()
        .map(|r| Vector3::new(r[0], r[1], r[2]))
        .collect())
}

fn array3<'py>(py: Python<'py>, v: &[Vector3<f64>]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = v.iter().flat_map(|p| [p.x, p.y, p.z]).collect();
    Array2::from_shape_vec((v.len(), 3), flat)
        .expect("n × 3")
        .into_pyarray(py)
}

fn wrench_array<'py>(py: Python<'py>, w: &[Vector6<f64>]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = w.iter().flat_map(|x| x.iter().copied()).collect();
    Array2::from_shape_vec((w.len(), 6), flat)
        .expect("m × 6")
        .into_pyarray(py)
}

/// Fingertip poses from a `(F, 4, 4)` float64 array.
fn poses(a: &PyReadonlyArray3<'_, f64>) -> PyResult<Vec<TipPose>> {
    let s = a.shape();
    if s[1] != 4 || s[2] != 4 {
        return Err(PyValueError::new_err(format!(
            "poses must have shape (F, 4, 4) (one 4 × 4 homogeneous transform per fingertip), \
             got {s:?}"
        )));
    }
    let a = a.as_array();
    (0..s[0])
        .map(|f| {
            let mut m = [0.0; 16];
            for (k, x) in m.iter_mut().enumerate() {
                *x = a[[f, k / 4, k % 4]];
            }
            TipPose::from_matrix(&m).map_err(to_py_err)
        })
        .collect()
}

fn layout(rings: &Bound<'_, PyAny>, sectors: &Bound<'_, PyAny>) -> PyResult<PatchLayout> {
    PatchLayout::new(count(rings, "rings", 0)?, count(sectors, "sectors", 0)?).map_err(to_py_err)
}

/// An object to grasp (a parry primitive or a triangle mesh) in its own frame.
#[pyclass(frozen, module = "softgrasp_rs._core", name = "Object")]
pub struct PyObject3 {
    inner: CoreObject,
    closed: Option<bool>,
    n_faces: Option<usize>,
    dropped_faces: usize,
}

impl PyObject3 {
    /// The core object.
    pub fn core(&self) -> &CoreObject {
        &self.inner
    }

    fn primitive(inner: CoreObject) -> Self {
        Self {
            inner,
            closed: None,
            n_faces: None,
            dropped_faces: 0,
        }
    }
}

#[pymethods]
impl PyObject3 {
    /// A ball of radius `radius` at the origin.
    #[staticmethod]
    fn sphere(radius: f64) -> PyResult<Self> {
        CoreObject::sphere(radius)
            .map(Self::primitive)
            .map_err(to_py_err)
    }

    /// A solid cylinder, axis z.
    #[staticmethod]
    fn cylinder(radius: f64, half_height: f64) -> PyResult<Self> {
        CoreObject::cylinder(radius, half_height)
            .map(Self::primitive)
            .map_err(to_py_err)
    }

    /// A box with half-extents `(a, b, c)`.
    #[staticmethod]
    #[pyo3(name = "box")]
    fn cuboid(half_extents: Vec<f64>) -> PyResult<Self> {
        let h = vec3("half_extents", half_extents)?;
        CoreObject::cuboid([h.x, h.y, h.z])
            .map(Self::primitive)
            .map_err(to_py_err)
    }

    /// A capsule around the segment `z ∈ [−half_height, half_height]`.
    #[staticmethod]
    fn capsule(radius: f64, half_height: f64) -> PyResult<Self> {
        CoreObject::capsule(radius, half_height)
            .map(Self::primitive)
            .map_err(to_py_err)
    }

    /// The convex hull of `(n, 3)` points.
    #[staticmethod]
    #[pyo3(signature = (points, centre = None))]
    fn convex_hull(points: PyReadonlyArray2<'_, f64>, centre: Option<Vec<f64>>) -> PyResult<Self> {
        let pts = rows3("points", &points)?;
        let c = centre.map(|c| vec3("centre", c)).transpose()?;
        CoreObject::convex_hull(&pts, c)
            .map(Self::primitive)
            .map_err(to_py_err)
    }

    /// A triangle mesh: `(V, 3)` float64 vertices, `(F, 3)` int64 faces.
    #[staticmethod]
    #[pyo3(signature = (vertices, faces, centre = None))]
    fn mesh(
        py: Python<'_>,
        vertices: PyReadonlyArray2<'_, f64>,
        faces: PyReadonlyArray2<'_, i64>,
        centre: Option<Vec<f64>>,
    ) -> PyResult<Self> {
        let v = rows3("vertices", &vertices)?;
        if faces.shape()[1] != 3 {
            return Err(PyValueError::new_err(format!(
                "faces must have shape (F, 3) (vertex indices of triangles), got {:?}",
                faces.shape()
            )));
        }
        let f: Vec<[i64; 3]> = faces
            .as_array()
            .rows()
            .into_iter()
            .map(|r| [r[0], r[1], r[2]])
            .collect();
        let c = centre.map(|c| vec3("centre", c)).transpose()?;
        let (inner, report) = py
            .detach(|| CoreObject::mesh(&v, &f, c))
            .map_err(to_py_err)?;
        Ok(Self {
            inner,
            closed: Some(report.closed),
            n_faces: Some(report.n_faces),
            dropped_faces: report.dropped_faces,
        })
    }

    /// `"sphere"`, `"cylinder"`, `"box"`, `"capsule"`, `"convex_hull"` or `"mesh"`.
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.kind().name()
    }

    /// The reference point of wrenches (the centre of mass when known).
    #[getter]
    fn centre<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from_iter(self.inner.centre().iter().copied()).into_pyarray(py)
    }

    /// The enclosed volume, or None (open mesh).
    #[getter]
    fn volume(&self) -> Option<f64> {
        self.inner.volume()
    }

    /// The characteristic length (largest distance from the centre to the surface).
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length()
    }

    /// For meshes: closed and consistently oriented; None for primitives.
    #[getter]
    fn closed(&self) -> Option<bool> {
        self.closed
    }

    /// For meshes: the number of faces kept; None for primitives.
    #[getter]
    fn n_faces(&self) -> Option<usize> {
        self.n_faces
    }

    /// For meshes: degenerate faces dropped.
    #[getter]
    fn dropped_faces(&self) -> usize {
        self.dropped_faces
    }

    fn __repr__(&self) -> String {
        let volume = self
            .inner
            .volume()
            .map_or("None".to_string(), |v| v.to_string());
        format!(
            "Object(kind={:?}, length={}, volume={volume})",
            self.inner.kind().name(),
            self.inner.length(),
        )
    }
}

/// A fingertip: ball, capsule or box pad, approaching along its +z axis.
#[pyclass(frozen, module = "softgrasp_rs._core", name = "Fingertip")]
pub struct PyFingertip {
    inner: CoreTip,
}

impl PyFingertip {
    /// The core fingertip.
    pub fn core(&self) -> &CoreTip {
        &self.inner
    }
}

#[pymethods]
impl PyFingertip {
    /// A ball fingertip.
    #[staticmethod]
    #[pyo3(signature = (radius, profile = "uniform"))]
    fn ball(radius: f64, profile: &str) -> PyResult<Self> {
        let inner = CoreTip::ball(radius, convert::profile(profile)?).map_err(to_py_err)?;
        Ok(Self { inner })
    }

    /// A capsule fingertip around its x axis.
    #[staticmethod]
    #[pyo3(signature = (radius, half_length, profile = "uniform"))]
    fn capsule(radius: f64, half_length: f64, profile: &str) -> PyResult<Self> {
        let inner =
            CoreTip::capsule(radius, half_length, convert::profile(profile)?).map_err(to_py_err)?;
        Ok(Self { inner })
    }

    /// A box pad; its contact face is `z = +c`.
    #[staticmethod]
    #[pyo3(name = "box", signature = (half_extents, profile = "uniform"))]
    fn cuboid(half_extents: Vec<f64>, profile: &str) -> PyResult<Self> {
        let h = vec3("half_extents", half_extents)?;
        let inner =
            CoreTip::cuboid([h.x, h.y, h.z], convert::profile(profile)?).map_err(to_py_err)?;
        Ok(Self { inner })
    }

    /// `"ball"`, `"capsule"` or `"box"`.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner.tip_shape() {
            TipShape::Ball { .. } => "ball",
            TipShape::Capsule { .. } => "capsule",
            TipShape::Box { .. } => "box",
        }
    }

    /// The pressure profile's name.
    #[getter]
    fn profile(&self) -> &'static str {
        self.inner.profile().name()
    }

    /// Thickness along the approach axis (an indentation must be smaller).
    #[getter]
    fn thickness(&self) -> f64 {
        self.inner.thickness()
    }

    fn __repr__(&self) -> String {
        format!(
            "Fingertip({:?}, profile={:?})",
            self.inner.tip_shape(),
            self.profile()
        )
    }
}

/// `(points, normals, weights, area, contact_point, contact_normal, pressed_pose)`.
type ObjectPatchArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    f64,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray2<f64>>,
);

/// The patch of a fingertip at `pose` (4 × 4) pressed `depth` into an object.
#[pyfunction]
#[pyo3(signature = (obj, tip, pose, depth, rings, sectors))]
pub fn contact_patch<'py>(
    py: Python<'py>,
    obj: &PyObject3,
    tip: &PyFingertip,
    pose: PyReadonlyArray3<'_, f64>,
    depth: f64,
    rings: &Bound<'_, PyAny>,
    sectors: &Bound<'_, PyAny>,
) -> PyResult<ObjectPatchArrays<'py>> {
    let l = layout(rings, sectors)?;
    let ps = poses(&pose)?;
    let [p] = ps.as_slice() else {
        return Err(PyValueError::new_err("pose must be one 4 × 4 transform"));
    };
    let p = *p;
    let patch = py
        .detach(|| object_patch(&obj.inner, &tip.inner, &p, depth, l))
        .map_err(to_py_err)?;
    let v = |x: Vector3<f64>| Array1::from_iter(x.iter().copied()).into_pyarray(py);
    let mut m = Array2::<f64>::eye(4);
    for i in 0..3 {
        for j in 0..3 {
            m[[i, j]] = patch.pressed.rotation[(i, j)];
        }
        m[[i, 3]] = patch.pressed.translation[i];
    }
    Ok((
        array3(py, &patch.patch.points),
        array3(py, &patch.patch.normals),
        patch.patch.weights.clone().into_pyarray(py),
        patch.patch.area,
        v(patch.touch.point),
        v(patch.touch.normal),
        m.into_pyarray(py),
    ))
}

#[allow(clippy::too_many_arguments)]
fn grasp_of<'a>(
    obj: &'a PyObject3,
    tip: &'a PyFingertip,
    poses: &'a [TipPose],
    depth: f64,
    layout: PatchLayout,
) -> Grasp<'a> {
    Grasp {
        object: &obj.inner,
        tip: &tip.inner,
        poses,
        depth,
        layout,
    }
}

fn model(name: &str) -> PyResult<GraspModel> {
    GraspModel::parse(name).map_err(to_py_err)
}

/// Primitive wrenches `(M, 6)` of a grasp of `F` fingertips (`poses` `(F, 4, 4)`).
#[pyfunction]
#[pyo3(signature = (obj, tip, poses, depth, mu, model, edges, rings, sectors, torque_scale = None))]
#[allow(clippy::too_many_arguments)]
pub fn grasp_wrenches<'py>(
    py: Python<'py>,
    obj: &PyObject3,
    tip: &PyFingertip,
    poses: PyReadonlyArray3<'_, f64>,
    depth: f64,
    mu: f64,
    model: &str,
    edges: &Bound<'_, PyAny>,
    rings: &Bound<'_, PyAny>,
    sectors: &Bound<'_, PyAny>,
    torque_scale: Option<f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = self::model(model)?;
    let edges = count(edges, "edges", 0)?;
    let l = layout(rings, sectors)?;
    let ps = self::poses(&poses)?;
    let g = grasp_of(obj, tip, &ps, depth, l);
    let w = py
        .detach(|| grasp::grasp_wrenches(&g, mu, m, edges, torque_scale))
        .map_err(to_py_err)?;
    Ok(wrench_array(py, &w))
}

/// The least-squeeze normal forces of a grasp under `load` (force, torque about the centre):
/// `(total, per_finger)`, or None when nothing balances it.
#[pyfunction]
#[pyo3(signature = (obj, tip, poses, depth, mu, model, edges, rings, sectors, load))]
#[allow(clippy::too_many_arguments)]
pub fn grasp_squeeze<'py>(
    py: Python<'py>,
    obj: &PyObject3,
    tip: &PyFingertip,
    poses: PyReadonlyArray3<'_, f64>,
    depth: f64,
    mu: f64,
    model: &str,
    edges: &Bound<'_, PyAny>,
    rings: &Bound<'_, PyAny>,
    sectors: &Bound<'_, PyAny>,
    load: Vec<f64>,
) -> PyResult<Option<(f64, Bound<'py, PyArray1<f64>>)>> {
    let m = self::model(model)?;
    let edges = count(edges, "edges", 0)?;
    let l = layout(rings, sectors)?;
    let ps = self::poses(&poses)?;
    let load: [f64; 6] = load.try_into().map_err(|v: Vec<f64>| {
        PyValueError::new_err(format!(
            "load must have 6 components (force, torque), got {}",
            v.len()
        ))
    })?;
    let g = grasp_of(obj, tip, &ps, depth, l);
    let f = py
        .detach(|| grasp::squeeze_forces(&g, mu, m, edges, &Vector6::from(load)))
        .map_err(to_py_err)?;
    Ok(f.map(|f| (f.total, f.per_finger.into_pyarray(py))))
}

/// `(points, normals, hit)` of [`cast_rays`].
type RayHits<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<bool>>,
);

/// First hits of rays on an object: `(points (n, 3), normals (n, 3) into the object, hit (n,))`
/// for `origins` and unit `directions` `(n, 3)`; rows that miss are NaN.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn cast_rays<'py>(
    py: Python<'py>,
    obj: &PyObject3,
    origins: PyReadonlyArray2<'_, f64>,
    directions: PyReadonlyArray2<'_, f64>,
) -> PyResult<RayHits<'py>> {
    let o = rows3("origins", &origins)?;
    let d = rows3("directions", &directions)?;
    if o.len() != d.len() {
        return Err(PyValueError::new_err(format!(
            "origins and directions must have the same length, got {} and {}",
            o.len(),
            d.len()
        )));
    }
    if let Some(i) = o
        .iter()
        .chain(&d)
        .position(|v| !v.iter().all(|x| x.is_finite()))
    {
        return Err(PyValueError::new_err(format!(
            "origins and directions must be finite (row {})",
            i % o.len().max(1)
        )));
    }
    let reach = |p: &Vector3<f64>| (p - obj.inner.centre()).norm() + 2.0 * obj.inner.length();
    let hits: Vec<Option<(Vector3<f64>, Vector3<f64>)>> = py.detach(|| {
        o.iter()
            .zip(&d)
            .map(|(p, v)| {
                let n = v.norm();
                (n > 0.0)
                    .then(|| obj.inner.cast_ray(p, &(v / n), reach(p)))
                    .flatten()
            })
            .collect()
    });
    let nan = Vector3::repeat(f64::NAN);
    let pts: Vec<_> = hits.iter().map(|h| h.map_or(nan, |x| x.0)).collect();
    let ns: Vec<_> = hits.iter().map(|h| h.map_or(nan, |x| x.1)).collect();
    let hit: Vec<bool> = hits.iter().map(Option::is_some).collect();
    Ok((array3(py, &pts), array3(py, &ns), hit.into_pyarray(py)))
}

/// `(rings, sectors)` of the largest layout with at most `max_points` samples.
#[pyfunction]
pub fn patch_layout(max_points: &Bound<'_, PyAny>) -> PyResult<(usize, usize)> {
    let l = PatchLayout::from_max_points(count(max_points, "max_points", 0)?).map_err(to_py_err)?;
    Ok((l.rings, l.sectors))
}

/// The names of the object kinds (for documentation and checks).
pub fn object_kind_names() -> Vec<&'static str> {
    [
        ObjectKind::Sphere,
        ObjectKind::Cylinder,
        ObjectKind::Box,
        ObjectKind::Capsule,
        ObjectKind::ConvexHull,
        ObjectKind::Mesh,
    ]
    .map(ObjectKind::name)
    .to_vec()
}
