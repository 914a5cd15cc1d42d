//! The exact-arcs sidewall law (D1.15–D1.18) against independent routes.
//!
//! Physics: a uniform gauge pressure `p` has the potential `−pΔV`. Under the paper's
//! hypotheses each meridian half-fibre is inextensible, of constant curvature, clamped at its
//! bead and ends at the tread point: for `v = 0` it is the circular arc of length `bψ0` from the
//! bead to `(r(1 + u), rw)`, each meridian section stays in its half-plane and `V = ∫Q(u, w)dφ`
//! exactly. The law is `Π = −p[Q(u, w) − Q(0, 0)] + ½n2v² + n12u'v` (D1.17). The checks:
//!
//! * (a) its second-order part is (1.13): `Π(εx) − Π_quadratic(εx) = O(ε³)`;
//! * (b) `∫Π dφ` is `−pΔV` of the deformed 3D surface, by the divergence theorem, for finite
//!   `u(φ), w(φ)` (v = 0);
//! * (c) it is a potential: the work of its force around a closed loop vanishes;
//! * (d) its partials and Hessian are the derivatives of its value;
//! * (e) how far it is from (1.13) at the passenger tyre's deflection at 4 kN;
//! * the cost of keeping `v` at second order: the 3D volume of helical fibres (the exact
//!   inextensible, constant-curvature fibres with the circumferential field (1.10)) at finite
//!   `v` (D1.18).

use std::f64::consts::{PI, TAU};
use std::num::NonZeroUsize;

use tyre::sidewall_law::{DensityTerms, SidewallRangeError};
use tyre::stiffness::{coefficients, Method};
use tyre::{Coefficients, Reading, SidewallLaw, SidewallPotential, TorusGeometry, Tyre};

fn passenger() -> (TorusGeometry, f64) {
    let t = Tyre::preset("passenger").unwrap();
    (*t.geometry(), t.pressure())
}

fn geometry(psi0_deg: f64, aspect: f64) -> TorusGeometry {
    let b = 0.085;
    TorusGeometry::new(aspect * b, b, psi0_deg.to_radians()).unwrap()
}

fn consistent(g: &TorusGeometry, p: f64) -> Coefficients {
    coefficients(g, p, Reading::Consistent, Method::ClosedForm)
}

fn laws(g: &TorusGeometry, p: f64) -> (SidewallPotential, SidewallPotential) {
    let c = consistent(g, p);
    (
        SidewallPotential::new(SidewallLaw::ExactArcs, c, *g, p),
        SidewallPotential::new(SidewallLaw::Quadratic, c, *g, p),
    )
}

/// The outward radial displacement at which a half-fibre becomes straight (chord = bψ0): the
/// edge of the exact law's range for `w = 0` (D1.16).
fn straightening(g: &TorusGeometry) -> f64 {
    let (b, psi0) = (g.tube_radius(), g.bead_half_angle());
    let len = b * psi0;
    let x0 = b * (1.0 - psi0.cos());
    ((len * len - g.bead_half_width().powi(2)).sqrt() - x0) / g.tread_radius()
}

fn density(law: &SidewallPotential, x: [f64; 4]) -> DensityTerms {
    law.try_density(x[0], x[1], x[2], x[3]).unwrap()
}

/// A fixed-seed generator of numbers in [−1, 1) (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// (a) The second-order limit, (1.13): for random directions x, `Π(εx) − Π_q(εx)` falls by 8
/// when ε halves (band 6.5..9.5: the O(ε⁴) correction at ε ≤ 0.2 × the distance `d` to the
/// straightening of a fibre is ≲ 10 %; d = 0.10 for the passenger tyre), so the two laws
/// agree to second order. Also at the origin: the gradient is `(n0, 0, 0, 0)` and the Hessian
/// that of (1.13), to 1e-8 (the accuracy of the consistent closed form against exact arcs,
/// `tests/exact_meridian.rs`).
#[test]
fn exact_law_reduces_to_1_13_at_second_order() {
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    for (g, p) in [
        passenger(),
        (geometry(60.0, 5.0), 2.2e5),
        (geometry(150.0, 1.5), 3.0e5),
    ] {
        let (exact, quad) = laws(&g, p);
        let c = consistent(&g, p);
        let origin = density(&exact, [0.0; 4]);
        assert!(origin.value.abs() <= 1e-12 * c.n0.abs());
        assert!((origin.d_u - c.n0).abs() <= 1e-8 * c.n0.abs());
        assert!(origin.d_w.abs() <= 1e-12 * c.n0.abs());
        let h = exact.density_hessian(0.0, 0.0, 0.0, 0.0);
        let hq = quad.density_hessian(0.0, 0.0, 0.0, 0.0);
        let scale = c.n1.abs().max(c.n3.abs());
        for i in 0..4 {
            for j in 0..4 {
                assert!(
                    (h[i][j] - hq[i][j]).abs() <= 1e-8 * scale,
                    "Hessian ({i}, {j}): {} vs {}",
                    h[i][j],
                    hq[i][j]
                );
            }
        }
        for _ in 0..6 {
            let x = [rng.next(), rng.next(), rng.next(), rng.next()];
            let diff = |eps: f64| {
                let y = x.map(|xi| eps * xi);
                density(&exact, y).value - density(&quad, y).value
            };
            let d0 = straightening(&g);
            let eps = [0.2 * d0, 0.1 * d0, 0.05 * d0];
            let d = eps.map(diff);
            let ratios = [d[0] / d[1], d[1] / d[2]];
            eprintln!(
                "ψ0 = {:.1}°: x = {x:.3?}: Π − Π_q = {:.3e}, {:.3e}, {:.3e} N·m (ratios {:.3}, {:.3})",
                g.bead_half_angle().to_degrees(),
                d[0],
                d[1],
                d[2],
                ratios[0],
                ratios[1]
            );
            for r in ratios {
                assert!((6.5..=9.5).contains(&r), "ratio {r}");
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// An independent construction of the exact half-fibres and of the 3D surface.

type P2 = [f64; 2];
type V3 = [f64; 3];

/// The circular arc of length `len` from `p` to `q` whose centre lies to the left of `p → q`,
/// as `(centre, radius, start angle, turning angle)`; the half-angle `x` solves
/// `sin x / x = chord/len` by bisection (slow and sure: independent of the library's Newton).
fn arc_through(p: P2, q: P2, len: f64) -> (P2, f64, f64, f64) {
    let d = [q[0] - p[0], q[1] - p[1]];
    let chord = d[0].hypot(d[1]);
    let s = chord / len;
    assert!(s > 0.0 && s < 1.0, "no arc: chord/length = {s}");
    let (mut lo, mut hi) = (0.0_f64, PI);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid.sin() / mid > s {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let x = 0.5 * (lo + hi);
    let radius = len / (2.0 * x);
    let left = [-d[1] / chord, d[0] / chord];
    let off = radius * x.cos();
    let centre = [
        0.5 * (p[0] + q[0]) + off * left[0],
        0.5 * (p[1] + q[1]) + off * left[1],
    ];
    let start = (p[1] - centre[1]).atan2(p[0] - centre[0]);
    (centre, radius, start, 2.0 * x)
}

/// `k + 1` points of the arc `(centre, radius, start, turn)`.
fn polyline(arc: (P2, f64, f64, f64), k: usize) -> Vec<P2> {
    let (c, r, start, turn) = arc;
    (0..=k)
        .map(|i| {
            let a = start + turn * i as f64 / k as f64;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

/// Whether the open segments `ab` and `cd` cross.
fn segments_cross(a: P2, b: P2, c: P2, d: P2) -> bool {
    let orient =
        |p: P2, q: P2, r: P2| (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    orient(a, b, c) * orient(a, b, d) < 0.0 && orient(c, d, a) * orient(c, d, b) < 0.0
}

/// D1.16: wherever the law has a value, the section it measures is a simple region: the two
/// half-fibres cross neither each other nor the rim line between the beads (the closing chord
/// of the section) — the condition on the interior angle at the tread point (D1.16) is what
/// excludes the fold near the bead line. Checked on a 25 × 25 grid over a box 5 % larger than
/// the range in u and w for three geometries, with the arcs as polylines of 120 chords.
#[test]
fn the_section_is_simple_wherever_the_law_is_defined() {
    for (g, p) in [
        passenger(),
        (geometry(60.0, 5.0), 2.2e5),
        (geometry(150.0, 1.5), 3.0e5),
    ] {
        let (exact, _) = laws(&g, p);
        let (r, rho_b, hw) = (g.tread_radius(), g.bead_radius(), g.bead_half_width());
        let len = g.tube_radius() * g.bead_half_angle();
        let u_min = rho_b / r - 1.0;
        let u_max = straightening(&g);
        let x0 = g.tube_radius() * (1.0 - g.bead_half_angle().cos());
        let w_max = ((len * len - x0 * x0).sqrt() - hw) / r;
        let mut defined = 0;
        for i in 0..25 {
            for j in 0..25 {
                let u = u_min + (1.05 * u_max - u_min) * (i as f64 + 0.5) / 25.0;
                let w = 1.05 * w_max * (2.0 * (j as f64 + 0.5) / 25.0 - 1.0);
                if exact.try_density(u, 0.0, w, 0.0).is_err() {
                    continue;
                }
                defined += 1;
                let tread = [r * (1.0 + u) - rho_b, r * w];
                let top = polyline(arc_through(tread, [0.0, hw], len), 120);
                let bottom = polyline(arc_through([0.0, -hw], tread, len), 120);
                let rim = ([0.0, -hw], [0.0, hw]);
                // The chord that ends at a bead touches the rim line there: skip it.
                for arc in [&top[..top.len() - 1], &bottom[1..]] {
                    for s in arc.windows(2) {
                        assert!(
                            !segments_cross(s[0], s[1], rim.0, rim.1),
                            "u = {u}, w = {w}: a fibre crosses the rim line"
                        );
                    }
                }
                for (k, a) in top.windows(2).enumerate() {
                    for (m, b) in bottom.windows(2).enumerate() {
                        // The two arcs meet at the tread point: the end chords share it.
                        if k == 0 && m == bottom.len() - 2 {
                            continue;
                        }
                        assert!(
                            !segments_cross(a[0], a[1], b[0], b[1]),
                            "u = {u}, w = {w}: the fibres cross"
                        );
                    }
                }
            }
        }
        eprintln!(
            "ψ0 = {:.1}°: {defined} of 625 grid states inside the range, all simple",
            g.bead_half_angle().to_degrees()
        );
        assert!(defined > 100);
    }
}

/// Tread fields `(u, v, w)` as functions of φ.
type Field = dyn Fn(f64) -> [f64; 3];

/// The deformed sidewall at `(φ, half, t)` in the meridian frame of φ: `(ρ, y, c)` and
/// `∂(ρ, y, c)/∂t`. `half = 0`: the fibre from the bead at `y < 0` to the tread point, `t` from
/// bead to tread; `half = 1`: from the tread point to the bead at `y > 0`. So `t` runs with ψ,
/// and the surface normal `R_φ × R_t` points out of the air.
///
/// Each half-fibre is a helix (D1.18): its projection on the meridian plane is the circular arc
/// of length `L_m = √(L² − r²v²)` to the projected tread point `(r(1 + u), rw)`, and its
/// circumferential offset `c` along `e_z(φ)` grows linearly with arc length from 0 at the bead to
/// `−rv` at the tread point. Its length is `√(L_m² + r²v²) = L = bψ0` and its curvature is
/// constant; with `v = 0` it is the plane arc.
fn fibre_point(g: &TorusGeometry, q: [f64; 3], half: usize, t: f64) -> ([f64; 3], [f64; 3]) {
    let [u, v, w] = q;
    let (r, rho_b, hw) = (g.tread_radius(), g.bead_radius(), g.bead_half_width());
    let len = g.tube_radius() * g.bead_half_angle();
    let lm = (len * len - (r * v).powi(2)).sqrt();
    let tread = [r * (1.0 + u) - rho_b, r * w];
    let (p, qq) = if half == 0 {
        ([0.0, -hw], tread)
    } else {
        (tread, [0.0, hw])
    };
    let (centre, radius, start, theta) = arc_through(p, qq, lm);
    let angle = start + t * theta;
    let (s, co) = angle.sin_cos();
    let from_bead = if half == 0 { t } else { 1.0 - t };
    let dc = if half == 0 { -r * v } else { r * v };
    (
        [
            rho_b + centre[0] + radius * co,
            centre[1] + radius * s,
            -r * v * from_bead,
        ],
        [-radius * theta * s, radius * theta * co, dc],
    )
}

/// `V = (1/3)∮R·n dA` of the deformed tyre (sidewall plus the fixed rim cylinder), m³: periodic
/// trapezoid with `n_phi` points in φ, Gauss–Legendre with `n_t` nodes on each half-fibre.
/// `R = ρe_x + ye_y + ce_z`; `R_φ = (ρ_φ + c)e_x + y_φe_y + (c_φ − ρ)e_z`, the explicit rotation
/// exact and `(ρ, y, c)_φ` by fourth-order central differences of the fields in φ.
fn volume_3d(g: &TorusGeometry, field: &Field, n_phi: usize, n_t: usize) -> f64 {
    let rule = gauss_quad::GaussLegendre::new(NonZeroUsize::new(n_t).unwrap());
    let nodes = rule.as_node_weight_pairs();
    let dphi = 1e-3;
    let mut total = 0.0;
    for j in 0..n_phi {
        let phi = TAU * j as f64 / n_phi as f64;
        let (sf, cf) = phi.sin_cos();
        let ex = [cf, 0.0, -sf];
        let ey = [0.0, 1.0, 0.0];
        let ez = [sf, 0.0, cf];
        let q = field(phi);
        let around = [2.0, 1.0, -1.0, -2.0].map(|k| field(phi + k * dphi));
        for half in 0..2 {
            for &(x, wt) in nodes {
                let t = 0.5 * (1.0 + x);
                let (loc, dloc) = fibre_point(g, q, half, t);
                let pts = around.map(|qk| fibre_point(g, qk, half, t).0);
                let dphi_loc: [f64; 3] = std::array::from_fn(|i| {
                    (-pts[0][i] + 8.0 * pts[1][i] - 8.0 * pts[2][i] + pts[3][i]) / (12.0 * dphi)
                });
                let [rho, y, c] = loc;
                let comb = |a: f64, b: f64, cc: f64| -> V3 {
                    std::array::from_fn(|i| a * ex[i] + b * ey[i] + cc * ez[i])
                };
                let big_r = comb(rho, y, c);
                let r_phi = comb(dphi_loc[0] + c, dphi_loc[1], dphi_loc[2] - rho);
                let r_t = comb(dloc[0], dloc[1], dloc[2]);
                total += 0.5 * wt * dot(big_r, cross(r_phi, r_t));
            }
        }
    }
    let sidewall = total * TAU / n_phi as f64 / 3.0;
    let rho = g.bead_radius();
    sidewall - TAU * 2.0 * rho * rho * g.bead_half_width() / 3.0
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `Σ (c cos mφ + s sin mφ)` and its φ-derivative.
fn trig(terms: &[(f64, f64, f64)], phi: f64) -> (f64, f64) {
    terms.iter().fold((0.0, 0.0), |(v, d), &(m, c, s)| {
        let (sm, cm) = (m * phi).sin_cos();
        (v + c * cm + s * sm, d + m * (-c * sm + s * cm))
    })
}

const U_FIELD: [(f64, f64, f64); 4] = [
    (0.0, -0.02, 0.0),
    (1.0, 0.3, -0.2),
    (2.0, -0.5, 0.4),
    (3.0, 0.25, 0.1),
];
const V_FIELD: [(f64, f64, f64); 3] = [(0.0, 0.2, 0.0), (2.0, 0.4, -0.3), (3.0, 0.0, 0.3)];
const W_FIELD: [(f64, f64, f64); 3] = [(0.0, 0.1, 0.0), (1.0, -0.4, 0.3), (2.0, 0.2, 0.5)];

/// `∫Π dφ` of the law for the fields scaled by `(ku, kv, kw)`, by the same trapezoid.
fn law_integral(law: &SidewallPotential, k: [f64; 3], n_phi: usize) -> f64 {
    (0..n_phi)
        .map(|j| {
            let phi = TAU * j as f64 / n_phi as f64;
            let (u, du) = trig(&U_FIELD, phi);
            let (v, _) = trig(&V_FIELD, phi);
            let (w, _) = trig(&W_FIELD, phi);
            density(law, [k[0] * u, k[1] * v, k[2] * w, k[0] * du]).value
        })
        .sum::<f64>()
        * TAU
        / n_phi as f64
}

fn scaled_field(k: [f64; 3]) -> impl Fn(f64) -> [f64; 3] {
    move |phi| {
        [
            k[0] * trig(&U_FIELD, phi).0,
            k[1] * trig(&V_FIELD, phi).0,
            k[2] * trig(&W_FIELD, phi).0,
        ]
    }
}

/// (b) With v = 0 the law is exact: `−pΔV` of the 3D surface of exact arcs (divergence theorem,
/// no use of the section's closed form) equals `∫Π dφ` for fields with harmonics 0..3 and
/// amplitudes up to 0.1 on the passenger tyre (the largest |u|, which is the distance to the
/// straightening of a fibre there; 0.2..1 of that distance on the other geometries). Both sides use the same φ nodes, so the
/// comparison is per section; Gauss–Legendre with 24 nodes integrates the trigonometric
/// integrand along each arc to round-off, and the φ-differences touch only the in-plane part
/// of `R_φ`, which drops out of `R·(R_φ × R_t)` when `c = 0`. Round-off of V (≈ 1e-15 V) over
/// ΔV (≳ 1e-3 V): tolerance 1e-10 of ΔV.
#[test]
fn exact_law_is_the_3d_volume_of_exact_arcs_for_in_plane_fields() {
    for (g, p) in [
        passenger(),
        (geometry(60.0, 5.0), 2.2e5),
        (geometry(150.0, 1.5), 3.0e5),
    ] {
        let (exact, _) = laws(&g, p);
        let v0 = g.enclosed_volume();
        let umax = (0..720)
            .map(|j| trig(&U_FIELD, TAU * j as f64 / 720.0).0.abs())
            .fold(0.0, f64::max);
        let reach = straightening(&g).min(0.1);
        for amp in [0.2 * reach, 0.5 * reach, 0.97 * reach] {
            let k = [amp / umax, 0.0, 0.3 * amp / umax];
            let n_phi = 48;
            let dv = volume_3d(&g, &scaled_field(k), n_phi, 24) - v0;
            let law = law_integral(&exact, k, n_phi);
            let rel = (-p * dv - law).abs() / law.abs();
            eprintln!(
                "ψ0 = {:.1}°, max|u| = {amp}: −pΔV = {:+.12e} J, ∫Π dφ = {law:+.12e} J, rel {rel:.1e} (ΔV/V0 = {:.2e})",
                g.bead_half_angle().to_degrees(),
                -p * dv,
                dv / v0
            );
            assert!(rel <= 1e-10, "rel {rel}");
        }
    }
}

/// The cost of keeping v at second order (D1.18): for the same fields with v ≠ 0 the 3D volume
/// of helical fibres differs from `∫Π dφ` at third order: the difference `D` falls by ≈ 8 when
/// the amplitude halves (band 6.5..9.5 at amplitudes ≤ 0.01; the fourth-order part is large, so
/// the ratio is 6.6 between 0.04 and 0.02). Hence the helical fibres also reproduce n2 and n12
/// of (1.13). Relative to the v terms `∫(½n2v² + n12u'v)dφ`, D is −6.3 % at amplitude 0.01 and
/// −19 % at 0.04 (pinned: the figures of the docs).
#[test]
fn second_order_v_terms_miss_the_helical_volume_at_third_order() {
    let (g, p) = passenger();
    let (exact, _) = laws(&g, p);
    let c = consistent(&g, p);
    let v0 = g.enclosed_volume();
    let n_phi = 48;
    let mut d = Vec::new();
    for amp in [0.04, 0.02, 0.01, 0.005, 0.0025] {
        let k = [amp, amp, amp];
        let dv = volume_3d(&g, &scaled_field(k), n_phi, 24) - v0;
        let law = law_integral(&exact, k, n_phi);
        let v_terms: f64 = (0..n_phi)
            .map(|j| {
                let phi = TAU * j as f64 / n_phi as f64;
                let (v, _) = trig(&V_FIELD, phi);
                let (_, du) = trig(&U_FIELD, phi);
                0.5 * c.n2 * (amp * v).powi(2) + c.n12 * amp * du * amp * v
            })
            .sum::<f64>()
            * TAU
            / n_phi as f64;
        let diff = -p * dv - law;
        eprintln!(
            "amplitude {amp}: −pΔV(helix) − ∫Π dφ = {diff:+.4e} J; v terms {v_terms:+.4e} J ({:.2} %); ∫Π dφ = {law:+.4e} J",
            100.0 * diff / v_terms
        );
        d.push((diff, v_terms));
    }
    let ratios: Vec<f64> = d.windows(2).map(|p| p[0].0 / p[1].0).collect();
    eprintln!("ratios {ratios:.3?}");
    for r in &ratios[2..] {
        assert!((6.5..=9.5).contains(r), "ratio {r}");
    }
    // The figures of D1.18: the neglected part over the v terms at amplitudes 0.04 and 0.01.
    let fraction = |k: usize| d[k].0 / d[k].1;
    assert!((fraction(0) + 0.1865).abs() <= 0.005, "{}", fraction(0));
    assert!((fraction(2) + 0.0627).abs() <= 0.002, "{}", fraction(2));
}

/// (c) A potential: the work `∮∇Π·dx` of the law's partials around closed loops in
/// `(u, v, w, u')` vanishes. Periodic trapezoid with 256 points in the loop parameter: the
/// integrand is analytic and periodic, so the rule is exact to round-off; tolerance 1e-12 of
/// `∮|∇Π·ẋ|`. A field that is not a gradient (`Π_u + n3 w` beside `Π_w`) fails by far (> 1e-4).
#[test]
fn the_work_of_the_exact_law_around_a_closed_loop_vanishes() {
    let (g, p) = passenger();
    let (exact, _) = laws(&g, p);
    let n3 = consistent(&g, p).n3;
    let mut rng = Rng(0x00c1_05ed_100b_0002);
    let m = 256;
    for _ in 0..4 {
        let centre = [
            0.03 * rng.next(),
            0.05 * rng.next(),
            0.02 * rng.next(),
            0.05 * rng.next(),
        ];
        let a: [[f64; 4]; 4] = std::array::from_fn(|_| std::array::from_fn(|_| 0.015 * rng.next()));
        let loop_at = |t: f64| -> ([f64; 4], [f64; 4]) {
            let (s1, c1) = t.sin_cos();
            let (s2, c2) = (2.0 * t).sin_cos();
            let x = std::array::from_fn(|i| {
                centre[i] + a[0][i] * c1 + a[1][i] * s1 + a[2][i] * c2 + a[3][i] * s2
            });
            let dx = std::array::from_fn(|i| {
                -a[0][i] * s1 + a[1][i] * c1 - 2.0 * a[2][i] * s2 + 2.0 * a[3][i] * c2
            });
            (x, dx)
        };
        let (mut work, mut scale, mut fake) = (0.0, 0.0, 0.0);
        for k in 0..m {
            let (x, dx) = loop_at(TAU * k as f64 / m as f64);
            let grad = density(&exact, x).gradient();
            let power: f64 = grad.iter().zip(dx).map(|(g, d)| g * d).sum();
            work += power;
            scale += power.abs();
            fake += power + n3 * x[2] * dx[0];
        }
        let (work, scale, fake) = (work / m as f64, scale / m as f64, fake / m as f64);
        eprintln!(
            "loop about {centre:.3?}: ∮∇Π·dx = {work:.2e}, ∮|∇Π·ẋ| = {scale:.3e}, non-gradient field {fake:.2e}"
        );
        assert!(work.abs() <= 1e-12 * scale, "work {work} of scale {scale}");
        assert!(fake.abs() >= 1e-4 * scale, "the test cannot fail: {fake}");
    }
}

/// (d) The partials against central differences of the value, and the Hessian against
/// fourth-order central differences of the partials, at random finite states. Step 2e-4 for the
/// Hessian: truncation ≈ (h/d)⁴/30 with d ≳ 0.03 the distance to the range's edge (≲ 1e-10),
/// round-off ≈ 1e-16 |Π_u| / h ≈ 1e-9 N·m; tolerance 1e-8 of the largest entry. Partials: step 1e-5,
/// truncation ≈ 1e-10, round-off ≈ 1e-16 pQ0/h ≈ 1e-8 N·m against |Π_u| ≳ 10² N·m: 1e-7.
#[test]
fn partials_and_hessian_of_the_exact_law_match_differences() {
    let mut rng = Rng(0xd1ff_0000_1111_0003);
    for (g, p) in [passenger(), (geometry(90.0, 3.0), 2.5e5)] {
        let (exact, quad) = laws(&g, p);
        let d0 = straightening(&g);
        for _ in 0..5 {
            let x = [
                0.6 * d0 * rng.next(),
                0.05 * rng.next(),
                0.04 * rng.next(),
                0.08 * rng.next(),
            ];
            for law in [&exact, &quad] {
                let t = density(law, x);
                let grad = t.gradient();
                let scale = grad.iter().fold(0.0_f64, |m, g| m.max(g.abs()));
                let shifted = |k: usize, e: f64| {
                    let mut y = x;
                    y[k] += e;
                    density(law, y)
                };
                let e = 1e-5;
                for (k, gk) in grad.iter().enumerate() {
                    let fd = (shifted(k, e).value - shifted(k, -e).value) / (2.0 * e);
                    assert!(
                        (fd - gk).abs() <= 1e-7 * scale,
                        "{:?} ∂{k}: {fd} vs {gk}",
                        law.law()
                    );
                }
                let hess = law.density_hessian(x[0], x[1], x[2], x[3]);
                let hscale = hess.iter().flatten().fold(0.0_f64, |m, h| m.max(h.abs()));
                let h = 2e-4;
                for k in 0..4 {
                    let gk = |e: f64| shifted(k, e).gradient();
                    let (p2, p1, m1, m2) = (gk(2.0 * h), gk(h), gk(-h), gk(-2.0 * h));
                    for (i, row) in hess.iter().enumerate() {
                        let fd = (-p2[i] + 8.0 * p1[i] - 8.0 * m1[i] + m2[i]) / (12.0 * h);
                        assert!(
                            (fd - row[k]).abs() <= 1e-8 * hscale,
                            "{:?} H[{i}][{k}]: {fd} vs {}",
                            law.law(),
                            row[k]
                        );
                    }
                }
            }
        }
    }
}

/// (e) The passenger tyre at its deflection at 4 kN (u ≈ −0.1 at the contact centre): the exact
/// law against (1.13), potential and radial force. The figures are those of D1.18 in
/// docs/derivation.md (pinned here to 1 %, so the docs cannot drift).
#[test]
fn exact_law_against_1_13_at_the_deflection_of_4_kn() {
    let (g, p) = passenger();
    let (exact, quad) = laws(&g, p);
    let mut rows = Vec::new();
    for u in [-0.1, -0.05, 0.05] {
        let e = density(&exact, [u, 0.0, 0.0, 0.0]);
        let q = density(&quad, [u, 0.0, 0.0, 0.0]);
        // Energy and force relative to the quadratic law's own change from the tension term:
        // Π − n0u is the stiffness part, Π_u − n0 the stiffness force.
        let n0 = quad.coefficients().n0;
        let stiff = [
            (e.value - n0 * u) / (q.value - n0 * u),
            (e.d_u - n0) / (q.d_u - n0),
        ];
        eprintln!(
            "u = {u:+}: Π exact {:+.5e}, (1.13) {:+.5e} N·m; Π_u exact {:+.5e}, (1.13) {:+.5e} N·m; \
             stiffness part exact/(1.13): energy {:.4}, force {:.4}",
            e.value, q.value, e.d_u, q.d_u, stiff[0], stiff[1]
        );
        rows.push(stiff);
    }
    let e_w = density(&exact, [-0.1, 0.0, 0.02, 0.0]);
    let q_w = density(&quad, [-0.1, 0.0, 0.02, 0.0]);
    eprintln!(
        "u = −0.1, w = 0.02: Π_w exact {:+.5e}, (1.13) {:+.5e} N·m (ratio {:.4})",
        e_w.d_w,
        q_w.d_w,
        e_w.d_w / q_w.d_w
    );
    // The figures of D1.18 (docs/derivation.md), to 1 %.
    let pinned = [[0.6774, 0.5647], [0.8091, 0.7318], [1.3332, 1.5726]];
    for (row, pin) in rows.iter().zip(pinned) {
        for (x, y) in row.iter().zip(pin) {
            assert!((x / y - 1.0).abs() <= 0.01, "{x} vs {y}");
        }
    }
    assert!((e_w.d_w / q_w.d_w / 0.5520 - 1.0).abs() <= 0.01);
}

/// Outside its range the law says so: a tread point too far from a bead (no arc of length
/// bψ0 reaches it), where the fibres would fold onto each other, or inside the bead line is an
/// error naming the value and the limit, and the
/// infallible accessors give +∞, never NaN.
#[test]
fn the_exact_law_names_its_range() {
    let (g, p) = passenger();
    let (exact, quad) = laws(&g, p);
    let err = exact.try_density(0.2, 0.0, 0.0, 0.0).unwrap_err();
    assert!(matches!(
        err,
        SidewallRangeError::FibreTooShort { side: 1, .. }
    ));
    let msg = err.to_string();
    assert!(msg.contains("u = 0.2") && msg.contains("bψ0"), "{msg}");
    let err = exact.try_density(-0.6, 0.0, 0.0, 0.0).unwrap_err();
    assert!(matches!(err, SidewallRangeError::InsideBeadLine { .. }));
    assert!(err.to_string().contains("valid range: u > "), "{err}");
    let err = exact.try_density(-0.35, 0.0, 0.0, 0.0).unwrap_err();
    assert!(matches!(err, SidewallRangeError::FibresFold { .. }));
    assert!(err.to_string().contains("interior angle"), "{err}");
    let err = exact.try_density(0.0, f64::NAN, 0.0, 0.0).unwrap_err();
    assert!(matches!(err, SidewallRangeError::NonFinite { .. }));
    let t = exact.density(0.2, 0.0, 0.0, 0.0);
    assert_eq!(t, DensityTerms::OUT_OF_RANGE);
    assert!(exact
        .density_hessian(0.2, 0.0, 0.0, 0.0)
        .iter()
        .flatten()
        .all(|h| *h == f64::INFINITY));
    // The quadratic law has no range.
    assert!(quad.try_density(0.2, 0.0, 0.0, 0.0).is_ok());
}

/// The exact law computes its coefficients from the torus and the pressure, so a tyre that
/// carries others (a `coefficients` override, or the printed reading) is refused by
/// `check_coefficients`; the quadratic law takes any.
#[test]
fn the_exact_law_refuses_coefficients_it_would_ignore() {
    let (g, p) = passenger();
    let c = consistent(&g, p);
    assert!(SidewallPotential::new(SidewallLaw::ExactArcs, c, g, p)
        .check_coefficients()
        .is_ok());
    let printed = coefficients(&g, p, Reading::Printed, Method::ClosedForm);
    let other = Coefficients {
        n3: 2.0 * c.n3,
        ..c
    };
    for given in [printed, other] {
        let law = SidewallPotential::new(SidewallLaw::ExactArcs, given, g, p);
        let err = law.check_coefficients().unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("exact-arcs") && msg.contains("n3 = "), "{msg}");
        assert_eq!(law.implied_coefficients(), c);
        assert!(SidewallPotential::new(SidewallLaw::Quadratic, given, g, p)
            .check_coefficients()
            .is_ok());
    }
}
