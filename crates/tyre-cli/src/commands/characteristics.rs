//! `tyre characteristics`: what a vehicle-dynamics engineer reads off the steady states,
//! against load (straight rolling, F1 = 0, forward, small slip angle), with the validity of
//! the linear theory at each load ([`tyre::steady::characteristics_row`]).

use std::io::Write;

use tyre::steady::{characteristics_row, RollingTyre, DEFAULT_CHARACTERISTICS_LOADS};
use tyre::Reading;

use crate::cli::CharacteristicsArgs;
use crate::error::Failure;
use crate::inputs::load_tyre;

/// Runs `tyre characteristics`.
pub fn run(args: &CharacteristicsArgs) -> Result<(), Failure> {
    let tyre = load_tyre(&args.tyre)?;
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    let loads = args
        .loads
        .clone()
        .unwrap_or_else(|| DEFAULT_CHARACTERISTICS_LOADS.to_vec());
    if loads.is_empty() {
        return Err(Failure::Usage("--loads needs at least one load (N)".into()));
    }
    let rows = loads
        .iter()
        .map(|&p| characteristics_row(&rolling, p))
        .collect::<Result<Vec<_>, _>>()?;
    let mut out = std::io::stdout().lock();
    if args.json {
        let json = tyre_output::json::characteristics::characteristics(&tyre, reading, &rows);
        serde_json::to_writer_pretty(&mut out, &json)?;
        writeln!(out)?;
    } else {
        out.write_all(format!("tyre: {}\n\n", tyre.name()).as_bytes())?;
        let table = tyre_output::table::characteristics::characteristics(
            &rows,
            "Steady-rolling characteristics against load",
        );
        out.write_all(table.as_bytes())?;
    }
    out.flush()?;
    Ok(())
}
