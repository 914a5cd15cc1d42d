//! The numbers the `tyre` binary prints are the library's (issue 15).
//!
//! Each test runs the real binary and rebuilds, from the library's own results at the same
//! inputs, the document the command should print: `coeffs --json`, `steady --json`,
//! `characteristics --json` (with the N/deg column, `C_Fα·π/180`) and the CSV of `sweep`.
//! The expected document is written out here field by field from the library's types (not
//! through the CLI's serialiser); the comparison walks both trees, so a key that is missing,
//! added or renamed fails as well as a number that differs by more than 1e-12 relative.

mod common;

use std::f64::consts::PI;

use common::{json_of, stdout_of, tyre, Csv};
use serde_json::{json, Value};
use tyre::steady::{
    characteristics, solve, Direction, LateralClosure, OperatingPoint, RollingTyre, SteadyMethod,
    SteadyState, ValidityWarning,
};
use tyre::{Coefficients, Reading, Tyre};

/// Relative tolerance of every number: the binary calls the same functions on the same
/// inputs, and JSON and CSV both print the shortest representation that reads back exactly,
/// so the figures should agree to the last bit; 1e-12 leaves room for nothing else.
const REL: f64 = 1e-12;

/// Two numbers agree to [`REL`] relative (exact zeros must be exact).
fn close(got: f64, want: f64) -> bool {
    got == want || (got - want).abs() <= REL * got.abs().max(want.abs())
}

/// Asserts that `got` has exactly the structure of `want`, with every number within [`REL`]
/// relative, and every string, bool and null equal. `path` names the place in messages.
fn assert_same(got: &Value, want: &Value, path: &str) {
    match (got, want) {
        (Value::Object(g), Value::Object(w)) => {
            let mut gk: Vec<&String> = g.keys().collect();
            let mut wk: Vec<&String> = w.keys().collect();
            gk.sort();
            wk.sort();
            assert_eq!(gk, wk, "keys of {path}");
            for (k, wv) in w {
                assert_same(&g[k], wv, &format!("{path}.{k}"));
            }
        }
        (Value::Array(g), Value::Array(w)) => {
            assert_eq!(g.len(), w.len(), "length of {path}");
            for (i, (gv, wv)) in g.iter().zip(w).enumerate() {
                assert_same(gv, wv, &format!("{path}[{i}]"));
            }
        }
        (Value::Number(g), Value::Number(w)) => {
            let (g, w) = (g.as_f64().unwrap(), w.as_f64().unwrap());
            assert!(close(g, w), "{path}: binary {g:e}, library {w:e}");
        }
        _ => assert_eq!(got, want, "{path}"),
    }
}

/// A finite number as JSON, a non-finite one as `null` (what serde_json writes for it).
fn num(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn coefficients_json(c: &Coefficients) -> Value {
    json!({"n0": c.n0, "n1": c.n1, "n2": c.n2, "n3": c.n3, "n12": c.n12})
}

/// The `tyre` member, from the geometry's accessors and the tyre's fields.
fn tyre_json(t: &Tyre) -> Value {
    let g = t.geometry();
    let m = t.mass();
    json!({
        "name": t.name(),
        "description": t.description(),
        "source": t.source(),
        "geometry": {
            "a_m": g.torus_radius(),
            "b_m": g.tube_radius(),
            "psi0_deg": g.bead_half_angle() * 180.0 / PI,
            "psi0_rad": g.bead_half_angle(),
            "tread_radius_m": g.tread_radius(),
            "aspect_ratio": g.aspect_ratio(),
            "bead_radius_m": g.bead_radius(),
            "bead_half_width_m": g.bead_half_width(),
            "section_height_m": g.section_height(),
            "section_width_m": g.section_width(),
            "enclosed_volume_m3": g.enclosed_volume(),
        },
        "pressure_pa": t.pressure(),
        "mass": {
            "tread_density_kg_per_m": m.tread_density,
            "wheel_mass_kg": m.wheel_mass,
            "inertia_axle_kg_m2": m.inertia_axle,
            "inertia_vertical_kg_m2": m.inertia_vertical,
        },
        "load": t.load().map(|l| json!({
            "nominal_n": l.nominal,
            "maximum_n": l.maximum,
            "index": l.index,
            "source": l.source,
        })),
        "sidewall": t.sidewall_law().name(),
        "coefficients_override": t.coefficients_override().map(coefficients_json),
    })
}

fn warning_json(w: &ValidityWarning) -> Value {
    json!({"quantity": w.quantity, "value": num(w.value), "limit": num(w.limit), "message": w.message})
}

fn preset(name: &str) -> Tyre {
    Tyre::preset(name).unwrap()
}

// ---- coeffs ------------------------------------------------------------------------------

/// What `tyre coeffs --json` should print for a tyre whose potential is stable with defined
/// relaxation length (no warnings).
fn expected_coeffs(t: &Tyre, reading: Reading) -> Value {
    let n = t.coefficients(reading);
    let scale = 1.0 / (t.pressure() * t.geometry().tube_radius().powi(3));
    let dimensionless = Coefficients {
        n0: n.n0 * scale,
        n1: n.n1 * scale,
        n2: n.n2 * scale,
        n3: n.n3 * scale,
        n12: n.n12 * scale,
    };
    let d = t.derived(reading);
    let s = &d.stability;
    let (weakest_kind, weakest_mode) = if s.in_plane_min <= s.lateral_min {
        ("in-plane", s.in_plane_min_mode)
    } else {
        ("lateral", s.lateral_min_mode)
    };
    json!({
        "tyre": tyre_json(t),
        "reading": match reading { Reading::Consistent => "consistent", Reading::Printed => "printed" },
        "coefficients_source": "closed_form",
        "coefficients": coefficients_json(&n),
        "dimensionless_coefficients": coefficients_json(&dimensionless),
        "derived": {
            "tread_tension_n": d.tread_tension,
            "lateral_stiffness_n_per_m2": d.lateral_stiffness,
            "circumferential_stiffness_n_per_m2": d.circumferential_stiffness,
            "radial_stiffness_n_per_m2": d.radial_stiffness,
            "relaxation_length_m": num(d.relaxation_length),
            "gamma": num(d.gamma),
            "n_bar": d.n_bar,
            "in_plane_roots": d.in_plane_roots.iter().map(|z| json!({"re": z.re, "im": z.im})).collect::<Vec<_>>(),
        },
        "stability": {
            "stable": s.is_stable(),
            "in_plane_min_n_m": s.in_plane_min,
            "in_plane_min_mode": s.in_plane_min_mode,
            "lateral_min_n_m": s.lateral_min,
            "lateral_min_mode": s.lateral_min_mode,
            "weakest_kind": weakest_kind,
            "weakest_mode": weakest_mode,
        },
        "warnings": [],
    })
}

#[test]
fn coeffs_json_is_the_library_for_every_preset() {
    for name in tyre::PRESETS.iter().map(|p| p.name) {
        let t = preset(name);
        let got = json_of(tyre().args(["coeffs", "--preset", name, "--json"]));
        assert_same(&got, &expected_coeffs(&t, Reading::Consistent), name);
        // The library's derived quantities follow from its coefficients as documented.
        let n = t.coefficients(Reading::Consistent);
        let r = t.geometry().tread_radius();
        let tension = got["derived"]["tread_tension_n"].as_f64().unwrap();
        assert!(close(tension, -n.n0 / r), "{name}: T0 {tension} vs −n0/r");
    }
}

#[test]
fn coeffs_json_of_a_tyre_file_is_the_library() {
    let dir = common::TempDir::new();
    let path = dir.write(
        "odd.toml",
        "name = \"odd\"\n[geometry]\na = 0.21\nb = 0.07\npsi0_deg = 101.3\n[inflation]\npressure = 3.1e5\n[mass]\ntread_density = 1.7\nwheel_mass = 17.0\ninertia_axle = 0.8\ninertia_vertical = 0.45\n",
    );
    let t = Tyre::from_path(&path).unwrap();
    let got = json_of(tyre().arg("coeffs").arg("--tyre").arg(&path).arg("--json"));
    assert_same(&got, &expected_coeffs(&t, Reading::Consistent), "odd.toml");
}

// ---- steady ------------------------------------------------------------------------------

/// What `tyre steady --json` should print for the state `s` of tyre `t`.
fn expected_steady(t: &Tyre, s: &SteadyState) -> Value {
    let op = &s.operating_point;
    let (closure, lateral_force) = match op.closure {
        LateralClosure::LeadingEdge => ("leading-edge", Value::Null),
        LateralClosure::Paper { lateral_force } => ("paper", json!(lateral_force)),
    };
    let leading = match op.direction {
        Direction::Forward => 0,
        Direction::Backward => 1,
    };
    let opt = |x: Option<f64>| x.map_or(Value::Null, num);
    json!({
        "tyre": t.name(),
        "reading": "consistent",
        "theory": match s.method { SteadyMethod::Finite => "finite", _ => "linear" },
        "sidewall": t.sidewall_law().name(),
        "method": match s.method { SteadyMethod::Exact => "exact", SteadyMethod::ClosedForm => "closed-form", SteadyMethod::Finite => "finite" },
        "operating_point": {
            "load_n": op.load,
            "longitudinal_force_n": op.longitudinal_force,
            "slip_angle_rad": op.slip_angle,
            "slip_angle_deg": op.slip_angle * 180.0 / PI,
            "speed_m_s": op.speed,
            "path_radius_m": opt(op.path_radius),
            "direction": match op.direction { Direction::Forward => "forward", Direction::Backward => "backward" },
            "closure": closure,
            "lateral_force_n": lateral_force,
        },
        "alpha1": s.alpha1,
        "alpha2": s.alpha2,
        "d1": s.d1,
        "d2": s.d2,
        "d3": s.d3,
        "delta": opt(s.delta),
        "delta1": opt(s.delta1),
        "spin_ratio": opt(s.spin_ratio),
        "F1": s.loads.f1,
        "F2": s.loads.f2,
        "P": s.loads.p,
        "M2": s.loads.m2,
        "M3": s.loads.m3,
        "contact_length_m": s.contact_length,
        "contact_centre_shift_m": s.contact_centre_shift,
        "deflection_m": t.geometry().tread_radius() * s.d2,
        "edge_reactions": s.edge_reactions.iter().enumerate().map(|(k, e)| json!({
            "edge": if k == 0 { "alpha1" } else { "alpha2" },
            "leading": k == leading,
            "alpha_rad": e.alpha,
            "nu1_n": e.nu1,
            "nu2_n": e.nu2,
            "nu3_n": e.nu3,
        })).collect::<Vec<_>>(),
        "contact_reactions": s.contact_reactions.iter().map(|&[a, m1, m2, m3]| json!({
            "alpha_rad": a,
            "mu1_n_per_rad": m1,
            "mu2_n_per_rad": m2,
            "mu3_n_per_rad": m3,
        })).collect::<Vec<_>>(),
        "shape": {
            "alpha": s.shape.alpha,
            "U": s.shape.radial,
            "V": s.shape.circumferential,
            "W": s.shape.lateral,
            "in_contact": s.shape.in_contact,
            "tension_n": s.shape.tension.iter().map(|&x| opt(x)).collect::<Vec<_>>(),
        },
        "warnings": s.warnings.iter().map(warning_json).collect::<Vec<_>>(),
    })
}

#[test]
fn steady_json_is_the_library_straight_on_a_circle_and_with_the_paper_closure() {
    let t = preset("passenger");
    let rolling = RollingTyre::new(&t, Reading::Consistent);
    let base = |load: f64, eps_deg: f64| {
        let mut p = OperatingPoint::straight(load, eps_deg.to_radians());
        p.speed = 10.0;
        p
    };
    // Each pins linear-theory numbers, so each names the theory (or the linear method).
    let cases: Vec<(Vec<&str>, OperatingPoint, SteadyMethod)> = vec![
        (
            vec![
                "--load",
                "300",
                "--slip-angle-deg",
                "1",
                "--theory",
                "linear",
            ],
            base(300.0, 1.0),
            SteadyMethod::Exact,
        ),
        (
            vec![
                "--load",
                "120",
                "--slip-angle-deg",
                "-2.5",
                "--longitudinal-force",
                "15",
                "--speed",
                "7",
                "--direction",
                "backward",
                "--method",
                "exact",
            ],
            OperatingPoint {
                longitudinal_force: 15.0,
                speed: 7.0,
                direction: Direction::Backward,
                ..base(120.0, -2.5)
            },
            SteadyMethod::Exact,
        ),
        (
            vec!["--load", "300", "--path-radius", "30", "--theory", "linear"],
            OperatingPoint {
                path_radius: Some(30.0),
                ..base(300.0, 0.0)
            },
            SteadyMethod::Exact,
        ),
        (
            vec![
                "--load",
                "100",
                "--slip-angle-deg",
                "1",
                "--method",
                "closed-form",
            ],
            base(100.0, 1.0),
            SteadyMethod::ClosedForm,
        ),
        (
            vec![
                "--load",
                "300",
                "--slip-angle-deg",
                "1",
                "--closure",
                "paper",
                "--lateral-force",
                "40",
                "--theory",
                "linear",
                "--method",
                "exact",
            ],
            OperatingPoint {
                closure: LateralClosure::Paper {
                    lateral_force: 40.0,
                },
                ..base(300.0, 1.0)
            },
            SteadyMethod::Exact,
        ),
    ];
    for (args, point, method) in cases {
        let state = solve(&rolling, &point, method).unwrap();
        let got = json_of(tyre().arg("steady").args(&args).arg("--json"));
        assert_same(&got, &expected_steady(&t, &state), &args.join(" "));
    }
}

#[test]
fn steady_json_defaults_to_the_nominal_load_and_the_default_theory() {
    // No --load: the tyre's [load] nominal; no --theory: the library's DEFAULT_METHOD.
    for name in ["passenger", "passenger-205-60-r15", "truck"] {
        let t = preset(name);
        let nominal = t.nominal_load().unwrap();
        let method = tyre::steady::DEFAULT_METHOD;
        let rolling = RollingTyre::new(&t, Reading::Consistent);
        let mut point = OperatingPoint::straight(nominal, 0.0);
        point.speed = 10.0;
        let got = json_of(tyre().args(["steady", "--preset", name, "--json"]));
        // The input exactly; P as the solver's resultant balances it (to its tolerance).
        assert_eq!(
            got["operating_point"]["load_n"].as_f64(),
            Some(nominal),
            "{name}"
        );
        let p = got["P"].as_f64().unwrap();
        assert!((p / nominal - 1.0).abs() < 1e-9, "{name}: P = {p}");
        match solve(&rolling, &point, method) {
            Ok(state) => assert_same(&got, &expected_steady(&t, &state), name),
            Err(e) => panic!("{name}: the library fails where the binary did not: {e}"),
        }
    }
    let got = json_of(tyre().args(["steady", "--json"]));
    assert_eq!(got["operating_point"]["load_n"].as_f64(), Some(4000.0));
    assert!((got["P"].as_f64().unwrap() / 4000.0 - 1.0).abs() < 1e-9);
    assert_eq!(got["sidewall"], "quadratic");
    let want = match tyre::steady::DEFAULT_METHOD.theory() {
        tyre::steady::Theory::Linear => "linear",
        tyre::steady::Theory::Finite => "finite",
    };
    assert_eq!(got["theory"], want);
}

// ---- characteristics ---------------------------------------------------------------------

#[test]
fn characteristics_json_is_the_library_with_the_per_degree_column() {
    for name in ["passenger", "truck"] {
        let t = preset(name);
        let rolling = RollingTyre::new(&t, Reading::Consistent);
        let loads = [10.0, 100.0, 300.0, 1000.0];
        let rows: Vec<Value> = loads
            .iter()
            .map(|&p| {
                let c = characteristics(&rolling, p).unwrap();
                let warnings = solve(
                    &rolling,
                    &OperatingPoint::straight(p, 1f64.to_radians()),
                    SteadyMethod::Exact,
                )
                .unwrap()
                .warnings;
                json!({
                    "load_n": c.load,
                    "cornering_stiffness_n_per_rad": c.cornering_stiffness,
                    "cornering_stiffness_n_per_deg": c.cornering_stiffness * PI / 180.0,
                    "aligning_stiffness_n_m_per_rad": c.aligning_stiffness,
                    "pneumatic_trail_m": c.pneumatic_trail,
                    "relaxation_length_m": c.relaxation_length,
                    "contact_length_m": c.contact_length,
                    "vertical_stiffness_n_per_m": c.vertical_stiffness,
                    "deflection_m": c.deflection,
                    "within_validity": warnings.is_empty(),
                    "warnings": warnings.iter().map(warning_json).collect::<Vec<_>>(),
                })
            })
            .collect();
        let want = json!({
            "tyre": name,
            "reading": "consistent",
            "theory": "linear",
            "sidewall": "quadratic",
            "validity_slip_angle_deg": 1.0,
            "rows": rows,
        });
        let got = json_of(tyre().args([
            "characteristics",
            "--preset",
            name,
            "--loads",
            "10,100,300,1000",
            "--theory",
            "linear",
            "--json",
        ]));
        assert_same(&got, &want, name);
    }
}

// ---- sweep -------------------------------------------------------------------------------

/// Compares every numeric column of a `tyre sweep` CSV with the library's state at the row's
/// inputs; `point` makes the operating point of a row from (ε deg, P N, c m/s).
fn assert_sweep_is_the_library(
    csv: &Csv,
    circle: bool,
    point: impl Fn(f64, f64, f64) -> OperatingPoint,
) {
    let t = preset("passenger");
    let rolling = RollingTyre::new(&t, Reading::Consistent);
    let (eps, load, speed) = (
        csv.col("slip_angle_deg"),
        csv.col("load_n"),
        csv.col("speed_m_s"),
    );
    let mut columns: Vec<(&str, Vec<f64>)> = [
        "alpha1_rad",
        "alpha2_rad",
        "contact_length_m",
        "d1",
        "d2",
        "d3",
        "F1_n",
        "F2_n",
        "P_n",
        "M2_n_m",
        "M3_n_m",
    ]
    .iter()
    .map(|&c| (c, csv.col(c)))
    .collect();
    if circle {
        for c in ["delta", "delta1", "spin_ratio"] {
            columns.push((c, csv.col(c)));
        }
    }
    let warnings = csv.text_col("warnings");
    for i in 0..csv.rows.len() {
        let s = solve(
            &rolling,
            &point(eps[i], load[i], speed[i]),
            SteadyMethod::Exact,
        )
        .unwrap();
        let l = &s.loads;
        let mut want = vec![
            s.alpha1,
            s.alpha2,
            s.contact_length,
            s.d1,
            s.d2,
            s.d3,
            l.f1,
            l.f2,
            l.p,
            l.m2,
            l.m3,
        ];
        if circle {
            want.extend([s.delta.unwrap(), s.delta1.unwrap(), s.spin_ratio.unwrap()]);
        }
        for ((name, got), want) in columns.iter().zip(&want) {
            assert!(
                close(got[i], *want),
                "row {i} (ε = {} deg, P = {} N, c = {} m/s), {name}: CSV {:e}, library {want:e}",
                eps[i],
                load[i],
                speed[i],
                got[i]
            );
        }
        let quantities: Vec<&str> = s.warnings.iter().map(|w| w.quantity.as_str()).collect();
        for q in &quantities {
            assert!(warnings[i].contains(q), "row {i}: warnings {}", warnings[i]);
        }
        assert_eq!(warnings[i].is_empty(), quantities.is_empty(), "row {i}");
    }
}

#[test]
fn sweep_csv_over_the_slip_angle_is_the_library() {
    let text = stdout_of(tyre().args([
        "sweep",
        "--load",
        "300",
        "--slip-angle-deg",
        "-3:3:0.75",
        "--speed",
        "12",
        "--theory",
        "linear",
    ]));
    let csv = Csv::parse(&text);
    let eps = csv.col("slip_angle_deg");
    assert_eq!(eps.len(), 9);
    for (k, e) in eps.iter().enumerate() {
        assert!(
            (e - (-3.0 + 0.75 * k as f64)).abs() < 1e-12,
            "row {k}: ε {e}"
        );
    }
    assert!(csv.col("load_n").iter().all(|&p| p == 300.0));
    assert!(csv.col("speed_m_s").iter().all(|&c| c == 12.0));
    assert_sweep_is_the_library(&csv, false, |e, p, c| OperatingPoint {
        speed: c,
        ..OperatingPoint::straight(p, e.to_radians())
    });
}

#[test]
fn sweep_csv_over_the_load_on_a_circle_is_the_library() {
    let text = stdout_of(tyre().args([
        "sweep",
        "--load",
        "50:450:100",
        "--path-radius",
        "25",
        "--method",
        "exact",
    ]));
    let csv = Csv::parse(&text);
    assert_eq!(csv.col("load_n"), vec![50.0, 150.0, 250.0, 350.0, 450.0]);
    assert_sweep_is_the_library(&csv, true, |e, p, c| OperatingPoint {
        speed: c,
        path_radius: Some(25.0),
        ..OperatingPoint::straight(p, e.to_radians())
    });
}
