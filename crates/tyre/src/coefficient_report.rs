//! The coefficient report of one tyre: the coefficients of (1.13), their dimensionless form,
//! the derived quantities and the warnings a reader must see next to them (an override in the
//! tyre file, the printed reading of (1.12), an unstable potential (D1.11a), an undefined
//! relaxation length). Shared by every front end (`tyre coeffs`, the report page, the Python
//! bindings).

use serde::Serialize;

use crate::derived::{Derived, Stability};
use crate::params::Tyre;
use crate::sidewall::Reading;
use crate::stiffness::Coefficients;
use crate::text::significant;

/// Significant digits of the numbers inside the warning texts.
const WARNING_DIGITS: usize = 6;

/// Warning for [`Reading::Printed`]: what the printed (1.12) does (erratum E1.3, D1.5).
pub const PRINTED_NOTICE: &str = "--reading printed is NOT the default: it takes (1.12) exactly as printed in the paper, which lacks the fibre-curvature constant and the fibre-length condition, so the half-fibres stretch at second order and n1, n2, n3 come out negative (an unstable potential). For comparison only; the default is --reading consistent (derivation D1.5, erratum E1.3).";

/// Everything known about one tyre's coefficients under one reading of (1.12).
#[derive(Debug, Clone)]
pub struct CoefficientReport {
    /// The tyre.
    pub tyre: Tyre,
    /// The reading of (1.12).
    pub reading: Reading,
    /// `n0..n12` of (1.13), N·m.
    pub coefficients: Coefficients,
    /// `n_k / (p b³)`, 1.
    pub dimensionless: Coefficients,
    /// Derived quantities (tension, foundation stiffnesses, roots, stability).
    pub derived: Derived,
    /// Warnings: override, printed reading, instability, undefined relaxation length.
    pub warnings: Vec<String>,
}

impl CoefficientReport {
    /// The coefficients, derived quantities and warnings of `tyre` under `reading`.
    pub fn new(tyre: Tyre, reading: Reading) -> Self {
        let coefficients = tyre.coefficients(reading);
        let g = tyre.geometry();
        let dimensionless = coefficients.scaled(1.0 / (tyre.pressure() * g.tube_radius().powi(3)));
        let derived = tyre.derived(reading);
        let mut warnings = Vec::new();
        if tyre.coefficients_override().is_some() {
            warnings.push(format!(
                "the coefficients come from the [coefficients] override of tyre `{}`, not from the closed form; --reading has no effect",
                tyre.name()
            ));
        } else if reading == Reading::Printed {
            warnings.push(PRINTED_NOTICE.to_string());
        }
        let s = &derived.stability;
        if s.in_plane_min <= 0.0 {
            warnings.push(format!(
                "the complete second-order potential is not positive definite: in-plane mode m = {} has energy κ_v = {} N·m ≤ 0",
                s.in_plane_min_mode,
                significant(s.in_plane_min, WARNING_DIGITS)
            ));
        }
        if s.lateral_min <= 0.0 {
            warnings.push(format!(
                "the complete second-order potential is not positive definite: lateral mode m = {} has energy κ_w = {} N·m ≤ 0",
                s.lateral_min_mode,
                significant(s.lateral_min, WARNING_DIGITS)
            ));
        }
        if !(derived.relaxation_length.is_finite() && derived.gamma.is_finite()) {
            warnings.push(
                "relaxation length σ = r √(−n0/n3) and γ = √(−n3/n0) are undefined (need n0 < 0 < n3); shown as `undefined` (JSON null)"
                    .to_string(),
            );
        }
        Self {
            tyre,
            reading,
            coefficients,
            dimensionless,
            derived,
            warnings,
        }
    }
}

/// The weakest mode of the complete second-order potential (D1.11a).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WeakestMode {
    /// `in-plane` (κ_v) or `lateral` (κ_w).
    pub kind: &'static str,
    /// Mode number m.
    pub mode: u32,
    /// Its energy κ, N·m.
    pub energy: f64,
}

/// The weakest mode of `s`: the in-plane one when `min κ_v ≤ min κ_w`, else the lateral one.
pub fn weakest_mode(s: &Stability) -> WeakestMode {
    if s.in_plane_min <= s.lateral_min {
        WeakestMode {
            kind: "in-plane",
            mode: s.in_plane_min_mode,
            energy: s.in_plane_min,
        }
    } else {
        WeakestMode {
            kind: "lateral",
            mode: s.lateral_min_mode,
            energy: s.lateral_min,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_printed_reading_is_flagged_and_unstable() {
        let tyre = Tyre::preset("passenger").unwrap();
        let consistent = CoefficientReport::new(tyre.clone(), Reading::Consistent);
        assert!(consistent.warnings.is_empty(), "{:?}", consistent.warnings);
        assert!(consistent.derived.stability.is_stable());
        let printed = CoefficientReport::new(tyre, Reading::Printed);
        assert_eq!(printed.warnings[0], PRINTED_NOTICE);
        assert!(printed
            .warnings
            .iter()
            .any(|w| w.contains("not positive definite")));
    }

    #[test]
    fn dimensionless_coefficients_divide_by_p_b3() {
        let tyre = Tyre::preset("passenger").unwrap();
        let r = CoefficientReport::new(tyre.clone(), Reading::Consistent);
        let scale = tyre.pressure() * tyre.geometry().tube_radius().powi(3);
        for (n, d) in r
            .coefficients
            .to_array()
            .iter()
            .zip(r.dimensionless.to_array())
        {
            assert!((n / scale - d).abs() <= 1e-12 * d.abs());
        }
    }

    #[test]
    fn the_weakest_mode_is_the_smaller_energy() {
        let s = Tyre::preset("passenger")
            .unwrap()
            .derived(Reading::Consistent)
            .stability;
        let w = weakest_mode(&s);
        assert_eq!(w.energy, s.in_plane_min.min(s.lateral_min));
    }
}
