//! The input checks of the closed forms; every bad field is named as on the command line.

use std::f64::consts::PI;

use crate::steady::{LateralClosure, OperatingPoint, RollingTyre, SteadyError};
use crate::text::fmt_num;

/// Input validation shared by the straight and circle paths: every field is named as on the
/// command line.
pub(in crate::steady) fn validate(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<(), SteadyError> {
    let n = &tyre.coefficients;
    let r = tyre.tread_radius;
    if !(r.is_finite() && r > 0.0) {
        return Err(SteadyError::UnsuitableTyre {
            reason: format!("tread radius r = {} m must be positive", fmt_num(r)),
        });
    }
    if !n.to_array().iter().all(|c| c.is_finite())
        || n.n0.partial_cmp(&0.0) != Some(std::cmp::Ordering::Less)
        || n.n3.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
    {
        return Err(SteadyError::UnsuitableTyre {
            reason: format!(
                "need n0 < 0 (tread in tension) and n3 > 0 (lateral sidewall stiffness), \
                 got n0 = {}, n3 = {} N·m",
                fmt_num(n.n0),
                fmt_num(n.n3)
            ),
        });
    }
    let stab = tyre.derived().stability;
    if !stab.is_stable() {
        return Err(SteadyError::UnsuitableTyre {
            reason: format!(
                "the second-order potential is not positive definite (D1.11a): in-plane minimum \
                 {} N·m at m = {}, lateral minimum {} N·m at m = {}",
                fmt_num(stab.in_plane_min),
                stab.in_plane_min_mode,
                fmt_num(stab.lateral_min),
                stab.lateral_min_mode
            ),
        });
    }
    if !(point.load.is_finite() && point.load > 0.0) {
        return Err(SteadyError::InvalidInput {
            field: "load",
            value: point.load,
            unit: "N",
            range: "must be finite and > 0",
        });
    }
    if !point.longitudinal_force.is_finite() {
        return Err(SteadyError::InvalidInput {
            field: "longitudinal-force",
            value: point.longitudinal_force,
            unit: "N",
            range: "must be finite",
        });
    }
    if !(point.slip_angle.is_finite() && point.slip_angle.abs() < 0.5 * PI) {
        return Err(SteadyError::InvalidInput {
            field: "slip-angle",
            value: point.slip_angle,
            unit: "rad",
            range: "must be finite with |ε| < π/2",
        });
    }
    if !(point.speed.is_finite() && point.speed >= 0.0) {
        return Err(SteadyError::InvalidInput {
            field: "speed",
            value: point.speed,
            unit: "m/s",
            range: "must be finite and ≥ 0",
        });
    }
    if let Some(radius) = point.path_radius {
        if !(radius.is_finite() && radius.abs() > r) {
            return Err(SteadyError::InvalidInput {
                field: "path-radius",
                value: radius,
                unit: "m",
                range: "must be finite with |R| > r (the tread radius)",
            });
        }
        if point.slip_angle != 0.0 {
            return Err(SteadyError::InvalidInput {
                field: "slip-angle",
                value: point.slip_angle,
                unit: "rad",
                range: "must be 0 on a circular path (section 4 has no slip angle)",
            });
        }
    }
    if let LateralClosure::Paper { lateral_force } = point.closure {
        if !lateral_force.is_finite() {
            return Err(SteadyError::InvalidInput {
                field: "lateral-force",
                value: lateral_force,
                unit: "N",
                range: "must be finite",
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::solve;
    use super::super::testing::passenger;
    use crate::steady::{OperatingPoint, SteadyError};

    #[test]
    fn invalid_inputs_are_named() {
        let t = passenger();
        let e = solve(&t, &OperatingPoint::straight(-1.0, 0.0)).unwrap_err();
        assert!(
            matches!(e, SteadyError::InvalidInput { field: "load", .. }),
            "{e}"
        );
        let mut pt = OperatingPoint::straight(100.0, 0.0);
        pt.speed = f64::NAN;
        let e = solve(&t, &pt).unwrap_err();
        assert!(
            matches!(e, SteadyError::InvalidInput { field: "speed", .. }),
            "{e}"
        );
    }
}
