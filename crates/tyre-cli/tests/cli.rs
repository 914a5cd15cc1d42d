//! End-to-end tests of the `tyre` binary.

mod common;

use common::{json_of, stderr_of_failure, stdout_of, tyre, TempDir};
use serde_json::Value;

const PASSENGER: &str = include_str!("../../tyre/presets/passenger.toml");

#[test]
fn default_command_prints_the_passenger_coefficients() {
    let dir = TempDir::new();
    let out = stdout_of(tyre().current_dir(&dir.0));
    for needle in [
        "passenger",
        "n0",
        "n1",
        "n2",
        "n3",
        "n12",
        "N·m",
        "T0",
        "N/m²",
        "stable",
    ] {
        assert!(out.contains(needle), "`{needle}` missing from:\n{out}");
    }
    assert!(!out.contains("NOTICE"));
    // Same as `tyre coeffs`.
    assert_eq!(out, stdout_of(tyre().current_dir(&dir.0).arg("coeffs")));
}

#[test]
fn json_output_has_the_documented_members() {
    let v = json_of(tyre().args(["coeffs", "--json"]));
    for member in [
        "tyre",
        "reading",
        "coefficients",
        "derived",
        "stability",
        "warnings",
    ] {
        assert!(v.get(member).is_some(), "member `{member}` missing: {v}");
    }
    assert_eq!(v["reading"], "consistent");
    assert_eq!(v["tyre"]["name"], "passenger");
    assert_eq!(v["tyre"]["geometry"]["a_m"], 0.2285);
    assert_eq!(v["tyre"]["pressure_pa"], 2.2e5);
    let n = &v["coefficients"];
    let n0 = n["n0"].as_f64().unwrap();
    let n3 = n["n3"].as_f64().unwrap();
    assert!(n0 < 0.0 && n3 > 0.0, "{n}");
    for k in ["n1", "n2", "n12"] {
        assert!(n[k].as_f64().unwrap().is_finite());
    }
    let roots = v["derived"]["in_plane_roots"].as_array().unwrap();
    assert_eq!(roots.len(), 4);
    assert!(roots.iter().all(|z| z["re"].is_f64() && z["im"].is_f64()));
    let t0 = v["derived"]["tread_tension_n"].as_f64().unwrap();
    assert!((t0 + n0 / 0.3135).abs() < 1e-9 * t0.abs());
    assert_eq!(v["stability"]["stable"], true);
    assert_eq!(v["warnings"].as_array().unwrap().len(), 0);
}

#[test]
fn printed_reading_prints_the_notice_and_negative_n3() {
    let out = stdout_of(tyre().args(["coeffs", "--reading", "printed"]));
    assert!(out.contains("NOT the default"), "{out}");
    assert!(out.contains("fibre-length condition"), "{out}");
    let v = json_of(tyre().args(["coeffs", "--reading", "printed", "--json"]));
    assert_eq!(v["reading"], "printed");
    assert!(v["coefficients"]["n3"].as_f64().unwrap() < 0.0);
    assert_eq!(v["stability"]["stable"], false);
    let warnings = v["warnings"].as_array().unwrap();
    assert!(warnings
        .iter()
        .any(|w| w.as_str().unwrap().contains("NOT the default")));
    // NaN relaxation length is written as null, keeping the JSON valid.
    assert!(v["derived"]["relaxation_length_m"].is_null());
}

#[test]
fn broken_tyre_file_exits_2_and_names_the_key() {
    let dir = TempDir::new();
    let path = dir.write(
        "broken.toml",
        &PASSENGER.replace("psi0_deg = 116.6", "psi0_deg = 180"),
    );
    let err = stderr_of_failure(tyre().arg("coeffs").arg("--tyre").arg(&path), 2);
    assert!(err.starts_with("error: "), "{err}");
    for needle in [
        "broken.toml",
        "geometry.psi0_deg",
        "180",
        "5 ≤ psi0_deg < 180",
    ] {
        assert!(err.contains(needle), "`{needle}` missing from: {err}");
    }

    let path = dir.write("typo.toml", &PASSENGER.replace("wheel_mass", "wheel_mas"));
    let err = stderr_of_failure(tyre().arg("--tyre").arg(&path), 2);
    assert!(
        err.contains("typo.toml") && err.contains("mass.wheel_mas"),
        "{err}"
    );

    let path = dir.write(
        "type.toml",
        &PASSENGER.replace("pressure = 2.2e5", "pressure = \"2.2 bar\""),
    );
    let err = stderr_of_failure(tyre().arg("--tyre").arg(&path), 2);
    assert!(
        err.contains("type.toml") && err.contains("inflation.pressure"),
        "{err}"
    );

    let err = stderr_of_failure(tyre().arg("--tyre").arg(dir.0.join("absent.toml")), 2);
    assert!(
        err.contains("absent.toml") && err.contains("cannot read"),
        "{err}"
    );

    let err = stderr_of_failure(tyre().args(["--preset", "tractor"]), 2);
    assert!(
        err.contains("tractor") && err.contains("passenger"),
        "{err}"
    );
}

#[test]
fn presets_are_listed() {
    let out = stdout_of(tyre().arg("presets"));
    for name in ["passenger", "truck", "bicycle"] {
        assert!(out.contains(name), "{out}");
    }
    for p in tyre::PRESETS {
        assert!(out.contains(p.name), "{}: {out}", p.name);
    }
    let v: Value = serde_json::from_str(&stdout_of(tyre().args(["presets", "--json"]))).unwrap();
    assert!(v.as_array().unwrap().len() >= 3);
    assert_eq!(v.as_array().unwrap().len(), tyre::PRESETS.len());
    for name in ["truck", "bicycle", "passenger-205-60-r15"] {
        let v = json_of(tyre().args(["coeffs", "--json", "--preset", name]));
        assert_eq!(v["tyre"]["name"], name);
        assert_eq!(v["stability"]["stable"], true);
    }
}

#[test]
fn tyre_file_is_read() {
    let dir = TempDir::new();
    let text = PASSENGER
        .replace("name = \"passenger\"", "name = \"mine\"")
        .replace("pressure = 2.2e5", "pressure = 4.4e5");
    let path = dir.write("mine.toml", &text);
    let mine = json_of(tyre().arg("coeffs").arg("--json").arg("--tyre").arg(&path));
    let reference = json_of(tyre().args(["coeffs", "--json"]));
    assert_eq!(mine["tyre"]["name"], "mine");
    // Every coefficient is proportional to p.
    let ratio = mine["coefficients"]["n3"].as_f64().unwrap()
        / reference["coefficients"]["n3"].as_f64().unwrap();
    assert!((ratio - 2.0).abs() < 1e-12, "{ratio}");
}

#[test]
fn coefficient_override_is_reported() {
    let dir = TempDir::new();
    let text = format!("{PASSENGER}\n[coefficients]\nn0 = -300.0\nn1 = 5000.0\nn2 = 800.0\nn3 = 900.0\nn12 = 120.0\n");
    let path = dir.write("measured.toml", &text);
    let out = stdout_of(
        tyre()
            .arg("--tyre")
            .arg(&path)
            .args(["--reading", "printed"]),
    );
    assert!(
        out.contains("override") && out.contains("--reading has no effect"),
        "{out}"
    );
    assert!(!out.contains("NOTICE"), "{out}");
    let v = json_of(tyre().arg("--json").arg("--tyre").arg(&path));
    assert_eq!(v["coefficients"]["n3"], 900.0);
    assert_eq!(v["coefficients_source"], "override");
    assert!(v["warnings"][0].as_str().unwrap().contains("override"));

    let unstable = dir.write("unstable.toml", &text.replace("n3 = 900.0", "n3 = -900.0"));
    let err = stderr_of_failure(tyre().arg("--tyre").arg(&unstable), 2);
    assert!(
        err.contains("unstable.toml") && err.contains("lateral mode m = 0"),
        "{err}"
    );
}

#[test]
fn tyre_and_preset_together_are_rejected() {
    let dir = TempDir::new();
    let path = dir.write("t.toml", PASSENGER);
    let err = stderr_of_failure(
        tyre()
            .arg("coeffs")
            .arg("--tyre")
            .arg(&path)
            .args(["--preset", "truck"]),
        2,
    );
    assert!(err.contains("cannot be used with"), "{err}");
}
