//! The table of `tyre steady`: operating point, contact, deformation, forces and moments,
//! edge reactions, and the validity warnings of the state (degrees shown next to radians).

use tyre::steady::{Direction, LateralClosure, SteadyMethod, SteadyState};
use tyre::{Reading, Tyre};

use crate::text::{num, theory_name, warning_line, Table, SIG};

/// `name` of the method, as on the command line.
pub fn method_name(m: SteadyMethod) -> &'static str {
    match m {
        SteadyMethod::Exact => "exact",
        SteadyMethod::ClosedForm => "closed-form",
        SteadyMethod::Finite => "finite",
    }
}

/// `x`, or 0 when it is round-off against `scale` (for the table only; JSON keeps every digit).
fn tidy(x: f64, scale: f64) -> f64 {
    if x.abs() <= 1e-10 * scale.abs() {
        0.0
    } else {
        x
    }
}

fn deg(x: f64) -> String {
    num(x.to_degrees(), SIG)
}

/// The table of `tyre steady` for the state `s` of `tyre` under `reading`.
pub fn steady(tyre: &Tyre, reading: Reading, s: &SteadyState) -> String {
    let op = &s.operating_point;
    let mut out = String::new();
    out.push_str(&format!("tyre: {}", tyre.name()));
    if !tyre.description().is_empty() {
        out.push_str(&format!(" — {}", tyre.description()));
    }
    out.push('\n');
    let how = match s.method {
        SteadyMethod::Exact => "exact solution of the linearised problem (problem E, D3.10)",
        SteadyMethod::ClosedForm => "the paper's first-order closed forms, corrected (D3.23, D4.5)",
        SteadyMethod::Finite => "the finite-deformation theory (D6)",
    };
    out.push_str(&format!(
        "theory: {}, method: {} — {how}; sidewall law: {}; reading of (1.12): {}\n\n",
        theory_name(s.method.theory()),
        method_name(s.method),
        tyre.sidewall_law().name(),
        reading.name()
    ));

    if !s.warnings.is_empty() {
        out.push_str(&format!(
            "WARNING: this state leaves the model's small-deformation validity ({} warning{}):\n",
            s.warnings.len(),
            if s.warnings.len() == 1 { "" } else { "s" }
        ));
        for w in &s.warnings {
            out.push_str(&format!("  ! {}\n", warning_line(w)));
        }
        out.push('\n');
    }

    let leading = match op.direction {
        Direction::Forward => 0,
        Direction::Backward => 1,
    };
    let mut t = Table::new("Operating point");
    t.row(["vertical load", "P", &num(op.load, SIG), "N", ""])
        .row([
            "longitudinal force",
            "F1",
            &num(op.longitudinal_force, SIG),
            "N",
            "",
        ])
        .row([
            "slip angle".to_string(),
            "ε".to_string(),
            deg(op.slip_angle),
            "deg".to_string(),
            format!("= {} rad", num(op.slip_angle, SIG)),
        ])
        .row(["speed", "c", &num(op.speed, SIG), "m/s", ""]);
    match op.path_radius {
        None => t.row(["path", "", "straight", "", ""]),
        Some(r) => t.row(["path: circle of radius", "R", &num(r, SIG), "m", ""]),
    };
    t.row([
        "rolling direction",
        "",
        match op.direction {
            Direction::Forward => "forward",
            Direction::Backward => "backward",
        },
        "",
        if leading == 0 {
            "leading edge α1 (front)"
        } else {
            "leading edge α2 (rear)"
        },
    ]);
    match op.closure {
        LateralClosure::LeadingEdge => t.row([
            "lateral closure",
            "",
            "leading-edge",
            "",
            "no lateral kink at the leading edge (D3.11); F2 is an output",
        ]),
        LateralClosure::Paper { lateral_force } => t.row([
            "lateral closure".to_string(),
            String::new(),
            "paper".to_string(),
            String::new(),
            format!(
                "F2 = {} N given; the lateral offset of the contact line is the output",
                num(lateral_force, SIG)
            ),
        ]),
    };
    out.push_str(&t.render());
    out.push('\n');

    let r = tyre.geometry().tread_radius();
    let mut c = Table::new("Contact (α = 0 at the bottom, α < 0 in front of the axle)");
    c.row(["", "", "rad", "deg", ""]);
    for (k, (name, a)) in [("front edge", s.alpha1), ("rear edge", s.alpha2)]
        .into_iter()
        .enumerate()
    {
        c.row([
            name.to_string(),
            format!("α{}", k + 1),
            num(a, SIG),
            deg(a),
            if k == leading { "leading" } else { "trailing" }.to_string(),
        ]);
    }
    c.row([
        "contact length".to_string(),
        "r(α2 − α1)".to_string(),
        num(s.contact_length * 1e3, SIG),
        "mm".to_string(),
        String::new(),
    ])
    .row([
        "contact centre behind the axle".to_string(),
        "r(α1 + α2)/2".to_string(),
        num(tidy(s.contact_centre_shift, r) * 1e3, SIG),
        "mm".to_string(),
        String::new(),
    ]);
    out.push_str(&c.render());
    out.push('\n');

    let mut d = Table::new("Deformation (dimensionless, displacement / r)");
    d.row([
        "longitudinal shift of the contact line".to_string(),
        "d1".to_string(),
        num(tidy(s.d1, 1.0), SIG),
        format!("r·d1 = {} mm", num(r * tidy(s.d1, 1.0) * 1e3, SIG)),
    ])
    .row([
        "radial deflection of the wheel centre".to_string(),
        "d2".to_string(),
        num(s.d2, SIG),
        format!("deflection r·d2 = {} mm", num(r * s.d2 * 1e3, SIG)),
    ])
    .row([
        "lateral offset of the contact line".to_string(),
        "d3".to_string(),
        num(tidy(s.d3, 1.0), SIG),
        format!("r·d3 = {} mm", num(r * tidy(s.d3, 1.0) * 1e3, SIG)),
    ]);
    if let Some(delta) = s.delta {
        d.row([
            "on the circle: δ of (4.5)".to_string(),
            "δ".to_string(),
            num(delta, SIG),
            String::new(),
        ]);
    }
    if let Some(delta1) = s.delta1 {
        d.row([
            "on the circle: δ1 = Ω/ω − R/r".to_string(),
            "δ1".to_string(),
            num(delta1, SIG),
            String::new(),
        ]);
    }
    if let Some(ratio) = s.spin_ratio {
        d.row([
            "spin of the wheel / yaw rate".to_string(),
            "Ω/ω".to_string(),
            num(ratio, SIG),
            String::new(),
        ]);
    }
    out.push_str(&d.render());
    out.push('\n');

    let l = &s.loads;
    let (fs, ms) = (l.p.abs().max(1.0), l.p.abs().max(1.0) * r);
    let mut f = Table::new(
        "Forces and moments applied to the disc, (2.8) (the paper's signs and axes: x1 heading, x2 axle, x3 vertical)",
    );
    f.row(["longitudinal force", "F1", &num(tidy(l.f1, fs), SIG), "N"])
        .row(["lateral force", "F2", &num(tidy(l.f2, fs), SIG), "N"])
        .row(["vertical load", "P", &num(tidy(l.p, fs), SIG), "N"])
        .row([
            "moment about the axle",
            "M2",
            &num(tidy(l.m2, ms), SIG),
            "N·m",
        ])
        .row([
            "moment about the vertical",
            "M3",
            &num(tidy(l.m3, ms), SIG),
            "N·m",
        ]);
    out.push_str(&f.render());
    out.push('\n');

    let mut e = Table::new("Concentrated reactions of the plane at the contact edges (2.5), N");
    e.row(["edge", "α (rad)", "ν1", "ν2", "ν3"]);
    for (k, er) in s.edge_reactions.iter().enumerate() {
        e.row([
            format!("α{}", k + 1),
            num(er.alpha, SIG),
            num(er.nu1, SIG),
            num(er.nu2, SIG),
            num(er.nu3, SIG),
        ]);
    }
    out.push_str(&e.render());
    out.push_str(&format!(
        "\n(the tread shape U, V, W ({} samples), tension and distributed contact reactions: --json)\n",
        s.shape.alpha.len()
    ));
    if !s.warnings.is_empty() {
        out.push_str(&format!(
            "\nWARNING: {} validity warning{} (see the top).\n",
            s.warnings.len(),
            if s.warnings.len() == 1 { "" } else { "s" }
        ));
    }
    out
}
