//! The finite-deformation steady theory (D6, `docs/derivation-finite.md`): straight rolling at
//! a slip angle and rolling on a circle with an exactly inextensible tread, exact kinematics, an
//! exact sticking contact and the sidewall through the tyre's law.

use super::{OperatingPoint, RollingTyre, SteadyError, SteadyState};

/// Checks `point` for a finite solve of `tyre` before any work.
pub(super) fn validate_point(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<(), SteadyError> {
    super::linear::validate_point(tyre, point)
}

/// The finite-deformation steady state at `point`.
pub(super) fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<SteadyState, SteadyError> {
    validate_point(tyre, point)?;
    Err(SteadyError::NoConvergence {
        reason: "the finite theory is not built yet (issue 12)".into(),
        load: point.load,
        longitudinal_force: point.longitudinal_force,
    })
}
