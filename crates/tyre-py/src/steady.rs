//! `Tyre.steady` and its result, `tyre.SteadyState`: one steady state (sections 3 and 4 of the
//! paper) with the keys of `tyre steady --json` as attributes.

use std::sync::{Arc, OnceLock};

use numpy::PyArray1;
use pyo3::exceptions::PyAttributeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;
use tyre::steady::{self, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::{Reading, Tyre};

use crate::convert::{json_to_py, to_json};
use crate::errors;
use crate::options;
use crate::tyre_class::PyTyre;

/// The JSON keys whose values are sampled along the tread or the contact: NumPy arrays here.
const SAMPLE_KEYS: [&str; 2] = ["shape", "contact_reactions"];

/// The keyword arguments of a steady state, as given (SI units, the slip angle in degrees).
pub struct SteadyArgs<'a> {
    /// `P`, N.
    pub load: f64,
    /// `ε`, degrees.
    pub slip_angle_deg: f64,
    /// `F1`, N.
    pub longitudinal_force: f64,
    /// `c`, m/s.
    pub speed: f64,
    /// `R`, m, or straight.
    pub path_radius: Option<f64>,
    /// `"forward"` or `"backward"`.
    pub direction: &'a str,
    /// `"leading-edge"` or `"paper"`.
    pub closure: &'a str,
    /// `F2`, N (the paper's closure only).
    pub lateral_force: Option<f64>,
    /// `"linear"` or `"finite"`.
    pub theory: Option<&'a str>,
    /// `"exact"` or `"closed-form"`.
    pub method: Option<&'a str>,
    /// `"quadratic"` or `"exact-arcs"`.
    pub sidewall: Option<&'a str>,
}

/// The library inputs of one steady solve.
pub struct SteadyInputs {
    /// The tyre as the solvers see it.
    pub rolling: RollingTyre,
    /// The operating point.
    pub point: OperatingPoint,
    /// Theory and method.
    pub method: SteadyMethod,
}

impl SteadyArgs<'_> {
    /// The library inputs on `tyre` (choices checked here; numbers by the solver).
    pub fn inputs(&self, tyre: &PyTyre) -> PyResult<SteadyInputs> {
        let method = options::steady_method(self.theory, self.method)?;
        let law = options::sidewall(self.sidewall)?;
        let point = OperatingPoint {
            load: self.load,
            longitudinal_force: self.longitudinal_force,
            slip_angle: self.slip_angle_deg.to_radians(),
            speed: self.speed,
            path_radius: self.path_radius,
            direction: options::direction(self.direction)?,
            closure: options::closure(self.closure, self.lateral_force)?,
        };
        Ok(SteadyInputs {
            rolling: tyre.rolling(law),
            point,
            method,
        })
    }
}

/// A steady state of the wheel. The attributes are the top-level keys of `tyre steady --json`
/// (SI units, angles in radians; forces and moments applied to the disc, (2.8)); the samples
/// `shape` and `contact_reactions` are dicts of NumPy arrays; `to_dict()` is the JSON object.
#[pyclass(name = "SteadyState", module = "tyre", frozen)]
pub struct PySteadyState {
    state: SteadyState,
    tyre: Arc<Tyre>,
    reading: Reading,
    json: OnceLock<Value>,
}

impl PySteadyState {
    /// Solves `args` on `tyre` with the GIL released.
    pub fn solve(py: Python<'_>, tyre: &PyTyre, args: &SteadyArgs<'_>) -> PyResult<Self> {
        let inputs = args.inputs(tyre)?;
        let state = py
            .detach(|| steady::solve(&inputs.rolling, &inputs.point, inputs.method))
            .map_err(errors::steady)?;
        Ok(Self {
            state,
            tyre: tyre.tyre.clone(),
            reading: tyre.reading,
            json: OnceLock::new(),
        })
    }

    fn json(&self) -> PyResult<&Value> {
        if let Some(v) = self.json.get() {
            return Ok(v);
        }
        let doc = tyre_output::json::steady::steady(&self.tyre, self.reading, &self.state);
        let value = to_json(&doc)?;
        Ok(self.json.get_or_init(|| value))
    }
}

/// A JSON number array (`null` → NaN) or bool array as a NumPy array.
fn array<'py>(py: Python<'py>, values: &[Value]) -> PyResult<Bound<'py, PyAny>> {
    if values.iter().all(Value::is_boolean) && !values.is_empty() {
        let v: Vec<bool> = values.iter().map(|x| x.as_bool() == Some(true)).collect();
        return Ok(PyArray1::from_vec(py, v).into_any());
    }
    if values.iter().all(|x| x.is_number() || x.is_null()) {
        let v: Vec<f64> = values
            .iter()
            .map(|x| x.as_f64().unwrap_or(f64::NAN))
            .collect();
        return Ok(PyArray1::from_vec(py, v).into_any());
    }
    Ok(PyList::new(
        py,
        values
            .iter()
            .map(|x| json_to_py(py, x))
            .collect::<PyResult<Vec<_>>>()?,
    )?
    .into_any())
}

/// Samples as a dict of arrays: an object of arrays (`shape`), or an array of objects
/// (`contact_reactions`) turned into one array per key.
fn columns<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    let out = PyDict::new(py);
    match value {
        Value::Object(map) => {
            for (k, v) in map {
                match v {
                    Value::Array(items) => out.set_item(k, array(py, items)?)?,
                    other => out.set_item(k, json_to_py(py, other)?)?,
                }
            }
        }
        Value::Array(rows) => {
            let keys: Vec<&String> = match rows.first() {
                Some(Value::Object(first)) => first.keys().collect(),
                _ => Vec::new(),
            };
            for k in keys {
                let col: Vec<Value> = rows.iter().map(|r| r[k.as_str()].clone()).collect();
                out.set_item(k, array(py, &col)?)?;
            }
        }
        other => return json_to_py(py, other),
    }
    Ok(out.into_any())
}

#[pymethods]
impl PySteadyState {
    /// Contact edge `α1` (front), rad.
    #[getter]
    fn alpha1(&self) -> f64 {
        self.state.alpha1
    }
    /// Contact edge `α2` (rear), rad.
    #[getter]
    fn alpha2(&self) -> f64 {
        self.state.alpha2
    }
    /// `d1` of (3.2): longitudinal shift of the contact line / r.
    #[getter]
    fn d1(&self) -> f64 {
        self.state.d1
    }
    /// `d2 = 1 − X3/r`: radial deflection of the wheel centre / r.
    #[getter]
    fn d2(&self) -> f64 {
        self.state.d2
    }
    /// `d3` of (3.2): lateral offset of the contact line / r.
    #[getter]
    fn d3(&self) -> f64 {
        self.state.d3
    }
    /// `F1`, N, applied to the disc (2.8).
    #[getter(F1)]
    fn f1(&self) -> f64 {
        self.state.loads.f1
    }
    /// `F2`, N, applied to the disc (2.8).
    #[getter(F2)]
    fn f2(&self) -> f64 {
        self.state.loads.f2
    }
    /// `P`, N, applied to the disc (2.8).
    #[getter(P)]
    fn p(&self) -> f64 {
        self.state.loads.p
    }
    /// `M2`, N·m, about the axle (2.8).
    #[getter(M2)]
    fn m2(&self) -> f64 {
        self.state.loads.m2
    }
    /// `M3`, N·m, about the vertical (2.8).
    #[getter(M3)]
    fn m3(&self) -> f64 {
        self.state.loads.m3
    }

    /// Any other key of `tyre steady --json` (`delta`, `contact_length_m`, `edge_reactions`,
    /// `warnings`, …); `shape` and `contact_reactions` as dicts of NumPy arrays.
    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        let json = self.json()?;
        match json.get(name) {
            Some(v) if SAMPLE_KEYS.contains(&name) => columns(py, v),
            Some(v) => json_to_py(py, v),
            None => Err(PyAttributeError::new_err(format!(
                "SteadyState has no attribute {name:?}; its attributes are the keys of \
                 `tyre steady --json`: {}",
                json.as_object()
                    .map(|m| m.keys().cloned().collect::<Vec<_>>().join(", "))
                    .unwrap_or_default()
            ))),
        }
    }

    fn __dir__(&self) -> PyResult<Vec<String>> {
        let mut keys: Vec<String> = self
            .json()?
            .as_object()
            .map(|m| m.keys().cloned().collect())
            .unwrap_or_default();
        keys.push("to_dict".into());
        Ok(keys)
    }

    /// The JSON object of `tyre steady --json` for this state, as a dict (lists, not arrays;
    /// `None` for JSON's `null`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_to_py(py, self.json()?)
    }

    fn __repr__(&self) -> String {
        let op = &self.state.operating_point;
        format!(
            "SteadyState(load={} N, slip_angle_deg={}, F2={} N, M3={} N·m, d2={})",
            tyre::fmt_num(op.load),
            tyre::fmt_num(op.slip_angle.to_degrees()),
            tyre::fmt_num(self.state.loads.f2),
            tyre::fmt_num(self.state.loads.m3),
            tyre::fmt_num(self.state.d2)
        )
    }
}
