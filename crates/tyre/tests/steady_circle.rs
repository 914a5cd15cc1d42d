//! Rolling on a circle (section 4, D4.1–D4.5; issue 3, the circle's BVP check and check 6).
//!
//! **Physics.** The wheel centre runs on a circle of radius `R` (centre of the turn on the `+x2`
//! side for `R > 0`) at speed `c`, yaw rate `ω = c/R`, spin `Ω`, `κ = ω/Ω`,
//! `δ1 = Ω/ω − R/r`. The contact is an arc of radius `r/κ` about the centre of the turn, its
//! material at rest; the exact contact fields are (4.5)–(4.6): with `S = sin(κα + δ)/κ`,
//! `U = S sin α + (1 − d2) cos α − 1`, `V = S cos α − (1 − d2) sin α`,
//! `W = (1 − cos(κα + δ))/κ − δ1`. On the free arc `[α2, 2π + α1]` the in-plane equations are
//! those of straight rolling (D3.6b, no first-order yaw load, D4.4), and the lateral one carries
//! the centripetal and Coriolis loads of the tread carried round the turn (D4.4),
//! `n0 W'' + n3 W = −g0 κ (1 − 2 cos α)`, `g0 = ρ r³ Ω²`. At the edges: continuity of `U, V, W`,
//! the jumps (D3.8) for the concentrated reactions `ν1k, ν2k, ν3k`, (2.5), and the leading-edge
//! closure (D3.11) `W'_f(2π + α1) = W'_c(α1) = sin(κα1 + δ)`. The lateral force applied to the
//! disc is `F2 = m_d Rω² − (n3/r)∮W` (ring route, D3.9a, which takes the free tread's inertia
//! through the sidewall, so the rigid-body term is the disc's own, `m_d = m − 2πρr`, D5.2).
//!
//! What the tests here check:
//! 1. **BVP.** The free-arc ODEs above solved as a two-point BVP by multiple shooting with RK4
//!    (as in `steady_bvp.rs`: no characteristic roots, no particular solution — the forcing
//!    `1, cos α` is carried as extra states `(1, cos α, sin α)` of an autonomous linear system,
//!    and `∫W` as one more state), with the exact solver's edges `α1, α2`, `κ` and `cos δ`
//!    given. The unknowns are the node values, `p = sin δ/κ` and `d2` (in plane), `δ1` (lateral)
//!    and the edge reactions, exactly the exact solver's linear unknowns at its fixed point
//!    (`steady/linear/circle.rs`), so `δ = asin(κp)`, `δ1`, `d2` and `F2` are genuine outputs of the BVP, and
//!    `R/r + δ1 = 1/κ` closes the fixed point independently.
//! 2. **Turn slip** (D4.9 vs D3.20). At `g0 = 0`, `F1 = 0`:
//!    `F2 − mRω² = C_Fφ κ/r`, `C_Fφ = 2c_y a(σ² + σa coth γh + a²/3)`, the stretched string's
//!    `C_Mα` (reciprocity). The model's own `C_Mα = 2c_y[(σ² + σa coth γh) r sin(a/r) + a³/3]`
//!    (D3.20) has the ring lever `r sin(a/r)` in place of `a` on the σ², σa terms, so exactly
//!    `C_Fφ − C_Mα = 2c_y(σ² + σa coth γh)(a − r sin(a/r))`. `F2 − mRω² ∝ 1/R`; reversing the
//!    turn mirrors the lateral state; `R → ∞` gives straight rolling at `ε = 0`.
//! 3. **Closed form vs exact** on the circle, as P → 0 (D4.5, D3.23).
//!
//! **Tolerances.** BVP: the 1e-8 (fields relative to their maximum over the free arc,
//! constants and forces relative to themselves, with a floor for quantities that vanish by
//! symmetry); the RK4 discretisation error is shown to be < 1e-10 by step doubling. The others
//! are stated at each test from the size of the neglected terms.

mod common_steady;

use std::f64::consts::{PI, TAU};

use tyre::steady::{
    characteristics, solve, Direction, LateralClosure, OperatingPoint, RollingTyre, SteadyMethod,
    SteadyState,
};

use common_steady::{integrate, rel, rolling, Linear, Shooting, ShootingSolution};

const TOL: f64 = 1e-8;

fn circle(load: f64, f1: f64, radius: f64, speed: f64) -> OperatingPoint {
    OperatingPoint {
        longitudinal_force: f1,
        speed,
        path_radius: Some(radius),
        ..OperatingPoint::straight(load, 0.0)
    }
}

fn exact(tyre: &RollingTyre, p: &OperatingPoint) -> SteadyState {
    solve(tyre, p, SteadyMethod::Exact).expect("exact solve")
}

/// `F2 − m_d Rω²`, N: the lateral force less the disc's centripetal force, i.e. the ring route
/// `−(n3/r)∮W` (the tread's inertia is in W, D4.4). At `g0 = 0` it is `F2 − mRω²`.
fn turn_force(tyre: &RollingTyre, st: &SteadyState) -> f64 {
    let op = &st.operating_point;
    let radius = op.path_radius.unwrap();
    let omega = op.speed / radius;
    let disc_mass =
        tyre.wheel_mass - std::f64::consts::TAU * tyre.tread_density * tyre.tread_radius;
    st.loads.f2 - disc_mass * radius * omega * omega
}

// ---------------------------------------------------------------------------------------------
// The circle as a BVP.

/// Contact fields (4.5)–(4.6) with `cos δ` given: `(U, V, U', V')` as
/// `const + p·[1] + d2·[2]`, `p = sin δ/κ`. With `S = sin(κα + δ)/κ
/// = sin κα cos δ/κ + p cos κα` and `S' = cos κα cos δ − pκ sin κα`:
/// `U = S sin α + (1 − d2) cos α − 1`, `V = S cos α − (1 − d2) sin α`,
/// `U' = S' sin α + S cos α − (1 − d2) sin α`, `V' = S' cos α − S sin α − (1 − d2) cos α`.
fn contact_parts(al: f64, kappa: f64, cos_delta: f64) -> [[f64; 3]; 4] {
    let (s, c) = al.sin_cos();
    let (sk, ck) = (kappa * al).sin_cos();
    let (s0, s1) = (sk * cos_delta / kappa, ck);
    let (t0, t1) = (ck * cos_delta, -kappa * sk);
    [
        [s0 * s + c - 1.0, s1 * s, -c],
        [s0 * c - s, s1 * c, s],
        [t0 * s + s0 * c - s, t1 * s + s1 * c, s],
        [t0 * c - s0 * s - c, t1 * c - s1 * s, c],
    ]
}

struct BvpState {
    /// `p = sin δ/κ`.
    p_shift: f64,
    delta: f64,
    d2: f64,
    delta1: f64,
    nu1: [f64; 2],
    nu2: [f64; 2],
    nu3: [f64; 2],
    f1: f64,
    load: f64,
    /// `F2 − mRω²`.
    turn_force: f64,
    inplane: ShootingSolution,
    lateral: ShootingSolution,
}

/// The circle's free-arc BVP with the exact state's edges, `κ` and `cos δ`.
fn bvp(tyre: &RollingTyre, st: &SteadyState, step_scale: f64) -> BvpState {
    let n = tyre.coefficients;
    let r = tyre.tread_radius;
    let op = &st.operating_point;
    let radius = op.path_radius.unwrap();
    let sign = match op.direction {
        Direction::Forward => 1.0,
        Direction::Backward => -1.0,
    };
    let omega = sign * op.speed / radius;
    let spin_ratio = st.spin_ratio.unwrap();
    let kappa = 1.0 / spin_ratio;
    let cd = st.delta.unwrap().cos();
    let spin = omega * spin_ratio;
    let g0 = tyre.tread_density * r.powi(3) * spin * spin;
    let (a1, a2) = (st.alpha1, st.alpha2);
    let (arc_a, arc_b) = (a2, TAU + a1);
    // Growth-rate bounds from the ODE coefficients (no roots): |D²| ≤ |c4| + √|c0| for
    // `V'''' + c4 V'' + c0 V = 0`; `√(n3/|n0|)` for W, and 1 for the forcing states.
    let c4 = (2.0 * n.n0 + n.n1 + 2.0 * n.n12) / n.n0;
    let c0 = (n.n0 - n.n2) / n.n0;
    let rate_v = (c4.abs() + c0.abs().sqrt()).sqrt();
    let rate_w = (n.n3 / n.n0).abs().sqrt().max(1.0);

    // --- in plane, y = (V, V', V'', V'''); extra unknowns p, d2, ν11, ν12, ν31, ν32.
    //     V'''' = −c4 V'' − c0 V (the companion system).
    let sys = Linear::companion(vec![-c0, 0.0, -c4, 0.0], rate_v, step_scale);
    let mut sh = Shooting::new(sys, arc_a, arc_b, 6, rate_v);
    let (ip, id2) = (sh.param(0), sh.param(1));
    // Edge 1 (leading in forward rolling): σ = +1, free point 2π + α1 (node b); edge 2:
    // σ = −1, free point α2 (node a).
    for (k, (ak, left, sg)) in [(a1, false, 1.0), (a2, true, -1.0)].into_iter().enumerate() {
        let base = sh.node(left, 0);
        let iv = |i: usize| base + i;
        let (in1, in3) = (sh.param(2 + k), sh.param(4 + k));
        let [uc, vc, upc, vpc] = contact_parts(ak, kappa, cd);
        let put = |row: &mut Vec<f64>, t: [f64; 3], scale: f64| {
            row[ip] += scale * t[1];
            row[id2] += scale * t[2];
            scale * t[0]
        };
        // V_f = V_c
        let mut row = sh.zero_row();
        row[iv(0)] = 1.0;
        let c = put(&mut row, vc, -1.0);
        sh.push(row, -c);
        // U_f = −V'_f = U_c
        let mut row = sh.zero_row();
        row[iv(1)] = -1.0;
        let c = put(&mut row, uc, -1.0);
        sh.push(row, -c);
        // r ν1k = σ[g0 (U'_c − U'_f) + (n0 − g0)(V − U')_f], U'_f = −V''_f (D3.8)
        let mut row = sh.zero_row();
        row[in1] = r;
        row[iv(2)] -= sg * g0;
        row[iv(0)] -= sg * (n.n0 - g0);
        row[iv(2)] -= sg * (n.n0 - g0);
        let c = put(&mut row, upc, -sg * g0);
        sh.push(row, -c);
        // r ν3k = σ[(n0 − g0 + ν_f) − g0 (V'_c − V'_f)], ν_f = −(n1+n12)V' − n0(V' + V''')
        let mut row = sh.zero_row();
        row[in3] = r;
        row[iv(1)] -= sg * (-(n.n1 + n.n12) - n.n0);
        row[iv(3)] -= sg * (-n.n0);
        row[iv(1)] -= sg * g0;
        let c = put(&mut row, vpc, sg * g0);
        sh.push(row, sg * (n.n0 - g0) - c);
        // (2.5): ν1k cos α_k + ν3k sin α_k = 0
        let mut row = sh.zero_row();
        row[in1] = ak.cos();
        row[in3] = ak.sin();
        sh.push(row, 0.0);
    }
    let inplane = sh.solve();
    let p_shift = inplane.param(0);
    let d2 = inplane.param(1);
    let nu1 = [inplane.param(2), inplane.param(3)];
    let nu3 = [inplane.param(4), inplane.param(5)];
    let delta = (kappa * p_shift).asin();

    // Resultants P, F1 (D3.9), ground route, on the exact contact fields.
    let fields = |al: f64| contact_parts(al, kappa, cd).map(|t| t[0] + t[1] * p_shift + t[2] * d2);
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
    let mut load = -integrate(
        |x| {
            let (m1, m3) = mu(x);
            m1 * x.cos() + m3 * x.sin()
        },
        a1,
        a2,
    );
    for (k, ak) in [a1, a2].into_iter().enumerate() {
        f1 += nu1[k] * ak.sin() - nu3[k] * ak.cos();
        load -= nu1[k] * ak.cos() + nu3[k] * ak.sin();
    }

    // --- lateral, y = (W, W', I, e, c, s): W'' = −(n3/n0) W − (g0κ/n0)(e − 2c) (D4.4),
    //     I' = W (so I(b) = ∫_free W), e' = 0, c' = −s, s' = c (e = 1, c = cos α, s = sin α
    //     imposed at α2). Extra unknowns δ1, ν21, ν22.
    let q = g0 * kappa / n.n0;
    #[rustfmt::skip]
    let a_w = vec![
        0.0, 1.0, 0.0, 0.0, 0.0, 0.0,
        -n.n3 / n.n0, 0.0, 0.0, -q, 2.0 * q, 0.0,
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, -1.0,
        0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
    ];
    let sys = Linear::new(a_w, 6, rate_w, step_scale);
    let mut sh = Shooting::new(sys, arc_a, arc_b, 3, rate_w);
    let id1 = sh.param(0);
    for (i, v) in [(2, 0.0), (3, 1.0), (4, arc_a.cos()), (5, arc_a.sin())] {
        let mut row = sh.zero_row();
        row[sh.node(true, i)] = 1.0;
        sh.push(row, v);
    }
    let delta_c = delta;
    let w_base = |al: f64| 2.0 * (0.5 * (kappa * al + delta_c)).sin().powi(2) / kappa;
    let w_slope = |al: f64| (kappa * al + delta_c).sin();
    for (k, (ak, left, sg)) in [(a1, false, 1.0), (a2, true, -1.0)].into_iter().enumerate() {
        let in2 = sh.param(1 + k);
        // W_f = (1 − cos(κα_k + δ))/κ − δ1
        let mut row = sh.zero_row();
        row[sh.node(left, 0)] = 1.0;
        row[id1] = 1.0;
        sh.push(row, w_base(ak));
        // r ν2k = σ[g0 (W'_c − W'_f) − (n0 − g0) W'_f] = σ(g0 W'_c − n0 W'_f)
        let mut row = sh.zero_row();
        row[in2] = r;
        row[sh.node(left, 1)] = sg * n.n0;
        sh.push(row, sg * g0 * w_slope(ak));
    }
    // Closure (D3.11) at the leading edge.
    let mut row = sh.zero_row();
    let rhs = match (op.closure, op.direction) {
        (LateralClosure::LeadingEdge, Direction::Forward) => {
            row[sh.node(false, 1)] = 1.0;
            w_slope(a1)
        }
        (LateralClosure::LeadingEdge, Direction::Backward) => {
            row[sh.node(true, 1)] = 1.0;
            w_slope(a2)
        }
        (LateralClosure::Paper { .. }, _) => panic!("not used here"),
    };
    sh.push(row, rhs);
    let lateral = sh.solve();
    let delta1 = lateral.param(0);
    let nu2 = [lateral.param(1), lateral.param(2)];
    let ring = lateral.at(arc_b)[2] + integrate(|x| w_base(x) - delta1, a1, a2);
    BvpState {
        p_shift,
        delta,
        d2,
        delta1,
        nu1,
        nu2,
        nu3,
        f1,
        load,
        turn_force: -n.n3 / r * ring,
        inplane,
        lateral,
    }
}

#[derive(Debug, Default)]
struct Report {
    fields: f64,
    constants: f64,
    reactions: f64,
    forces: f64,
    fixed_point: f64,
}

fn compare(tyre: &RollingTyre, st: &SteadyState, b: &BvpState) -> Report {
    let n = tyre.coefficients;
    let r = tyre.tread_radius;
    let sh = &st.shape;
    let free: Vec<usize> = (0..sh.alpha.len()).filter(|&i| !sh.in_contact[i]).collect();
    assert!(free.len() > 100, "the exact shape samples the free arc");
    let max_of = |v: &[f64]| free.iter().fold(0.0_f64, |m, &i| m.max(v[i].abs()));
    let (sv, su, sw) = (
        max_of(&sh.circumferential),
        max_of(&sh.radial),
        max_of(&sh.lateral),
    );
    let mut rep = Report::default();
    for &i in &free {
        let al = sh.alpha[i];
        let y = b.inplane.at(al);
        let w = b.lateral.at(al);
        let e = [
            (y[0] - sh.circumferential[i]).abs() / sv,
            (-y[1] - sh.radial[i]).abs() / su,
            (w[0] - sh.lateral[i]).abs() / sw,
        ];
        rep.fields = e.iter().fold(rep.fields, |m, x| m.max(*x));
    }
    let kappa = 1.0 / st.spin_ratio.unwrap();
    // p = sin δ/κ vanishes by symmetry at F1 = 0: floor d2, its natural scale (as d1 in
    // steady_bvp.rs). δ itself is compared through p.
    let p_exact = st.delta.unwrap().sin() / kappa;
    rep.constants = rel(b.p_shift, p_exact, st.d2)
        .max(rel(b.d2, st.d2, 0.0))
        .max(rel(b.delta1, st.delta1.unwrap(), 0.0));
    // d1 of the state is the same unknown p (D4.2).
    rep.constants = rep.constants.max(rel(st.d1, p_exact, st.d2));
    let nu_scale = -n.n0 / r;
    for k in 0..2 {
        let e = &st.edge_reactions[k];
        rep.reactions = rep
            .reactions
            .max(rel(b.nu1[k], e.nu1, nu_scale * 1e-3))
            .max(rel(b.nu2[k], e.nu2, nu_scale * 1e-3))
            .max(rel(b.nu3[k], e.nu3, nu_scale * 1e-3));
    }
    let op = &st.operating_point;
    rep.forces = rel(b.load, op.load, 0.0)
        .max(rel(b.f1, op.longitudinal_force, 1e-3 * op.load))
        .max(rel(b.turn_force, turn_force(tyre, st), 0.0));
    // The fixed point κ = 1/(R/r + δ1), closed with the BVP's δ1.
    let radius = op.path_radius.unwrap();
    rep.fixed_point = rel(radius / r + b.delta1, st.spin_ratio.unwrap(), 0.0);
    rep
}

fn check(name: &str, point: OperatingPoint) {
    let tyre = rolling(name);
    let st = exact(&tyre, &point);
    let b = bvp(&tyre, &st, 1.0);
    let b2 = bvp(&tyre, &st, 2.0);
    let est = rel(b2.d2, b.d2, 0.0)
        .max(rel(b2.delta1, b.delta1, 0.0))
        .max(rel(b2.turn_force, b.turn_force, 0.0));
    let rep = compare(&tyre, &st, &b);
    println!(
        "{name} P = {} N, F1 = {} N, R = {} m, c = {} m/s: α = [{:.6}, {:.6}], κ = {:.6e}, \
         δ = {:.4e} (BVP {:.4e}), δ1 = {:.6e}, d2 = {:.6e}, F2 = {:.6} N, F2 − mRω² = {:.6e} N; \
         differences: fields {:.2e}, p/d2/δ1 {:.2e}, ν {:.2e}, P/F1/F2 {:.2e}, \
         R/r + δ1 vs Ω/ω {:.2e} (RK4 step doubling {:.1e})",
        point.load,
        point.longitudinal_force,
        point.path_radius.unwrap(),
        point.speed,
        st.alpha1,
        st.alpha2,
        1.0 / st.spin_ratio.unwrap(),
        st.delta.unwrap(),
        b.delta,
        st.delta1.unwrap(),
        st.d2,
        st.loads.f2,
        turn_force(&tyre, &st),
        rep.fields,
        rep.constants,
        rep.reactions,
        rep.forces,
        rep.fixed_point,
        est
    );
    assert!(est < 1e-10, "RK4 not converged: {est:e}");
    assert!(
        rep.fields < TOL,
        "free-arc fields differ by {:e}",
        rep.fields
    );
    assert!(
        rep.constants < TOL,
        "δ, d2, δ1 differ by {:e}",
        rep.constants
    );
    assert!(
        rep.reactions < TOL,
        "edge reactions differ by {:e}",
        rep.reactions
    );
    assert!(rep.forces < TOL, "P, F1, F2 differ by {:e}", rep.forces);
    assert!(
        rep.fixed_point < TOL,
        "κ fixed point: {:e}",
        rep.fixed_point
    );
}

#[test]
fn bvp_passenger_300n_r20() {
    check("passenger", circle(300.0, 0.0, 20.0, 10.0));
}

#[test]
fn bvp_passenger_300n_r100() {
    check("passenger", circle(300.0, 0.0, 100.0, 10.0));
}

/// `g0 = 0`: speed 0 is a valid circle input (ω = 0, the state is the limit c → 0).
#[test]
fn bvp_passenger_at_rest_g0_zero() {
    check("passenger", circle(300.0, 0.0, 20.0, 0.0));
}

/// With a longitudinal force, so that `δ` (the contact's longitudinal shift, D4.2) is not zero.
#[test]
fn bvp_passenger_with_longitudinal_force() {
    check("passenger", circle(300.0, 150.0, 20.0, 10.0));
}

#[test]
fn bvp_truck() {
    check("truck", circle(3000.0, -500.0, 40.0, 15.0));
}

// ---------------------------------------------------------------------------------------------
// Check 6: the circle against the string's turn slip.

/// `(c_y, σ, γ)` from the coefficients: `c_y = n3/r³`, `σ = r√(−n0/n3)`, `γ = √(−n3/n0)`.
fn string_constants(tyre: &RollingTyre) -> (f64, f64, f64) {
    let n = tyre.coefficients;
    let r = tyre.tread_radius;
    (
        n.n3 / r.powi(3),
        r * (-n.n0 / n.n3).sqrt(),
        (-n.n3 / n.n0).sqrt(),
    )
}

/// The speed of the "g0 → 0" cases, m/s.
const SLOW: f64 = 1e-5;

#[test]
fn turn_slip_force_is_the_aligning_stiffness() {
    // D4.9 holds at g0 = 0; a tiny speed (g0 = 6e-14 N·m) rather than 0 shows the limit.
    let tyre = rolling("passenger");
    let r = tyre.tread_radius;
    let (cy, sg, gamma) = string_constants(&tyre);
    let radius = 1000.0;
    for load in [30.0, 300.0, 3000.0] {
        let st = exact(&tyre, &circle(load, 0.0, radius, SLOW));
        let df2 = turn_force(&tyre, &st);
        let a = 0.5 * st.contact_length;
        let coth = 1.0 / (gamma * (PI - a / r)).tanh();
        let string = 2.0 * cy * a * (sg * sg + sg * a + a * a / 3.0);
        let c_phi = 2.0 * cy * a * (sg * sg + sg * a * coth + a * a / 3.0);
        let kappa = 1.0 / st.spin_ratio.unwrap();
        let ch = characteristics(&tyre, load).unwrap();
        let a_s = 0.5 * ch.contact_length;
        let ring =
            2.0 * cy * ((sg * sg + sg * a_s * coth) * r * (a_s / r).sin() + a_s.powi(3) / 3.0);
        let predicted_ratio = (sg * sg + sg * a + a * a / 3.0)
            / ((sg * sg + sg * a) * r * (a / r).sin() / a + a * a / 3.0);
        let gap = 2.0 * cy * (sg * sg + sg * a) * (a - r * (a / r).sin());
        println!(
            "P = {load} N, R = {radius} m, c = {SLOW} m/s: a = {:.6} mm (straight {:.6} mm); \
             R(F2 − mRω²) = {:.8} N·m, (r/κ)(F2 − mRω²) = {:.8}, string C_Mα = {:.8} \
             (ratio {:.3e} − 1), model C_Mα = {:.8} (D3.20 formula {:.8}); \
             R ΔF2/C_Mα = {:.6} (ring-factor prediction {:.6}); \
             R ΔF2 − C_Mα = {:.6} vs 2c_y(σ²+σa)(a − r sin(a/r)) = {:.6}",
            1e3 * a,
            1e3 * a_s,
            radius * df2,
            r / kappa * df2,
            string,
            radius * df2 / string - 1.0,
            ch.aligning_stiffness,
            ring,
            radius * df2 / ch.aligning_stiffness,
            predicted_ratio,
            radius * df2 - ch.aligning_stiffness,
            gap
        );
        // Neglected: Rκ/r = 1/(1 + rδ1/R) differs from 1 by rδ1/R ≤ 1.2e-8 (3000 N); coth γh − 1
        // ~ 1e-15; the contact curvature (1 − cos κα)/κ = κα²/2 (1 − κ²α²/12), ~1e-10; the
        // free tread's inertia (D4.4), whose centripetal part 2πρr c²/R is 4e-15 N at
        // c = 1e-5 m/s against ΔF2 ≥ 9e-3 N. So 1e-7 holds with a margin of 8 and would see any
        // O(a/R) term (3e-5) or the tread inertia at 1 mm/s (4.3e-7 at 30 N).
        assert!(rel(radius * df2, string, 0.0) < 1e-7, "{load}: string");
        assert!(rel(r / kappa * df2, c_phi, 0.0) < 1e-7, "{load}: C_Fφ");
        // D4.9 vs D3.20, with the model's own C_Mα: the ratio is the ring factor on the σ², σa
        // terms (a from the circle and from straight rolling differ by O((a/R)²), and
        // `characteristics` uses the exact ε-derivative, so this holds to the same 1e-7).
        assert!(
            rel(ch.aligning_stiffness, ring, 0.0) < 1e-10,
            "{load}: D3.20"
        );
        assert!(
            rel(radius * df2 / ch.aligning_stiffness, predicted_ratio, 0.0) < 1e-7,
            "{load}: reciprocity up to the ring factor"
        );
        assert!(
            ((radius * df2 - ch.aligning_stiffness) - gap).abs() < 1e-7 * string,
            "{load}: C_Fφ − C_Mα"
        );
        assert!(
            df2 > 0.0,
            "the applied force points to the centre of the turn"
        );
    }
}

/// `F2 − mRω² = C κ/r` with `C = C_Fφ + tread inertia` (D4.4), independent of R at fixed speed
/// up to `κR/r = 1/(1 + rδ1/R)` and the O(κ²) changes of the edges.
#[test]
fn turn_force_scales_like_inverse_radius() {
    let tyre = rolling("passenger");
    for speed in [0.0, 10.0] {
        let f: Vec<f64> = [50.0, 100.0, 200.0]
            .iter()
            .map(|&radius| turn_force(&tyre, &exact(&tyre, &circle(300.0, 0.0, radius, speed))))
            .collect();
        let ratios = [f[0] / f[1], f[1] / f[2]];
        println!(
            "c = {speed} m/s: F2 − mRω² = {:.8e}, {:.8e}, {:.8e} N at R = 50, 100, 200 m; \
             ratios {:.10}, {:.10}",
            f[0], f[1], f[2], ratios[0], ratios[1]
        );
        for q in ratios {
            // The deviation is ~rδ1/R (8e-7 at R = 50 m, 300 N) plus the O(κ²) change of the
            // edges (1e-8 at R = 100 m, see `straight_line_limit`).
            assert!((q / 2.0 - 1.0).abs() < 2e-6, "ratio {q}");
        }
    }
}

/// Reversing the turn is the mirror `x2 → −x2` (the plane of the wheel): the centre of the turn
/// goes to the other side, the yaw rate ω changes sign and Ω does not. In-plane quantities
/// (`α1, α2, d2, U, V`, the longitudinal shift `sin δ/κ`, `F1, P, M2`) are unchanged; lateral
/// ones (`W, F2` with `mRω²`, `δ1` the lateral offset of the contact line, `δ` the slope
/// `W'_c` at the wheel centre, `κ`, `Ω/ω`) and the yaw moment `M3` change sign.
#[test]
fn reversing_the_turn_mirrors_the_lateral_state() {
    let tyre = rolling("passenger");
    let right = exact(&tyre, &circle(300.0, 150.0, 30.0, 10.0));
    let left = exact(&tyre, &circle(300.0, 150.0, -30.0, 10.0));
    println!(
        "R = ±30 m: F2 = {:.9} / {:.9} N, δ1 = {:.6e} / {:.6e}, δ = {:.6e} / {:.6e}, \
         M3 = {:.6e} / {:.6e} N·m, d1 = {:.6e} / {:.6e}",
        right.loads.f2,
        left.loads.f2,
        right.delta1.unwrap(),
        left.delta1.unwrap(),
        right.delta.unwrap(),
        left.delta.unwrap(),
        right.loads.m3,
        left.loads.m3,
        right.d1,
        left.d1
    );
    // Both solves run the same arithmetic up to signs (sin, asin are odd to the bit), so they
    // agree to rounding.
    let tol = 1e-12;
    let same = |a: f64, b: f64, what: &str| {
        assert!(rel(a, b, 1e-12) < tol, "{what}: {a} vs {b}");
    };
    let flip = |a: f64, b: f64, what: &str| same(a, -b, what);
    same(left.alpha1, right.alpha1, "α1");
    same(left.alpha2, right.alpha2, "α2");
    same(left.d2, right.d2, "d2");
    same(left.d1, right.d1, "sin δ/κ");
    same(left.loads.f1, right.loads.f1, "F1");
    same(left.loads.p, right.loads.p, "P");
    same(left.loads.m2, right.loads.m2, "M2");
    flip(left.loads.f2, right.loads.f2, "F2");
    flip(left.loads.m3, right.loads.m3, "M3");
    flip(left.delta1.unwrap(), right.delta1.unwrap(), "δ1");
    flip(left.delta.unwrap(), right.delta.unwrap(), "δ");
    flip(left.spin_ratio.unwrap(), right.spin_ratio.unwrap(), "Ω/ω");
    let sw = right
        .shape
        .lateral
        .iter()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    for i in 0..right.shape.alpha.len() {
        assert_eq!(left.shape.alpha[i], right.shape.alpha[i]);
        assert!((left.shape.lateral[i] + right.shape.lateral[i]).abs() < tol * sw);
        assert!((left.shape.radial[i] - right.shape.radial[i]).abs() < 1e-15);
        assert!((left.shape.circumferential[i] - right.shape.circumferential[i]).abs() < 1e-15);
    }
    assert!(right.loads.f2 > 0.0 && left.loads.f2 < 0.0);
}

/// As `R → ∞` the circle tends to straight rolling at ε = 0 with the same `P, F1`: the contact
/// arc `sin(κα + δ)/κ → α + d1`, `κ → 0`. The in-plane differences are of the order of the
/// contact's curvature correction `κ²α³`, i.e. ∝ 1/R²; `F2`, `δ1` (and `W`) vanish like 1/R.
#[test]
fn straight_line_limit() {
    let tyre = rolling("passenger");
    let (load, f1) = (300.0, 100.0);
    let straight = exact(
        &tyre,
        &OperatingPoint {
            longitudinal_force: f1,
            ..OperatingPoint::straight(load, 0.0)
        },
    );
    let mut prev: Option<[f64; 4]> = None;
    for radius in [1e2, 1e3, 1e4, 1e5] {
        let st = exact(&tyre, &circle(load, f1, radius, 10.0));
        let d = [
            (st.alpha1 - straight.alpha1).abs() / (st.alpha2 - st.alpha1),
            (st.alpha2 - straight.alpha2).abs() / (st.alpha2 - st.alpha1),
            rel(st.d2, straight.d2, 0.0),
            rel(st.d1, straight.d1, 0.0),
        ];
        println!(
            "R = {radius:e} m: |Δα1|, |Δα2| / (α2 − α1) = {:.3e}, {:.3e}; Δd2/d2 = {:.3e}; \
             Δd1/d1 = {:.3e}; P = {:.12} N (straight {:.12}); F2 = {:.6e} N, δ1 = {:.6e}",
            d[0],
            d[1],
            d[2],
            d[3],
            st.loads.p,
            straight.loads.p,
            st.loads.f2,
            st.delta1.unwrap()
        );
        assert!(rel(st.loads.p, straight.loads.p, 0.0) < 1e-12);
        if let Some(p) = prev {
            for (k, (&x, y)) in d.iter().zip(p).enumerate() {
                // 1/R² per decade: a ratio of 100, once the difference is above the rounding
                // of the two Newton solves (~1e-13 relative); below, it must stay at rounding.
                if x > 1e-12 {
                    let q = y / x;
                    assert!((q / 100.0 - 1.0).abs() < 0.02, "component {k}: ratio {q}");
                } else {
                    assert!(y < 1e-10, "component {k}: {y:e} then {x:e}");
                }
            }
        }
        prev = Some(d);
    }
}

// ---------------------------------------------------------------------------------------------
// Closed form vs exact on the circle.

/// The closed form on the circle (D4.5) is the straight first-order in-plane state at ε = 0
/// with `d1 = (R/r)δ`, and the lateral closed form with `W_c = −δ1 + (κ/2)(α + δ/κ)²`,
/// `κ = r/R`, at the first-order edges; it leaves out the free tread's yaw inertia (D4.4, E4.4).
/// So in plane it errs like straight rolling, by terms ∝ P (relative difference halves with P),
/// and `F2 − mRω²` (C_Fφ/R at the first-order edges) by `∂C_Fφ/∂a·Δa` with `Δa/a ∝ P`, relative
/// `∝ P`, plus, at speed, the whole tread inertia, which does not vanish with P.
#[test]
fn closed_form_converges_to_exact_linearly_in_load() {
    let tyre = rolling("passenger");
    let radius = 1000.0;
    let mut prev: Option<[f64; 3]> = None;
    for load in [0.1, 0.2, 0.4] {
        let mut out = [0.0; 3];
        for speed in [10.0, SLOW] {
            let pt = circle(load, 0.0, radius, speed);
            let e = exact(&tyre, &pt);
            let c = solve(&tyre, &pt, SteadyMethod::ClosedForm).unwrap();
            let diff = [
                rel(c.alpha2 - c.alpha1, e.alpha2 - e.alpha1, 0.0),
                rel(c.d2, e.d2, 0.0),
                rel(turn_force(&tyre, &c), turn_force(&tyre, &e), 0.0),
            ];
            println!(
                "P = {load} N, R = {radius} m, c = {speed} m/s: relative differences α2−α1 \
                 {:.4e}, d2 {:.4e}, F2 − mRω² {:.4e} (exact {:.6e} N, closed {:.6e} N), \
                 δ1 {:.4e}",
                diff[0],
                diff[1],
                diff[2],
                turn_force(&tyre, &e),
                turn_force(&tyre, &c),
                rel(c.delta1.unwrap(), e.delta1.unwrap(), 0.0)
            );
            if speed == SLOW {
                out = diff;
            }
        }
        if let Some(p) = prev {
            let ratios = [out[0] / p[0], out[1] / p[1], out[2] / p[2]];
            println!("    ratios to the previous load (c → 0): {ratios:.4?}");
            // As in straight rolling (steady_physics.rs), 1 %: the next order, ∝ P², shows as
            // 1e-3 in the ratio at these loads.
            assert!(
                (ratios[0] / 2.0 - 1.0).abs() < 0.01,
                "α2−α1 ratio {}",
                ratios[0]
            );
            assert!(
                (ratios[1] / 2.0 - 1.0).abs() < 0.01,
                "d2 ratio {}",
                ratios[1]
            );
            // Unlike straight rolling's F2 (ratio 4: C_Fα = 2c_y(σ + a)² is flat in a at small
            // a), C_Fφ ≈ 2c_y σ² a is ∝ a, so its relative error is Δa/a ∝ P: ratio 2.
            assert!(
                (ratios[2] / 2.0 - 1.0).abs() < 0.01,
                "F2 ratio {}",
                ratios[2]
            );
        }
        prev = Some(out);
    }
}
