//! The free arc `[α_a, α_b] = [α2, 2π + α1]` (D3.1): the edge-centred bases of the linear
//! free-arc equations (D3.6b), solved exactly by (3.5) with the corrected roots (D3.7, E3.1),
//! and the tread tension (D3.6a).
//!
//! In-plane: `V = Σ c_j φ_j(α)` with four real basis functions built from the roots
//! `D² = −n̄ ± √(n̄² − 1 + n2/n0)`. For a real root pair `±D` the functions are
//! `e^{−D(α−α_a)}` and `e^{−D(α_b−α)}` (each ≤ 1 on the arc, D3.7); for a complex quartet
//! `±a ± ib` they are the real and imaginary parts of `e^{−D(α−α_a)}` and `e^{−D(α_b−α)}`
//! (the real basis `e^{∓aα}(cos bα, sin bα)` of D3.7); for a purely imaginary pair `±ik` they
//! are `cos k(α−α_m)`, `sin k(α−α_m)` about the arc midpoint. Lateral:
//! `W = P e^{−γ(α−α_a)} + Q e^{−γ(α_b−α)}`, `γ = √(−n3/n0)`.

use num_complex::Complex64;

use crate::steady::SteadyError;
use crate::stiffness::Coefficients;

/// One real basis function `Re` or `Im` of `exp(λ (α − α0))`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct BasisFn {
    rate: Complex64,
    anchor: f64,
    imaginary: bool,
}

impl BasisFn {
    /// Derivatives `0..=4` at `x`.
    fn derivatives(&self, x: f64) -> [f64; 5] {
        if self.rate.im == 0.0 {
            // Real exponential (the usual case, D3.7): no complex arithmetic.
            let lam = self.rate.re;
            let mut e = (lam * (x - self.anchor)).exp();
            let mut out = [0.0; 5];
            for o in out.iter_mut() {
                *o = if self.imaginary { 0.0 } else { e };
                e *= lam;
            }
            return out;
        }
        let mut e = (self.rate * (x - self.anchor)).exp();
        let mut out = [0.0; 5];
        for o in out.iter_mut() {
            *o = if self.imaginary { e.im } else { e.re };
            e *= self.rate;
        }
        out
    }
}

/// How the in-plane roots of a tyre come: the two values of `D²`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct InPlaneRoots {
    /// `D²` of the slow and the fast mode (complex conjugates for a quartet).
    d_squared: [Complex64; 2],
}

impl InPlaneRoots {
    /// The roots of `n0 D⁴ + (2n0 + n1 + 2n12) D² + (n0 − n2) = 0` (D3.6b, D3.7). Fails for a
    /// double root (the exponential basis degenerates) and for `D² = 0`.
    pub(super) fn new(n: &Coefficients) -> Result<Self, SteadyError> {
        let n_bar = 1.0 + (0.5 * n.n1 + n.n12) / n.n0;
        let q = 1.0 - n.n2 / n.n0;
        let disc = Complex64::new(n_bar * n_bar - q, 0.0).sqrt();
        let z1 = Complex64::new(-n_bar, 0.0) + disc;
        let z3 = Complex64::new(-n_bar, 0.0) - disc;
        let size = z1.norm().max(z3.norm());
        if !(size.is_finite())
            || (z1 - z3).norm() < 1e-9 * size
            || z1.norm() < 1e-12 * size.max(1.0)
        {
            return Err(SteadyError::UnsuitableTyre {
                reason: format!(
                    "degenerate in-plane free-arc roots D² = {z1}, {z3} (n̄ = {n_bar}); the \
                     exponential solution (3.5) needs distinct non-zero roots"
                ),
            });
        }
        Ok(Self {
            d_squared: [z1, z3],
        })
    }
}

/// The in-plane basis on one free arc.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct InPlaneBasis {
    funcs: [BasisFn; 4],
}

impl InPlaneBasis {
    /// The edge-centred basis on `[a, b]` (D3.7).
    pub(super) fn new(roots: &InPlaneRoots, a: f64, b: f64) -> Self {
        let [z1, z3] = roots.d_squared;
        let real = |z: Complex64| z.im.abs() <= 1e-12 * z.norm();
        let f = |rate: Complex64, anchor: f64, imaginary: bool| BasisFn {
            rate,
            anchor,
            imaginary,
        };
        let funcs = if real(z1) && real(z3) {
            let mut v = Vec::with_capacity(4);
            for z in [z1.re, z3.re] {
                if z > 0.0 {
                    let d = Complex64::new(z.sqrt(), 0.0);
                    v.push(f(-d, a, false));
                    v.push(f(d, b, false));
                } else {
                    let k = Complex64::new(0.0, (-z).sqrt());
                    let mid = 0.5 * (a + b);
                    v.push(f(k, mid, false));
                    v.push(f(k, mid, true));
                }
            }
            [v[0], v[1], v[2], v[3]]
        } else {
            // Complex quartet ±D, ±D̄ with Re D > 0.
            let mut d = z1.sqrt();
            if d.re < 0.0 {
                d = -d;
            }
            [
                f(-d, a, false),
                f(-d, a, true),
                f(d, b, false),
                f(d, b, true),
            ]
        };
        Self { funcs }
    }

    /// `[φ_j^{(m)}(x)]` for `m = 0..=4` (outer index m, inner index j).
    pub(super) fn eval(&self, x: f64) -> [[f64; 4]; 5] {
        let mut out = [[0.0; 4]; 5];
        for (j, bf) in self.funcs.iter().enumerate() {
            let d = bf.derivatives(x);
            for m in 0..5 {
                out[m][j] = d[m];
            }
        }
        out
    }
}

impl InPlaneBasis {
    /// `Σ_j c_j φ_j^{(m)}`, `m = 0..=4`, at the `count` points `x0 + i·h`, `i = 1..=count`, by
    /// the recurrence `e^{λ(x+h)} = e^{λx}e^{λh}` (one exponential per basis function).
    pub(super) fn sample(&self, coef: &[f64; 4], x0: f64, h: f64, count: usize) -> Vec<[f64; 5]> {
        let mut out = vec![[0.0; 5]; count];
        for (bf, &c) in self.funcs.iter().zip(coef) {
            if bf.rate.im == 0.0 {
                if bf.imaginary {
                    continue;
                }
                let lam = bf.rate.re;
                let step = (lam * h).exp();
                let mut e = (lam * (x0 - bf.anchor)).exp();
                for o in out.iter_mut() {
                    e *= step;
                    let mut d = e * c;
                    for v in o.iter_mut() {
                        *v += d;
                        d *= lam;
                    }
                }
                continue;
            }
            let step = (bf.rate * h).exp();
            let mut e = (bf.rate * (x0 - bf.anchor)).exp();
            for o in out.iter_mut() {
                e *= step;
                let mut d = e * c;
                for v in o.iter_mut() {
                    *v += if bf.imaginary { d.im } else { d.re };
                    d *= bf.rate;
                }
            }
        }
        out
    }
}

/// The tension perturbation `ν = −(n1 + n12)V' − n0(V' + V''')` of (D3.6a) from `V'` and `V'''`.
pub(super) fn tension_perturbation(n: &Coefficients, vp: f64, vppp: f64) -> f64 {
    -(n.n1 + n.n12) * vp - n.n0 * (vp + vppp)
}

/// The lateral basis `[e^{−γ(α−a)}, e^{−γ(b−α)}]` on `[a, b]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LateralBasis {
    pub(super) gamma: f64,
    pub(super) a: f64,
    pub(super) b: f64,
}

impl LateralBasis {
    /// `[φ_j^{(m)}(x)]` for `m = 0, 1, 2`.
    pub(super) fn eval(&self, x: f64) -> [[f64; 2]; 3] {
        let g = self.gamma;
        let p = (-g * (x - self.a)).exp();
        let q = (-g * (self.b - x)).exp();
        [[p, q], [-g * p, g * q], [g * g * p, g * g * q]]
    }

    /// `W = P φ_1 + Q φ_2` at `x0 + i·h`, `i = 1..=count` (recurrence as for the in-plane basis).
    pub(super) fn sample(&self, pq: [f64; 2], x0: f64, h: f64, count: usize) -> Vec<f64> {
        let g = self.gamma;
        let (sp, sq) = ((-g * h).exp(), (g * h).exp());
        let mut p = pq[0] * (-g * (x0 - self.a)).exp();
        let mut q = pq[1] * (-g * (self.b - x0)).exp();
        (0..count)
            .map(|_| {
                p *= sp;
                q *= sq;
                p + q
            })
            .collect()
    }

    /// `[∫φ, ∫φ sin α]` over the arc, exactly.
    pub(super) fn integrals(&self) -> [[f64; 2]; 2] {
        let (g, a, b) = (self.gamma, self.a, self.b);
        let e = (-g * (b - a)).exp();
        let int0 = (1.0 - e) / g;
        // ∫ e^{λ(x−x0)} sin x = e^{λ(x−x0)} (λ sin x − cos x)/(λ² + 1).
        let s = |lam: f64, x0: f64| {
            let f = |x: f64| (lam * (x - x0)).exp() * (lam * x.sin() - x.cos()) / (lam * lam + 1.0);
            f(b) - f(a)
        };
        [[int0, int0], [s(-g, a), s(g, b)]]
    }
}
