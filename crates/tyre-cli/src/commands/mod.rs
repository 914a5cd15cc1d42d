//! One module per subcommand.

pub mod characteristics;
pub mod coeffs;
pub mod plot;
pub mod presets;
pub mod report;
pub mod shape;
pub mod simulate;
pub mod steady;
pub mod sweep;

use tyre::Tyre;

use crate::cli::TyreArgs;

/// The preset used when neither `--tyre` nor `--preset` is given.
pub const DEFAULT_PRESET: &str = "passenger";

/// The tyre named by `--tyre` / `--preset` (default [`DEFAULT_PRESET`]).
pub fn load_tyre(args: &TyreArgs) -> Result<Tyre, tyre::TyreFileError> {
    match &args.tyre {
        Some(path) => Tyre::from_path(path),
        None => Tyre::preset(args.preset.as_deref().unwrap_or(DEFAULT_PRESET)),
    }
}
