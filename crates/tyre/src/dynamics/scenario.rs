//! Scenarios (issue 4): what the rig or the applied loads do over time, read from TOML or taken
//! from the built-ins, and [`simulate`], which runs them with [`RigSim`] and records the time
//! histories (D5.22 rig mode, D5.23 free mode, started from the steady state of D5.24).
//!
//! The file format and the built-ins are documented on [`Scenario`].
//!
//! # Running
//!
//! [`simulate`] builds one [`RingModel`] with the scenario's `N`, and for each run: solves the
//! steady state at the inputs at `t = 0` (straight, or the circle of `1/κ(0)`; forward; under
//! height control the load whose steady deflection is the commanded height), starts a
//! [`RigSim`] from it with the damping `c_E`, steps it to the end and records a [`Sample`]
//! every output interval (and a [`TreadSnapshot`] every snapshot interval). Samples are the
//! instantaneous state at the end of a step, so they carry the node-passage ripple of period
//! `ℓ0/c` ([`RigSim::passage_period`]).

use crate::geometry::wrap_angle;
use crate::toml_span::{self, OutOfRange, Stage1};
use std::f64::consts::{PI, TAU};
use std::fmt;
use std::path::Path;
use std::sync::Arc;

use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::Deserialize;

use super::hub::{HubDrive, LoadSchedule, RigCommand, RigSchedule, Vertical};
use super::rig::{EventCounts, RigSample, RigSim};
use super::ring::{DiscState, RingModel};
use super::{DiscLoads, DynamicsError};
use crate::params::{Location, MassProperties};
use crate::steady::{
    self, LateralClosure, OperatingPoint, RollingTyre, SteadyError, SteadyMethod, SteadyState,
    ValidityWarning,
};

/// Default number of tread nodes.
pub const DEFAULT_NODES: usize = 128;
/// Default damping constant `c_E` of D5.24, N·s/(m·rad) (damping rate `c_E/(ρr)` = 96 s⁻¹ for the
/// passenger tyre). Without it the undamped lateral ring modes, kicked at every contact event,
/// make the laid contact line wander (`tests/dynamics_contact.rs`).
pub const DEFAULT_DAMPING: f64 = 60.0;
/// Default number of output samples per run (the output interval is `duration / 1000`).
pub const DEFAULT_SAMPLES: f64 = 1000.0;
/// Largest number of runs of one scenario (entries of a frequency or wavelength list).
pub const MAX_RUNS: usize = 100;
/// Largest number of tread nodes accepted.
pub const MAX_NODES: usize = 65_536;

/// Whether `nodes` is a valid number of tread nodes (the file's `numerics.nodes`, the option).
fn valid_nodes(nodes: usize) -> bool {
    (8..=MAX_NODES).contains(&nodes) && nodes % 2 == 0
}

/// The valid range of [`valid_nodes`].
fn nodes_range() -> String {
    format!("even, 8 ≤ nodes ≤ {MAX_NODES}")
}

/// Whether a run of `duration` (s) holds the 2 periods of the lowest drive frequency `f_min`
/// (Hz) that the response fit needs, up to round-off (a duration of exactly 2/f_min, or
/// 2λ/c for wavelengths, may give `duration · f_min` a little below 2).
fn covers_two_periods(duration: f64, f_min: f64) -> bool {
    duration * f_min >= 2.0 - 1e-12
}

/// The valid range of [`covers_two_periods`].
fn two_periods_range(f_min: f64) -> String {
    format!(
        "≥ 2 periods of the lowest drive frequency, {} s (the response is fitted over whole periods of the last half of each run)",
        2.0 / f_min
    )
}

/// The built-in scenarios: `(name, TOML text)`, one file each in `crates/tyre/scenarios/`.
const BUILTINS: [(&str, &str); 6] = [
    ("constant", include_str!("../../scenarios/constant.toml")),
    ("slip-step", include_str!("../../scenarios/slip-step.toml")),
    (
        "sine-steer",
        include_str!("../../scenarios/sine-steer.toml"),
    ),
    ("load-step", include_str!("../../scenarios/load-step.toml")),
    (
        "speed-ramp",
        include_str!("../../scenarios/speed-ramp.toml"),
    ),
    (
        "curve-entry",
        include_str!("../../scenarios/curve-entry.toml"),
    ),
];

// ---------------------------------------------------------------------------------------------
// Validated scenario.

/// How the hub is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Rig mode (D5.22): path, slip angle and height or load prescribed; free spin under `M2`.
    Rig,
    /// Free mode (D5.23): all disc coordinates integrated under applied loads.
    Free,
}

impl fmt::Display for Mode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Mode::Rig => "rig",
            Mode::Free => "free",
        })
    }
}

/// One input as a function of time, in SI units (radians for angles).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Channel {
    /// The same value at all times.
    Constant(f64),
    /// Piecewise linear between `[t (s), value]` breakpoints (times non-decreasing; a repeated
    /// time is a jump), held constant outside them.
    Table(Vec<[f64; 2]>),
}

impl Channel {
    /// The value at time `t` (s); NaN for a table without breakpoints (which a parsed scenario
    /// never has).
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Channel::Constant(v) => *v,
            Channel::Table(points) => {
                let Some(first) = points.first() else {
                    return f64::NAN;
                };
                // Index of the first breakpoint later than t: right-continuous at jumps.
                let k = points.partition_point(|p| p[0] <= t);
                if k == 0 {
                    return first[1];
                }
                if k == points.len() {
                    return points[k - 1][1];
                }
                let ([t0, v0], [t1, v1]) = (points[k - 1], points[k]);
                v0 + (v1 - v0) * (t - t0) / (t1 - t0)
            }
        }
    }

    /// The largest value the channel takes.
    pub fn max(&self) -> f64 {
        match self {
            Channel::Constant(v) => *v,
            Channel::Table(points) => points.iter().map(|p| p[1]).fold(f64::MIN, f64::max),
        }
    }

    /// The largest absolute value the channel takes.
    pub fn max_abs(&self) -> f64 {
        match self {
            Channel::Constant(v) => v.abs(),
            Channel::Table(points) => points.iter().map(|p| p[1].abs()).fold(0.0, f64::max),
        }
    }

    /// Whether the channel is the same at all times.
    pub fn is_constant(&self) -> bool {
        match self {
            Channel::Constant(_) => true,
            Channel::Table(points) => points.iter().all(|p| p[1] == points[0][1]),
        }
    }

    fn scaled(self, k: f64) -> Channel {
        match self {
            Channel::Constant(v) => Channel::Constant(k * v),
            Channel::Table(points) => {
                Channel::Table(points.into_iter().map(|[t, v]| [t, k * v]).collect())
            }
        }
    }
}

/// A sinusoidal slip angle `ε = A sin(2π f t)`, one run per frequency.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SineSteer {
    /// `A`, rad.
    pub amplitude: f64,
    /// The frequencies `f`, Hz, one run each.
    pub frequencies: Vec<f64>,
    /// The path wavelengths `λ = c/f`, m, when the file gave wavelengths.
    pub wavelengths: Option<Vec<f64>>,
}

impl SineSteer {
    /// `A sin(2π f t)` at the first frequency, rad (NaN without frequencies, which a parsed
    /// scenario never has).
    pub fn value(&self, t: f64) -> f64 {
        self.frequencies
            .first()
            .map_or(f64::NAN, |f| self.amplitude * (TAU * f * t).sin())
    }
}

/// The slip-angle input of the rig.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SlipAngleInput {
    /// A constant or a table, rad.
    Channel(Channel),
    /// A sine at a list of frequencies.
    Sine(SineSteer),
}

impl SlipAngleInput {
    /// The slip angle at time `t` (s), rad; for a sine, that of the first frequency.
    pub fn value(&self, t: f64) -> f64 {
        match self {
            SlipAngleInput::Channel(c) => c.value(t),
            SlipAngleInput::Sine(s) => s.value(t),
        }
    }
}

/// Vertical control of the rig.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum VerticalInput {
    /// Position control: the hub height `X3`, m.
    Height(Channel),
    /// Load control: the vertical load `P` applied to the disc, N.
    Load(Channel),
}

/// The inputs of rig mode (D5.22).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RigInputs {
    /// `c`, m/s.
    pub speed: Channel,
    /// `ε`, rad.
    pub slip_angle: SlipAngleInput,
    /// `κ`, 1/m (positive: centre of the turn on the `+x2` side).
    pub path_curvature: Channel,
    /// Height or load.
    pub vertical: VerticalInput,
    /// `M2`, N·m.
    pub spin_torque: Channel,
}

/// The inputs of free mode (D5.23): initial motion and applied loads (2.8).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FreeInputs {
    /// `c` at `t = 0`, m/s.
    pub initial_speed: f64,
    /// `ε` at `t = 0`, rad.
    pub initial_slip_angle: f64,
    /// `F1`, N.
    pub longitudinal_force: Channel,
    /// `F2`, N.
    pub lateral_force: Channel,
    /// `P`, N.
    pub load: Channel,
    /// `M2`, N·m.
    pub spin_torque: Channel,
    /// `M3`, N·m.
    pub yaw_moment: Channel,
}

impl FreeInputs {
    /// The applied loads at time `t` (s).
    pub fn loads(&self, t: f64) -> DiscLoads {
        DiscLoads {
            f1: self.longitudinal_force.value(t),
            f2: self.lateral_force.value(t),
            p: self.load.value(t),
            m2: self.spin_torque.value(t),
            m3: self.yaw_moment.value(t),
        }
    }
}

/// The inputs of a scenario.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Inputs {
    /// Rig mode.
    Rig(RigInputs),
    /// Free mode.
    Free(FreeInputs),
}

/// A validated scenario: what the rig or the applied loads do over time. Two scenarios are
/// equal when their contents are, whatever file they came from.
///
/// # File format
///
/// One TOML file describes one scenario. SI units, except that slip angles are given in
/// **degrees** (`…_deg` keys); inside, everything is radians. Unknown keys are rejected anywhere;
/// every error names the file and line, the dotted key, the value and the valid range.
///
/// ```toml
/// name = "my-step"                 # optional, default: the file stem
/// description = "slip step at 5 m/s" # optional, one line
/// mode = "rig"                     # "rig" (default, D5.22) or "free" (D5.23)
/// duration = 0.4                   # s, > 0: the length of each run
/// output_interval = 1e-3           # s, > 0, optional (default duration/1000), rounded to whole steps
/// snapshot_interval = 0.1          # s, > 0, optional: tread snapshots (default none)
///
/// [numerics]                       # optional table
/// nodes = 128                      # tread nodes N, even, ≥ 8 (default 128)
/// dt = 2e-4                        # s, optional; default min(k dt_max(c_max), ℓ0/(8 c_max)), k = 0.8 (N ≤ 2048) or 0.5
/// damping = 60.0                   # c_E, N·s/(m·rad), ≥ 0 (default 60; 0 = undamped, D5.24)
///
/// [rig]                            # the inputs of mode = "rig"
/// speed = 5.0                      # c, m/s, ≥ 0 (required)
/// slip_angle_deg = { table = [[0.02, 0.0], [0.0202, 2.0]] } # ε, degrees, |ε| < 90 (default 0)
/// load = 300.0                     # P, N (load control) — or height = 0.31 (X3, m): exactly one
/// path_curvature = 0.0             # κ, 1/m (default 0) — or path_radius = 30.0 (m, a constant)
/// spin_torque = 0.0                # M2, N·m (default 0: free rolling)
/// ```
///
/// Every input (a *channel*) is one of
///
/// * a number: constant in time;
/// * `{ table = [[t, value], …] }`: piecewise linear between the breakpoints `(t in s, value)`,
///   held constant before the first and after the last. Times must not decrease; two
///   breakpoints at the same time make a jump (the later value holds from that time on);
/// * for `slip_angle_deg` only, a sine `{ amplitude_deg = A, frequency_hz = F }` or
///   `{ amplitude_deg = A, wavelength_m = λ }`, `ε = A sin(2π f t)` with `f = c/λ` (the path
///   wavelength needs a constant speed). `F` or `λ` may be a **list**: one run per entry, and
///   the frequency response of each run is fitted ([`Simulation::frequency_response`]).
///
/// In free mode the `[free]` table replaces `[rig]`: the loads applied to the disc, with the
/// paper's signs (2.8), and the initial motion, from which the steady state at `t = 0` is solved:
///
/// ```toml
/// mode = "free"
/// duration = 0.2
///
/// [free]
/// initial_speed = 10.0             # c at t = 0, m/s, ≥ 0 (required)
/// initial_slip_angle_deg = 0.0     # ε at t = 0, degrees (default 0)
/// load = 300.0                     # P, N (required; > 0 at t = 0)
/// longitudinal_force = 0.0         # F1, N (default 0)
/// lateral_force = 0.0              # F2, N (default 0)
/// spin_torque = 0.0                # M2, N·m (default 0)
/// yaw_moment = 0.0                 # M3, N·m (default 0)
/// ```
///
/// Parsing is two-stage, as for tyre files ([`crate::params`]): serde with
/// `deny_unknown_fields` (syntax, unknown and missing keys, types), then the values.
///
/// ```
/// use tyre::dynamics::{Mode, Scenario};
/// let s = Scenario::from_toml_str(
///     r#"
/// duration = 0.3
/// [rig]
/// speed = 2.0
/// load = 300.0
/// slip_angle_deg = { table = [[0.01, 0.0], [0.0105, 1.0]] }
/// "#,
///     "step.toml",
/// )
/// .unwrap();
/// assert_eq!((s.name(), s.mode(), s.nodes()), ("step", Mode::Rig, 128));
/// let eps = s.rig().unwrap().slip_angle.value(0.02);          // rad, held after the ramp
/// assert!((eps - 1f64.to_radians()).abs() < 1e-15);
/// let bad = Scenario::from_toml_str("duration = -1\n[rig]\nspeed = 2\nload = 300\n", "bad.toml");
/// assert!(bad.unwrap_err().to_string().starts_with("bad.toml:1: `duration` = -1"));
/// ```
///
/// # Built-ins
///
/// [`Scenario::builtin_names`] lists them; each is a file in `crates/tyre/scenarios/`:
/// `constant`, `slip-step`, `sine-steer`, `load-step`, `speed-ramp`, `curve-entry`.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Scenario {
    name: String,
    description: String,
    duration: f64,
    output_interval: Option<f64>,
    snapshot_interval: Option<f64>,
    nodes: usize,
    dt: Option<f64>,
    damping: f64,
    inputs: Inputs,
    /// The file (or built-in) it came from, and the lines of the keys that [`simulate`] can
    /// still reject because their range depends on the tyre (`numerics.dt`, `rig.height`).
    #[serde(skip)]
    origin: String,
    #[serde(skip)]
    lines: Vec<(&'static str, Option<usize>)>,
}

impl PartialEq for Scenario {
    fn eq(&self, o: &Self) -> bool {
        (
            &self.name,
            &self.description,
            self.duration,
            self.output_interval,
        ) == (&o.name, &o.description, o.duration, o.output_interval)
            && (self.snapshot_interval, self.nodes, self.dt, self.damping)
                == (o.snapshot_interval, o.nodes, o.dt, o.damping)
            && self.inputs == o.inputs
    }
}

impl Scenario {
    /// File and line of `key` (for errors found when the scenario meets a tyre).
    fn location(&self, key: &str) -> Location {
        Location {
            origin: self.origin.clone(),
            line: self
                .lines
                .iter()
                .find(|(k, _)| *k == key)
                .and_then(|(_, l)| *l),
        }
    }

    /// Name (the file's `name`, else its stem).
    pub fn name(&self) -> &str {
        &self.name
    }
    /// One-line description (empty if none was given).
    pub fn description(&self) -> &str {
        &self.description
    }
    /// Rig or free mode.
    pub fn mode(&self) -> Mode {
        match self.inputs {
            Inputs::Rig(_) => Mode::Rig,
            Inputs::Free(_) => Mode::Free,
        }
    }
    /// Duration of each run, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }
    /// Output interval, s, if the file gave one.
    pub fn output_interval(&self) -> Option<f64> {
        self.output_interval
    }
    /// Snapshot interval, s, if the file gave one.
    pub fn snapshot_interval(&self) -> Option<f64> {
        self.snapshot_interval
    }
    /// Number of tread nodes.
    pub fn nodes(&self) -> usize {
        self.nodes
    }
    /// Time step, s, if the file gave one.
    pub fn dt(&self) -> Option<f64> {
        self.dt
    }
    /// Damping constant `c_E`, N·s/(m·rad).
    pub fn damping(&self) -> f64 {
        self.damping
    }
    /// The inputs.
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }
    /// The rig inputs (rig mode).
    pub fn rig(&self) -> Option<&RigInputs> {
        match &self.inputs {
            Inputs::Rig(r) => Some(r),
            Inputs::Free(_) => None,
        }
    }
    /// The free-mode inputs (free mode).
    pub fn free(&self) -> Option<&FreeInputs> {
        match &self.inputs {
            Inputs::Free(f) => Some(f),
            Inputs::Rig(_) => None,
        }
    }

    /// The drive frequencies of the runs, Hz: one `Some(f)` per run of a sine, else `[None]`.
    pub fn run_frequencies(&self) -> Vec<Option<f64>> {
        match &self.inputs {
            Inputs::Rig(RigInputs {
                slip_angle: SlipAngleInput::Sine(s),
                ..
            }) => s.frequencies.iter().map(|f| Some(*f)).collect(),
            _ => vec![None],
        }
    }

    /// The names of the built-in scenarios, in the order of the issue.
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTINS.iter().map(|(n, _)| *n).collect()
    }

    /// A built-in scenario by name.
    pub fn builtin(name: &str) -> Result<Scenario, ScenarioError> {
        let (_, text) = BUILTINS.iter().find(|(n, _)| *n == name).ok_or_else(|| {
            ScenarioError::UnknownBuiltin {
                name: name.to_string(),
                available: Scenario::builtin_names().join(", "),
            }
        })?;
        Scenario::from_toml_str(text, &format!("scenarios/{name}.toml"))
    }

    /// Reads and validates the scenario file at `path`.
    pub fn from_path(path: &Path) -> Result<Scenario, ScenarioError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
            origin: origin.clone(),
            source,
        })?;
        Scenario::from_toml_str(&text, &origin)
    }

    /// Parses and validates a scenario. `origin` names the file in error messages; its stem is
    /// the default name.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Scenario, ScenarioError> {
        let (raw, doc): (RawScenario, _) =
            toml_span::parse(text, &WRONG_TYPE).map_err(|e| stage1_error(origin, e))?;
        let line = |key: &str| doc.nearest_key_line(key);
        Checker::new(origin, &line).validate(raw)
    }
}

// ---------------------------------------------------------------------------------------------
// Errors.

/// Why a scenario file was rejected.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{origin}: cannot read scenario file: {source}")]
    Io {
        /// The path as given.
        origin: String,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The text is not valid TOML.
    #[error("{location}: TOML syntax error: {message}")]
    Syntax {
        /// File and line.
        location: Location,
        /// What the TOML parser said.
        message: String,
    },
    /// A key the format does not know.
    #[error("{location}: unknown key `{key}`; valid keys here: {expected}")]
    UnknownKey {
        /// File and line.
        location: Location,
        /// Dotted key, e.g. `rig.slip_angle`.
        key: String,
        /// The keys allowed there.
        expected: String,
    },
    /// A required key is absent.
    #[error("{location}: missing key `{key}`: expected {expected}")]
    MissingKey {
        /// File (and the line of the enclosing table, when known).
        location: Location,
        /// Dotted key.
        key: String,
        /// What should be there.
        expected: String,
    },
    /// A value of the wrong TOML type or shape.
    #[error("{location}: `{key}` has the wrong type: {message}; expected {expected}")]
    WrongType {
        /// File and line.
        location: Location,
        /// Dotted key.
        key: String,
        /// What the parser said.
        message: String,
        /// What should be there.
        expected: String,
    },
    /// A number outside its valid range.
    #[error("{location}: `{key}` = {value}{} is out of range: valid range is {range}", spaced(.unit))]
    OutOfRange {
        /// File and line.
        location: Location,
        /// Dotted key (with the breakpoint, e.g. `rig.load.table[2]`).
        key: String,
        /// The value given.
        value: f64,
        /// Its unit.
        unit: &'static str,
        /// The valid range.
        range: String,
    },
    /// Keys that do not go together (or a required one of several is missing).
    #[error("{location}: `{key}`: {message}")]
    Inconsistent {
        /// File and line.
        location: Location,
        /// Dotted key.
        key: String,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// No built-in scenario of that name.
    #[error(
        "unknown scenario `{name}`; built-in scenarios: {available} (or give a scenario file)"
    )]
    UnknownBuiltin {
        /// The name asked for.
        name: String,
        /// The built-in names.
        available: String,
    },
}

/// Why a simulation could not be run or did not finish.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SimulateError {
    /// An option (or a scenario value that depends on the tyre) is out of range.
    #[error("{option} = {value}{} is not valid: valid range is {range}", spaced(.unit))]
    InvalidOption {
        /// The [`SimOptions`] field when the value came from the options (`nodes`, `dt`,
        /// `damping`, `duration`, `output_interval`, `snapshot_interval`), else the scenario key
        /// (`numerics.dt`, `rig.height`, …).
        option: &'static str,
        /// The value.
        value: f64,
        /// Its unit.
        unit: &'static str,
        /// The valid range.
        range: String,
    },
    /// A scenario value whose valid range depends on the tyre or the model (the time step, the
    /// hub height).
    #[error("{location}: `{key}` = {value}{} is not valid for this tyre: valid range is {range}", spaced(.unit))]
    ScenarioValue {
        /// File and line.
        location: Location,
        /// Dotted key.
        key: &'static str,
        /// The value.
        value: f64,
        /// Its unit.
        unit: &'static str,
        /// The valid range.
        range: String,
    },
    /// The steady state at `t = 0` could not be found.
    #[error("run `{run}`: no initial steady state (D5.24): {source}")]
    Steady {
        /// The run label.
        run: String,
        /// The solver's error.
        #[source]
        source: SteadyError,
    },
    /// The model could not be built, started or stepped.
    #[error("run `{run}` at t = {time} s: {source}")]
    Dynamics {
        /// The run label.
        run: String,
        /// Time, s.
        time: f64,
        /// The model's error.
        #[source]
        source: DynamicsError,
    },
    /// A recorded quantity became non-finite.
    #[error("run `{run}`: `{quantity}` became non-finite at t = {time} s (the motion left the model's range)")]
    NonFinite {
        /// The run label.
        run: String,
        /// Which quantity.
        quantity: &'static str,
        /// Time, s.
        time: f64,
    },
}

/// ` unit`, or nothing for a dimensionless number.
fn spaced(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

impl SimulateError {
    /// Whether the error is caused by the input (options, scenario, tyre), rather than by the
    /// computation (no convergence, a motion outside the model's range).
    pub fn is_input_error(&self) -> bool {
        match self {
            SimulateError::InvalidOption { .. } | SimulateError::ScenarioValue { .. } => true,
            SimulateError::Steady { source, .. } => {
                !matches!(source, SteadyError::NoConvergence { .. })
            }
            SimulateError::Dynamics { source, .. } => matches!(
                source,
                DynamicsError::InvalidNodes { .. }
                    | DynamicsError::InvalidInput { .. }
                    | DynamicsError::NonPositiveDiscProperty { .. }
                    | DynamicsError::InconsistentTyre { .. }
                    | DynamicsError::UnsuitableTyre { .. }
                    | DynamicsError::TimeStepTooLarge { .. }
            ),
            SimulateError::NonFinite { .. } => false,
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Stage 1: the raw file.

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    name: Option<String>,
    description: Option<String>,
    mode: Option<Mode>,
    duration: f64,
    output_interval: Option<f64>,
    snapshot_interval: Option<f64>,
    numerics: Option<RawNumerics>,
    rig: Option<RawRig>,
    free: Option<RawFree>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawNumerics {
    nodes: Option<i64>,
    dt: Option<f64>,
    damping: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRig {
    speed: RawChannel,
    slip_angle_deg: Option<RawChannel>,
    path_curvature: Option<RawChannel>,
    path_radius: Option<f64>,
    load: Option<RawChannel>,
    height: Option<RawChannel>,
    spin_torque: Option<RawChannel>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFree {
    initial_speed: f64,
    initial_slip_angle_deg: Option<f64>,
    load: RawChannel,
    longitudinal_force: Option<RawChannel>,
    lateral_force: Option<RawChannel>,
    spin_torque: Option<RawChannel>,
    yaw_moment: Option<RawChannel>,
}

/// A channel as written: a number or an inline table.
#[derive(Debug)]
enum RawChannel {
    Number(f64),
    Map(RawChannelMap),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawChannelMap {
    table: Option<Vec<Vec<f64>>>,
    amplitude_deg: Option<f64>,
    frequency_hz: Option<OneOrMany>,
    wavelength_m: Option<OneOrMany>,
}

const CHANNEL_EXPECTED: &str = "a number, or an inline table { table = [[t, value], ...] } (or, for slip_angle_deg, { amplitude_deg = A, frequency_hz = F } or { amplitude_deg = A, wavelength_m = L })";

impl<'de> Deserialize<'de> for RawChannel {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawChannel;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(CHANNEL_EXPECTED)
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<RawChannel, E> {
                Ok(RawChannel::Number(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<RawChannel, E> {
                Ok(RawChannel::Number(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<RawChannel, E> {
                Ok(RawChannel::Number(v as f64))
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<RawChannel, A::Error> {
                RawChannelMap::deserialize(de::value::MapAccessDeserializer::new(map))
                    .map(RawChannel::Map)
            }
        }
        d.deserialize_any(V)
    }
}

/// A number or an array of numbers.
#[derive(Debug)]
struct OneOrMany(Vec<f64>);

impl<'de> Deserialize<'de> for OneOrMany {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = OneOrMany;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number or an array of numbers")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<OneOrMany, E> {
                Ok(OneOrMany(vec![v]))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<OneOrMany, E> {
                Ok(OneOrMany(vec![v as f64]))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<OneOrMany, E> {
                Ok(OneOrMany(vec![v as f64]))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<OneOrMany, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = seq.next_element::<f64>()? {
                    v.push(x);
                }
                Ok(OneOrMany(v))
            }
        }
        d.deserialize_any(V)
    }
}

/// What each key holds (for missing-key and wrong-type messages).
fn expectation(key: &str) -> String {
    let leaf = key.rsplit('.').next().unwrap_or(key);
    let s: &str = match key {
        "name" | "description" => "a string (optional)",
        "mode" => "\"rig\" or \"free\" (optional, default \"rig\")",
        "duration" => "a number, s, > 0",
        "output_interval" | "snapshot_interval" => "a number, s, > 0 (optional)",
        "numerics" => "an optional table [numerics] with nodes, dt (s), damping (N·s/(m·rad))",
        "numerics.nodes" => "a whole number, even, ≥ 8",
        "numerics.dt" => "a number, s, > 0",
        "numerics.damping" => "a number, N·s/(m·rad), ≥ 0",
        "rig" => "a table [rig] with speed (m/s) and load (N) or height (m)",
        "free" => "a table [free] with initial_speed (m/s) and load (N)",
        "rig.path_radius" => "a number, m, ≠ 0 (constant)",
        "free.initial_speed" => "a number, m/s, ≥ 0",
        "free.initial_slip_angle_deg" => "a number, degrees, |ε| < 90",
        _ if leaf == "table" => "an array of [t, value] pairs of numbers (t in s)",
        _ if leaf == "amplitude_deg" => "a number, degrees",
        _ if leaf == "frequency_hz" || leaf == "wavelength_m" => "a number or an array of numbers",
        _ => CHANNEL_EXPECTED,
    };
    s.to_string()
}

/// Serde messages of a value of the wrong type or shape (the rest, but unknown and missing keys,
/// are reported as syntax errors).
const WRONG_TYPE: [&str; 4] = [
    "invalid type",
    "invalid value",
    "invalid length",
    "unknown variant",
];

/// A stage-1 error of the file `origin` as a [`ScenarioError`].
fn stage1_error(origin: &str, (line, kind): (Option<usize>, Stage1)) -> ScenarioError {
    let location = Location {
        origin: origin.to_string(),
        line,
    };
    match kind {
        Stage1::UnknownKey { key, expected } => ScenarioError::UnknownKey {
            location,
            key,
            expected: expected.unwrap_or_else(|| "see the scenario format".into()),
        },
        Stage1::MissingKey { key } => ScenarioError::MissingKey {
            location,
            expected: expectation(&key),
            key,
        },
        Stage1::WrongType { key, message } => ScenarioError::WrongType {
            location,
            expected: expectation(&key),
            key,
            message,
        },
        Stage1::Syntax { message } => ScenarioError::Syntax { location, message },
    }
}

// ---------------------------------------------------------------------------------------------
// Stage 2: values.

/// What a channel may hold.
#[derive(Clone, Copy)]
struct ChannelSpec {
    unit: &'static str,
    range: &'static str,
    ok: fn(f64) -> bool,
}

const SPEED: ChannelSpec = ChannelSpec {
    unit: "m/s",
    range: "finite, ≥ 0 m/s",
    ok: |v| v >= 0.0,
};
const SLIP_DEG: ChannelSpec = ChannelSpec {
    unit: "degrees",
    range: "finite, -90 < ε < 90 degrees",
    ok: |v| v.abs() < 90.0,
};
const LOAD: ChannelSpec = ChannelSpec {
    unit: "N",
    range: "finite, ≥ 0 N (and > 0 at t = 0)",
    ok: |v| v >= 0.0,
};
const HEIGHT: ChannelSpec = ChannelSpec {
    unit: "m",
    range: "finite, > 0 m (and below the tread radius at t = 0)",
    ok: |v| v > 0.0,
};
const FINITE_N: ChannelSpec = ChannelSpec {
    unit: "N",
    range: "finite",
    ok: |_| true,
};
const FINITE_NM: ChannelSpec = ChannelSpec {
    unit: "N·m",
    range: "finite",
    ok: |_| true,
};
const CURVATURE: ChannelSpec = ChannelSpec {
    unit: "1/m",
    range: "finite",
    ok: |_| true,
};

impl OutOfRange for ScenarioError {
    type Range = String;
    fn out_of_range(
        location: Location,
        key: &str,
        value: f64,
        unit: &'static str,
        range: String,
    ) -> Self {
        ScenarioError::OutOfRange {
            location,
            key: key.to_string(),
            value,
            unit,
            range,
        }
    }
}

/// Checks the values of a scenario, with errors naming their keys.
type Checker<'a> = toml_span::Checker<'a, ScenarioError>;

impl Checker<'_> {
    /// Fails unless the load `channel` at `key` is > 0 at t = 0.
    fn positive_at_start(&self, key: &str, channel: &Channel) -> Result<(), ScenarioError> {
        let p = channel.value(0.0);
        if p <= 0.0 {
            return Err(self.out_of_range(
                key,
                p,
                "N",
                "> 0 N at t = 0 (the initial steady state needs contact)",
            ));
        }
        Ok(())
    }

    fn inconsistent(&self, key: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError::Inconsistent {
            location: self.location(key),
            key: key.to_string(),
            message: message.into(),
        }
    }

    /// A constant or table channel (a sine is rejected).
    fn channel(
        &self,
        key: &str,
        raw: RawChannel,
        spec: ChannelSpec,
    ) -> Result<Channel, ScenarioError> {
        match raw {
            RawChannel::Number(v) => {
                self.check(key, v, spec.unit, spec.range, spec.ok)?;
                Ok(Channel::Constant(v))
            }
            RawChannel::Map(m) => {
                let sine = m.amplitude_deg.is_some()
                    || m.frequency_hz.is_some()
                    || m.wavelength_m.is_some();
                if sine {
                    return Err(self.inconsistent(
                        key,
                        "a sine (amplitude_deg, frequency_hz, wavelength_m) is only allowed for rig.slip_angle_deg; give a number or { table = [[t, value], ...] }",
                    ));
                }
                let Some(points) = m.table else {
                    return Err(
                        self.inconsistent(key, "an inline table needs `table = [[t, value], ...]`")
                    );
                };
                self.table(key, points, spec)
            }
        }
    }

    fn table(
        &self,
        key: &str,
        rows: Vec<Vec<f64>>,
        spec: ChannelSpec,
    ) -> Result<Channel, ScenarioError> {
        let tkey = format!("{key}.table");
        if rows.is_empty() {
            return Err(
                self.inconsistent(&tkey, "the table needs at least one breakpoint [t, value]")
            );
        }
        if let Some((i, row)) = rows.iter().enumerate().find(|(_, r)| r.len() != 2) {
            return Err(self.inconsistent(
                &tkey,
                format!(
                    "breakpoint {i} has {} numbers; each breakpoint is a pair [t (s), value]",
                    row.len()
                ),
            ));
        }
        let points: Vec<[f64; 2]> = rows.iter().map(|r| [r[0], r[1]]).collect();
        for (i, [t, v]) in points.iter().enumerate() {
            let k = format!("{tkey}[{i}]");
            self.check(&format!("{k}.time"), *t, "s", "finite", |_| true)?;
            self.check(&format!("{k}.value"), *v, spec.unit, spec.range, spec.ok)?;
            if i > 0 && *t < points[i - 1][0] {
                return Err(self.inconsistent(
                    &tkey,
                    format!(
                        "breakpoint {i} has time {t} s, before the previous one ({} s): times must not decrease",
                        points[i - 1][0]
                    ),
                ));
            }
            if i > 1 && *t == points[i - 1][0] && *t == points[i - 2][0] {
                return Err(self.inconsistent(
                    &tkey,
                    format!("three breakpoints at the same time {t} s: a jump needs exactly two"),
                ));
            }
        }
        Ok(Channel::Table(points))
    }

    fn validate(&self, raw: RawScenario) -> Result<Scenario, ScenarioError> {
        let duration = self.check("duration", raw.duration, "s", "finite, > 0 s", |v| v > 0.0)?;
        let positive_s = |key: &str, v: Option<f64>| -> Result<Option<f64>, ScenarioError> {
            v.map(|v| self.check(key, v, "s", "finite, > 0 s", |v| v > 0.0))
                .transpose()
        };
        let output_interval = positive_s("output_interval", raw.output_interval)?;
        let snapshot_interval = positive_s("snapshot_interval", raw.snapshot_interval)?;
        let (mut nodes, mut dt, mut damping) = (DEFAULT_NODES, None, DEFAULT_DAMPING);
        if let Some(n) = raw.numerics {
            if let Some(k) = n.nodes {
                if !usize::try_from(k).is_ok_and(valid_nodes) {
                    return Err(self.out_of_range("numerics.nodes", k as f64, "", nodes_range()));
                }
                nodes = k as usize;
            }
            dt = positive_s("numerics.dt", n.dt)?;
            if let Some(c) = n.damping {
                damping = self.check(
                    "numerics.damping",
                    c,
                    "N·s/(m·rad)",
                    "finite, ≥ 0 N·s/(m·rad)",
                    |v| v >= 0.0,
                )?;
            }
        }
        let mode = raw.mode.unwrap_or(Mode::Rig);
        let inputs = match (mode, raw.rig, raw.free) {
            (Mode::Rig, Some(rig), None) => Inputs::Rig(self.rig(rig, duration)?),
            (Mode::Free, None, Some(free)) => Inputs::Free(self.free(free)?),
            (Mode::Rig, _, Some(_)) => {
                return Err(self.inconsistent(
                    "free",
                    "a [free] table needs mode = \"free\" (the mode is \"rig\"); give one of [rig] or [free]",
                ))
            }
            (Mode::Free, Some(_), _) => {
                return Err(self.inconsistent(
                    "rig",
                    "a [rig] table needs mode = \"rig\" (the mode is \"free\"); give one of [rig] or [free]",
                ))
            }
            (Mode::Rig, None, None) => {
                return Err(ScenarioError::MissingKey {
                    location: self.location("mode"),
                    key: "rig".into(),
                    expected: expectation("rig"),
                })
            }
            (Mode::Free, None, None) => {
                return Err(ScenarioError::MissingKey {
                    location: self.location("mode"),
                    key: "free".into(),
                    expected: expectation("free"),
                })
            }
        };
        let name = raw
            .name
            .unwrap_or_else(|| toml_span::default_name(self.origin));
        Ok(Scenario {
            name,
            description: raw.description.unwrap_or_default(),
            duration,
            output_interval,
            snapshot_interval,
            nodes,
            dt,
            damping,
            inputs,
            origin: self.origin.to_string(),
            lines: ["numerics.dt", "rig.height"]
                .map(|k| (k, (self.line)(k)))
                .to_vec(),
        })
    }

    fn rig(&self, raw: RawRig, duration: f64) -> Result<RigInputs, ScenarioError> {
        let speed = self.channel("rig.speed", raw.speed, SPEED)?;
        let path_curvature = match (raw.path_curvature, raw.path_radius) {
            (Some(_), Some(_)) => {
                return Err(self.inconsistent(
                    "rig.path_radius",
                    "give either path_curvature (1/m) or path_radius (m), not both",
                ))
            }
            (Some(k), None) => self.channel("rig.path_curvature", k, CURVATURE)?,
            (None, Some(r)) => {
                let r = self.check("rig.path_radius", r, "m", "finite, ≠ 0 m", |v| v != 0.0)?;
                Channel::Constant(1.0 / r)
            }
            (None, None) => Channel::Constant(0.0),
        };
        let vertical =
            match (raw.load, raw.height) {
                (Some(_), Some(_)) => return Err(self.inconsistent(
                    "rig.height",
                    "give either load (N, load control) or height (m, position control), not both",
                )),
                (Some(p), None) => {
                    let p = self.channel("rig.load", p, LOAD)?;
                    self.positive_at_start("rig.load", &p)?;
                    VerticalInput::Load(p)
                }
                (None, Some(z)) => VerticalInput::Height(self.channel("rig.height", z, HEIGHT)?),
                (None, None) => {
                    return Err(ScenarioError::MissingKey {
                        location: self.location("rig"),
                        key: "rig.load".into(),
                        expected: "load (N, load control) or height (m, position control)".into(),
                    })
                }
            };
        let spin_torque = match raw.spin_torque {
            Some(m) => self.channel("rig.spin_torque", m, FINITE_NM)?,
            None => Channel::Constant(0.0),
        };
        let key = "rig.slip_angle_deg";
        let slip_angle = match raw.slip_angle_deg {
            None => SlipAngleInput::Channel(Channel::Constant(0.0)),
            Some(RawChannel::Map(m)) if m.amplitude_deg.is_some() => {
                self.sine(key, m, &speed, duration)?
            }
            Some(RawChannel::Map(m)) if m.frequency_hz.is_some() || m.wavelength_m.is_some() => {
                return Err(self.inconsistent(
                    key,
                    "a sine needs amplitude_deg (degrees) and one of frequency_hz or wavelength_m",
                ))
            }
            Some(raw) => {
                SlipAngleInput::Channel(self.channel(key, raw, SLIP_DEG)?.scaled(PI / 180.0))
            }
        };
        if path_curvature.value(0.0) != 0.0 && slip_angle.value(0.0) != 0.0 {
            return Err(self.inconsistent(
                key,
                format!(
                    "ε(0) = {}° on a curved path (κ(0) = {} 1/m): the initial steady state on a circle (section 4) has no slip angle; start straight or at ε(0) = 0",
                    slip_angle.value(0.0).to_degrees(),
                    path_curvature.value(0.0)
                ),
            ));
        }
        Ok(RigInputs {
            speed,
            slip_angle,
            path_curvature,
            vertical,
            spin_torque,
        })
    }

    fn sine(
        &self,
        key: &str,
        m: RawChannelMap,
        speed: &Channel,
        duration: f64,
    ) -> Result<SlipAngleInput, ScenarioError> {
        if m.table.is_some() {
            return Err(self.inconsistent(
                key,
                "give either a table or a sine (amplitude_deg with frequency_hz or wavelength_m), not both",
            ));
        }
        let a = self.check(
            &format!("{key}.amplitude_deg"),
            m.amplitude_deg.unwrap_or(f64::NAN),
            "degrees",
            "finite, 0 < |A| < 90 degrees",
            |v| v != 0.0 && v.abs() < 90.0,
        )?;
        let list = |name: &str, v: OneOrMany, unit: &'static str| {
            let k = format!("{key}.{name}");
            if v.0.is_empty() {
                return Err(self.inconsistent(&k, "the list is empty"));
            }
            if v.0.len() > MAX_RUNS {
                return Err(self.inconsistent(
                    &k,
                    format!("{} entries; at most {MAX_RUNS} runs", v.0.len()),
                ));
            }
            for (i, x) in v.0.iter().enumerate() {
                self.check(
                    &format!("{k}[{i}]"),
                    *x,
                    unit,
                    format!("finite, > 0 {unit}"),
                    |x| x > 0.0,
                )?;
            }
            Ok(v.0)
        };
        let (frequencies, wavelengths) = match (m.frequency_hz, m.wavelength_m) {
            (Some(f), None) => (list("frequency_hz", f, "Hz")?, None),
            (None, Some(l)) => {
                let l = list("wavelength_m", l, "m")?;
                let c = speed.value(0.0);
                if !speed.is_constant() || c <= 0.0 {
                    return Err(self.inconsistent(
                        &format!("{key}.wavelength_m"),
                        format!("a path wavelength needs a constant speed > 0 (rig.speed is {}); give frequency_hz instead", if speed.is_constant() { format!("{c} m/s") } else { "a table".to_string() }),
                    ));
                }
                (l.iter().map(|l| c / l).collect(), Some(l))
            }
            _ => {
                return Err(self.inconsistent(
                    key,
                    "a sine needs exactly one of frequency_hz (Hz) or wavelength_m (m)",
                ))
            }
        };
        let f_min = frequencies.iter().copied().fold(f64::INFINITY, f64::min);
        if !covers_two_periods(duration, f_min) {
            return Err(self.out_of_range("duration", duration, "s", two_periods_range(f_min)));
        }
        Ok(SlipAngleInput::Sine(SineSteer {
            amplitude: a.to_radians(),
            frequencies,
            wavelengths,
        }))
    }

    fn free(&self, raw: RawFree) -> Result<FreeInputs, ScenarioError> {
        let initial_speed = self.check(
            "free.initial_speed",
            raw.initial_speed,
            "m/s",
            "finite, ≥ 0 m/s",
            |v| v >= 0.0,
        )?;
        let initial_slip_angle = self
            .check(
                "free.initial_slip_angle_deg",
                raw.initial_slip_angle_deg.unwrap_or(0.0),
                "degrees",
                SLIP_DEG.range,
                SLIP_DEG.ok,
            )?
            .to_radians();
        let load = self.channel("free.load", raw.load, FINITE_N)?;
        self.positive_at_start("free.load", &load)?;
        let opt = |key: &str, c: Option<RawChannel>, spec| match c {
            Some(c) => self.channel(key, c, spec),
            None => Ok(Channel::Constant(0.0)),
        };
        Ok(FreeInputs {
            initial_speed,
            initial_slip_angle,
            longitudinal_force: opt("free.longitudinal_force", raw.longitudinal_force, FINITE_N)?,
            lateral_force: opt("free.lateral_force", raw.lateral_force, FINITE_N)?,
            load,
            spin_torque: opt("free.spin_torque", raw.spin_torque, FINITE_NM)?,
            yaw_moment: opt("free.yaw_moment", raw.yaw_moment, FINITE_NM)?,
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Results.

/// Overrides of the scenario's numerics and output (the command line's `--nodes`, `--dt`, …).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SimOptions {
    /// Number of tread nodes (even, ≥ 8).
    pub nodes: Option<usize>,
    /// Time step, s.
    pub dt: Option<f64>,
    /// Damping constant `c_E`, N·s/(m·rad).
    pub damping: Option<f64>,
    /// Duration of each run, s.
    pub duration: Option<f64>,
    /// Output interval, s.
    pub output_interval: Option<f64>,
    /// Snapshot interval, s.
    pub snapshot_interval: Option<f64>,
}

/// Contact edges of one sample (D5.16).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ContactEdges {
    /// Leading edge α1, rad (α = 0 at the bottom, α < 0 in front of the axle).
    pub alpha1: f64,
    /// Trailing edge α2, rad.
    pub alpha2: f64,
    /// Contact length `r(α2 − α1)`, m.
    pub contact_length: f64,
}

/// One recorded instant of a run.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Sample {
    /// Time, s.
    pub time: f64,
    /// The hub's coordinates and rates (inertial axes: m, m/s, rad, rad/s).
    pub hub: DiscState,
    /// Direction of the path: `χ = β + ε` in rig mode (`χ̇ = cκ`), the direction of the hub's
    /// velocity in free mode, rad.
    pub heading: f64,
    /// Hub speed `|Ẋ|` in the plane, m/s.
    pub speed: f64,
    /// Kinematic slip angle `atan2(Ẋ2, Ẋ1) − β`, rad.
    pub slip_angle: f64,
    /// `d2 = 1 − X3/r`.
    pub d2: f64,
    /// Loads applied to the disc (2.8): ring route on the prescribed coordinates (D5.17), the
    /// applied load on the free ones (so in free mode, the applied loads).
    pub loads: DiscLoads,
    /// Sum of the ground reactions on the stuck nodes, N (inertial axes).
    pub ground_force: [f64; 3],
    /// Vertical moment of the ground reactions about the hub, N·m.
    pub ground_m3: f64,
    /// The contact edges; `None` when no node is stuck (the wheel is off the ground).
    pub edges: Option<ContactEdges>,
    /// Number of stuck nodes.
    pub stuck: usize,
}

/// The tread at one instant, for 3D output.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TreadSnapshot {
    /// Time, s.
    pub time: f64,
    /// Material angle `φ_j`, rad.
    pub phi: Vec<f64>,
    /// `u_j`, radial displacement / r.
    pub u: Vec<f64>,
    /// `v_j`, circumferential displacement / r.
    pub v: Vec<f64>,
    /// `w_j`, lateral displacement / r.
    pub w: Vec<f64>,
    /// Whether node j is stuck to the plane.
    pub stuck: Vec<bool>,
    /// Inertial node positions `R_j`, m (x forward at t = 0, y along the axle, z up; the plane
    /// is z = 0).
    pub positions: Vec<[f64; 3]>,
    /// Ground reactions on the nodes, N (inertial axes; zero on free nodes): the discrete
    /// contact reactions `μ h` and, at the edges, the concentrated `ν` (D5.15a).
    pub reactions: Vec<[f64; 3]>,
    /// The hub at that instant (position, yaw β, spin θ and their rates), for moving the
    /// disc-frame fields `u, v, w` into the inertial frame (D5.1).
    pub hub: DiscState,
}

/// The fitted response of `F2` to a sinusoidal slip angle at one frequency.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ResponsePoint {
    /// Drive frequency `f`, Hz.
    pub frequency: f64,
    /// Path wavelength `c/f`, m (when the speed is constant).
    pub wavelength: Option<f64>,
    /// Mean vertical load over the fit window, N (at which `C_Fα` is evaluated).
    pub load: f64,
    /// Fitted amplitude of ε, rad.
    pub slip_amplitude: f64,
    /// Fitted amplitude of F2, N.
    pub f2_amplitude: f64,
    /// Fitted mean of F2, N.
    pub f2_mean: f64,
    /// `|F2|/|ε|`, N/rad.
    pub gain: f64,
    /// `C_Fα` of the steady theory at `load`, N/rad ([`steady::characteristics`]).
    pub cornering_stiffness: f64,
    /// `gain / C_Fα`.
    pub gain_ratio: f64,
    /// Phase of F2 relative to ε, degrees, in (−180, 180] (negative: F2 lags).
    pub phase_deg: f64,
    /// Whole periods in the fit window.
    pub periods: usize,
    /// Start and end of the fit window, s.
    pub window: [f64; 2],
}

/// One run of a scenario.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Run {
    /// The scenario's name for a single run; `lambda=4m` or `f=2Hz` for one entry of a sine list.
    pub label: String,
    /// Drive frequency of a sine, Hz.
    pub drive_frequency: Option<f64>,
    /// The steady loads at t = 0 (the initial state, D5.24).
    pub initial_loads: DiscLoads,
    /// The steady `d2` at t = 0.
    pub initial_d2: f64,
    /// Samples at t = 0 and every output interval, and at the end.
    pub samples: Vec<Sample>,
    /// Tread snapshots (empty unless asked for).
    pub snapshots: Vec<TreadSnapshot>,
    /// Contact events.
    pub events: EventCounts,
    /// Node passages through the contact: the tread's travel `∫|θ̇| dt / h`.
    pub passages: f64,
    /// Warnings about the run's numerics (contact chatter, [`chatter_warning`]).
    pub warnings: Vec<ValidityWarning>,
    /// Frequency response (sine runs).
    pub response: Option<ResponsePoint>,
}

/// The default time step as a fraction of the free ring's stability limit `dt_max` (D5.20),
/// `[up to N = 2048, above]`. With contact the limit is lower at large N: at 10 N and 2 m/s the
/// contact chatters at 0.8 dt_max from N = 4096 on, and is clean at 0.65 (N = 4096) and 0.5
/// (N = 8192; D5.25); up to N = 2048, 0.8 is clean.
pub const DEFAULT_STABILITY_FRACTION: [f64; 2] = [0.8, 0.5];

/// [`DEFAULT_STABILITY_FRACTION`] at `nodes` tread nodes.
fn default_stability_fraction(nodes: usize) -> f64 {
    DEFAULT_STABILITY_FRACTION[usize::from(nodes > 2048)]
}

/// Touchdowns per node passage, beyond the patch's growth, above which a run is said to
/// chatter.
const CHATTER_LIMIT: f64 = 1.5;

/// Node passages below which a run is too short (or too slow) to judge.
const CHATTER_MIN_PASSAGES: f64 = 10.0;

/// The contact-chatter warning of a run with `touchdowns` over `passages` node passages, at
/// most `stuck_max` nodes stuck at once, at time step `dt` (s) against the free ring's limit
/// `dt_max` (s). Rolling lands one node per passage, plus at most one per node the patch grows
/// by: the quantity is `(touchdowns − stuck_max − 2)/passages`. Chatter (nodes that peel off
/// at the trailing edge landing and leaving again, several times per passage) was seen at
/// large N near the free ring's stability limit: N = 4096 at 0.8 dt_max lands 5–7 nodes per
/// passage, and its means are wrong; at 0.5 dt_max, one (D5.25). A patch that breathes under repeated loading at low
/// speed lands more nodes too, so the message names both; runs of fewer than 10 passages are
/// not judged.
pub fn chatter_warning(
    touchdowns: usize,
    passages: f64,
    stuck_max: usize,
    dt: f64,
    dt_max: f64,
) -> Option<ValidityWarning> {
    if passages.is_nan() || passages < CHATTER_MIN_PASSAGES {
        return None;
    }
    let per_passage = (touchdowns as f64 - stuck_max as f64 - 2.0) / passages;
    (per_passage > CHATTER_LIMIT).then(|| ValidityWarning {
        quantity: "touchdowns per node passage beyond the patch's growth".into(),
        value: per_passage,
        limit: CHATTER_LIMIT,
        message: format!(
            "the contact chatters (nodes land and leave several times per node passage) or \
             the patch breathes under repeated loading; with steady inputs it is chatter, and \
             the means are not to be trusted: reduce the time step (dt = {dt:.3e} s is {:.2} \
             of the stability limit {dt_max:.3e} s; 0.5 of it removed the chatter at N = 4096 \
             and 8192, D5.25)",
            dt / dt_max
        ),
    })
}

/// The result of [`simulate`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Simulation {
    /// Scenario name.
    pub scenario: String,
    /// Mode.
    pub mode: Mode,
    /// Tread nodes N.
    pub nodes: usize,
    /// Time step, s.
    pub dt: f64,
    /// `c_E`, N·s/(m·rad).
    pub damping: f64,
    /// Duration of each run, s.
    pub duration: f64,
    /// Steps per run.
    pub steps: usize,
    /// Steps between samples.
    pub output_every: usize,
    /// The runs.
    pub runs: Vec<Run>,
}

impl Simulation {
    /// The frequency response, one point per sine run; `None` unless the slip angle was a sine.
    pub fn frequency_response(&self) -> Option<Vec<ResponsePoint>> {
        let points: Vec<ResponsePoint> = self.runs.iter().filter_map(|r| r.response).collect();
        (!points.is_empty()).then_some(points)
    }
}

// ---------------------------------------------------------------------------------------------
// Sine fit.

/// Least-squares fit of `y ≈ a sin(ωt) + b cos(ωt) + c`, accumulated sample by sample.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SineFit {
    omega: f64,
    /// Normal matrix (symmetric) and right-hand side.
    m: [[f64; 3]; 3],
    rhs: [f64; 3],
    count: usize,
}

impl SineFit {
    /// An empty fit at angular frequency `omega`, rad/s.
    pub fn new(omega: f64) -> Self {
        Self {
            omega,
            ..Self::default()
        }
    }

    /// Adds the sample `y` at time `t`.
    pub fn add(&mut self, t: f64, y: f64) {
        let (s, c) = (self.omega * t).sin_cos();
        let basis = [s, c, 1.0];
        for i in 0..3 {
            for j in 0..3 {
                self.m[i][j] += basis[i] * basis[j];
            }
            self.rhs[i] += basis[i] * y;
        }
        self.count += 1;
    }

    /// `[a, b, c]`, or `None` with fewer than 3 samples or a singular system (e.g. all samples
    /// at the same phase).
    pub fn solve(&self) -> Option<[f64; 3]> {
        if self.count < 3 {
            return None;
        }
        crate::linalg::solve(self.m, self.rhs)
    }
}

/// Fits `y ≈ a sin(ωt) + b cos(ωt) + c` to the samples by least squares: `[a, b, c]`.
pub fn fit_sinusoid(t: &[f64], y: &[f64], omega: f64) -> Option<[f64; 3]> {
    let mut fit = SineFit::new(omega);
    for (t, y) in t.iter().zip(y) {
        fit.add(*t, *y);
    }
    fit.solve()
}

/// Amplitude `√(a² + b²)` and phase `atan2(b, a)` (rad) of `a sin ωt + b cos ωt`.
fn amplitude_phase([a, b, _]: [f64; 3]) -> (f64, f64) {
    (a.hypot(b), b.atan2(a))
}

// ---------------------------------------------------------------------------------------------
// Schedules of one run.

/// The rig command of one run (a sine resolved to one frequency).
#[derive(Debug, Clone)]
struct RunRig {
    inputs: RigInputs,
    /// `(A, f)` of a sine; `None` when the slip angle is a channel.
    sine: Option<(f64, f64)>,
}

impl RunRig {
    fn slip_angle(&self, t: f64) -> f64 {
        match self.sine {
            Some((a, f)) => a * (TAU * f * t).sin(),
            None => self.inputs.slip_angle.value(t),
        }
    }
}

impl RigSchedule for RunRig {
    fn command(&self, t: f64) -> RigCommand {
        let i = &self.inputs;
        RigCommand {
            speed: i.speed.value(t),
            slip_angle: self.slip_angle(t),
            path_curvature: i.path_curvature.value(t),
            vertical: match &i.vertical {
                VerticalInput::Height(z) => Vertical::Height(z.value(t)),
                VerticalInput::Load(p) => Vertical::Load(p.value(t)),
            },
            spin_torque: i.spin_torque.value(t),
        }
    }
}

impl LoadSchedule for FreeInputs {
    fn loads(&self, t: f64) -> DiscLoads {
        FreeInputs::loads(self, t)
    }
}

/// The label of a run at frequency `f` (index `k`).
fn run_label(scenario: &Scenario, k: usize, f: Option<f64>) -> String {
    let Some(f) = f else {
        return scenario.name.clone();
    };
    match scenario.rig().map(|r| &r.slip_angle) {
        Some(SlipAngleInput::Sine(SineSteer {
            wavelengths: Some(l),
            ..
        })) => format!("lambda={}m", l[k]),
        _ => format!("f={f}Hz"),
    }
}

/// The load whose straight (or circular) steady state has `d2 = target`, by bracketing and the
/// Illinois variant of regula falsi on `d2(P)`, which increases with P.
fn load_at_deflection(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    target: f64,
) -> Result<SteadyState, SteadyError> {
    let at = |p: f64| {
        let mut q = *point;
        q.load = p;
        steady::solve(tyre, &q, SteadyMethod::Exact)
    };
    let (mut lo, mut hi) = (100.0, 100.0);
    let mut s_lo = at(lo)?;
    let mut s_hi = s_lo.clone();
    for _ in 0..40 {
        if s_lo.d2 <= target {
            break;
        }
        lo *= 0.25;
        s_lo = at(lo)?;
    }
    for _ in 0..40 {
        if s_hi.d2 >= target {
            break;
        }
        hi *= 2.0;
        s_hi = at(hi)?;
    }
    if !(s_lo.d2 <= target && target <= s_hi.d2) {
        return Err(SteadyError::NoConvergence {
            reason: format!("no load between {lo} N and {hi} N gives the deflection d2 = {target}"),
            load: hi,
            longitudinal_force: point.longitudinal_force,
        });
    }
    let (mut f_lo, mut f_hi) = (s_lo.d2 - target, s_hi.d2 - target);
    let mut side = 0;
    for _ in 0..100 {
        let p = if f_hi == f_lo {
            0.5 * (lo + hi)
        } else {
            hi - f_hi * (hi - lo) / (f_hi - f_lo)
        };
        let s = at(p)?;
        let f = s.d2 - target;
        if f.abs() <= 1e-13 || (hi - lo) <= 1e-12 * hi {
            return Ok(s);
        }
        if f > 0.0 {
            hi = p;
            f_hi = f;
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        } else {
            lo = p;
            f_lo = f;
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        }
    }
    Err(SteadyError::NoConvergence {
        reason: format!("the load for the deflection d2 = {target} did not converge"),
        load: 0.5 * (lo + hi),
        longitudinal_force: point.longitudinal_force,
    })
}

/// The forward operating point of the steady state at `t = 0` (D5.24), closed at the leading
/// edge; load, speed, slip angle and path to be set.
fn start_point() -> OperatingPoint {
    let mut point = OperatingPoint::straight(1.0, 0.0);
    point.closure = LateralClosure::LeadingEdge;
    point
}

/// The error of the steady state at `t = 0` of run `label`.
fn steady_error(label: &str) -> impl Fn(SteadyError) -> SimulateError + '_ {
    move |source| SimulateError::Steady {
        run: label.to_string(),
        source,
    }
}

/// The steady state at `t = 0` of a free-mode run: the initial motion under the applied loads.
fn free_steady(
    tyre: &RollingTyre,
    free: &FreeInputs,
    label: &str,
) -> Result<SteadyState, SimulateError> {
    let mut point = start_point();
    point.speed = free.initial_speed;
    point.slip_angle = free.initial_slip_angle;
    point.load = free.load.value(0.0);
    point.longitudinal_force = free.longitudinal_force.value(0.0);
    steady::solve(tyre, &point, SteadyMethod::Exact).map_err(steady_error(label))
}

/// The steady state at `t = 0` of the rig run `run` of `scenario`: at its command at `t = 0`
/// (under height control, at the load whose steady deflection is the commanded height).
fn rig_steady(
    tyre: &RollingTyre,
    scenario: &Scenario,
    run: &RunRig,
    label: &str,
) -> Result<SteadyState, SimulateError> {
    let c = run.command(0.0);
    let mut point = start_point();
    point.speed = c.speed;
    point.slip_angle = c.slip_angle;
    point.path_radius = (c.path_curvature != 0.0).then(|| 1.0 / c.path_curvature);
    match c.vertical {
        Vertical::Load(p) => {
            point.load = p;
            steady::solve(tyre, &point, SteadyMethod::Exact).map_err(steady_error(label))
        }
        Vertical::Height(z) => {
            let r = tyre.tread_radius;
            if !(z > 0.0 && z < r) {
                return Err(SimulateError::ScenarioValue {
                    location: scenario.location("rig.height"),
                    key: "rig.height",
                    value: z,
                    unit: "m",
                    range: format!(
                        "0 < height < r = {r} m at t = 0 (the tyre must touch the plane)"
                    ),
                });
            }
            load_at_deflection(tyre, &point, 1.0 - z / r).map_err(steady_error(label))
        }
    }
}

fn check_option(
    option: &'static str,
    value: f64,
    unit: &'static str,
    range: &str,
    ok: bool,
) -> Result<f64, SimulateError> {
    if value.is_finite() && ok {
        Ok(value)
    } else {
        Err(SimulateError::InvalidOption {
            option,
            value,
            unit,
            range: range.to_string(),
        })
    }
}

/// Runs `scenario` on the tyre (`tyre` and `mass`, which must agree on ρ and m) with the
/// overrides `options`; `progress` is called with the completed fraction (0 to 1) of all runs
/// from time to time.
///
/// The time step, unless given: `min(k dt_max(c_max), ℓ0/(8 c_max))` (D5.20: the Verlet limit
/// with margin, and at least 8 steps per node passage), with `k = 0.8` up to N = 2048 and
/// `k = 0.5` above ([`DEFAULT_STABILITY_FRACTION`]), shortened so that a whole number of steps
/// makes the duration. `c_max` is the largest commanded speed (rig mode) or, in free
/// mode, the initial speed plus the most the applied `F1` and `M2` could add over the run if
/// nothing resisted, `T(max|F1| + max|M2|/r)/m`. A given step above `dt_max(c_max)` is
/// rejected; in free mode a tread speed beyond the one the step was chosen for stops the run
/// with [`DynamicsError::TimeStepTooLarge`].
///
/// Errors: [`SimulateError::InvalidOption`] / [`SimulateError::ScenarioValue`] for values out
/// of range (before any work), [`SimulateError::Steady`] when the initial steady state cannot
/// be found, [`SimulateError::Dynamics`] and [`SimulateError::NonFinite`] when the motion
/// leaves the model's range.
pub fn simulate(
    tyre: &RollingTyre,
    mass: &MassProperties,
    scenario: &Scenario,
    options: &SimOptions,
    progress: &mut dyn FnMut(f64),
) -> Result<Simulation, SimulateError> {
    // The scenario's own values were checked when it was read: only the options are here.
    if let Some(n) = options.nodes {
        check_option("nodes", n as f64, "", &nodes_range(), valid_nodes(n))?;
    }
    let nodes = options.nodes.unwrap_or(scenario.nodes);
    let duration = match options.duration {
        Some(d) => check_option("duration", d, "s", "finite, > 0 s", d > 0.0)?,
        None => scenario.duration,
    };
    let damping = match options.damping {
        Some(c) => check_option(
            "damping",
            c,
            "N·s/(m·rad)",
            "finite, ≥ 0 N·s/(m·rad)",
            c >= 0.0,
        )?,
        None => scenario.damping,
    };
    let frequencies = scenario.run_frequencies();
    if let (Some(_), Some(f_min)) = (
        options.duration,
        frequencies.iter().flatten().copied().reduce(f64::min),
    ) {
        check_option(
            "duration",
            duration,
            "s",
            &two_periods_range(f_min),
            covers_two_periods(duration, f_min),
        )?;
    }
    let dynamics = |run: &str, time: f64| {
        let run = run.to_string();
        move |source| SimulateError::Dynamics { run, time, source }
    };
    let model = RingModel::new(tyre, mass, nodes).map_err(dynamics(&scenario.name, 0.0))?;
    let r = model.radius();

    let c_max = match &scenario.inputs {
        Inputs::Rig(rig) => rig.speed.max(),
        Inputs::Free(f) => {
            f.initial_speed
                + duration * (f.longitudinal_force.max_abs() + f.spin_torque.max_abs() / r)
                    / mass.wheel_mass
        }
    };
    let dt_max = model.dt_max(c_max);
    let dt = match options.dt.or(scenario.dt) {
        Some(dt) => {
            let range = format!(
                "finite, 0 < dt ≤ dt_max = {dt_max:.4e} s (the RATTLE limit at N = {nodes} and {c_max} m/s, D5.20)"
            );
            if options.dt.is_none() && !(dt > 0.0 && dt <= dt_max) {
                return Err(SimulateError::ScenarioValue {
                    location: scenario.location("numerics.dt"),
                    key: "numerics.dt",
                    value: dt,
                    unit: "s",
                    range,
                });
            }
            check_option("dt", dt, "s", &range, dt > 0.0 && dt <= dt_max)?
        }
        None => {
            let k = default_stability_fraction(nodes);
            let dt0 = if c_max > 0.0 {
                (k * dt_max).min(model.link_length() / (8.0 * c_max))
            } else {
                k * dt_max
            };
            // A whole number of steps per run: the run ends at `duration`.
            duration / (duration / dt0).ceil()
        }
    };
    let steps = ((duration / dt) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
    let interval = options
        .output_interval
        .or(scenario.output_interval)
        .unwrap_or(duration / DEFAULT_SAMPLES);
    check_option(
        "output_interval",
        interval,
        "s",
        "finite, > 0 s",
        interval > 0.0,
    )?;
    let output_every = ((interval / dt).round() as usize).clamp(1, steps);
    if let Some(s) = options.snapshot_interval {
        check_option("snapshot_interval", s, "s", "finite, > 0 s", s > 0.0)?;
    }
    let snapshot_interval = options.snapshot_interval.or(scenario.snapshot_interval);

    let free_mode = matches!(scenario.inputs, Inputs::Free(_));
    let total = (steps * frequencies.len()) as f64;
    let report_every = (steps / 200).max(1);
    let mut runs = Vec::with_capacity(frequencies.len());
    progress(0.0);
    for (k, f) in frequencies.iter().enumerate() {
        let label = run_label(scenario, k, *f);
        let (run_rig, drive, steady) = match &scenario.inputs {
            Inputs::Rig(rig) => {
                let rr = RunRig {
                    inputs: rig.clone(),
                    sine: match (&rig.slip_angle, f) {
                        (SlipAngleInput::Sine(s), Some(f)) => Some((s.amplitude, *f)),
                        _ => None,
                    },
                };
                let steady = rig_steady(tyre, scenario, &rr, &label)?;
                let drive = HubDrive::Rig(Arc::new(rr.clone()));
                (Some(rr), drive, steady)
            }
            Inputs::Free(free) => {
                let steady = free_steady(tyre, free, &label)?;
                (None, HubDrive::Free(Arc::new(free.clone())), steady)
            }
        };
        let mut sim = RigSim::start(&model, &steady, drive, dt)
            .map_err(dynamics(&label, 0.0))?
            .with_damping(damping);

        // The fit window of a sine run: whole periods of the last half.
        let t_end = steps as f64 * dt;
        let window = f.map(|f| {
            let periods = (0.5 * t_end * f + 1e-9).floor() as usize;
            (f, periods, t_end - periods as f64 / f)
        });
        let mut fit_f2 = window.map(|(f, ..)| SineFit::new(TAU * f));
        let mut fit_eps = fit_f2;
        let mut load_sum = (0.0, 0usize);

        let mut samples = Vec::with_capacity(steps / output_every + 2);
        let mut snapshots = Vec::new();
        let record = |sim: &RigSim<'_>, out: &mut Vec<Sample>| -> Result<(), SimulateError> {
            let s = make_sample(sim, run_rig.as_ref(), r);
            if let Some(q) = non_finite(&s) {
                return Err(SimulateError::NonFinite {
                    run: label.clone(),
                    quantity: q,
                    time: s.time,
                });
            }
            out.push(s);
            Ok(())
        };
        record(&sim, &mut samples)?;
        // Snapshots at the step ends nearest to 0, Δ, 2Δ, … (Δ the snapshot interval).
        let mut next_snapshot = 0.0;
        if let Some(every) = snapshot_interval {
            snapshots.push(snapshot(&model, &sim));
            next_snapshot += every;
        }
        let (mut passages, mut stuck_max) = (0.0, sim.sample().stuck);
        for i in 1..=steps {
            let t0 = sim.state().time();
            sim.step().map_err(dynamics(&label, t0))?;
            let rs = sim.sample();
            passages += rs.spin_rate.abs() * dt / model.spacing();
            stuck_max = stuck_max.max(rs.stuck);
            if free_mode {
                // The step was chosen for `c_max`; the tread may have outrun it.
                let speed = rs.spin_rate.abs() * r;
                if let Err(source) = model.check_time_step(dt, speed) {
                    return Err(dynamics(&label, rs.time)(source));
                }
            }
            if let (Some((_, _, t_start)), Some(ff), Some(fe), Some(rr)) =
                (window, fit_f2.as_mut(), fit_eps.as_mut(), run_rig.as_ref())
            {
                if rs.time > t_start + 1e-9 * dt {
                    if !rs.loads.f2.is_finite() {
                        return Err(SimulateError::NonFinite {
                            run: label.clone(),
                            quantity: "F2",
                            time: rs.time,
                        });
                    }
                    ff.add(rs.time, rs.loads.f2);
                    fe.add(rs.time, rr.slip_angle(rs.time));
                    load_sum.0 += rs.loads.p;
                    load_sum.1 += 1;
                }
            }
            if i % output_every == 0 || i == steps {
                record(&sim, &mut samples)?;
            }
            if let Some(every) = snapshot_interval {
                if rs.time >= next_snapshot - 0.5 * dt {
                    snapshots.push(snapshot(&model, &sim));
                    while next_snapshot <= rs.time + 0.5 * dt {
                        next_snapshot += every;
                    }
                }
            }
            if i % report_every == 0 {
                progress(((k * steps + i) as f64 / total).min(1.0));
            }
        }
        let response = match (window, fit_f2, fit_eps) {
            (Some((f, periods, t_start)), Some(ff), Some(fe)) => {
                let fail = |what: &'static str| SimulateError::NonFinite {
                    run: label.clone(),
                    quantity: what,
                    time: t_end,
                };
                let cf = ff.solve().ok_or_else(|| fail("F2 fit"))?;
                let ce = fe.solve().ok_or_else(|| fail("ε fit"))?;
                let (af, pf) = amplitude_phase(cf);
                let (ae, pe) = amplitude_phase(ce);
                let load = load_sum.0 / load_sum.1.max(1) as f64;
                let ch = steady::characteristics(tyre, load).map_err(|source| {
                    SimulateError::Steady {
                        run: label.clone(),
                        source,
                    }
                })?;
                let gain = af / ae;
                let wavelength = match &scenario.inputs {
                    Inputs::Rig(rig) if rig.speed.is_constant() => Some(rig.speed.value(0.0) / f),
                    _ => None,
                };
                Some(ResponsePoint {
                    frequency: f,
                    wavelength,
                    load,
                    slip_amplitude: ae,
                    f2_amplitude: af,
                    f2_mean: cf[2],
                    gain,
                    cornering_stiffness: ch.cornering_stiffness,
                    gain_ratio: gain / ch.cornering_stiffness,
                    phase_deg: wrap_angle(pf - pe).to_degrees(),
                    periods,
                    window: [t_start, t_end],
                })
            }
            _ => None,
        };
        let events = sim.event_counts();
        let warnings = chatter_warning(events.touchdowns, passages, stuck_max, dt, dt_max)
            .into_iter()
            .collect();
        runs.push(Run {
            label,
            drive_frequency: *f,
            initial_loads: steady.loads,
            initial_d2: steady.d2,
            samples,
            snapshots,
            events,
            passages,
            warnings,
            response,
        });
    }
    progress(1.0);
    Ok(Simulation {
        scenario: scenario.name.clone(),
        mode: scenario.mode(),
        nodes,
        dt,
        damping,
        duration,
        steps,
        output_every,
        runs,
    })
}

fn make_sample(sim: &RigSim<'_>, run: Option<&RunRig>, r: f64) -> Sample {
    let s: RigSample = sim.sample();
    let v = s.hub.velocity;
    let heading = match run {
        Some(rr) => s.hub.yaw + rr.slip_angle(s.time),
        None => {
            if v[0] == 0.0 && v[1] == 0.0 {
                s.hub.yaw
            } else {
                v[1].atan2(v[0])
            }
        }
    };
    let edges = (s.alpha1.is_finite() && s.alpha2.is_finite()).then_some(ContactEdges {
        alpha1: s.alpha1,
        alpha2: s.alpha2,
        contact_length: r * (s.alpha2 - s.alpha1),
    });
    Sample {
        time: s.time,
        hub: s.hub,
        heading,
        speed: v[0].hypot(v[1]),
        slip_angle: s.slip_angle,
        d2: s.d2,
        loads: s.loads,
        ground_force: s.ground_force,
        ground_m3: s.ground_m3,
        edges,
        stuck: s.stuck,
    }
}

/// The first non-finite quantity of a sample.
fn non_finite(s: &Sample) -> Option<&'static str> {
    let l = &s.loads;
    let h = &s.hub;
    let checks: [(&'static str, &[f64]); 9] = [
        ("F1", &[l.f1]),
        ("F2", &[l.f2]),
        ("P", &[l.p]),
        ("M2", &[l.m2]),
        ("M3", &[l.m3]),
        ("hub position", &h.position),
        ("hub velocity", &h.velocity),
        ("hub angles", &[h.yaw, h.yaw_rate, h.spin, h.spin_rate]),
        ("ground force", &s.ground_force),
    ];
    checks
        .iter()
        .find(|(_, xs)| xs.iter().any(|x| !x.is_finite()))
        .map(|(q, _)| *q)
}

fn snapshot(model: &RingModel, sim: &RigSim<'_>) -> TreadSnapshot {
    let st = sim.state();
    let t = model.tread_displacements(st);
    TreadSnapshot {
        time: st.time(),
        phi: t.phi,
        u: t.u,
        v: t.v,
        w: t.w,
        stuck: sim.stuck().to_vec(),
        positions: st.positions().to_vec(),
        reactions: sim.reactions().to_vec(),
        hub: st.disc(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chatter_warning_allows_one_landing_per_passage_and_the_patch_growth() {
        let dt_max = 1e-5;
        // Steady rolling: one landing per passage.
        assert!(chatter_warning(1000, 1000.0, 8, 0.8e-5, dt_max).is_none());
        // A patch that grows from nothing to 40 nodes over 10 passages.
        assert!(chatter_warning(52, 10.0, 40, 0.8e-5, dt_max).is_none());
        // Too few passages to judge (a wheel at rest, or nearly).
        assert!(chatter_warning(50, 0.0, 10, 0.8e-5, dt_max).is_none());
        assert!(chatter_warning(50, 9.9, 10, 0.8e-5, dt_max).is_none());
        // Six landings per passage beyond the growth.
        let w = chatter_warning(612, 100.0, 10, 0.8e-5, dt_max).expect("a warning");
        assert!((w.value - 6.0).abs() < 1e-12 && w.limit == 1.5);
        assert!(
            w.message.contains("0.80 of the stability limit"),
            "{}",
            w.message
        );
        // Either side of the limit: 1.5 per passage beyond the allowance of 10 + 2.
        assert!(chatter_warning(1500 + 10 + 2 + 1, 1000.0, 10, 1e-6, dt_max).is_some());
        assert!(chatter_warning(1500 + 10 + 2 - 1, 1000.0, 10, 1e-6, dt_max).is_none());
    }

    const GOOD: &str = r#"
name = "test"
description = "a test scenario"
duration = 0.5
output_interval = 1e-3

[numerics]
nodes = 64
damping = 30.0

[rig]
speed = 5.0
slip_angle_deg = { table = [[0.0, 0.0], [0.1, 2.0], [0.2, 2.0], [0.2, -1.0]] }
load = 300
"#;

    fn error_of(text: &str) -> String {
        Scenario::from_toml_str(text, "s.toml")
            .unwrap_err()
            .to_string()
    }

    fn assert_has(msg: &str, parts: &[&str]) {
        for p in parts {
            assert!(msg.contains(p), "`{p}` not in: {msg}");
        }
    }

    #[test]
    fn good_file_parses() {
        let s = Scenario::from_toml_str(GOOD, "dir/test.toml").unwrap();
        assert_eq!(s.name(), "test");
        assert_eq!(s.description(), "a test scenario");
        assert_eq!(s.mode(), Mode::Rig);
        assert_eq!((s.nodes(), s.damping(), s.dt()), (64, 30.0, None));
        assert_eq!(s.output_interval(), Some(1e-3));
        let rig = s.rig().unwrap();
        assert_eq!(rig.speed, Channel::Constant(5.0));
        assert_eq!(rig.vertical, VerticalInput::Load(Channel::Constant(300.0)));
        assert_eq!(rig.path_curvature, Channel::Constant(0.0));
        assert_eq!(s.run_frequencies(), vec![None]);
    }

    /// The ```toml blocks of `text` whose lines start with `prefix` (after indentation).
    fn toml_blocks(text: &str, prefix: &str) -> Vec<String> {
        let mut blocks = Vec::new();
        let mut current: Option<String> = None;
        for line in text.lines() {
            let Some(l) = line.trim_start().strip_prefix(prefix) else {
                continue;
            };
            let l = l.strip_prefix(' ').unwrap_or(l);
            match (&mut current, l.trim()) {
                (None, "```toml") => current = Some(String::new()),
                (Some(_), "```") => blocks.push(current.take().unwrap()),
                (Some(b), _) => {
                    b.push_str(l);
                    b.push('\n');
                }
                _ => {}
            }
        }
        blocks
    }

    #[test]
    fn documented_examples_parse() {
        // The two file-format examples on `Scenario` (rig and free mode) and the one in the
        // README's "Simulation" section.
        let docs = toml_blocks(include_str!("scenario.rs"), "///");
        assert_eq!(docs.len(), 2);
        let rig = Scenario::from_toml_str(&docs[0], "doc.toml").unwrap();
        assert_eq!(rig.name(), "my-step");
        assert_eq!(
            (rig.nodes(), rig.dt(), rig.damping()),
            (128, Some(2e-4), 60.0)
        );
        assert_eq!(rig.snapshot_interval(), Some(0.1));
        let free = Scenario::from_toml_str(&docs[1], "doc.toml").unwrap();
        assert_eq!(free.mode(), Mode::Free);
        let readme = include_str!("../../../../README.md");
        let section = &readme[readme.find("## Simulation").unwrap()..];
        let section = &section[..section[3..].find("\n## ").unwrap()];
        let blocks = toml_blocks(section, "");
        assert_eq!(blocks.len(), 1);
        let r = Scenario::from_toml_str(&blocks[0], "README.md").unwrap();
        assert_eq!((r.name(), r.nodes()), ("my-step", 128));
    }

    #[test]
    fn every_builtin_parses_and_is_named_after_its_file() {
        let names = Scenario::builtin_names();
        assert_eq!(
            names,
            [
                "constant",
                "slip-step",
                "sine-steer",
                "load-step",
                "speed-ramp",
                "curve-entry"
            ]
        );
        for name in names {
            let s = Scenario::builtin(name).unwrap();
            assert_eq!(s.name(), name);
            assert!(!s.description().is_empty());
            assert_eq!(s.mode(), Mode::Rig);
            let path = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("scenarios")
                .join(format!("{name}.toml"));
            assert_eq!(Scenario::from_path(&path).unwrap(), s);
        }
        let sine = Scenario::builtin("sine-steer").unwrap();
        assert_eq!(
            sine.run_frequencies(),
            [Some(0.5), Some(1.0), Some(2.0), Some(4.0)]
        );
        let e = Scenario::builtin("nope").unwrap_err().to_string();
        assert_has(&e, &["`nope`", "constant, slip-step", "curve-entry"]);
    }

    #[test]
    fn builtins_match_the_issue() {
        let deg = PI / 180.0;
        let c = Scenario::builtin("constant").unwrap();
        let rig = c.rig().unwrap();
        assert_eq!(rig.speed.value(0.1), 20.0);
        assert!((rig.slip_angle.value(0.1) - deg).abs() < 1e-15);
        assert_eq!(rig.vertical, VerticalInput::Load(Channel::Constant(300.0)));
        assert_eq!(c.duration(), 0.3);

        let s = Scenario::builtin("slip-step").unwrap();
        let rig = s.rig().unwrap();
        let c = rig.speed.value(0.0);
        assert_eq!(c, 2.0);
        let SlipAngleInput::Channel(Channel::Table(p)) = &rig.slip_angle else {
            panic!("{:?}", rig.slip_angle)
        };
        // Ramped over 1 mm of travel, run for ≥ 0.5 m after it.
        assert!(((p[1][0] - p[0][0]) * c - 1e-3).abs() < 1e-12);
        assert!((s.duration() - p[1][0]) * c >= 0.5);
        assert_eq!(rig.slip_angle.value(0.0), 0.0);

        let l = Scenario::builtin("load-step").unwrap();
        let VerticalInput::Load(p) = &l.rig().unwrap().vertical else {
            panic!()
        };
        assert_eq!(
            (p.value(0.0), p.value(0.05), p.value(0.3)),
            (300.0, 400.0, 400.0)
        );
        assert_eq!(p.value(0.05 - 1e-12), 300.0);

        let r = Scenario::builtin("speed-ramp").unwrap();
        let sp = &r.rig().unwrap().speed;
        assert_eq!((sp.value(0.0), sp.max()), (5.0, 25.0));

        let e = Scenario::builtin("curve-entry").unwrap();
        let rig = e.rig().unwrap();
        let k = &rig.path_curvature;
        let Channel::Table(p) = k else { panic!() };
        assert!(((p[1][0] - p[0][0]) * rig.speed.value(0.0) - 1.0).abs() < 1e-12);
        assert!((k.value(1.0) - 1.0 / 30.0).abs() < 1e-15);
        assert_eq!(k.value(0.0), 0.0);
    }

    #[test]
    fn schedules_are_piecewise_linear_and_held() {
        let c = Channel::Table(vec![[0.1, 1.0], [0.3, 3.0], [0.3, -1.0], [0.5, 0.0]]);
        assert_eq!(c.value(-1.0), 1.0);
        assert_eq!(c.value(0.1), 1.0);
        assert!((c.value(0.2) - 2.0).abs() < 1e-15);
        assert!((c.value(0.3 - 1e-9) - 3.0).abs() < 1e-7);
        assert_eq!(c.value(0.3), -1.0);
        assert!((c.value(0.4) + 0.5).abs() < 1e-15);
        assert_eq!(c.value(0.5), 0.0);
        assert_eq!(c.value(9.0), 0.0);
        assert_eq!((c.max(), c.max_abs(), c.is_constant()), (3.0, 3.0, false));
        let single = Channel::Table(vec![[1.0, 7.0]]);
        assert_eq!((single.value(0.0), single.value(2.0)), (7.0, 7.0));
        assert!(single.is_constant());
        // Degrees to radians on the slip angle.
        let s = Scenario::from_toml_str(GOOD, "t.toml").unwrap();
        let eps = &s.rig().unwrap().slip_angle;
        assert!((eps.value(0.05) - 1f64.to_radians()).abs() < 1e-15);
        assert!((eps.value(0.2) + 1f64.to_radians()).abs() < 1e-15);
    }

    #[test]
    fn sine_lists_make_one_run_each() {
        let text = "duration = 4\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1.5, wavelength_m = [4, 1] }\n";
        let s = Scenario::from_toml_str(text, "s.toml").unwrap();
        assert_eq!(s.run_frequencies(), [Some(0.5), Some(2.0)]);
        let SlipAngleInput::Sine(sine) = &s.rig().unwrap().slip_angle else {
            panic!()
        };
        assert!((sine.amplitude - 1.5f64.to_radians()).abs() < 1e-15);
        assert_eq!(run_label(&s, 1, Some(2.0)), "lambda=1m");
        let text = "duration = 4\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1, frequency_hz = 3 }\n";
        let s = Scenario::from_toml_str(text, "s.toml").unwrap();
        assert_eq!(s.run_frequencies(), [Some(3.0)]);
        assert_eq!(run_label(&s, 0, Some(3.0)), "f=3Hz");
    }

    #[test]
    fn free_mode_parses() {
        let text = "mode = \"free\"\nduration = 0.2\n[free]\ninitial_speed = 10\nload = 300\nyaw_moment = { table = [[0, 0], [0.1, 2]] }\n";
        let s = Scenario::from_toml_str(text, "f.toml").unwrap();
        let f = s.free().unwrap();
        assert_eq!(s.mode(), Mode::Free);
        assert_eq!(f.initial_speed, 10.0);
        let l = f.loads(0.05);
        assert_eq!((l.p, l.f1, l.f2, l.m2), (300.0, 0.0, 0.0, 0.0));
        assert!((l.m3 - 1.0).abs() < 1e-15);
    }

    #[test]
    fn syntax_and_structure_errors_name_the_line_and_key() {
        assert_has(
            &error_of("duration = 0.3\n[rig\nspeed = 2\n"),
            &["s.toml:2", "TOML syntax error"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = 2\nload = 300\nslip = 1\n"),
            &["s.toml:5", "unknown key `rig.slip`", "slip_angle_deg"],
        );
        assert_has(
            &error_of("duration = 0.3\nspeed = 2\n"),
            &["s.toml:2", "unknown key `speed`"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nload = 300\n"),
            &["missing key `rig.speed`"],
        );
        assert_has(
            &error_of("[rig]\nspeed = 2\nload = 300\n"),
            &["missing key `duration`"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = 2\n"),
            &["missing key `rig.load`", "height"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = \"fast\"\nload = 300\n"),
            &[
                "s.toml:3",
                "`rig.speed` has the wrong type",
                "a number, or an inline table",
            ],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = { tabel = [[0, 1]] }\nload = 300\n"),
            &["s.toml:3", "unknown key", "tabel", "table"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = { table = [[0, 1, 2]] }\nload = 300\n"),
            &[
                "s.toml:3",
                "rig.speed.table",
                "breakpoint 0 has 3 numbers",
                "[t (s), value]",
            ],
        );
        assert_has(
            &error_of("mode = \"fly\"\nduration = 0.3\n[rig]\nspeed = 2\nload = 300\n"),
            &["s.toml:1", "`mode`", "rig", "free"],
        );
        assert_has(&error_of("duration = 0.3\n"), &["missing key `rig`"]);
        assert_has(
            &error_of("mode = \"free\"\nduration = 0.3\n[rig]\nspeed = 2\nload = 300\n"),
            &["s.toml:3", "`rig`", "mode = \"rig\""],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = 2\nload = 300\nheight = 0.3\n"),
            &["s.toml:5", "`rig.height`", "not both"],
        );
    }

    #[test]
    fn values_out_of_range_name_key_value_and_range() {
        let cases: [(&str, &[&str]); 12] = [
            ("duration = -1\n[rig]\nspeed = 2\nload = 300\n", &["s.toml:1", "`duration` = -1 s", "> 0 s"]),
            ("duration = nan\n[rig]\nspeed = 2\nload = 300\n", &["`duration` = NaN s"]),
            ("duration = 1\n[numerics]\nnodes = 63\n[rig]\nspeed = 2\nload = 300\n", &["s.toml:3", "`numerics.nodes` = 63", "even, 8 ≤ nodes"]),
            ("duration = 1\n[numerics]\ndamping = -1\n[rig]\nspeed = 2\nload = 300\n", &["s.toml:3", "`numerics.damping` = -1 N·s/(m·rad)", "≥ 0"]),
            ("duration = 1\n[rig]\nspeed = -2\nload = 300\n", &["s.toml:3", "`rig.speed` = -2 m/s", "≥ 0 m/s"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = 95\n", &["s.toml:5", "`rig.slip_angle_deg` = 95 degrees", "-90 < ε < 90"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = { table = [[0, 300], [1, -5]] }\n", &["s.toml:4", "`rig.load.table[1].value` = -5 N", "≥ 0 N"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = 0\n", &["s.toml:4", "`rig.load` = 0 N", "> 0 N at t = 0"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = { table = [[0.5, 300], [0.1, 200]] }\n", &["s.toml:4", "rig.load.table", "times must not decrease"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = 300\nspin_torque = { amplitude_deg = 1, frequency_hz = 2 }\n", &["s.toml:5", "rig.spin_torque", "only allowed for rig.slip_angle_deg"]),
            ("duration = 1\n[rig]\nspeed = { table = [[0, 1], [1, 2]] }\nload = 300\nslip_angle_deg = { amplitude_deg = 1, wavelength_m = 2 }\n", &["rig.slip_angle_deg.wavelength_m", "constant speed"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1, frequency_hz = 1 }\n", &["s.toml:1", "`duration` = 1 s", "≥ 2 periods", "2 s"]),
        ];
        for (text, parts) in cases {
            assert_has(&error_of(text), parts);
        }
        assert_has(
            &error_of("duration = 1\n[rig]\nspeed = 2\nload = 300\npath_curvature = 0.02\nslip_angle_deg = 1\n"),
            &["rig.slip_angle_deg", "no slip angle"],
        );
        assert_has(
            &error_of("duration = 1\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1 }\n"),
            &["exactly one of frequency_hz"],
        );
        assert_has(
            &error_of("duration = 4\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1, frequency_hz = [1, 0] }\n"),
            &["s.toml:5", "`rig.slip_angle_deg.frequency_hz[1]` = 0 Hz", "> 0 Hz"],
        );
    }

    #[test]
    fn a_sine_needs_an_amplitude() {
        assert_has(
            &error_of("duration = 4\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 0, frequency_hz = 1 }\n"),
            &["s.toml:5", "`rig.slip_angle_deg.amplitude_deg` = 0 degrees", "0 < |A| < 90"],
        );
    }

    #[test]
    fn sine_fit_recovers_gain_and_phase() {
        // y = 3 sin(ωt + 0.7) + 0.25, sampled unevenly over 2.5 periods, with a small harmonic.
        let omega = TAU * 1.7;
        let t: Vec<f64> = (0..400)
            .map(|i| 0.3 + 1.47 * (i as f64 / 399.0).powf(1.1))
            .collect();
        let y: Vec<f64> = t
            .iter()
            .map(|t| 3.0 * (omega * t + 0.7).sin() + 0.25)
            .collect();
        let c = fit_sinusoid(&t, &y, omega).unwrap();
        let (a, p) = amplitude_phase(c);
        assert!((a - 3.0).abs() < 1e-12, "{a}");
        assert!((p - 0.7).abs() < 1e-12, "{p}");
        assert!((c[2] - 0.25).abs() < 1e-12);
        // Response of a first-order lag: the fitted phase is −atan(ωτ) relative to the input.
        let tau = 0.05;
        let (gain, phase) = (
            1.0 / (1.0 + (omega * tau).powi(2)).sqrt(),
            -(omega * tau).atan(),
        );
        let input: Vec<f64> = t.iter().map(|t| (omega * t).sin()).collect();
        let output: Vec<f64> = t.iter().map(|t| gain * (omega * t + phase).sin()).collect();
        let (ai, pi) = amplitude_phase(fit_sinusoid(&t, &input, omega).unwrap());
        let (ao, po) = amplitude_phase(fit_sinusoid(&t, &output, omega).unwrap());
        assert!((ao / ai - gain).abs() < 1e-12);
        assert!((wrap_angle(po - pi) - phase).abs() < 1e-12);
        // Too few samples, or all at one phase: no fit.
        assert!(fit_sinusoid(&t[..2], &y[..2], omega).is_none());
        let same: Vec<f64> = (0..10).map(|k| k as f64 / 1.7).collect();
        assert!(fit_sinusoid(&same, &[1.0; 10], omega).is_none());
        assert_eq!(wrap_angle(3.0 * PI), PI);
        assert!((wrap_angle(-1.5 * PI) - 0.5 * PI).abs() < 1e-15);
    }

    #[test]
    fn simulate_rejects_bad_options_before_any_work() {
        let t = crate::Tyre::preset("passenger").unwrap();
        let rolling = RollingTyre::new(&t, crate::Reading::Consistent);
        let s = Scenario::builtin("constant").unwrap();
        let run = |o: SimOptions| {
            simulate(&rolling, t.mass(), &s, &o, &mut |_| {})
                .unwrap_err()
                .to_string()
        };
        assert_has(
            &run(SimOptions {
                nodes: Some(7),
                ..Default::default()
            }),
            &["nodes = 7", "even, 8 ≤ nodes"],
        );
        assert_has(
            &run(SimOptions {
                dt: Some(1e-2),
                ..Default::default()
            }),
            &["dt = 0.01 s", "dt_max", "20 m/s"],
        );
        assert_has(
            &run(SimOptions {
                duration: Some(0.0),
                ..Default::default()
            }),
            &["duration = 0 s"],
        );
        assert_has(
            &run(SimOptions {
                damping: Some(f64::NAN),
                ..Default::default()
            }),
            &["damping = NaN"],
        );
        let h = Scenario::from_toml_str(
            "duration = 0.01\n[rig]\nspeed = 2\nheight = 0.4\n",
            "h.toml",
        )
        .unwrap();
        let e = simulate(&rolling, t.mass(), &h, &SimOptions::default(), &mut |_| {}).unwrap_err();
        assert!(e.is_input_error());
        assert_has(
            &e.to_string(),
            &["h.toml:4", "`rig.height` = 0.4 m", "0 < height < r"],
        );
    }

    #[test]
    fn height_control_starts_at_the_load_of_that_deflection() {
        let t = crate::Tyre::preset("passenger").unwrap();
        let rolling = RollingTyre::new(&t, crate::Reading::Consistent);
        let at_300 = steady::solve(
            &rolling,
            &OperatingPoint::straight(300.0, 0.0),
            SteadyMethod::Exact,
        )
        .unwrap();
        let st =
            load_at_deflection(&rolling, &OperatingPoint::straight(1.0, 0.0), at_300.d2).unwrap();
        assert!((st.loads.p / 300.0 - 1.0).abs() < 1e-9, "{}", st.loads.p);
    }
}
