//! The table of `tyre coeffs`: the tyre, the coefficients of (1.13), the derived quantities and
//! the stability of the complete second-order potential.

use tyre::coefficient_report::{weakest_mode, CoefficientReport, WeakestMode, PRINTED_NOTICE};
use tyre::Reading;

use crate::text::{complex, num, Table, SIG};

/// The table of `tyre coeffs` (without the characteristics section that follows it).
pub fn coeffs(r: &CoefficientReport) -> String {
    let t = &r.tyre;
    let g = t.geometry();
    let m = t.mass();
    let mut out = String::new();
    if r.reading == Reading::Printed && t.coefficients_override().is_none() {
        out.push_str(&format!("NOTICE: {PRINTED_NOTICE}\n\n"));
    }
    out.push_str(&format!("tyre: {}", t.name()));
    if !t.description().is_empty() {
        out.push_str(&format!(" — {}", t.description()));
    }
    out.push('\n');
    if !t.source().is_empty() {
        out.push_str(&format!("source: {}\n", t.source()));
    }
    let origin = if t.coefficients_override().is_some() {
        "[coefficients] override from the tyre file (--reading has no effect)".to_string()
    } else {
        let default = if r.reading == Reading::Consistent {
            " (default)"
        } else {
            " (NOT the default; for comparison only)"
        };
        format!(
            "closed form (1.13), reading of (1.12): {}{default}",
            r.reading.name()
        )
    };
    out.push_str(&format!("coefficients: {origin}\n\n"));

    let mut geo = Table::new("Tyre");
    geo.row(["torus radius", "a", &num(g.torus_radius(), SIG), "m"])
        .row(["tube radius", "b", &num(g.tube_radius(), SIG), "m"])
        .row([
            "tread radius",
            "r = a + b",
            &num(g.tread_radius(), SIG),
            "m",
        ])
        .row([
            "bead half-angle",
            "ψ0",
            &num(g.bead_half_angle().to_degrees(), SIG),
            "deg",
        ])
        .row(["aspect ratio", "a/b", &num(g.aspect_ratio(), SIG), "1"])
        .row([
            "inflation pressure",
            "p",
            &num(t.pressure(), SIG),
            "Pa (gauge)",
        ])
        .row([
            "section height",
            "r − (a + b cos ψ0)",
            &num(g.section_height(), SIG),
            "m",
        ])
        .row(["section width", "", &num(g.section_width(), SIG), "m"])
        .row([
            "bead radius",
            "a + b cos ψ0",
            &num(g.bead_radius(), SIG),
            "m",
        ])
        .row([
            "rim width",
            "2 b sin ψ0",
            &num(2.0 * g.bead_half_width(), SIG),
            "m",
        ])
        .row([
            "enclosed volume",
            "V0",
            &num(g.enclosed_volume(), SIG),
            "m³",
        ])
        .row(["tread density", "ρ", &num(m.tread_density, SIG), "kg/m"])
        .row(["wheel mass", "m", &num(m.wheel_mass, SIG), "kg"])
        .row([
            "inertia about the axle",
            "J2",
            &num(m.inertia_axle, SIG),
            "kg·m²",
        ])
        .row([
            "inertia about the vertical",
            "J1",
            &num(m.inertia_vertical, SIG),
            "kg·m²",
        ]);
    out.push_str(&geo.render());
    out.push('\n');

    let mut co = Table::new("Coefficients of (1.13)");
    co.row(["", "N·m", "n_k/(p b³)"]);
    let c = r.coefficients.to_array();
    let d = r.dimensionless.to_array();
    for (i, name) in ["n0", "n1", "n2", "n3", "n12"].into_iter().enumerate() {
        co.row([name.to_string(), num(c[i], SIG), num(d[i], SIG)]);
    }
    out.push_str(&co.render());
    out.push('\n');

    let dv = &r.derived;
    let mut de = Table::new("Derived quantities");
    de.row([
        "tread tension",
        "T0 = −n0/r",
        &num(dv.tread_tension, SIG),
        "N",
        "",
    ]);
    for (label, sym, value) in [
        (
            "lateral foundation stiffness",
            "c_y = n3/r³",
            dv.lateral_stiffness,
        ),
        (
            "circumferential foundation stiffness",
            "c_x = n2/r³",
            dv.circumferential_stiffness,
        ),
        (
            "radial foundation stiffness",
            "c_r = n1/r³",
            dv.radial_stiffness,
        ),
    ] {
        de.row([
            label.to_string(),
            sym.to_string(),
            num(value, SIG),
            "N/m²".to_string(),
            format!("= {} N/mm²", num(value * 1e-6, SIG)),
        ]);
    }
    de.row([
        "relaxation length",
        "σ = r √(−n0/n3)",
        &num(dv.relaxation_length, SIG),
        "m",
        "",
    ])
    .row([
        "lateral free-arc root",
        "γ = √(−n3/n0)",
        &num(dv.gamma, SIG),
        "1",
        "",
    ])
    .row([
        "in-plane free-arc parameter",
        "n̄ = 1 + (n1/2 + n12)/n0",
        &num(dv.n_bar, SIG),
        "1",
        "",
    ]);
    for (k, z) in dv.in_plane_roots.iter().enumerate() {
        de.row([
            if k == 0 {
                "in-plane free-arc roots"
            } else {
                ""
            }
            .to_string(),
            format!("D{}", k + 1),
            complex(*z, SIG),
            "1".to_string(),
            String::new(),
        ]);
    }
    out.push_str(&de.render());
    out.push('\n');

    let s = &dv.stability;
    let mut st = Table::new("Stability of the complete second-order potential (per mode m)");
    st.row([
        "in-plane".to_string(),
        "min κ_v(m)".to_string(),
        num(s.in_plane_min, SIG),
        "N·m".to_string(),
        format!("at m = {}", s.in_plane_min_mode),
    ])
    .row([
        "lateral".to_string(),
        "min κ_w(m)".to_string(),
        num(s.lateral_min, SIG),
        "N·m".to_string(),
        format!("at m = {}", s.lateral_min_mode),
    ]);
    out.push_str(&st.render());
    let WeakestMode { kind, mode, energy } = weakest_mode(s);
    out.push_str(&format!(
        "  => {} (weakest mode: {kind} m = {mode}, {} N·m)\n",
        if s.is_stable() { "stable" } else { "UNSTABLE" },
        num(energy, SIG)
    ));
    // The printed-reading notice is already at the top.
    let warnings: Vec<_> = r
        .warnings
        .iter()
        .filter(|w| w.as_str() != PRINTED_NOTICE)
        .collect();
    if !warnings.is_empty() {
        out.push('\n');
    }
    for w in warnings {
        out.push_str(&format!("warning: {w}\n"));
    }
    out
}
