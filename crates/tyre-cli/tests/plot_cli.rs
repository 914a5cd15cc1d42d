//! End-to-end tests of `tyre plot`: the real binary writes SVG and PNG pictures into a temp
//! dir; the SVGs are parsed (roxmltree) and their series, legends and axis labels counted, the
//! PNGs decoded (png) and their pixels inspected.

mod common;

use common::{parse_svg, tyre, Png, TempDir, C0, C0_RGB, C1, C2};

/// Runs `tyre plot KIND ARGS --out DIR/NAME` and returns the output path.
fn plot(dir: &TempDir, kind: &str, name: &str, args: &[&str]) -> std::path::PathBuf {
    let out = dir.0.join(name);
    let o = tyre()
        .arg("plot")
        .arg(kind)
        .args(args)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "tyre plot {kind} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    out
}

#[test]
fn lateral_force_svg_has_model_and_string_curves_per_load() {
    let dir = TempDir::new();
    let svg = parse_svg(&plot(
        &dir,
        "lateral-force",
        "lf.svg",
        &["--theory", "linear"],
    ));
    assert_eq!((svg.width, svg.height), (900, 900));
    // Default ε from −5° to 5° in 0.25° steps: 41 points; a model line in each panel
    // (F2 and M3) per load (0.25, 1 and 2 times the nominal 4000 N), and the string's dashes
    // (many short polylines).
    for c in [C0, C1, C2] {
        assert_eq!(svg.long_lines(c, 41).len(), 2, "model lines of {c}");
        assert!(svg.short_lines(c) >= 20, "string dashes of {c}");
    }
    for load in ["1000", "4000", "8000"] {
        assert!(svg.has_text_starting(&format!("P = {load} N")), "{load}");
        assert_eq!(
            svg.count_text(&format!("P = {load} N, stretched string")),
            1
        );
    }
    assert_eq!(svg.count_text("slip angle ε (deg)"), 2);
    assert_eq!(svg.count_text("F₂ (N)"), 1);
    assert_eq!(svg.count_text("M₃ (N·m)"), 1);
    assert!(svg.has_text_starting("solid: model (exact, problem E); dashed: stretched string"));

    // Two loads and a finer range: two curves of 81 points, no third colour.
    let svg = parse_svg(&plot(
        &dir,
        "lateral-force",
        "lf2.svg",
        &[
            "--loads",
            "50,200",
            "--slip-range-deg",
            "-2:2:0.05",
            "--theory",
            "linear",
        ],
    ));
    assert_eq!(svg.long_lines(C0, 81).len(), 2);
    assert_eq!(svg.long_lines(C1, 81).len(), 2);
    assert_eq!(svg.long_lines(C2, 2).len() + svg.short_lines(C2), 0);
    assert!(svg.has_text_starting("P = 50 N"));
    assert!(!svg.has_text_starting("P = 1000 N"));
}

#[test]
fn load_svg_has_three_panels_and_validity_shading() {
    let dir = TempDir::new();
    let svg = parse_svg(&plot(&dir, "load", "load.svg", &["--theory", "linear"]));
    assert_eq!((svg.width, svg.height), (900, 1050));
    // Default load axis: 40 loads from 0.25 to 2 times the nominal load; one curve per
    // panel, each in its own colour.
    for c in [C0, C1, C2] {
        assert_eq!(svg.long_lines(c, 40).len(), 1, "{c}");
    }
    assert_eq!(svg.count_text("vertical load P (N)"), 3);
    for label in ["contact length (mm)", "r·d₂ (mm)", "k_z (N/mm)"] {
        // Axis description and legend entry.
        assert_eq!(svg.count_text(label), 2, "{label}");
    }
    // The passenger tyre leaves the linear validity above ~20 N: shaded, in every panel.
    assert_eq!(svg.count_text("outside the linear validity (D3.15)"), 3);
    assert!(svg.rect_fills.iter().filter(|f| *f == "#C8C8C8").count() >= 3);

    // Only small loads: inside the validity, nothing shaded.
    let svg = parse_svg(&plot(
        &dir,
        "load",
        "small.svg",
        &["--loads", "10,12,14", "--theory", "linear"],
    ));
    assert_eq!(svg.long_lines(C0, 3).len(), 1);
    assert_eq!(svg.count_text("outside the linear validity (D3.15)"), 0);
    assert!(!svg.rect_fills.iter().any(|f| f == "#C8C8C8"));
}

#[test]
fn tread_shape_svg_has_u_v_w_around_the_circumference() {
    let dir = TempDir::new();
    let svg = parse_svg(&plot(
        &dir,
        "tread-shape",
        "shape.svg",
        &["--load", "200", "--slip-angle-deg", "2"],
    ));
    // The library samples the tread at 361 points around the whole circumference.
    for c in [C0, C1, C2] {
        assert_eq!(svg.long_lines(c, 361).len(), 1, "{c}");
    }
    for label in ["r·U (mm)", "r·V (mm)", "r·W (mm)"] {
        assert_eq!(svg.count_text(label), 1, "{label}");
    }
    assert_eq!(svg.count_text("α (deg)"), 3);
    assert_eq!(svg.count_text("contact arc [α₁, α₂]"), 3);
    // Contact shading in each panel, plus its legend box.
    assert!(svg.rect_fills.iter().filter(|f| *f == "#FFC878").count() >= 6);
    assert!(svg.has_text_starting("passenger: P = 200 N, ε = 2°"));
}

#[test]
fn contact_top_view_svg_has_tread_contact_plane_and_exaggeration() {
    let dir = TempDir::new();
    let svg = parse_svg(&plot(&dir, "contact-top-view", "top.svg", &[]));
    assert_eq!((svg.width, svg.height), (1000, 620));
    // The lower half of the 361 tread samples.
    assert_eq!(svg.long_lines(C0, 150).len(), 1);
    // The contact line: thick, a handful of samples.
    let contact: Vec<_> = svg
        .lines
        .iter()
        .filter(|l| l.stroke == C1 && l.width == "6" && l.points.len() >= 5)
        .collect();
    assert_eq!(contact.len(), 1, "{:?}", svg.lines);
    // The direction of travel, dashed.
    assert!(svg.short_lines(C2) >= 10);
    for label in [
        "wheel plane",
        "tread centre line (free)",
        "contact line",
        "direction of travel (ε)",
        "longitudinal position x₁ (mm), forward →",
        "lateral position x₂ (mm)",
    ] {
        assert_eq!(svg.count_text(label), 1, "{label}");
    }
    let note = svg
        .texts
        .iter()
        .find(|t| t.starts_with("lateral scale exaggerated ×"))
        .expect("the exaggeration factor is written on the plot");
    let factor: f64 = note["lateral scale exaggerated ×".len()..]
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let mantissa = factor / 10f64.powf(factor.log10().floor());
    assert!(
        factor > 1.0 && [1.0, 2.0, 5.0].iter().any(|m| (m - mantissa).abs() < 1e-9),
        "{note}"
    );
}

fn dark(p: [u8; 3]) -> bool {
    p.iter().all(|&c| c < 128)
}

#[test]
fn png_pictures_decode_with_text_and_curves() {
    let dir = TempDir::new();
    for (kind, size) in [
        ("lateral-force", (900, 900)),
        ("load", (900, 1050)),
        ("tread-shape", (900, 1050)),
        ("contact-top-view", (1000, 620)),
    ] {
        let png = Png::read(&plot(&dir, kind, &format!("{kind}.png"), &[]));
        assert_eq!((png.width, png.height), size, "{kind}");
        let (w, h) = size;
        // Background is white.
        assert_eq!(png.pixel(w - 2, 2), [255, 255, 255], "{kind}");
        // Title (top strip), the rotated y-axis description (left strip, left of the tick
        // labels and the axis) and the footer note (bottom strip) are rendered text: dark
        // pixels where nothing else is drawn. This needs the embedded font.
        assert!(png.count((0, w), (0, 24), dark) > 100, "{kind}: title");
        assert!(
            png.count((0, 24), (60, h - 60), dark) > 50,
            "{kind}: y label"
        );
        assert!(png.count((0, w), (h - 28, h), dark) > 100, "{kind}: footer");
        // The plot area holds the first series' colour.
        let c0 = png.count((100, w - 30), (40, h - 80), |p| p == C0_RGB);
        assert!(c0 > 100, "{kind}: {c0} pixels of the first series");
    }
    // --size sets the picture size.
    let png = Png::read(&plot(
        &dir,
        "tread-shape",
        "small.png",
        &["--size", "640x720"],
    ));
    assert_eq!((png.width, png.height), (640, 720));
}

#[test]
fn bad_extension_or_inputs_exit_2_and_write_nothing() {
    let dir = TempDir::new();
    for (kind, name, extra) in [
        ("lateral-force", "a.pdf", &[][..]),
        ("load", "noext", &[][..]),
        ("tread-shape", "a.jpg", &[][..]),
        ("lateral-force", "b.svg", &["--slip-angle-deg", "1"][..]),
        ("lateral-force", "c.svg", &["--slip-range-deg", "1"][..]),
        ("tread-shape", "d.svg", &["--loads", "100,200"][..]),
        ("contact-top-view", "e.svg", &["--load", "-5"][..]),
        ("tread-shape", "f.svg", &["--size", "10x10"][..]),
    ] {
        let out = dir.0.join(name);
        let o = tyre()
            .arg("plot")
            .arg(kind)
            .args(extra)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{kind} {name} {extra:?}");
        assert!(!String::from_utf8_lossy(&o.stderr).is_empty());
        assert!(!out.exists(), "{name} must not be written");
    }
    let o = tyre()
        .args(["plot", "lateral-force", "--out"])
        .arg(dir.0.join("x.pdf"))
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).contains(".svg or .png"));
}
