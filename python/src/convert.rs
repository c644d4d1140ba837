//! Conversions between Python objects and the library's serde types.
//!
//! Into Rust: a Python object (dicts, lists, tuples, numbers, strings,
//! `None`, numpy arrays and scalars) becomes a `serde_json::Value`, which
//! is then deserialized with `serde_path_to_error` so that a type error
//! names the field (`vehicle.mass`). Out of Rust: `pythonize` (floats stay
//! floats, NaN and infinities included) and numpy arrays for numeric
//! series.

use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::{Map, Number, Value};

/// Where a value sits inside a document (for error messages).
pub enum Loc<'a> {
    /// The document itself.
    Root,
    /// A field of a mapping.
    Key(&'a Loc<'a>, &'a str),
    /// An element of a sequence.
    Index(&'a Loc<'a>, usize),
}

impl Loc<'_> {
    /// Dotted path, e.g. `lead.d[3]` (`<root>` for the document).
    pub fn path(&self) -> String {
        match self {
            Loc::Root => String::new(),
            Loc::Key(p, k) => {
                let p = p.path();
                if p.is_empty() {
                    (*k).to_string()
                } else {
                    format!("{p}.{k}")
                }
            }
            Loc::Index(p, i) => format!("{}[{i}]", p.path()),
        }
    }

    fn describe(&self) -> String {
        match self.path() {
            p if p.is_empty() => "the document".to_string(),
            p => format!("field `{p}`"),
        }
    }
}

/// A Python object as a JSON value. Non-finite floats are rejected (JSON
/// documents of the library cannot hold them): the error names the field.
pub fn to_value(obj: &Bound<'_, PyAny>, loc: &Loc<'_>) -> PyResult<Value> {
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if obj.is_instance_of::<PyInt>() {
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(Value::Number(i.into()));
        }
        if let Ok(u) = obj.extract::<u64>() {
            return Ok(Value::Number(u.into()));
        }
        return Err(PyValueError::new_err(format!(
            "{}: integer {} is out of range",
            loc.describe(),
            obj.str()?
        )));
    }
    if obj.is_instance_of::<PyFloat>() {
        let x: f64 = obj.extract()?;
        return Number::from_f64(x).map(Value::Number).ok_or_else(|| {
            PyValueError::new_err(format!(
                "{}: value {x} is not finite (expected a finite number)",
                loc.describe()
            ))
        });
    }
    if obj.is_instance_of::<PyString>() {
        return Ok(Value::String(obj.extract::<String>()?));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut m = Map::new();
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| {
                PyTypeError::new_err(format!(
                    "{}: keys must be strings, found {}",
                    loc.describe(),
                    k.repr().map(|r| r.to_string()).unwrap_or_default()
                ))
            })?;
            let val = to_value(&v, &Loc::Key(loc, &key))?;
            m.insert(key, val);
        }
        return Ok(Value::Object(m));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut out = Vec::new();
        for (i, v) in obj.try_iter()?.enumerate() {
            out.push(to_value(&v?, &Loc::Index(loc, i))?);
        }
        return Ok(Value::Array(out));
    }
    // numpy arrays and scalars (and anything else array-like).
    if obj.hasattr("tolist")? {
        let plain = obj.call_method0("tolist")?;
        if !plain.is(obj) {
            return to_value(&plain, loc);
        }
    }
    Err(PyTypeError::new_err(format!(
        "{}: cannot use a value of type {} (expected a number, string, bool, None, list, dict or numpy array)",
        loc.describe(),
        obj.get_type().name()?
    )))
}

/// Deserialize `value` into `T`; a type error names the field (`what`
/// prefixes the message, e.g. `instance JSON`).
pub fn from_value<T: DeserializeOwned>(value: Value, what: &str) -> PyResult<T> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if path == "." || path.is_empty() {
            PyValueError::new_err(format!("{what}: {inner}"))
        } else {
            PyValueError::new_err(format!("{what}: field `{path}`: {inner}"))
        }
    })
}

/// A serializable value as Python objects (dicts, lists, floats, …).
pub fn to_py<'py, T: Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    pythonize::pythonize(py, value).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// A float64 vector.
pub fn arr1<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// An `n × K` float64 matrix from rows.
pub fn arr2<'py, const K: usize>(py: Python<'py>, rows: &[[f64; K]]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    // The shape matches the data by construction.
    let a = Array2::from_shape_vec((rows.len(), K), flat).unwrap_or_else(|_| Array2::zeros((0, K)));
    PyArray2::from_owned_array(py, a)
}

/// A float64 sequence (numpy array of any numeric dtype, list, tuple) as
/// a vector; `what` names the argument in errors.
pub fn f64_vec(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let a: PyArrayLike1<'_, f64, AllowTypeChange> = obj.extract().map_err(|e: PyErr| {
        PyTypeError::new_err(format!(
            "{what}: expected a one-dimensional sequence of numbers ({})",
            e.value(obj.py())
        ))
    })?;
    Ok(a.as_array().to_vec())
}
