//! The potential-energy coefficients `n0, n1, n2, n3, n12` of (1.13) and what follows from them.
//!
//! The pressure `p` does work `p ΔV` on the enclosed volume, so the potential of the sidewall is
//! `Π_p = −p ΔV`. Expanded to second order in the tread fields (D1.7, D1.8),
//!
//! `−p ΔV = ∫₀^{2π} [n0 u + ½ n1 u² + ½ n2 v² + ½ n3 w² + n12 u' v] dφ`,
//!
//! whose variation is (1.13). With `u, v, w` dimensionless and φ in radians every `n_k` is in
//! N·m, and `n_k / (p b³)` depends only on `ψ0` and `a/b` (D1.10).

use std::num::NonZeroUsize;

use crate::geometry::TorusGeometry;
use crate::sidewall::{HalfFibreFunction, Reading, Sidewall};
use crate::trig_poly::TrigPoly;

/// How the ψ-integrals of D1.8 are evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Exact antiderivatives of the elementary functions (closed form in ψ0, a/b).
    ClosedForm,
    /// Gauss–Legendre quadrature with the given number of nodes on each half-fibre.
    Quadrature(NonZeroUsize),
}

/// The coefficients of (1.13), N·m each (energy per radian of φ for unit dimensionless
/// displacement).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coefficients {
    /// `n0`, N·m: first-order coefficient of `u`; `n0 < 0`, the tread is in tension `−n0/r`.
    pub n0: f64,
    /// `n1`, N·m: coefficient of `u²/2`.
    pub n1: f64,
    /// `n2`, N·m: coefficient of `v²/2`.
    pub n2: f64,
    /// `n3`, N·m: coefficient of `w²/2` (lateral foundation).
    pub n3: f64,
    /// `n12`, N·m: coefficient of the coupling `u' v`.
    pub n12: f64,
}

impl Coefficients {
    /// The coefficients as `[n0, n1, n2, n3, n12]`.
    pub fn to_array(&self) -> [f64; 5] {
        [self.n0, self.n1, self.n2, self.n3, self.n12]
    }

    /// Whether all five are finite.
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|x| x.is_finite())
    }

    /// Multiplies every coefficient by `factor`.
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            n0: self.n0 * factor,
            n1: self.n1 * factor,
            n2: self.n2 * factor,
            n3: self.n3 * factor,
            n12: self.n12 * factor,
        }
    }
}

/// Computes `n0, n1, n2, n3, n12` of (1.13) for a geometry and gauge pressure `pressure` (Pa).
///
/// Implements D1.8: with `k = a/b`, `f, g` of (1.9) (times r/b) and `A11, A33, A22` of the
/// normal correction (1.12) in the given reading,
///
/// * `n0  =  2 p b³ ∫₀^ψ0 f'(k + cos ψ) dψ`
/// * `n1  = −4 p b³ ∫₀^ψ0 [A11 (k + cos ψ) + ½(f'² cos ψ + f f' sin ψ + (k + cos ψ) f (f + f''))] dψ`
/// * `n3  =` the same with `g, A33`
/// * `n2  = −4 p b³ ∫₀^ψ0 [A22 (k + cos ψ) + ½ (r/b)² (1 − ψ/ψ0)² cos ψ] dψ`
/// * `n12 = −2 p b³ (r/b) ∫₀^ψ0 (1 − ψ/ψ0) f' dψ`
pub fn coefficients(
    geometry: &TorusGeometry,
    pressure: f64,
    reading: Reading,
    method: Method,
) -> Coefficients {
    let sidewall = Sidewall::new(geometry, reading);
    let scale = pressure * geometry.tube_radius().powi(3);
    let k = geometry.aspect_ratio();
    let dimensionless = match method {
        Method::ClosedForm => closed_form(&sidewall, k),
        Method::Quadrature(nodes) => quadrature(&sidewall, k, nodes),
    };
    dimensionless.scaled(scale)
}

/// Why [`checked_coefficients`] failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CoefficientsError {
    /// The pressure is not a finite positive number.
    #[error("pressure p = {pressure:e} Pa is not valid: it must be finite and > 0 Pa")]
    InvalidPressure {
        /// Value given, Pa.
        pressure: f64,
    },
    /// The coefficients' scale `p b³` (N·m) overflows or underflows, so the coefficients would be
    /// infinite, or zero and their ratios NaN.
    #[error(
        "the coefficients' scale p b³ = {scale:e} N·m (p = {pressure:e} Pa, b = {tube_radius:e} m) \
         is not valid: it must lie in [{min:e}, {max:e}] N·m for the coefficients and their ratios to be finite",
        min = MIN_SCALE,
        max = MAX_SCALE
    )]
    ScaleOutOfRange {
        /// `p b³`, N·m.
        scale: f64,
        /// Pressure, Pa.
        pressure: f64,
        /// Tube radius `b`, m.
        tube_radius: f64,
    },
    /// A coefficient came out non-finite (not reached for geometries that
    /// [`TorusGeometry::new`] accepts and a scale in range; kept so no caller sees one).
    #[error("coefficient {name} = {value} N·m is not finite (a = {a:e} m, b = {b:e} m, ψ0 = {psi0:e} rad, p = {pressure:e} Pa)")]
    NotFinite {
        /// `n0`, `n1`, `n2`, `n3` or `n12`.
        name: &'static str,
        /// Its value, N·m.
        value: f64,
        /// Torus centre-circle radius, m.
        a: f64,
        /// Tube radius, m.
        b: f64,
        /// Bead half-angle, rad.
        psi0: f64,
        /// Pressure, Pa.
        pressure: f64,
    },
}

/// Range of `p b³` (N·m) accepted by [`checked_coefficients`]: the dimensionless coefficients
/// reach about 1e11 in magnitude (ψ0 near the bound, large a/b) and the derived quantities take
/// ratios and products of two of them, so the scale stays well inside the f64 range.
const MIN_SCALE: f64 = 1e-100;
const MAX_SCALE: f64 = 1e100;

/// [`coefficients`], but failing instead of returning non-finite values: the pressure must be
/// finite and positive and the scale `p b³` (N·m) must lie in [1e-100, 1e100]. Within that
/// range every valid [`TorusGeometry`] gives finite coefficients (`tests/hostile_inputs.rs`).
pub fn checked_coefficients(
    geometry: &TorusGeometry,
    pressure: f64,
    reading: Reading,
    method: Method,
) -> Result<Coefficients, CoefficientsError> {
    if !(pressure.is_finite() && pressure > 0.0) {
        return Err(CoefficientsError::InvalidPressure { pressure });
    }
    let tube_radius = geometry.tube_radius();
    let scale = pressure * tube_radius.powi(3);
    if !(MIN_SCALE..=MAX_SCALE).contains(&scale) {
        return Err(CoefficientsError::ScaleOutOfRange {
            scale,
            pressure,
            tube_radius,
        });
    }
    let n = coefficients(geometry, pressure, reading, method);
    let names = ["n0", "n1", "n2", "n3", "n12"];
    if let Some((name, value)) = names
        .into_iter()
        .zip(n.to_array())
        .find(|(_, v)| !v.is_finite())
    {
        return Err(CoefficientsError::NotFinite {
            name,
            value,
            a: geometry.torus_radius(),
            b: tube_radius,
            psi0: geometry.bead_half_angle(),
            pressure,
        });
    }
    Ok(n)
}

/// The dimensionless coefficients `n_k / (p b³)`, which depend on `ψ0` (rad) and `a/b` only
/// (D1.10). Fails where [`TorusGeometry::new`] does (beads across the axle, ψ0 outside
/// [[`crate::geometry::MIN_BEAD_HALF_ANGLE_DEG`], 180°)).
pub fn dimensionless_coefficients(
    bead_half_angle: f64,
    aspect_ratio: f64,
    reading: Reading,
    method: Method,
) -> Result<Coefficients, crate::geometry::GeometryError> {
    let geometry = TorusGeometry::new(aspect_ratio, 1.0, bead_half_angle)?;
    Ok(coefficients(&geometry, 1.0, reading, method))
}

/// The integrands of D1.8 as [`TrigPoly`]s, integrated exactly.
fn closed_form(s: &Sidewall, k: f64) -> Coefficients {
    let psi0 = s.bead_half_angle();
    let rb = s.tread_to_tube_ratio();
    let weight = TrigPoly::constant(k).add(&TrigPoly::cos(1.0));
    let cos = TrigPoly::cos(1.0);
    let sin = TrigPoly::sin(1.0);
    let half = TrigPoly::constant(0.5);
    let energy = |shape: &HalfFibreFunction, z: &HalfFibreFunction| {
        let f = TrigPoly::from(shape);
        let d1 = TrigPoly::from(&shape.derivative());
        let d2 = TrigPoly::from(&shape.derivative().derivative());
        let quad = d1
            .mul(&d1)
            .mul(&cos)
            .add(&f.mul(&d1).mul(&sin))
            .add(&weight.mul(&f).mul(&f.add(&d2)));
        let integrand = TrigPoly::from(z).mul(&weight).add(&half.mul(&quad));
        -4.0 * integrand.integral(psi0)
    };
    let f_prime = TrigPoly::from(&s.f.derivative());
    let taper = TrigPoly::poly(&[1.0, -1.0 / psi0]);
    let n0 = 2.0 * f_prime.mul(&weight).integral(psi0);
    let n1 = energy(&s.f, &s.z_uu);
    let n3 = energy(&s.g, &s.z_ww);
    let n2 = -4.0
        * TrigPoly::from(&s.z_vv)
            .mul(&weight)
            .add(
                &TrigPoly::constant(0.5 * rb * rb)
                    .mul(&taper)
                    .mul(&taper)
                    .mul(&cos),
            )
            .integral(psi0);
    let n12 = -2.0 * rb * taper.mul(&f_prime).integral(psi0);
    Coefficients {
        n0,
        n1,
        n2,
        n3,
        n12,
    }
}

/// The same integrals of D1.8 by Gauss–Legendre quadrature of the pointwise shape functions.
fn quadrature(s: &Sidewall, k: f64, nodes: NonZeroUsize) -> Coefficients {
    let psi0 = s.bead_half_angle();
    let rb = s.tread_to_tube_ratio();
    let rule = gauss_quad::GaussLegendre::new(nodes);
    let integrate = |f: &dyn Fn(f64) -> f64| rule.integrate(0.0, psi0, f);
    let energy = |shape: &HalfFibreFunction, z: &HalfFibreFunction| {
        let d1 = shape.derivative();
        let d2 = d1.derivative();
        -4.0 * integrate(&|psi| {
            let (sp, cp) = psi.sin_cos();
            let (v, v1, v2) = (shape.value(psi), d1.value(psi), d2.value(psi));
            z.value(psi) * (k + cp) + 0.5 * (v1 * v1 * cp + v * v1 * sp + (k + cp) * v * (v + v2))
        })
    };
    let f1 = s.f.derivative();
    Coefficients {
        n0: 2.0 * integrate(&|psi| f1.value(psi) * (k + psi.cos())),
        n1: energy(&s.f, &s.z_uu),
        n3: energy(&s.g, &s.z_ww),
        n2: -4.0
            * integrate(&|psi| {
                let taper = 1.0 - psi / psi0;
                s.z_vv.value(psi) * (k + psi.cos()) + 0.5 * rb * rb * taper * taper * psi.cos()
            }),
        n12: -2.0 * rb * integrate(&|psi| (1.0 - psi / psi0) * f1.value(psi)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The explicit formulas D1.9a, D1.9b for n0 and n12, written out by hand from (1.9).
    #[test]
    fn explicit_n0_and_n12_match_the_trig_poly_integration() {
        for (a, b, deg) in [(0.2285, 0.085, 116.6), (0.5, 0.1, 40.0), (0.3, 0.2, 170.0)] {
            let g = TorusGeometry::new(a, b, f64::to_radians(deg)).unwrap();
            let p = 3.0e5;
            let n = coefficients(&g, p, Reading::Consistent, Method::ClosedForm);
            let psi0: f64 = g.bead_half_angle();
            let (s0, c0) = psi0.sin_cos();
            let delta = psi0 * s0 - 2.0 + 2.0 * c0;
            let delta1 = psi0 * c0 - s0;
            let delta2 = 1.0 - c0 - psi0 * s0;
            let rb = g.tread_to_tube_ratio();
            let pb3 = p * b.powi(3);
            let n0 = 2.0 * pb3 * rb / delta
                * ((1.0 - c0) * (s0 - psi0 * c0) + delta1 * (1.0 - c0) - 0.5 * delta1 * s0 * s0
                    + 0.5 * delta2 * (psi0 - s0 * c0));
            let n12 = -2.0 * pb3 * rb * rb / (psi0 * delta)
                * (0.5 * (1.0 - c0) * psi0 * psi0 + delta1 * psi0 - delta1 * s0
                    + delta2 * (1.0 - c0));
            // Δ ≈ −ψ0⁴/12 cancels about log10(12/ψ0⁴) digits, differently in the two routes.
            assert!((n.n0 - n0).abs() < 1e-10 * n0.abs(), "{} vs {n0}", n.n0);
            assert!(
                (n.n12 - n12).abs() < 1e-10 * n12.abs(),
                "{} vs {n12}",
                n.n12
            );
        }
    }

    /// Regression (issue 15): a = 1e200, b = 1e199 gave p b³ = ∞ and infinite coefficients
    /// without an error; b = 1e-300 gave zero coefficients and NaN ratios.
    #[test]
    fn checked_coefficients_reject_an_overflowing_scale() {
        let method = Method::ClosedForm;
        for (a, b, p) in [
            (1e6, 1e5, 1e300),
            (1e-6, 1e-6, 1e-100),
            (0.2285, 0.085, 1e300),
        ] {
            let g = TorusGeometry::new(a, b, 116.6_f64.to_radians()).unwrap();
            let e = checked_coefficients(&g, p, Reading::Consistent, method).unwrap_err();
            assert!(
                matches!(e, CoefficientsError::ScaleOutOfRange { .. }),
                "{e}"
            );
            assert!(e.to_string().contains("p b³"), "{e}");
        }
        let g = TorusGeometry::new(0.2285, 0.085, 116.6_f64.to_radians()).unwrap();
        for p in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = checked_coefficients(&g, p, Reading::Consistent, method).unwrap_err();
            assert!(
                matches!(e, CoefficientsError::InvalidPressure { .. }),
                "{e}"
            );
        }
        let huge = TorusGeometry::new(1e6, 1e6, 116.6_f64.to_radians()).unwrap();
        assert!(!coefficients(&huge, f64::MAX, Reading::Consistent, method).is_finite());
        let n = checked_coefficients(&g, 2.2e5, Reading::Consistent, method).unwrap();
        assert_eq!(n, coefficients(&g, 2.2e5, Reading::Consistent, method));
    }

    #[test]
    fn closed_form_matches_quadrature_for_the_default_tyre() {
        let g = TorusGeometry::new(0.2285, 0.085, 116.6_f64.to_radians()).unwrap();
        for reading in [Reading::Consistent, Reading::Printed] {
            let exact = coefficients(&g, 2.2e5, reading, Method::ClosedForm);
            let numeric = coefficients(
                &g,
                2.2e5,
                reading,
                Method::Quadrature(NonZeroUsize::new(40).unwrap()),
            );
            for (e, n) in exact.to_array().iter().zip(numeric.to_array()) {
                assert!((e - n).abs() <= 1e-12 * e.abs(), "{reading:?}: {e} vs {n}");
            }
            eprintln!("{reading:?}: {exact:?}");
        }
    }
}
