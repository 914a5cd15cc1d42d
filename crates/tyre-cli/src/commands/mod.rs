//! One module per subcommand.

pub mod coeffs;
pub mod presets;
