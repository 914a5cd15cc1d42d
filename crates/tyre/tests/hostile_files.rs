//! Hostile tyre and scenario files (issue 15): random keys, values of every kind (ordinary,
//! zero, negative, NaN, ±inf, 1e±300, strings, booleans), missing and duplicate keys.
//!
//! Invariant: reading a file never panics and is fast; it either fails with a message that
//! names a key of the file (in backticks), holds no Rust Debug text and no number of 25 or more
//! digits, or gives a valid object: a tyre whose coefficients (both readings of (1.12)) and
//! derived ratios are finite, a scenario (validated only: no simulation is run). Fixed seed,
//! modest case counts.

use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use tyre::{Reading, Tyre};

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 200,
        rng_seed: RngSeed::Fixed(0x15_1998),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// How long reading one file may take (it takes milliseconds; the bound catches work that
/// grows with a value).
const READ_TIME: Duration = Duration::from_secs(2);

/// A value for a key: mostly the ordinary one, else an extreme or a wrong type.
fn value(ordinary: &'static str) -> impl Strategy<Value = String> {
    prop_oneof![
        6 => Just(ordinary.to_string()),
        1 => prop::sample::select(vec![
            "0", "-1", "-0.0", "nan", "-nan", "inf", "-inf", "1e300", "-1e300", "1e-300",
            "1e-12", "1e12", "65536", "\"text\"", "true", "[]", "{}", "1e400",
        ])
        .prop_map(str::to_string),
        1 => (-300i32..300, -9.0f64..9.0).prop_map(|(e, m)| format!("{m:.3}e{e}")),
    ]
}

/// One `key = value` line per key (`key` dotted with its table), each left out with
/// probability 1/12 and given twice with probability 1/24, plus sometimes an unknown key.
fn file(keys: &'static [(&'static str, &'static str)]) -> impl Strategy<Value = String> {
    let lines: Vec<_> = keys
        .iter()
        .map(|&(key, ordinary)| {
            (value(ordinary), 0u8..24, value(ordinary)).prop_map(move |(v, roll, again)| match roll
            {
                0 | 1 => Vec::new(),
                2 => vec![(key, v), (key, again)],
                _ => vec![(key, v)],
            })
        })
        .collect();
    (
        lines,
        prop::option::weighted(0.1, "[a-z]{1,6}\\.[a-z_]{1,8}"),
    )
        .prop_map(|(lines, unknown)| {
            let mut by_table: Vec<(&str, Vec<String>)> = Vec::new();
            let mut add = |key: &str, v: &str| {
                let (table, leaf) = key.split_once('.').unwrap_or(("", key));
                let line = format!("{leaf} = {v}");
                match by_table.iter_mut().find(|(t, _)| *t == table) {
                    Some((_, l)) => l.push(line),
                    None => by_table.push((table.to_string().leak(), vec![line])),
                }
            };
            for (key, v) in lines.iter().flatten() {
                add(key, v);
            }
            if let Some(u) = &unknown {
                add(u, "1");
            }
            let mut text = String::new();
            for (table, lines) in by_table {
                if !table.is_empty() {
                    text.push_str(&format!("[{table}]\n"));
                }
                for l in lines {
                    text.push_str(&l);
                    text.push('\n');
                }
            }
            text
        })
}

/// The longest run of ASCII digits in `text`.
fn longest_digit_run(text: &str) -> usize {
    text.split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0)
}

/// Whether `text` looks like Rust Debug output: `Name { field: …` or `Some(…`.
fn has_debug_text(text: &str) -> bool {
    let struct_like = text.match_indices(" { ").any(|(i, _)| {
        let word: String = text[..i]
            .chars()
            .rev()
            .take_while(|c| c.is_alphanumeric())
            .collect();
        word.chars().last().is_some_and(char::is_uppercase)
    });
    struct_like || text.contains("Some(") || text.contains("Os {")
}

/// Fails unless `msg` names one of `keys` (or a table of them) in backticks, has no Debug
/// text and no 25-digit number.
fn check_message(msg: &str, keys: &[&str], text: &str) -> Result<(), TestCaseError> {
    let named = keys.iter().any(|k| {
        let table = k.split('.').next().unwrap_or(k);
        let leaf = k.rsplit('.').next().unwrap_or(k);
        [*k, table, leaf]
            .iter()
            .any(|n| msg.contains(&format!("`{n}")))
    });
    // An unknown key is named as itself.
    let unknown = msg.contains("unknown key `");
    prop_assert!(named || unknown, "no key named in: {msg}\n{text}");
    prop_assert!(!has_debug_text(msg), "Debug text in: {msg}\n{text}");
    prop_assert!(longest_digit_run(msg) < 25, "long number in: {msg}\n{text}");
    Ok(())
}

const TYRE_KEYS: &[(&str, &str)] = &[
    ("name", "\"t\""),
    ("geometry.a", "0.2285"),
    ("geometry.b", "0.085"),
    ("geometry.psi0_deg", "116.6"),
    ("inflation.pressure", "2.2e5"),
    ("mass.tread_density", "2.0"),
    ("mass.wheel_mass", "20.0"),
    ("mass.inertia_axle", "0.9"),
    ("mass.inertia_vertical", "0.5"),
];

const OVERRIDE_KEYS: &[(&str, &str)] = &[
    ("coefficients.n0", "-300"),
    ("coefficients.n1", "5000"),
    ("coefficients.n2", "800"),
    ("coefficients.n3", "900"),
    ("coefficients.n12", "120"),
];

fn check_tyre(text: &str) -> Result<(), TestCaseError> {
    let keys: Vec<&str> = TYRE_KEYS
        .iter()
        .chain(OVERRIDE_KEYS)
        .map(|(k, _)| *k)
        .collect();
    let start = Instant::now();
    let result = Tyre::from_toml_str(text, "t.toml");
    prop_assert!(
        start.elapsed() < READ_TIME,
        "{:?} for\n{text}",
        start.elapsed()
    );
    match result {
        Err(e) => check_message(&e.to_string(), &keys, text)?,
        Ok(t) => {
            for reading in [Reading::Consistent, Reading::Printed] {
                let n = t.coefficients(reading);
                prop_assert!(n.to_array().iter().all(|x| x.is_finite()), "{n:?}\n{text}");
                let d = t.derived(reading);
                let ratios = [
                    d.tread_tension,
                    d.lateral_stiffness,
                    d.circumferential_stiffness,
                    d.radial_stiffness,
                    d.n_bar,
                ];
                prop_assert!(ratios.iter().all(|x| x.is_finite()), "{d:?}\n{text}");
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn tyre_files_are_read_or_rejected_by_key(text in file(TYRE_KEYS)) {
        check_tyre(&text)?;
    }

    #[test]
    fn overrides_are_read_or_rejected_by_key(
        text in (file(TYRE_KEYS), file(OVERRIDE_KEYS)).prop_map(|(t, o)| format!("{t}{o}"))
    ) {
        check_tyre(&text)?;
    }

    #[test]
    fn scenario_files_are_validated_or_rejected_by_key(text in file(SCENARIO_KEYS)) {
        let keys: Vec<&str> = SCENARIO_KEYS.iter().map(|(k, _)| *k).collect();
        let start = Instant::now();
        let result = tyre::dynamics::Scenario::from_toml_str(&text, "s.toml");
        prop_assert!(start.elapsed() < READ_TIME, "{:?} for\n{text}", start.elapsed());
        if let Err(e) = result {
            check_message(&e.to_string(), &keys, &text)?;
        }
    }
}

const SCENARIO_KEYS: &[(&str, &str)] = &[
    ("duration", "1.0"),
    ("output_interval", "1e-3"),
    ("snapshot_interval", "0.1"),
    ("numerics.nodes", "64"),
    ("numerics.dt", "1e-4"),
    ("numerics.damping", "30"),
    ("rig.speed", "2.0"),
    ("rig.load", "300"),
    (
        "rig.slip_angle_deg",
        "{ amplitude_deg = 1, frequency_hz = [2, 1e6] }",
    ),
    ("rig.spin_torque", "{ table = [[0, 0], [0.5, 10]] }"),
    ("rig.path_radius", "50"),
];

#[test]
fn the_checks_catch_what_they_look_for() {
    assert_eq!(longest_digit_run("a = 1000000000000000000000000000 m"), 28);
    assert!(has_debug_text("coefficients Coefficients { n0: -inf }"));
    assert!(!has_debug_text(
        "give a number or { table = [[t, value], ...] }"
    ));
}
