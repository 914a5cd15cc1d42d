//! Problem E (D3.10) for straight rolling at a slip angle `ε`: the in-plane contact field
//! (D3.3) with `d = cos ε`, the lateral one `W_c = −sin ε·α + d3`, and the characteristics read
//! off it.
//!
//! Backward rolling (`Ω < 0`). Material moves towards decreasing α (D3.1 with `α̇ = Ω < 0`), so
//! α2 is the leading edge. The contact kinematics (D3.3, with `c = rΩ` signed) are unchanged;
//! in the jump conditions (D3.8) the speed enters as `φ̇_k p = −Ω·ρr³ΩU′ = −g0 U′`, even in Ω,
//! and the free-arc equations (D3.6) contain `g0 = ρr³Ω²` only. So the in-plane problem is the
//! same in both directions, and the only change is the closure: `[W']_2 = 0` at α2, i.e.
//! `W'_f(α2) = −sin ε`. The result is the mirror image `α → −α`, `V → −V`, `ε → −ε`,
//! `F1 → −F1` of forward rolling: `F2(backward, ε) = −F2(forward, ε)`,
//! `M3(backward, ε) = M3(forward, ε)` (tested below).

use super::assemble::{assemble, Solution};
use super::contact::{ContactLateral, LateralShape};
use super::edges::solve_edges;
use super::free_arc::LateralBasis;
use super::lateral::{solve_lateral, Lateral};
use super::model::Model;
use super::validate::{invalid, validate};
use crate::linalg;
use crate::steady::{
    Characteristics, Direction, LateralClosure, OperatingPoint, RollingTyre, SteadyError,
    SteadyState,
};

/// Steps 1–5 without the output assembly.
pub(super) fn solve_raw(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<Solution, SteadyError> {
    validate(point)?;
    if let Some(radius) = point.path_radius {
        return Err(invalid(
            "path-radius",
            radius,
            "m",
            "none: this is the straight-rolling solver (a path radius goes to linear::circle)",
        ));
    }
    let model = Model::new(tyre, point.speed, point.slip_angle)?;
    let inplane = solve_edges(&model, point.load, point.longitudinal_force)?;
    let lateral = solve_lateral(
        &model,
        inplane.edges,
        model.shape,
        point.closure,
        point.direction,
    )
    .ok_or_else(|| SteadyError::NoConvergence {
        reason: "the lateral system (5×5) is singular".into(),
        load: point.load,
        longitudinal_force: point.longitudinal_force,
    })?;
    Ok(Solution {
        model,
        inplane,
        lateral,
    })
}

/// Problem E (D3.10) for straight rolling: every field of [`SteadyState`].
pub(super) fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<SteadyState, SteadyError> {
    let sol = solve_raw(tyre, point)?;
    Ok(assemble(&sol, point))
}

/// The characteristics at one load (straight rolling, `F1 = 0`, forward, ε → 0), see
/// `steady::characteristics`.
pub(in crate::steady) fn characteristics(
    tyre: &RollingTyre,
    load: f64,
) -> Result<Characteristics, SteadyError> {
    validate(&OperatingPoint::straight(load, 0.0))?;
    let model = Model::new(tyre, 0.0, 0.0)?;
    let (n, r) = (&model.n, model.r);
    let ip = solve_edges(&model, load, 0.0)?;
    let singular = || SteadyError::NoConvergence {
        reason: "the lateral system (5×5) is singular".into(),
        load,
        longitudinal_force: 0.0,
    };
    // The lateral problem is linear in sin ε and the in-plane state depends on cos ε only, so
    // ∂/∂ε at ε = 0 is the lateral solution at sin ε = 1 on the ε = 0 in-plane state.
    let unit = solve_lateral(
        &model,
        ip.edges,
        LateralShape::Straight { sin_eps: 1.0 },
        LateralClosure::LeadingEdge,
        Direction::Forward,
    )
    .ok_or_else(singular)?;
    let cornering = unit.f2_ring(n, r, ip.edges);
    let aligning = -unit.m3_linear(n, ip.edges);
    // Standing tyre shifted laterally by y: the contact is held, W_c = d3 = −y/r, the free arc
    // follows by continuity at both edges (no closure, no rolling). C_Fy = F2/y.
    let (arc_a, arc_b) = Model::arc(ip.edges);
    let basis = LateralBasis {
        gamma: model.gamma,
        a: arc_a,
        b: arc_b,
    };
    let (ba, bb) = (basis.eval(arc_a)[0], basis.eval(arc_b)[0]);
    let pq = linalg::solve([ba, bb], [1.0, 1.0]).ok_or_else(singular)?;
    let shift = Lateral {
        basis,
        pq,
        contact: ContactLateral {
            shape: LateralShape::Straight { sin_eps: 0.0 },
            d3: 1.0,
        },
        nu2: [0.0; 2],
        particular: [0.0; 2],
    };
    let lateral_stiffness = shift.f2_ring(n, r, ip.edges) / (-r);
    // Vertical stiffness by a central difference of P in r d2.
    let hp = 1e-3 * load;
    let up = solve_edges(&model, load + hp, 0.0)?;
    let down = solve_edges(&model, load - hp, 0.0)?;
    let vertical = 2.0 * hp / (r * (up.contact.d2 - down.contact.d2));
    Ok(Characteristics {
        load,
        cornering_stiffness: cornering,
        aligning_stiffness: aligning,
        pneumatic_trail: aligning / cornering,
        relaxation_length: cornering / lateral_stiffness,
        contact_length: r * (ip.edges[1] - ip.edges[0]),
        vertical_stiffness: vertical,
        deflection: r * ip.contact.d2,
    })
}

#[cfg(test)]
mod tests {
    use std::f64::consts::TAU;

    use super::super::assemble::{CONTACT_SAMPLES, SHAPE_SAMPLES};
    use super::super::contact::lateral_resultants_ground;
    use super::*;
    use crate::stiffness::Coefficients;
    use crate::{Reading, Tyre};

    fn tyre() -> RollingTyre {
        RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
    }

    fn point(load: f64, f1: f64, eps_deg: f64, speed: f64) -> OperatingPoint {
        OperatingPoint {
            longitudinal_force: f1,
            speed,
            ..OperatingPoint::straight(load, eps_deg.to_radians())
        }
    }

    /// The script's default tyre (tools/steady_check.py), exactly.
    fn script_tyre() -> RollingTyre {
        RollingTyre {
            coefficients: Coefficients {
                n0: -249.05,
                n1: 19016.0,
                n2: 3686.7,
                n3: 10078.0,
                n12: 671.12,
            },
            tread_radius: 0.3135,
            tread_density: 2.0,
            wheel_mass: 20.0,
            ..tyre()
        }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    /// Contact fields (D3.3) written out again, independently of `contact_parts`:
    /// `[U, V, U', V']`.
    fn contact_fields(al: f64, ce: f64, d1: f64, d2: f64) -> [f64; 4] {
        let x3 = 1.0 - d2;
        let lam = ce * al + d1;
        [
            lam * al.sin() + x3 * al.cos() - 1.0,
            lam * al.cos() - x3 * al.sin(),
            ce * al.sin() + lam * al.cos() - x3 * al.sin(),
            ce * al.cos() - lam * al.sin() - x3 * al.cos(),
        ]
    }

    /// Every equation of problem E (D3.10), evaluated from the solution's fields, relative to
    /// the natural scale of each equation. Returns the largest residual.
    fn max_residual(sol: &Solution, point: &OperatingPoint) -> f64 {
        let Solution {
            model: m,
            inplane: ip,
            lateral: lat,
        } = sol;
        let (n, r, g0) = (m.n, m.r, m.g0);
        let [a1, a2] = ip.edges;
        let (d1, d2, d3) = (ip.contact.d1, ip.contact.d2, lat.contact.d3);
        let s = point.slip_angle.sin();
        let ce = point.slip_angle.cos();
        let mut worst = 0.0_f64;
        let mut check = |value: f64, scale: f64| {
            if value.abs() / scale > 1e-10 {
                eprintln!("residual {value:e} at scale {scale:e}");
            }
            worst = worst.max(value.abs() / scale)
        };
        // Free-arc ODEs (D3.6b) at interior points, relative to the largest term on the arc.
        let xs: Vec<f64> = (0..=8)
            .map(|i| a2 + (TAU + a1 - a2) * i as f64 / 8.0)
            .collect();
        let (mut sv, mut sw) = (0.0_f64, 0.0_f64);
        for &x in &xs {
            let v = ip.v_free(x);
            sv = sv.max(n.n0.abs() * v[4].abs() + n.n1 * v[2].abs() + n.n2 * v[0].abs());
            sw = sw.max(n.n3 * lat.w_free(x)[0].abs());
        }
        for &x in &xs {
            let v = ip.v_free(x);
            let ode = n.n0 * v[4] + (2.0 * n.n0 + n.n1 + 2.0 * n.n12) * v[2] + (n.n0 - n.n2) * v[0];
            check(ode, sv.max(1e-300));
            let w = lat.w_free(x);
            check(n.n0 * w[2] + n.n3 * w[0], sw.max(1e-300));
        }
        for (k, (ak, xf, sg)) in [(a1, TAU + a1, 1.0), (a2, a2, -1.0)]
            .into_iter()
            .enumerate()
        {
            let [uc, vc, upc, vpc] = contact_fields(ak, ce, d1, d2);
            let v = ip.v_free(xf);
            let (uf, upf) = (-v[1], -v[2]);
            let nuf = -(n.n1 + n.n12) * v[1] - n.n0 * (v[1] + v[3]);
            check(v[0] - vc, 1.0);
            check(uf - uc, 1.0);
            // (D3.8), U' and V' lines.
            let nu1 = sg * (g0 * (upc - upf) + (n.n0 - g0) * (v[0] - upf)) / r;
            check(nu1 - ip.nu1[k], n.n0.abs() / r);
            let nu3 = sg * ((n.n0 - g0 + nuf) - g0 * (vpc - v[1])) / r;
            check(nu3 - ip.nu3[k], n.n0.abs() / r);
            // (2.5).
            check(ip.nu1[k] * ak.cos() + ip.nu3[k] * ak.sin(), n.n0.abs() / r);
            // Lateral: continuity and the W' line of (D3.8).
            let w = lat.w_free(xf);
            check(w[0] - (-s * ak + d3), 1.0);
            let nu2 = sg * (g0 * (-s - w[1]) - (n.n0 - g0) * w[1]) / r;
            check(nu2 - lat.nu2[k], n.n0.abs() / r);
        }
        // Closure.
        match point.closure {
            LateralClosure::LeadingEdge => {
                let xf = match point.direction {
                    Direction::Forward => TAU + a1,
                    Direction::Backward => a2,
                };
                check(lat.w_free(xf)[1] + s, 1.0);
            }
            LateralClosure::Paper { lateral_force } => {
                let (f2, _) = lateral_resultants_ground(
                    &n,
                    r,
                    &ip.contact,
                    &lat.contact,
                    ip.edges,
                    ip.nu1,
                    lat.nu2,
                    ip.nu3,
                );
                check(f2 - lateral_force, point.load);
            }
        }
        // Balance (D3.9) with an independent 40-point quadrature of the contact reactions.
        let q = gauss_quad::GaussLegendre::new(std::num::NonZeroUsize::new(40).unwrap());
        let mu = |al: f64| {
            let [u, v, up, vp] = contact_fields(al, ce, d1, d2);
            (
                (n.n0 + n.n1 * u - n.n12 * vp) / r,
                -(n.n2 * v + n.n12 * up) / r,
            )
        };
        let mut p = -q.integrate(a1, a2, |al| {
            let (m1, m3) = mu(al);
            m1 * al.cos() + m3 * al.sin()
        });
        let mut f1 = q.integrate(a1, a2, |al| {
            let (m1, m3) = mu(al);
            m1 * al.sin() - m3 * al.cos()
        });
        for k in 0..2 {
            let ak = ip.edges[k];
            p -= ip.nu1[k] * ak.cos() + ip.nu3[k] * ak.sin();
            f1 += ip.nu1[k] * ak.sin() - ip.nu3[k] * ak.cos();
        }
        check(p - point.load, point.load);
        check(f1 - point.longitudinal_force, point.load);
        // F2: ground route = ring route (D3.9a).
        let f2_ground =
            -n.n3 / r * q.integrate(a1, a2, |al| -s * al + d3) - lat.nu2[0] - lat.nu2[1];
        check(f2_ground - lat.f2_ring(&n, r, ip.edges), point.load);
        worst
    }

    #[test]
    fn residuals_of_every_equation_are_below_1e_10() {
        let t = tyre();
        let cases = [
            point(3000.0, 0.0, 1.0, 20.0),
            point(300.0, 200.0, 1.0, 20.0),
            point(30.0, -10.0, -2.0, 0.0),
            point(1000.0, 300.0, 4.0, 35.0),
            OperatingPoint {
                direction: Direction::Backward,
                ..point(500.0, 100.0, 2.0, 10.0)
            },
            OperatingPoint {
                closure: LateralClosure::Paper {
                    lateral_force: 150.0,
                },
                ..point(500.0, 0.0, 1.0, 10.0)
            },
        ];
        for p in cases {
            let sol = solve_raw(&t, &p).unwrap();
            let res = max_residual(&sol, &p);
            assert!(res < 1e-10, "{p:?}: residual {res:e}");
        }
    }

    #[test]
    fn complex_root_quartet_is_handled() {
        // n̄ = 0: D² = ±i √(1 − n2/n0)·…, a complex quartet (D3.7), stable potential.
        let t = RollingTyre {
            coefficients: Coefficients {
                n0: -250.0,
                n1: 500.0,
                n2: 3000.0,
                n3: 10000.0,
                n12: 0.0,
            },
            ..script_tyre()
        };
        assert!(t.derived().in_plane_roots[0].im.abs() > 1e-3);
        let p = point(100.0, 20.0, 1.0, 15.0);
        let sol = solve_raw(&t, &p).unwrap();
        let res = max_residual(&sol, &p);
        assert!(res < 1e-10, "residual {res:e}");
    }

    #[test]
    fn agrees_with_the_reference_script() {
        // tools/steady_check.py, blocks A–D (its tyre coefficients, rounded as in the script).
        let t = script_tyre();
        let s = solve(&t, &point(3000.0, 0.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha2, 0.354881) < 2e-6 && rel(-s.alpha1, 0.354881) < 2e-6);
        assert!(rel(s.d2, 7.671005e-2) < 1e-6);
        assert!(rel(s.d3, -8.937061e-3) < 1e-6);
        assert!(rel(s.loads.f2, 294.239438) < 1e-8, "{}", s.loads.f2);
        assert!(rel(s.edge_reactions[0].nu3, -1068.3772) < 1e-6);
        assert!(rel(s.edge_reactions[1].nu2, -62.5006) < 1e-5);
        assert!(rel(s.loads.m3, -15.080) < 1e-4, "{}", s.loads.m3);
        let s = solve(&t, &point(300.0, 0.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha2, 0.096692) < 5e-6);
        assert!(rel(s.loads.f2, 72.331131) < 1e-8, "{}", s.loads.f2);
        assert!(rel(s.d3, -4.431052e-3) < 1e-6);
        let s = solve(&t, &point(300.0, 200.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha1, -0.087336) < 1e-5 && rel(s.alpha2, 0.106522) < 1e-5);
        assert!(rel(s.d1, 3.845063e-3) < 1e-6, "{}", s.d1);
        assert!(rel(s.loads.m2, -62.959577) < 1e-8, "{}", s.loads.m2);
        assert!(rel(s.loads.f2, 72.466149) < 1e-8);
        // The passenger preset in the consistent reading is the same tyre to ~5 digits.
        let s = solve(&tyre(), &point(3000.0, 0.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha2, 0.354881) < 1e-5 && rel(s.d2, 0.076710) < 1e-5);
        assert!(rel(s.loads.f2, 294.24) < 1e-4);
        let s = solve(&tyre(), &point(300.0, 200.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha1, -0.087336) < 2e-5 && rel(s.alpha2, 0.106522) < 2e-5);
        assert!(rel(s.d1, 3.845e-3) < 1e-4);
    }

    #[test]
    fn speed_changes_only_the_edge_reactions() {
        // D3.14: geometry and all five outputs are independent of speed; ν3k carries ρc².
        let t = tyre();
        for (load, f1) in [(3000.0, 0.0), (300.0, 200.0)] {
            let a = solve(&t, &point(load, f1, 1.0, 0.0)).unwrap();
            let b = solve(&t, &point(load, f1, 1.0, 30.0)).unwrap();
            let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-10 * scale;
            let pr = load * t.tread_radius;
            assert!(close(a.alpha1, b.alpha1, 1.0) && close(a.alpha2, b.alpha2, 1.0));
            assert!(close(a.d1, b.d1, 1.0) && close(a.d2, b.d2, 1.0) && close(a.d3, b.d3, 1.0));
            assert!(close(a.loads.f1, b.loads.f1, load) && close(a.loads.p, b.loads.p, load));
            assert!(
                close(a.loads.f2, b.loads.f2, load),
                "{} {}",
                a.loads.f2,
                b.loads.f2
            );
            assert!(close(a.loads.m2, b.loads.m2, pr) && close(a.loads.m3, b.loads.m3, pr));
            let g0 = t.g0(30.0);
            let dnu = b.edge_reactions[0].nu3 - a.edge_reactions[0].nu3;
            let expected = -g0 * 1_f64.to_radians().cos() * a.alpha1.cos() / t.tread_radius;
            assert!((dnu - expected).abs() < 1e-9 * g0, "{dnu} vs {expected}");
        }
    }

    #[test]
    fn cornering_stiffness_is_the_string_value() {
        // D3.19: C_Fα = 2c_y(σ + a coth γh)², and coth γh − 1 ≈ 1e-15 for this tyre.
        let t = tyre();
        let d = t.derived();
        for load in [30.0, 300.0, 3000.0] {
            let c = characteristics(&t, load).unwrap();
            let a = 0.5 * c.contact_length;
            let string = 2.0 * d.lateral_stiffness * (d.relaxation_length + a).powi(2);
            assert!(
                rel(c.cornering_stiffness, string) < 1e-6,
                "{load}: {c:?} vs {string}"
            );
            // Relaxation length ≈ σ + a, and C_Mα by (D3.20).
            assert!(rel(c.relaxation_length, d.relaxation_length + a) < 1e-6);
            let (sg, r) = (d.relaxation_length, t.tread_radius);
            let cm = 2.0
                * d.lateral_stiffness
                * ((sg * sg + sg * a) * r * (a / r).sin() + a.powi(3) / 3.0);
            assert!(
                rel(c.aligning_stiffness, cm) < 1e-9,
                "{} {cm}",
                c.aligning_stiffness
            );
            assert!(c.vertical_stiffness > 0.0 && c.deflection > 0.0);
            // Also from a small slip angle, F2/sin ε.
            let eps = 1e-3;
            let s = solve(&t, &OperatingPoint::straight(load, eps)).unwrap();
            let a = 0.5 * s.contact_length;
            let string = 2.0 * d.lateral_stiffness * (d.relaxation_length + a).powi(2);
            assert!(rel(s.loads.f2 / eps.sin(), string) < 1e-6);
        }
    }

    #[test]
    fn lateral_outputs_are_odd_in_the_slip_angle() {
        let t = tyre();
        for f1 in [0.0, 200.0] {
            let a = solve(&t, &point(500.0, f1, 2.0, 10.0)).unwrap();
            let b = solve(&t, &point(500.0, f1, -2.0, 10.0)).unwrap();
            assert!((a.loads.f2 + b.loads.f2).abs() < 1e-10 * a.loads.f2.abs());
            assert!((a.loads.m3 + b.loads.m3).abs() < 1e-10 * a.loads.m3.abs());
            assert!((a.d3 + b.d3).abs() < 1e-10 * a.d3.abs());
            assert!(a.loads.f2 > 0.0 && a.loads.m3 < 0.0);
        }
    }

    #[test]
    fn backward_rolling_mirrors_leading_and_trailing() {
        // Mirror α → −α, V → −V, ε → −ε, F1 → −F1 (module doc).
        let t = tyre();
        let fwd = solve(&t, &point(800.0, -150.0, -1.5, 12.0)).unwrap();
        let bwd = solve(
            &t,
            &OperatingPoint {
                direction: Direction::Backward,
                ..point(800.0, 150.0, 1.5, 12.0)
            },
        )
        .unwrap();
        let eq = |x: f64, y: f64, scale: f64| assert!((x - y).abs() < 1e-9 * scale, "{x} vs {y}");
        eq(bwd.alpha1, -fwd.alpha2, 1.0);
        eq(bwd.alpha2, -fwd.alpha1, 1.0);
        eq(bwd.d1, -fwd.d1, 1.0);
        eq(bwd.d2, fwd.d2, 1.0);
        eq(bwd.d3, fwd.d3, 1.0);
        eq(bwd.loads.f1, -fwd.loads.f1, 800.0);
        eq(bwd.loads.f2, fwd.loads.f2, 800.0);
        eq(bwd.loads.m2, -fwd.loads.m2, 800.0 * 0.3);
        eq(bwd.loads.m3, -fwd.loads.m3, 800.0 * 0.3);
        eq(bwd.edge_reactions[0].nu2, fwd.edge_reactions[1].nu2, 800.0);
        eq(bwd.edge_reactions[0].nu3, -fwd.edge_reactions[1].nu3, 800.0);
        // Same ε, F1 = 0: the cornering force reverses, the aligning moment does not.
        let f = solve(&t, &point(800.0, 0.0, 1.0, 12.0)).unwrap();
        let b = solve(
            &t,
            &OperatingPoint {
                direction: Direction::Backward,
                ..point(800.0, 0.0, 1.0, 12.0)
            },
        )
        .unwrap();
        eq(b.loads.f2, -f.loads.f2, 800.0);
        eq(b.loads.m3, f.loads.m3, 800.0 * 0.3);
    }

    #[test]
    fn paper_closure_echoes_the_lateral_force() {
        let t = tyre();
        for f2 in [-500.0, 0.0, 500.0] {
            let p = OperatingPoint {
                closure: LateralClosure::Paper { lateral_force: f2 },
                ..point(3000.0, 0.0, 1.0, 20.0)
            };
            let s = solve(&t, &p).unwrap();
            assert!((s.loads.f2 - f2).abs() < 1e-9 * 3000.0, "{}", s.loads.f2);
        }
    }

    #[test]
    fn outputs_are_complete() {
        let t = tyre();
        let s = solve(&t, &point(3000.0, 0.0, 1.0, 20.0)).unwrap();
        assert_eq!(s.shape.alpha.len(), SHAPE_SAMPLES);
        assert_eq!(s.contact_reactions.len(), CONTACT_SAMPLES);
        assert_eq!(s.shape.alpha[0], s.alpha1);
        assert!(s.shape.alpha.contains(&s.alpha2));
        assert!((s.shape.alpha[SHAPE_SAMPLES - 1] - s.alpha1 - TAU).abs() < 1e-12);
        assert!(s.shape.alpha.windows(2).all(|w| w[1] > w[0]));
        // Continuity of the sampled shape across the leading edge (first and last samples).
        assert!((s.shape.radial[0] - s.shape.radial[SHAPE_SAMPLES - 1]).abs() < 1e-12);
        assert!((s.shape.lateral[0] - s.shape.lateral[SHAPE_SAMPLES - 1]).abs() < 1e-12);
        let quantities: Vec<_> = s.warnings.iter().map(|w| w.quantity.as_str()).collect();
        assert!(quantities.contains(&"(n1 + n12) d2 / |n0|"));
        assert!(quantities.contains(&"max|ν_f| / |n0|"));
        let small = solve(&t, &point(3.0, 0.0, 0.1, 20.0)).unwrap();
        assert!(small.warnings.is_empty(), "{:?}", small.warnings);
        let large = solve(&t, &point(300.0, 0.0, 8.0, 20.0)).unwrap();
        assert!(large.warnings.iter().any(|w| w.quantity == "|ε|"));
    }

    #[test]
    fn rejects_bad_input_and_unsuitable_tyres() {
        let t = tyre();
        let bad = [
            point(0.0, 0.0, 1.0, 10.0),
            point(f64::NAN, 0.0, 1.0, 10.0),
            point(300.0, f64::INFINITY, 1.0, 10.0),
            point(300.0, 0.0, 95.0, 10.0),
            point(300.0, 0.0, 1.0, -1.0),
        ];
        for p in bad {
            assert!(
                matches!(solve(&t, &p), Err(SteadyError::InvalidInput { .. })),
                "{p:?}"
            );
        }
        let mut u = t;
        u.coefficients.n0 = 10.0;
        assert!(matches!(
            solve(&u, &point(300.0, 0.0, 1.0, 10.0)),
            Err(SteadyError::UnsuitableTyre { .. })
        ));
        // Loads beyond any contact that fits: an error, not a panic.
        let r = solve(&t, &point(1e9, 0.0, 1.0, 10.0));
        assert!(r.is_err(), "{:?}", r.map(|s| (s.alpha1, s.alpha2, s.loads)));
        // An absurd longitudinal force still has a root of the linear equations (α2 ≈ 1.5 rad):
        // it is returned with a warning, or refused — never a panic.
        if let Ok(s) = solve(&t, &point(300.0, 1e6, 1.0, 10.0)) {
            assert!(s.warnings.iter().any(|w| w.quantity == "(α2 − α1)/2"));
        }
    }
}
