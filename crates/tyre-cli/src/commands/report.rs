//! `tyre report`: one self-contained HTML page about one tyre (issue "A report page"): the
//! parameters, coefficients and derived quantities (as `tyre coeffs`), the characteristics
//! against load (as `tyre characteristics`), the four steady-rolling plots of `tyre plot`
//! (inline SVG), the time history of the `slip-step` simulation (as `tyre plot history`), the
//! errata (whole) and a 3D view of the deformed tyre at the default operating point (the GLB
//! of `tyre shape`, drawn by the vendored three.js). See [`tyre_output::report`]. The steady
//! states are those of `--theory` / `--sidewall`, at the tyre's nominal load or over 0.25–2
//! times it; a tyre without a nominal load is refused (exit status 2).

use std::io::Write;

use tyre::coefficient_report::CoefficientReport;
use tyre::dynamics::DEFAULT_NODES;
use tyre::mesh;
use tyre::steady::{
    self, characteristics_loads, characteristics_row, validity_limit, RollingTyre, SteadyError,
    SteadyMethod, DEFAULT_SPEED,
};
use tyre::{Reading, Sidewall, Tyre};
use tyre_output::export::glb;
use tyre_output::report::{self, errata, Model, Page, Plot};
use tyre_output::table::characteristics::LoadFailure;
use tyre_output::text::{model_line, num, warning_line};

use crate::cli::{PlotArgs, PlotKind, PointArgs, ReportArgs, ScenarioArgs};
use crate::defaults;
use crate::error::Failure;
use crate::figures::{default_curve_loads, picture};
use crate::inputs::{commit, load_tyre_with_law, operating_point, output_file, steady_method};

/// Slip angle of the 3D view, degrees.
const VIEW_SLIP_DEG: f64 = defaults::SHAPE_SLIP_ANGLE_DEG;
/// The scenario of the simulation section.
pub const SIM_SCENARIO: &str = "slip-step";
/// Tread nodes of the simulation section.
pub const SIM_NODES: usize = DEFAULT_NODES;
/// Duration of the simulation section's run, s: the built-in's 0.3 s (0.6 m of travel, about
/// 50 ms of computing in release), enough for F2 to relax (63 % after about 90 mm).
pub const SIM_DURATION: f64 = 0.3;
/// Output interval of the simulation section, s (rounded to whole steps: about 300 samples),
/// which still resolves the node-passage ripple (period ℓ0/c ≈ 7.7 ms at 2 m/s and N = 128)
/// and keeps the page small.
pub const SIM_OUTPUT_INTERVAL: f64 = 1e-3;

/// `tyre plot KIND` with its defaults, in the theory and sidewall law of `args`.
fn plot_args(kind: PlotKind, args: &ReportArgs) -> PlotArgs {
    PlotArgs {
        kind,
        tyre: args.tyre.clone(),
        load: None,
        slip_angle_deg: None,
        speed: None,
        point: PointArgs {
            model: args.model.clone(),
            ..PointArgs::default()
        },
        sim: ScenarioArgs::default(),
        loads: None,
        slip_range_deg: None,
        out: "report.svg".into(),
        size: None,
    }
}

/// The four pictures, each with its caption; `nominal` is the tyre's nominal load, N.
fn plots(
    args: &ReportArgs,
    tyre: &Tyre,
    rolling: &RollingTyre,
    method: SteadyMethod,
    nominal: f64,
) -> Vec<Plot> {
    let (a, b, s) = defaults::SLIP_RANGE_DEG;
    let loads: Vec<String> = default_curve_loads(nominal)
        .iter()
        .map(|p| num(*p, 4))
        .collect();
    let (from, to) = steady::LOAD_SPAN;
    let theory = method_caption(method);
    let shape_point = format!(
        "P = {} N, ε = {}°, c = {} m/s",
        num(nominal, 4),
        num(VIEW_SLIP_DEG, 4),
        num(DEFAULT_SPEED, 4)
    );
    [
        (
            PlotKind::LateralForce,
            "plot-lateral-force",
            "Lateral force and aligning moment against slip angle",
            format!(
                "F2 and M3 against ε from {a}° to {b}° (step {s}°) at P = {} N ({theory}), \
                 solid; the stretched-string model of the same tyre dashed \
                 (`tyre plot lateral-force`).",
                loads.join(", ")
            ),
        ),
        (
            PlotKind::Load,
            "plot-load",
            "Contact length, deflection and vertical stiffness against load",
            format!(
                "{} loads from {} to {} N ({from} to {to} times the nominal load, evenly \
                 spaced), ε = 0 ({theory}); loads with validity warnings shaded \
                 (`tyre plot load`).",
                defaults::LOAD_AXIS_COUNT,
                num(from * nominal, 4),
                num(to * nominal, 4)
            ),
        ),
        (
            PlotKind::TreadShape,
            "plot-tread-shape",
            "Tread shape around the circumference",
            format!(
                "U, V, W (mm) against α at {shape_point}; the contact arc shaded \
                 (`tyre plot tread-shape`)."
            ),
        ),
        (
            PlotKind::ContactTopView,
            "plot-contact-top-view",
            "Top view of the contact line",
            format!(
                "Lateral deflection of the tread ahead of, in and behind the contact at \
                 {shape_point} (`tyre plot contact-top-view`)."
            ),
        ),
    ]
    .into_iter()
    .map(|(kind, id, heading, caption)| {
        let svg = picture(&plot_args(kind, args), tyre, rolling)
            .map_err(|e| e.to_string())
            .and_then(|p| p.to_svg(None).map_err(|e| e.to_string()));
        Plot {
            id,
            heading,
            caption,
            svg,
        }
    })
    .collect()
}

/// The time history of a slip step (as `tyre plot history --scenario slip-step`).
fn simulation(args: &ReportArgs, tyre: &Tyre, rolling: &RollingTyre) -> Plot {
    let mut plot = plot_args(PlotKind::History, args);
    plot.sim = ScenarioArgs {
        scenario: Some(SIM_SCENARIO.into()),
        nodes: Some(SIM_NODES),
        duration: Some(SIM_DURATION),
        output_interval: Some(SIM_OUTPUT_INTERVAL),
        ..ScenarioArgs::default()
    };
    let svg = picture(&plot, tyre, rolling)
        .map_err(|e| e.to_string())
        .and_then(|p| p.to_svg(None).map_err(|e| e.to_string()));
    Plot {
        id: "plot-slip-step",
        heading: "Time history of a step in slip angle",
        caption: format!(
            "The wheel rolls straight at 2 m/s and 300 N; after 2 cm its slip angle is stepped \
             from 0 to 1° (over 1 mm of travel). F2 builds up over the relaxation length and \
             settles near the dashed steady state at ε = 1° (below it by the \
             discretisation error of the N = {SIM_NODES} tread nodes, with the node-passage \
             ripple); the spike of M3 at the step is the rig turning the wheel through 1° within \
             0.5 ms. `tyre plot history --scenario {SIM_SCENARIO} --nodes {SIM_NODES}`, {} s of \
             simulated time.",
            num(SIM_DURATION, 4)
        ),
        svg,
    }
}

/// How a caption names the theory of `method`.
fn method_caption(method: SteadyMethod) -> &'static str {
    match method {
        SteadyMethod::Exact => "linear theory, exact solution, problem E",
        SteadyMethod::ClosedForm => "linear theory, closed forms",
        SteadyMethod::Finite => "finite theory",
    }
}

/// The deformed tyre at the nominal load `load` (N), as GLB.
fn model(
    tyre: &Tyre,
    reading: Reading,
    rolling: &RollingTyre,
    method: SteadyMethod,
    load: f64,
) -> Result<Model, String> {
    let point = operating_point(load, VIEW_SLIP_DEG, DEFAULT_SPEED, &PointArgs::default())
        .map_err(|e| e.to_string())?;
    let state = steady::solve(rolling, &point, method).map_err(|e| e.to_string())?;
    let sidewall = Sidewall::new(tyre.geometry(), reading);
    let crate::cli::Resolution { n_phi, n_psi } = defaults::COARSE_RESOLUTION;
    let surface = mesh::deformed_sidewall(
        tyre.geometry(),
        &sidewall,
        &state,
        n_phi,
        n_psi,
        defaults::SHAPE_SCALE,
    )
    .map_err(|e| e.to_string())?;
    let glb = glb::encode(&surface).map_err(|e| format!("{e:#}"))?;
    let r = tyre.geometry().tread_radius();
    Ok(Model {
        glb,
        description: format!(
            "Default operating point: straight rolling at the nominal load P = {} N, ε = {}°, c = {} m/s, F1 = 0 \
             ({}, as `tyre shape --slip-angle-deg {}`). Displacements drawn \
             {}× enlarged (true scale in the colours: the colour bar below, from 0 to the largest, {} mm); \
             the contact arc (α1 = {}° to α2 = {}°, deflection r·d2 = {} mm) is tinted red, the \
             undeformed tyre is grey and transparent, drawn behind the deformed one. Mesh {n_phi} × {n_psi} points, {} triangles.",
            num(load, 4),
            num(VIEW_SLIP_DEG, 4),
            num(DEFAULT_SPEED, 4),
            method_caption(method),
            num(VIEW_SLIP_DEG, 4),
            num(defaults::SHAPE_SCALE, 4),
            num(
                surface.max_displacement()
                    * 1e3,
                4
            ),
            num(state.alpha1.to_degrees(), 4),
            num(state.alpha2.to_degrees(), 4),
            num(r * state.d2 * 1e3, 4),
            surface.triangles.len()
        ),
        warnings: state
            .warnings
            .iter()
            .map(warning_line)
            .collect(),
        max_displacement: surface.max_displacement(),
        min_displacement: surface
            .displacement_magnitude
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min),
    })
}

/// Runs `tyre report`.
pub fn run(args: &ReportArgs) -> Result<(), Failure> {
    let method = steady_method(&args.model, None)?;
    let mut file = output_file("--html", &args.html, &["html", "htm"])?;
    let tyre = load_tyre_with_law(&args.tyre, args.model.sidewall)?;
    let (Some(nominal), Some(loads)) = (tyre.nominal_load(), characteristics_loads(&tyre)) else {
        return Err(Failure::Usage(format!(
            "tyre `{}` has no nominal load, at which the report computes its steady states: add \
             to its tyre file a table [load] with nominal = P (N)",
            tyre.name()
        )));
    };
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    // A default load beyond the theory's hypotheses (0.25–2× nominal may reach past them) is
    // listed under the table; any other failure replaces the table by its reason.
    let mut characteristics_beyond = Vec::new();
    let mut rows = Vec::new();
    let mut failure = None;
    for &p in &loads {
        match characteristics_row(&rolling, p, method) {
            Ok(row) => rows.push(row),
            Err(e @ SteadyError::BeyondHypotheses { .. }) => {
                characteristics_beyond.push(LoadFailure::new(p, &e))
            }
            Err(e) => {
                failure.get_or_insert(e.to_string());
            }
        }
    }
    let characteristics = match failure {
        None => Ok(rows),
        Some(e) => Err(e),
    };
    // The validity limit is searched over the table's range of loads.
    let validity_search_max = loads.last().copied().unwrap_or(nominal);
    let validity_limit = validity_limit(&rolling, validity_search_max).map_err(|e| e.to_string());
    let plots = plots(args, &tyre, &rolling, method, nominal);
    let simulation = simulation(args, &tyre, &rolling);
    let model = model(&tyre, reading, &rolling, method, nominal);
    let model_line = model_line(method, tyre.sidewall_law());
    let coeffs = CoefficientReport::new(tyre, reading);
    let coeffs_json = serde_json::to_string_pretty(&tyre_output::json::coeffs::coeffs(&coeffs))?;
    let page = Page {
        coeffs: &coeffs,
        coeffs_json,
        model_line,
        characteristics,
        characteristics_beyond,
        validity_limit,
        validity_search_max,
        plots,
        simulation,
        model,
        errata: errata::parse(errata::ERRATA_MD),
    };
    let html = report::html(&page);
    file.write_all(html.as_bytes())
        .map_err(|e| Failure::write(e, &args.html))?;
    commit(file)?;

    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "wrote {} ({} kB): tyre {}, {} plots, simulation {}, 3D view {}, {} errata",
        args.html.display(),
        html.len().div_ceil(1024),
        coeffs.tyre.name(),
        page.plots.iter().filter(|p| p.svg.is_ok()).count(),
        if page.simulation.svg.is_ok() {
            SIM_SCENARIO
        } else {
            "not available"
        },
        match &page.model {
            Ok(_) => format!(
                "at P = {} N, ε = {}°",
                num(nominal, 4),
                num(VIEW_SLIP_DEG, 4)
            ),
            Err(e) => format!("not available ({e})"),
        },
        page.errata.len()
    )?;
    for p in page
        .plots
        .iter()
        .chain([&page.simulation])
        .filter(|p| p.svg.is_err())
    {
        if let Err(e) = &p.svg {
            writeln!(out, "warning: plot {} not available: {e}", p.id)?;
        }
    }
    if let Err(e) = &page.characteristics {
        writeln!(out, "warning: characteristics not available: {e}")?;
    }
    out.flush()?;
    Ok(())
}
