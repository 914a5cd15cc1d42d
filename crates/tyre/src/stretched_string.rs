//! The stretched-string model of the lateral tread (von Schlippe–Keldysh, Pacejka ch. 5): the
//! reference of the simulation's transient checks (issue 4, check 4; D5 part 6).
//!
//! The ring model's lateral problem *is* a stretched string once the free arc is long against
//! the relaxation length: the free tread obeys `T0 W'' = n3 W` (D3.12), so it decays like
//! `e^{−x/σ}` with `σ = r/γ = r√(−n0/n3)`, on a lateral foundation of stiffness
//! `c_y = n3/r³` per unit length and per unit displacement (N/m²). The contact, of half-length
//! `a`, sticks to the ground (2.3), and the tread enters it without a kink (the leading-edge
//! closure D3.11). Travel distance `s` (m) is the time variable; speed drops out (no inertia).
//!
//! Steady state: `C_Fα = 2c_y(σ + a)²` (N/rad) and the static lateral stiffness
//! `C_Fy = 2c_y(σ + a)` (N/m), so the first-order relaxation length is `σ_F = C_Fα/C_Fy = σ + a`.
//!
//! Transients, normalised by their steady value (derivation: the contact deflection is
//! `v(x) = v1(s − (a − x)) + (a − x)` where laid, `v1` the leading-edge deflection with
//! `dv1/ds = 1 − (v1 + a)/σ`, for a unit slip step applied as a yaw of the wheel about the
//! contact centre at `s = 0`; the force is `c_y[∫v dx + σ(v1 + v2)]`):
//! * [`StretchedString::step_response`]: `F(s)/F(∞)` after a step in slip angle at `s = 0`;
//! * [`StretchedString::frequency_response`]: `F/(C_Fα ε)` for a sinusoidal slip angle of
//!   path wave number `k = ω/c` (1/m);
//! * [`first_order_lag`]: the first-order relaxation model `1/(1 + i k σ_F)`.
//!
//! ```
//! use tyre::stretched_string::StretchedString;
//! // Passenger preset at 300 N: a = 30.31 mm, σ = 49.28 mm.
//! let s = StretchedString::new(0.030313, 0.049283, 3.27e5).unwrap();
//! let s63 = s.distance_to_fraction(0.632).unwrap();
//! assert!((s63 / 0.08627 - 1.0).abs() < 2e-3); // 86.27 mm, 1.08 (σ + a)
//! ```

use num_complex::Complex64;

/// Why a string could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StringError {
    /// An input outside its valid range.
    #[error("{field} = {value} {unit} is not valid: valid range is {range}")]
    InvalidInput {
        /// Name of the input.
        field: &'static str,
        /// Value given.
        value: f64,
        /// Unit.
        unit: &'static str,
        /// Valid range.
        range: &'static str,
    },
}

/// A stretched string: contact half-length `a` (m), relaxation length `σ` (m), lateral
/// foundation stiffness `c_y` (N/m²).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StretchedString {
    /// `a`, m.
    pub half_length: f64,
    /// `σ`, m.
    pub relaxation_length: f64,
    /// `c_y`, N/m².
    pub lateral_stiffness: f64,
}

impl StretchedString {
    /// A string with contact half-length `half_length` (m, ≥ 0), relaxation length
    /// `relaxation_length` (m, > 0) and foundation stiffness `lateral_stiffness` (N/m², > 0).
    pub fn new(
        half_length: f64,
        relaxation_length: f64,
        lateral_stiffness: f64,
    ) -> Result<Self, StringError> {
        let bad = |field, value, unit, range| {
            Err(StringError::InvalidInput {
                field,
                value,
                unit,
                range,
            })
        };
        if !(half_length.is_finite() && half_length >= 0.0) {
            return bad("half_length", half_length, "m", "finite, ≥ 0");
        }
        if !(relaxation_length.is_finite() && relaxation_length > 0.0) {
            return bad("relaxation_length", relaxation_length, "m", "finite, > 0");
        }
        if !(lateral_stiffness.is_finite() && lateral_stiffness > 0.0) {
            return bad(
                "lateral_stiffness",
                lateral_stiffness,
                "N/m²",
                "finite, > 0",
            );
        }
        Ok(Self {
            half_length,
            relaxation_length,
            lateral_stiffness,
        })
    }

    /// The string of a ring-model tyre (`σ = r/γ`, `c_y = n3/r³`, [`Derived`](crate::Derived))
    /// with the contact half-length `half_length` (m), e.g. `r(α2 − α1)/2` of a steady state.
    pub fn of_tyre(
        tyre: &crate::steady::RollingTyre,
        half_length: f64,
    ) -> Result<Self, StringError> {
        let d = tyre.derived();
        Self::new(half_length, d.relaxation_length, d.lateral_stiffness)
    }

    /// `C_Fα = 2c_y(σ + a)²`, N/rad.
    pub fn cornering_stiffness(&self) -> f64 {
        let l = self.relaxation_length + self.half_length;
        2.0 * self.lateral_stiffness * l * l
    }

    /// `C_Mα = 2c_y a(σ² + σa + a²/3)`, N·m/rad: the aligning stiffness, `M3 = −C_Mα ε` about
    /// the contact centre. The steady deflection is `v = ε(σ + a − x)` on the contact, with the
    /// free tails carrying `c_y σ v` at the arms `±(σ + a)`.
    pub fn aligning_stiffness(&self) -> f64 {
        let (a, sg) = (self.half_length, self.relaxation_length);
        2.0 * self.lateral_stiffness * a * (sg * sg + sg * a + a * a / 3.0)
    }

    /// `C_Fy = 2c_y(σ + a)`, N/m: force per unit lateral shift of the wheel at rest.
    pub fn lateral_shift_stiffness(&self) -> f64 {
        2.0 * self.lateral_stiffness * (self.relaxation_length + self.half_length)
    }

    /// `σ_F = C_Fα/C_Fy = σ + a`, m: the first-order relaxation length.
    pub fn first_order_relaxation_length(&self) -> f64 {
        self.relaxation_length + self.half_length
    }

    /// `F(s)/F(∞)` at travel `distance` (m, ≥ 0; 0 before) after a unit step in slip angle
    /// applied at `s = 0` as a yaw of the wheel about the contact centre. Exact integrals of
    /// the module's deflection field.
    pub fn step_response(&self, distance: f64) -> f64 {
        let (a, sg) = (self.half_length, self.relaxation_length);
        let s = distance.max(0.0);
        let laid = s.min(2.0 * a);
        let e = |x: f64| (-x / sg).exp();
        // Leading edge, v1(s) = σ − (a + σ) e^{−s/σ}; trailing edge v2.
        let v1 = sg - (a + sg) * e(s);
        let v2 = if s < 2.0 * a {
            a
        } else {
            sg - (a + sg) * e(s - 2.0 * a) + 2.0 * a
        };
        // ∫ over the part not yet relaid (deflection −x, from the yaw) and the laid part.
        let old = 0.5 * (a * a - (a - laid) * (a - laid));
        let new = sg * laid + 0.5 * laid * laid - (a + sg) * sg * (e(s - laid) - e(s));
        (old + new + sg * (v1 + v2)) / (2.0 * (sg + a) * (sg + a))
    }

    /// The travel distance (m) at which [`StretchedString::step_response`] first reaches
    /// `fraction` (in (0, 1)), by bisection; `None` outside (0, 1).
    pub fn distance_to_fraction(&self, fraction: f64) -> Option<f64> {
        if !(fraction > 0.0 && fraction < 1.0) {
            return None;
        }
        let mut hi = self.first_order_relaxation_length();
        while self.step_response(hi) < fraction {
            hi *= 2.0;
            if hi > 1e6 * self.first_order_relaxation_length() {
                return None;
            }
        }
        let mut lo = 0.0;
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.step_response(mid) < fraction {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }

    /// `F2/(C_Fα ε)` for the slip angle `ε = Re e^{iks}` of path wave number `k = ω/c` (1/m):
    /// magnitude and phase of the lateral force relative to the slip angle.
    pub fn frequency_response(&self, wave_number: f64) -> Complex64 {
        let (a, sg) = (self.half_length, self.relaxation_length);
        let k = wave_number;
        let i = Complex64::i();
        let v1 = sg * (1.0 - i * k * a) / (1.0 + i * k * sg);
        let decay = (-2.0 * i * k * a).exp();
        // ∫_{−a}^{a} (v1 + a) e^{−ik(a−x)} dx, with its k → 0 limit 2a.
        let integral = if (k * a).abs() < 1e-8 {
            (v1 + a) * 2.0 * a
        } else {
            (v1 + a) * (1.0 - decay) / (i * k)
        };
        let v2 = (v1 + a) * decay + a;
        (integral + sg * (v1 + v2)) / (2.0 * (sg + a) * (sg + a))
    }
}

/// The first-order relaxation model `F/(C_Fα ε) = 1/(1 + i k σ_F)` at path wave number `k`
/// (1/m) and relaxation length `σ_F` (m).
pub fn first_order_lag(wave_number: f64, relaxation_length: f64) -> Complex64 {
    1.0 / Complex64::new(1.0, wave_number * relaxation_length)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    fn passenger_300n() -> StretchedString {
        StretchedString::new(0.3135 * 0.096692, 0.049283, 3.27e5).unwrap()
    }

    #[test]
    fn step_response_starts_at_zero_and_relaxes_to_one() {
        let s = passenger_300n();
        assert!(s.step_response(0.0).abs() < 1e-15);
        assert!((s.step_response(20.0) - 1.0).abs() < 1e-12);
        // Monotonic.
        let mut last = -1.0;
        for k in 0..400 {
            let f = s.step_response(k as f64 * 1e-3);
            assert!(f >= last - 1e-15, "{k}: {f} < {last}");
            last = f;
        }
    }

    #[test]
    fn aligning_stiffness_agrees_with_a_quadrature_of_the_steady_deflection() {
        // Independent route: −M3/ε = c_y[∫ v x dx over the contact + the tails' σv at ±(σ + a)]
        // with v = σ + a − x (unit ε), by the midpoint rule.
        let s = passenger_300n();
        let (a, sg, c) = (s.half_length, s.relaxation_length, s.lateral_stiffness);
        let n = 20_000;
        let dx = 2.0 * a / n as f64;
        let v = |x: f64| sg + a - x;
        let contact: f64 = (0..n)
            .map(|i| {
                let x = -a + (i as f64 + 0.5) * dx;
                v(x) * x * dx
            })
            .sum();
        let tails = sg * v(a) * (a + sg) - sg * v(-a) * (a + sg);
        let moment = -c * (contact + tails);
        assert!(
            (moment / s.aligning_stiffness() - 1.0).abs() < 1e-8,
            "{moment}"
        );
    }

    #[test]
    fn step_response_matches_the_reference_script() {
        // tools/dynamics_check.py block L (trapezoid quadrature): 86.27 mm at 300 N.
        let s = passenger_300n();
        let s63 = s.distance_to_fraction(0.632).unwrap();
        assert!((s63 * 1e3 - 86.27).abs() < 0.02, "{s63}");
        // 3000 N: a = r·0.354881, s63 = 202.92 mm.
        let t = StretchedString::new(0.3135 * 0.354881, 0.049283, 3.27e5).unwrap();
        let s63 = t.distance_to_fraction(0.632).unwrap();
        assert!((s63 * 1e3 - 202.92).abs() < 0.05, "{s63}");
    }

    #[test]
    fn step_response_agrees_with_a_quadrature_of_the_deflection() {
        // Independent route: integrate v(x) numerically (midpoint rule, 20 000 cells).
        let s = passenger_300n();
        let (a, sg) = (s.half_length, s.relaxation_length);
        let v1 = |d: f64| sg - (a + sg) * (-d / sg).exp();
        for dist in [0.005, 0.03, 0.0606, 0.1, 0.3] {
            let n = 20_000;
            let dx = 2.0 * a / n as f64;
            let v = |x: f64| {
                let s0 = dist - (a - x);
                if s0 > 0.0 {
                    v1(s0) + (a - x)
                } else {
                    -x
                }
            };
            let integral: f64 = (0..n).map(|i| v(-a + (i as f64 + 0.5) * dx) * dx).sum();
            let f = (integral + sg * (v1(dist) + v(-a))) / (2.0 * (sg + a).powi(2));
            assert!((f - s.step_response(dist)).abs() < 1e-6, "{dist}");
        }
    }

    #[test]
    fn frequency_response_matches_the_reference_script() {
        // Script L, 300 N: |F/ε|/C_Fα and phase at path wavelengths 4, 2, 1, 0.5 m.
        let s = passenger_300n();
        let expect = [
            (4.0, 0.996, -7.2),
            (2.0, 0.985, -14.3),
            (1.0, 0.942, -28.1),
            (0.5, 0.805, -53.6),
        ];
        for (lambda, gain, phase) in expect {
            let f = s.frequency_response(TAU / lambda);
            assert!((f.norm() - gain).abs() < 1e-3, "{lambda}: {}", f.norm());
            assert!((f.arg().to_degrees() - phase).abs() < 0.1, "{lambda}");
        }
        assert!((s.frequency_response(0.0) - 1.0).norm() < 1e-12);
        let lag = first_order_lag(TAU / 0.5, s.first_order_relaxation_length());
        assert!((lag.arg().to_degrees() + 45.0).abs() < 0.1);
    }

    #[test]
    fn invalid_inputs_are_named() {
        let e = StretchedString::new(0.03, -1.0, 1.0).unwrap_err();
        assert!(e.to_string().contains("relaxation_length = -1"), "{e}");
        assert!(StretchedString::new(f64::NAN, 1.0, 1.0).is_err());
        assert!(passenger_300n().distance_to_fraction(1.0).is_none());
    }
}
