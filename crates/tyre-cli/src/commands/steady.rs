//! `tyre steady`: the steady state of the wheel at one operating point (sections 3 and 4 of
//! the paper; derivation `docs/derivation-steady.md`), by default at the tyre's nominal load.
//!
//! Degrees at the interface (`--slip-angle-deg`, labelled columns), radians inside and in the
//! JSON output.

use std::io::Write;

use tyre::steady::{self, RollingTyre};
use tyre::Reading;

use crate::cli::SteadyArgs;
use crate::error::Failure;
use crate::inputs::{load_tyre_with_law, point_of, steady_method};

/// Runs `tyre steady`.
pub fn run(args: &SteadyArgs) -> Result<(), Failure> {
    let point_args = &args.state.point;
    let method = steady_method(&point_args.model, point_args.method)?;
    let tyre = load_tyre_with_law(&args.tyre, point_args.model.sidewall)?;
    let reading = Reading::from(args.tyre.reading);
    let point = point_of(&args.state, &tyre)?;
    let rolling = RollingTyre::new(&tyre, reading);
    let state = steady::solve(&rolling, &point, method)?;
    let mut out = std::io::stdout().lock();
    if args.json {
        let json = tyre_output::json::steady::steady(&tyre, reading, &state);
        serde_json::to_writer_pretty(&mut out, &json)?;
        writeln!(out)?;
    } else {
        out.write_all(tyre_output::table::steady::steady(&tyre, reading, &state).as_bytes())?;
    }
    out.flush()?;
    Ok(())
}
