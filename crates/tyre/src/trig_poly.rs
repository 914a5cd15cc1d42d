//! Exact integration of the functions that the sidewall solution is made of.
//!
//! Every ψ-integrand of the stiffness coefficients (D1.8) is a finite sum of terms
//! `c ψⁿ cos(mψ)` and `c ψⁿ sin(mψ)` (products of at most two half-fibre functions with
//! `a/b + cos ψ`, `sin ψ` or `cos ψ`), so its integral over `[0, ψ0]` is a closed-form
//! expression in ψ0: this module evaluates those closed forms through the elementary
//! antiderivatives of `ψⁿ cos mψ` and `ψⁿ sin mψ`.

use crate::sidewall::HalfFibreFunction;

/// Highest power of ψ and highest frequency that products of our functions reach.
const MAX_POWER: usize = 3;
const MAX_FREQ: usize = 3;

/// `Σ ψⁿ (c[n][m] cos mψ + s[n][m] sin mψ)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TrigPoly {
    cos: [[f64; MAX_FREQ + 1]; MAX_POWER + 1],
    sin: [[f64; MAX_FREQ + 1]; MAX_POWER + 1],
}

impl TrigPoly {
    pub(crate) fn zero() -> Self {
        Self {
            cos: [[0.0; MAX_FREQ + 1]; MAX_POWER + 1],
            sin: [[0.0; MAX_FREQ + 1]; MAX_POWER + 1],
        }
    }

    /// The constant `c`.
    pub(crate) fn constant(c: f64) -> Self {
        let mut t = Self::zero();
        t.cos[0][0] = c;
        t
    }

    /// `c cos ψ`.
    pub(crate) fn cos(c: f64) -> Self {
        let mut t = Self::zero();
        t.cos[0][1] = c;
        t
    }

    /// `c sin ψ`.
    pub(crate) fn sin(c: f64) -> Self {
        let mut t = Self::zero();
        t.sin[0][1] = c;
        t
    }

    /// The polynomial `Σ cₙ ψⁿ`.
    pub(crate) fn poly(coefficients: &[f64]) -> Self {
        let mut t = Self::zero();
        for (n, c) in coefficients.iter().enumerate() {
            t.cos[n][0] = *c;
        }
        t
    }

    pub(crate) fn add(&self, other: &Self) -> Self {
        let mut t = *self;
        for n in 0..=MAX_POWER {
            for m in 0..=MAX_FREQ {
                t.cos[n][m] += other.cos[n][m];
                t.sin[n][m] += other.sin[n][m];
            }
        }
        t
    }

    /// Product, with `cos a cos b = ½[cos(a−b) + cos(a+b)]` and its companions.
    ///
    /// # Panics
    /// If the product leaves the fixed power or frequency range (a programming error).
    pub(crate) fn mul(&self, other: &Self) -> Self {
        let mut t = Self::zero();
        for n1 in 0..=MAX_POWER {
            for m1 in 0..=MAX_FREQ {
                let (c1, s1) = (self.cos[n1][m1], self.sin[n1][m1]);
                if c1 == 0.0 && s1 == 0.0 {
                    continue;
                }
                for n2 in 0..=MAX_POWER {
                    for m2 in 0..=MAX_FREQ {
                        let (c2, s2) = (other.cos[n2][m2], other.sin[n2][m2]);
                        if c2 == 0.0 && s2 == 0.0 {
                            continue;
                        }
                        let n = n1 + n2;
                        assert!(n <= MAX_POWER && m1 + m2 <= MAX_FREQ, "TrigPoly overflow");
                        let sum = m1 + m2;
                        let diff = m1.abs_diff(m2);
                        // Sign of sin(m1 − m2) when written as sin(|m1 − m2|).
                        let sd = if m1 >= m2 { 1.0 } else { -1.0 };
                        // cos·cos
                        t.cos[n][diff] += 0.5 * c1 * c2;
                        t.cos[n][sum] += 0.5 * c1 * c2;
                        // sin·sin = ½[cos(m1−m2) − cos(m1+m2)]
                        t.cos[n][diff] += 0.5 * s1 * s2;
                        t.cos[n][sum] -= 0.5 * s1 * s2;
                        // sin1·cos2 = ½[sin(m1+m2) + sin(m1−m2)]
                        t.sin[n][sum] += 0.5 * s1 * c2;
                        t.sin[n][diff] += 0.5 * s1 * c2 * sd;
                        // cos1·sin2 = ½[sin(m1+m2) − sin(m1−m2)]
                        t.sin[n][sum] += 0.5 * c1 * s2;
                        t.sin[n][diff] -= 0.5 * c1 * s2 * sd;
                    }
                }
            }
        }
        t
    }

    /// Value at ψ (for tests).
    #[cfg(test)]
    pub(crate) fn value(&self, psi: f64) -> f64 {
        let mut v = 0.0;
        for n in 0..=MAX_POWER {
            for m in 0..=MAX_FREQ {
                let x = m as f64 * psi;
                v += psi.powi(n as i32) * (self.cos[n][m] * x.cos() + self.sin[n][m] * x.sin());
            }
        }
        v
    }

    /// `∫₀^X` of the function, in closed form.
    ///
    /// For `m ≥ 1` the antiderivatives follow from integration by parts:
    /// `C_n = Xⁿ sin(mX)/m − (n/m) S_{n−1}`, `S_n = −Xⁿ cos(mX)/m + (n/m) C_{n−1}` (n ≥ 1,
    /// `C_0 = sin(mX)/m`, `S_0 = (1 − cos mX)/m`), with `C_n = ∫₀^X ψⁿ cos mψ`,
    /// `S_n = ∫₀^X ψⁿ sin mψ`.
    pub(crate) fn integral(&self, x: f64) -> f64 {
        let mut total = 0.0;
        for m in 0..=MAX_FREQ {
            if m == 0 {
                for n in 0..=MAX_POWER {
                    total += self.cos[n][0] * x.powi(n as i32 + 1) / (n as f64 + 1.0);
                }
                continue;
            }
            let mf = m as f64;
            let (smx, cmx) = (mf * x).sin_cos();
            let mut c_prev = smx / mf;
            let mut s_prev = (1.0 - cmx) / mf;
            total += self.cos[0][m] * c_prev + self.sin[0][m] * s_prev;
            for n in 1..=MAX_POWER {
                let xn = x.powi(n as i32);
                let nf = n as f64;
                let c_n = xn * smx / mf - nf / mf * s_prev;
                let s_n = -xn * cmx / mf + nf / mf * c_prev;
                total += self.cos[n][m] * c_n + self.sin[n][m] * s_n;
                c_prev = c_n;
                s_prev = s_n;
            }
        }
        total
    }
}

impl From<&HalfFibreFunction> for TrigPoly {
    fn from(h: &HalfFibreFunction) -> Self {
        let mut t = Self::poly(&h.poly);
        t.cos[0][1] = h.cos;
        t.sin[0][1] = h.sin;
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Composite Simpson rule, an independent check of the closed-form antiderivatives.
    fn simpson(f: impl Fn(f64) -> f64, x: f64) -> f64 {
        let n = 20_000;
        let h = x / n as f64;
        let mut s = f(0.0) + f(x);
        for i in 1..n {
            s += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }

    #[test]
    fn products_and_integrals_match_pointwise_evaluation() {
        let a = TrigPoly::poly(&[0.3, -1.2, 0.7])
            .add(&TrigPoly::cos(0.4))
            .add(&TrigPoly::sin(-0.9));
        let b = TrigPoly::poly(&[1.0, 0.5])
            .add(&TrigPoly::sin(2.0))
            .add(&TrigPoly::cos(0.1));
        let c = TrigPoly::constant(3.0).add(&TrigPoly::cos(1.0));
        let p = a.mul(&b).mul(&c);
        for psi in [0.1, 0.9, 2.3] {
            let expected = a.value(psi) * b.value(psi) * c.value(psi);
            assert!((p.value(psi) - expected).abs() < 1e-12 * (1.0 + expected.abs()));
        }
        let x = 2.7;
        let exact = p.integral(x);
        let numeric = simpson(|s| p.value(s), x);
        assert!(
            (exact - numeric).abs() < 1e-9 * exact.abs(),
            "{exact} vs {numeric}"
        );
    }
}
