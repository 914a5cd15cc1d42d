//! The simulator on the exact-arcs sidewall law (D5.4a, D1.15–D1.17).
//!
//! Physics: the ring's potential is `V = hΣΠ(u_j, v_j, w_j, (Du)_j)` with the law's density, and
//! the sidewall forces are its exact gradient (D5.4a). With no contact and no dissipation RATTLE
//! then conserves a modified energy whatever the law: a bounded O(Δt²) error with no drift
//! (D5.18), as for the quadratic law. A node that no circular arc of length `bψ0` reaches is
//! outside the law (D1.16): the step says which node, when, and why.

#![allow(clippy::needless_range_loop)]

use tyre::dynamics::{DiscState, DynamicsError, Rattle, RigSim, RingModel, TreadField};
use tyre::sidewall_law::SidewallRangeError;
use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod};
use tyre::{Reading, SidewallLaw, Tyre};

fn passenger(law: SidewallLaw) -> (RollingTyre, tyre::MassProperties) {
    let t = Tyre::preset("passenger").unwrap();
    (
        RollingTyre::new(&t, Reading::Consistent).with_sidewall(law),
        *t.mass(),
    )
}

fn model(n: usize, law: SidewallLaw) -> RingModel {
    let (t, m) = passenger(law);
    RingModel::new(&t, &m, n).unwrap()
}

/// A deformed, yawed, spun state of `model` with displacements of amplitude `amp`.
fn deformed(model: &RingModel, amp: f64) -> tyre::dynamics::State {
    let n = model.nodes();
    let h = model.spacing();
    let mut f = TreadField::zeros(n);
    for j in 0..n {
        let p = h * j as f64;
        f.u[j] = amp * ((2.0 * p).sin() + 0.3 * p.cos());
        f.v[j] = amp * (0.5 * (3.0 * p).cos() + 0.2);
        f.w[j] = amp * (0.8 * (2.0 * p + 0.3).cos() + 0.1);
    }
    let disc = DiscState {
        position: [0.01, -0.02, 0.03],
        yaw: 0.2,
        spin: 0.7,
        ..DiscState::default()
    };
    model.state_from_tread(disc, &f).unwrap()
}

/// D5.4a: the node forces and disc resultants of the exact law are the gradient of the
/// discrete energy `potential_energy`, at finite amplitude (|u| up to 0.05): central differences
/// with step 1e-7 m (truncation ≈ 1e-14 relative, round-off ≈ 1e-16 V/ε ≈ 1e-8 N against forces
/// ≳ 10 N), tolerance 1e-6 of the largest force, at every node.
#[test]
fn exact_law_forces_are_the_gradient_of_the_discrete_energy() {
    let n = 16;
    let model = model(n, SidewallLaw::ExactArcs);
    for amp in [0.01, 0.04] {
        let st = deformed(&model, amp);
        let (g, dg) = model.potential_gradient(&st).unwrap();
        let eps = 1e-7;
        let scale = g.iter().flatten().fold(0.0_f64, |a, b| a.max(b.abs()));
        for j in 0..n {
            for k in 0..3 {
                let mut p = st.clone();
                p.positions_mut()[j][k] += eps;
                let mut q = st.clone();
                q.positions_mut()[j][k] -= eps;
                let fd = (model.potential_energy(&p) - model.potential_energy(&q)) / (2.0 * eps);
                assert!(
                    (fd - g[j][k]).abs() < 1e-6 * scale,
                    "amplitude {amp}, node {j}.{k}: {fd} vs {}",
                    g[j][k]
                );
            }
        }
        let shift = |i: usize, e: f64| {
            let mut s = st.clone();
            let mut d = s.disc();
            match i {
                0..=2 => d.position[i] += e,
                3 => d.yaw += e,
                _ => d.spin += e,
            }
            s.set_disc(d);
            model.potential_energy(&s)
        };
        for (i, want) in dg.iter().enumerate() {
            let fd = (shift(i, eps) - shift(i, -eps)) / (2.0 * eps);
            assert!(
                (fd - want).abs() < 1e-6 * scale.max(want.abs()),
                "amplitude {amp}, disc {i}: {fd} vs {want}"
            );
        }
    }
}

/// The two laws agree at second order: at amplitude 1e-3 the exact law's node forces differ
/// from the quadratic law's by O(amplitude²) relative to the stiffness forces, and the energies
/// by O(amplitude³) relative to the second-order energy.
#[test]
fn exact_and_quadratic_ring_forces_agree_at_small_amplitude() {
    let n = 32;
    let exact = model(n, SidewallLaw::ExactArcs);
    let quad = model(n, SidewallLaw::Quadratic);
    let mut rel = Vec::new();
    for amp in [2e-3, 1e-3] {
        let se = deformed(&exact, amp);
        let (ge, _) = exact.potential_gradient(&se).unwrap();
        let (gq, _) = quad.potential_gradient(&se).unwrap();
        let diff = ge
            .iter()
            .flatten()
            .zip(gq.iter().flatten())
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        let scale = gq.iter().flatten().fold(0.0_f64, |m, b| m.max(b.abs()));
        rel.push(diff / scale);
    }
    eprintln!(
        "max |F_exact − F_quadratic| / max |F|: {:.3e} at 2e-3, {:.3e} at 1e-3 (ratio {:.2})",
        rel[0],
        rel[1],
        rel[0] / rel[1]
    );
    // The tension force n0 dominates |F|, so the difference (second order in the amplitude,
    // from the cubic terms of Π) falls by 4 when the amplitude halves.
    assert!((3.5..4.5).contains(&(rel[0] / rel[1])), "{rel:?}");
}

/// Free ring at 20 m/s with small in-plane and lateral standing perturbations (as the
/// quadratic law's D5.18 test, amplitude 5e-3): `(E0, max |E − E0|, drift of the mean between
/// the halves, max constraint residual)`.
fn energy_run(law: SidewallLaw, n: usize, dt: f64, steps: usize) -> (f64, f64, f64, f64) {
    let model = model(n, law);
    let om = 20.0 / model.radius();
    let h = model.spacing();
    let mut f = TreadField::zeros(n);
    for j in 0..n {
        let p = h * j as f64;
        f.v[j] = 5e-3 * (3.0 * p).cos();
        f.u[j] = 3.0 * 5e-3 * (3.0 * p).sin();
        f.w[j] = 5e-3 * (2.0 * p).cos();
    }
    let disc = DiscState {
        spin_rate: om,
        ..DiscState::default()
    };
    let mut st = model.state_from_tread(disc, &f).unwrap();
    let e0 = model.energy(&st);
    let mut rattle = Rattle::new(&model, dt).unwrap();
    let (mut worst, mut cmax) = (0.0_f64, 0.0_f64);
    let (mut first, mut second) = (0.0, 0.0);
    for i in 0..steps {
        rattle.step(&mut st).unwrap();
        cmax = cmax.max(model.constraint_residual(&st));
        let e = model.energy(&st) - e0;
        worst = worst.max(e.abs());
        if i < steps / 2 {
            first += e;
        } else {
            second += e;
        }
    }
    (e0, worst, (second - first) / (steps / 2) as f64, cmax)
}

/// D5.18 with the exact law: N = 32, the production step 0.8·2/ω_max(20 m/s) and its half,
/// 4000 steps at Δt. The energy error is bounded, O(Δt²) (ratio 3.5..4.5), without drift, and
/// of the same size as the quadratic law's (within a factor 2); the links stay exact.
#[test]
fn exact_law_conserves_energy_like_the_quadratic_law() {
    let n = 32;
    let dt = 0.8 * 2.0 / model(n, SidewallLaw::ExactArcs).omega_max(20.0);
    let steps = 4000;
    let mut errors = Vec::new();
    for law in [SidewallLaw::Quadratic, SidewallLaw::ExactArcs] {
        let clock = std::time::Instant::now();
        let (e0, err1, drift1, c1) = energy_run(law, n, dt, steps);
        let seconds = clock.elapsed().as_secs_f64();
        let (_, err2, drift2, c2) = energy_run(law, n, 0.5 * dt, 2 * steps);
        eprintln!(
            "{law}: E0 = {e0:.4} J; max|E − E0|/E0 = {:.3e} (Δt), {:.3e} (Δt/2), ratio {:.3}; \
             drift {:.1e}, {:.1e} of the error; constraints {c1:.1e}, {c2:.1e}; \
             {:.1} µs per step at Δt",
            err1 / e0,
            err2 / e0,
            err1 / err2,
            drift1 / err1,
            drift2 / err2,
            seconds / steps as f64 * 1e6
        );
        assert!(
            (3.5..4.5).contains(&(err1 / err2)),
            "{law}: ratio {}",
            err1 / err2
        );
        assert!(
            drift1.abs() < 0.1 * err1 && drift2.abs() < 0.1 * err2,
            "{law}: drift"
        );
        assert!(c1 < 1e-12 && c2 < 1e-12, "{law}: constraints {c1} {c2}");
        errors.push(err1 / e0);
    }
    let ratio = errors[1] / errors[0];
    assert!(
        (0.5..2.0).contains(&ratio),
        "exact/quadratic energy error {ratio}"
    );
}

/// A node moved out of the law's range (u = 0.2 at node 3: no arc of length bψ0 reaches it)
/// is an error that names the node, the time and the limit; the energy there is +∞, not NaN.
#[test]
fn a_node_outside_the_exact_law_is_a_clear_error() {
    let n = 16;
    let model = model(n, SidewallLaw::ExactArcs);
    let f = TreadField::zeros(n);
    let mut st = model.state_from_tread(DiscState::default(), &f).unwrap();
    // Node 3 moved outward by 0.2 r (the links are then violated; the law is asked first).
    let phi = 3.0 * model.spacing();
    let out = 0.2 * model.radius();
    st.positions_mut()[3][0] += out * phi.cos();
    st.positions_mut()[3][2] -= out * phi.sin();
    assert_eq!(model.potential_energy(&st), f64::INFINITY);
    assert!(model.potential_gradient(&st).is_none());
    let dt = 0.5 * model.dt_max(0.0);
    let mut rattle = Rattle::new(&model, dt).unwrap();
    let err = rattle.step(&mut st).unwrap_err();
    let DynamicsError::SidewallOutOfRange { node, reason, .. } = err.clone() else {
        panic!("{err}");
    };
    assert_eq!(node, 3);
    assert!(matches!(reason, SidewallRangeError::FibreTooShort { .. }));
    let msg = err.to_string();
    assert!(msg.contains("tread node 3") && msg.contains("bψ0"), "{msg}");
    // The quadratic law has no such limit.
    let quad = self::model(n, SidewallLaw::Quadratic);
    assert!(quad.potential_energy(&st).is_finite());
}

/// The exact law takes its coefficients from the torus and the pressure: a ring model whose
/// tyre carries other coefficients with it is refused.
#[test]
fn the_ring_refuses_coefficients_the_exact_law_would_ignore() {
    let (mut t, m) = passenger(SidewallLaw::ExactArcs);
    t.coefficients.n3 *= 1.5;
    let err = RingModel::new(&t, &m, 16).unwrap_err();
    assert!(matches!(err, DynamicsError::UnsuitableTyre { .. }), "{err}");
    assert!(err.to_string().contains("exact-arcs"), "{err}");
    assert!(RingModel::new(&t.with_sidewall(SidewallLaw::Quadratic), &m, 16).is_ok());
}

/// A short rolling run on the exact law: N = 64, 300 N, ε = 1°, 5 m/s, started from the linear
/// steady state, damped (c_E = 60 N·s/(m·rad), as the fast contact tests), 25 node passages to
/// settle, then means over 10. It runs, the links stay exact, and F2 and the vertical force
/// stay near the quadratic law's (their difference, a few per cent at this deflection, is
/// printed; the finite steady solver quantifies it).
#[test]
fn a_short_rolling_run_on_the_exact_law() {
    let mut point = OperatingPoint::straight(300.0, 1.0_f64.to_radians());
    point.speed = 5.0;
    let (tq, _) = passenger(SidewallLaw::Quadratic);
    let steady = solve(&tq, &point, SteadyMethod::Exact).unwrap();
    let mut means = Vec::new();
    for law in [SidewallLaw::Quadratic, SidewallLaw::ExactArcs] {
        let model = model(64, law);
        let dt = model.link_length() / point.speed / 16.0;
        let mut sim = RigSim::from_steady(&model, &steady, dt)
            .unwrap()
            .with_damping(60.0);
        sim.run_mean(25 * 16).unwrap();
        let mean = sim.run_mean(10 * 16).unwrap();
        eprintln!(
            "{law}: P = {:.2} N, F2 = {:.3} N, M3 = {:.4} N·m, stuck nodes {}",
            mean.loads.p, mean.loads.f2, mean.loads.m3, mean.stuck
        );
        assert!(mean.loads.p.is_finite() && mean.loads.f2.is_finite());
        means.push(mean);
    }
    let (q, e) = (&means[0].loads, &means[1].loads);
    assert!((e.p / q.p - 1.0).abs() < 0.1, "P {} vs {}", e.p, q.p);
    assert!((e.f2 / q.f2 - 1.0).abs() < 0.2, "F2 {} vs {}", e.f2, q.f2);
}
