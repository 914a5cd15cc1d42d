//! The equation index (`docs/equations.md`) names, for each equation, the Rust items that
//! implement it and the tests that check it. This test reads the index and the sources and
//! fails when a named item or test no longer exists, so the index cannot rot silently.

const INDEX: &str = include_str!("../../../docs/equations.md");

/// All Rust sources of the crate and its tests, concatenated.
fn sources() -> String {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut text = String::new();
    for dir in ["src", "tests"] {
        let mut stack = vec![root.join(dir)];
        while let Some(path) = stack.pop() {
            for entry in std::fs::read_dir(&path).expect("readable source folder") {
                let entry = entry.expect("directory entry").path();
                if entry.is_dir() {
                    stack.push(entry);
                } else if entry.extension().is_some_and(|e| e == "rs") {
                    text.push_str(&std::fs::read_to_string(&entry).expect("readable source"));
                }
            }
        }
    }
    text
}

/// Backtick-quoted names in a table cell.
fn quoted(cell: &str) -> Vec<&str> {
    cell.split('`').skip(1).step_by(2).collect()
}

#[test]
fn every_item_and_test_in_the_index_exists() {
    let src = sources();
    let mut checked = 0;
    for line in INDEX
        .lines()
        .filter(|l| l.starts_with("| (") || l.starts_with("| D"))
    {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        assert!(cells.len() >= 5, "malformed row: {line}");
        for item in quoted(cells[3]) {
            // `module::name` or `Type::method`, optionally with `(Variant)` details: check the
            // last path segment is defined.
            let name = item.split("::").last().unwrap_or(item);
            let name = name.split_whitespace().next().unwrap_or(name);
            let defined = [
                format!("fn {name}("),
                format!("struct {name}"),
                format!("enum {name}"),
                format!("{name}("),
                format!("    {name},"),
            ]
            .iter()
            .any(|pat| src.contains(pat.as_str()));
            assert!(defined, "index names `{item}`, which is not defined");
            checked += 1;
        }
        for test in quoted(cells[4]) {
            if test.contains('/') {
                continue;
            }
            assert!(
                src.contains(&format!("fn {test}(")),
                "index names test `{test}`, which does not exist"
            );
            checked += 1;
        }
    }
    assert!(
        checked > 30,
        "only {checked} names checked: has the table format changed?"
    );
}
