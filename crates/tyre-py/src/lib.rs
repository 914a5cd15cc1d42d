//! Python bindings of the `tyre` pneumatic-tyre model (the extension module `tyre._tyre` of the
//! Python package `tyre`, `crates/tyre-py/python/tyre/`).
//!
//! The bindings compute nothing of their own: the numbers come from the `tyre` library and the
//! documents (`to_dict()`, the 3D files) from `tyre-output`, so that they equal the command
//! line's. Errors: bad input is a `ValueError` with the library's message, no steady state a
//! `tyre.SolveError` ([`errors`]).

use pyo3::prelude::*;

mod convert;
mod errors;
mod options;
mod progress;
mod shape;
mod simulate;
mod steady;
mod sweep;
mod tyre_class;

/// The names of the built-in scenarios of `Tyre.simulate`.
#[pyfunction]
fn scenarios() -> Vec<&'static str> {
    tyre::dynamics::Scenario::builtin_names()
}

/// The extension module `tyre._tyre`.
#[pymodule]
fn _tyre(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("SolveError", m.py().get_type::<errors::SolveError>())?;
    m.add_class::<tyre_class::PyTyre>()?;
    m.add_class::<steady::PySteadyState>()?;
    m.add_class::<shape::PyShape>()?;
    m.add_class::<simulate::PySimulation>()?;
    m.add_function(wrap_pyfunction!(tyre_class::presets, m)?)?;
    m.add_function(wrap_pyfunction!(scenarios, m)?)?;
    Ok(())
}
