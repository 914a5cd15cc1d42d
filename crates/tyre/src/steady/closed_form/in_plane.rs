//! The first-order in-plane state (D3.23; D4.5 on the circle): the edges, `d1, d2`, the edge
//! reactions `ν1k, ν3k` and the paper's free solution (3.5) on `[0, 2π]` (the scheme of D3.13).

use std::f64::consts::{PI, TAU};

use num_complex::Complex64;

use super::constants::{slow_fast_roots, HConstants};
use crate::linalg;
use crate::steady::{RollingTyre, SteadyError};
use crate::text::fmt_num;

/// The first-order in-plane state: edges, constants, edge reactions and the free solution.
#[derive(Debug, Clone)]
pub(super) struct InPlane {
    /// `α1`, `α2`, rad.
    pub alpha: [f64; 2],
    /// `d1`, `d2`.
    pub d1: f64,
    /// `d2`.
    pub d2: f64,
    /// `ν11, ν12`, N.
    pub nu1: [f64; 2],
    /// `ν31, ν32`, N.
    pub nu3: [f64; 2],
    /// Roots `D1, D3` (slow, fast) and the edge-centred constants of the free solution on
    /// `[0, 2π]`: `V(t) = Σ_D p_D e^{−D t} + q_D e^{−D(2π − t)}`, order `p1, q1, p3, q3`.
    roots: [Complex64; 2],
    coef: [Complex64; 4],
}

impl InPlane {
    /// `d^m V/dt^m` of the paper's free solution at `t ∈ [0, 2π]`.
    pub(super) fn v_free(&self, t: f64, m: i32) -> f64 {
        let mut s = Complex64::new(0.0, 0.0);
        for (i, &d) in self.roots.iter().enumerate() {
            s += self.coef[2 * i] * (-d).powi(m) * (-d * t).exp();
            s += self.coef[2 * i + 1] * d.powi(m) * (-d * (TAU - t)).exp();
        }
        s.re
    }
}

/// The first-order in-plane problem, D3.23 (and D4.5 on the circle with `d1 = (R/r)δ`,
/// `cos ε = 1`), for load `p` and longitudinal force `f1`.
///
/// * `α2 − α1 = −Pr/(n0 + n12(1 − cos ε))` (D3.23, (3.11) line 1, with the `O(ε²)` term of
///   E3.13: in the contact `V'_c = d2 − (1 − cos ε)` at first order, so `μ1 r` carries
///   `−n12(1 − cos ε)` beside `n0`);
/// * `α1 + α2 = −(1 + H3) rF1/(Γ n0 H4)`, `Γ = 1 − (g0/n0)(1 − cos ε)` (D3.23; the printed
///   factor `1 − g0 cos ε/n0` is E3.7);
/// * `d2 = (α2 − α1)/(2H2) [1 − (1 − cos ε)(1 + H1) − (g0/n0)(1 − cos ε)]` (D3.23, completing
///   the truncated 4th line of (3.10), E3.9);
/// * `2d1 = rF1/(n0 H4) [1 − (1 − cos ε)(1 + H3)/Γ]` (D3.23, (3.11) line 3, E3.7);
/// * `ν1k`, `ν3k` from the first-order scheme of D3.13 (the 8 × 8 system of the edge data
///   `a_mj` of (3.7), solved for `C_k` and the reactions); it reproduces (3.9) lines 1–4 with
///   the corrections E3.5, E3.6.
pub(super) fn in_plane(
    tyre: &RollingTyre,
    hc: &HConstants,
    p: f64,
    f1: f64,
    cos_eps: f64,
    g0: f64,
) -> Result<InPlane, SteadyError> {
    let n = &tyre.coefficients;
    let r = tyre.tread_radius;
    let [h1, h2, h3, h4, _, _] = hc.h;
    let ce = cos_eps;
    let gamma_cap = 1.0 - g0 / n.n0 * (1.0 - ce);
    let len = -p * r / (n.n0 + n.n12 * (1.0 - ce));
    let sum = -(1.0 + h3) * r * f1 / (gamma_cap * n.n0 * h4);
    let d2 = len / (2.0 * h2) * (1.0 - (1.0 - ce) * (1.0 + h1) - g0 / n.n0 * (1.0 - ce));
    let d1 = 0.5 * r * f1 / (n.n0 * h4) * (1.0 - (1.0 - ce) * (1.0 + h3) / gamma_cap);
    let alpha = [0.5 * (sum - len), 0.5 * (sum + len)];
    if !(len < TAU && alpha[0] > -PI && alpha[1] < PI) {
        return Err(SteadyError::NoConvergence {
            reason: format!(
                "the first-order contact [{}, {}] rad leaves no free arc",
                fmt_num(alpha[0]),
                fmt_num(alpha[1])
            ),
            load: p,
            longitudinal_force: f1,
        });
    }
    let (dr1, dr3) = slow_fast_roots(tyre);
    let roots = [dr1, dr3];
    // Unknowns: p1 q1 p3 q3 ν11 ν12 ν31 ν32. Edge j = 1 at t = 2π, edge j = 2 at t = 0;
    // sg = (−1)^j as in (3.7).
    let z = Complex64::new(0.0, 0.0);
    let mut a = vec![z; 64];
    let mut b = vec![z; 8];
    let c = |x: f64| Complex64::new(x, 0.0);
    for (j, (&aj, t)) in alpha.iter().zip([TAU, 0.0]).enumerate() {
        let sg = if j == 0 { -1.0 } else { 1.0 };
        for m in 0..4 {
            let row = 4 * j + m;
            for (i, &d) in roots.iter().enumerate() {
                a[row * 8 + 2 * i] = (-d).powi(m as i32) * (-d * t).exp();
                a[row * 8 + 2 * i + 1] = d.powi(m as i32) * (-d * (TAU - t)).exp();
            }
        }
        // a_0j = (cos ε − 1) α_j + d1
        b[4 * j] = c((ce - 1.0) * aj + d1);
        // a_1j = d2
        b[4 * j + 1] = c(d2);
        // a_2j = (1 − cos ε) α_j − d1 − (g0/n0) cos ε α_j − (−1)^j r ν1j / n0
        a[(4 * j + 2) * 8 + 4 + j] = c(sg * r / n.n0);
        b[4 * j + 2] = c((1.0 - ce) * aj - d1 - g0 / n.n0 * ce * aj);
        // a_3j = 1 − (g0/n0) cos ε − (1 + (n1 + n12)/n0) d2 + (−1)^j r ν3j / n0
        a[(4 * j + 3) * 8 + 6 + j] = c(-sg * r / n.n0);
        b[4 * j + 3] = c(1.0 - g0 / n.n0 * ce - (1.0 + (n.n1 + n.n12) / n.n0) * d2);
    }
    let x = linalg::solve_complex(a, b).ok_or_else(|| SteadyError::NoConvergence {
        reason: "the first-order edge system is singular".into(),
        load: p,
        longitudinal_force: f1,
    })?;
    Ok(InPlane {
        alpha,
        d1,
        d2,
        nu1: [x[4].re, x[5].re],
        nu3: [x[6].re, x[7].re],
        roots,
        coef: [x[0], x[1], x[2], x[3]],
    })
}
