//! Command-line definitions (clap derive only; no behaviour here).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// Coefficients and derived quantities of the Vil'ke–Dvornikov pneumatic-tyre model.
///
/// With no subcommand, `tyre` behaves like `tyre coeffs`: it prints the potential-energy
/// coefficients n0, n1, n2, n3, n12 (N·m) of the built-in `passenger` tyre and what follows
/// from them (tread tension, foundation stiffnesses, relaxation length, free-arc roots,
/// stability). All quantities are SI.
#[derive(Debug, Parser)]
#[command(name = "tyre", version, args_conflicts_with_subcommands = true)]
pub struct Cli {
    /// What to do (default: `coeffs`).
    #[command(subcommand)]
    pub command: Option<Command>,

    /// Options of the default `coeffs` command.
    #[command(flatten)]
    pub coeffs: CoeffsArgs,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Coefficients n0..n12 (N·m) and derived quantities of one tyre.
    Coeffs(CoeffsArgs),
    /// List the built-in tyre presets.
    Presets(PresetsArgs),
}

/// Options of `tyre coeffs`.
#[derive(Debug, Args, Clone)]
pub struct CoeffsArgs {
    /// Read the tyre from this TOML tyre file (format: `tyre::params` docs, or `presets/*.toml`).
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    pub tyre: Option<PathBuf>,

    /// Use a built-in preset (see `tyre presets`); default `passenger`.
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,

    /// Reading of the second-order normal correction (1.12): `consistent` (derived, default) or
    /// `printed` (as printed in the paper; unstable, for comparison only).
    #[arg(long, value_enum, default_value_t = ReadingArg::Consistent)]
    pub reading: ReadingArg,

    /// Print one JSON object instead of a table (members documented in docs/cli-json.md).
    #[arg(long)]
    pub json: bool,
}

/// Options of `tyre presets`.
#[derive(Debug, Args, Clone)]
pub struct PresetsArgs {
    /// Print a JSON array instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `--reading` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReadingArg {
    /// (1.12) with the fibre-curvature constant and the fibre-length condition (D1.5).
    Consistent,
    /// (1.12) exactly as printed (erratum E1.3): for comparison only.
    Printed,
}

impl From<ReadingArg> for tyre::Reading {
    fn from(r: ReadingArg) -> Self {
        match r {
            ReadingArg::Consistent => tyre::Reading::Consistent,
            ReadingArg::Printed => tyre::Reading::Printed,
        }
    }
}
