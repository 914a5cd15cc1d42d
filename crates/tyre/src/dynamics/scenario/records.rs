//! What a simulation records: the options it ran with, the samples, tread snapshots and
//! frequency-response points of each run.

use super::inputs::Mode;
use crate::dynamics::rig::EventCounts;
use crate::dynamics::ring::DiscState;
use crate::dynamics::DiscLoads;
use crate::steady::ValidityWarning;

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
    /// `C_Fα` of the steady theory at `load`, N/rad ([`steady::characteristics`](crate::steady::characteristics)).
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
    /// Warnings about the run's numerics (contact chatter, [`chatter_warning`](super::chatter_warning)).
    pub warnings: Vec<ValidityWarning>,
    /// Frequency response (sine runs).
    pub response: Option<ResponsePoint>,
}

/// The result of [`simulate`](super::simulate).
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
