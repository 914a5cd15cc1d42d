//! Problem E (D3.10) solved a second, independent way: the free arc as a two-point
//! boundary-value problem, integrated numerically, with no characteristic roots.
//!
//! **Physics.** On the free arc `[α2, 2π + α1]` the linearised tread obeys (D3.6b)
//! `n0 V'''' + (2n0 + n1 + 2n12) V'' + (n0 − n2) V = 0` and `n0 W'' + n3 W = 0`, with the tension
//! perturbation `ν = −(n1 + n12) V' − n0 (V' + V''')` (D3.6a) and `U = −V'`. At each contact edge
//! the free tread must meet the exact contact solution (3.2) (D3.3, `d = cos ε`) continuously in
//! `U`, `V`, `W`; the jump relations (D3.8) give the concentrated edge reactions `ν1k, ν2k, ν3k`;
//! (2.5) says the edge reactions have no vertical part (D3.8b); the lateral closure (D3.11) asks
//! for no lateral kink at the leading edge. Given the edges `α1, α2` returned by the exact
//! solver, all of this is a *linear* BVP for the free-arc fields and the constants `d1, d2, d3`
//! and the reactions. Its solution must reproduce the exact solver's state, and the resultants
//! (D3.9) built from it must give back the inputs `P`, `F1`.
//!
//! **Method: multiple shooting with RK4.** The ODEs are written as first-order systems
//! `y' = A y` (`y = (V, V', V'', V''')`, resp. `(W, W')`; `A` holds the ODE's coefficients only,
//! no roots). The arc is cut into `M` equal segments, short enough that the fastest mode grows by
//! at most `e^{1.2}` across one (the fast in-plane mode `D3 ≈ 8.9` would grow by `e^{53}` over the
//! whole arc, which rules out single shooting). The segment transition matrix is the product of
//! RK4 steps with `h·λ ≤ 10⁻³`, `λ` a bound on the growth rates from the ODE coefficients
//! (for a linear autonomous system RK4 is the
//! 4th-order Taylor polynomial of `e^{Ah}`, local error `(hλ)^5/120 ≈ 10⁻¹⁷`, global ≲ 10⁻¹²).
//! The unknown node values, `d1, d2` (resp. `d3`) and the edge reactions are solved for in one
//! dense linear system (continuity between segments + the edge conditions), well conditioned
//! because every segment is short. Values at the exact solver's sample points are obtained by
//! integrating from the nearest node to the left. The integration error is checked by repeating
//! with the step doubled (RK4: the difference is ~15× the error).
//!
//! **Tolerance** (the issue's `≤ 1e-8`): fields relative to their maximum over the free arc (a
//! pointwise relative error is meaningless at zero crossings), constants and forces relative to
//! themselves (with a floor of 1e-8 of the natural scale for quantities that vanish, e.g. `d1` at
//! `F1 = 0`).

mod common_steady;

use std::f64::consts::TAU;

use tyre::steady::{
    solve, Direction, LateralClosure, OperatingPoint, RollingTyre, SteadyMethod, SteadyState,
};

use common_steady::{integrate, rel, rolling, Linear, Shooting, ShootingSolution};

const TOL: f64 = 1e-8;

// ---------------------------------------------------------------------------------------------
// Problem E as a BVP.

/// Exact contact fields (3.2)/(D3.3) with `d = cos ε`: `(U, V, U', V')` as
/// `const + d1·[1] + d2·[2]`.
fn contact_parts(al: f64, ce: f64) -> [[f64; 3]; 4] {
    let (s, c) = al.sin_cos();
    [
        [ce * al * s + c - 1.0, s, -c],
        [ce * al * c - s, c, s],
        [ce * (s + al * c) - s, c, s],
        [ce * (c - al * s) - c, -s, c],
    ]
}

/// The BVP state.
struct BvpState {
    d1: f64,
    d2: f64,
    d3: f64,
    nu1: [f64; 2],
    nu2: [f64; 2],
    nu3: [f64; 2],
    f1: f64,
    p: f64,
    f2: f64,
    inplane: ShootingSolution,
    lateral: ShootingSolution,
}

/// Solves the free-arc BVP for the edges, slip angle, speed, closure and direction of `st`.
/// `step_scale` scales the RK4 step (1 = nominal, 2 = doubled for the error estimate).
fn bvp(tyre: &RollingTyre, st: &SteadyState, step_scale: f64) -> BvpState {
    let n = tyre.coefficients;
    let r = tyre.tread_radius;
    let op = &st.operating_point;
    let g0 = tyre.g0(op.speed);
    let (s, ce) = op.slip_angle.sin_cos();
    let (a1, a2) = (st.alpha1, st.alpha2);
    let (arc_a, arc_b) = (a2, TAU + a1);
    // Growth-rate bounds (e-folding per rad) from the ODE coefficients: for
    // `V'''' + c4 V'' + c0 V = 0`, |D²| ≤ |c4| + √|c0|, and for `W'' = k W` the rate is √|k|.
    // They set the segment length and the RK4 step; no root is computed.
    let c4 = (2.0 * n.n0 + n.n1 + 2.0 * n.n12) / n.n0;
    let c0 = (n.n0 - n.n2) / n.n0;
    let rate_v = (c4.abs() + c0.abs().sqrt()).sqrt();
    let rate_w = (n.n3 / n.n0).abs().sqrt();

    // --- in plane: y = (V, V', V'', V'''), V'''' = −c4 V'' − c0 V; extra unknowns
    //     d1, d2, ν11, ν12, ν31, ν32.
    let sys = Linear::companion(vec![-c0, 0.0, -c4, 0.0], rate_v, step_scale);
    let mut sh = Shooting::new(sys, arc_a, arc_b, 6, rate_v);
    let (id1, id2) = (sh.param(0), sh.param(1));
    for (k, (ak, left, sg)) in [(a1, false, 1.0), (a2, true, -1.0)].into_iter().enumerate() {
        let base = sh.node(left, 0);
        let iv = |i: usize| base + i;
        let (in1, in3) = (sh.param(2 + k), sh.param(4 + k));
        let [uc, vc, upc, vpc] = contact_parts(ak, ce);
        // Linear form of a contact quantity: value = t0 + t1 d1 + t2 d2.
        let put = |row: &mut Vec<f64>, t: [f64; 3], scale: f64| {
            row[id1] += scale * t[1];
            row[id2] += scale * t[2];
            scale * t[0]
        };
        // (i) V_f = V_c
        let mut row = sh.zero_row();
        row[iv(0)] = 1.0;
        let c = put(&mut row, vc, -1.0);
        sh.push(row, -c);
        // (ii) U_f = −V'_f = U_c
        let mut row = sh.zero_row();
        row[iv(1)] = -1.0;
        let c = put(&mut row, uc, -1.0);
        sh.push(row, -c);
        // (iii) r ν1k = σ[g0 (U'_c − U'_f) + (n0 − g0)(V − U')_f], U'_f = −V''_f
        let mut row = sh.zero_row();
        row[in1] = r;
        row[iv(2)] -= sg * g0; // −σ g0 (−U'_f) … U'_f = −V'' → −σ g0·(+V'')
        row[iv(0)] -= sg * (n.n0 - g0);
        row[iv(2)] -= sg * (n.n0 - g0);
        let c = put(&mut row, upc, -sg * g0);
        sh.push(row, -c);
        // (iv) r ν3k = σ[(n0 − g0 + ν_f) − g0 (V'_c − V'_f)], ν_f = −(n1+n12)V' − n0(V' + V''')
        let mut row = sh.zero_row();
        row[in3] = r;
        row[iv(1)] -= sg * (-(n.n1 + n.n12) - n.n0);
        row[iv(3)] -= sg * (-n.n0);
        row[iv(1)] -= sg * g0;
        let c = put(&mut row, vpc, sg * g0);
        sh.push(row, sg * (n.n0 - g0) - c);
        // (v) (2.5): ν1k cos α_k + ν3k sin α_k = 0
        let mut row = sh.zero_row();
        row[in1] = ak.cos();
        row[in3] = ak.sin();
        sh.push(row, 0.0);
    }
    let inplane = sh.solve();
    let d1 = inplane.param(0);
    let d2 = inplane.param(1);
    let nu1 = [inplane.param(2), inplane.param(3)];
    let nu3 = [inplane.param(4), inplane.param(5)];

    // Resultants (D3.9), ground route, with μ from (3.1) on the exact contact fields.
    let fields = |al: f64| {
        let p = contact_parts(al, ce);
        p.map(|t| t[0] + t[1] * d1 + t[2] * d2)
    };
    let mu = |al: f64| {
        let [u, v, up, vp] = fields(al);
        (
            (n.n0 + n.n1 * u - n.n12 * vp) / r,
            -(n.n2 * v + n.n12 * up) / r,
        )
    };
    let mut f1 = integrate(
        |x| {
            let (m1, m3) = mu(x);
            m1 * x.sin() - m3 * x.cos()
        },
        a1,
        a2,
    );
    let mut p = -integrate(
        |x| {
            let (m1, m3) = mu(x);
            m1 * x.cos() + m3 * x.sin()
        },
        a1,
        a2,
    );
    for (k, ak) in [a1, a2].into_iter().enumerate() {
        f1 += nu1[k] * ak.sin() - nu3[k] * ak.cos();
        p -= nu1[k] * ak.cos() + nu3[k] * ak.sin();
    }

    // --- lateral: y = (W, W'), W'' = −(n3/n0) W; extra unknowns d3, ν21, ν22.
    let sys = Linear::companion(vec![-n.n3 / n.n0, 0.0], rate_w, step_scale);
    let mut sh = Shooting::new(sys, arc_a, arc_b, 3, rate_w);
    let id3 = sh.param(0);
    for (k, (ak, left, sg)) in [(a1, false, 1.0), (a2, true, -1.0)].into_iter().enumerate() {
        let base = sh.node(left, 0);
        let iw = |i: usize| base + i;
        let in2 = sh.param(1 + k);
        // W_f = −sin ε α_k + d3
        let mut row = sh.zero_row();
        row[iw(0)] = 1.0;
        row[id3] = -1.0;
        sh.push(row, -s * ak);
        // r ν2k = σ[g0 (W'_c − W'_f) − (n0 − g0) W'_f], W'_c = −sin ε
        let mut row = sh.zero_row();
        row[in2] = r;
        row[iw(1)] = sg * g0 + sg * (n.n0 - g0);
        sh.push(row, -sg * g0 * s);
    }
    let mut row = sh.zero_row();
    let rhs = match op.closure {
        LateralClosure::LeadingEdge => {
            // (D3.11): W'_f = −sin ε at the leading edge.
            let left = op.direction == Direction::Backward;
            row[sh.node(left, 1)] = 1.0;
            -s
        }
        LateralClosure::Paper { lateral_force } => {
            // F2 = −ν21 − ν22 − (n3/r) ∫ W_c
            row[sh.param(1)] = -1.0;
            row[sh.param(2)] = -1.0;
            row[id3] = -n.n3 / r * (a2 - a1);
            lateral_force - n.n3 / r * s * 0.5 * (a2 * a2 - a1 * a1)
        }
    };
    sh.push(row, rhs);
    let lateral = sh.solve();
    let d3 = lateral.param(0);
    let nu2 = [lateral.param(1), lateral.param(2)];
    let f2 = -nu2[0] - nu2[1] - n.n3 / r * (d3 * (a2 - a1) - s * 0.5 * (a2 * a2 - a1 * a1));
    BvpState {
        d1,
        d2,
        d3,
        nu1,
        nu2,
        nu3,
        f1,
        p,
        f2,
        inplane,
        lateral,
    }
}

/// Largest differences between the BVP and the exact state, by group.
#[derive(Debug, Default)]
struct Report {
    fields: f64,
    constants: f64,
    reactions: f64,
    forces: f64,
}

fn compare(tyre: &RollingTyre, st: &SteadyState, b: &BvpState) -> Report {
    let n = tyre.coefficients;
    let r = tyre.tread_radius;
    let g0 = tyre.g0(st.operating_point.speed);
    let sh = &st.shape;
    let free: Vec<usize> = (0..sh.alpha.len()).filter(|&i| !sh.in_contact[i]).collect();
    assert!(free.len() > 100, "the exact shape samples the free arc");
    let max_of = |v: &[f64]| free.iter().fold(0.0_f64, |m, &i| m.max(v[i].abs()));
    let (sv, su, sw) = (
        max_of(&sh.circumferential),
        max_of(&sh.radial),
        max_of(&sh.lateral),
    );
    let t0 = -n.n0 / r;
    let mut rep = Report::default();
    for &i in &free {
        let al = sh.alpha[i];
        let y = b.inplane.at(al);
        let w = b.lateral.at(al);
        let nu = -(n.n1 + n.n12) * y[1] - n.n0 * (y[1] + y[3]);
        let tension = (g0 - n.n0 - nu) / r;
        let e = [
            (y[0] - sh.circumferential[i]).abs() / sv,
            (-y[1] - sh.radial[i]).abs() / su,
            (w[0] - sh.lateral[i]).abs() / sw,
            (tension - sh.tension[i].unwrap()).abs() / t0,
        ];
        rep.fields = e.iter().fold(rep.fields, |m, x| m.max(*x));
    }
    // Constants relative to max(|own|, d2): d1 vanishes at F1 = 0 and is then roundoff, and d2
    // is the natural scale of the in-plane constants.
    rep.constants = rel(b.d1, st.d1, st.d2)
        .max(rel(b.d2, st.d2, 0.0))
        .max(rel(b.d3, st.d3, st.d2));
    let nu_scale = -n.n0 / r;
    for k in 0..2 {
        let e = &st.edge_reactions[k];
        rep.reactions = rep
            .reactions
            .max(rel(b.nu1[k], e.nu1, nu_scale * 1e-3))
            .max(rel(b.nu2[k], e.nu2, nu_scale * 1e-3))
            .max(rel(b.nu3[k], e.nu3, nu_scale * 1e-3));
    }
    let l = &st.loads;
    rep.forces = rel(b.p, st.operating_point.load, 0.0)
        .max(rel(b.f1, st.operating_point.longitudinal_force, 1e-3 * l.p))
        .max(rel(b.f2, l.f2, 1e-3 * l.p));
    rep
}

/// Solves exactly, solves the BVP at the nominal and doubled RK4 step, and checks agreement.
fn check(name: &str, point: OperatingPoint) {
    let tyre = rolling(name);
    let st = solve(&tyre, &point, SteadyMethod::Exact).expect("exact solve");
    let b = bvp(&tyre, &st, 1.0);
    let b2 = bvp(&tyre, &st, 2.0);
    // Discretisation error estimate: RK4 at step 2h vs h (differs by ~15× the error at h).
    let est = rel(b2.d2, b.d2, 0.0).max(rel(b2.f2, b.f2, 1e-3 * point.load));
    let rep = compare(&tyre, &st, &b);
    println!(
        "{name} P = {} N, F1 = {} N, ε = {:.4} rad, {:?}, {:?}: F2 = {:.6} N, d3 = {:.6e}; \
         differences: fields {:.2e}, d {:.2e}, ν {:.2e}, forces {:.2e} \
         (RK4 step-doubling difference {:.1e})",
        point.load,
        point.longitudinal_force,
        point.slip_angle,
        point.direction,
        point.closure,
        st.loads.f2,
        st.d3,
        rep.fields,
        rep.constants,
        rep.reactions,
        rep.forces,
        est
    );
    assert!(
        est < 1e-10,
        "the RK4 discretisation is not converged: {est:e}"
    );
    assert!(
        rep.fields < TOL,
        "free-arc fields differ by {:e}",
        rep.fields
    );
    assert!(
        rep.constants < TOL,
        "d1, d2, d3 differ by {:e}",
        rep.constants
    );
    assert!(
        rep.reactions < TOL,
        "edge reactions differ by {:e}",
        rep.reactions
    );
    assert!(rep.forces < TOL, "P, F1, F2 differ by {:e}", rep.forces);
}

fn point(load: f64, f1: f64, eps_deg: f64) -> OperatingPoint {
    let mut p = OperatingPoint::straight(load, eps_deg.to_radians());
    p.longitudinal_force = f1;
    p
}

#[test]
fn passenger_300n_one_degree() {
    check("passenger", point(300.0, 0.0, 1.0));
}

#[test]
fn passenger_300n_one_degree_with_longitudinal_force() {
    check("passenger", point(300.0, 200.0, 1.0));
}

#[test]
fn passenger_backward_with_longitudinal_force_at_speed() {
    let mut p = point(300.0, 200.0, 1.0);
    p.direction = Direction::Backward;
    p.speed = 30.0;
    check("passenger", p);
}

#[test]
fn passenger_paper_closure() {
    let mut p = point(300.0, 0.0, 1.0);
    p.closure = LateralClosure::Paper {
        lateral_force: 50.0,
    };
    check("passenger", p);
}

/// Small load, where the contact is 0.04 mm long: the fast mode still has to be resolved
/// next to two edges that almost touch across the contact.
#[test]
fn passenger_small_load() {
    check("passenger", point(0.1, 0.0, 1.0));
}

#[test]
fn truck_3000n_one_degree() {
    check("truck", point(3000.0, 0.0, 1.0));
}

#[test]
fn truck_with_longitudinal_force() {
    check("truck", point(3000.0, -1000.0, 2.0));
}
