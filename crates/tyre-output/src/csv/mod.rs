//! The CSV files of `tyre sweep` and `tyre simulate`.

pub mod simulation;
pub mod sweep;
