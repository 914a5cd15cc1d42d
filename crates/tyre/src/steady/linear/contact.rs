//! The contact `[α1, α2]`: the exact kinematic fields (D3.3) with `d = cos ε` (straight) and
//! (4.5)–(4.6) (circle), the distributed
//! reactions `μ` of (3.1), and the exact resultants of the distributed and concentrated
//! reactions by the ground route (D3.9). The consistent-linear aligning moment (D3.18) and the
//! ring-route lateral force (D3.9a) are here too.

use std::num::NonZeroUsize;
use std::sync::OnceLock;

use gauss_quad::GaussLegendre;

use crate::stiffness::Coefficients;

/// Gauss–Legendre order for the contact integrals. The integrands are entire (polynomials of
/// degree ≤ 2 in α times trigonometric products) on intervals shorter than π, so 20 nodes give
/// the integrals to rounding (verified against 40 nodes in the tests).
const QUAD_ORDER: usize = 20;

fn rule() -> &'static [(f64, f64)] {
    static RULE: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    RULE.get_or_init(|| {
        let n = NonZeroUsize::new(QUAD_ORDER).expect("non-zero order");
        GaussLegendre::new(n).into_node_weight_pairs().into_vec()
    })
}

/// `∫_a^b f` by the Gauss–Legendre rule of order [`QUAD_ORDER`].
pub(super) fn integrate(a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
    let (h, m) = (0.5 * (b - a), 0.5 * (b + a));
    h * rule().iter().map(|&(x, w)| w * f(m + h * x)).sum::<f64>()
}

/// The kinematics of the contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Geometry {
    /// Straight rolling (D3.3): the contact is a straight segment, `d = cos ε`.
    Straight {
        /// `cos ε`.
        cos_eps: f64,
    },
    /// Rolling on a circle (4.5)–(4.6): the contact is an arc of curvature `κ = ω/Ω` (per
    /// radian of α); the slot of `d1` holds `p = sin δ/κ` and `cos δ` is given.
    Circle {
        /// `κ = ω/Ω`.
        kappa: f64,
        /// `cos δ`.
        cos_delta: f64,
    },
}

/// The contact fields `U, V, U', V'` at `α`, each as
/// `[constant, coefficient of d1, coefficient of d2]` (they are linear in `d1, d2`).
///
/// Straight (D3.3) with `d = cos ε`: `U = (cos ε·α + d1) sin α + (1 − d2) cos α − 1`,
/// `V = (cos ε·α + d1) cos α − (1 − d2) sin α`.
/// Circle (4.5)–(4.6): the same with `cos ε·α + d1` replaced by
/// `S = sin(κα + δ)/κ = sin κα cos δ/κ + p cos κα`, `S' = cos(κα + δ)`, `p = sin δ/κ`.
pub(super) fn contact_parts(alpha: f64, geometry: &Geometry) -> [[f64; 3]; 4] {
    let (s, c) = alpha.sin_cos();
    // S = s0 + p s1, S' = t0 + p t1.
    let (s0, s1, t0, t1) = match *geometry {
        Geometry::Straight { cos_eps } => (cos_eps * alpha, 1.0, cos_eps, 0.0),
        Geometry::Circle { kappa, cos_delta } => {
            let (sk, ck) = (kappa * alpha).sin_cos();
            (sk * cos_delta / kappa, ck, ck * cos_delta, -kappa * sk)
        }
    };
    [
        [s0 * s + c - 1.0, s1 * s, -c],
        [s0 * c - s, s1 * c, s],
        [t0 * s + s0 * c - s, t1 * s + s1 * c, s],
        [t0 * c - s0 * s - c, t1 * c - s1 * s, c],
    ]
}

/// The in-plane contact state: geometry, `d1` (or `p` on the circle) and `d2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ContactInPlane {
    pub(super) geometry: Geometry,
    pub(super) d1: f64,
    pub(super) d2: f64,
}

impl ContactInPlane {
    /// `[U, V, U', V']` at `α`.
    pub(super) fn fields(&self, alpha: f64) -> [f64; 4] {
        let p = contact_parts(alpha, &self.geometry);
        p.map(|t| t[0] + t[1] * self.d1 + t[2] * self.d2)
    }

    /// `μ1, μ3` of (3.1), N per radian: `μ1 r = n0 + n1U − n12V'`, `μ3 r = −(n2V + n12U')`.
    pub(super) fn mu13(&self, n: &Coefficients, r: f64, alpha: f64) -> (f64, f64) {
        let [u, v, up, vp] = self.fields(alpha);
        (
            (n.n0 + n.n1 * u - n.n12 * vp) / r,
            -(n.n2 * v + n.n12 * up) / r,
        )
    }
}

/// The in-plane resultants `(F1, P, M2)` applied to the disc by the ground route (D3.9): the
/// distributed reaction over `[α1, α2]` plus the edge reactions `ν1k, ν3k`.
pub(super) fn inplane_resultants(
    n: &Coefficients,
    r: f64,
    c: &ContactInPlane,
    edges: [f64; 2],
    nu1: [f64; 2],
    nu3: [f64; 2],
) -> (f64, f64, f64) {
    let [a1, a2] = edges;
    let (mut f1, mut p, mut m2) = (0.0, 0.0, 0.0);
    let (h, m) = (0.5 * (a2 - a1), 0.5 * (a2 + a1));
    for &(x, w) in rule() {
        let al = m + h * x;
        let (s, co) = al.sin_cos();
        let [u, v, up, vp] = c.fields(al);
        let mu1 = (n.n0 + n.n1 * u - n.n12 * vp) / r;
        let mu3 = -(n.n2 * v + n.n12 * up) / r;
        f1 += w * (mu1 * s - mu3 * co);
        p -= w * (mu1 * co + mu3 * s);
        m2 += w * (mu1 * v + mu3 * (1.0 + u));
    }
    f1 *= h;
    p *= h;
    m2 *= h * r;
    for k in 0..2 {
        let (s, co) = edges[k].sin_cos();
        let [u, v, _, _] = c.fields(edges[k]);
        f1 += nu1[k] * s - nu3[k] * co;
        p -= nu1[k] * co + nu3[k] * s;
        m2 += r * (nu1[k] * v + nu3[k] * (1.0 + u));
    }
    (f1, p, m2)
}

/// The shape of the lateral contact field without its offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum LateralShape {
    /// `−sin ε·α` (D3.3).
    Straight {
        /// `sin ε`.
        sin_eps: f64,
    },
    /// `(1 − cos(κα + δ))/κ` (4.5), D4.2.
    Circle {
        /// `κ = ω/Ω`.
        kappa: f64,
        /// `δ`.
        delta: f64,
    },
}

/// The lateral contact field `W = base(α) + d3`: straight `−sin ε·α + d3` (D3.3); on the
/// circle `(1 − cos(κα + δ))/κ − δ1` (4.5), i.e. `d3 = −δ1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ContactLateral {
    pub(super) shape: LateralShape,
    pub(super) d3: f64,
}

impl ContactLateral {
    /// `base(α)` without the offset.
    pub(super) fn base(&self, alpha: f64) -> f64 {
        match self.shape {
            LateralShape::Straight { sin_eps } => -sin_eps * alpha,
            // 1 − cos x = 2 sin²(x/2), without the cancellation.
            LateralShape::Circle { kappa, delta } => {
                2.0 * (0.5 * (kappa * alpha + delta)).sin().powi(2) / kappa
            }
        }
    }

    /// `W(α)`.
    pub(super) fn w(&self, alpha: f64) -> f64 {
        self.base(alpha) + self.d3
    }

    /// `W'(α)`.
    pub(super) fn wp(&self, alpha: f64) -> f64 {
        match self.shape {
            LateralShape::Straight { sin_eps } => -sin_eps,
            LateralShape::Circle { kappa, delta } => (kappa * alpha + delta).sin(),
        }
    }

    /// `∫_{α1}^{α2} base dα` (exact when straight, Gauss–Legendre on the circle).
    pub(super) fn base_integral(&self, a1: f64, a2: f64) -> f64 {
        match self.shape {
            LateralShape::Straight { sin_eps } => -sin_eps * 0.5 * (a2 * a2 - a1 * a1),
            // The antiderivative (x − sin(κx + δ)/κ)/κ cancels badly for small κ; the
            // integrand is entire and the rule exact to rounding.
            LateralShape::Circle { .. } => integrate(a1, a2, |x| self.base(x)),
        }
    }

    /// `∫_{α1}^{α2} W dα`, exactly.
    pub(super) fn integral(&self, a1: f64, a2: f64) -> f64 {
        self.base_integral(a1, a2) + self.d3 * (a2 - a1)
    }

    /// `∫_{α1}^{α2} (n3 α − n0 sin α) W dα`: the contact part of (D3.18) (exact for the
    /// straight contact, quadrature on the circle).
    pub(super) fn moment_linear(&self, n: &Coefficients, a1: f64, a2: f64) -> f64 {
        match self.shape {
            LateralShape::Straight { sin_eps: s } => {
                let d3 = self.d3;
                // ∫ α W = −s α³/3 + d3 α²/2; ∫ sin α W = −s (sin α − α cos α) − d3 cos α.
                let aw = |x: f64| -s * x.powi(3) / 3.0 + d3 * x * x / 2.0;
                let sw = |x: f64| -s * (x.sin() - x * x.cos()) - d3 * x.cos();
                n.n3 * (aw(a2) - aw(a1)) - n.n0 * (sw(a2) - sw(a1))
            }
            LateralShape::Circle { .. } => {
                integrate(a1, a2, |x| (n.n3 * x - n.n0 * x.sin()) * self.w(x))
            }
        }
    }
}

/// `(F2, M3)` applied to the disc by the ground route (D3.9): `F2 = −∫μ2 − ν21 − ν22`,
/// `M3 = r∫S4(μ) + rΣ S4(ν_k)` with
/// `S4 = −μ1 W sin α + μ2((1+U) sin α + V cos α) + μ3 W cos α` and `μ2 = n3 W/r`.
#[allow(clippy::too_many_arguments)]
pub(super) fn lateral_resultants_ground(
    n: &Coefficients,
    r: f64,
    c: &ContactInPlane,
    l: &ContactLateral,
    edges: [f64; 2],
    nu1: [f64; 2],
    nu2: [f64; 2],
    nu3: [f64; 2],
) -> (f64, f64) {
    let [a1, a2] = edges;
    let f2 = -n.n3 / r * l.integral(a1, a2) - nu2[0] - nu2[1];
    let s4 = |m1: f64, m2: f64, m3: f64, al: f64| {
        let (s, co) = al.sin_cos();
        let [u, v, _, _] = c.fields(al);
        let w = l.w(al);
        -m1 * w * s + m2 * ((1.0 + u) * s + v * co) + m3 * w * co
    };
    let mut m3 = r * integrate(a1, a2, |al| {
        let (mu1, mu3) = c.mu13(n, r, al);
        s4(mu1, n.n3 * l.w(al) / r, mu3, al)
    });
    for k in 0..2 {
        m3 += r * s4(nu1[k], nu2[k], nu3[k], edges[k]);
    }
    (f2, m3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadrature_is_converged_on_contact_integrands() {
        // A typical integrand at the widest contact of the tests (half-angle 0.36 rad) and
        // beyond (0.8 rad).
        for h in [0.36, 0.8] {
            let f = |x: f64| (x * x + 0.3 * x) * (2.0 * x).sin() * x.cos() + x.cos().powi(3);
            let q = integrate(-h, h * 1.1, f);
            let n2 = NonZeroUsize::new(40).unwrap();
            let reference = GaussLegendre::new(n2).integrate(-h, h * 1.1, f);
            assert!((q - reference).abs() < 1e-15 * reference.abs().max(1.0));
        }
    }

    #[test]
    fn contact_fields_satisfy_no_slip() {
        // (D3.3a): U' − V = cos ε sin α, 1 + U + V' = cos ε cos α, exactly.
        let ce = 0.3_f64.cos();
        let c = ContactInPlane {
            geometry: Geometry::Straight { cos_eps: ce },
            d1: 0.01,
            d2: 0.05,
        };
        for al in [-0.4, 0.0, 0.2] {
            let [u, v, up, vp] = c.fields(al);
            assert!((up - v - ce * al.sin()).abs() < 1e-15);
            assert!((1.0 + u + vp - ce * al.cos()).abs() < 1e-15);
        }
    }

    #[test]
    fn circle_fields_are_consistent() {
        // U', V' are the derivatives of U, V; (4.3) height and (1.4) inextensibility hold.
        let (kappa, delta) = (0.01_f64, 2e-4_f64);
        let c = ContactInPlane {
            geometry: Geometry::Circle {
                kappa,
                cos_delta: delta.cos(),
            },
            d1: delta.sin() / kappa,
            d2: 0.03,
        };
        let lat = ContactLateral {
            shape: LateralShape::Circle { kappa, delta },
            d3: -0.002,
        };
        let h = 1e-6;
        for al in [-0.3, 0.05, 0.25] {
            let [u, v, up, vp] = c.fields(al);
            let [u1, v1, _, _] = c.fields(al + h);
            let [u0, v0, _, _] = c.fields(al - h);
            assert!((up - (u1 - u0) / (2.0 * h)).abs() < 1e-9);
            assert!((vp - (v1 - v0) / (2.0 * h)).abs() < 1e-9);
            assert!(((1.0 + u) * al.cos() - v * al.sin() - (1.0 - c.d2)).abs() < 1e-15);
            let wp = lat.wp(al);
            assert!(((lat.w(al + h) - lat.w(al - h)) / (2.0 * h) - wp).abs() < 1e-9);
            let ext = (1.0 + u + vp).powi(2) + (v - up).powi(2) + wp * wp;
            assert!((ext - 1.0).abs() < 1e-14, "{ext}");
        }
        let f = |x: f64| (x - (kappa * x + delta).sin() / kappa) / kappa - 0.002 * x;
        let exact = f(0.25) - f(-0.3);
        assert!((exact - lat.integral(-0.3, 0.25)).abs() < 1e-12);
    }
}
