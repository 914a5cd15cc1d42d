//! Real-time factor of the free ring (D5.18, D5.20–D5.21): free spin at 20 m/s from the steady
//! spin-up state with a small lateral m = 2 perturbation, **no contact** (the benchmark,
//! straight rolling *with contact*, needs the contact step that comes later), one core, at the
//! production step `Δt = 0.8·2/ω_max(20 m/s)` of D5.20, N = 64, 128, 256.
//!
//! Each iteration advances 0.1 simulated seconds; the real-time factor is
//! `0.1 s / (median time per iteration)` and is printed at the end of the run, with the cost
//! per node-step (the cost per simulated second grows as N²: N per step times a step count ∝ N).
//!
//! Run: `cargo bench -p tyre --bench dynamics -- --warm-up-time 1 --measurement-time 5`.
//! Medians: `target/criterion/dynamics_free_spin/N=<n>/new/estimates.json`, key `median`.

use std::hint::black_box;
use std::time::Instant;

use criterion::{criterion_group, criterion_main, Criterion};
use tyre::dynamics::{DiscState, Rattle, RingModel, TreadField};
use tyre::steady::RollingTyre;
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

fn bench(c: &mut Criterion) {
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
        let mut times: Vec<f64> = (0..15)
            .map(|_| {
                let mut st = state.clone();
                let mut rattle = Rattle::new(&model, dt).expect("stable step");
                let t0 = Instant::now();
                rattle.run(&mut st, steps).expect("step");
                black_box(st.time());
                t0.elapsed().as_secs_f64()
            })
            .collect();
        times.sort_by(f64::total_cmp);
        let median = times[times.len() / 2];
        summary.push((n, dt, steps, median));
    }
    group.finish();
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
