//! Closed form against Gauss–Legendre quadrature for the coefficients of (1.13) (D1.8, D1.13 route 4).
//!
//! Physics: the pressure potential `−p ΔV` of the sidewall, expanded to second order in the
//! tread fields, is an integral over the half-fibre `0 ≤ ψ ≤ ψ0` of products of the shape
//! functions `f, g` of (1.9), their derivatives, the second-order normal corrections `A_ij` of
//! (1.12) and the weight `a/b + cos ψ` (the distance of a sidewall point from the axle, over b).
//! Every integrand is a finite sum of `ψⁿ cos mψ`, `ψⁿ sin mψ`, so `Method::ClosedForm`
//! integrates them exactly through elementary antiderivatives, while `Method::Quadrature`
//! samples the same shape functions pointwise. The two share only the shape functions, not
//! the integration, so agreement checks the antiderivative algebra of `trig_poly` and the
//! assembly of every `n_k`.
//!
//! Tolerance: both are accurate to rounding once the quadrature has converged (it is
//! spectrally accurate for these smooth integrands); the difference measured on this grid at
//! 48 nodes is 3.6e-12 (consistent) and 2.3e-11 (printed reading), both at ψ0 = 30°: rounding,
//! dominated by cancellation in
//! `1/Δ`, `Δ = ψ0 sin ψ0 − 2 + 2cos ψ0 ≈ −ψ0⁴/12`, at the smallest ψ0, so 1e-10 leaves a
//! margin of 5–20 while any error in a term of an integrand would show at O(1e-3) or worse.

use std::num::NonZeroUsize;

use tyre::stiffness::{dimensionless_coefficients, Coefficients, Method};
use tyre::{GeometryError, Reading};

/// Required agreement, relative (see the module comment).
const TOLERANCE: f64 = 1e-10;
/// Gauss–Legendre nodes per half-fibre used for the grid comparison. Measured grid maxima:
/// 4 nodes 7e-2, 6 nodes 4e-5, 8 nodes 5e-9, 16 nodes 4e-12 (the rounding floor); 48 is a
/// comfortable margin.
const NODES: usize = 48;
/// Printed reading: it is singular at ψ0 = π (its second-order constants carry 1/sin ψ0), so
/// points where some |n_k| exceeds this multiple of p b³ are skipped, as their relative
/// rounding error is no longer a property of the integration. On this grid (ψ0 ≤ 179°)
/// |n_k| stays below ~1e5 p b³, so no point is actually skipped; the guard is for grids
/// closer to π.
const PRINTED_SKIP: f64 = 1e12;

fn quadrature(nodes: usize) -> Method {
    Method::Quadrature(NonZeroUsize::new(nodes).expect("positive node count"))
}

/// ψ0 grid: 30° to 175° in steps of 5° (30 values, including 90°), plus 179°.
fn psi_grid() -> Vec<f64> {
    (0..30)
        .map(|i| 30.0 + 5.0 * f64::from(i))
        .chain([179.0])
        .map(f64::to_radians)
        .collect()
}

/// a/b grid, 0.5 to 10. Below a/b = 1 the full torus self-intersects, but the sidewall
/// `|ψ| ≤ ψ0` is a valid surface as long as the beads stay clear of the axle,
/// `a/b > −cos ψ0`; grid points that violate this are rejected by `TorusGeometry::new`
/// (checked in `sidewall_crossing_the_axle_is_rejected`) and skipped here.
const RATIOS: [f64; 14] = [
    0.5, 0.75, 1.05, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.5, 9.0, 10.0,
];

/// Whether `(ψ0, a/b)` is a valid sidewall: bead radius `a + b cos ψ0 > 0`.
fn beads_clear_of_axle(psi0: f64, k: f64) -> bool {
    k + psi0.cos() > 0.0
}

/// Relative difference per coefficient, against `max(|n_k|, 1e-12 · max_j |n_j|)`, so a
/// coefficient that happens to be (near) zero is not hidden by a tiny denominator nor
/// by a zero numerator.
fn relative_differences(exact: &Coefficients, numeric: &Coefficients) -> [f64; 5] {
    let e = exact.to_array();
    let n = numeric.to_array();
    let scale = e.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    std::array::from_fn(|k| (e[k] - n[k]).abs() / e[k].abs().max(1e-12 * scale))
}

/// Largest relative difference over the grid, with the place where it occurs.
fn grid_max(reading: Reading, nodes: usize) -> (f64, f64, f64, usize) {
    let mut worst = (0.0, 0.0, 0.0, 0);
    for &psi0 in &psi_grid() {
        for &k in RATIOS.iter().filter(|&&k| beads_clear_of_axle(psi0, k)) {
            let exact = dimensionless_coefficients(psi0, k, reading, Method::ClosedForm)
                .expect("valid grid point");
            if reading == Reading::Printed
                && exact.to_array().iter().any(|n| n.abs() > PRINTED_SKIP)
            {
                continue;
            }
            let numeric = dimensionless_coefficients(psi0, k, reading, quadrature(nodes))
                .expect("valid grid point");
            for (index, d) in relative_differences(&exact, &numeric)
                .into_iter()
                .enumerate()
            {
                assert!(d.is_finite(), "{reading:?} ψ0 = {psi0}, a/b = {k}: {d}");
                if d > worst.0 {
                    worst = (d, psi0.to_degrees(), k, index);
                }
            }
        }
    }
    worst
}

#[test]
fn closed_form_matches_quadrature_on_the_grid() {
    for reading in [Reading::Consistent, Reading::Printed] {
        let (d, psi, k, index) = grid_max(reading, NODES);
        eprintln!(
            "{reading:?}, {NODES} nodes: max relative difference {d:e} (n index {index}, ψ0 = {psi}°, a/b = {k})"
        );
        assert!(
            d <= TOLERANCE,
            "{reading:?}: relative difference {d:e} in coefficient {index} at ψ0 = {psi}°, a/b = {k}"
        );
    }
}

/// The agreement is not an accident of the node count: with too few nodes the quadrature is
/// visibly worse, and the difference falls as nodes are added until the rounding floor.
#[test]
fn difference_shrinks_as_nodes_are_added() {
    for reading in [Reading::Consistent, Reading::Printed] {
        let errors: Vec<(usize, f64)> = [3, 4, 6, 8, 16]
            .into_iter()
            .map(|nodes| (nodes, grid_max(reading, nodes).0))
            .collect();
        eprintln!("{reading:?}: {errors:?}");
        for pair in errors.windows(2) {
            // Strict decrease until the last step, which may sit on the rounding floor.
            assert!(
                pair[1].1 < pair[0].1,
                "{reading:?}: {} nodes {:e} is not better than {} nodes {:e}",
                pair[1].0,
                pair[1].1,
                pair[0].0,
                pair[0].1
            );
        }
        // Too few nodes fails the tolerance, so the grid test does test the node count.
        assert!(errors[0].1 > TOLERANCE, "{reading:?}: {errors:?}");
        assert!(
            errors.last().unwrap().1 <= TOLERANCE,
            "{reading:?}: {errors:?}"
        );
    }
}

#[test]
fn sidewall_crossing_the_axle_is_rejected() {
    let mut rejected = 0;
    for &psi0 in &psi_grid() {
        for &k in &RATIOS {
            let result =
                dimensionless_coefficients(psi0, k, Reading::Consistent, Method::ClosedForm);
            if beads_clear_of_axle(psi0, k) {
                assert!(result.is_ok(), "ψ0 = {psi0}, a/b = {k}: {result:?}");
            } else {
                assert!(
                    matches!(result, Err(GeometryError::SidewallCrossesAxle { .. })),
                    "ψ0 = {psi0}, a/b = {k}: {result:?}"
                );
                rejected += 1;
            }
        }
    }
    // a/b = 0.5 fails from ψ0 = 120° on, a/b = 0.75 from about 139°: the grid does reach them.
    assert!(rejected > 10, "{rejected}");
}
