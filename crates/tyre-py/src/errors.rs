//! Library errors as Python exceptions: bad input is a `ValueError` with the library's message
//! (naming the field, the value and the valid range); a model that finds no answer is a
//! `tyre.SolveError`.

use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use tyre::dynamics::{ScenarioError, SimulateError};
use tyre::mesh::MeshError;
use tyre::steady::SteadyError;
use tyre::TyreFileError;

pyo3::create_exception!(
    tyre,
    SolveError,
    PyRuntimeError,
    "No steady state (or no simulation) was found for valid inputs: the solver did not converge, \
     or the motion left the model's range. The message names the reason and the operating point."
);

/// A steady-state error: `ValueError` for the input's, [`SolveError`] for the solver's.
pub fn steady(e: SteadyError) -> PyErr {
    if e.is_input_error() {
        PyValueError::new_err(e.to_string())
    } else {
        SolveError::new_err(e.to_string())
    }
}

/// A rejected tyre (file, preset name or constructor values): `ValueError`.
pub fn tyre_file(e: TyreFileError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A rejected scenario: `ValueError`.
pub fn scenario(e: ScenarioError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A simulation error: `ValueError` for the input's, `KeyboardInterrupt` for Ctrl-C,
/// [`SolveError`] for a run that did not finish.
pub fn simulate(e: SimulateError) -> PyErr {
    match e {
        SimulateError::Interrupted { .. } => PyKeyboardInterrupt::new_err(e.to_string()),
        e if e.is_input_error() => PyValueError::new_err(e.to_string()),
        e => SolveError::new_err(e.to_string()),
    }
}

/// A mesh error: `ValueError` for a bad scale or resolution, else [`SolveError`].
pub fn mesh(e: MeshError) -> PyErr {
    match e {
        MeshError::InvalidInput { .. } => PyValueError::new_err(e.to_string()),
        e => SolveError::new_err(e.to_string()),
    }
}

/// A `ValueError` naming the keyword argument `name`, its value and the valid values.
pub fn bad_choice(name: &str, value: &str, valid: &[&str]) -> PyErr {
    PyValueError::new_err(format!(
        "{name} = {value:?} is not valid: one of {}",
        valid
            .iter()
            .map(|v| format!("{v:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

/// A `ValueError` with the message `msg` of an error in a file that the bindings generated from
/// keywords or a dict (`origin`), without that file's line number: `origin: …`.
pub fn without_line(msg: String, origin: &str) -> PyErr {
    let stripped = msg
        .strip_prefix(origin)
        .map(|r| r.trim_start_matches(|c: char| c == ':' || c.is_ascii_digit()))
        .map(|r| format!("{origin}: {}", r.trim_start()));
    PyValueError::new_err(stripped.unwrap_or(msg))
}
