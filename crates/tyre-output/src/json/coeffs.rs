//! The JSON object of `tyre coeffs --json` (docs/cli-json.md).

use num_complex::Complex64;
use serde::Serialize;
use tyre::coefficient_report::{weakest_mode, CoefficientReport};
use tyre::{Coefficients, Tyre};

/// The JSON object of `tyre coeffs --json` (docs/cli-json.md).
#[derive(Serialize)]
pub struct CoeffsJson<'a> {
    tyre: &'a Tyre,
    reading: &'static str,
    coefficients_source: &'static str,
    coefficients: &'a Coefficients,
    dimensionless_coefficients: &'a Coefficients,
    derived: DerivedJson,
    stability: StabilityJson,
    warnings: &'a [String],
}

#[derive(Serialize)]
struct DerivedJson {
    tread_tension_n: f64,
    lateral_stiffness_n_per_m2: f64,
    circumferential_stiffness_n_per_m2: f64,
    radial_stiffness_n_per_m2: f64,
    relaxation_length_m: f64,
    gamma: f64,
    n_bar: f64,
    in_plane_roots: [ComplexJson; 4],
}

#[derive(Serialize)]
struct ComplexJson {
    re: f64,
    im: f64,
}

impl From<Complex64> for ComplexJson {
    fn from(z: Complex64) -> Self {
        // `+ 0.0` turns −0 (from negating a real root) into +0.
        Self {
            re: z.re + 0.0,
            im: z.im + 0.0,
        }
    }
}

#[derive(Serialize)]
struct StabilityJson {
    stable: bool,
    in_plane_min_n_m: f64,
    in_plane_min_mode: u32,
    lateral_min_n_m: f64,
    lateral_min_mode: u32,
    weakest_kind: &'static str,
    weakest_mode: u32,
}

/// The JSON object of `tyre coeffs --json` for `r`.
pub fn coeffs(r: &CoefficientReport) -> CoeffsJson<'_> {
    let d = &r.derived;
    let s = &d.stability;
    let weakest = weakest_mode(s);
    let overridden = r.tyre.coefficients_override().is_some();
    CoeffsJson {
        tyre: &r.tyre,
        reading: r.reading.name(),
        coefficients_source: if overridden {
            "override"
        } else {
            "closed_form"
        },
        coefficients: &r.coefficients,
        dimensionless_coefficients: &r.dimensionless,
        derived: DerivedJson {
            tread_tension_n: d.tread_tension,
            lateral_stiffness_n_per_m2: d.lateral_stiffness,
            circumferential_stiffness_n_per_m2: d.circumferential_stiffness,
            radial_stiffness_n_per_m2: d.radial_stiffness,
            relaxation_length_m: d.relaxation_length,
            gamma: d.gamma,
            n_bar: d.n_bar,
            in_plane_roots: d.in_plane_roots.map(ComplexJson::from),
        },
        stability: StabilityJson {
            stable: s.is_stable(),
            in_plane_min_n_m: s.in_plane_min,
            in_plane_min_mode: s.in_plane_min_mode,
            lateral_min_n_m: s.lateral_min,
            lateral_min_mode: s.lateral_min_mode,
            weakest_kind: weakest.kind,
            weakest_mode: weakest.mode,
        },
        warnings: &r.warnings,
    }
}
