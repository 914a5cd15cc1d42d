//! `tyre.Tyre`: a validated tyre (a preset, a tyre file or keyword values) and the reading of
//! (1.12) its coefficients are taken in.

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use tyre::coefficient_report::CoefficientReport;
use tyre::dynamics::SimOptions;
use tyre::steady::{characteristics_loads, characteristics_row, RollingTyre, DEFAULT_SPEED};
use tyre::stretched_string::StretchedString;
use tyre::{Coefficients, Reading, SidewallLaw, Tyre, PRESETS};
use tyre_output::table::characteristics::LoadFailure;

use crate::convert::{json_to_py, to_json};
use crate::errors;
use crate::options;
use crate::shape::{self, PyShape, DEFAULT_RESOLUTION, DEFAULT_SCALE};
use crate::simulate::{self, PySimulation};
use crate::steady::{PySteadyState, SteadyArgs};
use crate::sweep::{self, SweepInputs};

/// Where the tyre of keyword values comes from, in error messages.
const KEYWORD_ORIGIN: &str = "tyre.Tyre()";

/// A tyre of the Vil'ke–Dvornikov model.
#[pyclass(name = "Tyre", module = "tyre", frozen)]
pub struct PyTyre {
    pub(crate) tyre: Arc<Tyre>,
    pub(crate) reading: Reading,
    /// What the steady solvers need (the coefficients evaluated once).
    rolling: RollingTyre,
}

impl PyTyre {
    /// What the steady solvers need, with the sidewall law `law` (the tyre's own if `None`).
    pub(crate) fn rolling(&self, law: Option<SidewallLaw>) -> RollingTyre {
        match law {
            Some(law) => self.rolling.with_sidewall(law),
            None => self.rolling,
        }
    }

    fn build(tyre: Tyre, reading: Reading) -> Self {
        Self {
            rolling: RollingTyre::new(&tyre, reading),
            tyre: Arc::new(tyre),
            reading,
        }
    }

    fn report(&self) -> CoefficientReport {
        CoefficientReport::new((*self.tyre).clone(), self.reading)
    }
}

/// The TOML text of a tyre file with the given values (a tyre file is the one route that
/// checks every value and names its key).
#[allow(clippy::too_many_arguments)]
fn tyre_toml(
    name: &str,
    description: Option<&str>,
    geometry: [f64; 3],
    pressure: f64,
    mass: [f64; 4],
    coefficients: Option<[f64; 5]>,
) -> String {
    let table = |pairs: &[(&str, f64)]| {
        let mut t = toml::Table::new();
        for &(k, v) in pairs {
            t.insert(k.into(), toml::Value::Float(v));
        }
        toml::Value::Table(t)
    };
    let mut doc = toml::Table::new();
    doc.insert("name".into(), toml::Value::String(name.into()));
    if let Some(d) = description {
        doc.insert("description".into(), toml::Value::String(d.into()));
    }
    let [a, b, psi0_deg] = geometry;
    doc.insert(
        "geometry".into(),
        table(&[("a", a), ("b", b), ("psi0_deg", psi0_deg)]),
    );
    doc.insert("inflation".into(), table(&[("pressure", pressure)]));
    let [rho, m, j2, j1] = mass;
    doc.insert(
        "mass".into(),
        table(&[
            ("tread_density", rho),
            ("wheel_mass", m),
            ("inertia_axle", j2),
            ("inertia_vertical", j1),
        ]),
    );
    if let Some([n0, n1, n2, n3, n12]) = coefficients {
        doc.insert(
            "coefficients".into(),
            table(&[("n0", n0), ("n1", n1), ("n2", n2), ("n3", n3), ("n12", n12)]),
        );
    }
    toml::to_string(&doc).unwrap_or_default()
}

/// The coefficients of a dict with the keys `n0, n1, n2, n3, n12` (N·m).
fn coefficients_of(d: &Bound<'_, PyDict>) -> PyResult<[f64; 5]> {
    let names = ["n0", "n1", "n2", "n3", "n12"];
    for key in d.keys() {
        let k: String = key.extract()?;
        if !names.contains(&k.as_str()) {
            return Err(PyValueError::new_err(format!(
                "coefficients: unknown key {k:?}; the keys are n0, n1, n2, n3, n12 (N·m)"
            )));
        }
    }
    let mut out = [0.0; 5];
    for (slot, name) in out.iter_mut().zip(names) {
        *slot = d
            .get_item(name)?
            .ok_or_else(|| {
                PyValueError::new_err(format!(
                    "coefficients: missing key {name:?}; give all of n0, n1, n2, n3, n12 (N·m)"
                ))
            })?
            .extract()?;
    }
    Ok(out)
}

fn coefficients_dict<'py>(py: Python<'py>, c: &Coefficients) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, value) in ["n0", "n1", "n2", "n3", "n12"]
        .into_iter()
        .zip(c.to_array())
    {
        d.set_item(name, value)?;
    }
    Ok(d)
}

#[pymethods]
impl PyTyre {
    /// A tyre from its values (SI units): torus radius `a` (m, axis to the centre circle of the
    /// tube), tube radius `b` (m), bead half-angle `psi0_deg` (degrees, 5 ≤ ψ0 < 180), gauge
    /// pressure `pressure` (Pa), tread density `tread_density` (kg/m), `wheel_mass` (kg),
    /// `inertia_axle` and `inertia_vertical` (kg·m²); optionally measured `coefficients`
    /// (a dict `n0 … n12`, N·m) replacing the closed form. Every value is checked as in a tyre
    /// file (`ValueError` naming the key and its valid range).
    #[new]
    #[pyo3(signature = (*, a, b, psi0_deg, pressure, tread_density, wheel_mass, inertia_axle,
        inertia_vertical, coefficients=None, name="custom", description=None, reading="consistent"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        a: f64,
        b: f64,
        psi0_deg: f64,
        pressure: f64,
        tread_density: f64,
        wheel_mass: f64,
        inertia_axle: f64,
        inertia_vertical: f64,
        coefficients: Option<&Bound<'_, PyDict>>,
        name: &str,
        description: Option<&str>,
        reading: &str,
    ) -> PyResult<Self> {
        let reading = options::reading(reading)?;
        let coefficients = coefficients.map(coefficients_of).transpose()?;
        let text = tyre_toml(
            name,
            description,
            [a, b, psi0_deg],
            pressure,
            [tread_density, wheel_mass, inertia_axle, inertia_vertical],
            coefficients,
        );
        let tyre = Tyre::from_toml_str(&text, KEYWORD_ORIGIN)
            .map_err(|e| errors::without_line(e.to_string(), KEYWORD_ORIGIN))?;
        Ok(Self::build(tyre, reading))
    }

    /// A built-in tyre by name (see `tyre.presets()`).
    #[staticmethod]
    #[pyo3(signature = (name, *, reading="consistent"))]
    fn preset(name: &str, reading: &str) -> PyResult<Self> {
        let reading = options::reading(reading)?;
        Ok(Self::build(
            Tyre::preset(name).map_err(errors::tyre_file)?,
            reading,
        ))
    }

    /// A tyre from a tyre file (TOML; the format of `tyre --tyre FILE`).
    #[staticmethod]
    #[pyo3(signature = (path, *, reading="consistent"))]
    fn from_file(path: PathBuf, reading: &str) -> PyResult<Self> {
        let reading = options::reading(reading)?;
        Ok(Self::build(
            Tyre::from_path(&path).map_err(errors::tyre_file)?,
            reading,
        ))
    }

    /// The tyre's name.
    #[getter]
    fn name(&self) -> &str {
        self.tyre.name()
    }

    /// The reading of (1.12) the coefficients are taken in: `"consistent"` or `"printed"`.
    #[getter]
    fn reading(&self) -> &'static str {
        self.reading.name()
    }

    /// The tread radius `r = a + b`, m.
    #[getter]
    fn tread_radius(&self) -> f64 {
        self.tyre.geometry().tread_radius()
    }

    /// The coefficients `n0, n1, n2, n3, n12` of (1.13), N·m, as a dict.
    fn coefficients<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        coefficients_dict(py, &self.tyre.coefficients(self.reading))
    }

    /// The derived quantities, the `derived` object of `tyre coeffs --json` (tread tension N,
    /// foundation stiffnesses N/m², relaxation length m, γ, n̄, the in-plane roots).
    fn derived<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let json = to_json(&tyre_output::json::coeffs::coeffs(&self.report()))?;
        json_to_py(py, &json["derived"])
    }

    /// The JSON object of `tyre coeffs --json` for this tyre, as a dict.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let json = to_json(&tyre_output::json::coeffs::coeffs(&self.report()))?;
        json_to_py(py, &json)
    }

    /// The steady state at one operating point (sections 3 and 4 of the paper): vertical load
    /// `load` (N), slip angle `slip_angle_deg` (degrees), longitudinal force
    /// `longitudinal_force` (N, applied to the disc), centre speed `speed` (m/s), path radius
    /// `path_radius` (m; `None` rolls straight), `direction` (`"forward"`, `"backward"`),
    /// `closure` (`"leading-edge"`: F2 an output; `"paper"`: F2 = `lateral_force`, N, an
    /// input), `theory` (`"linear"`, `"finite"`), `method` (the linear theory's `"exact"` or
    /// `"closed-form"`) and `sidewall` (`"quadratic"`, `"exact-arcs"`; default the tyre's).
    /// Raises `ValueError` for bad input, `tyre.SolveError` when no steady state is found.
    #[pyo3(signature = (load=None, slip_angle_deg=0.0, longitudinal_force=0.0, speed=None,
        path_radius=None, direction="forward", closure="leading-edge", lateral_force=None,
        theory=None, method=None, sidewall=None))]
    #[allow(clippy::too_many_arguments)]
    fn steady(
        &self,
        py: Python<'_>,
        load: Option<f64>,
        slip_angle_deg: f64,
        longitudinal_force: f64,
        speed: Option<f64>,
        path_radius: Option<f64>,
        direction: &str,
        closure: &str,
        lateral_force: Option<f64>,
        theory: Option<&str>,
        method: Option<&str>,
        sidewall: Option<&str>,
    ) -> PyResult<PySteadyState> {
        let args = SteadyArgs {
            load: self.load_or_nominal(load)?,
            slip_angle_deg,
            longitudinal_force,
            speed: speed.unwrap_or(DEFAULT_SPEED),
            path_radius,
            direction,
            closure,
            lateral_force,
            theory,
            method,
            sidewall,
        };
        PySteadyState::solve(py, self, &args)
    }

    /// Steady states over NumPy-broadcast inputs (`load`, `slip_angle_deg`,
    /// `longitudinal_force`, `speed`, `path_radius`, `lateral_force`: scalars or arrays of any
    /// broadcastable shapes; the other keywords as in `steady`), solved in parallel with the
    /// GIL released. Returns a `tyre.SweepResult`: a dict of float64 arrays of the broadcast
    /// shape (the inputs, and `alpha1 … M3`, `contact_length_m`, … as in `steady`), and `error`,
    /// an object array with the reason of each failed point (`None` where it succeeded; the
    /// point's values are NaN). `progress`: `True`, `False`, or `None` for a tqdm bar when
    /// tqdm is installed and the sweep has more than 200 points. Ctrl-C stops it.
    #[pyo3(signature = (load, slip_angle_deg=None, longitudinal_force=None, speed=None,
        path_radius=None, direction="forward", closure="leading-edge", lateral_force=None,
        theory=None, method=None, sidewall=None, progress=None))]
    #[allow(clippy::too_many_arguments)]
    fn sweep<'py>(
        &self,
        py: Python<'py>,
        load: Bound<'py, PyAny>,
        slip_angle_deg: Option<Bound<'py, PyAny>>,
        longitudinal_force: Option<Bound<'py, PyAny>>,
        speed: Option<Bound<'py, PyAny>>,
        path_radius: Option<Bound<'py, PyAny>>,
        direction: &str,
        closure: &str,
        lateral_force: Option<Bound<'py, PyAny>>,
        theory: Option<&str>,
        method: Option<&str>,
        sidewall: Option<&str>,
        progress: Option<bool>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let number = |x: Option<Bound<'py, PyAny>>, default: f64| -> PyResult<Bound<'py, PyAny>> {
            match x {
                Some(v) => Ok(v),
                None => Ok(default.into_pyobject(py)?.into_any()),
            }
        };
        let inputs = SweepInputs {
            load,
            slip_angle_deg: number(slip_angle_deg, 0.0)?,
            longitudinal_force: number(longitudinal_force, 0.0)?,
            speed: number(speed, DEFAULT_SPEED)?,
            path_radius,
            lateral_force: lateral_force.clone(),
        };
        // The choices of every point; each point takes its numbers from `inputs`.
        let args = SteadyArgs {
            load: f64::NAN,
            slip_angle_deg: f64::NAN,
            longitudinal_force: f64::NAN,
            speed: f64::NAN,
            path_radius: None,
            direction,
            closure,
            lateral_force: lateral_force.map(|_| 0.0),
            theory,
            method,
            sidewall,
        };
        sweep::sweep(py, self, inputs, &args, progress)
    }

    /// The steady-rolling characteristics against load, as `tyre characteristics`: for each
    /// load in `loads` (N; default the command's loads) the cornering stiffness (N/rad, N/deg),
    /// aligning stiffness (N·m/rad), pneumatic trail, relaxation length, contact length (m),
    /// vertical stiffness (N/m), deflection (m) and the linear validity. Returns a
    /// `tyre.CharacteristicsResult`: a dict of arrays keyed as the rows of
    /// `tyre characteristics --json` (a failed load has NaN values and its reason in `error`).
    /// `theory`, `method` and `sidewall` as in `steady`; the default loads span 0.25–2 × the
    /// tyre's nominal load (a load beyond the theory's hypotheses has NaN values and its
    /// reason in `error`).
    #[pyo3(signature = (loads=None, *, theory=None, method=None, sidewall=None))]
    fn characteristics<'py>(
        &self,
        py: Python<'py>,
        loads: Option<Vec<f64>>,
        theory: Option<&str>,
        method: Option<&str>,
        sidewall: Option<&str>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let law = options::sidewall(sidewall)?;
        let steady_method = options::steady_method(theory, method)?;
        let loads = match loads {
            Some(loads) => loads,
            None => characteristics_loads(&self.tyre).ok_or_else(|| {
                PyValueError::new_err(format!(
                    "tyre `{}` has no nominal load: give loads=[P1, P2, ...] (N), or add a \
                     table [load] with nominal = P (N) to its file",
                    self.tyre.name()
                ))
            })?,
        };
        if loads.is_empty() {
            return Err(PyValueError::new_err("loads needs at least one load (N)"));
        }
        let bad: Vec<String> = loads
            .iter()
            .enumerate()
            .filter(|(_, p)| !(p.is_finite() && **p > 0.0))
            .map(|(i, &p)| format!("entry {i} = {} N", tyre::fmt_num(p)))
            .collect();
        if !bad.is_empty() {
            return Err(PyValueError::new_err(format!(
                "loads {} is not valid: each load must be finite and > 0",
                bad.join(", ")
            )));
        }
        let rolling = self.rolling(law);
        let rows: Vec<_> = py.detach(|| {
            loads
                .par_iter()
                .map(|&p| characteristics_row(&rolling, p, steady_method))
                .collect()
        });
        let results: Vec<_> = rows
            .iter()
            .zip(&loads)
            .map(|(r, &p)| r.as_ref().map_err(|e| LoadFailure::new(p, e)))
            .collect();
        let doc = tyre_output::json::characteristics::characteristics_with_failures(
            &self.tyre,
            self.reading,
            steady_method.theory(),
            &results,
        );
        let json = json_to_py(py, &to_json(&doc)?)?;
        py.import("tyre._results")?
            .getattr("CharacteristicsResult")?
            .call_method1("from_json", (json,))
    }

    /// The deformed sidewall of the steady state of the keywords of `steady`, as mesh arrays
    /// (`tyre.Shape`, with `write(path)` for `.vtu` and `.glb`): `scale` multiplies the
    /// displacements (default 5), `resolution = (n_phi, n_psi)` (default (360, 41)).
    #[pyo3(signature = (load=None, slip_angle_deg=0.0, longitudinal_force=0.0, speed=None,
        path_radius=None, direction="forward", closure="leading-edge", lateral_force=None,
        theory=None, method=None, sidewall=None, scale=DEFAULT_SCALE,
        resolution=DEFAULT_RESOLUTION))]
    #[allow(clippy::too_many_arguments)]
    fn shape(
        &self,
        py: Python<'_>,
        load: Option<f64>,
        slip_angle_deg: f64,
        longitudinal_force: f64,
        speed: Option<f64>,
        path_radius: Option<f64>,
        direction: &str,
        closure: &str,
        lateral_force: Option<f64>,
        theory: Option<&str>,
        method: Option<&str>,
        sidewall: Option<&str>,
        scale: f64,
        resolution: (usize, usize),
    ) -> PyResult<PyShape> {
        let args = SteadyArgs {
            load: self.load_or_nominal(load)?,
            slip_angle_deg,
            longitudinal_force,
            speed: speed.unwrap_or(DEFAULT_SPEED),
            path_radius,
            direction,
            closure,
            lateral_force,
            theory,
            method,
            sidewall,
        };
        shape::shape(py, self, &args, scale, resolution)
    }

    /// Runs a scenario of the time-domain model: `scenario` is a built-in name (see
    /// `tyre.scenarios()`), a scenario file (path) or a dict with the keys of a scenario file.
    /// The options override the scenario's: `nodes` (tread nodes N), `dt` (s), `damping`
    /// (N·s/(m·rad)), `duration` (s), `output_interval` (s); `sidewall` as in `steady`.
    /// `progress`: a tqdm bar (`None`:
    /// when tqdm is installed). Ctrl-C stops the run (`KeyboardInterrupt`).
    #[pyo3(signature = (scenario, *, nodes=None, dt=None, damping=None, duration=None,
        output_interval=None, sidewall=None, progress=None))]
    #[allow(clippy::too_many_arguments)]
    fn simulate(
        &self,
        py: Python<'_>,
        scenario: &Bound<'_, PyAny>,
        nodes: Option<usize>,
        dt: Option<f64>,
        damping: Option<f64>,
        duration: Option<f64>,
        output_interval: Option<f64>,
        sidewall: Option<&str>,
        progress: Option<bool>,
    ) -> PyResult<PySimulation> {
        let law = options::sidewall(sidewall)?;
        let scenario = simulate::scenario_of(scenario)?;
        let options = SimOptions {
            nodes,
            dt,
            damping,
            duration,
            output_interval,
            snapshot_interval: None,
        };
        simulate::simulate(py, self, law, scenario, options, progress)
    }

    /// The classic stretched string of this tyre (D3.12: `σ = r/γ`, `c_y = n3/r³`) with the
    /// contact half-length `half_length` (m, e.g. half the `contact_length_m` of a steady
    /// state): a dict of `cornering_stiffness_n_per_rad` (`2c_y(σ + a)²`),
    /// `aligning_stiffness_n_m_per_rad` (`2c_y a(σ² + σa + a²/3)`),
    /// `lateral_shift_stiffness_n_per_m` (`2c_y(σ + a)`) and
    /// `first_order_relaxation_length_m` (`σ + a`). The reference curves of `tyre.plot`.
    fn stretched_string<'py>(
        &self,
        py: Python<'py>,
        half_length: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let string = StretchedString::of_tyre(&self.rolling(None), half_length)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let d = PyDict::new(py);
        d.set_item(
            "cornering_stiffness_n_per_rad",
            string.cornering_stiffness(),
        )?;
        d.set_item(
            "aligning_stiffness_n_m_per_rad",
            string.aligning_stiffness(),
        )?;
        d.set_item(
            "lateral_shift_stiffness_n_per_m",
            string.lateral_shift_stiffness(),
        )?;
        d.set_item(
            "first_order_relaxation_length_m",
            string.first_order_relaxation_length(),
        )?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let g = self.tyre.geometry();
        format!(
            "Tyre({:?}, a={} m, b={} m, psi0_deg={}, pressure={} Pa, reading={:?})",
            self.tyre.name(),
            tyre::fmt_num(g.torus_radius()),
            tyre::fmt_num(g.tube_radius()),
            tyre::fmt_num(g.bead_half_angle().to_degrees()),
            tyre::fmt_num(self.tyre.pressure()),
            self.reading.name()
        )
    }
}

/// The built-in tyres: a list of dicts `{name, description, tyre}`, the JSON array of
/// `tyre presets --json`.
#[pyfunction]
pub fn presets(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    let tyres: Vec<_> = PRESETS
        .iter()
        .map(|p| Tyre::preset(p.name).map(|t| (p, t)))
        .collect::<Result<_, _>>()
        .map_err(errors::tyre_file)?;
    let json = to_json(&tyre_output::json::presets::presets(&tyres))?;
    json_to_py(py, &json)
}

impl PyTyre {
    /// `load` (N), or the tyre's nominal load when it is `None` (`ValueError` when the tyre has
    /// none).
    fn load_or_nominal(&self, load: Option<f64>) -> PyResult<f64> {
        load.or_else(|| self.tyre.nominal_load()).ok_or_else(|| {
            PyValueError::new_err(format!(
                "tyre `{}` has no nominal load: give load=P (N), or add a table [load] with \
                 nominal = P (N) to its file",
                self.tyre.name()
            ))
        })
    }
}
