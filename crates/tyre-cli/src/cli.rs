//! Command-line definitions (clap derive only; no behaviour here).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};
use tyre::steady::{
    SteadyMethod, Theory, CHARACTERISTICS_LOAD_COUNT, DEFAULT_METHOD, DEFAULT_SPEED, LOAD_SPAN,
};
use tyre::SidewallLaw;
use tyre_output::text::{num, value as quote};

use crate::defaults;

/// Coefficients and derived quantities of the Vil'ke–Dvornikov pneumatic-tyre model.
///
/// With no subcommand, `tyre` behaves like `tyre coeffs`: it prints the potential-energy
/// coefficients n0, n1, n2, n3, n12 (N·m) of the built-in `passenger` tyre and what follows
/// from them (tread tension, foundation stiffnesses, relaxation length, free-arc roots,
/// stability), then the steady-rolling characteristics at the tyre's nominal load (its `[load]
/// nominal`). All quantities are SI; angles on the command line are in degrees.
#[derive(Debug, Parser)]
#[command(name = "tyre", version, args_conflicts_with_subcommands = true)]
pub struct Cli {
    /// What to do (default: `coeffs`).
    #[command(subcommand)]
    pub command: Option<Command>,

    /// Options of the default `coeffs` command.
    #[command(flatten)]
    pub coeffs: CoeffsArgs,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Coefficients n0..n12 (N·m) and derived quantities of one tyre.
    Coeffs(CoeffsArgs),
    /// List the built-in tyre presets.
    Presets(PresetsArgs),
    /// Steady rolling at one operating point: contact, deformation, forces and moments.
    Steady(SteadyArgs),
    /// Steady states over a range of slip angles, loads or speeds, as CSV.
    Sweep(SweepArgs),
    /// Cornering and aligning stiffness, trail, relaxation length, contact length and vertical
    /// stiffness against load.
    Characteristics(CharacteristicsArgs),
    /// The deformed sidewall in 3D at one operating point, as VTK XML (.vtu, ParaView) or
    /// binary glTF (.glb, any glTF viewer or browser).
    Shape(ShapeArgs),
    /// Pictures (SVG or PNG): F2 and M3 against slip angle, contact and stiffness against
    /// load, the tread shape around the wheel, the top view of the contact; the time histories
    /// and the frequency response of a simulation.
    Plot(PlotArgs),
    /// One self-contained HTML page: parameters, coefficients, characteristics, the plots, the
    /// errata summary and an interactive 3D view of the deformed tyre.
    Report(ReportArgs),
    /// Time-domain simulation of a scenario (built-in or TOML file): time histories of the hub,
    /// the loads and the contact edges as CSV; the deformed tyre over time as a ParaView series.
    Simulate(SimulateArgs),
}

/// Which tyre, and which reading of (1.12): shared by every command that needs a tyre.
#[derive(Debug, Args, Clone)]
pub struct TyreArgs {
    /// Read the tyre from this TOML tyre file (format: `tyre::params` docs, or `crates/tyre/presets/*.toml`).
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    pub tyre: Option<PathBuf>,

    /// Use a built-in preset (see `tyre presets`); default `passenger`.
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,

    /// Reading of the second-order normal correction (1.12): `consistent` (derived, default) or
    /// `printed` (as printed in the paper; unstable, for comparison only).
    #[arg(long, value_enum, default_value_t = ReadingArg::Consistent)]
    pub reading: ReadingArg,
}

/// Options of `tyre coeffs`.
#[derive(Debug, Args, Clone)]
pub struct CoeffsArgs {
    /// The tyre.
    #[command(flatten)]
    pub tyre: TyreArgs,

    /// Print one JSON object instead of a table (members documented in docs/cli-json.md).
    #[arg(long)]
    pub json: bool,
}

/// Everything of the operating point except the three sweepable inputs (load, slip angle,
/// speed): shared by `tyre steady` and `tyre sweep`.
#[derive(Debug, Args, Clone)]
pub struct PointArgs {
    /// Longitudinal force F1 applied to the disc along its heading, N (paper's sign, (2.8)).
    #[arg(
        long,
        value_name = "F1",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub longitudinal_force: f64,

    /// Radius R of a circular path, m (positive: centre of the turn on the +x2, axle, side).
    /// Without it: straight rolling.
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    pub path_radius: Option<f64>,

    /// Rolling direction (backward swaps which contact edge is leading).
    #[arg(long, value_enum, default_value_t = DirectionArg::Forward)]
    pub direction: DirectionArg,

    /// Lateral closure: `leading-edge` (no lateral kink where the tread enters the contact;
    /// F2 is an output) or `paper` (F2 is the input --lateral-force; d3 resp. δ1 is the output).
    #[arg(long, value_enum, default_value_t = ClosureArg::LeadingEdge)]
    pub closure: ClosureArg,

    /// Lateral force F2 applied to the disc, N: the input of `--closure paper` (required there,
    /// rejected otherwise).
    #[arg(
        long,
        value_name = "F2",
        allow_hyphen_values = true,
        required_if_eq("closure", "paper")
    )]
    pub lateral_force: Option<f64>,

    /// Method of the linear theory (giving it selects the linear theory).
    #[arg(long, value_enum, help = method_help())]
    pub method: Option<MethodArg>,

    /// The theory and the sidewall law.
    #[command(flatten)]
    pub model: ModelArgs,
}

/// The theory of the steady states and the tyre's sidewall law: shared by every command that
/// computes steady states.
#[derive(Debug, Args, Clone, Default)]
pub struct ModelArgs {
    /// Theory of the steady states.
    #[arg(long, value_enum, help = theory_help())]
    pub theory: Option<TheoryArg>,

    /// Sidewall law of the finite theory (and of the simulator).
    #[arg(long, value_enum, help = sidewall_help())]
    pub sidewall: Option<SidewallArg>,
}

/// The theory of [`DEFAULT_METHOD`], as `--theory` names it.
pub fn default_theory() -> TheoryArg {
    match DEFAULT_METHOD.theory() {
        Theory::Linear => TheoryArg::Linear,
        Theory::Finite => TheoryArg::Finite,
    }
}

/// The method of the linear theory when `--method` is not given: [`DEFAULT_METHOD`] if it is
/// linear, else the exact solution.
pub fn default_linear_method() -> MethodArg {
    match DEFAULT_METHOD {
        SteadyMethod::ClosedForm => MethodArg::ClosedForm,
        _ => MethodArg::Exact,
    }
}

/// The name clap gives a value of a `ValueEnum`.
fn name_of(value: impl ValueEnum) -> String {
    value
        .to_possible_value()
        .map_or_else(String::new, |v| v.get_name().to_string())
}

fn theory_help() -> String {
    format!(
        "Theory of the steady states: `finite` (finite deformations: an exactly inextensible \
         tread, exact contact, the sidewall law of --sidewall; D6) or `linear` (the paper's \
         linearised theory; --method chooses its method) [default: {}]",
        name_of(default_theory())
    )
}

fn method_help() -> String {
    format!(
        "Method of the linear theory: `exact` (the exact solution of the linearised problem, \
         D3.10) or `closed-form` (the paper's corrected first-order results); giving it selects \
         the linear theory, and it cannot be combined with --theory finite [default: {}]",
        name_of(default_linear_method())
    )
}

fn sidewall_help() -> String {
    format!(
        "Sidewall law of the finite theory and the simulator: `quadratic` (the paper's \
         second-order law (1.13)) or `exact-arcs` (the pressure's work with exact circular \
         half-fibres); overrides the tyre file's [model] sidewall [default: the file's, else {}]",
        SidewallLaw::default().name()
    )
}

impl Default for PointArgs {
    /// The command line's defaults (the `default_value_t`s above).
    fn default() -> Self {
        #[derive(Parser)]
        struct Defaults {
            #[command(flatten)]
            point: PointArgs,
        }
        Defaults::parse_from(["tyre"]).point
    }
}

/// The steady operating point shared by `tyre steady` and `tyre shape`.
#[derive(Debug, Args, Clone)]
pub struct SteadyPointArgs {
    /// Vertical load P on the disc, N (> 0) [default: the tyre's nominal load, its `[load]
    /// nominal`].
    #[arg(long, value_name = "P", allow_hyphen_values = true)]
    pub load: Option<f64>,

    /// Slip angle ε between the wheel plane and the velocity of the centre, degrees (straight
    /// rolling).
    #[arg(
        long = "slip-angle-deg",
        value_name = "DEG",
        default_value_t = defaults::SLIP_ANGLE_DEG,
        allow_hyphen_values = true
    )]
    pub slip_angle_deg: f64,

    /// Speed c of the wheel centre, m/s (≥ 0).
    #[arg(
        long,
        value_name = "V",
        default_value_t = DEFAULT_SPEED,
        allow_hyphen_values = true
    )]
    pub speed: f64,

    /// The rest of the operating point.
    #[command(flatten)]
    pub point: PointArgs,
}

/// Options of `tyre steady`.
#[derive(Debug, Args, Clone)]
pub struct SteadyArgs {
    /// The tyre.
    #[command(flatten)]
    pub tyre: TyreArgs,

    /// The operating point.
    #[command(flatten)]
    pub state: SteadyPointArgs,

    /// Print one JSON object instead of a table (keys in the README).
    #[arg(long)]
    pub json: bool,
}

/// A sweep input: one value, or a range `START:STOP:STEP` (both ends included).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sweepable {
    /// A fixed value.
    Fixed(f64),
    /// `START:STOP:STEP`.
    Range {
        /// First value.
        start: f64,
        /// Last value (included when reached within rounding).
        stop: f64,
        /// Increment (its sign must go from START towards STOP).
        step: f64,
    },
}

impl Sweepable {
    /// The values, in order.
    pub fn values(&self) -> Vec<f64> {
        (0..self.count()).map(|i| self.value(i)).collect()
    }

    /// The number of values.
    pub fn count(&self) -> usize {
        match *self {
            Sweepable::Fixed(_) => 1,
            Sweepable::Range { start, stop, step } => range_len(start, stop, step),
        }
    }

    /// The `i`-th value (`i < count()`).
    pub fn value(&self, i: usize) -> f64 {
        match *self {
            Sweepable::Fixed(x) => x,
            Sweepable::Range { start, step, .. } => start + i as f64 * step,
        }
    }

    /// Whether this is a range.
    pub fn is_range(&self) -> bool {
        matches!(self, Sweepable::Range { .. })
    }
}

fn range_len(start: f64, stop: f64, step: f64) -> usize {
    // Tolerance so that `0:1:0.1` includes 1.
    ((stop - start) / step + 1e-9).floor() as usize + 1
}

/// Parses `X` or `START:STOP:STEP` (clap value parser).
pub fn parse_sweepable(s: &str) -> Result<Sweepable, String> {
    let number = |part: &str, what: &str| -> Result<f64, String> {
        let x: f64 = part.trim().parse().map_err(|_| {
            format!("{what} `{part}` is not a number (expected X or START:STOP:STEP)")
        })?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(format!("{what} `{part}` is not finite"))
        }
    };
    let parts: Vec<&str> = s.split(':').collect();
    match parts.as_slice() {
        [x] => Ok(Sweepable::Fixed(number(x, "value")?)),
        [a, b, c] => {
            let (start, stop, step) = (number(a, "START")?, number(b, "STOP")?, number(c, "STEP")?);
            if step == 0.0 {
                return Err("STEP must not be 0 (expected START:STOP:STEP)".into());
            }
            if (stop - start) * step < 0.0 {
                return Err(format!(
                    "STEP {} goes away from STOP {} (START {}); use a STEP of the other sign",
                    quote(step),
                    quote(stop),
                    quote(start)
                ));
            }
            let n = ((stop - start) / step).abs().floor() + 1.0;
            if n > defaults::MAX_SWEEP_POINTS as f64 {
                return Err(format!(
                    "the range has {} points (about {} s of computing at {} ms a point); the \
                     limit is {} points (about {} s): use a larger STEP",
                    num(n, 3),
                    num(n * defaults::SWEEP_SECONDS_PER_POINT, 2),
                    num(defaults::SWEEP_SECONDS_PER_POINT * 1e3, 2),
                    defaults::MAX_SWEEP_POINTS,
                    num(
                        defaults::MAX_SWEEP_POINTS as f64 * defaults::SWEEP_SECONDS_PER_POINT,
                        2
                    )
                ));
            }
            Ok(Sweepable::Range { start, stop, step })
        }
        _ => Err(format!(
            "`{s}` is neither a number nor a range START:STOP:STEP (three numbers separated by `:`)"
        )),
    }
}

/// Options of `tyre sweep`.
#[derive(Debug, Args, Clone)]
pub struct SweepArgs {
    /// The tyre.
    #[command(flatten)]
    pub tyre: TyreArgs,

    /// Slip angle ε, degrees: a value, or the swept range START:STOP:STEP.
    #[arg(
        long = "slip-angle-deg",
        help = format!(
            "Slip angle ε, degrees: a value, or the swept range START:STOP:STEP [default: {}]",
            num(defaults::SLIP_ANGLE_DEG, 6)
        ),
        value_name = "DEG|START:STOP:STEP",
        value_parser = parse_sweepable,
        allow_hyphen_values = true
    )]
    pub slip_angle_deg: Option<Sweepable>,

    /// Vertical load P, N: a value, or the swept range START:STOP:STEP.
    #[arg(
        long,
        value_name = "P|START:STOP:STEP",
        value_parser = parse_sweepable,
        allow_hyphen_values = true
    )]
    pub load: Sweepable,

    /// Speed c, m/s: a value, or the swept range START:STOP:STEP.
    #[arg(
        long,
        help = format!(
            "Speed c, m/s: a value, or the swept range START:STOP:STEP [default: {}]",
            num(DEFAULT_SPEED, 6)
        ),
        value_name = "V|START:STOP:STEP",
        value_parser = parse_sweepable,
        allow_hyphen_values = true
    )]
    pub speed: Option<Sweepable>,

    /// The rest of the operating point (as in `tyre steady`).
    #[command(flatten)]
    pub point: PointArgs,

    /// Write the CSV to this file instead of standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

/// Options of `tyre characteristics`.
#[derive(Debug, Args, Clone)]
pub struct CharacteristicsArgs {
    /// The tyre.
    #[command(flatten)]
    pub tyre: TyreArgs,

    /// Loads P, N, comma-separated (default: a span around the tyre's nominal load).
    #[arg(
        long,
        help = format!(
            "Loads P, N, comma-separated [default: {} loads from {} to {} times the tyre's \
             nominal load, its `[load] nominal`, evenly spaced]",
            CHARACTERISTICS_LOAD_COUNT, LOAD_SPAN.0, LOAD_SPAN.1
        ),
        value_name = "P1,P2,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub loads: Option<Vec<f64>>,

    /// The theory and the sidewall law.
    #[command(flatten)]
    pub model: ModelArgs,

    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// What `tyre plot` draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PlotKind {
    /// F₂ and M₃ against the slip angle for several loads (`--loads`, `--slip-range-deg`),
    /// with the stretched-string lines dashed.
    LateralForce,
    /// Contact length, deflection r·d₂ and vertical stiffness against load (`--loads`), the
    /// loads outside the linear validity shaded.
    Load,
    /// U, V, W against α around the whole circumference, contact arc shaded.
    TreadShape,
    /// Top view of the contact line and the lateral deflection of the tread.
    ContactTopView,
    /// Time histories of a simulation (`--scenario`): F₂, M₃ and the contact edges, one line
    /// per run, the steady state at the final inputs dashed.
    History,
    /// Frequency response of a sinusoidal steer (`--scenario`): gain and phase of F₂ against
    /// the steer frequency, with the first-order relaxation model and the stretched string.
    Response,
}

/// A picture size `WIDTHxHEIGHT` in pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PlotSize {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
}

/// Parses `WIDTHxHEIGHT` (clap value parser).
pub fn parse_plot_size(s: &str) -> Result<PlotSize, String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}` is not WIDTHxHEIGHT (e.g. 900x700)"))?;
    let px = |t: &str| -> Result<u32, String> {
        match t.trim().parse::<u32>() {
            Ok(v) if (100..=10_000).contains(&v) => Ok(v),
            _ => Err(format!("`{t}` is not a size in pixels from 100 to 10000")),
        }
    };
    Ok(PlotSize {
        width: px(w)?,
        height: px(h)?,
    })
}

/// Options of `tyre plot`.
#[derive(Debug, Args, Clone)]
pub struct PlotArgs {
    /// What to draw.
    #[arg(value_enum)]
    pub kind: PlotKind,

    /// The tyre.
    #[command(flatten)]
    pub tyre: TyreArgs,

    /// Vertical load P, N, of tread-shape and contact-top-view (default: the tyre's nominal
    /// load); for lateral-force, a single load instead of `--loads`.
    #[arg(long, value_name = "P", allow_hyphen_values = true)]
    pub load: Option<f64>,

    /// Slip angle ε, degrees, of the steady states of tread-shape, contact-top-view and load;
    /// lateral-force takes `--slip-range-deg`.
    #[arg(
        long = "slip-angle-deg",
        help = format!(
            "Slip angle ε, degrees, of the steady states of tread-shape and contact-top-view \
             [default: {}] and of load [default: {}]; lateral-force takes `--slip-range-deg`",
            num(defaults::SHAPE_SLIP_ANGLE_DEG, 6),
            num(defaults::SLIP_ANGLE_DEG, 6)
        ),
        value_name = "DEG",
        allow_hyphen_values = true
    )]
    pub slip_angle_deg: Option<f64>,

    /// Speed c of the wheel centre in the steady plots, m/s (≥ 0).
    #[arg(
        long,
        help = format!(
            "Speed c of the wheel centre in the steady plots, m/s (≥ 0) [default: {}]",
            num(DEFAULT_SPEED, 6)
        ),
        value_name = "V",
        allow_hyphen_values = true
    )]
    pub speed: Option<f64>,

    /// The rest of the operating point (as in `tyre steady`).
    #[command(flatten)]
    pub point: PointArgs,

    /// The simulation of history and response (as in `tyre simulate`).
    #[command(flatten)]
    pub sim: ScenarioArgs,

    /// Loads P, N, comma-separated: the curves of lateral-force, the load axis of load
    /// (default: multiples of the tyre's nominal load).
    #[arg(
        long,
        help = format!(
            "Loads P, N, comma-separated: the curves of lateral-force [default: {} times the \
             tyre's nominal load], the load axis of load [default: {} loads from {} to {} times \
             the nominal load, evenly spaced]",
            defaults::CURVE_LOAD_FRACTIONS.map(|k| num(k, 6)).join(", "),
            defaults::LOAD_AXIS_COUNT,
            LOAD_SPAN.0,
            LOAD_SPAN.1
        ),
        value_name = "P1,P2,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub loads: Option<Vec<f64>>,

    /// Slip angles of lateral-force, degrees, as START:STOP:STEP.
    #[arg(
        long = "slip-range-deg",
        help = format!(
            "Slip angles of lateral-force, degrees, as START:STOP:STEP [default: {}:{}:{}]",
            num(defaults::SLIP_RANGE_DEG.0, 6),
            num(defaults::SLIP_RANGE_DEG.1, 6),
            num(defaults::SLIP_RANGE_DEG.2, 6)
        ),
        value_name = "START:STOP:STEP",
        value_parser = parse_sweepable,
        allow_hyphen_values = true
    )]
    pub slip_range_deg: Option<Sweepable>,

    /// The picture: `FILE.svg` or `FILE.png` (the format follows the extension).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    pub out: PathBuf,

    /// Size in pixels, WIDTHxHEIGHT (default: 900x900 lateral-force and response, 900x1050
    /// load, tread-shape and history, 1000x620 contact-top-view).
    #[arg(
        long,
        value_name = "WxH",
        value_parser = parse_plot_size,
        allow_hyphen_values = true
    )]
    pub size: Option<PlotSize>,
}

/// Options of `tyre shape`.
#[derive(Debug, Args, Clone)]
pub struct ShapeArgs {
    /// The tyre.
    #[command(flatten)]
    pub tyre: TyreArgs,

    /// The operating point (as in `tyre steady`).
    #[command(flatten)]
    pub state: SteadyPointArgs,

    /// Output file: FILE.vtu (VTK XML unstructured grid) or FILE.glb (binary glTF 2.0).
    #[arg(long, value_name = "FILE.vtu|FILE.glb")]
    pub out: PathBuf,

    /// Displacement scale factor K (> 0): points are drawn at undeformed + K × displacement.
    #[arg(
        long,
        help = format!(
            "Displacement scale factor K (> 0): points are drawn at undeformed + K × \
             displacement (1 is true scale; point data keep the true displacement) [default: {}]",
            num(defaults::SHAPE_SCALE, 6)
        ),
        value_name = "K",
        allow_hyphen_values = true
    )]
    pub scale: Option<f64>,

    /// Mesh resolution: NPHI columns around the circumference (≥ 3), NPSI rows across the
    /// sidewall from bead to bead (odd, ≥ 3, so a row lies on the tread line).
    #[arg(
        long,
        value_name = "NPHI,NPSI",
        value_parser = parse_resolution,
        allow_hyphen_values = true,
        default_value_t = defaults::SHAPE_RESOLUTION
    )]
    pub resolution: Resolution,
}

/// A mesh resolution `NPHI,NPSI`: columns around the circumference, rows across the sidewall.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Resolution {
    /// NPHI, columns around the circumference.
    pub n_phi: usize,
    /// NPSI, rows across the sidewall from bead to bead.
    pub n_psi: usize,
}

impl std::fmt::Display for Resolution {
    /// `NPHI,NPSI`, as typed on the command line.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{},{}", self.n_phi, self.n_psi)
    }
}

/// Parses `NPHI,NPSI` (clap value parser; the ranges are checked by the mesh builder).
pub fn parse_resolution(s: &str) -> Result<Resolution, String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    match parts.as_slice() {
        [a, b] => {
            let n = |x: &str, what: &str| {
                x.parse::<usize>()
                    .map_err(|_| format!("{what} `{x}` is not a whole number (expected NPHI,NPSI)"))
            };
            Ok(Resolution {
                n_phi: n(a, "NPHI")?,
                n_psi: n(b, "NPSI")?,
            })
        }
        _ => Err(format!(
            "`{s}` is not NPHI,NPSI (two whole numbers separated by `,`)"
        )),
    }
}

/// Options of `tyre report`.
#[derive(Debug, Args, Clone)]
pub struct ReportArgs {
    /// The tyre.
    #[command(flatten)]
    pub tyre: TyreArgs,

    /// The theory and the sidewall law.
    #[command(flatten)]
    pub model: ModelArgs,

    /// The page to write (one self-contained HTML file; no network access needed to view it).
    #[arg(long, value_name = "FILE.html")]
    pub html: PathBuf,
}

/// The scenario of a simulation and the overrides of its numerics: shared by `tyre simulate`
/// and `tyre plot history|response`.
#[derive(Debug, Args, Clone, Default)]
pub struct ScenarioArgs {
    /// The scenario: a built-in name (see `tyre simulate --list`) or a scenario TOML file
    /// (format: README, "Simulation"; a built-in name wins over a file of the same name, write
    /// `./NAME` then).
    #[arg(long, value_name = "NAME|FILE")]
    pub scenario: Option<String>,

    /// Number of tread nodes N (even, ≥ 8).
    #[arg(
        long,
        help = format!(
            "Number of tread nodes N (even, ≥ 8) [default: the scenario's, else {}]",
            tyre::dynamics::DEFAULT_NODES
        ),
        value_name = "N",
        allow_hyphen_values = true
    )]
    pub nodes: Option<usize>,

    /// Time step, s (default: min(0.8 dt_max, ℓ0/(8 c_max)), a whole number of steps per run).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub dt: Option<f64>,

    /// Damping constant c_E of the steady-state-preserving damping (D5.24), N·s/(m·rad).
    #[arg(
        long,
        help = format!(
            "Damping constant c_E of the steady-state-preserving damping (D5.24), N·s/(m·rad) \
             (≥ 0) [default: the scenario's, else {}]",
            num(tyre::dynamics::DEFAULT_DAMPING, 6)
        ),
        value_name = "C_E",
        allow_hyphen_values = true
    )]
    pub damping: Option<f64>,

    /// Duration of each run, s (default: the scenario's).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub duration: Option<f64>,

    /// Interval between output rows, s, rounded to whole steps (default: duration/1000).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub output_interval: Option<f64>,
}

impl ScenarioArgs {
    /// Each flag as `(the field of tyre::dynamics::SimOptions it sets, the flag, whether it is
    /// given)`.
    pub fn flags(&self) -> [(&'static str, &'static str, bool); 6] {
        [
            ("scenario", "--scenario", self.scenario.is_some()),
            ("nodes", "--nodes", self.nodes.is_some()),
            ("dt", "--dt", self.dt.is_some()),
            ("damping", "--damping", self.damping.is_some()),
            ("duration", "--duration", self.duration.is_some()),
            (
                "output_interval",
                "--output-interval",
                self.output_interval.is_some(),
            ),
        ]
    }

    /// The flags given, by their command-line names (empty when none is).
    pub fn given(&self) -> Vec<&'static str> {
        self.flags()
            .into_iter()
            .filter_map(|(_, flag, given)| given.then_some(flag))
            .collect()
    }
}

/// Options of `tyre simulate`.
#[derive(Debug, Args, Clone)]
pub struct SimulateArgs {
    /// The tyre.
    #[command(flatten)]
    pub tyre: TyreArgs,

    /// The scenario and its numerics.
    #[command(flatten)]
    pub sim: ScenarioArgs,

    /// Sidewall law of the simulator.
    #[arg(long, value_enum, help = sidewall_help())]
    pub sidewall: Option<SidewallArg>,

    /// List the built-in scenarios with their descriptions and exit.
    #[arg(long, conflicts_with = "scenario")]
    pub list: bool,

    /// Write the time histories to this CSV file instead of standard output (and, with it,
    /// FILE-tread.csv for --snapshots and FILE-response.csv for a sine steer).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,

    /// Take tread snapshots every EVERY_S seconds: written to FILE-tread.csv (with --out) and
    /// the frames of --pvd.
    #[arg(long, value_name = "EVERY_S", allow_hyphen_values = true)]
    pub snapshots: Option<f64>,

    /// Also write the deformed sidewall at every snapshot as a ParaView time series: FILE.pvd
    /// and its frames FILE/FILE_0000.vtu, … (a scenario of several runs writes FILE-RUN.pvd per
    /// run). Frames: --snapshots, else the scenario's snapshot_interval, else 50 over the run.
    #[arg(long, value_name = "FILE.pvd")]
    pub pvd: Option<PathBuf>,

    /// Displacement scale factor K (> 0) of the --pvd frames.
    #[arg(
        long,
        help = format!(
            "Displacement scale factor K (> 0) of the --pvd frames: points are drawn at \
             undeformed + K × displacement (1 is true scale; point data keep the true \
             displacement) [default: {}]",
            num(defaults::SHAPE_SCALE, 6)
        ),
        value_name = "K",
        allow_hyphen_values = true,
        requires = "pvd"
    )]
    pub scale: Option<f64>,

    /// Mesh of the --pvd frames: NPHI columns around the circumference, NPSI rows across the
    /// sidewall.
    #[arg(
        long,
        help = format!(
            "Mesh of the --pvd frames: NPHI columns around the circumference (≥ 3), NPSI rows \
             across the sidewall (odd, ≥ 3) [default: {}]",
            defaults::COARSE_RESOLUTION
        ),
        value_name = "NPHI,NPSI",
        value_parser = parse_resolution,
        allow_hyphen_values = true,
        requires = "pvd"
    )]
    pub resolution: Option<Resolution>,

    /// Print a JSON summary on standard output instead of the summary table (the CSV is then
    /// written only with --out).
    #[arg(long)]
    pub json: bool,
}

/// Options of `tyre presets`.
#[derive(Debug, Args, Clone)]
pub struct PresetsArgs {
    /// Print a JSON array instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `--reading` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReadingArg {
    /// (1.12) with the fibre-curvature constant and the fibre-length condition (D1.5).
    Consistent,
    /// (1.12) exactly as printed (erratum E1.3): for comparison only.
    Printed,
}

impl From<ReadingArg> for tyre::Reading {
    fn from(r: ReadingArg) -> Self {
        match r {
            ReadingArg::Consistent => tyre::Reading::Consistent,
            ReadingArg::Printed => tyre::Reading::Printed,
        }
    }
}

/// `--direction` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DirectionArg {
    /// Ω > 0: the front edge α1 is leading.
    Forward,
    /// Ω < 0: the rear edge α2 is leading.
    Backward,
}

impl From<DirectionArg> for tyre::steady::Direction {
    fn from(d: DirectionArg) -> Self {
        match d {
            DirectionArg::Forward => tyre::steady::Direction::Forward,
            DirectionArg::Backward => tyre::steady::Direction::Backward,
        }
    }
}

/// `--closure` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ClosureArg {
    /// No lateral kink at the leading edge (D3.11): F2 is an output.
    LeadingEdge,
    /// The paper's reading: F2 (`--lateral-force`) is an input.
    Paper,
}

/// `--method` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Exact solution of the linearised problem (problem E, D3.10).
    Exact,
    /// The paper's corrected first-order closed forms.
    ClosedForm,
}

/// `--theory` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TheoryArg {
    /// The finite-deformation theory (D6).
    Finite,
    /// The paper's linearised theory (problem E or its closed forms, `--method`).
    Linear,
}

/// `--sidewall` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SidewallArg {
    /// The paper's second-order law (1.13).
    Quadratic,
    /// The pressure's work with exact circular half-fibres.
    ExactArcs,
}

impl From<SidewallArg> for SidewallLaw {
    fn from(s: SidewallArg) -> Self {
        match s {
            SidewallArg::Quadratic => SidewallLaw::Quadratic,
            SidewallArg::ExactArcs => SidewallLaw::ExactArcs,
        }
    }
}

impl From<MethodArg> for tyre::steady::SteadyMethod {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::Exact => tyre::steady::SteadyMethod::Exact,
            MethodArg::ClosedForm => tyre::steady::SteadyMethod::ClosedForm,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges() {
        assert_eq!(parse_sweepable("3"), Ok(Sweepable::Fixed(3.0)));
        assert_eq!(
            parse_sweepable("-2:2:1").unwrap().values(),
            [-2.0, -1.0, 0.0, 1.0, 2.0]
        );
        assert_eq!(parse_sweepable("0:1:0.1").unwrap().values().len(), 11);
        assert_eq!(
            parse_sweepable("2:-2:-2").unwrap().values(),
            [2.0, 0.0, -2.0]
        );
        assert_eq!(parse_sweepable("1:1:1").unwrap().values(), [1.0]);
        assert!(parse_sweepable("0:1:0").is_err());
        assert!(parse_sweepable("0:1:-1").is_err());
        assert!(parse_sweepable("0:1").is_err());
        assert!(parse_sweepable("a:1:1").is_err());
        assert!(parse_sweepable("0:1e9:1e-3").is_err());
    }

    #[test]
    fn the_value_names_are_the_library_names() {
        for (arg, law) in [
            (SidewallArg::Quadratic, SidewallLaw::Quadratic),
            (SidewallArg::ExactArcs, SidewallLaw::ExactArcs),
        ] {
            assert_eq!(name_of(arg), law.name());
            assert_eq!(SidewallLaw::from(arg), law);
        }
        assert_eq!(name_of(TheoryArg::Finite), "finite");
        assert_eq!(name_of(MethodArg::ClosedForm), "closed-form");
        assert!(theory_help().contains(&format!("[default: {}]", name_of(default_theory()))));
    }

    #[test]
    fn cli_is_consistent() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }
}
