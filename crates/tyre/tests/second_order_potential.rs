//! The complete second-order potential under tread inextensibility (issue check 4, D1.11).
//!
//! Physics: the tread is inextensible, (1.4): `(1 + u + v')² + (v − u')² + w'² = 1`. To second
//! order this forces `u = −v' − ½[(v + v'')² + w'²] + O(3)`, so `∫ u dφ` is of *second* order
//! and the first-order term `n0 u` of the pressure potential contributes at second order.
//! Substituting into `−p ΔV = ∫ [n0 u + ½ n1 u² + ½ n2 v² + ½ n3 w² + n12 u' v] dφ` gives the
//! complete potential (erratum E1.5)
//!
//! `Π_c = ½ ∫ [(n1 + 2 n12) v'² + n2 v² + n3 w² − n0 ((v + v'')² + w'²)] dφ`,
//!
//! not the paper's `Π`, which drops the `n0` term.
//!
//! The check is independent of (1.11) and D1.8: for `v = ε V`, `w = ε W` and `u` as above, the
//! enclosed volume of the 3D surface (1.1) (divergence theorem, machinery of
//! `pressure_volume.rs`) gives `−p ΔV(ε)`, which must equal
//! `Π_c(ε) = tyre::derived::complete_potential(..)` up to O(ε³). Two views:
//!
//! * `ΔV(ε)` is exactly a polynomial (degree 12) in ε, so its ε¹ and ε² coefficients are
//!   recovered exactly: `−p c1 = 0` and `−p c2 = Π_c(1)`.
//! * At finite ε the difference `−p ΔV(ε) − Π_c(ε)` is O(ε³): halving ε divides it by ≈ 8.

mod common;

use common::*;
use std::f64::consts::TAU;
use tyre::derived::complete_potential;

/// Trapezoid points in φ: `u` has harmonics ≤ 6, `R` (quadratic in u, v, w) ≤ 12, the cubic
/// flux integrand ≤ 36 < 96, so the rule is exact.
const N_PHI: usize = 96;
const N_PSI: usize = 32;
/// Samples passed to `complete_potential` (its trigonometric interpolant is exact for fields
/// of degree 3 < 64/2).
const N_SAMPLES: usize = 64;

/// `v = ε V`, `w = ε W`, `u = −v' − ½[(v + v'')² + w'²]`: inextensible to second order.
struct Inextensible {
    v: Trig,
    w: Trig,
}

impl Inextensible {
    fn scaled(&self, eps: f64) -> Self {
        Self {
            v: self.v.scaled(eps),
            w: self.w.scaled(eps),
        }
    }

    fn samples(&self) -> (Vec<f64>, Vec<f64>) {
        let phis = (0..N_SAMPLES).map(|j| TAU * j as f64 / N_SAMPLES as f64);
        (
            phis.clone().map(|p| self.v.value(p)).collect(),
            phis.map(|p| self.w.value(p)).collect(),
        )
    }
}

impl TreadField for Inextensible {
    fn sample(&self, phi: f64) -> (V3, V3) {
        let d = |f: &Trig, k| f.derivative(k, phi);
        let (v0, v1, v2, v3) = (d(&self.v, 0), d(&self.v, 1), d(&self.v, 2), d(&self.v, 3));
        let (w0, w1, w2) = (d(&self.w, 0), d(&self.w, 1), d(&self.w, 2));
        let s = v0 + v2;
        let u = -v1 - 0.5 * (s * s + w1 * w1);
        let du = -v2 - s * (v1 + v3) - w1 * w2;
        ([u, v0, w0], [du, v1, w1])
    }
}

/// Constant, m = 1, 2, 3 harmonics in both fields (constant v: rigid rotation of the tread
/// relative to the rim; constant w: lateral shift).
fn probe() -> Inextensible {
    Inextensible {
        v: Trig(vec![
            (0, 0.4, 0.0),
            (1, 0.5, 0.0),
            (2, 0.0, 0.3),
            (3, -0.2, 0.1),
        ]),
        w: Trig(vec![
            (0, 0.3, 0.0),
            (1, 0.0, -0.4),
            (2, 0.25, 0.0),
            (3, 0.0, 0.15),
        ]),
    }
}

/// Maximum over φ of the residual of (1.4) for the field.
fn inextensibility_residual(f: &Inextensible) -> f64 {
    (0..N_PHI)
        .map(|j| {
            let phi = TAU * j as f64 / N_PHI as f64;
            let ([u, v, w], [du, dv, dw]) = f.sample(phi);
            let _ = w;
            ((1.0 + u + dv).powi(2) + (v - du).powi(2) + dw * dw - 1.0).abs()
        })
        .fold(0.0, f64::max)
}

/// (1.4) holds to O(ε³): the residual at ε = 1e-2 is 8× (band 7..9: the O(ε⁴) part changes the
/// ratio by O(ε) ≈ 1e-2 relative, times O(1) field ratios) that at ε/2, and again at 5e-3.
#[test]
fn chosen_u_satisfies_tread_inextensibility_to_second_order() {
    let f = probe();
    let mut prev: Option<f64> = None;
    for eps in [1e-2, 5e-3, 2.5e-3] {
        let r = inextensibility_residual(&f.scaled(eps));
        if let Some(p) = prev {
            let ratio = p / r;
            eprintln!("(1.4) residual at ε = {eps:.2e}: {r:.3e}, ratio {ratio:.4}");
            assert!((7.0..=9.0).contains(&ratio), "ratio {ratio}");
        } else {
            eprintln!("(1.4) residual at ε = {eps:.2e}: {r:.3e}");
        }
        prev = Some(r);
    }
}

/// Exact ε-expansion of `−p ΔV` for the inextensible probe: the first-order part vanishes
/// (`∫ u = O(ε²)`, `∫ v' = 0`) and the second-order part equals `Π_c`.
///
/// `ΔV(ε)` is a degree-12 polynomial; its coefficients come from the 12 nodes ε = ±kh,
/// k = 1..6, h = 0.02. The Vandermonde solve amplifies roundoff (≈ 1e-16 × V0) by its
/// condition number, observed ≲ 1e-10 relative in c2; tolerance 1e-8. The default tyre and
/// two other geometries; the paper's `Π` (without the n0 term) is shown to miss it.
#[test]
fn volume_second_order_coefficient_is_the_complete_potential() {
    for g in [
        default_geometry(),
        geometry(60.0, 5.0),
        geometry(160.0, 1.4),
    ] {
        let q = VolumeQuadrature::new(g, N_PHI, N_PSI);
        let n = library_coefficients(&g, PRESSURE);
        let f = probe();
        let v0 = q.sidewall_flux(&f.scaled(0.0));
        let dv = |eps: f64| q.sidewall_flux(&f.scaled(eps)) - v0;
        let c = polynomial_coefficients(&dv, 0.02, 12);
        let (first, second, third) = (-PRESSURE * c[0], -PRESSURE * c[1], -PRESSURE * c[2]);
        let (vs, ws) = f.samples();
        let pc = complete_potential(&n, &vs, &ws).unwrap();
        let paper = {
            let mut m = n;
            m.n0 = 0.0;
            complete_potential(&m, &vs, &ws).unwrap()
        };
        let rel = (second - pc).abs() / pc.abs();
        eprintln!(
            "ψ0 = {:.1}°, a/b = {:.2}: −pΔV = ε {first:+.3e} + ε² {second:+.12e} + ε³ {third:+.6e} + …; \
             Π_c = {pc:+.12e} (rel {rel:.1e}); paper's Π = {paper:+.6e}",
            g.bead_half_angle().to_degrees(),
            g.aspect_ratio()
        );
        assert!(first.abs() <= 1e-8 * pc.abs(), "first order {first}");
        assert!(rel <= 1e-8, "second order {second} vs Π_c {pc}");
        // The n0 term is resolved: the paper's Π misses the volume by ≥ 1e-4 relative, i.e.
        // ≥ 1e4 × the tolerance (4 % at the default tyre, 35 % at ψ0 = 160°, 6e-4 at ψ0 = 60°,
        // a/b = 5, where |n0| is small).
        assert!((paper - second).abs() > 1e-4 * pc.abs());
    }
}

/// At finite ε: `diff(ε) = −p ΔV(ε) − Π_c(ε)` is O(ε³). The ratio diff(ε)/diff(ε/2) lies in
/// [6, 10] for ε = 1e-2, 5e-3, 2.5e-3 (≈ 8; the O(ε⁴) term shifts it by O(ε × c4/c3)), and the
/// relative error |diff|/|Π_c| at ε = 1e-3 is below 1e-2 (it is ε × |c3|/|c2| ≈ 1e-3 × O(1)).
/// Roundoff in ΔV (≈ 1e-16 V0 ≈ 3e-18 m³, i.e. ≈ 1e-12 N·m after × p) is far below
/// diff(1.25e-3) here.
#[test]
fn volume_potential_differs_from_complete_potential_at_third_order() {
    let g = default_geometry();
    let q = VolumeQuadrature::new(g, N_PHI, N_PSI);
    let n = library_coefficients(&g, PRESSURE);
    let f = probe();
    let v0 = q.sidewall_flux(&f.scaled(0.0));
    let diff = |eps: f64| {
        let field = f.scaled(eps);
        let pot = -PRESSURE * (q.sidewall_flux(&field) - v0);
        let (vs, ws) = field.samples();
        let pc = complete_potential(&n, &vs, &ws).unwrap();
        (pot - pc, pc)
    };
    for eps in [1e-2, 5e-3, 2.5e-3] {
        let (d1, pc1) = diff(eps);
        let (d2, _) = diff(0.5 * eps);
        let ratio = d1 / d2;
        eprintln!(
            "ε = {eps:.2e}: Π_c = {pc1:+.6e}, diff = {d1:+.4e} (rel {:.2e}); diff(ε)/diff(ε/2) = {ratio:.4}",
            (d1 / pc1).abs()
        );
        assert!((6.0..=10.0).contains(&ratio), "ratio {ratio}");
    }
    let (d, pc) = diff(1e-3);
    let rel = (d / pc).abs();
    eprintln!("ε = 1e-3: relative difference {rel:.3e}");
    assert!(rel < 1e-2);
}
