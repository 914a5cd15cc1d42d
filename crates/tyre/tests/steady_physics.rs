//! Physics checks of steady straight rolling (issue 3, checks 1–5).
//!
//! 1. **Speed** (D3.14). On the free arc every `g0 = ρr³Ω²` term cancels at first order (D3.6),
//!    (2.5) loses its `g0` exactly (D3.8b), and the closure (D3.11) has no speed in it. Speed
//!    enters only the concentrated edge reactions, which take up the moving-tread tension
//!    `T0 + ρc²`: `Δν3k = −σ_k Δg0 cos ε cos α_k / r`, `Δν2k = −σ_k Δg0 sin ε / r`, and by (2.5)
//!    `Δν1k = −Δν3k tan α_k`. Their contributions to the resultants cancel between the edges.
//!    So the edges, `d1, d2, d3` and `F1, F2, P, M2, M3` are the same at every speed.
//! 2. **Stretched string** (D3.19–D3.21). With the leading-edge closure the model's cornering
//!    stiffness is `2c_y(σ + a coth γh)²`, the string's `2c_y(σ + a)²` up to `coth γh − 1 ~ 1e-15`,
//!    with `c_y = n3/r³`, `σ = r√(−n0/n3)` and `a` half the contact length. The aligning
//!    stiffness differs from the string's `2c_y a(σ² + σa + a²/3)`: on the ring the lever of the
//!    free tread's lateral force is `r sin(a/r)` rather than `a` (D3.20), so
//!    `C_Mα − C_Mα,string = 2c_y (σ² + σa)(r sin(a/r) − a)`, relative `≈ −a²/(6r²)` on those
//!    terms.
//! 3. **Closed form vs exact** (D3.13, D3.23). The first-order forms drop terms of relative size
//!    `(n1 + n12) d2/|n0|`, `α_j D_k` and `α_j²`, all ∝ P as P → 0; so the relative difference in
//!    `α2 − α1` and `d2` halves when P halves. The closed-form `F2` is (D3.19) at the
//!    first-order edges, so its error is `∂F2/∂a · Δa` with `Δa ∝ a · P ∝ P²`: its relative
//!    difference quarters.
//! 4. **Symmetries.** The lateral problem is linear and homogeneous in `sin ε` at fixed edges,
//!    and the edges depend on ε only through `cos ε` (D3.10): `F2, M3, d3` are odd, the edges,
//!    `P`, the contact length even. The in-plane problem has the reflection symmetry `α → −α`
//!    (`V → −V`, `F1 → −F1`, `M2 → −M2`) and no direction in it. Reflecting a forward state
//!    makes the leading edge the rear one and turns `W_c' = −sin ε` into `+sin ε`, i.e. it is the
//!    backward state at `(−ε, −F1)`. With the oddness in ε: backward at `(ε, −F1)` has
//!    `α1 = −α2,fwd`, `α2 = −α1,fwd`, `d1 = −d1,fwd`, the same `d2`, and `F2 = −F2,fwd`,
//!    `d3 = −d3,fwd`, `M3 = +M3,fwd`, `M2 = −M2,fwd`. Physically: reversing the travel at the
//!    same ε reverses the side force, and the pneumatic trail `M3/F2` changes sign, i.e. the
//!    force stays behind the contact centre with respect to the direction of travel.
//! 5. **Cross-route F2.** `F2 = −(n3/r)∮W` (D3.9a), integrated from the returned shape samples
//!    with a 4th-order rule, against the reported F2; and the ground route
//!    `F2 = −ν21 − ν22 − (n3/r)∫W_c` from the returned edge reactions.
//!
//! (Check 6, the circle, is not here: the exact solver does not solve the circle yet.)

use std::f64::consts::PI;

use tyre::steady::{solve, Direction, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
use tyre::{Reading, Tyre};

fn passenger() -> RollingTyre {
    RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
}

fn exact(tyre: &RollingTyre, p: &OperatingPoint) -> SteadyState {
    solve(tyre, p, SteadyMethod::Exact).expect("exact solve")
}

fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / b.abs()
    }
}

/// `(name, value)` of every speed-independent output.
fn outputs(s: &SteadyState) -> [(&'static str, f64); 12] {
    [
        ("alpha1", s.alpha1),
        ("alpha2", s.alpha2),
        ("d1", s.d1),
        ("d2", s.d2),
        ("d3", s.d3),
        ("F1", s.loads.f1),
        ("F2", s.loads.f2),
        ("P", s.loads.p),
        ("M2", s.loads.m2),
        ("M3", s.loads.m3),
        ("contact length", s.contact_length),
        ("contact centre", s.contact_centre_shift),
    ]
}

/// Check 1 (D3.14). Tolerance 1e-9: the Newton iteration on the edges converges to ~1e-12
/// and the three speeds are separate solves; `d1` (zero at F1 = 0) is compared on the scale
/// of `d2`.
#[test]
fn speed_changes_only_the_edge_reactions() {
    let tyre = passenger();
    let r = tyre.tread_radius;
    for f1 in [0.0, 200.0] {
        let mut pt = OperatingPoint::straight(300.0, 1.0_f64.to_radians());
        pt.longitudinal_force = f1;
        let states: Vec<SteadyState> = [0.0, 10.0, 30.0]
            .iter()
            .map(|&c| {
                pt.speed = c;
                exact(&tyre, &pt)
            })
            .collect();
        let base = &states[0];
        for st in &states[1..] {
            for ((name, a), (_, b)) in outputs(st).iter().zip(outputs(base)) {
                let scale = if *name == "d1" || *name == "contact centre" {
                    b.abs().max(base.d2)
                } else if *name == "F1" || *name == "M2" {
                    b.abs().max(1e-3 * base.loads.p)
                } else {
                    b.abs()
                };
                assert!(
                    (a - b).abs() <= 1e-9 * scale,
                    "{name} at {} m/s: {a} vs {b} (F1 = {f1})",
                    st.operating_point.speed
                );
            }
            // The edge reactions do change, by exactly the moving-tread tension terms.
            let dg0 = tyre.g0(st.operating_point.speed) - tyre.g0(0.0);
            let (s, ce) = pt.slip_angle.sin_cos();
            for k in 0..2 {
                let sk = if k == 0 { 1.0 } else { -1.0 };
                let (e, e0) = (&st.edge_reactions[k], &base.edge_reactions[k]);
                let d3 = -sk * dg0 * ce * e0.alpha.cos() / r;
                let d2 = -sk * dg0 * s / r;
                let d1 = -d3 * e0.alpha.tan();
                assert!(d3.abs() > 50.0, "ν3 changes by {d3} N");
                assert!(
                    rel(e.nu3 - e0.nu3, d3) < 1e-8,
                    "ν3{}: {} vs {d3}",
                    k + 1,
                    e.nu3 - e0.nu3
                );
                assert!(
                    rel(e.nu2 - e0.nu2, d2) < 1e-8,
                    "ν2{}: {} vs {d2}",
                    k + 1,
                    e.nu2 - e0.nu2
                );
                assert!(
                    rel(e.nu1 - e0.nu1, d1) < 1e-7,
                    "ν1{}: {} vs {d1}",
                    k + 1,
                    e.nu1 - e0.nu1
                );
            }
            println!(
                "c = {} m/s: ν31 = {:.2} N (at rest {:.2} N), ν32 = {:.2} N; outputs unchanged",
                st.operating_point.speed,
                st.edge_reactions[0].nu3,
                base.edge_reactions[0].nu3,
                st.edge_reactions[1].nu3
            );
        }
    }
}

/// Check 2 (D3.19, D3.20). `C_Fα` = string to 1e-6 (the bound; the model's own
/// difference is `coth γh − 1 ~ 1e-15`, plus the solver's roundoff). `C_Mα` is compared with
/// (D3.20) to 1e-9 (the reported M3 is the consistent-linear (D3.18), which D3.20 evaluates in
/// closed form for a centred contact), so its difference from the string is exactly the
/// `r sin(a/r)` lever.
#[test]
fn stretched_string_limit() {
    let tyre = passenger();
    let d = tyre.derived();
    let (cy, sigma, r) = (d.lateral_stiffness, d.relaxation_length, tyre.tread_radius);
    let n = tyre.coefficients;
    assert!(rel(cy, n.n3 / r.powi(3)) < 1e-15);
    assert!(rel(sigma, r * (-n.n0 / n.n3).sqrt()) < 1e-15);
    let eps = 1e-3_f64;
    for load in [30.0, 300.0, 3000.0] {
        let st = exact(&tyre, &OperatingPoint::straight(load, eps));
        let a = 0.5 * st.contact_length;
        let cf = st.loads.f2 / eps.sin();
        let cf_string = 2.0 * cy * (sigma + a).powi(2);
        assert!(rel(cf, cf_string) < 1e-6, "C_Fα {cf} vs string {cf_string}");

        let cm = -st.loads.m3 / eps.sin();
        let cm_string = 2.0 * cy * a * (sigma * sigma + sigma * a + a * a / 3.0);
        let lever = r * (a / r).sin();
        let cm_ring = 2.0 * cy * ((sigma * sigma + sigma * a) * lever + a.powi(3) / 3.0);
        let predicted = (sigma * sigma + sigma * a) * (lever - a) / (cm_string / (2.0 * cy));
        let measured = cm / cm_string - 1.0;
        assert!(rel(cm, cm_ring) < 1e-9, "C_Mα {cm} vs (D3.20) {cm_ring}");
        assert!(
            (measured - predicted).abs() < 1e-9,
            "C_Mα/string − 1 = {measured:e}, r sin(a/r) predicts {predicted:e}"
        );
        // Same sign and size as −a²/(6r²) on the σ², σa terms.
        let approx =
            -(a / r).powi(2) / 6.0 * (sigma * sigma + sigma * a) * a / (cm_string / (2.0 * cy));
        assert!((predicted - approx).abs() < 0.01 * approx.abs());
        let trail = cm / cf;
        let trail_string = cm_string / cf_string;
        println!(
            "P = {load} N: a = {:.3} mm, C_Fα = {cf:.2} N/rad (string {cf_string:.2}, rel {:.1e}), \
             C_Mα = {cm:.3} N·m/rad (string {cm_string:.3}, rel {measured:.3e}), \
             trail {:.3} mm (string {:.3} mm)",
            1e3 * a,
            rel(cf, cf_string),
            1e3 * trail,
            1e3 * trail_string
        );
    }
}

/// Check 3 (D3.23 vs problem E). Loads 0.1, 0.2, 0.4 N. Relative differences of `α2 − α1` and
/// `d2` must scale like P (ratio 2 between successive loads) and that of `F2` like P² (ratio
/// 4). Measured ratios: 2.002, 2.000 (`α2 − α1`), 2.003, 2.000 (`d2`), 4.000, 3.992 (`F2`); the
/// next order shifts them by ≲ 0.3 % at these loads, so the band is ±1 %.
///
/// Run at ε = 1e-3 rad and at ε = 1°. The paper's first-order `α2 − α1 = −Pr/n0` drops an
/// `O(ε²)` term that does not vanish with P (E3.13): the exact contact has
/// `V'_c ≈ d2 − (1 − cos ε)`, so `μ1 r ∋ n12 (1 − cos ε)` and
/// `P → −(n0 + n12 (1 − cos ε))(α2 − α1)/r` as P → 0 (relative `4.1e-4` at ε = 1°, which would
/// swamp the linear trend below 0.2 N). The closed form carries that term; the ε = 1° run
/// fails without it. `d2` keeps a smaller `O(ε²)` offset (3.9e-5 relative at ε = 1°, not
/// derived yet), so its ratio is asserted at ε = 1e-3 only.
#[test]
fn closed_form_converges_to_exact_linearly_in_load() {
    for eps in [1e-3, 1.0_f64.to_radians()] {
        converges_linearly_in_load(eps);
    }
}

fn converges_linearly_in_load(eps: f64) {
    let tyre = passenger();
    let mut prev: Option<[f64; 3]> = None;
    for load in [0.1, 0.2, 0.4] {
        let pt = OperatingPoint::straight(load, eps);
        let e = exact(&tyre, &pt);
        let c = solve(&tyre, &pt, SteadyMethod::ClosedForm).unwrap();
        let diff = [
            rel(c.alpha2 - c.alpha1, e.alpha2 - e.alpha1),
            rel(c.d2, e.d2),
            rel(c.loads.f2, e.loads.f2),
        ];
        println!(
            "P = {load} N: relative differences α2−α1 {:.4e}, d2 {:.4e}, F2 {:.4e}",
            diff[0], diff[1], diff[2]
        );
        if let Some(p) = prev {
            let ratios = [diff[0] / p[0], diff[1] / p[1], diff[2] / p[2]];
            println!("    ratios to the previous load: {ratios:.4?}");
            assert!(
                (ratios[0] / 2.0 - 1.0).abs() < 0.01,
                "α2−α1 ratio {}",
                ratios[0]
            );
            if eps < 1e-2 {
                assert!(
                    (ratios[1] / 2.0 - 1.0).abs() < 0.01,
                    "d2 ratio {}",
                    ratios[1]
                );
            }
            assert!(
                (ratios[2] / 4.0 - 1.0).abs() < 0.01,
                "F2 ratio {}",
                ratios[2]
            );
        }
        prev = Some(diff);
    }
}

/// Check 4: oddness in ε (1e-12: the lateral block is linear in sin ε with the same edges,
/// which themselves depend on cos ε only, so ±ε run the same arithmetic) and the mirror of
/// backward rolling (1e-9: separate Newton solves at ±F1).
#[test]
fn symmetries_in_slip_angle_and_direction() {
    let tyre = passenger();
    for f1 in [0.0, 150.0] {
        let mut pt = OperatingPoint::straight(300.0, 2.0_f64.to_radians());
        pt.longitudinal_force = f1;
        let plus = exact(&tyre, &pt);
        pt.slip_angle = -pt.slip_angle;
        let minus = exact(&tyre, &pt);
        assert!(rel(-minus.loads.f2, plus.loads.f2) < 1e-12);
        assert!(rel(-minus.loads.m3, plus.loads.m3) < 1e-12);
        assert!(rel(-minus.d3, plus.d3) < 1e-12);
        assert!(rel(minus.loads.p, plus.loads.p) < 1e-12);
        assert!(rel(minus.contact_length, plus.contact_length) < 1e-12);
        assert!(rel(minus.alpha1, plus.alpha1) < 1e-12);
        assert!(rel(minus.d2, plus.d2) < 1e-12);
    }

    // Backward at (ε, −F1) is the mirror image of forward at (ε, F1).
    let eps = 1.0_f64.to_radians();
    let mut fwd_pt = OperatingPoint::straight(300.0, eps);
    fwd_pt.longitudinal_force = 200.0;
    let fwd = exact(&tyre, &fwd_pt);
    let mut bwd_pt = fwd_pt;
    bwd_pt.direction = Direction::Backward;
    bwd_pt.longitudinal_force = -200.0;
    let bwd = exact(&tyre, &bwd_pt);
    let tol = 1e-9;
    let pairs = [
        ("α1 ↔ −α2", bwd.alpha1, -fwd.alpha2),
        ("α2 ↔ −α1", bwd.alpha2, -fwd.alpha1),
        ("d1", bwd.d1, -fwd.d1),
        ("d2", bwd.d2, fwd.d2),
        ("d3", bwd.d3, -fwd.d3),
        ("F2", bwd.loads.f2, -fwd.loads.f2),
        ("M3", bwd.loads.m3, fwd.loads.m3),
        ("M2", bwd.loads.m2, -fwd.loads.m2),
        ("P", bwd.loads.p, fwd.loads.p),
    ];
    for (name, a, b) in pairs {
        assert!(rel(a, b) < tol, "{name}: {a} vs {b}");
    }
    // The lateral kink moves to the other edge: |ν2| of the new trailing edge (α1) equals that
    // of the old trailing edge (α2).
    assert!(
        rel(
            bwd.edge_reactions[0].nu2.abs(),
            fwd.edge_reactions[1].nu2.abs()
        ) < tol
    );
    println!(
        "forward (ε, F1 = 200 N): α = [{:.6}, {:.6}], F2 = {:.4} N, M3 = {:.4} N·m; \
         backward (ε, −200 N): α = [{:.6}, {:.6}], F2 = {:.4} N, M3 = {:.4} N·m",
        fwd.alpha1,
        fwd.alpha2,
        fwd.loads.f2,
        fwd.loads.m3,
        bwd.alpha1,
        bwd.alpha2,
        bwd.loads.f2,
        bwd.loads.m3
    );
}

/// 4th-order composite rule on a uniform grid (the "alternative extended Simpson" rule with
/// end weights 17/48, 59/48, 43/48, 49/48), needs ≥ 8 intervals.
fn integrate_uniform(f: &[f64], h: f64) -> f64 {
    let n = f.len();
    assert!(n >= 9);
    let w = [17.0 / 48.0, 59.0 / 48.0, 43.0 / 48.0, 49.0 / 48.0];
    let mut s: f64 = f.iter().sum();
    for (i, wi) in w.iter().enumerate() {
        s += (wi - 1.0) * (f[i] + f[n - 1 - i]);
    }
    s * h
}

fn assert_uniform(x: &[f64]) -> f64 {
    let h = (x[x.len() - 1] - x[0]) / (x.len() - 1) as f64;
    for w in x.windows(2) {
        assert!(
            ((w[1] - w[0]) / h - 1.0).abs() < 1e-9,
            "the samples are not uniform"
        );
    }
    h
}

/// Check 5. Ring route from the samples: the 4th-order rule with `h ≈ 0.018` rad and `γ ≈ 6.4`
/// leaves `~(γh)⁴/100 ≈ 2e-6` relative; checked to 1e-5. Ground route from the reported
/// reactions: exact identity of the linear problem, 1e-10.
#[test]
fn lateral_force_from_the_shape_and_from_the_reactions() {
    for (name, load) in [
        ("passenger", 300.0),
        ("passenger", 3000.0),
        ("truck", 3000.0),
    ] {
        let tyre = RollingTyre::new(&Tyre::preset(name).unwrap(), Reading::Consistent);
        let (n3, r) = (tyre.coefficients.n3, tyre.tread_radius);
        let mut pt = OperatingPoint::straight(load, 1.0_f64.to_radians());
        pt.longitudinal_force = 0.1 * load;
        let st = exact(&tyre, &pt);
        let sh = &st.shape;
        let idx_c: Vec<usize> = (0..sh.alpha.len()).filter(|&i| sh.in_contact[i]).collect();
        let idx_f: Vec<usize> = (0..sh.alpha.len()).filter(|&i| !sh.in_contact[i]).collect();
        // The contact samples end at α2, where the free arc begins (W is continuous there).
        let xc: Vec<f64> = idx_c.iter().map(|&i| sh.alpha[i]).collect();
        assert!((xc[0] - st.alpha1).abs() < 1e-12 && (xc[xc.len() - 1] - st.alpha2).abs() < 1e-12);
        let wc: Vec<f64> = idx_c.iter().map(|&i| sh.lateral[i]).collect();
        // The contact field is linear: the trapezoid is exact.
        let hc = assert_uniform(&xc);
        let contact = hc * (wc.iter().sum::<f64>() - 0.5 * (wc[0] + wc[wc.len() - 1]));
        let mut xf = vec![st.alpha2];
        let mut wf = vec![wc[wc.len() - 1]];
        xf.extend(idx_f.iter().map(|&i| sh.alpha[i]));
        wf.extend(idx_f.iter().map(|&i| sh.lateral[i]));
        assert!((xf[xf.len() - 1] - (2.0 * PI + st.alpha1)).abs() < 1e-9);
        let hf = assert_uniform(&xf);
        let ring = -n3 / r * (contact + integrate_uniform(&wf, hf));
        let e = &st.edge_reactions;
        let s = pt.slip_angle.sin();
        let (a1, a2) = (st.alpha1, st.alpha2);
        let ground =
            -e[0].nu2 - e[1].nu2 - n3 / r * (st.d3 * (a2 - a1) - 0.5 * s * (a2 * a2 - a1 * a1));
        println!(
            "{name} P = {load} N: F2 reported {:.8} N, ring route from samples {:.8} \
             (rel {:.1e}), ground route {:.10} (rel {:.1e})",
            st.loads.f2,
            ring,
            rel(ring, st.loads.f2),
            ground,
            rel(ground, st.loads.f2)
        );
        assert!(rel(ring, st.loads.f2) < 1e-5);
        assert!(rel(ground, st.loads.f2) < 1e-10);
    }
}
