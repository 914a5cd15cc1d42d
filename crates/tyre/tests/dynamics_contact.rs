//! Rig mode, straight rolling with contact (issue 4, check 1; docs/derivation-dynamics.md
//! D5.14–D5.17, D5.22, D5.24).
//!
//! The hub moves at `c(cos ε, sin ε, 0)` at the height `X3 = r(1 − d2)` of the exact steady
//! state (problem E) at load P (position control); the spin is free with `M2 = 0`. Started from
//! the steady state, the simulation should reproduce it on average over whole node-passage
//! periods: P, F2, M3 and the contact edges.
//!
//! The fast tests check the contact machinery (one touchdown and one release per node passage,
//! stuck nodes frozen, links exact, the discrete rolling rate, a periodic damped state), the
//! D5.24 mapping of the steady fields onto the nodes, the start at large N, the energy balance,
//! and a coarse check 1 at 30 N. Check 1 itself (10 N, N up to 8192, within 0.5 %) and the
//! studies behind docs/derivation-dynamics.md D5.25–D5.27 are `#[ignore]`d (minutes in release):
//! `cargo test -p tyre --release --test dynamics_contact -- --ignored --nocapture`.

#![allow(clippy::needless_range_loop)]

use std::f64::consts::{FRAC_PI_2, TAU};

use tyre::dynamics::{RigSample, RigSim, RingModel};
use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::{Reading, Tyre};

/// The damping constant `c_E` (N·s/(m·rad), D5.24) of the short damped runs: damping rate
/// `c_E/(ρr) = 96 s⁻¹`. Without it the undamped lateral ring modes, kicked at every contact event,
/// make the laid contact line wander (F2 drifted from 65 to 147 N in 0.8 s at N = 256, and fell
/// to ≈ 5 N at N = 128).
const C_E: f64 = 60.0;

/// `c_E` of the check-1 runs (D5.26): 240 N·s/(m·rad), damping rate 383 s⁻¹.
const C_E_CHECK1: f64 = 240.0;

fn passenger() -> (RollingTyre, tyre::MassProperties) {
    let t = Tyre::preset("passenger").unwrap();
    (RollingTyre::new(&t, Reading::Consistent), *t.mass())
}

fn steady(load: f64, eps_deg: f64, speed: f64) -> SteadyState {
    let (t, _) = passenger();
    let mut point = OperatingPoint::straight(load, eps_deg.to_radians());
    point.speed = speed;
    solve(&t, &point, SteadyMethod::Exact).unwrap()
}

fn model(n: usize) -> RingModel {
    let (t, mass) = passenger();
    RingModel::new(&t, &mass, n).unwrap()
}

/// `m` steps per node passage `ℓ0/c`.
fn rig<'m>(model: &'m RingModel, st: &SteadyState, m: f64) -> RigSim<'m> {
    let dt = model.link_length() / st.operating_point.speed / m;
    RigSim::from_steady(model, st, dt).unwrap()
}

/// Largest relative link residual `|c_k|/ℓ0²` (about twice the relative length error) of the
/// links with at least one free end. The rig projects to 1e-7, and a landing node is then put
/// on the plane (below 1e-10 with the earlier tolerance of 1e-12): the tests allow 2e-7.
fn free_link_residual(sim: &RigSim<'_>, model: &RingModel) -> f64 {
    let pos = sim.state().positions();
    let stuck = sim.stuck();
    let n = pos.len();
    let l0sq = model.link_length().powi(2);
    (0..n)
        .filter(|&k| !(stuck[k] && stuck[(k + 1) % n]))
        .map(|k| {
            let (a, b) = (pos[k], pos[(k + 1) % n]);
            let d: f64 = (0..3).map(|c| (b[c] - a[c]).powi(2)).sum();
            (d - l0sq).abs() / l0sq
        })
        .fold(0.0, f64::max)
}

#[test]
fn steady_fields_on_the_nodes_carry_the_steady_load() {
    // D5.24 mapping and the ring route (D5.17): the discrete potential's hub force, evaluated on
    // the steady fields at the nodes (before any projection), is the steady P. Measured ratio
    // 0.99959 at N = 256 (0.99963 at N = 1024 and 4096). The linearised fields violate the exact
    // link lengths by 2.8e-3 (relative) at 300 N: that is what the projection onto (D5.6), and
    // then the dynamics, change.
    let (t, _) = passenger();
    let r = t.tread_radius;
    let st = steady(300.0, 0.0, 0.0);
    let n = 256;
    let model = model(n);
    let mut state = model.spin_up(0.0).unwrap();
    let x3 = r * (1.0 - st.d2);
    let h = TAU / n as f64;
    let sh = &st.shape;
    let interp = |y: &[f64], a: f64| {
        let i = sh
            .alpha
            .partition_point(|x| *x <= a)
            .clamp(1, sh.alpha.len() - 1)
            - 1;
        let s = (a - sh.alpha[i]) / (sh.alpha[i + 1] - sh.alpha[i]);
        y[i] + s * (y[i + 1] - y[i])
    };
    {
        let pos = state.positions_mut();
        for j in 0..n {
            let phi = h * j as f64;
            let a = st.alpha1 + (phi - FRAC_PI_2 - st.alpha1).rem_euclid(TAU);
            let (u, v, w) = (
                interp(&sh.radial, a),
                interp(&sh.circumferential, a),
                interp(&sh.lateral, a),
            );
            let (s, c) = phi.sin_cos();
            pos[j] = [
                r * ((1.0 + u) * c - v * s),
                r * w,
                x3 + r * (-(1.0 + u) * s - v * c),
            ];
        }
    }
    let mut disc = state.disc();
    disc.position = [0.0, 0.0, x3];
    state.set_disc(disc);
    let (_, dg) = model.potential_gradient(&state).unwrap();
    let p = -dg[2];
    assert!((p / 300.0 - 1.0).abs() < 1e-3, "ring-route P = {p} N");
}

#[test]
fn rolling_contact_has_one_touchdown_and_one_release_per_node_passage() {
    // N = 64, 300 N, ε = 1°, c = 5 m/s, 16 steps per passage, 30 passages, damped (undamped,
    // the free tread's vibrations at N = 64 make the leading node leave the plane now and then:
    // 39 landings and 37 releases).
    let model = model(64);
    let st = steady(300.0, 1.0, 5.0);
    let mut sim = rig(&model, &st, 16.0).with_damping(C_E);
    // The first 10 passages settle the start (D5.24); then count 30.
    sim.run_mean(10 * 16).unwrap();
    let start = sim.event_counts();
    let passages = 30;
    let mut spin = 0.0;
    for _ in 0..passages {
        let mean = sim.run_mean(16).unwrap();
        spin += mean.spin_rate / passages as f64;
        // Stuck nodes sit on the plane where they landed, at rest.
        let s = sim.state();
        for j in 0..64 {
            if sim.stuck()[j] {
                assert_eq!(s.positions()[j], sim.anchors()[j]);
                assert_eq!(s.positions()[j][2], 0.0);
                assert_eq!(s.velocities()[j], [0.0; 3]);
            }
        }
        assert!(free_link_residual(&sim, &model) < 2e-7);
    }
    let c = sim.event_counts();
    assert_eq!(c.overflows, 0);
    let (touchdowns, releases) = (c.touchdowns - start.touchdowns, c.releases - start.releases);
    // Touchdowns are predicted (D5.15c) and met within the tolerance, without the full-step
    // trial that locates the releases.
    let predicted = c.predicted - start.predicted;
    assert!(
        predicted == touchdowns,
        "{predicted} of {touchdowns} touchdowns predicted: {c:?}"
    );
    assert!(
        touchdowns.abs_diff(passages) <= 1 && releases.abs_diff(passages) <= 1,
        "{touchdowns} touchdowns, {releases} releases in {passages} passages: {c:?}"
    );
    // Landing at the chord ℓ0 per node: the discrete rolling rate is θ̇ = c h/ℓ0 (measured mean
    // 15.9557 rad/s against 15.9553; c/r = 15.9490).
    let h = model.spacing();
    let expected = 5.0 * h / model.link_length();
    assert!((spin / expected - 1.0).abs() < 2e-4, "{spin} vs {expected}");
    // Frozen links between stuck nodes (a landing node is put at height 0 exactly): 3.3e-7.
    assert!(sim.max_frozen_link_error() < 1e-5);
}

#[test]
fn damped_rolling_settles_to_a_periodic_state() {
    // With the steady-state-preserving damping of D5.24 the run becomes periodic with the
    // node-passage period: the averages over two successive blocks of passages agree.
    let model = model(64);
    let st = steady(300.0, 1.0, 5.0);
    let m = 16;
    let mut sim = rig(&model, &st, m as f64).with_damping(C_E);
    sim.run_mean(150 * m).unwrap();
    let a = sim.run_mean(10 * m).unwrap();
    let b = sim.run_mean(10 * m).unwrap();
    let close = |x: f64, y: f64, tol: f64| (x - y).abs() <= tol * x.abs().max(y.abs());
    assert!(close(a.loads.p, b.loads.p, 1e-4), "{a:?} {b:?}");
    assert!(close(a.loads.f2, b.loads.f2, 1e-3), "{a:?} {b:?}");
    assert!(close(a.loads.m3, b.loads.m3, 1e-2), "{a:?} {b:?}");
    assert!(free_link_residual(&sim, &model) < 2e-7);
}

#[test]
fn rig_starts_from_the_steady_state_at_large_n() {
    // D5.24 at N = 2560 (30 N). Before the fix the initial Newton projection diverged
    // for N ≥ 2560 (the contact, spanning only two shape samples, was interpolated linearly in
    // (U, V, W), and the free arc linearly between 1° samples: local length defects of 1–3 % of
    // ℓ0). Now the contact nodes lie on the straight steady contact line, the free arc is
    // interpolated by cubics with the second-order part of (1.4) restored, and the projection
    // falls back to Gauss–Seidel sweeps when Newton fails.
    let n = 2560;
    let model = model(n);
    let st = steady(30.0, 1.0, 5.0);
    let sim = rig(&model, &st, 16.0);
    assert!(free_link_residual(&sim, &model) < 1e-10);
    let stuck = sim.stuck().iter().filter(|s| **s).count();
    let h = model.spacing();
    let expected = (st.alpha2 - st.alpha1) / h;
    assert!(
        (stuck as f64 - expected).abs() <= 1.0,
        "{stuck} vs {expected}"
    );
    // The starting P is not the steady P: the projection (and the sweeps) move the free arc by
    // the O(α²) defect, to which P is sensitive (measured P(t = 0)/P = 1.19 at 10 N, N = 4096).
    let p0 = sim.sample().loads.p;
    eprintln!("P at t = 0: {p0} N");
    assert!((p0 / st.loads.p - 1.0).abs() < 0.25, "P at t = 0: {p0} N");
}

/// The fractional part of the steps per node passage in the check-1 runs: `2 − φ`, the golden
/// rotation. At a whole number of steps per passage every touchdown and release falls at the
/// same phase of its step, so a time average samples one phase of the event error and wanders
/// slowly as the phase drifts (±0.17 % in F2 at 10 N, N = 2048, 16 steps; D5.15c). With this
/// fraction the event phases spread evenly over the step.
const PHASE: f64 = 0.381_966;

/// `φ − 1 = 1 − PHASE`, the other golden rotation: `m + GOLDEN` steps per passage spread the
/// event phases as evenly (the benchmark's step, 3.62, is one).
const GOLDEN: f64 = 0.618_034;

/// One check-1 run: straight rolling at `load` (N) and slip angle `eps_deg` (degrees), `speed`
/// (m/s), `n` nodes, `steps` per node passage, damping `c_e`, position control at
/// the steady X3, free spin; `warm` metres of warm-up travel, then the mean over `avg` seconds.
#[derive(Debug, Clone, Copy)]
struct Case {
    load: f64,
    eps_deg: f64,
    speed: f64,
    n: usize,
    steps: f64,
    c_e: f64,
    warm: f64,
    avg: f64,
}

impl Case {
    /// The speed benchmark's case (benches/dynamics.rs): 300 N, ε = 1°, 20 m/s, N = 128,
    /// c_E = 240, at `steps` per node passage, `warm` m of warm-up, then `avg` s.
    fn benchmark(steps: f64, warm: f64, avg: f64) -> Self {
        Self {
            load: 300.0,
            eps_deg: 1.0,
            speed: 20.0,
            n: 128,
            steps,
            c_e: C_E_CHECK1,
            warm,
            avg,
        }
    }

    fn small(load: f64, n: usize) -> Self {
        Self {
            load,
            eps_deg: 0.25,
            speed: 5.0,
            n,
            steps: 16.0 + PHASE,
            c_e: C_E_CHECK1,
            warm: 0.3,
            avg: 0.02,
        }
    }
}

/// Means of a check-1 run and the steady states it is compared with.
#[derive(Debug, Clone)]
struct Outcome {
    case: Case,
    /// Relative differences: P (against the steady P at the same X3), and F2, M3, α1, α2
    /// (sub-node edges, D5.16) against the steady state at the simulated mean P.
    rel: [f64; 5],
    /// Relative differences of the means of the node-based edges (`RigSample::node_edges`)
    /// from the steady α1, α2 at the simulated mean P.
    node_rel: [f64; 2],
    /// Mean power put in by the rig, `F1 c cos ε + F2 c sin ε` (W; M2 = 0).
    input_power: f64,
    /// Mean power dissipated by the damping (W).
    damping_power: f64,
    /// Mean rate of kinetic energy removed at touchdowns (W).
    touchdown_power: f64,
}

fn check1(case: Case) -> Outcome {
    let model = model(case.n);
    let at_height = steady(case.load, case.eps_deg, case.speed);
    let mut sim = rig(&model, &at_height, case.steps).with_damping(case.c_e);
    let warm_steps = (case.warm / case.speed / sim.dt()).ceil() as usize;
    sim.run_mean(warm_steps).unwrap();
    let steps = (case.avg / sim.dt()).ceil() as usize;
    let (before, t0) = (sim.event_counts(), sim.state().time());
    let mut mean = RigSample::default();
    let mut damping_power = 0.0;
    let k = 1.0 / steps as f64;
    for _ in 0..steps {
        sim.step().unwrap();
        let s = sim.step_average();
        mean.loads.p += k * s.loads.p;
        mean.loads.f1 += k * s.loads.f1;
        mean.loads.f2 += k * s.loads.f2;
        mean.loads.m3 += k * s.loads.m3;
        mean.alpha1 += k * s.alpha1;
        mean.alpha2 += k * s.alpha2;
        mean.node_edges[0] += k * s.node_edges[0];
        mean.node_edges[1] += k * s.node_edges[1];
        damping_power += k * sim.damping_power();
    }
    let after = sim.event_counts();
    let elapsed = sim.state().time() - t0;
    let at_load = steady(mean.loads.p, case.eps_deg, case.speed);
    let rel = [
        mean.loads.p / at_height.loads.p - 1.0,
        mean.loads.f2 / at_load.loads.f2 - 1.0,
        mean.loads.m3 / at_load.loads.m3 - 1.0,
        mean.alpha1 / at_load.alpha1 - 1.0,
        mean.alpha2 / at_load.alpha2 - 1.0,
    ];
    let (se, ce) = case.eps_deg.to_radians().sin_cos();
    let out = Outcome {
        case,
        rel,
        node_rel: [
            mean.node_edges[0] / at_load.alpha1 - 1.0,
            mean.node_edges[1] / at_load.alpha2 - 1.0,
        ],
        input_power: case.speed * (mean.loads.f1 * ce + mean.loads.f2 * se),
        damping_power,
        touchdown_power: (after.touchdown_loss - before.touchdown_loss) / elapsed,
    };
    eprintln!(
        "| {} N | {}° | {} m/s | {} | {:.2} | {} | {:+.2} % | {:+.2} % | {:+.2} % | {:+.2} % | {:+.2} % | {:.3} W | {:.3} W |",
        case.load,
        case.eps_deg,
        case.speed,
        case.n,
        case.steps,
        case.c_e,
        100.0 * rel[0],
        100.0 * rel[1],
        100.0 * rel[2],
        100.0 * rel[3],
        100.0 * rel[4],
        out.input_power,
        out.damping_power
    );
    out
}

const HEADER: &str = "| load | ε | c | N | steps/passage | c_E | P | F2 | M3 | α1 | α2 | rig power | damping power |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|";

/// First-order Richardson extrapolation `2e(2N) − e(N)` of a relative difference, and the
/// ratio `e(N)/e(2N)` (2 for first order).
fn richardson(coarse: f64, fine: f64) -> (f64, f64) {
    (2.0 * fine - coarse, coarse / fine)
}

/// Check 1, coarse version for CI: 30 N, ε = 0.25°, 5 m/s, N = 1024 and 2048. Measured
/// (N = 2048): P −0.77 %, F2 −1.04 %, M3 −1.15 % (at 30 N the geometric nonlinearity of D5.25
/// is about −0.8 % in P and −1 % in F2); the edges converge at first order (α1 +3.84 → +1.88 %,
/// α2 +9.37 → +4.73 %, ratios 2.04 and 1.98; Richardson −0.08 % and +0.08 %). Energy: the rig's
/// power equals the damping's (0.22 W; D5.26, the peel-off loss at the trailing kink).
#[test]
fn check1_coarse_at_30_n() {
    eprintln!("{HEADER}");
    let coarse = check1(Case::small(30.0, 1024));
    let fine = check1(Case::small(30.0, 2048));
    for k in 0..3 {
        assert!(
            fine.rel[k].abs() < 0.015,
            "quantity {k}: {:+.4}",
            fine.rel[k]
        );
    }
    for k in 3..5 {
        let (extrapolated, ratio) = richardson(coarse.rel[k], fine.rel[k]);
        assert!((1.6..2.5).contains(&ratio), "edge {k}: ratio {ratio}");
        assert!(extrapolated.abs() < 0.01, "edge {k}: {extrapolated:+.4}");
    }
    for o in [&coarse, &fine] {
        let dissipated = o.damping_power + o.touchdown_power;
        assert!(
            (o.input_power / dissipated - 1.0).abs() < 0.05,
            "rig {} W, dissipated {dissipated} W",
            o.input_power
        );
    }
    // The measured figures above (D5.25) to their published digits, ±0.005 points of per
    // cent: P, F2, M3 at N = 2048, the edges at both N and extrapolated.
    let published = [
        ("P", fine.rel[0], -0.77),
        ("F2", fine.rel[1], -1.04),
        ("M3", fine.rel[2], -1.15),
        ("α1, N = 1024", coarse.rel[3], 3.84),
        ("α1, N = 2048", fine.rel[3], 1.88),
        ("α2, N = 1024", coarse.rel[4], 9.37),
        ("α2, N = 2048", fine.rel[4], 4.73),
        (
            "α1 extrapolated",
            richardson(coarse.rel[3], fine.rel[3]).0,
            -0.08,
        ),
        (
            "α2 extrapolated",
            richardson(coarse.rel[4], fine.rel[4]).0,
            0.08,
        ),
    ];
    for (name, got, want) in published {
        assert!(
            (100.0 * got - want).abs() <= 0.005 + 1e-9,
            "{name}: {:+.4} %, published {want:+} %",
            100.0 * got
        );
    }
    assert!(
        (fine.input_power - 0.22).abs() <= 0.005,
        "rig power {} W",
        fine.input_power
    );
}

/// Check 1 (issue 4): straight rolling at 10 N (where the linearised model holds: the
/// geometric nonlinearity is −0.27 % in P, D5.25), ε = 0.25° (the peel-off loss of D5.26 grows
/// as ε²), 5 m/s, c_E = 240, N = 2048, 4096, 8192 (2, 4 and 8 nodes per half contact).
/// P, F2 and M3 within 0.5 % at N = 4096 and 8192; the edges converge at first order in h
/// and their Richardson extrapolation (N = 4096, 8192) is within 0.5 %; 32.38 steps per
/// passage instead of 16.38 change the differences by < 0.15 % (of the quantity). Asserts
/// D5.25's table (the rows at 16.38 steps, the row at 32.38, the extrapolated edges) to its
/// published digits (±0.005 points of per cent), the ratios of successive edge differences
/// (2.01, 2.01 for α1, 1.97, 1.98 for α2, ±0.005), the node-based edges (α1/α2 +9.5/+9.8 % at
/// N = 4096, +4.8 % at 8192, ±0.05 points) and the stuck run's excess over the continuum
/// contact at each end, about 0.37 h (±0.015 h).
/// About one minute in release.
#[test]
#[ignore]
fn check1_straight_rolling_converges_to_the_steady_state() {
    eprintln!("{HEADER}");
    let runs: Vec<Outcome> = [2048, 4096, 8192]
        .iter()
        .map(|&n| check1(Case::small(10.0, n)))
        .collect();
    for o in &runs[1..] {
        for k in 0..3 {
            assert!(
                o.rel[k].abs() < 5e-3,
                "N = {}: quantity {k}: {:+.4}",
                o.case.n,
                o.rel[k]
            );
        }
    }
    for k in 3..5 {
        for w in runs.windows(2) {
            let (_, ratio) = richardson(w[0].rel[k], w[1].rel[k]);
            assert!((1.6..2.5).contains(&ratio), "edge {k}: ratio {ratio}");
        }
        let (extrapolated, _) = richardson(runs[1].rel[k], runs[2].rel[k]);
        assert!(extrapolated.abs() < 5e-3, "edge {k}: {extrapolated:+.4}");
    }
    let fine_dt = check1(Case {
        steps: 32.0 + PHASE,
        ..Case::small(10.0, 4096)
    });
    for k in 0..5 {
        let change = (fine_dt.rel[k] - runs[1].rel[k]).abs();
        assert!(change < 2e-3, "quantity {k}: Δt changes it by {change}");
        assert!(change < 1.5e-3, "quantity {k}: Δt changes it by {change}");
    }
    // D5.25's table: (row, outcome, [P, F2, M3, α1, α2] in per cent).
    let table = [
        ("N = 2048", &runs[0], [-0.43, -0.37, -0.33, 5.43, 13.20]),
        ("N = 4096", &runs[1], [-0.38, -0.37, -0.20, 2.70, 6.70]),
        ("N = 8192", &runs[2], [-0.37, -0.38, -0.36, 1.35, 3.38]),
        (
            "N = 4096, 32.38 steps",
            &fine_dt,
            [-0.38, -0.38, -0.34, 2.71, 6.68],
        ),
    ];
    let mut mismatches = Vec::new();
    let mut compare = |name: String, got: f64, want: f64, half_digit: f64| {
        if (got - want).abs() > half_digit + 1e-9 {
            mismatches.push(format!("{name}: {got:+.4}, published {want:+}"));
        }
    };
    for (row, o, want) in table {
        for k in 0..5 {
            compare(
                format!("{row}, quantity {k} (%)"),
                100.0 * o.rel[k],
                want[k],
                0.005,
            );
        }
    }
    for (k, extrapolated, ratios) in [(3, -0.01, [2.01, 2.01]), (4, 0.07, [1.97, 1.98])] {
        let (e, _) = richardson(runs[1].rel[k], runs[2].rel[k]);
        compare(
            format!("edge {k}, Richardson (%)"),
            100.0 * e,
            extrapolated,
            0.005,
        );
        for (i, w) in runs.windows(2).enumerate() {
            let (_, ratio) = richardson(w[0].rel[k], w[1].rel[k]);
            compare(format!("edge {k}, ratio {i}"), ratio, ratios[i], 0.005);
        }
    }
    // The node-based edges, and their excess over the steady edges in node spacings h.
    let st = steady(10.0, 0.25, 5.0);
    for (o, want) in [(&runs[1], [9.5, 9.8]), (&runs[2], [4.8, 4.8])] {
        let h = TAU / o.case.n as f64;
        let excess = [
            o.node_rel[0] * st.alpha1.abs() / h,
            o.node_rel[1] * st.alpha2.abs() / h,
        ];
        eprintln!(
            "N = {}: node-based edges {:+.3} %, {:+.3} %, {:.3} h and {:.3} h beyond the steady edges",
            o.case.n,
            100.0 * o.node_rel[0],
            100.0 * o.node_rel[1],
            excess[0],
            excess[1]
        );
        for i in 0..2 {
            compare(
                format!("N = {}, node-based edge {i} (%)", o.case.n),
                100.0 * o.node_rel[i],
                want[i],
                0.05,
            );
            compare(
                format!("N = {}, edge {i}: excess (h)", o.case.n),
                excess[i],
                0.37,
                0.015,
            );
        }
    }
    for (n, nodes) in [(2048, 2.0), (4096, 4.0), (8192, 8.0)] {
        let per_half_contact = (st.alpha2.abs() / (TAU / n as f64)).round();
        compare(
            format!("N = {n}: nodes per half contact"),
            per_half_contact,
            nodes,
            0.0,
        );
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

/// The tables of D5.25–D5.26: the difference from the steady state against load (geometric
/// nonlinearity), slip angle (the peel-off loss ∝ ε²) and damping (the speed: `study_speed_at_30_n`;
/// the power: `study_peel_off_power`). Asserts D5.25's
/// table (P, F2, M3 at ε = 0.25° and 1°, per load) and the damping dependence of the peel-off
/// loss (30 N, ε = 1°: P −1.77/−1.34/−1.22 % at c_E = 60/240/960) to their published digits:
/// ±0.005 points of per cent (±0.05 where one decimal is published).
#[test]
#[ignore]
fn study_check1_tables() {
    eprintln!("{HEADER}");
    // (load N, N, [P, F2, M3] at ε = 0.25°, [P, F2, M3] at ε = 1°), per cent.
    let table = [
        (10.0, 4096, [-0.38, -0.37, -0.20], [-1.86, -0.34, -0.65]),
        (30.0, 2048, [-0.77, -1.04, -1.15], [-1.34, -0.97, -1.32]),
        (100.0, 1024, [-1.77, -2.84, -3.55], [-2.01, -2.71, -3.30]),
        (300.0, 512, [-3.06, -6.44, -8.52], [-3.20, -6.35, -8.54]),
    ];
    // Every mismatch is collected, so that one run lists them all.
    let mut mismatches = Vec::new();
    for (load, n, quarter, one) in table {
        for (eps_deg, want) in [(0.25, quarter), (1.0, one)] {
            let o = check1(Case {
                eps_deg,
                ..Case::small(load, n)
            });
            for k in 0..3 {
                if (100.0 * o.rel[k] - want[k]).abs() > 0.005 + 1e-9 {
                    mismatches.push(format!(
                        "{load} N, ε = {eps_deg}°, quantity {k}: {:+.4} %, published {:+} %",
                        100.0 * o.rel[k],
                        want[k]
                    ));
                }
            }
        }
    }
    for (c_e, p) in [(60.0, -1.77), (960.0, -1.22)] {
        let o = check1(Case {
            c_e,
            eps_deg: 1.0,
            ..Case::small(30.0, 2048)
        });
        if (100.0 * o.rel[0] - p).abs() > 0.005 + 1e-9 {
            mismatches.push(format!(
                "c_E = {c_e}: P {:+.4} %, published {p:+} %",
                100.0 * o.rel[0]
            ));
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

/// The standing tyre (c = 0, ε = 0) at the steady X3, damped (c_E = 240), mean over the second
/// half of 0.4 s: the static discrete model against the linear theory, i.e. the geometric
/// nonlinearity alone. Asserts D5.25's P/steady − 1: −0.27 % (10 N, N = 4096), −0.75 % (30 N,
/// N = 2048), −1.74 % (100 N, N = 1024) and −3.12 % (300 N, N = 512), ±0.005 points; the
/// edges symmetric.
#[test]
#[ignore]
fn study_standing_tyre() {
    for (load, n, published, half_digit) in [
        (10.0, 4096, -0.27, 0.005),
        (30.0, 2048, -0.75, 0.005),
        (100.0, 1024, -1.74, 0.005),
        (300.0, 512, -3.12, 0.005),
    ] {
        let model = model(n);
        let st = steady(load, 0.0, 0.0);
        let dt = 0.5 * model.dt_max(0.0);
        let mut sim = RigSim::from_steady(&model, &st, dt)
            .unwrap()
            .with_damping(C_E_CHECK1);
        let steps = (0.2 / dt) as usize;
        sim.run_mean(steps).unwrap();
        let mean = sim.run_mean(steps).unwrap();
        let p = 100.0 * (mean.loads.p / load - 1.0);
        eprintln!(
            "standing {load} N, N = {n}: P/steady − 1 = {p:+.3} %, α1 {:.6}, α2 {:.6} (steady ±{:.6})",
            mean.alpha1, mean.alpha2, st.alpha2
        );
        assert!(
            (p - published).abs() <= half_digit + 1e-9,
            "{load} N: {p:+.4} %, published {published:+} %"
        );
        assert!(
            (mean.alpha1 + mean.alpha2).abs() < 1e-3 * mean.alpha2,
            "edges {} {}",
            mean.alpha1,
            mean.alpha2
        );
    }
}

/// The time-step error of the speed benchmark's case (benches/dynamics.rs): 300 N, ε = 1°,
/// 20 m/s, N = 128, c_E = 240, at 2, 3, 4, 6, 8 and 16 steps per node passage plus `PHASE`,
/// and at 3 plus `GOLDEN` (2.38 is ≈ 0.7·dt_max), averaged over 1 s (1350 passages) after 1 s,
/// against 32.38 steps per passage, in per cent of the quantity. Asserts the table of D5.27
/// to its published digits (±0.005 points) and the claim it backs: 3.62 steps per passage is
/// the coarsest step with all five quantities within 0.5 % (3.38 is not).
#[test]
#[ignore]
fn study_benchmark_time_step() {
    eprintln!("{HEADER}");
    let case = |steps| Case::benchmark(steps, 20.0, 1.0);
    let reference = check1(case(32.0 + PHASE));
    // (steps per passage, P, F2, M3, α1, α2 in per cent) of D5.27.
    let published = [
        (2.0 + PHASE, [0.01, -0.00, 1.21, -0.31, -1.36]),
        (3.0 + PHASE, [-0.01, -0.00, 0.53, -0.09, -0.51]),
        (3.0 + GOLDEN, [-0.01, -0.00, 0.46, -0.06, -0.42]),
        (4.0 + PHASE, [-0.01, 0.01, 0.33, -0.02, -0.23]),
        (6.0 + PHASE, [-0.01, 0.01, 0.19, 0.02, -0.06]),
        (8.0 + PHASE, [-0.01, 0.01, 0.12, 0.02, -0.02]),
        (16.0 + PHASE, [-0.00, 0.00, 0.02, 0.01, -0.00]),
    ];
    for (steps, want) in published {
        let o = check1(case(steps));
        let d: [f64; 5] =
            std::array::from_fn(|k| 100.0 * ((1.0 + o.rel[k]) / (1.0 + reference.rel[k]) - 1.0));
        eprintln!("{steps:.2} steps per passage: P, F2, M3, α1, α2 against 32.38: {d:+.3?} %");
        for k in 0..5 {
            assert!(
                (d[k] - want[k]).abs() <= 0.005 + 1e-9,
                "{steps:.2} steps, quantity {k}: {:+.4} %, published {:+.2} %",
                d[k],
                want[k]
            );
        }
        let within = d.iter().all(|x| x.abs() < 0.5);
        assert_eq!(within, steps > 3.5, "{steps:.2} steps: {d:?}");
    }
}

/// The sub-node edges (D5.16) hardly depend on the time step. In the benchmark's case
/// (N = 128, 300 N, ε = 1°, 20 m/s), against 16.38 steps per node passage:
/// * α1 at 4.38 steps within 0.1 % (measured over 1 s: −0.02 %; +0.56 % with the trapezoid
///   rule over the pieces). Its time mean is sub-sampled within each piece, because a node
///   lands with a finite vertical speed and the root of the first free node's gap is not smooth
///   at a touchdown.
/// * α2 at 4.38 steps within 0.4 % (measured over 1 s: −0.24 %; +0.76 % without the
///   correction). It reads the heights of the released nodes corrected for the Störmer–Verlet
///   lag `(Δt²/12)a_z` of a node started from rest.
#[test]
fn sub_node_edges_hardly_depend_on_the_time_step() {
    let case = |steps| Case::benchmark(steps, 4.0, 0.25);
    let (coarse, fine) = (check1(case(4.0 + PHASE)), check1(case(16.0 + PHASE)));
    let change = |k: usize| (1.0 + coarse.rel[k]) / (1.0 + fine.rel[k]) - 1.0;
    assert!(
        change(3).abs() < 1e-3,
        "α1 changes by {:+.3} %",
        100.0 * change(3)
    );
    assert!(
        change(4).abs() < 4e-3,
        "α2 changes by {:+.3} %",
        100.0 * change(4)
    );
}

/// The time-step error at 20 m/s, 30 N, ε = 0.25°, N = 2048: 2, 4, 8 and 16 steps per node
/// passage plus `PHASE` (D5.20: at 20 m/s the stability limit is 1.6 steps per passage), in
/// per cent of the quantity against 16.38 steps. Asserts D5.25's figures: 4.38 steps within
/// 0.35 % in all five quantities (P 0.00, F2 +0.03, M3 +0.31, α1 −0.02, α2 −0.09 %, ±0.005
/// points), and 2.38 steps, 0.65 of the stability limit (±0.005), missing M3 by 1.11 % (±0.005
/// points).
#[test]
#[ignore]
fn study_time_step() {
    eprintln!("{HEADER}");
    let case = |m: f64| Case {
        speed: 20.0,
        steps: m + PHASE,
        ..Case::small(30.0, 2048)
    };
    let reference = check1(case(16.0));
    let against_reference = |o: &Outcome| -> [f64; 5] {
        std::array::from_fn(|k| 100.0 * ((1.0 + o.rel[k]) / (1.0 + reference.rel[k]) - 1.0))
    };
    let outcomes: Vec<(f64, [f64; 5])> = [2.0, 4.0, 8.0]
        .iter()
        .map(|&m| (m + PHASE, against_reference(&check1(case(m)))))
        .collect();
    for (steps, d) in &outcomes {
        eprintln!("{steps:.2} steps per passage: P, F2, M3, α1, α2 against 16.38: {d:+.3?} %");
    }
    let m = model(2048);
    let coarse_fraction = m.link_length() / 20.0 / (2.0 + PHASE) / m.dt_max(20.0);
    eprintln!("2.38 steps per passage: {coarse_fraction:.4} of the stability limit");
    let mut mismatches = Vec::new();
    let d438 = outcomes[1].1;
    for (k, want) in [0.00, 0.03, 0.31, -0.02, -0.09].iter().enumerate() {
        if (d438[k] - want).abs() > 0.005 + 1e-9 {
            mismatches.push(format!(
                "4.38 steps, quantity {k}: {:+.4} %, published {want:+.2} %",
                d438[k]
            ));
        }
    }
    if (outcomes[0].1[2] - 1.11).abs() > 0.005 + 1e-9 {
        mismatches.push(format!(
            "2.38 steps, M3: {:+.4} %, published +1.11 %",
            outcomes[0].1[2]
        ));
    }
    if (coarse_fraction - 0.65).abs() > 0.005 + 1e-9 {
        mismatches.push(format!(
            "2.38 steps: {coarse_fraction:.4} of the stability limit, published 0.65"
        ));
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
    assert!(d438.iter().all(|x| x.abs() < 0.35), "4.38 steps: {d438:?}");
    assert!(
        outcomes[0].1[2].abs() > 0.5,
        "2.38 steps: {:?}",
        outcomes[0].1
    );
}

/// `study_time_step`, coarse version for CI: 30 N, ε = 0.25°, 20 m/s, N = 1024, 0.01 s of
/// averaging, 4.38 steps per node passage against 16.38: P, F2 and the edges within 0.2 %, M3
/// within 1.5 % (measured: P −0.00, F2 +0.07, α1 +0.08, α2 −0.07 %, M3 +0.96 %; at N = 2048
/// all five are within 0.35 %, `study_time_step`).
#[test]
fn time_step_error_at_20_m_s_coarse() {
    eprintln!("{HEADER}");
    let case = |m: f64| Case {
        speed: 20.0,
        steps: m + PHASE,
        avg: 0.01,
        ..Case::small(30.0, 1024)
    };
    let (coarse, fine) = (check1(case(4.0)), check1(case(16.0)));
    let d: [f64; 5] =
        std::array::from_fn(|k| 100.0 * ((1.0 + coarse.rel[k]) / (1.0 + fine.rel[k]) - 1.0));
    eprintln!("4.38 steps per passage against 16.38: {d:+.3?} %");
    for k in [0, 1, 3, 4] {
        assert!(d[k].abs() < 0.2, "quantity {k}: {d:?}");
    }
    assert!(d[2].abs() < 1.5, "M3: {d:?}");
}

/// Check 5 at 30 N (D5.27): ε = 0.25°, N = 2048, 16.38 steps per passage, at 2, 5 and 20 m/s.
/// Asserts the published statement: P and F2 (against the steady state) agree within 0.05 %
/// between the three speeds (measured spreads 0.042 and 0.011 points) and M3 within 0.5 % of
/// itself (0.39 points), and the first-order edge error depends on the speed (α2 +3.8, +4.7,
/// +8.1 %, ±0.05 points).
#[test]
#[ignore]
fn study_speed_at_30_n() {
    eprintln!("{HEADER}");
    let runs: Vec<Outcome> = [2.0, 5.0, 20.0]
        .iter()
        .map(|&speed| {
            check1(Case {
                speed,
                ..Case::small(30.0, 2048)
            })
        })
        .collect();
    let spread = |k: usize| {
        let (lo, hi) = runs
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), o| {
                (lo.min(o.rel[k]), hi.max(o.rel[k]))
            });
        100.0 * (hi - lo)
    };
    eprintln!(
        "spread over 2, 5, 20 m/s (points of per cent): P {:.4}, F2 {:.4}, M3 {:.4}",
        spread(0),
        spread(1),
        spread(2)
    );
    let mut mismatches = Vec::new();
    for (o, want) in runs.iter().zip([3.8, 4.7, 8.1]) {
        if (100.0 * o.rel[4] - want).abs() > 0.05 + 1e-9 {
            mismatches.push(format!(
                "{} m/s: α2 {:+.4} %, published {want:+} %",
                o.case.speed,
                100.0 * o.rel[4]
            ));
        }
    }
    for (k, limit) in [(0, 0.05), (1, 0.05), (2, 0.5)] {
        if spread(k) >= limit {
            mismatches.push(format!(
                "quantity {k}: spread {:.4} points, published within {limit} %",
                spread(k)
            ));
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

/// The power balance of the peel-off loss (D5.26): 30 N, ε = 1°, c_E = 240 unless stated.
/// Asserts the published figures: the damping power 3.45, 3.43, 3.45 W at N = 1024, 2048,
/// 4096 (5 m/s; the rig's 3.40 W at N = 2048), 8.7, 10.1, 9.8 W at c_E = 60, 240, 960
/// (20 m/s, N = 2048; the rig's 29.0, 14.4, 10.7 W), 1.3 W at 2 m/s, 0.218 W at ε = 0.25°
/// (ratio 15.8 to ε = 1°), and the rolling resistance `P_d/c` at 5 m/s and ε = 1°: 0.61, 0.91,
/// 1.38 N at 10, 100, 300 N (the N of D5.25's table), each to its published digits; that the
/// rig's power equals the dissipated power within 5 % in every run at 2 and 5 m/s; and the
/// 20 m/s, c_E = 60 run after 3 m of warm-up instead of 0.3 m (rig 7.1 W, damping 10.2 W: at
/// 20 m/s the balance does not hold, D5.26).
#[test]
#[ignore]
fn study_peel_off_power() {
    eprintln!("{HEADER}");
    let one_degree = |load: f64, n: usize| Case {
        eps_deg: 1.0,
        ..Case::small(load, n)
    };
    let mut mismatches = Vec::new();
    let mut compare = |name: String, got: f64, want: f64, half_digit: f64| {
        if (got - want).abs() > half_digit + 1e-9 {
            mismatches.push(format!("{name}: {got:.4}, published {want}"));
        }
    };
    let mut all = Vec::new();
    let mut at_2048 = None;
    for (n, want) in [(1024, 3.45), (2048, 3.43), (4096, 3.45)] {
        let o = check1(one_degree(30.0, n));
        compare(
            format!("N = {n}: damping power (W)"),
            o.damping_power,
            want,
            0.005,
        );
        if n == 2048 {
            compare("N = 2048: rig power (W)".into(), o.input_power, 3.40, 0.005);
            at_2048 = Some(o.clone());
        }
        all.push(o);
    }
    let at_2048 = at_2048.unwrap();
    for (c_e, want, rig) in [(60.0, 8.7, 29.0), (240.0, 10.1, 14.4), (960.0, 9.8, 10.7)] {
        let o = check1(Case {
            speed: 20.0,
            c_e,
            ..one_degree(30.0, 2048)
        });
        compare(
            format!("20 m/s, c_E = {c_e}: damping power (W)"),
            o.damping_power,
            want,
            0.05,
        );
        compare(
            format!("20 m/s, c_E = {c_e}: rig power (W)"),
            o.input_power,
            rig,
            0.05,
        );
    }
    let settled = check1(Case {
        speed: 20.0,
        c_e: 60.0,
        warm: 3.0,
        ..one_degree(30.0, 2048)
    });
    eprintln!(
        "20 m/s, c_E = 60, 3 m of warm-up: rig {:.4} W, damping {:.4} W, touchdowns {:.4} W",
        settled.input_power, settled.damping_power, settled.touchdown_power
    );
    compare(
        "20 m/s, c_E = 60, 3 m: rig power (W)".into(),
        settled.input_power,
        7.1,
        0.05,
    );
    compare(
        "20 m/s, c_E = 60, 3 m: damping power (W)".into(),
        settled.damping_power,
        10.2,
        0.05,
    );
    let slow = check1(Case {
        speed: 2.0,
        ..one_degree(30.0, 2048)
    });
    compare(
        "2 m/s: damping power (W)".into(),
        slow.damping_power,
        1.3,
        0.05,
    );
    all.push(slow);
    let quarter = check1(Case::small(30.0, 2048));
    compare(
        "ε = 0.25°: damping power (W)".into(),
        quarter.damping_power,
        0.218,
        0.0005,
    );
    compare(
        "ε = 1° / ε = 0.25°: damping power ratio".into(),
        at_2048.damping_power / quarter.damping_power,
        15.8,
        0.05,
    );
    all.push(quarter);
    for (load, n, want) in [(10.0, 4096, 0.61), (100.0, 1024, 0.91), (300.0, 512, 1.38)] {
        let o = check1(one_degree(load, n));
        let resistance = o.damping_power / o.case.speed;
        eprintln!("{load} N: rolling resistance P_d/c = {resistance:.4} N");
        compare(format!("{load} N: P_d/c (N)"), resistance, want, 0.005);
        all.push(o);
    }
    for o in &all {
        let dissipated = o.damping_power + o.touchdown_power;
        eprintln!(
            "{} N, {}°, {} m/s, N = {}, c_E = {}: rig {:.4} W, damping {:.4} W, touchdowns {:.4} W",
            o.case.load,
            o.case.eps_deg,
            o.case.speed,
            o.case.n,
            o.case.c_e,
            o.input_power,
            o.damping_power,
            o.touchdown_power
        );
        if (o.input_power / dissipated - 1.0).abs() >= 0.05 {
            mismatches.push(format!(
                "{:?}: rig {} W, dissipated {dissipated} W",
                o.case, o.input_power
            ));
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

/// The kink `κ2 = [W']` (rad) of a steady state at its trailing edge, from the sampled shape:
/// the free arc's slope just behind α2 by a four-point one-sided difference minus the
/// contact's; and the same with three points.
fn trailing_kink(st: &SteadyState) -> (f64, f64) {
    let (a, w) = (&st.shape.alpha, &st.shape.lateral);
    let last = st.shape.in_contact.iter().rposition(|c| *c).unwrap();
    let contact_slope = (w[last] - w[last - 1]) / (a[last] - a[last - 1]);
    let eps = st.operating_point.slip_angle;
    assert!((contact_slope + eps.sin()).abs() < 1e-9, "{contact_slope}");
    let h = a[last + 1] - a[last];
    let four =
        (-11.0 * w[last] + 18.0 * w[last + 1] - 9.0 * w[last + 2] + 2.0 * w[last + 3]) / (6.0 * h);
    let three = (-3.0 * w[last] + 4.0 * w[last + 1] - w[last + 2]) / (2.0 * h);
    (four - contact_slope, three - contact_slope)
}

/// The lateral kink `κ2 = [W']` of the steady state at the trailing edge (D5.26), ε = 1°, 5 m/s,
/// from the sampled steady shape (`trailing_kink`: the contact's slope is −sin ε; the free
/// arc's three- and four-point differences agree within 0.3 %). Asserts D5.26's κ2 = 0.036,
/// 0.039, 0.045, 0.056 rad at 10, 30, 100, 300 N (±0.0005), D5.5's 0.114 rad at 3000 N and
/// 20 m/s (D3.15's case), and that the rolling resistance `P_d/c` of `study_peel_off_power`
/// (0.61, 0.69, 0.91, 1.38 N) is 1.1–1.2 times ½T0κ2², the energy per unit length that peeling
/// a strip under the tension T0 at the angle κ2 releases (measured 1.17, 1.17, 1.14, 1.09).
#[test]
fn trailing_kink_of_the_steady_state() {
    let t = Tyre::preset("passenger").unwrap();
    let tension = t.derived(Reading::Consistent).tread_tension;
    for (load, published, resistance) in [
        (10.0, 0.036, 0.61),
        (30.0, 0.039, 0.69),
        (100.0, 0.045, 0.91),
        (300.0, 0.056, 1.38),
    ] {
        let (kink, three) = trailing_kink(&steady(load, 1.0, 5.0));
        let peel = 0.5 * tension * kink * kink;
        eprintln!(
            "{load} N: κ2 = {kink:.5} rad (three points {three:.5}), ½T0κ2² = {peel:.4} N, P_d/c over it {:.3}",
            resistance / peel
        );
        assert!((three / kink - 1.0).abs() < 3e-3);
        assert!((kink - published).abs() <= 5e-4, "{load} N: κ2 {kink}");
        assert!((1.05..1.2).contains(&(resistance / peel)), "{load} N");
    }
    let (kink, _) = trailing_kink(&steady(3000.0, 1.0, 20.0));
    eprintln!("3000 N, 20 m/s: κ2 = {kink:.5} rad");
    assert!((kink - 0.114).abs() <= 5e-4, "3000 N: κ2 {kink}");
}
