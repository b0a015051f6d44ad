//! Saving and restoring objects: `to_dict` (plain values, ready for `json.dumps`),
//! `from_dict` (validated as the constructors validate) and pickling through them.
//!
//! Every dict carries `"type"` (the class name) and `"version"` (of its layout, [`VERSION`]);
//! arrays are nested lists; floats that are not finite are written as None (NaN), `"inf"`
//! or `"-inf"`, so `json.dumps(d, allow_nan=False)` accepts every dict and
//! `from_dict(json.loads(json.dumps(d)))` equals the original exactly (Python writes the
//! shortest repr that reads back to the same double).

use super::convert::rows;
use super::errors::input_error;
use crate::geometry::{Vec2, Vec3};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList, PyString};

/// The layout version of every `to_dict`.
pub(crate) const VERSION: u32 = 1;

/// A float as a JSON-ready value: itself when finite, None for NaN, "inf" or "-inf".
pub(crate) fn float_value(py: Python<'_>, v: f64) -> Bound<'_, PyAny> {
    if v.is_finite() {
        pyo3::types::PyFloat::new(py, v).into_any()
    } else if v.is_nan() {
        py.None().into_bound(py)
    } else if v > 0.0 {
        PyString::new(py, "inf").into_any()
    } else {
        PyString::new(py, "-inf").into_any()
    }
}

/// A dict being written.
pub(crate) struct Out<'py> {
    d: Bound<'py, PyDict>,
}

impl<'py> Out<'py> {
    /// A dict with `"type": ty` and `"version"`.
    pub(crate) fn new(py: Python<'py>, ty: &str) -> PyResult<Self> {
        let d = PyDict::new(py);
        d.set_item("type", ty)?;
        d.set_item("version", VERSION)?;
        Ok(Self { d })
    }

    fn py(&self) -> Python<'py> {
        self.d.py()
    }

    /// Any value that converts by itself (ints, bools, strings, dicts, lists, None).
    pub(crate) fn set<V: IntoPyObject<'py>>(self, key: &str, v: V) -> PyResult<Self> {
        self.d.set_item(key, v)?;
        Ok(self)
    }

    pub(crate) fn float(self, key: &str, v: f64) -> PyResult<Self> {
        let value = float_value(self.py(), v);
        self.set(key, value)
    }

    /// Floats of any count (each as [`float_value`]).
    pub(crate) fn floats(self, key: &str, v: &[f64]) -> PyResult<Self> {
        let py = self.py();
        let list = PyList::new(py, v.iter().map(|&x| float_value(py, x)))?;
        self.set(key, list)
    }

    /// Points as a list of `[x, y]`.
    pub(crate) fn points2(self, key: &str, v: &[Vec2]) -> PyResult<Self> {
        let rows: Vec<[f64; 2]> = v.iter().map(|p| [p.x, p.y]).collect();
        self.rows(key, &rows)
    }

    /// Points as a list of `[x, y, z]`.
    pub(crate) fn points3(self, key: &str, v: &[Vec3]) -> PyResult<Self> {
        let rows: Vec<[f64; 3]> = v.iter().map(|p| [p.x, p.y, p.z]).collect();
        self.rows(key, &rows)
    }

    /// Rows of `C` floats as a list of lists.
    pub(crate) fn rows<const C: usize>(self, key: &str, v: &[[f64; C]]) -> PyResult<Self> {
        let py = self.py();
        let list = PyList::new(
            py,
            v.iter()
                .map(|r| PyList::new(py, r.iter().map(|&x| float_value(py, x))))
                .collect::<PyResult<Vec<_>>>()?,
        )?;
        self.set(key, list)
    }

    pub(crate) fn done(self) -> Bound<'py, PyDict> {
        self.d
    }
}

/// A dict being read for `Type.from_dict`, with errors that name the class and the key.
pub(crate) struct In<'py> {
    d: Bound<'py, PyDict>,
    ty: &'static str,
}

impl<'py> In<'py> {
    /// Checks that `obj` is a dict of type `ty` and a known version.
    pub(crate) fn new(obj: &Bound<'py, PyAny>, ty: &'static str) -> PyResult<Self> {
        let d = obj.cast::<PyDict>().map_err(|_| {
            input_error(format!(
                "{ty}.from_dict: expected a dict (from {ty}.to_dict), got {}",
                type_name(obj)
            ))
        })?;
        let this = Self { d: d.clone(), ty };
        let found: String = this
            .get("type")?
            .extract()
            .map_err(|_| this.err("type", "must be a string"))?;
        if found != ty {
            return Err(this.err("type", &format!("is {found:?}, not {ty:?}")));
        }
        let version = this.int::<u32>("version")?;
        if version == 0 || version > VERSION {
            return Err(this.err(
                "version",
                &format!(
                    "{version} is not a layout this version of graspar_rs reads (1 to {VERSION})"
                ),
            ));
        }
        Ok(this)
    }

    pub(crate) fn err(&self, key: &str, msg: &str) -> PyErr {
        input_error(format!("{}.from_dict: {key:?} {msg}", self.ty))
    }

    /// An error of the core with the class named.
    pub(crate) fn core_err(&self, e: crate::error::Error) -> PyErr {
        let e = super::errors::to_pyerr(e);
        Python::attach(|py| {
            let msg = format!("{}.from_dict: {}", self.ty, e.value(py));
            PyErr::from_type(e.get_type(py), msg)
        })
    }

    pub(crate) fn get(&self, key: &str) -> PyResult<Bound<'py, PyAny>> {
        self.d
            .get_item(key)?
            .ok_or_else(|| self.err(key, "is missing"))
    }

    /// The value, or None when it is missing or None.
    pub(crate) fn optional(&self, key: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
        Ok(self.d.get_item(key)?.filter(|v| !v.is_none()))
    }

    fn float_of(&self, key: &str, v: &Bound<'py, PyAny>) -> PyResult<f64> {
        if v.is_none() {
            return Ok(f64::NAN);
        }
        if let Ok(s) = v.cast::<PyString>() {
            return match s.extract::<String>()?.as_str() {
                "inf" | "Infinity" => Ok(f64::INFINITY),
                "-inf" | "-Infinity" => Ok(f64::NEG_INFINITY),
                "nan" | "NaN" => Ok(f64::NAN),
                other => Err(self.err(key, &format!("must be a number, got the string {other:?}"))),
            };
        }
        if v.is_instance_of::<PyBool>() {
            return Err(self.err(key, "must be a number, got a bool"));
        }
        v.extract::<f64>()
            .map_err(|_| self.err(key, &format!("must be a number, got {}", type_name(v))))
    }

    pub(crate) fn float(&self, key: &str) -> PyResult<f64> {
        let v = self.get(key)?;
        self.float_of(key, &v)
    }

    /// Exactly `N` floats (each may be None, "inf" or "-inf").
    pub(crate) fn floats_n<const N: usize>(&self, key: &str) -> PyResult<[f64; N]> {
        let v = self.floats(key)?;
        <[f64; N]>::try_from(v.as_slice())
            .map_err(|_| self.err(key, &format!("must hold {N} numbers, got {}", v.len())))
    }

    /// Floats of any count (each may be None, "inf" or "-inf").
    pub(crate) fn floats(&self, key: &str) -> PyResult<Vec<f64>> {
        self.list(key)?
            .iter()
            .map(|x| self.float_of(key, x))
            .collect()
    }

    /// Rows of `C` finite floats (read through numpy; a large mesh reads fast).
    pub(crate) fn rows<const C: usize>(&self, key: &str) -> PyResult<Vec<[f64; C]>> {
        let v = self.get(key)?;
        if v.len().is_ok_and(|n| n == 0) {
            return Ok(Vec::new());
        }
        rows::<C>(&v, &format!("{}.from_dict: {key:?}", self.ty))
    }

    /// Exactly `K` rows of `C` floats (each may be None, "inf" or "-inf").
    pub(crate) fn rows_n<const K: usize, const C: usize>(
        &self,
        key: &str,
    ) -> PyResult<[[f64; C]; K]> {
        let list = self.list(key)?;
        if list.len() != K {
            return Err(self.err(key, &format!("must hold {K} rows, got {}", list.len())));
        }
        let mut out = [[0.0; C]; K];
        for (row, item) in out.iter_mut().zip(list.iter()) {
            let xs = item
                .try_iter()
                .map_err(|_| self.err(key, "must hold rows of numbers"))?
                .map(|x| x.and_then(|x| self.float_of(key, &x)))
                .collect::<PyResult<Vec<f64>>>()?;
            *row = <[f64; C]>::try_from(xs.as_slice())
                .map_err(|_| self.err(key, &format!("must hold rows of {C} numbers")))?;
        }
        Ok(out)
    }

    pub(crate) fn vec3s<const K: usize>(&self, key: &str) -> PyResult<[Vec3; K]> {
        Ok(self
            .rows_n::<K, 3>(key)?
            .map(|r| Vec3::new(r[0], r[1], r[2])))
    }

    pub(crate) fn vec2s<const K: usize>(&self, key: &str) -> PyResult<[Vec2; K]> {
        Ok(self.rows_n::<K, 2>(key)?.map(|r| Vec2::new(r[0], r[1])))
    }

    pub(crate) fn int<T: TryFrom<i64>>(&self, key: &str) -> PyResult<T> {
        let v = self.get(key)?;
        if v.is_instance_of::<PyBool>() {
            return Err(self.err(key, "must be an integer, got a bool"));
        }
        let i: i64 = v
            .extract()
            .map_err(|_| self.err(key, &format!("must be an integer, got {}", type_name(&v))))?;
        T::try_from(i).map_err(|_| self.err(key, &format!("is out of range: {i}")))
    }

    /// Non-negative integers.
    pub(crate) fn ints<T: TryFrom<i64>>(&self, key: &str) -> PyResult<Vec<T>> {
        self.list(key)?
            .iter()
            .map(|v| {
                if v.is_instance_of::<PyBool>() {
                    return Err(self.err(key, "must hold integers, got a bool"));
                }
                let i: i64 = v
                    .extract()
                    .map_err(|_| self.err(key, "must hold integers"))?;
                T::try_from(i)
                    .map_err(|_| self.err(key, &format!("holds {i}, which is out of range")))
            })
            .collect()
    }

    pub(crate) fn bool(&self, key: &str) -> PyResult<bool> {
        let v = self.get(key)?;
        v.cast::<PyBool>().map(|b| b.is_true()).map_err(|_| {
            self.err(
                key,
                &format!("must be True or False, got {}", type_name(&v)),
            )
        })
    }

    pub(crate) fn string(&self, key: &str) -> PyResult<String> {
        let v = self.get(key)?;
        v.extract()
            .map_err(|_| self.err(key, &format!("must be a string, got {}", type_name(&v))))
    }

    /// A list (or tuple) of items.
    pub(crate) fn list(&self, key: &str) -> PyResult<Vec<Bound<'py, PyAny>>> {
        let v = self.get(key)?;
        if v.is_instance_of::<PyString>() || v.is_instance_of::<PyDict>() {
            return Err(self.err(key, &format!("must be a list, got {}", type_name(&v))));
        }
        v.try_iter()
            .map_err(|_| self.err(key, &format!("must be a list, got {}", type_name(&v))))?
            .collect()
    }
}

/// The name of `obj`'s type, for error messages; a type whose name cannot be read is named
/// "an object" (the message then still says which key was wrong).
fn type_name(obj: &Bound<'_, PyAny>) -> String {
    match obj.get_type().name() {
        Ok(n) => n.to_string(),
        Err(_) => "an object".into(),
    }
}

/// A float's bits for hashing, consistent with `==` on the float and on its dict value
/// (-0.0 as 0.0, every NaN alike).
pub(crate) fn bits(x: f64) -> u64 {
    if x.is_nan() {
        f64::NAN.to_bits()
    } else {
        (x + 0.0).to_bits()
    }
}

/// A hash of some parts of an object that equal objects share.
pub(crate) fn hash_of(parts: &[u64]) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    parts.hash(&mut h);
    h.finish()
}

/// `(Type.from_dict, (state,))` for `__reduce__`: pickling goes through the dict.
pub(crate) fn reduce<'py, T: pyo3::PyTypeInfo>(
    py: Python<'py>,
    state: Bound<'py, PyDict>,
) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
    Ok((py.get_type::<T>().getattr("from_dict")?, (state,)))
}
