//! Conversions at the Python boundary: validated arrays in, numpy arrays out, and the one
//! helper that releases the GIL around core calls; [`image`] reads image arguments.

pub mod image;

use super::errors::{input_error, to_pyerr};
use crate::error::Result as CoreResult;
use crate::geometry::Vec2;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyFloat, PyInt};

static NUMPY: PyOnceLock<Py<PyModule>> = PyOnceLock::new();

fn numpy(py: Python<'_>) -> PyResult<&Bound<'_, PyModule>> {
    Ok(NUMPY
        .get_or_try_init(py, || py.import("numpy").map(|m| m.unbind()))?
        .bind(py))
}

/// Runs `f` with the GIL released and converts its error.
pub fn detach<T: Send>(py: Python<'_>, f: impl FnOnce() -> CoreResult<T> + Send) -> PyResult<T> {
    py.detach(f).map_err(to_pyerr)
}

/// `numpy.asarray(obj)`, with a failure (ragged lists, objects numpy cannot read) as an
/// InvalidInputError naming `what`.
pub fn as_array<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyAny>> {
    let py = obj.py();
    numpy(py)?.call_method1("asarray", (obj,)).map_err(|e| {
        input_error(format!(
            "{what}: cannot be read as an array ({})",
            e.value(py)
        ))
    })
}

/// A numeric numpy array (real dtype, any layout) as a C-contiguous float64 array of the
/// given number of dimensions; lists and tuples are accepted.
fn float_array<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
    ndim: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let py = obj.py();
    let np = numpy(py)?;
    let arr = as_array(obj, what)?;
    let kind: String = arr.getattr("dtype")?.getattr("kind")?.extract()?;
    if !matches!(kind.as_str(), "f" | "i" | "u") {
        let dt = arr.getattr("dtype")?.str()?.to_string();
        return Err(input_error(format!(
            "{what}: expected a real numeric array, got dtype {dt}"
        )));
    }
    let nd: usize = arr.getattr("ndim")?.extract()?;
    if nd != ndim {
        let shape = arr.getattr("shape")?.str()?.to_string();
        return Err(input_error(format!(
            "{what}: expected a {ndim}-dimensional array, got shape {shape}"
        )));
    }
    let kw = PyDict::new(py);
    kw.set_item("dtype", np.getattr("float64")?)?;
    np.call_method("ascontiguousarray", (arr,), Some(&kw))
}

/// An `(N, C)` array of points, validated for shape and dtype (finiteness is checked by the
/// core, which names the offending row).
pub fn rows<const C: usize>(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<[f64; C]>> {
    let arr = float_array(obj, what, 2)?;
    let arr = arr.cast::<PyArray2<f64>>()?;
    let shape = arr.shape().to_vec();
    if shape[1] != C {
        return Err(input_error(format!(
            "{what}: expected an (N, {C}) array, got shape ({}, {})",
            shape[0], shape[1]
        )));
    }
    let ro = arr.readonly();
    let flat = ro
        .as_slice()
        .map_err(|e| input_error(format!("{what}: {e}")))?;
    Ok(flat
        .chunks_exact(C)
        .map(|c| {
            let mut r = [0.0; C];
            r.copy_from_slice(c);
            r
        })
        .collect())
}

/// Exactly `K` rows of `C` columns.
pub fn fixed_rows<const K: usize, const C: usize>(
    obj: &Bound<'_, PyAny>,
    what: &str,
) -> PyResult<[[f64; C]; K]> {
    let v = rows::<C>(obj, what)?;
    if v.len() != K {
        return Err(input_error(format!(
            "{what}: expected a ({K}, {C}) array, got ({}, {C})",
            v.len()
        )));
    }
    let mut out = [[0.0; C]; K];
    out.copy_from_slice(&v);
    Ok(out)
}

/// A scalar or 1-D array of floats: `(values, was_scalar)`.
pub fn scalar_or_vector(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<(Vec<f64>, bool)> {
    if obj.is_instance_of::<PyFloat>() || obj.is_instance_of::<PyInt>() {
        let v: f64 = obj.extract()?;
        return Ok((vec![v], true));
    }
    let py = obj.py();
    let arr = numpy(py)?.call_method1("asarray", (obj,))?;
    let nd: usize = arr.getattr("ndim")?.extract()?;
    if nd == 0 {
        let arr = float_array(&arr.call_method1("reshape", (1,))?, what, 1)?;
        let v = arr
            .cast::<PyArray1<f64>>()?
            .readonly()
            .as_slice()
            .map(|s| s.to_vec());
        return Ok((v.map_err(|e| input_error(format!("{what}: {e}")))?, true));
    }
    let arr = float_array(&arr, what, 1)?;
    let v = arr
        .cast::<PyArray1<f64>>()?
        .readonly()
        .as_slice()
        .map(|s| s.to_vec());
    Ok((v.map_err(|e| input_error(format!("{what}: {e}")))?, false))
}

/// A count given as a Python int (of any size): a negative one is an InvalidInputError.
pub fn count(v: i64, name: &str) -> PyResult<usize> {
    usize::try_from(v).map_err(|_| input_error(format!("{name}: must be >= 0, got {v}")))
}

/// Rejects NaN and infinity in parameters.
pub fn check_finite(v: &[f64], what: &str) -> PyResult<()> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(input_error(format!(
            "{what}: non-finite value at index {i}"
        ))),
        None => Ok(()),
    }
}

/// `(N, 2)` array from 2D vectors.
pub fn vec2_array<'py>(py: Python<'py>, v: &[Vec2]) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((v.len(), 2), |(i, j)| if j == 0 { v[i].x } else { v[i].y })
        .into_pyarray(py)
}

/// `(2,)` array.
pub fn vec2<'py>(py: Python<'py>, p: Vec2) -> Bound<'py, PyArray1<f64>> {
    vec![p.x, p.y].into_pyarray(py)
}

/// A 1-D float array.
pub fn floats<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    v.into_pyarray(py)
}

/// Row-major `(rows, cols)` array from a flat buffer of `rows · cols` values (every caller
/// builds it so; a buffer of another length is a bug and panics).
pub fn matrix<'py>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    flat: Vec<f64>,
) -> Bound<'py, PyArray2<f64>> {
    shaped(rows, cols, flat).into_pyarray(py)
}

/// A flat row-major buffer as a `(rows, cols)` array; panics unless it holds `rows · cols`
/// values.
pub fn shaped<T>(rows: usize, cols: usize, flat: Vec<T>) -> Array2<T> {
    let n = flat.len();
    match Array2::from_shape_vec((rows, cols), flat) {
        Ok(a) => a,
        Err(_) => panic!("{n} values do not fill a ({rows}, {cols}) array"),
    }
}

/// Points as 2D vectors.
pub fn to_vec2(rows: &[[f64; 2]]) -> Vec<Vec2> {
    rows.iter().map(|r| Vec2::new(r[0], r[1])).collect()
}

/// Outline points: an `(N, 2)` array, or OpenCV's `(N, 1, 2)` contour, with its columns in
/// `order`: `"xy"` (x then y: OpenCV, shapely) or `"rc"` (row then column: scikit-image's
/// `find_contours`, numpy indices), returned as (x, y) rows.
pub fn outline_rows(obj: &Bound<'_, PyAny>, what: &str, order: &str) -> PyResult<Vec<[f64; 2]>> {
    let swap = match order {
        "xy" => false,
        "rc" => true,
        other => {
            return Err(input_error(format!(
                "order: expected 'xy' (x, y columns: OpenCV, shapely) or 'rc' (row, column: scikit-image, numpy indices), got {other:?}"
            )))
        }
    };
    let arr = as_array(obj, what)?;
    let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
    let arr = match shape.as_slice() {
        [_, 2] => arr,
        [n, 1, 2] => arr.call_method1("reshape", (*n, 2usize))?,
        _ => {
            return Err(input_error(format!(
                "{what}: expected a 2-dimensional (N, 2) array of outline points or an OpenCV contour of shape (N, 1, 2), got shape {}; for the list cv2.findContours returns, pass one contour at a time",
                arr.getattr("shape")?.str()?
            )))
        }
    };
    let mut pts = rows::<2>(&arr, what)?;
    if swap {
        for p in &mut pts {
            p.swap(0, 1);
        }
    }
    Ok(pts)
}
