//! `tyre plot history` and `tyre plot response`: runs the scenario of `--scenario` (as `tyre
//! simulate` does, [`super::super::simulate::run_simulation`]) and fills the figures of
//! [`crate::plot::simulation`], with the steady theory as reference.
//!
//! * `history`: F₂, M₃ and the contact edges of every run; dashed, the exact steady state
//!   ([`steady::solve`], problem E) at the run's final inputs when they are held at the end of
//!   the run ([`final_point`]).
//! * `response`: the fitted gain `|F₂/ε| / C_Fα` and phase of every sine run against its
//!   frequency; dashed, the first-order relaxation model `1/(1 + iωσ_F/c)` with
//!   `σ_F = σ + a` and the stretched string's response ([`StretchedString::frequency_response`]
//!   at the wave number `k = 2πf/c`), both with the steady contact half-length `a` at the mean
//!   load of the fits.

use std::f64::consts::TAU;

use tyre::dynamics::{Channel, Run, Scenario, SlipAngleInput, VerticalInput};
use tyre::steady::{self, OperatingPoint, RollingTyre, SteadyMethod};
use tyre::stretched_string::StretchedString;
use tyre::Tyre;

use crate::cli::PlotArgs;
use crate::commands::simulate::{run_simulation, scenario_of};
use crate::output::num;
use crate::plot::simulation::{
    gain_and_phase, FrequencyResponse, FrequencySeries, RelaxationModel, SteadyReference,
    TimeHistories, TimeHistory, RELAXATION_SAMPLES,
};
use crate::plot::style::log_spaced;
use crate::Failure;

/// The value of `channel` at the end `t_end` (s) of a run, if it is held there: a constant, or
/// a table whose last breakpoint lies before `t_end`.
fn held(channel: &Channel, t_end: f64) -> Option<f64> {
    let settled = channel.is_constant()
        || matches!(channel, Channel::Table(points) if points.last().is_some_and(|p| p[0] < t_end));
    settled.then(|| channel.value(t_end))
}

/// The steady operating point of a scenario's final inputs, where a steady state is what the
/// run settles to: rig mode under load control, every input held at the end `t_end` (s) of the
/// run (no sine, no ramp still going), no spin torque (the steady solver rolls freely). Straight,
/// or on the circle `R = 1/κ`; forward, leading-edge closure, as the simulation's initial state.
pub fn final_point(scenario: &Scenario, t_end: f64) -> Option<OperatingPoint> {
    let rig = scenario.rig()?;
    let SlipAngleInput::Channel(slip) = &rig.slip_angle else {
        return None;
    };
    let VerticalInput::Load(load) = &rig.vertical else {
        return None;
    };
    let speed = held(&rig.speed, t_end)?;
    let slip = held(slip, t_end)?;
    let curvature = held(&rig.path_curvature, t_end)?;
    let load = held(load, t_end)?;
    if held(&rig.spin_torque, t_end)? != 0.0 {
        return None;
    }
    let mut point = OperatingPoint::straight(load, slip);
    point.speed = speed;
    point.path_radius = (curvature != 0.0).then(|| 1.0 / curvature);
    Some(point)
}

/// The time histories of `run`, NaN edges where it has no contact.
fn history_of(run: &Run, steady: Option<SteadyReference>) -> TimeHistory {
    let s = &run.samples;
    let edge = |f: fn(&tyre::dynamics::ContactEdges) -> f64| -> Vec<f64> {
        s.iter()
            .map(|x| x.edges.as_ref().map_or(f64::NAN, f))
            .collect()
    };
    TimeHistory {
        label: run.label.clone(),
        time: s.iter().map(|x| x.time).collect(),
        f2: s.iter().map(|x| x.loads.f2).collect(),
        m3: s.iter().map(|x| x.loads.m3).collect(),
        alpha1: edge(|e| e.alpha1),
        alpha2: edge(|e| e.alpha2),
        steady,
    }
}

/// `tyre plot history`.
pub fn history(
    args: &PlotArgs,
    tyre: &Tyre,
    rolling: &RollingTyre,
) -> Result<TimeHistories, Failure> {
    let scenario = scenario_of(&args.sim)?;
    let sim = run_simulation(rolling, tyre.mass(), &scenario, &args.sim, None)?;
    let steady = match final_point(&scenario, sim.duration) {
        Some(point) => match steady::solve(rolling, &point, SteadyMethod::Exact) {
            Ok(state) => Some(SteadyReference {
                f2: state.loads.f2,
                m3: state.loads.m3,
                alpha1: state.alpha1,
                alpha2: state.alpha2,
            }),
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
        runs: sim.runs.iter().map(|r| history_of(r, steady)).collect(),
    })
}

/// `tyre plot response`. Exit status 2 (before any simulation) when the scenario has no
/// sinusoidal steer.
pub fn response(
    args: &PlotArgs,
    tyre: &Tyre,
    rolling: &RollingTyre,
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
    let state = steady::solve(rolling, &point, SteadyMethod::Exact)?;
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

    fn scenario(rig: &str, duration: f64) -> Scenario {
        Scenario::from_toml_str(&format!("duration = {duration}\n[rig]\n{rig}\n"), "s.toml")
            .unwrap()
    }

    #[test]
    fn the_reference_is_taken_where_the_inputs_are_held() {
        // A step that is over at 0.2 s: steady at its final value.
        let step = scenario(
            "speed = 2\nload = { table = [[0.1, 300], [0.1, 400]] }\nslip_angle_deg = { table = [[0.01, 0], [0.02, 2]] }",
            0.3,
        );
        let p = final_point(&step, 0.3).unwrap();
        assert_eq!((p.load, p.speed, p.path_radius), (400.0, 2.0, None));
        assert!((p.slip_angle - 2f64.to_radians()).abs() < 1e-15);
        // The same run cut short, in the ramp: nothing held.
        assert!(final_point(&step, 0.015).is_none());
        // A circle of 1/κ.
        let curve = scenario(
            "speed = 10\nload = 300\npath_curvature = { table = [[0.1, 0], [0.2, 0.05]] }",
            0.6,
        );
        assert!((final_point(&curve, 0.6).unwrap().path_radius.unwrap() - 20.0).abs() < 1e-12);
        // Height control, spin torque, sine steer: no steady state to compare with.
        for rig in [
            "speed = 2\nheight = 0.31",
            "speed = 2\nload = 300\nspin_torque = 5",
            "speed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1, frequency_hz = 20 }",
        ] {
            assert!(final_point(&scenario(rig, 0.3), 0.3).is_none(), "{rig}");
        }
        // Free mode.
        let free = Scenario::from_toml_str(
            "mode = \"free\"\nduration = 0.2\n[free]\ninitial_speed = 10\nload = 300\n",
            "f.toml",
        )
        .unwrap();
        assert!(final_point(&free, 0.2).is_none());
    }

    #[test]
    fn log_spacing_hits_both_ends() {
        let f = log_spaced(0.5, 4.0, 4);
        for (a, b) in f.iter().zip([0.5, 1.0, 2.0, 4.0]) {
            assert!((a / b - 1.0).abs() < 1e-12);
        }
    }
}
