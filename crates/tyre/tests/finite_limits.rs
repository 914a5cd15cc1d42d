//! The finite theory against the linear one (D6.13). As the load goes to zero the finite
//! steady state must tend to the exact solution of the linearised problem (problem E), with
//! differences of the first neglected order: relative differences in d2, F2 and M3 fall in
//! proportion to P, those of the edges faster, as P² (D6.13). Over the loads 5, 10, 20 N the
//! ratio of consecutive differences must be 2 within 10 % for d2, F2, M3 and lie in
//! [3, 4.4] for the edges (measured 3.68, 3.44: P² with its P³ correction). ε is kept small
//! (1e-3 rad) so that the O(ε²) terms the linear theory drops stay below the O(P) ones.
//!
//! Also here: which linear M3 the finite one tracks (issue item 6, D6.14), and the circle's
//! limits (F2 − m_d R ω² ∝ 1/R; R → ∞ is straight rolling).

use std::f64::consts::TAU;

use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::{Reading, Tyre};

fn tyre(name: &str) -> RollingTyre {
    RollingTyre::new(&Tyre::preset(name).unwrap(), Reading::Consistent)
}

fn both(t: &RollingTyre, p: &OperatingPoint) -> (SteadyState, SteadyState) {
    (
        solve(t, p, SteadyMethod::Exact).unwrap(),
        solve(t, p, SteadyMethod::Finite).unwrap(),
    )
}

/// Relative differences finite − linear: α1, α2, d2, F2, M3.
fn differences(l: &SteadyState, f: &SteadyState) -> [f64; 5] {
    let rel = |a: f64, b: f64| (b - a) / a;
    [
        rel(l.alpha1, f.alpha1),
        rel(l.alpha2, f.alpha2),
        rel(l.d2, f.d2),
        rel(l.loads.f2, f.loads.f2),
        rel(l.loads.m3, f.loads.m3),
    ]
}

/// Ratios of the differences at 10 and 20 N to those at 5 and 10 N.
fn ratios(point: impl Fn(f64) -> OperatingPoint) -> [[f64; 5]; 2] {
    let t = tyre("passenger");
    let d: Vec<[f64; 5]> = [5.0, 10.0, 20.0]
        .iter()
        .map(|&p| {
            let (l, f) = both(&t, &point(p));
            differences(&l, &f)
        })
        .collect();
    [0, 1].map(|k| std::array::from_fn(|q| d[k + 1][q] / d[k][q]))
}

#[test]
fn straight_rolling_tends_to_the_linear_theory_in_proportion_to_the_load() {
    let r = ratios(|p| OperatingPoint::straight(p, 1e-3));
    for pair in r {
        for (q, ratio) in pair.iter().enumerate() {
            let ok = if q < 2 {
                (3.0..4.4).contains(ratio)
            } else {
                (ratio / 2.0 - 1.0).abs() < 0.1
            };
            assert!(ok, "quantity {q}: {r:?}");
        }
    }
}

#[test]
fn circle_tends_to_the_linear_theory_in_proportion_to_the_load() {
    // On the circle (R = 30 m, at rest so that the tread's yaw inertia, which the linear
    // theory has to first order in ω only, stays out) F2 is the turn-slip force. (The linear M3
    // on the circle is nearly zero, so its relative difference is not a measure.)
    let r = ratios(|p| OperatingPoint {
        path_radius: Some(30.0),
        speed: 0.0,
        ..OperatingPoint::straight(p, 0.0)
    });
    for pair in r {
        assert!((3.0..4.4).contains(&pair[0]), "α1: {r:?}");
        assert!((3.0..4.4).contains(&pair[1]), "α2: {r:?}");
        assert!((pair[2] / 2.0 - 1.0).abs() < 0.1, "d2: {r:?}");
        assert!((pair[3] / 2.0 - 1.0).abs() < 0.1, "F2: {r:?}");
    }
}

/// The ground-route M3 of a linear state (D3.9), from its contact fields (D3.3) and its edge
/// reactions.
fn m3_ground(t: &RollingTyre, s: &SteadyState) -> f64 {
    let n = t.coefficients;
    let r = t.tread_radius;
    let (ce, se) = s.operating_point.slip_angle.sin_cos();
    let (se, ce) = (ce, se);
    let fields = |al: f64| {
        let lam = ce * al + s.d1;
        let x3 = 1.0 - s.d2;
        let (sn, c) = al.sin_cos();
        let u = lam * sn + x3 * c - 1.0;
        let v = lam * c - x3 * sn;
        let du = ce * sn + lam * c - x3 * sn;
        let dv = ce * c - lam * sn - x3 * c;
        (u, v, -se * al + s.d3, du, dv)
    };
    let s4 = |al: f64, m1: f64, m2: f64, m3: f64| {
        let (u, v, w, _, _) = fields(al);
        let (sn, c) = al.sin_cos();
        -m1 * w * sn + m2 * ((1.0 + u) * sn + v * c) + m3 * w * c
    };
    let q = gauss_quad::GaussLegendre::new(std::num::NonZeroUsize::new(40).unwrap());
    let mut m = r * q.integrate(s.alpha1, s.alpha2, |al| {
        let (u, v, w, du, dv) = fields(al);
        s4(
            al,
            (n.n0 + n.n1 * u - n.n12 * dv) / r,
            n.n3 * w / r,
            -(n.n2 * v + n.n12 * du) / r,
        )
    });
    for e in &s.edge_reactions {
        m += r * s4(e.alpha, e.nu1, e.nu2, e.nu3);
    }
    m
}

#[test]
fn the_finite_aligning_moment_tracks_the_ground_route() {
    // Issue item 6 (D6.14): at every load and on both tyres the finite M3 is closer to the
    // linear ground route (D3.9) than to the consistent-linear moment (D3.18) that the linear
    // solver reports. Measured (ε = 1°, 20 m/s): passenger 300 N: consistent −1.4614, ground
    // −1.3813, finite −1.3344 N·m; 4000 N: −20.55, −18.52, −12.86; truck 3100 N: −25.87,
    // −24.79, −24.49.
    for (name, load) in [
        ("passenger", 20.0),
        ("passenger", 300.0),
        ("passenger", 4000.0),
        ("truck", 300.0),
        ("truck", 3100.0),
    ] {
        let t = tyre(name);
        let p = OperatingPoint {
            speed: 20.0,
            ..OperatingPoint::straight(load, 1f64.to_radians())
        };
        let (l, f) = both(&t, &p);
        let ground = m3_ground(&t, &l);
        let (to_linear, to_ground) = ((f.loads.m3 - l.loads.m3).abs(), (f.loads.m3 - ground).abs());
        assert!(
            to_ground < to_linear,
            "{name} {load} N: finite {} consistent-linear {} ground {ground}",
            f.loads.m3,
            l.loads.m3
        );
    }
}

#[test]
fn on_a_circle_the_turn_slip_force_falls_as_one_over_the_radius() {
    // D6.13: R(F2 − m_d R ω²) is the same at every large R (the disc's centripetal force apart,
    // F2 = C_Fφ/R), and R → ∞ gives straight rolling's edges and deflection.
    let t = tyre("passenger");
    let md = t.wheel_mass - TAU * t.tread_density * t.tread_radius;
    let at = |radius: f64| {
        let p = OperatingPoint {
            path_radius: Some(radius),
            speed: 10.0,
            ..OperatingPoint::straight(1000.0, 0.0)
        };
        let s = solve(&t, &p, SteadyMethod::Finite).unwrap();
        let omega = 10.0 / radius;
        (radius * (s.loads.f2 - md * radius * omega * omega), s)
    };
    let (c40, _) = at(40.0);
    let (c160, _) = at(160.0);
    let (c1e4, far) = at(1e4);
    assert!((c160 / c40 - 1.0).abs() < 1e-5, "{c40} {c160}");
    assert!((c1e4 / c160 - 1.0).abs() < 1e-6, "{c160} {c1e4}");
    let straight = solve(
        &t,
        &OperatingPoint::straight(1000.0, 0.0),
        SteadyMethod::Finite,
    )
    .unwrap();
    assert!((far.alpha1 - straight.alpha1).abs() < 1e-9);
    assert!((far.alpha2 - straight.alpha2).abs() < 1e-9);
    assert!((far.d2 - straight.d2).abs() < 1e-9);
}
