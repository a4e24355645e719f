//! Bindings of `softgrasp_core::equilibrium`: least squeeze force, slip angle, contact forces.

use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use softgrasp_core::equilibrium::{
    CylinderGrasp, ForceModel, contact_forces as core_contact_forces, min_normal_force_batch,
    slip_angle_batch,
};

use crate::convert::{as_slice, count, mu_arc_pairs, same_len};
use crate::errors::{to_py_err, value_error};
use crate::models;

/// The options every force binding takes after its per-cell arrays: the model, the object's
/// radius, the load's direction ψ (radians) and the patch samples per finger, parsed once
/// (the grasp bindings' counterpart is [`crate::args::GraspArgs`]).
struct ForceOptions {
    model: ForceModel,
    radius: f64,
    load_angle: f64,
    n_points: usize,
}

impl ForceOptions {
    fn parse(
        model: &str,
        radius: f64,
        load_angle: f64,
        n_points: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        Ok(Self {
            n_points: count(n_points, "n_points", 1)?,
            model: models::force(model)?,
            radius,
            load_angle,
        })
    }

    /// One grasp per cell of the array functions' equal-length `weight`, `mu`, `arc_length`.
    fn grasps(
        &self,
        weight: &PyReadonlyArray1<'_, f64>,
        mu: &PyReadonlyArray1<'_, f64>,
        arc_length: &PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Vec<CylinderGrasp>> {
        let w = as_slice("weight", weight)?;
        let m = as_slice("mu", mu)?;
        let s = as_slice("arc_length", arc_length)?;
        same_len(
            "length",
            &[
                ("weight", w.len()),
                ("mu", m.len()),
                ("arc_length", s.len()),
            ],
        )?;
        Ok((0..w.len()).map(|i| self.grasp(w[i], m[i], s[i])).collect())
    }

    /// The grasp of one cell (the core checks every value).
    fn grasp(&self, weight: f64, mu: f64, arc_length: f64) -> CylinderGrasp {
        CylinderGrasp {
            weight,
            load_angle: self.load_angle,
            mu,
            arc_length,
            radius: self.radius,
            n_points: self.n_points,
        }
    }
}

/// Declares a binding over equal-length 1-D per-cell arrays `weight`, `mu`, `$x`,
/// `arc_length` (then the [`ForceOptions`]): the core's `$kernel(model, grasps, $x)` with the
/// GIL released, its per-cell answers mapped by `$cell` into a float64 array.
macro_rules! per_cell_array {
    ($(#[$doc:meta])* $name:ident($x:ident) => $kernel:path, $cell:expr) => {
        $(#[$doc])*
        #[pyfunction]
        #[pyo3(signature = (weight, mu, $x, arc_length, radius, model, load_angle, n_points))]
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            weight: PyReadonlyArray1<'py, f64>,
            mu: PyReadonlyArray1<'py, f64>,
            $x: PyReadonlyArray1<'py, f64>,
            arc_length: PyReadonlyArray1<'py, f64>,
            radius: f64,
            model: &str,
            load_angle: f64,
            n_points: &Bound<'_, PyAny>,
        ) -> PyResult<Bound<'py, PyArray1<f64>>> {
            let o = ForceOptions::parse(model, radius, load_angle, n_points)?;
            let g = o.grasps(&weight, &mu, &arc_length)?;
            let x = as_slice(stringify!($x), &$x)?;
            let out = py.detach(|| $kernel(o.model, &g, x)).map_err(to_py_err)?;
            Ok(out.into_iter().map($cell).collect::<Vec<f64>>().into_pyarray(py))
        }
    };
}

per_cell_array!(
    /// Least squeeze force per finger (N) for each cell of equal-length 1-D arrays; +inf
    /// where nothing holds.
    min_normal_force_array(theta) => min_normal_force_batch, |f| f
);

per_cell_array!(
    /// Slip angle (radians) for each cell; NaN where the squeeze holds at no admissible angle.
    slip_angle_array(normal_force) => slip_angle_batch, |t| t.unwrap_or(f64::NAN)
);

/// Contact forces of the least-squeeze equilibrium as a dict of arrays, or None if nothing
/// holds. Keys: min_squeeze, squeeze (2,), pressure (2,), points/normals/forces (2, n, 2),
/// normal/tangential (2, n), mu (2,) (the cone μ used: tan(α − ω) for the resultant model).
#[pyfunction]
#[pyo3(signature = (weight, mu, theta, arc_length, radius, model, load_angle, n_points))]
#[allow(clippy::too_many_arguments)]
pub fn contact_forces<'py>(
    py: Python<'py>,
    weight: f64,
    mu: f64,
    theta: f64,
    arc_length: f64,
    radius: f64,
    model: &str,
    load_angle: f64,
    n_points: &Bound<'_, PyAny>,
) -> PyResult<Option<Bound<'py, PyDict>>> {
    let o = ForceOptions::parse(model, radius, load_angle, n_points)?;
    let (model, g) = (o.model, o.grasp(weight, mu, arc_length));
    let Some(out) = py
        .detach(|| core_contact_forces(model, &g, theta))
        .map_err(to_py_err)?
    else {
        return Ok(None);
    };
    let d = PyDict::new(py);
    let m = out.fingers[0].points.len();
    let pack = |rows: Vec<Vec<f64>>| -> PyResult<Bound<'py, PyArray2<f64>>> {
        PyArray2::from_vec2(py, &rows).map_err(|e| value_error(e.to_string()))
    };
    let to3 = |flat: Vec<f64>| -> PyResult<Bound<'py, PyArray3<f64>>> {
        PyArray1::from_vec(py, flat)
            .reshape([2, m, 2])
            .map_err(|e| value_error(e.to_string()))
    };
    d.set_item("min_squeeze", out.forces.min_squeeze)?;
    d.set_item("squeeze", out.forces.squeeze.clone().into_pyarray(py))?;
    d.set_item("pressure", out.forces.pressure.clone().into_pyarray(py))?;
    d.set_item("normal", pack(out.forces.normal.clone())?)?;
    d.set_item("tangential", pack(out.forces.tangential.clone())?)?;
    let pts: Vec<f64> = out
        .fingers
        .iter()
        .flat_map(|f| f.points.iter().flat_map(|p| [p.x, p.y]))
        .collect();
    let nrm: Vec<f64> = out
        .fingers
        .iter()
        .flat_map(|f| f.normals.iter().flat_map(|p| [p.x, p.y]))
        .collect();
    let frc: Vec<f64> = out
        .forces
        .forces
        .iter()
        .flat_map(|f| f.iter().flat_map(|p| [p.x, p.y]))
        .collect();
    d.set_item("points", to3(pts)?)?;
    d.set_item("normals", to3(nrm)?)?;
    d.set_item("forces", to3(frc)?)?;
    d.set_item(
        "mu",
        vec![out.fingers[0].mu, out.fingers[1].mu].into_pyarray(py),
    )?;
    Ok(Some(d))
}

/// Effective cone half-angle β (radians) of a point-cone model for each (μ, s) pair (equal
/// length 1-D arrays): eq. 28 (resultant), atan μ (centre), α + ω (free set of cones);
/// ValueError for a prescribed-pressure model, which has none.
#[pyfunction]
pub fn effective_half_angle_array<'py>(
    py: Python<'py>,
    mu: PyReadonlyArray1<'py, f64>,
    arc_length: PyReadonlyArray1<'py, f64>,
    radius: f64,
    model: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let parsed = models::force(model)?;
    let (mu, s) = mu_arc_pairs(&mu, &arc_length)?;
    let mut out = Vec::with_capacity(mu.len());
    for (&m, &a) in mu.iter().zip(s) {
        let beta = softgrasp_core::equilibrium::effective_half_angle(parsed, m, a, radius)
            .map_err(to_py_err)?
            .ok_or_else(|| value_error(format!("model '{model}' has no single effective cone")))?;
        out.push(beta);
    }
    Ok(out.into_pyarray(py))
}
