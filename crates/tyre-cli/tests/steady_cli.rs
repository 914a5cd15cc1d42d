//! End-to-end tests of `tyre steady`, `tyre sweep`, `tyre characteristics` and the
//! characteristics section of the default command (the real binary).

mod common;

use common::{json_of, stderr_of_failure, stdout_of, tyre, TempDir};
use serde_json::Value;

/// `tyre steady --load 300 --json` in the linear theory (the tests pin its numbers), with
/// `extra` flags.
fn steady_json(extra: &[&str]) -> Value {
    json_of(
        tyre()
            .args(["steady", "--load", "300", "--json", "--theory", "linear"])
            .args(extra),
    )
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn steady_json_has_the_keys_and_f2_follows_the_slip_angle() {
    let v = steady_json(&["--slip-angle-deg", "1"]);
    for key in [
        "alpha1",
        "alpha2",
        "d1",
        "d2",
        "d3",
        "delta",
        "delta1",
        "F1",
        "F2",
        "P",
        "M2",
        "M3",
        "contact_length_m",
        "contact_centre_shift_m",
        "edge_reactions",
        "shape",
        "contact_reactions",
        "warnings",
        "method",
        "operating_point",
        "tyre",
    ] {
        assert!(v.get(key).is_some(), "`{key}` missing from {v:#}");
    }
    assert_eq!(v["tyre"], "passenger");
    assert_eq!(v["method"], "exact");
    assert!(
        v["delta"].is_null() && v["delta1"].is_null(),
        "straight: {v:#}"
    );
    for key in ["alpha", "U", "V", "W", "in_contact", "tension_n"] {
        assert!(v["shape"][key].is_array(), "shape.{key} missing");
    }
    let n = v["shape"]["alpha"].as_array().unwrap().len();
    assert!(n > 10 && v["shape"]["W"].as_array().unwrap().len() == n);
    assert_eq!(v["edge_reactions"].as_array().unwrap().len(), 2);
    assert!(v["warnings"].is_array());
    for w in v["warnings"].as_array().unwrap() {
        for key in ["quantity", "value", "limit", "message"] {
            assert!(w.get(key).is_some(), "warning without `{key}`: {w}");
        }
    }
    assert!((f(&v["P"]) - 300.0).abs() < 1e-8);
    assert!((f(&v["operating_point"]["slip_angle_rad"]) - 1f64.to_radians()).abs() < 1e-15);
    assert!(f(&v["alpha1"]) < 0.0 && f(&v["alpha2"]) > 0.0);

    let f2 = f(&v["F2"]);
    assert!(f2 > 0.0, "F2 = {f2} for ε = 1°");
    let back = steady_json(&["--slip-angle-deg", "-1"]);
    let f2_neg = f(&back["F2"]);
    assert!(f2_neg < 0.0, "F2 = {f2_neg} for ε = −1°");
    assert!((f2 + f2_neg).abs() < 1e-8 * f2.abs(), "{f2} vs {f2_neg}");
}

#[test]
fn paper_closure_takes_the_lateral_force() {
    let v = steady_json(&[
        "--slip-angle-deg",
        "1",
        "--closure",
        "paper",
        "--lateral-force",
        "100",
    ]);
    assert!((f(&v["F2"]) - 100.0).abs() < 1e-8, "{}", v["F2"]);
    assert_eq!(v["operating_point"]["closure"], "paper");
    assert_eq!(v["operating_point"]["lateral_force_n"], 100.0);
}

#[test]
fn paper_closure_without_lateral_force_exits_2() {
    let err = stderr_of_failure(
        tyre().args(["steady", "--load", "300", "--closure", "paper"]),
        2,
    );
    assert!(err.contains("--lateral-force"), "{err}");
    let err = stderr_of_failure(
        tyre().args(["steady", "--load", "300", "--lateral-force", "100"]),
        2,
    );
    assert!(err.contains("--closure paper"), "{err}");
}

#[test]
fn bad_load_exits_2_and_names_load() {
    let err = stderr_of_failure(
        tyre().args(["steady", "--load", "-5", "--slip-angle-deg", "1"]),
        2,
    );
    assert!(err.contains("error") && err.contains("load"), "{err}");
}

#[test]
fn bad_slip_angle_is_reported_in_degrees() {
    let err = stderr_of_failure(
        tyre().args(["steady", "--load", "300", "--slip-angle-deg", "100"]),
        2,
    );
    assert!(
        err.contains("--slip-angle-deg = 100 deg") && err.contains("< 90 deg"),
        "{err}"
    );
}

#[test]
fn steady_table_states_units_signs_and_warnings() {
    let out = stdout_of(tyre().args([
        "steady",
        "--load",
        "300",
        "--slip-angle-deg",
        "1",
        "--theory",
        "linear",
    ]));
    for needle in [
        "α1", "α2", "d1", "d2", "d3", "F1", "F2", "M2", "M3", "N·m", "deg", "rad", "mm", "(2.8)",
    ] {
        assert!(out.contains(needle), "`{needle}` missing from:\n{out}");
    }
    // 300 N is outside the linear range of the passenger tyre (D3.15): the table says so.
    assert!(out.contains("WARNING"), "{out}");
}

#[test]
fn closed_form_is_selectable() {
    let v = steady_json(&["--slip-angle-deg", "1", "--method", "closed-form"]);
    assert_eq!(v["method"], "closed-form");
    assert!(f(&v["F2"]) > 0.0);
}

#[test]
fn circle_reports_delta_and_delta1() {
    let v = json_of(tyre().args([
        "steady",
        "--load",
        "30",
        "--path-radius",
        "20",
        "--method",
        "closed-form",
        "--json",
    ]));
    assert!(v["delta"].is_number() && v["delta1"].is_number(), "{v:#}");
    assert_eq!(v["operating_point"]["path_radius_m"], 20.0);
}

/// Parses the CSV: header and rows of fields (no quoted commas in the numeric columns).
fn csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("header")
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines.map(csv_fields).collect();
    (header, rows)
}

/// The fields of one CSV line, a quoted field (RFC 4180, `""` for a quote) as one.
fn csv_fields(line: &str) -> Vec<String> {
    let mut fields = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                chars.next();
                fields.last_mut().unwrap().push('"');
            }
            '"' => quoted = !quoted,
            ',' if !quoted => fields.push(String::new()),
            c => fields.last_mut().unwrap().push(c),
        }
    }
    fields
}

#[test]
fn sweep_over_slip_angle() {
    let text = stdout_of(tyre().args([
        "sweep",
        "--slip-angle-deg",
        "-2:2:1",
        "--load",
        "300",
        "--theory",
        "linear",
    ]));
    let (header, rows) = csv(&text);
    assert_eq!(rows.len(), 5, "{text}");
    for col in [
        "slip_angle_deg",
        "load_n",
        "speed_m_s",
        "alpha1_rad",
        "contact_length_m",
        "F2_n",
        "M3_n_m",
        "warnings",
    ] {
        assert!(
            header.iter().any(|h| h == col),
            "`{col}` missing: {header:?}"
        );
    }
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (e, f2) = (col("slip_angle_deg"), col("F2_n"));
    let values: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r[e].parse().unwrap(), r[f2].parse().unwrap()))
        .collect();
    assert_eq!(
        values.iter().map(|v| v.0).collect::<Vec<_>>(),
        [-2.0, -1.0, 0.0, 1.0, 2.0]
    );
    for i in 0..5 {
        let (a, b) = (values[i].1, values[4 - i].1);
        assert!(
            (a + b).abs() <= 1e-8 * (1.0 + a.abs()),
            "F2 not odd: {a} {b}"
        );
    }
    assert!(values[3].1 > 0.0 && values[2].1.abs() < 1e-9);
}

#[test]
fn sweep_writes_the_out_file_and_keeps_failed_points() {
    let dir = TempDir::new();
    let path = dir.0.join("sweep.csv");
    let out = tyre()
        // Speeds of 1e300 m/s are valid inputs the solver fails at (a negative load is
        // refused before the sweep, issue 15).
        .args([
            "sweep",
            "--load",
            "300",
            "--speed",
            "1e300:0:-2.5e299",
            "--slip-angle-deg",
            "1",
            "--method",
            "exact",
        ])
        .arg("--out")
        .arg(&path)
        .assert()
        .success()
        .get_output()
        .clone();
    assert!(out.stdout.is_empty());
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.contains("4 of 5 points failed"), "{stderr}");
    let text = std::fs::read_to_string(&path).unwrap();
    let (header, rows) = csv(&text);
    assert_eq!(rows.len(), 5, "{text}");
    let f2 = header.iter().position(|h| h == "F2_n").unwrap();
    assert!(rows[0][f2].is_empty() && rows[0].last().unwrap().contains("error"));
    assert!(rows[4][f2].parse::<f64>().unwrap() > 0.0);
}

#[test]
fn sweep_range_syntax_is_checked() {
    for bad in ["1:2", "0:1:0", "2:0:1", "a:b:c"] {
        let err = stderr_of_failure(
            tyre().args(["sweep", "--load", "300", "--slip-angle-deg", bad]),
            2,
        );
        assert!(
            err.contains("START:STOP:STEP") || err.contains("STEP"),
            "{bad}: {err}"
        );
    }
    // No range, and two ranges.
    stderr_of_failure(tyre().args(["sweep", "--load", "300"]), 2);
    stderr_of_failure(
        tyre().args(["sweep", "--load", "100:300:100", "--speed", "0:10:5"]),
        2,
    );
}

#[test]
fn characteristics_table_and_json() {
    let out = stdout_of(tyre().args([
        "characteristics",
        "--loads",
        "10,100,300",
        "--theory",
        "linear",
    ]));
    for needle in [
        "C_Fα", "C_Mα", "N/rad", "N/deg", "trail", "N/mm", "validity",
    ] {
        assert!(out.contains(needle), "`{needle}` missing from:\n{out}");
    }
    for load in ["10 ", "100 ", "300 "] {
        assert!(
            out.lines().any(|l| l.trim_start().starts_with(load)),
            "no row for {load}:\n{out}"
        );
    }
    let v = json_of(tyre().args([
        "characteristics",
        "--loads",
        "10,300",
        "--json",
        "--theory",
        "linear",
    ]));
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[1]["load_n"], 300.0);
    assert!(f(&rows[1]["cornering_stiffness_n_per_rad"]) > 0.0);
    // 300 N is outside the passenger tyre's linear range (D3.15).
    assert_eq!(rows[1]["within_validity"], false);

    let default = stdout_of(tyre().arg("characteristics"));
    let data_rows = default
        .lines()
        .filter(|l| {
            l.split_whitespace()
                .next()
                .is_some_and(|w| w.parse::<f64>().is_ok())
        })
        .count();
    assert!(data_rows >= 5, "{default}");
}

#[test]
fn default_command_prints_the_characteristics_section() {
    let out = stdout_of(&mut tyre());
    assert!(out.contains("n0"), "{out}");
    assert!(
        out.contains("characteristics at the nominal load P = 4000 N"),
        "{out}"
    );
    assert!(out.contains("C_Fα") && out.contains("validity"), "{out}");
    // `tyre --json` is still the coefficients object.
    let v = json_of(tyre().arg("--json"));
    assert!(v.get("coefficients").is_some());
}
