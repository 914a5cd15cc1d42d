//! The lateral field for given contact edges in closed form (D3.17): exact for the edges it is
//! given, straight (`q = −sin ε·α`) or on a circle (`q` the parabola of D4.2).

use std::f64::consts::PI;

use crate::steady::Direction;

/// The lateral field for given edges, in closed form (D3.17 generalised to any contact
/// polynomial). Contact: `W_c = c + q(α)`, `q(α) = q0 + q1 α + q2 α²` known. Free arc, with
/// `τ = α − π − (α1 + α2)/2` and `h = π − ℓ`, `ℓ = (α2 − α1)/2`:
/// `W_f = b̂ cosh γτ / cosh γh + ê sinh γτ / sinh γh`, so that `W_f(±h) = b̂ ± ê`
/// (this scaling never overflows).
#[derive(Debug, Clone, Copy)]
pub(super) struct Lateral {
    gamma: f64,
    ell: f64,
    mid: f64,
    /// The free offset `c` of the contact line (`d3`, resp. `−δ1`).
    pub c: f64,
    q: [f64; 3],
    bh: f64,
    eh: f64,
}

impl Lateral {
    /// Solves the lateral closed form. `offset = None`: the closure (D3.11) at the leading
    /// edge (α1 forward, α2 backward); `Some(c)`: the paper's reading with the offset given.
    pub(super) fn new(
        gamma: f64,
        alpha: [f64; 2],
        q: [f64; 3],
        direction: Direction,
        offset: Option<f64>,
    ) -> Self {
        let ell = 0.5 * (alpha[1] - alpha[0]);
        let mid = 0.5 * (alpha[0] + alpha[1]);
        let h = PI - ell;
        let t = (gamma * h).tanh();
        let qf = |a: f64| q[0] + q[1] * a + q[2] * a * a;
        let qd = |a: f64| q[1] + 2.0 * q[2] * a;
        let (q1, q2) = (qf(alpha[0]), qf(alpha[1]));
        // Continuity at α1 (τ = h) and α2 (τ = −h): b̂ + ê = c + q(α1), b̂ − ê = c + q(α2).
        let eh = 0.5 * (q1 - q2);
        let (bh, c) = match offset {
            Some(c) => (c + 0.5 * (q1 + q2), c),
            None => {
                // W'_f(±h) = γ(±b̂ tanh γh + ê coth γh) = W'_c at the leading edge (D3.11).
                let bh = match direction {
                    Direction::Forward => (qd(alpha[0]) / gamma - eh / t) / t,
                    Direction::Backward => (eh / t - qd(alpha[1]) / gamma) / t,
                };
                (bh, bh + eh - q1)
            }
        };
        Self {
            gamma,
            ell,
            mid,
            c,
            q,
            bh,
            eh,
        }
    }

    fn h(&self) -> f64 {
        PI - self.ell
    }

    /// `W_c(α)` and `W'_c(α)` on the contact.
    pub(super) fn contact(&self, a: f64) -> (f64, f64) {
        (
            self.c + self.q[0] + self.q[1] * a + self.q[2] * a * a,
            self.q[1] + 2.0 * self.q[2] * a,
        )
    }

    /// `W_f` and `W'_f` at α on the free arc `[α2, 2π + α1]`.
    pub(super) fn free(&self, a: f64) -> (f64, f64) {
        let g = self.gamma;
        let h = self.h();
        let tau = a - PI - self.mid;
        // cosh γτ / cosh γh and sinh γτ / sinh γh, |τ| ≤ h, without overflow.
        let em = (g * (tau - h)).exp();
        let ep = (-g * (tau + h)).exp();
        let e2 = (-2.0 * g * h).exp();
        let ch = (em + ep) / (1.0 + e2);
        let sh = (em - ep) / (1.0 - e2);
        let ch_d = g * (em - ep) / (1.0 + e2);
        let sh_d = g * (em + ep) / (1.0 - e2);
        (self.bh * ch + self.eh * sh, self.bh * ch_d + self.eh * sh_d)
    }

    /// `∮ W dα` over the whole ring.
    pub(super) fn ring_integral(&self) -> f64 {
        let [a1, a2] = [self.mid - self.ell, self.mid + self.ell];
        let [q0, q1, q2] = self.q;
        let contact = (self.c + q0) * (a2 - a1)
            + q1 * (a2 * a2 - a1 * a1) / 2.0
            + q2 * (a2.powi(3) - a1.powi(3)) / 3.0;
        let free = 2.0 * self.bh * (self.gamma * self.h()).tanh() / self.gamma;
        contact + free
    }

    /// The consistent-linear moment (D3.18), N·m:
    /// `M3 = ∫_free (n3 − n0) W sin α dα + ∫_contact (n3 α − n0 sin α) W dα`, in closed form.
    /// For a centred contact and `q = −sin ε α` it is (D3.20),
    /// `2 sin ε [n0 sin ℓ (1 + γℓ coth γh) − n3 ℓ³/3]`.
    pub(super) fn m3(&self, n0: f64, n3: f64) -> f64 {
        let g = self.gamma;
        let h = self.h();
        let [a1, a2] = [self.mid - self.ell, self.mid + self.ell];
        let (c0, c1, c2) = (self.c + self.q[0], self.q[1], self.q[2]);
        // n3 ∫ α W_c
        let poly = |a: f64| c0 * a * a / 2.0 + c1 * a.powi(3) / 3.0 + c2 * a.powi(4) / 4.0;
        // ∫ sin α W_c: ∫sin = −cos, ∫α sin = sin − α cos, ∫α² sin = 2α sin − (α² − 2) cos
        let trig = |a: f64| {
            let (s, c) = a.sin_cos();
            -c0 * c + c1 * (s - a * c) + c2 * (2.0 * a * s - (a * a - 2.0) * c)
        };
        let contact = n3 * (poly(a2) - poly(a1)) - n0 * (trig(a2) - trig(a1));
        // Free arc: sin α = −sin(τ + mid); ∫_{−h}^{h} cosh γτ cos τ / cosh γh and
        // ∫ sinh γτ sin τ / sinh γh in closed form.
        let th = (g * h).tanh();
        let (sh_, chh) = h.sin_cos();
        let icc = 2.0 * (g * th * chh + sh_) / (g * g + 1.0);
        let iss = 2.0 * (g / th * sh_ - chh) / (g * g + 1.0);
        let free = -(n3 - n0) * (self.bh * self.mid.sin() * icc + self.eh * self.mid.cos() * iss);
        contact + free
    }
}
