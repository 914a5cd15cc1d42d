//! `tyre characteristics`: what a vehicle-dynamics engineer reads off the steady states,
//! against load (straight rolling, F1 = 0, forward, small slip angle).
//!
//! The validity column uses the warnings of the exact steady state at that load and
//! ε = [`VALIDITY_SLIP_ANGLE_DEG`] (derivation D3.15: the linear theory needs
//! `(n1 + n12) d2 / |n0| ≪ 1`, which limits it to small loads).

use std::io::Write;

use serde::Serialize;
use tyre::steady::{
    self, Characteristics, OperatingPoint, RollingTyre, SteadyError, SteadyMethod, ValidityWarning,
};
use tyre::{Reading, Tyre};

use crate::cli::CharacteristicsArgs;
use crate::output::{num, Table};
use crate::Failure;

/// Loads of the table when `--loads` is not given, N.
pub const DEFAULT_LOADS: [f64; 9] = [
    10.0, 30.0, 100.0, 200.0, 300.0, 500.0, 1000.0, 2000.0, 3000.0,
];

/// Slip angle of the steady state whose warnings decide the validity flag, deg.
pub const VALIDITY_SLIP_ANGLE_DEG: f64 = 1.0;

/// Significant digits in the table.
const SIG: usize = 5;

/// The characteristics at one load, with the validity warnings of the steady state there.
pub struct Row {
    /// The characteristics.
    pub characteristics: Characteristics,
    /// Warnings of the exact steady state at this load and ε = 1°.
    pub warnings: Vec<ValidityWarning>,
}

/// Characteristics and validity warnings at `load` (N).
pub fn row(rolling: &RollingTyre, load: f64) -> Result<Row, SteadyError> {
    let characteristics = steady::characteristics(rolling, load)?;
    let point = OperatingPoint::straight(load, VALIDITY_SLIP_ANGLE_DEG.to_radians());
    let warnings = steady::solve(rolling, &point, SteadyMethod::Exact)?.warnings;
    Ok(Row {
        characteristics,
        warnings,
    })
}

/// Runs `tyre characteristics`.
pub fn run(args: &CharacteristicsArgs) -> Result<(), Failure> {
    let tyre = super::load_tyre(&args.tyre)?;
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    let loads = args.loads.clone().unwrap_or_else(|| DEFAULT_LOADS.to_vec());
    if loads.is_empty() {
        return Err(Failure::Usage("--loads needs at least one load (N)".into()));
    }
    let rows = loads
        .iter()
        .map(|&p| row(&rolling, p))
        .collect::<Result<Vec<_>, _>>()?;
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer_pretty(&mut out, &json(&tyre, reading, &rows))?;
        writeln!(out)?;
    } else {
        out.write_all(format!("tyre: {}\n\n", tyre.name()).as_bytes())?;
        out.write_all(table(&rows, "Steady-rolling characteristics against load").as_bytes())?;
    }
    out.flush()?;
    Ok(())
}

/// The table of `rows`, under `heading`, with a legend and the validity warnings.
pub fn table(rows: &[Row], heading: &str) -> String {
    let mut t = Table::new(format!(
        "{heading} (straight rolling, F1 = 0, forward; derivative at ε = 0)"
    ));
    t.row([
        "P", "C_Fα", "C_Fα", "C_Mα", "trail", "σ_relax", "contact", "k_z", "r·d2", "linear",
    ]);
    t.row([
        "N", "N/rad", "N/deg", "N·m/rad", "mm", "mm", "mm", "N/mm", "mm", "validity",
    ]);
    for r in rows {
        let c = &r.characteristics;
        t.row([
            num(c.load, SIG),
            num(c.cornering_stiffness, SIG),
            num(c.cornering_stiffness.to_radians(), SIG),
            num(c.aligning_stiffness, SIG),
            num(c.pneumatic_trail * 1e3, SIG),
            num(c.relaxation_length * 1e3, SIG),
            num(c.contact_length * 1e3, SIG),
            num(c.vertical_stiffness * 1e-3, SIG),
            num(c.deflection * 1e3, SIG),
            if r.warnings.is_empty() {
                "ok".to_string()
            } else {
                format!("OUTSIDE ({})", r.warnings.len())
            },
        ]);
    }
    let mut out = t.render();
    out.push_str(
        "  C_Fα = ∂F2/∂ε, C_Mα = −∂M3/∂ε (aligning > 0), trail = C_Mα/C_Fα, σ_relax = relaxation length,\n  contact = r(α2 − α1), k_z = ∂P/∂(r·d2) vertical stiffness, r·d2 = deflection.\n",
    );
    let outside: Vec<_> = rows.iter().filter(|r| !r.warnings.is_empty()).collect();
    if !outside.is_empty() {
        out.push_str(&format!(
            "WARNING: {} of {} loads are outside the linear theory's validity (warnings of the exact state at ε = {VALIDITY_SLIP_ANGLE_DEG}°):\n",
            outside.len(),
            rows.len()
        ));
        let mut explained: Vec<(f64, &ValidityWarning)> = Vec::new();
        for r in outside {
            let short: Vec<_> = r
                .warnings
                .iter()
                .map(super::steady::warning_short)
                .collect();
            out.push_str(&format!(
                "  ! P = {} N: {}\n",
                num(r.characteristics.load, SIG),
                short.join("; ")
            ));
            for w in &r.warnings {
                if !explained.iter().any(|(_, e)| e.quantity == w.quantity) {
                    explained.push((r.characteristics.load, w));
                }
            }
        }
        for (load, w) in explained {
            out.push_str(&format!(
                "  {}: first flagged at P = {} N: {}\n",
                w.quantity,
                num(load, SIG),
                w.message
            ));
        }
    }
    out
}

/// The section the main job prints after the coefficients: the characteristics at
/// [`super::coeffs::DEFAULT_LOAD`], or why they are not available.
pub fn default_load_section(tyre: &Tyre, reading: Reading) -> String {
    let load = super::coeffs::DEFAULT_LOAD;
    let heading = format!(
        "Steady-rolling characteristics at the default load P = {} N",
        num(load, SIG)
    );
    let rolling = RollingTyre::new(tyre, reading);
    match row(&rolling, load) {
        Ok(r) => {
            let mut s = table(std::slice::from_ref(&r), &heading);
            s.push_str("  The linear theory's validity for this tyre is limited to small loads (docs/derivation-steady.md\n  D3.15). Other loads: `tyre characteristics [--loads P1,P2,...]`.\n");
            s
        }
        Err(e) => format!("{heading}\n  not available: {e}\n"),
    }
}

// ---------------------------------------------------------------------------------------------
// JSON

#[derive(Serialize)]
struct RowJson<'a> {
    load_n: f64,
    cornering_stiffness_n_per_rad: f64,
    cornering_stiffness_n_per_deg: f64,
    aligning_stiffness_n_m_per_rad: f64,
    pneumatic_trail_m: f64,
    relaxation_length_m: f64,
    contact_length_m: f64,
    vertical_stiffness_n_per_m: f64,
    deflection_m: f64,
    within_validity: bool,
    warnings: &'a [ValidityWarning],
}

#[derive(Serialize)]
struct Json<'a> {
    tyre: &'a str,
    reading: &'static str,
    validity_slip_angle_deg: f64,
    rows: Vec<RowJson<'a>>,
}

fn json<'a>(tyre: &'a Tyre, reading: Reading, rows: &'a [Row]) -> Json<'a> {
    Json {
        tyre: tyre.name(),
        reading: reading.name(),
        validity_slip_angle_deg: VALIDITY_SLIP_ANGLE_DEG,
        rows: rows
            .iter()
            .map(|r| {
                let c = &r.characteristics;
                RowJson {
                    load_n: c.load,
                    cornering_stiffness_n_per_rad: c.cornering_stiffness,
                    cornering_stiffness_n_per_deg: c.cornering_stiffness.to_radians(),
                    aligning_stiffness_n_m_per_rad: c.aligning_stiffness,
                    pneumatic_trail_m: c.pneumatic_trail,
                    relaxation_length_m: c.relaxation_length,
                    contact_length_m: c.contact_length,
                    vertical_stiffness_n_per_m: c.vertical_stiffness,
                    deflection_m: c.deflection,
                    within_validity: r.warnings.is_empty(),
                    warnings: &r.warnings,
                }
            })
            .collect(),
    }
}
