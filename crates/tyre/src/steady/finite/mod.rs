//! The finite-deformation steady theory (D6, `docs/derivation-finite.md`): straight rolling at
//! a slip angle and rolling on a circle with an exactly inextensible tread, exact kinematics, an
//! exact sticking contact and the sidewall through the tyre's law.
//!
//! In the frame that translates (and on the circle yaws) with the hub without spinning, the
//! shape is stationary (D6.1). The contact is the exact field (D3.3) / (4.5)–(4.6); the free
//! arc `[α2, 2π + α1]` is a two-point boundary-value problem for `(ŷ, m̂)` (D6.4), six ODEs
//! (eight on the circle, with two accumulators), solved by Gauss–Legendre collocation on a
//! graded mesh with a block-banded Newton iteration (D6.7), started from the linear theory's
//! exact state and continued in load when needed (D6.10).
//!
//! One file per stage: `dual` (dual numbers for the Jacobians), `model` (the physics: law,
//! right-hand side, contact fields), `free_arc` (the collocation), `edges` (the edge and
//! balance rows), `resultants` (the ring route), `band` (the linear algebra), `newton`,
//! `continuation` (start and continuation), `assemble` (outputs and warnings).

use super::{
    Characteristics, Direction, LateralClosure, OperatingPoint, RollingTyre, SteadyError,
    SteadyState,
};

mod assemble;
mod band;
mod continuation;
mod dual;
mod edges;
mod free_arc;
mod model;
mod newton;
mod resultants;

#[cfg(test)]
mod tests;

use edges::{Closure, Problem};
use free_arc::Arc;
use model::{Model, Path};

/// Checks `point` for a finite solve of `tyre` before any work (the same input ranges as the
/// linear theory: finite `P > 0`, `F1`, `F2`; `|ε| < π/2`; `c ≥ 0`; on a circle `|R| > 2r` and
/// `ε = 0`).
pub(super) fn validate_point(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<(), SteadyError> {
    super::linear::validate_point(tyre, point)
}

/// The radial travel of the tread to the bead circle, `b(1 − cos ψ0)`, m (D6.11).
fn radial_travel(tyre: &RollingTyre) -> f64 {
    let g = &tyre.geometry;
    g.tube_radius() * (1.0 - g.bead_half_angle().cos())
}

/// The finite problem of `point` for `tyre`.
fn problem(tyre: &RollingTyre, point: &OperatingPoint) -> Result<Problem, SteadyError> {
    let r = tyre.tread_radius;
    let sign = match point.direction {
        Direction::Forward => 1.0,
        Direction::Backward => -1.0,
    };
    let (path, d) = match point.path_radius {
        Some(radius) => (
            Path::Circle {
                radius_r: radius / r,
                omega: sign * point.speed / radius,
            },
            8,
        ),
        None => (
            Path::Straight {
                cos_eps: point.slip_angle.cos(),
                sin_eps: point.slip_angle.sin(),
            },
            6,
        ),
    };
    let model = Model::new(tyre, path, sign * point.speed / r)?;
    let closure = match point.closure {
        LateralClosure::LeadingEdge => Closure::LeadingEdge,
        LateralClosure::Paper { lateral_force } => Closure::LateralForce(lateral_force / model.t0),
    };
    Ok(Problem {
        model,
        d,
        closure,
        direction: point.direction,
        load: point.load / model.t0,
        f1: point.longitudinal_force / model.t0,
    })
}

/// Solves `prob` for `point`: the converged free arc.
fn solve_problem(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    prob: &Problem,
) -> Result<Arc, SteadyError> {
    continuation::solve_with_continuation(tyre, point, prob)
        .map(|(arc, _)| arc)
        .map_err(|stop| {
            // The continuation stops where the free tread loses its tension: the string has
            // no shape beyond it (D6.11).
            if stop.tension < assemble::TENSION_LIMIT {
                SteadyError::BeyondHypotheses {
                    quantity: "the free tread's lowest effective tension (T − ρr²Ω²)/T0",
                    value: stop.tension,
                    limit: 0.0,
                    unit: "T0",
                    meaning: "the inextensible tread loses its tension and buckles; the \
                              continuation in load stopped here",
                    load: stop.lambda * point.load,
                }
            } else {
                SteadyError::FiniteNoConvergence {
                    reason: stop.failure.reason,
                    residual: stop.failure.residual,
                    load_reached: stop.lambda * point.load,
                    load: point.load,
                    longitudinal_force: point.longitudinal_force,
                }
            }
        })
}

/// The finite-deformation steady state at `point`.
pub(super) fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<SteadyState, SteadyError> {
    validate_point(tyre, point)?;
    let prob = problem(tyre, point)?;
    let arc = solve_problem(tyre, point, &prob)?;
    assemble::assemble(&prob, &arc, point, radial_travel(tyre))
}

/// Slip-angle step of the symmetric differences of the characteristics, rad.
const SLIP_STEP: f64 = 1e-3;
/// Lateral shift (of r) of the standing tyre's lateral stiffness.
const SHIFT_STEP: f64 = 1e-4;
/// Relative load step of the vertical stiffness.
const LOAD_STEP: f64 = 1e-3;

/// The characteristics of the finite theory at `load` (D6.12): straight rolling, `F1 = 0`,
/// forward. `C_Fα`, `C_Mα` by symmetric differences at `ε = ±`[`SLIP_STEP`] (F2 and M3 are odd
/// in ε, so the error is `O(Δε²)`); the relaxation length `C_Fα/C_Fy` with `C_Fy` the lateral
/// stiffness of the standing tyre (the contact offset `d3` prescribed, `±`[`SHIFT_STEP`], the
/// edges free by (2.5)); the vertical stiffness by a central difference of `P` in `r d2`.
pub(super) fn characteristics(
    tyre: &RollingTyre,
    load: f64,
) -> Result<Characteristics, SteadyError> {
    let base_point = OperatingPoint::straight(load, 0.0);
    validate_point(tyre, &base_point)?;
    let base_prob = problem(tyre, &base_point)?;
    let base = solve_problem(tyre, &base_point, &base_prob)?;
    let r = tyre.tread_radius;
    let t0 = base_prob.model.t0;
    // Each perturbation starts from the base state.
    let from_base = |prob: &Problem, point: &OperatingPoint| -> Result<Arc, SteadyError> {
        let mut arc = base.clone();
        match newton::solve(prob, &mut arc) {
            Ok(_) => Ok(arc),
            Err(_) => solve_problem(tyre, point, prob),
        }
    };
    let lateral = |eps: f64| -> Result<(f64, f64), SteadyError> {
        let point = OperatingPoint::straight(load, eps);
        let prob = problem(tyre, &point)?;
        let arc = from_base(&prob, &point)?;
        let l = assemble::loads(&prob, &arc);
        Ok((l.f2, l.m3))
    };
    let (fp, mp) = lateral(SLIP_STEP)?;
    let (fm, mm) = lateral(-SLIP_STEP)?;
    let cornering = (fp - fm) / (2.0 * SLIP_STEP);
    let aligning = -(mp - mm) / (2.0 * SLIP_STEP);
    let shifted = |d3: f64| -> Result<f64, SteadyError> {
        let prob = Problem {
            closure: Closure::Offset(d3),
            ..base_prob
        };
        let arc = from_base(&prob, &base_point)?;
        Ok(assemble::loads(&prob, &arc).f2)
    };
    // The wheel shifted by y relative to its contact: d3 = −y/r.
    let y = SHIFT_STEP * r;
    let lateral_stiffness = (shifted(-SHIFT_STEP)? - shifted(SHIFT_STEP)?) / (2.0 * y);
    let d2_at = |p: f64| -> Result<f64, SteadyError> {
        let prob = Problem {
            load: p / t0,
            ..base_prob
        };
        let point = OperatingPoint::straight(p, 0.0);
        Ok(from_base(&prob, &point)?.params()[3])
    };
    let hp = LOAD_STEP * load;
    let vertical = 2.0 * hp / (r * (d2_at(load + hp)? - d2_at(load - hp)?));
    let p = base.params();
    Ok(Characteristics {
        load,
        cornering_stiffness: cornering,
        aligning_stiffness: aligning,
        pneumatic_trail: aligning / cornering,
        relaxation_length: cornering / lateral_stiffness,
        contact_length: r * (p[1] - p[0]),
        vertical_stiffness: vertical,
        deflection: r * p[3],
    })
}
