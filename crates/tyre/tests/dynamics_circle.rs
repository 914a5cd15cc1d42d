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
