//! The finite-deformation steady theory (D6, `docs/derivation-finite.md`): straight rolling at
//! a slip angle and rolling on a circle with an exactly inextensible tread, exact kinematics, an
//! exact sticking contact and the sidewall through the tyre's law.
//!
//! In the frame that translates (and on the circle yaws) with the hub without spinning, the
//! shape is stationary (D6.1). The contact is the exact field (D3.3) / (4.5)–(4.6); the free
//! arc `[α2, 2π + α1]` is a two-point boundary-value problem for `(ŷ, m̂)` (D6.4), six ODEs
//! (eight on the circle, with two accumulators), solved by Radau IIA collocation on a graded
//! mesh with a block-banded Newton iteration (D6.7), on two grids: a coarse one started from the
//! linear theory's exact state and continued in load when needed, then the fine one from the
//! coarse state (D6.10).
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

/// Step of the parameter in the derivatives of the characteristics: the residuals' partial
/// derivative and the outputs along the tangent by central differences (D6.12).
const DERIVATIVE_STEP: f64 = 1e-4;

/// `d out/dθ` along the solution curve through the converged `arc` of `prob_at(0)` (D6.12): by
/// the implicit-function theorem the tangent is `ẋ = −J⁻¹ ∂R/∂θ` with the Newton matrix `fac`
/// of the converged state, `∂R/∂θ` the central difference of the residuals in θ; then
/// `d out/dθ = [out(θ = h, x + hẋ) − out(θ = −h, x − hẋ)]/(2h)`, exact to `O(h²)`.
fn derivative(
    arc: &Arc,
    fac: &newton::Factored,
    prob_at: impl Fn(f64) -> Problem,
    out: impl Fn(&Problem, &Arc) -> f64,
) -> Option<f64> {
    let h = DERIVATIVE_STEP;
    let (plus, minus) = (prob_at(h), prob_at(-h));
    let (rp, rm) = (
        newton::residuals(&plus, arc),
        newton::residuals(&minus, arc),
    );
    let dr: Vec<f64> = rp
        .iter()
        .zip(&rm)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect();
    let tangent = newton::solve_residual(arc, fac, &dr)?;
    let moved = |sign: f64| {
        let mut a = arc.clone();
        a.x.iter_mut()
            .zip(&tangent)
            .for_each(|(x, t)| *x += sign * h * t);
        a
    };
    let d = (out(&plus, &moved(1.0)) - out(&minus, &moved(-1.0))) / (2.0 * h);
    d.is_finite().then_some(d)
}

/// The characteristics of the finite theory at `load` (D6.12): straight rolling, `F1 = 0`,
/// forward. Every derivative is taken at the ε = 0 state by the implicit-function theorem
/// ([`derivative`]: one solve with its Newton matrix each): `C_Fα = dF2/dε`, `C_Mα = −dM3/dε`;
/// the relaxation length `C_Fα/C_Fy` with `C_Fy` the lateral stiffness of the standing tyre
/// (the contact offset `d3` prescribed in place of the closure, the edges free by (2.5));
/// the vertical stiffness `(r dd2/dP)⁻¹`.
pub(super) fn characteristics(
    tyre: &RollingTyre,
    load: f64,
) -> Result<Characteristics, SteadyError> {
    let base_point = OperatingPoint::straight(load, 0.0);
    validate_point(tyre, &base_point)?;
    let base_prob = problem(tyre, &base_point)?;
    let base = solve_problem(tyre, &base_point, &base_prob)?;
    let r = tyre.tread_radius;
    let singular = || SteadyError::FiniteNoConvergence {
        reason: "the Newton matrix of the ε = 0 state is singular: no derivative there".into(),
        residual: newton::residual_norm(&base_prob, &base),
        load_reached: load,
        load,
        longitudinal_force: 0.0,
    };
    let mut fac = newton::factor(&base_prob, &base).ok_or_else(singular)?;
    let at_slip = |eps: f64| {
        let mut prob = base_prob;
        prob.model.path = Path::Straight {
            cos_eps: eps.cos(),
            sin_eps: eps.sin(),
        };
        prob
    };
    let f2 = |prob: &Problem, arc: &Arc| assemble::loads(prob, arc).f2;
    let m3 = |prob: &Problem, arc: &Arc| assemble::loads(prob, arc).m3;
    let cornering = derivative(&base, &fac, at_slip, f2).ok_or_else(singular)?;
    let aligning = -derivative(&base, &fac, at_slip, m3).ok_or_else(singular)?;
    let at_load = |dp: f64| Problem {
        load: base_prob.load * (1.0 + dp),
        ..base_prob
    };
    let d2 = |_: &Problem, arc: &Arc| arc.params()[3];
    // d d2/dP = (d d2/d(relative load))/P.
    let dd2_dp = derivative(&base, &fac, at_load, d2).ok_or_else(singular)? / load;
    let p = base.params();
    // The standing tyre with its offset prescribed: the closure row replaced (D6.12). The
    // wheel shifted by y relative to its contact is d3 = −y/r.
    let offset = |dq: f64| Problem {
        closure: Closure::Offset(p[4] + dq),
        ..base_prob
    };
    newton::replace_border(&offset(0.0), &base, &mut fac).ok_or_else(singular)?;
    let lateral_stiffness = -derivative(&base, &fac, offset, f2).ok_or_else(singular)? / r;
    Ok(Characteristics {
        load,
        cornering_stiffness: cornering,
        aligning_stiffness: aligning,
        pneumatic_trail: aligning / cornering,
        relaxation_length: cornering / lateral_stiffness,
        contact_length: r * (p[1] - p[0]),
        vertical_stiffness: 1.0 / (r * dd2_dp),
        deflection: r * p[3],
    })
}
