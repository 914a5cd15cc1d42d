//! `Tyre.sweep`: steady states over NumPy-broadcast inputs, solved in parallel (rayon) with the
//! GIL released, in chunks between which Ctrl-C and the progress bar are served.

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use rayon::prelude::*;
use tyre::steady::{self, LateralClosure, OperatingPoint, SteadyState};

use crate::progress::Progress;
use crate::steady::SteadyArgs;
use crate::tyre_class::PyTyre;

/// Points solved between two checks for Ctrl-C (the command line's chunk, `tyre sweep`).
const CHUNK_POINTS: usize = 1000;

/// A sweep longer than this shows a progress bar by default (as `tyre sweep` on a terminal).
const PROGRESS_MIN_POINTS: usize = 200;

/// The numeric inputs of a sweep, each broadcastable.
pub struct SweepInputs<'py> {
    /// `P`, N.
    pub load: Bound<'py, PyAny>,
    /// `ε`, degrees.
    pub slip_angle_deg: Bound<'py, PyAny>,
    /// `F1`, N.
    pub longitudinal_force: Bound<'py, PyAny>,
    /// `c`, m/s.
    pub speed: Bound<'py, PyAny>,
    /// `R`, m (`None`: straight).
    pub path_radius: Option<Bound<'py, PyAny>>,
    /// `F2`, N (`None` unless the paper's closure).
    pub lateral_force: Option<Bound<'py, PyAny>>,
}

/// The outputs of one point, the scalar keys of `tyre steady --json`.
const OUTPUTS: [&str; 16] = [
    "alpha1",
    "alpha2",
    "d1",
    "d2",
    "d3",
    "delta",
    "delta1",
    "spin_ratio",
    "F1",
    "F2",
    "P",
    "M2",
    "M3",
    "contact_length_m",
    "contact_centre_shift_m",
    "deflection_m",
];

/// [`OUTPUTS`] of `s` on a tread of radius `r` (m); NaN where the JSON has `null`.
fn outputs(s: &SteadyState, r: f64) -> [f64; 16] {
    let l = &s.loads;
    let nan = f64::NAN;
    [
        s.alpha1,
        s.alpha2,
        s.d1,
        s.d2,
        s.d3,
        s.delta.unwrap_or(nan),
        s.delta1.unwrap_or(nan),
        s.spin_ratio.unwrap_or(nan),
        l.f1,
        l.f2,
        l.p,
        l.m2,
        l.m3,
        s.contact_length,
        s.contact_centre_shift,
        r * s.d2,
    ]
}

/// Runs the sweep and returns a `tyre.SweepResult` (a dict of arrays of the broadcast shape).
pub fn sweep<'py>(
    py: Python<'py>,
    tyre: &PyTyre,
    inputs: SweepInputs<'py>,
    args: &SteadyArgs<'_>,
    progress: Option<bool>,
) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    let mut named: Vec<(&str, Bound<'py, PyAny>)> = vec![
        ("load", inputs.load),
        ("slip_angle_deg", inputs.slip_angle_deg),
        ("longitudinal_force", inputs.longitudinal_force),
        ("speed", inputs.speed),
    ];
    if let Some(r) = inputs.path_radius {
        named.push(("path_radius", r));
    }
    if let Some(f2) = inputs.lateral_force {
        named.push(("lateral_force", f2));
    }
    let arrays = named
        .iter()
        .map(|(_, v)| np.call_method1("asarray", (v, "float64")))
        .collect::<PyResult<Vec<_>>>()?;
    let broadcast = np.call_method1("broadcast_arrays", PyTuple::new(py, &arrays)?)?;
    let shape: Vec<usize> = broadcast.get_item(0)?.getattr("shape")?.extract()?;
    let mut flat = Vec::with_capacity(named.len());
    for k in 0..named.len() {
        let a = np
            .call_method1("ascontiguousarray", (broadcast.get_item(k)?,))?
            .call_method0("ravel")?;
        let a: PyReadonlyArray1<'_, f64> = a.extract()?;
        flat.push(a.as_slice()?.to_vec());
    }
    let column = |name: &str| named.iter().position(|(n, _)| *n == name).map(|k| &flat[k]);
    // The choices once (a bad keyword is a ValueError before any work).
    let base = args.inputs(tyre)?;
    let count: usize = flat[0].len();
    let (loads, slips, f1s, speeds) = (&flat[0], &flat[1], &flat[2], &flat[3]);
    let radii = column("path_radius");
    let f2s = column("lateral_force");
    let points: Vec<OperatingPoint> = (0..count)
        .map(|i| OperatingPoint {
            load: loads[i],
            longitudinal_force: f1s[i],
            slip_angle: slips[i].to_radians(),
            speed: speeds[i],
            path_radius: radii.map(|r| r[i]),
            closure: match (base.point.closure, f2s) {
                (LateralClosure::Paper { .. }, Some(f2)) => LateralClosure::Paper {
                    lateral_force: f2[i],
                },
                (closure, _) => closure,
            },
            ..base.point
        })
        .collect();

    let r = base.rolling.tread_radius;
    let bar = Progress::new(
        py,
        count,
        "tyre sweep",
        progress,
        count > PROGRESS_MIN_POINTS,
    )?;
    let mut values = vec![Vec::with_capacity(count); OUTPUTS.len()];
    let mut errors: Vec<Option<String>> = Vec::with_capacity(count);
    for chunk in points.chunks(CHUNK_POINTS) {
        let solved: Vec<Result<[f64; 16], String>> = py.detach(|| {
            chunk
                .par_iter()
                .map(|p| {
                    steady::solve(&base.rolling, p, base.method)
                        .map(|s| outputs(&s, r))
                        .map_err(|e| e.to_string())
                })
                .collect()
        });
        for row in solved {
            match row {
                Ok(v) => {
                    for (col, x) in values.iter_mut().zip(v) {
                        col.push(x);
                    }
                    errors.push(None);
                }
                Err(e) => {
                    for col in values.iter_mut() {
                        col.push(f64::NAN);
                    }
                    errors.push(Some(e));
                }
            }
        }
        py.check_signals()?;
        bar.update(py, chunk.len())?;
    }
    drop(bar);

    let out = PyDict::new(py);
    let shaped = |v: Vec<f64>| PyArray1::from_vec(py, v).reshape(shape.clone());
    for ((name, _), v) in named.iter().zip(flat) {
        out.set_item(*name, shaped(v)?)?;
    }
    for (name, v) in OUTPUTS.iter().zip(values) {
        out.set_item(*name, shaped(v)?)?;
    }
    let error = np
        .call_method1("array", (errors, "object"))?
        .call_method1("reshape", (shape.clone(),))?;
    out.set_item("error", error)?;
    py.import("tyre._results")?
        .getattr("SweepResult")?
        .call1((out,))
}
