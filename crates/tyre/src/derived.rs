//! Quantities a tyre engineer reads from the coefficients: tread tension, foundation
//! stiffnesses, relaxation length, characteristic roots of the free arc, stability.
//!
//! Derivation chapter D1.11 (complete second-order potential) and D1.12 (free-arc roots).

use num_complex::Complex64;

use crate::stiffness::Coefficients;

/// Derived quantities of one tyre at one pressure.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Derived {
    /// `T0 = −n0/r`, N: tension of the tread ring in the undeformed inflated state.
    pub tread_tension: f64,
    /// `c_y = n3/r³`, N/m²: lateral foundation stiffness per unit length of tread.
    pub lateral_stiffness: f64,
    /// `c_x = n2/r³`, N/m²: circumferential foundation stiffness per unit length.
    pub circumferential_stiffness: f64,
    /// `c_r = n1/r³`, N/m²: radial foundation stiffness per unit length (before the
    /// inextensibility constraint couples `u` to `v`).
    pub radial_stiffness: f64,
    /// `σ = r √(−n0/n3) = √(T0/c_y)`, m: relaxation length of the free tread (lateral
    /// deflection decays as `exp(−s/σ)` along the free arc), D1.12.
    pub relaxation_length: f64,
    /// `γ = √(−n3/n0) = r/σ`, per radian of α: lateral root of the free arc (3.5).
    pub gamma: f64,
    /// `n̄ = 1 + (n1/2 + n12)/n0` of (3.5).
    pub n_bar: f64,
    /// The four roots `D_k` of `D⁴ + 2n̄ D² + (1 − n2/n0) = 0` (D1.12, erratum E3.1): the
    /// in-plane free-arc solution is `V = Σ C_k exp(D_k α)`. Ordered `D1, D2 = −D1, D3, D4 = −D3`
    /// with `Re D1, Re D3 ≥ 0` and `|D1| ≤ |D3|` (see [`in_plane_roots`]).
    pub in_plane_roots: [Complex64; 4],
    /// Mode-by-mode stability of the complete second-order potential.
    pub stability: Stability,
}

/// Positive definiteness of the complete second-order potential (D1.11), mode by mode:
/// `v = cos mφ` costs `π κ_v(m)/2`, `w = cos mφ` costs `π κ_w(m)/2`, with
/// `κ_v(m) = (n1 + 2n12) m² + n2 − n0 (1 − m²)²` and `κ_w(m) = n3 − n0 m²`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Stability {
    /// `min over m ≥ 0 of κ_v(m)`, N·m.
    pub in_plane_min: f64,
    /// The circumferential wave number `m` at which it occurs.
    pub in_plane_min_mode: u32,
    /// `min over m ≥ 0 of κ_w(m)`, N·m (attained at m = 0 when n0 < 0).
    pub lateral_min: f64,
    /// The lateral wave number at which it occurs.
    pub lateral_min_mode: u32,
}

impl Stability {
    /// Whether every mode has positive, finite energy: false for non-finite coefficients, whose
    /// minima are NaN or ±∞.
    pub fn is_stable(&self) -> bool {
        let positive = |x: f64| x.is_finite() && x > 0.0;
        positive(self.in_plane_min) && positive(self.lateral_min)
    }
}

/// `κ_v(m)`, N·m: energy of the in-plane mode `v = cos mφ, u = −v'` per `π/2`, D1.11.
pub fn in_plane_mode_stiffness(n: &Coefficients, m: u32) -> f64 {
    let m2 = f64::from(m).powi(2);
    (n.n1 + 2.0 * n.n12) * m2 + n.n2 - n.n0 * (1.0 - m2).powi(2)
}

/// `κ_w(m)`, N·m: energy of the lateral mode `w = cos mφ` per `π/2`, D1.11.
pub fn lateral_mode_stiffness(n: &Coefficients, m: u32) -> f64 {
    n.n3 - n.n0 * f64::from(m).powi(2)
}

/// The complete second-order potential (D1.11) of periodic tread fields sampled at `N` equally
/// spaced `φ_j = 2πj/N`, J (N·m × rad): `Π = ½ ∫ [(n1 + 2n12) v'² + n2 v² + n3 w² − n0 ((v + v'')² + w'²)] dφ`,
/// evaluated exactly for the trigonometric interpolant of the samples.
///
/// Returns `None` unless `v` and `w` have the same, non-zero length.
pub fn complete_potential(n: &Coefficients, v: &[f64], w: &[f64]) -> Option<f64> {
    if v.len() != w.len() || v.is_empty() {
        return None;
    }
    let len = v.len();
    let mut energy = 0.0;
    // Discrete Fourier coefficients; Π is diagonal in m (Parseval).
    for m in 0..=len / 2 {
        let (mut vc, mut vs, mut wc, mut ws) = (0.0, 0.0, 0.0, 0.0);
        for j in 0..len {
            let x = std::f64::consts::TAU * (m * j) as f64 / len as f64;
            let (s, c) = x.sin_cos();
            vc += v[j] * c;
            vs += v[j] * s;
            wc += w[j] * c;
            ws += w[j] * s;
        }
        // Mean-square weight: ∫ (a cos + b sin)² = π (a² + b²) for m > 0; the Nyquist and
        // m = 0 terms carry the full 2π weight of their single real coefficient.
        let nyquist = len % 2 == 0 && m == len / 2;
        let scale = if m == 0 || nyquist {
            1.0 / len as f64
        } else {
            2.0 / len as f64
        };
        let weight = if m == 0 || nyquist {
            std::f64::consts::TAU
        } else {
            std::f64::consts::PI
        };
        let amp_v = (vc * scale).powi(2) + (vs * scale).powi(2);
        let amp_w = (wc * scale).powi(2) + (ws * scale).powi(2);
        let m = m as u32;
        energy += 0.5
            * weight
            * (in_plane_mode_stiffness(n, m) * amp_v + lateral_mode_stiffness(n, m) * amp_w);
    }
    Some(energy)
}

/// Highest wave number examined by [`stability`]; beyond it `−n0 m⁴` dominates every term.
const STABILITY_MODES: u32 = 64;

/// Mode-by-mode stability of the complete second-order potential (D1.11).
///
/// A mode whose energy is NaN (non-finite coefficients) is the minimum, and stays it, so that
/// [`Stability::is_stable`] is false and the mode is named.
pub fn stability(n: &Coefficients) -> Stability {
    // `candidate` replaces `best` if it is lower or NaN; a NaN best is kept.
    let lower =
        |candidate: f64, best: f64| !best.is_nan() && (candidate.is_nan() || candidate < best);
    let mut best_v = (f64::INFINITY, 0);
    let mut best_w = (f64::INFINITY, 0);
    for m in 0..=STABILITY_MODES {
        let kv = in_plane_mode_stiffness(n, m);
        if lower(kv, best_v.0) {
            best_v = (kv, m);
        }
        let kw = lateral_mode_stiffness(n, m);
        if lower(kw, best_w.0) {
            best_w = (kw, m);
        }
    }
    Stability {
        in_plane_min: best_v.0,
        in_plane_min_mode: best_v.1,
        lateral_min: best_w.0,
        lateral_min_mode: best_w.1,
    }
}

/// The four roots of `D⁴ + 2n̄ D² + (1 − n2/n0) = 0` (D1.12), as `[D1, −D1, D3, −D3]` with
/// `Re D1, Re D3 ≥ 0` and the slow root first, `|D1| ≤ |D3|` (the labelling of D3.7: for the
/// default tyre `D1 = 0.4457`, `D3 = 8.919`).
pub fn in_plane_roots(n: &Coefficients) -> [Complex64; 4] {
    let n_bar = 1.0 + (0.5 * n.n1 + n.n12) / n.n0;
    let q = 1.0 - n.n2 / n.n0;
    let disc = Complex64::new(n_bar * n_bar - q, 0.0).sqrt();
    let right = |d: Complex64| if d.re < 0.0 { -d } else { d };
    let a = right((Complex64::new(-n_bar, 0.0) + disc).sqrt());
    let b = right((Complex64::new(-n_bar, 0.0) - disc).sqrt());
    let (d1, d3) = if a.norm() <= b.norm() { (a, b) } else { (b, a) };
    [d1, -d1, d3, -d3]
}

impl Derived {
    /// Derived quantities from coefficients and the tread radius `r` (m).
    pub fn new(n: &Coefficients, tread_radius: f64) -> Self {
        let r = tread_radius;
        let r3 = r.powi(3);
        Self {
            tread_tension: -n.n0 / r,
            lateral_stiffness: n.n3 / r3,
            circumferential_stiffness: n.n2 / r3,
            radial_stiffness: n.n1 / r3,
            relaxation_length: r * (-n.n0 / n.n3).sqrt(),
            gamma: (-n.n3 / n.n0).sqrt(),
            n_bar: 1.0 + (0.5 * n.n1 + n.n12) / n.n0,
            in_plane_roots: in_plane_roots(n),
            stability: stability(n),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Note 5 of the reading notes: with the sidewall coefficients switched off (only the tread
    /// tension n0 left) a rigid translation of the ring, `v = cos α`, must solve the free-arc
    /// equations, so `D = ±i` (double). The printed sign of n̄ in (3.5) gives `D = ±1`.
    #[test]
    fn rigid_translation_is_a_free_arc_solution_without_sidewall() {
        let n = Coefficients {
            n0: -100.0,
            n1: 0.0,
            n2: 0.0,
            n3: 0.0,
            n12: 0.0,
        };
        for d in in_plane_roots(&n) {
            assert!((d * d + 1.0).norm() < 1e-12, "{d}");
        }
    }

    /// Regression (issue 15): NaN coefficients left both minima at +∞ (`NaN < ∞` is false), so
    /// a tyre whose coefficients overflowed was reported stable.
    #[test]
    fn non_finite_coefficients_are_not_stable() {
        let good = Coefficients {
            n0: -134.9,
            n1: 6466.0,
            n2: 1024.0,
            n3: 1126.0,
            n12: -89.5,
        };
        assert!(stability(&good).is_stable());
        let all_nan = Coefficients {
            n0: f64::NAN,
            n1: f64::NAN,
            n2: f64::NAN,
            n3: f64::NAN,
            n12: f64::NAN,
        };
        let overflowed = Coefficients {
            n0: f64::NEG_INFINITY,
            n1: f64::INFINITY,
            n2: f64::INFINITY,
            n3: f64::INFINITY,
            n12: f64::INFINITY,
        };
        let one_nan_late = Coefficients {
            n1: f64::NAN,
            ..good
        };
        let infinite_n3 = Coefficients {
            n3: f64::INFINITY,
            ..good
        };
        for n in [all_nan, overflowed, one_nan_late, infinite_n3] {
            let s = stability(&n);
            assert!(!s.is_stable(), "{n:?}: {s:?}");
            assert!(!Derived::new(&n, 0.3135).stability.is_stable());
        }
        assert!(stability(&one_nan_late).in_plane_min.is_nan());
    }

    #[test]
    fn roots_solve_the_quartic() {
        let n = Coefficients {
            n0: -300.0,
            n1: 5000.0,
            n2: 800.0,
            n3: 900.0,
            n12: 120.0,
        };
        let n_bar = 1.0 + (0.5 * n.n1 + n.n12) / n.n0;
        for d in in_plane_roots(&n) {
            let d2 = d * d;
            let residual = d2 * d2 + 2.0 * n_bar * d2 + (1.0 - n.n2 / n.n0);
            assert!(residual.norm() < 1e-9 * (1.0 + d2.norm().powi(2)));
        }
    }

    #[test]
    fn sampled_potential_matches_mode_formula() {
        let n = Coefficients {
            n0: -300.0,
            n1: 5000.0,
            n2: 800.0,
            n3: 900.0,
            n12: 120.0,
        };
        let len = 32;
        let phi: Vec<f64> = (0..len)
            .map(|j| std::f64::consts::TAU * j as f64 / len as f64)
            .collect();
        let v: Vec<f64> = phi.iter().map(|p| 0.3 + 0.01 * (2.0 * p).cos()).collect();
        let w: Vec<f64> = phi.iter().map(|p| 0.02 * (3.0 * p).sin()).collect();
        let e = complete_potential(&n, &v, &w).unwrap();
        let expected = 0.5 * std::f64::consts::TAU * in_plane_mode_stiffness(&n, 0) * 0.09
            + 0.5
                * std::f64::consts::PI
                * (in_plane_mode_stiffness(&n, 2) * 1e-4 + lateral_mode_stiffness(&n, 3) * 4e-4);
        assert!((e - expected).abs() < 1e-10 * expected.abs());
    }
}
