//! Rig mode, straight rolling with contact (issue 4, check 1; docs/derivation-dynamics.md
//! D5.14–D5.17, D5.22, D5.24).
//!
//! The hub moves at `c(cos ε, sin ε, 0)` at the height `X3 = r(1 − d2)` of the exact steady
//! state (problem E) at load P (position control); the spin is free with `M2 = 0`. Started from
//! the steady state, the simulation should reproduce it on average over whole node-passage
//! periods: P, F2, M3 and the contact edges.
//!
//! The fast tests check the contact machinery (one touchdown and one release per node passage,
//! stuck nodes frozen, links exact, the discrete rolling rate, a periodic damped state) and the
//! D5.24 mapping of the steady fields onto the nodes, and the start at large N. The agreement
//! with the steady solver is **not** reached yet (docs/derivation-dynamics.md D5.25):
//! `rolling_agrees_with_steady_state` (10 N, N = 4096) and
//! `rolling_agrees_with_steady_state_at_300_and_100_n` are `#[ignore]`d and fail, with the
//! measured numbers in their doc comments. The studies print tables:
//! `cargo test -p tyre --release --test dynamics_contact -- --ignored --nocapture`.

#![allow(clippy::needless_range_loop)]

use std::f64::consts::{FRAC_PI_2, TAU};

use tyre::dynamics::{ReleaseRule, RigSample, RigSim, RingModel};
use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::{Reading, Tyre};

/// The damping constant `c_E` (N·s/m², D5.24) of the damped runs: damping rate
/// `c_E/(ρr) = 96 s⁻¹`. Without it the undamped lateral ring modes, kicked at every contact event,
/// make the laid contact line wander (F2 drifted from 65 to 147 N in 0.8 s at N = 256, and fell
/// to ≈ 5 N at N = 128); with it the run settles to a periodic state whose averages change by
/// ≤ 0.5 % between c_E = 60 and 120.
const C_E: f64 = 60.0;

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
fn rig<'m>(model: &'m RingModel, st: &SteadyState, m: usize) -> RigSim<'m> {
    let dt = model.link_length() / st.operating_point.speed / m as f64;
    RigSim::from_steady(model, st, dt).unwrap()
}

/// Largest relative length error of the links with at least one free end.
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
    // N = 64, 300 N, ε = 1°, c = 5 m/s, 16 steps per passage, 30 passages, undamped.
    let model = model(64);
    let st = steady(300.0, 1.0, 5.0);
    let mut sim = rig(&model, &st, 16);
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
        assert!(free_link_residual(&sim, &model) < 1e-10);
    }
    let c = sim.event_counts();
    assert_eq!(c.overflows, 0);
    // Measured 32 and 30: the start (D5.24) settles with two extra landings.
    assert!(
        c.touchdowns.abs_diff(passages) <= 2 && c.releases.abs_diff(passages) <= 1,
        "{c:?}"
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
    let mut sim = rig(&model, &st, m).with_damping(C_E);
    sim.run_mean(150 * m).unwrap();
    let a = sim.run_mean(10 * m).unwrap();
    let b = sim.run_mean(10 * m).unwrap();
    let close = |x: f64, y: f64, tol: f64| (x - y).abs() <= tol * x.abs().max(y.abs());
    assert!(close(a.loads.p, b.loads.p, 1e-4), "{a:?} {b:?}");
    assert!(close(a.loads.f2, b.loads.f2, 1e-3), "{a:?} {b:?}");
    assert!(close(a.loads.m3, b.loads.m3, 1e-2), "{a:?} {b:?}");
    assert!(free_link_residual(&sim, &model) < 1e-10);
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
    let sim = rig(&model, &st, 16);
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

struct Compared {
    mean: RigSample,
    at_height: SteadyState,
    at_load: SteadyState,
}

/// Damped run: `warm` passages, then the mean over `avg` passages, 16 steps per passage.
fn compare(n: usize, load: f64, warm: usize, avg: usize) -> Compared {
    let model = model(n);
    let at_height = steady(load, 1.0, 5.0);
    let m = 16;
    let mut sim = rig(&model, &at_height, m).with_damping(C_E);
    sim.run_mean(warm * m).unwrap();
    let mean = sim.run_mean(avg * m).unwrap();
    let at_load = steady(mean.loads.p, 1.0, 5.0);
    eprintln!(
        "N = {n:4}, X3 of {load} N: P {:+.4}; at the simulated P = {:.3} N: F2 {:+.4}, M3 {:+.4}, α1 {:+.4}, α2 {:+.4} (relative differences); F1 {:.3} N, stuck {}",
        mean.loads.p / at_height.loads.p - 1.0,
        mean.loads.p,
        mean.loads.f2 / at_load.loads.f2 - 1.0,
        mean.loads.m3 / at_load.loads.m3 - 1.0,
        mean.alpha1 / at_load.alpha1 - 1.0,
        mean.alpha2 / at_load.alpha2 - 1.0,
        mean.loads.f1,
        mean.stuck,
    );
    Compared {
        mean,
        at_height,
        at_load,
    }
}

/// Check 1 (straight rolling, ε = 1°, c = 5 m/s, position control at the steady X3, free spin,
/// damped with c_E = 60, 600 warm-up passages, mean over 100). **Fails today**; measured
/// relative differences (P against the steady P at the same X3; the rest against the steady
/// state at the simulated P):
///
/// | load | N | P | F2 | M3 | α1 | α2 |
/// |---|---|---|---|---|---|---|
/// | 300 N | 64 | −11.4 % | −23.2 % | −77 % | −2.9 % | +12.7 % |
/// | 300 N | 128 | −4.8 % | −13.7 % | −37 % | −0.9 % | +9.8 % |
/// | 300 N | 256 | −3.6 % | −10.2 % | −22 % | −1.0 % | +4.6 % |
/// | 100 N | 256 | −3.1 % | −6.8 % | −31 % | +1.5 % | +12.9 % |
/// | 100 N | 512 | −2.4 % | −4.2 % | −17 % | +0.9 % | +6.1 % |
/// | 100 N | 1024 | −2.2 % | −4.4 % | −10 % | +0.3 % | +2.5 % |
/// | 30 N | 256 | −3.9 % | −4.3 % | −53 % | +7.3 % | +38 % |
/// | 30 N | 512 | −2.4 % | −2.7 % | −35 % | +3.1 % | +18 % |
/// | 30 N | 1024 | −1.9 % | −1.9 % | −18 % | +1.7 % | +8.2 % |
///
/// M3 and α2 converge at first order in h (the error halves per doubling of N); P and F2 level
/// off at −2…−4 %. The standing tyre (c = 0, no events) shows the same P deficit (−3.9 % at
/// 300 N, N = 256 and 512), so P is not a contact-dynamics error: the linearised steady fields
/// violate the exact link lengths by 2.8e-3 at 300 N (1e-3 at 100 N), and the steady solver
/// itself warns `(n1 + n12) d2/|n0| = 1.08` at 300 N (0.43 at 100 N).
#[test]
#[ignore]
fn rolling_agrees_with_steady_state_at_300_and_100_n() {
    for (load, n) in [(300.0, 256), (100.0, 1024)] {
        let c = compare(n, load, 600, 100);
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        assert!(rel(c.mean.loads.p, c.at_height.loads.p) < 5e-3);
        assert!(rel(c.mean.loads.f2, c.at_load.loads.f2) < 5e-3);
        assert!(rel(c.mean.loads.m3, c.at_load.loads.m3) < 5e-3);
        assert!(rel(c.mean.alpha1, c.at_load.alpha1) < 5e-3);
        assert!(rel(c.mean.alpha2, c.at_load.alpha2) < 5e-3);
    }
}

/// Prints the convergence table of `rolling_agrees_with_steady_state` (about a minute in
/// release).
#[test]
#[ignore]
fn study_rolling_convergence_in_n() {
    for n in [64, 128, 256] {
        compare(n, 300.0, 400, 100);
    }
    for load in [30.0, 100.0] {
        for n in [256, 512, 1024] {
            compare(n, load, 600, 100);
        }
    }
}

/// The standing tyre (c = 0, ε = 0) at the steady X3, undamped, mean over 0.5 s: measured
/// P/steady = 0.9616 (300 N, N = 256), 0.9610 (N = 512), 0.9788 (100 N, N = 1024). At N = 512
/// the static contact chatters (524 touchdown/release pairs in 0.5 s, both edges look
/// "trailing" when nothing rolls).
#[test]
#[ignore]
fn study_standing_tyre() {
    for (load, n) in [(300.0, 256), (300.0, 512), (100.0, 1024)] {
        let model = model(n);
        let st = steady(load, 0.0, 0.0);
        let dt = 0.5 * model.dt_max(0.0);
        let mut sim = RigSim::from_steady(&model, &st, dt).unwrap();
        let p0 = sim.sample().loads.p;
        let mean = sim.run_mean((0.5 / dt) as usize).unwrap();
        eprintln!(
            "standing {load} N, N = {n}: P at t = 0 {p0:.3}, mean {:.3} (ratio {:.4}), α2 {:.5} vs {:.5}, events {:?}",
            mean.loads.p,
            mean.loads.p / load,
            mean.alpha2,
            st.alpha2,
            sim.event_counts()
        );
    }
}

/// One damped run at ε = 1°, c = 5 m/s, `m` steps per passage, 0.06 s of warm-up (at least 40
/// passages), then the mean over 100 passages; returns (mean, relative differences P, F2, M3,
/// α1, α2) as in [`compare`].
fn run_case(n: usize, load: f64, naive: bool, c_e: f64, m: usize) -> (RigSample, [f64; 5]) {
    run_case_at(n, load, 5.0, 0.3, naive, c_e, m)
}

/// As [`run_case`] at `speed` with `warm` metres of warm-up travel.
fn run_case_at(
    n: usize,
    load: f64,
    speed: f64,
    warm: f64,
    naive: bool,
    c_e: f64,
    m: usize,
) -> (RigSample, [f64; 5]) {
    let model = model(n);
    let at_height = steady(load, 1.0, speed);
    let mut sim = rig(&model, &at_height, m)
        .with_damping(c_e)
        .with_release_rule(if naive {
            ReleaseRule::VerticalReaction
        } else {
            ReleaseRule::ConcentratedPart
        });
    let passages = ((warm / speed / sim.passage_period()) as usize).max(40);
    sim.run_mean(passages * m).unwrap();
    let before = sim.event_counts();
    let mean = sim.run_mean(100 * m).unwrap();
    let after = sim.event_counts();
    let landings = (after.touchdowns - before.touchdowns).max(1) as f64;
    eprintln!(
        "landings {} releases {}: mean landing speed {:.4} m/s (c h = {:.4}), loss {:.3e} J per landing, max {:.3}",
        after.touchdowns - before.touchdowns,
        after.releases - before.releases,
        (after.touchdown_speed_sum - before.touchdown_speed_sum) / landings,
        speed * model.spacing(),
        (after.touchdown_loss - before.touchdown_loss) / landings,
        after.touchdown_speed_max
    );
    let at_load = steady(mean.loads.p, 1.0, speed);
    let rel = [
        mean.loads.p / at_height.loads.p - 1.0,
        mean.loads.f2 / at_load.loads.f2 - 1.0,
        mean.loads.m3 / at_load.loads.m3 - 1.0,
        mean.alpha1 / at_load.alpha1 - 1.0,
        mean.alpha2 / at_load.alpha2 - 1.0,
    ];
    let rule = if naive { "f_z<0 " } else { "D5.15b" };
    eprintln!(
        "| {load} N | {speed} m/s | {n} | {rule} | {c_e} | {m} | {:+.2} % | {:+.2} % | {:+.2} % | {:+.2} % | {:+.2} % | {} |",
        100.0 * rel[0],
        100.0 * rel[1],
        100.0 * rel[2],
        100.0 * rel[3],
        100.0 * rel[4],
        mean.stuck
    );
    (mean, rel)
}

/// Check 1 at a small load (10 N, N = 4096, α2/h = 3.9), where the geometric nonlinearity of
/// D5.25 is negligible. **Fails**: measured (c_E = 60, 16 steps per passage)
/// P −2.8 %, F2 −0.2 %, M3 −1.1 %, α1 +1.4 %, α2 +6.0 % with the release rule `f_z < 0`; with
/// (D5.15b) the run stops at 4 ms (the link projection does not converge after a release). The
/// mean P depends on c_E (D5.25): the simulated state is not the steady state but a vibrating one.
#[test]
#[ignore]
fn rolling_agrees_with_steady_state() {
    let (_, rel) = run_case(4096, 10.0, true, C_E, 16);
    for (name, r) in ["P", "F2", "M3", "α1", "α2"].iter().zip(rel) {
        assert!(r.abs() < 5e-3, "{name}: {:+.2} %", 100.0 * r);
    }
}

/// Prints the tables of D5.25 (about 3 minutes in release):
/// `cargo test -p tyre --release --test dynamics_contact study_check1 -- --ignored --nocapture`.
#[test]
#[ignore]
fn study_check1_small_loads() {
    eprintln!("| load | N | release | c_E | steps/passage | P | F2 | M3 | α1 | α2 | stuck |");
    eprintln!("|---|---|---|---|---|---|---|---|---|---|---|");
    for (load, ns) in [(30.0, [512, 1024, 2048]), (10.0, [1024, 2048, 4096])] {
        for n in ns {
            for naive in [false, true] {
                if let Err(e) = std::panic::catch_unwind(|| run_case(n, load, naive, C_E, 16)) {
                    eprintln!("| {load} N | {n} | naive {naive} | failed: {e:?} |");
                }
            }
        }
    }
    for c_e in [15.0, 30.0, 60.0, 120.0, 240.0] {
        run_case(2048, 10.0, true, c_e, 16);
    }
    for m in [16, 32] {
        run_case(1024, 30.0, true, C_E, m);
    }
}

/// The same table at 20 m/s, above the speed `c ≈ (2/π)√((T0 + ρc²)/ρ) = 16 m/s` below which
/// the passing contact resonates with the lattice's short waves (D5.25).
#[test]
#[ignore]
fn study_check1_at_speed() {
    let args: Vec<String> = std::env::var("STUDY")
        .unwrap_or_default()
        .split(',')
        .map(String::from)
        .collect();
    let get = |k: usize, d: f64| args.get(k).and_then(|x| x.parse().ok()).unwrap_or(d);
    let (load, n, speed, c_e, naive, m) = (
        get(0, 300.0),
        get(1, 256.0) as usize,
        get(2, 20.0),
        get(3, 240.0),
        get(4, 1.0) > 0.0,
        get(5, 16.0) as usize,
    );
    let (mean, _) = run_case_at(n, load, speed, 0.5, naive, c_e, m);
    eprintln!(
        "ring P {:.4} N, ground Σf_z {:.4} N, F1 {:.4} N, F2 ring {:.4} ground {:.4} N, M3 ring {:.5} ground {:.5}",
        mean.loads.p, mean.ground_force[2], mean.loads.f1, mean.loads.f2, mean.ground_force[1], mean.loads.m3, mean.ground_m3
    );
}

/// The standing tyre (c = 0, ε = 0) at the steady X3 of `STANDING=load,N,c_E`, damped, mean
/// over the second half of 0.4 s.
#[test]
#[ignore]
fn study_standing_damped() {
    let args: Vec<f64> = std::env::var("STANDING")
        .unwrap_or_default()
        .split(',')
        .filter_map(|x| x.parse().ok())
        .collect();
    let (load, n, c_e) = (args[0], args[1] as usize, args[2]);
    let model = model(n);
    let st = steady(load, 0.0, 0.0);
    let dt = 0.5 * model.dt_max(0.0);
    let mut sim = RigSim::from_steady(&model, &st, dt)
        .unwrap()
        .with_damping(c_e)
        .with_release_rule(ReleaseRule::VerticalReaction);
    let steps = (0.2 / dt) as usize;
    sim.run_mean(steps).unwrap();
    let mean = sim.run_mean(steps).unwrap();
    eprintln!(
        "standing {load} N, N = {n}, c_E = {c_e}: P {:.4} (ratio {:.5}), α1 {:.6} α2 {:.6} vs {:.6}, events {:?}",
        mean.loads.p, mean.loads.p / load, mean.alpha1, mean.alpha2, st.alpha2, sim.event_counts()
    );
}
