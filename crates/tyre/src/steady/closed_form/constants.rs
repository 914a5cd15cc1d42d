//! The in-plane roots `D1, D3` of (3.5) and the constants `G13, G31, H1..H6` of (3.9) with
//! the corrections of E3.5 (D3.13).

use std::f64::consts::PI;

use num_complex::Complex64;

use crate::steady::RollingTyre;

/// The constants of (3.9) with the corrected `G13`, `G31` (E3.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct HConstants {
    /// `G13 = D1 th πD1 − D3 th πD3`.
    pub g13: f64,
    /// `G31 = D3 th πD1 − D1 th πD3` (E3.5; the printed definition would give `−G13`).
    pub g31: f64,
    /// `H1..H6` of (3.9).
    pub h: [f64; 6],
}

/// The in-plane roots `(D1, D3)` of (3.5) (E3.1) with `Re D ≥ 0`, the slow one first
/// (`|D1| ≤ |D3|`). For the default tyre `D1 = 0.445722`, `D3 = 8.918796` (D3.7).
pub(super) fn slow_fast_roots(tyre: &RollingTyre) -> (Complex64, Complex64) {
    let roots = tyre.derived().in_plane_roots;
    let fix = |d: Complex64| if d.re < 0.0 { -d } else { d };
    let (a, b) = (fix(roots[0]), fix(roots[2]));
    if a.norm() <= b.norm() {
        (a, b)
    } else {
        (b, a)
    }
}

/// `th(πD)` in complex arithmetic (real for real D).
fn th(d: Complex64) -> Complex64 {
    (d * PI).tanh()
}

/// `G13`, `G31` and `H1..H6` of (3.9) with the definition of E3.5,
/// `G_ik = D_i th πD_1 − D_k th πD_3`. Complex arithmetic covers a complex quartet of roots;
/// the `H` are real in either case (for `D3 = conj D1` the numerators and denominators are
/// both imaginary), and their real parts are returned. D3.13.
pub(super) fn h_constants(d1: Complex64, d3: Complex64) -> HConstants {
    let (t1, t3) = (th(d1), th(d3));
    let g13 = d1 * t1 - d3 * t3;
    let g31 = d3 * t1 - d1 * t3;
    let p = d1 * d3;
    let q = d3 * d3 - d1 * d1;
    let h1 = p * g13 / g31;
    let h2 = q * t1 * t3 / g31;
    let h3 = p * g31 / g13;
    let h4 = p * q * t1 * t3 / g13;
    let h5 = (d3 * d3 * d3 * t1 - d1 * d1 * d1 * t3) / g31;
    let h6 = -p * q / g31;
    // For a complex quartet G13 and G31 are imaginary; report their imaginary parts then.
    let real_or_im = |z: Complex64| if z.re.abs() >= z.im.abs() { z.re } else { z.im };
    HConstants {
        g13: real_or_im(g13),
        g31: real_or_im(g31),
        h: [h1.re, h2.re, h3.re, h4.re, h5.re, h6.re],
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{passenger, rel};
    use super::*;

    /// D3.13: `G13 = −8.524`, `G31 = 7.451`, `H1..H6 = −4.548, 9.429, −3.475, −32.76, 84.29,
    /// −42.33` for the default tyre (4 significant digits as printed in the derivation).
    #[test]
    fn h_constants_match_the_derivation() {
        let t = passenger();
        let (d1, d3) = slow_fast_roots(&t);
        // The derivation quotes the coefficients to 5 digits, so its roots agree to ~1e-5.
        assert!(
            rel(d1.re, 0.445722) < 2e-5 && rel(d3.re, 8.918796) < 2e-5,
            "{d1} {d3}"
        );
        let hc = h_constants(d1, d3);
        assert!(rel(hc.g13, -8.524) < 1e-4, "{}", hc.g13);
        assert!(rel(hc.g31, 7.451) < 1e-4, "{}", hc.g31);
        let want = [-4.548, 9.429, -3.475, -32.76, 84.29, -42.33];
        for (h, w) in hc.h.iter().zip(want) {
            assert!(rel(*h, w) < 1.5e-4, "{h} vs {w}");
        }
        // The H do not depend on which root is called D1.
        let swapped = h_constants(d3, d1);
        for (a, b) in swapped.h.iter().zip(hc.h) {
            assert!(rel(*a, b) < 1e-12);
        }
    }
}
