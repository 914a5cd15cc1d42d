//! The checks of an operating point for the exact solvers; every bad field is named as on the
//! command line.

use std::f64::consts::PI;

use crate::steady::{LateralClosure, OperatingPoint, RollingTyre, SteadyError};

/// The error for input `field` = `value` (in `unit`) outside its valid `range`.
pub(super) fn invalid(
    field: &'static str,
    value: f64,
    unit: &'static str,
    range: &'static str,
) -> SteadyError {
    SteadyError::InvalidInput {
        field,
        value,
        unit,
        range,
    }
}

/// Checks the operating point of a solve by problem E: straight, or on a circle when it has a
/// path radius.
pub(in crate::steady) fn validate_point(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<(), SteadyError> {
    match point.path_radius {
        Some(_) => validate_circle(tyre, point),
        None => validate(point),
    }
}

/// Checks the operating point of a solve on a circle: the straight checks, a path radius
/// `|R| > 2r` and no slip angle.
pub(super) fn validate_circle(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<(), SteadyError> {
    validate(point)?;
    let r = tyre.tread_radius;
    let radius = point.path_radius.unwrap_or(f64::NAN);
    if !(radius.is_finite() && radius.abs() > 2.0 * r) {
        return Err(invalid(
            "path-radius",
            radius,
            "m",
            "finite, |R| > 2r (sign: centre of the turn on the +x2 side for R > 0)",
        ));
    }
    if point.slip_angle != 0.0 {
        return Err(invalid(
            "slip-angle",
            point.slip_angle,
            "rad",
            "0 on a circular path (section 4 has no slip angle)",
        ));
    }
    Ok(())
}

/// Checks the operating point of a straight-rolling solve.
pub(super) fn validate(point: &OperatingPoint) -> Result<(), SteadyError> {
    if !(point.load.is_finite() && point.load > 0.0) {
        return Err(invalid("load", point.load, "N", "finite and > 0"));
    }
    if !(point.slip_angle.is_finite() && point.slip_angle.abs() < 0.5 * PI) {
        return Err(invalid(
            "slip-angle",
            point.slip_angle,
            "rad",
            "finite, |ε| < π/2",
        ));
    }
    if !(point.speed.is_finite() && point.speed >= 0.0) {
        return Err(invalid("speed", point.speed, "m/s", "finite and ≥ 0"));
    }
    if !point.longitudinal_force.is_finite() {
        return Err(invalid(
            "longitudinal-force",
            point.longitudinal_force,
            "N",
            "finite",
        ));
    }
    if let LateralClosure::Paper { lateral_force } = point.closure {
        if !lateral_force.is_finite() {
            return Err(invalid("lateral-force", lateral_force, "N", "finite"));
        }
    }
    Ok(())
}
