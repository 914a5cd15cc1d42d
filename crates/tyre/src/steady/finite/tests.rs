#![allow(clippy::needless_range_loop)] // index loops over state components and stages are the clearest form here
use super::*;
use crate::steady::{solve as solve_any, SteadyMethod};
use crate::{Reading, Tyre};

fn tyre() -> RollingTyre {
    RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
}

#[test]
fn the_newton_step_solves_the_linearised_equations() {
    // r(x + εδx) = (1 − ε) r(x) + O(ε²) for the Newton step δx, row by row.
    let t = tyre();
    for p in [
        OperatingPoint::straight(300.0, 1f64.to_radians()),
        OperatingPoint {
            path_radius: Some(25.0),
            speed: 12.0,
            longitudinal_force: 80.0,
            ..OperatingPoint::straight(300.0, 0.0)
        },
    ] {
        let lin = solve_any(&t, &p, SteadyMethod::Exact).unwrap();
        let prob = problem(&t, &p).unwrap();
        let arc = continuation::start_from_linear(&prob, &lin, &continuation::DISCRETISATION);
        let r0 = newton::residuals(&prob, &arc);
        let dx = newton::step(&prob, &arc).unwrap();
        let eps = 1e-7;
        let mut moved = arc.clone();
        for k in 0..dx.len() {
            moved.x[k] += eps * dx[k];
        }
        let r1 = newton::residuals(&prob, &moved);
        let scale = r0.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for k in 0..r0.len() {
            let miss = (r1[k] - (1.0 - eps) * r0[k]).abs();
            assert!(
                miss < 1e-3 * eps * scale,
                "row {k}: {miss:e} (scale {scale:e})"
            );
        }
    }
}

#[test]
fn rhs_jacobian_matches_differences() {
    let t = tyre();
    for circle in [false, true] {
        let p = if circle {
            OperatingPoint {
                path_radius: Some(20.0),
                speed: 15.0,
                ..OperatingPoint::straight(300.0, 0.0)
            }
        } else {
            OperatingPoint::straight(300.0, 1f64.to_radians())
        };
        let lin = solve_any(&t, &p, SteadyMethod::Exact).unwrap();
        let prob = problem(&t, &p).unwrap();
        let arc = continuation::start_from_linear(&prob, &lin, &continuation::DISCRETISATION);
        let d = prob.d;
        let pp = arc.params();
        let y = arc.stage_state(3, 2);
        let s = 0.137;
        let r = free_arc::rhs(&prob.model, d, s, &y, &pp);
        let h = 1e-6;
        for j in 0..d {
            let (mut a, mut b) = (y, y);
            a[j] += h;
            b[j] -= h;
            let fa = free_arc::rhs_value(&prob.model, d, s, &a, &pp).0;
            let fb = free_arc::rhs_value(&prob.model, d, s, &b, &pp).0;
            for i in 0..d {
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                assert!(
                    (fd - r.jy[i][j]).abs() < 1e-6 * (1.0 + fd.abs()),
                    "jy {i} {j}: {fd} {}",
                    r.jy[i][j]
                );
            }
        }
        for j in 0..5 {
            let (mut a, mut b) = (pp, pp);
            a[j] += h;
            b[j] -= h;
            let fa = free_arc::rhs_value(&prob.model, d, s, &y, &a).0;
            let fb = free_arc::rhs_value(&prob.model, d, s, &y, &b).0;
            for i in 0..d {
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                assert!(
                    (fd - r.jp[i][j]).abs() < 1e-6 * (1.0 + fd.abs()),
                    "jp {i} {j}: {fd} {}",
                    r.jp[i][j]
                );
            }
        }
        // Rows.
        let ne = arc.layout.elements;
        let (y0, ye) = (arc.node(0).to_vec(), arc.node(ne).to_vec());
        let rr = edges::rows::<{ edges::ROW_SLOTS }>(&prob, &y0, &ye, &pp);
        let all = |y0: &[f64], ye: &[f64], pp: &free_arc::Params| {
            let r = edges::rows::<0>(&prob, y0, ye, pp);
            r.left
                .iter()
                .chain(&r.right)
                .chain(&r.border)
                .map(|v| v.v)
                .collect::<Vec<_>>()
        };
        let duals: Vec<_> = rr
            .left
            .iter()
            .chain(&rr.right)
            .chain(&rr.border)
            .cloned()
            .collect();
        for slot in 0..(16 + 5) {
            let (mut a0, mut b0, mut ae, mut be, mut ap, mut bp) =
                (y0.clone(), y0.clone(), ye.clone(), ye.clone(), pp, pp);
            if slot < 8 {
                if slot >= d {
                    continue;
                }
                a0[slot] += h;
                b0[slot] -= h;
            } else if slot < 16 {
                if slot - 8 >= d {
                    continue;
                }
                ae[slot - 8] += h;
                be[slot - 8] -= h;
            } else {
                ap[slot - 16] += h;
                bp[slot - 16] -= h;
            }
            let (fa, fb) = (all(&a0, &ae, &ap), all(&b0, &be, &bp));
            for (i, dv) in duals.iter().enumerate() {
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                assert!(
                    (fd - dv.d[slot]).abs() < 1e-6 * (1.0 + fd.abs()),
                    "circle {circle} row {i} slot {slot}: {fd} {}",
                    dv.d[slot]
                );
            }
        }
    }
}

/// The string equation of the quadratic law written out again in physical units, apart from
/// the solver's (ŷ, m̂) form: state `(Y, N)` (m, N), `Y' = r t`, `N' = g + inertial` with
/// `g r = (n0 + n1u − n12v')η1 + n3w e2 − (n2v + n12u')η3` (D6.2).
fn string_rhs(t: &RollingTyre, prob: &Problem, alpha: f64, y: &[f64; 6], kappa: f64) -> [f64; 6] {
    let n = t.coefficients;
    let r = t.tread_radius;
    let (s, c) = alpha.sin_cos();
    let (e1, e3) = ([-s, 0.0, -c], [c, 0.0, -s]);
    let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let pos = [y[0], y[1], y[2]];
    let norm = (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt();
    let tan = [y[3] / norm, y[4] / norm, y[5] / norm];
    let u = dot(&pos, &e1) / r - 1.0;
    let v = -dot(&pos, &e3) / r;
    let w = pos[1] / r;
    let du = dot(&tan, &e1) + v;
    let dv = -dot(&tan, &e3) - (1.0 + u);
    let a1 = n.n0 + n.n1 * u - n.n12 * dv;
    let a3 = -(n.n2 * v + n.n12 * du);
    let mut out = [0.0; 6];
    for i in 0..3 {
        out[i] = r * tan[i];
        out[3 + i] = (a1 * e1[i] + a3 * e3[i]) / r;
    }
    out[4] += n.n3 * w / r;
    if let model::Path::Circle { radius_r, omega } = prob.model.path {
        // ρr[2ωΩ e3 × Y' − ω²(Y − R e2)_h], Ω = ω/κ.
        let spin = omega / kappa;
        let rho = t.tread_density;
        out[3] += rho * r * (-2.0 * omega * spin * r * tan[1] - omega * omega * pos[0]);
        out[4] +=
            rho * r * (2.0 * omega * spin * r * tan[0] - omega * omega * (pos[1] - radius_r * r));
    }
    out
}

/// `(Y, N)` of node state `y` at α: `Y = rŷ`, `N = T0(m̂ − p̂η1)`, `p̂ = n12 v/|n0|`.
fn physical(t: &RollingTyre, y: &[f64], alpha: f64) -> [f64; 6] {
    let n = t.coefficients;
    let r = t.tread_radius;
    let t0 = -n.n0 / r;
    let (s, c) = alpha.sin_cos();
    let v = -(y[0] * c - y[2] * s);
    let p = n.n12 * v / -n.n0;
    [
        r * y[0],
        r * y[1],
        r * y[2],
        t0 * (y[3] + p * s),
        t0 * y[4],
        t0 * (y[5] + p * c),
    ]
}

/// RK4 over `[a, b]` in `steps` steps.
fn rk4(
    f: &dyn Fn(f64, &[f64; 6]) -> [f64; 6],
    a: f64,
    b: f64,
    y0: [f64; 6],
    steps: usize,
) -> [f64; 6] {
    let h = (b - a) / steps as f64;
    let mut y = y0;
    let add = |y: &[f64; 6], k: &[f64; 6], s: f64| -> [f64; 6] {
        std::array::from_fn(|i| y[i] + s * k[i])
    };
    for i in 0..steps {
        let x = a + h * i as f64;
        let k1 = f(x, &y);
        let k2 = f(x + 0.5 * h, &add(&y, &k1, 0.5 * h));
        let k3 = f(x + 0.5 * h, &add(&y, &k2, 0.5 * h));
        let k4 = f(x + h, &add(&y, &k3, h));
        y = std::array::from_fn(|j| y[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]));
    }
    y
}

/// The defect of one mesh interval `[a0, a1]`: the string equation integrated by RK4
/// (Richardson over 256 and 512 steps) forward from the start node and backward from the end
/// node to the midpoint, where the two must meet (each side amplifies the nodes' rounding by
/// at most `e^{λh/2}` of the fastest mode, not `e^{λh}`). Scales r and T0.
fn meet_defect(
    f: &dyn Fn(f64, &[f64; 6]) -> [f64; 6],
    a0: f64,
    a1: f64,
    y0: [f64; 6],
    y1: [f64; 6],
    r: f64,
    t0: f64,
) -> f64 {
    let mid = 0.5 * (a0 + a1);
    let rich = |a: f64, b: f64, y: [f64; 6]| {
        let (c, fi) = (rk4(f, a, b, y, 256), rk4(f, a, b, y, 512));
        std::array::from_fn::<f64, 6, _>(|k| (16.0 * fi[k] - c[k]) / 15.0)
    };
    let (fw, bw) = (rich(a0, mid, y0), rich(a1, mid, y1));
    (0..6)
        .map(|k| (fw[k] - bw[k]).abs() / if k < 3 { r } else { t0 })
        .fold(0.0, f64::max)
}

#[test]
fn residual_of_the_nonlinear_equations_is_below_1e_10() {
    // Apart from the solver: (1) each mesh interval re-integrated from its start node by RK4
    // (Richardson over 256 and 512 steps) with the string equation written out in physical
    // units lands on the next node; (2) the edge conditions on the physical state; (3) the disc's
    // balance by the ground route (contact reactions and edge reactions, D3.9 form) equals the
    // reported ring-route loads. Scales: r for positions, T0 for forces, P and P·r for loads.
    let t = tyre();
    let r = t.tread_radius;
    let t0 = -t.coefficients.n0 / r;
    let cases = [
        OperatingPoint::straight(300.0, 1f64.to_radians()),
        OperatingPoint {
            longitudinal_force: 600.0,
            speed: 25.0,
            ..OperatingPoint::straight(4000.0, 2f64.to_radians())
        },
        OperatingPoint {
            direction: Direction::Backward,
            ..OperatingPoint::straight(2000.0, -1.5f64.to_radians())
        },
        OperatingPoint {
            closure: LateralClosure::Paper {
                lateral_force: 150.0,
            },
            ..OperatingPoint::straight(1000.0, 0.5f64.to_radians())
        },
        OperatingPoint {
            path_radius: Some(-15.0),
            speed: 12.0,
            longitudinal_force: -200.0,
            ..OperatingPoint::straight(3000.0, 0.0)
        },
    ];
    for point in cases {
        let prob = problem(&t, &point).unwrap();
        let arc = solve_problem(&t, &point, &prob).unwrap();
        let state = solve(&t, &point).unwrap();
        let p = arc.params();
        let kappa = assemble::kappa_of(&prob.model, &p);
        let l = free_arc::arc_length(&p);
        let f = |a: f64, y: &[f64; 6]| string_rhs(&t, &prob, a, y, kappa);
        let mut worst = 0.0_f64;
        for i in 0..arc.layout.elements {
            let (a0, a1) = (p[1] + l * arc.mesh[i], p[1] + l * arc.mesh[i + 1]);
            let y0 = physical(&t, arc.node(i), a0);
            let y1 = physical(&t, arc.node(i + 1), a1);
            worst = worst.max(meet_defect(&f, a0, a1, y0, y1, r, t0));
        }
        assert!(worst < 1e-10, "{point:?}: interval defect {worst:e}");
        // Edge conditions on the physical state: positions on the contact, horizontal tangents,
        // and the closure.
        let ne = arc.layout.elements;
        let ends = [
            (
                p[0],
                physical(&t, arc.node(ne), p[0] + std::f64::consts::TAU),
            ),
            (p[1], physical(&t, arc.node(0), p[1])),
        ];
        let mut edge = 0.0_f64;
        for (k, (ak, y)) in ends.iter().enumerate() {
            // The contact point from (D3.3) / (4.5) written out.
            let cp = match point.path_radius {
                None => {
                    let (ce, se) = (point.slip_angle.cos(), point.slip_angle.sin());
                    [
                        -r * (ce * ak + state.d1),
                        r * (-se * ak + state.d3),
                        -r * (1.0 - state.d2),
                    ]
                }
                Some(radius) => {
                    let th = kappa * ak + state.delta.unwrap();
                    [
                        -r * th.sin() / kappa,
                        radius - r * th.cos() / kappa,
                        -r * (1.0 - state.d2),
                    ]
                }
            };
            for i in 0..3 {
                edge = edge.max((y[i] - cp[i]).abs() / r);
            }
            edge = edge.max(y[5].abs() / t0);
            let leading = match point.direction {
                Direction::Forward => 0,
                Direction::Backward => 1,
            };
            if k == leading && point.closure == LateralClosure::LeadingEdge {
                let tc = match point.path_radius {
                    None => [-point.slip_angle.cos(), -point.slip_angle.sin()],
                    Some(_) => {
                        let th = kappa * ak + state.delta.unwrap();
                        [-th.cos(), th.sin()]
                    }
                };
                let nn = (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt();
                edge = edge.max((y[3] * tc[1] - y[4] * tc[0]).abs() / nn);
            }
        }
        assert!(edge < 1e-10, "{point:?}: edge residual {edge:e}");
        // Ground route: applied force = −(∫μ + Σν), applied moment = −(∫Y×μ + ΣY_k×ν_k), with
        // μ of (3.1) from the contact fields and the reported edge reactions (straight only: on
        // the circle the tread's inertia enters the balance).
        if point.path_radius.is_none() {
            let n = t.coefficients;
            let (ce, se) = (point.slip_angle.cos(), point.slip_angle.sin());
            let fields = |al: f64| {
                let lam = ce * al + state.d1;
                let x3 = 1.0 - state.d2;
                let (s, c) = al.sin_cos();
                let u = lam * s + x3 * c - 1.0;
                let v = lam * c - x3 * s;
                let du = ce * s + lam * c - x3 * s;
                let dv = ce * c - lam * s - x3 * c;
                let w = -se * al + state.d3;
                (u, v, w, du, dv)
            };
            let vec_at = |al: f64, m: [f64; 3]| {
                let (s, c) = al.sin_cos();
                [-m[0] * s + m[2] * c, m[1], -m[0] * c - m[2] * s]
            };
            let pos_at = |al: f64| {
                let (u, v, w, _, _) = fields(al);
                let (s, c) = al.sin_cos();
                [
                    r * (-(1.0 + u) * s - v * c),
                    r * w,
                    r * (-(1.0 + u) * c + v * s),
                ]
            };
            let cross = |a: [f64; 3], b: [f64; 3]| {
                [
                    a[1] * b[2] - a[2] * b[1],
                    a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0],
                ]
            };
            let q = gauss_quad::GaussLegendre::new(std::num::NonZeroUsize::new(40).unwrap());
            let mut force = [0.0; 3];
            let mut moment = [0.0; 3];
            for comp in 0..3 {
                force[comp] = q.integrate(p[0], p[1], |al| {
                    let (u, v, w, du, dv) = fields(al);
                    let mu = [
                        (n.n0 + n.n1 * u - n.n12 * dv) / r,
                        n.n3 * w / r,
                        -(n.n2 * v + n.n12 * du) / r,
                    ];
                    vec_at(al, mu)[comp]
                });
                moment[comp] = q.integrate(p[0], p[1], |al| {
                    let (u, v, w, du, dv) = fields(al);
                    let mu = [
                        (n.n0 + n.n1 * u - n.n12 * dv) / r,
                        n.n3 * w / r,
                        -(n.n2 * v + n.n12 * du) / r,
                    ];
                    cross(pos_at(al), vec_at(al, mu))[comp]
                });
            }
            for e in &state.edge_reactions {
                let nu = vec_at(e.alpha, [e.nu1, e.nu2, e.nu3]);
                let arm = pos_at(e.alpha);
                let m = cross(arm, nu);
                for comp in 0..3 {
                    force[comp] += nu[comp];
                    moment[comp] += m[comp];
                }
            }
            let ld = state.loads;
            let pr = point.load * r;
            let misses = [
                (-force[0] - ld.f1) / point.load,
                (-force[1] - ld.f2) / point.load,
                (force[2] - ld.p) / point.load,
                (-moment[1] - ld.m2) / pr,
                (-moment[2] - ld.m3) / pr,
            ];
            for (k, m) in misses.iter().enumerate() {
                assert!(m.abs() < 1e-10, "{point:?}: ground route {k}: {m:e}");
            }
        }
    }
}

/// The largest interval defect (as in the residual test) of the solution on `disc`.
fn interval_defect(
    t: &RollingTyre,
    point: &OperatingPoint,
    disc: &continuation::Discretisation,
) -> (f64, usize) {
    let prob = problem(t, point).unwrap();
    let lin = solve_any(t, point, SteadyMethod::Exact).unwrap();
    let mut arc = continuation::start_from_linear(&prob, &lin, disc);
    newton::solve(&prob, &mut arc).unwrap();
    let p = arc.params();
    let kappa = assemble::kappa_of(&prob.model, &p);
    let l = free_arc::arc_length(&p);
    let f = |a: f64, y: &[f64; 6]| string_rhs(t, &prob, a, y, kappa);
    let (r, t0) = (t.tread_radius, -t.coefficients.n0 / t.tread_radius);
    let mut worst = 0.0_f64;
    for i in 0..arc.layout.elements {
        let (a0, a1) = (p[1] + l * arc.mesh[i], p[1] + l * arc.mesh[i + 1]);
        let y0 = physical(t, arc.node(i), a0);
        let y1 = physical(t, arc.node(i + 1), a1);
        worst = worst.max(meet_defect(&f, a0, a1, y0, y1, r, t0));
    }
    (worst, arc.layout.elements)
}

#[test]
#[ignore = "a scan of discretisations for D6.7; prints a table"]
fn scan_discretisations() {
    let t = tyre();
    for load in [300.0, 4000.0] {
        let point = OperatingPoint::straight(load, 1f64.to_radians());
        for stages in [5, 6, 7] {
            for (first, growth) in [(0.06, 1.3), (0.1, 1.4)] {
                for largest in [0.3, 0.45, 0.6] {
                    let disc = continuation::Discretisation {
                        stages,
                        first,
                        growth,
                        largest,
                    };
                    let (d, e) = interval_defect(&t, &point, &disc);
                    eprintln!(
                        "P {load} m {stages} first {first} growth {growth} largest {largest}: \
                         elements {e} stages {} defect {d:.1e}",
                        e * stages
                    );
                }
            }
        }
    }
}

#[test]
fn radau_tables_integrate_polynomials() {
    // Order 2m − 1 at the step: b integrates τ^k exactly for k ≤ 2m − 2, and each stage row
    // integrates τ^k over [0, c_j] for k ≤ m − 1.
    for m in [3, 4, 5, 6] {
        let s = free_arc::Collocation::new(m);
        assert!((s.c[m - 1] - 1.0).abs() < 1e-15);
        for k in 0..=(2 * m - 2) {
            let q: f64 = (0..m).map(|j| s.b[j] * s.c[j].powi(k as i32)).sum();
            assert!((q - 1.0 / (k + 1) as f64).abs() < 1e-13, "m {m} k {k}: {q}");
        }
        for j in 0..m {
            for k in 0..m {
                let q: f64 = (0..m).map(|l| s.a[j][l] * s.c[l].powi(k as i32)).sum();
                let exact = s.c[j].powi(k as i32 + 1) / (k + 1) as f64;
                assert!((q - exact).abs() < 1e-13);
            }
        }
    }
}

#[test]
#[ignore = "timing study for D6.7; prints the minimum and median of 30 solves"]
fn timing() {
    use std::time::Instant;
    let t = tyre();
    let p = OperatingPoint {
        speed: 20.0,
        ..OperatingPoint::straight(4000.0, 1f64.to_radians())
    };
    let mut times: Vec<f64> = (0..30)
        .map(|_| {
            let t0 = Instant::now();
            std::hint::black_box(solve(&t, &p).unwrap());
            t0.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let prob = problem(&t, &p).unwrap();
    let lin = solve_any(&t, &p, SteadyMethod::Exact).unwrap();
    let arc = continuation::start_from_linear(&prob, &lin, &continuation::DISCRETISATION);
    let t0 = Instant::now();
    let fac = newton::factor(&prob, &arc).unwrap();
    let t1 = Instant::now();
    std::hint::black_box(newton::apply(&prob, &arc, &fac));
    let t2 = Instant::now();
    let mut a2 = arc.clone();
    let (_, iterations) = newton::solve(&prob, &mut a2).unwrap();
    eprintln!(
        "solve min {:.3} ms median {:.3} ms; factor {:?} apply {:?}; iterations {iterations}",
        1e3 * times[0],
        1e3 * times[15],
        t1 - t0,
        t2 - t1,
    );
}

#[test]
fn implicit_function_derivatives_match_differences_of_full_solves() {
    // The characteristics take every derivative at the ε = 0 state by the implicit-function
    // theorem (D6.12). The same derivatives by symmetric differences of converged solves
    // (ε = ±1e-4 rad, d3 = ±1e-4, P(1 ± 1e-3)) carry an O(h²) error below 1e-7 relative (at
    // ε = ±1e-3 it is 3.3e-6 in C_Fα at 1000 N: F2 is not linear in ε to that level), so the
    // two agree to 1e-6.
    let t = tyre();
    let r = t.tread_radius;
    for load in [1000.0, 4000.0] {
        let c = characteristics(&t, load).unwrap();
        let base_point = OperatingPoint::straight(load, 0.0);
        let base_prob = problem(&t, &base_point).unwrap();
        let solved = |prob: &Problem, point: &OperatingPoint| {
            let arc = solve_problem(&t, point, prob).unwrap();
            (assemble::loads(prob, &arc), arc.params())
        };
        let slip = |eps: f64| {
            let point = OperatingPoint::straight(load, eps);
            solved(&problem(&t, &point).unwrap(), &point).0
        };
        let (plus, minus) = (slip(1e-4), slip(-1e-4));
        let cornering = (plus.f2 - minus.f2) / 2e-4;
        let aligning = -(plus.m3 - minus.m3) / 2e-4;
        let shifted = |d3: f64| {
            let prob = Problem {
                closure: Closure::Offset(d3),
                ..base_prob
            };
            solved(&prob, &base_point).0.f2
        };
        let lateral = (shifted(-1e-4) - shifted(1e-4)) / (2e-4 * r);
        let d2_at = |p: f64| {
            let prob = Problem {
                load: p / base_prob.model.t0,
                ..base_prob
            };
            solved(&prob, &OperatingPoint::straight(p, 0.0)).1[3]
        };
        let hp = 1e-3 * load;
        let vertical = 2.0 * hp / (r * (d2_at(load + hp) - d2_at(load - hp)));
        for (name, ift, diff) in [
            ("C_Fα", c.cornering_stiffness, cornering),
            ("C_Mα", c.aligning_stiffness, aligning),
            ("relaxation", c.relaxation_length, cornering / lateral),
            ("k_z", c.vertical_stiffness, vertical),
        ] {
            assert!(
                (ift / diff - 1.0).abs() < 1e-6,
                "{load} N {name}: implicit {ift} differences {diff}"
            );
        }
    }
}

#[test]
#[ignore = "timing study of the characteristics at the default loads; prints one line per load"]
fn timing_characteristics() {
    use std::time::Instant;
    let t = tyre();
    for p in crate::steady::characteristics_loads(&Tyre::preset("passenger").unwrap()).unwrap() {
        let t0 = Instant::now();
        let c = characteristics(&t, p);
        let t1 = Instant::now();
        let s = solve(&t, &OperatingPoint::straight(p, 1f64.to_radians()));
        eprintln!(
            "P {p}: characteristics {:?} ({}), state at 1° {:?} ({})",
            t1 - t0,
            c.is_ok(),
            t1.elapsed(),
            s.is_ok()
        );
    }
}

#[test]
fn the_solution_agrees_with_a_refined_discretisation_to_1e_8() {
    // The two-grid solve (D6.10) ends on the fine discretisation of D6.7; the same problem on a
    // refined one (8 stages, elements of half the size) moves F2, M3, d2 and the edges by less
    // than 1e-8 relative (of the contact half-angle for the edges).
    let t = tyre();
    let refined = continuation::Discretisation {
        stages: 8,
        first: 0.03,
        growth: 1.3,
        largest: 0.3,
    };
    for point in [
        OperatingPoint {
            speed: 20.0,
            ..OperatingPoint::straight(4000.0, 1f64.to_radians())
        },
        OperatingPoint::straight(1000.0, 2f64.to_radians()),
    ] {
        let prob = problem(&t, &point).unwrap();
        let arc = solve_problem(&t, &point, &prob).unwrap();
        let mut fine = continuation::start_from_arc(&prob, &arc, &refined);
        newton::solve(&prob, &mut fine).unwrap();
        let (a, b) = (assemble::loads(&prob, &arc), assemble::loads(&prob, &fine));
        let (pa, pb) = (arc.params(), fine.params());
        let half = 0.5 * (pb[1] - pb[0]);
        let misses = [
            ("F2", (a.f2 - b.f2) / b.f2),
            ("M3", (a.m3 - b.m3) / b.m3),
            ("d2", (pa[3] - pb[3]) / pb[3]),
            ("α1", (pa[0] - pb[0]) / half),
            ("α2", (pa[1] - pb[1]) / half),
        ];
        for (name, m) in misses {
            assert!(m.abs() < 1e-8, "{point:?}: {name} {m:e}");
        }
    }
}
