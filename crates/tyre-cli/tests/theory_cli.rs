//! End-to-end tests of the theory and sidewall-law selection (`--theory`, `--method`,
//! `--sidewall`, the tyre file's `[model]`) and of the default operating points taken from the
//! tyre's nominal load (`[load]`), on the real binary (issue 12, items 2–4).

mod common;

use common::{json_of, stderr_of_failure, stdout_of, tyre, TempDir};

/// The passenger preset's file without its `[load]` table.
fn without_load() -> String {
    let text = tyre::PRESETS[0].toml;
    let at = text
        .find("[load]")
        .expect("the passenger preset has [load]");
    text[..at].to_string()
}

#[test]
fn theory_and_sidewall_are_echoed_in_every_json_output() {
    let v = json_of(tyre().args([
        "steady",
        "--theory",
        "linear",
        "--sidewall",
        "exact-arcs",
        "--load",
        "300",
        "--json",
    ]));
    assert_eq!(v["theory"], "linear");
    assert_eq!(v["method"], "exact");
    assert_eq!(v["sidewall"], "exact-arcs");
    // The linear theory sees only the second-order part of the law: the same numbers.
    let q = json_of(tyre().args(["steady", "--theory", "linear", "--load", "300", "--json"]));
    assert_eq!(q["sidewall"], "quadratic");
    assert_eq!(v["F2"], q["F2"]);
    assert_eq!(v["d2"], q["d2"]);
    // --method alone selects the linear theory.
    let c = json_of(tyre().args([
        "steady",
        "--method",
        "closed-form",
        "--load",
        "100",
        "--json",
    ]));
    assert_eq!(
        (c["theory"].as_str(), c["method"].as_str()),
        (Some("linear"), Some("closed-form"))
    );

    let ch = json_of(tyre().args([
        "characteristics",
        "--theory",
        "linear",
        "--sidewall",
        "exact-arcs",
        "--loads",
        "300",
        "--json",
    ]));
    assert_eq!(
        (ch["theory"].as_str(), ch["sidewall"].as_str()),
        (Some("linear"), Some("exact-arcs"))
    );

    // The simulator integrates the finite model whatever gave its start; its law is echoed.
    let sim = json_of(tyre().args([
        "simulate",
        "--scenario",
        "constant",
        "--nodes",
        "32",
        "--duration",
        "0.005",
        "--sidewall",
        "quadratic",
        "--json",
    ]));
    assert_eq!(
        (sim["theory"].as_str(), sim["sidewall"].as_str()),
        (Some("finite"), Some("quadratic"))
    );

    // The coefficients' tyre member carries the law and the load rating.
    let co = json_of(tyre().args(["coeffs", "--json"]));
    assert_eq!(co["tyre"]["sidewall"], "quadratic");
    assert_eq!(co["tyre"]["load"]["nominal_n"], 4000.0);
    assert_eq!(co["tyre"]["load"]["index"], "91");
}

#[test]
fn text_tables_name_the_theory_and_the_law_in_their_header() {
    let out = stdout_of(tyre().args(["steady", "--theory", "linear", "--load", "300"]));
    let header: Vec<&str> = out.lines().take(2).collect();
    assert!(
        header[1].contains("theory: linear") && header[1].contains("sidewall law: quadratic"),
        "{header:?}"
    );
    let out = stdout_of(tyre().args([
        "characteristics",
        "--theory",
        "linear",
        "--sidewall",
        "exact-arcs",
        "--loads",
        "300",
    ]));
    let first = out.lines().next().unwrap();
    assert!(
        first.contains("theory: linear") && first.contains("sidewall law: exact-arcs"),
        "{first}"
    );
    let out = stdout_of(&mut tyre());
    assert!(
        out.contains("characteristics at the nominal load P = 4000 N (theory: "),
        "{out}"
    );
}

#[test]
fn the_finite_theory_with_a_linear_method_is_refused_naming_both_flags() {
    let dir = TempDir::new();
    let plot = dir.0.join("p.svg");
    let shape = dir.0.join("s.vtu");
    for method in ["closed-form", "exact"] {
        let cases: Vec<Vec<String>> = vec![
            vec!["steady".into()],
            vec!["sweep".into(), "--load".into(), "100:300:100".into()],
            vec![
                "plot".into(),
                "tread-shape".into(),
                "--out".into(),
                plot.display().to_string(),
            ],
            vec!["shape".into(), "--out".into(), shape.display().to_string()],
        ];
        for mut args in cases {
            args.extend(["--theory", "finite", "--method", method].map(String::from));
            let err = stderr_of_failure(tyre().args(&args), 2);
            assert!(
                err.contains(&format!("--method {method}")) && err.contains("--theory finite"),
                "{args:?}: {err}"
            );
        }
    }
    assert!(!plot.exists() && !shape.exists());
}

#[test]
fn bad_values_exit_2_naming_the_flag_and_the_valid_values() {
    let dir = TempDir::new();
    let out = |name: &str| dir.0.join(name).display().to_string();
    let commands: Vec<Vec<String>> = vec![
        vec!["steady".into()],
        vec!["sweep".into(), "--load".into(), "100:300:100".into()],
        vec!["characteristics".into()],
        vec!["plot".into(), "load".into(), "--out".into(), out("p.svg")],
        vec!["shape".into(), "--out".into(), out("s.vtu")],
        vec!["report".into(), "--html".into(), out("r.html")],
    ];
    for command in &commands {
        for (flag, value, valid) in [
            ("--theory", "nonlinear", ["finite", "linear"]),
            ("--sidewall", "cubic", ["quadratic", "exact-arcs"]),
        ] {
            let mut args = command.clone();
            args.extend([flag.to_string(), value.to_string()]);
            let err = stderr_of_failure(tyre().args(&args), 2);
            for word in [flag, value, valid[0], valid[1]] {
                assert!(err.contains(word), "{args:?}: `{word}` missing from {err}");
            }
        }
    }
    let err = stderr_of_failure(
        tyre().args(["simulate", "--scenario", "constant", "--sidewall", "cubic"]),
        2,
    );
    assert!(
        err.contains("--sidewall") && err.contains("exact-arcs"),
        "{err}"
    );
    // `--theory` is not a flag of simulate (the simulator has one model).
    stderr_of_failure(
        tyre().args(["simulate", "--scenario", "constant", "--theory", "linear"]),
        2,
    );
    for file in ["p.svg", "s.vtu", "r.html"] {
        assert!(!dir.0.join(file).exists(), "{file}");
    }
}

#[test]
fn defaults_follow_the_nominal_load() {
    for (name, nominal) in [
        ("passenger", 4000.0),
        ("truck", 25000.0),
        ("passenger-205-60-r15", 4000.0),
    ] {
        let v = json_of(tyre().args(["steady", "--theory", "linear", "--preset", name, "--json"]));
        assert_eq!(
            v["operating_point"]["load_n"].as_f64(),
            Some(nominal),
            "{name}"
        );
        assert!(
            (v["P"].as_f64().unwrap() / nominal - 1.0).abs() < 1e-9,
            "{name}"
        );
        let ch = json_of(tyre().args([
            "characteristics",
            "--theory",
            "linear",
            "--preset",
            name,
            "--json",
        ]));
        let loads: Vec<f64> = ch["rows"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["load_n"].as_f64().unwrap())
            .collect();
        let want: Vec<f64> = (1..=8).map(|k| 0.25 * k as f64 * nominal).collect();
        assert_eq!(loads.len(), want.len(), "{name}");
        for (p, w) in loads.iter().zip(&want) {
            assert!((p - w).abs() <= 1e-9 * w, "{name}: {loads:?}");
        }
    }
    let dir = TempDir::new();
    let svg = dir.0.join("shape.svg");
    stdout_of(
        tyre()
            .args(["plot", "tread-shape", "--theory", "linear", "--out"])
            .arg(&svg),
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("passenger: P = 4000 N, ε = 1°"),
        "no title at the nominal load"
    );
    let vtu = dir.0.join("shape.vtu");
    let out = stdout_of(
        tyre()
            .args(["shape", "--theory", "linear", "--preset", "truck", "--out"])
            .arg(&vtu),
    );
    let truck = json_of(tyre().args([
        "steady", "--theory", "linear", "--preset", "truck", "--json",
    ]));
    let deflection_mm = 1e3 * truck["deflection_m"].as_f64().unwrap();
    let shown = format!(
        "deflection r·d2 = {}",
        tyre_output::text::num(deflection_mm, 5)
    );
    assert!(out.contains(&shown), "`{shown}` missing from {out}");
}

#[test]
fn a_tyre_without_a_nominal_load_needs_the_load_flags() {
    let dir = TempDir::new();
    let path = dir.write("bare.toml", &without_load());
    let file = path.display().to_string();
    let svg = dir.0.join("p.svg").display().to_string();
    let html = dir.0.join("r.html").display().to_string();
    for (args, flag) in [
        (vec!["steady", "--tyre", &file], "--load"),
        (vec!["shape", "--tyre", &file, "--out", "x.vtu"], "--load"),
        (vec!["characteristics", "--tyre", &file], "--loads"),
        (
            vec!["plot", "tread-shape", "--tyre", &file, "--out", &svg],
            "--load",
        ),
        (
            vec!["plot", "lateral-force", "--tyre", &file, "--out", &svg],
            "--loads",
        ),
        (
            vec!["plot", "load", "--tyre", &file, "--out", &svg],
            "--loads",
        ),
        (vec!["report", "--tyre", &file, "--html", &html], "[load]"),
    ] {
        let err = stderr_of_failure(tyre().args(&args).current_dir(&dir.0), 2);
        for word in [flag, "[load]", "nominal"] {
            assert!(err.contains(word), "{args:?}: `{word}` missing from {err}");
        }
    }
    assert!(!dir.0.join("p.svg").exists() && !dir.0.join("r.html").exists());
    // With the load given, the same tyre rolls; the main command says what is missing.
    let v = json_of(tyre().args([
        "steady", "--theory", "linear", "--load", "300", "--json", "--tyre", &file,
    ]));
    assert_eq!(v["operating_point"]["load_n"].as_f64(), Some(300.0));
    let out = stdout_of(tyre().args(["--tyre", &file]));
    assert!(
        out.contains("no nominal load") && out.contains("[load]"),
        "{out}"
    );
}

#[test]
fn the_model_table_and_the_sidewall_flag_select_the_law() {
    let dir = TempDir::new();
    let preset = tyre::PRESETS[0].toml;
    let exact = dir.write(
        "exact.toml",
        &format!("{preset}\n[model]\nsidewall = \"exact-arcs\"\n"),
    );
    let json = |extra: &[&str]| {
        json_of(
            tyre()
                .args(["steady", "--theory", "linear", "--json", "--tyre"])
                .arg(&exact)
                .args(extra),
        )
    };
    assert_eq!(json(&[])["sidewall"], "exact-arcs");
    assert_eq!(json(&["--sidewall", "quadratic"])["sidewall"], "quadratic");

    let bad = dir.write(
        "bad.toml",
        &format!("{preset}\n[model]\nsidewall = \"cubic\"\n"),
    );
    let err = stderr_of_failure(tyre().arg("steady").arg("--tyre").arg(&bad), 2);
    assert!(
        err.contains("`model.sidewall` = \"cubic\"") && err.contains("\"exact-arcs\""),
        "{err}"
    );
    let both = dir.write(
        "both.toml",
        &format!("{preset}\n[model]\nsidewall = \"exact-arcs\"\n[coefficients]\nn0 = -300.0\nn1 = 5000.0\nn2 = 800.0\nn3 = 900.0\nn12 = 120.0\n"),
    );
    let err = stderr_of_failure(tyre().arg("coeffs").arg("--tyre").arg(&both), 2);
    assert!(
        err.contains("exact-arcs") && err.contains("[coefficients]"),
        "{err}"
    );
    let overridden = dir.write(
        "override.toml",
        &format!("{preset}\n[coefficients]\nn0 = -300.0\nn1 = 5000.0\nn2 = 800.0\nn3 = 900.0\nn12 = 120.0\n"),
    );
    let err = stderr_of_failure(
        tyre()
            .args(["steady", "--sidewall", "exact-arcs", "--tyre"])
            .arg(&overridden),
        2,
    );
    assert!(
        err.contains("--sidewall exact-arcs") && err.contains("[coefficients]"),
        "{err}"
    );
    let hostile_loads = [
        ("nominal = nan", "`load.nominal` = NaN N"),
        ("nominal = -4000.0", "`load.nominal` = -4000 N"),
        (
            "nominal = 7000.0\nmaximum = 6031.0",
            "nominal ≤ load.maximum = 6031 N",
        ),
    ];
    for (table, words) in hostile_loads {
        let path = dir.write("load.toml", &format!("{}[load]\n{table}\n", without_load()));
        let err = stderr_of_failure(tyre().arg("coeffs").arg("--tyre").arg(&path), 2);
        assert!(err.contains(words), "{table}: {err}");
    }
}
