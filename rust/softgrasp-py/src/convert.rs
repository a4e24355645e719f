//! numpy ↔ Rust conversions and argument parsing, kept in one place.

use nalgebra::Vector3;
use numpy::ndarray::Dimension;
use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArray, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyOverflowError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyString};
use softgrasp_core::PressureProfile;
use softgrasp_core::error::py_shape;
use softgrasp_core::model::{CLOSED_FORM, Cones, Contact, GRASP};
use softgrasp_core::patch::PatchLayout;
use softgrasp_core::placement::TipPose;
use softgrasp_core::profile::PROFILES;

use crate::errors::{to_py_err, type_error, value_error};

/// A count argument (`n_points`, `edges`, `n_threads`, ...) as `usize`: a Python int (or
/// numpy integer) of at least `min`. An `ArgumentTypeError` if not an int (bool included), an
/// `ArgumentError` naming the argument and its minimum if negative, below `min` or too large
/// for the machine, so that no negative value surfaces as PyO3's OverflowError. Larger limits
/// (a patch's `MAX_PATCH_SAMPLES`, a sweep's grid) are checked by the core with its own
/// messages. The one count check of the package: the Python layer passes counts through.
pub fn count(ob: &Bound<'_, PyAny>, name: &str, min: usize) -> PyResult<usize> {
    if ob.is_instance_of::<PyBool>() {
        return Err(type_error(format!("{name} must be an integer, got bool")));
    }
    let shown = || {
        ob.repr()
            .map_or_else(|_| "?".to_string(), |r| r.to_string())
    };
    let below = || value_error(format!("{name} must be >= {min}, got {}", shown()));
    let too_large = || value_error(format!("{name} is too large, got {}", shown()));
    match ob.extract::<i64>() {
        Ok(v) if v < 0 => Err(below()),
        Ok(v) => match usize::try_from(v) {
            Ok(n) if n >= min => Ok(n),
            Ok(_) => Err(below()),
            Err(_) => Err(too_large()),
        },
        Err(e) if e.is_instance_of::<PyOverflowError>(ob.py()) => {
            Err(if ob.lt(0)? { below() } else { too_large() })
        }
        Err(_) => Err(type_error(format!(
            "{name} must be an integer, got {}",
            ob.get_type().name()?
        ))),
    }
}

/// Borrows a float64 array as a contiguous slice, or explains why it cannot.
pub fn as_slice<'a, D: Dimension>(
    name: &str,
    a: &'a PyReadonlyArray<'_, f64, D>,
) -> PyResult<&'a [f64]> {
    // numpy's `as_slice` also accepts Fortran order, whose flat order is not row-major.
    let err = || value_error(format!("{name} must be a C-contiguous float64 array"));
    if !a.is_c_contiguous() {
        return Err(err());
    }
    a.as_slice().map_err(|_| err())
}

/// Borrows an `(n, dim)` C-contiguous float64 array as a flat row-major slice.
pub fn as_rows<'a>(
    name: &str,
    a: &'a PyReadonlyArray2<'_, f64>,
    dim: usize,
) -> PyResult<&'a [f64]> {
    if a.shape()[1] != dim {
        return Err(value_error(format!(
            "{name} must have shape (n, {dim}), got {:?}",
            a.shape()
        )));
    }
    as_slice(name, a)
}

/// `Ok` if every argument has the same `what` (e.g. "length"), else a ValueError
/// "a, b and c must have the same {what}, got 1, 2 and 3".
pub fn same_len(what: &str, args: &[(&str, usize)]) -> PyResult<()> {
    let Some(&(_, first)) = args.first() else {
        return Ok(());
    };
    if args.iter().all(|&(_, n)| n == first) {
        return Ok(());
    }
    let names: Vec<&str> = args.iter().map(|&(name, _)| name).collect();
    let lens: Vec<String> = args.iter().map(|&(_, n)| n.to_string()).collect();
    Err(value_error(format!(
        "{} must have the same {what}, got {}",
        and_list(&names),
        and_list(&lens)
    )))
}

/// `a`, `a and b`, `a, b and c`, …
fn and_list<S: AsRef<str>>(items: &[S]) -> String {
    match items {
        [] => String::new(),
        [one] => one.as_ref().to_string(),
        [init @ .., last] => {
            let init: Vec<&str> = init.iter().map(AsRef::as_ref).collect();
            format!("{} and {}", init.join(", "), last.as_ref())
        }
    }
}

/// Parses a closed-form model name.
pub fn closed_form_model(name: &str) -> PyResult<Cones> {
    CLOSED_FORM.parse(name).map_err(to_py_err)
}

/// A pressure profile by name (`"uniform"`, `"hertz"`, `"winkler"`), or the ValueError users see.
pub fn profile(name: &str) -> PyResult<PressureProfile> {
    PROFILES.parse(name).map_err(to_py_err)
}

/// A real-number argument as `f64`: an int or float (numpy scalars included, bool not), or an
/// `ArgumentTypeError` naming it. Ranges, NaN and infinity are checked by the core.
pub fn real(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    if ob.is_instance_of::<PyBool>() || ob.is_instance_of::<PyString>() {
        return Err(type_error(format!(
            "{name} must be a real number, got {}",
            ob.get_type().name()?
        )));
    }
    ob.extract::<f64>().map_err(|_| {
        let ty = ob
            .get_type()
            .name()
            .map_or_else(|_| "?".to_string(), |n| n.to_string());
        type_error(format!("{name} must be a real number, got {ty}"))
    })
}

/// `value` as a C-contiguous float64 numpy array (any array-like), or an `ArgumentTypeError`
/// naming `name` if numpy cannot make one.
pub fn float_array<'py>(
    ob: &Bound<'py, PyAny>,
    name: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let py = ob.py();
    let a = py
        .import("numpy")?
        .call_method1("ascontiguousarray", (ob, "float64"))
        .map_err(|e| {
            if e.is_instance_of::<PyTypeError>(py) || e.is_instance_of::<PyValueError>(py) {
                type_error(format!(
                    "{name} must be an array of real numbers: {}",
                    e.value(py)
                ))
            } else {
                e
            }
        })?;
    Ok(a.cast_into::<PyArrayDyn<f64>>()?)
}

/// A `(3,)` vector argument (`centre`, `half_extents`, ...).
pub fn vec3(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Vector3<f64>> {
    let a = float_array(ob, name)?;
    let a = a.readonly();
    match a.as_slice()? {
        [x, y, z] if a.ndim() == 1 => Ok(Vector3::new(*x, *y, *z)),
        _ => Err(value_error(format!(
            "{name} must have shape (3,), got {}",
            py_shape(a.shape())
        ))),
    }
}

/// An `(n, 3)` array of points or vectors: the package's one check of that shape.
pub fn rows3(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<Vector3<f64>>> {
    let a = float_array(ob, name)?;
    let a = a.readonly();
    let s = a.shape();
    if s.len() != 2 || s[1] != 3 {
        return Err(value_error(format!(
            "{name} must have shape (n, 3), got {}",
            py_shape(s)
        )));
    }
    Ok(a.as_slice()?
        .chunks_exact(3)
        .map(|r| Vector3::new(r[0], r[1], r[2]))
        .collect())
}

/// An `(F, 3)` array of integer vertex indices (triangles): an `ArgumentTypeError` for a
/// non-integer dtype, an `ArgumentError` for another shape.
pub fn index_rows(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<[i64; 3]>> {
    let np = ob.py().import("numpy")?;
    let a = np
        .call_method1("asarray", (ob,))
        .map_err(|e| type_error(format!("{name} must be integer vertex indices: {e}")))?;
    let size: usize = a.getattr("size")?.extract()?;
    let dtype = a.getattr("dtype")?;
    let kind: String = dtype.getattr("kind")?.extract()?;
    if size > 0 && kind != "i" && kind != "u" {
        return Err(type_error(format!(
            "{name} must be integer vertex indices, got dtype {}",
            dtype.str()?
        )));
    }
    let a = np
        .call_method1("ascontiguousarray", (a, "int64"))?
        .cast_into::<PyArrayDyn<i64>>()?;
    let a = a.readonly();
    let s = a.shape();
    if s.len() != 2 || s[1] != 3 {
        return Err(value_error(format!(
            "{name} must have shape (F, 3) (triangles), got {}",
            py_shape(s)
        )));
    }
    Ok(a.as_slice()?
        .chunks_exact(3)
        .map(|r| [r[0], r[1], r[2]])
        .collect())
}

/// Fingertip poses as a C-contiguous float64 array: `(F, 4, 4)` (a single `(4, 4)` pose is
/// lifted to `(1, 4, 4)`) or, `batched`, `(B, F, 4, 4)`. The package's one check of a pose
/// array's shape (rigidity is the core's [`TipPose::from_matrix`]).
pub fn pose_array<'py>(
    ob: &Bound<'py, PyAny>,
    name: &str,
    batched: bool,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let a = float_array(ob, name)?;
    let s = a.shape().to_vec();
    let ndim_ok = if batched {
        s.len() == 4
    } else {
        s.len() == 3 || s.len() == 2
    };
    if !ndim_ok || s[s.len() - 2..] != [4, 4] {
        let want = if batched {
            "(B, F, 4, 4) (B grasps of F"
        } else {
            "(F, 4, 4) (one per"
        };
        return Err(value_error(format!(
            "{name} must have shape {want} fingertip 4 × 4 rigid transforms), got {}",
            py_shape(&s)
        )));
    }
    if s.len() == 2 {
        return Ok(a.call_method1("reshape", ((1, 4, 4),))?.cast_into()?);
    }
    Ok(a)
}

/// The rigid transforms of an `(F, 4, 4)` pose array (from [`pose_array`]).
pub fn tip_poses(a: &Bound<'_, PyArrayDyn<f64>>) -> PyResult<Vec<TipPose>> {
    let a = a.readonly();
    a.as_slice()?
        .chunks_exact(16)
        .map(|m| TipPose::from_matrix(m.try_into().expect("16 entries")).map_err(to_py_err))
        .collect()
}

/// A patch layout: `rings` ≥ 0 rings of `sectors` samples (the core checks the pair).
pub fn patch_layout(rings: &Bound<'_, PyAny>, sectors: &Bound<'_, PyAny>) -> PyResult<PatchLayout> {
    PatchLayout::new(count(rings, "rings", 0)?, count(sectors, "sectors", 0)?).map_err(to_py_err)
}

/// The contact options the grasp bindings share: how contacts push (`model`), the cone edges
/// per contact point and the patch layout, parsed once with the core's checks and messages.
///
/// `grasp_wrenches` and `grasp_squeeze` take them as `(model, edges, rings, sectors)`; the
/// batch bindings' `BatchSpec` is these plus μ, depth and ε
/// (`BatchSpec { model: o.model, edges: o.edges, layout: o.layout, mu, depth, epsilon }`).
#[derive(Debug, Clone, Copy)]
pub struct ContactOptions {
    /// How each contact pushes: point, soft finger or set of cones.
    pub model: Contact,
    /// Friction-cone edges per contact point (m ≥ 3, checked by the core).
    pub edges: usize,
    /// The patch sampling.
    pub layout: PatchLayout,
}

impl ContactOptions {
    /// Parses the options from their Python arguments.
    pub fn parse(
        model: &str,
        edges: &Bound<'_, PyAny>,
        rings: &Bound<'_, PyAny>,
        sectors: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        Ok(Self {
            model: GRASP.parse(model).map_err(to_py_err)?,
            edges: count(edges, "edges", 0)?,
            layout: patch_layout(rings, sectors)?,
        })
    }
}

/// A fingertip's `profile` argument: a name (`"uniform"`, `"hertz"`, `"winkler"`), or None for
/// `"uniform"`; an `ArgumentTypeError` for a non-string.
pub fn profile_arg(ob: Option<&Bound<'_, PyAny>>) -> PyResult<PressureProfile> {
    match ob {
        Some(o) if !o.is_none() => {
            let name = o.cast::<PyString>().map_err(|_| {
                let ty = o
                    .get_type()
                    .name()
                    .map_or_else(|_| "?".to_string(), |n| n.to_string());
                type_error(format!("profile must be a string, got {ty}"))
            })?;
            profile(name.to_str()?)
        }
        _ => Ok(PressureProfile::Uniform),
    }
}
