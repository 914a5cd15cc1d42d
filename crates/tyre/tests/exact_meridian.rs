//! Exact circular half-fibres for in-plane meridian deformations (issue check 3).
//!
//! Physics: with `v = 0` every meridian section stays in its own plane, so the enclosed volume is
//! `V = ∫ Q(u(φ), w(φ)) dφ` with `Q = ∬ ρ dρ dy` over the meridian region bounded by the two
//! half-fibres and the straight rim chord between the beads. The paper's hypotheses — each
//! fibre is inextensible and has constant curvature (an inextensible thread clamped at its ends
//! under uniform pressure is a circular arc), the beads are fixed and the tread point sits where
//! `u, w` put it — can be realised *exactly*: each half-fibre is the circular arc of length
//! `b ψ0` from its bead `(a + b cos ψ0, ±b sin ψ0)` to the tread point `(r(1 + u), r w)`.
//! With `−p ΔV = ∫ [n0 u + ½ n1 u² + ½ n3 w²] dφ` (D1.8 with v = 0) this gives, with no
//! linearisation at all,
//!
//! `n0 = −p ∂Q/∂u`, `n1 = −p ∂²Q/∂u²`, `n3 = −p ∂²Q/∂w²` at `u = w = 0`, and `∂²Q/∂u∂w = 0`.
//!
//! `Q` is computed in closed form (triangle + two circular segments, each piece free of
//! cancellation), its derivatives by Chebyshev interpolation on a small interval (see
//! [`derivatives_at_zero`]). The same exact arcs also check the library's second-order
//! sidewall displacement point by point.

mod common;

use common::*;
use std::f64::consts::TAU;
use std::num::NonZeroUsize;
use tyre::sidewall::{point_from_displacement, Sidewall, TreadDisplacement};
use tyre::stiffness::{coefficients, Method};
use tyre::{Reading, TorusGeometry};

type P2 = [f64; 2];

/// A circular arc traversed counter-clockwise about its centre.
#[derive(Debug, Clone, Copy)]
struct Arc {
    centre: P2,
    radius: f64,
    /// Central angle (turning angle) θ ∈ (0, 2π).
    theta: f64,
    /// Polar angle of the start point about the centre.
    start: f64,
    /// Half-chord direction data: chord midpoint and the unit normal pointing into the bulge.
    mid: P2,
    bulge: P2,
    chord: f64,
}

/// Solves `sin x / x = s` for `x ∈ (0, π)`, `0 < s < 1` (`sinc` is strictly decreasing there,
/// so the root is unique: there is no branch to choose). Newton from `guess`, safeguarded by
/// bisection on the bracket; converges to a few ulps.
fn inverse_sinc(s: f64, guess: f64) -> f64 {
    assert!(s > 0.0 && s < 1.0, "chord/length = {s} out of (0, 1)");
    let g = |x: f64| x.sin() / x - s;
    let (mut lo, mut hi) = (1e-12, std::f64::consts::PI);
    let mut x = guess.clamp(lo, hi);
    for _ in 0..200 {
        let gx = g(x);
        if gx > 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let dg = (x * x.cos() - x.sin()) / (x * x);
        let mut next = x - gx / dg;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - x).abs() <= 1e-16 * x {
            return next;
        }
        x = next;
    }
    x
}

/// The circular arc of length `len` from `p` to `q` whose centre lies to the left of `p → q`
/// (so it is traversed counter-clockwise and bulges to the right of the chord).
fn arc_through(p: P2, q: P2, len: f64, guess_half_angle: f64) -> Arc {
    let d = [q[0] - p[0], q[1] - p[1]];
    let chord = (d[0] * d[0] + d[1] * d[1]).sqrt();
    let x = inverse_sinc(chord / len, guess_half_angle);
    let theta = 2.0 * x;
    let radius = len / theta;
    let t = [d[0] / chord, d[1] / chord];
    let left = [-t[1], t[0]];
    let mid = [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
    let off = radius * x.cos();
    let centre = [mid[0] + off * left[0], mid[1] + off * left[1]];
    Arc {
        centre,
        radius,
        theta,
        start: (p[1] - centre[1]).atan2(p[0] - centre[0]),
        mid,
        bulge: [-left[0], -left[1]],
        chord,
    }
}

impl Arc {
    fn point(&self, angle: f64) -> P2 {
        [
            self.centre[0] + self.radius * angle.cos(),
            self.centre[1] + self.radius * angle.sin(),
        ]
    }

    /// `(area, ∬ X dA)` of the circular segment between the chord and the arc, X being the
    /// first local coordinate. Area `A = ∫ h dt`, moment about the chord `M = ∫ ½ h² dt` with
    /// the height `h(t) = (c²/4 − t²)/(√(R² − t²) + R cos(θ/2))` (no cancellation for small θ),
    /// by 40-point Gauss–Legendre for θ/2 < 1 (the branch point t = R lies outside the Bernstein
    /// ellipse of parameter ≥ 1.8, error < 1e-20); closed forms `R²(θ − sin θ)/2`,
    /// `R³[⅔ sin³(θ/2) − (θ/2 − sin(θ/2)cos(θ/2)) cos(θ/2)]` for θ/2 ≥ 1 (no cancellation there).
    fn segment(&self, rule: &gauss_quad::GaussLegendre) -> (f64, f64) {
        let x = 0.5 * self.theta;
        let r = self.radius;
        let half = 0.5 * self.chord;
        let (area, moment) = if x < 1.0 {
            let h = |t: f64| (half * half - t * t) / ((r * r - t * t).sqrt() + r * x.cos());
            (
                rule.integrate(-half, half, h),
                rule.integrate(-half, half, |t| 0.5 * h(t).powi(2)),
            )
        } else {
            let (s, c) = x.sin_cos();
            (
                0.5 * r * r * (self.theta - self.theta.sin()),
                r.powi(3) * (2.0 / 3.0 * s.powi(3) - (x - s * c) * c),
            )
        };
        (area, area * self.mid[0] + moment * self.bulge[0])
    }
}

/// The meridian section of one geometry with exact circular half-fibres.
struct Meridian {
    /// Bead radius `ρ_b = a + b cos ψ0` (origin of the local X = ρ − ρ_b).
    rho_b: f64,
    /// Bead half-width `b sin ψ0`.
    half_width: f64,
    /// Tread point of the undeformed section in local coordinates, `b (1 − cos ψ0)`.
    x0: f64,
    r: f64,
    b: f64,
    psi0: f64,
    rule: gauss_quad::GaussLegendre,
}

struct Section {
    right: Arc,
    left: Arc,
    tread: P2,
}

impl Meridian {
    fn new(g: &TorusGeometry) -> Self {
        let (b, psi0) = (g.tube_radius(), g.bead_half_angle());
        Self {
            rho_b: g.bead_radius(),
            half_width: g.bead_half_width(),
            x0: 2.0 * b * (0.5 * psi0).sin().powi(2),
            r: g.tread_radius(),
            b,
            psi0,
            rule: gauss_quad::GaussLegendre::new(NonZeroUsize::new(40).unwrap()),
        }
    }

    fn length(&self) -> f64 {
        self.b * self.psi0
    }

    /// The two exact half-fibres for the tread displacement `(u, w)`.
    fn section(&self, u: f64, w: f64) -> Section {
        let tread = [self.x0 + self.r * u, self.r * w];
        let top = [0.0, self.half_width];
        let bottom = [0.0, -self.half_width];
        let guess = 0.5 * self.psi0;
        Section {
            right: arc_through(tread, top, self.length(), guess),
            left: arc_through(bottom, tread, self.length(), guess),
            tread,
        }
    }

    /// `Q(u, w) = ∬ ρ dρ dy`, m³/rad: triangle (tread point, both beads) plus the two
    /// circular segments (each between a chord and its arc, on the outer side).
    fn q(&self, u: f64, w: f64) -> f64 {
        let s = self.section(u, w);
        let [xt, _] = s.tread;
        let tri_area = xt * self.half_width;
        let tri_moment = tri_area * xt / 3.0;
        let (ar, mr) = s.right.segment(&self.rule);
        let (al, ml) = s.left.segment(&self.rule);
        self.rho_b * (tri_area + ar + al) + (tri_moment + mr + ml)
    }

    /// Tread-displacement amplitudes at which a half-fibre would become straight (chord =
    /// length): `Q` is singular there, so it bounds the interpolation interval.
    fn straightening(&self) -> (f64, f64) {
        let l = self.length();
        let du = ((l * l - self.half_width.powi(2)).sqrt() - self.x0) / self.r;
        let dw = ((l * l - self.x0.powi(2)).sqrt() - self.half_width) / self.r;
        (du, dw)
    }

    /// Undeformed chord over r: the chord length `√(ΔX² + ΔY²)` has complex branch points at
    /// tread displacements of about this size, the other bound on the analyticity radius of Q.
    fn chord_scale(&self) -> f64 {
        self.x0.hypot(self.half_width) / self.r
    }
}

/// `(f'(0), f''(0))` from the Chebyshev interpolant of degree `n` on `[−h, h]`.
/// At the centre `T_j'(0) = j sin(jπ/2)` and `T_j''(0) = −j² cos(jπ/2)`.
fn derivatives_at_zero(f: &dyn Fn(f64) -> f64, h: f64, n: usize) -> (f64, f64) {
    let nf = n as f64;
    let values: Vec<f64> = (0..=n)
        .map(|k| f(h * (std::f64::consts::PI * k as f64 / nf).cos()))
        .collect();
    let (mut d1, mut d2) = (0.0, 0.0);
    for j in 0..=n {
        let mut a = 0.0;
        for (k, fk) in values.iter().enumerate() {
            let w = if k == 0 || k == n { 0.5 } else { 1.0 };
            a += w * fk * (std::f64::consts::PI * (j * k) as f64 / nf).cos();
        }
        a *= 2.0 / nf;
        if j == 0 || j == n {
            a *= 0.5;
        }
        let jf = j as f64;
        let ang = 0.5 * std::f64::consts::PI * jf;
        d1 += a * jf * ang.sin();
        d2 -= a * jf * jf * ang.cos();
    }
    (d1 / h, d2 / (h * h))
}

/// `([n0, n1, n3], Q_uw / Q_uu, error estimate)` from the exact section. The Chebyshev degree
/// is 20 on `[−h, h]` with `h = 0.3 ×` the distance to the nearest singularity of Q (the
/// straightening amplitude, or the chord scale for the complex branch points of the chord
/// length): the interpolation error then decays like `6.5^−20 ≈ 1e-16`, leaving roundoff
/// `≈ 1e-16 Q / h²` in the second derivatives. The error estimate is the change of the
/// coefficients when h is reduced to `0.6 h`, relative to `|n0|` for n0 and to
/// `max(|n1|, |n3|)` for the second derivatives (n3 is tiny for ψ0 → π, where its own relative
/// error is larger).
fn exact_coefficients(g: &TorusGeometry, p: f64) -> ([f64; 3], f64, f64) {
    let m = Meridian::new(g);
    let (du, dw) = m.straightening();
    let derive = |h_u: f64, h_w: f64| {
        let (qu, quu) = derivatives_at_zero(&|u| m.q(u, 0.0), h_u, 20);
        let (_, qww) = derivatives_at_zero(&|w| m.q(0.0, w), h_w, 20);
        [-p * qu, -p * quu, -p * qww]
    };
    let cs = m.chord_scale();
    let (hu, hw) = (0.3 * du.min(cs), 0.3 * dw.min(cs));
    let n = derive(hu, hw);
    let n_small = derive(0.6 * hu, 0.6 * hw);
    let second = n[1].abs().max(n[2].abs());
    let spread = [n[0].abs(), second, second]
        .iter()
        .zip(n.iter().zip(n_small))
        .map(|(scale, (a, b))| (a - b).abs() / scale)
        .fold(0.0, f64::max);
    // Mixed derivative by the 4-point stencil: zero by the mirror symmetry y → −y.
    let h = hu.min(hw);
    let quw = (m.q(h, h) - m.q(h, -h) - m.q(-h, h) + m.q(-h, -h)) / (4.0 * h * h);
    (n, quw / (n[1] / -p), spread)
}

const PSI0_GRID: [f64; 6] = [30.0, 60.0, 90.0, 116.6, 150.0, 179.0];
const ASPECT_GRID: [f64; 4] = [1.2, 2.7, 5.0, 10.0];

/// The exact section of the undeformed tyre is the torus section: `θ = ψ0`, `R = b`, and
/// `2π Q(0, 0)` is the Pappus volume (closed form in `TorusGeometry`). Roundoff only: 1e-13.
#[test]
fn undeformed_exact_section_is_the_torus_section() {
    for psi0 in PSI0_GRID {
        for aspect in ASPECT_GRID {
            let g = geometry(psi0, aspect);
            let m = Meridian::new(&g);
            let s = m.section(0.0, 0.0);
            for arc in [s.right, s.left] {
                assert!((arc.theta - g.bead_half_angle()).abs() <= 1e-12);
                assert!((arc.radius - g.tube_radius()).abs() <= 1e-13 * g.tube_radius());
                assert!(
                    (arc.centre[0] + g.tube_radius() * g.bead_half_angle().cos()).abs() <= 1e-13
                );
                assert!(arc.centre[1].abs() <= 1e-13);
            }
            let v = TAU * m.q(0.0, 0.0);
            let v0 = g.enclosed_volume();
            assert!(
                (v - v0).abs() <= 1e-13 * v0,
                "ψ0={psi0} a/b={aspect}: {v} vs {v0}"
            );
        }
    }
}

/// The exact arcs keep their length and end points for finite (u, w).
#[test]
fn exact_arcs_meet_their_end_conditions() {
    let g = default_geometry();
    let m = Meridian::new(&g);
    let s = m.section(0.03, -0.02);
    let len = m.length();
    let r = s.right;
    let l = s.left;
    let dist = |a: P2, b: P2| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
    assert!((r.radius * r.theta - len).abs() <= 1e-14 * len);
    assert!(dist(r.point(r.start), s.tread) <= 1e-14);
    assert!(dist(r.point(r.start + r.theta), [0.0, m.half_width]) <= 1e-14);
    assert!(dist(l.point(l.start), [0.0, -m.half_width]) <= 1e-14);
    assert!(dist(l.point(l.start + l.theta), s.tread) <= 1e-14);
}

/// n0, n1, n3 of the consistent reading against the exact arcs over the whole grid.
/// Tolerance 1e-8 relative: the exact route's own error (interpolation + roundoff, estimated
/// from two interval sizes and printed) is ≲ 1e-10 on this grid.
#[test]
fn consistent_coefficients_match_exact_circular_fibres() {
    let mut worst: f64 = 0.0;
    for psi0 in PSI0_GRID {
        for aspect in ASPECT_GRID {
            let g = geometry(psi0, aspect);
            let lib = coefficients(&g, PRESSURE, Reading::Consistent, Method::ClosedForm);
            let ([n0, n1, n3], mixed, spread) = exact_coefficients(&g, PRESSURE);
            let rel = [
                (n0 - lib.n0).abs() / lib.n0.abs(),
                (n1 - lib.n1).abs() / lib.n1.abs(),
                (n3 - lib.n3).abs() / lib.n3.abs(),
            ];
            eprintln!(
                "ψ0 = {psi0:>5}°, a/b = {aspect:>4}: n0 {n0:+.10e} ({:.1e}), n1 {n1:+.10e} ({:.1e}), \
                 n3 {n3:+.10e} ({:.1e}); Q_uw/Q_uu {mixed:.1e}; self-consistency {spread:.1e}",
                rel[0], rel[1], rel[2]
            );
            assert!(spread <= 1e-9, "exact route not converged: {spread}");
            assert!(mixed.abs() <= 1e-9, "Q_uw / Q_uu = {mixed}");
            for (name, e) in ["n0", "n1", "n3"].iter().zip(rel) {
                assert!(e <= 1e-8, "ψ0={psi0} a/b={aspect}: {name} rel {e:.2e}");
            }
            worst = worst.max(rel.into_iter().fold(0.0, f64::max));
        }
    }
    eprintln!("worst relative difference library vs exact arcs: {worst:.2e}");
}

/// Erratum E1.3: (1.12) read literally (no change of fibre curvature, so the half-fibres change
/// length at second order) gives n1, n3 far from the exact arcs — by more than 10 % at the
/// default tyre (n0 is first order and unaffected).
#[test]
fn printed_reading_misses_the_exact_second_order_coefficients() {
    let g = default_geometry();
    let printed = coefficients(&g, PRESSURE, Reading::Printed, Method::ClosedForm);
    let ([n0, n1, n3], _, _) = exact_coefficients(&g, PRESSURE);
    let e0 = (printed.n0 - n0).abs() / n0.abs();
    let e1 = (printed.n1 - n1).abs() / n1.abs();
    let e3 = (printed.n3 - n3).abs() / n3.abs();
    eprintln!(
        "printed: n0 {:+.6e} ({e0:.1e}), n1 {:+.6e} vs exact {n1:+.6e} ({e1:.1e}), n3 {:+.6e} vs exact {n3:+.6e} ({e3:.1e})",
        printed.n0, printed.n1, printed.n3
    );
    assert!(e0 <= 1e-8);
    assert!(
        e1 > 0.1 || e3 > 0.1,
        "printed n1 off by {e1:.3}, n3 by {e3:.3}"
    );
}

/// Maximum over the fibre of the normal and tangential components (along the undeformed
/// η1, η2) of `library point − exact material point`, and of the distance of the library point
/// from the exact circle, m, for the tread displacement `(u, w)`. The material point at ψ lies
/// at arc length `b|ψ|` from the tread point on the exact (inextensible) arc.
fn displacement_errors(g: &TorusGeometry, s: &Sidewall, u: f64, w: f64) -> [f64; 3] {
    let m = Meridian::new(g);
    let sec = m.section(u, w);
    let t = TreadDisplacement {
        radial: u,
        circumferential: 0.0,
        lateral: w,
    };
    let mut err = [0.0_f64; 3];
    let samples = 48;
    for side in [1.0, -1.0] {
        for k in 1..=samples {
            let psi = side * m.psi0 * k as f64 / samples as f64;
            let arc = if side > 0.0 { sec.right } else { sec.left };
            let along = m.b * psi.abs() / arc.radius;
            let angle = if side > 0.0 {
                arc.start + along
            } else {
                arc.start + arc.theta - along
            };
            let [xe, ye] = arc.point(angle);
            let exact = [xe + m.rho_b, ye];
            let lib = point_from_displacement(g, 0.0, psi, s.displacement(psi, t));
            let e = [lib[0] - exact[0], lib[1] - exact[1]];
            let (sp, cp) = psi.sin_cos();
            let normal = e[0] * cp + e[1] * sp;
            let tangential = -e[0] * sp + e[1] * cp;
            let local = [lib[0] - m.rho_b - arc.centre[0], lib[1] - arc.centre[1]];
            let off_circle = (local[0].hypot(local[1]) - arc.radius).abs();
            err[0] = err[0].max(normal.abs());
            err[1] = err[1].max(tangential.abs());
            err[2] = err[2].max(off_circle);
        }
    }
    err
}

/// The library's second-order sidewall displacement against the exact arcs, point by point.
///
/// * Shape: the distance of the library's point from the exact circle, and the normal
///   component of its offset from the exact material point, are O(ε³): halving ε divides them
///   by ≈ 8. The band 6.5..9.5 allows the O(ε⁴) correction at ε ≤ 0.05 × the straightening
///   distance (relative correction ≲ 10 %).
/// * Tangential: the library carries the meridional correction z2 (D1.6b) that keeps ψ a
///   material (arc-length) coordinate, so the tangential offset is O(ε³) too: ratio ≈ 8 (same
///   band). Without z2 it would be O(ε²), ratio ≈ 4; tangential offsets do no pressure work at
///   this order, so the coefficients do not depend on z2, but the 3D shape does.
#[test]
fn second_order_displacement_matches_exact_arcs_to_third_order() {
    for g in [
        default_geometry(),
        geometry(60.0, 5.0),
        geometry(150.0, 1.5),
    ] {
        let s = Sidewall::new(&g, Reading::Consistent);
        let m = Meridian::new(&g);
        let (du, dw) = m.straightening();
        let eps = 0.05 * du.min(dw);
        for (big_u, big_w) in [(1.0, 0.0), (0.0, 1.0), (1.0, -0.6)] {
            let e1 = displacement_errors(&g, &s, eps * big_u, eps * big_w);
            let e2 = displacement_errors(&g, &s, 0.5 * eps * big_u, 0.5 * eps * big_w);
            let ratio = [e1[0] / e2[0], e1[1] / e2[1], e1[2] / e2[2]];
            eprintln!(
                "ψ0 = {:.1}°, a/b = {:.2}, ε = {eps:.3e}, (U, W) = ({big_u}, {big_w}): \
                 normal {:.2e} (ratio {:.3}), tangential {:.2e} (ratio {:.3}), off-circle {:.2e} (ratio {:.3}); \
                 |displacement| ~ {:.2e} m",
                g.bead_half_angle().to_degrees(),
                g.aspect_ratio(),
                e1[0],
                ratio[0],
                e1[1],
                ratio[1],
                e1[2],
                ratio[2],
                eps * g.tread_radius()
            );
            assert!((6.5..=9.5).contains(&ratio[0]), "normal ratio {}", ratio[0]);
            assert!(
                (6.5..=9.5).contains(&ratio[2]),
                "off-circle ratio {}",
                ratio[2]
            );
            assert!(
                (6.5..=9.5).contains(&ratio[1]),
                "tangential ratio {}",
                ratio[1]
            );
        }
    }
}
