//! End-to-end tests of `tyre report`: the real binary writes the page into a temp dir; it is
//! parsed as HTML (scraper) and its numbers compared with `tyre coeffs --json` and
//! `tyre characteristics --json`, its inline SVG plots counted (series by colour), its errata
//! summary compared with docs/errata.md and its embedded model decoded (base64) and read back
//! with the `gltf` crate.

mod common;

use base64::Engine as _;
use common::{json_of, tyre, TempDir, C0, C1, C2};
use scraper::{ElementRef, Html, Selector};
use serde_json::Value;

fn sel(s: &str) -> Selector {
    Selector::parse(s).unwrap()
}

/// Writes the report of `args` and returns its text.
fn report(dir: &TempDir, args: &[&str]) -> String {
    let path = dir.0.join("report.html");
    let out = tyre()
        .arg("report")
        .args(args)
        .arg("--html")
        .arg(&path)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let out = String::from_utf8(out).unwrap();
    assert!(out.starts_with("wrote "), "{out}");
    std::fs::read_to_string(&path).unwrap()
}

/// `a == b` to a few ulps (serde_json's float parsing may be one ulp off without its
/// `float_roundtrip` feature).
fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-14 * a.abs().max(b.abs())
}

fn value_of(el: ElementRef<'_>) -> f64 {
    el.value().attr("data-value").unwrap().parse().unwrap()
}

fn text_of(el: ElementRef<'_>) -> String {
    el.text().collect::<String>().trim().to_string()
}

/// Polylines of an inline SVG: (stroke, number of points).
fn polylines(svg: ElementRef<'_>) -> Vec<(String, usize)> {
    svg.select(&sel("polyline"))
        .map(|p| {
            (
                p.value().attr("stroke").unwrap_or("").to_string(),
                p.value()
                    .attr("points")
                    .unwrap_or("")
                    .split_whitespace()
                    .count(),
            )
        })
        .collect()
}

fn long_lines(lines: &[(String, usize)], stroke: &str, min_points: usize) -> usize {
    lines
        .iter()
        .filter(|(s, n)| s == stroke && *n >= min_points)
        .count()
}

#[test]
fn report_page_has_the_numbers_plots_errata_and_model() {
    let dir = TempDir::new();
    let text = report(&dir, &["--preset", "passenger"]);
    let doc = Html::parse_document(&text);
    assert!(doc.errors.is_empty(), "HTML parse errors: {:?}", doc.errors);
    assert_eq!(
        text_of(doc.select(&sel("h1")).next().unwrap()),
        "tyre report: passenger"
    );

    // Self-contained: nothing is loaded from elsewhere.
    for s in ["script[src]", "link", "img", "iframe", "[src]"] {
        assert_eq!(doc.select(&sel(s)).count(), 0, "{s}");
    }

    // Coefficients: the same numbers as `tyre coeffs --json`, displayed to 6 digits.
    let coeffs = json_of(tyre().args(["coeffs", "--preset", "passenger", "--json"]));
    for k in ["n0", "n1", "n2", "n3", "n12"] {
        let want = coeffs["coefficients"][k].as_f64().unwrap();
        let cell = doc
            .select(&sel(&format!("#coefficient-table td[data-key=\"{k}\"]")))
            .next()
            .unwrap_or_else(|| panic!("no cell {k}"));
        assert!(same(value_of(cell), want), "{k}");
        let shown: f64 = text_of(cell).parse().unwrap();
        assert!(
            (shown - want).abs() <= 1e-5 * want.abs(),
            "{k}: {shown} vs {want}"
        );
        let dimless = doc
            .select(&sel(&format!("td[data-key=\"{k}_dimensionless\"]")))
            .next()
            .unwrap();
        assert!(same(
            value_of(dimless),
            coeffs["dimensionless_coefficients"][k].as_f64().unwrap()
        ));
    }
    for (key, json_key) in [
        ("tread_tension_n", "tread_tension_n"),
        ("relaxation_length_m", "relaxation_length_m"),
        ("lateral_stiffness_n_per_m2", "lateral_stiffness_n_per_m2"),
        ("gamma", "gamma"),
    ] {
        let cell = doc
            .select(&sel(&format!("#derived td[data-key=\"{key}\"]")))
            .next()
            .unwrap();
        assert!(
            same(
                value_of(cell),
                coeffs["derived"][json_key].as_f64().unwrap()
            ),
            "{key}"
        );
    }
    let embedded: Value = serde_json::from_str(&text_of(
        doc.select(&sel("script#coeffs-json")).next().unwrap(),
    ))
    .unwrap();
    assert_eq!(embedded, coeffs, "embedded JSON = tyre coeffs --json");
    // Parameters.
    let geo = |k: &str| {
        value_of(
            doc.select(&sel(&format!("#geometry td[data-key=\"{k}\"]")))
                .next()
                .unwrap(),
        )
    };
    assert_eq!(geo("tube_radius_m"), 0.085);
    assert_eq!(geo("torus_radius_m"), 0.2285);
    assert!(geo("pressure_pa") > 1e5);
    assert_eq!(doc.select(&sel("#masses td[data-key]")).count(), 4);

    // Characteristics: the rows of `tyre characteristics --json`.
    let ch = json_of(tyre().args(["characteristics", "--preset", "passenger", "--json"]));
    let all_rows = ch["rows"].as_array().unwrap();
    assert_eq!(all_rows.len(), tyre::steady::CHARACTERISTICS_LOAD_COUNT);
    // Loads beyond the theory's hypotheses are listed under the table, not in it.
    let (beyond, want_rows): (Vec<&Value>, Vec<&Value>) =
        all_rows.iter().partition(|r| r.get("error").is_some());
    let listed = doc
        .select(&sel("#characteristics-beyond + ul li[data-load]"))
        .count();
    assert_eq!(listed, beyond.len());
    let rows: Vec<_> = doc
        .select(&sel("#characteristics-table tr[data-load]"))
        .collect();
    assert_eq!(rows.len(), want_rows.len());
    for (row, want) in rows.iter().zip(want_rows.iter().copied()) {
        let cells: Vec<_> = row.select(&sel("td[data-key]")).collect();
        assert_eq!(cells.len(), 10);
        for c in &cells {
            let key = c.value().attr("data-key").unwrap();
            let v = c.value().attr("data-value").unwrap();
            match &want[key] {
                Value::Bool(b) => assert_eq!(v, b.to_string(), "{key}"),
                Value::Number(n) => {
                    assert!(
                        same(v.parse().unwrap(), n.as_f64().unwrap()),
                        "{key}: {v} vs {n}"
                    )
                }
                other => panic!("{key}: {other:?}"),
            }
        }
        let outside = row.value().classes().any(|c| c == "outside");
        assert_eq!(outside, !want["within_validity"].as_bool().unwrap());
    }
    // The validity note counts the flagged loads.
    let flagged = want_rows
        .iter()
        .filter(|r| !r["within_validity"].as_bool().unwrap())
        .count();
    let note = text_of(doc.select(&sel("#validity-summary")).next().unwrap());
    assert!(
        note.contains(&format!("of the characteristics table, {flagged} ")),
        "{note}"
    );
    assert!(text_of(doc.select(&sel("#validity")).next().unwrap()).contains("D3.15"));

    // Four inline SVG plots of the steady states and one of the simulation, with their series.
    let figures: Vec<_> = doc.select(&sel("figure.plot")).collect();
    assert_eq!(figures.len(), 5);
    assert_eq!(doc.select(&sel("#plots figure.plot > svg")).count(), 4);
    assert_eq!(doc.select(&sel("figure.plot > svg")).count(), 5);
    let svg = |id: &str| {
        let f = doc
            .select(&sel(&format!("figure#{id} > svg")))
            .next()
            .unwrap();
        polylines(f)
    };
    let lf = svg("plot-lateral-force");
    // The curves at 0.25, 1 and 2 × nominal, but for a load beyond the theory's hypotheses (one of
    // the characteristics loads marked so above).
    let beyond_loads: Vec<f64> = beyond
        .iter()
        .map(|r| r["load_n"].as_f64().unwrap())
        .collect();
    let nominal = tyre::Tyre::preset("passenger")
        .unwrap()
        .nominal_load()
        .unwrap();
    let curves = [0.25, 1.0, 2.0]
        .iter()
        .filter(|k| !beyond_loads.iter().any(|p| same(*p, *k * nominal)))
        .count();
    assert!(curves >= 2, "{beyond_loads:?}");
    for c in [C0, C1, C2].into_iter().take(curves) {
        assert_eq!(
            long_lines(&lf, c, 41),
            2,
            "lateral-force model lines of {c}"
        );
        assert!(
            lf.iter().filter(|(s, n)| s == c && *n <= 3).count() >= 20,
            "string dashes of {c}"
        );
    }
    let load = svg("plot-load");
    for c in [C0, C1, C2] {
        // 40 loads over 0.25–2 × nominal, the axis ending at the theory's last load.
        assert_eq!(long_lines(&load, c, 30), 1, "load: {c}");
    }
    let shape = svg("plot-tread-shape");
    for c in [C0, C1, C2] {
        assert_eq!(long_lines(&shape, c, 361), 1, "tread shape: {c}");
    }
    assert_eq!(long_lines(&svg("plot-contact-top-view"), C0, 150), 1);
    let texts: Vec<String> = doc
        .select(&sel("figure#plot-lateral-force text"))
        .map(text_of)
        .collect();
    assert_eq!(texts.iter().filter(|t| *t == "F₂ (N)").count(), 1);

    // The simulation: the slip step at N = 128 over 0.3 s, a sample about every millisecond
    // (whole steps) — F2, M3, α1 and α2 as one line each through all samples, and the steady
    // state dashed (a line of dashes across each panel: F2, M3, α1, α2).
    let sim = svg("plot-slip-step");
    let runs: Vec<usize> = sim
        .iter()
        .filter(|(s, n)| s == C0 && *n > 200)
        .map(|l| l.1)
        .collect();
    assert_eq!(runs.len(), 4, "{runs:?}");
    assert!(
        runs.iter()
            .all(|&n| n == runs[0] && (250..=310).contains(&n)),
        "{runs:?}"
    );
    assert_eq!(long_lines(&sim, C1, 2), 0, "one run");
    let dashes = sim.iter().filter(|(s, n)| s == C0 && *n <= 3).count();
    assert!(dashes >= 4 * 40, "{dashes} dashes");
    let texts: Vec<String> = doc
        .select(&sel("figure#plot-slip-step text"))
        .map(text_of)
        .collect();
    for t in ["slip-step", "slip-step: steady state", "M₃ (N·m)"] {
        assert_eq!(texts.iter().filter(|x| *x == t).count(), 1, "{t}");
    }
    assert!(texts
        .iter()
        .any(|t| t.starts_with("passenger: simulation `slip-step`, N = 128")));
    let section = text_of(doc.select(&sel("section#simulation")).next().unwrap());
    assert!(section.contains("relaxation length"), "{section}");
    assert!(
        section.contains("tyre plot history --scenario slip-step"),
        "{section}"
    );

    // Errata: the link (into the repository of Cargo.toml, not relative: the page is read
    // outside the repository) and one list entry per erratum of docs/errata.md.
    let link = doc.select(&sel("a#errata-link")).next().unwrap();
    assert_eq!(
        link.value().attr("href"),
        Some(concat!(
            env!("CARGO_PKG_REPOSITORY"),
            "/blob/main/docs/errata.md"
        ))
    );
    for a in doc.select(&sel("[href]")) {
        let href = a.value().attr("href").unwrap();
        assert!(
            href.starts_with('#') || href.starts_with(env!("CARGO_PKG_REPOSITORY")),
            "a link that only works inside the repository: {href}"
        );
    }
    assert!(!text.contains("href=\"docs/") && !text.contains("](docs/"));
    let md = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/errata.md"))
        .unwrap();
    let ids: Vec<&str> = md
        .lines()
        .filter_map(|l| l.strip_prefix("| E"))
        .map(|l| l.split(' ').next().unwrap())
        .collect();
    let items: Vec<_> = doc.select(&sel("ul.errata li")).collect();
    assert_eq!(items.len(), ids.len());
    for (li, id) in items.iter().zip(&ids) {
        assert_eq!(li.value().attr("data-id").unwrap(), format!("E{id}"));
        assert!(text_of(*li).len() > 10);
    }
    assert!(items
        .iter()
        .any(|li| text_of(*li).starts_with("E1.3 (1.12):")));

    // The model: base64 GLB, read back with the gltf crate.
    let glb_el = doc.select(&sel("script#tyre-glb")).next().unwrap();
    assert_eq!(glb_el.value().attr("data-encoding"), Some("base64"));
    let glb = base64::engine::general_purpose::STANDARD
        .decode(text_of(glb_el))
        .unwrap();
    assert_eq!(
        glb.len(),
        glb_el
            .value()
            .attr("data-bytes")
            .unwrap()
            .parse::<usize>()
            .unwrap()
    );
    let (gltf, buffers, _) = gltf::import_slice(&glb).expect("valid glTF");
    let names: Vec<_> = gltf
        .meshes()
        .map(|m| m.name().unwrap_or("").to_string())
        .collect();
    assert_eq!(names, ["deformed", "undeformed"]);
    let deformed = gltf.meshes().next().unwrap();
    let mut points = 0;
    let mut triangles = 0;
    for p in deformed.primitives() {
        let reader = p.reader(|b| Some(&buffers[b.index()]));
        points = reader.read_positions().unwrap().count();
        triangles += reader.read_indices().unwrap().into_u32().count() / 3;
        assert!(p.get(&gltf::Semantic::Colors(0)).is_some());
    }
    assert_eq!(points, 180 * 21, "the page's mesh is 180 × 21");
    assert_eq!(triangles, 2 * 180 * 20);
    let view = text_of(doc.select(&sel("#view3d")).next().unwrap());
    // At the tyre's nominal load.
    assert!(view.contains("P = 4000 N, ε = 1°"), "{view}");

    // The viewer: the vendored three.js modules and the bootstrap are inlined.
    let specifiers: Vec<_> = doc
        .select(&sel("script[type=\"text/x-vendored-module\"]"))
        .map(|s| s.value().attr("data-specifier").unwrap().to_string())
        .collect();
    assert_eq!(specifiers.len(), 6);
    assert!(specifiers.contains(&"three".to_string()));
    assert!(specifiers.contains(&"three/addons/loaders/GLTFLoader.js".to_string()));
    assert!(doc.select(&sel("script#viewer-main")).next().is_some());
    assert!(text.contains("three.js 0.184.0 (MIT licence)"));
}

#[test]
fn the_validity_box_is_about_the_tyre_of_the_page() {
    // Each preset's page names that tyre and the load at which the library's validity warnings
    // start for it (`tyre::steady::validity_limit`), not the passenger tyre's.
    let mut limits = Vec::new();
    for preset in ["passenger", "truck"] {
        let dir = TempDir::new();
        let doc = Html::parse_document(&report(&dir, &["--preset", preset]));
        let section = doc.select(&sel("section#validity")).next().unwrap();
        assert_eq!(section.value().attr("data-tyre"), Some(preset));
        let text = text_of(section);
        assert!(text.contains(&format!("for the tyre {preset}")), "{text}");
        let other = if preset == "truck" {
            "passenger"
        } else {
            "truck"
        };
        assert!(!text.contains(other), "{preset}: {text}");
        let tyre = tyre::Tyre::preset(preset).unwrap();
        let rolling = tyre::steady::RollingTyre::new(&tyre, tyre::Reading::Consistent);
        let want = tyre::steady::validity_limit(&rolling, 3000.0)
            .unwrap()
            .expect("both presets leave the validity below 3000 N");
        let el = doc.select(&sel("#validity-limit")).next().unwrap();
        let shown: f64 = el.value().attr("data-load").unwrap().parse().unwrap();
        assert!(same(shown, want.load), "{preset}: {shown} vs {}", want.load);
        let words = text_of(el);
        assert!(words.contains(&format!("For {preset} ")), "{words}");
        assert!(words.contains(&want.warnings[0].quantity), "{words}");
        limits.push(shown);
    }
    // The truck's limit is its own: a stiffer, larger tyre deflects less per newton.
    assert!(limits[1] > 5.0 * limits[0], "{limits:?}");
}

#[test]
fn report_of_an_unrollable_tyre_still_has_the_coefficients() {
    // `--reading printed` cannot roll: the page keeps parameters and coefficients and says why
    // the rest is missing.
    let dir = TempDir::new();
    let text = report(&dir, &["--reading", "printed"]);
    let doc = Html::parse_document(&text);
    assert_eq!(
        doc.select(&sel("#coefficient-table td[data-key=\"n1\"]"))
            .count(),
        1
    );
    assert!(doc.select(&sel("script#tyre-glb")).next().is_none());
    assert!(text_of(doc.select(&sel("#view3d")).next().unwrap()).contains("not available"));
    assert_eq!(doc.select(&sel("figure.plot > svg")).count(), 0);
}

#[test]
fn report_rejects_an_unknown_preset() {
    let dir = TempDir::new();
    tyre()
        .args(["report", "--preset", "nope", "--html"])
        .arg(dir.0.join("r.html"))
        .assert()
        .code(2);
    assert!(!dir.0.join("r.html").exists());
}
