//! The link constraints of D5.6 and their O(N) solves: `c_k = |R_{k+1} − R_k|² − ℓ0²` on the
//! closed ring of `N` nodes, with per-node inverse masses `w_i` ([`InvMass`]: all `1/m` on the
//! free ring, `0` on the nodes stuck to the ground in the contact case).
//!
//! Convention: link `k` joins nodes `k` and `k + 1 (mod N)`, `Δ_k = R_{k+1} − R_k`, and
//! `(Jᵀλ)_i = 2λ_{i−1}Δ_{i−1} − 2λ_iΔ_i` is the constraint force direction on node `i`.

use super::DynamicsError;

pub(crate) type V3 = [f64; 3];

#[inline]
pub(crate) fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
pub(crate) fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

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

/// Largest relative link-length residual `max_k |c_k| / ℓ0²` a position projection may leave.
pub(crate) const PROJECTION_TOLERANCE: f64 = 1e-10;

/// Scratch space and results of the link solves (no allocation per step). The link matrices
/// are cyclic tridiagonal; with stuck nodes the couplings through them vanish, so the system
/// splits into open chains and dropped links.
#[derive(Debug, Clone)]
pub(crate) struct LinkSolver {
    sub: Vec<f64>,
    diag: Vec<f64>,
    sup: Vec<f64>,
    rhs: Vec<f64>,
    x: Vec<f64>,
    z: Vec<f64>,
    cp: Vec<f64>,
    lambda: Vec<f64>,
    /// Links of the trial configuration.
    trial: Vec<V3>,
}

/// Applies the multiplier increment `x` along the gradients of the links `old`:
/// `R_i −= 2w_i(x_{i−1}D_{i−1} − x_iD_i)` (positions, or velocities in the velocity projection).
fn correct_positions<W: InvMass>(pos: &mut [V3], old: &[V3], w: W, x: &[f64]) {
    let n = pos.len();
    for i in 0..n {
        let im = (i + n - 1) % n;
        let a = 2.0 * w.at(i) * x[im];
        let b = 2.0 * w.at(i) * x[i];
        for c in 0..3 {
            pos[i][c] -= a * old[im][c] - b * old[i][c];
        }
    }
}

/// Solves the cyclic tridiagonal system of [`solve_cyclic`] when it is open at `start`
/// (`sub[start] = 0` and `sup[start − 1] = 0`): a Thomas sweep over `start, start + 1, …` (mod n).
fn solve_open(
    start: usize,
    sub: &[f64],
    diag: &[f64],
    sup: &[f64],
    rhs: &[f64],
    x: &mut [f64],
    cp: &mut [f64],
) {
    let n = diag.len();
    // The sweep order start, start + 1, …, n − 1, 0, …, start − 1, without a modulo per entry.
    let order = (start..n).chain(0..start);
    let mut prev: Option<usize> = None;
    for k in order.clone() {
        match prev {
            None => {
                cp[k] = sup[k] / diag[k];
                x[k] = rhs[k] / diag[k];
            }
            Some(km) => {
                let denom = diag[k] - sub[k] * cp[km];
                cp[k] = sup[k] / denom;
                x[k] = (rhs[k] - sub[k] * x[km]) / denom;
            }
        }
        prev = Some(k);
    }
    // Back substitution; the last row's super-diagonal is the open corner (0).
    let mut next: Option<usize> = None;
    for k in (start..n).chain(0..start).rev() {
        if let Some(kp) = next {
            x[k] -= cp[k] * x[kp];
        }
        next = Some(k);
    }
}

/// Solves the cyclic tridiagonal system with `sub[i]` at `(i, i−1)`, `diag[i]`, `sup[i]` at
/// `(i, i+1)` (indices mod n) by the Thomas algorithm with the Sherman–Morrison corner
/// correction. Overwrites `x`; `z`, `cp` are scratch.
pub(crate) fn solve_cyclic(
    sub: &[f64],
    diag: &[f64],
    sup: &[f64],
    rhs: &[f64],
    x: &mut [f64],
    z: &mut [f64],
    cp: &mut [f64],
) {
    let n = diag.len();
    let alpha = sup[n - 1]; // (n−1, 0)
    let beta = sub[0]; // (0, n−1)
    let gamma = -diag[0];
    // Modified diagonal: b0 − γ, b_{n−1} − αβ/γ. Forward sweep for both right-hand sides
    // (rhs, and u = (γ, 0, …, 0, α)).
    let bb = |i: usize| {
        if i == 0 {
            diag[0] - gamma
        } else if i == n - 1 {
            diag[n - 1] - alpha * beta / gamma
        } else {
            diag[i]
        }
    };
    let mut denom = bb(0);
    cp[0] = sup[0] / denom;
    x[0] = rhs[0] / denom;
    z[0] = gamma / denom;
    for i in 1..n {
        denom = bb(i) - sub[i] * cp[i - 1];
        cp[i] = if i + 1 < n { sup[i] / denom } else { 0.0 };
        let ui = if i == n - 1 { alpha } else { 0.0 };
        x[i] = (rhs[i] - sub[i] * x[i - 1]) / denom;
        z[i] = (ui - sub[i] * z[i - 1]) / denom;
    }
    for i in (0..n - 1).rev() {
        x[i] -= cp[i] * x[i + 1];
        z[i] -= cp[i] * z[i + 1];
    }
    let fact = (x[0] + beta * x[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
    for i in 0..n {
        x[i] -= fact * z[i];
    }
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
        result = solver.project_positions_checked(pos, &old, w, l0sq, tol, 50, 0.0, None);
        if result.is_ok() {
            return result;
        }
    }
    result
}

/// Fills `links[k] = R_{k+1} − R_k`.
pub(crate) fn links(pos: &[V3], links: &mut [V3]) {
    let n = pos.len();
    for k in 0..n {
        links[k] = sub(pos[(k + 1) % n], pos[k]);
    }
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
            z: vec![0.0; n],
            cp: vec![0.0; n],
            lambda: vec![0.0; n],
            trial: vec![[0.0; 3]; n],
        }
    }

    /// The last multipliers found (`λ` of the position solve or `η` of the velocity solve).
    pub(crate) fn multipliers(&self) -> &[f64] {
        &self.lambda
    }

    fn solve(&mut self) {
        // A stuck node (inverse mass 0) decouples its two links: the ring is then open there and
        // a plain Thomas sweep starting at that link solves it, at half the cyclic cost.
        let n = self.diag.len();
        match (0..n).find(|&k| self.sub[k] == 0.0 && self.sup[(k + n - 1) % n] == 0.0) {
            Some(start) => solve_open(
                start,
                &self.sub,
                &self.diag,
                &self.sup,
                &self.rhs,
                &mut self.x,
                &mut self.cp,
            ),
            None => solve_cyclic(
                &self.sub,
                &self.diag,
                &self.sup,
                &self.rhs,
                &mut self.x,
                &mut self.z,
                &mut self.cp,
            ),
        }
    }

    /// Solves `J W Jᵀ μ = rhs(k, k + 1)`, the symmetric link matrix of the links `l` (entries
    /// `4(w_k + w_{k+1})|Δ_k|²`, `−4w_kΔ_k·Δ_{k−1}`, `−4w_{k+1}Δ_k·Δ_{k+1}`; identity rows and
    /// rhs 0 for dropped links). The result is in `self.multipliers()`.
    pub(crate) fn solve_symmetric<W: InvMass>(
        &mut self,
        l: &[V3],
        w: W,
        rhs: impl Fn(usize, usize) -> f64,
    ) {
        let n = l.len();
        for k in 0..n {
            let kp = (k + 1) % n;
            let km = (k + n - 1) % n;
            let Some(ws) = w.link(k, kp) else {
                self.diag[k] = 1.0;
                self.sub[k] = 0.0;
                self.sup[k] = 0.0;
                self.rhs[k] = 0.0;
                continue;
            };
            let d = l[k];
            self.rhs[k] = rhs(k, kp);
            self.diag[k] = 4.0 * ws * dot(d, d);
            self.sub[k] = -4.0 * w.at(k) * dot(d, l[km]);
            self.sup[k] = -4.0 * w.at(kp) * dot(d, l[kp]);
        }
        self.solve();
        self.lambda.copy_from_slice(&self.x);
    }

    /// [`LinkSolver::project_positions`], failing with [`DynamicsError::ConstraintSolve`] (at
    /// time `time`, s) unless the relative residual ends below [`PROJECTION_TOLERANCE`].
    /// Returns the Newton iterations done. `warm = Some((initial, scale))` starts Newton from
    /// the multipliers `initial` (those of the previous projection, kg) times `scale` (e.g.
    /// `(Δt/Δt_prev)²`, since `λ = (Δt²/2)μ`) instead of zero: they change little from step to
    /// step, so this saves iterations.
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
        warm: Option<(&[f64], f64)>,
    ) -> Result<usize, DynamicsError> {
        let (iterations, residual) = self.project_positions(pos, old, w, l0sq, tol, max_iter, warm);
        // Rejects NaN and infinity as well.
        if residual < PROJECTION_TOLERANCE {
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
    #[allow(clippy::too_many_arguments)]
    fn project_positions<W: InvMass>(
        &mut self,
        pos: &mut [V3],
        old: &[V3],
        w: W,
        l0sq: f64,
        tol: f64,
        max_iter: usize,
        warm: Option<(&[f64], f64)>,
    ) -> (usize, f64) {
        let n = pos.len();
        match warm {
            Some((initial, scale)) if scale.is_finite() && initial.len() == n => {
                // Start from the scaled previous multipliers (0 on dropped links).
                for k in 0..n {
                    self.x[k] = if w.link(k, (k + 1) % n).is_some() {
                        scale * initial[k]
                    } else {
                        0.0
                    };
                }
                correct_positions(pos, old, w, &self.x);
                self.lambda.copy_from_slice(&self.x);
            }
            _ => self.lambda.iter_mut().for_each(|l| *l = 0.0),
        }
        let mut iterations = 0;
        let mut previous = f64::INFINITY;
        // Links of the current iterate; pos is updated in place by the accumulated correction.
        loop {
            links(pos, &mut self.trial);
            let mut worst = 0.0_f64;
            for k in 0..n {
                if w.link(k, (k + 1) % n).is_none() {
                    self.rhs[k] = 0.0;
                    continue;
                }
                let d = self.trial[k];
                let c = dot(d, d) - l0sq;
                worst = worst.max(c.abs());
                self.rhs[k] = -c;
            }
            let res = worst / l0sq;
            // Converged, or stagnated at round-off (no more progress below 1e-11).
            if res < tol || iterations >= max_iter || (res < 1e-11 && res > 0.25 * previous) {
                return (iterations, res);
            }
            previous = res;
            // dc_k/dλ_j = 2Δ'_k · dΔ'_k/dλ_j, dΔ'_k/dλ_k = −2(w_k + w_{k+1})D_k,
            // dΔ'_k/dλ_{k−1} = 2w_kD_{k−1}, dΔ'_k/dλ_{k+1} = 2w_{k+1}D_{k+1}.
            for k in 0..n {
                let km = (k + n - 1) % n;
                let kp = (k + 1) % n;
                let Some(ws) = w.link(k, kp) else {
                    self.diag[k] = 1.0;
                    self.sub[k] = 0.0;
                    self.sup[k] = 0.0;
                    continue;
                };
                let d = self.trial[k];
                self.diag[k] = -4.0 * ws * dot(d, old[k]);
                self.sub[k] = 4.0 * w.at(k) * dot(d, old[km]);
                self.sup[k] = 4.0 * w.at(kp) * dot(d, old[kp]);
            }
            self.solve();
            correct_positions(pos, old, w, &self.x);
            for (l, x) in self.lambda.iter_mut().zip(&self.x) {
                *l += x;
            }
            iterations += 1;
        }
    }

    /// Velocity projection (RATTLE second stage): `v ← v − W J(q)ᵀη` with `J(q)v = 0`, where
    /// `l` are the links `Δ_k` of `q`. Linear: one symmetric link solve. The multipliers `η`
    /// (kg, `η = (Δt/2)μ` in a RATTLE step) are in `self.multipliers()`.
    pub(crate) fn project_velocities<W: InvMass>(&mut self, vel: &mut [V3], l: &[V3], w: W) {
        let n = l.len();
        let v = &vel[..n];
        self.solve_symmetric(l, w, |k, kp| 2.0 * dot(l[k], sub(v[kp], v[k])));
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
        let (mut x, mut z, mut cp) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        solve_cyclic(&sub, &diag, &sup, &rhs, &mut x, &mut z, &mut cp);
        for i in 0..n {
            assert!((x[i] - xs[i]).abs() < 1e-13, "{i}: {} vs {}", x[i], xs[i]);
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
        let (mut x, mut z, mut cp) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        solve_open(4, &sub, &diag, &sup, &rhs, &mut x, &mut cp);
        let mut y = vec![0.0; n];
        solve_cyclic(&sub, &diag, &sup, &rhs, &mut y, &mut z, &mut cp);
        for i in 0..n {
            assert!((x[i] - xs[i]).abs() < 1e-13, "{i}: {} vs {}", x[i], xs[i]);
            assert!((x[i] - y[i]).abs() < 1e-13);
        }
    }
}
