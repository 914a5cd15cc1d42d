//! One module per subcommand; each is a leaf: it takes its options, calls the library and
//! `tyre_output`, and prints. No command imports another.

pub mod characteristics;
pub mod coeffs;
pub mod plot;
pub mod presets;
pub mod report;
pub mod shape;
pub mod simulate;
pub mod steady;
pub mod sweep;
