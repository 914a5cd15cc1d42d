//! `tyre coeffs` (also the default command): coefficients and derived quantities of one tyre.

use std::io::Write;

use num_complex::Complex64;
use serde::Serialize;
use tyre::{Coefficients, Derived, Reading, Tyre};

use crate::cli::CoeffsArgs;
use crate::output::{complex, num, Table};
use crate::Failure;

/// The load at which the main job prints the steady-rolling characteristics, N. The linear
/// theory's validity for the passenger tyre is limited to small loads (derivation D3.15): at
/// 300 N the indicator `(n1 + n12) d2 / |n0|` is already about 1, and the table says so.
pub const DEFAULT_LOAD: f64 = 300.0;

/// Significant digits in the table.
const SIG: usize = 6;

/// Notice printed (and put into `warnings`) for `--reading printed`.
pub const PRINTED_NOTICE: &str = "--reading printed is NOT the default: it takes (1.12) exactly as printed in the paper, which lacks the fibre-curvature constant and the fibre-length condition, so the half-fibres stretch at second order and n1, n2, n3 come out negative (an unstable potential). For comparison only; the default is --reading consistent (derivation D1.5, erratum E1.3).";

/// Everything the command reports about one tyre (also the coefficient section of
/// `tyre report`).
pub struct Report {
    /// The tyre.
    pub tyre: Tyre,
    /// The reading of (1.12).
    pub reading: Reading,
    /// n0..n12, N·m.
    pub coefficients: Coefficients,
    /// n_k / (p b³).
    pub dimensionless: Coefficients,
    /// Derived quantities.
    pub derived: Derived,
    /// Warnings (override, printed reading, instability, undefined relaxation length).
    pub warnings: Vec<String>,
}

fn report(args: &CoeffsArgs) -> Result<Report, Failure> {
    let tyre = super::load_tyre(&args.tyre)?;
    Ok(compute(tyre, Reading::from(args.tyre.reading)))
}

/// The coefficients, derived quantities and warnings of `tyre` under `reading`.
pub fn compute(tyre: Tyre, reading: Reading) -> Report {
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
            num(s.in_plane_min, SIG)
        ));
    }
    if s.lateral_min <= 0.0 {
        warnings.push(format!(
            "the complete second-order potential is not positive definite: lateral mode m = {} has energy κ_w = {} N·m ≤ 0",
            s.lateral_min_mode,
            num(s.lateral_min, SIG)
        ));
    }
    if !(derived.relaxation_length.is_finite() && derived.gamma.is_finite()) {
        warnings.push(
            "relaxation length σ = r √(−n0/n3) and γ = √(−n3/n0) are undefined (need n0 < 0 < n3); shown as `undefined` (JSON null)"
                .to_string(),
        );
    }
    Report {
        tyre,
        reading,
        coefficients,
        dimensionless,
        derived,
        warnings,
    }
}

/// Runs `tyre coeffs` (and the default command). The table ends with the steady-rolling
/// characteristics of the tyre at [`DEFAULT_LOAD`]; the JSON output has the coefficients only.
pub fn run(args: &CoeffsArgs) -> Result<(), Failure> {
    let report = report(args)?;
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer_pretty(&mut out, &json(&report))?;
        writeln!(out)?;
    } else {
        out.write_all(table(&report).as_bytes())?;
        out.write_all(b"\n")?;
        out.write_all(
            super::characteristics::default_load_section(&report.tyre, report.reading).as_bytes(),
        )?;
    }
    out.flush()?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Table

fn table(r: &Report) -> String {
    let t = &r.tyre;
    let g = t.geometry();
    let m = t.mass();
    let mut out = String::new();
    if r.reading == Reading::Printed && t.coefficients_override().is_none() {
        out.push_str(&format!("NOTICE: {PRINTED_NOTICE}\n\n"));
    }
    out.push_str(&format!("tyre: {}", t.name()));
    if !t.description().is_empty() {
        out.push_str(&format!(" — {}", t.description()));
    }
    out.push('\n');
    if !t.source().is_empty() {
        out.push_str(&format!("source: {}\n", t.source()));
    }
    let origin = if t.coefficients_override().is_some() {
        "[coefficients] override from the tyre file (--reading has no effect)".to_string()
    } else {
        let default = if r.reading == Reading::Consistent {
            " (default)"
        } else {
            " (NOT the default; for comparison only)"
        };
        format!(
            "closed form (1.13), reading of (1.12): {}{default}",
            r.reading.name()
        )
    };
    out.push_str(&format!("coefficients: {origin}\n\n"));

    let mut geo = Table::new("Tyre");
    geo.row(["torus radius", "a", &num(g.torus_radius(), SIG), "m"])
        .row(["tube radius", "b", &num(g.tube_radius(), SIG), "m"])
        .row([
            "tread radius",
            "r = a + b",
            &num(g.tread_radius(), SIG),
            "m",
        ])
        .row([
            "bead half-angle",
            "ψ0",
            &num(g.bead_half_angle().to_degrees(), SIG),
            "deg",
        ])
        .row(["aspect ratio", "a/b", &num(g.aspect_ratio(), SIG), "1"])
        .row([
            "inflation pressure",
            "p",
            &num(t.pressure(), SIG),
            "Pa (gauge)",
        ])
        .row([
            "section height",
            "r − (a + b cos ψ0)",
            &num(g.section_height(), SIG),
            "m",
        ])
        .row(["section width", "", &num(g.section_width(), SIG), "m"])
        .row([
            "bead radius",
            "a + b cos ψ0",
            &num(g.bead_radius(), SIG),
            "m",
        ])
        .row([
            "rim width",
            "2 b sin ψ0",
            &num(2.0 * g.bead_half_width(), SIG),
            "m",
        ])
        .row([
            "enclosed volume",
            "V0",
            &num(g.enclosed_volume(), SIG),
            "m³",
        ])
        .row(["tread density", "ρ", &num(m.tread_density, SIG), "kg/m"])
        .row(["wheel mass", "m", &num(m.wheel_mass, SIG), "kg"])
        .row([
            "inertia about the axle",
            "J2",
            &num(m.inertia_axle, SIG),
            "kg·m²",
        ])
        .row([
            "inertia about the vertical",
            "J1",
            &num(m.inertia_vertical, SIG),
            "kg·m²",
        ]);
    out.push_str(&geo.render());
    out.push('\n');

    let mut co = Table::new("Coefficients of (1.13)");
    co.row(["", "N·m", "n_k/(p b³)"]);
    let c = r.coefficients.to_array();
    let d = r.dimensionless.to_array();
    for (i, name) in ["n0", "n1", "n2", "n3", "n12"].into_iter().enumerate() {
        co.row([name.to_string(), num(c[i], SIG), num(d[i], SIG)]);
    }
    out.push_str(&co.render());
    out.push('\n');

    let dv = &r.derived;
    let mut de = Table::new("Derived quantities");
    de.row([
        "tread tension",
        "T0 = −n0/r",
        &num(dv.tread_tension, SIG),
        "N",
        "",
    ]);
    for (label, sym, value) in [
        (
            "lateral foundation stiffness",
            "c_y = n3/r³",
            dv.lateral_stiffness,
        ),
        (
            "circumferential foundation stiffness",
            "c_x = n2/r³",
            dv.circumferential_stiffness,
        ),
        (
            "radial foundation stiffness",
            "c_r = n1/r³",
            dv.radial_stiffness,
        ),
    ] {
        de.row([
            label.to_string(),
            sym.to_string(),
            num(value, SIG),
            "N/m²".to_string(),
            format!("= {} N/mm²", num(value * 1e-6, SIG)),
        ]);
    }
    de.row([
        "relaxation length",
        "σ = r √(−n0/n3)",
        &num(dv.relaxation_length, SIG),
        "m",
        "",
    ])
    .row([
        "lateral free-arc root",
        "γ = √(−n3/n0)",
        &num(dv.gamma, SIG),
        "1",
        "",
    ])
    .row([
        "in-plane free-arc parameter",
        "n̄ = 1 + (n1/2 + n12)/n0",
        &num(dv.n_bar, SIG),
        "1",
        "",
    ]);
    for (k, z) in dv.in_plane_roots.iter().enumerate() {
        de.row([
            if k == 0 {
                "in-plane free-arc roots"
            } else {
                ""
            }
            .to_string(),
            format!("D{}", k + 1),
            complex(*z, SIG),
            "1".to_string(),
            String::new(),
        ]);
    }
    out.push_str(&de.render());
    out.push('\n');

    let s = &dv.stability;
    let mut st = Table::new("Stability of the complete second-order potential (per mode m)");
    st.row([
        "in-plane".to_string(),
        "min κ_v(m)".to_string(),
        num(s.in_plane_min, SIG),
        "N·m".to_string(),
        format!("at m = {}", s.in_plane_min_mode),
    ])
    .row([
        "lateral".to_string(),
        "min κ_w(m)".to_string(),
        num(s.lateral_min, SIG),
        "N·m".to_string(),
        format!("at m = {}", s.lateral_min_mode),
    ]);
    out.push_str(&st.render());
    let (kind, mode, energy) = weakest(s);
    out.push_str(&format!(
        "  => {} (weakest mode: {kind} m = {mode}, {} N·m)\n",
        if s.is_stable() { "stable" } else { "UNSTABLE" },
        num(energy, SIG)
    ));
    // The printed-reading notice is already at the top.
    let warnings: Vec<_> = r
        .warnings
        .iter()
        .filter(|w| w.as_str() != PRINTED_NOTICE)
        .collect();
    if !warnings.is_empty() {
        out.push('\n');
    }
    for w in warnings {
        out.push_str(&format!("warning: {w}\n"));
    }
    out
}

/// The weakest mode: kind (`in-plane` or `lateral`), m, and its energy, N·m.
pub fn weakest(s: &tyre::Stability) -> (&'static str, u32, f64) {
    if s.in_plane_min <= s.lateral_min {
        ("in-plane", s.in_plane_min_mode, s.in_plane_min)
    } else {
        ("lateral", s.lateral_min_mode, s.lateral_min)
    }
}

// ---------------------------------------------------------------------------------------------
// JSON (docs/cli-json.md)

/// The JSON object of `tyre coeffs --json` (docs/cli-json.md).
#[derive(Serialize)]
pub struct Json<'a> {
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
pub fn json(r: &Report) -> Json<'_> {
    let d = &r.derived;
    let s = &d.stability;
    let (weakest_kind, weakest_mode, _) = weakest(s);
    let overridden = r.tyre.coefficients_override().is_some();
    Json {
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
            weakest_kind,
            weakest_mode,
        },
        warnings: &r.warnings,
    }
}
