//! Cost of the stiffness coefficients (D1.8) for the default passenger tyre.
//!
//! `Method::ClosedForm` multiplies and integrates the shape functions as exact trigonometric
//! polynomials; `Method::Quadrature(n)` samples them at n Gauss–Legendre nodes per half-fibre.
//! Both start from `Sidewall::new` (the first- and second-order shape functions of (1.9),
//! (1.12)), which is benchmarked alone as the baseline.
//!
//! Run: `cargo bench -p tyre --bench coefficients -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;
use std::num::NonZeroUsize;

use criterion::{criterion_group, criterion_main, Criterion};
use tyre::stiffness::{coefficients, Method};
use tyre::{Reading, Sidewall, TorusGeometry};

/// Default tyre: a = 0.2285 m, b = 0.085 m, ψ0 = 116.6°, p = 2.2e5 Pa.
fn default_geometry() -> TorusGeometry {
    TorusGeometry::new(0.2285, 0.085, 116.6_f64.to_radians()).expect("valid default tyre")
}
const PRESSURE: f64 = 2.2e5;

fn bench_coefficients(c: &mut Criterion) {
    let geometry = default_geometry();
    let mut group = c.benchmark_group("coefficients");
    group.bench_function("sidewall_new", |b| {
        b.iter(|| Sidewall::new(black_box(&geometry), black_box(Reading::Consistent)))
    });
    group.bench_function("closed_form", |b| {
        b.iter(|| {
            coefficients(
                black_box(&geometry),
                black_box(PRESSURE),
                Reading::Consistent,
                Method::ClosedForm,
            )
        })
    });
    for nodes in [16, 48] {
        let method = Method::Quadrature(NonZeroUsize::new(nodes).expect("positive"));
        group.bench_function(format!("quadrature_{nodes}"), |b| {
            b.iter(|| {
                coefficients(
                    black_box(&geometry),
                    black_box(PRESSURE),
                    Reading::Consistent,
                    black_box(method),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_coefficients);
criterion_main!(benches);
