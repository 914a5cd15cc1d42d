//! `tyre shape`: the deformed sidewall surface of one steady state in 3D (issue "The deformed
//! tyre in 3D"), as VTK XML (`.vtu`) or binary glTF (`.glb`); see [`crate::export`] for the
//! file contents and [`tyre::mesh`] for the frame and the meaning of the scale.

use std::io::Write;

use tyre::mesh::{self, MeshError};
use tyre::steady::{self, RollingTyre, SteadyMethod};
use tyre::{Reading, Sidewall};

use crate::cli::{ShapeArgs, DEFAULT_SHAPE_SCALE};
use crate::export::{self, Format};
use crate::output::num;
use crate::Failure;

/// The command-line spelling of a mesh input.
fn flag(field: &str) -> &'static str {
    match field {
        "scale" => "--scale",
        "n_phi" => "--resolution NPHI",
        "n_psi" => "--resolution NPSI",
        _ => "--resolution",
    }
}

/// A mesh error as the user should see it: a bad `--scale` or `--resolution` is a usage error
/// (exit status 2) naming the flag; anything else is not the user's (exit status 1). Shared
/// with `tyre simulate --pvd`.
pub fn mesh_failure(e: MeshError) -> Failure {
    match e {
        MeshError::InvalidInput {
            field,
            value,
            range,
        } if matches!(field, "scale" | "n_phi" | "n_psi" | "n_phi × n_psi") => {
            Failure::Usage(format!("{} = {value} is not valid: {range}", flag(field)))
        }
        other => Failure::Other(anyhow::Error::new(other)),
    }
}

/// Runs `tyre shape`.
pub fn run(args: &ShapeArgs) -> Result<(), Failure> {
    // Check what is cheap before solving.
    let format = Format::from_path(&args.out).map_err(Failure::Usage)?;
    let (scale, defaulted) = match args.scale {
        Some(k) => (k, false),
        None => (DEFAULT_SHAPE_SCALE, true),
    };
    let (n_phi, n_psi) = args.resolution;
    mesh::check_mesh_inputs(n_phi, n_psi, scale).map_err(mesh_failure)?;
    let tyre = super::load_tyre(&args.tyre)?;
    let reading = Reading::from(args.tyre.reading);
    let point = super::steady::point_of(&args.state)?;
    let method = SteadyMethod::from(args.state.point.method);
    let state = steady::solve(&RollingTyre::new(&tyre, reading), &point, method)?;
    let sidewall = Sidewall::new(tyre.geometry(), reading);
    let surface = mesh::deformed_sidewall(tyre.geometry(), &sidewall, &state, n_phi, n_psi, scale)
        .map_err(mesh_failure)?;
    export::write(&surface, format, &args.out).map_err(Failure::Other)?;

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
        num(scale, 6),
        if defaulted {
            " (default; --scale K to change)"
        } else {
            ""
        },
        num(scale, 6)
    )?;
    writeln!(
        out,
        "frame: metres, origin on the ground under the wheel centre, x forward, y along the \
         axle, z up (glTF: y up); wheel centre at z = {} m",
        num(surface.centre_height, 6)
    )?;
    writeln!(
        out,
        "contact arc: α1 = {} deg to α2 = {} deg ({} points); deflection r·d2 = {} mm; largest \
         displacement {} mm (true scale)",
        num(state.alpha1.to_degrees(), 5),
        num(state.alpha2.to_degrees(), 5),
        contact_points,
        num(r * state.d2 * 1e3, 5),
        num(max * 1e3, 5)
    )?;
    for w in &state.warnings {
        writeln!(out, "warning: {}", super::steady::warning_line(w))?;
    }
    out.flush()?;
    Ok(())
}
