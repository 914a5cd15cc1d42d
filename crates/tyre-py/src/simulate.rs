//! `Tyre.simulate` and its result, `tyre.Simulation`: the time-domain model of a scenario
//! ([`tyre::dynamics`]) with the time histories as NumPy arrays, the progress shown by tqdm and
//! Ctrl-C answered between reports.

use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use tyre::dynamics::{simulate_interruptible, Scenario, SimOptions, Simulation};
use tyre::SidewallLaw;
use tyre_output::csv::simulation::{history_values, HISTORY_COLUMNS};

use crate::convert::{json_to_py, py_to_toml, to_json};
use crate::errors;
use crate::progress::Progress;
use crate::tyre_class::PyTyre;

/// Where a scenario given as a dict comes from, in error messages.
const DICT_ORIGIN: &str = "scenario dict";

/// Steps of the progress bar over a whole simulation.
const PROGRESS_STEPS: usize = 1000;

/// The scenario of `scenario`: a built-in name, a path (`str` or `os.PathLike`) or a dict with
/// the keys of a scenario file.
pub fn scenario_of(scenario: &Bound<'_, PyAny>) -> PyResult<Scenario> {
    if let Ok(d) = scenario.cast::<PyDict>() {
        let table = py_to_toml(d.as_any(), "")?;
        let text = toml::to_string(&table)
            .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
        return Scenario::from_toml_str(&text, DICT_ORIGIN)
            .map_err(|e| errors::without_line(e.to_string(), DICT_ORIGIN));
    }
    if let Ok(s) = scenario.cast::<PyString>() {
        let name: String = s.extract()?;
        let name = name.as_str();
        let path = Path::new(name);
        // As `tyre simulate --scenario`: a built-in name, else a file.
        if Scenario::builtin_names().contains(&name)
            || !(path.exists()
                || name.ends_with(".toml")
                || name.contains(std::path::MAIN_SEPARATOR))
        {
            return Scenario::builtin(name).map_err(errors::scenario);
        }
        return Scenario::from_path(path).map_err(errors::scenario);
    }
    let path: PathBuf = scenario.extract()?;
    Scenario::from_path(&path).map_err(errors::scenario)
}

/// Runs `scenario` on `tyre` (with the sidewall law `law`, the tyre's own if `None`) with
/// `options`, the GIL released; the progress callback takes it
/// back to move the bar and to check for Ctrl-C (a `KeyboardInterrupt` stops the run).
pub fn simulate(
    py: Python<'_>,
    tyre: &PyTyre,
    law: Option<SidewallLaw>,
    scenario: Scenario,
    options: SimOptions,
    progress: Option<bool>,
) -> PyResult<PySimulation> {
    let rolling = tyre.rolling(law);
    let mass = *tyre.tyre.mass();
    let desc = format!("simulating `{}`", scenario.name());
    let bar = Progress::new(py, PROGRESS_STEPS, &desc, progress, true)?;
    let mut shown = 0usize;
    let mut interrupt: Option<PyErr> = None;
    let result = py.detach(|| {
        simulate_interruptible(&rolling, &mass, &scenario, &options, &mut |f| {
            Python::attach(|py| {
                if let Err(e) = py.check_signals() {
                    interrupt = Some(e);
                    return ControlFlow::Break(());
                }
                let target = (f * PROGRESS_STEPS as f64).round() as usize;
                if target > shown {
                    if let Err(e) = bar.update(py, target - shown) {
                        interrupt = Some(e);
                        return ControlFlow::Break(());
                    }
                    shown = target;
                }
                ControlFlow::Continue(())
            })
        })
    });
    drop(bar);
    if let Some(e) = interrupt {
        return Err(e);
    }
    let sim = result.map_err(errors::simulate)?;
    Ok(PySimulation {
        sim,
        scenario,
        tyre: tyre.tyre.name().to_string(),
        sidewall: rolling.sidewall,
    })
}

/// The time histories of the runs of a scenario and their summary.
#[pyclass(name = "Simulation", module = "tyre", frozen)]
pub struct PySimulation {
    sim: Simulation,
    scenario: Scenario,
    tyre: String,
    /// The sidewall law the ring integrated.
    sidewall: SidewallLaw,
}

#[pymethods]
impl PySimulation {
    /// The runs, one dict each: `label`, `drive_frequency_hz` (sine runs, else `None`) and the
    /// time histories as NumPy arrays under the column names of `tyre simulate`'s CSV
    /// (`time_s`, `f2_N`, `m3_Nm`, …, `stuck_nodes`).
    #[getter]
    fn runs<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.sim
            .runs
            .iter()
            .map(|run| {
                let d = PyDict::new(py);
                d.set_item("label", &run.label)?;
                d.set_item("drive_frequency_hz", run.drive_frequency)?;
                let rows: Vec<[f64; 27]> = run.samples.iter().map(history_values).collect();
                for (k, name) in HISTORY_COLUMNS.iter().enumerate() {
                    let col: Vec<f64> = rows.iter().map(|r| r[k]).collect();
                    d.set_item(*name, PyArray1::from_vec(py, col))?;
                }
                let stuck: Vec<u64> = run.samples.iter().map(|s| s.stuck as u64).collect();
                d.set_item("stuck_nodes", PyArray1::from_vec(py, stuck))?;
                Ok(d)
            })
            .collect()
    }

    /// The scenario's name.
    #[getter]
    fn scenario(&self) -> &str {
        self.scenario.name()
    }

    /// Tread nodes `N`.
    #[getter]
    fn nodes(&self) -> usize {
        self.sim.nodes
    }

    /// Time step, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.sim.dt
    }

    /// The JSON summary of `tyre simulate --json` (no files written), as a dict.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let doc = tyre_output::json::simulation::summary(
            &self.scenario,
            &self.tyre,
            self.sidewall,
            &self.sim,
            &[],
        );
        json_to_py(py, &to_json(&doc)?)
    }

    fn __repr__(&self) -> String {
        format!(
            "Simulation({:?}, {} runs, N = {}, dt = {} s)",
            self.scenario.name(),
            self.sim.runs.len(),
            self.sim.nodes,
            tyre::fmt_num(self.sim.dt)
        )
    }
}
