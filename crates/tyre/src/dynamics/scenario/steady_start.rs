//! The steady state a run starts from at `t = 0` (D5.24): the steady solution at the inputs
//! at `t = 0`, under height control at the load whose steady deflection is the commanded height.
//!
//! The solution is the finite theory's ([`START_METHOD`]) with the tyre's own sidewall law
//! (`RollingTyre::sidewall`): the steady state of the rig's own model, so that a run with
//! constant inputs starts at rest in its own steady state up to the discretisation mismatch
//! (D5.28). A linear theory's state can still be laid by
//! [`RigSim::start`](crate::dynamics::RigSim::start) directly; `tests/finite_vs_rig.rs` does, to
//! compare the transients of the two starts.

use super::driver::SimulateError;
use super::inputs::{FreeInputs, RunRig};
use super::Scenario;
use crate::dynamics::hub::{RigSchedule, Vertical};
use crate::steady::{
    self, LateralClosure, OperatingPoint, RollingTyre, SteadyError, SteadyMethod, SteadyState,
};
use crate::text::fmt_num;

/// The theory of the steady state at `t = 0` (D5.24): the finite theory, whose steady state is
/// that of the rig's own model (D6).
pub(super) const START_METHOD: SteadyMethod = SteadyMethod::Finite;

/// Relative tolerance on `d2` of the load-at-deflection search: far below the discretisation
/// mismatch of any run, and above the finite solver's round-off in `d2`.
const DEFLECTION_TOLERANCE: f64 = 1e-11;

/// The load whose straight (or circular) steady state by `method` has `d2 = target`, by
/// bracketing and the Illinois variant of regula falsi on `d2(P)`, which increases with P. The
/// upper bracket grows by doubling; a load the theory refuses (beyond the finite theory's
/// hypotheses, or no convergence) is approached by halving the growth instead, so the search
/// fails only when the target itself is out of reach.
fn load_at_deflection(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    target: f64,
    method: SteadyMethod,
) -> Result<SteadyState, SteadyError> {
    let at = |p: f64| {
        let mut q = *point;
        q.load = p;
        steady::solve(tyre, &q, method)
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
    let mut growth = 2.0_f64;
    for _ in 0..60 {
        if s_hi.d2 >= target {
            break;
        }
        match at(hi * growth) {
            Ok(s) => {
                hi *= growth;
                s_hi = s;
            }
            Err(e) if growth < 1.0 + 1e-6 => return Err(e),
            Err(_) => growth = growth.sqrt(),
        }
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
        if f.abs() <= DEFLECTION_TOLERANCE * target || (hi - lo) <= 1e-12 * hi {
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
    steady::solve(tyre, &point, START_METHOD).map_err(steady_error(label))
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
            steady::solve(tyre, &point, START_METHOD).map_err(steady_error(label))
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
            load_at_deflection(tyre, &point, 1.0 - z / r, START_METHOD).map_err(steady_error(label))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn height_control_starts_at_the_load_of_that_deflection() {
        // Both theories: the load found for the deflection of the 300 N state is 300 N.
        let t = crate::Tyre::preset("passenger").unwrap();
        let rolling = RollingTyre::new(&t, crate::Reading::Consistent);
        for method in [START_METHOD, SteadyMethod::Exact] {
            let at_300 =
                steady::solve(&rolling, &OperatingPoint::straight(300.0, 0.0), method).unwrap();
            let st = load_at_deflection(
                &rolling,
                &OperatingPoint::straight(1.0, 0.0),
                at_300.d2,
                method,
            )
            .unwrap();
            assert_eq!(st.method, method);
            assert!(
                (st.loads.p / 300.0 - 1.0).abs() < 1e-9,
                "{method:?}: {}",
                st.loads.p
            );
        }
    }

    #[test]
    fn height_control_reaches_a_nominal_deflection() {
        // The deflection of the finite state at 4000 N (beyond the first doublings of the
        // bracket from 100 N): the search finds 4000 N.
        let t = crate::Tyre::preset("passenger").unwrap();
        let rolling = RollingTyre::new(&t, crate::Reading::Consistent);
        let point = OperatingPoint::straight(4000.0, 1f64.to_radians());
        let target = steady::solve(&rolling, &point, START_METHOD).unwrap().d2;
        let st = load_at_deflection(&rolling, &point, target, START_METHOD).unwrap();
        assert!((st.loads.p / 4000.0 - 1.0).abs() < 1e-9, "{}", st.loads.p);
    }
}
