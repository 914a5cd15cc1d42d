//! The command line's inputs turned into library inputs (the second stage after `cli`'s
//! parsing): the tyre, the operating point, the scenario and its numerics. Errors in the
//! user's values name the flag and are usage errors (exit status 2).

use std::io::IsTerminal;
use std::path::Path;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use tyre::dynamics::{simulate, Scenario, SimOptions, SimulateError, Simulation};
use tyre::mesh::MeshError;
use tyre::steady::{Direction, LateralClosure, OperatingPoint, RollingTyre, SteadyMethod};
use tyre::{MassProperties, SidewallLaw, Tyre};
use tyre_output::file::{check_output_path, OutputFile};
use tyre_output::text::value as quote;

use crate::cli::{
    default_linear_method, ClosureArg, MethodArg, ModelArgs, PointArgs, ScenarioArgs, SidewallArg,
    SteadyPointArgs, TheoryArg, TyreArgs,
};
use crate::defaults;
use crate::error::Failure;

/// The tyre named by `--tyre` / `--preset` (default [`defaults::PRESET`]).
pub fn load_tyre(args: &TyreArgs) -> Result<Tyre, tyre::TyreFileError> {
    match &args.tyre {
        Some(path) => Tyre::from_path(path),
        None => Tyre::preset(args.preset.as_deref().unwrap_or(defaults::PRESET)),
    }
}

/// The tyre of `args` with the sidewall law of `--sidewall` when given (it overrides the
/// file's `[model] sidewall`). `--sidewall exact-arcs` on a tyre with a `[coefficients]`
/// override is a usage error (exit status 2).
pub fn load_tyre_with_law(args: &TyreArgs, sidewall: Option<SidewallArg>) -> Result<Tyre, Failure> {
    let tyre = load_tyre(args)?;
    let Some(law) = sidewall.map(SidewallLaw::from) else {
        return Ok(tyre);
    };
    if law == SidewallLaw::ExactArcs && tyre.coefficients_override().is_some() {
        return Err(Failure::Usage(format!(
            "--sidewall exact-arcs cannot be used with tyre `{}`: its file overrides the \
             coefficients ([coefficients]), and the exact-arcs law is computed from the geometry \
             and the pressure (use --sidewall quadratic, or a file without [coefficients])",
            tyre.name()
        )));
    }
    Ok(tyre.with_sidewall_law(law)?)
}

/// The steady method of `--theory` and `--method`: the finite theory is
/// [`SteadyMethod::Finite`]; the linear theory is the method of `--method` (default
/// [`default_linear_method`]); `--method` alone selects the linear theory; neither gives
/// [`tyre::steady::DEFAULT_METHOD`]. `--method` with `--theory finite` is a usage error naming
/// both flags.
pub fn steady_method(
    model: &ModelArgs,
    method: Option<MethodArg>,
) -> Result<SteadyMethod, Failure> {
    match (model.theory, method) {
        (None, None) => Ok(tyre::steady::DEFAULT_METHOD),
        (Some(TheoryArg::Finite), None) => Ok(SteadyMethod::Finite),
        (Some(TheoryArg::Finite), Some(m)) => {
            let name = match m {
                MethodArg::Exact => "exact",
                MethodArg::ClosedForm => "closed-form",
            };
            Err(Failure::Usage(format!(
                "--method {name} cannot be combined with --theory finite: --method chooses the \
                 method of the linear theory (exact or closed-form); use --theory linear \
                 --method {name}, or drop --method for the finite theory"
            )))
        }
        (Some(TheoryArg::Linear) | None, Some(m)) => Ok(m.into()),
        (Some(TheoryArg::Linear), None) => Ok(default_linear_method().into()),
    }
}

/// The tyre's nominal load, N (`[load] nominal`), the default load of the steady commands; a
/// tyre without one is a usage error naming `flag` and the key.
pub fn nominal_load(tyre: &Tyre, flag: &str) -> Result<f64, Failure> {
    tyre.nominal_load().ok_or_else(|| {
        Failure::Usage(format!(
            "tyre `{}` has no nominal load, the default of {flag}: give {flag}, or add to its \
             tyre file a table [load] with nominal = P (N)",
            tyre.name()
        ))
    })
}

/// The operating point from the command line: `load` in N, `slip_angle_deg` in degrees,
/// `speed` in m/s, the rest from `point`.
pub fn operating_point(
    load: f64,
    slip_angle_deg: f64,
    speed: f64,
    point: &PointArgs,
) -> Result<OperatingPoint, Failure> {
    // Checked here, in the unit the user typed; the library checks the radians again.
    if !(slip_angle_deg.is_finite() && slip_angle_deg.abs() < 90.0) {
        return Err(Failure::Usage(format!(
            "--slip-angle-deg = {} deg is not valid: finite, |ε| < 90 deg",
            quote(slip_angle_deg)
        )));
    }
    let closure = match (point.closure, point.lateral_force) {
        (ClosureArg::LeadingEdge, None) => LateralClosure::LeadingEdge,
        (ClosureArg::Paper, Some(f2)) => LateralClosure::Paper { lateral_force: f2 },
        (ClosureArg::LeadingEdge, Some(f2)) => {
            return Err(Failure::Usage(format!(
                "--lateral-force {} is only an input with --closure paper; under the default \
                 --closure leading-edge the lateral force F2 is an output",
                quote(f2)
            )))
        }
        (ClosureArg::Paper, None) => {
            return Err(Failure::Usage(
                "--closure paper needs the lateral force F2: give --lateral-force F2 (N)".into(),
            ))
        }
    };
    Ok(OperatingPoint {
        load,
        longitudinal_force: point.longitudinal_force,
        slip_angle: slip_angle_deg.to_radians(),
        speed,
        path_radius: point.path_radius,
        direction: Direction::from(point.direction),
        closure,
    })
}

/// Checks the values of `point` that do not depend on the tyre, naming the flag (exit status
/// 2): finite `--load` > 0, finite `--longitudinal-force`, finite `--speed` ≥ 0, finite
/// `--path-radius` ≠ 0 and finite `--lateral-force`, the rules of the steady solver's own
/// check (which also bounds |R| by the tyre and the slip angle on a circle). A sweep calls it
/// for every point before solving one.
pub fn check_point(point: &OperatingPoint) -> Result<(), Failure> {
    let bad = |flag: &str, value: f64, unit: &str, range: &str| {
        Err(Failure::Usage(format!(
            "{flag} = {} {unit} is not valid: {range}",
            quote(value)
        )))
    };
    if !(point.load.is_finite() && point.load > 0.0) {
        return bad("--load", point.load, "N", "must be finite and > 0");
    }
    if !point.longitudinal_force.is_finite() {
        return bad(
            "--longitudinal-force",
            point.longitudinal_force,
            "N",
            "must be finite",
        );
    }
    if !(point.speed.is_finite() && point.speed >= 0.0) {
        return bad("--speed", point.speed, "m/s", "must be finite and ≥ 0");
    }
    if let Some(radius) = point.path_radius {
        if !(radius.is_finite() && radius != 0.0) {
            return bad("--path-radius", radius, "m", "must be finite and not 0");
        }
    }
    if let LateralClosure::Paper { lateral_force } = point.closure {
        if !lateral_force.is_finite() {
            return bad("--lateral-force", lateral_force, "N", "must be finite");
        }
    }
    Ok(())
}

/// The operating point of `tyre steady` / `tyre shape` options on `tyre`, whose nominal load
/// is the default of `--load`.
pub fn point_of(args: &SteadyPointArgs, tyre: &Tyre) -> Result<OperatingPoint, Failure> {
    let load = match args.load {
        Some(p) => p,
        None => nominal_load(tyre, "--load")?,
    };
    operating_point(load, args.slip_angle_deg, args.speed, &args.point)
}

/// The scenario named by `--scenario`: a built-in name, else a file.
fn load_scenario(arg: &str) -> Result<Scenario, Failure> {
    let user = |e: tyre::dynamics::ScenarioError| Failure::Usage(e.to_string());
    if Scenario::builtin_names().contains(&arg) {
        return Scenario::builtin(arg).map_err(user);
    }
    let path = Path::new(arg);
    if path.exists() || arg.ends_with(".toml") || arg.contains(std::path::MAIN_SEPARATOR) {
        Scenario::from_path(path).map_err(user)
    } else {
        Scenario::builtin(arg).map_err(user)
    }
}

/// The scenario of `--scenario NAME|FILE`, which must be given.
pub fn scenario_of(flags: &ScenarioArgs) -> Result<Scenario, Failure> {
    let name = flags.scenario.as_deref().ok_or_else(|| {
        Failure::Usage(
            "--scenario NAME|FILE is required (see `tyre simulate --list` for the built-ins)"
                .into(),
        )
    })?;
    load_scenario(name)
}

/// Runs `scenario` on the tyre (`rolling`, `mass`) with the overrides of `flags` and tread
/// snapshots every `snapshot_interval` seconds (none if `None`), with a progress bar on a
/// terminal. Errors in the user's values (exit status 2) name the flag or the scenario key.
pub fn run_simulation(
    rolling: &RollingTyre,
    mass: &MassProperties,
    scenario: &Scenario,
    flags: &ScenarioArgs,
    snapshot_interval: Option<f64>,
) -> Result<Simulation, Failure> {
    let options = SimOptions {
        nodes: flags.nodes,
        dt: flags.dt,
        damping: flags.damping,
        duration: flags.duration,
        output_interval: flags.output_interval,
        snapshot_interval,
    };
    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = ProgressBar::with_draw_target(Some(1000), ProgressDrawTarget::stderr());
        if let Ok(style) =
            ProgressStyle::with_template("{bar:40} {percent:>3}%  {msg}  {elapsed} (ETA {eta})")
        {
            bar.set_style(style);
        }
        bar.set_message(format!("simulating `{}`", scenario.name()));
        bar
    });
    let mut progress = |f: f64| {
        if let Some(b) = &bar {
            b.set_position((1000.0 * f).round() as u64);
        }
    };
    let result = simulate(rolling, mass, scenario, &options, &mut progress);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    result.map_err(|e| {
        if let SimulateError::InvalidOption {
            option,
            value,
            unit,
            range,
        } = &e
        {
            // The library names the SimOptions field; the user typed a flag.
            let flag = flags
                .flags()
                .into_iter()
                .find(|&(field, _, given)| given && field == *option)
                .map(|(_, flag, _)| flag)
                .or(
                    (*option == "snapshot_interval" && snapshot_interval.is_some())
                        .then_some("--snapshots"),
                );
            if let Some(flag) = flag {
                let unit = if unit.is_empty() {
                    String::new()
                } else {
                    format!(" {unit}")
                };
                return Failure::Usage(format!(
                    "{flag} {}{unit} is not valid: valid range is {range}",
                    quote(*value)
                ));
            }
        }
        if e.is_input_error() {
            Failure::Usage(e.to_string())
        } else {
            Failure::Other(anyhow::Error::new(e).context(format!(
                "the simulation of `{}` did not finish",
                scenario.name()
            )))
        }
    })
}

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
/// (exit status 2) naming the flag; anything else is not the user's (exit status 1).
pub fn mesh_failure(e: MeshError) -> Failure {
    match e {
        MeshError::InvalidInput {
            field,
            value,
            range,
        } if matches!(field, "scale" | "n_phi" | "n_psi" | "n_phi × n_psi") => Failure::Usage(
            format!("{} = {} is not valid: {range}", flag(field), quote(value)),
        ),
        other => Failure::Other(anyhow::Error::new(other)),
    }
}

/// The output file of `flag`: the path checked ([`check_output_path`]: one of `extensions`,
/// case-insensitive, in a folder that exists) and its atomic writer created, before any work.
/// Either failure is a usage error naming the flag (exit status 2).
pub fn output_file(flag: &str, path: &Path, extensions: &[&str]) -> Result<OutputFile, Failure> {
    check_output_path(flag, path, extensions).map_err(Failure::Usage)?;
    OutputFile::create(path).map_err(|e| Failure::Usage(format!("{flag}: {e}")))
}

/// Commits `file` (renames it to its final path); a failure is not the user's (exit status 1).
pub fn commit(file: OutputFile) -> Result<(), Failure> {
    file.commit()
        .map_err(|e| Failure::Other(anyhow::anyhow!(e)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(theory: Option<TheoryArg>) -> ModelArgs {
        ModelArgs {
            theory,
            sidewall: None,
        }
    }

    #[test]
    fn theory_and_method_map_to_the_library() {
        let method = |t, m| steady_method(&model(t), m).ok();
        assert_eq!(method(None, None), Some(tyre::steady::DEFAULT_METHOD));
        assert_eq!(
            method(Some(TheoryArg::Finite), None),
            Some(SteadyMethod::Finite)
        );
        assert_eq!(
            method(Some(TheoryArg::Linear), None),
            Some(default_linear_method().into())
        );
        for (arg, m) in [
            (MethodArg::Exact, SteadyMethod::Exact),
            (MethodArg::ClosedForm, SteadyMethod::ClosedForm),
        ] {
            assert_eq!(method(None, Some(arg)), Some(m));
            assert_eq!(method(Some(TheoryArg::Linear), Some(arg)), Some(m));
            assert_eq!(method(Some(TheoryArg::Finite), Some(arg)), None);
        }
    }
}
