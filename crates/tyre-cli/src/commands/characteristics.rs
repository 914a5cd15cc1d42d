//! `tyre characteristics`: what a vehicle-dynamics engineer reads off the steady states,
//! against load (straight rolling, F1 = 0, forward, small slip angle), with the validity of
//! the linear theory at each load ([`tyre::steady::characteristics_row`]).
//!
//! `--loads` is checked before any work (every entry finite and > 0; the message names each
//! bad entry). A load whose steady state fails keeps its row, marked, with the reason; the
//! exit status is then 1.

use std::io::Write;

use tyre::steady::{characteristics_row, RollingTyre, DEFAULT_CHARACTERISTICS_LOADS};
use tyre::Reading;
use tyre_output::text::value as quote;

use crate::cli::CharacteristicsArgs;
use crate::error::Failure;
use crate::inputs::load_tyre;

/// The loads of `--loads`, each finite and > 0, or a usage error naming every bad entry.
fn checked_loads(loads: &[f64]) -> Result<(), Failure> {
    if loads.is_empty() {
        return Err(Failure::Usage("--loads needs at least one load (N)".into()));
    }
    let bad: Vec<String> = loads
        .iter()
        .enumerate()
        .filter(|(_, p)| !(p.is_finite() && **p > 0.0))
        .map(|(i, &p)| format!("entry {} = {} N", i + 1, quote(p)))
        .collect();
    if bad.is_empty() {
        Ok(())
    } else {
        Err(Failure::Usage(format!(
            "--loads {} is not valid: each load must be finite and > 0",
            bad.join(", ")
        )))
    }
}

/// Runs `tyre characteristics`.
pub fn run(args: &CharacteristicsArgs) -> Result<(), Failure> {
    let loads = args
        .loads
        .clone()
        .unwrap_or_else(|| DEFAULT_CHARACTERISTICS_LOADS.to_vec());
    checked_loads(&loads)?;
    let tyre = load_tyre(&args.tyre)?;
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    let rows: Vec<_> = loads
        .iter()
        .map(|&p| characteristics_row(&rolling, p))
        .collect();
    let results: Vec<_> = rows
        .iter()
        .zip(&loads)
        .map(|(r, &p)| r.as_ref().map_err(|e| (p, e.to_string())))
        .collect();
    let mut out = std::io::stdout().lock();
    if args.json {
        let json = tyre_output::json::characteristics::characteristics_with_failures(
            &tyre, reading, &results,
        );
        serde_json::to_writer_pretty(&mut out, &json)?;
        writeln!(out)?;
    } else {
        out.write_all(format!("tyre: {}\n\n", tyre.name()).as_bytes())?;
        let table = tyre_output::table::characteristics::characteristics_with_failures(
            &results,
            "Steady-rolling characteristics against load",
        );
        out.write_all(table.as_bytes())?;
    }
    out.flush()?;
    let failed: Vec<String> = results
        .iter()
        .filter_map(|r| r.as_ref().err())
        .map(|(p, _)| quote(*p))
        .collect();
    if failed.is_empty() {
        Ok(())
    } else {
        Err(Failure::Other(anyhow::anyhow!(
            "the steady state failed at {} of {} loads (P = {} N; rows marked FAILED)",
            failed.len(),
            loads.len(),
            failed.join(", ")
        )))
    }
}
