//! The loads on the disc by the ring route (D6.8): the sidewall's pull on the tread, summed
//! over the free arc from the end values of `m̂` (exact, `∫ m̂' = [m̂]`) and over the contact by
//! Gauss–Legendre quadrature of the exact contact field; the free tread's inertia on the circle
//! (D6.5); and the concentrated edge reactions (D6.9).

use std::num::NonZeroUsize;
use std::sync::OnceLock;

use gauss_quad::GaussLegendre;

use super::dual::{add, cross, scale, sub, Dual, V3};
use super::edges::{circle, Ends};
use super::model::{t_cross_eta1, Model};

/// Gauss–Legendre order of the contact integrals (the integrands are entire on intervals
/// shorter than π; 24 nodes give them to rounding, checked against 48 in the tests).
pub(super) const QUAD_ORDER: usize = 24;

fn rule() -> &'static [(f64, f64)] {
    static RULE: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    RULE.get_or_init(|| {
        GaussLegendre::new(NonZeroUsize::new(QUAD_ORDER).expect("non-zero"))
            .into_node_weight_pairs()
            .into_vec()
    })
}

/// `∫_contact ĥ dα` and `∫_contact (ŷ × ĥ + p̂ t × η1) dα`.
pub(super) struct ContactIntegrals<const K: usize> {
    pub(super) force: V3<K>,
    pub(super) moment: V3<K>,
}

/// The contact integrals of (D6.8) at the ends' parameters.
pub(super) fn contact_integrals<const K: usize>(model: &Model, e: &Ends<K>) -> ContactIntegrals<K> {
    let c = e.contact();
    let half = (e.p[1] - e.p[0]) * 0.5;
    let mid = (e.p[1] + e.p[0]) * 0.5;
    let mut force = [Dual::cst(0.0); 3];
    let mut moment = [Dual::cst(0.0); 3];
    for &(x, w) in rule() {
        let al = mid + half * x;
        let pt = model.contact_point(al, &c);
        let wh = half * w;
        force = add(&force, &scale(wh, &pt.h));
        let m = add(
            &cross(&pt.y, &pt.h),
            &scale(pt.p, &t_cross_eta1(&pt.t, &pt.eta1)),
        );
        moment = add(&moment, &scale(wh, &m));
    }
    ContactIntegrals { force, moment }
}

/// The applied force on the disc over `T0` by the ring route (D6.8):
/// `F̂ = −[m̂(1) − m̂(0) − ∫_free inertial + ∫_contact ĥ] + (m_d R ω²/T0) e2`.
pub(super) fn ring_force<const K: usize>(model: &Model, e: &Ends<K>, contact: &V3<K>) -> V3<K> {
    let mut total = add(&sub(&e.me, &e.m0), contact);
    if let Some((radius_r, omega)) = circle(model) {
        let b = model.rho * model.r.powi(3) / model.n0 * omega * omega;
        let arc = e.p[0] - e.p[1] + std::f64::consts::TAU;
        let two_spin = (e.p[4] + radius_r) * (2.0 * b);
        let dy = sub(&e.ye, &e.y0);
        // ∫ b[2(R/r + δ1) e3 × t − (ŷ − (R/r)e2)_h] dα with ∫t = Δŷ, ∫ŷ_h = Q.
        let inert = [
            -(two_spin * dy[1]) - e.q[0] * b,
            two_spin * dy[0] - (e.q[1] - arc * radius_r) * b,
            Dual::cst(0.0),
        ];
        total = sub(&total, &inert);
        let disc = model.disc_mass * radius_r * model.r * omega * omega / model.t0;
        let mut f = scale(Dual::cst(-1.0), &total);
        f[1] = f[1] + disc;
        return f;
    }
    scale(Dual::cst(-1.0), &total)
}
