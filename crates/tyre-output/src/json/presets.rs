//! The JSON array of `tyre presets --json`.

use serde::Serialize;
use tyre::{Preset, Tyre};

/// One preset of `tyre presets --json`.
#[derive(Serialize)]
pub struct PresetJson<'a> {
    name: &'a str,
    description: &'a str,
    tyre: &'a Tyre,
}

/// The JSON array of the built-in presets, each with its tyre.
pub fn presets<'a>(tyres: &'a [(&'a Preset, Tyre)]) -> Vec<PresetJson<'a>> {
    tyres
        .iter()
        .map(|(p, t)| PresetJson {
            name: p.name,
            description: p.description,
            tyre: t,
        })
        .collect()
}
