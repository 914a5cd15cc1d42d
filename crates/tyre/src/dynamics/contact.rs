//! Contact with the plane `x3 = 0` (D5.14–D5.16): stuck nodes, the link solves with stuck
//! (infinitely heavy) nodes, the release function and the sub-node edges (the ground reactions
//! of D5.15a are formed in the rig's refresh, in one pass with its other per-node outputs).
//!
//! A stuck node has inverse mass 0. The link systems of D5.6 are then assembled with per-node
//! inverse masses `w_i` (`w_i = 1/m_j` free, `0` stuck): the entries that couple two links through
//! a stuck node vanish, so the cyclic system splits into open chains (the free arcs), and a link
//! with both ends stuck drops out (identity row, multiplier 0: its length is frozen).

use super::constraints::{dot, sub, LinkSolver, V3};

/// Which nodes are stuck to the ground, and where (D5.14).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ContactSet {
    pub(crate) stuck: Vec<bool>,
    pub(crate) anchor: Vec<V3>,
    /// Whether a free node has been above the plane since it was last released: only such a
    /// node can touch down (a released node that has not yet lifted off would chatter).
    pub(crate) lifted: Vec<bool>,
    /// Time at which a stuck node landed, s (−∞ for the nodes stuck at the start).
    pub(crate) landed_at: Vec<f64>,
}

impl ContactSet {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            stuck: vec![false; n],
            anchor: vec![[0.0; 3]; n],
            lifted: vec![true; n],
            landed_at: vec![f64::NEG_INFINITY; n],
        }
    }

    /// Makes `self` a copy of `other` (same node count) without reallocating.
    pub(crate) fn copy_from(&mut self, other: &Self) {
        self.stuck.copy_from_slice(&other.stuck);
        self.anchor.copy_from_slice(&other.anchor);
        self.lifted.copy_from_slice(&other.lifted);
        self.landed_at.copy_from_slice(&other.landed_at);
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

impl LinkSolver {
    /// The exact link multipliers `μ` of the index-1 form (D5.6) with stuck nodes:
    /// `J W Jᵀ μ = 2Δ_k·(a_{k+1} − a_k) + 2|Δ̇_k|²`, `a_i` the unconstrained acceleration of a
    /// free node (0 for a stuck one). Into `self.multipliers()`. `factorised`: the last
    /// factorisation of `J W Jᵀ` is that of `l` and `w` (see
    /// [`LinkSolver::solve_symmetric_with`]).
    pub(crate) fn link_multipliers(
        &mut self,
        l: &[V3],
        vel: &[V3],
        accel: &[V3],
        stuck: &[bool],
        w: &[f64],
        factorised: bool,
    ) {
        let n = l.len();
        let (vel, accel, stuck) = (&vel[..n], &accel[..n], &stuck[..n]);
        let free_accel = |j: usize| if stuck[j] { [0.0; 3] } else { accel[j] };
        self.solve_symmetric_with(l, w, factorised, |b| {
            // Node k + 1's acceleration and velocity, carried along (k runs downwards).
            let (mut ap, mut vp) = (free_accel(0), vel[0]);
            for (k, (bk, lk)) in b.iter_mut().zip(l).enumerate().rev() {
                let (ak, vk) = (free_accel(k), vel[k]);
                let dd = sub(vp, vk);
                *bk = 2.0 * dot(*lk, sub(ap, ak)) + 2.0 * dot(dd, dd);
                (ap, vp) = (ak, vk);
            }
        });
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
