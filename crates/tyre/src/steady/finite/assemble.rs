//! The outputs of a finite state (D6.8, D6.9, D6.11): loads on the disc by the ring route, the
//! concentrated edge reactions, the contact reactions, the tread sampled around the
//! circumference in the layout of the linear solver's, and the validity warnings of the finite
//! theory's own hypotheses.

#![allow(clippy::needless_range_loop)] // index loops over state components and stages are the clearest form here

use std::f64::consts::TAU;

use super::dual::{add, cross, scale, sub, values, Dual, V3};
use super::edges::{circle, Ends, Problem};
use super::free_arc::{arc_length, Arc};
use super::model::{ContactParams, Model};
use super::resultants::{contact_integrals, ring_force};
use crate::steady::{
    DiscLoads, EdgeReaction, OperatingPoint, SteadyError, SteadyMethod, SteadyState, TreadShape,
    ValidityWarning,
};
use crate::text::{fmt_fixed, fmt_num};

/// Samples of the tread shape around the circumference (as the linear solver).
pub(super) const SHAPE_SAMPLES: usize = 361;
/// Samples of the distributed contact reactions.
pub(super) const CONTACT_SAMPLES: usize = 33;
/// Effective tension `(T − ρr²Ω²)/T0` below which the free tread is flagged as losing its
/// tension (D6.11).
pub(super) const TENSION_LIMIT: f64 = 0.1;
/// Fraction of the radial travel to the bead `b(1 − cos ψ0)` above which the sidewall
/// displacement is flagged (D6.11).
pub(super) const TRAVEL_WARNING: f64 = 0.5;

/// `κ` of the solution (zero when straight).
pub(super) fn kappa_of(model: &Model, p: &[f64; 5]) -> f64 {
    model.kappa(Dual::<0>::cst(p[4])).v
}

/// Loads on the disc by the ring route (D6.8).
pub(super) fn loads(prob: &Problem, arc: &Arc) -> DiscLoads {
    let model = &prob.model;
    let p = arc.params();
    let ne = arc.layout.elements;
    let e = Ends::<0>::new(prob.d, arc.node(0), arc.node(ne), &p);
    let ci = contact_integrals(model, &e);
    let f = ring_force(model, &e, &ci.force);
    // Moment: −{[ŷ × m̂]_0^1 − ∫_free ŷ × inertial + ∫_contact (ŷ × ĥ + p̂ t × η1)}.
    let mut total = sub(&cross(&e.ye, &e.me), &cross(&e.y0, &e.m0));
    total = add(&total, &ci.moment);
    if circle(model).is_some() {
        let l = arc_length(&p);
        let dl = Dual::cst(p[4]);
        let mut inert_moment = [Dual::<0>::cst(0.0); 3];
        for i in 0..ne {
            let h = arc.mesh[i + 1] - arc.mesh[i];
            for j in 0..arc.scheme.m {
                let y = arc.stage_state(i, j);
                let s = arc.mesh[i] + arc.scheme.c[j] * h;
                let yy: V3<0> = std::array::from_fn(|k| Dual::cst(y[k]));
                let mm: V3<0> = std::array::from_fn(|k| Dual::cst(y[3 + k]));
                let pt = model.free_point(Dual::cst(p[1] + l * s), &yy, &mm);
                let inert = model.inertial(&yy, &pt.t, dl);
                let w = Dual::cst(h * arc.scheme.b[j] * l);
                inert_moment = add(&inert_moment, &scale(w, &cross(&yy, &inert)));
            }
        }
        total = sub(&total, &inert_moment);
    }
    let (t0, r) = (model.t0, model.r);
    let fv = values(&f);
    let mv = values(&total).map(|x| -x * t0 * r);
    DiscLoads {
        f1: t0 * fv[0],
        f2: t0 * fv[1],
        p: -t0 * fv[2],
        m2: mv[1],
        m3: mv[2],
    }
}

/// The concentrated reactions at `[α1, α2]` (D6.9): `ν_k = σ_k T0 (m̂_f − m̂_c)` with
/// `m̂_c = −(ρr²Ω²/T0) t_c + p̂_c η1`, `σ1 = +1`, `σ2 = −1`, in the components of (2.10).
pub(super) fn edge_reactions(prob: &Problem, arc: &Arc) -> [EdgeReaction; 2] {
    let model = &prob.model;
    let p = arc.params();
    let ne = arc.layout.elements;
    let c = contact_params(&p);
    let moving = model.moving_tension(kappa_of(model, &p));
    [(0usize, ne, 1.0), (1, 0, -1.0)].map(|(k, node, sigma)| {
        let alpha = p[k];
        let cp = model.contact_point(Dual::<0>::cst(alpha), &c);
        let y = arc.node(node);
        let m: V3<0> = std::array::from_fn(|i| Dual::cst(y[3 + i]));
        let mc = add(&scale(Dual::cst(-moving), &cp.t), &scale(cp.p, &cp.eta1));
        let nu = values(&sub(&m, &mc)).map(|x| sigma * model.t0 * x);
        let dot = |a: &V3<0>| a[0].v * nu[0] + a[1].v * nu[1] + a[2].v * nu[2];
        EdgeReaction {
            alpha,
            nu1: dot(&cp.eta1),
            nu2: nu[1],
            nu3: dot(&cp.eta3),
        }
    })
}

/// The contact unknowns of `p` as constants.
pub(super) fn contact_params(p: &[f64; 5]) -> ContactParams<0> {
    ContactParams {
        q1: Dual::cst(p[2]),
        d2: Dual::cst(p[3]),
        q3: Dual::cst(p[4]),
    }
}

/// The free-arc state at α ∈ `[α2, 2π + α1]`: `(ŷ, tangent, S)`.
pub(super) fn free_state(model: &Model, arc: &Arc, alpha: f64) -> ([f64; 3], [f64; 3], f64) {
    let p = arc.params();
    let s = ((alpha - p[1]) / arc_length(&p)).clamp(0.0, 1.0);
    let y = arc.state(s);
    let yy: V3<0> = std::array::from_fn(|k| Dual::cst(y[k]));
    let mm: V3<0> = std::array::from_fn(|k| Dual::cst(y[3 + k]));
    let pt = model.free_point(Dual::cst(alpha), &yy, &mm);
    ([y[0], y[1], y[2]], values(&pt.t), pt.s.v)
}

/// `(U, V, W)` of `ŷ` at α (D5.1).
fn displacements(y: &[f64; 3], alpha: f64) -> [f64; 3] {
    let (s, c) = alpha.sin_cos();
    let u = -y[0] * s - y[2] * c - 1.0;
    let v = -(y[0] * c - y[2] * s);
    [u, v, y[1]]
}

/// Every field of [`SteadyState`] and the finite theory's warnings, or the error of a state
/// beyond its hypotheses.
pub(super) fn assemble(
    prob: &Problem,
    arc: &Arc,
    point: &OperatingPoint,
    travel: f64,
) -> Result<SteadyState, SteadyError> {
    let model = &prob.model;
    let (r, t0) = (model.r, model.t0);
    let p = arc.params();
    let [a1, a2, q1, d2, q3] = p;
    let kappa = kappa_of(model, &p);
    let moving = model.moving_tension(kappa);
    let c = contact_params(&p);
    let loads = loads(prob, arc);
    let edge_reactions = edge_reactions(prob, arc);
    let mut mu_n_min = f64::INFINITY;
    let contact_reactions: Vec<[f64; 4]> = (0..CONTACT_SAMPLES)
        .map(|i| {
            let al = a1 + (a2 - a1) * i as f64 / (CONTACT_SAMPLES - 1) as f64;
            let cp = model.contact_point(Dual::<0>::cst(al), &c);
            let mu = cp.mu.map(|x| x.v * model.n0 / r);
            // Vertical component of μ1η1 + μ3η3 (upward on the tread).
            mu_n_min = mu_n_min.min(-mu[0] * al.cos() - mu[2] * al.sin());
            [al, mu[0], mu[1], mu[2]]
        })
        .collect();
    // Shape: contact samples [α1, α2], then the free arc (α2, 2π + α1].
    let (arc_a, arc_b) = (a2, TAU + a1);
    let nc = (((a2 - a1) / TAU * (SHAPE_SAMPLES - 1) as f64).round() as usize)
        .clamp(2, SHAPE_SAMPLES - 2);
    let nf = SHAPE_SAMPLES - nc;
    let tension = |s: f64| t0 * (s + moving);
    let mut shape = TreadShape::default();
    for i in 0..nc {
        let al = a1 + (a2 - a1) * i as f64 / (nc - 1) as f64;
        let cp = model.contact_point(Dual::<0>::cst(al), &c);
        let [u, v, w] = displacements(&values(&cp.y), al);
        shape.alpha.push(al);
        shape.radial.push(u);
        shape.circumferential.push(v);
        shape.lateral.push(w);
        shape.in_contact.push(true);
        shape.tension.push(match i {
            0 => Some(tension(free_state(model, arc, arc_b).2)),
            _ if i == nc - 1 => Some(tension(free_state(model, arc, arc_a).2)),
            _ => None,
        });
    }
    let h = (arc_b - arc_a) / nf as f64;
    for i in 0..nf {
        let al = if i + 1 == nf {
            arc_b
        } else {
            arc_a + h * (i + 1) as f64
        };
        let (y, _, s) = free_state(model, arc, al);
        let [u, v, w] = displacements(&y, al);
        shape.alpha.push(al);
        shape.radial.push(u);
        shape.circumferential.push(v);
        shape.lateral.push(w);
        shape.in_contact.push(false);
        shape.tension.push(Some(tension(s)));
    }
    let s_min = min_tension(model, arc);
    let warnings = warnings(point, travel, r, &shape, (a2 - a1) / 2.0, mu_n_min, s_min)?;
    let is_circle = circle(model).is_some();
    let (d1, d3) = if is_circle {
        (q1.sin() / kappa, -q3)
    } else {
        (q1, q3)
    };
    Ok(SteadyState {
        method: SteadyMethod::Finite,
        operating_point: *point,
        alpha1: a1,
        alpha2: a2,
        contact_length: r * (a2 - a1),
        contact_centre_shift: r * 0.5 * (a1 + a2),
        d1,
        d2,
        d3,
        delta: is_circle.then_some(q1),
        delta1: is_circle.then_some(q3),
        spin_ratio: is_circle.then_some(1.0 / kappa),
        loads,
        edge_reactions,
        contact_reactions,
        shape,
        warnings,
    })
}

/// The lowest effective tension `(T − ρr²Ω²)/T0` over the nodes and stages of the free arc.
pub(super) fn min_tension(model: &Model, arc: &Arc) -> f64 {
    let p = arc.params();
    let mut s_min = f64::INFINITY;
    for i in 0..arc.layout.elements {
        let h = arc.mesh[i + 1] - arc.mesh[i];
        for j in 0..arc.scheme.m {
            let y = arc.stage_state(i, j);
            let al = p[1] + arc_length(&p) * (arc.mesh[i] + arc.scheme.c[j] * h);
            let yy: V3<0> = std::array::from_fn(|k| Dual::cst(y[k]));
            let mm: V3<0> = std::array::from_fn(|k| Dual::cst(y[3 + k]));
            s_min = s_min.min(model.free_point(Dual::cst(al), &yy, &mm).s.v);
        }
    }
    s_min
}

/// The contact half-angle at which the flat contact would bring the tread's centre to the bead
/// circle: `r(1 − cos ℓ) = b(1 − cos ψ0)` (D6.11).
pub(super) fn half_angle_limit(travel: f64, r: f64) -> f64 {
    (1.0 - (travel / r).min(2.0)).acos()
}

/// The finite theory's validity (D6.11): errors beyond its hypotheses, warnings near them.
fn warnings(
    point: &OperatingPoint,
    travel: f64,
    r: f64,
    shape: &TreadShape,
    half: f64,
    mu_n_min: f64,
    s_min: f64,
) -> Result<Vec<ValidityWarning>, SteadyError> {
    let inward = r * shape.radial.iter().fold(0.0_f64, |m, u| m.max(-u));
    let beyond = |quantity, value, limit, unit, meaning| SteadyError::BeyondHypotheses {
        quantity,
        value,
        limit,
        unit,
        meaning,
        load: point.load,
    };
    if inward.is_nan() || inward >= travel {
        return Err(beyond(
            "the radial tread displacement r·max(−U)",
            inward,
            travel,
            "m",
            "the radial travel b(1 − cos ψ0) to the bead circle: the sidewall's meridian arcs \
             cannot reach further",
        ));
    }
    let half_max = half_angle_limit(travel, r);
    if half.is_nan() || half >= half_max {
        return Err(beyond(
            "the contact half-angle (α2 − α1)/2",
            half,
            half_max,
            "rad",
            "the half-angle at which a flat contact brings the tread to the bead circle",
        ));
    }
    let mut out = Vec::new();
    if inward > TRAVEL_WARNING * travel {
        out.push(ValidityWarning {
            quantity: "r·max(−U) / (b(1 − cos ψ0))".into(),
            value: inward / travel,
            limit: TRAVEL_WARNING,
            message: format!(
                "the tread moves {} m towards the rim, {} of its radial travel b(1 − cos ψ0) = {} m \
                 (limit {}): the sidewall's arcs are far from the inflated shape (D6.11)",
                fmt_num(inward),
                fmt_fixed(inward / travel, 2),
                fmt_num(travel),
                TRAVEL_WARNING
            ),
        });
    }
    let half_warn = half_angle_limit(TRAVEL_WARNING * travel, r);
    if half > half_warn {
        out.push(ValidityWarning {
            quantity: "(α2 − α1)/2".into(),
            value: half,
            limit: half_warn,
            message: format!(
                "contact half-angle {} rad exceeds {} rad, where a flat contact takes half the \
                 radial travel to the bead (D6.11)",
                fmt_fixed(half, 3),
                fmt_fixed(half_warn, 3)
            ),
        });
    }
    if mu_n_min < 0.0 {
        out.push(ValidityWarning {
            quantity: "min μ_n".into(),
            value: mu_n_min,
            limit: 0.0,
            message: format!(
                "the contact pressure is negative somewhere ({} N/rad): the plane would have to \
                 pull the tread down, which a unilateral contact cannot (D6.11)",
                fmt_num(mu_n_min)
            ),
        });
    }
    if s_min < TENSION_LIMIT {
        out.push(ValidityWarning {
            quantity: "min (T − ρr²Ω²)/T0".into(),
            value: s_min,
            limit: TENSION_LIMIT,
            message: format!(
                "the free tread's effective tension falls to {} of the inflation tension (limit \
                 {}): the tread is close to losing its tension (D6.11)",
                fmt_fixed(s_min, 3),
                TENSION_LIMIT
            ),
        });
    }
    Ok(out)
}
