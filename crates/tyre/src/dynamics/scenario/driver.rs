//! The simulation driver: [`simulate`] runs a scenario on a tyre and records its runs.

use std::f64::consts::TAU;
use std::ops::ControlFlow;
use std::sync::Arc;

use super::chatter::chatter_warning;
use super::inputs::{Inputs, RunRig, SineSteer, SlipAngleInput};
use super::records::{
    ContactEdges, ResponsePoint, Run, Sample, SimOptions, Simulation, TreadSnapshot,
};
use super::steady_start::{free_steady, rig_steady};
use super::validate::{covers_two_periods, nodes_range, two_periods_range, valid_nodes};
use super::work::{resolves, TooMuchWork, WorkEstimate, WorkSource, MIN_STEPS_PER_PERIOD};
use super::{Scenario, DEFAULT_SAMPLES};
use crate::dynamics::hub::HubDrive;
use crate::dynamics::rig::{RigSample, RigSim};
use crate::dynamics::ring::RingModel;
use crate::dynamics::sine_fit::{amplitude_phase, SineFit};
use crate::dynamics::DynamicsError;
use crate::geometry::wrap_angle;
use crate::params::MassProperties;
use crate::steady::{self, RollingTyre, SteadyError};
use crate::text::fmt_num;
use crate::toml_file::{spaced, Location};

/// Why a simulation could not be run or did not finish.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SimulateError {
    /// An option (or a scenario value that depends on the tyre) is out of range.
    #[error("{option} = {value}{} is not valid: valid range is {range}", spaced(.unit), value = fmt_num(.value))]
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
    #[error("{location}: `{key}` = {value}{} is not valid for this tyre: valid range is {range}", spaced(.unit), value = fmt_num(.value))]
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
    /// The estimated work exceeds the budget ([`super::WorkEstimate`]), checked before any work.
    #[error(transparent)]
    TooMuchWork(#[from] TooMuchWork),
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
    #[error("run `{run}` at t = {time} s: {source}", time = fmt_num(.time))]
    Dynamics {
        /// The run label.
        run: String,
        /// Time, s.
        time: f64,
        /// The model's error.
        #[source]
        source: DynamicsError,
    },
    /// The caller's progress callback asked to stop ([`simulate_interruptible`]), e.g. on Ctrl-C.
    #[error("run `{run}`: interrupted at t = {time} s", time = fmt_num(.time))]
    Interrupted {
        /// The run label.
        run: String,
        /// Time reached, s.
        time: f64,
    },
    /// A recorded quantity became non-finite.
    #[error("run `{run}`: `{quantity}` became non-finite at t = {time} s (the motion left the model's range)", time = fmt_num(.time))]
    NonFinite {
        /// The run label.
        run: String,
        /// Which quantity.
        quantity: &'static str,
        /// Time, s.
        time: f64,
    },
}

impl SimulateError {
    /// Whether the error is caused by the input (options, scenario, tyre), rather than by the
    /// computation (no convergence, a motion outside the model's range).
    pub fn is_input_error(&self) -> bool {
        match self {
            SimulateError::InvalidOption { .. }
            | SimulateError::ScenarioValue { .. }
            | SimulateError::TooMuchWork(_) => true,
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
            SimulateError::NonFinite { .. } | SimulateError::Interrupted { .. } => false,
        }
    }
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

/// Fails unless every frequency of a sine steer is resolved by the step `dt` (s): at least
/// [`MIN_STEPS_PER_PERIOD`] steps a period.
fn check_sine(
    scenario: &Scenario,
    frequencies: &[Option<f64>],
    dt: f64,
) -> Result<(), SimulateError> {
    let Some(f) = frequencies.iter().flatten().copied().reduce(f64::max) else {
        return Ok(());
    };
    if resolves(f, dt) {
        return Ok(());
    }
    // The wavelength of that frequency when the sine was given by wavelengths.
    let wavelength = match &scenario.inputs {
        Inputs::Rig(rig) => match &rig.slip_angle {
            SlipAngleInput::Sine(SineSteer {
                frequencies: fs,
                wavelengths: Some(ls),
                ..
            }) => fs.iter().position(|&x| x == f).map(|i| ls[i]),
            _ => None,
        },
        Inputs::Free(_) => None,
    };
    let (key, value, unit) = match wavelength {
        Some(l) => ("rig.slip_angle_deg.wavelength_m", l, "m"),
        None => ("rig.slip_angle_deg.frequency_hz", f, "Hz"),
    };
    Err(SimulateError::ScenarioValue {
        location: scenario.location(key),
        key,
        value,
        unit,
        range: format!(
            "a sine steer of at most {} Hz at dt = {} s ({MIN_STEPS_PER_PERIOD} steps a period); \
             f = {} Hz has {} steps a period: a dt ≤ {} s would resolve it",
            fmt_num(1.0 / (MIN_STEPS_PER_PERIOD * dt)),
            fmt_num(dt),
            fmt_num(f),
            fmt_num(1.0 / (f * dt)),
            fmt_num(1.0 / (MIN_STEPS_PER_PERIOD * f))
        ),
    })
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
    simulate_interruptible(tyre, mass, scenario, options, &mut |f| {
        progress(f);
        ControlFlow::Continue(())
    })
}

/// As [`simulate`], with a `progress` callback that can stop the run: a
/// [`ControlFlow::Break`] ends it with [`SimulateError::Interrupted`] at the next report (about
/// 200 a run). Front ends that must answer an interrupt (the Python bindings' Ctrl-C) use it.
pub fn simulate_interruptible(
    tyre: &RollingTyre,
    mass: &MassProperties,
    scenario: &Scenario,
    options: &SimOptions,
    progress: &mut dyn FnMut(f64) -> ControlFlow<()>,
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
                "finite, 0 < dt ≤ dt_max = {dt_max:.4e} s (the RATTLE limit at N = {nodes} and {} m/s, D5.20)",
                fmt_num(c_max)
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
    // Where each number came from: the option, the file's key, or the default.
    let source = |option: bool, name: &'static str, key: &'static str| {
        if option {
            WorkSource::Option(name)
        } else if scenario.given(key) {
            WorkSource::Key(key)
        } else {
            WorkSource::Default
        }
    };
    WorkEstimate {
        duration: (
            duration,
            source(options.duration.is_some(), "duration", "duration"),
        ),
        dt: (dt, source(options.dt.is_some(), "dt", "numerics.dt")),
        nodes: (
            nodes,
            source(options.nodes.is_some(), "nodes", "numerics.nodes"),
        ),
        runs: frequencies.len(),
        output_interval: (
            interval,
            source(
                options.output_interval.is_some(),
                "output_interval",
                "output_interval",
            ),
        ),
        snapshot_interval: snapshot_interval.map(|s| {
            let given = options.snapshot_interval.is_some();
            (s, source(given, "snapshot_interval", "snapshot_interval"))
        }),
    }
    .check()?;
    check_sine(scenario, &frequencies, dt)?;

    let free_mode = matches!(scenario.inputs, Inputs::Free(_));
    let total = (steps * frequencies.len()) as f64;
    let report_every = (steps / 200).max(1);
    let mut runs = Vec::with_capacity(frequencies.len());
    let _ = progress(0.0);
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
                    let now = rs.time + 0.5 * dt;
                    // An interval far below the step (one snapshot a step) skips ahead at
                    // once rather than in steps of the interval.
                    if (now - next_snapshot) / every > 1e3 {
                        next_snapshot = every * (now / every).floor();
                    }
                    while next_snapshot <= now {
                        next_snapshot += every;
                    }
                }
            }
            if i % report_every == 0
                && progress(((k * steps + i) as f64 / total).min(1.0)).is_break()
            {
                return Err(SimulateError::Interrupted {
                    run: label,
                    time: i as f64 * dt,
                });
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
    let _ = progress(1.0);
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
    use crate::dynamics::scenario::tests::assert_has;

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
    /// Simulates the scenario `text` with `options` on the passenger tyre and returns the error
    /// (the test fails, rather than hangs, if the work is not refused at once).
    fn refusal(text: &str, options: SimOptions) -> SimulateError {
        let t = crate::Tyre::preset("passenger").unwrap();
        let rolling = RollingTyre::new(&t, crate::Reading::Consistent);
        let s = Scenario::from_toml_str(text, "s.toml").unwrap();
        let start = std::time::Instant::now();
        let e = simulate(&rolling, t.mass(), &s, &options, &mut |_| {}).unwrap_err();
        assert!(start.elapsed().as_secs_f64() < 5.0, "{e}");
        assert!(e.is_input_error(), "{e}");
        e
    }

    const CONSTANT: &str = "duration = 1\n[rig]\nspeed = 2\nload = 300\n";

    #[test]
    fn work_beyond_the_budget_is_refused_with_its_estimate() {
        // The survey's P531 (`--duration 1e9`), P456 (`dt = 1e-12` in the file) and P501
        // (`snapshot_interval = 1e-12`): each ran until killed.
        let e = refusal(
            CONSTANT,
            SimOptions {
                duration: Some(1e9),
                ..Default::default()
            },
        );
        assert!(matches!(e, SimulateError::TooMuchWork(_)), "{e}");
        assert_has(
            &e.to_string(),
            &[
                "duration 1e9 s (option `duration`)",
                "(default)",
                "N = 128 nodes (default)",
                "node-steps",
                "the limit is 2e9",
            ],
        );
        let text =
            "duration = 1\n[numerics]\ndt = 1e-12\nnodes = 64\n[rig]\nspeed = 2\nload = 300\n";
        assert_has(
            &refusal(text, SimOptions::default()).to_string(),
            &[
                "dt 1e-12 s (`numerics.dt` of the scenario)",
                "1e12 steps",
                "N = 64 nodes (`numerics.nodes` of the scenario)",
            ],
        );
        // A [numerics] table without dt: the step is the default (P452 said `numerics.dt`).
        let text = "duration = 1e9\n[numerics]\nnodes = 32\n[rig]\nspeed = 2\nload = 300\n";
        assert_has(
            &refusal(text, SimOptions::default()).to_string(),
            &[
                "(`duration` of the scenario)",
                "s (default) is",
                "N = 32 nodes (`numerics.nodes`",
            ],
        );
        let text = format!("snapshot_interval = 1e-12\n{CONSTANT}");
        assert_has(
            &refusal(
                &text,
                SimOptions {
                    duration: Some(1000.0),
                    ..Default::default()
                },
            )
            .to_string(),
            &[
                "snapshot interval 1e-12 s (`snapshot_interval` of the scenario)",
                "snapshot values",
                "1e8",
            ],
        );
    }

    #[test]
    fn a_sine_steer_the_step_does_not_resolve_is_refused() {
        // The survey's P478: 1 MHz at dt ≈ 1.5 ms ran and printed aliased results.
        let text = "duration = 0.2\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1, frequency_hz = 1e6 }\n";
        let e = refusal(text, SimOptions::default()).to_string();
        assert_has(
            &e,
            &[
                "s.toml:5",
                "`rig.slip_angle_deg.frequency_hz` = 1e6 Hz",
                "20 steps a period",
                "steps a period: a dt ≤ 5e-8 s would resolve it",
            ],
        );
        let text = "duration = 8\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1, wavelength_m = 1e-4 }\n";
        let e = refusal(text, SimOptions::default()).to_string();
        assert_has(
            &e,
            &[
                "`rig.slip_angle_deg.wavelength_m` = 0.0001 m",
                "a dt ≤ 2.5e-6 s",
            ],
        );
    }

    #[test]
    fn a_snapshot_interval_far_below_the_step_takes_one_a_step() {
        // The survey's P501 (`snapshot_interval = 1e-12`): the next snapshot time was advanced
        // by 1e-12 s at a time, 1e9 additions a step.
        let t = crate::Tyre::preset("passenger").unwrap();
        let rolling = RollingTyre::new(&t, crate::Reading::Consistent);
        let text = "duration = 0.01\nsnapshot_interval = 1e-12\n[numerics]\nnodes = 32\n[rig]\nspeed = 2\nload = 300\n";
        let s = Scenario::from_toml_str(text, "s.toml").unwrap();
        let start = std::time::Instant::now();
        let sim = simulate(&rolling, t.mass(), &s, &SimOptions::default(), &mut |_| {}).unwrap();
        assert!(start.elapsed().as_secs_f64() < 10.0);
        let run = &sim.runs[0];
        assert_eq!(
            run.snapshots.len(),
            sim.steps + 1,
            "one snapshot a step and one at t = 0"
        );
    }

    #[test]
    fn a_progress_callback_that_breaks_stops_the_run() {
        // The callback breaks at its third report: the run stops there, not at its end.
        let t = crate::Tyre::preset("passenger").unwrap();
        let rolling = RollingTyre::new(&t, crate::Reading::Consistent);
        let text = "duration = 0.05\n[numerics]\nnodes = 32\n[rig]\nspeed = 2\nload = 300\n";
        let s = Scenario::from_toml_str(text, "s.toml").unwrap();
        let mut reports = Vec::new();
        let e = simulate_interruptible(&rolling, t.mass(), &s, &SimOptions::default(), &mut |f| {
            reports.push(f);
            if reports.len() == 3 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        })
        .unwrap_err();
        let SimulateError::Interrupted { time, .. } = e else {
            panic!("{e}")
        };
        assert_eq!(reports.len(), 3);
        assert!(time > 0.0 && time < 0.05, "{time}");
        assert!(!e.is_input_error());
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
}
