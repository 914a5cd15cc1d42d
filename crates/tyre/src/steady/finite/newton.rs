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
    max_norm(&residuals(prob, arc))
}

/// The max norm of `res` (NaN if any entry is not finite).
fn max_norm(res: &[f64]) -> f64 {
    res.iter().fold(0.0_f64, |m, v| {
        if v.is_finite() && m.is_finite() {
            m.max(v.abs())
        } else {
            f64::NAN
        }
    })
}

/// The factored Newton matrix at one state: per element the stage system's LU and the
/// condensed columns `G⁻¹[J | J_p]`, the factored band, the band's solutions for the border
/// columns, the border rows' derivatives and the Schur complement (D6.7).
pub(super) struct Factored {
    elements: Vec<(DenseLu, Vec<f64>)>,
    band: Band,
    xp: Vec<Vec<f64>>,
    border: Vec<[f64; ROW_SLOTS]>,
    schur: DenseLu,
    left: usize,
}

/// Factors the Newton matrix at `arc`, or `None` when a block is singular.
pub(super) fn factor(prob: &Problem, arc: &Arc) -> Option<Factored> {
    let (lay, sch) = (&arc.layout, &arc.scheme);
    let (d, m, ne) = (lay.d, sch.m, lay.elements);
    let p = arc.params();
    let dm = d * m;
    let cols = d + 5;
    let mut elements = Vec::with_capacity(ne);
    let mut recs: Vec<(Vec<f64>, Vec<f64>)> = Vec::with_capacity(ne);
    for i in 0..ne {
        let h = arc.mesh[i + 1] - arc.mesh[i];
        let mut g = vec![0.0; dm * dm];
        let mut b = vec![0.0; dm * cols];
        for j in 0..m {
            let y = arc.stage_state(i, j);
            let r = rhs(&prob.model, d, arc.mesh[i] + sch.c[j] * h, &y, &p);
            for k in 0..d {
                let row = j * d + k;
                g[row * dm + row] += 1.0;
                for l in 0..m {
                    let hal = h * sch.a[j][l];
                    for q in 0..d {
                        g[row * dm + l * d + q] -= hal * r.jy[k][q];
                    }
                }
                for q in 0..d {
                    b[row * cols + q] = r.jy[k][q];
                }
                for q in 0..5 {
                    b[row * cols + d + q] = r.jp[k][q];
                }
            }
        }
        let lu = DenseLu::new(g, dm)?;
        lu.solve(&mut b, cols);
        let mut a_i = vec![0.0; d * d];
        let mut b_i = vec![0.0; d * 5];
        for k in 0..d {
            a_i[k * d + k] = 1.0;
            for j in 0..m {
                let row = (j * d + k) * cols;
                let hb = h * sch.b[j];
                for q in 0..d {
                    a_i[k * d + q] += hb * b[row + q];
                }
                for q in 0..5 {
                    b_i[k * 5 + q] += hb * b[row + d + q];
                }
            }
        }
        elements.push((lu, b));
        recs.push((a_i, b_i));
    }
    let rr = rows::<ROW_SLOTS>(prob, arc.node(0), arc.node(ne), &p);
    let (nl, nr) = (rr.left.len(), rr.right.len());
    debug_assert_eq!(nl + nr, d);
    let nb = d * (ne + 1);
    let (kl, ku) = (nl + d - 1, 2 * d - 1 - nl);
    let mut band = Band::zeros(nb, kl, ku);
    let mut xp = vec![vec![0.0; nb]; 5];
    for (row, v) in rr.left.iter().enumerate() {
        for q in 0..d {
            band.set(row, q, v.d[q]);
        }
        for (k, col) in xp.iter_mut().enumerate() {
            col[row] = v.d[16 + k];
        }
    }
    for (i, (a_i, b_i)) in recs.iter().enumerate() {
        for k in 0..d {
            let row = nl + d * i + k;
            band.set(row, d * (i + 1) + k, 1.0);
            for q in 0..d {
                band.set(row, d * i + q, -a_i[k * d + q]);
            }
            for (q, col) in xp.iter_mut().enumerate() {
                col[row] = -b_i[k * 5 + q];
            }
        }
    }
    for (k, v) in rr.right.iter().enumerate() {
        let row = nl + d * ne + k;
        for q in 0..d {
            band.set(row, d * ne + q, v.d[8 + q]);
        }
        for (q, col) in xp.iter_mut().enumerate() {
            col[row] = v.d[16 + q];
        }
    }
    if !band.factor() {
        return None;
    }
    for col in xp.iter_mut() {
        band.solve(col);
    }
    let border: Vec<[f64; ROW_SLOTS]> = rr.border.iter().map(|v| v.d).collect();
    let schur = schur_complement(&border, &xp, d, ne)?;
    Some(Factored {
        elements,
        band,
        xp,
        border,
        schur,
        left: nl,
    })
}

/// Replaces the border rows of `fac` (factored at `arc`) by those of `prob`, which differs from
/// the factored problem in its border rows alone (another closure): the band is kept and only
/// the 5×5 Schur complement is formed again. `None` when it is singular.
pub(super) fn replace_border(prob: &Problem, arc: &Arc, fac: &mut Factored) -> Option<()> {
    let (d, ne) = (arc.layout.d, arc.layout.elements);
    let rr = rows::<ROW_SLOTS>(prob, arc.node(0), arc.node(ne), &arc.params());
    let border: Vec<[f64; ROW_SLOTS]> = rr.border.iter().map(|v| v.d).collect();
    fac.schur = schur_complement(&border, &fac.xp, d, ne)?;
    fac.border = border;
    Some(())
}

/// The factored Schur complement `∂b/∂p − ∂b/∂y · X_p` of the border rows `b` (D6.7).
fn schur_complement(
    border: &[[f64; ROW_SLOTS]],
    xp: &[Vec<f64>],
    d: usize,
    ne: usize,
) -> Option<DenseLu> {
    let c_dot = |dv: &[f64; ROW_SLOTS], vec: &[f64]| -> f64 {
        (0..d)
            .map(|q| dv[q] * vec[q] + dv[8 + q] * vec[d * ne + q])
            .sum()
    };
    let mut schur = vec![0.0; 25];
    for (k, dv) in border.iter().enumerate() {
        for q in 0..5 {
            schur[k * 5 + q] = dv[16 + q] - c_dot(dv, &xp[q]);
        }
    }
    DenseLu::new(schur, 5)
}

/// The step `δx` for the residuals at `arc` with the Newton matrix `fac` (of `arc` itself:
/// Newton's step; of an earlier state: the simplified Newton step).
#[cfg(test)]
pub(super) fn apply(prob: &Problem, arc: &Arc, fac: &Factored) -> Option<Vec<f64>> {
    solve_residual(arc, fac, &residuals(prob, arc))
}

/// `δx = −J⁻¹ res` with the factored Newton matrix `fac`, for a vector `res` in the layout of
/// [`residuals`] (per element the stage rows, then the node rows; then the edge rows).
pub(super) fn solve_residual(arc: &Arc, fac: &Factored, res: &[f64]) -> Option<Vec<f64>> {
    let (lay, sch) = (&arc.layout, &arc.scheme);
    let (d, m, ne) = (lay.d, sch.m, lay.elements);
    let dm = d * m;
    let cols = d + 5;
    let nb = d * (ne + 1);
    let nl = fac.left;
    let mut rhs_b = vec![0.0; nb];
    let mut x0s: Vec<Vec<f64>> = Vec::with_capacity(ne);
    for i in 0..ne {
        let h = arc.mesh[i + 1] - arc.mesh[i];
        let block = &res[i * (dm + d)..(i + 1) * (dm + d)];
        let mut x0: Vec<f64> = block[..dm].iter().map(|v| -v).collect();
        fac.elements[i].0.solve(&mut x0, 1);
        for k in 0..d {
            let mut c = -block[dm + k];
            for j in 0..m {
                c += h * sch.b[j] * x0[j * d + k];
            }
            rhs_b[nl + d * i + k] = c;
        }
        x0s.push(x0);
    }
    let edge = &res[ne * (dm + d)..];
    let (left, rest) = edge.split_at(nl);
    let (right, border) = rest.split_at(d - nl);
    for (row, v) in left.iter().enumerate() {
        rhs_b[row] = -v;
    }
    for (k, v) in right.iter().enumerate() {
        rhs_b[nl + d * ne + k] = -v;
    }
    fac.band.solve(&mut rhs_b);
    let mut r2 = [0.0; 5];
    for (k, (dv, v)) in fac.border.iter().zip(border).enumerate() {
        let c_dot: f64 = (0..d)
            .map(|q| dv[q] * rhs_b[q] + dv[8 + q] * rhs_b[d * ne + q])
            .sum();
        r2[k] = -v - c_dot;
    }
    fac.schur.solve(&mut r2, 1);
    let mut dx = vec![0.0; lay.len()];
    for row in 0..nb {
        dx[row] = rhs_b[row] - (0..5).map(|q| fac.xp[q][row] * r2[q]).sum::<f64>();
    }
    let po = lay.params();
    dx[po..po + 5].copy_from_slice(&r2);
    for (i, ((_, x), x0)) in fac.elements.iter().zip(&x0s).enumerate() {
        let dy: Vec<f64> = dx[lay.node(i)..lay.node(i) + d].to_vec();
        for j in 0..m {
            let o = lay.stage(i, j);
            for k in 0..d {
                let row = (j * d + k) * cols;
                let mut v = x0[j * d + k];
                for q in 0..d {
                    v += x[row + q] * dy[q];
                }
                for q in 0..5 {
                    v += x[row + d + q] * r2[q];
                }
                dx[o + k] = v;
            }
        }
    }
    dx.iter().all(|v| v.is_finite()).then_some(dx)
}

/// The Newton step `δx` at `arc`, or `None` when a linear system is singular.
#[cfg(test)]
pub(super) fn step(prob: &Problem, arc: &Arc) -> Option<Vec<f64>> {
    apply(prob, arc, &factor(prob, arc)?)
}

/// Contraction above which a simplified step asks for a fresh Newton matrix.
const REFACTOR_RATIO: f64 = 0.1;

/// Newton's method from `arc` with a backtracking line search; the Newton matrix is kept while
/// the simplified steps contract by at least [`REFACTOR_RATIO`]. On success `arc` holds the
/// solution and the final residual and the iteration count are returned.
pub(super) fn solve(prob: &Problem, arc: &mut Arc) -> Result<(f64, usize), Failure> {
    solve_to(prob, arc, TOLERANCE)
}

/// [`solve`] to the residual `tolerance`.
pub(super) fn solve_to(
    prob: &Problem,
    arc: &mut Arc,
    tolerance: f64,
) -> Result<(f64, usize), Failure> {
    solve_within(prob, arc, tolerance, MAX_ITERATIONS)
}

/// [`solve`] to the residual `tolerance` in at most `max_iterations` iterations.
pub(super) fn solve_within(
    prob: &Problem,
    arc: &mut Arc,
    tolerance: f64,
    max_iterations: usize,
) -> Result<(f64, usize), Failure> {
    // The residual vector of the current state, kept from the line search for the next step.
    let mut res_vec = residuals(prob, arc);
    let mut res = max_norm(&res_vec);
    if !res.is_finite() {
        return Err(Failure {
            reason: "the starting state has a non-finite residual".into(),
            residual: res,
        });
    }
    let singular = |res: f64| Failure {
        reason: "the Newton system is singular".into(),
        residual: res,
    };
    let mut fac: Option<Factored> = None;
    for it in 0..max_iterations {
        if res <= tolerance {
            return Ok((res, it));
        }
        let fresh = fac.is_none();
        if fresh {
            fac = Some(factor(prob, arc).ok_or_else(|| singular(res))?);
        }
        let dx = solve_residual(arc, fac.as_ref().expect("factored"), &res_vec)
            .ok_or_else(|| singular(res))?;
        let x0 = arc.x.clone();
        let mut lambda = 1.0;
        let mut accepted = None;
        for _ in 0..=MAX_HALVINGS {
            for (k, v) in arc.x.iter_mut().enumerate() {
                *v = x0[k] + lambda * dx[k];
            }
            let rv = residuals(prob, arc);
            let r = max_norm(&rv);
            if r.is_finite() && (r < res * (1.0 - 1e-4 * lambda) || r <= tolerance) {
                accepted = Some((r, rv));
                break;
            }
            if !fresh {
                break;
            }
            lambda *= 0.5;
        }
        match accepted {
            Some((r, rv)) => {
                if !fresh && r > REFACTOR_RATIO * res || lambda < 1.0 {
                    fac = None;
                }
                res = r;
                res_vec = rv;
            }
            None if !fresh => {
                arc.x = x0;
                fac = None;
            }
            None => {
                arc.x = x0;
                if res <= 1e3 * tolerance {
                    return Ok((res, it));
                }
                return Err(Failure {
                    reason: "the line search found no decrease of the residual".into(),
                    residual: res,
                });
            }
        }
    }
    if res <= tolerance {
        return Ok((res, max_iterations));
    }
    Err(Failure {
        reason: format!("Newton's method did not converge in {max_iterations} iterations"),
        residual: res,
    })
}
