//! Transients of the rolling tyre in rig mode (issue 4, checks 4 and 5; docs/derivation-dynamics.md
//! part 6): the lateral force after a step in slip angle and under sinusoidal steer, against
//! the stretched string ([`tyre::stretched_string`]) that the ring model's lateral problem
//! reduces to (D3.12), and the independence of the steady loads from speed (D3.14).
//!
//! Set-up: passenger preset, 300 N (the hub held at the steady height), free spin, the D5.24
//! damping. The string is evaluated with the *simulated* contact half-length, and the
//! simulated force is normalised by the simulation's own steady value, so these checks test the
//! dynamics of the build-up, not the steady discretisation error of check 1.
//!
//! Studies with tables: `cargo test -p tyre --release --test dynamics_transients -- --ignored
//! --nocapture`.

use std::f64::consts::TAU;
use std::sync::Arc;

use tyre::dynamics::{fit_sinusoid, HubDrive, RigCommand, RigSample, RigSim, RingModel, Vertical};
use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::stretched_string::StretchedString;
use tyre::{Reading, Tyre};

const LOAD: f64 = 300.0;

fn rolling() -> (RollingTyre, tyre::MassProperties) {
    let t = Tyre::preset("passenger").unwrap();
    (RollingTyre::new(&t, Reading::Consistent), *t.mass())
}

fn steady(speed: f64, eps: f64) -> SteadyState {
    let (t, _) = rolling();
    let mut point = OperatingPoint::straight(LOAD, eps);
    point.speed = speed;
    solve(&t, &point, SteadyMethod::Exact).unwrap()
}

fn model(n: usize) -> RingModel {
    let (t, mass) = rolling();
    RingModel::new(&t, &mass, n).unwrap()
}

/// A rig run: straight path at `speed`, hub at the steady height, slip angle `eps(t)`; started
/// from the steady state at `eps(0)`. Returns the samples after every step.
struct Run {
    samples: Vec<RigSample>,
    dt: f64,
    passage_steps: usize,
}

fn run(
    n: usize,
    speed: f64,
    c_e: f64,
    duration: f64,
    eps: impl Fn(f64) -> f64 + Send + Sync + 'static,
) -> Run {
    let model = model(n);
    let start = steady(speed, eps(0.0));
    let x3 = model.radius() * (1.0 - start.d2);
    let schedule = move |t: f64| RigCommand {
        speed,
        slip_angle: eps(t),
        path_curvature: 0.0,
        vertical: Vertical::Height(x3),
        spin_torque: 0.0,
    };
    let passage = model.link_length() / speed;
    let dt = (0.8 * model.dt_max(speed)).min(passage / 16.0);
    let mut sim = RigSim::start(&model, &start, HubDrive::Rig(Arc::new(schedule)), dt)
        .unwrap()
        .with_damping(c_e);
    let steps = (duration / dt).ceil() as usize;
    let mut samples = Vec::with_capacity(steps);
    for _ in 0..steps {
        sim.step().unwrap();
        samples.push(sim.sample());
    }
    Run {
        samples,
        dt,
        passage_steps: (passage / dt).round().max(1.0) as usize,
    }
}

impl Run {
    /// `(t, mean of f over the node passage ending at t)` (the discrete steady motion is
    /// periodic with the node passage, D5.16).
    fn smoothed(&self, f: impl Fn(&RigSample) -> f64) -> Vec<(f64, f64)> {
        let m = self.passage_steps;
        let s = &self.samples;
        (m..=s.len())
            .map(|k| {
                let mean = s[k - m..k].iter().map(&f).sum::<f64>() / m as f64;
                (s[k - 1].time - 0.5 * (m - 1) as f64 * self.dt, mean)
            })
            .collect()
    }

    /// Mean of `f` over `t ∈ [from, to]`.
    fn mean(&self, from: f64, to: f64, f: impl Fn(&RigSample) -> f64) -> f64 {
        let v: Vec<f64> = self
            .samples
            .iter()
            .filter(|s| s.time >= from && s.time <= to)
            .map(f)
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// Slip step at `t_on` from 0 to `eps1`, ramped over 1 mm of travel.
fn slip_step(speed: f64, eps1: f64, t_on: f64) -> impl Fn(f64) -> f64 + Send + Sync + 'static {
    let ramp = 1e-3 / speed;
    move |t: f64| eps1 * ((t - t_on) / ramp).clamp(0.0, 1.0)
}

struct StepResult {
    /// Distances (m, from the middle of the ramp) to 50, 63.2 and 86.5 % of the final force.
    simulated: [f64; 3],
    string: [f64; 3],
    final_f2: f64,
    half_length: f64,
}

fn step_response(n: usize, speed: f64, c_e: f64, travel: f64) -> StepResult {
    let eps1 = 1f64.to_radians();
    let t_on = 0.01;
    let r = run(
        n,
        speed,
        c_e,
        t_on + travel / speed,
        slip_step(speed, eps1, t_on),
    );
    let t_end = t_on + travel / speed;
    let final_f2 = r.mean(t_end - 0.2 * travel / speed, t_end, |s| s.loads.f2);
    let rr = model(n).radius();
    let half_length =
        0.5 * rr * r.mean(t_end - 0.2 * travel / speed, t_end, |s| s.alpha2 - s.alpha1);
    let sm = r.smoothed(|s| s.loads.f2);
    let t_mid = t_on + 0.5e-3 / speed;
    let reach = |q: f64| {
        sm.iter()
            .find(|(t, f)| *t > t_on && *f >= q * final_f2)
            .map_or(f64::NAN, |(t, _)| (t - t_mid) * speed)
    };
    let (tyre, _) = rolling();
    let string = StretchedString::of_tyre(&tyre, half_length).unwrap();
    let fr = [0.5, 0.632, 0.865];
    StepResult {
        simulated: fr.map(reach),
        string: fr.map(|q| string.distance_to_fraction(q).unwrap()),
        final_f2,
        half_length,
    }
}

/// Check 4a: the distance rolled to 63 % of the final force after a slip step, at 2 m/s
/// (quasi-static: the tread's lateral modes at 400–550 rad/s ring far faster than the rolling
/// time σ/c = 25 ms), N = 512, c_E = 240 N·s/(m·rad). Measured: s50/s63/s86.5 =
/// 70.5/84.0/134.2 mm against the string's 70.6/85.7/135.1 mm at the simulated contact
/// half-length a = 29.87 mm (−0.1/−2.0/−0.7 %); the first-order relaxation length σ + a is
/// 79.16 mm and the steady solution's σ = 49.28 mm.
#[test]
fn slip_step_builds_up_over_the_string_relaxation_length() {
    let s = step_response(512, 2.0, 240.0, 0.6);
    eprintln!(
        "N = 512, 2 m/s: s50/s63/s86 simulated {:?} mm, string {:?} mm, a = {:.2} mm, final F2 {:.2} N",
        s.simulated.map(|x| (x * 1e4).round() / 10.0),
        s.string.map(|x| (x * 1e4).round() / 10.0),
        s.half_length * 1e3,
        s.final_f2
    );
    for k in 0..3 {
        let rel = s.simulated[k] / s.string[k] - 1.0;
        assert!(rel.abs() < 0.05, "fraction {k}: {rel:+.3}");
    }
    // Not the steady solution's σ, and not the exponential of the first-order model.
    assert!(s.simulated[1] > 1.5 * 0.049283);
    // The figures of D5.27 (check 4a) to the digits published (mm to 0.1, a to 0.01 mm).
    let (simulated, string) = ([70.5, 84.0, 134.2], [70.6, 85.7, 135.1]);
    for k in 0..3 {
        assert!(
            (1e3 * s.simulated[k] - simulated[k]).abs() <= 0.05,
            "fraction {k}: {} mm, published {} mm",
            1e3 * s.simulated[k],
            simulated[k]
        );
        assert!(
            (1e3 * s.string[k] - string[k]).abs() <= 0.05,
            "fraction {k}: string {} mm, published {} mm",
            1e3 * s.string[k],
            string[k]
        );
    }
    assert!(
        (1e3 * s.half_length - 29.87).abs() <= 0.005,
        "a = {} mm",
        1e3 * s.half_length
    );
    // σ + a and σ of D5.27 (0.01 mm).
    let (tyre, _) = rolling();
    let string = StretchedString::of_tyre(&tyre, s.half_length).unwrap();
    let sigma = Tyre::preset("passenger")
        .unwrap()
        .derived(Reading::Consistent)
        .relaxation_length;
    let first_order = string.first_order_relaxation_length();
    assert!(
        (1e3 * first_order - 79.16).abs() <= 0.005,
        "σ + a = {first_order} m"
    );
    assert!((1e3 * sigma - 49.28).abs() <= 0.005, "σ = {sigma} m");
}

/// Gain `|F2|/(C_Fα ε0)` and phase (deg) of F2 relative to ε under `ε0 sin(2π c t/λ)`, fitted
/// by least squares (`a sin + b cos + c`) over the whole periods after the first; `c_fa` the
/// simulation's own cornering stiffness, N/rad.
fn sine_response(n: usize, speed: f64, c_e: f64, wavelength: f64, c_fa: f64) -> (f64, f64) {
    let eps0 = 1f64.to_radians();
    let omega = TAU * speed / wavelength;
    let period = TAU / omega;
    let periods = 3.0;
    let r = run(n, speed, c_e, periods * period, move |t| {
        eps0 * (omega * t).sin()
    });
    // The 3-parameter fit over t ∈ [period, 3 period].
    let (t, f2): (Vec<f64>, Vec<f64>) = r
        .samples
        .iter()
        .filter(|s| s.time >= period)
        .map(|s| (s.time, s.loads.f2))
        .unzip();
    let x = fit_sinusoid(&t, &f2, omega).unwrap();
    let gain = x[0].hypot(x[1]) / (c_fa * eps0);
    (gain, x[1].atan2(x[0]).to_degrees())
}

/// The simulation's steady F2/ε and contact half-length at constant ε = 1°, mean over the last
/// half of 0.3 m of travel.
fn steady_response(n: usize, speed: f64, c_e: f64) -> (f64, f64) {
    let eps = 1f64.to_radians();
    let duration = 0.3 / speed;
    let r = run(n, speed, c_e, duration, move |_| eps);
    let f2 = r.mean(0.5 * duration, duration, |s| s.loads.f2);
    let a = 0.5 * model(n).radius() * r.mean(0.5 * duration, duration, |s| s.alpha2 - s.alpha1);
    (f2 / eps, a)
}

/// Check 4b: sinusoidal steer at path wavelengths 4, 2, 1, 0.5 m, 2 m/s, N = 256, c_E = 240.
/// Measured gain |F2/ε|/C_Fα (C_Fα the simulation's own, 3823.7 N/rad) and phase:
/// 0.9948/−7.13°, 0.9840/−14.20°, 0.9437/−27.99°, 0.8137/−53.22° against the string's
/// 0.9962/−7.16°, 0.9849/−14.27°, 0.9423/−28.15°, 0.8044/−53.67° and the first-order lag's
/// 0.9923/−7.14°, 0.9701/−14.06°, 0.8942/−26.60°, 0.7066/−45.04° (docs/derivation-dynamics.md
/// D5.27). Asserted: the published figures to their last digit (the run is deterministic);
/// the string within the claimed 0.01 in gain and 0.5°; and that the string, not the lag, is
/// what the simulation follows: at 4 m both models are within 0.01 and 0.5° of each other,
/// so the test that tells them apart is that the simulation is nearer the string at every
/// wavelength from 2 m down, in gain, and at 1 and 0.5 m, in phase (the lag misses the
/// simulated gain by more than 0.01 from 2 m down and the phase by more than 1° from 1 m).
#[test]
fn sinusoidal_steer_follows_the_string_frequency_response() {
    let (n, speed, c_e) = (256, 2.0, 240.0);
    let (c_fa, a) = steady_response(n, speed, c_e);
    let (tyre, _) = rolling();
    let string = StretchedString::of_tyre(&tyre, a).unwrap();
    eprintln!("C_Fα (simulated) = {c_fa:.1} N/rad, a = {:.2} mm", a * 1e3);
    // (λ m, gain, phase deg) of D5.27.
    let published = [
        (4.0, 0.9948, -7.13),
        (2.0, 0.9840, -14.20),
        (1.0, 0.9437, -27.99),
        (0.5, 0.8137, -53.22),
    ];
    for (wavelength, published_gain, published_phase) in published {
        let (gain, phase) = sine_response(n, speed, c_e, wavelength, c_fa);
        let k = TAU / wavelength;
        let s = string.frequency_response(k);
        let lag =
            tyre::stretched_string::first_order_lag(k, string.first_order_relaxation_length());
        let (string_gain, string_phase) = (s.norm(), s.arg().to_degrees());
        let (lag_gain, lag_phase) = (lag.norm(), lag.arg().to_degrees());
        eprintln!(
            "λ = {wavelength} m: simulated {gain:.4} {phase:+.2}°; string {string_gain:.4} {string_phase:+.2}°; lag {lag_gain:.4} {lag_phase:+.2}°"
        );
        assert!(
            (gain - published_gain).abs() < 5e-5,
            "λ = {wavelength}: gain {gain:.5}, published {published_gain}"
        );
        assert!(
            (phase - published_phase).abs() < 5e-3,
            "λ = {wavelength}: phase {phase:.3}°, published {published_phase}°"
        );
        assert!(
            (gain - string_gain).abs() < 0.01,
            "λ = {wavelength}: gain {gain}, string {string_gain}"
        );
        assert!(
            (phase - string_phase).abs() < 0.5,
            "λ = {wavelength}: phase {phase}, string {string_phase}"
        );
        if wavelength <= 2.0 {
            assert!(
                (gain - string_gain).abs() < (gain - lag_gain).abs(),
                "λ = {wavelength}: gain {gain} nearer the lag's {lag_gain}"
            );
            assert!((gain - lag_gain).abs() > 0.01, "λ = {wavelength}");
        }
        if wavelength <= 1.0 {
            assert!(
                (phase - string_phase).abs() < (phase - lag_phase).abs(),
                "λ = {wavelength}: phase {phase} nearer the lag's {lag_phase}"
            );
            assert!((phase - lag_phase).abs() > 1.0, "λ = {wavelength}");
        }
    }
}

/// Check 4a against N and c_E (D5.27): 300 N, 2 m/s, N = 256, 512, 768 at c_E = 120 and N = 512
/// at 240. Asserts the published table (s50/s63/s86.5, simulated and the string's, to 0.1 mm;
/// a to 0.01 mm) and what it shows: with c_E = 120 the early rise carries the ringing of the
/// lateral modes excited by the step, so that 50 % is reached 4–6 % of the distance before the
/// string's (0.2 % at c_E = 240), while 63.2 and 86.5 % stay within 3.5 % of it.
#[test]
#[ignore]
fn study_slip_step() {
    // (N, c_E, simulated mm, string mm, a mm) of D5.27.
    let published = [
        (256, 120.0, [67.7, 83.6, 131.7], [71.3, 86.4, 135.8], 30.41),
        (512, 120.0, [67.4, 83.7, 131.3], [70.6, 85.7, 135.1], 29.89),
        (512, 240.0, [70.5, 84.0, 134.2], [70.6, 85.7, 135.1], 29.87),
        (768, 120.0, [66.6, 83.3, 130.7], [70.3, 85.4, 134.8], 29.68),
    ];
    let mut mismatches = Vec::new();
    for (n, c_e, simulated, string, a) in published {
        let s = step_response(n, 2.0, c_e, 0.6);
        eprintln!(
            "N = {n}, c_E = {c_e}: s50/s63/s86 simulated {:?} mm, string {:?} mm, a = {:.2} mm, final F2 {:.2} N",
            s.simulated.map(|x| (x * 1e4).round() / 10.0),
            s.string.map(|x| (x * 1e4).round() / 10.0),
            s.half_length * 1e3,
            s.final_f2
        );
        for k in 0..3 {
            for (what, got, want) in [
                ("simulated", s.simulated[k], simulated[k]),
                ("string", s.string[k], string[k]),
            ] {
                if (1e3 * got - want).abs() > 0.05 + 1e-9 {
                    mismatches.push(format!(
                        "N = {n}, c_E = {c_e}, fraction {k}, {what}: {:.3} mm, published {want} mm",
                        1e3 * got
                    ));
                }
            }
        }
        if (1e3 * s.half_length - a).abs() > 0.005 + 1e-9 {
            mismatches.push(format!(
                "N = {n}, c_E = {c_e}: a = {:.4} mm, published {a} mm",
                1e3 * s.half_length
            ));
        }
        let rel: [f64; 3] = std::array::from_fn(|k| s.simulated[k] / s.string[k] - 1.0);
        let early = if c_e < 200.0 {
            (0.04, 0.06)
        } else {
            (0.0, 0.002)
        };
        if !(early.0..early.1).contains(&-rel[0]) {
            mismatches.push(format!(
                "N = {n}, c_E = {c_e}: s50 {:+.4} against the string",
                rel[0]
            ));
        }
        for (k, r) in rel.iter().enumerate().skip(1) {
            if r.abs() >= 0.035 {
                mismatches.push(format!(
                    "N = {n}, c_E = {c_e}: fraction {k} {r:+.4} against the string"
                ));
            }
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

/// Mean loads and edges at constant ε = 1° over the last half of `travel` metres.
fn constant_slip(n: usize, speed: f64, c_e: f64, travel: f64) -> [f64; 5] {
    let eps = 1f64.to_radians();
    let duration = travel / speed;
    let r = run(n, speed, c_e, duration, move |_| eps);
    let m = |f: fn(&RigSample) -> f64| r.mean(0.5 * duration, duration, f);
    [
        m(|s| s.loads.p),
        m(|s| s.loads.f2),
        m(|s| s.loads.m3),
        m(|s| s.alpha1),
        m(|s| s.alpha2),
    ]
}

/// Check 5: in straight rolling the loads and edges do not depend on speed (D3.14: the g0 terms
/// cancel exactly in the continuum). The simulation shows the same in the limit h → 0: the
/// spread between 2, 10 and 20 m/s roughly halves when N doubles (first order, from the contact
/// edges, D5.16). The spread is the largest minus the smallest value over the three speeds,
/// divided by their mean (D5.27). Published (D5.27), N = 256 → 512: P 0.24 → 0.13 %,
/// F2 0.47 → 0.21 %, M3 2.8 → 1.1 %, α1 2.0 → 0.97 %, α2 4.9 → 2.6 %; asserted to those
/// digits, with the halving.
#[test]
fn steady_loads_do_not_depend_on_speed_in_the_limit() {
    let spread = |n: usize| {
        let x: Vec<[f64; 5]> = [2.0, 10.0, 20.0]
            .iter()
            .map(|&c| constant_slip(n, c, 240.0, 0.6))
            .collect();
        for (v, c) in x.iter().zip([2.0, 10.0, 20.0]) {
            eprintln!(
                "N = {n}, c = {c:4} m/s: P {:.3} N, F2 {:.3} N, M3 {:.4} N·m, α1 {:.5}, α2 {:.5}",
                v[0], v[1], v[2], v[3], v[4]
            );
        }
        let mut out = [0.0; 5];
        for k in 0..5 {
            let (lo, hi) = x
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v[k]), hi.max(v[k]))
                });
            let mean = x.iter().map(|v| v[k]).sum::<f64>() / 3.0;
            out[k] = (hi - lo) / mean.abs();
        }
        out
    };
    let (coarse, fine) = (spread(256), spread(512));
    eprintln!("speed spread P, F2, M3, α1, α2: N = 256 {coarse:.4?}, N = 512 {fine:.4?}");
    // (quantity, published spread at N = 256 and 512 in per cent, half a unit of the last
    // published digit in per cent).
    let published = [
        ("P", [0.24, 0.13], [0.005, 0.005]),
        ("F2", [0.47, 0.21], [0.005, 0.005]),
        ("M3", [2.8, 1.1], [0.05, 0.05]),
        ("α1", [2.0, 0.97], [0.05, 0.005]),
        ("α2", [4.9, 2.6], [0.05, 0.05]),
    ];
    for (k, (name, value, half_digit)) in published.iter().enumerate() {
        for (i, got) in [coarse[k], fine[k]].iter().enumerate() {
            assert!(
                (100.0 * got - value[i]).abs() <= half_digit[i],
                "{name}, N = {}: spread {:.4} %, published {} %",
                [256, 512][i],
                100.0 * got,
                value[i]
            );
        }
        let ratio = coarse[k] / fine[k];
        assert!(ratio > 1.5, "{name}: ratio {ratio}");
    }
    assert!(coarse[1] < 6e-3 && fine[1] < 3e-3, "F2");
    for (k, limit) in [(0, 2e-3), (2, 0.025), (3, 0.015), (4, 0.04)] {
        assert!(fine[k] < limit, "quantity {k}: {}", fine[k]);
    }
}
