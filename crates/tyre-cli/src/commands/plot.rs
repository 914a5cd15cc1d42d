//! `tyre plot KIND`: computes the steady states (or runs the simulation, [`simulation`]) a
//! picture needs with the library and hands them to the drawing code in `crate::plot` (SVG or
//! PNG by `--out`'s extension).

mod simulation;

use clap::ValueEnum as _;
use tyre::steady::{self, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::stretched_string::StretchedString;
use tyre::{Reading, Tyre};

use crate::cli::{PlotArgs, PlotKind, Sweepable};
use crate::output::num;
use crate::plot::contact_top_view::TopView;
use crate::plot::lateral_force::{LateralForce, LoadCurve};
use crate::plot::load::{LoadPoint, LoadSweep};
use crate::plot::simulation::{FrequencyResponse, TimeHistories};
use crate::plot::tread_shape::TreadShapePlot;
use crate::plot::{self, Format};
use crate::Failure;

/// Loads of the lateral-force curves when `--loads` is not given, N.
pub const DEFAULT_CURVE_LOADS: [f64; 3] = [100.0, 300.0, 1000.0];
/// Slip angles of lateral-force when `--slip-range-deg` is not given, degrees.
pub const DEFAULT_SLIP_RANGE_DEG: (f64, f64, f64) = (-5.0, 5.0, 0.25);
/// Load of tread-shape and contact-top-view when `--load` is not given, N.
pub const DEFAULT_LOAD: f64 = 300.0;
/// Slip angle of tread-shape and contact-top-view when `--slip-angle-deg` is not given, deg.
pub const DEFAULT_SHAPE_SLIP_DEG: f64 = 1.0;
/// Speed of the steady plots when `--speed` is not given, m/s.
pub const DEFAULT_SPEED: f64 = 10.0;
/// Relative load step of the central difference for the vertical stiffness.
const LOAD_STEP: f64 = 1e-3;

/// The default load axis of `load`: 40 loads from 10 to 3000 N, evenly spaced on a log scale.
pub fn default_load_axis() -> Vec<f64> {
    plot::style::log_spaced(10.0, 3000.0, 40)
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
    let method = SteadyMethod::from(args.point.method);
    let name = tyre.name();
    Ok(match args.kind {
        PlotKind::History => Picture::History(simulation::history(args, tyre, rolling)?),
        PlotKind::Response => Picture::Response(simulation::response(args, tyre, rolling)?),
        PlotKind::LateralForce => {
            Picture::LateralForce(lateral_force(args, rolling, method, name)?)
        }
        PlotKind::Load => Picture::Load(load_sweep(args, rolling, method, name)?),
        PlotKind::TreadShape => {
            let state = single_state(args, rolling, method)?;
            Picture::TreadShape(tread_shape(
                &state,
                rolling.tread_radius,
                &title(name, &state),
            ))
        }
        PlotKind::ContactTopView => {
            let state = single_state(args, rolling, method)?;
            Picture::ContactTopView(top_view(&state, rolling.tread_radius, &title(name, &state)))
        }
    })
}

/// Runs `tyre plot`.
pub fn run(args: &PlotArgs) -> Result<(), Failure> {
    let format = Format::from_path(&args.out).map_err(Failure::Usage)?;
    let tyre = super::load_tyre(&args.tyre)?;
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    let size = args.size.map(|s| (s.width, s.height));
    let picture = picture(args, &tyre, &rolling)?;
    picture.render(&args.out, format, size).map_err(|e| {
        Failure::Other(anyhow::anyhow!(
            "cannot draw the picture {}: {e}",
            args.out.display()
        ))
    })
}

fn method_text(m: SteadyMethod) -> &'static str {
    match m {
        SteadyMethod::Exact => "exact, problem E",
        SteadyMethod::ClosedForm => "closed form",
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
    super::steady::operating_point(
        load,
        slip_angle_deg,
        args.speed.unwrap_or(DEFAULT_SPEED),
        &args.point,
    )
}

fn single_state(
    args: &PlotArgs,
    rolling: &RollingTyre,
    method: SteadyMethod,
) -> Result<SteadyState, Failure> {
    if args.loads.is_some() || args.slip_range_deg.is_some() {
        return Err(Failure::Usage(
            "this plot shows one steady state: give --load and --slip-angle-deg, not --loads or --slip-range-deg".into(),
        ));
    }
    let p = point(
        args,
        args.load.unwrap_or(DEFAULT_LOAD),
        args.slip_angle_deg.unwrap_or(DEFAULT_SHAPE_SLIP_DEG),
    )?;
    Ok(steady::solve(rolling, &p, method)?)
}

fn lateral_force(
    args: &PlotArgs,
    rolling: &RollingTyre,
    method: SteadyMethod,
    name: &str,
) -> Result<LateralForce, Failure> {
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
    let loads = match (&args.loads, args.load) {
        (Some(_), Some(_)) => {
            return Err(Failure::Usage(
                "give either --load or --loads, not both".into(),
            ))
        }
        (Some(l), None) => l.clone(),
        (None, Some(p)) => vec![p],
        (None, None) => DEFAULT_CURVE_LOADS.to_vec(),
    };
    if loads.is_empty() {
        return Err(Failure::Usage("--loads needs at least one load (N)".into()));
    }
    let eps = match args.slip_range_deg {
        None => {
            let (a, b, s) = DEFAULT_SLIP_RANGE_DEG;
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
        // The string uses the model's own contact half-length a at this load (ε = 0).
        let reference = steady::solve(rolling, &point(args, p, 0.0)?, method)?;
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
            let s = steady::solve(rolling, &point(args, p, e)?, method)?;
            c.outside_validity |= !s.warnings.is_empty();
            c.f2.push(s.loads.f2);
            c.m3.push(s.loads.m3);
            c.string_f2.push(cf * e.to_radians());
            c.string_m3.push(-cm * e.to_radians());
        }
        curves.push(c);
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
    rolling: &RollingTyre,
    method: SteadyMethod,
    name: &str,
) -> Result<LoadSweep, Failure> {
    if args.load.is_some() || args.slip_range_deg.is_some() {
        return Err(Failure::Usage(
            "the load plot sweeps the load: give --loads P1,P2,... (not --load or --slip-range-deg)"
                .into(),
        ));
    }
    let mut loads = args.loads.clone().unwrap_or_else(default_load_axis);
    if loads.len() < 2 {
        return Err(Failure::Usage(
            "the load plot needs at least two loads in --loads".into(),
        ));
    }
    loads.sort_by(f64::total_cmp);
    loads.dedup();
    let eps = args.slip_angle_deg.unwrap_or(0.0);
    let r = rolling.tread_radius;
    let mut points = Vec::with_capacity(loads.len());
    for &p in &loads {
        let s = steady::solve(rolling, &point(args, p, eps)?, method)?;
        let lo = steady::solve(rolling, &point(args, p * (1.0 - LOAD_STEP), eps)?, method)?;
        let hi = steady::solve(rolling, &point(args, p * (1.0 + LOAD_STEP), eps)?, method)?;
        let k = 2.0 * LOAD_STEP * p / (r * (hi.d2 - lo.d2));
        points.push(LoadPoint {
            load: p,
            contact_length_mm: s.contact_length * 1e3,
            deflection_mm: r * s.d2 * 1e3,
            vertical_stiffness_n_per_mm: k * 1e-3,
            within_validity: s.warnings.is_empty(),
        });
    }
    Ok(LoadSweep {
        title: format!(
            "{name}: contact and vertical stiffness against load, ε = {}°",
            num(eps, 4)
        ),
        points,
    })
}

/// α wrapped to (−π, π], samples sorted by it.
fn wrapped_order(state: &SteadyState) -> Vec<(f64, usize)> {
    let mut order: Vec<(f64, usize)> = state
        .shape
        .alpha
        .iter()
        .enumerate()
        .map(|(i, &a)| (tyre::geometry::wrap_angle(a), i))
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    order
}

fn tread_shape(state: &SteadyState, r: f64, title: &str) -> TreadShapePlot {
    let sh = &state.shape;
    let order = wrapped_order(state);
    let mm = |v: &[f64]| -> Vec<f64> { order.iter().map(|&(_, i)| r * v[i] * 1e3).collect() };
    TreadShapePlot {
        title: title.to_string(),
        alpha_deg: order.iter().map(|&(a, _)| a.to_degrees()).collect(),
        radial_mm: mm(&sh.radial),
        circumferential_mm: mm(&sh.circumferential),
        lateral_mm: mm(&sh.lateral),
        contact_deg: (state.alpha1.to_degrees(), state.alpha2.to_degrees()),
    }
}

fn top_view(state: &SteadyState, r: f64, title: &str) -> TopView {
    let sh = &state.shape;
    let mut v = TopView {
        title: title.to_string(),
        x_mm: Vec::new(),
        y_mm: Vec::new(),
        in_contact: Vec::new(),
        slip_angle_deg: state.operating_point.slip_angle.to_degrees(),
        radius_mm: r * 1e3,
    };
    for (a, i) in wrapped_order(state) {
        if a.cos() <= 0.0 {
            continue; // upper half of the wheel: not part of the picture
        }
        let (u, vv, w) = (sh.radial[i], sh.circumferential[i], sh.lateral[i]);
        v.x_mm
            .push((-r * a.sin() * (1.0 + u) - r * vv * a.cos()) * 1e3);
        v.y_mm.push(r * w * 1e3);
        v.in_contact.push(sh.in_contact[i]);
    }
    v
}
