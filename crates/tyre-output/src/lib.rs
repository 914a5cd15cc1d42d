//! # tyre-output — what the front ends of `tyre` show
//!
//! Every output of the `tyre` command line, built from plain library data so that another
//! front end (the Python bindings) produces the same bytes: number formatting and text tables
//! ([`text`], [`table`]), the JSON documents of the `--json` options ([`json`]), CSV files
//! ([`csv`]), pictures ([`plot`], SVG or PNG), 3D files of the deformed tyre ([`export`]: VTK
//! XML, ParaView collections, binary glTF), the self-contained report page ([`report`]) and the
//! atomic writer every output file goes through ([`file`](mod@file)).
//! Nothing here solves the model: the numbers come from the `tyre` library.
//!
//! ```
//! use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod};
//! use tyre::{Reading, Tyre};
//! let tyre = Tyre::preset("passenger").unwrap();
//! let rolling = RollingTyre::new(&tyre, Reading::Consistent);
//! let point = OperatingPoint::straight(300.0, 1f64.to_radians());
//! let state = solve(&rolling, &point, SteadyMethod::Exact).unwrap();
//! // The object that `tyre steady --json` prints for this state:
//! let doc = tyre_output::json::steady::steady(&tyre, Reading::Consistent, &state);
//! let json = serde_json::to_value(&doc).unwrap();
//! assert_eq!(json["F2"].as_f64(), Some(state.loads.f2)); // N, applied to the disc
//! assert_eq!(json["tyre"], "passenger");
//! ```

pub mod csv;
pub mod export;
pub mod file;
pub mod json;
pub mod plot;
pub mod report;
pub mod table;
pub mod text;
