//! Bindings of `softgrasp_core::closure`: the rigorous force-closure test, Ferrari–Canny ε,
//! the closure margin and Nguyen's two-contact test. Shapes and values are checked by the
//! core (one place, the messages users see); large sets release the GIL during the work.

use numpy::{IntoPyArray, PyArray1, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use softgrasp_core::closure::{
    ClosureQuery, check_wrench_shape, closure_query, closure_query_batch,
};

use crate::errors::{to_py_err, type_error};

/// Sets with at most this many values are evaluated without releasing the GIL: releasing and
/// re-acquiring it costs about as much as the whole test of a small set.
const DETACH_MIN_VALUES: usize = 4096;

/// Runs `f` on the wrench array `ob` (any float64 ndarray; the core checks its shape) as one
/// flat row-major slice: borrowed if C-contiguous, else copied.
fn with_wrenches<R>(
    py: Python<'_>,
    ob: &Bound<'_, PyAny>,
    batched: bool,
    f: impl FnOnce(&[f64], usize, usize) -> softgrasp_core::Result<R> + Send,
) -> PyResult<R>
where
    R: Send,
{
    let arr = ob.cast::<PyArrayDyn<f64>>().map_err(|_| {
        type_error("wrenches must be a float64 NumPy array (use the softgrasp_rs API)")
    })?;
    let (rows, dim) = check_wrench_shape(arr.shape(), batched).map_err(to_py_err)?;
    let ro = arr.try_readonly()?;
    let copied;
    // `as_slice` also accepts Fortran order, whose flat order is not the rows'.
    let flat = match ro.as_slice() {
        Ok(s) if arr.is_c_contiguous() => s,
        _ => {
            copied = ro.as_array().iter().copied().collect::<Vec<f64>>();
            &copied[..]
        }
    };
    if flat.len() > DETACH_MIN_VALUES {
        py.detach(|| f(flat, rows, dim)).map_err(to_py_err)
    } else {
        f(flat, rows, dim).map_err(to_py_err)
    }
}

fn one(py: Python<'_>, w: &Bound<'_, PyAny>, q: ClosureQuery) -> PyResult<f64> {
    with_wrenches(py, w, false, |flat, _, dim| closure_query(flat, dim, q))
}

fn batch(py: Python<'_>, w: &Bound<'_, PyAny>, q: ClosureQuery) -> PyResult<Vec<f64>> {
    with_wrenches(py, w, true, |flat, rows, dim| {
        let mut out = vec![0.0; flat.len() / (rows * dim)];
        if !out.is_empty() {
            closure_query_batch(flat, rows, dim, q, &mut out)?;
        }
        Ok(out)
    })
}

/// Declares the two bindings of a closure query `$query`: `$one` of one wrench set, shape
/// (M, 3) or (M, 6), and `$batch` of each of B sets, shape (B, M, 3) or (B, M, 6); `$cast`
/// turns the core's answer into the Python value.
macro_rules! closure_query {
    ($one_doc:literal $one:ident, $batch_doc:literal $batch:ident: $query:ident -> $t:ty = $cast:expr) => {
        #[doc = $one_doc]
        #[pyfunction]
        pub fn $one(py: Python<'_>, wrenches: &Bound<'_, PyAny>) -> PyResult<$t> {
            Ok(($cast)(one(py, wrenches, ClosureQuery::$query)?))
        }

        #[doc = $batch_doc]
        #[pyfunction]
        pub fn $batch<'py>(
            py: Python<'py>,
            wrenches: &Bound<'py, PyAny>,
        ) -> PyResult<Bound<'py, PyArray1<$t>>> {
            let v = batch(py, wrenches, ClosureQuery::$query)?;
            Ok(v.into_iter()
                .map($cast)
                .collect::<Vec<$t>>()
                .into_pyarray(py))
        }
    };
}

closure_query!(
    "Rigorous force-closure test of one wrench set, shape (M, 3) or (M, 6)." force_closure,
    "Force closure of each of B wrench sets, shape (B, M, 3) or (B, M, 6)." force_closure_batch:
    ForceClosure -> bool = |x: f64| x != 0.0
);
closure_query!(
    "Ferrari–Canny ε of one wrench set (0 when not in force closure)." epsilon_quality,
    "Ferrari–Canny ε of each of B wrench sets, shape (B, M, 3) or (B, M, 6)." epsilon_quality_batch:
    Epsilon -> f64 = |x: f64| x
);
closure_query!(
    "Scale-free closure margin of one wrench set (force closure iff margin > FC_TOL)." closure_margin,
    "Closure margin of each of B wrench sets." closure_margin_batch:
    Margin -> f64 = |x: f64| x
);

/// The tolerance `FC_TOL` of the rigorous test (see the core crate's docs).
#[pyfunction]
pub fn closure_tolerance() -> f64 {
    softgrasp_core::FC_TOL
}

/// A planar contact as Python passes it: `((x, y) point, (x, y) inward normal)`.
type Contact2 = ([f64; 2], [f64; 2]);

/// Nguyen's planar two-contact test of `((p1, n1), (p2, n2))`: points and inward normals as
/// (x, y) pairs, μ ≥ 0.
///
/// Raises ValueError (from the core) for non-finite input, a zero normal, μ < 0 or equal
/// points.
#[pyfunction]
pub fn nguyen_two_contacts(contacts: (Contact2, Contact2), mu: f64) -> PyResult<bool> {
    let ((p1, n1), (p2, n2)) = contacts;
    softgrasp_core::closure::nguyen_two_contacts_xy(p1, n1, p2, n2, mu).map_err(to_py_err)
}
