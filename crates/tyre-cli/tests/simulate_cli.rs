//! `tyre simulate` end to end: the CSV files read back (columns, units, physical content), the
//! summary, `--list`, `--json`, and the errors for bad scenarios and options (exit status 2).
//!
//! Runs are short (N = 64, tens of milliseconds of simulated time) so the whole file takes a few
//! seconds.

mod common;

use common::{json_of, stderr_of_failure, stdout_of, tyre, Csv, TempDir, R};

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

const HEADER: &str = "time_s,x1_m,x2_m,x3_m,v1_m_s,v2_m_s,v3_m_s,yaw_rad,yaw_rate_rad_s,spin_rad,spin_rate_rad_s,heading_rad,speed_m_s,slip_angle_rad,d2,f1_N,f2_N,p_N,m2_Nm,m3_Nm,ground_fx_N,ground_fy_N,ground_fz_N,ground_m3_Nm,alpha1_rad,alpha2_rad,contact_length_m,stuck_nodes,run";

#[test]
fn list_names_every_builtin_with_its_description() {
    let text = stdout_of(tyre().args(["simulate", "--list"]));
    for (name, words) in [
        ("constant", "300 N"),
        ("slip-step", "step in slip angle"),
        ("sine-steer", "wavelengths 4, 2, 1, 0.5 m"),
        ("load-step", "300 → 400 N"),
        ("speed-ramp", "5 → 25 m/s"),
        ("curve-entry", "1/30"),
    ] {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(name))
            .unwrap_or_else(|| panic!("{name} not listed: {text}"));
        assert!(line.contains(words), "{line}");
    }
    let v = json_of(tyre().args(["simulate", "--list", "--json"]));
    let names: Vec<&str> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "constant",
            "slip-step",
            "sine-steer",
            "load-step",
            "speed-ramp",
            "curve-entry"
        ]
    );
    assert_eq!(v[2]["runs"], 4);
}

#[test]
fn constant_scenario_writes_time_histories_with_units() {
    // 300 N, ε = 1°, 20 m/s from the steady state: the columns hold what they say.
    let dir = TempDir::new();
    let out = dir.0.join("constant.csv");
    let summary = stdout_of(tyre().args([
        "simulate",
        "--scenario",
        "constant",
        "--nodes",
        "64",
        "--duration",
        "0.05",
        "--output-interval",
        "0.001",
        "--out",
        out.to_str().unwrap(),
    ]));
    assert!(
        summary.contains("Scenario `constant` (rig mode"),
        "{summary}"
    );
    assert!(summary.contains("N = 64"), "{summary}");
    assert!(
        summary.contains(&format!("wrote {}", out.display())),
        "{summary}"
    );
    let csv = Csv::parse(&std::fs::read_to_string(&out).unwrap());
    assert_eq!(csv.header.join(","), HEADER);
    // t = 0 and one row per millisecond (rounded to whole steps), to 0.05 s.
    let t = csv.col("time_s");
    assert_eq!(t[0], 0.0);
    assert!((t.last().unwrap() - 0.05).abs() < 1e-12);
    assert!(t.windows(2).all(|w| w[1] > w[0]));
    assert!((40..=60).contains(&t.len()), "{} rows", t.len());
    assert!(csv.text_col("run").iter().all(|r| *r == "constant"));
    // Rig kinematics: the hub moves at 20 m/s along ε = 1° (β = 0), P is the commanded load.
    let eps = 1f64.to_radians();
    let (x1, x2) = (csv.col("x1_m"), csv.col("x2_m"));
    for i in 0..t.len() {
        assert!((x1[i] - 20.0 * eps.cos() * t[i]).abs() < 1e-9);
        assert!((x2[i] - 20.0 * eps.sin() * t[i]).abs() < 1e-9);
    }
    assert!(csv.col("speed_m_s").iter().all(|c| (c - 20.0).abs() < 1e-9));
    assert!(csv
        .col("slip_angle_rad")
        .iter()
        .all(|e| (e - eps).abs() < 1e-9));
    assert!(csv.col("p_N").iter().all(|p| (p - 300.0).abs() < 1e-9));
    // The wheel rolls: θ̇ ≈ c/r.
    let spin = mean(&csv.col("spin_rate_rad_s"));
    assert!((spin * R / 20.0 - 1.0).abs() < 0.01, "{spin}");
    // Loads with the paper's signs: F2 > 0 near the steady 72.3 N (the N = 64 error is
    // −15 %), M3 < 0 (aligning) on average.
    let f2 = mean(&csv.col("f2_N"));
    assert!(f2 > 50.0 && f2 < 80.0, "{f2}");
    assert!(mean(&csv.col("m3_Nm")) < 0.0);
    // Contact edges after the start: α1 < 0 < α2, contact length r(α2 − α1), about 60 mm;
    // d2 = 1 − X3/r. (The t = 0 row is the rig's initial state, checked by the library's tests.)
    let (a1, a2, len) = (
        csv.col("alpha1_rad"),
        csv.col("alpha2_rad"),
        csv.col("contact_length_m"),
    );
    let (x3, d2) = (csv.col("x3_m"), csv.col("d2"));
    for i in 0..t.len() {
        assert!((len[i] - R * (a2[i] - a1[i])).abs() < 1e-12);
        assert!((d2[i] - (1.0 - x3[i] / R)).abs() < 1e-9);
        if t[i] > 0.0 {
            assert!(
                a1[i] < 0.0 && a2[i] > 0.0,
                "t = {}: {} {}",
                t[i],
                a1[i],
                a2[i]
            );
            assert!(len[i] > 0.03 && len[i] < 0.1, "{}", len[i]);
        }
    }
    assert!(csv
        .col("stuck_nodes")
        .iter()
        .all(|n| *n >= 1.0 && n.fract() == 0.0));
    // No response file without a sine, no tread file without --snapshots.
    assert!(!dir.0.join("constant-response.csv").exists());
    assert!(!dir.0.join("constant-tread.csv").exists());
}

#[test]
fn without_out_the_csv_goes_to_stdout_and_the_summary_to_stderr() {
    let out = tyre()
        .args([
            "simulate",
            "--scenario",
            "curve-entry",
            "--nodes",
            "64",
            "--duration",
            "0.01",
        ])
        .assert()
        .success()
        .get_output()
        .clone();
    let csv = Csv::parse(&String::from_utf8(out.stdout).unwrap());
    assert_eq!(csv.header.join(","), HEADER);
    assert!(csv.text_col("run").iter().all(|r| *r == "curve-entry"));
    // Still on the straight: heading 0, F2 ≈ 0 (ε = 0).
    assert!(csv.col("heading_rad").iter().all(|h| h.abs() < 1e-12));
    assert!(csv.col("f2_N").iter().all(|f| f.abs() < 0.5));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("Scenario `curve-entry`"), "{err}");
}

#[test]
fn sine_steer_file_writes_the_response_and_tread_snapshots() {
    // One wavelength (1 m at 2 m/s: 2 Hz) for 1 s: one whole period in the last half. F2 lags
    // the slip angle (string: −28°).
    let dir = TempDir::new();
    let scenario = dir.write(
        "sine.toml",
        r#"
name = "short-sine"
description = "1 m wavelength"
duration = 1.0
[numerics]
nodes = 64
[rig]
speed = 2.0
load = 300.0
slip_angle_deg = { amplitude_deg = 1.0, wavelength_m = [1.0] }
"#,
    );
    let out = dir.0.join("sine.csv");
    let summary = stdout_of(tyre().args([
        "simulate",
        "--scenario",
        scenario.to_str().unwrap(),
        "--snapshots",
        "0.25",
        "--out",
        out.to_str().unwrap(),
    ]));
    assert!(summary.contains("Frequency response"), "{summary}");
    assert!(summary.contains("lambda=1m"), "{summary}");
    let csv = Csv::parse(&std::fs::read_to_string(&out).unwrap());
    assert!(csv.text_col("run").iter().all(|r| *r == "lambda=1m"));
    // The yaw follows −ε = −1° sin(2π·2 t): β = χ − ε on a straight path.
    let (t, yaw) = (csv.col("time_s"), csv.col("yaw_rad"));
    for i in 0..t.len() {
        let eps = 1f64.to_radians() * (2.0 * std::f64::consts::PI * 2.0 * t[i]).sin();
        assert!((yaw[i] + eps).abs() < 1e-9);
    }

    let resp = Csv::parse(&std::fs::read_to_string(dir.0.join("sine-response.csv")).unwrap());
    assert_eq!(
        resp.header.join(","),
        "run,frequency_hz,wavelength_m,load_N,slip_amplitude_rad,f2_amplitude_N,f2_mean_N,gain_N_per_rad,cornering_stiffness_N_per_rad,gain_ratio,phase_deg,periods,window_start_s,window_end_s"
    );
    assert_eq!(resp.rows.len(), 1);
    assert_eq!(resp.col("frequency_hz"), [2.0]);
    assert_eq!(resp.col("wavelength_m"), [1.0]);
    assert_eq!(resp.col("periods"), [1.0]);
    let phase = resp.col("phase_deg")[0];
    assert!(phase < -20.0 && phase > -36.0, "{phase}");
    let ratio = resp.col("gain_ratio")[0];
    assert!(ratio > 0.5 && ratio < 1.0, "{ratio}");
    let gain = resp.col("gain_N_per_rad")[0];
    assert!((gain / resp.col("cornering_stiffness_N_per_rad")[0] - ratio).abs() < 1e-9);

    // Snapshots at 0, 0.25, 0.5, 0.75, 1 s, 64 nodes each; stuck nodes on the plane.
    let tread = Csv::parse(&std::fs::read_to_string(dir.0.join("sine-tread.csv")).unwrap());
    assert_eq!(
        tread.header.join(","),
        "time_s,node,phi_rad,u,v,w,x_m,y_m,z_m,stuck,reaction_x_N,reaction_y_N,reaction_z_N,run"
    );
    assert_eq!(tread.rows.len(), 5 * 64);
    // Ground reactions: zero on free nodes; on the stuck ones they carry the 300 N load (the
    // ground route, within the tread's inertia at N = 64: measured 281–322 N after the start;
    // at t = 0 one node is stuck and carries 107 N, the start is not yet in equilibrium).
    let (fz, fx) = (tread.col("reaction_z_N"), tread.col("reaction_x_N"));
    let st = tread.col("stuck");
    let times = tread.col("time_s");
    for k in 0..5 {
        let rows = k * 64..(k + 1) * 64;
        for i in rows.clone().filter(|&i| st[i] == 0.0) {
            assert_eq!((fx[i], fz[i]), (0.0, 0.0));
        }
        if k == 0 {
            continue;
        }
        let load: f64 = rows.clone().filter(|&i| st[i] == 1.0).map(|i| fz[i]).sum();
        assert!(
            (200.0..400.0).contains(&load),
            "t = {}: Σ f_z = {load} N",
            times[k * 64]
        );
        for i in rows.filter(|&i| st[i] == 0.0) {
            assert_eq!((fx[i], fz[i]), (0.0, 0.0));
        }
    }
    let (node, phi, z, stuck) = (
        tread.col("node"),
        tread.col("phi_rad"),
        tread.col("z_m"),
        tread.col("stuck"),
    );
    let h = 2.0 * std::f64::consts::PI / 64.0;
    for i in 0..tread.rows.len() {
        assert!((phi[i] - h * node[i]).abs() < 1e-12);
        if stuck[i] == 1.0 {
            assert_eq!(z[i], 0.0);
        }
    }
    assert!(stuck.contains(&1.0));
    // The tread displacements are small (u, v, w are displacement / r).
    for c in ["u", "v", "w"] {
        assert!(tread.col(c).iter().all(|x| x.abs() < 0.05), "{c}");
    }
    // Node positions lie on a ring of radius ≈ r around the hub (at most the 4 mm deflection).
    let (x, y) = (tread.col("x_m"), tread.col("y_m"));
    assert!(x
        .iter()
        .zip(&y)
        .all(|(x, y)| x.is_finite() && y.abs() < 0.01));
}

#[test]
fn json_summary_has_the_run_means() {
    let v = json_of(tyre().args([
        "simulate",
        "--scenario",
        "load-step",
        "--nodes",
        "64",
        "--duration",
        "0.1",
        "--json",
    ]));
    assert_eq!(v["scenario"], "load-step");
    assert_eq!(v["mode"], "rig");
    assert_eq!(v["nodes"], 64);
    assert_eq!(v["damping_n_s_per_m2"], 60.0);
    assert_eq!(v["runs"].as_array().unwrap().len(), 1);
    let run = &v["runs"][0];
    assert_eq!(run["label"], "load-step");
    // The last half is after the step to 400 N.
    assert_eq!(run["last_half_mean"]["p_n"], 400.0);
    assert_eq!(run["final"]["loads"]["p"], 400.0);
    assert!((run["initial_loads"]["p"].as_f64().unwrap() - 300.0).abs() < 1e-9);
    assert!(run["events"]["touchdowns"].as_u64().unwrap() > 0);
    assert!(v["frequency_response"].is_null());
    assert_eq!(v["files"].as_array().unwrap().len(), 0);
}

#[test]
fn bad_scenarios_and_options_exit_with_status_2() {
    let dir = TempDir::new();
    let bad = dir.write(
        "bad.toml",
        "duration = 0.1\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { table = [[0, 0], [0.01, 95]] }\n",
    );
    let err = stderr_of_failure(
        tyre().args(["simulate", "--scenario", bad.to_str().unwrap()]),
        2,
    );
    for part in [
        "bad.toml:5",
        "`rig.slip_angle_deg.table[1].value` = 95 degrees",
        "-90 < ε < 90",
    ] {
        assert!(err.contains(part), "`{part}` not in {err}");
    }
    let unknown = dir.write(
        "unknown.toml",
        "duration = 0.1\n[rig]\nspeed = 2\nload = 300\nsped = 3\n",
    );
    let err = stderr_of_failure(
        tyre().args(["simulate", "--scenario", unknown.to_str().unwrap()]),
        2,
    );
    assert!(
        err.contains("unknown.toml:5") && err.contains("unknown key `rig.sped`"),
        "{err}"
    );

    let err = stderr_of_failure(tyre().args(["simulate", "--scenario", "slip-stp"]), 2);
    assert!(err.contains("unknown scenario `slip-stp`"), "{err}");
    assert!(err.contains("slip-step"), "{err}");

    let err = stderr_of_failure(tyre().args(["simulate", "--scenario", "nothere.toml"]), 2);
    assert!(
        err.contains("nothere.toml: cannot read scenario file"),
        "{err}"
    );

    let err = stderr_of_failure(
        tyre().args(["simulate", "--scenario", "constant", "--nodes", "7"]),
        2,
    );
    assert!(
        err.contains("--nodes 7 is not valid") && err.contains("even, 8 ≤ nodes"),
        "{err}"
    );
    let err = stderr_of_failure(
        tyre().args(["simulate", "--scenario", "constant", "--nodes", "many"]),
        2,
    );
    assert!(err.contains("--nodes"), "{err}");
    let err = stderr_of_failure(
        tyre().args(["simulate", "--scenario", "constant", "--dt", "0.01"]),
        2,
    );
    assert!(
        err.contains("--dt 0.01 s is not valid") && err.contains("dt_max"),
        "{err}"
    );
    let err = stderr_of_failure(
        tyre().args(["simulate", "--scenario", "constant", "--snapshots", "0.1"]),
        2,
    );
    assert!(err.contains("--out"), "{err}");
    let err = stderr_of_failure(
        tyre().args(["simulate", "--scenario", "sine-steer", "--duration", "1"]),
        2,
    );
    assert!(
        err.contains("--duration 1 s is not valid") && err.contains("2 periods"),
        "{err}"
    );
    let err = stderr_of_failure(tyre().args(["simulate"]), 2);
    assert!(err.contains("--scenario"), "{err}");
}

#[test]
fn free_mode_from_a_file_keeps_the_speed() {
    // Free mode under the steady load alone: the wheel rolls on at 10 m/s.
    let dir = TempDir::new();
    let file = dir.write(
        "free.toml",
        "mode = \"free\"\nduration = 0.05\n[numerics]\nnodes = 64\n[free]\ninitial_speed = 10.0\nload = 300.0\n",
    );
    let out = dir.0.join("free.csv");
    stdout_of(tyre().args([
        "simulate",
        "--scenario",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]));
    let csv = Csv::parse(&std::fs::read_to_string(&out).unwrap());
    assert!(csv
        .col("speed_m_s")
        .iter()
        .all(|c| (c / 10.0 - 1.0).abs() < 0.01));
    assert!(csv.col("p_N").iter().all(|p| *p == 300.0));
    let x1 = csv.col("x1_m");
    assert!(
        (x1.last().unwrap() - 0.5).abs() < 0.01,
        "{}",
        x1.last().unwrap()
    );
}

#[test]
fn contact_chatter_is_reported_in_the_summary_and_the_json() {
    // N = 4096 at 0.8 of the free ring's stability limit (dt = 1.746e-5 s; the limit is
    // 2.18e-5 s at 2 m/s): the contact chatters (D5.25), and the run says so; at half the limit
    // it does not. 0.05 s: from the finite steady state (D5.24) the chatter takes longer to
    // build up than from the linear one (3.5 touchdowns per passage over 0.05 s, 1.5 over the
    // first 0.01 s).
    let dir = TempDir::new();
    let scenario = dir.write(
        "slow.toml",
        "name = \"slow\"\nduration = 0.05\n[rig]\nspeed = 2.0\nload = 10.0\nslip_angle_deg = 0.25\n",
    );
    let out = dir.0.join("slow.csv");
    let args = |dt: &str| {
        let mut c = tyre();
        c.args(["simulate", "--scenario"])
            .arg(&scenario)
            .args(["--nodes", "4096", "--damping", "240", "--dt", dt, "--out"])
            .arg(&out);
        c
    };
    let text = stdout_of(&mut args("1.746e-5"));
    let line = text
        .lines()
        .find(|l| l.starts_with("WARNING (run slow)"))
        .unwrap_or_else(|| panic!("no warning: {text}"));
    assert!(
        line.contains("touchdowns per node passage beyond the patch's growth")
            && line.contains("reduce the time step"),
        "{line}"
    );
    let v = json_of(args("1.746e-5").arg("--json"));
    let run = &v["runs"][0];
    assert_eq!(run["warnings"].as_array().unwrap().len(), 1);
    let per_passage =
        run["events"]["touchdowns"].as_f64().unwrap() / run["node_passages"].as_f64().unwrap();
    // A clean run lands one node per passage; the warning fires above 1.5 (net of the patch's
    // growth): this run chatters well beyond it.
    assert!(per_passage > 2.5, "{per_passage}");
    let clean = json_of(args("1.09e-5").arg("--json"));
    assert!(clean["runs"][0]["warnings"].as_array().unwrap().is_empty());
}
