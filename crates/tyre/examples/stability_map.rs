//! Stability map of the complete second-order potential (D1.11) over the (ψ0, a/b) plane.
//!
//! The inflated, undeformed state `u = v = w = 0` is stable iff every circumferential mode has
//! positive energy: `κ_v(m) = (n1 + 2n12) m² + n2 − n0 (1 − m²)² > 0` (in-plane, `v = cos mφ`,
//! `u = −v'`) and `κ_w(m) = n3 − n0 m² > 0` (lateral, `w = cos mφ`). Every `n_k / (p b³)`
//! depends on ψ0 and a/b only (D1.10), so the pressure and the size drop out and the plane
//! (ψ0, a/b) is the whole parameter space.
//!
//! The example scans a 40 × 30 grid in both readings of (1.12), finds the stability boundary
//! along ψ0 by bisection for every a/b row, and prints a markdown document. Regenerate
//! `docs/stability.md` with
//!
//! ```text
//! cargo run --release -p tyre --example stability_map > docs/stability.md
//! ```
//!
//! `tests/properties.rs` parses that document and recomputes the map, the boundary and the
//! coefficient table, so the document cannot drift from the code.

use tyre::derived::{stability, Stability};
use tyre::stiffness::{dimensionless_coefficients, Coefficients, Method};
use tyre::Reading;

/// ψ0 grid, degrees: `PSI_COLUMNS` equally spaced values from `PSI_FIRST` to `PSI_LAST`.
const PSI_FIRST: f64 = 20.0;
const PSI_LAST: f64 = 178.0;
const PSI_COLUMNS: usize = 40;
/// a/b grid: `RATIO_ROWS` equally spaced values from `RATIO_FIRST` to `RATIO_LAST`.
const RATIO_FIRST: f64 = 1.1;
const RATIO_LAST: f64 = 12.0;
const RATIO_ROWS: usize = 30;
/// Bisection tolerance on ψ0, rad.
const BISECTION_TOLERANCE: f64 = 1e-6;
/// Representative points (ψ0 in degrees, a/b) for the coefficient table; the second is the
/// default passenger tyre (a = 0.2285 m, b = 0.085 m, ψ0 = 116.6°).
const REPRESENTATIVE: [(f64, f64); 8] = [
    (30.0, 4.0),
    (60.0, 1.5),
    (90.0, 2.0),
    (116.6, 0.2285 / 0.085),
    (150.0, 1.5),
    (170.0, 1.5),
    (170.0, 10.0),
    (178.0, 1.1),
];

fn linspace(first: f64, last: f64, count: usize, index: usize) -> f64 {
    first + (last - first) * index as f64 / (count - 1) as f64
}

fn coefficients(psi0_deg: f64, ratio: f64, reading: Reading) -> Coefficients {
    dimensionless_coefficients(psi0_deg.to_radians(), ratio, reading, Method::ClosedForm)
        .expect("the grid lies inside the valid geometry range")
}

/// One map character: `.` stable, `v` only an in-plane mode fails, `w` only a lateral mode
/// fails, `X` both fail.
fn class_char(s: &Stability) -> char {
    match (s.in_plane_min > 0.0, s.lateral_min > 0.0) {
        (true, true) => '.',
        (false, true) => 'v',
        (true, false) => 'w',
        (false, false) => 'X',
    }
}

/// Base-36 digit of a mode number (`m ≥ 36` prints `+`).
fn mode_char(m: u32) -> char {
    char::from_digit(m, 36).unwrap_or('+')
}

fn describe(s: &Stability) -> String {
    let mut failing = Vec::new();
    if s.in_plane_min <= 0.0 {
        failing.push(format!("in-plane m = {}", s.in_plane_min_mode));
    }
    if s.lateral_min <= 0.0 {
        failing.push(format!("lateral m = {}", s.lateral_min_mode));
    }
    if failing.is_empty() {
        "stable".to_owned()
    } else {
        failing.join(", ")
    }
}

/// Bisection on ψ0 (rad) between `lo` and `hi`, whose stability differs.
fn bisect(ratio: f64, reading: Reading, mut lo: f64, mut hi: f64) -> f64 {
    let stable = |psi: f64| stability(&coefficients(psi.to_degrees(), ratio, reading)).is_stable();
    let lo_stable = stable(lo);
    assert_ne!(lo_stable, stable(hi));
    while hi - lo > BISECTION_TOLERANCE {
        let mid = 0.5 * (lo + hi);
        if stable(mid) == lo_stable {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn report(reading: Reading) {
    println!("## Reading `{}`\n", reading.name());
    let psis: Vec<f64> = (0..PSI_COLUMNS)
        .map(|j| linspace(PSI_FIRST, PSI_LAST, PSI_COLUMNS, j))
        .collect();
    let ratios: Vec<f64> = (0..RATIO_ROWS)
        .map(|i| linspace(RATIO_FIRST, RATIO_LAST, RATIO_ROWS, i))
        .collect();
    let grid: Vec<Vec<Stability>> = ratios
        .iter()
        .map(|&k| {
            psis.iter()
                .map(|&p| stability(&coefficients(p, k, reading)))
                .collect()
        })
        .collect();

    let stable_count = grid.iter().flatten().filter(|s| s.is_stable()).count();
    println!(
        "{stable_count} of {} grid points are stable.\n",
        PSI_COLUMNS * RATIO_ROWS
    );
    // Weakest margins over the grid, in units of p b³ and relative to |n0|.
    let mut weakest_v = (f64::INFINITY, 0.0, 0.0, 0);
    let mut weakest_w = (f64::INFINITY, 0.0, 0.0, 0);
    for (i, row) in grid.iter().enumerate() {
        for (j, s) in row.iter().enumerate() {
            if s.in_plane_min < weakest_v.0 {
                weakest_v = (s.in_plane_min, psis[j], ratios[i], s.in_plane_min_mode);
            }
            if s.lateral_min < weakest_w.0 {
                weakest_w = (s.lateral_min, psis[j], ratios[i], s.lateral_min_mode);
            }
        }
    }
    println!(
        "Smallest in-plane energy on the grid: min κ_v = {:.6e} p b³ (m = {}) at ψ0 = {:.4}°, a/b = {:.4}.",
        weakest_v.0, weakest_v.3, weakest_v.1, weakest_v.2
    );
    println!(
        "Smallest lateral energy on the grid: min κ_w = {:.6e} p b³ (m = {}) at ψ0 = {:.4}°, a/b = {:.4}.\n",
        weakest_w.0, weakest_w.3, weakest_w.1, weakest_w.2
    );

    println!("### Map\n");
    println!(
        "Rows: a/b from {RATIO_LAST} (top) down to {RATIO_FIRST}; columns: ψ0 from {PSI_FIRST}° (left) to {PSI_LAST}° (right), \
         {RATIO_ROWS} × {PSI_COLUMNS} equally spaced values. \
         `.` stable, `v` an in-plane mode has κ_v ≤ 0, `w` a lateral mode has κ_w ≤ 0, `X` both.\n"
    );
    println!("```text");
    println!("map {} a/b\\psi0", reading.name());
    for i in (0..RATIO_ROWS).rev() {
        let row: String = grid[i].iter().map(class_char).collect();
        println!("{:7.4} |{row}|", ratios[i]);
    }
    println!("```\n");
    println!(
        "The in-plane mode number `m` of the smallest κ_v at each point (base 36: `a` = 10, …; `+` ≥ 36):\n"
    );
    println!("```text");
    println!("modes {} a/b\\psi0", reading.name());
    for i in (0..RATIO_ROWS).rev() {
        let row: String = grid[i]
            .iter()
            .map(|s| mode_char(s.in_plane_min_mode))
            .collect();
        println!("{:7.4} |{row}|", ratios[i]);
    }
    println!("```\n");

    println!(
        "Which family has the smaller energy at each point (`i` in-plane: min κ_v ≤ min κ_w, \
         `l` lateral otherwise):\n"
    );
    println!("```text");
    println!("weaker {} a/b\\psi0", reading.name());
    for i in (0..RATIO_ROWS).rev() {
        let row: String = grid[i]
            .iter()
            .map(|s| {
                if s.in_plane_min <= s.lateral_min {
                    'i'
                } else {
                    'l'
                }
            })
            .collect();
        println!("{:7.4} |{row}|", ratios[i]);
    }
    println!("```\n");

    println!("### Boundary\n");
    let mut boundary = Vec::new();
    for (i, row) in grid.iter().enumerate() {
        for j in 1..PSI_COLUMNS {
            if row[j - 1].is_stable() != row[j].is_stable() {
                let psi = bisect(
                    ratios[i],
                    reading,
                    psis[j - 1].to_radians(),
                    psis[j].to_radians(),
                );
                let (stable_side, unstable) = if row[j - 1].is_stable() {
                    ("below", &row[j])
                } else {
                    ("above", &row[j - 1])
                };
                boundary.push((ratios[i], psi, stable_side, describe(unstable)));
            }
        }
    }
    if boundary.is_empty() {
        println!(
            "No change of stability along ψ0 in any a/b row of the grid: no boundary ψ0*(a/b) in \
             {PSI_FIRST}° ≤ ψ0 ≤ {PSI_LAST}°, {RATIO_FIRST} ≤ a/b ≤ {RATIO_LAST}.\n"
        );
    } else {
        println!(
            "Found by bisection on ψ0 to {BISECTION_TOLERANCE:e} rad between neighbouring grid columns.\n"
        );
        println!("| reading | a/b | ψ0* (deg) | stable side | fails on the unstable side |");
        println!("|---|---|---|---|---|");
        for (k, psi, side, fail) in &boundary {
            println!(
                "| {} | {k:.4} | {:.5} | {side} | {fail} |",
                reading.name(),
                psi.to_degrees()
            );
        }
        println!();
    }

    println!("### Dimensionless coefficients at representative points\n");
    println!("All `n_k / (p b³)`; κ in the same unit, with the mode number of the minimum.\n");
    println!(
        "| reading | ψ0 (deg) | a/b | n0 | n1 | n2 | n3 | n12 | min κ_v (m) | min κ_w (m) | class |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for (psi, k) in REPRESENTATIVE {
        let n = coefficients(psi, k, reading);
        let s = stability(&n);
        println!(
            "| {} | {psi} | {k} | {:.12e} | {:.12e} | {:.12e} | {:.12e} | {:.12e} | {:.6e} ({}) | {:.6e} ({}) | {} |",
            reading.name(),
            n.n0,
            n.n1,
            n.n2,
            n.n3,
            n.n12,
            s.in_plane_min,
            s.in_plane_min_mode,
            s.lateral_min,
            s.lateral_min_mode,
            describe(&s)
        );
    }
    println!();
}

fn main() {
    println!("# Stability of the inflated tyre over (ψ0, a/b)\n");
    println!("Generated by `crates/tyre/examples/stability_map.rs`; regenerate with\n");
    println!(
        "```sh\ncargo run --release -p tyre --example stability_map > docs/stability.md\n```\n"
    );
    println!(
        "The undeformed inflated state is stable iff the complete second-order potential (D1.11) \
         is positive definite, mode by mode: κ_v(m) = (n1 + 2n12) m² + n2 − n0 (1 − m²)² > 0 and \
         κ_w(m) = n3 − n0 m² > 0 for every m ≥ 0 (checked for m ≤ 64 by `tyre::derived::stability`; \
         beyond that −n0 m⁴ dominates). All n_k / (p b³) depend on ψ0 and a/b only (D1.10), so \
         pressure and size drop out. Coefficients by the closed form (`Method::ClosedForm`). \
         `tests/properties.rs` recomputes this document's map, boundary and table.\n"
    );
    println!(
        "Modes: in-plane m = 0 is a rigid rotation of the tread ring relative to the rim \
         (κ_v(0) = n2 − n0), m = 1 a rigid translation (κ_v(1) = n1 + 2n12 + n2); lateral \
         m = 0 is a uniform axial shift of the tread (κ_w(0) = n3). Units: every κ and n_k \
         below is divided by p b³.\n"
    );
    for reading in [Reading::Consistent, Reading::Printed] {
        report(reading);
    }
}
