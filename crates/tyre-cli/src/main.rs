//! `tyre`: command-line front end of the `tyre` library.
//!
//! Exit status: 0 on success, 2 for bad user input (command line, tyre files, preset names,
//! inputs the steady solver rejects, tyres it cannot roll), 1 for anything else (e.g. a steady
//! state that did not converge, failing to write the output).
//!
//! Layers, each importing only from those below it: `main` → `commands` (one leaf per
//! subcommand) → `figures` (the data of the pictures) → `inputs` (flags to library inputs) →
//! `cli` (clap definitions), `defaults`, `error`; the numbers come from `tyre`, the outputs
//! from `tyre_output`.

mod cli;
mod commands;
mod defaults;
mod error;
mod figures;
mod inputs;

use std::process::ExitCode;

use clap::Parser;

use crate::error::Failure;

fn run(cli: cli::Cli) -> Result<(), Failure> {
    match cli.command {
        None => commands::coeffs::run(&cli.coeffs),
        Some(cli::Command::Coeffs(args)) => commands::coeffs::run(&args),
        Some(cli::Command::Presets(args)) => commands::presets::run(&args),
        Some(cli::Command::Steady(args)) => commands::steady::run(&args),
        Some(cli::Command::Sweep(args)) => commands::sweep::run(&args),
        Some(cli::Command::Characteristics(args)) => commands::characteristics::run(&args),
        Some(cli::Command::Shape(args)) => commands::shape::run(&args),
        Some(cli::Command::Plot(args)) => commands::plot::run(&args),
        Some(cli::Command::Report(args)) => commands::report::run(&args),
        Some(cli::Command::Simulate(args)) => commands::simulate::run(&args),
    }
}

fn main() -> ExitCode {
    // clap prints usage errors itself and exits with status 2 (0 for --help/--version).
    let cli = cli::Cli::parse();
    let Err(failure) = run(cli) else {
        return ExitCode::SUCCESS;
    };
    let Some(status) = failure.exit_status() else {
        return ExitCode::SUCCESS;
    };
    eprintln!("error: {failure}");
    ExitCode::from(status)
}
