//! Invariants of the finite steady theory (D6): straight rolling is independent of speed
//! (ρc² is absorbed in the tension, D6.4), backward rolling mirrors forward rolling, the paper's
//! closure echoes its F2, F1 shifts the contact, the disc's moment balance differs from the
//! conservative power balance by exactly the peel-off loss at the trailing kink (D6.9), real
//! loads converge without NaN, and bad inputs are refused before any work.

use tyre::steady::{
    characteristics_with, solve, Direction, LateralClosure, OperatingPoint, RollingTyre,
    SteadyError, SteadyMethod, SteadyState,
};
use tyre::{Reading, Tyre};

fn tyre(name: &str) -> RollingTyre {
    RollingTyre::new(&Tyre::preset(name).unwrap(), Reading::Consistent)
}

fn finite(t: &RollingTyre, p: &OperatingPoint) -> SteadyState {
    solve(t, p, SteadyMethod::Finite).unwrap()
}

fn point(load: f64, f1: f64, eps_deg: f64, speed: f64) -> OperatingPoint {
    OperatingPoint {
        longitudinal_force: f1,
        speed,
        ..OperatingPoint::straight(load, eps_deg.to_radians())
    }
}

/// Every number of a state, for the NaN check.
fn numbers(s: &SteadyState) -> Vec<f64> {
    let mut v = vec![
        s.alpha1,
        s.alpha2,
        s.contact_length,
        s.contact_centre_shift,
        s.d1,
        s.d2,
        s.d3,
        s.loads.f1,
        s.loads.f2,
        s.loads.p,
        s.loads.m2,
        s.loads.m3,
    ];
    v.extend(s.delta.iter().chain(&s.delta1).chain(&s.spin_ratio));
    for e in &s.edge_reactions {
        v.extend([e.alpha, e.nu1, e.nu2, e.nu3]);
    }
    v.extend(s.contact_reactions.iter().flatten());
    let sh = &s.shape;
    v.extend(
        sh.alpha
            .iter()
            .chain(&sh.radial)
            .chain(&sh.circumferential)
            .chain(&sh.lateral),
    );
    v.extend(sh.tension.iter().flatten());
    v.extend(s.warnings.iter().flat_map(|w| [w.value, w.limit]));
    v
}

#[test]
fn straight_rolling_is_independent_of_speed() {
    // D6.4: with N = (T − ρc²)t the free-arc equations, the edge conditions and the resultants
    // contain no speed; only the tension (by ρc²) and the edge reactions change.
    let t = tyre("passenger");
    for (load, f1, eps) in [(4000.0, 0.0, 1.0), (1500.0, 400.0, -2.0)] {
        let base = finite(&t, &point(load, f1, eps, 0.0));
        for speed in [10.0, 40.0] {
            let s = finite(&t, &point(load, f1, eps, speed));
            let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-9 * scale;
            for (a, b) in [
                (base.alpha1, s.alpha1),
                (base.alpha2, s.alpha2),
                (base.d1, s.d1),
                (base.d2, s.d2),
                (base.d3, s.d3),
            ] {
                assert!(close(a, b, 1.0), "{speed}: {a} vs {b}");
            }
            let pr = load * t.tread_radius;
            let (x, y) = (base.loads, s.loads);
            for (a, b, sc) in [
                (x.f1, y.f1, load),
                (x.f2, y.f2, load),
                (x.p, y.p, load),
                (x.m2, y.m2, pr),
                (x.m3, y.m3, pr),
            ] {
                assert!(close(a, b, sc), "{speed}: {a} vs {b}");
            }
            let sh = (&base.shape, &s.shape);
            for (a, b) in
                sh.0.radial
                    .iter()
                    .zip(&sh.1.radial)
                    .chain(sh.0.circumferential.iter().zip(&sh.1.circumferential))
                    .chain(sh.0.lateral.iter().zip(&sh.1.lateral))
            {
                assert!(close(*a, *b, 1.0), "{speed}: shape {a} vs {b}");
            }
            // The tension carries ρc² on top.
            let rc2 = t.tread_density * speed * speed;
            let (ta, tb) = (sh.0.tension[200].unwrap(), sh.1.tension[200].unwrap());
            assert!((tb - ta - rc2).abs() < 1e-9 * ta, "{ta} {tb} {rc2}");
        }
    }
}

#[test]
fn backward_rolling_mirrors_forward_rolling() {
    // The mirror α → −α, V → −V, ε → −ε, F1 → −F1 (as in the linear solver).
    let t = tyre("passenger");
    let fwd = finite(&t, &point(3000.0, -300.0, -1.5, 12.0));
    let bwd = finite(
        &t,
        &OperatingPoint {
            direction: Direction::Backward,
            ..point(3000.0, 300.0, 1.5, 12.0)
        },
    );
    let eq = |x: f64, y: f64, scale: f64| assert!((x - y).abs() < 1e-9 * scale, "{x} vs {y}");
    let pr = 3000.0 * t.tread_radius;
    eq(bwd.alpha1, -fwd.alpha2, 1.0);
    eq(bwd.alpha2, -fwd.alpha1, 1.0);
    eq(bwd.d1, -fwd.d1, 1.0);
    eq(bwd.d2, fwd.d2, 1.0);
    eq(bwd.d3, fwd.d3, 1.0);
    eq(bwd.loads.f1, -fwd.loads.f1, 3000.0);
    eq(bwd.loads.f2, fwd.loads.f2, 3000.0);
    eq(bwd.loads.m2, -fwd.loads.m2, pr);
    eq(bwd.loads.m3, -fwd.loads.m3, pr);
    eq(bwd.edge_reactions[0].nu2, fwd.edge_reactions[1].nu2, 3000.0);
    eq(
        bwd.edge_reactions[0].nu3,
        -fwd.edge_reactions[1].nu3,
        3000.0,
    );
}

#[test]
fn the_paper_closure_echoes_its_lateral_force() {
    // With F2 given as the leading-edge closure's own F2 the state is the same one.
    let t = tyre("passenger");
    let lead = finite(&t, &point(2000.0, 100.0, 1.0, 10.0));
    let paper = finite(
        &t,
        &OperatingPoint {
            closure: LateralClosure::Paper {
                lateral_force: lead.loads.f2,
            },
            ..point(2000.0, 100.0, 1.0, 10.0)
        },
    );
    assert!((paper.loads.f2 - lead.loads.f2).abs() < 1e-9 * 2000.0);
    assert!((paper.d3 - lead.d3).abs() < 1e-9 && (paper.alpha1 - lead.alpha1).abs() < 1e-9);
    let other = finite(
        &t,
        &OperatingPoint {
            closure: LateralClosure::Paper {
                lateral_force: -150.0,
            },
            ..point(2000.0, 100.0, 1.0, 10.0)
        },
    );
    assert!((other.loads.f2 + 150.0).abs() < 1e-9 * 2000.0);
}

#[test]
fn a_longitudinal_force_shifts_the_contact_and_is_balanced() {
    // F1 > 0 (a traction on the disc along its heading) moves the contact forward relative to
    // the axle (α1 + α2 < 0), as in the linear theory; P and F1 are met exactly.
    let t = tyre("passenger");
    for f1 in [800.0, -800.0] {
        let s = finite(&t, &point(4000.0, f1, 0.0, 20.0));
        let l = solve(&t, &point(4000.0, f1, 0.0, 20.0), SteadyMethod::Exact).unwrap();
        assert!(
            (s.loads.f1 - f1).abs() < 1e-9 * 4000.0 && (s.loads.p - 4000.0).abs() < 1e-9 * 4000.0
        );
        assert_eq!(
            (s.alpha1 + s.alpha2).signum(),
            (l.alpha1 + l.alpha2).signum(),
            "F1 = {f1}"
        );
        assert_eq!(s.d1.signum(), l.d1.signum());
    }
}

#[test]
fn the_moment_balance_differs_from_the_power_balance_by_the_peel_off_loss() {
    // D6.9: M2 is the disc's moment balance. Power: M2 Ω + F·v = D, the loss at the trailing
    // kink, D = c S_f (1 − cos κ2) with S_f = T_f − ρc² the effective tension on the free side
    // and cos κ2 = t_f·t_c. From the outputs: S_f(1 − cos κ2) = T_f + ν_2·t_c, so
    // M2 + r(F1 cos ε + F2 sin ε) = r (T_f + ν_2·t_c).
    let t = tyre("passenger");
    let r = t.tread_radius;
    for (load, f1, eps) in [(4000.0, 0.0, 1.0), (1000.0, 300.0, 2.0), (300.0, 0.0, -1.0)] {
        let s = finite(&t, &point(load, f1, eps, 15.0));
        let e = eps.to_radians();
        let power = -r * (s.loads.f1 * e.cos() + s.loads.f2 * e.sin());
        let trailing = &s.edge_reactions[1];
        let a = trailing.alpha;
        let nu = [
            -trailing.nu1 * a.sin() + trailing.nu3 * a.cos(),
            trailing.nu2,
            -trailing.nu1 * a.cos() - trailing.nu3 * a.sin(),
        ];
        let tc = [-e.cos(), -e.sin(), 0.0];
        let nc = s.shape.in_contact.iter().filter(|c| **c).count();
        let tf = s.shape.tension[nc - 1].unwrap();
        let loss = r * (tf + nu[0] * tc[0] + nu[1] * tc[1] + nu[2] * tc[2]);
        assert!(loss >= 0.0);
        assert!(
            (s.loads.m2 - power - loss).abs() < 1e-9 * load * r,
            "{load} N: M2 {} power balance {power} loss {loss}",
            s.loads.m2
        );
    }
}

#[test]
fn real_loads_converge_without_nan() {
    // The passenger's nominal load and the truck's, at 1°, 20 m/s. At 4000 N the finite F2 is
    // 70 % of the linear one (measured 253.8 N against 360.5 N; the rig at N = 128: 255.8 N).
    for (name, load) in [("passenger", 4000.0), ("truck", 25000.0)] {
        let t = tyre(name);
        let p = point(load, 0.0, 1.0, 20.0);
        let s = finite(&t, &p);
        assert!(numbers(&s).iter().all(|x| x.is_finite()), "{name}");
        assert!((s.loads.p - load).abs() < 1e-9 * load);
        let l = solve(&t, &p, SteadyMethod::Exact).unwrap();
        let ratio = s.loads.f2 / l.loads.f2;
        assert!(
            (0.6..0.9).contains(&ratio),
            "{name}: F2 {} vs linear {}",
            s.loads.f2,
            l.loads.f2
        );
        let circle = finite(
            &t,
            &OperatingPoint {
                path_radius: Some(-25.0),
                ..point(load, 0.2 * load, 0.0, 12.0)
            },
        );
        assert!(
            numbers(&circle).iter().all(|x| x.is_finite()),
            "{name} circle"
        );
    }
    let t = tyre("passenger");
    let s = finite(&t, &point(4000.0, 0.0, 1.0, 20.0));
    assert!((s.loads.f2 - 253.79).abs() < 0.05, "{}", s.loads.f2);
}

#[test]
fn the_finite_characteristics_agree_with_the_states() {
    let t = tyre("passenger");
    let c = characteristics_with(&t, 4000.0, SteadyMethod::Finite).unwrap();
    let s = finite(&t, &point(4000.0, 0.0, 0.5, 10.0));
    // F2 is odd in ε and nearly linear: C_Fα sin ε within 0.1 % of F2 at 0.5°.
    let f2 = c.cornering_stiffness * 0.5f64.to_radians();
    assert!((f2 / s.loads.f2 - 1.0).abs() < 1e-3, "{f2} {}", s.loads.f2);
    assert!((c.contact_length - s.contact_length).abs() < 1e-3 * c.contact_length);
    assert!(c.vertical_stiffness > 0.0 && c.relaxation_length > 0.0 && c.pneumatic_trail > 0.0);
    // The linear methods keep the linear characteristics.
    let lin = characteristics_with(&t, 300.0, SteadyMethod::Exact).unwrap();
    assert_eq!(lin, tyre::steady::characteristics(&t, 300.0).unwrap());
}

#[test]
fn bad_inputs_are_refused_before_any_work() {
    let t = tyre("passenger");
    let ok = OperatingPoint::straight(300.0, 0.01);
    for bad in [
        OperatingPoint { load: -1.0, ..ok },
        OperatingPoint {
            load: f64::NAN,
            ..ok
        },
        OperatingPoint {
            slip_angle: 2.0,
            ..ok
        },
        OperatingPoint {
            speed: f64::INFINITY,
            ..ok
        },
        OperatingPoint {
            path_radius: Some(0.2),
            slip_angle: 0.0,
            ..ok
        },
    ] {
        let e = bad.validate(&t, SteadyMethod::Finite).unwrap_err();
        assert!(e.is_input_error());
        assert_eq!(
            solve(&t, &bad, SteadyMethod::Finite)
                .unwrap_err()
                .to_string(),
            e.to_string()
        );
    }
}

#[test]
fn a_load_beyond_the_hypotheses_is_an_error_naming_the_limit() {
    // With the quadratic law the passenger's free tread loses its effective tension near
    // 7.2 kN (D6.11): the continuation in load stops there with an error that names the limit
    // and the load reached, never a NaN state.
    let t = tyre("passenger");
    let e = solve(
        &t,
        &OperatingPoint::straight(60_000.0, 0.0),
        SteadyMethod::Finite,
    )
    .unwrap_err();
    let msg = e.to_string();
    match &e {
        SteadyError::BeyondHypotheses {
            limit, value, load, ..
        } => {
            assert!(*value < 0.1 && *limit == 0.0 && e.is_input_error(), "{msg}");
            assert!((6000.0..8000.0).contains(load), "{msg}");
            assert!(msg.contains("tension") && msg.contains("limit 0"), "{msg}");
        }
        SteadyError::FiniteNoConvergence {
            load_reached,
            residual,
            ..
        } => {
            assert!(*load_reached < 60_000.0 && !e.is_input_error(), "{msg}");
            assert!(msg.contains("continuation") && *residual > 0.0, "{msg}");
        }
        other => panic!("unexpected {other:?}"),
    }
}
