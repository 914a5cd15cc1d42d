//! The HTML page of `tyre report`: one self-contained file (styles, pictures, model and viewer
//! inlined; no network access needed to view it). The data are gathered by the
//! front end (`tyre report`); this module only writes HTML.
//!
//! Numbers in the tables carry their full value (SI units, as in the JSON outputs) in a
//! `data-value` attribute and a `data-key` naming the quantity, so that a reader of the page
//! (and the tests) can check them against `tyre coeffs --json` and
//! `tyre characteristics --json`.
//!
//! The page is read outside the repository, so it links to no file of it by relative path:
//! what it needs (the errata) is embedded, and a reference to a document is a link into the
//! repository given by `repository` of the workspace manifest ([`repository_file`]).

pub mod errata;
pub mod markup;
pub mod viewer;

use std::fmt::Write as _;

use base64::Engine as _;
use tyre::Reading;

use tyre::coefficient_report::{weakest_mode, CoefficientReport, WeakestMode};
use tyre::steady::{CharacteristicsRow, ValidityLimit, VALIDITY_SLIP_ANGLE_DEG};

use crate::export::glb;
use crate::text::{complex, esc, num, warning_short, SIG};

/// The repository of the project (`repository` of the workspace's Cargo.toml).
pub const REPOSITORY: &str = env!("CARGO_PKG_REPOSITORY");

/// The URL of `path` (relative to the repository's root) on the repository's main branch.
pub fn repository_file(path: &str) -> String {
    format!("{}/blob/main/{path}", REPOSITORY.trim_end_matches('/'))
}

/// Styles of the page.
const CSS: &str = include_str!("page.css");

/// One picture of the page.
pub struct Plot {
    /// Element id (`plot-lateral-force`, …).
    pub id: &'static str,
    /// Heading.
    pub heading: &'static str,
    /// What it shows and how it was computed.
    pub caption: String,
    /// The SVG, or why it is missing.
    pub svg: Result<String, String>,
}

/// The 3D model of the page.
pub struct Model {
    /// The binary glTF of `tyre shape`.
    pub glb: Vec<u8>,
    /// The operating point and mesh, in words.
    pub description: String,
    /// Validity warnings of the steady state shown.
    pub warnings: Vec<String>,
    /// Largest true displacement magnitude of the mesh, m: the top of the colour map (whose
    /// bottom is 0).
    pub max_displacement: f64,
    /// Smallest true displacement magnitude of the mesh, m.
    pub min_displacement: f64,
}

/// Everything on the page.
pub struct Page<'a> {
    /// Parameters, coefficients, derived quantities, warnings.
    pub coeffs: &'a CoefficientReport,
    /// The JSON of `tyre coeffs --json` for the same tyre (embedded verbatim).
    pub coeffs_json: String,
    /// How the steady states of the page were computed: the theory and the sidewall law
    /// ([`crate::text::model_line`]).
    pub model_line: String,
    /// Characteristics against load, or why they are missing.
    pub characteristics: Result<Vec<CharacteristicsRow>, String>,
    /// The loads of the characteristics table that lie beyond the theory's hypotheses (left out
    /// of the table, listed under it).
    pub characteristics_beyond: Vec<crate::table::characteristics::LoadFailure>,
    /// Where this tyre leaves the linear validity ([`tyre::steady::validity_limit`] up to
    /// [`Page::validity_search_max`]; `None`: not up to there), or why it is not known.
    pub validity_limit: Result<Option<ValidityLimit>, String>,
    /// The highest load searched for [`Page::validity_limit`], N.
    pub validity_search_max: f64,
    /// The pictures of the steady states.
    pub plots: Vec<Plot>,
    /// The time history of a simulation.
    pub simulation: Plot,
    /// The deformed tyre, or why it is missing.
    pub model: Result<Model, String>,
    /// The errata, shown whole.
    pub errata: Vec<errata::Erratum>,
}

/// HTML-escapes text and turns Markdown code spans (`` `x` ``) into `<code>x</code>`.
pub fn esc_code(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in esc(s).split('`').enumerate() {
        if i % 2 == 1 {
            out.push_str("<code>");
            out.push_str(part);
            out.push_str("</code>");
        } else {
            out.push_str(part);
        }
    }
    out
}

/// A numeric cell: shown with [`SIG`] digits (times `shown` for display units), full SI value
/// in `data-value`.
fn cell(key: &str, value: f64, shown: f64) -> String {
    let data = if value.is_finite() {
        format!("{value}")
    } else {
        "null".into()
    };
    format!(
        "<td class=\"num\" data-key=\"{}\" data-value=\"{data}\">{}</td>",
        esc(key),
        esc(&num(value * shown, SIG))
    )
}

/// A parameter row: label, symbol, value cell, unit.
fn param(out: &mut String, label: &str, symbol: &str, key: &str, value: f64, unit: &str) {
    let _ = writeln!(
        out,
        "<tr><td>{}</td><td>{}</td>{}<td>{}</td></tr>",
        esc(label),
        esc(symbol),
        cell(key, value, 1.0),
        esc(unit)
    );
}

/// The whole page.
pub fn html(page: &Page<'_>) -> String {
    let r = page.coeffs;
    let t = &r.tyre;
    let mut o = String::with_capacity(2 << 20);
    let _ = write!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <meta name=\"generator\" content=\"tyre {}\">\n<title>tyre report: {}</title>\n\
         <style>\n{CSS}</style>\n</head>\n<body>\n",
        env!("CARGO_PKG_VERSION"),
        esc(t.name())
    );
    header(&mut o, page);
    validity(&mut o, page);
    view3d(&mut o, page);
    parameters(&mut o, r);
    coefficients(&mut o, page);
    characteristics(&mut o, page);
    plots(&mut o, page);
    simulation(&mut o, page);
    errata_section(&mut o, page);
    let _ = writeln!(
        o,
        "<footer><p>Written by <code>tyre report</code> (tyre {}). The 3D view uses three.js \
         {} (MIT licence), inlined in this page:</p><pre>{}</pre></footer>",
        env!("CARGO_PKG_VERSION"),
        viewer::THREE_VERSION,
        esc(viewer::THREE_LICENSE.trim())
    );
    o.push_str(&viewer::scripts());
    o.push_str("</body>\n</html>\n");
    o
}

fn header(o: &mut String, page: &Page<'_>) {
    let r = page.coeffs;
    let t = &r.tyre;
    let _ = writeln!(o, "<header>\n<h1>tyre report: {}</h1>", esc(t.name()));
    if !t.description().is_empty() {
        let _ = writeln!(o, "<p class=\"meta\">{}</p>", esc(t.description()));
    }
    if !t.source().is_empty() {
        let _ = writeln!(o, "<p class=\"meta\">source: {}</p>", esc(t.source()));
    }
    let origin = if t.coefficients_override().is_some() {
        "[coefficients] override from the tyre file".to_string()
    } else {
        format!(
            "closed form (1.13), reading of (1.12): {}{}",
            r.reading.name(),
            if r.reading == Reading::Consistent {
                " (default)"
            } else {
                " (NOT the default; for comparison only)"
            }
        )
    };
    let _ = writeln!(
        o,
        "<p class=\"meta\">coefficients: {}</p>\n<nav><a href=\"#validity\">validity</a>\
         <a href=\"#view3d\">3D view</a><a href=\"#parameters\">parameters</a>\
         <a href=\"#coefficients\">coefficients</a><a href=\"#characteristics\">characteristics</a>\
         <a href=\"#plots\">plots</a><a href=\"#simulation\">simulation</a>\
         <a href=\"#errata\">errata</a></nav>\n</header>",
        esc(&origin)
    );
    for w in &r.warnings {
        let _ = writeln!(o, "<p class=\"note warn\">warning: {}</p>", esc(w));
    }
}

fn validity(o: &mut String, page: &Page<'_>) {
    let name = esc(page.coeffs.tyre.name());
    let _ = writeln!(
        o,
        "<section id=\"validity\" class=\"note\" data-tyre=\"{name}\">\n\
         <h2>Validity of the linear theory for the tyre {name}</h2>\n\
         <p>The model is linearised: displacements small compared with the tyre, no slip in the \
         contact, no hysteresis, no bending stiffness of the sidewall. Its expansion parameter is \
         <code>(n1 + n12) d2 / |n0|</code>, which must stay well below 1 (D3.15 of \
         <a href=\"{}\">docs/derivation-steady.md</a> in the repository); it grows with the \
         deflection d2 and so limits the theory to <b>small loads</b>.</p>",
        esc(&repository_file("docs/derivation-steady.md"))
    );
    match &page.validity_limit {
        Ok(Some(lim)) => {
            let short: Vec<String> = lim.warnings.iter().map(warning_short).collect();
            let bracket = match lim.last_within {
                Some(lo) => format!(
                    "it has none at {} N and some at {} N",
                    num(lo, SIG),
                    num(lim.load, SIG)
                ),
                None => format!("it has some already at {} N", num(lim.load, SIG)),
            };
            let _ = writeln!(
                o,
                "<p id=\"validity-limit\" data-load=\"{}\">For <b>{name}</b> the exact steady \
                 state at ε = {VALIDITY_SLIP_ANGLE_DEG}° leaves the linear validity at \
                 <b>P ≈ {} N</b>: the library's validity warnings start there ({bracket}; \
                 <code>tyre::steady::validity_limit</code>): {}.</p>",
                lim.load,
                num(lim.load, 3),
                esc(&short.join("; "))
            );
        }
        Ok(None) => {
            let _ = writeln!(
                o,
                "<p id=\"validity-limit\" data-load=\"null\">For <b>{name}</b> the exact steady \
                 state at ε = {VALIDITY_SLIP_ANGLE_DEG}° has no validity warnings at any load up \
                 to {} N.</p>",
                num(page.validity_search_max, SIG)
            );
        }
        Err(e) => {
            let _ = writeln!(
                o,
                "<p id=\"validity-limit\">The load at which {name} leaves the linear validity is \
                 not known: {}</p>",
                esc(e)
            );
        }
    }
    match &page.characteristics {
        Ok(rows) => {
            let outside: Vec<String> = rows
                .iter()
                .filter(|r| !r.warnings.is_empty())
                .map(|r| format!("{} N", num(r.characteristics.load, SIG)))
                .collect();
            let _ = writeln!(
                o,
                "<p id=\"validity-summary\">Of the {} loads of the characteristics table, {} \
                 {} outside the validity of the theory (warnings of the steady state at ε = {}°){}</p>",
                rows.len(),
                outside.len(),
                if outside.len() == 1 { "is" } else { "are" },
                VALIDITY_SLIP_ANGLE_DEG,
                if outside.is_empty() {
                    ".".to_string()
                } else {
                    format!(": {}; they are shaded in the table.", outside.join(", "))
                }
            );
        }
        Err(e) => {
            let _ = writeln!(o, "<p>Characteristics not available: {}</p>", esc(e));
        }
    }
    o.push_str("</section>\n");
}

fn view3d(o: &mut String, page: &Page<'_>) {
    o.push_str("<section id=\"view3d\">\n<h2>The deformed tyre in 3D</h2>\n");
    match &page.model {
        Ok(m) => {
            let _ = writeln!(
                o,
                "<p>{} Drag to rotate, scroll to zoom, right-drag to pan.</p>",
                esc_code(&m.description)
            );
            for w in &m.warnings {
                let _ = writeln!(o, "<p class=\"warn\">warning: {}</p>", esc(w));
            }
            o.push_str("<div id=\"viewer\"><canvas id=\"viewer-canvas\"></canvas></div>\n");
            o.push_str(&colour_bar(m));
            o.push_str(
                "<p class=\"controls\"><label><input type=\"checkbox\" id=\"show-undeformed\" \
                 checked> undeformed tyre (grey, transparent, drawn behind the deformed one)</label></p>\n",
            );
            o.push_str("<div id=\"status\" class=\"status\">loading the 3D view…</div>\n");
            let b64 = base64::engine::general_purpose::STANDARD.encode(&m.glb);
            let _ = writeln!(
                o,
                "<script type=\"application/octet-stream\" id=\"tyre-glb\" data-encoding=\"base64\" \
                 data-bytes=\"{}\">{b64}</script>",
                m.glb.len()
            );
        }
        Err(e) => {
            let _ = writeln!(
                o,
                "<p>The 3D view is not available: {}</p>\n<div id=\"viewer\"><canvas id=\"viewer-canvas\" \
                 data-reason=\"{}\"></canvas></div>\n<div id=\"status\" class=\"status\">loading…</div>",
                esc(e),
                esc(e)
            );
        }
    }
    o.push_str("</section>\n");
}

fn parameters(o: &mut String, r: &CoefficientReport) {
    let t = &r.tyre;
    let g = t.geometry();
    let m = t.mass();
    o.push_str("<section id=\"parameters\">\n<h2>Tyre parameters</h2>\n<div class=\"cols\">\n");
    o.push_str("<table id=\"geometry\">\n<tr><th colspan=\"4\">Geometry and pressure</th></tr>\n");
    param(
        o,
        "torus radius",
        "a",
        "torus_radius_m",
        g.torus_radius(),
        "m",
    );
    param(o, "tube radius", "b", "tube_radius_m", g.tube_radius(), "m");
    param(
        o,
        "tread radius",
        "r = a + b",
        "tread_radius_m",
        g.tread_radius(),
        "m",
    );
    param(
        o,
        "bead half-angle",
        "ψ0",
        "bead_half_angle_deg",
        g.bead_half_angle().to_degrees(),
        "deg",
    );
    param(
        o,
        "aspect ratio",
        "a/b",
        "aspect_ratio",
        g.aspect_ratio(),
        "1",
    );
    param(
        o,
        "inflation pressure",
        "p",
        "pressure_pa",
        t.pressure(),
        "Pa (gauge)",
    );
    param(
        o,
        "section height",
        "r − (a + b cos ψ0)",
        "section_height_m",
        g.section_height(),
        "m",
    );
    param(
        o,
        "section width",
        "",
        "section_width_m",
        g.section_width(),
        "m",
    );
    param(
        o,
        "bead radius",
        "a + b cos ψ0",
        "bead_radius_m",
        g.bead_radius(),
        "m",
    );
    param(
        o,
        "rim width",
        "2 b sin ψ0",
        "rim_width_m",
        2.0 * g.bead_half_width(),
        "m",
    );
    param(
        o,
        "enclosed volume",
        "V0",
        "enclosed_volume_m3",
        g.enclosed_volume(),
        "m³",
    );
    o.push_str("</table>\n<table id=\"masses\">\n<tr><th colspan=\"4\">Masses</th></tr>\n");
    param(
        o,
        "tread density",
        "ρ",
        "tread_density",
        m.tread_density,
        "kg/m",
    );
    param(o, "wheel mass", "m", "wheel_mass", m.wheel_mass, "kg");
    param(
        o,
        "inertia about the axle",
        "J2",
        "inertia_axle",
        m.inertia_axle,
        "kg·m²",
    );
    param(
        o,
        "inertia about the vertical",
        "J1",
        "inertia_vertical",
        m.inertia_vertical,
        "kg·m²",
    );
    o.push_str("</table>\n</div>\n</section>\n");
}

fn coefficients(o: &mut String, page: &Page<'_>) {
    let r = page.coeffs;
    o.push_str("<section id=\"coefficients\">\n<h2>Coefficients and derived quantities</h2>\n");
    o.push_str("<div class=\"cols\">\n<table id=\"coefficient-table\">\n<tr><th colspan=\"3\">Coefficients of (1.13)</th></tr>\n<tr><th></th><th>N·m</th><th>n<sub>k</sub>/(p b³)</th></tr>\n");
    let c = r.coefficients.to_array();
    let d = r.dimensionless.to_array();
    for (i, name) in ["n0", "n1", "n2", "n3", "n12"].into_iter().enumerate() {
        let _ = writeln!(
            o,
            "<tr><td>{name}</td>{}{}</tr>",
            cell(name, c[i], 1.0),
            cell(&format!("{name}_dimensionless"), d[i], 1.0)
        );
    }
    o.push_str(
        "</table>\n<table id=\"derived\">\n<tr><th colspan=\"4\">Derived quantities</th></tr>\n",
    );
    let dv = &r.derived;
    for (label, sym, key, value, unit) in [
        (
            "tread tension",
            "T0 = −n0/r",
            "tread_tension_n",
            dv.tread_tension,
            "N",
        ),
        (
            "lateral foundation stiffness",
            "c_y = n3/r³",
            "lateral_stiffness_n_per_m2",
            dv.lateral_stiffness,
            "N/m²",
        ),
        (
            "circumferential foundation stiffness",
            "c_x = n2/r³",
            "circumferential_stiffness_n_per_m2",
            dv.circumferential_stiffness,
            "N/m²",
        ),
        (
            "radial foundation stiffness",
            "c_r = n1/r³",
            "radial_stiffness_n_per_m2",
            dv.radial_stiffness,
            "N/m²",
        ),
        (
            "relaxation length",
            "σ = r √(−n0/n3)",
            "relaxation_length_m",
            dv.relaxation_length,
            "m",
        ),
        (
            "lateral free-arc root",
            "γ = √(−n3/n0)",
            "gamma",
            dv.gamma,
            "1",
        ),
        (
            "in-plane free-arc parameter",
            "n̄ = 1 + (n1/2 + n12)/n0",
            "n_bar",
            dv.n_bar,
            "1",
        ),
    ] {
        param(o, label, sym, key, value, unit);
    }
    for (k, z) in dv.in_plane_roots.iter().enumerate() {
        let _ = writeln!(
            o,
            "<tr><td>{}</td><td>D{}</td><td class=\"num\" data-key=\"in_plane_root_{k}\" data-re=\"{}\" data-im=\"{}\">{}</td><td>1</td></tr>",
            if k == 0 { "in-plane free-arc roots" } else { "" },
            k + 1,
            z.re + 0.0,
            z.im + 0.0,
            esc(&complex(*z, SIG))
        );
    }
    o.push_str("</table>\n</div>\n");
    let s = &dv.stability;
    let WeakestMode { kind, mode, energy } = weakest_mode(s);
    let _ = writeln!(
        o,
        "<p id=\"stability\">Stability of the complete second-order potential: <b>{}</b> \
         (weakest mode: {kind} m = {mode}, κ = {} N·m; min κ_v = {} N·m at m = {}, min κ_w = {} N·m at m = {}).</p>",
        if s.is_stable() { "stable" } else { "UNSTABLE" },
        esc(&num(energy, SIG)),
        esc(&num(s.in_plane_min, SIG)),
        s.in_plane_min_mode,
        esc(&num(s.lateral_min, SIG)),
        s.lateral_min_mode
    );
    let _ = writeln!(
        o,
        "<p class=\"meta\">The same numbers as <code>tyre coeffs --json</code>:</p>\n\
         <script type=\"application/json\" id=\"coeffs-json\">{}</script>",
        page.coeffs_json.replace("</", "<\\/")
    );
    o.push_str("</section>\n");
}

fn characteristics(o: &mut String, page: &Page<'_>) {
    o.push_str(
        "<section id=\"characteristics\">\n<h2>Steady-rolling characteristics against load</h2>\n",
    );
    let _ = writeln!(
        o,
        "<p id=\"model-line\">Steady states of this page: {}.</p>",
        esc(&page.model_line)
    );
    match &page.characteristics {
        Ok(rows) => {
            let _ = writeln!(
                o,
                "<p>Straight rolling, F1 = 0, forward; derivatives at ε = 0 \
                 (<code>tyre::steady::characteristics</code>, as <code>tyre characteristics</code>). \
                 C_Fα = ∂F2/∂ε, C_Mα = −∂M3/∂ε, trail = C_Mα/C_Fα, k_z = ∂P/∂(r·d2). The last column \
                 flags loads outside the validity of the theory (its warnings at ε = {VALIDITY_SLIP_ANGLE_DEG}°).</p>"
            );
            o.push_str("<table id=\"characteristics-table\">\n<tr><th>P (N)</th><th>C_Fα (N/rad)</th><th>C_Fα (N/deg)</th><th>C_Mα (N·m/rad)</th><th>trail (mm)</th><th>σ_relax (mm)</th><th>contact (mm)</th><th>k_z (N/mm)</th><th>r·d2 (mm)</th><th>validity</th></tr>\n");
            for r in rows {
                let c = &r.characteristics;
                let _ = write!(
                    o,
                    "<tr class=\"{}\" data-load=\"{}\">",
                    if r.warnings.is_empty() {
                        "ok"
                    } else {
                        "outside"
                    },
                    c.load
                );
                for (key, value, shown) in [
                    ("load_n", c.load, 1.0),
                    ("cornering_stiffness_n_per_rad", c.cornering_stiffness, 1.0),
                    (
                        "cornering_stiffness_n_per_deg",
                        c.cornering_stiffness.to_radians(),
                        1.0,
                    ),
                    ("aligning_stiffness_n_m_per_rad", c.aligning_stiffness, 1.0),
                    ("pneumatic_trail_m", c.pneumatic_trail, 1e3),
                    ("relaxation_length_m", c.relaxation_length, 1e3),
                    ("contact_length_m", c.contact_length, 1e3),
                    ("vertical_stiffness_n_per_m", c.vertical_stiffness, 1e-3),
                    ("deflection_m", c.deflection, 1e3),
                ] {
                    o.push_str(&cell(key, value, shown));
                }
                let flag = if r.warnings.is_empty() {
                    "ok".to_string()
                } else {
                    let short: Vec<_> = r.warnings.iter().map(warning_short).collect();
                    format!("OUTSIDE: {}", short.join("; "))
                };
                let _ = writeln!(
                    o,
                    "<td data-key=\"within_validity\" data-value=\"{}\">{}</td></tr>",
                    r.warnings.is_empty(),
                    esc(&flag)
                );
            }
            o.push_str("</table>\n");
            if !page.characteristics_beyond.is_empty() {
                o.push_str("<p id=\"characteristics-beyond\">Beyond the theory's hypotheses, left out of the table:</p>\n<ul>\n");
                for f in &page.characteristics_beyond {
                    let _ = writeln!(
                        o,
                        "<li data-load=\"{}\">P = {} N: {}</li>",
                        f.load,
                        num(f.load, SIG),
                        esc(&f.reason)
                    );
                }
                o.push_str("</ul>\n");
            }
        }
        Err(e) => {
            let _ = writeln!(o, "<p>Not available: {}</p>", esc(e));
        }
    }
    o.push_str("</section>\n");
}

/// One picture with its heading and caption.
fn figure(o: &mut String, p: &Plot) {
    let _ = writeln!(
        o,
        "<figure class=\"plot\" id=\"{}\">\n<h3>{}</h3>",
        p.id,
        esc(p.heading)
    );
    match &p.svg {
        Ok(svg) => {
            // Drop an XML declaration, if any: inline SVG starts at the element.
            let start = svg.find("<svg").unwrap_or(0);
            o.push_str(svg[start..].trim_end());
            o.push('\n');
        }
        Err(e) => {
            let _ = writeln!(o, "<p>Not available: {}</p>", esc(e));
        }
    }
    let _ = writeln!(
        o,
        "<figcaption>{}</figcaption>\n</figure>",
        esc_code(&p.caption)
    );
}

fn plots(o: &mut String, page: &Page<'_>) {
    o.push_str("<section id=\"plots\">\n<h2>Plots</h2>\n");
    for p in &page.plots {
        figure(o, p);
    }
    o.push_str("</section>\n");
}

fn simulation(o: &mut String, page: &Page<'_>) {
    o.push_str(
        "<section id=\"simulation\">\n<h2>Simulation</h2>\n<p>The time-domain model \
         (<code>tyre simulate</code>, D5.22–D5.24): the tread as a ring of nodes that stick to \
         the ground where they land, the hub driven by a rig, started from the steady state. \
         After a step in slip angle the lateral force does not jump but builds up as the \
         wheel rolls over about one relaxation length, as the stretched string predicts.</p>\n",
    );
    figure(o, &page.simulation);
    o.push_str("</section>\n");
}

fn errata_section(o: &mut String, page: &Page<'_>) {
    let _ = writeln!(
        o,
        "<section id=\"errata\">\n<h2>Errata to the paper</h2>\n<p>The model corrects the paper \
         where it is wrong. All {} entries of the errata table follow, whole: the place in the \
         paper, our reading, what is printed and how it was verified (the table is \
         <a id=\"errata-link\" href=\"{}\">{}</a> in the repository; \"script\" refers to the \
         checks of <code>tools/steady_check.py</code> there).</p>\n<ul class=\"errata\">",
        page.errata.len(),
        esc(&repository_file(errata::ERRATA_PATH)),
        errata::ERRATA_PATH
    );
    o.push_str(&errata_items(&page.errata));
    o.push_str("</ul>\n</section>\n");
}

/// The `<li>` of each erratum; links of the table (relative to `docs/`) go to the repository.
fn errata_items(errata: &[errata::Erratum]) -> String {
    let link = |target: &str| repository_file(&format!("docs/{target}"));
    let mut o = String::new();
    for e in errata {
        let _ = writeln!(
            o,
            "<li data-id=\"{id}\"><b>{id}</b> {}: <span class=\"reading\">{}</span>\n\
             <div class=\"detail\"><span class=\"label\">printed:</span> {}</div>\n\
             <div class=\"detail\"><span class=\"label\">how verified:</span> {}</div></li>",
            markup::inline(&e.place, &link),
            markup::inline(&e.reading, &link),
            markup::inline(&e.printed, &link),
            markup::inline(&e.verified, &link),
            id = esc(&e.id),
        );
    }
    o
}

/// `rgb(…)` of the colour map at `t` as the screen shows it (the map is in linear RGB, as
/// glTF vertex colours are; the canvas is sRGB).
fn colour_css(t: f64) -> String {
    let srgb = |c: f32| {
        let c = f64::from(c).clamp(0.0, 1.0);
        let e = if c <= 0.003_130_8 {
            12.92 * c
        } else {
            1.055 * c.powf(1.0 / 2.4) - 0.055
        };
        (255.0 * e).round() as u8
    };
    let [r, g, b] = glb::colour(t).map(srgb);
    format!("rgb({r}, {g}, {b})")
}

/// The colour bar of the 3D view: the colour map from 0 to `max` (m, shown in mm).
fn colour_bar(m: &Model) -> String {
    let stops: Vec<String> = (0..=8)
        .map(|k| {
            let t = f64::from(k) / 8.0;
            format!("{} {}%", colour_css(t), 100.0 * t)
        })
        .collect();
    let mm = |x: f64| esc(&num(x * 1e3, 3));
    format!(
        "<div id=\"colour-bar\" data-min-mm=\"0\" data-max-mm=\"{}\">\
         <span class=\"bar-label\">|u| (true scale, mm)</span>\
         <span class=\"bar-tick\">0</span>\
         <span id=\"colour-bar-gradient\" style=\"background: linear-gradient(to right, {})\"></span>\
         <span class=\"bar-tick\">{}</span>\
         <span class=\"bar-note\">data: {} to {} mm; the contact arc is tinted red</span></div>\n",
        m.max_displacement * 1e3,
        stops.join(", "),
        mm(m.max_displacement),
        mm(m.min_displacement),
        mm(m.max_displacement)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The HTML `s` without tags, entities decoded.
    fn text_of_html(s: &str) -> String {
        let mut out = String::new();
        let mut in_tag = false;
        for c in s.chars() {
            match c {
                '<' => in_tag = true,
                '>' => in_tag = false,
                _ if !in_tag => out.push(c),
                _ => {}
            }
        }
        out.replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&quot;", "\"")
            .replace("&#39;", "'")
            .replace("&amp;", "&")
    }

    /// The ASCII letters and digits of `s`: what no markup conversion changes.
    fn ascii_alnum(s: &str) -> String {
        s.chars().filter(char::is_ascii_alphanumeric).collect()
    }

    /// A Markdown cell's ASCII letters and digits, without backslash commands and the targets
    /// of links (outside code spans).
    fn source_alnum(cell: &str) -> String {
        let mut s = String::new();
        for (k, part) in cell.split('`').enumerate() {
            let mut rest = part;
            while let Some(i) = rest.find("](").filter(|_| k % 2 == 0) {
                s.push_str(&rest[..i]);
                rest = &rest[i + 2..];
                rest = &rest[rest.find(')').map_or(rest.len(), |j| j + 1)..];
            }
            s.push_str(rest);
        }
        let mut out = String::new();
        let mut chars = s.chars().peekable();
        while let Some(c) = chars.next() {
            if c == '\\' {
                while chars.peek().is_some_and(char::is_ascii_alphabetic) {
                    chars.next();
                }
            } else if c.is_ascii_alphanumeric() {
                out.push(c);
            }
        }
        out
    }

    #[test]
    fn every_erratum_is_shown_whole_without_raw_markup() {
        let all = errata::parse(errata::ERRATA_MD);
        let html = errata_items(&all);
        // The document does use the markup the page must not show.
        for raw in ["^{", "_{", "\\dot"] {
            assert!(errata::ERRATA_MD.contains(raw), "{raw}");
        }
        for raw in ["^{", "_{", "\\dot", "\\frac", "\\", "`", "**", "^"] {
            assert!(!html.contains(raw), "raw {raw:?} left in the errata");
        }
        let items: Vec<&str> = html
            .split("</li>")
            .filter(|x| !x.trim().is_empty())
            .collect();
        assert_eq!(items.len(), all.len());
        for (e, li) in all.iter().zip(&items) {
            let shown = ascii_alnum(&text_of_html(li));
            for cell in [&e.id, &e.place, &e.printed, &e.reading, &e.verified] {
                assert!(
                    shown.contains(&source_alnum(cell)),
                    "{}: {cell:?} not whole in {li}",
                    e.id
                );
            }
        }
        // Two formulas as they read: E3.1's square roots and E2.2's dotted v.
        assert!(
            html.contains("(n̄² − 1 + n₂/n₀)<sup>1/2</sup>]<sup>1/2</sup>"),
            "{html}"
        );
        assert!(html.contains("∇<sub>v\u{307}</sub> T"));
    }

    #[test]
    fn the_errata_link_nowhere_relative() {
        let html = errata_items(&errata::parse(errata::ERRATA_MD));
        let hrefs: Vec<&str> = html
            .split("href=\"")
            .skip(1)
            .map(|h| &h[..h.find('"').unwrap()])
            .collect();
        assert!(!hrefs.is_empty());
        for h in hrefs {
            assert!(h.starts_with(REPOSITORY) && h.contains("/docs/"), "{h}");
        }
    }
}
