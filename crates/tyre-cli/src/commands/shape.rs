//! `tyre shape`: the deformed sidewall surface of one steady state in 3D (issue "The deformed
//! tyre in 3D"), as VTK XML (`.vtu`) or binary glTF (`.glb`); see [`tyre_output::export`] for the
//! file contents and [`tyre::mesh`] for the frame and the meaning of the scale.

use std::io::Write;

use tyre::mesh;
use tyre::steady::{self, RollingTyre};
use tyre::{Reading, Sidewall};
use tyre_output::export::{self, Format};
use tyre_output::text::{num, warning_line, SIG, SIG_COLUMNS};

use crate::cli::ShapeArgs;
use crate::defaults;
use crate::error::Failure;
use crate::inputs::{load_tyre_with_law, mesh_failure, output_file, point_of, steady_method};

/// Runs `tyre shape`.
pub fn run(args: &ShapeArgs) -> Result<(), Failure> {
    // Check what is cheap before solving.
    let point_args = &args.state.point;
    let method = steady_method(&point_args.model, point_args.method)?;
    let format = Format::from_path(&args.out).map_err(Failure::Usage)?;
    let file = output_file("--out", &args.out, &["vtu", "glb"])?;
    let (scale, defaulted) = match args.scale {
        Some(k) => (k, false),
        None => (defaults::SHAPE_SCALE, true),
    };
    let (n_phi, n_psi) = (args.resolution.n_phi, args.resolution.n_psi);
    mesh::check_mesh_inputs(n_phi, n_psi, scale).map_err(mesh_failure)?;
    let tyre = load_tyre_with_law(&args.tyre, point_args.model.sidewall)?;
    let reading = Reading::from(args.tyre.reading);
    let point = point_of(&args.state, &tyre)?;
    let state = steady::solve(&RollingTyre::new(&tyre, reading), &point, method)?;
    let sidewall = Sidewall::new(tyre.geometry(), reading);
    let surface = mesh::deformed_sidewall(tyre.geometry(), &sidewall, &state, n_phi, n_psi, scale)
        .map_err(mesh_failure)?;
    export::write(&surface, format, file).map_err(Failure::Other)?;

    let r = tyre.geometry().tread_radius();
    let max = surface.max_displacement();
    let contact_points = surface.in_contact.iter().filter(|&&c| c).count();
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "wrote {}: {} points ({n_phi} × {n_psi}), {} triangles",
        args.out.display(),
        surface.positions.len(),
        surface.triangles.len()
    )?;
    writeln!(
        out,
        "displacement scale: {}{} (points drawn at undeformed + {} × displacement)",
        num(scale, SIG),
        if defaulted {
            " (default; --scale K to change)"
        } else {
            ""
        },
        num(scale, SIG)
    )?;
    writeln!(
        out,
        "frame: metres, origin on the ground under the wheel centre, x forward, y along the \
         axle, z up (glTF: y up); wheel centre at z = {} m",
        num(surface.centre_height, SIG)
    )?;
    writeln!(
        out,
        "contact arc: α1 = {} deg to α2 = {} deg ({} points); deflection r·d2 = {} mm; largest \
         displacement {} mm (true scale)",
        num(state.alpha1.to_degrees(), SIG_COLUMNS),
        num(state.alpha2.to_degrees(), SIG_COLUMNS),
        contact_points,
        num(r * state.d2 * 1e3, SIG_COLUMNS),
        num(max * 1e3, SIG_COLUMNS)
    )?;
    for w in &state.warnings {
        writeln!(out, "warning: {}", warning_line(w))?;
    }
    out.flush()?;
    Ok(())
}
