//! Hostile command lines (issue 15): each class fixed at its root in the command line, one
//! regression test per survey group (R3 sweep validation, R4c/d outputs created before the
//! work and written atomically, R5 messages, R7 output paths, R8 characteristics' loads).

mod common;

use common::{tyre, TempDir};

/// Status, standard output and standard error of `tyre ARGS`.
fn run(args: &[&str]) -> (i32, String, String) {
    let out = tyre().args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// No number of 25 or more digits in `text` (R5a).
fn no_long_numbers(text: &str) -> bool {
    let mut run = 0;
    for c in text.chars() {
        run = if c.is_ascii_digit() { run + 1 } else { 0 };
        if run >= 25 {
            return false;
        }
    }
    true
}

#[test]
fn sweep_rejects_a_slip_angle_range_reaching_90_deg_before_any_work() {
    // Was a panic in a worker thread (status 101).
    for range in ["-95:95:5", "80:100:5", "1e300:1e300:1"] {
        let (rc, out, err) = run(&["sweep", "--load", "300", "--slip-angle-deg", range]);
        assert_eq!(rc, 2, "{range}: {err}");
        assert!(err.contains("--slip-angle-deg"), "{range}: {err}");
        assert!(
            out.is_empty(),
            "{range}: nothing is written before the check: {out}"
        );
        assert!(no_long_numbers(&err), "{err}");
    }
}

#[test]
fn sweep_checks_its_fixed_values_and_every_swept_value() {
    // Were status 0 with every row an error.
    for (args, flag) in [
        (&["--load", "0", "--slip-angle-deg", "0:2:1"][..], "--load"),
        (
            &[
                "--load",
                "300",
                "--speed",
                "-1",
                "--slip-angle-deg",
                "0:2:1",
            ],
            "--speed",
        ),
        (&["--load", "-10:10:5"], "--load"),
        (
            &[
                "--load",
                "300",
                "--longitudinal-force",
                "nan",
                "--slip-angle-deg",
                "0:2:1",
            ],
            "--longitudinal-force",
        ),
        (
            &[
                "--load",
                "300",
                "--closure",
                "paper",
                "--lateral-force",
                "nan",
                "--slip-angle-deg",
                "0:2:1",
            ],
            "--lateral-force",
        ),
    ] {
        let mut a = vec!["sweep"];
        a.extend_from_slice(args);
        let (rc, _, err) = run(&a);
        assert_eq!(rc, 2, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
}

#[test]
fn a_sweep_where_every_point_failed_does_not_exit_0() {
    // A path radius below the tread radius: every point is refused by the solver.
    let (rc, _, err) = run(&["sweep", "--load", "100:300:100", "--path-radius", "0.1"]);
    assert_eq!(rc, 2, "{err}");
    assert!(err.contains("all 3 points"), "{err}");
}

#[test]
fn sweep_ranges_above_the_budget_are_refused_with_the_estimate() {
    let (rc, _, err) = run(&["sweep", "--load", "300", "--slip-angle-deg", "0:1:1e-300"]);
    assert_eq!(rc, 2, "{err}");
    assert!(
        err.contains("--slip-angle-deg") && err.contains(" s of computing"),
        "{err}"
    );
    assert!(no_long_numbers(&err), "{err}");
}

#[test]
fn sweep_streams_the_same_csv_in_chunks() {
    // More points than one chunk (1000): the rows stay in order, one per point.
    let dir = TempDir::new();
    let path = dir.0.join("s.csv");
    let (rc, _, err) = run(&[
        "sweep",
        "--load",
        "300",
        "--slip-angle-deg",
        "-5:5:0.004",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert_eq!(rc, 0, "{err}");
    let text = std::fs::read_to_string(&path).unwrap();
    let slips: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(slips.len(), 2501);
    assert!(slips.windows(2).all(|w| w[1] > w[0]));
    let left: Vec<_> = std::fs::read_dir(&dir.0).unwrap().collect();
    assert_eq!(left.len(), 1, "no temporary file is left");
}

#[test]
fn unwritable_outputs_fail_before_the_work_naming_the_flag() {
    let dir = TempDir::new();
    let file = dir.write("f.toml", "not a folder");
    let bad = |name: &str| file.join(name).to_str().unwrap().to_string();
    for (args, flag) in [
        (
            vec![
                "sweep",
                "--load",
                "300",
                "--slip-angle-deg",
                "0:1:1e-5",
                "--out",
                &bad("x.csv"),
            ],
            "--out",
        ),
        (
            vec!["shape", "--load", "300", "--out", &bad("s.vtu")],
            "--out",
        ),
        (vec!["plot", "load", "--out", &bad("p.svg")], "--out"),
        (vec!["report", "--html", &bad("r.html")], "--html"),
        (
            vec![
                "simulate",
                "--scenario",
                "slip-step",
                "--out",
                &bad("x.csv"),
            ],
            "--out",
        ),
        (
            vec![
                "simulate",
                "--scenario",
                "slip-step",
                "--pvd",
                &bad("x.pvd"),
            ],
            "--pvd",
        ),
    ] {
        let (rc, out, err) = run(&args);
        assert_eq!(rc, 2, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}: no work before the check: {out}");
        assert!(!err.contains("Os {") && !err.contains("kind:"), "{err}");
    }
}

#[test]
fn output_extensions_are_one_rule_case_insensitive_before_any_work() {
    let dir = TempDir::new();
    let p = |name: &str| dir.0.join(name).to_str().unwrap().to_string();
    for (args, flag) in [
        (
            vec!["shape", "--load", "300", "--out", &p("s.txt")],
            "--out",
        ),
        (vec!["plot", "load", "--out", &p("p.pdf")], "--out"),
        (vec!["report", "--html", &p("r.txt")], "--html"),
        (vec!["report", "--html", &p("r")], "--html"),
        (
            vec![
                "sweep",
                "--load",
                "300",
                "--slip-angle-deg",
                "0:1:1",
                "--out",
                &p("x.txt"),
            ],
            "--out",
        ),
        (
            vec!["simulate", "--scenario", "slip-step", "--out", &p("x.txt")],
            "--out",
        ),
        (
            vec!["simulate", "--scenario", "slip-step", "--pvd", &p("x.vtu")],
            "--pvd",
        ),
    ] {
        let (rc, out, err) = run(&args);
        assert_eq!(rc, 2, "{args:?}: {err}");
        assert!(
            err.contains(flag) && err.contains(args[args.len() - 1]),
            "{args:?}: {err}"
        );
        assert!(out.is_empty(), "{args:?}: no work before the check: {out}");
    }
    // Upper case is the same format (was: solved, meshed, then "Unknown file extension").
    let (rc, _, err) = run(&[
        "shape",
        "--load",
        "300",
        "--resolution",
        "12,5",
        "--out",
        &p("s.VTU"),
    ]);
    assert_eq!(rc, 0, "{err}");
    let text = std::fs::read_to_string(p("s.VTU")).unwrap();
    assert!(text.contains("<VTKFile"), "a VTK XML file");
    assert_eq!(
        std::fs::read_dir(&dir.0).unwrap().count(),
        1,
        "no temporary file is left"
    );
}

#[test]
fn a_failed_run_leaves_no_file_under_the_final_name() {
    let dir = TempDir::new();
    let out = dir.0.join("s.vtu");
    // The steady state is refused (slip angle at 90°) after the file is created.
    let (rc, _, err) = run(&[
        "shape",
        "--load",
        "300",
        "--slip-angle-deg",
        "89.9999",
        "--scale",
        "1e6",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_ne!(rc, 0, "{err}");
    assert_eq!(
        std::fs::read_dir(&dir.0).unwrap().count(),
        0,
        "nothing is left"
    );
}

#[test]
fn negative_numbers_are_values_of_every_numeric_flag() {
    // Was clap's "unexpected argument '-1' found".
    for (args, flag) in [
        (
            vec!["simulate", "--scenario", "slip-step", "--dt", "-1e-4"],
            "--dt",
        ),
        (
            vec!["simulate", "--scenario", "slip-step", "--duration", "-1e-4"],
            "--duration",
        ),
        (
            vec!["simulate", "--scenario", "slip-step", "--damping", "-1e-4"],
            "--damping",
        ),
        (
            vec![
                "simulate",
                "--scenario",
                "slip-step",
                "--output-interval",
                "-1e-4",
            ],
            "--output-interval",
        ),
        (
            vec!["simulate", "--scenario", "slip-step", "--nodes", "-8"],
            "--nodes",
        ),
        (
            vec![
                "plot",
                "history",
                "--scenario",
                "slip-step",
                "--dt",
                "-1e-4",
                "--out",
                "x.svg",
            ],
            "--dt",
        ),
        (vec!["steady", "--load", "-1e-4"], "load"),
        (vec!["steady", "--load", "300", "--speed", "-1e-4"], "speed"),
        (
            vec![
                "shape", "--load", "300", "--scale", "-1e-4", "--out", "x.vtu",
            ],
            "--scale",
        ),
        (vec!["characteristics", "--loads", "-1e-4,300"], "--loads"),
        (
            vec![
                "sweep",
                "--load",
                "300",
                "--slip-angle-deg",
                "-1e-4:1:1",
                "--speed",
                "-1e-4",
            ],
            "--speed",
        ),
    ] {
        let (rc, _, err) = run(&args);
        assert_eq!(rc, 2, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
    }
}

#[test]
fn cli_messages_have_no_hundred_digit_numbers() {
    for args in [
        vec!["simulate", "--scenario", "slip-step", "--dt", "1e300"],
        vec![
            "shape", "--load", "300", "--scale", "1e300", "--out", "x.vtu",
        ],
        vec![
            "sweep",
            "--load",
            "300",
            "--slip-angle-deg",
            "1e300:1e300:1",
        ],
        vec!["characteristics", "--loads", "1e-300,-1e300"],
    ] {
        let (rc, _, err) = run(&args);
        assert_eq!(rc, 2, "{args:?}: {err}");
        assert!(no_long_numbers(&err), "{args:?}: {err}");
    }
}

#[test]
fn characteristics_names_each_bad_load_and_keeps_the_failed_rows() {
    let (rc, out, err) = run(&["characteristics", "--loads", "10,0,300,nan"]);
    assert_eq!(rc, 2, "{err}");
    assert!(
        err.contains("entry 2 = 0 N") && err.contains("entry 4 = NaN N"),
        "{err}"
    );
    assert!(out.is_empty());
    // 1e-300 N is a valid load whose steady state fails: its row stays, with the reason.
    let (rc, out, err) = run(&["characteristics", "--loads", "10,1e-300,300"]);
    assert_eq!(rc, 1, "{err}");
    assert!(
        out.contains("FAILED") && out.contains("P = 1.0000e-300 N:"),
        "{out}"
    );
    assert!(
        out.lines().any(|l| l.trim_start().starts_with("300 ")),
        "{out}"
    );
    let (rc, out, _) = run(&["characteristics", "--json", "--loads", "10,1e-300,300"]);
    assert_eq!(rc, 1);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    assert!(rows[1]["error"].is_string() && rows[2]["cornering_stiffness_n_per_rad"].is_number());
}

#[test]
fn plots_of_a_tyre_outside_the_model_do_not_panic() {
    // n3 → 0⁺ is accepted as stable; its relaxation length is 1e16 mm and the drawn points
    // overflowed plotters' pixel arithmetic (a panic in the report).
    let dir = TempDir::new();
    let tyre_file = dir.write(
        "n3tiny.toml",
        "name = \"n3tiny\"\n[geometry]\na = 0.2285\nb = 0.085\npsi0_deg = 116.6\n[inflation]\n\
         pressure = 2.2e5\n[mass]\ntread_density = 2.0\nwheel_mass = 20.0\ninertia_axle = 0.9\n\
         inertia_vertical = 0.5\n[coefficients]\nn0 = -134.9\nn1 = 6466\nn2 = 1024\nn3 = 1e-12\n\
         n12 = -89.5\n",
    );
    let html = dir.0.join("r.html");
    let (rc, _, err) = run(&[
        "report",
        "--tyre",
        tyre_file.to_str().unwrap(),
        "--html",
        html.to_str().unwrap(),
    ]);
    assert_ne!(rc, 101, "{err}");
    for kind in ["contact-top-view", "tread-shape"] {
        let out = dir.0.join(format!("{kind}.svg"));
        let (rc, _, err) = run(&[
            "plot",
            kind,
            "--tyre",
            tyre_file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_ne!(rc, 101, "{kind}: {err}");
        if rc != 0 {
            // Since the library refuses such an override at load (σ > 1000 r is outside the
            // model, status 2), the picture is never attempted.
            assert!(
                err.contains("cannot plot")
                    || err.contains("cannot draw")
                    || (rc == 2 && err.contains("outside the model")),
                "{kind}: {err}"
            );
            assert!(!out.exists(), "{kind}: no picture under the final name");
        }
    }
}

#[test]
fn a_state_outside_the_model_is_bad_input() {
    // R6: the paper closure with F2 = 1 MN at 10 N exited 0 without a warning; the library now
    // refuses the state (`SteadyError::OutsideModel`), an input error: status 2. (The linear
    // theory's check; the finite theory has limits of its own.)
    let (rc, out, err) = run(&[
        "steady",
        "--theory",
        "linear",
        "--load",
        "10",
        "--closure",
        "paper",
        "--lateral-force",
        "1e6",
    ]);
    assert_eq!(rc, 2, "{err}");
    assert!(out.is_empty(), "{out}");
    assert!(err.contains("outside the model"), "{err}");
    assert!(err.contains("tread radius"), "{err}");
}
