//! Newton's method on the collocation equations of the free arc with its edge and balance rows
//! (D6.7): per element the stage slopes are condensed out (a dense `dm × dm` solve), which leaves
//! a block-bidiagonal recurrence `δy_{i+1} = A_i δy_i + B_i δp + c_i`; with the position rows of
//! both edges it is a banded system solved by banded elimination with partial pivoting, bordered
//! by the five parameter columns and the five border rows (a 5×5 Schur complement).

#![allow(clippy::needless_range_loop)] // index loops over state components and stages are the clearest form here

use super::band::{Band, DenseLu};
use super::edges::{rows, Problem, ROW_SLOTS};
use super::free_arc::{rhs, rhs_value, Arc};

/// Iteration limit of one Newton solve.
const MAX_ITERATIONS: usize = 30;
/// Largest residual (max norm of the dimensionless rows) accepted as converged.
pub(super) const TOLERANCE: f64 = 1e-12;
/// Halvings of the step in the line search.
const MAX_HALVINGS: usize = 10;

/// Why a Newton solve stopped without converging.
#[derive(Debug, Clone)]
pub(super) struct Failure {
    pub(super) reason: String,
    pub(super) residual: f64,
}

/// Every residual of the discrete problem: stage equations and recurrences element by element,
/// then the edge rows (left, right, border).
pub(super) fn residuals(prob: &Problem, arc: &Arc) -> Vec<f64> {
    let (lay, sch) = (&arc.layout, &arc.scheme);
    let d = lay.d;
    let p = arc.params();
    let mut out = Vec::with_capacity(lay.len());
    for i in 0..lay.elements {
        let h = arc.mesh[i + 1] - arc.mesh[i];
        let mut next = [0.0; 8];
        next[..d].copy_from_slice(arc.node(i));
        for j in 0..sch.m {
            let y = arc.stage_state(i, j);
            let (f, _) = rhs_value(&prob.model, d, arc.mesh[i] + sch.c[j] * h, &y, &p);
            let o = lay.stage(i, j);
            for k in 0..d {
                out.push(arc.x[o + k] - f[k]);
                next[k] += h * sch.b[j] * arc.x[o + k];
            }
        }
        let y1 = arc.node(i + 1);
        for k in 0..d {
            out.push(y1[k] - next[k]);
        }
    }
    let r = rows::<0>(prob, arc.node(0), arc.node(lay.elements), &p);
    out.extend(r.left.iter().chain(&r.right).chain(&r.border).map(|v| v.v));
    out
}

/// The max norm of every residual of the discrete problem (NaN if any is not finite).
pub(super) fn residual_norm(prob: &Problem, arc: &Arc) -> f64 {
    residuals(prob, arc).iter().fold(0.0_f64, |m, v| {
        if v.is_finite() && m.is_finite() {
            m.max(v.abs())
        } else {
            f64::NAN
        }
    })
}

/// The Newton step `δx` at `arc`, or `None` when a linear system is singular.
pub(super) fn step(prob: &Problem, arc: &Arc) -> Option<Vec<f64>> {
    let (lay, sch) = (&arc.layout, &arc.scheme);
    let (d, m, ne) = (lay.d, sch.m, lay.elements);
    let p = arc.params();
    let dm = d * m;
    let cols = 1 + d + 5;
    // Per element: X = G⁻¹[−R | J | J_p] (dm × cols), A_i, B_i, c_i.
    let mut xs: Vec<Vec<f64>> = Vec::with_capacity(ne);
    let mut recs: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = Vec::with_capacity(ne);
    for i in 0..ne {
        let h = arc.mesh[i + 1] - arc.mesh[i];
        let mut g = vec![0.0; dm * dm];
        let mut b = vec![0.0; dm * cols];
        let mut next = [0.0; 8];
        next[..d].copy_from_slice(arc.node(i));
        for j in 0..m {
            let y = arc.stage_state(i, j);
            let r = rhs(&prob.model, d, arc.mesh[i] + sch.c[j] * h, &y, &p);
            let o = lay.stage(i, j);
            for k in 0..d {
                let row = j * d + k;
                g[row * dm + row] += 1.0;
                for l in 0..m {
                    let hal = h * sch.a[j][l];
                    for q in 0..d {
                        g[row * dm + l * d + q] -= hal * r.jy[k][q];
                    }
                }
                b[row * cols] = -(arc.x[o + k] - r.f[k]);
                for q in 0..d {
                    b[row * cols + 1 + q] = r.jy[k][q];
                }
                for q in 0..5 {
                    b[row * cols + 1 + d + q] = r.jp[k][q];
                }
                next[k] += h * sch.b[j] * arc.x[o + k];
            }
        }
        let lu = DenseLu::new(g, dm)?;
        lu.solve(&mut b, cols);
        let mut a_i = vec![0.0; d * d];
        let mut b_i = vec![0.0; d * 5];
        let mut c_i = vec![0.0; d];
        let y1 = arc.node(i + 1);
        for k in 0..d {
            a_i[k * d + k] = 1.0;
            c_i[k] = -(y1[k] - next[k]);
            for j in 0..m {
                let row = (j * d + k) * cols;
                let hb = h * sch.b[j];
                c_i[k] += hb * b[row];
                for q in 0..d {
                    a_i[k * d + q] += hb * b[row + 1 + q];
                }
                for q in 0..5 {
                    b_i[k * 5 + q] += hb * b[row + 1 + d + q];
                }
            }
        }
        xs.push(b);
        recs.push((a_i, b_i, c_i));
    }
    // Rows at both ends.
    let rr = rows::<ROW_SLOTS>(prob, arc.node(0), arc.node(ne), &p);
    let (nl, nr) = (rr.left.len(), rr.right.len());
    debug_assert_eq!(nl + nr, d);
    let nb = d * (ne + 1);
    let (kl, ku) = (nl + d - 1, 2 * d - 1 - nl);
    let mut band = Band::zeros(nb, kl, ku);
    let mut border = vec![0.0; nb * 5];
    let mut rhs_b = vec![0.0; nb];
    for (row, v) in rr.left.iter().enumerate() {
        for q in 0..d {
            band.set(row, q, v.d[q]);
        }
        for q in 0..5 {
            border[row * 5 + q] = v.d[16 + q];
        }
        rhs_b[row] = -v.v;
    }
    for (i, (a_i, b_i, c_i)) in recs.iter().enumerate() {
        for k in 0..d {
            let row = nl + d * i + k;
            band.set(row, d * (i + 1) + k, 1.0);
            for q in 0..d {
                band.set(row, d * i + q, -a_i[k * d + q]);
            }
            for q in 0..5 {
                border[row * 5 + q] = -b_i[k * 5 + q];
            }
            rhs_b[row] = c_i[k];
        }
    }
    for (k, v) in rr.right.iter().enumerate() {
        let row = nl + d * ne + k;
        for q in 0..d {
            band.set(row, d * ne + q, v.d[8 + q]);
        }
        for q in 0..5 {
            border[row * 5 + q] = v.d[16 + q];
        }
        rhs_b[row] = -v.v;
    }
    if !band.factor() {
        return None;
    }
    band.solve(&mut rhs_b);
    let mut xp = vec![vec![0.0; nb]; 5];
    for (q, col) in xp.iter_mut().enumerate() {
        for row in 0..nb {
            col[row] = border[row * 5 + q];
        }
        band.solve(col);
    }
    // Schur complement on δp: (D − C X_p) δp = r2 − C x0.
    let mut schur = vec![0.0; 25];
    let mut r2 = [0.0; 5];
    for (k, v) in rr.border.iter().enumerate() {
        let c_dot = |vec: &[f64]| -> f64 {
            (0..d)
                .map(|q| v.d[q] * vec[q] + v.d[8 + q] * vec[d * ne + q])
                .sum()
        };
        r2[k] = -v.v - c_dot(&rhs_b);
        for q in 0..5 {
            schur[k * 5 + q] = v.d[16 + q] - c_dot(&xp[q]);
        }
    }
    let lu = DenseLu::new(schur, 5)?;
    lu.solve(&mut r2, 1);
    let mut dx = vec![0.0; lay.len()];
    for row in 0..nb {
        dx[row] = rhs_b[row] - (0..5).map(|q| xp[q][row] * r2[q]).sum::<f64>();
    }
    let po = lay.params();
    dx[po..po + 5].copy_from_slice(&r2);
    for (i, x) in xs.iter().enumerate() {
        let dy: Vec<f64> = dx[lay.node(i)..lay.node(i) + d].to_vec();
        for j in 0..m {
            let o = lay.stage(i, j);
            for k in 0..d {
                let row = (j * d + k) * cols;
                let mut v = x[row];
                for q in 0..d {
                    v += x[row + 1 + q] * dy[q];
                }
                for q in 0..5 {
                    v += x[row + 1 + d + q] * r2[q];
                }
                dx[o + k] = v;
            }
        }
    }
    dx.iter().all(|v| v.is_finite()).then_some(dx)
}

/// Newton's method from `arc` with a backtracking line search; on success `arc` holds the
/// solution and the final residual is returned.
pub(super) fn solve(prob: &Problem, arc: &mut Arc) -> Result<(f64, usize), Failure> {
    let mut res = residual_norm(prob, arc);
    if !res.is_finite() {
        return Err(Failure {
            reason: "the starting state has a non-finite residual".into(),
            residual: res,
        });
    }
    for it in 0..MAX_ITERATIONS {
        if res <= TOLERANCE {
            return Ok((res, it));
        }
        let dx = step(prob, arc).ok_or_else(|| Failure {
            reason: "the Newton system is singular".into(),
            residual: res,
        })?;
        let x0 = arc.x.clone();
        let mut lambda = 1.0;
        let mut accepted = false;
        for _ in 0..=MAX_HALVINGS {
            for (k, v) in arc.x.iter_mut().enumerate() {
                *v = x0[k] + lambda * dx[k];
            }
            let r = residual_norm(prob, arc);
            if r.is_finite() && r < res * (1.0 - 1e-4 * lambda) || (r.is_finite() && r <= TOLERANCE)
            {
                res = r;
                accepted = true;
                break;
            }
            lambda *= 0.5;
        }
        if !accepted {
            arc.x = x0;
            if res <= 1e3 * TOLERANCE {
                return Ok((res, it));
            }
            return Err(Failure {
                reason: "the line search found no decrease of the residual".into(),
                residual: res,
            });
        }
    }
    if res <= TOLERANCE {
        return Ok((res, MAX_ITERATIONS));
    }
    Err(Failure {
        reason: format!("Newton's method did not converge in {MAX_ITERATIONS} iterations"),
        residual: res,
    })
}
