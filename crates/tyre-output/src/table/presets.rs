//! The table of `tyre presets`.

use tyre::{Preset, Tyre};

use crate::text::{num, Table, SIG_COLUMNS};

/// The table of the built-in presets, each with its tyre.
pub fn presets(tyres: &[(&Preset, Tyre)]) -> String {
    let mut table = Table::new("Built-in presets (use with --preset NAME)");
    table.row([
        "name",
        "r (m)",
        "b (m)",
        "ψ0 (deg)",
        "p (Pa)",
        "nominal (N)",
        "LI",
        "description",
    ]);
    for (p, t) in tyres {
        let g = t.geometry();
        table.row([
            p.name.to_string(),
            num(g.tread_radius(), SIG_COLUMNS),
            num(g.tube_radius(), SIG_COLUMNS),
            num(g.bead_half_angle().to_degrees(), SIG_COLUMNS),
            num(t.pressure(), SIG_COLUMNS),
            t.nominal_load()
                .map_or_else(|| "–".into(), |n| num(n, SIG_COLUMNS)),
            t.load()
                .and_then(|l| l.index.clone())
                .unwrap_or_else(|| "–".into()),
            p.description.to_string(),
        ]);
    }
    table.render()
}
