//! Keyword arguments turned into library inputs: the operating point's choices (direction,
//! closure), the theory and method, the sidewall law, the reading of (1.12).

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use tyre::steady::{Direction, LateralClosure, SteadyMethod, Theory};
use tyre::{Reading, SidewallLaw};

use crate::errors::bad_choice;

/// The reading of (1.12) named `name` (`"consistent"` or `"printed"`).
pub fn reading(name: &str) -> PyResult<Reading> {
    match name {
        "consistent" => Ok(Reading::Consistent),
        "printed" => Ok(Reading::Printed),
        _ => Err(bad_choice("reading", name, &["consistent", "printed"])),
    }
}

/// The rolling direction named `name`.
pub fn direction(name: &str) -> PyResult<Direction> {
    match name {
        "forward" => Ok(Direction::Forward),
        "backward" => Ok(Direction::Backward),
        _ => Err(bad_choice("direction", name, &["forward", "backward"])),
    }
}

/// The lateral closure named `name`, with the lateral force `lateral_force` (N) that the
/// paper's closure needs and the leading-edge closure refuses (D3.11).
pub fn closure(name: &str, lateral_force: Option<f64>) -> PyResult<LateralClosure> {
    match (name, lateral_force) {
        ("leading-edge", None) => Ok(LateralClosure::LeadingEdge),
        ("paper", Some(f2)) => Ok(LateralClosure::Paper { lateral_force: f2 }),
        ("leading-edge", Some(_)) => Err(PyValueError::new_err(
            "lateral_force is only an input with closure=\"paper\"; under the default \
             closure=\"leading-edge\" the lateral force F2 is an output",
        )),
        ("paper", None) => Err(PyValueError::new_err(
            "closure=\"paper\" needs the lateral force F2: give lateral_force=F2 (N)",
        )),
        _ => Err(bad_choice("closure", name, &["leading-edge", "paper"])),
    }
}

/// The steady method of `theory` (`"linear"`, `"finite"`) and `method` (`"exact"`,
/// `"closed-form"`: the linear theory's, default `"exact"`), as on the command line: neither
/// gives the library's [`tyre::steady::DEFAULT_METHOD`], `method` alone the linear theory.
pub fn steady_method(theory: Option<&str>, method: Option<&str>) -> PyResult<SteadyMethod> {
    let theory = match theory {
        None if method.is_none() => return Ok(tyre::steady::DEFAULT_METHOD),
        None => Theory::Linear,
        Some("linear") => Theory::Linear,
        Some("finite") => Theory::Finite,
        Some(other) => return Err(bad_choice("theory", other, &["linear", "finite"])),
    };
    match (theory, method) {
        (Theory::Linear, None | Some("exact")) => Ok(SteadyMethod::Exact),
        (Theory::Linear, Some("closed-form")) => Ok(SteadyMethod::ClosedForm),
        (Theory::Linear, Some(other)) => {
            Err(bad_choice("method", other, &["exact", "closed-form"]))
        }
        (Theory::Finite, None) => Ok(SteadyMethod::Finite),
        (Theory::Finite, Some(m)) => Err(PyValueError::new_err(format!(
            "method = {m:?} is not valid with theory=\"finite\": the method (\"exact\", \
             \"closed-form\") chooses between the linear theory's solutions; give \
             theory=\"linear\" or leave method out"
        ))),
    }
}

/// The sidewall law named `name`, or `None` for the tyre's own.
pub fn sidewall(name: Option<&str>) -> PyResult<Option<SidewallLaw>> {
    name.map(|n| {
        SidewallLaw::from_name(n).ok_or_else(|| {
            let valid: Vec<&str> = SidewallLaw::ALL.iter().map(|l| l.name()).collect();
            bad_choice("sidewall", n, &valid)
        })
    })
    .transpose()
}
