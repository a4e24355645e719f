//! Bindings of `softgrasp_core::{object, fingertip, placement, patch::surface, grasp}`:
//! objects and fingertips as Python classes, patches and grasp wrenches on any object.
//!
//! Conversions only: numpy arrays to vectors and poses, names to enums, core errors to
//! Python exceptions. The classes check their own arguments and pickle by their
//! constructors' arguments, so the Python layer only re-exports them. The GIL is released
//! around the geometry.

use nalgebra::{Vector3, Vector6};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayDyn};
use pyo3::exceptions::PyImportError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use softgrasp_core::fingertip::{Fingertip as CoreTip, TipShape};
use softgrasp_core::grasp;
use softgrasp_core::object::{Object as CoreObject, ObjectKind};
use softgrasp_core::patch::{PatchLayout, object_patch};

use crate::args::{GraspArgs, GraspGroup};
use crate::convert::{self, count, real};
use crate::errors::{to_py_err, type_error, value_error};

fn vector<'py>(py: Python<'py>, v: &Vector3<f64>) -> Bound<'py, PyArray1<f64>> {
    Array1::from_iter(v.iter().copied()).into_pyarray(py)
}

fn index_array<'py>(py: Python<'py>, f: &[[i64; 3]]) -> Bound<'py, PyArray2<i64>> {
    let flat: Vec<i64> = f.iter().flatten().copied().collect();
    Array2::from_shape_vec((f.len(), 3), flat)
        .expect("F × 3")
        .into_pyarray(py)
}

fn optional_vec3(ob: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Option<Vector3<f64>>> {
    ob.filter(|c| !c.is_none())
        .map(|c| convert::vec3(c, name))
        .transpose()
}

/// `(vertices (V, 3), faces (F, 3))` of a mesh object.
type MeshArrays<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<i64>>);

/// How an object was built: its constructor's checked arguments, from which pickling
/// rebuilds it (for Dask workers and multiprocessing).
enum Recipe {
    Sphere(f64),
    Cylinder(f64, f64),
    Box(Vector3<f64>),
    Capsule(f64, f64),
    ConvexHull(Vec<Vector3<f64>>, Option<Vector3<f64>>),
    Mesh(Vec<Vector3<f64>>, Vec<[i64; 3]>, Option<Vector3<f64>>),
}

/// An object to grasp (a parry primitive or a triangle mesh) in its own frame; its
/// constructors check their arguments, and it pickles by its constructor's arguments.
#[pyclass(frozen, module = "softgrasp_rs._core", name = "Object")]
pub struct PyObject3 {
    inner: CoreObject,
    closed: Option<bool>,
    n_faces: Option<usize>,
    dropped_faces: usize,
    recipe: Recipe,
}

impl PyObject3 {
    /// The core object.
    pub fn core(&self) -> &CoreObject {
        &self.inner
    }

    /// A primitive of a radius and a half-height (a cylinder or a capsule).
    fn round(
        radius: &Bound<'_, PyAny>,
        half_height: &Bound<'_, PyAny>,
        build: fn(f64, f64) -> softgrasp_core::Result<CoreObject>,
        recipe: fn(f64, f64) -> Recipe,
    ) -> PyResult<Self> {
        let (r, h) = (real(radius, "radius")?, real(half_height, "half_height")?);
        let inner = build(r, h).map_err(to_py_err)?;
        Ok(Self::primitive(inner, recipe(r, h)))
    }

    fn primitive(inner: CoreObject, recipe: Recipe) -> Self {
        Self {
            inner,
            closed: None,
            n_faces: None,
            dropped_faces: 0,
            recipe,
        }
    }

    fn build_mesh(
        py: Python<'_>,
        v: Vec<Vector3<f64>>,
        f: Vec<[i64; 3]>,
        c: Option<Vector3<f64>>,
    ) -> PyResult<Self> {
        let (inner, report) = py
            .detach(|| CoreObject::mesh(&v, &f, c))
            .map_err(to_py_err)?;
        Ok(Self {
            inner,
            closed: Some(report.closed),
            n_faces: Some(report.n_faces),
            dropped_faces: report.dropped_faces,
            recipe: Recipe::Mesh(v, f, c),
        })
    }
}

#[pymethods]
impl PyObject3 {
    #[new]
    #[pyo3(signature = (*_args, **_kwargs))]
    fn new(_args: &Bound<'_, PyTuple>, _kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        Err(type_error(
            "use Object.sphere(...), Object.from_mesh(...), ... to build one",
        ))
    }

    /// A ball of radius `radius` at the origin.
    #[staticmethod]
    fn sphere(radius: &Bound<'_, PyAny>) -> PyResult<Self> {
        let r = real(radius, "radius")?;
        let inner = CoreObject::sphere(r).map_err(to_py_err)?;
        Ok(Self::primitive(inner, Recipe::Sphere(r)))
    }

    /// A solid cylinder, axis z.
    #[staticmethod]
    fn cylinder(radius: &Bound<'_, PyAny>, half_height: &Bound<'_, PyAny>) -> PyResult<Self> {
        Self::round(radius, half_height, CoreObject::cylinder, Recipe::Cylinder)
    }

    /// A box with half-extents `(a, b, c)`.
    #[staticmethod]
    #[pyo3(name = "box")]
    fn cuboid(half_extents: &Bound<'_, PyAny>) -> PyResult<Self> {
        let h = convert::vec3(half_extents, "half_extents")?;
        let inner = CoreObject::cuboid([h.x, h.y, h.z]).map_err(to_py_err)?;
        Ok(Self::primitive(inner, Recipe::Box(h)))
    }

    /// A capsule around the segment `z ∈ [−half_height, half_height]`.
    #[staticmethod]
    fn capsule(radius: &Bound<'_, PyAny>, half_height: &Bound<'_, PyAny>) -> PyResult<Self> {
        Self::round(radius, half_height, CoreObject::capsule, Recipe::Capsule)
    }

    /// The convex hull of `(n, 3)` points.
    #[staticmethod]
    #[pyo3(signature = (points, centre = None))]
    fn convex_hull(points: &Bound<'_, PyAny>, centre: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let pts = convert::rows3(points, "points")?;
        let c = optional_vec3(centre, "centre")?;
        let inner = CoreObject::convex_hull(&pts, c).map_err(to_py_err)?;
        Ok(Self::primitive(inner, Recipe::ConvexHull(pts, c)))
    }

    /// A triangle mesh: `(V, 3)` vertices, `(F, 3)` integer faces.
    #[staticmethod]
    #[pyo3(signature = (vertices, faces, centre = None))]
    fn from_mesh(
        py: Python<'_>,
        vertices: &Bound<'_, PyAny>,
        faces: &Bound<'_, PyAny>,
        centre: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let v = convert::rows3(vertices, "vertices")?;
        let f = convert::index_rows(faces, "faces")?;
        let c = optional_vec3(centre, "centre")?;
        Self::build_mesh(py, v, f, c)
    }

    /// A mesh object from anything with `vertices` and `faces` (a `trimesh.Trimesh`).
    #[staticmethod]
    #[pyo3(signature = (mesh, *, centre = None))]
    fn from_trimesh(
        py: Python<'_>,
        mesh: &Bound<'_, PyAny>,
        centre: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        if !(mesh.hasattr("vertices")? && mesh.hasattr("faces")?) {
            return Err(type_error(format!(
                "expected a trimesh.Trimesh, got {}",
                mesh.get_type().name()?
            )));
        }
        Self::from_mesh(
            py,
            &mesh.getattr("vertices")?,
            &mesh.getattr("faces")?,
            centre,
        )
    }

    /// A mesh file loaded with trimesh, its vertices scaled by `scale`.
    #[staticmethod]
    #[pyo3(signature = (path, *, scale = None, centre = None))]
    fn from_file(
        py: Python<'_>,
        path: &Bound<'_, PyAny>,
        scale: Option<&Bound<'_, PyAny>>,
        centre: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let scale = scale.map(|s| real(s, "scale")).transpose()?.unwrap_or(1.0);
        let trimesh = py.import("trimesh").map_err(|e| {
            PyImportError::new_err(format!(
                "Object.from_file needs trimesh: pip install 'softgrasp_rs[mesh]' ({e})"
            ))
        })?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("force", "mesh")?;
        let mesh = trimesh.call_method("load", (path,), Some(&kwargs))?;
        let v = convert::float_array(&mesh.getattr("vertices")?, "vertices")?;
        let scaled = v.call_method1("__mul__", (scale,))?;
        Self::from_mesh(py, &scaled, &mesh.getattr("faces")?, centre)
    }

    /// `(constructor, arguments)`: pickles rebuild the object from what built it.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let cls = py.get_type::<Self>();
        let c = |c: &Option<Vector3<f64>>| c.map(|c| vector(py, &c));
        let (name, args) = match &self.recipe {
            Recipe::Sphere(r) => ("sphere", (r,).into_pyobject(py)?),
            Recipe::Cylinder(r, h) => ("cylinder", (r, h).into_pyobject(py)?),
            Recipe::Box(h) => ("box", (vector(py, h),).into_pyobject(py)?),
            Recipe::Capsule(r, h) => ("capsule", (r, h).into_pyobject(py)?),
            Recipe::ConvexHull(p, centre) => (
                "convex_hull",
                (convert::vectors(py, p), c(centre)).into_pyobject(py)?,
            ),
            Recipe::Mesh(v, f, centre) => (
                "from_mesh",
                (convert::vectors(py, v), index_array(py, f), c(centre)).into_pyobject(py)?,
            ),
        };
        Ok((cls.getattr(name)?, args))
    }

    /// The `(vertices, faces)` a mesh object was built from; None for other kinds.
    #[getter(mesh)]
    fn mesh_arrays<'py>(&self, py: Python<'py>) -> Option<MeshArrays<'py>> {
        match &self.recipe {
            Recipe::Mesh(v, f, _) => Some((convert::vectors(py, v), index_array(py, f))),
            _ => None,
        }
    }

    /// The object itself: the handle the former Python wrapper kept (`obj._core`), for
    /// callers that still unwrap it.
    #[getter(_core)]
    fn core_handle(slf: Py<Self>) -> Py<Self> {
        slf
    }

    /// `"sphere"`, `"cylinder"`, `"box"`, `"capsule"`, `"convex_hull"` or `"mesh"`.
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.kind().name()
    }

    /// The reference point of wrenches (the centre of mass when known).
    #[getter]
    fn centre<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.inner.centre())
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

/// A fingertip: ball, capsule or box pad, approaching along its +z axis; it pickles by its
/// shape and profile.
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
    #[new]
    #[pyo3(signature = (*_args, **_kwargs))]
    fn new(_args: &Bound<'_, PyTuple>, _kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        Err(type_error(
            "use Fingertip.ball(...), .capsule(...) or .box(...) to build one",
        ))
    }

    /// A ball fingertip.
    #[staticmethod]
    #[pyo3(signature = (radius, profile = None))]
    fn ball(radius: &Bound<'_, PyAny>, profile: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let p = convert::profile_arg(profile)?;
        let inner = CoreTip::ball(real(radius, "radius")?, p).map_err(to_py_err)?;
        Ok(Self { inner })
    }

    /// A capsule fingertip around its x axis.
    #[staticmethod]
    #[pyo3(signature = (radius, half_length, profile = None))]
    fn capsule(
        radius: &Bound<'_, PyAny>,
        half_length: &Bound<'_, PyAny>,
        profile: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let (r, h) = (real(radius, "radius")?, real(half_length, "half_length")?);
        let inner = CoreTip::capsule(r, h, convert::profile_arg(profile)?).map_err(to_py_err)?;
        Ok(Self { inner })
    }

    /// A box pad; its contact face is `z = +c`.
    #[staticmethod]
    #[pyo3(name = "box", signature = (half_extents, profile = None))]
    fn cuboid(
        half_extents: &Bound<'_, PyAny>,
        profile: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let h = convert::vec3(half_extents, "half_extents")?;
        let inner =
            CoreTip::cuboid([h.x, h.y, h.z], convert::profile_arg(profile)?).map_err(to_py_err)?;
        Ok(Self { inner })
    }

    /// `(constructor, arguments)`: pickles rebuild the fingertip from its shape and profile.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let cls = py.get_type::<Self>();
        let profile = self.inner.profile().name();
        let (name, args) = match self.inner.tip_shape() {
            TipShape::Ball { radius } => ("ball", (radius, profile).into_pyobject(py)?),
            TipShape::Capsule {
                radius,
                half_length,
            } => ("capsule", (radius, half_length, profile).into_pyobject(py)?),
            TipShape::Box { half_extents } => {
                ("box", (half_extents.to_vec(), profile).into_pyobject(py)?)
            }
        };
        Ok((cls.getattr(name)?, args))
    }

    /// The fingertip itself: the handle the former Python wrapper kept (`tip._core`).
    #[getter(_core)]
    fn core_handle(slf: Py<Self>) -> Py<Self> {
        slf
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
    pose: &Bound<'py, PyAny>,
    depth: &Bound<'_, PyAny>,
    rings: &Bound<'_, PyAny>,
    sectors: &Bound<'_, PyAny>,
) -> PyResult<ObjectPatchArrays<'py>> {
    let l = convert::patch_layout(rings, sectors)?;
    let ps = convert::poses(pose, "pose")?;
    let [p] = ps.as_slice() else {
        return Err(value_error(format!(
            "pose must be one 4 × 4 transform, got {}",
            ps.len()
        )));
    };
    let (p, depth) = (*p, real(depth, "depth")?);
    let patch = py
        .detach(|| object_patch(&obj.inner, &tip.inner, &p, depth, l))
        .map_err(to_py_err)?;
    let mut m = Array2::<f64>::eye(4);
    for i in 0..3 {
        for j in 0..3 {
            m[[i, j]] = patch.pressed.rotation[(i, j)];
        }
        m[[i, 3]] = patch.pressed.translation[i];
    }
    Ok((
        convert::vectors(py, &patch.patch.points),
        convert::vectors(py, &patch.patch.normals),
        patch.patch.weights.clone().into_pyarray(py),
        patch.patch.area,
        vector(py, &patch.touch.point),
        vector(py, &patch.touch.normal),
        m.into_pyarray(py),
    ))
}

/// Primitive wrenches `(M, 6)` of a grasp of `F` fingertips (`poses` `(F, 4, 4)`).
#[pyfunction]
#[pyo3(signature = (grasp, poses, mu, torque_scale = None))]
pub fn grasp_wrenches<'py>(
    py: Python<'py>,
    grasp: GraspGroup<'py>,
    poses: &Bound<'py, PyAny>,
    mu: &Bound<'_, PyAny>,
    torque_scale: Option<&Bound<'_, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let a = GraspArgs::parse(&grasp)?;
    let (poses, mu) = (convert::poses(poses, "poses")?, real(mu, "mu")?);
    let scale = torque_scale
        .filter(|s| !s.is_none())
        .map(|s| real(s, "torque_scale"))
        .transpose()?;
    let w = py
        .detach(|| grasp::grasp_wrenches(&a.grasp(&poses), mu, a.model, a.edges, scale))
        .map_err(to_py_err)?;
    Ok(convert::vectors(py, &w))
}

/// The least-squeeze normal forces of a grasp under `load` (force, torque about the centre):
/// `(total, per_finger)`, or None when nothing balances it.
#[pyfunction]
pub fn grasp_squeeze<'py>(
    py: Python<'py>,
    grasp: GraspGroup<'py>,
    poses: &Bound<'py, PyAny>,
    mu: &Bound<'_, PyAny>,
    load: Vec<f64>,
) -> PyResult<Option<(f64, Bound<'py, PyArray1<f64>>)>> {
    let a = GraspArgs::parse(&grasp)?;
    let (poses, mu) = (convert::poses(poses, "poses")?, real(mu, "mu")?);
    let load: [f64; 6] = load.try_into().map_err(|v: Vec<f64>| {
        value_error(format!(
            "load must have 6 components (force, torque), got {}",
            v.len()
        ))
    })?;
    let load = Vector6::from(load);
    let f = py
        .detach(|| grasp::squeeze_forces(&a.grasp(&poses), mu, a.model, a.edges, &load))
        .map_err(to_py_err)?;
    Ok(f.map(|f| (f.total, f.per_finger.into_pyarray(py))))
}

/// Fingertip poses as a C-contiguous float64 array, `(F, 4, 4)` (one `(4, 4)` pose lifted)
/// or, `batched`, `(B, F, 4, 4)`: the package's one pose-shape check, for the Python layer.
#[pyfunction]
#[pyo3(signature = (poses, name = "poses", batched = false))]
pub fn pose_array<'py>(
    poses: &Bound<'py, PyAny>,
    name: &str,
    batched: bool,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    convert::pose_array(poses, name, batched)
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
    origins: &Bound<'py, PyAny>,
    directions: &Bound<'py, PyAny>,
) -> PyResult<RayHits<'py>> {
    let o = convert::rows3(origins, "origins")?;
    let d = convert::rows3(directions, "directions")?;
    convert::same_len("length", &[("origins", o.len()), ("directions", d.len())])?;
    if let Some(i) = o
        .iter()
        .chain(&d)
        .position(|v| !v.iter().all(|x| x.is_finite()))
    {
        return Err(value_error(format!(
            "origins and directions must be finite (row {})",
            i % o.len().max(1)
        )));
    }
    let reach = |p: &Vector3<f64>| (p - obj.inner.centre()).norm() + 2.0 * obj.inner.length();
    // In chunks, Ctrl-C checked between them: a huge batch of rays stays interruptible.
    const RAYS_PER_CHUNK: usize = 1 << 14;
    let mut hits: Vec<Option<(Vector3<f64>, Vector3<f64>)>> = Vec::with_capacity(o.len());
    for (os, ds) in o.chunks(RAYS_PER_CHUNK).zip(d.chunks(RAYS_PER_CHUNK)) {
        hits.extend(py.detach(|| {
            os.iter()
                .zip(ds)
                .map(|(p, v)| {
                    let n = v.norm();
                    (n > 0.0)
                        .then(|| obj.inner.cast_ray(p, &(v / n), reach(p)))
                        .flatten()
                })
                .collect::<Vec<_>>()
        }));
        py.check_signals()?;
    }
    let nan = Vector3::repeat(f64::NAN);
    let pts: Vec<_> = hits.iter().map(|h| h.map_or(nan, |x| x.0)).collect();
    let ns: Vec<_> = hits.iter().map(|h| h.map_or(nan, |x| x.1)).collect();
    let hit: Vec<bool> = hits.iter().map(Option::is_some).collect();
    Ok((
        convert::vectors(py, &pts),
        convert::vectors(py, &ns),
        hit.into_pyarray(py),
    ))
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
