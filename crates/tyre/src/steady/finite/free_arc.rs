//! The free arc `[α2, 2π + α1]` as a boundary-value problem (D6.7): Gauss–Legendre collocation
//! with `m` stages on a mesh graded towards both edges, in the normalised arc coordinate
//! `s ∈ [0, 1]`, `α = α2 + L s`, `L = 2π + α1 − α2`; the right-hand side in `s` and its
//! Jacobians by dual numbers, and the dense output of the collocation polynomial.

#![allow(clippy::needless_range_loop)] // index loops over state components and stages are the clearest form here

use std::f64::consts::TAU;
use std::num::NonZeroUsize;

use gauss_quad::GaussLegendre;

use super::dual::{Dual, V3};
use super::model::Model;

/// Dual slots of the right-hand side: the state (up to 8), then α and δ1.
pub(super) const RHS_SLOTS: usize = 10;
const SLOT_ALPHA: usize = 8;
const SLOT_DELTA1: usize = 9;

/// Radau IIA collocation of `m` stages on `[0, 1]` (the nodes are the zeros of
/// `P_m(2τ − 1) − P_{m−1}(2τ − 1)`, the last at `τ = 1`): weights `b`, and
/// `a[j][l] = ∫_0^{c_j} ℓ_l` (the implicit Runge–Kutta matrix; order 2m − 1 at the mesh points,
/// L-stable, so modes far faster than an element decay across it instead of persisting, D6.7).
#[derive(Debug, Clone)]
pub(super) struct Collocation {
    pub(super) m: usize,
    pub(super) c: Vec<f64>,
    pub(super) b: Vec<f64>,
    pub(super) a: Vec<Vec<f64>>,
    /// The Gauss–Legendre rule of `m` nodes on `[0, 1]`, for the integrals of the basis.
    gauss: Vec<(f64, f64)>,
}

/// `P_n(x)` by the three-term recurrence.
fn legendre(n: usize, x: f64) -> f64 {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return p0;
    }
    for k in 1..n {
        let p2 = ((2 * k + 1) as f64 * x * p1 - k as f64 * p0) / (k + 1) as f64;
        p0 = p1;
        p1 = p2;
    }
    p1
}

impl Collocation {
    /// The `m`-stage scheme, built once per `m` and shared.
    pub(super) fn cached(m: usize) -> Self {
        static TABLES: std::sync::Mutex<Vec<Collocation>> = std::sync::Mutex::new(Vec::new());
        let mut tables = TABLES.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(t) = tables.iter().find(|t| t.m == m) {
            return t.clone();
        }
        let t = Self::new(m);
        tables.push(t.clone());
        t
    }

    /// The `m`-stage Radau IIA scheme.
    pub(super) fn new(m: usize) -> Self {
        let rule = GaussLegendre::new(NonZeroUsize::new(m).expect("m > 0"));
        let gauss: Vec<(f64, f64)> = rule
            .into_node_weight_pairs()
            .iter()
            .map(|&(x, w)| (0.5 * (x + 1.0), 0.5 * w))
            .collect();
        // Zeros of P_m − P_{m−1} on (−1, 1], by a sign scan and bisection.
        let f = |x: f64| legendre(m, x) - legendre(m - 1, x);
        let grid = 4000;
        let mut c = Vec::with_capacity(m);
        for k in 0..grid {
            let (mut lo, mut hi) = (
                -1.0 + 2.0 * k as f64 / grid as f64,
                -1.0 + 2.0 * (k + 1) as f64 / grid as f64,
            );
            if k + 1 == grid {
                break;
            }
            if f(lo) * f(hi) < 0.0 {
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if f(lo) * f(mid) <= 0.0 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                c.push(0.25 * (lo + hi) + 0.5);
            }
        }
        c.push(1.0);
        debug_assert_eq!(c.len(), m);
        let mut me = Self {
            m,
            c: c.clone(),
            b: Vec::new(),
            a: Vec::new(),
            gauss,
        };
        me.a = c.iter().map(|&cj| me.integrals(cj)).collect();
        me.b = me.integrals(1.0);
        me
    }

    /// `ℓ_l(τ)`, the Lagrange basis on the nodes.
    fn lagrange(&self, l: usize, tau: f64) -> f64 {
        (0..self.m)
            .filter(|&k| k != l)
            .map(|k| (tau - self.c[k]) / (self.c[l] - self.c[k]))
            .product()
    }

    /// `∫_0^τ ℓ_l` for every `l` (exact: the m-node Gauss rule on `[0, τ]`, degree m − 1).
    pub(super) fn integrals(&self, tau: f64) -> Vec<f64> {
        (0..self.m)
            .map(|l| {
                self.gauss
                    .iter()
                    .map(|&(x, w)| tau * w * self.lagrange(l, tau * x))
                    .sum()
            })
            .collect()
    }
}

/// A mesh on `[0, 1]` graded geometrically from both ends.
pub(super) fn graded_mesh(arc: f64, first: f64, growth: f64, largest: f64) -> Vec<f64> {
    let mut sizes = Vec::new();
    let (mut h, mut total) = (first, 0.0);
    while 2.0 * (total + h) < arc && h < largest {
        sizes.push(h);
        total += h;
        h *= growth;
    }
    let middle = arc - 2.0 * total;
    let pieces = (middle / largest).ceil().max(1.0) as usize;
    let mut all: Vec<f64> = sizes.clone();
    all.extend(std::iter::repeat(middle / pieces as f64).take(pieces));
    all.extend(sizes.iter().rev());
    let mut s = vec![0.0];
    let mut acc = 0.0;
    for h in all {
        acc += h;
        s.push(acc / arc);
    }
    let last = s.len() - 1;
    s[last] = 1.0;
    s
}

/// The free-arc parameters `[α1, α2, q1, d2, q3]` (`q1 = d1` or `δ`, `q3 = d3` or `δ1`).
pub(super) type Params = [f64; 5];

/// Arc length `L = 2π + α1 − α2`.
pub(super) fn arc_length(p: &Params) -> f64 {
    TAU + p[0] - p[1]
}

/// The right-hand side `dy/ds = L·F(α, y)` at `s` with its Jacobians: `F = (t, ĥ + inertial)`
/// (D6.4, D6.5), plus `ŷ1, ŷ2` for the two accumulators `Q = ∫ŷ dα` on the circle (`d = 8`).
pub(super) struct Rhs {
    pub(super) f: [f64; 8],
    /// `∂f/∂y`, `d × d` used.
    pub(super) jy: [[f64; 8]; 8],
    /// `∂f/∂p`.
    pub(super) jp: [[f64; 5]; 8],
}

/// `F(α, y)` as duals (slots: state, α, δ1).
fn rhs_duals<const K: usize>(
    model: &Model,
    d: usize,
    alpha: f64,
    y: &[f64],
    delta1: f64,
) -> ([Dual<K>; 8], Dual<K>) {
    let yy: V3<K> = std::array::from_fn(|i| Dual::var(y[i], i));
    let mm: V3<K> = std::array::from_fn(|i| Dual::var(y[3 + i], 3 + i));
    let al = Dual::var(alpha, SLOT_ALPHA);
    let dl = Dual::var(delta1, SLOT_DELTA1);
    let pt = model.free_point(al, &yy, &mm);
    let inert = model.inertial(&yy, &pt.t, dl);
    let mut f = [Dual::cst(0.0); 8];
    for i in 0..3 {
        f[i] = pt.t[i];
        f[3 + i] = pt.h[i] + inert[i];
    }
    if d == 8 {
        f[6] = yy[0];
        f[7] = yy[1];
    }
    (f, pt.s)
}

/// The right-hand side at `s` with its Jacobians.
pub(super) fn rhs(model: &Model, d: usize, s: f64, y: &[f64], p: &Params) -> Rhs {
    let l = arc_length(p);
    let alpha = p[1] + l * s;
    let (f, _) = rhs_duals::<RHS_SLOTS>(model, d, alpha, y, p[4]);
    let mut out = Rhs {
        f: [0.0; 8],
        jy: [[0.0; 8]; 8],
        jp: [[0.0; 5]; 8],
    };
    for i in 0..d {
        out.f[i] = l * f[i].v;
        for j in 0..d {
            out.jy[i][j] = l * f[i].d[j];
        }
        let fa = f[i].d[SLOT_ALPHA];
        out.jp[i][0] = f[i].v + l * s * fa;
        out.jp[i][1] = -f[i].v + l * (1.0 - s) * fa;
        out.jp[i][4] = l * f[i].d[SLOT_DELTA1];
    }
    out
}

/// The right-hand side at `s`, values only.
pub(super) fn rhs_value(model: &Model, d: usize, s: f64, y: &[f64], p: &Params) -> ([f64; 8], f64) {
    let l = arc_length(p);
    let (f, tension) = rhs_duals::<0>(model, d, p[1] + l * s, y, p[4]);
    let mut out = [0.0; 8];
    for i in 0..d {
        out[i] = l * f[i].v;
    }
    (out, tension.v)
}

/// Where the unknowns sit in the Newton vector: node states, stage slopes, parameters.
#[derive(Debug, Clone)]
pub(super) struct Layout {
    pub(super) d: usize,
    pub(super) elements: usize,
    pub(super) m: usize,
}

impl Layout {
    pub(super) fn node(&self, i: usize) -> usize {
        i * self.d
    }
    pub(super) fn stage(&self, i: usize, j: usize) -> usize {
        self.d * (self.elements + 1) + (i * self.m + j) * self.d
    }
    pub(super) fn params(&self) -> usize {
        self.d * (self.elements + 1) + self.elements * self.m * self.d
    }
    pub(super) fn len(&self) -> usize {
        self.params() + 5
    }
}

/// A discretised free arc: mesh, scheme, layout and the Newton vector.
#[derive(Debug, Clone)]
pub(super) struct Arc {
    pub(super) mesh: Vec<f64>,
    pub(super) scheme: Collocation,
    pub(super) layout: Layout,
    pub(super) x: Vec<f64>,
}

impl Arc {
    /// The parameters.
    pub(super) fn params(&self) -> Params {
        let o = self.layout.params();
        std::array::from_fn(|k| self.x[o + k])
    }

    /// The state at node `i`.
    pub(super) fn node(&self, i: usize) -> &[f64] {
        let o = self.layout.node(i);
        &self.x[o..o + self.layout.d]
    }

    /// The state at stage `j` of element `i` (`y_i + h Σ a_jl K_l`).
    pub(super) fn stage_state(&self, i: usize, j: usize) -> [f64; 8] {
        self.state_at(i, &self.scheme.a[j])
    }

    /// `y_i + h Σ_l w_l K_l` for weights `w`.
    fn state_at(&self, i: usize, w: &[f64]) -> [f64; 8] {
        let d = self.layout.d;
        let h = self.mesh[i + 1] - self.mesh[i];
        let mut y = [0.0; 8];
        y[..d].copy_from_slice(self.node(i));
        for (l, wl) in w.iter().enumerate() {
            let o = self.layout.stage(i, l);
            for k in 0..d {
                y[k] += h * wl * self.x[o + k];
            }
        }
        y
    }

    /// The state at `s ∈ [0, 1]` from the collocation polynomial of its element.
    pub(super) fn state(&self, s: f64) -> [f64; 8] {
        let e = self.layout.elements;
        let i = self
            .mesh
            .partition_point(|&x| x <= s)
            .saturating_sub(1)
            .min(e - 1);
        let h = self.mesh[i + 1] - self.mesh[i];
        let tau = ((s - self.mesh[i]) / h).clamp(0.0, 1.0);
        self.state_at(i, &self.scheme.integrals(tau))
    }
}
