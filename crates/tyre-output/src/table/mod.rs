//! The text tables the commands print, one module per command.

pub mod characteristics;
pub mod coeffs;
pub mod presets;
pub mod simulation;
pub mod steady;
