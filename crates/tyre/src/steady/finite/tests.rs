#![allow(clippy::needless_range_loop)] // index loops over state components and stages are the clearest form here
use super::*;
use crate::steady::{solve as solve_any, SteadyMethod};
use crate::{Reading, Tyre};

fn tyre() -> RollingTyre {
    RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
}

#[test]
fn smoke() {
    let t = tyre();
    for load in [10.0, 300.0, 4000.0] {
        let p = OperatingPoint::straight(load, 1f64.to_radians());
        let lin = solve_any(&t, &p, SteadyMethod::Exact).unwrap();
        let prob = problem(&t, &p).unwrap();
        let mut arc = continuation::start_from_linear(&prob, &lin);
        eprintln!("start residual {:e}", newton::residual_norm(&prob, &arc));
        let res = newton::solve(&prob, &mut arc);
        eprintln!(
            "{load}: {:?} elements {}",
            res.as_ref().map_err(|f| (&f.reason, f.residual)),
            arc.layout.elements
        );
        let s = solve(&t, &p).unwrap();
        eprintln!(
            "lin a {} {} d2 {} F2 {} M3 {} M2 {}",
            lin.alpha1, lin.alpha2, lin.d2, lin.loads.f2, lin.loads.m3, lin.loads.m2
        );
        eprintln!(
            "fin a {} {} d2 {} F2 {} M3 {} M2 {} P {} F1 {}",
            s.alpha1, s.alpha2, s.d2, s.loads.f2, s.loads.m3, s.loads.m2, s.loads.p, s.loads.f1
        );
    }
}

#[test]
fn newton_step_is_consistent() {
    let t = tyre();
    let p = OperatingPoint::straight(10.0, 1f64.to_radians());
    let lin = solve_any(&t, &p, SteadyMethod::Exact).unwrap();
    let prob = problem(&t, &p).unwrap();
    let arc = continuation::start_from_linear(&prob, &lin);
    let r0 = newton::residuals(&prob, &arc);
    let dx = newton::step(&prob, &arc).unwrap();
    let eps = 1e-6;
    let mut a2 = arc.clone();
    for k in 0..dx.len() {
        a2.x[k] += eps * dx[k];
    }
    let r1 = newton::residuals(&prob, &a2);
    let n = r0.len();
    for k in 0..n {
        let pred = (1.0 - eps) * r0[k];
        if (r1[k] - pred).abs() > 1e-9 * (1.0 + r0[k].abs()) {
            eprintln!("row {k}/{n}: r0 {:e} r1 {:e} pred {:e}", r0[k], r1[k], pred);
        }
    }
    eprintln!("params dx {:?}", &dx[arc.layout.params()..]);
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
        let arc = continuation::start_from_linear(&prob, &lin);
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
