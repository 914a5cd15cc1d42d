//! Step 5 of the implementation notes: the lateral state of problem E for fixed edges, a 5×5
//! system (continuity of W, the W′-jumps (D3.8), and the closure D3.11 or the prescribed `F2`
//! of the paper), with its resultants `F2` (ring route, D3.9a) and `M3` (consistent linear,
//! D3.18).

use super::contact::{ContactLateral, LateralShape};
use super::free_arc::LateralBasis;
use super::model::{edge_data, Model};
use crate::linalg;
use crate::steady::{Direction, LateralClosure};
use crate::stiffness::Coefficients;

/// The lateral state: `W = P e^{−γ(α−α_a)} + Q e^{−γ(α_b−α)} + W_p` on the free arc, with
/// `W_p = A + B cos α` (`particular = [A, B]`, zero in straight rolling).
#[derive(Debug, Clone, Copy)]
pub(super) struct Lateral {
    pub(super) basis: LateralBasis,
    pub(super) pq: [f64; 2],
    pub(super) contact: ContactLateral,
    pub(super) nu2: [f64; 2],
    pub(super) particular: [f64; 2],
}

impl Lateral {
    /// `(W_p, W_p')` at `x`.
    pub(super) fn w_particular(&self, x: f64) -> (f64, f64) {
        let [a, b] = self.particular;
        (a + b * x.cos(), -b * x.sin())
    }

    /// `(∫W_p, ∫W_p sin α)` over the free arc, exactly.
    pub(super) fn particular_integrals(&self) -> (f64, f64) {
        let [a, b] = self.particular;
        let (x0, x1) = (self.basis.a, self.basis.b);
        (
            a * (x1 - x0) + b * (x1.sin() - x0.sin()),
            -a * (x1.cos() - x0.cos()) + 0.5 * b * (x1.sin().powi(2) - x0.sin().powi(2)),
        )
    }

    /// `[W, W', W'']` of the free arc at `x`.
    #[cfg(test)]
    pub(super) fn w_free(&self, x: f64) -> [f64; 3] {
        let b = self.basis.eval(x);
        let [pa, pb] = self.particular;
        let wp = [pa + pb * x.cos(), -pb * x.sin(), -pb * x.cos()];
        let mut out = b.map(|row| row[0] * self.pq[0] + row[1] * self.pq[1]);
        for (o, p) in out.iter_mut().zip(wp) {
            *o += p;
        }
        out
    }

    /// `−(n3/r)∮W` (D3.9a), exact; the lateral force on the disc apart from its inertia.
    pub(super) fn f2_ring(&self, n: &Coefficients, r: f64, edges: [f64; 2]) -> f64 {
        let ints = self.basis.integrals();
        let free =
            ints[0][0] * self.pq[0] + ints[0][1] * self.pq[1] + self.particular_integrals().0;
        -n.n3 / r * (free + self.contact.integral(edges[0], edges[1]))
    }

    /// The consistent-linear `M3` of (D3.18):
    /// `∫_free (n3 − n0) W sin α + ∫_contact (n3 α − n0 sin α) W`.
    pub(super) fn m3_linear(&self, n: &Coefficients, edges: [f64; 2]) -> f64 {
        let ints = self.basis.integrals();
        let free =
            ints[1][0] * self.pq[0] + ints[1][1] * self.pq[1] + self.particular_integrals().1;
        (n.n3 - n.n0) * free + self.contact.moment_linear(n, edges[0], edges[1])
    }
}

/// Step 5: the 5×5 lateral system `[P_W, Q_W, d3, ν21, ν22]` for the contact field
/// `W_c = base(α) + d3` of `shape` and the free field `W_h + W_p` (`W_p` the particular
/// solution of the model, zero in straight rolling, D4.4 on the circle).
pub(super) fn solve_lateral(
    model: &Model,
    edges: [f64; 2],
    shape: LateralShape,
    closure: LateralClosure,
    direction: Direction,
) -> Option<Lateral> {
    let (n, r, g0) = (&model.n, model.r, model.g0);
    let (arc_a, arc_b) = Model::arc(edges);
    let basis = LateralBasis {
        gamma: model.gamma,
        a: arc_a,
        b: arc_b,
    };
    let template = Lateral {
        basis,
        pq: [0.0; 2],
        contact: ContactLateral { shape, d3: 0.0 },
        nu2: [0.0; 2],
        particular: model.particular,
    };
    let mut a = [[0.0; 5]; 5];
    let mut rhs = [0.0; 5];
    for k in 0..2 {
        let (ak, xf, sg) = edge_data(edges, k);
        let bf = basis.eval(xf);
        let (wp0, wp1) = template.w_particular(xf);
        // Continuity: W_f = W_c = base(α_k) + d3.
        a[2 * k][0] = bf[0][0];
        a[2 * k][1] = bf[0][1];
        a[2 * k][2] = -1.0;
        rhs[2 * k] = template.contact.base(ak) - wp0;
        // ν2k line of (D3.8): rν2k = σ[g0(W'_c − W'_f) − (n0 − g0)W'_f] = σ(g0 W'_c − n0 W'_f).
        a[2 * k + 1][0] = sg * n.n0 * bf[1][0];
        a[2 * k + 1][1] = sg * n.n0 * bf[1][1];
        a[2 * k + 1][3 + k] = r;
        rhs[2 * k + 1] = sg * g0 * template.contact.wp(ak) - sg * n.n0 * wp1;
    }
    match closure {
        LateralClosure::LeadingEdge => {
            // (D3.11): W'_f = W'_c at the leading edge (α1 forward, α2 backward).
            let (xf, ak) = match direction {
                Direction::Forward => (arc_b, edges[0]),
                Direction::Backward => (arc_a, edges[1]),
            };
            let bf = basis.eval(xf);
            a[4][0] = bf[1][0];
            a[4][1] = bf[1][1];
            rhs[4] = template.contact.wp(ak) - template.w_particular(xf).1;
        }
        LateralClosure::Paper { lateral_force } => {
            // F2 = F_inertia − (n3/r)∮W (D3.9a; identical to the ground route −ν21 − ν22 −
            // (n3/r)∫W_c in straight rolling).
            let [a1, a2] = edges;
            let ints = basis.integrals();
            let k = -n.n3 / r;
            a[4][0] = k * ints[0][0];
            a[4][1] = k * ints[0][1];
            a[4][2] = k * (a2 - a1);
            rhs[4] = lateral_force
                - model.inertia_f2
                - k * (template.contact.base_integral(a1, a2) + template.particular_integrals().0);
        }
    }
    let z = linalg::solve(a, rhs)?;
    Some(Lateral {
        pq: [z[0], z[1]],
        contact: ContactLateral { shape, d3: z[2] },
        nu2: [z[3], z[4]],
        ..template
    })
}
