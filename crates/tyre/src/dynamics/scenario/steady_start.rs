//! The steady state a run starts from at `t = 0` (D5.24): the steady solution at the inputs
//! at `t = 0`, under height control at the load whose steady deflection is the commanded height.

use super::driver::SimulateError;
use super::inputs::{FreeInputs, RunRig};
use super::Scenario;
use crate::dynamics::hub::{RigSchedule, Vertical};
use crate::steady::{
    self, LateralClosure, OperatingPoint, RollingTyre, SteadyError, SteadyMethod, SteadyState,
};
use crate::text::fmt_num;

/// The load whose straight (or circular) steady state has `d2 = target`, by bracketing and the
/// Illinois variant of regula falsi on `d2(P)`, which increases with P.
fn load_at_deflection(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    target: f64,
) -> Result<SteadyState, SteadyError> {
    let at = |p: f64| {
        let mut q = *point;
        q.load = p;
        steady::solve(tyre, &q, SteadyMethod::Exact)
    };
    let (mut lo, mut hi) = (100.0, 100.0);
    let mut s_lo = at(lo)?;
    let mut s_hi = s_lo.clone();
    for _ in 0..40 {
        if s_lo.d2 <= target {
            break;
        }
        lo *= 0.25;
        s_lo = at(lo)?;
    }
    for _ in 0..40 {
        if s_hi.d2 >= target {
            break;
        }
        hi *= 2.0;
        s_hi = at(hi)?;
    }
    if !(s_lo.d2 <= target && target <= s_hi.d2) {
        return Err(SteadyError::NoConvergence {
            reason: format!(
                "no load between {} N and {} N gives the deflection d2 = {}",
                fmt_num(lo),
                fmt_num(hi),
                fmt_num(target)
            ),
            load: hi,
            longitudinal_force: point.longitudinal_force,
        });
    }
    let (mut f_lo, mut f_hi) = (s_lo.d2 - target, s_hi.d2 - target);
    let mut side = 0;
    for _ in 0..100 {
        let p = if f_hi == f_lo {
            0.5 * (lo + hi)
        } else {
            hi - f_hi * (hi - lo) / (f_hi - f_lo)
        };
        let s = at(p)?;
        let f = s.d2 - target;
        if f.abs() <= 1e-13 || (hi - lo) <= 1e-12 * hi {
            return Ok(s);
        }
        if f > 0.0 {
            hi = p;
            f_hi = f;
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        } else {
            lo = p;
            f_lo = f;
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        }
    }
    Err(SteadyError::NoConvergence {
        reason: format!(
            "the load for the deflection d2 = {} did not converge",
            fmt_num(target)
        ),
        load: 0.5 * (lo + hi),
        longitudinal_force: point.longitudinal_force,
    })
}

/// The forward operating point of the steady state at `t = 0` (D5.24), closed at the leading
/// edge; load, speed, slip angle and path to be set.
fn start_point() -> OperatingPoint {
    let mut point = OperatingPoint::straight(1.0, 0.0);
    point.closure = LateralClosure::LeadingEdge;
    point
}

/// The error of the steady state at `t = 0` of run `label`.
fn steady_error(label: &str) -> impl Fn(SteadyError) -> SimulateError + '_ {
    move |source| SimulateError::Steady {
        run: label.to_string(),
        source,
    }
}

/// The steady state at `t = 0` of a free-mode run: the initial motion under the applied loads.
pub(super) fn free_steady(
    tyre: &RollingTyre,
    free: &FreeInputs,
    label: &str,
) -> Result<SteadyState, SimulateError> {
    let mut point = start_point();
    point.speed = free.initial_speed;
    point.slip_angle = free.initial_slip_angle;
    point.load = free.load.value(0.0);
    point.longitudinal_force = free.longitudinal_force.value(0.0);
    steady::solve(tyre, &point, SteadyMethod::Exact).map_err(steady_error(label))
}

/// The steady state at `t = 0` of the rig run `run` of `scenario`: at its command at `t = 0`
/// (under height control, at the load whose steady deflection is the commanded height).
pub(super) fn rig_steady(
    tyre: &RollingTyre,
    scenario: &Scenario,
    run: &RunRig,
    label: &str,
) -> Result<SteadyState, SimulateError> {
    let c = run.command(0.0);
    let mut point = start_point();
    point.speed = c.speed;
    point.slip_angle = c.slip_angle;
    point.path_radius = (c.path_curvature != 0.0).then(|| 1.0 / c.path_curvature);
    match c.vertical {
        Vertical::Load(p) => {
            point.load = p;
            steady::solve(tyre, &point, SteadyMethod::Exact).map_err(steady_error(label))
        }
        Vertical::Height(z) => {
            let r = tyre.tread_radius;
            if !(z > 0.0 && z < r) {
                return Err(SimulateError::ScenarioValue {
                    location: scenario.location("rig.height"),
                    key: "rig.height",
                    value: z,
                    unit: "m",
                    range: format!(
                        "0 < height < r = {} m at t = 0 (the tyre must touch the plane)",
                        fmt_num(r)
                    ),
                });
            }
            load_at_deflection(tyre, &point, 1.0 - z / r).map_err(steady_error(label))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn height_control_starts_at_the_load_of_that_deflection() {
        let t = crate::Tyre::preset("passenger").unwrap();
        let rolling = RollingTyre::new(&t, crate::Reading::Consistent);
        let at_300 = steady::solve(
            &rolling,
            &OperatingPoint::straight(300.0, 0.0),
            SteadyMethod::Exact,
        )
        .unwrap();
        let st =
            load_at_deflection(&rolling, &OperatingPoint::straight(1.0, 0.0), at_300.d2).unwrap();
        assert!((st.loads.p / 300.0 - 1.0).abs() < 1e-9, "{}", st.loads.p);
    }
}
