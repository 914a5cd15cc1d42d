//! The pictures and the 3D time series of a simulation, end to end: `tyre plot history`,
//! `tyre plot response` and `tyre simulate --pvd`. Every file is read back with an independent
//! reader — roxmltree for the SVGs and the `.pvd` collection, png for the PNG, vtkio's own XML
//! parser for every `.vtu` frame — and compared with what the other commands print for the
//! same inputs: the time histories of `tyre simulate --out` (the same deterministic run), the
//! steady state of `tyre steady --json` (the dashed reference), `tyre coeffs --json` (the
//! relaxation length of the models).
//!
//! Runs are short (N = 64, `--duration` overrides, coarse meshes), so the file takes a few
//! seconds.

mod common;

use std::path::{Path, PathBuf};

use common::{
    json_of, parse_svg, point_array, stderr_of_failure, stdout_of, tyre, Csv, Line, Png, TempDir,
    C0, C1, C2, R,
};
use vtkio::model::{DataSet, Vtk};

/// The relaxation model's grey, as SVG writes it (the series colours are `common::C0`…).
const GREY: &str = "#5A5A5A";

// ---- Helpers ------------------------------------------------------------------------------

/// Least-squares `px = a + b·value` of points against values; returns `(a, b)` and the largest
/// residual (px).
fn fit(values: &[f64], px: &[f64]) -> ((f64, f64), f64) {
    let n = values.len() as f64;
    let (mv, mp) = (values.iter().sum::<f64>() / n, px.iter().sum::<f64>() / n);
    let (mut svv, mut svp) = (0.0, 0.0);
    for (v, p) in values.iter().zip(px) {
        svv += (v - mv) * (v - mv);
        svp += (v - mv) * (p - mp);
    }
    let b = svp / svv;
    let a = mp - b * mv;
    let worst = values
        .iter()
        .zip(px)
        .map(|(v, p)| (a + b * v - p).abs())
        .fold(0.0, f64::max);
    ((a, b), worst)
}

/// Runs `tyre ARGS` and asserts success; returns standard output.
fn run(args: &[&str]) -> String {
    stdout_of(tyre().args(args))
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A sine steer at 2 m/s and 300 N (as the built-in `sine-steer`) over the path wavelengths
/// 2, 1, 0.5 m (1, 2, 4 Hz): three runs of 2 s, two whole periods of the slowest in the last
/// half.
const SINE: &str = r#"
name = "short-sine"
description = "sine steer at 2 m/s, three wavelengths"
duration = 2.0
[numerics]
nodes = 64
[rig]
speed = 2.0
load = 300.0
slip_angle_deg = { amplitude_deg = 1.0, wavelength_m = [2.0, 1.0, 0.5] }
"#;

// ---- tyre plot history ----------------------------------------------------------------------

#[test]
fn history_draws_every_run_in_every_panel_with_the_steady_state_dashed() {
    // The slip step at N = 64, cut to 0.15 s (0.28 m of travel after the step). The picture's
    // lines are the time histories `tyre simulate` writes for the same inputs, point for
    // point; the dashed lines are the exact steady state at the final inputs (300 N, ε = 1°,
    // 2 m/s), as `tyre steady` prints it.
    let dir = TempDir::new();
    let flags = [
        "--scenario",
        "slip-step",
        "--nodes",
        "64",
        "--duration",
        "0.15",
        "--output-interval",
        "0.001",
    ];
    let svg_path = dir.0.join("history.svg");
    let mut args = vec!["plot", "history"];
    args.extend(flags);
    args.extend(["--out", path(&svg_path)]);
    run(&args);
    let csv_path = dir.0.join("history.csv");
    let mut args = vec!["simulate"];
    args.extend(flags);
    args.extend(["--out", path(&csv_path)]);
    run(&args);
    let csv = Csv::read(&csv_path);
    let n = csv.rows.len();
    assert!((140..=160).contains(&n), "{n} samples");
    let deg = |v: Vec<f64>| -> Vec<f64> { v.iter().map(|a| a.to_degrees()).collect() };
    let (t, f2, m3) = (
        csv.col_or_nan("time_s"),
        csv.col_or_nan("f2_N"),
        csv.col_or_nan("m3_Nm"),
    );
    let (a1, a2) = (
        deg(csv.col_or_nan("alpha1_rad")),
        deg(csv.col_or_nan("alpha2_rad")),
    );
    assert!(
        a1.iter().chain(&a2).all(|a| a.is_finite()),
        "contact throughout"
    );

    let svg = parse_svg(&svg_path);
    // One run: F2, M3, α1 and α2, each one polyline through every sample, in panel order.
    let lines = svg.long_lines(C0, n);
    assert_eq!(
        lines.len(),
        4,
        "{:?}",
        lines.iter().map(|l| l.points.len()).collect::<Vec<_>>()
    );
    assert!(lines.iter().all(|l| l.points.len() == n));
    assert!(
        svg.long_lines(C1, 10).is_empty(),
        "a single run, a single colour"
    );
    let third = f64::from(svg.height) / 3.0;
    let panel_of =
        |l: &Line| (l.points.iter().map(|p| p.1).sum::<f64>() / n as f64 / third) as usize;
    assert_eq!(
        lines.iter().map(|l| panel_of(l)).collect::<Vec<_>>(),
        [0, 1, 2, 2]
    );

    // Every point is the sample mapped linearly: x by time, y by the value (to the pixel).
    let xs: Vec<f64> = lines[0].points.iter().map(|p| p.0).collect();
    let (_, worst) = fit(&t, &xs);
    assert!(worst <= 1.0, "time axis: {worst} px");
    let y_of = |l: &Line| l.points.iter().map(|p| p.1).collect::<Vec<f64>>();
    let (f2_map, worst) = fit(&f2, &y_of(lines[0]));
    assert!(worst <= 1.0 && f2_map.1 < 0.0, "F2: {worst} px");
    let (m3_map, worst) = fit(&m3, &y_of(lines[1]));
    assert!(worst <= 1.0, "M3: {worst} px");
    // α1 (front, negative) is the lower line of the edge panel, α2 above it: one map for both.
    let (front, rear) = if y_of(lines[2])[n - 1] > y_of(lines[3])[n - 1] {
        (lines[2], lines[3])
    } else {
        (lines[3], lines[2])
    };
    let alphas: Vec<f64> = a1.iter().chain(&a2).copied().collect();
    let edge_px: Vec<f64> = y_of(front).into_iter().chain(y_of(rear)).collect();
    let (edge_map, worst) = fit(&alphas, &edge_px);
    assert!(worst <= 1.0, "edges: {worst} px");

    // The dashed steady state: one horizontal line across each panel (two in the edge panel),
    // at the values of the exact steady state at the final inputs.
    let steady = json_of(tyre().args([
        "steady",
        "--load",
        "300",
        "--slip-angle-deg",
        "1",
        "--speed",
        "2",
        "--json",
    ]));
    let value = |k: &str| steady[k].as_f64().unwrap();
    let refs = svg.horizontal_dashes(C0, 10);
    assert_eq!(refs.len(), 4, "{refs:?}");
    let width = xs[n - 1] - xs[0];
    for (y, dashes, span) in &refs {
        assert!(
            *span > 0.95 * width,
            "a dashed line across the panel: {span} of {width} px ({dashes} dashes)"
        );
        assert!(*y > 0.0 && *y < f64::from(svg.height));
    }
    let at = |map: (f64, f64), v: f64| map.0 + map.1 * v;
    let expected = [
        ("F2", at(f2_map, value("F2"))),
        ("M3", at(m3_map, value("M3"))),
        ("alpha1", at(edge_map, value("alpha1").to_degrees())),
        ("alpha2", at(edge_map, value("alpha2").to_degrees())),
    ];
    for (name, px) in expected {
        assert!(
            refs.iter().any(|r| (r.0 - px).abs() <= 1.5),
            "{name}: no dashed line at y = {px} px in {refs:?}"
        );
    }
    // The simulation settles near it: F2 over the last 40 ms within 25 % (the node-passage
    // ripple and the discretisation error at N = 64).
    let late: Vec<f64> = t
        .iter()
        .zip(&f2)
        .filter(|(t, _)| **t > 0.11)
        .map(|p| *p.1)
        .collect();
    let mean = late.iter().sum::<f64>() / late.len() as f64;
    assert!(
        (mean / value("F2") - 1.0).abs() < 0.25,
        "{mean} vs {}",
        value("F2")
    );

    for text in [
        "slip-step",
        "slip-step: steady state",
        "F₂ (N)",
        "M₃ (N·m)",
        "α₁, α₂ (deg)",
    ] {
        assert_eq!(svg.count_text(text), 1, "{text}");
    }
    assert_eq!(svg.count_text("time t (s)"), 3);
    assert!(svg
        .text_starting("passenger: simulation `slip-step`, N = 64")
        .is_some());
    assert!(svg
        .text_starting("solid: simulation; dashed: steady state")
        .is_some());
}

#[test]
fn history_of_several_runs_and_as_png() {
    // Three sine runs: three colours, four lines each, no steady reference (the steer never
    // settles).
    let dir = TempDir::new();
    let scenario = dir.write("sine.toml", SINE);
    let svg_path = dir.0.join("sine.svg");
    run(&[
        "plot",
        "history",
        "--scenario",
        path(&scenario),
        "--out",
        path(&svg_path),
    ]);
    let svg = parse_svg(&svg_path);
    let n = svg.long_lines(C0, 100)[0].points.len();
    for c in [C0, C1, C2] {
        let lines = svg.long_lines(c, 100);
        assert_eq!(lines.len(), 4, "{c}");
        assert!(lines.iter().all(|l| l.points.len() == n), "{c}");
        assert!(
            svg.horizontal_dashes(c, 10).is_empty(),
            "{c}: no steady reference"
        );
    }
    for label in ["lambda=2m", "lambda=1m", "lambda=0.5m"] {
        assert_eq!(svg.count_text(label), 1, "{label}");
    }
    assert!(svg
        .text_starting("forces and moments applied to the disc")
        .is_some());

    // PNG: the embedded font's title, and the run's colour in each of the three panels.
    let png_path = dir.0.join("step.png");
    run(&[
        "plot",
        "history",
        "--scenario",
        "slip-step",
        "--nodes",
        "64",
        "--duration",
        "0.05",
        "--out",
        path(&png_path),
    ]);
    let png = Png::read(&png_path);
    assert_eq!((png.width, png.height), (900, 1050));
    let count =
        |y0: u32, y1: u32, f: &dyn Fn([u8; 3]) -> bool| png.count((0, png.width), (y0, y1), f);
    assert!(count(0, 24, &|p| p.iter().all(|&c| c < 128)) > 100, "title");
    for k in 0..3 {
        let n = count(k * 350, (k + 1) * 350, &|p| p == [0, 114, 178]);
        assert!(n > 300, "panel {k}: {n} pixels of the run");
    }
}

// ---- tyre plot response ---------------------------------------------------------------------

#[test]
fn response_has_a_marker_per_run_and_both_models() {
    let dir = TempDir::new();
    let scenario = dir.write("sine.toml", SINE);
    let svg_path = dir.0.join("response.svg");
    run(&[
        "plot",
        "response",
        "--scenario",
        path(&scenario),
        "--out",
        path(&svg_path),
    ]);
    let csv_path = dir.0.join("sine.csv");
    run(&[
        "simulate",
        "--scenario",
        path(&scenario),
        "--out",
        path(&csv_path),
    ]);
    let resp = Csv::read(&dir.0.join("sine-response.csv"));
    assert_eq!(resp.col_or_nan("frequency_hz"), [1.0, 2.0, 4.0]);
    let svg = parse_svg(&svg_path);

    // A marker on each of the three runs in each panel (gain above, phase below) and one in
    // the legend; one line joins each panel's markers.
    let half = f64::from(svg.height) / 2.0;
    let markers: Vec<(f64, f64)> = svg
        .circles
        .iter()
        .filter(|c| c.0 == C0)
        .map(|c| (c.1, c.2))
        .collect();
    assert_eq!(markers.len(), 2 * 3 + 1, "{markers:?}");
    let joined = svg.long_lines(C0, 3);
    assert_eq!(joined.len(), 2);
    for (p, line) in joined.iter().enumerate() {
        assert_eq!(line.points.len(), 3);
        assert!(line.points.iter().all(|q| ((q.1 / half) as usize) == p));
        // Frequency grows to the right; each marker sits on the line's vertex.
        assert!(line.points.windows(2).all(|w| w[1].0 > w[0].0));
        for q in &line.points {
            assert!(markers
                .iter()
                .any(|m| (m.0 - q.0).abs() <= 1.0 && (m.1 - q.1).abs() <= 1.0));
        }
    }
    // The phase markers in the order of the fitted phases (F2 lags more at higher f: lower).
    let phase = resp.col_or_nan("phase_deg");
    assert!(
        phase.windows(2).all(|w| w[1] < w[0]) && phase[0] < 0.0,
        "{phase:?}"
    );
    assert!(joined[1].points.windows(2).all(|w| w[1].1 > w[0].1));
    // The gain markers are the fitted gain ratios mapped linearly (to the pixel).
    let gain = resp.col_or_nan("gain_ratio");
    let ys: Vec<f64> = joined[0].points.iter().map(|q| q.1).collect();
    let (map, worst) = fit(&gain, &ys);
    assert!(worst <= 1.0 && map.1 < 0.0, "{worst} px, {map:?}");

    // The models, dashed in both panels: the first-order relaxation (grey) and the stretched
    // string (the next colour after the run's).
    for (stroke, name) in [(GREY, "relaxation"), (C1, "string")] {
        for p in 0..2 {
            let n = svg.dashes_in(stroke, (p as f64 * half, (p as f64 + 1.0) * half));
            assert!(n > 30, "{name}, panel {p}: {n} dashes");
        }
    }
    // Their legends name σ_F = σ + a and σ, a: σ from `tyre coeffs`, a the steady contact
    // half-length at 300 N from `tyre steady` (the fits' mean load is 300 N to the ripple; a
    // does not depend on the speed, D3.14).
    let coeffs = json_of(tyre().args(["coeffs", "--json"]));
    let sigma = coeffs["derived"]["relaxation_length_m"].as_f64().unwrap();
    let steady = json_of(tyre().args(["steady", "--load", "300", "--json"]));
    let a = 0.5 * steady["contact_length_m"].as_f64().unwrap();
    let number_after = |text: &str, key: &str| -> f64 {
        let rest = &text[text.find(key).unwrap() + key.len()..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    let relax = svg.text_starting("first-order relaxation, σ_F = ").unwrap();
    let sigma_f = number_after(relax, "σ_F = ");
    assert!(
        (sigma_f / (1e3 * (sigma + a)) - 1.0).abs() < 2e-3,
        "{relax}"
    );
    assert!(relax.ends_with("c = 2 m/s"), "{relax}");
    let string = svg.text_starting("stretched string, σ = ").unwrap();
    assert!(
        (number_after(string, "σ = ") / (1e3 * sigma) - 1.0).abs() < 1e-3,
        "{string}"
    );
    assert!(
        (number_after(string, "a = ") / (1e3 * a) - 1.0).abs() < 2e-3,
        "{string}"
    );
    assert!(svg.text_starting("simulation, N = 64").is_some());
    assert_eq!(svg.count_text("|F₂/ε| / C_Fα (1)"), 1);
    assert_eq!(svg.count_text("phase of F₂/ε (deg)"), 1);
    assert_eq!(svg.count_text("steer frequency f (Hz)"), 2);
}

// ---- tyre simulate --pvd ------------------------------------------------------------------

/// The `DataSet`s of a `.pvd`: (time step, file relative to the collection).
fn collection(pvd: &Path) -> Vec<(f64, PathBuf)> {
    let text = std::fs::read_to_string(pvd).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("the .pvd is well-formed XML");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "VTKFile");
    assert_eq!(root.attribute("type"), Some("Collection"));
    doc.descendants()
        .filter(|n| n.has_tag_name("DataSet"))
        .map(|n| {
            let file = n.attribute("file").unwrap();
            assert!(Path::new(file).is_relative(), "{file}");
            (
                n.attribute("timestep").unwrap().parse().unwrap(),
                pvd.parent().unwrap().join(file),
            )
        })
        .collect()
}

#[test]
fn pvd_series_holds_the_deformed_tyre_at_every_snapshot_in_the_world() {
    // Curve entry at N = 64 for 0.3 s (3 m: straight, clothoid, circle), snapshots every
    // 50 ms, a 36 × 5 mesh at true scale.
    let dir = TempDir::new();
    let (csv, pvd) = (dir.0.join("run.csv"), dir.0.join("run.pvd"));
    let out = run(&[
        "simulate",
        "--scenario",
        "curve-entry",
        "--nodes",
        "64",
        "--duration",
        "0.3",
        "--snapshots",
        "0.05",
        "--scale",
        "1",
        "--resolution",
        "36,5",
        "--pvd",
        path(&pvd),
        "--out",
        path(&csv),
    ]);
    assert!(out.contains(&format!("wrote {}", pvd.display())), "{out}");
    assert!(out.contains("displacements drawn × 1"), "{out}");
    let (n_phi, n_psi) = (36, 5);
    let n = n_phi * n_psi;

    // Frames: one per snapshot of FILE-tread.csv, at its times exactly.
    let tread = Csv::read(&dir.0.join("run-tread.csv"));
    let mut snap_times = tread.col_or_nan("time_s");
    snap_times.dedup();
    assert_eq!(snap_times.len(), 7, "{snap_times:?}");
    let sets = collection(&pvd);
    assert_eq!(sets.len(), snap_times.len());
    for ((t, file), ts) in sets.iter().zip(&snap_times) {
        assert_eq!(t, ts);
        assert!(file.starts_with(dir.0.join("run")), "{}", file.display());
    }

    let hist = Csv::read(&csv);
    let (time, x1, x2, yaw) = (
        hist.col_or_nan("time_s"),
        hist.col_or_nan("x1_m"),
        hist.col_or_nan("x2_m"),
        hist.col_or_nan("yaw_rad"),
    );
    let mut centres = Vec::new();
    for (t, file) in &sets {
        let vtk = Vtk::import(file).expect("vtkio parses the frame");
        let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
            panic!("not an unstructured grid");
        };
        let piece = pieces[0].load_piece_data(None).unwrap();
        let points: Vec<f64> = piece.points.cast_into().unwrap();
        assert_eq!(points.len(), 3 * n, "t = {t}");
        assert_eq!(piece.cells.types.len(), 2 * n_phi * (n_psi - 1));
        let undeformed = point_array(&piece.data.point, "undeformed").1;
        let contact = point_array(&piece.data.point, "in_contact").1;
        assert_eq!((undeformed.len(), contact.len()), (3 * n, n));

        // The hub of the time histories at this instant (a row every step: exact).
        let k = time
            .iter()
            .position(|s| s == t)
            .expect("a sample at the snapshot");
        let hub = [x1[k], x2[k]];
        // Translation: the box of the deformed tyre is centred on the hub (the deformation
        // shifts it by millimetres).
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for p in points.chunks(3) {
            for c in 0..3 {
                lo[c] = lo[c].min(p[c]);
                hi[c] = hi[c].max(p[c]);
            }
        }
        for c in 0..2 {
            assert!(
                (0.5 * (lo[c] + hi[c]) - hub[c]).abs() < 0.03,
                "t = {t}: {lo:?} {hi:?} vs {hub:?}"
            );
        }
        assert!(
            lo[2] > -0.01 && (hi[2] - 2.0 * R).abs() < 0.01,
            "t = {t}: z {lo:?} {hi:?}"
        );
        centres.push(hub);
        // Yaw: the undeformed tyre turned back by −β about the hub is the tyre of the mesh
        // frame — a torus 2r long (x) and symmetric about its mid-plane y = 0.
        let (s, c) = yaw[k].sin_cos();
        let local: Vec<[f64; 2]> = undeformed
            .chunks(3)
            .map(|p| {
                let (dx, dy) = (p[0] - hub[0], p[1] - hub[1]);
                [c * dx + s * dy, -s * dx + c * dy]
            })
            .collect();
        let x_ext = local.iter().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max)
            - local.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
        assert!((x_ext - 2.0 * R).abs() < 1e-9, "t = {t}: {x_ext}");
        let y_mid = local.iter().map(|p| p[1]).sum::<f64>() / n as f64;
        assert!(y_mid.abs() < 1e-9, "t = {t}: {y_mid}");

        // The contact: whole columns, a short arc, under the hub; its tread-line points on
        // the ground (true scale), to the interpolation between the stuck nodes.
        let in_contact: Vec<usize> = (0..n).filter(|&i| contact[i] == 1.0).collect();
        assert!(
            !in_contact.is_empty() && in_contact.len() % n_psi == 0,
            "t = {t}"
        );
        assert!(
            in_contact.len() <= 3 * n_psi,
            "t = {t}: {}",
            in_contact.len()
        );
        for &i in in_contact.iter().filter(|&&i| i % n_psi == n_psi / 2) {
            let p = &points[3 * i..3 * i + 3];
            assert!(p[2].abs() < 3e-3, "t = {t}: contact point at z = {}", p[2]);
            assert!((p[0] - hub[0]).hypot(p[1] - hub[1]) < 0.1, "t = {t}: {p:?}");
        }
    }
    // The wheel travels 3 m and turns into the curve (the path bends towards +x2).
    assert!(
        (centres[6][0] - centres[0][0] - 3.0).abs() < 0.01,
        "{centres:?}"
    );
    assert!(centres[6][1] > centres[0][1] + 0.01, "{centres:?}");
    assert!(yaw[yaw.len() - 1] > 0.04, "{}", yaw[yaw.len() - 1]);
}

#[test]
fn pvd_frames_default_to_fifty_and_several_runs_get_one_collection_each() {
    let dir = TempDir::new();
    let pvd = dir.0.join("c.pvd");
    let out = run(&[
        "simulate",
        "--scenario",
        "constant",
        "--nodes",
        "64",
        "--duration",
        "0.02",
        "--resolution",
        "12,3",
        "--pvd",
        path(&pvd),
        "--out",
        path(&dir.0.join("c.csv")),
    ]);
    assert!(out.contains("(default; --scale K to change)"), "{out}");
    let sets = collection(&pvd);
    assert_eq!(sets.len(), 50);
    assert_eq!(sets[0].0, 0.0);
    assert!((sets[49].0 - 0.02).abs() < 1e-12, "{}", sets[49].0);
    assert!(sets.iter().all(|(_, f)| f.is_file()));

    // Three sine runs: FILE-RUN.pvd each (the label's `=` made `_`), the series per run.
    let scenario = dir.write("sine.toml", SINE);
    let pvd = dir.0.join("s.pvd");
    run(&[
        "simulate",
        "--scenario",
        path(&scenario),
        "--snapshots",
        "1",
        "--resolution",
        "12,3",
        "--pvd",
        path(&pvd),
        "--json",
    ]);
    assert!(!pvd.exists());
    for label in ["lambda_2m", "lambda_1m", "lambda_0.5m"] {
        let sets = collection(&dir.0.join(format!("s-{label}.pvd")));
        // At the step ends nearest 0, 1 and 2 s (dt ≈ 2 ms).
        assert_eq!(sets.len(), 3, "{label}");
        for ((t, _), want) in sets.iter().zip([0.0, 1.0, 2.0]) {
            assert!((t - want).abs() < 5e-3, "{label}: {t}");
        }
        assert!(sets.iter().all(|(_, f)| f.is_file()));
    }
}

// ---- Errors ---------------------------------------------------------------------------------

#[test]
fn wrong_inputs_exit_2_with_a_message_and_write_nothing() {
    let dir = TempDir::new();
    let out = dir.0.join("x.svg");
    let cases: [(&[&str], &str); 8] = [
        (
            &["plot", "response", "--scenario", "slip-step"],
            "response needs a sinusoidal steer, and scenario `slip-step` has none",
        ),
        (&["plot", "history"], "--scenario NAME|FILE is required"),
        (
            &[
                "plot",
                "history",
                "--scenario",
                "slip-step",
                "--load",
                "300",
            ],
            "--load cannot be used",
        ),
        (
            &["plot", "load", "--nodes", "64"],
            "--nodes can only be used with the simulation plots",
        ),
        (
            &["plot", "history", "--scenario", "slip-stp"],
            "unknown scenario `slip-stp`",
        ),
        (
            &["plot", "history", "--scenario", "slip-step", "--nodes", "7"],
            "--nodes 7 is not valid",
        ),
        (
            &[
                "plot",
                "history",
                "--scenario",
                "slip-step",
                "--out",
                "h.pdf",
            ],
            ".svg or .png",
        ),
        (
            &[
                "plot",
                "response",
                "--scenario",
                "sine-steer",
                "--duration",
                "1",
            ],
            "--duration 1 s is not valid",
        ),
    ];
    for (args, needle) in cases {
        let mut cmd = tyre();
        cmd.current_dir(&dir.0).args(args);
        if !args.contains(&"--out") {
            cmd.arg("--out").arg(&out);
        }
        let err = stderr_of_failure(&mut cmd, 2);
        assert!(err.contains(needle), "{args:?}: `{needle}` not in {err}");
    }
    assert!(!out.exists());

    let csv = dir.0.join("run.csv");
    let cases: [(&[&str], &str); 4] = [
        (
            &["--pvd", "run.vtu"],
            "--pvd run.vtu: the time series is written as FILE.pvd",
        ),
        (&["--pvd", "run"], "FILE.pvd"),
        (&["--scale", "2"], "--pvd"),
        (
            &["--pvd", "run.pvd", "--resolution", "36,4"],
            "--resolution NPSI = 4 is not valid",
        ),
    ];
    for (extra, needle) in cases {
        let mut cmd = tyre();
        cmd.current_dir(&dir.0)
            .args([
                "simulate",
                "--scenario",
                "constant",
                "--duration",
                "0.01",
                "--out",
            ])
            .arg(&csv)
            .args(extra);
        let err = stderr_of_failure(&mut cmd, 2);
        assert!(err.contains(needle), "{extra:?}: `{needle}` not in {err}");
    }
    let err = stderr_of_failure(
        tyre().current_dir(&dir.0).args([
            "simulate",
            "--scenario",
            "constant",
            "--pvd",
            "run.pvd",
            "--scale",
            "0",
        ]),
        2,
    );
    assert!(err.contains("--scale = 0 is not valid"), "{err}");
    // Rejected before the run: no histories, no frames.
    assert_eq!(std::fs::read_dir(&dir.0).unwrap().count(), 0);
}
