//! The paper's first-order closed forms of steady rolling, with every erratum corrected:
//! straight rolling (3.9)–(3.11) as completed in D3.22–D3.23, the lateral problem with the
//! leading-edge closure D3.11 in closed form (D3.17, D3.19, D3.20), and the circle (4.8) at
//! `g0 = 0` as derived in D4.5.
//!
//! **What "first order" means here.** The in-plane state (edges, `d1`, `d2`, the edge reactions
//! `ν1k`, `ν3k`) is the paper's scheme of D3.13: the free arc is replaced by `[0, 2π]`
//! (`exp(D_k α_j) ≈ 1`) and the edge data `a_mj` of (3.7) are taken at first order. The lateral
//! problem depends on the in-plane state only through the edges (D3.10), and its solution for
//! given edges is elementary (D3.17); it is used as such, so that `F2` and `M3` are those of
//! (D3.19) and (D3.18)/(D3.20) evaluated at the first-order edges. The only first-order error
//! of `F2`, `M3`, `d3` is then the error of the edges.
//!
//! **The tread shape.** Contact: the contact solution (3.2) (D3.3) with `d = cos ε` and the
//! first-order constants (not its linearisation `U = −d2`, which would draw the flat contact
//! as a circular arc). Free arc, in plane: the paper's exponential solution (3.5),
//! `V = Σ C_k exp(D_k t)`, with the constants `C_k` of the first-order scheme (edge 2 at
//! `t = 0`, edge 1 at `t = 2π`), sampled on the true free arc `[α2, 2π + α1]` through the
//! linear map `t = 2π (α − α2)/(2π − (α2 − α1))`; derivatives are taken in `t`, which is the
//! paper's approximation `exp(D_k α_j) ≈ 1` again. `U = −V'`, tension from (D3.6a). Free arc,
//! lateral: the closed form (D3.17), which is exact for the given edges. The shape is therefore
//! continuous at the edges only to first order.

use std::f64::consts::{PI, TAU};

use num_complex::Complex64;

use super::{
    Direction, DiscLoads, EdgeReaction, LateralClosure, OperatingPoint, RollingTyre, SteadyError,
    SteadyMethod, SteadyState, TreadShape, ValidityWarning,
};

/// Samples of the tread shape in the contact `[α1, α2]` (both edges included).
const CONTACT_SAMPLES: usize = 41;
/// Samples of the tread shape on the open free arc `]α2, 2π + α1[`.
const FREE_SAMPLES: usize = 240;
/// Bound on the validity indicators (D3.15): they should stay well below it.
const VALIDITY_LIMIT: f64 = 0.1;
/// Slip angle beyond which the small-angle lateral theory with full adhesion is doubtful.
const SLIP_LIMIT: f64 = 5.0 * PI / 180.0;
/// Largest share of the turn-slip force that the omitted tread inertia may reach before the
/// circle's closed form warns (1 %).
const INERTIA_LIMIT: f64 = 0.01;

/// The constants of (3.9) with the corrected `G13`, `G31` (E3.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct HConstants {
    /// `G13 = D1 th πD1 − D3 th πD3`.
    pub g13: f64,
    /// `G31 = D3 th πD1 − D1 th πD3` (E3.5; the printed definition would give `−G13`).
    pub g31: f64,
    /// `H1..H6` of (3.9).
    pub h: [f64; 6],
}

/// The in-plane roots `(D1, D3)` of (3.5) (E3.1) with `Re D ≥ 0`, the slow one first
/// (`|D1| ≤ |D3|`). For the default tyre `D1 = 0.445722`, `D3 = 8.918796` (D3.7).
pub(super) fn slow_fast_roots(tyre: &RollingTyre) -> (Complex64, Complex64) {
    let roots = tyre.derived().in_plane_roots;
    let fix = |d: Complex64| if d.re < 0.0 { -d } else { d };
    let (a, b) = (fix(roots[0]), fix(roots[2]));
    if a.norm() <= b.norm() {
        (a, b)
    } else {
        (b, a)
    }
}

/// `th(πD)` in complex arithmetic (real for real D).
fn th(d: Complex64) -> Complex64 {
    (d * PI).tanh()
}

/// `G13`, `G31` and `H1..H6` of (3.9) with the definition of E3.5,
/// `G_ik = D_i th πD_1 − D_k th πD_3`. Complex arithmetic covers a complex quartet of roots;
/// the `H` are real in either case (for `D3 = conj D1` the numerators and denominators are
/// both imaginary), and their real parts are returned. D3.13.
pub(super) fn h_constants(d1: Complex64, d3: Complex64) -> HConstants {
    let (t1, t3) = (th(d1), th(d3));
    let g13 = d1 * t1 - d3 * t3;
    let g31 = d3 * t1 - d1 * t3;
    let p = d1 * d3;
    let q = d3 * d3 - d1 * d1;
    let h1 = p * g13 / g31;
    let h2 = q * t1 * t3 / g31;
    let h3 = p * g31 / g13;
    let h4 = p * q * t1 * t3 / g13;
    let h5 = (d3 * d3 * d3 * t1 - d1 * d1 * d1 * t3) / g31;
    let h6 = -p * q / g31;
    // For a complex quartet G13 and G31 are imaginary; report their imaginary parts then.
    let real_or_im = |z: Complex64| if z.re.abs() >= z.im.abs() { z.re } else { z.im };
    HConstants {
        g13: real_or_im(g13),
        g31: real_or_im(g31),
        h: [h1.re, h2.re, h3.re, h4.re, h5.re, h6.re],
    }
}

/// Input validation shared by both branches: every field is named as on the command line.
pub(super) fn validate(tyre: &RollingTyre, point: &OperatingPoint) -> Result<(), SteadyError> {
    let n = &tyre.coefficients;
    let r = tyre.tread_radius;
    if !(r.is_finite() && r > 0.0) {
        return Err(SteadyError::UnsuitableTyre {
            reason: format!("tread radius r = {r} m must be positive"),
        });
    }
    if !n.to_array().iter().all(|c| c.is_finite())
        || n.n0.partial_cmp(&0.0) != Some(std::cmp::Ordering::Less)
        || n.n3.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
    {
        return Err(SteadyError::UnsuitableTyre {
            reason: format!(
                "need n0 < 0 (tread in tension) and n3 > 0 (lateral sidewall stiffness), \
                 got n0 = {}, n3 = {} N·m",
                n.n0, n.n3
            ),
        });
    }
    let stab = tyre.derived().stability;
    if !stab.is_stable() {
        return Err(SteadyError::UnsuitableTyre {
            reason: format!(
                "the second-order potential is not positive definite (D1.11a): in-plane minimum \
                 {} N·m at m = {}, lateral minimum {} N·m at m = {}",
                stab.in_plane_min, stab.in_plane_min_mode, stab.lateral_min, stab.lateral_min_mode
            ),
        });
    }
    if !(point.load.is_finite() && point.load > 0.0) {
        return Err(SteadyError::InvalidInput {
            field: "load",
            value: point.load,
            unit: "N",
            range: "must be finite and > 0",
        });
    }
    if !point.longitudinal_force.is_finite() {
        return Err(SteadyError::InvalidInput {
            field: "longitudinal-force",
            value: point.longitudinal_force,
            unit: "N",
            range: "must be finite",
        });
    }
    if !(point.slip_angle.is_finite() && point.slip_angle.abs() < 0.5 * PI) {
        return Err(SteadyError::InvalidInput {
            field: "slip-angle",
            value: point.slip_angle,
            unit: "rad",
            range: "must be finite with |ε| < π/2",
        });
    }
    if !(point.speed.is_finite() && point.speed >= 0.0) {
        return Err(SteadyError::InvalidInput {
            field: "speed",
            value: point.speed,
            unit: "m/s",
            range: "must be finite and ≥ 0",
        });
    }
    if let Some(radius) = point.path_radius {
        if !(radius.is_finite() && radius.abs() > r) {
            return Err(SteadyError::InvalidInput {
                field: "path-radius",
                value: radius,
                unit: "m",
                range: "must be finite with |R| > r (the tread radius)",
            });
        }
        if point.slip_angle != 0.0 {
            return Err(SteadyError::InvalidInput {
                field: "slip-angle",
                value: point.slip_angle,
                unit: "rad",
                range: "must be 0 on a circular path (section 4 has no slip angle)",
            });
        }
    }
    if let LateralClosure::Paper { lateral_force } = point.closure {
        if !lateral_force.is_finite() {
            return Err(SteadyError::InvalidInput {
                field: "lateral-force",
                value: lateral_force,
                unit: "N",
                range: "must be finite",
            });
        }
    }
    Ok(())
}

/// Solves the small dense complex system `a x = b` by Gaussian elimination with partial
/// pivoting (`a` row-major, `n × n`).
fn solve_dense(mut a: Vec<Complex64>, mut b: Vec<Complex64>) -> Option<Vec<Complex64>> {
    let n = b.len();
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| {
            a[i * n + col]
                .norm()
                .partial_cmp(&a[j * n + col].norm())
                .unwrap_or(std::cmp::Ordering::Equal)
        })?;
        if a[piv * n + col].norm() == 0.0 || a[piv * n + col].is_nan() {
            return None;
        }
        if piv != col {
            for k in 0..n {
                a.swap(piv * n + k, col * n + k);
            }
            b.swap(piv, col);
        }
        let inv = a[col * n + col].inv();
        for row in col + 1..n {
            let f = a[row * n + col] * inv;
            if f.norm() == 0.0 {
                continue;
            }
            for k in col..n {
                let v = a[col * n + k];
                a[row * n + k] -= f * v;
            }
            let v = b[col];
            b[row] -= f * v;
        }
    }
    let mut x = vec![Complex64::new(0.0, 0.0); n];
    for row in (0..n).rev() {
        let mut s = b[row];
        for k in row + 1..n {
            s -= a[row * n + k] * x[k];
        }
        x[row] = s / a[row * n + row];
    }
    Some(x)
}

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
    fn v_free(&self, t: f64, m: i32) -> f64 {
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
                "the first-order contact [{:.4}, {:.4}] rad leaves no free arc",
                alpha[0], alpha[1]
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
    let x = solve_dense(a, b).ok_or_else(|| SteadyError::NoConvergence {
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
    fn contact(&self, a: f64) -> (f64, f64) {
        (
            self.c + self.q[0] + self.q[1] * a + self.q[2] * a * a,
            self.q[1] + 2.0 * self.q[2] * a,
        )
    }

    /// `W_f` and `W'_f` at α on the free arc `[α2, 2π + α1]`.
    fn free(&self, a: f64) -> (f64, f64) {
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
    fn ring_integral(&self) -> f64 {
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
    fn m3(&self, n0: f64, n3: f64) -> f64 {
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

/// The paper's first-order steady state, corrected (D3.23, D3.17, D3.19, D3.20; D4.5 on a
/// circle). See the module documentation for what is first order and what is exact.
///
/// Straight rolling:
/// * in plane: [`in_plane`] (D3.23), `F1` and `P` as given, `M2 = −rF1` (D3.22, (3.10));
/// * lateral, closure (D3.11): `F2 = C_Fα sin ε`, `C_Fα = 2c_y (σ + a coth γh)²` (D3.19) with
///   `a = r(α2 − α1)/2`, and `d3 = sin ε (α1 + α2)/2 − sin ε (1/γ + ℓ coth γh) coth γh`
///   (D3.17; for backward rolling the closure sits at α2 and both `F2` and the second term of
///   `d3` change sign);
/// * lateral, paper's reading: `F2` given, `2d3 = (coth πγ/γ) rF2/n0 + sin ε (α1 + α2)` (D3.23,
///   (3.11) line 4 with the factor `1/γ` of E3.8);
/// * `M3` from (D3.18), which for a centred contact is (D3.20).
///
/// Circle of radius R (D4.5, at `g0 = 0`; the `g0` terms of (4.8) are **not adopted**, because
/// the free tread's yaw inertia (D4.4) is missing from the paper's free shape, E4.4):
/// * `δ = F1 r²/(2 n0 R H4)` (from `F1 = +2n0 R H4 δ/r²`, sign corrected, E4.2), `M2 = −rF1`;
/// * `α1 + α2 = −2(1 + H3)(R/r)δ`, `α2 − α1 = −Pr/n0`, `d2 = +(α2 − α1)/(2H2)` (E4.3) — the
///   straight in-plane state at ε = 0 with `d1 = (R/r)δ` (D4.2);
/// * closure: `W_c = −δ1 + (κ/2)(α + δ/κ)²`, `κ = r/R` (D4.2), leading-edge closure, giving
///   `F2 = mRω² + C_Fφ/R`, `C_Fφ = 2c_y a(σ² + σa coth γh + a²/3)` for a centred contact
///   (D4.9), `ω = c/R`, and `δ1` from the same solution;
/// * paper's reading: `F2` given, `δ1` from `F2 = mRω² − 2(n0/r)γ δ1 th πγ` ((4.8), D4.5).
///
/// On the circle `d1` reports `(R/r)δ` (the same unknown, D4.2) and `d3` reports `−δ1`.
pub(super) fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<SteadyState, SteadyError> {
    validate(tyre, point)?;
    let n = &tyre.coefficients;
    let r = tyre.tread_radius;
    let der = tyre.derived();
    let gamma = der.gamma;
    let g0 = tyre.g0(point.speed);
    let (dr1, dr3) = slow_fast_roots(tyre);
    let hc = h_constants(dr1, dr3);
    let p = point.load;
    let f1 = point.longitudinal_force;

    let (ce, s) = match point.path_radius {
        None => (point.slip_angle.cos(), point.slip_angle.sin()),
        Some(_) => (1.0, 0.0),
    };
    let ip = in_plane(tyre, &hc, p, f1, ce, g0)?;
    let [a1, a2] = ip.alpha;

    // Lateral problem.
    let (lat, f2, circle) = match point.path_radius {
        None => {
            let q = [0.0, -s, 0.0];
            let offset = match point.closure {
                LateralClosure::LeadingEdge => None,
                LateralClosure::Paper { lateral_force } => Some(
                    0.5 * ((PI * gamma).tanh().recip() / gamma * r * lateral_force / n.n0
                        + s * (a1 + a2)),
                ),
            };
            let lat = Lateral::new(gamma, ip.alpha, q, point.direction, offset);
            let f2 = match point.closure {
                LateralClosure::LeadingEdge => -n.n3 / r * lat.ring_integral(),
                LateralClosure::Paper { lateral_force } => lateral_force,
            };
            (lat, f2, None)
        }
        Some(radius) => {
            let kappa = r / radius;
            let delta = f1 * r * r / (2.0 * n.n0 * radius * hc.h[3]);
            let omega = point.speed / radius;
            let centripetal = tyre.wheel_mass * radius * omega * omega;
            // W_c = −δ1 + (κ/2)(α − α0)², α0 = −δ/κ.
            let a0 = -delta / kappa;
            let q = [0.5 * kappa * a0 * a0, -kappa * a0, 0.5 * kappa];
            let offset = match point.closure {
                LateralClosure::LeadingEdge => None,
                LateralClosure::Paper { lateral_force } => {
                    let delta1 = -(lateral_force - centripetal) * r
                        / (2.0 * n.n0 * gamma * (PI * gamma).tanh());
                    Some(-delta1)
                }
            };
            let lat = Lateral::new(gamma, ip.alpha, q, point.direction, offset);
            let f2 = match point.closure {
                LateralClosure::LeadingEdge => centripetal - n.n3 / r * lat.ring_integral(),
                LateralClosure::Paper { lateral_force } => lateral_force,
            };
            (lat, f2, Some((radius, delta, -lat.c)))
        }
    };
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

    if let Some((radius, _, _)) = circle {
        // The closed form of the circle is the g0 = 0 scheme (E4.4): its g0 terms of (4.8) are
        // not consistent, and its free shape leaves out the tread's inertial loads (D4.4), of
        // the size of the tread's centripetal force 2πρ r c²/R.
        let tread_centripetal = TAU * tyre.tread_density * r * point.speed.powi(2) / radius.abs();
        let turn_slip = (f2 - tyre.wheel_mass * point.speed.powi(2) / radius).abs();
        let ratio = tread_centripetal / turn_slip.max(f64::MIN_POSITIVE);
        if ratio > INERTIA_LIMIT {
            warnings.push(ValidityWarning {
                quantity: "2πρ r c²/R / |F2 − m c²/R|".into(),
                value: ratio,
                limit: INERTIA_LIMIT,
                message: format!(
                    "the closed form on a circle is the g0 = 0 scheme: its speed terms are \
                     not consistent and its tread shape omits the tread's inertial loads, of the \
                     size of the tread's centripetal force ({tread_centripetal:.4} N at this \
                     speed; E4.4, D4.4): its F2 and δ1 are valid at low speed only; use the \
                     exact method"
                ),
            });
        }
    }

    let (delta, delta1, spin_ratio) = match circle {
        Some((radius, delta, delta1)) => (Some(delta), Some(delta1), Some(radius / r + delta1)),
        None => (None, None, None),
    };
    Ok(SteadyState {
        method: SteadyMethod::ClosedForm,
        operating_point: *point,
        alpha1: a1,
        alpha2: a2,
        contact_length: r * (a2 - a1),
        contact_centre_shift: 0.5 * r * (a1 + a2),
        d1,
        d2,
        d3: lat.c,
        delta,
        delta1,
        spin_ratio,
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
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Tyre;
    use crate::sidewall::Reading;

    fn passenger() -> RollingTyre {
        RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// D3.13: `G13 = −8.524`, `G31 = 7.451`, `H1..H6 = −4.548, 9.429, −3.475, −32.76, 84.29,
    /// −42.33` for the default tyre (4 significant digits as printed in the derivation).
    #[test]
    fn h_constants_match_the_derivation() {
        let t = passenger();
        let (d1, d3) = slow_fast_roots(&t);
        // The derivation quotes the coefficients to 5 digits, so its roots agree to ~1e-5.
        assert!(
            rel(d1.re, 0.445722) < 2e-5 && rel(d3.re, 8.918796) < 2e-5,
            "{d1} {d3}"
        );
        let hc = h_constants(d1, d3);
        assert!(rel(hc.g13, -8.524) < 1e-4, "{}", hc.g13);
        assert!(rel(hc.g31, 7.451) < 1e-4, "{}", hc.g31);
        let want = [-4.548, 9.429, -3.475, -32.76, 84.29, -42.33];
        for (h, w) in hc.h.iter().zip(want) {
            assert!(rel(*h, w) < 1.5e-4, "{h} vs {w}");
        }
        // The H do not depend on which root is called D1.
        let swapped = h_constants(d3, d1);
        for (a, b) in swapped.h.iter().zip(hc.h) {
            assert!(rel(*a, b) < 1e-12);
        }
    }

    /// At P = 1 N: `α2 − α1 = −Pr/(n0 + n12(1 − cos ε))` (E3.13), and the closure gives `C_Fα = 2c_y(σ + a)²` (D3.19 with
    /// `coth γh = 1 + O(10⁻¹⁶)`) to 1e-6.
    #[test]
    fn small_load_cornering_stiffness_is_the_string_value() {
        let t = passenger();
        let der = t.derived();
        let eps = 1e-3;
        let st = solve(&t, &OperatingPoint::straight(1.0, eps)).unwrap();
        let n0 = t.coefficients.n0;
        let n12 = t.coefficients.n12;
        let len = -t.tread_radius / (n0 + n12 * (1.0 - eps.cos()));
        assert!(rel(st.alpha2 - st.alpha1, len) < 1e-14);
        let a = 0.5 * st.contact_length;
        let string = 2.0 * der.lateral_stiffness * (der.relaxation_length + a).powi(2);
        assert!(rel(st.loads.f2 / eps.sin(), string) < 1e-6);
    }

    /// The closed-form M3 (D3.18) reduces to (D3.20) for a centred contact, and the
    /// first-order edge reactions satisfy (3.9) lines 1–4 as corrected (E3.5, E3.6) and the
    /// first-order (2.5).
    #[test]
    fn moment_and_reactions_follow_the_printed_lines() {
        let t = passenger();
        let n = t.coefficients;
        let r = t.tread_radius;
        let eps = 0.02_f64;
        let (s, ce) = eps.sin_cos();
        let st = solve(&t, &OperatingPoint::straight(50.0, eps)).unwrap();
        let ell = 0.5 * (st.alpha2 - st.alpha1);
        let g = t.derived().gamma;
        let coth = 1.0 / (g * (PI - ell)).tanh();
        let m3 = 2.0 * s * (n.n0 * ell.sin() * (1.0 + g * ell * coth) - n.n3 * ell.powi(3) / 3.0);
        assert!(rel(st.loads.m3, m3) < 1e-12, "{} {}", st.loads.m3, m3);

        let mut pt = OperatingPoint::straight(50.0, eps);
        pt.longitudinal_force = 20.0;
        pt.speed = 25.0;
        let st = solve(&t, &pt).unwrap();
        let g0 = t.g0(pt.speed);
        let (d1, d2) = slow_fast_roots(&t);
        let [h1, h2, h3, h4, h5, h6] = h_constants(d1, d2).h;
        let (a1, a2) = (st.alpha1, st.alpha2);
        let e = &st.edge_reactions;
        let k = 2.0 * st.d1 - (1.0 - ce) * (a1 + a2);
        let lines = [
            (
                r / n.n0 * (e[0].nu1 + e[1].nu1),
                ((1.0 - ce) * (1.0 + h1) - g0 / n.n0 * ce) * (a2 - a1) + 2.0 * h2 * st.d2,
            ),
            (
                r / n.n0 * (e[0].nu1 - e[1].nu1),
                k * (1.0 + h3) + g0 / n.n0 * ce * (a1 + a2),
            ),
            (r / n.n0 * (e[0].nu3 + e[1].nu3), -k * h4),
            (
                r / n.n0 * (e[0].nu3 - e[1].nu3),
                2.0 - 2.0 * g0 * ce / n.n0
                    - 2.0 * (1.0 + (n.n1 + n.n12) / n.n0 + h5) * st.d2
                    - (1.0 - ce) * h6 * (a2 - a1),
            ),
        ];
        for (i, (got, want)) in lines.iter().enumerate() {
            assert!(
                (got - want).abs() < 1e-9 * want.abs().max(1.0),
                "line {}: {got} {want}",
                i + 1
            );
        }
        // F1 = −(ν31 + ν32) (3.10), and (2.5) at first order, ν1k = −ν3k⁽⁰⁾ α_k with
        // ν3k⁽⁰⁾ = σ_k (n0 − g0)/r (D3.13), which is exact in this scheme.
        assert!(rel(-(e[0].nu3 + e[1].nu3), pt.longitudinal_force) < 1e-9);
        for (k, sk) in [(0, 1.0), (1, -1.0)] {
            let want = -sk * (n.n0 - g0) / r * st.edge_reactions[k].alpha;
            assert!(rel(e[k].nu1, want) < 1e-9, "edge {k}: {} {want}", e[k].nu1);
        }
    }

    /// Backward rolling moves the closure to α2: F2 changes sign, M3 does not (mirror
    /// α → −α of the forward state at −ε).
    #[test]
    fn backward_rolling_mirrors_the_lateral_solution() {
        let t = passenger();
        let fwd = solve(&t, &OperatingPoint::straight(100.0, 0.01)).unwrap();
        let mut pt = OperatingPoint::straight(100.0, 0.01);
        pt.direction = Direction::Backward;
        let bwd = solve(&t, &pt).unwrap();
        assert!(rel(bwd.loads.f2, -fwd.loads.f2) < 1e-12);
        assert!(rel(bwd.loads.m3, fwd.loads.m3) < 1e-12);
        assert!(rel(bwd.d3, -fwd.d3) < 1e-12);
    }

    /// Circle with the closure, F1 = 0: `F2 − mRω² = C_Fφ/R` (D4.9).
    #[test]
    fn circle_turn_slip_force() {
        let t = passenger();
        let der = t.derived();
        let mut pt = OperatingPoint::straight(300.0, 0.0);
        pt.path_radius = Some(20.0);
        let st = solve(&t, &pt).unwrap();
        let a = 0.5 * st.contact_length;
        let (sig, cy) = (der.relaxation_length, der.lateral_stiffness);
        let h = PI - 0.5 * (st.alpha2 - st.alpha1);
        let coth = 1.0 / (der.gamma * h).tanh();
        let cfphi = 2.0 * cy * a * (sig * sig + sig * a * coth + a * a / 3.0);
        let omega = pt.speed / 20.0;
        let want = t.wheel_mass * 20.0 * omega * omega + cfphi / 20.0;
        assert!(rel(st.loads.f2, want) < 1e-10, "{} {}", st.loads.f2, want);
        assert!(st.delta.unwrap().abs() < 1e-15);
        // Paper's reading with that F2 returns the same δ1 only to first order; it must at
        // least reproduce the given force.
        pt.closure = LateralClosure::Paper {
            lateral_force: st.loads.f2,
        };
        let sp = solve(&t, &pt).unwrap();
        assert_eq!(sp.loads.f2, st.loads.f2);
    }

    #[test]
    fn invalid_inputs_are_named() {
        let t = passenger();
        let e = solve(&t, &OperatingPoint::straight(-1.0, 0.0)).unwrap_err();
        assert!(
            matches!(e, SteadyError::InvalidInput { field: "load", .. }),
            "{e}"
        );
        let mut pt = OperatingPoint::straight(100.0, 0.0);
        pt.speed = f64::NAN;
        let e = solve(&t, &pt).unwrap_err();
        assert!(
            matches!(e, SteadyError::InvalidInput { field: "speed", .. }),
            "{e}"
        );
    }

    /// The circle's closed form is the g0 = 0 scheme (E4.4): at speed it must say that the
    /// tread's centripetal load is missing, and at a crawl it must not.
    #[test]
    fn circle_at_speed_warns_about_the_missing_tread_inertia() {
        let t = passenger();
        let at = |speed: f64| {
            let point = OperatingPoint {
                speed,
                path_radius: Some(1000.0),
                ..OperatingPoint::straight(300.0, 0.0)
            };
            solve(&t, &point).unwrap().warnings
        };
        let inertia = |w: &[ValidityWarning]| w.iter().any(|w| w.quantity.starts_with("2πρ"));
        assert!(inertia(&at(10.0)));
        assert!(!inertia(&at(1e-5)));
    }
}
