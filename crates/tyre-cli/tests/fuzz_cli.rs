//! Property test over hostile command lines, tyre files and scenario files (issue 15): the
//! real binary, under a time limit, for random subcommands × flags × values (negative, zero,
//! NaN, ±inf, 1e±300, huge counts), output paths (wrong or upper-case extensions, missing or
//! unwritable folders) and files with one hostile value. Every run must
//! * not panic (status 101) nor die of a signal,
//! * end within [`TIME_LIMIT`],
//! * with status 0, print and write no non-finite and no 25-digit number,
//! * with status 2, name in its message one of the flags or file keys it was given.
//!
//! Fixed seed; [`CASES`] cases keep it under about a minute on two cores. Not covered yet:
//! simulation lengths whose work is unbounded (`--duration 1e9`, `--dt 1e-12`, `nodes =
//! 65536`): the scenario's work estimate (R4a) is the library's and is being added there.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use common::TempDir;

/// Longest a run may take (debug build, two shared cores).
const TIME_LIMIT: Duration = Duration::from_secs(20);

/// Cases per property.
const CASES: u32 = 128;

/// Values no flag should turn into a panic, a hang or nonsense.
const HOSTILE: &[&str] = &[
    "-1", "0", "-0", "nan", "NaN", "inf", "-inf", "1e300", "-1e300", "1e-300", "-1e-4", "1e9",
    "abc", "",
];

/// Valid values (so that a hostile one is not always hidden behind another).
const PLAIN: &[&str] = &["300", "1", "0.5", "10", "2"];

/// A run: the arguments, the flags (or keys) with hostile values, the files to scan.
#[derive(Debug, Clone)]
struct Case {
    args: Vec<String>,
    named: Vec<String>,
}

fn value() -> impl Strategy<Value = (String, bool)> + Clone {
    prop_oneof![
        3 => proptest::sample::select(HOSTILE).prop_map(|v| (v.to_string(), true)),
        2 => proptest::sample::select(PLAIN).prop_map(|v| (v.to_string(), false)),
    ]
}

/// `--flag VALUE` for some of `flags`.
fn flags(
    flags: &'static [&'static str],
) -> impl Strategy<Value = Vec<(String, String, bool)>> + Clone {
    proptest::collection::vec((proptest::sample::select(flags), value()), 0..3).prop_map(|v| {
        v.into_iter()
            .map(|(f, (x, hostile))| (f.to_string(), x, hostile))
            .collect()
    })
}

/// An output path: good, upper case, wrong extension, no extension, missing folder, or a
/// regular file as its folder (`FILE` is replaced by the case's folder).
fn out_path(ext: &'static str) -> impl Strategy<Value = (String, bool)> {
    prop_oneof![
        Just((format!("FILE/out.{ext}"), false)),
        Just((format!("FILE/out.{}", ext.to_uppercase()), false)),
        Just(("FILE/out.txt".to_string(), true)),
        Just(("FILE/out".to_string(), true)),
        Just((format!("/nonexistent/dir/out.{ext}"), true)),
        Just((format!("FILE/plain.toml/out.{ext}"), true)),
    ]
}

fn command_line() -> impl Strategy<Value = Case> {
    let steady = flags(&[
        "--load",
        "--slip-angle-deg",
        "--speed",
        "--longitudinal-force",
        "--path-radius",
    ]);
    let sim = flags(&["--damping", "--output-interval", "--snapshots"]);
    let short = proptest::sample::select(&["--dt", "--duration"][..]);
    let short_value =
        proptest::sample::select(&["-1", "0", "nan", "inf", "-1e-4", "1e300", "abc"][..]);
    prop_oneof![
        (steady.clone(), any::<bool>()).prop_map(|(f, json)| {
            let mut c = case(&["steady"], &f, Some("--load"));
            if json {
                c.args.push("--json".into());
            }
            c
        }),
        (
            steady.clone(),
            proptest::sample::select(&["--load", "--slip-angle-deg", "--speed"][..]),
            proptest::sample::select(
                &[
                    "0:2:1",
                    "-95:95:5",
                    "1e300:1e300:1",
                    "0:1:1e-300",
                    "10:-10:1",
                    "nan:1:1",
                    "0:1:0"
                ][..]
            ),
            out_path("csv")
        )
            .prop_map(|(f, swept, range, (out, bad_out))| {
                let f: Vec<_> = f.into_iter().filter(|(k, _, _)| k != swept).collect();
                let mut c = case(&["sweep"], &f, Some("--load"));
                if swept == "--load" {
                    c.args.retain(|a| a != "--load" && a != "300");
                }
                c.args.extend([swept.to_string(), range.to_string()]);
                c.named.push(swept.to_string());
                push_out(&mut c, "--out", out, bad_out);
                c
            }),
        proptest::collection::vec(value(), 1..4).prop_map(|v| {
            let list: Vec<String> = v.iter().map(|(x, _)| x.clone()).collect();
            let mut c = Case {
                args: vec!["characteristics".into(), "--loads".into(), list.join(",")],
                named: vec![],
            };
            if v.iter().any(|(_, h)| *h) {
                c.named.push("--loads".into());
            }
            c
        }),
        (
            steady.clone(),
            value(),
            proptest::sample::select(&["12,5", "3,3", "0,0", "4000000,5", "-1,3", "7,4"][..]),
            out_path("vtu")
        )
            .prop_map(|(f, (scale, hostile), res, (out, bad_out))| {
                let mut c = case(&["shape"], &f, Some("--load"));
                c.args
                    .extend(["--scale".into(), scale, "--resolution".into(), res.into()]);
                if hostile {
                    c.named.push("--scale".into());
                }
                c.named.push("--resolution".into());
                push_out(&mut c, "--out", out, bad_out);
                c
            }),
        (
            steady,
            proptest::sample::select(
                &["load", "tread-shape", "contact-top-view", "lateral-force"][..]
            ),
            out_path("svg")
        )
            .prop_map(|(f, kind, (out, bad_out))| {
                let f: Vec<_> = f
                    .into_iter()
                    .filter(|(k, _, _)| k != "--path-radius")
                    .collect();
                let mut c = case(&["plot", kind], &f, None);
                push_out(&mut c, "--out", out, bad_out);
                c
            }),
        (sim, short, short_value, out_path("csv")).prop_map(|(f, flag, v, (out, bad_out))| {
            let mut c = case(
                &[
                    "simulate",
                    "--scenario",
                    "slip-step",
                    "--nodes",
                    "16",
                    "--duration",
                    "0.02",
                ],
                &f,
                None,
            );
            c.args.extend([flag.to_string(), v.to_string()]);
            c.named.push(flag.to_string());
            push_out(&mut c, "--out", out, bad_out);
            c
        }),
        out_path("html").prop_map(|(out, bad_out)| {
            let mut c = Case {
                args: vec!["report".into()],
                named: vec![],
            };
            push_out(&mut c, "--html", out, bad_out);
            c
        }),
    ]
}

/// The case of `head` with `flags`; `required` (with a plain value) unless given.
fn case(head: &[&str], flags: &[(String, String, bool)], required: Option<&str>) -> Case {
    let mut c = Case {
        args: head.iter().map(|s| s.to_string()).collect(),
        named: vec![],
    };
    let mut seen = Vec::new();
    for (f, v, hostile) in flags {
        if seen.contains(f) {
            continue;
        }
        seen.push(f.clone());
        c.args.extend([f.clone(), v.clone()]);
        // A plain value may be out of range too (`--slip-angle-deg 300`).
        let _ = hostile;
        c.named.push(f.clone());
    }
    if let Some(r) = required {
        if !seen.iter().any(|f| f == r) {
            c.args.extend([r.to_string(), "300".to_string()]);
        }
    }
    c
}

fn push_out(c: &mut Case, flag: &str, out: String, bad: bool) {
    c.args.extend([flag.to_string(), out]);
    if bad {
        c.named.push(flag.to_string());
    }
}

/// The cheap commands a hostile tyre file is given to.
const TYRE_COMMANDS: &[&[&str]] = &[
    &["coeffs"],
    &["coeffs", "--json"],
    &["steady", "--load", "300"],
    &["characteristics", "--loads", "300"],
];

/// A tyre file with one hostile value, given to a cheap command.
fn tyre_file() -> impl Strategy<Value = (String, &'static str, &'static [&'static str])> {
    let keys = proptest::sample::select(
        &[
            ("geometry", "a"),
            ("geometry", "b"),
            ("geometry", "psi0_deg"),
            ("inflation", "pressure"),
            ("mass", "wheel_mass"),
            ("mass", "tread_density"),
            ("load", "nominal"),
            ("load", "maximum"),
        ][..],
    );
    let values = proptest::sample::select(
        &[
            "-1", "0", "nan", "inf", "-inf", "1e300", "1e-300", "1e100", "0.05", "\"x\"",
        ][..],
    );
    let commands = proptest::sample::select(TYRE_COMMANDS);
    (keys, values, commands).prop_map(|((table, key), v, cmd)| {
        let mut text = String::from("name = \"fuzz\"\n");
        for (t, body) in [
            (
                "geometry",
                vec![("a", "0.2285"), ("b", "0.085"), ("psi0_deg", "116.6")],
            ),
            ("inflation", vec![("pressure", "2.2e5")]),
            (
                "mass",
                vec![
                    ("tread_density", "2.0"),
                    ("wheel_mass", "20.0"),
                    ("inertia_axle", "0.9"),
                    ("inertia_vertical", "0.5"),
                ],
            ),
            ("load", vec![("nominal", "4000.0"), ("maximum", "6031.0")]),
        ] {
            text.push_str(&format!("[{t}]\n"));
            for (k, x) in body {
                let x = if t == table && k == key { v } else { x };
                text.push_str(&format!("{k} = {x}\n"));
            }
        }
        (text, key, cmd)
    })
}

/// A scenario file with one hostile value.
fn scenario_file() -> impl Strategy<Value = (String, &'static str)> {
    let keys = proptest::sample::select(
        &["duration", "nodes", "dt", "speed", "load", "slip_angle_deg"][..],
    );
    let values = proptest::sample::select(
        &[
            "-1", "0", "nan", "inf", "1e300", "-1e300", "1e-300", "\"x\"", "7",
        ][..],
    );
    (keys, values).prop_map(|(key, v)| {
        // A tiny dt is unbounded work: the scenario's work estimate (R4a) is the library's.
        let v = if key == "dt" && v == "1e-300" { "1e300" } else { v };
        let pick = |k: &str, x: &'static str| if k == key { v } else { x };
        let text = format!(
            "name = \"fuzz\"\nduration = {}\n[numerics]\nnodes = {}\ndt = {}\n[rig]\nspeed = {}\nload = {}\nslip_angle_deg = {}\n",
            pick("duration", "0.02"),
            pick("nodes", "16"),
            pick("dt", "2e-4"),
            pick("speed", "2.0"),
            pick("load", "300.0"),
            pick("slip_angle_deg", "1.0"),
        );
        (text, key)
    })
}

/// Runs `tyre args` in `dir` (`FILE` in an argument is replaced by `dir`) under
/// [`TIME_LIMIT`] and checks the properties; `names` are what a status-2 message may name.
fn check(dir: &TempDir, args: &[String], names: &[String]) -> Result<(), TestCaseError> {
    std::fs::write(dir.0.join("plain.toml"), "x = 1\n").unwrap();
    let folder = dir.0.to_str().unwrap();
    let args: Vec<String> = args.iter().map(|a| a.replace("FILE", folder)).collect();
    let stdout = dir.0.join("stdout.txt");
    let stderr = dir.0.join("stderr.txt");
    let mut child = Command::new(env!("CARGO_BIN_EXE_tyre"))
        .args(&args)
        .current_dir(&dir.0)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&stdout).unwrap())
        .stderr(std::fs::File::create(&stderr).unwrap())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > TIME_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(TestCaseError::fail(format!(
                "{args:?}: still running after {TIME_LIMIT:?}"
            )));
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let err = std::fs::read_to_string(&stderr).unwrap_or_default();
    let Some(code) = status.code() else {
        return Err(TestCaseError::fail(format!(
            "{args:?}: killed by a signal: {status:?}\n{err}"
        )));
    };
    prop_assert_ne!(code, 101, "{:?} panicked:\n{}", args, err);
    prop_assert!(!err.contains("panicked"), "{:?} panicked:\n{}", args, err);
    if code == 0 {
        for entry in walk(&dir.0) {
            if entry.ends_with("stderr.txt")
                || entry.ends_with("plain.toml")
                || entry.ends_with("fuzz.toml")
            {
                continue;
            }
            let Ok(text) = std::fs::read_to_string(&entry) else {
                continue; // binary (PNG, GLB)
            };
            if let Some(bad) = nonsense(&without_scripts(&text)) {
                return Err(TestCaseError::fail(format!(
                    "{args:?}: status 0 but {} holds `{bad}`",
                    entry.display()
                )));
            }
        }
    }
    if code == 2 {
        let stems: Vec<String> = names.iter().map(|n| stem(n)).collect();
        prop_assert!(
            stems.iter().any(|s| err.contains(s.as_str())),
            "{:?}: status 2 but the message names none of {:?}:\n{}",
            args,
            names,
            err
        );
    }
    Ok(())
}

/// What a message names for a flag or key: `--slip-angle-deg` → `slip-angle`.
fn stem(name: &str) -> String {
    name.trim_start_matches("--")
        .trim_end_matches("-deg")
        .to_string()
}

fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut files = Vec::new();
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let p = e.path();
        if p.is_dir() {
            files.extend(walk(&p));
        } else {
            files.push(p);
        }
    }
    files
}

/// `text` without its `<script>` elements (the report page's vendored JavaScript spells
/// `NaN` as code, not as a result).
fn without_scripts(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find("<script") {
        out.push_str(&rest[..start]);
        match rest[start..].find("</script>") {
            Some(end) => rest = &rest[start + end + "</script>".len()..],
            None => return out,
        }
    }
    out.push_str(rest);
    out
}

/// The first non-finite word (`NaN`, `inf`, `-inf`, `undefined`) or 25-digit number of `text`.
fn nonsense(text: &str) -> Option<String> {
    let mut digits = 0;
    for c in text.chars() {
        digits = if c.is_ascii_digit() { digits + 1 } else { 0 };
        if digits >= 25 {
            return Some("a number of 25 or more digits".into());
        }
    }
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '-' || c == '_'))
        .find(|w| {
            matches!(
                *w,
                "NaN" | "nan" | "inf" | "-inf" | "Infinity" | "-Infinity"
            )
        })
        .map(str::to_string)
}

fn runner() -> TestRunner {
    TestRunner::new_with_rng(
        Config {
            cases: CASES,
            failure_persistence: None,
            // A failing case is reported as found: shrinking would rerun time-outs.
            max_shrink_iters: 0,
            ..Config::default()
        },
        TestRng::from_seed(RngAlgorithm::ChaCha, &[15; 32]),
    )
}

#[test]
fn hostile_command_lines_neither_panic_nor_hang_nor_answer_nonsense() {
    runner()
        .run(&command_line(), |c| {
            let dir = TempDir::new();
            check(&dir, &c.args, &c.named)
        })
        .unwrap();
}

#[test]
fn hostile_tyre_and_scenario_files_neither_panic_nor_hang_nor_answer_nonsense() {
    runner()
        .run(
            &(tyre_file(), scenario_file(), any::<bool>()),
            |((tyre, key, cmd), (scenario, skey), which)| {
                let dir = TempDir::new();
                if which {
                    let path = dir.write("fuzz.toml", &tyre);
                    let mut args: Vec<String> = cmd.iter().map(|s| s.to_string()).collect();
                    args.extend(["--tyre".into(), path.to_str().unwrap().into()]);
                    check(&dir, &args, &[key.to_string(), "fuzz.toml".into()])
                } else {
                    let path = dir.write("fuzz.toml", &scenario);
                    let args = vec![
                        "simulate".into(),
                        "--scenario".into(),
                        path.to_str().unwrap().into(),
                    ];
                    check(&dir, &args, &[skey.to_string(), "fuzz.toml".into()])
                }
            },
        )
        .unwrap();
}
