//! Scenarios run end to end through `tyre::dynamics::simulate` (issue 4; D5.22–D5.24).
//!
//! Each test runs one built-in (or a small scenario written here) at a low node count with a
//! shortened duration and checks one physical statement about the time histories: a wheel
//! started in its steady state stays there; after a step in slip angle F2 relaxes to the value
//! of the model's own constant state; after a load step the hub settles at the new deflection;
//! the hub follows a commanded clothoid exactly and F2 builds up to the steady value on the
//! circle; a free wheel under its steady load keeps its speed; the speed ramp needs the force
//! that accelerates the wheel's mass and spins up its inertia; a sinusoidal steer lags by the
//! phase of the stretched string.
//!
//! Samples are instantaneous and carry the node-passage ripple (period `ℓ0/c`), so the
//! comparisons use means over whole passages. The N-discretisation error of the rolling contact
//! is large at N = 64 and 128 (F2 −4.0 % / −5.7 % at 300 N and 20 m/s, −6.3 % at N = 128 and
//! 2 m/s; `tests/dynamics_contact.rs`), so
//! agreement with the *steady solver* is stated with the measured error; the transient
//! statements are checked against the model's own constant state at the same N.
//!
//! Ignored (the built-ins at full length): the README's sine-steer table, and every built-in at
//! N = 64 and 128 against the README's table of built-ins, both asserted:
//! `cargo test -p tyre --release --test simulate_scenarios -- --ignored --nocapture`.

use std::f64::consts::PI;

use tyre::dynamics::{simulate, Sample, Scenario, SimOptions, Simulation, VerticalInput};
use tyre::steady::{characteristics, solve, OperatingPoint, RollingTyre, SteadyMethod};
use tyre::{Reading, Tyre};

fn passenger() -> (RollingTyre, tyre::MassProperties) {
    let t = Tyre::preset("passenger").unwrap();
    (RollingTyre::new(&t, Reading::Consistent), *t.mass())
}

fn run(scenario: &Scenario, options: SimOptions) -> Simulation {
    let (t, m) = passenger();
    simulate(&t, &m, scenario, &options, &mut |_| {}).unwrap()
}

/// `nodes` tread nodes, a sample after every step: the passage means below need the ripple
/// resolved.
fn every_step(nodes: usize) -> SimOptions {
    SimOptions {
        nodes: Some(nodes),
        output_interval: Some(1e-9),
        ..SimOptions::default()
    }
}

fn builtin(name: &str, nodes: usize, duration: Option<f64>) -> Simulation {
    let options = SimOptions {
        duration,
        ..every_step(nodes)
    };
    run(&Scenario::builtin(name).unwrap(), options)
}

fn from_text(text: &str, options: SimOptions) -> Simulation {
    run(
        &Scenario::from_toml_str(text, "test.toml").unwrap(),
        options,
    )
}

/// The model's own constant state at ε = 1°, 2 m/s, 300 N (0.3 s, from the steady state).
fn constant_state(nodes: usize) -> Simulation {
    from_text(
        "duration = 0.3\n[rig]\nspeed = 2.0\nload = 300.0\nslip_angle_deg = 1.0\n",
        every_step(nodes),
    )
}

fn steady_at(
    load: f64,
    eps_deg: f64,
    speed: f64,
    radius: Option<f64>,
) -> tyre::steady::SteadyState {
    let (t, _) = passenger();
    let mut p = OperatingPoint::straight(load, eps_deg.to_radians());
    p.speed = speed;
    p.path_radius = radius;
    solve(&t, &p, SteadyMethod::Exact).unwrap()
}

/// The node-passage period `ℓ0/c`, s.
fn passage(nodes: usize, speed: f64) -> f64 {
    let (t, _) = passenger();
    2.0 * t.tread_radius * (PI / nodes as f64).sin() / speed
}

/// Mean of `f` over the samples in `(t0, t1]`.
fn mean(s: &[Sample], t0: f64, t1: f64, f: impl Fn(&Sample) -> f64) -> f64 {
    let v: Vec<f64> = s
        .iter()
        .filter(|x| x.time > t0 && x.time <= t1)
        .map(f)
        .collect();
    assert!(!v.is_empty(), "no samples in ({t0}, {t1}]");
    v.iter().sum::<f64>() / v.len() as f64
}

/// Mean of `f` over the last `k` whole periods `period` before the end of the run.
fn mean_last(s: &[Sample], period: f64, k: usize, f: impl Fn(&Sample) -> f64) -> f64 {
    let end = s.last().unwrap().time;
    mean(s, end - k as f64 * period, end, f)
}

#[test]
fn constant_state_stays_near_the_steady_state() {
    // Started in the steady state at 300 N, ε = 1°, 20 m/s, under load control, the rolling
    // wheel stays there up to the discretisation error. Measured over the last 60 node passages
    // of 0.15 s: F2 = 69.516 N at N = 64 and 67.998 N at N = 128 against the linear theory's
    // steady 72.331 N (F2/F2_steady = 0.9611 and 0.9401; the finite theory's, which the run
    // starts from, is 67.59 N, D5.28); M3 negative (aligning); one touchdown and one release
    // per passage.
    let mut ratios = Vec::new();
    for (n, published) in [(64, 69.516), (128, 67.998)] {
        let sim = builtin("constant", n, Some(0.15));
        let r = &sim.runs[0];
        let s = &r.samples;
        let st = steady_at(300.0, 1.0, 20.0, None);
        let tp = passage(n, 20.0);
        let f2 = mean_last(s, tp, 60, |x| x.loads.f2);
        let m3 = mean_last(s, tp, 60, |x| x.loads.m3);
        eprintln!(
            "N = {n}: F2 {f2:.3} N (steady {:.3}), M3 {m3:.4} N·m",
            st.loads.f2
        );
        // The initial sample is the steady state itself (D5.24); P is commanded.
        assert!((s[0].loads.p - 300.0).abs() < 1e-9);
        assert!(s.iter().all(|x| (x.loads.p - 300.0).abs() < 1e-9));
        assert!(m3 < 0.0 && st.loads.m3 < 0.0);
        assert!(s.iter().all(|x| x.edges.is_some() && x.stuck >= 1));
        let passages = (0.15 / tp).round() as usize;
        assert!(
            r.events.touchdowns.abs_diff(passages) <= 2,
            "{:?}",
            r.events
        );
        assert!(r.events.releases.abs_diff(passages) <= 2, "{:?}", r.events);
        assert_eq!(r.events.overflows, 0);
        assert!((f2 - published).abs() <= 5e-4, "N = {n}: F2 {f2} N");
        assert!((st.loads.f2 - 72.331).abs() <= 5e-4, "{}", st.loads.f2);
        ratios.push(f2 / st.loads.f2);
    }
    // Within 10 % at N = 64 and 128 (measured −3.9 % and −6.0 % from the linear theory, most of
    // it the linear theory's own error at 300 N; check 1 is in dynamics_contact.rs, the finite
    // theory against the rig in finite_vs_rig.rs).
    assert!(ratios.iter().all(|r| (r - 1.0).abs() < 0.1), "{ratios:?}");
    for (r, published) in ratios.iter().zip([-3.9, -6.0]) {
        assert!((100.0 * (r - 1.0) - published).abs() <= 0.05, "{ratios:?}");
    }
}

#[test]
fn slip_step_relaxes_to_the_constant_state() {
    // ε steps from 0 to 1° (over 1 mm of travel, at t = 0.01 s) at 2 m/s and 300 N. The
    // passage-averaged F2 rises from 0 to the F2 of the model's own constant state at ε = 1°
    // (run here from the steady state) over the relaxation length. N = 128: at N = 64 the
    // 60 mm contact holds only two nodes. Measured: end F2 67.87 N against the constant state's
    // 67.87 N (6.16 % below the linear steady solver's 72.33 N: mostly the linear theory's own
    // error at 300 N, D5.28); F2 reaches 63 % of
    // its final value after 100.0 mm of travel (passage means, so to within a passage of
    // 7.7 mm of travel; stretched string: 86.3 mm, script L).
    let n = 128;
    let sim = builtin("slip-step", n, None);
    let s = &sim.runs[0].samples;
    let constant = constant_state(n);
    let c = &constant.runs[0].samples;
    let tp = passage(n, 2.0);
    let f_constant = mean(c, 0.1, 0.3, |x| x.loads.f2);
    let f_end = mean(s, 0.2, 0.3, |x| x.loads.f2);
    let steady = steady_at(300.0, 1.0, 2.0, None).loads.f2;
    eprintln!("end F2 {f_end:.3} N, constant state {f_constant:.3} N, steady {steady:.3} N");
    // Before the step: straight rolling at ε = 0, F2 = 0 up to round-off.
    assert!(s
        .iter()
        .filter(|x| x.time < 0.01)
        .all(|x| x.loads.f2.abs() < 0.5));
    assert!((f_end / f_constant - 1.0).abs() < 0.01);
    assert!((f_end / steady - 1.0).abs() < 0.2);
    assert!((f_end - 67.876).abs() <= 5e-4, "end F2 {f_end} N");
    assert!(
        (f_constant - 67.875).abs() <= 5e-4,
        "constant {f_constant} N"
    );
    assert!((100.0 * (f_end / steady - 1.0) + 6.16).abs() <= 0.005);
    // Passage means after the step: a small dip, then a rise without setbacks larger than
    // 6 % of the final value (measured 2.6 %), to the end value.
    let t_step = 0.01025;
    let mut means = Vec::new();
    let mut t = t_step;
    while t + tp <= 0.3 {
        means.push(mean(s, t, t + tp, |x| x.loads.f2));
        t += tp;
    }
    assert!(means[0] > -0.1 * f_end, "{means:?}");
    let mut best = f64::MIN;
    for m in &means {
        assert!(*m > best - 0.06 * f_end, "{means:?}");
        best = best.max(*m);
    }
    let k63 = means.iter().position(|m| *m > 0.632 * f_end).unwrap();
    let s63 = (k63 as f64 + 0.5) * tp * 2.0;
    eprintln!("s63 ≈ {:.1} mm", 1e3 * s63);
    assert!((s63 - 0.0863).abs() < 4.0 * tp * 2.0, "s63 = {s63} m");
    assert!((1e3 * s63 - 100.0).abs() <= 0.05, "s63 = {s63} m");
}

#[test]
fn load_step_settles_at_the_new_deflection() {
    // Load control, P jumps 300 → 400 N at 0.05 s (10 m/s, ε = 1°). The hub drops and rings in
    // its vertical mode (≈ 80 ms period; the damping c_E barely reaches it); the mean d2 over
    // the last half is within 10 % of the steady d2 at 400 N. Measured: +4.7 % at N = 128
    // (+8.4 % at N = 64: the load-control deflection excess of the coarse contact).
    let sim = builtin("load-step", 128, None);
    let s = &sim.runs[0].samples;
    let before = steady_at(300.0, 1.0, 10.0, None);
    let after = steady_at(400.0, 1.0, 10.0, None);
    let d2_before = mean(s, 0.0, 0.05, |x| x.d2);
    let d2_after = mean(s, 0.25, 0.5, |x| x.d2);
    eprintln!(
        "d2 before {d2_before:.5} (steady {:.5}), after {d2_after:.5} (steady {:.5})",
        before.d2, after.d2
    );
    assert!((d2_before / before.d2 - 1.0).abs() < 0.05);
    assert!((d2_after / after.d2 - 1.0).abs() < 0.1);
    // The commanded load is what the rig reports (load control).
    for x in s {
        let p = if x.time < 0.05 { 300.0 } else { 400.0 };
        assert!((x.loads.p - p).abs() < 1e-9, "{} {}", x.time, x.loads.p);
    }
    // The contact grows with the load (steady: 53 → 62 mm).
    let len = |x: &Sample| x.edges.map_or(0.0, |e| e.contact_length);
    assert!(mean(s, 0.25, 0.5, len) > mean(s, 0.0, 0.05, len));
}

#[test]
fn curve_entry_follows_the_path_and_builds_the_circle_force() {
    // 1 m straight, then κ ramped 0 → 1/30 m⁻¹ over 1 m (0.1 s) and held, at 10 m/s, ε = 0,
    // 300 N. The rig integrates χ̇ = cκ by the trapezoid rule, exact for a piecewise-linear cκ
    // when the breakpoints (0.1 s, 0.2 s) fall on the step grid, as with dt = 0.1/300 s here:
    // then the heading χ = β + ε equals ∫cκ dt to round-off (with the default step a breakpoint
    // inside a step costs up to Δ(cκ̇) dt²/8 ≈ 6e-8 rad). F2 is 0 on the straight and ends at
    // the steady F2 on the circle R = 30 m (69.50 N, mostly the centripetal force m c²/R =
    // 66.7 N of the wheel); measured 69.08 N (−0.6 %) at N = 64.
    let n = 64;
    let sim = run(
        &Scenario::builtin("curve-entry").unwrap(),
        SimOptions {
            dt: Some(0.1 / 300.0),
            duration: Some(0.45),
            ..every_step(n)
        },
    );
    let s = &sim.runs[0].samples;
    let c = 10.0;
    let k = 1.0 / 30.0;
    let heading = |t: f64| {
        if t <= 0.1 {
            0.0
        } else if t <= 0.2 {
            c * k * (t - 0.1).powi(2) / (2.0 * 0.1)
        } else {
            c * k * (0.05 + (t - 0.2))
        }
    };
    let err = s
        .iter()
        .map(|x| (x.heading - heading(x.time)).abs())
        .fold(0.0, f64::max);
    eprintln!("max heading error {err:e} rad");
    assert!(err < 1e-9);
    // The hub moves along the heading: no kinematic slip, the commanded speed.
    for x in s {
        let v = x.hub.velocity;
        assert!((v[1].atan2(v[0]) - x.heading).abs() < 1e-9);
        assert!((x.speed - c).abs() < 1e-9);
        assert!(x.slip_angle.abs() < 1e-9);
    }
    let circle = steady_at(300.0, 0.0, c, Some(30.0));
    let straight = mean(s, 0.0, 0.1, |x| x.loads.f2);
    let end = mean_last(s, passage(n, c), 30, |x| x.loads.f2);
    eprintln!(
        "F2 straight {straight:.4} N, end {end:.3} N, steady circle {:.3} N",
        circle.loads.f2
    );
    assert!(straight.abs() < 0.5);
    assert!(circle.loads.f2 > 60.0);
    assert!((end / circle.loads.f2 - 1.0).abs() < 0.03);
    // Measured: 69.076 N against the steady circle's 69.496 N (−0.61 %).
    assert!((end - 69.076).abs() <= 5e-4, "end F2 {end} N");
    assert!((circle.loads.f2 - 69.496).abs() <= 5e-4);
}

#[test]
fn free_wheel_under_its_steady_load_keeps_rolling() {
    // Free mode (D5.23): all disc coordinates integrated under the applied P = 300 N, nothing
    // else, from the steady state at 10 m/s. Nothing drives or brakes the wheel and the model
    // has no rolling resistance, so the speed stays (measured max |Δc|/c = 5.4e-3 at N = 64,
    // the node-passage ripple) and the hub rides at the steady height: X3 within 0.3 % (the
    // deflection r − X3 itself is 11 % larger on average, the known excess at N = 64).
    let n = 64;
    let sim = from_text(
        "mode = \"free\"\nduration = 0.3\n[free]\ninitial_speed = 10.0\nload = 300.0\n",
        every_step(n),
    );
    let s = &sim.runs[0].samples;
    let st = steady_at(300.0, 0.0, 10.0, None);
    let (t, _) = passenger();
    let x3 = t.tread_radius * (1.0 - st.d2);
    let dv = s
        .iter()
        .map(|x| (x.speed / 10.0 - 1.0).abs())
        .fold(0.0, f64::max);
    let dx = s
        .iter()
        .map(|x| (x.hub.position[2] / x3 - 1.0).abs())
        .fold(0.0, f64::max);
    eprintln!("max |Δc|/c {dv:e}, max |ΔX3|/X3 {dx:e}");
    assert!(dv < 0.01);
    assert!(dx < 0.01);
    // The reported loads are the applied ones; straight ahead, nothing lateral.
    for x in s {
        assert_eq!((x.loads.p, x.loads.f1, x.loads.f2), (300.0, 0.0, 0.0));
        assert!(x.hub.position[1].abs() < 1e-9 && x.hub.yaw.abs() < 1e-9);
    }
    assert!(s.last().unwrap().hub.position[0] > 0.29 * 10.0);
}

#[test]
fn speed_ramp_needs_the_force_of_mass_and_spin_inertia() {
    // The hub is accelerated at 5 m/s² with a free spin (M2 = 0). Momentum and angular momentum
    // of the whole wheel: F1 + F_ground = m a and −r F_ground = J2 a/r (no slip), so the force on
    // the disc is F1 = (m + J2/r²) a = 145.8 N while the speed ramps, on top of the discrete
    // model's rolling resistance. The steady theory has none, but the touchdowns are inelastic
    // captures (D5.14) and c_E dissipates too: at N = 64 that costs F1 ≈ 8 N at 5 m/s (0.8 N at
    // N = 128, 20 m/s). Measured (N = 64, mean over 0.2–0.5 s): 151.5 N, i.e. 143.4 N above the
    // resistance before the ramp (−1.6 %).
    let sim = builtin("speed-ramp", 64, Some(0.5));
    let s = &sim.runs[0].samples;
    let t = Tyre::preset("passenger").unwrap();
    let (m, j2, r) = (
        t.mass().wheel_mass,
        t.mass().inertia_axle,
        t.geometry().tread_radius(),
    );
    let expected = (m + j2 / (r * r)) * 5.0;
    let f1 = mean(s, 0.2, 0.5, |x| x.loads.f1);
    let f1_before = mean(s, 0.0, 0.1, |x| x.loads.f1);
    eprintln!("F1 during the ramp {f1:.2} N (expected {expected:.2}), before {f1_before:.3} N");
    assert!(((f1 - f1_before) / expected - 1.0).abs() < 0.05);
    assert!(f1_before > 0.0 && f1_before < 0.1 * expected);

    // The speed follows the table.
    let last = s.last().unwrap();
    assert!((last.speed - (5.0 + 5.0 * (last.time - 0.1))).abs() < 1e-9);
}

#[test]
fn sine_steer_lags_like_the_stretched_string() {
    // ε = 1° sin(2π c t/λ) at λ = 1 m, 2 m/s, 300 N, N = 64, 2 s (two whole periods of 0.5 s
    // fitted in the last half). The phase of F2 behind ε is the relaxation lag: −28.1° for the
    // stretched string (script L), measured −27.33°. The gain relative to the model's own
    // static gain (its constant state at ε = 1°) is that of the string, 0.942 at λ = 1 m
    // (measured 0.9445); relative to the steady solver's C_Fα it carries the N = 64 error
    // (measured 0.8716).
    let n = 64;
    let sim = from_text(
        "duration = 2.0\n[rig]\nspeed = 2.0\nload = 300.0\nslip_angle_deg = { amplitude_deg = 1.0, wavelength_m = [1.0] }\n",
        SimOptions {
            nodes: Some(n),
            ..SimOptions::default()
        },
    );
    let response = sim.frequency_response().unwrap();
    assert_eq!(response.len(), 1);
    let p = response[0];
    assert_eq!(sim.runs[0].label, "lambda=1m");
    assert_eq!((p.frequency, p.wavelength, p.periods), (2.0, Some(1.0), 2));
    assert!((p.window[1] - 2.0).abs() < 1e-9 && (p.window[0] - 1.0).abs() < 1e-9);
    assert!((p.slip_amplitude / 1f64.to_radians() - 1.0).abs() < 1e-3);
    let (t, _) = passenger();
    let c_f = characteristics(&t, 300.0).unwrap().cornering_stiffness;
    assert!((p.cornering_stiffness / c_f - 1.0).abs() < 1e-12);
    assert!((p.gain_ratio - p.gain / c_f).abs() < 1e-12);
    let constant = constant_state(n);
    let static_gain = mean(&constant.runs[0].samples, 0.1, 0.3, |x| x.loads.f2) / 1f64.to_radians();
    eprintln!(
        "phase {:.2}°, gain/static {:.4}, gain/C_Fα {:.4}, mean F2 {:.3} N",
        p.phase_deg,
        p.gain / static_gain,
        p.gain_ratio,
        p.f2_mean
    );
    assert!((p.phase_deg + 28.1).abs() < 2.0);
    assert!((p.gain / static_gain - 0.942).abs() < 0.05);
    // The string within 1° and 0.005 at N = 64 (the first-order lag, 0.894 and −26.6°, is
    // outside both); the measured figures to their digits.
    assert!((p.phase_deg + 28.1).abs() < 1.0, "{}", p.phase_deg);
    assert!((p.gain / static_gain - 0.942).abs() < 0.005);
    assert!((p.phase_deg + 27.33).abs() <= 5e-3, "{}", p.phase_deg);
    assert!((p.gain / static_gain - 0.9440).abs() <= 5e-5);
    assert!((p.gain_ratio - 0.8715).abs() <= 5e-5, "{}", p.gain_ratio);
    assert!(p.f2_mean.abs() < 1.0);
}

#[test]
fn snapshots_and_progress() {
    // Tread snapshots every 0.05 s: stuck nodes lie on the plane, the others above it; the
    // relative displacements are small; progress goes from 0 to 1 without stepping back.
    let (t, m) = passenger();
    let s = Scenario::builtin("constant").unwrap();
    let mut fractions = Vec::new();
    let sim = simulate(
        &t,
        &m,
        &s,
        &SimOptions {
            nodes: Some(64),
            duration: Some(0.1),
            snapshot_interval: Some(0.05),
            ..SimOptions::default()
        },
        &mut |f| fractions.push(f),
    )
    .unwrap();
    assert_eq!(fractions.first(), Some(&0.0));
    assert_eq!(fractions.last(), Some(&1.0));
    assert!(fractions.windows(2).all(|w| w[1] >= w[0]));
    let run = &sim.runs[0];
    assert_eq!(run.snapshots.len(), 3);
    assert_eq!(run.samples.len(), sim.steps.div_ceil(sim.output_every) + 1);
    assert!((run.samples.last().unwrap().time - 0.1).abs() < 1e-12);
    for (snap, time) in run.snapshots.iter().zip([0.0, 0.05, 0.1]) {
        assert!((snap.time - time).abs() < sim.dt);
        // The hub moves at 20 m/s along ε = 1°.
        assert!((snap.hub.position[0] - 20.0 * 1f64.to_radians().cos() * snap.time).abs() < 1e-9);
        assert_eq!(snap.phi.len(), 64);
        assert_eq!(snap.positions.len(), 64);
        let stuck = snap.stuck.iter().filter(|s| **s).count();
        assert!(stuck >= 1);
        for j in 0..64 {
            let z = snap.positions[j][2];
            if snap.stuck[j] {
                assert_eq!(z, 0.0);
            } else if z < 0.0 {
                // Only the two free nodes behind the trailing edge may dip below the plane, by
                // O(h²) (they are not captured: D5.15b releases them with the load still
                // downwards; measured −0.65 mm here). At t = 0 the free node in front of the
                // leading edge may too, by O(rh³): the finite steady shape is laid with the
                // material spacing rh, and the projection onto the link lengths ℓ0 < rh pulls
                // it down (measured −8.7 µm, 0.03 rh³; D5.28). It lands in the first step.
                let h = 2.0 * PI / 64.0;
                let behind = snap.stuck[(j + 63) % 64] || snap.stuck[(j + 62) % 64];
                let ahead_at_start = snap.time == 0.0
                    && snap.stuck[(j + 1) % 64]
                    && z > -0.1 * t.tread_radius * h.powi(3);
                assert!(
                    behind || ahead_at_start,
                    "node {j} at z = {z} m, t = {}",
                    snap.time
                );
                assert!(z > -t.tread_radius * h * h, "node {j} at z = {z} m");
            }
            assert!(snap.u[j].abs() < 0.05 && snap.v[j].abs() < 0.05 && snap.w[j].abs() < 0.05);
        }
    }
    let VerticalInput::Load(_) = &s.rig().unwrap().vertical else {
        panic!("constant is load-controlled")
    };
}

/// Every built-in at full length, at N = 64 and 128, against what the README's table of
/// built-ins says of them: each runs without a warning; the load-controlled ones hold P at its
/// command (300 N; `load-step` 400 N after the step); `constant` stays within 10 % of the steady
/// F2 (the discretisation error: measured over the last half −4.1 % at N = 64 and −6.7 % at
/// N = 128); `curve-entry` ends on the circle with no yaw moment (ε = 0: |M3| < 0.01 N·m
/// against the 1.2–1.3 N·m of `constant`); and `sine-steer` at N = 128 gives the README's table
/// (as `sine_steer_scenario_gives_the_readme_table`, here with a sample after every step).
#[test]
#[ignore]
fn study_builtins() {
    let steady_f2 = steady_at(300.0, 1.0, 20.0, None).loads.f2;
    for n in [64usize, 128] {
        for name in Scenario::builtin_names() {
            let start = std::time::Instant::now();
            let sim = builtin(name, n, None);
            eprintln!(
                "{name}: N = {n}, dt = {:.3e} s, {} steps per run, {:.2} s",
                sim.dt,
                sim.steps,
                start.elapsed().as_secs_f64()
            );
            for r in &sim.runs {
                let s = &r.samples;
                let end = s.last().unwrap().time;
                let m = |f: fn(&Sample) -> f64| mean(s, 0.5 * end, end, f);
                eprintln!(
                    "  {}: last half F2 {:.3} N, M3 {:.4} N·m, F1 {:.3} N, P {:.2} N, d2 {:.5}, contact {:.2} mm; touchdowns {}",
                    r.label,
                    m(|x| x.loads.f2),
                    m(|x| x.loads.m3),
                    m(|x| x.loads.f1),
                    m(|x| x.loads.p),
                    m(|x| x.d2),
                    1e3 * m(|x| x.edges.map_or(0.0, |e| e.contact_length)),
                    r.events.touchdowns
                );
                if let Some(p) = r.response {
                    eprintln!(
                        "    f = {} Hz: gain {:.1} N/rad, /C_Fα {:.4}, phase {:.2}°",
                        p.frequency, p.gain, p.gain_ratio, p.phase_deg
                    );
                }
                assert!(r.warnings.is_empty(), "{name}, N = {n}: {:?}", r.warnings);
                let load = if name == "load-step" { 400.0 } else { 300.0 };
                assert!(
                    (m(|x| x.loads.p) - load).abs() < 1e-6,
                    "{name}, N = {n}: P {}",
                    m(|x| x.loads.p)
                );
                if name == "constant" {
                    let error = m(|x| x.loads.f2) / steady_f2 - 1.0;
                    let published = if n == 64 { -4.1 } else { -6.7 };
                    assert!(error.abs() < 0.1, "N = {n}: F2 {error:+.4}");
                    assert!(
                        (100.0 * error - published).abs() <= 0.05,
                        "N = {n}: F2 {:+.3} %, published {published} %",
                        100.0 * error
                    );
                }
                if name == "curve-entry" {
                    assert!(m(|x| x.loads.m3).abs() < 0.01, "N = {n}");
                }
            }
            if name == "sine-steer" && n == 128 {
                let table = [
                    (0.935, -7.11),
                    (0.924, -14.13),
                    (0.884, -27.70),
                    (0.765, -52.29),
                ];
                let response = sim.frequency_response().unwrap();
                assert_eq!(response.len(), table.len());
                for (p, (gain, phase)) in response.iter().zip(table) {
                    assert!((p.gain_ratio - gain).abs() <= 5e-4, "{p:?}");
                    assert!((p.phase_deg - phase).abs() <= 5e-3, "{p:?}");
                }
            }
        }
    }
}

/// Contact chatter is reported (D5.25): at N = 4096, 10 N and 2 m/s (0.1 m of travel, 208
/// node passages), 0.8 of the free ring's stability limit lands 3.4 nodes per node passage
/// beyond the patch's growth and the run carries a warning. The default step at this N is half
/// the limit (`DEFAULT_STABILITY_FRACTION`): 1.01 landings per passage, and no warning. From the
/// finite steady state (D5.24, D5.28) the chatter takes longer to build up than from the linear
/// state the runs used to start from (over the first 0.02 m: 1.5 landings per passage, against
/// 5.3 from the linear start), hence the longer run.
#[test]
fn contact_chatter_at_large_n_near_the_stability_limit_is_reported() {
    let (t, m) = passenger();
    let nodes = 4096;
    let dt_max = tyre::dynamics::RingModel::new(&t, &m, nodes)
        .unwrap()
        .dt_max(2.0);
    let text = "duration = 0.05\n[rig]\nspeed = 2.0\nload = 10.0\nslip_angle_deg = 0.25\n";
    let at = |dt: Option<f64>| {
        let options = SimOptions {
            nodes: Some(nodes),
            dt,
            damping: Some(240.0),
            ..SimOptions::default()
        };
        let sim = from_text(text, options);
        let run = sim.runs[0].clone();
        eprintln!(
            "dt = {:.3} dt_max: {} touchdowns over {:.1} passages, warnings {:?}",
            sim.dt / dt_max,
            run.events.touchdowns,
            run.passages,
            run.warnings
        );
        (sim.dt, run)
    };
    let (_, chattering) = at(Some(0.8 * dt_max));
    assert_eq!(chattering.warnings.len(), 1, "{:?}", chattering.warnings);
    let w = &chattering.warnings[0];
    assert!(
        w.value > 3.0,
        "{} touchdowns per passage beyond growth",
        w.value
    );
    assert!(w.message.contains("reduce the time step"), "{}", w.message);
    let (dt, clean) = at(None);
    let fraction = tyre::dynamics::DEFAULT_STABILITY_FRACTION[1];
    assert!(
        dt <= fraction * dt_max && dt > 0.98 * fraction * dt_max,
        "{dt}"
    );
    assert!(clean.warnings.is_empty(), "{:?}", clean.warnings);
    let per_passage = clean.events.touchdowns as f64 / clean.passages;
    assert!((0.8..2.0).contains(&per_passage), "{per_passage}");
}

/// The README's `sine-steer` table: the built-in scenario as `tyre simulate --scenario
/// sine-steer` runs it (its own numerics: N = 128, the default step and output interval),
/// gain `|F2|/|ε|/C_Fα` and phase at λ = 4, 2, 1, 0.5 m, to the digits the README gives
/// (±0.0005 in gain, ±0.005° in phase), and the gains over the model's own static gain (its
/// constant state at ε = 1°: 0.997, 0.985, 0.943, 0.816, ±0.0005). The fast version is
/// `sine_steer_lags_like_the_stretched_string` above (N = 64, λ = 1 m, 2 s).
#[test]
#[ignore]
fn sine_steer_scenario_gives_the_readme_table() {
    let (t, m) = passenger();
    let scenario = Scenario::builtin("sine-steer").unwrap();
    let sim = simulate(&t, &m, &scenario, &SimOptions::default(), &mut |_| {}).unwrap();
    let response = sim.frequency_response().unwrap();
    // The model's own static gain: its constant state at ε = 1°, N = 128.
    let constant = constant_state(128);
    let static_gain = mean(&constant.runs[0].samples, 0.1, 0.3, |x| x.loads.f2) / 1f64.to_radians();
    // (λ m, gain/C_Fα, phase deg, gain/static gain) of the README.
    let published = [
        (4.0, 0.935, -7.11, 0.997),
        (2.0, 0.924, -14.13, 0.985),
        (1.0, 0.884, -27.70, 0.943),
        (0.5, 0.765, -52.29, 0.816),
    ];
    assert_eq!(response.len(), published.len());
    for (p, (wavelength, gain, phase, own_gain)) in response.iter().zip(published) {
        eprintln!(
            "λ = {:?} m: gain/C_Fα {:.4}, gain/static {:.4}, phase {:.3}°",
            p.wavelength,
            p.gain_ratio,
            p.gain / static_gain,
            p.phase_deg
        );
        assert!(
            (p.gain / static_gain - own_gain).abs() <= 5e-4,
            "λ = {wavelength} m: gain/static {}",
            p.gain / static_gain
        );
        assert_eq!(p.wavelength, Some(wavelength));
        assert!(
            (p.gain_ratio - gain).abs() <= 5e-4,
            "λ = {wavelength} m: gain {}",
            p.gain_ratio
        );
        assert!(
            (p.phase_deg - phase).abs() <= 5e-3,
            "λ = {wavelength} m: phase {}",
            p.phase_deg
        );
    }
}
