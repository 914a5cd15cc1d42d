//! Steps 2–3 of the implementation notes: for fixed contact edges, the 10×10 in-plane system of
//! problem E (continuity of U, V, the U′- and V′-jumps (D3.8) and the no-kink condition (2.5)
//! at both edges) for the free-arc coefficients, `d1, d2` and `ν1k, ν3k`, and the resultants
//! `F1, P, M2` (D3.9).

use super::contact::{contact_parts, inplane_resultants, ContactInPlane};
use super::free_arc::{tension_perturbation, InPlaneBasis};
use super::model::{edge_data, Model};
use crate::linalg;

/// The in-plane state for fixed edges.
#[derive(Debug, Clone, Copy)]
pub(super) struct InPlane {
    pub(super) edges: [f64; 2],
    pub(super) basis: InPlaneBasis,
    pub(super) coef: [f64; 4],
    pub(super) contact: ContactInPlane,
    pub(super) nu1: [f64; 2],
    pub(super) nu3: [f64; 2],
    pub(super) f1: f64,
    pub(super) p: f64,
    pub(super) m2: f64,
}

impl InPlane {
    /// `[V, V', V'', V''', V'''']` of the free arc at `x`.
    pub(super) fn v_free(&self, x: f64) -> [f64; 5] {
        let b = self.basis.eval(x);
        b.map(|row| (0..4).map(|j| row[j] * self.coef[j]).sum())
    }
}

/// Step 2 of the implementation notes: the 10×10 in-plane system for fixed edges, then the
/// resultants (step 3). Unknowns `[c_1..c_4, d1, d2, ν11, ν12, ν31, ν32]`. `None` if singular.
pub(super) fn solve_inplane(model: &Model, edges: [f64; 2]) -> Option<InPlane> {
    let (n, r, g0) = (&model.n, model.r, model.g0);
    let (arc_a, arc_b) = Model::arc(edges);
    let basis = InPlaneBasis::new(&model.roots, arc_a, arc_b);
    let mut a = [[0.0; 10]; 10];
    let mut rhs = [0.0; 10];
    for k in 0..2 {
        let (ak, xf, sg) = edge_data(edges, k);
        let bf = basis.eval(xf);
        let [uc, vc, upc, vpc] = contact_parts(ak, &model.geometry);
        let (i_nu1, i_nu3) = (6 + k, 8 + k);
        let row = 5 * k;
        // (i) V_f = V_c.
        for j in 0..4 {
            a[row][j] = bf[0][j];
        }
        a[row][4] = -vc[1];
        a[row][5] = -vc[2];
        rhs[row] = vc[0];
        // (ii) U_f = −V'_f = U_c.
        for j in 0..4 {
            a[row + 1][j] = -bf[1][j];
        }
        a[row + 1][4] = -uc[1];
        a[row + 1][5] = -uc[2];
        rhs[row + 1] = uc[0];
        // (iii) ν1k line of (D3.8): g0σ(U'_c − U'_f) + σ(n0 − g0)(V − U')_f − rν1k = 0,
        // with U'_f = −V''_f.
        for j in 0..4 {
            a[row + 2][j] = g0 * sg * bf[2][j] + sg * (n.n0 - g0) * (bf[0][j] + bf[2][j]);
        }
        a[row + 2][4] = g0 * sg * upc[1];
        a[row + 2][5] = g0 * sg * upc[2];
        a[row + 2][i_nu1] = -r;
        rhs[row + 2] = -g0 * sg * upc[0];
        // (iv) ν3k line of (D3.8): g0σ(V'_c − V'_f) − σ(n0 − g0 + ν_f) + rν3k = 0, ν_f (D3.6a).
        for j in 0..4 {
            let nuf = tension_perturbation(n, bf[1][j], bf[3][j]);
            a[row + 3][j] = -g0 * sg * bf[1][j] - sg * nuf;
        }
        a[row + 3][4] = g0 * sg * vpc[1];
        a[row + 3][5] = g0 * sg * vpc[2];
        a[row + 3][i_nu3] = r;
        rhs[row + 3] = -g0 * sg * vpc[0] + sg * (n.n0 - g0);
        // (v) (2.5): ν1k cos α_k + ν3k sin α_k = 0.
        let (s, c) = ak.sin_cos();
        a[row + 4][i_nu1] = c;
        a[row + 4][i_nu3] = s;
    }
    let z = linalg::solve(a, rhs)?;
    let contact = ContactInPlane {
        geometry: model.geometry,
        d1: z[4],
        d2: z[5],
    };
    let nu1 = [z[6], z[7]];
    let nu3 = [z[8], z[9]];
    let (f1, p, m2) = inplane_resultants(n, r, &contact, edges, nu1, nu3);
    Some(InPlane {
        edges,
        basis,
        coef: [z[0], z[1], z[2], z[3]],
        contact,
        nu1,
        nu3,
        f1,
        p,
        m2,
    })
}
