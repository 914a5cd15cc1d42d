//! The rig against the finite steady theory (issue 12: item 5 and the check "Finite steady vs
//! rig"; docs/derivation-dynamics.md D5.24, D5.28).
//!
//! The finite theory (D6) is the steady state of the rig's own model: the same exactly
//! inextensible tread, the same sticking contact, the same sidewall law (1.13), without
//! linearisation. A rig run with constant inputs started from it (D5.24) should therefore start
//! at rest in its own steady state, up to the O(h²) mismatch between the discrete ring and the
//! continuum, and its means should converge to the finite state as N grows. The linear theory's
//! state is 7 % (300 N) to 42 % (4000 N) off in F2 and starts a transient of that size.
//!
//! Straight rolling at ε = 1°, 20 m/s, position control at the finite state's height
//! `X3 = r(1 − d2)`, free spin, the damping of check 1 (rate `c_E/(ρr) = 383 s⁻¹`, D5.25),
//! 8.38 steps per node passage (the fraction spreads the event phases, D5.15c). P is compared
//! through d2: the finite d2 at the rig's mean P against the rig's d2; F2, M3 and the sub-node
//! edges (D5.16) against the finite state at the rig's mean P.
//!
//! The convergence study at N = 512, 1024, 2048 is `#[ignore]`d (about 3 min in release):
//! `cargo test -p tyre --release --test finite_vs_rig -- --ignored --nocapture`.

#![allow(clippy::needless_range_loop)] // loops over the quantities [P, F2, M3] and [d2, F2, M3, α1, α2]

use tyre::dynamics::{RigSample, RigSim, RingModel};
use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::{Reading, Tyre};

/// Slip angle, degrees.
const SLIP_DEG: f64 = 1.0;
/// Hub speed, m/s.
const SPEED: f64 = 20.0;
/// Steps per node passage `ℓ0/c`: `8 + (2 − φ)` (D5.15c).
const STEPS_PER_PASSAGE: f64 = 8.381_966;
/// The damping rate `c_E/(ρr)` of check 1 (`c_E = 240` N·s/(m·rad) on the passenger tyre,
/// D5.25), s⁻¹; each tyre gets the `c_E` of this rate, so that the start settles as fast.
const DAMPING_RATE: f64 = 383.0;
/// Length of a run, s: 0.05 s to settle (19 damping times), then the mean of the last half.
const DURATION: f64 = 0.1;

fn tyre(name: &str) -> (RollingTyre, tyre::MassProperties) {
    let t = Tyre::preset(name).unwrap();
    (RollingTyre::new(&t, Reading::Consistent), *t.mass())
}

/// The steady state of `tyre` at `load` (N), ε = 1°, 20 m/s, by `method`.
fn steady(tyre: &RollingTyre, load: f64, method: SteadyMethod) -> SteadyState {
    let mut point = OperatingPoint::straight(load, SLIP_DEG.to_radians());
    point.speed = SPEED;
    solve(tyre, &point, method).unwrap()
}

/// The step averages (D5.15c) of a run of `duration` (s) on `n` nodes started from `start`,
/// position control at its height.
fn run(
    name: &str,
    n: usize,
    start: &SteadyState,
    steps_per_passage: f64,
    duration: f64,
) -> (f64, Vec<RigSample>) {
    let (t, mass) = tyre(name);
    let model = RingModel::new(&t, &mass, n).unwrap();
    let dt = (model.link_length() / SPEED / steps_per_passage).min(0.5 * model.dt_max(SPEED));
    let c_e = DAMPING_RATE * t.tread_density * t.tread_radius;
    let mut sim = RigSim::from_steady(&model, start, dt)
        .unwrap()
        .with_damping(c_e);
    let steps = (duration / dt).ceil() as usize;
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        sim.step().unwrap();
        out.push(sim.step_average());
    }
    (dt, out)
}

/// The mean of the samples `s`.
fn mean(s: &[RigSample]) -> RigSample {
    let k = 1.0 / s.len() as f64;
    let mut m = RigSample::default();
    for x in s {
        m.loads.p += k * x.loads.p;
        m.loads.f1 += k * x.loads.f1;
        m.loads.f2 += k * x.loads.f2;
        m.loads.m3 += k * x.loads.m3;
        m.alpha1 += k * x.alpha1;
        m.alpha2 += k * x.alpha2;
        m.d2 += k * x.d2;
    }
    m
}

/// `[P, F2, M3]` of a sample.
fn loads(s: &RigSample) -> [f64; 3] {
    [s.loads.p, s.loads.f2, s.loads.m3]
}

/// `[P, F2, M3]` of a steady state.
fn steady_loads(st: &SteadyState) -> [f64; 3] {
    [st.loads.p, st.loads.f2, st.loads.m3]
}

/// Relative differences `[d2, F2, M3, α1, α2]` of the rig's means `m` from the finite state
/// of `tyre` at the rig's mean P: d2 is the rig's (commanded) against the finite d2 at that P.
fn against_finite(tyre: &RollingTyre, m: &RigSample) -> [f64; 5] {
    let fin = steady(tyre, m.loads.p, SteadyMethod::Finite);
    [
        m.d2 / fin.d2 - 1.0,
        m.loads.f2 / fin.loads.f2 - 1.0,
        m.loads.m3 / fin.loads.m3 - 1.0,
        m.alpha1 / fin.alpha1 - 1.0,
        m.alpha2 / fin.alpha2 - 1.0,
    ]
}

/// What the start of a run does: the loads of the first step and the mean over the first
/// 0.05 s against the finite state (relative), and the transient amplitude, the largest
/// deviation of a passage mean over the first 0.05 s from the run's own mean over its last
/// half, relative to that mean (`[P, F2, M3]` each). Eight whole steps per passage here, so
/// that the passage means are free of the node-passage ripple.
struct Start {
    first: [f64; 3],
    early: [f64; 3],
    amplitude: [f64; 3],
}

fn start(name: &str, n: usize, from: &SteadyState, finite: &SteadyState) -> Start {
    let (dt, s) = run(name, n, from, 8.0, 0.15);
    let rel = |a: [f64; 3], b: [f64; 3]| [0, 1, 2].map(|i| a[i] / b[i] - 1.0);
    let early = (0.05 / dt).round() as usize;
    let settled = loads(&mean(&s[s.len() / 2..]));
    let mut amplitude = [0.0_f64; 3];
    for block in s[..early].chunks(8) {
        let d = rel(loads(&mean(block)), settled);
        for i in 0..3 {
            amplitude[i] = amplitude[i].max(d[i].abs());
        }
    }
    Start {
        first: rel(loads(&s[0]), steady_loads(finite)),
        early: rel(loads(&mean(&s[..early])), steady_loads(finite)),
        amplitude,
    }
}

#[test]
fn a_run_starts_in_its_own_steady_state() {
    // Item 5: at 300 N and 4000 N, N = 128, the run started from the finite state is at rest in
    // its own steady state up to the O(h²) mismatch, and one started from the linear state is
    // not. Tolerances:
    // * first step: the laid state is the finite shape, moved by the projection onto the link
    //   lengths by O(rh³), in the discrete potential, which differs from the continuum by
    //   O(h²) (h² = 0.24 % at N = 128), and the first event inside the step moves an edge by a
    //   node. Measured ≤ 0.34 % at 300 N and ≤ 1.31 % (M3) at 4000 N; asserted 2 %.
    // * mean over the first 0.05 s: the rig's own steady state at N = 128 is the finite state
    //   up to its discretisation error, which the study below measures converging in N (P and
    //   F2 at second order, M3 at about first): at N = 128, P −1.2 %, F2 +0.5 %, M3 −5.4 %
    //   (300 N) and P −0.3 %, F2 +0.9 %, M3 −0.5 % (4000 N). Asserted: P 2 %, F2 1.5 %, M3 8 %
    //   (300 N) and P 1 %, F2 1.5 %, M3 1.5 % (4000 N), about 1.5 times those.
    // * the transient amplitude from the finite start is smaller than from the linear start, by
    //   at least 10 times in P and 2.5 times in F2 and M3 (measured 19 and 17 in P, 2.8 and
    //   10.4 in F2, 4.9 and 3.7 in M3 at 300 and 4000 N). What is left from the finite start is
    //   a lateral ringing (F2 ±3 %, M3 ±13 % at 4000 N, within 1 % after 0.015 s) started by
    //   the O(h) offset of the rig's own contact edges from the continuum's (D5.28), not by the
    //   O(h²) mismatch.
    let (t, _) = tyre("passenger");
    for (load, early_tol) in [(300.0, [0.02, 0.015, 0.08]), (4000.0, [0.01, 0.015, 0.015])] {
        let finite = steady(&t, load, SteadyMethod::Finite);
        let linear = steady(&t, load, SteadyMethod::Exact);
        let from_finite = start("passenger", 128, &finite, &finite);
        let from_linear = start("passenger", 128, &linear, &finite);
        let pct = |a: [f64; 3]| a.map(|x| format!("{:+.2} %", 100.0 * x)).join(", ");
        eprintln!(
            "{load} N, [P, F2, M3]: finite start: first step {}, first 0.05 s {}, amplitude {}",
            pct(from_finite.first),
            pct(from_finite.early),
            pct(from_finite.amplitude)
        );
        eprintln!(
            "{load} N, [P, F2, M3]: linear start: first step {}, first 0.05 s {}, amplitude {}",
            pct(from_linear.first),
            pct(from_linear.early),
            pct(from_linear.amplitude)
        );
        for i in 0..3 {
            assert!(
                from_finite.first[i].abs() < 0.02,
                "{load} N: {i}: {}",
                from_finite.first[i]
            );
            assert!(
                from_finite.early[i].abs() < early_tol[i],
                "{load} N: {i}: {}",
                from_finite.early[i]
            );
        }
        for (i, factor) in [(0, 10.0), (1, 2.5), (2, 2.5)] {
            assert!(
                factor * from_finite.amplitude[i] < from_linear.amplitude[i],
                "{load} N: {i}: {} against {}",
                from_finite.amplitude[i],
                from_linear.amplitude[i]
            );
        }
    }
}

/// Means of the last half of a run on `n` nodes started from the finite state of `name` at
/// `load`, and their relative differences `[d2, F2, M3, α1, α2]` from the finite state
/// ([`against_finite`]); the time step, s.
fn rig_against_finite(name: &str, load: f64, n: usize) -> (f64, RigSample, [f64; 5]) {
    let (t, _) = tyre(name);
    let finite = steady(&t, load, SteadyMethod::Finite);
    let (dt, s) = run(name, n, &finite, STEPS_PER_PASSAGE, DURATION);
    let m = mean(&s[s.len() / 2..]);
    (dt, m, against_finite(&t, &m))
}

const NAMES: [&str; 5] = ["d2", "F2", "M3", "α1", "α2"];

#[test]
fn rig_means_match_the_finite_theory_at_n_128() {
    // The check "Finite steady vs rig" at N = 128 (the fast version of the study below): the
    // last-half means within the N = 128 discretisation error, which the study measures
    // converging to the finite state. Measured at N = 128 ([d2, F2, M3, α1, α2], in %):
    // passenger 300 N [+0.99, +1.02, −4.38, +1.25, +18.56] (the contact spans 3.9 node
    // spacings: the edges' O(h) error of D5.25 is large), passenger 4000 N [+0.20, +1.07,
    // −0.23, −2.26, +2.98], truck 25 000 N [+0.12, +0.24, −0.27, +0.57, +5.42]; asserted
    // about 1.5 times each.
    for (name, load, tol) in [
        ("passenger", 300.0, [0.015, 0.015, 0.065, 0.02, 0.25]),
        ("passenger", 4000.0, [0.003, 0.016, 0.005, 0.035, 0.045]),
        ("truck", 25000.0, [0.002, 0.004, 0.004, 0.01, 0.08]),
    ] {
        let (_, m, rel) = rig_against_finite(name, load, 128);
        eprintln!(
            "{name} {load} N, N = 128: P {:.2} N, {}",
            m.loads.p,
            rel.iter()
                .zip(NAMES)
                .map(|(x, q)| format!("{q} {:+.3} %", 100.0 * x))
                .collect::<Vec<_>>()
                .join(", ")
        );
        for i in 0..5 {
            assert!(
                rel[i].abs() < tol[i],
                "{name} {load} N: {}: {}",
                NAMES[i],
                rel[i]
            );
        }
    }
}

/// The extrapolation of `e` (relative differences at N, 2N, 4N) to N → ∞ with the observed
/// order `p = log2((e1 − e2)/(e2 − e3))`, clamped to [1, 2] (1 when the differences change
/// sign: the conservative choice); `(e∞, p)`.
fn richardson(e: [f64; 3]) -> (f64, f64) {
    let ratio = (e[0] - e[1]) / (e[1] - e[2]);
    let p = if ratio > 0.0 {
        ratio.log2().clamp(1.0, 2.0)
    } else {
        1.0
    };
    (e[2] + (e[2] - e[1]) / (2f64.powf(p) - 1.0), p)
}

#[test]
#[ignore]
fn study_finite_steady_vs_rig() {
    // The check "Finite steady vs rig": at 300 N and the nominal load (passenger 4000 N, truck
    // 25 000 N), 1°, 20 m/s, constant inputs, the rig's last-half means at N = 512, 1024, 2048
    // extrapolated to N → ∞ at their observed order equal the finite d2, F2, M3 and edges to
    // 0.3 % (the table of D5.28). The truck at 300 N: its contact spans 0.4 node spacings at
    // N = 128 (issue 14); run at N = 1024, 2048, 4096.
    let mut rows = Vec::new();
    for (name, load, ns) in [
        ("passenger", 300.0, [512, 1024, 2048]),
        ("passenger", 4000.0, [512, 1024, 2048]),
        ("truck", 25000.0, [512, 1024, 2048]),
        ("truck", 300.0, [1024, 2048, 4096]),
    ] {
        let (t, _) = tyre(name);
        let finite = steady(&t, load, SteadyMethod::Finite);
        eprintln!(
            "{name} {load} N: finite P {:.2} N, d2 {:.6}, F2 {:.4} N, M3 {:.5} N·m, α1 {:.6}, α2 {:.6}",
            finite.loads.p, finite.d2, finite.loads.f2, finite.loads.m3, finite.alpha1, finite.alpha2
        );
        let mut e = Vec::new();
        for n in ns {
            let clock = std::time::Instant::now();
            let (dt, m, rel) = rig_against_finite(name, load, n);
            let h = std::f64::consts::TAU / n as f64;
            eprintln!(
                "| {name} | {load} | {n} | {:.3e} | {:.1} | {:.2} | {:.4} | {:.5} | {} | ({:.1} s)",
                dt,
                (finite.alpha2 - finite.alpha1) / h,
                m.loads.p,
                m.loads.f2,
                m.loads.m3,
                rel.map(|x| format!("{:+.3} %", 100.0 * x)).join(" | "),
                clock.elapsed().as_secs_f64()
            );
            e.push(rel);
        }
        let ex: Vec<(f64, f64)> = (0..5)
            .map(|i| richardson([e[0][i], e[1][i], e[2][i]]))
            .collect();
        eprintln!(
            "| {name} | {load} | → ∞ | | | | | | {} |",
            ex.iter()
                .map(|(x, p)| format!("{:+.3} % (p = {p:.2})", 100.0 * x))
                .collect::<Vec<_>>()
                .join(" | ")
        );
        rows.push((name, load, ex));
    }
    // Two exceptions, asserted at their measured values within 0.05 points: d2 of the truck at
    // 300 N (+0.364 %) and α2 of the passenger at 4000 N (−0.391 %). Neither changes with N or
    // Δt; both change with the damping and the speed (D5.28): the peel-off at the trailing kink
    // (D5.26), which the conservative steady theory has not got.
    let exceptions = [
        ("truck", 300.0, 0, 0.364e-2),
        ("passenger", 4000.0, 4, -0.391e-2),
    ];
    for (name, load, ex) in rows {
        for (i, (x, _)) in ex.iter().enumerate() {
            let exception = exceptions
                .iter()
                .find(|(n, l, q, _)| *n == name && *l == load && *q == i);
            let ok = match exception {
                Some((.., measured)) => (x - measured).abs() <= 5e-4,
                None => x.abs() <= 3e-3,
            };
            assert!(ok, "{name} {load} N: {} {:+.3} %", NAMES[i], 100.0 * x);
        }
    }
}
