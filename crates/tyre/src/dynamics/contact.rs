//! Contact with the plane `x3 = 0` (D5.14–D5.16): stuck nodes, the link solves with stuck
//! (infinitely heavy) nodes, the ground reactions and the sub-node edges.
//!
//! A stuck node has inverse mass 0. The link systems of D5.6 are then assembled with per-node
//! inverse masses `w_i` (`w_i = 1/m_j` free, `0` stuck): the entries that couple two links through
//! a stuck node vanish, so the cyclic system splits into open chains (the free arcs), and a link
//! with both ends stuck drops out (identity row, multiplier 0: its length is frozen).

use super::constraints::{dot, solve_cyclic, sub, V3};

/// Which nodes are stuck to the ground, and where (D5.14).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ContactSet {
    pub(crate) stuck: Vec<bool>,
    pub(crate) anchor: Vec<V3>,
}

impl ContactSet {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            stuck: vec![false; n],
            anchor: vec![[0.0; 3]; n],
        }
    }

    /// Per-node inverse masses into `w`.
    pub(crate) fn weights(&self, inv_mass: f64, w: &mut [f64]) {
        for (wi, s) in w.iter_mut().zip(&self.stuck) {
            *wi = if *s { 0.0 } else { inv_mass };
        }
    }

    pub(crate) fn count(&self) -> usize {
        self.stuck.iter().filter(|s| **s).count()
    }
}

/// Scratch of the weighted link solves.
#[derive(Debug, Clone)]
pub(crate) struct LinkSolver {
    sub: Vec<f64>,
    diag: Vec<f64>,
    sup: Vec<f64>,
    rhs: Vec<f64>,
    x: Vec<f64>,
    z: Vec<f64>,
    cp: Vec<f64>,
    /// Accumulated multipliers of the last solve.
    pub(crate) lambda: Vec<f64>,
    trial: Vec<V3>,
}

impl LinkSolver {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            sub: vec![0.0; n],
            diag: vec![0.0; n],
            sup: vec![0.0; n],
            rhs: vec![0.0; n],
            x: vec![0.0; n],
            z: vec![0.0; n],
            cp: vec![0.0; n],
            lambda: vec![0.0; n],
            trial: vec![[0.0; 3]; n],
        }
    }

    fn solve(&mut self) {
        solve_cyclic(
            &self.sub,
            &self.diag,
            &self.sup,
            &self.rhs,
            &mut self.x,
            &mut self.z,
            &mut self.cp,
        );
    }

    /// The symmetric link matrix `J W Jᵀ` of the links `l` (entries `4(w_k + w_{k+1})|Δ_k|²`,
    /// `−4w_kΔ_k·Δ_{k−1}`, `−4w_{k+1}Δ_k·Δ_{k+1}`), identity rows for dropped links; the rhs of
    /// dropped links is zeroed.
    fn assemble_symmetric(&mut self, l: &[V3], w: &[f64]) {
        let n = l.len();
        for k in 0..n {
            let kp = (k + 1) % n;
            let km = (k + n - 1) % n;
            let ws = w[k] + w[kp];
            if ws == 0.0 {
                self.diag[k] = 1.0;
                self.sub[k] = 0.0;
                self.sup[k] = 0.0;
                self.rhs[k] = 0.0;
                continue;
            }
            let d = l[k];
            self.diag[k] = 4.0 * ws * dot(d, d);
            self.sub[k] = -4.0 * w[k] * dot(d, l[km]);
            self.sup[k] = -4.0 * w[kp] * dot(d, l[kp]);
        }
    }

    /// Position projection with per-node inverse masses (see
    /// `constraints::project_positions`); returns `(iterations, residual)` over the links with a
    /// free end. The multipliers `λ` are in `self.lambda`.
    pub(crate) fn project_positions(
        &mut self,
        pos: &mut [V3],
        old: &[V3],
        w: &[f64],
        l0sq: f64,
        tol: f64,
        max_iter: usize,
    ) -> (usize, f64) {
        let n = pos.len();
        self.lambda.iter_mut().for_each(|l| *l = 0.0);
        let mut iterations = 0;
        let mut previous = f64::INFINITY;
        loop {
            for k in 0..n {
                self.trial[k] = sub(pos[(k + 1) % n], pos[k]);
            }
            let mut worst = 0.0_f64;
            for k in 0..n {
                let kp = (k + 1) % n;
                if w[k] + w[kp] == 0.0 {
                    self.rhs[k] = 0.0;
                    continue;
                }
                let d = self.trial[k];
                let c = dot(d, d) - l0sq;
                worst = worst.max(c.abs());
                self.rhs[k] = -c;
            }
            let res = worst / l0sq;
            if res < tol || iterations >= max_iter || (res < 1e-11 && res > 0.25 * previous) {
                return (iterations, res);
            }
            previous = res;
            for k in 0..n {
                let km = (k + n - 1) % n;
                let kp = (k + 1) % n;
                if w[k] + w[kp] == 0.0 {
                    self.diag[k] = 1.0;
                    self.sub[k] = 0.0;
                    self.sup[k] = 0.0;
                    continue;
                }
                let d = self.trial[k];
                self.diag[k] = -4.0 * (w[k] + w[kp]) * dot(d, old[k]);
                self.sub[k] = 4.0 * w[k] * dot(d, old[km]);
                self.sup[k] = 4.0 * w[kp] * dot(d, old[kp]);
            }
            self.solve();
            for i in 0..n {
                let im = (i + n - 1) % n;
                let a = 2.0 * w[i] * self.x[im];
                let b = 2.0 * w[i] * self.x[i];
                for c in 0..3 {
                    pos[i][c] -= a * old[im][c] - b * old[i][c];
                }
                self.lambda[i] += self.x[i];
            }
            iterations += 1;
        }
    }

    /// Velocity projection `v ← v − W Jᵀη`, `J v = 0`, with per-node inverse masses.
    pub(crate) fn project_velocities(&mut self, vel: &mut [V3], l: &[V3], w: &[f64]) {
        let n = vel.len();
        self.assemble_symmetric(l, w);
        for k in 0..n {
            let kp = (k + 1) % n;
            if w[k] + w[kp] != 0.0 {
                self.rhs[k] = 2.0 * dot(l[k], sub(vel[kp], vel[k]));
            }
        }
        self.solve();
        for i in 0..n {
            let im = (i + n - 1) % n;
            let a = 2.0 * w[i] * self.x[im];
            let b = 2.0 * w[i] * self.x[i];
            for c in 0..3 {
                vel[i][c] -= a * l[im][c] - b * l[i][c];
            }
        }
        self.lambda.copy_from_slice(&self.x);
    }

    /// The exact link multipliers `μ` of the index-1 form (D5.6) with stuck nodes:
    /// `J W Jᵀ μ = 2Δ_k·(a_{k+1} − a_k) + 2|Δ̇_k|²`, `a_i` the unconstrained acceleration of a
    /// free node (0 for a stuck one). Into `self.lambda`.
    pub(crate) fn link_multipliers(
        &mut self,
        l: &[V3],
        vel: &[V3],
        accel: &[V3],
        stuck: &[bool],
        w: &[f64],
    ) {
        let n = l.len();
        self.assemble_symmetric(l, w);
        let zero = [0.0; 3];
        for k in 0..n {
            let kp = (k + 1) % n;
            if w[k] + w[kp] == 0.0 {
                continue;
            }
            let a1 = if stuck[kp] { zero } else { accel[kp] };
            let a0 = if stuck[k] { zero } else { accel[k] };
            let dd = sub(vel[kp], vel[k]);
            self.rhs[k] = 2.0 * dot(l[k], sub(a1, a0)) + 2.0 * dot(dd, dd);
        }
        self.solve();
        self.lambda.copy_from_slice(&self.x);
    }
}

/// Ground reactions on the stuck nodes (D5.15a): `f_j = ∇_{R_j}V + Σ_k μ_k∇_{R_j}c_k`
/// (`∇V_j = −m a_j`), zero on free nodes.
pub(crate) fn reactions(
    l: &[V3],
    mu: &[f64],
    accel: &[V3],
    stuck: &[bool],
    m_node: f64,
    f: &mut [V3],
) {
    let n = l.len();
    for j in 0..n {
        if !stuck[j] {
            f[j] = [0.0; 3];
            continue;
        }
        let jm = (j + n - 1) % n;
        for c in 0..3 {
            f[j][c] = -m_node * accel[j][c] + 2.0 * mu[jm] * l[jm][c] - 2.0 * mu[j] * l[j][c];
        }
    }
}

/// The release function `ν_z` of (D5.15b) at the trailing stuck node `j` (stuck, `j + 1` free,
/// forward rolling): `f_{j,z} − ½hμ_n`, `hμ_n` extrapolated linearly from the two inner stuck
/// nodes (`2f_{j−1,z} − f_{j−2,z}`), or taken from one inner node, or 0 for an isolated node.
pub(crate) fn release_function(f: &[V3], stuck: &[bool], j: usize) -> f64 {
    let n = f.len();
    let jm = (j + n - 1) % n;
    let jmm = (j + n - 2) % n;
    let inner = if stuck[jm] && stuck[jmm] {
        2.0 * f[jm][2] - f[jmm][2]
    } else if stuck[jm] {
        f[jm][2]
    } else {
        0.0
    };
    f[j][2] - 0.5 * inner
}

/// Sub-node edge (D5.16) from the gaps `g1, g2 > 0` at arc parameters `s1, s2` of the first two
/// free nodes beyond it: the double root of `g = ½κ(s − s_e)²`. Falls back to `s1` when the
/// gaps are not usable.
pub(crate) fn sub_node_edge(s1: f64, g1: f64, s2: f64, g2: f64) -> f64 {
    if !(g1 > 0.0 && g2 > g1) {
        return s1;
    }
    let (a, b) = (g1.sqrt(), g2.sqrt());
    (s2 * a - s1 * b) / (a - b)
}
