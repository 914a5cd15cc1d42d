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
use tyre_output::table::characteristics::LoadFailure;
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
        .map(|(r, &p)| r.as_ref().map_err(|e| LoadFailure::new(p, e)))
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
    // A failed solve fails the command; a load beyond the theory's hypotheses fails it only
    // when the user asked for it (`--loads`) or no load has characteristics: the default span
    // (0.25–2× nominal) may reach past what the theory describes, and the table says so.
    let loads_failing = |beyond: bool| -> Vec<String> {
        results
            .iter()
            .filter_map(|r| r.as_ref().err())
            .filter(|f| f.beyond_theory == beyond)
            .map(|f| quote(f.load))
            .collect()
    };
    let failed = loads_failing(false);
    let beyond = loads_failing(true);
    let none_computed = results.iter().all(|r| r.is_err());
    if !failed.is_empty() {
        Err(Failure::Other(anyhow::anyhow!(
            "the steady state failed at {} of {} loads (P = {} N; rows marked FAILED)",
            failed.len(),
            loads.len(),
            failed.join(", ")
        )))
    } else if !beyond.is_empty() && (args.loads.is_some() || none_computed) {
        Err(Failure::Usage(format!(
            "{} of {} loads lie beyond the hypotheses of the theory (P = {} N; rows marked BEYOND)",
            beyond.len(),
            loads.len(),
            beyond.join(", ")
        )))
    } else {
        Ok(())
    }
}
