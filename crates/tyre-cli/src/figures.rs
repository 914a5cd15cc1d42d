//! The data of the pictures of `tyre plot` (and of the report page): the steady states, load
//! sweeps and simulations a picture needs, computed with the library and put into the figure
//! types of [`tyre_output::plot`].
//!
//! * `lateral-force`, `load`, `tread-shape`, `contact-top-view`: steady states in the theory of
//!   `--theory` / `--method`, by default at the tyre's nominal load or over 0.25–2 times it.
//! * `history`: F₂, M₃ and the contact edges of every run; dashed, the steady state
//!   ([`steady::solve`], in the theory of `--theory`) at the run's final inputs when they are
//!   held at the end of the run ([`final_point`]).
//! * `response`: the fitted gain `|F₂/ε| / C_Fα` and phase of every sine run against its
//!   frequency; dashed, the first-order relaxation model `1/(1 + iωσ_F/c)` with
//!   `σ_F = σ + a` and the stretched string's response ([`StretchedString::frequency_response`]
//!   at the wave number `k = 2πf/c`), both with the steady contact half-length `a` at the mean
//!   load of the fits.

use std::f64::consts::TAU;

use clap::ValueEnum as _;
use tyre::dynamics::final_point;
use tyre::steady::{
    self, load_span, OperatingPoint, RollingTyre, SteadyError, SteadyMethod, SteadyState,
    DEFAULT_SPEED,
};
use tyre::stretched_string::StretchedString;
use tyre::Tyre;
use tyre_output::plot::contact_top_view::TopView;
use tyre_output::plot::lateral_force::{LateralForce, LoadCurve};
use tyre_output::plot::load::{LoadPoint, LoadSweep};
use tyre_output::plot::simulation::{
    gain_and_phase, FrequencyResponse, FrequencySeries, RelaxationModel, SteadyReference,
    TimeHistories, TimeHistory, RELAXATION_SAMPLES,
};
use tyre_output::plot::style::log_spaced;
use tyre_output::plot::tread_shape::TreadShapePlot;
use tyre_output::plot::{self, Format};
use tyre_output::text::num;

use crate::cli::{PlotArgs, PlotKind, Sweepable};
use crate::defaults;
use crate::error::Failure;
use crate::inputs::{nominal_load, operating_point, run_simulation, scenario_of, steady_method};

/// The default load axis of `load` for a tyre of nominal load `nominal` (N):
/// [`defaults::LOAD_AXIS_COUNT`] loads over [`steady::LOAD_SPAN`] times it.
pub fn default_load_axis(nominal: f64) -> Vec<f64> {
    load_span(nominal, defaults::LOAD_AXIS_COUNT)
}

/// The default loads of the `lateral-force` curves for a tyre of nominal load `nominal` (N).
pub fn default_curve_loads(nominal: f64) -> Vec<f64> {
    defaults::CURVE_LOAD_FRACTIONS
        .iter()
        .map(|k| k * nominal)
        .collect()
}

/// One picture of `tyre plot`, computed and ready to draw.
pub enum Picture {
    /// `lateral-force`.
    LateralForce(LateralForce),
    /// `load`.
    Load(LoadSweep),
    /// `tread-shape`.
    TreadShape(TreadShapePlot),
    /// `contact-top-view`.
    ContactTopView(TopView),
    /// `history`.
    History(TimeHistories),
    /// `response`.
    Response(FrequencyResponse),
}

impl Picture {
    /// Draws the picture into `path` as `format`, `size` pixels (default: its own).
    pub fn render(
        &self,
        path: &std::path::Path,
        format: Format,
        size: Option<(u32, u32)>,
    ) -> Result<(), plot::PlotError> {
        match self {
            Picture::LateralForce(f) => plot::render(f, path, format, size),
            Picture::Load(f) => plot::render(f, path, format, size),
            Picture::TreadShape(f) => plot::render(f, path, format, size),
            Picture::ContactTopView(f) => plot::render(f, path, format, size),
            Picture::History(f) => plot::render(f, path, format, size),
            Picture::Response(f) => plot::render(f, path, format, size),
        }
    }

    /// Draws the picture as an SVG string, `size` pixels (default: its own).
    pub fn to_svg(&self, size: Option<(u32, u32)>) -> Result<String, plot::PlotError> {
        match self {
            Picture::LateralForce(f) => plot::render_svg(f, size),
            Picture::Load(f) => plot::render_svg(f, size),
            Picture::TreadShape(f) => plot::render_svg(f, size),
            Picture::ContactTopView(f) => plot::render_svg(f, size),
            Picture::History(f) => plot::render_svg(f, size),
            Picture::Response(f) => plot::render_svg(f, size),
        }
    }
}

/// Whether `kind` is drawn from a simulation (`--scenario`) rather than steady states.
fn is_simulation(kind: PlotKind) -> bool {
    matches!(kind, PlotKind::History | PlotKind::Response)
}

/// Rejects the inputs that belong to the other family of plots: the scenario flags on a
/// steady plot, the operating-point flags on a simulation plot (the scenario sets its inputs).
fn check_inputs(args: &PlotArgs) -> Result<(), Failure> {
    let kind = args
        .kind
        .to_possible_value()
        .map_or_else(String::new, |v| v.get_name().to_string());
    if is_simulation(args.kind) {
        let steady_flags: Vec<&str> = [
            ("--load", args.load.is_some()),
            ("--loads", args.loads.is_some()),
            ("--slip-angle-deg", args.slip_angle_deg.is_some()),
            ("--slip-range-deg", args.slip_range_deg.is_some()),
            ("--speed", args.speed.is_some()),
            ("--path-radius", args.point.path_radius.is_some()),
            ("--lateral-force", args.point.lateral_force.is_some()),
        ]
        .into_iter()
        .filter_map(|(f, given)| given.then_some(f))
        .collect();
        if !steady_flags.is_empty() {
            return Err(Failure::Usage(format!(
                "{kind} draws a simulation, whose inputs come from the scenario: {} cannot be \
                 used with it (change the inputs in a scenario file, see `tyre simulate`)",
                steady_flags.join(", ")
            )));
        }
    } else {
        let given = args.sim.given();
        if !given.is_empty() {
            return Err(Failure::Usage(format!(
                "{} can only be used with the simulation plots `history` and `response`, not \
                 with {kind}",
                given.join(", ")
            )));
        }
    }
    Ok(())
}

/// Computes the picture `args.kind` of `tyre` (rolling as `rolling`) from the other inputs of
/// `args` (`args.out` and `args.size` are not used).
pub fn picture(args: &PlotArgs, tyre: &Tyre, rolling: &RollingTyre) -> Result<Picture, Failure> {
    check_inputs(args)?;
    let method = steady_method(&args.point.model, args.point.method)?;
    let name = tyre.name();
    Ok(match args.kind {
        PlotKind::History => Picture::History(history(args, tyre, rolling, method)?),
        PlotKind::Response => Picture::Response(response(args, tyre, rolling, method)?),
        PlotKind::LateralForce => {
            Picture::LateralForce(lateral_force(args, tyre, rolling, method)?)
        }
        PlotKind::Load => Picture::Load(load_sweep(args, tyre, rolling, method)?),
        PlotKind::TreadShape => {
            let state = single_state(args, tyre, rolling, method)?;
            Picture::TreadShape(TreadShapePlot::of_state(
                &state,
                rolling.tread_radius,
                &title(name, &state),
            ))
        }
        PlotKind::ContactTopView => {
            let state = single_state(args, tyre, rolling, method)?;
            Picture::ContactTopView(TopView::of_state(
                &state,
                rolling.tread_radius,
                &title(name, &state),
            ))
        }
    })
}

fn method_text(m: SteadyMethod) -> &'static str {
    match m {
        SteadyMethod::Exact => "exact, problem E",
        SteadyMethod::ClosedForm => "closed form",
        SteadyMethod::Finite => "finite deformation",
    }
}

/// `tyre: NAME — P = …, ε = …, c = …` for one state.
fn title(name: &str, s: &SteadyState) -> String {
    let op = &s.operating_point;
    let mut t = format!(
        "{name}: P = {} N, ε = {}°, c = {} m/s",
        num(op.load, 4),
        num(op.slip_angle.to_degrees(), 4),
        num(op.speed, 4)
    );
    if op.longitudinal_force != 0.0 {
        t.push_str(&format!(", F₁ = {} N", num(op.longitudinal_force, 4)));
    }
    if let Some(r) = op.path_radius {
        t.push_str(&format!(", circle R = {} m", num(r, 4)));
    }
    if !s.warnings.is_empty() {
        t.push_str(" (outside linear validity)");
    }
    t
}

fn point(args: &PlotArgs, load: f64, slip_angle_deg: f64) -> Result<OperatingPoint, Failure> {
    operating_point(
        load,
        slip_angle_deg,
        args.speed.unwrap_or(DEFAULT_SPEED),
        &args.point,
    )
}

fn single_state(
    args: &PlotArgs,
    tyre: &Tyre,
    rolling: &RollingTyre,
    method: SteadyMethod,
) -> Result<SteadyState, Failure> {
    if args.loads.is_some() || args.slip_range_deg.is_some() {
        return Err(Failure::Usage(
            "this plot shows one steady state: give --load and --slip-angle-deg, not --loads or --slip-range-deg".into(),
        ));
    }
    let load = match args.load {
        Some(p) => p,
        None => nominal_load(tyre, "--load")?,
    };
    let p = point(
        args,
        load,
        args.slip_angle_deg
            .unwrap_or(defaults::SHAPE_SLIP_ANGLE_DEG),
    )?;
    Ok(steady::solve(rolling, &p, method)?)
}

fn lateral_force(
    args: &PlotArgs,
    tyre: &Tyre,
    rolling: &RollingTyre,
    method: SteadyMethod,
) -> Result<LateralForce, Failure> {
    let name = tyre.name();
    if args.slip_angle_deg.is_some() {
        return Err(Failure::Usage(
            "lateral-force sweeps the slip angle: give --slip-range-deg START:STOP:STEP instead of --slip-angle-deg".into(),
        ));
    }
    if args.point.path_radius.is_some() {
        return Err(Failure::Usage(
            "lateral-force is drawn for straight rolling: --path-radius does not apply".into(),
        ));
    }
    let defaulted = args.loads.is_none() && args.load.is_none();
    let loads = match (&args.loads, args.load) {
        (Some(_), Some(_)) => {
            return Err(Failure::Usage(
                "give either --load or --loads, not both".into(),
            ))
        }
        (Some(l), None) => l.clone(),
        (None, Some(p)) => vec![p],
        (None, None) => default_curve_loads(nominal_load(tyre, "--loads")?),
    };
    if loads.is_empty() {
        return Err(Failure::Usage("--loads needs at least one load (N)".into()));
    }
    let eps = match args.slip_range_deg {
        None => {
            let (a, b, s) = defaults::SLIP_RANGE_DEG;
            Sweepable::Range {
                start: a,
                stop: b,
                step: s,
            }
            .values()
        }
        Some(r @ Sweepable::Range { .. }) => r.values(),
        Some(Sweepable::Fixed(x)) => {
            return Err(Failure::Usage(format!(
                "--slip-range-deg {x} is a single value: give START:STOP:STEP"
            )))
        }
    };
    if eps.len() < 2 || eps.len() > 100_000 {
        return Err(Failure::Usage(format!(
            "--slip-range-deg gives {} slip angles: a plot needs from 2 to 100000",
            eps.len()
        )));
    }
    let mut curves = Vec::new();
    for &p in &loads {
        // The string uses the model's own contact half-length a at this load (ε = 0). A default
        // load beyond the theory's hypotheses (0.25–2× nominal may reach past them) is left out
        // with a note; a load the user asked for is an error.
        let reference = match steady::solve(rolling, &point(args, p, 0.0)?, method) {
            Err(e @ SteadyError::BeyondHypotheses { .. }) if defaulted => {
                eprintln!("note: the curve at P = {} N is not drawn: {e}", num(p, 6));
                continue;
            }
            other => other?,
        };
        let string =
            StretchedString::of_tyre(rolling, 0.5 * reference.contact_length).map_err(|e| {
                Failure::Other(anyhow::Error::new(e).context("the stretched string of this tyre"))
            })?;
        let (cf, cm) = (string.cornering_stiffness(), string.aligning_stiffness());
        let mut c = LoadCurve {
            load: p,
            slip_angle_deg: eps.clone(),
            f2: Vec::with_capacity(eps.len()),
            m3: Vec::with_capacity(eps.len()),
            string_f2: Vec::with_capacity(eps.len()),
            string_m3: Vec::with_capacity(eps.len()),
            outside_validity: !reference.warnings.is_empty(),
        };
        for &e in &eps {
            // A slip angle beyond the theory's hypotheses leaves a gap in the curve.
            match steady::solve(rolling, &point(args, p, e)?, method) {
                Ok(s) => {
                    c.outside_validity |= !s.warnings.is_empty();
                    c.f2.push(s.loads.f2);
                    c.m3.push(s.loads.m3);
                }
                Err(SteadyError::BeyondHypotheses { .. }) => {
                    c.outside_validity = true;
                    c.f2.push(f64::NAN);
                    c.m3.push(f64::NAN);
                }
                Err(e) => return Err(e.into()),
            }
            c.string_f2.push(cf * e.to_radians());
            c.string_m3.push(-cm * e.to_radians());
        }
        curves.push(c);
    }
    if curves.is_empty() {
        return Err(Failure::Usage(format!(
            "no load of {} N lies within the theory's hypotheses",
            loads
                .iter()
                .map(|p| num(*p, 6))
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    Ok(LateralForce {
        title: format!(
            "{name}: lateral force and aligning moment, c = {} m/s",
            num(args.speed.unwrap_or(DEFAULT_SPEED), 4)
        ),
        method: method_text(method).to_string(),
        curves,
    })
}

fn load_sweep(
    args: &PlotArgs,
    tyre: &Tyre,
    rolling: &RollingTyre,
    method: SteadyMethod,
) -> Result<LoadSweep, Failure> {
    let name = tyre.name();
    if args.load.is_some() || args.slip_range_deg.is_some() {
        return Err(Failure::Usage(
            "the load plot sweeps the load: give --loads P1,P2,... (not --load or --slip-range-deg)"
                .into(),
        ));
    }
    let mut loads = match &args.loads {
        Some(loads) => loads.clone(),
        None => default_load_axis(nominal_load(tyre, "--loads")?),
    };
    if loads.len() < 2 {
        return Err(Failure::Usage(
            "the load plot needs at least two loads in --loads".into(),
        ));
    }
    loads.sort_by(f64::total_cmp);
    loads.dedup();
    let eps = args.slip_angle_deg.unwrap_or(defaults::SLIP_ANGLE_DEG);
    let template = point(args, loads[0], eps)?;
    // The default axis (0.25–2× nominal) may reach past the theory's hypotheses: it ends at the
    // last load the theory describes, with a note.
    if args.loads.is_none() {
        while let Some(&top) = loads.last() {
            match steady::solve(
                rolling,
                &OperatingPoint {
                    load: top,
                    ..template
                },
                method,
            ) {
                Err(e @ SteadyError::BeyondHypotheses { .. }) if loads.len() > 2 => {
                    eprintln!("note: the load axis ends below P = {} N: {e}", num(top, 6));
                    loads.pop();
                }
                _ => break,
            }
        }
    }
    let points = steady::load_sweep(rolling, &template, &loads, method)?
        .iter()
        .map(LoadPoint::from)
        .collect();
    Ok(LoadSweep {
        title: format!(
            "{name}: contact and vertical stiffness against load, ε = {}°",
            num(eps, 4)
        ),
        points,
    })
}

/// `tyre plot history`; the steady reference by `method`.
fn history(
    args: &PlotArgs,
    tyre: &Tyre,
    rolling: &RollingTyre,
    method: SteadyMethod,
) -> Result<TimeHistories, Failure> {
    let scenario = scenario_of(&args.sim)?;
    let sim = run_simulation(rolling, tyre.mass(), &scenario, &args.sim, None)?;
    let steady = match final_point(&scenario, sim.duration) {
        Some(point) => match steady::solve(rolling, &point, method) {
            Ok(state) => Some(SteadyReference::from(&state)),
            Err(e) => {
                eprintln!("warning: no steady reference at the final inputs: {e}");
                None
            }
        },
        None => None,
    };
    Ok(TimeHistories {
        title: format!(
            "{}: simulation `{}`, N = {}, c_E = {} N·s/(m·rad)",
            tyre.name(),
            scenario.name(),
            sim.nodes,
            num(sim.damping, 4)
        ),
        runs: sim
            .runs
            .iter()
            .map(|r| TimeHistory::of_run(r, steady))
            .collect(),
    })
}

/// `tyre plot response`, the models' contact half-length from the steady state by `method`.
/// Exit status 2 (before any simulation) when the scenario has no sinusoidal steer.
fn response(
    args: &PlotArgs,
    tyre: &Tyre,
    rolling: &RollingTyre,
    method: SteadyMethod,
) -> Result<FrequencyResponse, Failure> {
    let scenario = scenario_of(&args.sim)?;
    if scenario.run_frequencies().iter().all(Option::is_none) {
        return Err(Failure::Usage(format!(
            "response needs a sinusoidal steer, and scenario `{}` has none: use --scenario \
             sine-steer, or a scenario file with slip_angle_deg = {{ amplitude_deg = A, \
             frequency_hz = [F, …] }} (or wavelength_m = [λ, …]) in [rig]",
            scenario.name()
        )));
    }
    let sim = run_simulation(rolling, tyre.mass(), &scenario, &args.sim, None)?;
    let points = sim.frequency_response().ok_or_else(|| {
        Failure::Other(anyhow::anyhow!(
            "scenario `{}` gave no frequency response",
            scenario.name()
        ))
    })?;

    // The models at the mean load of the fits and the rig's speed.
    let load = points.iter().map(|p| p.load).sum::<f64>() / points.len() as f64;
    let speed = match scenario.rig() {
        Some(rig) if rig.speed.is_constant() => rig.speed.value(0.0),
        _ => {
            let all = sim.runs.iter().flat_map(|r| &r.samples);
            all.clone().map(|s| s.speed).sum::<f64>() / all.count().max(1) as f64
        }
    };
    let mut point = OperatingPoint::straight(load, 0.0);
    point.speed = speed;
    let state = steady::solve(rolling, &point, method)?;
    let half_length = 0.5 * state.contact_length;
    let string = StretchedString::of_tyre(rolling, half_length).map_err(|e| {
        Failure::Other(anyhow::Error::new(e).context("the stretched string of this tyre"))
    })?;

    // The string over the simulated frequencies (a decade around a single one).
    let (lo, hi) = points.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
        (lo.min(p.frequency), hi.max(p.frequency))
    });
    let (lo, hi) = if hi > lo * (1.0 + 1e-9) {
        (lo, hi)
    } else {
        (lo / 3.0, hi * 3.0)
    };
    let frequency_hz = log_spaced(lo, hi, RELAXATION_SAMPLES);
    let (gain, phase_deg) = frequency_hz
        .iter()
        .map(|&f| gain_and_phase(string.frequency_response(TAU * f / speed), 1.0))
        .unzip();
    let amplitude = points[0].slip_amplitude.to_degrees();
    Ok(FrequencyResponse {
        title: format!(
            "{}: F₂ response to a sinusoidal steer, `{}`, P = {} N, c = {} m/s",
            tyre.name(),
            scenario.name(),
            num(load, 4),
            num(speed, 4)
        ),
        runs: vec![FrequencySeries {
            label: format!(
                "simulation, N = {}, |ε| = {}° ({} runs)",
                sim.nodes,
                num(amplitude, 3),
                points.len()
            ),
            frequency_hz: points.iter().map(|p| p.frequency).collect(),
            gain: points.iter().map(|p| p.gain_ratio).collect(),
            phase_deg: points.iter().map(|p| p.phase_deg).collect(),
        }],
        relaxation: Some(RelaxationModel {
            length: string.first_order_relaxation_length(),
            speed,
        }),
        references: vec![FrequencySeries {
            label: format!(
                "stretched string, σ = {} mm, a = {} mm",
                num(1e3 * string.relaxation_length, 4),
                num(1e3 * half_length, 4)
            ),
            frequency_hz,
            gain,
            phase_deg,
        }],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_spacing_hits_both_ends() {
        let f = log_spaced(0.5, 4.0, 4);
        for (a, b) in f.iter().zip([0.5, 1.0, 2.0, 4.0]) {
            assert!((a / b - 1.0).abs() < 1e-12);
        }
    }
}
