//! `tyre characteristics`: what a vehicle-dynamics engineer reads off the steady states,
//! against load (straight rolling, F1 = 0, forward, small slip angle), with the validity of
//! the theory at each load ([`tyre::steady::characteristics_row`]). The default loads span 0.25
//! to 2 times the tyre's nominal load ([`tyre::steady::characteristics_loads`]).
//!
//! `--loads` is checked before any work (every entry finite and > 0; the message names each
//! bad entry). A load whose steady state fails keeps its row, marked, with the reason; the
//! exit status is then 1.

use std::io::Write;

use tyre::steady::{characteristics_loads, characteristics_row, RollingTyre};
use tyre::Reading;
use tyre_output::text::{model_line, value as quote};

use crate::cli::CharacteristicsArgs;
use crate::error::Failure;
use crate::inputs::{load_tyre_with_law, nominal_load, steady_method};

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
    if let Some(loads) = &args.loads {
        checked_loads(loads)?;
    }
    let method = steady_method(&args.model, None)?;
    let tyre = load_tyre_with_law(&args.tyre, args.model.sidewall)?;
    let loads = match &args.loads {
        Some(loads) => loads.clone(),
        None => {
            nominal_load(&tyre, "--loads")?;
            characteristics_loads(&tyre).unwrap_or_default()
        }
    };
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    let rows: Vec<_> = loads
        .iter()
        .map(|&p| characteristics_row(&rolling, p, method))
        .collect();
    let results: Vec<_> = rows
        .iter()
        .zip(&loads)
        .map(|(r, &p)| r.as_ref().map_err(|e| (p, e.to_string())))
        .collect();
    let mut out = std::io::stdout().lock();
    if args.json {
        let json = tyre_output::json::characteristics::characteristics_with_failures(
            &tyre,
            reading,
            method.theory(),
            &results,
        );
        serde_json::to_writer_pretty(&mut out, &json)?;
        writeln!(out)?;
    } else {
        let header = format!(
            "tyre: {}; {}\n\n",
            tyre.name(),
            model_line(method, tyre.sidewall_law())
        );
        out.write_all(header.as_bytes())?;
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
