//! `tyre presets`: the built-in tyre presets.

use std::io::Write;

use tyre::{Tyre, PRESETS};

use crate::cli::PresetsArgs;
use crate::error::Failure;

/// Runs `tyre presets`.
pub fn run(args: &PresetsArgs) -> Result<(), Failure> {
    let tyres = PRESETS
        .iter()
        .map(|p| Tyre::preset(p.name).map(|t| (p, t)))
        .collect::<Result<Vec<_>, _>>()?;
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer_pretty(&mut out, &tyre_output::json::presets::presets(&tyres))?;
        writeln!(out)?;
    } else {
        out.write_all(tyre_output::table::presets::presets(&tyres).as_bytes())?;
    }
    out.flush()?;
    Ok(())
}
