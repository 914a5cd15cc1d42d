//! The JSON documents of the `--json` options (docs/cli-json.md, README), one module per
//! command; each is built from library data and serialised with `serde_json`.

pub mod characteristics;
pub mod coeffs;
pub mod presets;
pub mod simulation;
pub mod steady;
