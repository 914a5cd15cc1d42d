//! `tyre coeffs` (also the default command): coefficients and derived quantities of one tyre.

use std::io::Write;

use tyre::coefficient_report::CoefficientReport;
use tyre::steady::{characteristics_row, RollingTyre, DEFAULT_METHOD};
use tyre::Reading;
use tyre_output::text::model_line;

use crate::cli::CoeffsArgs;
use crate::error::Failure;
use crate::inputs::load_tyre;

/// Runs `tyre coeffs` (and the default command). The table ends with the steady-rolling
/// characteristics of the tyre at its nominal load, in the default theory
/// ([`DEFAULT_METHOD`]), or a line saying that the tyre has no nominal load; the JSON output
/// has the coefficients only.
pub fn run(args: &CoeffsArgs) -> Result<(), Failure> {
    let tyre = load_tyre(&args.tyre)?;
    let report = CoefficientReport::new(tyre, Reading::from(args.tyre.reading));
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer_pretty(&mut out, &tyre_output::json::coeffs::coeffs(&report))?;
        writeln!(out)?;
    } else {
        out.write_all(tyre_output::table::coeffs::coeffs(&report).as_bytes())?;
        out.write_all(b"\n")?;
        let section = match report.tyre.nominal_load() {
            Some(load) => {
                let rolling = RollingTyre::new(&report.tyre, report.reading);
                let row = characteristics_row(&rolling, load, DEFAULT_METHOD);
                let line = model_line(DEFAULT_METHOD, report.tyre.sidewall_law());
                tyre_output::table::characteristics::nominal_load_section(&row, load, &line)
            }
            None => tyre_output::table::characteristics::no_nominal_load_section(),
        };
        out.write_all(section.as_bytes())?;
    }
    out.flush()?;
    Ok(())
}
