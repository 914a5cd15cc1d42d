//! The start and the continuation on two grids (D6.10): on a coarse discretisation the free arc
//! is started from the linear theory's exact state (problem E) at the same point; if Newton's
//! method does not converge from there, the applied forces are scaled by λ and raised from a
//! light load in steps that adapt to the convergence, each started from the previous finite
//! state. The fine discretisation (D6.7) starts from the coarse state.

#![allow(clippy::needless_range_loop)] // index loops over state components and stages are the clearest form here

use super::assemble::TENSION_LIMIT;
use super::dual::{Dual, V3};
use super::edges::{Closure, Problem};
use super::free_arc::{arc_length, graded_mesh, rhs_value, Arc, Collocation, Layout, Params};
use super::model::{frame, Model};
use super::newton::{self, Failure};
use crate::steady::{
    solve as solve_any, LateralClosure, OperatingPoint, RollingTyre, SteadyMethod, SteadyState,
};

/// The discretisation of the free arc: stages per element and the graded mesh (D6.7).
#[derive(Debug, Clone, Copy)]
pub(super) struct Discretisation {
    /// Gauss–Legendre stages per element.
    pub(super) stages: usize,
    /// Width of the first element at either edge, rad of α.
    pub(super) first: f64,
    /// Growth factor of the element widths away from the edges.
    pub(super) growth: f64,
    /// Largest element, rad of α.
    pub(super) largest: f64,
}

/// The discretisation of every solve (D6.7: interval defects ≤ 1.2e-11 at 300 N and 4000 N on
/// the passenger tyre, from the scan in the tests).
pub(super) const DISCRETISATION: Discretisation = Discretisation {
    stages: 7,
    first: 0.06,
    growth: 1.3,
    largest: 0.6,
};

/// The coarse discretisation of the first solve from the linear state (D6.10): its converged
/// state starts the fine solve close enough for one factorisation.
pub(super) const COARSE: Discretisation = Discretisation {
    stages: 4,
    first: 0.1,
    growth: 1.5,
    largest: 1.0,
};

/// Residual to which the coarse solve is converged: below the coarse discretisation's own
/// error, so that finer would not bring the fine start closer.
const COARSE_TOLERANCE: f64 = 1e-8;

/// Load at which the continuation starts (or the target, if lighter), N.
const START_LOAD: f64 = 50.0;
/// Smallest ratio of consecutive continuation loads before giving up.
const MIN_RATIO: f64 = 1.01;
/// Newton iterations of one continuation step before the step is shortened: a step from a
/// close predictor converges in a few, and a failing one is not worth the full limit.
const STEP_ITERATIONS: usize = 10;
/// Load fraction below which a coarse continuation stopped by the loss of tension is final: the
/// coarse and the fine grids lose the tension within a few per cent of the same load (7.06 and
/// 7.37 kN on the coarse grid against about 7.2 kN on the fine one, passenger), so a stop
/// further below the target than this margin is not the coarse grid's error.
const TENSION_STOP_FRACTION: f64 = 0.95;
/// Smallest ratio of the fine continuation from the last coarse state: the coarse one has
/// searched the way up to there.
const FINE_MIN_RATIO: f64 = 1.05;
/// Most continuation steps.
const MAX_STEPS: usize = 200;

/// Where a failed solve stopped.
pub(super) struct Stopped {
    pub(super) failure: Failure,
    /// The highest load fraction λ at which a state was found (0 when none).
    pub(super) lambda: f64,
    /// The lowest effective tension `(T − ρr²Ω²)/T0` of that state (NaN when none).
    pub(super) tension: f64,
}

/// A failed continuation: where it stopped, and its last state with the load fraction λ (none
/// when no state was found).
type StoppedAt = (Stopped, Option<(f64, Arc)>);

/// The linear state's parameters `[α1, α2, q1, d2, q3]`.
fn linear_params(lin: &SteadyState) -> Params {
    match (lin.delta, lin.delta1) {
        (Some(delta), Some(delta1)) => [lin.alpha1, lin.alpha2, delta, lin.d2, delta1],
        _ => [lin.alpha1, lin.alpha2, lin.d1, lin.d2, lin.d3],
    }
}

/// The linear state's shape as samples of `ŷ` and the tension, for the start.
struct LinearShape {
    alpha: Vec<f64>,
    y: [Vec<f64>; 3],
    tension: Vec<f64>,
}

impl LinearShape {
    fn new(model: &Model, lin: &SteadyState) -> Self {
        let sh = &lin.shape;
        let mut y = [Vec::new(), Vec::new(), Vec::new()];
        for (k, &a) in sh.alpha.iter().enumerate() {
            let (s, c) = a.sin_cos();
            let (u, v, w) = (sh.radial[k], sh.circumferential[k], sh.lateral[k]);
            // ŷ = (1 + U)η1 + W e2 − V η3 (D6.1).
            y[0].push(-(1.0 + u) * s - v * c);
            y[1].push(w);
            y[2].push(-(1.0 + u) * c + v * s);
        }
        let tension = sh.tension.iter().map(|t| t.unwrap_or(model.t0)).collect();
        Self {
            alpha: sh.alpha.clone(),
            y,
            tension,
        }
    }

    /// `ŷ` and the tension at `x` by linear interpolation, and the chord tangent there.
    fn at(&self, x: f64) -> ([f64; 3], [f64; 3], f64) {
        let k = self
            .alpha
            .partition_point(|&a| a <= x)
            .clamp(1, self.alpha.len() - 1);
        let (a0, a1) = (self.alpha[k - 1], self.alpha[k]);
        let w = if a1 > a0 { (x - a0) / (a1 - a0) } else { 0.0 };
        let lerp = |f: &[f64]| f[k - 1] + w * (f[k] - f[k - 1]);
        let y = [lerp(&self.y[0]), lerp(&self.y[1]), lerp(&self.y[2])];
        let mut t: [f64; 3] = std::array::from_fn(|i| self.y[i][k] - self.y[i][k - 1]);
        let norm = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        t.iter_mut().for_each(|c| *c /= norm);
        (y, t, lerp(&self.tension))
    }
}

/// The state `(ŷ, m̂)` of the linear shape at `alpha` (accumulators zero).
fn linear_state(model: &Model, shape: &LinearShape, kappa: f64, alpha: f64) -> [f64; 8] {
    let (y, t, tens) = shape.at(alpha);
    let s = tens / model.t0 - model.moving_tension(kappa);
    let (e1, e3) = frame(Dual::<0>::cst(alpha));
    let yd: V3<0> = y.map(Dual::cst);
    let [u, v, w] = Model::displacements(&yd, &e1, &e3);
    let du = t[0] * e1[0].v + t[2] * e1[2].v + v.v;
    let p = model.partials([u, v, w, Dual::cst(du)])[3].v / model.n0;
    let mut out = [0.0; 8];
    for i in 0..3 {
        out[i] = y[i];
        out[3 + i] = s * t[i] + p * e1[i].v;
    }
    out
}

/// A discretised free arc started from the linear state `lin`.
pub(super) fn start_from_linear(prob: &Problem, lin: &SteadyState, disc: &Discretisation) -> Arc {
    let params = linear_params(lin);
    let kappa = lin.spin_ratio.map_or(0.0, |s| 1.0 / s);
    let l = arc_length(&params);
    let mesh = graded_mesh(l, disc.first, disc.growth, disc.largest);
    let shape = LinearShape::new(&prob.model, lin);
    let state = |s: f64| linear_state(&prob.model, &shape, kappa, params[1] + l * s);
    // The accumulators Q = ∫ŷ1,2 dα by the trapezoidal rule over the nodes.
    let mut nodes: Vec<[f64; 8]> = mesh.iter().map(|&s| state(s)).collect();
    let mut q = [0.0; 2];
    for i in 1..nodes.len() {
        let ds = l * (mesh[i] - mesh[i - 1]);
        q[0] += 0.5 * ds * (nodes[i - 1][0] + nodes[i][0]);
        q[1] += 0.5 * ds * (nodes[i - 1][1] + nodes[i][1]);
        if prob.d == 8 {
            nodes[i][6] = q[0];
            nodes[i][7] = q[1];
        }
    }
    if prob.d == 8 {
        nodes[0][6] = 0.0;
        nodes[0][7] = 0.0;
    }
    build_arc(prob, &params, mesh, disc, &nodes, state)
}

/// The free arc on `disc` started from the converged arc `coarse` of another discretisation
/// (its collocation polynomials at the new nodes and stages; the same parameters, D6.7).
pub(super) fn start_from_arc(prob: &Problem, coarse: &Arc, disc: &Discretisation) -> Arc {
    let params = coarse.params();
    let mesh = graded_mesh(arc_length(&params), disc.first, disc.growth, disc.largest);
    let nodes: Vec<[f64; 8]> = mesh.iter().map(|&s| coarse.state(s)).collect();
    build_arc(prob, &params, mesh, disc, &nodes, |s| coarse.state(s))
}

/// The Newton vector on `mesh` with the node states `nodes`, the stage slopes `F(state(s))` at
/// the stages, and `params`.
fn build_arc(
    prob: &Problem,
    params: &Params,
    mesh: Vec<f64>,
    disc: &Discretisation,
    nodes: &[[f64; 8]],
    state: impl Fn(f64) -> [f64; 8],
) -> Arc {
    let scheme = Collocation::cached(disc.stages);
    let layout = Layout {
        d: prob.d,
        elements: mesh.len() - 1,
        m: disc.stages,
    };
    let mut x = vec![0.0; layout.len()];
    let d = prob.d;
    for (i, y) in nodes.iter().enumerate() {
        x[layout.node(i)..layout.node(i) + d].copy_from_slice(&y[..d]);
    }
    for i in 0..layout.elements {
        let h = mesh[i + 1] - mesh[i];
        for j in 0..disc.stages {
            let s = mesh[i] + scheme.c[j] * h;
            let (f, _) = rhs_value(&prob.model, d, s, &state(s), params);
            let o = layout.stage(i, j);
            x[o..o + d].copy_from_slice(&f[..d]);
        }
    }
    let o = layout.params();
    x[o..o + 5].copy_from_slice(params);
    Arc {
        mesh,
        scheme,
        layout,
        x,
    }
}

/// The problem with its applied forces scaled by `lambda`.
fn scaled(prob: &Problem, lambda: f64) -> Problem {
    let closure = match prob.closure {
        Closure::LateralForce(f2) => Closure::LateralForce(lambda * f2),
        other => other,
    };
    Problem {
        load: lambda * prob.load,
        f1: lambda * prob.f1,
        closure,
        ..*prob
    }
}

/// The linear state of `tyre` at `point` with its forces scaled by `lambda`.
fn linear_at(tyre: &RollingTyre, point: &OperatingPoint, lambda: f64) -> Option<SteadyState> {
    let mut p = *point;
    p.load *= lambda;
    p.longitudinal_force *= lambda;
    if let LateralClosure::Paper { lateral_force } = p.closure {
        p.closure = LateralClosure::Paper {
            lateral_force: lambda * lateral_force,
        };
    }
    solve_any(tyre, &p, SteadyMethod::Exact).ok()
}

/// Solves `prob` (the finite form of `point` for `tyre`) on two grids (D6.10): the nonlinear
/// iterations on the [`COARSE`] discretisation — Newton from the linear state, then, if that
/// fails, continuation in the applied forces — and the fine solve from the coarse state. Where
/// the coarse continuation stops short (near the tension limit the coarse grid no longer
/// resolves the edges), the fine grid continues from the last coarse state, unless the tension
/// was lost below [`TENSION_STOP_FRACTION`] of the target.
pub(super) fn solve_with_continuation(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    prob: &Problem,
) -> Result<(Arc, f64), Stopped> {
    let fine_from = match continue_on(tyre, point, prob, &COARSE, COARSE_TOLERANCE, None) {
        Ok(coarse) => {
            let mut arc = start_from_arc(prob, &coarse, &DISCRETISATION);
            if let Ok((res, _)) = newton::solve(prob, &mut arc) {
                return Ok((arc, res));
            }
            None
        }
        Err(stopped) => match *stopped {
            // The tension is lost well below the target: no grid finds a state there (D6.11).
            (stop, _) if stop.tension < TENSION_LIMIT && stop.lambda < TENSION_STOP_FRACTION => {
                return Err(stop);
            }
            (_, Some((lambda, coarse))) => {
                let mut arc = start_from_arc(&scaled(prob, lambda), &coarse, &DISCRETISATION);
                newton::solve(&scaled(prob, lambda), &mut arc)
                    .ok()
                    .map(|_| (lambda, arc))
            }
            (_, None) => None,
        },
    };
    continue_on(
        tyre,
        point,
        prob,
        &DISCRETISATION,
        newton::TOLERANCE,
        fine_from,
    )
    .map(|arc| {
        let res = newton::residual_norm(prob, &arc);
        (arc, res)
    })
    .map_err(|stopped| stopped.0)
}

/// Newton from the linear state on `disc`, then, if that fails, continuation in the applied
/// forces from a light load (or from `from`, a state at a load fraction λ on `disc`), each step
/// started from the previous state; every solve to the residual
/// `tolerance`. A failure comes with the last state reached and its λ.
fn continue_on(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    prob: &Problem,
    disc: &Discretisation,
    tolerance: f64,
    from: Option<(f64, Arc)>,
) -> Result<Arc, Box<StoppedAt>> {
    let mut last_failure = Failure {
        reason: "the linear theory gives no starting state".into(),
        residual: f64::NAN,
    };
    // From a coarse state: the target first, then shorter steps down to FINE_MIN_RATIO.
    let (mut ratio, min_ratio) = match &from {
        Some((lambda, _)) => (1.0 / lambda, FINE_MIN_RATIO),
        None => (2.0_f64, MIN_RATIO),
    };
    let (mut lambda, mut arc) = match from {
        Some(start) => start,
        None => {
            if let Some(lin) = linear_at(tyre, point, 1.0) {
                let mut arc = start_from_linear(prob, &lin, disc);
                match newton::solve_to(prob, &mut arc, tolerance) {
                    Ok(_) => return Ok(arc),
                    Err(f) => last_failure = f,
                }
            }
            // Continuation from a light load.
            let p_newton = prob.load * prob.model.t0;
            let mut lambda = (START_LOAD / p_newton).min(0.5);
            let arc = loop {
                if let Some(lin) = linear_at(tyre, point, lambda) {
                    let mut a = start_from_linear(&scaled(prob, lambda), &lin, disc);
                    match newton::solve_to(&scaled(prob, lambda), &mut a, tolerance) {
                        Ok(_) => break a,
                        Err(f) => last_failure = f,
                    }
                }
                lambda *= 0.25;
                if lambda < 1e-4 {
                    let stop = Stopped {
                        failure: last_failure,
                        lambda: 0.0,
                        tension: f64::NAN,
                    };
                    return Err(Box::new((stop, None)));
                }
            };
            (lambda, arc)
        }
    };
    for _ in 0..MAX_STEPS {
        let next = (lambda * ratio).min(1.0);
        let mut trial = arc.clone();
        match newton::solve_within(&scaled(prob, next), &mut trial, tolerance, STEP_ITERATIONS) {
            Ok((_, its)) => {
                if next >= 1.0 {
                    return Ok(trial);
                }
                arc = trial;
                lambda = next;
                if its <= 4 {
                    ratio = ratio * ratio;
                }
                ratio = ratio.min(4.0);
            }
            Err(f) => {
                last_failure = f;
                // Shorten the step actually tried (the ratio may have been cut at λ = 1).
                ratio = (next / lambda).sqrt();
                if ratio < min_ratio {
                    break;
                }
            }
        }
    }
    let stop = Stopped {
        failure: last_failure,
        lambda,
        tension: super::assemble::min_tension(&prob.model, &arc),
    };
    Err(Box::new((stop, Some((lambda, arc)))))
}
