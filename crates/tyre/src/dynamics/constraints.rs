//! The link constraints of D5.6 and their O(N) solves: `c_k = |R_{k+1} − R_k|² − ℓ0²` on the
//! closed ring of `N` nodes, with per-node inverse masses `w_i` ([`InvMass`]: all `1/m` on the
//! free ring, `0` on the nodes stuck to the ground in the contact case).
//!
//! Convention: link `k` joins nodes `k` and `k + 1 (mod N)`, `Δ_k = R_{k+1} − R_k`, and
//! `(Jᵀλ)_i = 2λ_{i−1}Δ_{i−1} − 2λ_iΔ_i` is the constraint force direction on node `i`.

use super::DynamicsError;

pub(crate) use crate::vec3::{dot, sub, V3};

/// Per-node inverse masses `w_i` of the link solves: the same for every node of the free ring
/// ([`Uniform`]), `0` on the stuck nodes of the contact case (a slice, see `contact`).
pub(crate) trait InvMass: Copy {
    /// `w_i`.
    fn at(self, i: usize) -> f64;
    /// `w_k + w_{k+1}`, or `None` when both ends of link `k` are infinitely heavy: the link drops
    /// out (identity row, rhs 0, multiplier 0).
    fn link(self, k: usize, kp: usize) -> Option<f64>;
}

/// Every node has inverse mass `self.0` (the free ring): no link drops out.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Uniform(pub(crate) f64);

impl InvMass for Uniform {
    #[inline]
    fn at(self, _: usize) -> f64 {
        self.0
    }
    #[inline]
    fn link(self, _: usize, _: usize) -> Option<f64> {
        Some(self.0 + self.0)
    }
}

impl InvMass for &[f64] {
    #[inline]
    fn at(self, i: usize) -> f64 {
        self[i]
    }
    #[inline]
    fn link(self, k: usize, kp: usize) -> Option<f64> {
        let ws = self[k] + self[kp];
        (ws != 0.0).then_some(ws)
    }
}

/// Where the Newton iteration of a position projection starts.
#[derive(Debug, Clone, Copy)]
pub(crate) enum NewtonStart<'a> {
    /// From `λ = 0`.
    Zero,
    /// From `λ = scale·initial`, which the caller has already applied to the positions (the
    /// rig folds it into its kick); `initial` must be 0 on dropped links.
    Applied(&'a [f64], f64),
}

/// Largest relative link-length residual `max_k |c_k| / ℓ0²` a position projection may leave,
/// unless its caller asks for a looser tolerance (the rig's 1e-7).
pub(crate) const PROJECTION_TOLERANCE: f64 = 1e-10;

/// Scratch space and results of the link solves (no allocation per step). The link matrices
/// are cyclic tridiagonal; with stuck nodes the couplings through them vanish, so the system
/// splits into open chains and dropped links.
///
/// The symmetric matrix `J W Jᵀ` of the last links and inverse masses it was built for is kept
/// factorised (`symmetric`): the velocity projection and the multiplier solve of the same
/// configuration share it.
#[derive(Debug, Clone)]
pub(crate) struct LinkSolver {
    sub: Vec<f64>,
    diag: Vec<f64>,
    sup: Vec<f64>,
    rhs: Vec<f64>,
    x: Vec<f64>,
    lambda: Vec<f64>,
    /// Factorisation of `J W Jᵀ` at `sym_links`, `sym_w` (valid when `sym_valid`).
    symmetric: Tridiagonal,
    sym_links: Vec<V3>,
    sym_w: Vec<f64>,
    sym_valid: bool,
    /// Links of the current Newton iterate of the position projection.
    trial: Vec<V3>,
    /// Factorisation of the exact Newton Jacobian.
    exact: Tridiagonal,
}

/// An LU factorisation of a cyclic tridiagonal matrix with `sub[i]` at `(i, i−1)`, `diag[i]`,
/// `sup[i]` at `(i, i+1)` (indices mod n), for repeated solves without divisions. When the
/// matrix is open at some row `s` (`sub[s] = 0`, `sup[s − 1] = 0`: a stuck node) it is a
/// plain tridiagonal system in the order `s, s + 1, …` (mod n) and is factorised as such, by
/// the twisted (two-ended) form of the Thomas algorithm: the elimination runs from both ends
/// towards the middle row at once, so the two recurrences overlap and the chain of dependent
/// divisions is half as long. Otherwise the corner is handled by the Sherman–Morrison
/// correction.
#[derive(Debug, Clone)]
struct Tridiagonal {
    /// First row of the sweep of an open matrix; `None` for a closed (cyclic) one.
    start: Option<usize>,
    /// `sub` (cyclic case); in an open matrix `sub` in sweep order, times the pivot's
    /// reciprocal at and above the middle row.
    lower: Vec<f64>,
    /// Open matrix: `sup` in sweep order, times the pivot's reciprocal at and below the middle
    /// row.
    upper: Vec<f64>,
    /// `1 / d_i`, the reciprocal pivots (in sweep order for an open matrix).
    inv: Vec<f64>,
    /// `c'_i = sup_i / d_i` (in an open matrix: above the middle row of the sweep; below it,
    /// `a'_i = sub_i / d_i` of the elimination from the bottom).
    cp: Vec<f64>,
    /// Cyclic case: the solution of `A′z = (γ, 0, …, 0, α)`; open case: the diagonal in sweep
    /// order.
    z: Vec<f64>,
    /// Cyclic case: `β/γ` and `1 / (1 + z_0 + βz_{n−1}/γ)`.
    corner: (f64, f64),
}

impl Tridiagonal {
    fn new(n: usize) -> Self {
        Self {
            start: None,
            lower: vec![0.0; n],
            upper: vec![0.0; n],
            inv: vec![0.0; n],
            cp: vec![0.0; n],
            z: vec![0.0; n],
            corner: (0.0, 0.0),
        }
    }

    /// Factorises the matrix `(sub, diag, sup)`: open at the first row that decouples, if one
    /// does, else cyclic.
    fn factor(&mut self, sub: &[f64], diag: &[f64], sup: &[f64]) {
        let n = diag.len();
        let start = (0..n).find(|&k| sub[k] == 0.0 && sup[prev(k, n)] == 0.0);
        self.factor_from(start, sub, diag, sup);
    }

    /// Factorises `(sub, diag, sup)` as open at row `start` or, for `None`, as cyclic (which is
    /// also right for an open matrix).
    fn factor_from(&mut self, start: Option<usize>, sub: &[f64], diag: &[f64], sup: &[f64]) {
        let n = diag.len();
        self.start = start;
        match start {
            Some(s) => {
                // Row i of the sweep is node `s + i (mod n)`; the open case keeps its arrays in
                // sweep order (`z` holds the diagonal). sub[s] = 0 and sup[s − 1] = 0, so
                // neither end needs a special case. The top recurrence covers rows 0 … t−1, the
                // bottom one rows n−1 … t+1; they meet at row t.
                rotate_into(&mut self.lower, sub, s);
                rotate_into(&mut self.upper, sup, s);
                rotate_into(&mut self.z, diag, s);
                let (lower, upper, d) = (&self.lower[..n], &self.upper[..n], &self.z[..n]);
                let (inv, cp) = (&mut self.inv[..n], &mut self.cp[..n]);
                let t = (n - 1) / 2;
                let (mut cp_top, mut ap_bottom) = (0.0, 0.0);
                for i in 0..t {
                    let b = n - 1 - i;
                    let dt = 1.0 / (d[i] - lower[i] * cp_top);
                    let db = 1.0 / (d[b] - upper[b] * ap_bottom);
                    inv[i] = dt;
                    inv[b] = db;
                    cp_top = upper[i] * dt;
                    ap_bottom = lower[b] * db;
                    cp[i] = cp_top;
                    cp[b] = ap_bottom;
                }
                if n - 1 - t > t {
                    // Even n: one more row from the bottom, t + 1.
                    let b = t + 1;
                    let db = 1.0 / (d[b] - upper[b] * ap_bottom);
                    inv[b] = db;
                    ap_bottom = lower[b] * db;
                    cp[b] = ap_bottom;
                }
                inv[t] = 1.0 / (d[t] - lower[t] * cp_top - upper[t] * ap_bottom);
                // The couplings of the eliminations, scaled by their pivots for the solve (its
                // recurrences then wait on a multiply and a subtraction only): `lower` above
                // the middle row, `upper` below it, both at it.
                let (lower, upper) = (&mut self.lower[..n], &mut self.upper[..n]);
                for i in 0..=t {
                    lower[i] *= inv[i];
                }
                for b in t..n {
                    upper[b] *= inv[b];
                }
            }
            None => {
                self.lower.copy_from_slice(sub);
                // Sherman–Morrison: A = A′ + u vᵀ, u = (γ, 0, …, 0, α), v = (1, 0, …, 0, β/γ).
                let alpha = sup[n - 1]; // (n−1, 0)
                let beta = sub[0]; // (0, n−1)
                let gamma = -diag[0];
                let mut cp_prev = 0.0;
                let mut z_prev = 0.0;
                for i in 0..n {
                    let b = if i == 0 {
                        diag[0] - gamma
                    } else if i == n - 1 {
                        diag[n - 1] - alpha * beta / gamma
                    } else {
                        diag[i]
                    };
                    let s = if i == 0 { 0.0 } else { sub[i] };
                    let d = 1.0 / (b - s * cp_prev);
                    self.inv[i] = d;
                    cp_prev = if i + 1 < n { sup[i] * d } else { 0.0 };
                    self.cp[i] = cp_prev;
                    let u = if i == 0 {
                        gamma
                    } else if i == n - 1 {
                        alpha
                    } else {
                        0.0
                    };
                    z_prev = (u - s * z_prev) * d;
                    self.z[i] = z_prev;
                }
                for i in (0..n - 1).rev() {
                    self.z[i] -= self.cp[i] * self.z[i + 1];
                }
                let bg = beta / gamma;
                self.corner = (bg, 1.0 / (1.0 + self.z[0] + bg * self.z[n - 1]));
            }
        }
    }

    /// Solves `A x = rhs` with the factorisation.
    fn solve(&self, rhs: &[f64], x: &mut [f64]) {
        let n = rhs.len();
        let (lower, inv, cp) = (&self.lower, &self.inv, &self.cp);
        match self.start {
            Some(s) => {
                // The twisted sweep of `factor_from` in sweep order: eliminate from both ends to
                // row t, solve it, substitute back outwards; then back to node order.
                rotate_into(x, rhs, s);
                let (lower, upper, inv, cp) = (&lower[..n], &self.upper[..n], &inv[..n], &cp[..n]);
                let x = &mut x[..n];
                // The right-hand side scaled by the pivots, as the couplings are (`factor_from`).
                for (xi, p) in x.iter_mut().zip(inv) {
                    *xi *= p;
                }
                let t = (n - 1) / 2;
                let (mut y_top, mut z_bottom) = (0.0, 0.0);
                for i in 0..t {
                    let b = n - 1 - i;
                    y_top = x[i] - lower[i] * y_top;
                    z_bottom = x[b] - upper[b] * z_bottom;
                    x[i] = y_top;
                    x[b] = z_bottom;
                }
                let even = n - 1 - t > t;
                if even {
                    let b = t + 1;
                    z_bottom = x[b] - upper[b] * z_bottom;
                    x[b] = z_bottom;
                }
                let x_mid = x[t] - lower[t] * y_top - upper[t] * z_bottom;
                x[t] = x_mid;
                let (mut above, mut below) = (x_mid, x_mid);
                if even {
                    let b = t + 1;
                    below = x[b] - cp[b] * below;
                    x[b] = below;
                }
                let first_below = if even { t + 2 } else { t + 1 };
                for i in 0..t {
                    let (a, b) = (t - 1 - i, first_below + i);
                    above = x[a] - cp[a] * above;
                    x[a] = above;
                    below = x[b] - cp[b] * below;
                    x[b] = below;
                }
                x.rotate_right(s);
            }
            None => {
                let mut y = 0.0;
                for i in 0..n {
                    let s = if i == 0 { 0.0 } else { lower[i] };
                    y = (rhs[i] - s * y) * inv[i];
                    x[i] = y;
                }
                for i in (0..n - 1).rev() {
                    x[i] -= cp[i] * x[i + 1];
                }
                let (bg, inv_sm) = self.corner;
                let fact = (x[0] + bg * x[n - 1]) * inv_sm;
                for (xi, zi) in x.iter_mut().zip(&self.z) {
                    *xi -= fact * zi;
                }
            }
        }
    }
}

/// Fills the rows of the exact Newton Jacobian of the position projection, with `d` the links
/// of the iterate and `a` the old ones: `−4(w_k + w_{k+1}) d_k·a_k` on the diagonal,
/// `4w_k d_k·a_{k−1}` and `4w_{k+1} d_k·a_{k+1}` beside it, and identity rows for the dropped
/// links. (With `d = a` and the opposite sign these are the rows of the symmetric `J W Jᵀ`,
/// which [`assemble_symmetric`] fills.)
fn assemble<W: InvMass>([sub, diag, sup]: [&mut [f64]; 3], d: &[V3], a: &[V3], w: W) {
    let n = d.len();
    if n == 0 {
        return;
    }
    let a = &a[..n];
    let s4 = -4.0;
    // The old links k − 1, k, k + 1 of row k, carried along.
    let (mut am, mut ak) = (a[n - 1], a[0]);
    let rows = sub.iter_mut().zip(diag.iter_mut()).zip(sup.iter_mut());
    for (k, (((sk, dk), uk), &lk)) in rows.zip(d).enumerate() {
        let kp = next(k, n);
        let ap = a[kp];
        if let Some(ws) = w.link(k, kp) {
            *dk = s4 * ws * dot(lk, ak);
            *sk = -s4 * w.at(k) * dot(lk, am);
            *uk = -s4 * w.at(kp) * dot(lk, ap);
        } else {
            *dk = 1.0;
            *sk = 0.0;
            *uk = 0.0;
        }
        (am, ak) = (ak, ap);
    }
}

/// The rows of the symmetric `J W Jᵀ` at the links `l`: `4(w_k + w_{k+1})|Δ_k|²` on the
/// diagonal, `−4w_kΔ_k·Δ_{k−1}` and `−4w_{k+1}Δ_k·Δ_{k+1}` beside it, identity rows for the
/// dropped links. Row k's `Δ_k·Δ_{k−1}` is row k − 1's `Δ_{k−1}·Δ_k`, so each product is
/// formed once.
fn assemble_symmetric<W: InvMass>([sub, diag, sup]: [&mut [f64]; 3], l: &[V3], w: W) {
    let n = l.len();
    if n == 0 {
        return;
    }
    let (sub, diag, sup) = (&mut sub[..n], &mut diag[..n], &mut sup[..n]);
    // `Δ_{k−1}·Δ_k`, carried along.
    let mut below = dot(l[n - 1], l[0]);
    for k in 0..n {
        let kp = next(k, n);
        let lk = l[k];
        let above = dot(lk, l[kp]);
        if let Some(ws) = w.link(k, kp) {
            diag[k] = 4.0 * ws * dot(lk, lk);
            sub[k] = -4.0 * w.at(k) * below;
            sup[k] = -4.0 * w.at(kp) * above;
        } else {
            diag[k] = 1.0;
            sub[k] = 0.0;
            sup[k] = 0.0;
        }
        below = above;
    }
}

/// `dst[i] = src[(s + i) mod n]`: `src` in the order of a sweep that starts at row `s`.
fn rotate_into(dst: &mut [f64], src: &[f64], s: usize) {
    let n = src.len();
    dst[..n - s].copy_from_slice(&src[s..]);
    dst[n - s..n].copy_from_slice(&src[..s]);
}

/// Calls `f(k, k − 1, k + 1)` (indices mod n) for `k = 0 … n − 1`, the two ends peeled off so
/// that the loop body has neither a division nor a branch for the wrap-around.
#[inline(always)]
pub(crate) fn for_each_cyclic(n: usize, mut f: impl FnMut(usize, usize, usize)) {
    match n {
        0 => {}
        1 => f(0, 0, 0),
        _ => {
            f(0, n - 1, 1);
            for k in 1..n - 1 {
                f(k, k - 1, k + 1);
            }
            f(n - 1, n - 2, 0);
        }
    }
}

/// `k + 1 (mod n)` and `k − 1 (mod n)` without a division.
#[inline]
pub(crate) fn next(k: usize, n: usize) -> usize {
    if k + 1 == n {
        0
    } else {
        k + 1
    }
}

#[inline]
pub(crate) fn prev(k: usize, n: usize) -> usize {
    if k == 0 {
        n - 1
    } else {
        k - 1
    }
}

/// Applies the multiplier increment `x` along the gradients of the links `old`:
/// `R_i −= 2w_i(x_{i−1}D_{i−1} − x_iD_i)` (positions, or velocities in the velocity projection).
fn correct_positions<W: InvMass>(pos: &mut [V3], old: &[V3], w: W, x: &[f64]) {
    let n = pos.len();
    if n == 0 {
        return;
    }
    let (old, x) = (&old[..n], &x[..n]);
    // Link i − 1 of node i, carried over from the previous node.
    let (mut lm, mut xm) = (old[n - 1], x[n - 1]);
    for (i, ((p, &li), &xi)) in pos.iter_mut().zip(old).zip(x).enumerate() {
        let wi = 2.0 * w.at(i);
        let (a, b) = (wi * xm, wi * xi);
        for c in 0..3 {
            p[c] -= a * lm[c] - b * li[c];
        }
        (lm, xm) = (li, xi);
    }
}

/// Solves the cyclic tridiagonal system with `sub[i]` at `(i, i−1)`, `diag[i]`, `sup[i]` at
/// `(i, i+1)` (indices mod n) into `x` (the open case when a row decouples, else Thomas with
/// the Sherman–Morrison corner correction).
#[cfg(test)]
fn solve_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64], x: &mut [f64]) {
    let mut t = Tridiagonal::new(diag.len());
    t.factor(sub, diag, sup);
    t.solve(rhs, x);
}

/// Nonlinear Gauss–Seidel sweeps over the links (SHAKE node by node): each link with a free end
/// is put to the length `l0` by moving its ends along it, in proportion to their inverse masses.
/// Used only to precondition an initial configuration whose local length defects are too large
/// for the Newton projection (a defect of a fraction of `ℓ0` at large N).
pub(crate) fn relax_links<W: InvMass>(pos: &mut [V3], w: W, l0: f64, sweeps: usize) {
    let n = pos.len();
    for _ in 0..sweeps {
        for k in 0..n {
            let kp = (k + 1) % n;
            let Some(ws) = w.link(k, kp) else {
                continue;
            };
            let d = sub(pos[kp], pos[k]);
            let len = dot(d, d).sqrt();
            let corr = (len - l0) / (len * ws);
            let (a, b) = (w.at(k) * corr, w.at(kp) * corr);
            for c in 0..3 {
                pos[k][c] += a * d[c];
                pos[kp][c] -= b * d[c];
            }
        }
    }
}

/// The initial projection: [`LinkSolver::project_positions_checked`] with the gradients of the
/// configuration itself; if the Newton iteration fails from `pos`, it is retried after
/// [`relax_links`] sweeps (more each time).
pub(crate) fn project_initial<W: InvMass>(
    solver: &mut LinkSolver,
    pos: &mut [V3],
    w: W,
    l0sq: f64,
    tol: f64,
) -> Result<usize, DynamicsError> {
    let n = pos.len();
    let start = pos.to_vec();
    let mut old = vec![[0.0; 3]; n];
    let mut result = Ok(0);
    for sweeps in [0, 200, 2000, 20000] {
        pos.copy_from_slice(&start);
        relax_links(pos, w, l0sq.sqrt(), sweeps);
        links(pos, &mut old);
        result =
            solver.project_positions_checked(pos, &old, w, l0sq, tol, 50, 0.0, NewtonStart::Zero);
        if result.is_ok() {
            return result;
        }
    }
    result
}

/// Fills `links[k] = R_{k+1} − R_k`.
pub(crate) fn links(pos: &[V3], links: &mut [V3]) {
    let n = pos.len();
    for k in 0..n - 1 {
        links[k] = sub(pos[k + 1], pos[k]);
    }
    links[n - 1] = sub(pos[0], pos[n - 1]);
}

/// `max_k |c_k| / ℓ0²`.
pub(crate) fn residual(pos: &[V3], l0sq: f64) -> f64 {
    let n = pos.len();
    (0..n)
        .map(|k| {
            let d = sub(pos[(k + 1) % n], pos[k]);
            (dot(d, d) - l0sq).abs()
        })
        .fold(0.0, f64::max)
        / l0sq
}

impl LinkSolver {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            sub: vec![0.0; n],
            diag: vec![0.0; n],
            sup: vec![0.0; n],
            rhs: vec![0.0; n],
            x: vec![0.0; n],
            lambda: vec![0.0; n],
            symmetric: Tridiagonal::new(n),
            sym_links: vec![[0.0; 3]; n],
            sym_w: vec![0.0; n],
            sym_valid: false,
            trial: vec![[0.0; 3]; n],
            exact: Tridiagonal::new(n),
        }
    }

    /// The last multipliers found (`λ` of the position solve or `η` of the velocity solve).
    pub(crate) fn multipliers(&self) -> &[f64] {
        &self.lambda
    }

    /// Makes `self.symmetric` the factorisation of `J W Jᵀ` at the links `l` (entries
    /// `4(w_k + w_{k+1})|Δ_k|²`, `−4w_kΔ_k·Δ_{k−1}`, `−4w_{k+1}Δ_k·Δ_{k+1}`; identity rows for
    /// dropped links), unless it already is.
    fn ensure_symmetric<W: InvMass>(&mut self, l: &[V3], w: W) {
        let n = l.len();
        let same = self.sym_valid
            && self.sym_links.as_slice() == l
            && (0..n).all(|i| self.sym_w[i] == w.at(i));
        if same {
            return;
        }
        assemble_symmetric([&mut self.sub, &mut self.diag, &mut self.sup], l, w);
        self.symmetric.factor(&self.sub, &self.diag, &self.sup);
        self.sym_links.copy_from_slice(l);
        for i in 0..n {
            self.sym_w[i] = w.at(i);
        }
        self.sym_valid = true;
    }

    /// Solves `J W Jᵀ μ = b`, the symmetric link matrix of the links `l`, where `fill` writes
    /// `b_k` for every link `k` into its argument (then set to 0 for dropped links). The result
    /// is in `self.multipliers()`.
    pub(crate) fn solve_symmetric<W: InvMass>(
        &mut self,
        l: &[V3],
        w: W,
        fill: impl FnOnce(&mut [f64]),
    ) {
        self.solve_symmetric_with(l, w, false, fill);
    }

    /// [`LinkSolver::solve_symmetric`]; with `factorised` the caller vouches that the last
    /// factorisation is that of `l` and `w` (the comparison is then made in debug builds only).
    pub(crate) fn solve_symmetric_with<W: InvMass>(
        &mut self,
        l: &[V3],
        w: W,
        factorised: bool,
        fill: impl FnOnce(&mut [f64]),
    ) {
        let n = l.len();
        if factorised {
            debug_assert!(
                self.sym_valid
                    && self.sym_links.as_slice() == l
                    && (0..n).all(|i| self.sym_w[i] == w.at(i))
            );
        } else {
            self.ensure_symmetric(l, w);
        }
        let b = &mut self.rhs[..n];
        fill(b);
        for_each_cyclic(n, |k, _, kp| {
            if w.link(k, kp).is_none() {
                b[k] = 0.0;
            }
        });
        self.symmetric.solve(&self.rhs, &mut self.x);
        self.lambda.copy_from_slice(&self.x);
    }

    /// [`LinkSolver::project_positions`], failing with [`DynamicsError::ConstraintSolve`] (at
    /// time `time`, s) unless the relative residual ends below `tol` or
    /// [`PROJECTION_TOLERANCE`], whichever is larger.
    /// Returns the Newton iterations done. [`NewtonStart::Applied`] starts Newton from the
    /// multipliers `initial` times `scale`, which the caller has applied already: the rig
    /// passes the index-1 multipliers `μ` of the step's start (kg/s²) and `Δt²/2`, since
    /// RATTLE's `λ = (Δt²/2)μ + O(Δt³)`, and folds them into its kick; this saves iterations.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn project_positions_checked<W: InvMass>(
        &mut self,
        pos: &mut [V3],
        old: &[V3],
        w: W,
        l0sq: f64,
        tol: f64,
        max_iter: usize,
        time: f64,
        start: NewtonStart<'_>,
    ) -> Result<usize, DynamicsError> {
        let (iterations, residual) =
            self.project_positions(pos, old, w, l0sq, tol, max_iter, start);
        // Rejects NaN and infinity as well.
        if residual < PROJECTION_TOLERANCE.max(tol) {
            Ok(iterations)
        } else {
            Err(DynamicsError::ConstraintSolve {
                time,
                residual,
                iterations,
            })
        }
    }

    /// Position projection (SHAKE/RATTLE first stage): finds `λ` with
    /// `c(R̃ − W J(q_old)ᵀλ) = 0` by Newton's method, the Jacobian being cyclic tridiagonal.
    /// `pos` holds `R̃` on entry and the projected positions on exit; `old` are the links `Δ_k`
    /// of the configuration whose constraint gradients are used. Returns
    /// `(iterations, residual)`, the residual over the links that are not dropped; the
    /// multipliers are in `self.multipliers()` (units kg·m⁻²·m² = kg: `λ = (Δt²/2) μ`).
    ///
    /// The exact Jacobian is refactorised at every iteration. (A simplified Newton method with
    /// the symmetric matrix at `old`, or with the first Jacobian, was tried and contracts only
    /// by 0.01–0.1 per iteration: the uniform-tension mode of the link matrix has an eigenvalue
    /// `~(2π/N)²` times the largest, so the drift of the link angles in one step perturbs it
    /// at first order.)
    #[allow(clippy::too_many_arguments)]
    fn project_positions<W: InvMass>(
        &mut self,
        pos: &mut [V3],
        old: &[V3],
        w: W,
        l0sq: f64,
        tol: f64,
        max_iter: usize,
        start: NewtonStart<'_>,
    ) -> (usize, f64) {
        let n = pos.len();
        match start {
            NewtonStart::Applied(initial, scale) => {
                // The caller has moved the positions by these multipliers already, so they must
                // be counted in full.
                assert_eq!(initial.len(), n, "one multiplier per link");
                for (l, m) in self.lambda.iter_mut().zip(initial) {
                    *l = scale * m;
                }
            }
            NewtonStart::Zero => self.lambda.iter_mut().for_each(|l| *l = 0.0),
        }
        let mut iterations = 0;
        let mut previous = f64::INFINITY;
        // Links of the current iterate; pos is updated in place by the accumulated correction.
        loop {
            // The links of the current iterate and their residuals, in one pass.
            let mut worst = 0.0_f64;
            let (trial, rhs) = (&mut self.trial[..n], &mut self.rhs[..n]);
            for_each_cyclic(n, |k, _, kp| {
                let d = sub(pos[kp], pos[k]);
                trial[k] = d;
                if w.link(k, kp).is_none() {
                    rhs[k] = 0.0;
                    return;
                }
                let c = dot(d, d) - l0sq;
                worst = worst.max(c.abs());
                rhs[k] = -c;
            });
            let res = worst / l0sq;
            // Converged, or stagnated at round-off (no more progress below 1e-11).
            if res < tol || iterations >= max_iter || (res < 1e-11 && res > 0.25 * previous) {
                return (iterations, res);
            }
            previous = res;
            // dc_k/dλ_j = 2Δ'_k · dΔ'_k/dλ_j, dΔ'_k/dλ_k = −2(w_k + w_{k+1})D_k,
            // dΔ'_k/dλ_{k−1} = 2w_kD_{k−1}, dΔ'_k/dλ_{k+1} = 2w_{k+1}D_{k+1}.
            assemble(
                [&mut self.sub, &mut self.diag, &mut self.sup],
                &self.trial,
                old,
                w,
            );
            self.exact.factor(&self.sub, &self.diag, &self.sup);
            self.exact.solve(&self.rhs, &mut self.x);
            correct_positions(pos, old, w, &self.x);
            for (l, x) in self.lambda.iter_mut().zip(&self.x) {
                *l += x;
            }
            iterations += 1;
        }
    }

    /// `v ← v − scale·W J(q_old)ᵀ(λ − λ0)` with the multipliers `λ` of the last solve, the
    /// links `old` they were found for and `λ0 = applied.1 · applied.0` the part of them already
    /// applied to the velocities: with `scale = 1/Δt` after a position projection, the velocity
    /// that carries the drift to the projected positions.
    pub(crate) fn correct_velocities<W: InvMass>(
        &mut self,
        vel: &mut [V3],
        old: &[V3],
        w: W,
        scale: f64,
        applied: (&[f64], f64),
    ) {
        let n = vel.len();
        let (initial, k) = applied;
        assert_eq!(initial.len(), n, "one multiplier per link");
        for ((x, l), m) in self.x[..n].iter_mut().zip(&self.lambda).zip(initial) {
            *x = scale * (l - k * m);
        }
        correct_positions(vel, old, w, &self.x);
    }

    /// Velocity projection (RATTLE second stage): `v ← v − W J(q)ᵀη` with `J(q)v = 0`, where
    /// `l` are the links `Δ_k` of `q`. Linear: one symmetric link solve. The multipliers `η`
    /// (kg, `η = (Δt/2)μ` in a RATTLE step) are in `self.multipliers()`.
    pub(crate) fn project_velocities<W: InvMass>(&mut self, vel: &mut [V3], l: &[V3], w: W) {
        let n = l.len();
        let v = &vel[..n];
        self.solve_symmetric(l, w, |b| {
            // b_k = 2Δ_k·(v_{k+1} − v_k), with v_{k+1} carried along.
            let mut vp = v[0];
            for (k, (bk, lk)) in b.iter_mut().zip(l).enumerate().rev() {
                let vk = v[k];
                *bk = 2.0 * dot(*lk, sub(vp, vk));
                vp = vk;
            }
        });
        correct_positions(&mut vel[..n], l, w, &self.x);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cyclic_solver_matches_dense_product() {
        let n = 9;
        let sub: Vec<f64> = (0..n).map(|i| 0.3 + 0.01 * i as f64).collect();
        let sup: Vec<f64> = (0..n).map(|i| -0.2 + 0.02 * i as f64).collect();
        let diag: Vec<f64> = (0..n).map(|i| 2.0 + 0.1 * i as f64).collect();
        let xs: Vec<f64> = (0..n).map(|i| (i as f64).sin() + 0.5).collect();
        let rhs: Vec<f64> = (0..n)
            .map(|i| sub[i] * xs[(i + n - 1) % n] + diag[i] * xs[i] + sup[i] * xs[(i + 1) % n])
            .collect();
        let mut x = vec![0.0; n];
        solve_tridiagonal(&sub, &diag, &sup, &rhs, &mut x);
        for i in 0..n {
            assert!((x[i] - xs[i]).abs() < 1e-13, "{i}: {} vs {}", x[i], xs[i]);
        }
    }

    #[test]
    fn twisted_open_solver_matches_the_product_at_every_size_and_opening() {
        // Both parities of n (the twisted sweep meets at a middle row, with one extra bottom
        // row for even n) and every row at which the matrix opens.
        for n in 1..=12 {
            for s in 0..n {
                let mut sub: Vec<f64> = (0..n).map(|i| 0.3 + 0.07 * i as f64).collect();
                let mut sup: Vec<f64> = (0..n).map(|i| -0.4 + 0.05 * i as f64).collect();
                sub[s] = 0.0;
                sup[prev(s, n)] = 0.0;
                let diag: Vec<f64> = (0..n).map(|i| 2.5 + 0.3 * (i as f64).sin()).collect();
                let xs: Vec<f64> = (0..n).map(|i| (1.7 * i as f64).cos() + 0.1).collect();
                let rhs: Vec<f64> = (0..n)
                    .map(|i| {
                        let (im, ip) = (prev(i, n), next(i, n));
                        let (a, c) = if n == 1 { (0.0, 0.0) } else { (sub[i], sup[i]) };
                        a * xs[im] + diag[i] * xs[i] + c * xs[ip]
                    })
                    .collect();
                let mut t = Tridiagonal::new(n);
                t.factor_from(Some(s), &sub, &diag, &sup);
                let mut x = vec![0.0; n];
                t.solve(&rhs, &mut x);
                for i in 0..n {
                    assert!((x[i] - xs[i]).abs() < 1e-13, "n {n}, s {s}, {i}: {}", x[i]);
                }
            }
        }
    }

    #[test]
    fn open_solver_matches_dense_product_and_the_cyclic_one() {
        // Open between links 3 and 4 (a stuck node there): both solvers must agree.
        let n = 9;
        let mut sub: Vec<f64> = (0..n).map(|i| 0.3 + 0.01 * i as f64).collect();
        let mut sup: Vec<f64> = (0..n).map(|i| -0.2 + 0.02 * i as f64).collect();
        sub[4] = 0.0;
        sup[3] = 0.0;
        let diag: Vec<f64> = (0..n).map(|i| 2.0 + 0.1 * i as f64).collect();
        let xs: Vec<f64> = (0..n).map(|i| (i as f64).cos() - 0.2).collect();
        let rhs: Vec<f64> = (0..n)
            .map(|i| sub[i] * xs[(i + n - 1) % n] + diag[i] * xs[i] + sup[i] * xs[(i + 1) % n])
            .collect();
        let mut open = Tridiagonal::new(n);
        open.factor(&sub, &diag, &sup);
        assert_eq!(open.start, Some(4));
        let mut x = vec![0.0; n];
        open.solve(&rhs, &mut x);
        let mut cyclic = Tridiagonal::new(n);
        cyclic.factor_from(None, &sub, &diag, &sup);
        let mut y = vec![0.0; n];
        cyclic.solve(&rhs, &mut y);
        for i in 0..n {
            assert!((x[i] - xs[i]).abs() < 1e-13, "{i}: {} vs {}", x[i], xs[i]);
            assert!((x[i] - y[i]).abs() < 1e-13);
        }
    }
}
