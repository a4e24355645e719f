//! numpy ↔ Rust conversions and argument parsing, kept in one place.

use nalgebra::{SVector, Vector3};
use numpy::ndarray::{Array2, Dimension};
use numpy::{
    Element, IntoPyArray, PyArray2, PyArrayDyn, PyArrayMethods, PyReadonlyArray, PyReadonlyArray1,
    PyReadonlyArray2, PyReadonlyArrayDyn, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyOverflowError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyString};
use softgrasp_core::PressureProfile;
use softgrasp_core::error::py_shape;
use softgrasp_core::patch::PatchLayout;
use softgrasp_core::placement::TipPose;

use crate::errors::{to_py_err, type_error, value_error};
use crate::models;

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
    let below = || value_error(format!("{name} must be >= {min}, got {}", shown(ob)));
    let too_large = || value_error(format!("{name} is too large, got {}", shown(ob)));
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
            type_name(ob)
        ))),
    }
}

/// `repr(ob)`, for an error message (`"?"` if it has none).
pub fn shown(ob: &Bound<'_, PyAny>) -> String {
    ob.repr()
        .map_or_else(|_| "?".to_string(), |r| r.to_string())
}

/// The name of `ob`'s type, for an error message (`"?"` if it has none).
pub fn type_name(ob: &Bound<'_, PyAny>) -> String {
    ob.get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string())
}

/// `n_threads`: None (all cores) or a count (the core checks its range).
pub fn threads_arg(n_threads: Option<&Bound<'_, PyAny>>) -> PyResult<Option<usize>> {
    n_threads
        .filter(|t| !t.is_none())
        .map(|t| count(t, "n_threads", 0))
        .transpose()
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

/// The `(μ, s)` pairs of the per-pair functions: equal-length 1-D `mu` and `arc_length`.
pub fn mu_arc_pairs<'a>(
    mu: &'a PyReadonlyArray1<'_, f64>,
    arc_length: &'a PyReadonlyArray1<'_, f64>,
) -> PyResult<(&'a [f64], &'a [f64])> {
    let (m, s) = (as_slice("mu", mu)?, as_slice("arc_length", arc_length)?);
    same_len("length", &[("mu", m.len()), ("arc_length", s.len())])?;
    Ok((m, s))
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

/// A real-number argument as `f64`: an int or float (numpy scalars included, bool not), or an
/// `ArgumentTypeError` naming it. Ranges, NaN and infinity are checked by the core.
pub fn real(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    let wrong = || {
        type_error(format!(
            "{name} must be a real number, got {}",
            type_name(ob)
        ))
    };
    if ob.is_instance_of::<PyBool>() || ob.is_instance_of::<PyString>() {
        return Err(wrong());
    }
    ob.extract::<f64>().map_err(|_| wrong())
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
    triples(&a.readonly(), || format!("{name} must have shape (n, 3)"))
        .map(|r| r.iter().map(|&[x, y, z]| Vector3::new(x, y, z)).collect())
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
    triples(&a.readonly(), || {
        format!("{name} must have shape (F, 3) (triangles)")
    })
}

/// The rows of a C-contiguous `(n, 3)` array, or the ValueError "{want()}, got (shape)".
fn triples<T: Element + Copy>(
    a: &PyReadonlyArrayDyn<'_, T>,
    want: impl Fn() -> String,
) -> PyResult<Vec<[T; 3]>> {
    let s = a.shape();
    if s.len() != 2 || s[1] != 3 {
        return Err(value_error(format!("{}, got {}", want(), py_shape(s))));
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

/// The rigid transforms of `(F, 4, 4)` poses (or one `(4, 4)` pose) given as any array-like:
/// [`pose_array`]'s shape check, then the core's [`TipPose::from_matrix`].
pub fn poses(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<TipPose>> {
    let a = pose_array(ob, name, false)?;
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

/// A name argument (`model`, `profile`, ...): a string, or an `ArgumentTypeError` naming it.
pub fn name_arg(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<String> {
    let text = ob
        .cast::<PyString>()
        .map_err(|_| type_error(format!("{name} must be a string, got {}", type_name(ob))))?;
    Ok(text.to_str()?.to_owned())
}

/// A fingertip's `profile` argument: a name (`"uniform"`, `"hertz"`, `"winkler"`), or None for
/// `"uniform"`; an `ArgumentTypeError` for a non-string.
pub fn profile_arg(ob: Option<&Bound<'_, PyAny>>) -> PyResult<PressureProfile> {
    match ob {
        Some(o) if !o.is_none() => models::profile(&name_arg(o, "profile")?),
        _ => Ok(PressureProfile::Uniform),
    }
}

/// `(n, D)` float64 array of `n` vectors (points, normals, wrenches).
pub fn vectors<'py, const D: usize>(
    py: Python<'py>,
    v: &[SVector<f64, D>],
) -> Bound<'py, PyArray2<f64>> {
    flat_rows::<D>(py, v.iter().flat_map(|x| x.iter().copied()).collect())
}

/// `(len / D, D)` float64 array of row-major rows.
pub fn flat_rows<const D: usize>(py: Python<'_>, flat: Vec<f64>) -> Bound<'_, PyArray2<f64>> {
    let n = flat.len() / D;
    Array2::from_shape_vec((n, D), flat)
        .expect("n × D")
        .into_pyarray(py)
}

/// Points and normals given as `(n, D)` arrays, with `(n,)` weights for a patch.
pub struct Rows<const D: usize> {
    /// The points.
    pub points: Vec<SVector<f64, D>>,
    /// The normal at each point.
    pub normals: Vec<SVector<f64, D>>,
    /// The weight of each point (empty when not given).
    pub weights: Vec<f64>,
}

/// The [`Rows`] of `points`, `normals` and `weights` (if given): ValueErrors naming the array
/// of the wrong shape, or listing their lengths if they hold different numbers of rows.
pub fn point_rows<const D: usize>(
    points: &PyReadonlyArray2<'_, f64>,
    normals: &PyReadonlyArray2<'_, f64>,
    weights: Option<&PyReadonlyArray1<'_, f64>>,
) -> PyResult<Rows<D>> {
    let p = as_rows("points", points, D)?;
    let n = as_rows("normals", normals, D)?;
    let w = weights.map(|w| as_slice("weights", w)).transpose()?;
    let mut lens = vec![("points", p.len() / D), ("normals", n.len() / D)];
    lens.extend(w.map(|w| ("weights", w.len())));
    same_len("number of rows", &lens)?;
    let vectors = |flat: &[f64]| {
        flat.chunks_exact(D)
            .map(SVector::<f64, D>::from_column_slice)
            .collect()
    };
    Ok(Rows {
        points: vectors(p),
        normals: vectors(n),
        weights: w.map_or_else(Vec::new, <[f64]>::to_vec),
    })
}
