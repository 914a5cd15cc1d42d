//! The physics of the finite theory (D6.1–D6.6): the hub frame, the sidewall law through its
//! density, the free-arc right-hand side in the first-order form `(ŷ, m̂)` of (D6.4), and the
//! exact contact fields (D3.3; (4.5)–(4.6)).
//!
//! Dimensionless throughout: `ŷ = Y/r` (the tread point relative to the hub centre C, in the hub
//! frame: `e1` heading, `e2` axle, `e3` up), `m̂ = M/T0` with `T0 = −n0/r`, forces per radian
//! over `T0`. Symbols: `η1 = (−sin α, 0, −cos α)`, `η3 = (cos α, 0, −sin α)` (D3.1), `t` the
//! unit tangent `ŷ'`, `S = (T − ρr²Ω²)/T0` the effective tension, `p̂ = Π_u'/|n0|`.

#![allow(clippy::needless_range_loop)] // index loops over state components and stages are the clearest form here

use super::dual::{add, cross, dot, scale, sub, Dual, V3};
use crate::sidewall_law::{SidewallLaw, SidewallPotential};
use crate::steady::{check_tyre, RollingTyre, SteadyError};

/// Relative step of the central differences of the law's partials (non-quadratic laws).
const HESSIAN_STEP: f64 = 1e-5;
/// Fixed-point passes for the tangent when `Π_u'` depends on `u'` (D6.4).
const TANGENT_PASSES: usize = 30;

/// The path of the hub.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Path {
    /// Straight at slip angle ε: hub velocity `c(cos ε, sin ε, 0)` (sign of Ω for backward).
    Straight {
        /// `cos ε`.
        cos_eps: f64,
        /// `sin ε`.
        sin_eps: f64,
    },
    /// A circle of radius `R` about O at `R e2`, yaw rate `ω`.
    Circle {
        /// `R/r`, signed.
        radius_r: f64,
        /// `ω`, rad/s, signed.
        omega: f64,
    },
}

/// The constants of one finite solve.
#[derive(Debug, Clone, Copy)]
pub(super) struct Model {
    pub(super) law: SidewallPotential,
    /// Analytic Hessian of the quadratic law in `(u, v, w, u')`, N·m; `None` for other laws.
    hessian: Option<[[f64; 4]; 4]>,
    /// `r`, m.
    pub(super) r: f64,
    /// `|n0|`, N·m.
    pub(super) n0: f64,
    /// `T0 = |n0|/r`, N.
    pub(super) t0: f64,
    /// `ρ`, kg/m.
    pub(super) rho: f64,
    /// Disc mass `m_d = m − 2πρr` (D5.2), kg.
    pub(super) disc_mass: f64,
    pub(super) path: Path,
    /// `Ω`, rad/s, on the straight (on the circle it follows from κ).
    pub(super) spin: f64,
}

/// What the right-hand side and the rows need at one tread point.
#[derive(Debug, Clone, Copy)]
pub(super) struct Point<const K: usize> {
    /// Unit tangent `t = ŷ'`.
    pub(super) t: V3<K>,
    /// Effective tension `S = |m̂ − p̂η1|`.
    pub(super) s: Dual<K>,
    /// `ĥ = [Π_u η1 + Π_w e2 − (Π_v + Π_u') η3]/|n0|` (D6.4).
    pub(super) h: V3<K>,
}

/// The frame vectors `η1, η3` at `α`.
pub(super) fn frame<const K: usize>(alpha: Dual<K>) -> (V3<K>, V3<K>) {
    let (s, c) = alpha.sin_cos();
    let z = Dual::cst(0.0);
    ([-s, z, -c], [c, z, -s])
}

/// `e2`.
pub(super) fn e2<const K: usize>() -> V3<K> {
    [Dual::cst(0.0), Dual::cst(1.0), Dual::cst(0.0)]
}

impl Model {
    /// Checks the tyre as the linear theory does (`n0 < 0 < n3`, stable potential D1.11a) and
    /// builds the constants.
    pub(super) fn new(tyre: &RollingTyre, path: Path, spin: f64) -> Result<Self, SteadyError> {
        check_tyre(tyre)?;
        let n = tyre.coefficients;
        let r = tyre.tread_radius;
        let law = tyre.sidewall_potential();
        let hessian = (law.law() == SidewallLaw::Quadratic).then_some([
            [n.n1, 0.0, 0.0, 0.0],
            [0.0, n.n2, 0.0, n.n12],
            [0.0, 0.0, n.n3, 0.0],
            [0.0, n.n12, 0.0, 0.0],
        ]);
        Ok(Self {
            law,
            hessian,
            r,
            n0: -n.n0,
            t0: -n.n0 / r,
            rho: tyre.tread_density,
            disc_mass: tyre.wheel_mass - std::f64::consts::TAU * tyre.tread_density * r,
            path,
            spin,
        })
    }

    /// The Hessian of `Π` in `(u, v, w, u')`: analytic for the quadratic law, central
    /// differences of the partials otherwise.
    fn hessian_at(&self, x: [f64; 4]) -> [[f64; 4]; 4] {
        if let Some(h) = self.hessian {
            return h;
        }
        let grad = |x: [f64; 4]| {
            let t = self.law.density(x[0], x[1], x[2], x[3]);
            [t.d_u, t.d_v, t.d_w, t.d_du]
        };
        let mut h = [[0.0; 4]; 4];
        for j in 0..4 {
            let (mut a, mut b) = (x, x);
            a[j] += HESSIAN_STEP;
            b[j] -= HESSIAN_STEP;
            let (ga, gb) = (grad(a), grad(b));
            for i in 0..4 {
                h[i][j] = (ga[i] - gb[i]) / (2.0 * HESSIAN_STEP);
            }
        }
        h
    }

    /// `Π_u, Π_v, Π_w, Π_u'` (N·m per radian) at dual `(u, v, w, u')`.
    pub(super) fn partials<const K: usize>(&self, x: [Dual<K>; 4]) -> [Dual<K>; 4] {
        let xv = x.map(|q| q.v);
        let t = self.law.density(xv[0], xv[1], xv[2], xv[3]);
        let h = self.hessian_at(xv);
        let g = [t.d_u, t.d_v, t.d_w, t.d_du];
        std::array::from_fn(|i| {
            let mut d = [0.0; K];
            for (k, dk) in d.iter_mut().enumerate() {
                *dk = (0..4).map(|j| h[i][j] * x[j].d[k]).sum();
            }
            Dual { v: g[i], d }
        })
    }

    /// The Hessian row of `Π_u'`, for `p' = Σ_j ∂Π_u'/∂x_j x_j'` in the contact.
    pub(super) fn du_row(&self, x: [f64; 4]) -> [f64; 4] {
        self.hessian_at(x)[3]
    }

    /// `(u, v, w)` at `ŷ` and the frame at α (D5.1, exact).
    pub(super) fn displacements<const K: usize>(
        y: &V3<K>,
        eta1: &V3<K>,
        eta3: &V3<K>,
    ) -> [Dual<K>; 3] {
        [dot(y, eta1) - 1.0, -dot(y, eta3), y[1]]
    }

    /// The tread point on the free arc: the tangent from `m̂` by the fixed point of (D6.4)
    /// (one pass when `Π_u'` does not depend on `u'`), the tension and `ĥ`.
    pub(super) fn free_point<const K: usize>(
        &self,
        alpha: Dual<K>,
        y: &V3<K>,
        m: &V3<K>,
    ) -> Point<K> {
        let (eta1, eta3) = frame(alpha);
        let [u, v, w] = Self::displacements(y, &eta1, &eta3);
        let norm = |a: &V3<K>| dot(a, a).sqrt();
        let mut t = scale(Dual::cst(1.0) / norm(m), m);
        let passes = if self.hessian.is_some() {
            1
        } else {
            TANGENT_PASSES
        };
        let mut nvec = *m;
        for _ in 0..passes {
            let du = dot(&t, &eta1) + v;
            let p = self.partials([u, v, w, du])[3] * (1.0 / self.n0);
            nvec = sub(m, &scale(p, &eta1));
            let t_new = scale(Dual::cst(1.0) / norm(&nvec), &nvec);
            let change = (0..3)
                .map(|i| (t_new[i].v - t[i].v).abs())
                .fold(0.0, f64::max);
            t = t_new;
            if change < 1e-16 {
                break;
            }
        }
        // Π_v depends on u', hence on the final tangent, for every law.
        let du = dot(&t, &eta1) + v;
        let pi = self.partials([u, v, w, du]);
        let s = norm(&nvec);
        let inv = 1.0 / self.n0;
        let h = add(
            &add(&scale(pi[0] * inv, &eta1), &scale(pi[2] * inv, &e2())),
            &scale(-(pi[1] + pi[3]) * inv, &eta3),
        );
        Point { t, s, h }
    }

    /// The inertial load per radian over `T0` on the free tread on the circle (D6.5):
    /// `(ρr³/|n0|)[2ωΩ e3 × t − ω²(ŷ − (R/r)e2)_h]` with `Ω = ω(R/r + δ1)`; zero when straight.
    pub(super) fn inertial<const K: usize>(&self, y: &V3<K>, t: &V3<K>, delta1: Dual<K>) -> V3<K> {
        match self.path {
            Path::Straight { .. } => [Dual::cst(0.0); 3],
            Path::Circle { radius_r, omega } => {
                let b = self.rho * self.r.powi(3) / self.n0 * omega * omega;
                let two_spin = (delta1 + radius_r) * (2.0 * b);
                [
                    -(two_spin * t[1]) - y[0] * b,
                    two_spin * t[0] - (y[1] - radius_r) * b,
                    Dual::cst(0.0),
                ]
            }
        }
    }

    /// `ρr²Ω²/T0`: the moving-tread part of the tension, dimensionless, at `κ` (circle) or
    /// at the straight spin.
    pub(super) fn moving_tension(&self, kappa: f64) -> f64 {
        let spin = match self.path {
            Path::Straight { .. } => self.spin,
            Path::Circle { omega, .. } => omega / kappa,
        };
        self.rho * self.r * self.r * spin * spin / self.t0
    }
}

/// The exact contact field at one α (D3.3 straight, (4.5)–(4.6) circle) and its sidewall
/// quantities (D6.6).
#[derive(Debug, Clone, Copy)]
pub(super) struct ContactPoint<const K: usize> {
    pub(super) y: V3<K>,
    pub(super) t: V3<K>,
    /// `p̂ = Π_u'/|n0|`.
    pub(super) p: Dual<K>,
    /// `ĥ` as on the free arc.
    pub(super) h: V3<K>,
    /// `μ r/|n0|` in the components `(μ1, μ2, μ3)` of (2.10): `μ1 r = Π_u − p'`,
    /// `μ2 r = Π_w`, `μ3 r = −Π_v` (D6.6).
    pub(super) mu: [Dual<K>; 3],
    pub(super) eta1: V3<K>,
    pub(super) eta3: V3<K>,
}

/// The contact unknowns: `q1` is `d1` (straight) or `δ` (circle), `q3` is `d3` or `δ1`.
#[derive(Debug, Clone, Copy)]
pub(super) struct ContactParams<const K: usize> {
    pub(super) q1: Dual<K>,
    pub(super) d2: Dual<K>,
    pub(super) q3: Dual<K>,
}

impl Model {
    /// `κ = ω/Ω = 1/(R/r + δ1)` on the circle (D4.1).
    pub(super) fn kappa<const K: usize>(&self, delta1: Dual<K>) -> Dual<K> {
        match self.path {
            Path::Straight { .. } => Dual::cst(0.0),
            Path::Circle { radius_r, .. } => Dual::cst(1.0) / (delta1 + radius_r),
        }
    }

    /// The contact point at `α`.
    pub(super) fn contact_point<const K: usize>(
        &self,
        alpha: Dual<K>,
        c: &ContactParams<K>,
    ) -> ContactPoint<K> {
        let z = Dual::cst(0.0);
        let height = Dual::cst(1.0) - c.d2;
        let (y, t, dt) = match self.path {
            Path::Straight { cos_eps, sin_eps } => (
                [-(alpha * cos_eps + c.q1), c.q3 - alpha * sin_eps, -height],
                [Dual::cst(-cos_eps), Dual::cst(-sin_eps), z],
                [z; 3],
            ),
            Path::Circle { radius_r, .. } => {
                let kappa = self.kappa(c.q3);
                let (s, co) = (kappa * alpha + c.q1).sin_cos();
                let inv = c.q3 + radius_r;
                (
                    [-(s * inv), -(co * inv) + radius_r, -height],
                    [-co, s, z],
                    [kappa * s, kappa * co, z],
                )
            }
        };
        let (eta1, eta3) = frame(alpha);
        let [u, v, w] = Self::displacements(&y, &eta1, &eta3);
        let du = dot(&t, &eta1) + v;
        let dv = -dot(&t, &eta3) - (u + 1.0);
        let dw = t[1];
        let ddu = dot(&dt, &eta1) - dot(&t, &eta3) + dv;
        let pi = self.partials([u, v, w, du]);
        let row = self.du_row([u.v, v.v, w.v, du.v]);
        let dp = du * row[0] + dv * row[1] + dw * row[2] + ddu * row[3];
        let inv = 1.0 / self.n0;
        let h = add(
            &add(&scale(pi[0] * inv, &eta1), &scale(pi[2] * inv, &e2())),
            &scale(-(pi[1] + pi[3]) * inv, &eta3),
        );
        ContactPoint {
            y,
            t,
            p: pi[3] * inv,
            h,
            mu: [(pi[0] - dp) * inv, pi[2] * inv, -pi[1] * inv],
            eta1,
            eta3,
        }
    }
}

/// `t × η1`, for the moment of the `Π_u'` couple (D6.8).
pub(super) fn t_cross_eta1<const K: usize>(t: &V3<K>, eta1: &V3<K>) -> V3<K> {
    cross(t, eta1)
}
