//! `tyre`: command-line front end of the `tyre` library.
//!
//! Exit status: 0 on success, 2 for bad user input (command line, tyre files, preset names,
//! inputs the steady solver rejects, tyres it cannot roll), 1 for anything else (e.g. a steady
//! state that did not converge, failing to write the output).

mod cli;
mod commands;
mod export;
mod output;
mod plot;
mod report;

use std::process::ExitCode;

use clap::Parser;

/// Why a command failed; decides the exit status.
#[derive(Debug)]
pub enum Failure {
    /// Bad user input: a tyre file or preset name (exit status 2).
    User(tyre::TyreFileError),
    /// Bad user input found after parsing the command line (exit status 2).
    Usage(String),
    /// The steady solver refused or failed: exit status 2 for invalid input or an unsuitable
    /// tyre, 1 when it did not converge.
    Steady(tyre::steady::SteadyError),
    /// Anything else (exit status 1).
    Other(anyhow::Error),
}

impl std::fmt::Display for Failure {
    /// The message printed after `error: ` (an `Other` error with its chain of causes).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::User(e) => write!(f, "{e}"),
            Failure::Usage(message) => f.write_str(message),
            Failure::Steady(e) => write!(f, "{e}"),
            Failure::Other(e) => write!(f, "{e:#}"),
        }
    }
}

impl From<tyre::steady::SteadyError> for Failure {
    fn from(e: tyre::steady::SteadyError) -> Self {
        Failure::Steady(e)
    }
}

impl From<tyre::TyreFileError> for Failure {
    fn from(e: tyre::TyreFileError) -> Self {
        Failure::User(e)
    }
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        Failure::Other(anyhow::Error::new(e).context("cannot write the output"))
    }
}

impl From<serde_json::Error> for Failure {
    fn from(e: serde_json::Error) -> Self {
        Failure::Other(anyhow::Error::new(e).context("cannot serialise the JSON output"))
    }
}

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
    let status = match &failure {
        Failure::User(_) | Failure::Usage(_) => 2,
        Failure::Steady(e) => commands::steady::exit_status(e),
        Failure::Other(e) => {
            // A closed pipe (`tyre | head`) is not worth a message.
            let broken_pipe = e
                .chain()
                .filter_map(|c| c.downcast_ref::<std::io::Error>())
                .any(|io| io.kind() == std::io::ErrorKind::BrokenPipe);
            if broken_pipe {
                return ExitCode::SUCCESS;
            }
            1
        }
    };
    eprintln!("error: {failure}");
    ExitCode::from(status)
}
