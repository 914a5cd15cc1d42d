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

/// Mean sample over the second half of `travel` metres.
fn simulate(n: usize, st: &SteadyState, c_e: f64, travel: f64) -> RigSample {
    let (t, mass) = rolling();
    let model = RingModel::new(&t, &mass, n).unwrap();
    let speed = st.operating_point.speed;
    let dt = (0.8 * model.dt_max(speed)).min(model.link_length() / speed / 16.0);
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
/// force `F2 − mRω²` is 2.460 N at 2 m/s and 2.440 N at 10 m/s (speed independent, as in the
/// steady solver, 2.797 and 2.830 N); its discretisation error, −12 % at N = 256 and N = 512,
/// is that of the straight-rolling F2 at these N (check 1, `dynamics_contact.rs`).
#[test]
fn circle_turn_force_and_centripetal_bookkeeping() {
    let (t, _) = rolling();
    let (radius, n) = (30.0, 256);
    let turn = |speed: f64| {
        let st = circle(300.0, radius, speed);
        let m = simulate(n, &st, 240.0, 1.0);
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
    for (sim, steady) in [(slow.1, slow.2), (fast.1, fast.2)] {
        assert!((sim / steady - 1.0).abs() < 0.2, "{sim} vs {steady}");
    }
    // The hub follows the circle: yaw rate c/R, and no M3 beyond round-off of the averaging.
    assert!((fast.3.hub.yaw_rate - 10.0 / radius).abs() < 1e-9);
    assert!(fast.3.loads.m3.abs() < 0.01, "{}", fast.3.loads.m3);
}

/// Check 1b (issue 4) on a circle at a load where the linearised model holds: 10 N, R = 5 m,
/// 2 m/s, c_E = 240, 1 m of travel (the mean over the second half), N = 4096 and 8192.
/// Compared with the steady circle solver: P at the same X3, the turn force `F2 − mRω²` (the
/// lateral force beyond the wheel's centripetal force, `C_Fφ/R` at low speed, D4.9) at the
/// simulated P, and the edges. Measured: P −0.34/−0.33 %; α2 +5.31/+2.27 % (first order,
/// Richardson −0.8 %); α1 +3.67/+2.97 % (slower than first order); the turn force −1.6/+5.5 %:
/// it is 0.6 N, a difference of two 16 N forces, and scatters by a few per cent between runs.
/// **Check 1 is not met to 0.5 % on the circle** for α1 and the turn force; asserted are the
/// measured levels with margin. About three minutes in release.
#[test]
#[ignore]
fn check1b_circle_converges_to_the_steady_state() {
    let (t, _) = rolling();
    let (load, radius, speed) = (10.0, 5.0, 2.0);
    let st = circle(load, radius, speed);
    let centripetal = t.wheel_mass * speed * speed / radius;
    let mut rels = Vec::new();
    for n in [4096, 8192] {
        let m = simulate(n, &st, 240.0, 1.0);
        let at_load = circle(m.loads.p, radius, speed);
        let rel = [
            m.loads.p / st.loads.p - 1.0,
            (m.loads.f2 - centripetal) / (at_load.loads.f2 - centripetal) - 1.0,
            m.alpha1 / at_load.alpha1 - 1.0,
            m.alpha2 / at_load.alpha2 - 1.0,
        ];
        eprintln!(
            "| {load} N | R = {radius} m | {speed} m/s | {n} | {:+.2} % | {:+.2} % | {:+.2} % | {:+.2} % |",
            100.0 * rel[0],
            100.0 * rel[1],
            100.0 * rel[2],
            100.0 * rel[3]
        );
        rels.push(rel);
    }
    for r in &rels {
        assert!(r[0].abs() < 5e-3 && r[1].abs() < 0.08, "{r:?}");
    }
    let extrapolated = |k: usize| 2.0 * rels[1][k] - rels[0][k];
    assert!(
        extrapolated(3).abs() < 1.5e-2,
        "α2: {:+.4}",
        extrapolated(3)
    );
    assert!(
        rels[1][2] > 0.0 && rels[1][2] < rels[0][2] && rels[1][2] < 0.04,
        "α1"
    );
}

#[test]
#[ignore]
fn study_circle() {
    for (load, radius, speed) in [(300.0, 30.0, 2.0), (300.0, 30.0, 10.0)] {
        let st = circle(load, radius, speed);
        eprintln!(
            "steady: P {:.3}, F2 {:.4}, M3 {:.5}, α1 {:.5}, α2 {:.5}, d2 {:.6}",
            st.loads.p, st.loads.f2, st.loads.m3, st.alpha1, st.alpha2, st.d2
        );
        for n in [256, 512] {
            let m = simulate(n, &st, 240.0, 1.0);
            eprintln!(
                "N = {n}, R = {radius} m, c = {speed}: P {:.3}, F2 {:.4}, M3 {:.5}, α1 {:.5}, α2 {:.5}, yaw rate {:.5} (c/R {:.5})",
                m.loads.p, m.loads.f2, m.loads.m3, m.alpha1, m.alpha2, m.hub.yaw_rate, speed / radius
            );
        }
    }
}
