//! The outputs of the closed forms for a solved in-plane state and lateral field: `M3`, the edge
//! and contact reactions, the tread shape (see the module documentation of `closed_form` for
//! what in it is first order) and the validity warnings (D3.15).

use std::f64::consts::{PI, TAU};

use super::in_plane::InPlane;
use super::lateral::Lateral;
use crate::steady::{
    DiscLoads, EdgeReaction, OperatingPoint, RollingTyre, SteadyMethod, SteadyState, TreadShape,
    ValidityWarning,
};

/// Samples of the tread shape in the contact `[α1, α2]` (both edges included).
const CONTACT_SAMPLES: usize = 41;
/// Samples of the tread shape on the open free arc `]α2, 2π + α1[`.
const FREE_SAMPLES: usize = 240;
/// Bound on the validity indicators (D3.15): they should stay well below it.
const VALIDITY_LIMIT: f64 = 0.1;
/// Slip angle beyond which the small-angle lateral theory with full adhesion is doubtful.
const SLIP_LIMIT: f64 = 5.0 * PI / 180.0;

/// The steady state of `point` from the first-order in-plane state `ip` at `cos_eps` (`cos ε`;
/// 1 on a circle), the lateral field `lat` and the lateral force `f2` (N). The circle's fields
/// (`delta`, `delta1`, `spin_ratio`) are left `None` for its caller.
pub(super) fn assemble(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    ip: &InPlane,
    lat: &Lateral,
    f2: f64,
    cos_eps: f64,
) -> SteadyState {
    let n = &tyre.coefficients;
    let r = tyre.tread_radius;
    let g0 = tyre.g0(point.speed);
    let ce = cos_eps;
    let p = point.load;
    let f1 = point.longitudinal_force;
    let [a1, a2] = ip.alpha;
    let m3 = lat.m3(n.n0, n.n3);

    // Edge reactions: ν1k, ν3k first order (D3.13); ν2k from the jump (D3.8),
    // r ν2k = σ_k [g0 (W'_c − W'_f) − (n0 − g0) W'_f], with the closed-form lateral field.
    let free_points = [TAU + a1, a2];
    let mut edges = [EdgeReaction::default(); 2];
    for k in 0..2 {
        let sk = if k == 0 { 1.0 } else { -1.0 };
        let (_, wpc) = lat.contact(ip.alpha[k]);
        let (_, wpf) = lat.free(free_points[k]);
        edges[k] = EdgeReaction {
            alpha: ip.alpha[k],
            nu1: ip.nu1[k],
            nu2: sk * (g0 * (wpc - wpf) - (n.n0 - g0) * wpf) / r,
            nu3: ip.nu3[k],
        };
    }

    // Contact fields (3.2) with d = cos ε (D3.3).
    let (d1, d2) = (ip.d1, ip.d2);
    let contact_fields = |a: f64| {
        let (sa, ca) = a.sin_cos();
        let u = (ce * a + d1) * sa + (1.0 - d2) * ca - 1.0;
        let v = (ce * a + d1) * ca - (1.0 - d2) * sa;
        let up = ce * (sa + a * ca) + d1 * ca - (1.0 - d2) * sa;
        let vp = ce * (ca - a * sa) - d1 * sa - (1.0 - d2) * ca;
        (u, v, up, vp)
    };
    let mut shape = TreadShape::default();
    let mut contact_reactions = Vec::with_capacity(CONTACT_SAMPLES);
    for i in 0..CONTACT_SAMPLES {
        let a = a1 + (a2 - a1) * i as f64 / (CONTACT_SAMPLES - 1) as f64;
        let (u, v, up, vp) = contact_fields(a);
        let (w, _) = lat.contact(a);
        shape.alpha.push(a);
        shape.radial.push(u);
        shape.circumferential.push(v);
        shape.lateral.push(w);
        shape.in_contact.push(true);
        shape.tension.push(None);
        contact_reactions.push([
            a,
            (n.n0 + n.n1 * u - n.n12 * vp) / r,
            n.n3 * w / r,
            -(n.n2 * v + n.n12 * up) / r,
        ]);
    }
    let free_len = TAU - (a2 - a1);
    let mut max_nu: f64 = 0.0;
    for i in 1..=FREE_SAMPLES {
        let a = a2 + free_len * i as f64 / (FREE_SAMPLES + 1) as f64;
        let t = TAU * (a - a2) / free_len;
        let v = ip.v_free(t, 0);
        let vp = ip.v_free(t, 1);
        let vppp = ip.v_free(t, 3);
        let nu = -(n.n1 + n.n12) * vp - n.n0 * (vp + vppp);
        max_nu = max_nu.max(nu.abs());
        let (w, _) = lat.free(a);
        shape.alpha.push(a);
        shape.radial.push(-vp);
        shape.circumferential.push(v);
        shape.lateral.push(w);
        shape.in_contact.push(false);
        shape.tension.push(Some((g0 - n.n0 - nu) / r));
    }

    let mut warnings = Vec::new();
    let ind = (n.n1 + n.n12) * d2 / n.n0.abs();
    if ind.abs() > VALIDITY_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "(n1 + n12) d2 / |n0|".into(),
            value: ind,
            limit: VALIDITY_LIMIT,
            message: "the sidewall's radial reaction to the deflection is not small against the \
                      tread preload: the linear theory (and its first-order closed form) is \
                      outside its range (D3.15)"
                .into(),
        });
    }
    let ind = max_nu / n.n0.abs();
    if ind > VALIDITY_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "max|ν_f| / |n0|".into(),
            value: ind,
            limit: VALIDITY_LIMIT,
            message: "the first-order tension perturbation on the free arc is not small against \
                      the preload (D3.15)"
                .into(),
        });
    }

    if point.slip_angle.abs() > SLIP_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "|ε|".into(),
            value: point.slip_angle.abs(),
            limit: SLIP_LIMIT,
            message: "the slip angle is beyond the small-angle lateral theory; full adhesion is \
                      assumed throughout"
                .into(),
        });
    }

    SteadyState {
        method: SteadyMethod::ClosedForm,
        operating_point: *point,
        alpha1: a1,
        alpha2: a2,
        contact_length: r * (a2 - a1),
        contact_centre_shift: 0.5 * r * (a1 + a2),
        d1,
        d2,
        d3: lat.c,
        delta: None,
        delta1: None,
        spin_ratio: None,
        loads: DiscLoads {
            f1,
            f2,
            p,
            m2: -r * f1,
            m3,
        },
        edge_reactions: edges,
        contact_reactions,
        shape,
        warnings,
    }
}
