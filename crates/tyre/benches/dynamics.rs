//! Real-time factor of the time-domain model, one core, N = 64, 128, 256:
//!
//! * `dynamics_rolling`: the benchmark, straight rolling **with contact** in rig mode
//!   (passenger tyre, 300 N, ε = 1°, 20 m/s, free spin, the check-1 damping `c_E = 240`),
//!   started from the steady state, at 3.62 steps per node passage `Δt = ℓ0/(3.62c)`: the
//!   coarsest step of the study whose error in the check-1 quantities (P, F2, M3, α1, α2; time
//!   averages) stays within 0.5 % of 32.38 steps per passage at N = 128
//!   (docs/derivation-dynamics.md D5.27, the ignored test `study_benchmark_time_step`: M3 and
//!   α2 are off by 0.46 and 0.42 % there, by 0.53 and 0.51 % at 3.38), and, for comparison,
//!   at 4.38 and 6.38 (the previous benchmark step). The fractions 0.62 (`φ − 1`) and 0.38
//!   (`2 − φ`) spread the contact events over the phases of the step: at a whole number of
//!   steps per passage they all fall at one phase (D5.15c);
//! * `dynamics_free_spin` (baseline, same run): free spin at 20 m/s from the spin-up state with
//!   a small lateral m = 2 perturbation, no contact, at `Δt = 0.8·2/ω_max(20 m/s)`.
//!
//! Each iteration advances 0.1 simulated seconds; the real-time factor is
//! `0.1 s / (median time per iteration)` and is printed at the end of the run (from a median of
//! 15 direct runs, next to criterion's own estimates), with the cost per node-step (the cost
//! per simulated second grows as N²: N per step times a step count ∝ N) and the ratio of the
//! rolling cost to the free-spin cost, which is less sensitive to the load on a shared machine.
//!
//! Run: `cargo bench -p tyre --bench dynamics -- --warm-up-time 1 --measurement-time 5`.
//! Medians: `target/criterion/dynamics_free_spin/N=<n>/new/estimates.json`, key `median`.

use std::hint::black_box;
use std::time::Instant;

use criterion::{criterion_group, criterion_main, Criterion};
use tyre::dynamics::{DiscState, Rattle, RigSim, RingModel, TreadField};
use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::{Reading, Tyre};

const SIMULATED: f64 = 0.1;

fn setup(n: usize) -> (RingModel, tyre::dynamics::State, f64) {
    let tyre = Tyre::preset("passenger").expect("built-in preset");
    let model = RingModel::new(
        &RollingTyre::new(&tyre, Reading::Consistent),
        tyre.mass(),
        n,
    )
    .expect("valid model");
    let mut f = TreadField::zeros(n);
    for j in 0..n {
        f.w[j] = 1e-3 * (2.0 * model.spacing() * j as f64).cos();
    }
    let disc = DiscState {
        spin_rate: 20.0 / model.radius(),
        ..DiscState::default()
    };
    let state = model.state_from_tread(disc, &f).expect("state");
    let dt = 0.8 * 2.0 / model.omega_max(20.0);
    (model, state, dt)
}

/// Steps per node passage of the benchmark, and of the comparisons at finer steps.
const PER_PASSAGE: f64 = 3.0 + 0.618_034;
const PER_PASSAGE_FINE: [f64; 2] = [4.0 + 0.381_966, 6.0 + 0.381_966];

/// The rolling benchmark's steady state and time step at `n` nodes (`per_passage` steps per
/// node passage at most, and 0.8 of the stability limit).
fn rolling_setup(model: &RingModel, per_passage: f64) -> (SteadyState, f64) {
    let tyre = Tyre::preset("passenger").expect("built-in preset");
    let rolling = RollingTyre::new(&tyre, Reading::Consistent);
    let mut point = OperatingPoint::straight(300.0, 1f64.to_radians());
    point.speed = 20.0;
    let steady = solve(&rolling, &point, SteadyMethod::Exact).expect("steady state");
    let dt = (0.8 * 2.0 / model.omega_max(20.0)).min(model.link_length() / (per_passage * 20.0));
    (steady, dt)
}

/// Median wall time of `f` over `runs` runs, s.
fn median_of(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn bench(c: &mut Criterion) {
    let mut rolling = Vec::new();
    let mut fine = Vec::new();
    {
        let mut group = c.benchmark_group("dynamics_rolling");
        group.sample_size(10);
        for n in [64, 128, 256] {
            let (model, _, _) = setup(n);
            let mut run_at = |per_passage: f64, measure: bool| {
                let (steady, dt) = rolling_setup(&model, per_passage);
                let steps = (SIMULATED / dt).round() as usize;
                let start = RigSim::from_steady(&model, &steady, dt)
                    .expect("rig")
                    .with_damping(240.0);
                let run = || {
                    let mut sim = start.clone();
                    for _ in 0..steps {
                        sim.step().expect("step");
                    }
                    black_box(sim.sample().loads.f2)
                };
                if measure {
                    group.bench_function(format!("N={n}"), |b| b.iter(run));
                }
                let median = median_of(15, || {
                    run();
                });
                (n, dt, steps, median)
            };
            rolling.push(run_at(PER_PASSAGE, true));
            fine.push(PER_PASSAGE_FINE.map(|p| run_at(p, false)));
        }
        group.finish();
    }
    let mut group = c.benchmark_group("dynamics_free_spin");
    group.sample_size(20);
    let mut summary = Vec::new();
    for n in [64, 128, 256] {
        let (model, state, dt) = setup(n);
        let steps = (SIMULATED / dt).round() as usize;
        group.bench_function(format!("N={n}"), |b| {
            b.iter(|| {
                let mut st = state.clone();
                let mut rattle = Rattle::new(&model, dt).expect("stable step");
                rattle.run(&mut st, steps).expect("step");
                black_box(st.time())
            })
        });
        // A direct median for the summary line (criterion keeps its own in estimates.json).
        let median = median_of(15, || {
            let mut st = state.clone();
            let mut rattle = Rattle::new(&model, dt).expect("stable step");
            rattle.run(&mut st, steps).expect("step");
            black_box(st.time());
        });
        summary.push((n, dt, steps, median));
    }
    group.finish();
    eprintln!("\nstraight rolling with contact, 300 N, 1°, 20 m/s, c_E = 240, {PER_PASSAGE:.2} steps per node passage, one core:");
    for (&(n, dt, steps, median), &(_, _, steps0, median0)) in rolling.iter().zip(&summary) {
        eprintln!(
            "  N = {n:4}: dt = {:.3} ms, {steps} steps per {SIMULATED} s, median {:.2} ms -> real-time factor {:.1}, {:.1} ns per node-step; cost / free spin = {:.2} per simulated s, {:.2} per step",
            dt * 1e3,
            median * 1e3,
            SIMULATED / median,
            median / (steps * n) as f64 * 1e9,
            median / median0,
            (median / steps as f64) / (median0 / steps0 as f64)
        );
    }
    for (k, per_passage) in PER_PASSAGE_FINE.iter().enumerate() {
        eprintln!("  at {per_passage:.2} steps per passage, for comparison:");
        for runs in &fine {
            let (n, dt, steps, median) = runs[k];
            eprintln!(
                "  N = {n:4}: dt = {:.3} ms, {steps} steps per {SIMULATED} s, median {:.2} ms -> real-time factor {:.1}",
                dt * 1e3,
                median * 1e3,
                SIMULATED / median
            );
        }
    }
    eprintln!("\nfree spin at 20 m/s, no contact, one core:");
    for (n, dt, steps, median) in summary {
        eprintln!(
            "  N = {n:4}: dt = {:.3} ms, {steps} steps per {SIMULATED} s, median {:.2} ms -> real-time factor {:.1}, {:.1} ns per node-step",
            dt * 1e3,
            median * 1e3,
            SIMULATED / median,
            median / (steps * n) as f64 * 1e9
        );
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
