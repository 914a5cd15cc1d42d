//! Structural properties of the stiffness coefficients and of the sidewall kinematics
//! (D1.4, D1.10, D1.11, D1.12), checked over random geometries with a fixed proptest seed.
//!
//! Physics: the only load is the inflation pressure p, whose potential `−p ΔV` is linear in p,
//! so every `n_k` is linear in p. ΔV is a volume, and u, v, w are displacements divided by r,
//! so at fixed shape (fixed ψ0 and a/b) every `n_k` scales as the cube of the size. The shape
//! functions `f, g` of (1.9) carry the factor r/b, the second-order corrections the factor
//! (r/b)², and a/b enters the integrands only through the weight `a/b + cos ψ` (distance from
//! the axle over b), which gives the structure D1.10:
//! `n0/(pb³) = (r/b) A0(ψ0)`, `n12/(pb³) = (r/b)² A12(ψ0)`,
//! `n_k/(pb³) = (r/b)² [A_k(ψ0) a/b + B_k(ψ0)]` for k = 1, 2, 3.
//! The tyre is symmetric under the mirror y → −y of the wheel plane, which maps ψ → −ψ and the
//! lateral tread displacement w → −w; the normal η1 and the circumferential η3 are mirrored
//! into themselves, the meridian tangent η2 into −η2. The free-arc roots `D_k` solve
//! `D⁴ + 2n̄D² + (1 − n2/n0) = 0` (D1.12), a quadratic in D², so they come in ± pairs.
//!
//! The last tests recompute `docs/stability.md` (written by `examples/stability_map.rs`) so the
//! document cannot drift from the code.

use std::f64::consts::PI;
use std::num::NonZeroUsize;

use num_complex::Complex64;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use tyre::derived::{stability, Derived, Stability};
use tyre::sidewall::surface_point;
use tyre::stiffness::{coefficients, dimensionless_coefficients, Coefficients, Method};
use tyre::{Reading, Sidewall, TorusGeometry, TreadDisplacement};

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 64,
        rng_seed: RngSeed::Fixed(0x7e5e_1998),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// ψ0 range of the random geometries, rad. Below ~20° the closed form loses digits to the
/// cancellation in `1/Δ`, `Δ = ψ0 sin ψ0 − 2 + 2 cos ψ0 ≈ −ψ0⁴/12` (relative rounding up to
/// 1e-10 at ψ0 = 10°), which is a conditioning fact, not a property of the model.
fn psi0_strategy() -> impl Strategy<Value = f64> {
    (20.0_f64..178.0).prop_map(f64::to_radians)
}

fn reading_strategy() -> impl Strategy<Value = Reading> {
    prop_oneof![Just(Reading::Consistent), Just(Reading::Printed)]
}

/// Random geometry: tube radius 1 cm to 1 m, a/b in [1.05, 10], ψ0 in [20°, 178°].
fn geometry_strategy() -> impl Strategy<Value = TorusGeometry> {
    (0.01_f64..1.0, 1.05_f64..10.0, psi0_strategy())
        .prop_map(|(b, k, psi0)| TorusGeometry::new(k * b, b, psi0).expect("valid by construction"))
}

fn closed(geometry: &TorusGeometry, pressure: f64, reading: Reading) -> Coefficients {
    coefficients(geometry, pressure, reading, Method::ClosedForm)
}

fn quadrature48() -> Method {
    Method::Quadrature(NonZeroUsize::new(48).unwrap())
}

fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

proptest! {
    #![proptest_config(config())]

    /// `n_k(λp) = λ n_k(p)`. Tolerance 1e-14 relative: the pressure enters only as the
    /// factor p b³, so the two sides differ by a few roundings of one product.
    #[test]
    fn coefficients_are_linear_in_pressure(
        geometry in geometry_strategy(),
        reading in reading_strategy(),
        pressure in 1e4_f64..1e6,
        lambda in 0.01_f64..100.0,
    ) {
        let base = closed(&geometry, pressure, reading).to_array();
        let scaled = closed(&geometry, lambda * pressure, reading).to_array();
        for k in 0..5 {
            let expected = lambda * base[k];
            prop_assert!(
                (scaled[k] - expected).abs() <= 1e-14 * expected.abs(),
                "n[{}]: {} vs {}", k, scaled[k], expected
            );
        }
    }

    /// Scaling a and b by λ at fixed ψ0 multiplies every `n_k` by λ³. Tolerance 1e-10:
    /// `λa/λb` differs from `a/b` by an ulp and the closed form amplifies that rounding by
    /// its `1/Δ` cancellation (measured ≤ 1e-11 for ψ0 ≥ 20°); a wrong power of the size
    /// would be off by a factor λ^±1.
    #[test]
    fn coefficients_scale_as_size_cubed(
        geometry in geometry_strategy(),
        reading in reading_strategy(),
        lambda in 0.1_f64..10.0,
    ) {
        let bigger = TorusGeometry::new(
            lambda * geometry.torus_radius(),
            lambda * geometry.tube_radius(),
            geometry.bead_half_angle(),
        ).unwrap();
        let base = closed(&geometry, 2.2e5, reading).to_array();
        let scaled = closed(&bigger, 2.2e5, reading).to_array();
        for k in 0..5 {
            let expected = lambda.powi(3) * base[k];
            prop_assert!(
                (scaled[k] - expected).abs() <= 1e-10 * expected.abs(),
                "n[{}]: {} vs {}", k, scaled[k], expected
            );
        }
    }

    /// D1.10 checked numerically, by both integration methods, over three random a/b values at
    /// one ψ0: `n0/(p b³ r/b)` and `n12/(p b³ (r/b)²)` do not depend on a/b, and
    /// `n_k/(p b³ (r/b)²)`, k = 1, 2, 3, is affine in a/b (its value at the middle point equals
    /// the linear interpolation between the outer two). Tolerance 1e-9 of the largest value.
    /// Measured on an 80-point ψ0 sweep: the affine residual ≤ 4e-12; the spread of
    /// `n0/(r/b)` ≤ 1e-10, at ψ0 ≈ 20°, where n0 is tiny and its `(a/b) ∫f' dψ` part, zero
    /// exactly, cancels only to rounding amplified by `1/Δ`. A quadratic term in a/b of
    /// relative size 1e-9 would already fail.
    #[test]
    fn dimensionless_structure_d1_10(
        psi0 in psi0_strategy(),
        reading in reading_strategy(),
        ratios in (1.05_f64..10.0, 1.05_f64..10.0, 1.05_f64..10.0),
    ) {
        let mut k = [ratios.0, ratios.1, ratios.2];
        k.sort_by(f64::total_cmp);
        prop_assume!(k[1] - k[0] > 0.2 && k[2] - k[1] > 0.2);
        for method in [Method::ClosedForm, quadrature48()] {
            let n: Vec<Coefficients> = k
                .iter()
                .map(|&ki| dimensionless_coefficients(psi0, ki, reading, method).unwrap())
                .collect();
            let rb: Vec<f64> = k.iter().map(|ki| ki + 1.0).collect();
            // Independent of a/b.
            let a0: Vec<f64> = (0..3).map(|i| n[i].n0 / rb[i]).collect();
            let a12: Vec<f64> = (0..3).map(|i| n[i].n12 / rb[i].powi(2)).collect();
            for values in [&a0, &a12] {
                let spread = max_abs(&[values[1] - values[0], values[2] - values[0]]);
                prop_assert!(spread <= 1e-9 * max_abs(values), "{:?} {:?}: {:?}", method, k, values);
            }
            // Affine in a/b.
            let t = (k[1] - k[0]) / (k[2] - k[0]);
            for pick in [|c: &Coefficients| c.n1, |c: &Coefficients| c.n2, |c: &Coefficients| c.n3] {
                let g: Vec<f64> = (0..3).map(|i| pick(&n[i]) / rb[i].powi(2)).collect();
                let interpolated = g[0] + t * (g[2] - g[0]);
                prop_assert!(
                    (g[1] - interpolated).abs() <= 1e-9 * max_abs(&g),
                    "{:?} at a/b = {:?}: {:?}, interpolated {}", method, k, g, interpolated
                );
            }
        }
    }

    /// Signs in the consistent reading over the realistic range ψ0 ∈ [60°, 170°],
    /// a/b ∈ [1.5, 10] (scanned first on a 221 × 86 grid: n0 ∈ [−15.0, −0.186],
    /// n1 ∈ [17.2, 9.6e3], n3 ∈ [1.82, 2.4e4], n12 ∈ [1.11, 71.0], n1 + 2n12 ≥ 24.6,
    /// n2 − n0 ≥ 2.09, all in p b³). n2 is not asserted: it changes sign (see
    /// `n2_changes_sign_in_the_realistic_range`).
    #[test]
    fn consistent_signs_over_the_realistic_range(
        psi0 in (60.0_f64..=170.0).prop_map(f64::to_radians),
        k in 1.5_f64..=10.0,
    ) {
        let n = dimensionless_coefficients(psi0, k, Reading::Consistent, Method::ClosedForm).unwrap();
        prop_assert!(n.n0 < 0.0, "{:?}", n);
        prop_assert!(n.n1 > 0.0, "{:?}", n);
        prop_assert!(n.n3 > 0.0, "{:?}", n);
        prop_assert!(n.n12 > 0.0, "{:?}", n);
        prop_assert!(n.n1 + 2.0 * n.n12 > 0.0, "{:?}", n);
        prop_assert!(n.n2 - n.n0 > 0.0, "{:?}", n);
    }

    /// Mirror y → −y: the displacement for (u, v, w) at ψ is the mirror image of the one for
    /// (u, v, −w) at −ψ (normal and circumferential components equal, meridional opposite),
    /// to second order (the normal correction included); and the deformed surface points are
    /// mirror images. `f` is odd, `g` even. Tolerance 1e-12 of the largest component: the
    /// parities are built in by evaluating at |ψ|, so only rounding is allowed.
    #[test]
    fn mirror_symmetry(
        geometry in geometry_strategy(),
        reading in reading_strategy(),
        fraction in 0.0_f64..=1.0,
        u in -0.05_f64..0.05,
        v in -0.05_f64..0.05,
        w in -0.05_f64..0.05,
        phi in 0.0_f64..(2.0 * PI),
    ) {
        let s = Sidewall::new(&geometry, reading);
        let psi = fraction * geometry.bead_half_angle();
        let tread = TreadDisplacement { radial: u, circumferential: v, lateral: w };
        let mirrored = TreadDisplacement { lateral: -w, ..tread };
        let d = s.displacement(psi, tread);
        let m = s.displacement(-psi, mirrored);
        let tol = 1e-12 * max_abs(&[d.normal, d.meridional, d.circumferential, 1e-3]);
        prop_assert!((d.normal - m.normal).abs() <= tol, "{:?} vs {:?}", d, m);
        prop_assert!((d.circumferential - m.circumferential).abs() <= tol, "{:?} vs {:?}", d, m);
        prop_assert!((d.meridional + m.meridional).abs() <= tol, "{:?} vs {:?}", d, m);

        let p = surface_point(&geometry, &s, phi, psi, tread);
        let q = surface_point(&geometry, &s, phi, -psi, mirrored);
        let tol = 1e-12 * geometry.tread_radius();
        prop_assert!((p[0] - q[0]).abs() <= tol && (p[1] + q[1]).abs() <= tol
            && (p[2] - q[2]).abs() <= tol, "{:?} vs {:?}", p, q);

        let scale = s.tread_to_tube_ratio();
        prop_assert!((s.shape_f(psi) + s.shape_f(-psi)).abs() <= 1e-12 * scale);
        prop_assert!((s.shape_g(psi) - s.shape_g(-psi)).abs() <= 1e-12 * scale);
    }

    /// The derivatives reported for f and g (with their parities) are the derivatives of the
    /// reported functions on both half-fibres: central differences, h = 1e-5 rad, truncation
    /// O(h² f''') ≈ 1e-10 r/b, rounding ≈ 1e-16 r/b / h ≈ 1e-11 r/b; tolerance 1e-7 r/b.
    #[test]
    fn shape_derivatives_match_finite_differences(
        geometry in geometry_strategy(),
        fraction in -1.0_f64..=1.0,
    ) {
        let s = Sidewall::new(&geometry, Reading::Consistent);
        let h = 1e-5;
        let psi0 = geometry.bead_half_angle();
        let psi = fraction * (psi0 - 2.0 * h);
        prop_assume!(psi.abs() > 2.0 * h);
        let tol = 1e-7 * s.tread_to_tube_ratio();
        let fd = |f: &dyn Fn(f64) -> f64| (f(psi + h) - f(psi - h)) / (2.0 * h);
        prop_assert!((fd(&|x| s.shape_f(x)) - s.shape_f_derivative(psi)).abs() <= tol);
        prop_assert!((fd(&|x| s.shape_g(x)) - s.shape_g_derivative(psi)).abs() <= tol);
        prop_assert!((fd(&|x| s.shape_f_derivative(x)) - s.shape_f_second_derivative(psi)).abs() <= tol);
        prop_assert!((fd(&|x| s.shape_g_derivative(x)) - s.shape_g_second_derivative(psi)).abs() <= tol);
    }

    /// The in-plane roots solve `D⁴ + 2n̄D² + (1 − n2/n0) = 0`, come in ± pairs
    /// (`D2 = −D1`, `D4 = −D3`), and `D1², D3²` are the two roots of the quadratic in D²
    /// (Vieta: sum −2n̄, product 1 − n2/n0), so no root is repeated by mistake. Residuals are
    /// relative to the size of the terms; tolerance 1e-9 (measured ≤ 5e-11 for the residual
    /// and ≤ 9e-11 for the product: the small D² is a difference of two numbers of size |n̄|,
    /// and |n̄| reaches 1e5 at small ψ0 and large a/b).
    #[test]
    fn in_plane_roots_solve_the_quartic_in_pairs(geometry in geometry_strategy()) {
        let n = closed(&geometry, 2.2e5, Reading::Consistent);
        let d = Derived::new(&n, geometry.tread_radius());
        let n_bar = d.n_bar;
        let q = 1.0 - n.n2 / n.n0;
        for root in d.in_plane_roots {
            let d2 = root * root;
            let residual = d2 * d2 + 2.0 * n_bar * d2 + q;
            let size = d2.norm_sqr() + 2.0 * n_bar.abs() * d2.norm() + q.abs();
            prop_assert!(residual.norm() <= 1e-9 * size, "{} residual {} size {}", root, residual, size);
        }
        let [d1, d2, d3, d4] = d.in_plane_roots;
        prop_assert_eq!(d2, -d1);
        prop_assert_eq!(d4, -d3);
        let (s1, s3) = (d1 * d1, d3 * d3);
        let sum: Complex64 = s1 + s3;
        let product: Complex64 = s1 * s3;
        prop_assert!((sum + 2.0 * n_bar).norm() <= 1e-9 * n_bar.abs(), "sum {} n̄ {}", sum, n_bar);
        prop_assert!((product - q).norm() <= 1e-9 * q.abs(), "product {} q {}", product, q);
    }
}

/// n2 is not positive throughout the realistic range in the consistent reading (the paper
/// says n2 > 0): it is negative for wide-open beads on a fat torus.
#[test]
fn n2_changes_sign_in_the_realistic_range() {
    let at = |deg: f64, k: f64| {
        dimensionless_coefficients(deg.to_radians(), k, Reading::Consistent, Method::ClosedForm)
            .unwrap()
            .n2
    };
    assert!(at(170.0, 1.5) < 0.0, "{}", at(170.0, 1.5));
    assert!(at(116.6, 0.2285 / 0.085) > 0.0);
    assert!(at(150.0, 1.5) > 0.0);
}

/// A deterministic fine grid of the sign facts (the proptest samples 64 points).
#[test]
fn consistent_signs_on_a_grid() {
    for i in 0..=55 {
        let psi0 = (60.0 + 2.0 * f64::from(i)).to_radians();
        for j in 0..=17 {
            let k = 1.5 + 0.5 * f64::from(j);
            let n = dimensionless_coefficients(psi0, k, Reading::Consistent, Method::ClosedForm)
                .unwrap();
            assert!(
                n.n0 < 0.0 && n.n1 > 0.0 && n.n3 > 0.0 && n.n12 > 0.0 && n.n2 - n.n0 > 0.0,
                "ψ0 = {}°, a/b = {k}: {n:?}",
                psi0.to_degrees()
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// docs/stability.md must match the code.

const STABILITY_DOC: &str = include_str!("../../../docs/stability.md");
/// The grid of `examples/stability_map.rs`.
const PSI_FIRST: f64 = 20.0;
const PSI_LAST: f64 = 178.0;
const PSI_COLUMNS: usize = 40;
const RATIO_FIRST: f64 = 1.1;
const RATIO_LAST: f64 = 12.0;
const RATIO_ROWS: usize = 30;

fn linspace(first: f64, last: f64, count: usize, index: usize) -> f64 {
    first + (last - first) * index as f64 / (count - 1) as f64
}

fn stability_at(psi0_deg: f64, ratio: f64, reading: Reading) -> Stability {
    stability(
        &dimensionless_coefficients(psi0_deg.to_radians(), ratio, reading, Method::ClosedForm)
            .unwrap(),
    )
}

/// The rows of the code block that starts with the line `header`: (a/b label, characters).
fn doc_block(header: &str) -> Vec<(f64, Vec<char>)> {
    let mut lines = STABILITY_DOC.lines().skip_while(|l| l.trim() != header);
    assert!(
        lines.next().is_some(),
        "no block `{header}` in docs/stability.md"
    );
    lines
        .take_while(|l| !l.starts_with("```"))
        .map(|l| {
            let (label, rest) = l.split_once('|').expect("row `a/b |...|`");
            let chars: Vec<char> = rest.trim_end_matches('|').chars().collect();
            (label.trim().parse().expect("a/b label"), chars)
        })
        .collect()
}

#[test]
fn stability_doc_maps_match_the_code() {
    for reading in [Reading::Consistent, Reading::Printed] {
        let name = reading.name();
        let map = doc_block(&format!("map {name} a/b\\psi0"));
        let modes = doc_block(&format!("modes {name} a/b\\psi0"));
        let weaker = doc_block(&format!("weaker {name} a/b\\psi0"));
        for block in [&map, &modes, &weaker] {
            assert_eq!(block.len(), RATIO_ROWS, "{name}");
        }
        let mut stable_count = 0;
        for row in 0..RATIO_ROWS {
            // Rows are printed from the largest a/b down.
            let ratio = linspace(RATIO_FIRST, RATIO_LAST, RATIO_ROWS, RATIO_ROWS - 1 - row);
            for block in [&map, &modes, &weaker] {
                assert!(
                    (block[row].0 - ratio).abs() < 1e-4,
                    "{name}: label {} vs {ratio}",
                    block[row].0
                );
                assert_eq!(block[row].1.len(), PSI_COLUMNS, "{name}, a/b = {ratio}");
            }
            for col in 0..PSI_COLUMNS {
                let psi = linspace(PSI_FIRST, PSI_LAST, PSI_COLUMNS, col);
                let s = stability_at(psi, ratio, reading);
                stable_count += usize::from(s.is_stable());
                let class = match (s.in_plane_min > 0.0, s.lateral_min > 0.0) {
                    (true, true) => '.',
                    (false, true) => 'v',
                    (true, false) => 'w',
                    (false, false) => 'X',
                };
                let mode = char::from_digit(s.in_plane_min_mode, 36).unwrap_or('+');
                let family = if s.in_plane_min <= s.lateral_min {
                    'i'
                } else {
                    'l'
                };
                let at = format!("{name}, ψ0 = {psi}°, a/b = {ratio}: {s:?}");
                assert_eq!(map[row].1[col], class, "{at}");
                assert_eq!(modes[row].1[col], mode, "{at}");
                assert_eq!(weaker[row].1[col], family, "{at}");
            }
        }
        let claim = format!(
            "{stable_count} of {} grid points are stable.",
            PSI_COLUMNS * RATIO_ROWS
        );
        assert!(STABILITY_DOC.contains(&claim), "{name}: expected `{claim}`");
    }
}

/// The table rows of the stability document with `len` cells (counting the empty ones
/// outside the outer bars) whose first cell names a reading: `(line, reading, cells)`.
fn doc_rows(len: usize) -> impl Iterator<Item = (&'static str, Reading, Vec<&'static str>)> {
    STABILITY_DOC.lines().filter_map(move |line| {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let reading = match cells.get(1).copied() {
            Some("consistent") => Reading::Consistent,
            Some("printed") => Reading::Printed,
            _ => return None,
        };
        (cells.len() == len).then_some((line, reading, cells))
    })
}

/// Every boundary row `| reading | a/b | ψ0* | side | … |` must be a change of stability
/// within 1e-5 rad, with the stable side as stated; if the document says there is none,
/// no grid row may change stability along ψ0 (that is implied by the map check, but the
/// sentence is checked to exist exactly when it is true).
#[test]
fn stability_doc_boundary_matches_the_code() {
    let mut rows = 0;
    // Boundary rows have 5 cells between the outer bars, the last a description.
    for (line, reading, cells) in doc_rows(7) {
        rows += 1;
        let ratio: f64 = cells[2].parse().unwrap();
        let psi: f64 = cells[3].parse::<f64>().unwrap().to_radians();
        let below = stability_at((psi - 1e-5).to_degrees(), ratio, reading).is_stable();
        let above = stability_at((psi + 1e-5).to_degrees(), ratio, reading).is_stable();
        assert_ne!(below, above, "{line}");
        assert_eq!(below, cells[4] == "below", "{line}");
    }
    let sections = STABILITY_DOC
        .matches("No change of stability along ψ0")
        .count();
    let mut without_boundary = 0;
    for reading in [Reading::Consistent, Reading::Printed] {
        let changes = (0..RATIO_ROWS).any(|i| {
            let ratio = linspace(RATIO_FIRST, RATIO_LAST, RATIO_ROWS, i);
            let stable: Vec<bool> = (0..PSI_COLUMNS)
                .map(|j| {
                    let psi = linspace(PSI_FIRST, PSI_LAST, PSI_COLUMNS, j);
                    stability_at(psi, ratio, reading).is_stable()
                })
                .collect();
            stable.windows(2).any(|w| w[0] != w[1])
        });
        if changes {
            assert!(
                rows > 0,
                "{reading:?} changes stability but the document lists no boundary"
            );
        } else {
            without_boundary += 1;
        }
    }
    assert_eq!(
        sections, without_boundary,
        "`No change of stability` sentences vs readings without a boundary"
    );
}

/// The coefficient table: every row `| reading | ψ0 | a/b | n0 … n12 | … |` recomputed to
/// 1e-10 relative (the document prints 13 significant digits, and a/b, ψ0 exactly).
#[test]
fn stability_doc_coefficient_table_matches_the_code() {
    let mut rows = 0;
    for (line, reading, cells) in doc_rows(13) {
        rows += 1;
        let psi: f64 = cells[2].parse().unwrap();
        let ratio: f64 = cells[3].parse().unwrap();
        let n = dimensionless_coefficients(psi.to_radians(), ratio, reading, Method::ClosedForm)
            .unwrap()
            .to_array();
        for k in 0..5 {
            let documented: f64 = cells[4 + k].parse().unwrap();
            assert!(
                (documented - n[k]).abs() <= 1e-10 * n[k].abs(),
                "{line}: n[{k}] = {} now",
                n[k]
            );
        }
        let s = stability(&Coefficients {
            n0: n[0],
            n1: n[1],
            n2: n[2],
            n3: n[3],
            n12: n[4],
        });
        let class = cells[11];
        assert_eq!(class == "stable", s.is_stable(), "{line}");
    }
    assert!(rows >= 8, "only {rows} coefficient rows found");
}
