//! The table of `tyre characteristics` (also the last section of `tyre coeffs`): the
//! characteristics against load with a legend and the validity warnings (D3.15).

use tyre::steady::{CharacteristicsRow, SteadyError, ValidityWarning, VALIDITY_SLIP_ANGLE_DEG};

use crate::text::{num, warning_short, Table, SIG_COLUMNS};

/// The table of `rows`, under `heading`, with a legend and the validity warnings.
pub fn characteristics(rows: &[CharacteristicsRow], heading: &str) -> String {
    let rows: Vec<LoadResult> = rows.iter().map(Ok).collect();
    characteristics_with_failures(&rows, heading)
}

/// The characteristics at one load, or why there are none.
pub type LoadResult<'a> = Result<&'a CharacteristicsRow, LoadFailure>;

/// A load without characteristics.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadFailure {
    /// `P`, N.
    pub load: f64,
    /// Why, in the library's words.
    pub reason: String,
    /// Whether the load lies beyond the hypotheses of the theory (a state the theory does not
    /// describe, such as a tread that has lost its tension), rather than a failed solve.
    pub beyond_theory: bool,
}

impl LoadFailure {
    /// The failure of the steady state at `load` (N) with `error`.
    pub fn new(load: f64, error: &SteadyError) -> Self {
        Self {
            load,
            reason: error.to_string(),
            beyond_theory: matches!(error, SteadyError::BeyondHypotheses { .. }),
        }
    }
}

/// The table of `results` in their order, under `heading`: as [`characteristics`], a load
/// without characteristics keeping its row (`BEYOND` in the validity column when it lies beyond
/// the theory's hypotheses, `FAILED` when the solve failed) with the reason listed below.
pub fn characteristics_with_failures(results: &[LoadResult], heading: &str) -> String {
    let rows: Vec<&CharacteristicsRow> = results
        .iter()
        .filter_map(|r| r.as_ref().ok().copied())
        .collect();
    let mut t = Table::new(format!(
        "{heading} (straight rolling, F1 = 0, forward; derivative at ε = 0)"
    ));
    t.row([
        "P", "C_Fα", "C_Fα", "C_Mα", "trail", "σ_relax", "contact", "k_z", "r·d2", "",
    ]);
    t.row([
        "N", "N/rad", "N/deg", "N·m/rad", "mm", "mm", "mm", "N/mm", "mm", "validity",
    ]);
    for result in results {
        let r = match result {
            Ok(r) => r,
            Err(f) => {
                let mut cells = vec![num(f.load, SIG_COLUMNS)];
                cells.extend(std::iter::repeat("—".to_string()).take(8));
                cells.push(if f.beyond_theory { "BEYOND" } else { "FAILED" }.into());
                t.row(cells);
                continue;
            }
        };
        let c = &r.characteristics;
        t.row([
            num(c.load, SIG_COLUMNS),
            num(c.cornering_stiffness, SIG_COLUMNS),
            num(c.cornering_stiffness.to_radians(), SIG_COLUMNS),
            num(c.aligning_stiffness, SIG_COLUMNS),
            num(c.pneumatic_trail * 1e3, SIG_COLUMNS),
            num(c.relaxation_length * 1e3, SIG_COLUMNS),
            num(c.contact_length * 1e3, SIG_COLUMNS),
            num(c.vertical_stiffness * 1e-3, SIG_COLUMNS),
            num(c.deflection * 1e3, SIG_COLUMNS),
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
    let failures = |beyond: bool| -> Vec<&LoadFailure> {
        results
            .iter()
            .filter_map(|r| r.as_ref().err())
            .filter(|f| f.beyond_theory == beyond)
            .collect()
    };
    for (failed, what) in [
        (
            failures(true),
            "NOTE: {} of {} loads lie beyond the theory's hypotheses:\n",
        ),
        (
            failures(false),
            "ERROR: the steady state failed at {} of {} loads:\n",
        ),
    ] {
        if failed.is_empty() {
            continue;
        }
        out.push_str(&what.replacen("{}", &failed.len().to_string(), 1).replacen(
            "{}",
            &results.len().to_string(),
            1,
        ));
        for f in failed {
            out.push_str(&format!(
                "  ! P = {} N: {}\n",
                num(f.load, SIG_COLUMNS),
                f.reason
            ));
        }
    }
    let outside: Vec<_> = rows.iter().filter(|r| !r.warnings.is_empty()).collect();
    if !outside.is_empty() {
        out.push_str(&format!(
            "WARNING: {} of {} loads are outside the theory's validity (warnings of the state at ε = {VALIDITY_SLIP_ANGLE_DEG}°):\n",
            outside.len(),
            rows.len()
        ));
        let mut explained: Vec<(f64, &ValidityWarning)> = Vec::new();
        for r in outside {
            let short: Vec<_> = r.warnings.iter().map(warning_short).collect();
            out.push_str(&format!(
                "  ! P = {} N: {}\n",
                num(r.characteristics.load, SIG_COLUMNS),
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
                num(load, SIG_COLUMNS),
                w.message
            ));
        }
    }
    out
}

/// The section `tyre coeffs` prints after the coefficients: the characteristics `row` at the
/// tyre's nominal load `load` (N), computed as `model_line` says, or why they are not
/// available.
pub fn nominal_load_section(
    row: &Result<CharacteristicsRow, SteadyError>,
    load: f64,
    model_line: &str,
) -> String {
    let heading = format!(
        "Steady-rolling characteristics at the nominal load P = {} N ({model_line})",
        num(load, SIG_COLUMNS)
    );
    match row {
        Ok(r) => {
            let mut s = characteristics(std::slice::from_ref(r), &heading);
            s.push_str("  Other loads: `tyre characteristics [--loads P1,P2,...]`; other theories: `--theory finite|linear`.\n");
            s
        }
        Err(e) => format!("{heading}\n  not available: {e}\n"),
    }
}

/// The section `tyre coeffs` prints after the coefficients of a tyre without a nominal load.
pub fn no_nominal_load_section() -> String {
    "Steady-rolling characteristics: not shown, the tyre has no nominal load (add a table [load]\n  with nominal = P (N) to its file, or run `tyre characteristics --loads P1,P2,...`).\n".to_string()
}
