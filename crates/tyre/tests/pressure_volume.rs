//! Pressure potential from the enclosed volume of the 3D surface (issue check 2).
//!
//! Physics: a uniform gauge pressure `p` does work `p ΔV` when the tyre's enclosed volume
//! changes by `ΔV`, so the potential of the pressure is `Π_p = −p ΔV`. The library claims
//! (D1.8) that, to second order in the tread fields,
//!
//! `−p ΔV = ∫₀^{2π} [n0 u + ½ n1 u² + ½ n2 v² + ½ n3 w² + n12 u' v] dφ + O(3)`.
//!
//! This test never uses (1.11) or the D1.8 integrals. It builds the deformed sidewall surface
//! `R(φ, ψ)` of (1.1) from the library's second-order kinematics, closes it with the fixed rim
//! cylinder (the beads do not move, so the rim's flux is a constant that cancels in ΔV), and
//! computes the volume by the divergence theorem, `V = (1/3) ∮ R · n dA`.
//!
//! Because `R` is exactly quadratic in the amplitude ε of a probe field and `R · (R_φ × R_ψ)` is
//! cubic in `R`, the discretised `ΔV(ε)` is exactly a polynomial of degree 6 in ε; its ε¹ and
//! ε² coefficients are recovered exactly (up to roundoff) from 6 values of ε and compared with
//! the first- and second-order parts of (1.13) for the same fields.
//!
//! Quadrature: periodic trapezoid in φ with 40 points is exact for trigonometric integrands of
//! degree < 40 (probes have harmonics ≤ 3, so the integrand has degree ≤ 18); Gauss–Legendre
//! with 32 nodes on each half-fibre integrates the smooth (polynomial × trigonometric) ψ
//! integrand to roundoff. Hence the residual differences are roundoff, ~1e-12, and the
//! tolerance 1e-8 leaves four orders of margin while still catching any wrong coefficient
//! (a 1% error in any n_k shows as ~1e-2).

mod common;

use common::*;
use std::f64::consts::{PI, TAU};

const N_PHI: usize = 40;
const N_PSI: usize = 32;
/// Step of the ε nodes ±h, ±2h, ±3h for unit-amplitude probes.
const H: f64 = 0.05;
/// Relative tolerance of the comparison with (1.13), see the module comment.
const TOL: f64 = 1e-8;

fn probe(u: Trig, v: Trig, w: Trig) -> FreeField {
    FreeField { u, v, w }
}

/// Named probe fields (unit amplitude). Constant `u`, `v`, `w` excite n0/n1, n2, n3 alone
/// (constant `v` is a rigid rotation of the tread relative to the rim, constant `w` a lateral
/// shift); `u = sin 2φ, v = cos 2φ` excites n12; the rest mix everything.
fn probes() -> Vec<(&'static str, FreeField)> {
    vec![
        (
            "u = 1",
            probe(Trig::constant(1.0), Trig::zero(), Trig::zero()),
        ),
        (
            "v = 1",
            probe(Trig::zero(), Trig::constant(1.0), Trig::zero()),
        ),
        (
            "w = 1",
            probe(Trig::zero(), Trig::zero(), Trig::constant(1.0)),
        ),
        (
            "u = cos 3φ",
            probe(Trig(vec![(3, 1.0, 0.0)]), Trig::zero(), Trig::zero()),
        ),
        (
            "u = sin 2φ, v = cos 2φ",
            probe(
                Trig(vec![(2, 0.0, 1.0)]),
                Trig(vec![(2, 1.0, 0.0)]),
                Trig::zero(),
            ),
        ),
        (
            "w = sin 2φ + 0.3 cos φ",
            probe(
                Trig::zero(),
                Trig::zero(),
                Trig(vec![(2, 0.0, 1.0), (1, 0.3, 0.0)]),
            ),
        ),
        (
            "mixed",
            probe(
                Trig(vec![(2, 0.3, 0.0), (3, 0.0, 0.1), (0, 0.05, 0.0)]),
                Trig(vec![(2, 0.0, 0.2), (1, -0.15, 0.0), (0, 0.1, 0.0)]),
                Trig(vec![(2, 0.25, 0.0), (1, 0.0, 0.1), (0, 0.07, 0.0)]),
            ),
        ),
    ]
}

/// `[−p c1, −p c2]`: first- and second-order coefficients of `−p ΔV(ε)` for the field `ε F`.
fn pressure_potential_orders(q: &VolumeQuadrature, field: &FreeField, p: f64) -> [f64; 2] {
    let v0 = q.sidewall_flux(&FreeField::default());
    let dv = |eps: f64| q.sidewall_flux(&field.scaled(eps)) - v0;
    let c = polynomial_coefficients(&dv, H, 6);
    [-p * c[0], -p * c[1]]
}

/// Compares every probe on one geometry; returns the largest relative difference.
fn check_geometry(g: tyre::TorusGeometry, label: &str) -> f64 {
    let q = VolumeQuadrature::new(g, N_PHI, N_PSI);
    let n = library_coefficients(&g, PRESSURE);
    let mut worst: f64 = 0.0;
    for (name, field) in probes() {
        let [first, second] = pressure_potential_orders(&q, &field, PRESSURE);
        let [e1, e2, s1, s2] = potential_113(&n, &field, N_PHI);
        // Scale: the size of the individual (1.13) terms of this order; for a probe with no
        // first-order part (s1 = 0) the first order is compared against the second order's
        // scale, i.e. it must vanish to roundoff.
        let d1 = (first - e1).abs() / s1.max(s2);
        let d2 = (second - e2).abs() / s2.max(1e-300);
        eprintln!(
            "{label} {name:>24}: -pΔV ε¹ {first:+.12e} vs (1.13) {e1:+.12e} (rel {d1:.1e}); \
             ε² {second:+.12e} vs {e2:+.12e} (rel {d2:.1e})"
        );
        assert!(d1 <= TOL, "{label} {name}: first order {first} vs {e1}");
        assert!(d2 <= TOL, "{label} {name}: second order {second} vs {e2}");
        worst = worst.max(d1).max(d2);
    }
    worst
}

/// Orientation and rim closure: on the undeformed torus `(1/3)∬R·(R_φ×R_ψ)` plus the rim flux
/// must be the Pappus volume `TorusGeometry::enclosed_volume` (an independent closed form).
/// Both are exact up to roundoff (the trapezoid/Gauss rules are exact here), so 1e-12.
#[test]
fn undeformed_volume_is_the_pappus_volume() {
    for (psi0, aspect) in [(116.6, 2.688), (40.0, 1.2), (90.0, 5.0), (170.0, 10.0)] {
        let g = geometry(psi0, aspect);
        let q = VolumeQuadrature::new(g, N_PHI, N_PSI);
        let v = q.volume(&FreeField::default());
        let v0 = g.enclosed_volume();
        eprintln!("ψ0 = {psi0}°, a/b = {aspect}: V = {v:.15e}, Pappus {v0:.15e}");
        assert!((v - v0).abs() <= 1e-12 * v0, "{v} vs {v0}");
        // The sidewall flux alone is the outward one: R_φ × R_ψ = b (a + b cos ψ) η1.
        let s = &q.sidewall;
        let (_, rp, rs) = point_and_tangents(&g, s, &FreeField::default(), 0.7, 0.4);
        let [e1, _, _] = frame(0.7, 0.4);
        let n = cross(rp, rs);
        let expected = g.tube_radius() * (g.torus_radius() + g.tube_radius() * 0.4_f64.cos());
        assert!(norm(add(n, scale(-expected, e1))) <= 1e-14 * expected);
    }
}

/// The analytic tangents used in the flux integrand agree with 4th-order central differences
/// of the library's `surface_point` (with the fields re-evaluated at φ ± h). Step h = 1e-3:
/// truncation ≈ h⁴/30 · |R⁽⁵⁾| ≲ 1e-13 |R|, roundoff ≈ 1e-16 |R| / h = 1e-13 |R|; tolerance
/// 1e-9 relative to |R_ψ| ~ b.
#[test]
fn analytic_tangents_match_finite_differences() {
    let g = default_geometry();
    let q = VolumeQuadrature::new(g, N_PHI, N_PSI);
    let s = &q.sidewall;
    let field = probes().pop().unwrap().1.scaled(0.05);
    let point = |phi: f64, psi: f64| {
        let (x, _) = field.sample(phi);
        let t = tyre::TreadDisplacement {
            radial: x[0],
            circumferential: x[1],
            lateral: x[2],
        };
        tyre::sidewall::surface_point(&g, s, phi, psi, t)
    };
    let h = 1e-3;
    let fd = |f: &dyn Fn(f64) -> V3| {
        let (p2, p1, m1, m2) = (f(2.0 * h), f(h), f(-h), f(-2.0 * h));
        let mut out = [0.0; 3];
        for i in 0..3 {
            out[i] = (-p2[i] + 8.0 * p1[i] - 8.0 * m1[i] + m2[i]) / (12.0 * h);
        }
        out
    };
    let psi0 = g.bead_half_angle();
    for &phi in &[0.0, 1.1, 2.9, 5.0] {
        for &psi in &[-0.9 * psi0, -0.3, 0.2, 0.75 * psi0] {
            let (r, rp, rs) = point_and_tangents(&g, s, &field, phi, psi);
            let r_lib = point(phi, psi);
            assert!(norm(add(r, scale(-1.0, r_lib))) <= 1e-15 * norm(r));
            let rp_fd = fd(&|d| point(phi + d, psi));
            let rs_fd = fd(&|d| point(phi, psi + d));
            let ep = norm(add(rp, scale(-1.0, rp_fd))) / norm(rp);
            let es = norm(add(rs, scale(-1.0, rs_fd))) / norm(rs);
            assert!(
                ep <= 1e-9 && es <= 1e-9,
                "φ={phi}, ψ={psi}: {ep:.2e} {es:.2e}"
            );
        }
    }
}

/// The library's own R(φ, ψ) equals `a e_x + b[(1+u1)η1 + u2η2 + u3η3]` built from the frame
/// definitions of (1.1) (guards the disc-frame conventions used by every check here).
#[test]
fn surface_point_uses_the_toroidal_frame_of_1_1() {
    let g = default_geometry();
    let (a, b) = (g.torus_radius(), g.tube_radius());
    for &(phi, psi) in &[(0.3, 0.5), (2.0, -1.5), (4.4, 1.9)] {
        let d = tyre::SidewallDisplacement {
            normal: 0.03,
            meridional: -0.02,
            circumferential: 0.05,
        };
        let r = tyre::sidewall::point_from_displacement(&g, phi, psi, d);
        let [e1, e2, e3] = frame(phi, psi);
        let ex = [phi.cos(), 0.0, -phi.sin()];
        let mine = add(
            scale(a, ex),
            scale(
                b,
                add(
                    add(scale(1.0 + d.normal, e1), scale(d.meridional, e2)),
                    scale(d.circumferential, e3),
                ),
            ),
        );
        assert!(norm(add(r, scale(-1.0, mine))) <= 1e-15 * norm(r));
    }
}

#[test]
fn volume_expansion_matches_1_13_for_the_default_tyre() {
    let worst = check_geometry(default_geometry(), "default");
    eprintln!("default tyre: worst relative difference {worst:.2e}");
}

#[test]
fn volume_expansion_matches_1_13_across_geometries() {
    for (psi0, aspect) in [
        (40.0, 1.2),
        (70.0, 10.0),
        (90.0, 3.0),
        (116.6, 2.7),
        (150.0, 5.0),
        (170.0, 1.5),
    ] {
        let worst = check_geometry(geometry(psi0, aspect), &format!("ψ0={psi0}° a/b={aspect}"));
        eprintln!("ψ0 = {psi0}°, a/b = {aspect}: worst relative difference {worst:.2e}");
    }
}

/// Each n_k read off the volume alone, from probes that isolate it:
/// `u = 1`: `−pΔV = 2π (n0 ε + ½ n1 ε²)`; `v = 1`: `π n2 ε²`; `w = 1`: `π n3 ε²`;
/// `u = sin 2φ, v = cos 2φ`: `ε² π (½ n1 + ½ n2 + 2 n12)`.
#[test]
fn coefficients_read_off_the_volume_match_the_library() {
    for g in [
        default_geometry(),
        geometry(60.0, 4.0),
        geometry(160.0, 1.3),
    ] {
        let q = VolumeQuadrature::new(g, N_PHI, N_PSI);
        let lib = library_coefficients(&g, PRESSURE);
        let all = probes();
        let get = |name: &str| {
            let field = &all.iter().find(|(n, _)| *n == name).unwrap().1;
            pressure_potential_orders(&q, field, PRESSURE)
        };
        let [u1, u2] = get("u = 1");
        let n0 = u1 / TAU;
        let n1 = u2 / PI;
        let n2 = get("v = 1")[1] / PI;
        let n3 = get("w = 1")[1] / PI;
        let n12 = (get("u = sin 2φ, v = cos 2φ")[1] / PI - 0.5 * (n1 + n2)) / 2.0;
        let n1_harmonic = get("u = cos 3φ")[1] / (0.5 * PI);
        let volume = [n0, n1, n2, n3, n12];
        eprintln!(
            "ψ0 = {:.1}°, a/b = {:.3}, p = {PRESSURE} Pa",
            g.bead_half_angle().to_degrees(),
            g.aspect_ratio()
        );
        for ((name, x), y) in ["n0", "n1", "n2", "n3", "n12"]
            .iter()
            .zip(volume)
            .zip(lib.to_array())
        {
            let rel = (x - y).abs() / y.abs();
            eprintln!("  {name:>3}: volume {x:+.12e} N·m, library {y:+.12e} N·m, rel {rel:.1e}");
            assert!(rel <= TOL, "{name}: {x} vs {y}");
        }
        let rel = (n1_harmonic - lib.n1).abs() / lib.n1.abs();
        eprintln!("  n1 from u = cos 3φ: {n1_harmonic:+.12e} (rel {rel:.1e})");
        assert!(rel <= TOL);
    }
}

/// The volume route checks the D1.7–D1.8 algebra for *any* second-order correction z1: with
/// the printed reading of (1.12) in both the kinematics and the coefficients the two sides
/// agree as well (to the same 1e-8), while mixing readings fails at second order. This shows
/// the comparison above is sensitive to z1 (A11, A33, A22), not only to the first-order field.
#[test]
fn volume_route_is_sensitive_to_the_second_order_correction() {
    let g = default_geometry();
    let q = VolumeQuadrature::with_reading(g, N_PHI, N_PSI, tyre::Reading::Printed);
    let printed = tyre::stiffness::coefficients(
        &g,
        PRESSURE,
        tyre::Reading::Printed,
        tyre::stiffness::Method::ClosedForm,
    );
    let consistent = library_coefficients(&g, PRESSURE);
    for (name, field) in probes() {
        let [first, second] = pressure_potential_orders(&q, &field, PRESSURE);
        let [e1, e2, s1, s2] = potential_113(&printed, &field, N_PHI);
        let [_, c2, _, _] = potential_113(&consistent, &field, N_PHI);
        let d1 = (first - e1).abs() / s1.max(s2);
        let d2 = (second - e2).abs() / s2;
        let mixed = (second - c2).abs() / s2;
        eprintln!(
            "printed {name:>24}: rel ε¹ {d1:.1e}, ε² {d2:.1e}; vs consistent n_k {mixed:.1e}"
        );
        assert!(d1 <= TOL && d2 <= TOL, "{name}: {d1} {d2}");
        assert!(mixed > 1e-2, "{name}: readings indistinguishable ({mixed})");
    }
}
