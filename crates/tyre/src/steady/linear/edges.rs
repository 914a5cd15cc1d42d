//! Step 4 of the implementation notes: the contact edges `(α1, α2)` that carry the given
//! `(P, F1)`, by a damped quasi-Newton iteration on the exact resultants (D3.9) of the
//! in-plane system.

use std::f64::consts::PI;

use super::in_plane::{solve_inplane, InPlane};
use super::model::Model;
use crate::steady::SteadyError;
use crate::text::fmt_num;

/// Step 4: damped quasi-Newton on `(ℓ, m) = ((α2 − α1)/2, (α1 + α2)/2)` for `(P, F1)`.
///
/// Start: the corrected first order (D3.23), `ℓ0 = −Pr/(2n0)` (capped at 0.5 rad), which
/// overestimates by up to 5× (D3.15); one evaluation at ℓ0 then fits `P ≈ c1ℓ + c3ℓ³` with
/// the first-order `c1 = −2n0/r` (the cubic is the sidewall radial stiffness, D3.15) and
/// restarts from its root. Iteration: a forward-difference Jacobian, then Broyden updates
/// (re-computed whenever the line search fails), steps limited to a factor of two in ℓ, and
/// backtracking on the residual norm.
pub(super) fn solve_edges(model: &Model, load: f64, f1: f64) -> Result<InPlane, SteadyError> {
    let fail = |reason: String| SteadyError::NoConvergence {
        reason,
        load,
        longitudinal_force: f1,
    };
    let scale = load.max(f1.abs());
    let eval = |l: f64, m: f64| -> Option<(InPlane, [f64; 2])> {
        if !(l > 0.0 && l < 0.5 * PI && (m - l) > -0.5 * PI && (m + l) < 0.5 * PI) {
            return None;
        }
        let ip = solve_inplane(model, [m - l, m + l])?;
        let res = [(ip.p - load) / scale, (ip.f1 - f1) / scale];
        res.iter().all(|v| v.is_finite()).then_some((ip, res))
    };
    let norm = |r: [f64; 2]| r[0].hypot(r[1]);
    let c1 = -2.0 * model.n.n0 / model.r;
    let mut l = (load / c1).min(0.5);
    let mut m = 0.0;
    let mut start = None;
    for _ in 0..60 {
        if let Some(v) = eval(l, m) {
            start = Some(v);
            break;
        }
        l *= 0.5;
    }
    let (mut cur, mut res) = start.ok_or_else(|| fail("no admissible starting contact".into()))?;
    // Cubic fit along m = 0.
    let c3 = (cur.p - c1 * l) / l.powi(3);
    if c3 > 0.0 && c3.is_finite() {
        let mut x = l.min(load / c1);
        for _ in 0..50 {
            let dx = (c1 * x + c3 * x.powi(3) - load) / (c1 + 3.0 * c3 * x * x);
            x -= dx;
            if dx.abs() < 1e-14 * x {
                break;
            }
        }
        if let Some((ip, r)) = eval(x, m) {
            if norm(r) < norm(res) {
                l = x;
                cur = ip;
                res = r;
            }
        }
    }
    let mut jac: Option<[[f64; 2]; 2]> = None;
    for _ in 0..100 {
        if norm(res) < 1e-14 {
            return Ok(cur);
        }
        let fresh = jac.is_none();
        let j = match jac {
            Some(j) => j,
            None => {
                let h = 1e-7 * l;
                let err = || fail("Jacobian evaluation failed".into());
                let (_, rl) = eval(l + h, m).ok_or_else(err)?;
                let (_, rm) = eval(l, m + h).ok_or_else(err)?;
                [
                    [(rl[0] - res[0]) / h, (rm[0] - res[0]) / h],
                    [(rl[1] - res[1]) / h, (rm[1] - res[1]) / h],
                ]
            }
        };
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if !(det.is_finite() && det != 0.0) {
            if !fresh {
                jac = None;
                continue;
            }
            return Err(fail(format!(
                "singular Jacobian at α = [{}, {}]",
                fmt_num(m - l),
                fmt_num(m + l)
            )));
        }
        let mut dl = -(j[1][1] * res[0] - j[0][1] * res[1]) / det;
        let mut dm = -(-j[1][0] * res[0] + j[0][0] * res[1]) / det;
        // Limit the step: ℓ by a factor of two, m by ℓ.
        let limit = (dl.abs() / (0.5 * l)).max(dm.abs() / l).max(1.0);
        dl /= limit;
        dm /= limit;
        let mut t = 1.0;
        let mut accepted = None;
        for _ in 0..40 {
            if let Some((ip, r)) = eval(l + t * dl, m + t * dm) {
                if norm(r) < norm(res) || norm(r) < 1e-14 {
                    accepted = Some((ip, r));
                    break;
                }
            }
            t *= 0.5;
        }
        match accepted {
            Some((ip, r)) => {
                // Broyden's update J += (y − J s) sᵀ / sᵀs.
                let sv = [t * dl, t * dm];
                let y = [r[0] - res[0], r[1] - res[1]];
                let ss = sv[0] * sv[0] + sv[1] * sv[1];
                let mut jn = j;
                for (row, yi) in jn.iter_mut().zip(y) {
                    let u = (yi - (row[0] * sv[0] + row[1] * sv[1])) / ss;
                    row[0] += u * sv[0];
                    row[1] += u * sv[1];
                }
                jac = Some(jn);
                l += sv[0];
                m += sv[1];
                cur = ip;
                res = r;
            }
            None if !fresh => jac = None,
            None if norm(res) < 1e-11 => return Ok(cur),
            None => {
                return Err(fail(format!(
                    "line search failed at α = [{}, {}], residual {}",
                    fmt_num(m - l),
                    fmt_num(m + l),
                    fmt_num(norm(res))
                )))
            }
        }
    }
    if norm(res) < 1e-11 {
        Ok(cur)
    } else {
        Err(fail(format!(
            "100 Newton steps, residual {}",
            fmt_num(norm(res))
        )))
    }
}
