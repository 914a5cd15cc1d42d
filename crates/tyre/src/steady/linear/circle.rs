//! Rolling on a circle of radius R (section 4 of the paper; D4.1–D4.5), by problem E with the
//! circle's contact fields.
//!
//! Kinematics (4.1): `X = (R sin ωt, −R cos ωt, X3)`, `β = ωt`, the centre of the turn on the
//! `+x2` side for `R > 0`; centre speed `c = |R ω|`; `κ = ω/Ω`, `δ1 = Ω/ω − R/r = 1/κ − R/r`.
//! Contact (4.5)–(4.6), exact: with `S = sin(κα + δ)/κ`,
//! `U = S sin α + (X3/r) cos α − 1`, `V = S cos α − (X3/r) sin α`,
//! `W = R/r − cos(κα + δ)/κ = (1 − cos(κα + δ))/κ − δ1`. The unknowns `δ, δ1` take the places of
//! `d1, d3` (D4.2: `d1 ↔ sin δ/κ ≈ (R/r)δ`). Free arc: the in-plane equations are those of
//! straight rolling (no first-order yaw load), the lateral one carries the yaw inertia (D4.4),
//! `n0W'' + n3W = −g0κ(1 − 2cos α)`, particular solution
//! `W_p = −g0κ/n3 + 2g0κ cos α/(n3 − n0)`. Jumps (D3.8) and (2.5) unchanged (yaw adds only
//! continuous terms to Z_i), closure (D3.11) at the leading edge: `W'_f = W'_c = sin(κα1 + δ)`.
//! Balance: `F2 = m_d Rω² − (n3/r)∮W` (ring route, D3.9a). The ring route takes the free
//! tread's centripetal and Coriolis loads through the sidewall (`W_p`), so the rigid-body term
//! is the centripetal force of the **disc** alone, `m_d = m − 2πρr` (D4.4, D5.2); the total
//! `m` would count the tread's `2πρr·Rω²` twice. `F1, P, M2` by (D3.9), `M3` by the
//! consistent-linear (D3.18).
//!
//! For fixed `κ` and `cos δ` the problem is linear exactly as in straight rolling (the contact
//! fields are linear in `p = sin δ/κ` and `d2`, the lateral ones in `δ1` at fixed κ), so it is
//! solved by the straight-rolling machinery inside a fixed-point iteration on `(κ, δ)`, which
//! contracts by a factor `O(r/R)` per pass.
//!
//! At g0 = 0 and F1 = 0 the result is the turn-slip force (D4.9),
//! `F2 = C_Fφ/R`, `C_Fφ = 2c_y a(σ² + σa coth γh + a²/3)`: the string's aligning
//! stiffness (reciprocity `C_Fφ = C_Mα`), equal to the model's own `C_Mα` (D3.20) up to the
//! ring factor `r sin(a/r)/a` on its σ² and σa terms.

use std::f64::consts::TAU;

use super::assemble::{assemble, Solution};
use super::contact::{Geometry, LateralShape};
use super::edges::solve_edges;
use super::lateral::solve_lateral;
use super::model::Model;
use super::validate::validate_circle;
use crate::steady::{Direction, OperatingPoint, RollingTyre, SteadyError, SteadyState};
use crate::text::fmt_num;

/// The solution's pieces, for the outputs and the tests.
#[derive(Debug, Clone, Copy)]
pub(super) struct CircleSolution {
    pub(super) inner: Solution,
    pub(super) kappa: f64,
    pub(super) delta: f64,
    pub(super) delta1: f64,
}

/// Steps 1–5 on the circle.
pub(super) fn solve_raw(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<CircleSolution, SteadyError> {
    validate_circle(tyre, point)?;
    let r = tyre.tread_radius;
    let radius = point.path_radius.unwrap_or(f64::NAN);
    let base = Model::new(tyre, point.speed, 0.0)?;
    let n = base.n;
    let sign = match point.direction {
        Direction::Forward => 1.0,
        Direction::Backward => -1.0,
    };
    let omega = sign * point.speed / radius;
    let no_conv = |reason: String| SteadyError::NoConvergence {
        reason,
        load: point.load,
        longitudinal_force: point.longitudinal_force,
    };
    let (mut kappa, mut delta) = (r / radius, 0.0_f64);
    for _ in 0..50 {
        let spin = omega / kappa;
        let g0 = tyre.tread_density * r.powi(3) * spin * spin;
        let mut model = Model {
            g0,
            geometry: Geometry::Circle {
                kappa,
                cos_delta: delta.cos(),
            },
            shape: LateralShape::Circle { kappa, delta },
            particular: [-g0 * kappa / n.n3, 2.0 * g0 * kappa / (n.n3 - n.n0)],
            // The disc's own centripetal force: the tread's is in ∮W_p (D4.4).
            inertia_f2: (tyre.wheel_mass - TAU * tyre.tread_density * r) * radius * omega * omega,
            ..base
        };
        let ip = solve_edges(&model, point.load, point.longitudinal_force)?;
        let sin_delta = kappa * ip.contact.d1;
        if sin_delta.abs() >= 1.0 {
            return Err(no_conv(format!(
                "|sin δ| = {} ≥ 1",
                fmt_num(sin_delta.abs())
            )));
        }
        let delta_new = sin_delta.asin();
        model.shape = LateralShape::Circle {
            kappa,
            delta: delta_new,
        };
        let lat = solve_lateral(
            &model,
            ip.edges,
            model.shape,
            point.closure,
            point.direction,
        )
        .ok_or_else(|| no_conv("the lateral system (5×5) is singular".into()))?;
        let delta1 = -lat.contact.d3;
        let kappa_new = 1.0 / (radius / r + delta1);
        let done = (kappa_new - kappa).abs() <= 1e-15 * kappa.abs()
            && (delta_new - delta).abs() <= 1e-15 * (1.0 + delta.abs())
            && matches!(model.geometry, Geometry::Circle { cos_delta, .. } if cos_delta == delta_new.cos());
        if done {
            return Ok(CircleSolution {
                inner: Solution {
                    model,
                    inplane: ip,
                    lateral: lat,
                },
                kappa,
                delta: delta_new,
                delta1,
            });
        }
        kappa = kappa_new;
        delta = delta_new;
    }
    Err(no_conv(
        "the fixed point on (κ, δ) did not converge in 50 passes".into(),
    ))
}

/// The steady state on a circle (the exact method).
pub(super) fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<SteadyState, SteadyError> {
    let sol = solve_raw(tyre, point)?;
    let mut state = assemble(&sol.inner, point);
    state.delta = Some(sol.delta);
    state.delta1 = Some(sol.delta1);
    state.spin_ratio = Some(1.0 / sol.kappa);
    Ok(state)
}

#[cfg(test)]
mod tests {
    use std::f64::consts::TAU;

    use super::*;
    use crate::steady::{characteristics, LateralClosure};
    use crate::{Reading, Tyre};

    fn tyre() -> RollingTyre {
        RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
    }

    fn point(load: f64, f1: f64, radius: f64, speed: f64) -> OperatingPoint {
        OperatingPoint {
            longitudinal_force: f1,
            speed,
            path_radius: Some(radius),
            ..OperatingPoint::straight(load, 0.0)
        }
    }

    #[test]
    fn residuals_on_the_circle() {
        let t = tyre();
        for p in [
            point(300.0, 0.0, 40.0, 0.0),
            point(1000.0, 150.0, -25.0, 15.0),
        ] {
            let sol = solve_raw(&t, &p).unwrap();
            let (m, ip, lat) = (&sol.inner.model, &sol.inner.inplane, &sol.inner.lateral);
            let (n, r, g0) = (m.n, m.r, m.g0);
            let (k, dl) = (sol.kappa, sol.delta);
            // κ and δ1 consistent.
            let gap = 1.0 / k - p.path_radius.unwrap() / r - sol.delta1;
            assert!(gap.abs() < 1e-12 / k.abs(), "{gap:e} {k} {}", sol.delta1);
            let x3 = 1.0 - ip.contact.d2;
            let [a1, a2] = ip.edges;
            for (kk, (ak, xf, sg)) in [(a1, TAU + a1, 1.0), (a2, a2, -1.0)]
                .into_iter()
                .enumerate()
            {
                // (4.5)–(4.6) written out directly.
                let sv = (k * ak + dl).sin() / k;
                let svp = (k * ak + dl).cos();
                let uc = sv * ak.sin() + x3 * ak.cos() - 1.0;
                let vc = sv * ak.cos() - x3 * ak.sin();
                let upc = svp * ak.sin() + sv * ak.cos() - x3 * ak.sin();
                let vpc = svp * ak.cos() - sv * ak.sin() - x3 * ak.cos();
                let wc = p.path_radius.unwrap() / r - (k * ak + dl).cos() / k;
                let wpc = (k * ak + dl).sin();
                let v = ip.v_free(xf);
                assert!((v[0] - vc).abs() < 1e-12 && (-v[1] - uc).abs() < 1e-12);
                let nuf = -(n.n1 + n.n12) * v[1] - n.n0 * (v[1] + v[3]);
                let nu1 = sg * (g0 * (upc + v[2]) + (n.n0 - g0) * (v[0] + v[2])) / r;
                let nu3 = sg * ((n.n0 - g0 + nuf) - g0 * (vpc - v[1])) / r;
                let scale = n.n0.abs() / r;
                assert!((nu1 - ip.nu1[kk]).abs() < 1e-10 * scale);
                assert!((nu3 - ip.nu3[kk]).abs() < 1e-10 * scale);
                assert!((ip.nu1[kk] * ak.cos() + ip.nu3[kk] * ak.sin()).abs() < 1e-10 * scale);
                let w = lat.w_free(xf);
                assert!((w[0] - wc).abs() < 1e-12, "{} {wc}", w[0]);
                let nu2 = sg * (g0 * (wpc - w[1]) - (n.n0 - g0) * w[1]) / r;
                assert!((nu2 - lat.nu2[kk]).abs() < 1e-10 * scale);
                if kk == 0 {
                    assert!((w[1] - wpc).abs() < 1e-12, "leading-edge closure");
                }
            }
            // Free lateral equation with the yaw load (D4.4).
            for i in 1..8 {
                let x = a2 + (TAU + a1 - a2) * i as f64 / 8.0;
                let w = lat.w_free(x);
                let res = n.n0 * w[2] + n.n3 * w[0] + g0 * k * (1.0 - 2.0 * x.cos());
                assert!(res.abs() < 1e-9 * (n.n3 * w[0].abs() + (g0 * k).abs() + 1e-12));
            }
            let s = solve(&t, &p).unwrap();
            assert!((s.loads.p - p.load).abs() < 1e-10 * p.load);
            assert!((s.loads.f1 - p.longitudinal_force).abs() < 1e-10 * p.load);
        }
    }

    #[test]
    fn turn_slip_force_is_the_string_aligning_stiffness() {
        // D4.9 at g0 = 0, F1 = 0: R F2 = 2c_y a(σ² + σa coth γh + a²/3); reciprocity with the
        // model's own C_Mα up to the ring factor (script F: 1.0015 at 300 N).
        let t = tyre();
        let d = t.derived();
        for (load, ratio) in [(300.0, 1.00145), (3000.0, 1.01391)] {
            let radius = 500.0;
            let s = solve(&t, &point(load, 0.0, radius, 0.0)).unwrap();
            let a = 0.5 * s.contact_length;
            let ell = a / t.tread_radius;
            let coth = 1.0 / (d.gamma * (std::f64::consts::PI - ell)).tanh();
            let sg = d.relaxation_length;
            let c_phi = 2.0 * d.lateral_stiffness * a * (sg * sg + sg * a * coth + a * a / 3.0);
            let rf2 = radius * s.loads.f2;
            assert!((rf2 / c_phi - 1.0).abs() < 2e-5, "{load}: {rf2} vs {c_phi}");
            assert!(s.delta.unwrap().abs() < 1e-12 && s.loads.f2 > 0.0);
            let c = characteristics(&t, load).unwrap();
            assert!(
                (rf2 / c.aligning_stiffness - ratio).abs() < 2e-4,
                "{}",
                rf2 / c.aligning_stiffness
            );
        }
    }

    #[test]
    fn inertia_and_options() {
        let t = tyre();
        let radius = 30.0;
        let slow = solve(&t, &point(1000.0, 0.0, radius, 0.0)).unwrap();
        let fast = solve(&t, &point(1000.0, 0.0, radius, 15.0)).unwrap();
        let m_r_w2 = t.wheel_mass * 15.0 * 15.0 / radius;
        // The wheel's centripetal force and the free tread's yaw inertia add to F2.
        assert!(fast.loads.f2 - slow.loads.f2 > m_r_w2);
        // In-plane state and contact are speed independent as in straight rolling.
        assert!((fast.alpha2 - slow.alpha2).abs() < 1e-12 && (fast.d2 - slow.d2).abs() < 1e-12);
        // Paper's closure echoes F2; the opposite turn mirrors F2.
        let p = OperatingPoint {
            closure: LateralClosure::Paper {
                lateral_force: 80.0,
            },
            ..point(1000.0, 0.0, radius, 15.0)
        };
        assert!((solve(&t, &p).unwrap().loads.f2 - 80.0).abs() < 1e-9 * 1000.0);
        let left = solve(&t, &point(1000.0, 0.0, -radius, 0.0)).unwrap();
        assert!((left.loads.f2 + slow.loads.f2).abs() < 1e-9 * slow.loads.f2.abs());
        // Bad inputs are refused.
        assert!(solve(&t, &point(1000.0, 0.0, 0.1, 0.0)).is_err());
        let q = OperatingPoint {
            slip_angle: 0.01,
            ..point(1000.0, 0.0, radius, 0.0)
        };
        assert!(matches!(
            solve(&t, &q),
            Err(SteadyError::InvalidInput { .. })
        ));
    }
}
