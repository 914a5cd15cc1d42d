//! # tyre-output — what the front ends of `tyre` show
//!
//! Every output of the `tyre` command line, built from plain library data so that another
//! front end (the Python bindings) produces the same bytes: number formatting and text tables
//! ([`text`], [`table`]), the JSON documents of the `--json` options ([`json`]), CSV files
//! ([`csv`]), pictures ([`plot`], SVG or PNG), 3D files of the deformed tyre ([`export`]: VTK
//! XML, ParaView collections, binary glTF), the self-contained report page ([`report`]) and the
//! atomic writer every output file goes through ([`file`](mod@file)).
//! Nothing here solves the model: the numbers come from the `tyre` library.

pub mod csv;
pub mod export;
pub mod file;
pub mod json;
pub mod plot;
pub mod report;
pub mod table;
pub mod text;
