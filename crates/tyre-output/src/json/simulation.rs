//! The JSON documents of `tyre simulate`: the summary of `--json` and the scenario list of
//! `--list --json`; with the last-half means and final samples the summary table shows too.

use std::path::PathBuf;

use serde::Serialize;
use tyre::dynamics::{EventCounts, Mode, ResponsePoint, Run, Sample, Scenario, Simulation};
use tyre::steady::{DiscLoads, Theory, ValidityWarning};
use tyre::SidewallLaw;

use crate::text::theory_name;

/// Means over the last half of a run.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Means {
    /// `F1`, N.
    pub f1_n: f64,
    /// `F2`, N.
    pub f2_n: f64,
    /// `P`, N.
    pub p_n: f64,
    /// `M2`, N·m.
    pub m2_n_m: f64,
    /// `M3`, N·m.
    pub m3_n_m: f64,
    /// `d2`, 1 (deflection / r).
    pub d2: f64,
    /// `null` when no sample of the last half has a contact.
    pub contact_length_m: Option<f64>,
}

/// The means of `samples` over the last half of their time span (from half the last time).
pub fn last_half_means(samples: &[Sample]) -> Means {
    let end = samples.last().map_or(0.0, |s| s.time);
    let half: Vec<&Sample> = samples.iter().filter(|s| s.time >= 0.5 * end).collect();
    let k = 1.0 / half.len().max(1) as f64;
    let sum = |f: &dyn Fn(&Sample) -> f64| k * half.iter().map(|s| f(s)).sum::<f64>();
    let with_contact: Vec<f64> = half
        .iter()
        .filter_map(|s| s.edges.map(|e| e.contact_length))
        .collect();
    Means {
        f1_n: sum(&|s| s.loads.f1),
        f2_n: sum(&|s| s.loads.f2),
        p_n: sum(&|s| s.loads.p),
        m2_n_m: sum(&|s| s.loads.m2),
        m3_n_m: sum(&|s| s.loads.m3),
        d2: sum(&|s| s.d2),
        contact_length_m: (!with_contact.is_empty())
            .then(|| with_contact.iter().sum::<f64>() / with_contact.len() as f64),
    }
}

/// The last sample of a run, for the summaries.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Final {
    /// Time, s.
    pub time_s: f64,
    /// Loads on the disc (2.8).
    pub loads: DiscLoads,
    /// `d2`, 1 (deflection / r).
    pub d2: f64,
    /// Contact edge `α1`, rad (`None`: no contact).
    pub alpha1_rad: Option<f64>,
    /// Contact edge `α2`, rad.
    pub alpha2_rad: Option<f64>,
    /// Contact length, m.
    pub contact_length_m: Option<f64>,
    /// Tread nodes stuck to the ground.
    pub stuck_nodes: usize,
}

/// The last sample of `run` (`None` when it has none).
pub fn final_of(run: &Run) -> Option<Final> {
    let s = run.samples.last()?;
    Some(Final {
        time_s: s.time,
        loads: s.loads,
        d2: s.d2,
        alpha1_rad: s.edges.map(|e| e.alpha1),
        alpha2_rad: s.edges.map(|e| e.alpha2),
        contact_length_m: s.edges.map(|e| e.contact_length),
        stuck_nodes: s.stuck,
    })
}

#[derive(Serialize)]
struct RunJson<'a> {
    label: &'a str,
    drive_frequency_hz: Option<f64>,
    samples: usize,
    snapshots: usize,
    initial_loads: DiscLoads,
    initial_d2: f64,
    last_half_mean: Means,
    #[serde(rename = "final")]
    last: Option<Final>,
    events: EventCounts,
    node_passages: f64,
    warnings: &'a [ValidityWarning],
}

/// The JSON summary of `tyre simulate --json`.
#[derive(Serialize)]
pub struct SummaryJson<'a> {
    scenario: &'a str,
    description: &'a str,
    mode: Mode,
    tyre: &'a str,
    theory: &'static str,
    sidewall: &'static str,
    nodes: usize,
    dt_s: f64,
    damping_n_s_per_m2: f64,
    duration_s: f64,
    steps_per_run: usize,
    output_every_steps: usize,
    runs: Vec<RunJson<'a>>,
    frequency_response: Option<Vec<ResponsePoint>>,
    files: Vec<String>,
}

/// The JSON summary of `sim`, a run of `scenario` on the tyre named `tyre` with the sidewall
/// law `sidewall` that wrote `files`. Its `theory` is `"finite"`: the time-domain model keeps
/// the tread's exact kinematics (D5), whatever theory gave its initial state.
pub fn summary<'a>(
    scenario: &'a Scenario,
    tyre: &'a str,
    sidewall: SidewallLaw,
    sim: &'a Simulation,
    files: &[PathBuf],
) -> SummaryJson<'a> {
    SummaryJson {
        scenario: scenario.name(),
        description: scenario.description(),
        mode: sim.mode,
        tyre,
        theory: theory_name(Theory::Finite),
        sidewall: sidewall.name(),
        nodes: sim.nodes,
        dt_s: sim.dt,
        damping_n_s_per_m2: sim.damping,
        duration_s: sim.duration,
        steps_per_run: sim.steps,
        output_every_steps: sim.output_every,
        runs: sim
            .runs
            .iter()
            .map(|r| RunJson {
                label: &r.label,
                drive_frequency_hz: r.drive_frequency,
                samples: r.samples.len(),
                snapshots: r.snapshots.len(),
                initial_loads: r.initial_loads,
                initial_d2: r.initial_d2,
                last_half_mean: last_half_means(&r.samples),
                last: final_of(r),
                events: r.events,
                node_passages: r.passages,
                warnings: &r.warnings,
            })
            .collect(),
        frequency_response: sim.frequency_response(),
        files: files.iter().map(|p| p.display().to_string()).collect(),
    }
}

/// One built-in scenario of `tyre simulate --list --json`.
#[derive(Serialize)]
pub struct ScenarioItem<'a> {
    name: &'a str,
    description: &'a str,
    mode: Mode,
    duration_s: f64,
    runs: usize,
}

/// The JSON array of `tyre simulate --list --json`.
pub fn scenario_list(scenarios: &[Scenario]) -> Vec<ScenarioItem<'_>> {
    scenarios
        .iter()
        .map(|s| ScenarioItem {
            name: s.name(),
            description: s.description(),
            mode: s.mode(),
            duration_s: s.duration(),
            runs: s.run_frequencies().len(),
        })
        .collect()
}
