//! Scenarios (issue 4): what the rig or the applied loads do over time, read from TOML or taken
//! from the built-ins, and [`simulate`], which runs them with [`RigSim`](super::RigSim) and records the time
//! histories (D5.22 rig mode, D5.23 free mode, started from the steady state of D5.24).
//!
//! The file format and the built-ins are documented on [`Scenario`].
//!
//! # Running
//!
//! [`simulate`] builds one [`RingModel`](super::RingModel) with the scenario's `N`, and for each run: solves the
//! steady state at the inputs at `t = 0` (straight, or the circle of `1/κ(0)`; forward; under
//! height control the load whose steady deflection is the commanded height), starts a
//! [`RigSim`](super::RigSim) from it with the damping `c_E`, steps it to the end and records a [`Sample`]
//! every output interval (and a [`TreadSnapshot`] every snapshot interval). Samples are the
//! instantaneous state at the end of a step, so they carry the node-passage ripple of period
//! `ℓ0/c` ([`RigSim::passage_period`](super::RigSim::passage_period)).
//!
//! # Layout
//!
//! One file per stage:
//!
//! * `inputs.rs`: the inputs as functions of time ([`Channel`], [`RigInputs`], [`FreeInputs`])
//!   and the schedule of one run;
//! * `file.rs`: stage 1 of a scenario file (serde types, what each key holds);
//! * `validate.rs`: stage 2, the values and their valid ranges, into a [`Scenario`];
//! * `records.rs`: what a simulation records ([`Sample`], [`Run`], [`Simulation`]);
//! * `steady_start.rs`: the steady state at `t = 0` (D5.24);
//! * `chatter.rs`: the contact-chatter warning of a run;
//! * `work.rs`: the work estimate and its budget ([`WorkEstimate`]);
//! * `driver.rs`: [`simulate`].
//!
//! # Work budget
//!
//! Before any work, [`simulate`] estimates it from the resolved numerics (options over file
//! over defaults) and refuses a simulation above the budget with the estimate and the key or
//! option that set each number ([`SimulateError::TooMuchWork`]): at most
//! [`MAX_NODE_STEPS`] = 2·10⁹ node-steps `N × ⌈T/Δt⌉ × runs` (about a minute), [`MAX_ROWS`] =
//! 10⁷ output rows and [`MAX_SNAPSHOT_VALUES`] = 10⁸ snapshot values. A sine steer must have
//! at least [`MIN_STEPS_PER_PERIOD`] = 20 steps a period.
//!
//! The sine fit of the frequency response is [`super::SineFit`].

mod chatter;
mod driver;
mod file;
mod inputs;
mod records;
mod steady_start;
mod validate;
mod work;

pub use chatter::chatter_warning;
pub use driver::{simulate, simulate_interruptible, SimulateError, DEFAULT_STABILITY_FRACTION};
pub use inputs::{
    Channel, FreeInputs, Inputs, Mode, RigInputs, SineSteer, SlipAngleInput, VerticalInput,
};
pub use records::{
    ContactEdges, ResponsePoint, Run, Sample, SimOptions, Simulation, TreadSnapshot,
};
pub use work::{
    TooMuchWork, WorkEstimate, WorkSource, MAX_NODE_STEPS, MAX_ROWS, MAX_SNAPSHOT_VALUES,
    MIN_STEPS_PER_PERIOD,
};

use std::path::Path;

use crate::toml_file::{self, FileKind, Location, TomlFileError};
use file::{RawScenario, FORMAT};
use validate::Checker;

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

/// The built-in scenarios: `(name, TOML text)`, one file each in `crates/tyre/scenarios/`.
const BUILTINS: [(&str, &str); 6] = [
    ("constant", include_str!("../../../scenarios/constant.toml")),
    (
        "slip-step",
        include_str!("../../../scenarios/slip-step.toml"),
    ),
    (
        "sine-steer",
        include_str!("../../../scenarios/sine-steer.toml"),
    ),
    (
        "load-step",
        include_str!("../../../scenarios/load-step.toml"),
    ),
    (
        "speed-ramp",
        include_str!("../../../scenarios/speed-ramp.toml"),
    ),
    (
        "curve-entry",
        include_str!("../../../scenarios/curve-entry.toml"),
    ),
];

// ---------------------------------------------------------------------------------------------
// Validated scenario.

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
    /// Whether the file gave `numerics.nodes` (else [`DEFAULT_NODES`]).
    nodes_given: bool,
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
    /// Whether the file gave the value of `key` (`duration`, `output_interval`,
    /// `snapshot_interval`, `numerics.dt`, `numerics.nodes`), rather than the default.
    fn given(&self, key: &str) -> bool {
        match key {
            "duration" => true,
            "output_interval" => self.output_interval.is_some(),
            "snapshot_interval" => self.snapshot_interval.is_some(),
            "numerics.dt" => self.dt.is_some(),
            "numerics.nodes" => self.nodes_given,
            _ => false,
        }
    }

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
        let text = toml_file::read(path, FileKind::Scenario)?;
        Scenario::from_toml_str(&text, &path.display().to_string())
    }

    /// Parses and validates a scenario. `origin` names the file in error messages; its stem is
    /// the default name.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Scenario, ScenarioError> {
        let (raw, doc): (RawScenario, _) = toml_file::parse(text, origin, &FORMAT)?;
        let line = |key: &str| doc.nearest_key_line(key);
        Checker::new(origin, FileKind::Scenario, &line).validate(raw)
    }
}

// ---------------------------------------------------------------------------------------------
// Errors.

/// Why a scenario file was rejected.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// An error every TOML file can have: I/O, syntax, unknown or missing key, wrong type, a
    /// number out of range.
    #[error(transparent)]
    File(#[from] TomlFileError),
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

#[cfg(test)]
pub(super) mod tests {
    use std::f64::consts::PI;

    use super::*;

    pub(super) const GOOD: &str = r#"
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

    pub(super) fn error_of(text: &str) -> String {
        Scenario::from_toml_str(text, "s.toml")
            .unwrap_err()
            .to_string()
    }

    pub(super) fn assert_has(msg: &str, parts: &[&str]) {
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
        let docs = toml_blocks(include_str!("mod.rs"), "///");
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
        let readme = include_str!("../../../../../README.md");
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
}
