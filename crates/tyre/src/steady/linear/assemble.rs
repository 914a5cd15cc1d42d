//! Step 6 of the implementation notes: the outputs of problem E — the loads on the disc, the
//! edge and contact reactions, the tread sampled around the circumference, and the validity
//! warnings (D3.15).

use std::f64::consts::{PI, TAU};

use super::contact::lateral_resultants_ground;
use super::free_arc::tension_perturbation;
use super::in_plane::InPlane;
use super::lateral::Lateral;
use super::model::Model;
use crate::steady::{
    DiscLoads, EdgeReaction, OperatingPoint, SteadyMethod, SteadyState, TreadShape, ValidityWarning,
};
use crate::text::{fmt_fixed, fmt_num};

/// Samples of the tread shape around the circumference.
pub(super) const SHAPE_SAMPLES: usize = 361;
/// Samples of the distributed contact reactions.
pub(super) const CONTACT_SAMPLES: usize = 33;
/// Threshold of the linear-validity indicators.
const INDICATOR_LIMIT: f64 = 0.1;
/// Slip angle beyond which the linear lateral theory is doubtful, rad (5°).
const SLIP_LIMIT: f64 = 5.0 * PI / 180.0;
/// Contact half-angle beyond which the small-angle picture is doubtful, rad.
const HALF_ANGLE_LIMIT: f64 = 0.5;

/// The full solution with its internal pieces (for the outputs and the residual tests).
#[derive(Debug, Clone, Copy)]
pub(super) struct Solution {
    pub(super) model: Model,
    pub(super) inplane: InPlane,
    pub(super) lateral: Lateral,
}

/// Step 6: outputs, samples and warnings.
pub(super) fn assemble(sol: &Solution, point: &OperatingPoint) -> SteadyState {
    let Solution {
        model,
        inplane: ip,
        lateral: lat,
    } = sol;
    let (n, r) = (&model.n, model.r);
    let [a1, a2] = ip.edges;
    let (arc_a, arc_b) = Model::arc(ip.edges);
    let f2 = model.inertia_f2 + lat.f2_ring(n, r, ip.edges);
    let m3_lin = lat.m3_linear(n, ip.edges);
    let (_, m3_ground) = lateral_resultants_ground(
        n,
        r,
        &ip.contact,
        &lat.contact,
        ip.edges,
        ip.nu1,
        lat.nu2,
        ip.nu3,
    );
    let loads = DiscLoads {
        f1: ip.f1,
        f2,
        p: ip.p,
        m2: ip.m2,
        m3: m3_lin,
    };
    let edge_reactions = [0, 1].map(|k| EdgeReaction {
        alpha: ip.edges[k],
        nu1: ip.nu1[k],
        nu2: lat.nu2[k],
        nu3: ip.nu3[k],
    });
    let contact_reactions = (0..CONTACT_SAMPLES)
        .map(|i| {
            let al = a1 + (a2 - a1) * i as f64 / (CONTACT_SAMPLES - 1) as f64;
            let (mu1, mu3) = ip.contact.mu13(n, r, al);
            [al, mu1, n.n3 * lat.contact.w(al) / r, mu3]
        })
        .collect();

    // Shape: contact samples [α1, α2], then the free arc (α2, 2π + α1].
    let tension_at = |x: f64| {
        let v = ip.v_free(x);
        (model.g0 - n.n0 - tension_perturbation(n, v[1], v[3])) / r
    };
    let nc = (((a2 - a1) / TAU * (SHAPE_SAMPLES - 1) as f64).round() as usize)
        .clamp(2, SHAPE_SAMPLES - 2);
    let nf = SHAPE_SAMPLES - nc;
    let mut shape = TreadShape::default();
    for i in 0..nc {
        let al = a1 + (a2 - a1) * i as f64 / (nc - 1) as f64;
        let [u, v, _, _] = ip.contact.fields(al);
        shape.alpha.push(al);
        shape.radial.push(u);
        shape.circumferential.push(v);
        shape.lateral.push(lat.contact.w(al));
        shape.in_contact.push(true);
        shape.tension.push(match i {
            0 => Some(tension_at(arc_b)),
            _ if i == nc - 1 => Some(tension_at(arc_a)),
            _ => None,
        });
    }
    let mut nu_max = 0.0_f64;
    let h = (arc_b - arc_a) / nf as f64;
    let vs = ip.basis.sample(&ip.coef, arc_a, h, nf);
    let ws = lat.basis.sample(lat.pq, arc_a, h, nf);
    for (i, (v, w)) in vs.iter().zip(ws).enumerate() {
        // The last sample is the leading edge's free side, exactly.
        let al = if i + 1 == nf {
            arc_b
        } else {
            arc_a + h * (i + 1) as f64
        };
        let nu = tension_perturbation(n, v[1], v[3]);
        nu_max = nu_max.max(nu.abs());
        shape.alpha.push(al);
        shape.radial.push(-v[1]);
        shape.circumferential.push(v[0]);
        shape.lateral.push(w + lat.w_particular(al).0);
        shape.in_contact.push(false);
        shape.tension.push(Some((model.g0 - n.n0 - nu) / r));
    }

    // Warnings.
    let mut warnings = Vec::new();
    let radial = (n.n1 + n.n12) * ip.contact.d2 / n.n0.abs();
    if radial.abs() > INDICATOR_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "(n1 + n12) d2 / |n0|".into(),
            value: radial,
            limit: INDICATOR_LIMIT,
            message: format!(
                "the first-order radial sidewall force is {}× the tread preload (limit {}): \
                 the linearisation about the inflated state is not small (D3.15)",
                fmt_fixed(radial.abs(), 2),
                INDICATOR_LIMIT
            ),
        });
    }
    // max|ν_f| over the free-arc samples and the trailing edge (the leading edge is the last
    // sample).
    let nu_trailing = {
        let v = ip.v_free(arc_a);
        tension_perturbation(n, v[1], v[3]).abs()
    };
    let nu_max = nu_max.max(nu_trailing) / n.n0.abs();
    if nu_max > INDICATOR_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "max|ν_f| / |n0|".into(),
            value: nu_max,
            limit: INDICATOR_LIMIT,
            message: format!(
                "the tension perturbation on the free arc reaches {:.2}× the preload tension \
                 (limit {}) (D3.15)",
                fmt_fixed(nu_max, 2),
                INDICATOR_LIMIT
            ),
        });
    }
    let m3_scale = m3_lin.abs();
    if m3_scale > 1e-9 * ip.p.abs() * r {
        let spread = (m3_ground - m3_lin).abs() / m3_scale;
        if spread > INDICATOR_LIMIT {
            warnings.push(ValidityWarning {
                quantity: "|M3 ground − M3 linear| / |M3 linear|".into(),
                value: spread,
                limit: INDICATOR_LIMIT,
                message: format!(
                    "the aligning moment depends on the route by {} % (ground route {} N·m, \
                     consistent linear {} N·m): the neglected second-order terms are that large",
                    fmt_num(100.0 * spread),
                    fmt_num(m3_ground),
                    fmt_num(m3_lin)
                ),
            });
        }
    }
    if point.slip_angle.abs() > SLIP_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "|ε|".into(),
            value: point.slip_angle.abs(),
            limit: SLIP_LIMIT,
            message: format!(
                "slip angle {:.2}° is beyond the small-angle lateral theory ({:.0}°); full \
                 adhesion is assumed throughout",
                point.slip_angle.abs().to_degrees(),
                SLIP_LIMIT.to_degrees()
            ),
        });
    }
    let half = 0.5 * (a2 - a1);
    if half > HALF_ANGLE_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "(α2 − α1)/2".into(),
            value: half,
            limit: HALF_ANGLE_LIMIT,
            message: format!(
                "contact half-angle {half:.3} rad exceeds {HALF_ANGLE_LIMIT} rad: the contact \
                 covers a large part of the tread"
            ),
        });
    }

    SteadyState {
        method: SteadyMethod::Exact,
        operating_point: *point,
        alpha1: a1,
        alpha2: a2,
        contact_length: r * (a2 - a1),
        contact_centre_shift: r * 0.5 * (a1 + a2),
        d1: ip.contact.d1,
        d2: ip.contact.d2,
        d3: lat.contact.d3,
        delta: None,
        delta1: None,
        spin_ratio: None,
        loads,
        edge_reactions,
        contact_reactions,
        shape,
        warnings,
    }
}
