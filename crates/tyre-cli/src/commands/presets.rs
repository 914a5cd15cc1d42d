//! `tyre presets`: the built-in tyre presets.

use std::io::Write;

use serde::Serialize;
use tyre::{Tyre, PRESETS};

use crate::cli::PresetsArgs;
use crate::output::{num, Table};
use crate::Failure;

#[derive(Serialize)]
struct PresetJson<'a> {
    name: &'a str,
    description: &'a str,
    tyre: &'a Tyre,
}

/// Runs `tyre presets`.
pub fn run(args: &PresetsArgs) -> Result<(), Failure> {
    let tyres = PRESETS
        .iter()
        .map(|p| Tyre::preset(p.name).map(|t| (p, t)))
        .collect::<Result<Vec<_>, _>>()?;
    let mut out = std::io::stdout().lock();
    if args.json {
        let list: Vec<_> = tyres
            .iter()
            .map(|(p, t)| PresetJson {
                name: p.name,
                description: p.description,
                tyre: t,
            })
            .collect();
        serde_json::to_writer_pretty(&mut out, &list)?;
        writeln!(out)?;
    } else {
        let mut table = Table::new("Built-in presets (use with --preset NAME)");
        table.row([
            "name",
            "r (m)",
            "b (m)",
            "ψ0 (deg)",
            "p (Pa)",
            "description",
        ]);
        for (p, t) in &tyres {
            let g = t.geometry();
            table.row([
                p.name.to_string(),
                num(g.tread_radius(), 5),
                num(g.tube_radius(), 5),
                num(g.bead_half_angle().to_degrees(), 5),
                num(t.pressure(), 5),
                p.description.to_string(),
            ]);
        }
        out.write_all(table.render().as_bytes())?;
    }
    out.flush()?;
    Ok(())
}
