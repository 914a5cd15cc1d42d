//! Cost of one steady straight-rolling state (D3.10) for the default passenger tyre at
//! P = 300 N, ε = 1°, 10 m/s: the exact solution of the linearised problem (`exact`) and the
//! paper's corrected first-order closed form (`closed_form`), in one group so that the ratio is
//! read off one run; and the throughput of parallel sweeps of 10^5 points (rayon), slip angles
//! −5°…5° × loads 50…500 N.
//!
//! The finite theory (`finite`, D6): one state at the passenger's nominal 4000 N, ε = 1°,
//! 20 m/s beside the linear exact solve of the same point, and the finite characteristics at
//! 8 loads from 1000 to 7000 N (the quadratic law's free tread loses its tension near 7.2 kN,
//! D6.11, so 8000 N has no finite state), and the library part of `tyre characteristics` at
//! its default loads (`characteristics_rows_default`: `characteristics_row` at the 8 loads of
//! `characteristics_loads`, 1000…8000 N, the last one the finite theory's refusal).
//!
//! Run: `cargo bench -p tyre --bench steady -- --warm-up-time 1 --measurement-time 3`
//! (`-- finite` for the finite group alone).
//! Medians: `target/criterion/<group>/<bench>/new/estimates.json`, key `median`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rayon::prelude::*;
use tyre::steady::{
    characteristics_loads, characteristics_row, characteristics_with, solve, OperatingPoint,
    RollingTyre, SteadyMethod,
};
use tyre::{Reading, Tyre};

/// Points of the parallel sweep.
const SWEEP_POINTS: usize = 100_000;

fn rolling_tyre() -> RollingTyre {
    let tyre = Tyre::preset("passenger").expect("built-in preset");
    RollingTyre::new(&tyre, Reading::Consistent)
}

fn bench_single(c: &mut Criterion) {
    let tyre = rolling_tyre();
    let point = OperatingPoint::straight(300.0, 1f64.to_radians());
    let mut group = c.benchmark_group("steady_straight");
    group.bench_function("exact", |b| {
        b.iter(|| solve(black_box(&tyre), black_box(&point), SteadyMethod::Exact))
    });
    group.bench_function("closed_form", |b| {
        b.iter(|| {
            solve(
                black_box(&tyre),
                black_box(&point),
                SteadyMethod::ClosedForm,
            )
        })
    });
    group.finish();
}

/// 10^5 operating points: 1000 slip angles in [−5°, 5°] × 100 loads in [50, 500] N.
fn sweep_points() -> Vec<OperatingPoint> {
    let mut points = Vec::with_capacity(SWEEP_POINTS);
    for i in 0..1000 {
        let eps = (-5.0 + 10.0 * i as f64 / 999.0_f64).to_radians();
        for j in 0..100 {
            let load = 50.0 + 450.0 * j as f64 / 99.0;
            points.push(OperatingPoint::straight(load, eps));
        }
    }
    points
}

fn bench_sweep(c: &mut Criterion) {
    let tyre = rolling_tyre();
    let points = sweep_points();
    let mut group = c.benchmark_group("steady_sweep_1e5");
    group.throughput(Throughput::Elements(points.len() as u64));
    group.sample_size(10);
    for (name, method) in [
        ("closed_form", SteadyMethod::ClosedForm),
        ("exact", SteadyMethod::Exact),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let f2: Vec<f64> = points
                    .par_iter()
                    .map(|p| solve(&tyre, p, method).map_or(f64::NAN, |s| s.loads.f2))
                    .collect();
                black_box(f2)
            })
        });
    }
    group.finish();
}

/// Loads of the finite characteristics benchmark, N.
const FINITE_CHARACTERISTICS_LOADS: [f64; 8] = [
    1000.0, 1857.0, 2714.0, 3571.0, 4429.0, 5286.0, 6143.0, 7000.0,
];

fn bench_finite(c: &mut Criterion) {
    let tyre = rolling_tyre();
    let point = OperatingPoint {
        speed: 20.0,
        ..OperatingPoint::straight(4000.0, 1f64.to_radians())
    };
    let mut group = c.benchmark_group("finite");
    group.bench_function("finite_4000n", |b| {
        b.iter(|| solve(black_box(&tyre), black_box(&point), SteadyMethod::Finite))
    });
    group.bench_function("exact_4000n", |b| {
        b.iter(|| solve(black_box(&tyre), black_box(&point), SteadyMethod::Exact))
    });
    group.sample_size(10);
    group.bench_function("characteristics_8_loads", |b| {
        b.iter(|| {
            FINITE_CHARACTERISTICS_LOADS
                .iter()
                .map(|&p| {
                    characteristics_with(&tyre, p, SteadyMethod::Finite)
                        .map(|c| c.cornering_stiffness)
                })
                .collect::<Vec<_>>()
        })
    });
    let loads = characteristics_loads(&Tyre::preset("passenger").expect("built-in preset"))
        .expect("the preset has a nominal load");
    group.bench_function("characteristics_rows_default", |b| {
        b.iter(|| {
            loads
                .iter()
                .map(|&p| {
                    characteristics_row(&tyre, p, SteadyMethod::Finite)
                        .map(|r| r.characteristics.cornering_stiffness)
                })
                .collect::<Vec<_>>()
        })
    });
    group.finish();
}

criterion_group!(benches, bench_single, bench_sweep, bench_finite);
criterion_main!(benches);
