//! Rig mode on a circle (issue 4, check 1b; D4, D5.22): the hub moves on a circle of radius R
//! at constant speed with the wheel plane tangent to it (β = χ, yaw rate c/R), at the steady
//! height, free spin. Started from the steady circle state, the simulation should reproduce it.

use tyre::dynamics::{RigSample, RigSim, RingModel};
use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::{Reading, Tyre};

fn rolling() -> (RollingTyre, tyre::MassProperties) {
    let t = Tyre::preset("passenger").unwrap();
    (RollingTyre::new(&t, Reading::Consistent), *t.mass())
}

fn circle(load: f64, radius: f64, speed: f64) -> SteadyState {
    let (t, _) = rolling();
    let mut point = OperatingPoint::straight(load, 0.0);
    point.speed = speed;
    point.path_radius = Some(radius);
    solve(&t, &point, SteadyMethod::Exact).unwrap()
}

/// Mean sample over the second half of `travel` metres, at `stability` times the stability
/// limit of the free ring (D5.20) or 16.38 steps per node passage, whichever is shorter.
fn simulate(n: usize, st: &SteadyState, c_e: f64, travel: f64, stability: f64) -> RigSample {
    let (t, mass) = rolling();
    let model = RingModel::new(&t, &mass, n).unwrap();
    let speed = st.operating_point.speed;
    let dt = (stability * model.dt_max(speed)).min(model.link_length() / speed / 16.38);
    let mut sim = RigSim::from_steady(&model, st, dt)
        .unwrap()
        .with_damping(c_e);
    let steps = (travel / speed / dt) as usize;
    sim.run_mean(steps / 2).unwrap();
    sim.run_mean(steps / 2).unwrap()
}

/// Check 1b on R = 30 m at 300 N, N = 256, c_E = 240: the centripetal bookkeeping and the turn
/// force. Measured: F2(10 m/s) − F2(2 m/s) = 63.98 N against `m(c₁² − c₀²)/R` = 64.00 N (the
/// whole wheel's mass: the disc's through the rig, the tread's through the sidewall); the turn
/// force `F2 − mRω²` is 2.460 N at 2 m/s and 2.441 N at 10 m/s (speed independent, as in the
/// steady solver, 2.797 and 2.830 N); its discretisation error is −12.1 % at 2 m/s and −13.8 %
/// at 10 m/s (−11.7 and −12.5 % at N = 512, `study_circle`), about twice the straight-rolling F2's at 300 N (−6.44 %
/// at N = 512, D5.25).
#[test]
fn circle_turn_force_and_centripetal_bookkeeping() {
    let (t, _) = rolling();
    let (radius, n) = (30.0, 256);
    let turn = |speed: f64| {
        let st = circle(300.0, radius, speed);
        let m = simulate(n, &st, 240.0, 1.0, 0.8);
        let centripetal = t.wheel_mass * speed * speed / radius;
        (
            m.loads.f2,
            m.loads.f2 - centripetal,
            st.loads.f2 - centripetal,
            m,
        )
    };
    let (slow, fast) = (turn(2.0), turn(10.0));
    eprintln!(
        "F2 {:.3} / {:.3} N; turn force sim {:.4} / {:.4}, steady {:.4} / {:.4} N",
        slow.0, fast.0, slow.1, fast.1, slow.2, fast.2
    );
    let expected = t.wheel_mass * (100.0 - 4.0) / radius;
    assert!(((fast.0 - slow.0) / expected - 1.0).abs() < 2e-3);
    assert!((fast.1 / slow.1 - 1.0).abs() < 0.03);
    for ((sim, steady), published) in [((slow.1, slow.2), -12.1), ((fast.1, fast.2), -13.8)] {
        assert!((sim / steady - 1.0).abs() < 0.2, "{sim} vs {steady}");
        let error = 100.0 * (sim / steady - 1.0);
        assert!(
            (error - published).abs() <= 0.05,
            "turn force {error:+.3} %, published {published} %"
        );
    }
    // The figures above (and D5.25, "On a circle") to their published digits.
    assert!(
        (fast.0 - slow.0 - 63.98).abs() <= 0.005,
        "{}",
        fast.0 - slow.0
    );
    assert!((expected - 64.00).abs() <= 0.005, "{expected}");
    for (got, published) in [
        (slow.1, 2.460),
        (fast.1, 2.441),
        (slow.2, 2.797),
        (fast.2, 2.830),
    ] {
        assert!(
            (got - published).abs() <= 5e-4,
            "turn force {got:.4} N, published {published} N"
        );
    }
    // The hub follows the circle: yaw rate c/R, and no M3 beyond round-off of the averaging.
    assert!((fast.3.hub.yaw_rate - 10.0 / radius).abs() < 1e-9);
    assert!(fast.3.loads.m3.abs() < 0.01, "{}", fast.3.loads.m3);
}

/// Check 1b's case: load (N), path radius (m), speed (m/s).
const CHECK1B: (f64, f64, f64) = (10.0, 5.0, 0.5);

/// One check-1b run at `n` nodes over `travel` metres (c_E = 240, half the stability limit):
/// the relative differences `[P, turn force, α1, α2]` from the steady circle state (P at the
/// same X3, the rest at the simulated P), the simulated M3 (N·m), and the steady turn force
/// times the contact half-length (N·m), the scale M3 is compared with.
fn check1b_run(n: usize, travel: f64) -> ([f64; 4], f64, f64) {
    let (t, _) = rolling();
    let (load, radius, speed) = CHECK1B;
    let st = circle(load, radius, speed);
    let centripetal = t.wheel_mass * speed * speed / radius;
    let m = simulate(n, &st, 240.0, travel, 0.5);
    let at_load = circle(m.loads.p, radius, speed);
    let turn = at_load.loads.f2 - centripetal;
    let rel = [
        m.loads.p / st.loads.p - 1.0,
        (m.loads.f2 - centripetal) / turn - 1.0,
        m.alpha1 / at_load.alpha1 - 1.0,
        m.alpha2 / at_load.alpha2 - 1.0,
    ];
    let half_length = t.tread_radius * 0.5 * (at_load.alpha2 - at_load.alpha1);
    (rel, m.loads.m3, turn * half_length)
}

/// The forces of check 1b's case that D5.25 quotes for choosing 0.5 m/s: the steady turn force
/// `F2 − mRω²` is 0.62 N, and the wheel's centripetal force `mc²/R` is 1.0 N at 0.5 m/s and
/// 16.0 N at 2 m/s, where the steady F2 is 16.6 N (to the published digits).
#[test]
fn check1b_turn_force_is_not_a_small_difference_at_half_a_metre_per_second() {
    let (t, _) = rolling();
    let (load, radius, speed) = CHECK1B;
    let st = circle(load, radius, speed);
    let centripetal = |c: f64| t.wheel_mass * c * c / radius;
    let turn = st.loads.f2 - centripetal(speed);
    eprintln!(
        "turn force {turn:.4} N, mc²/R {:.4} N at 0.5 m/s, {:.4} N at 2 m/s",
        centripetal(speed),
        centripetal(2.0)
    );
    assert!((turn - 0.62).abs() <= 0.005, "turn force {turn} N");
    assert!((centripetal(speed) - 1.0).abs() <= 0.05);
    assert!((centripetal(2.0) - 16.0).abs() <= 0.05);
    let f2_at_2 = circle(load, radius, 2.0).loads.f2;
    assert!((f2_at_2 - 16.6).abs() <= 0.05, "F2 {f2_at_2} N at 2 m/s");
}

/// Check 1b, coarse version for CI (the ignored test below is the full one): 10 N, R = 5 m,
/// 0.5 m/s, N = 1024, 0.6 m of travel, half the stability limit. Measured: P −0.51 %, turn
/// force −0.61 %, α1 +17.3 %, α2 +18.8 % (the first-order edge error of two nodes per half
/// contact; it halves with N, see below).
#[test]
fn check1b_coarse_on_a_circle() {
    let ([p, turn, a1, a2], ..) = check1b_run(1024, 0.6);
    eprintln!("P {p:+.4}, turn force {turn:+.4}, α1 {a1:+.4}, α2 {a2:+.4}");
    assert!(p.abs() < 7e-3, "P {p:+.4}");
    assert!(turn.abs() < 8e-3, "turn force {turn:+.4}");
    assert!(
        (0.15..0.20).contains(&a1) && (0.16..0.21).contains(&a2),
        "{a1} {a2}"
    );
    // The N = 1024 row of D5.25's check-1b table, which this run reproduces, to its digits
    // (±0.005 points of per cent).
    for (name, got, published) in [
        ("P", p, -0.51),
        ("turn force", turn, -0.61),
        ("α1", a1, 17.25),
        ("α2", a2, 18.79),
    ] {
        assert!(
            (100.0 * got - published).abs() <= 0.005,
            "{name}: {:+.4} %, published {published:+} %",
            100.0 * got
        );
    }
}

/// Check 1b (issue 4) on a circle at a load where the linearised model holds: 10 N, R = 5 m,
/// 0.5 m/s, c_E = 240, 1 m of travel (the mean over the second half), N = 1024, 2048 and 4096,
/// at half the free ring's stability limit (at N = 4096 with contact, 0.8 of it chatters,
/// 0.72 marginal and 0.65 stable: D5.25). Compared with the steady circle solver: P at the same
/// X3, and at the simulated P the turn force `F2 − mRω²` (the lateral force beyond the wheel's
/// centripetal force, `C_Fφ/R`, D4.9), the edges and M3 (0 by symmetry).
///
/// The speed is low so that the turn force (0.62 N) is not the small difference of two large
/// forces: at 0.5 m/s `mRω²` is 1.0 N. At 2 m/s (`mRω²` 16.0 N, F2 16.6 N) the simulated F2 wanders slowly by
/// ±0.001 N at 16.37 (fractional) steps per passage and ±0.02 N at 16 (D5.15c); at 0.5 m/s the
/// means over successive quarter metres agree to 1e-5 N.
///
/// Asserts D5.25's check-1b table to its published digits: P, the turn force and the edges at
/// N = 1024, 2048 and 4096 (±0.005 points of per cent: P −0.51 / −0.33 / −0.29 %, turn force
/// −0.61 / −0.49 / −0.45 %, α1 +17.25 / +8.62 / +4.31 %, α2 +18.79 / +9.41 / +4.71 %), the
/// Richardson extrapolation from N = 2048 and 4096 (α1 −0.007 %, α2 −0.001 %, ±0.0005 points)
/// and its ratios (2.00, ±0.005), |M3| (3e-6, 1e-6 and below 1e-6 N·m, one digit) and the scale
/// it is compared with, the turn force times the contact half-length (1.2e-3 N·m). The geometric
/// nonlinearity of D5.25 at 10 N is −0.3 to −0.4 %. About 65 s in release.
#[test]
#[ignore]
fn check1b_circle_converges_to_the_steady_state() {
    let (load, radius, speed) = CHECK1B;
    let mut rels = Vec::new();
    let mut moments = Vec::new();
    for n in [1024, 2048, 4096] {
        let (rel, m3, moment_scale) = check1b_run(n, 1.0);
        eprintln!(
            "| {load} N | R = {radius} m | {speed} m/s | {n} | {:+.3} % | {:+.3} % | {:+.3} % | {:+.3} % | M3 {m3:.2e} N·m | scale {moment_scale:.3e} N·m |",
            100.0 * rel[0],
            100.0 * rel[1],
            100.0 * rel[2],
            100.0 * rel[3]
        );
        rels.push(rel);
        moments.push((m3, moment_scale));
        assert!(
            m3.abs() < 5e-3 * moment_scale,
            "M3 {m3} N·m against {moment_scale} N·m"
        );
    }
    let fine = rels[2];
    assert!(fine[0].abs() < 5e-3, "P: {:+.4}", fine[0]);
    assert!(fine[1].abs() < 5e-3, "turn force: {:+.4}", fine[1]);
    // The turn force converges: each halving of h shrinks its difference.
    assert!(rels[0][1].abs() > rels[1][1].abs() && rels[1][1].abs() > fine[1].abs());
    let mut mismatches = Vec::new();
    let mut compare = |name: String, got: f64, want: f64, half_digit: f64| {
        if (got - want).abs() > half_digit + 1e-12 {
            mismatches.push(format!("{name}: {got:+.5}, published {want:+}"));
        }
    };
    for k in 2..4 {
        let ratio = rels[1][k] / fine[k];
        let extrapolated = 2.0 * fine[k] - rels[1][k];
        eprintln!(
            "edge {k}: ratio {ratio:.3}, Richardson {:+.4} %",
            100.0 * extrapolated
        );
        assert!((1.6..2.5).contains(&ratio), "edge {k}: ratio {ratio}");
        assert!(extrapolated.abs() < 5e-3, "edge {k}: {extrapolated:+.4}");
        compare(format!("edge {k}: ratio"), ratio, 2.00, 0.005);
        compare(
            format!("edge {k}: Richardson (%)"),
            100.0 * extrapolated,
            [-0.007, -0.001][k - 2],
            0.0005,
        );
    }
    let table = [
        [-0.51, -0.61, 17.25, 18.79],
        [-0.33, -0.49, 8.62, 9.41],
        [-0.29, -0.45, 4.31, 4.71],
    ];
    for ((rel, want), n) in rels.iter().zip(table).zip([1024, 2048, 4096]) {
        for k in 0..4 {
            compare(
                format!("N = {n}, quantity {k} (%)"),
                100.0 * rel[k],
                want[k],
                0.005,
            );
        }
    }
    // |M3| to one digit: 3e-6, 1e-6, below 1e-6 N·m; the scale 1.2e-3 N·m.
    for ((m3, _), want) in moments.iter().zip([3.0, 1.0]) {
        compare(
            "|M3| (µN·m, one digit)".into(),
            (1e6 * m3.abs()).round(),
            want,
            0.0,
        );
    }
    for (_, scale) in &moments {
        compare("M3 scale (mN·m)".into(), 1e3 * scale, 1.2, 0.05);
    }
    if moments[2].0.abs() >= 1e-6 {
        mismatches.push(format!(
            "N = 4096: |M3| {:.2e} N·m, published below 1e-6",
            moments[2].0
        ));
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

/// The circle of `circle_turn_force_and_centripetal_bookkeeping` (300 N, R = 30 m, c_E = 240)
/// at N = 256 and 512, 2 and 10 m/s: the hub's yaw rate is c/R, and the turn force `F2 − mRω²`
/// misses the steady solver's by −12.1 / −11.7 % (N = 256 / 512) at 2 m/s and −13.8 / −12.5 %
/// at 10 m/s (asserted to ±0.05 points): it falls with N, but not yet at first order.
#[test]
#[ignore]
fn study_circle() {
    let (t, _) = rolling();
    let radius = 30.0;
    let mut mismatches = Vec::new();
    for (speed, published) in [(2.0, [-12.1, -11.7]), (10.0, [-13.8, -12.5])] {
        let st = circle(300.0, radius, speed);
        let centripetal = t.wheel_mass * speed * speed / radius;
        eprintln!(
            "steady: P {:.3}, F2 {:.4}, M3 {:.5}, α1 {:.5}, α2 {:.5}, d2 {:.6}",
            st.loads.p, st.loads.f2, st.loads.m3, st.alpha1, st.alpha2, st.d2
        );
        for (n, want) in [256, 512].into_iter().zip(published) {
            let m = simulate(n, &st, 240.0, 1.0, 0.8);
            let turn_error =
                100.0 * ((m.loads.f2 - centripetal) / (st.loads.f2 - centripetal) - 1.0);
            eprintln!(
                "N = {n}, R = {radius} m, c = {speed}: P {:.3}, F2 {:.4}, M3 {:.5}, α1 {:.5}, α2 {:.5}, yaw rate {:.5} (c/R {:.5}), turn force {turn_error:+.3} %",
                m.loads.p, m.loads.f2, m.loads.m3, m.alpha1, m.alpha2, m.hub.yaw_rate, speed / radius
            );
            assert!((m.hub.yaw_rate - speed / radius).abs() < 1e-9);
            if (turn_error - want).abs() > 0.05 + 1e-9 {
                mismatches.push(format!(
                    "{speed} m/s, N = {n}: turn force {turn_error:+.4} %, published {want:+} %"
                ));
            }
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}
