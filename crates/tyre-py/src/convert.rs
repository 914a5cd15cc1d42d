//! Conversions between Python objects and the JSON and TOML values of the library's documents.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};
use serde_json::Value;

/// A JSON value as the Python object `json.loads` would give for it (`null` → `None`).
pub fn json_to_py<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u)) => u.into_pyobject(py)?.into_any(),
            _ => PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any(),
        },
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(json_to_py(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, json_to_py(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

/// The JSON value of a serialisable library document.
pub fn to_json<T: serde::Serialize>(doc: &T) -> PyResult<Value> {
    serde_json::to_value(doc).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// A Python value (a dict of the scenario file's keys) as a TOML value; `key` names it in
/// errors (dotted, as in the file).
pub fn py_to_toml(value: &Bound<'_, PyAny>, key: &str) -> PyResult<toml::Value> {
    if value.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(value.extract()?));
    }
    if value.is_instance_of::<PyInt>() {
        return Ok(toml::Value::Integer(value.extract()?));
    }
    if value.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(value.extract()?));
    }
    if let Ok(s) = value.cast::<PyString>() {
        return Ok(toml::Value::String(s.extract::<String>()?));
    }
    if let Ok(d) = value.cast::<PyDict>() {
        let mut table = toml::Table::new();
        for (k, v) in d.iter() {
            let k: String = k.extract().map_err(|_| {
                PyValueError::new_err(format!("scenario key `{key}`: keys must be strings"))
            })?;
            let dotted = if key.is_empty() {
                k.clone()
            } else {
                format!("{key}.{k}")
            };
            table.insert(k, py_to_toml(&v, &dotted)?);
        }
        return Ok(toml::Value::Table(table));
    }
    // NumPy scalars and arrays, tuples, lists: through their Python numbers and lists.
    if let Ok(item) = value.call_method0("item") {
        if !item.is(value) && !item.is_instance_of::<PyList>() {
            return py_to_toml(&item, key);
        }
    }
    if let Ok(list) = value.call_method0("tolist") {
        if list.is_instance_of::<PyList>() {
            return py_to_toml(&list, key);
        }
    }
    if let Ok(iter) = value.try_iter() {
        let mut items = Vec::new();
        for item in iter {
            items.push(py_to_toml(&item?, key)?);
        }
        return Ok(toml::Value::Array(items));
    }
    Err(PyValueError::new_err(format!(
        "scenario key `{key}` = {} is not valid: a number, a string, a bool, a list or a dict",
        value.repr()?
    )))
}
