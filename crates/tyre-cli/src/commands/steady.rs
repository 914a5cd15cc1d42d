//! `tyre steady`: the steady state of the wheel at one operating point (sections 3 and 4 of
//! the paper; derivation `docs/derivation-steady.md`).
//!
//! Degrees at the interface (`--slip-angle-deg`, labelled columns), radians inside and in the
//! JSON output.

use std::io::Write;

use serde::Serialize;
use tyre::steady::{
    self, Direction, LateralClosure, OperatingPoint, RollingTyre, SteadyError, SteadyMethod,
    SteadyState, ValidityWarning,
};
use tyre::{Reading, Tyre};

use crate::cli::{ClosureArg, PointArgs, SteadyArgs};
use crate::output::{num, Table};
use crate::Failure;

/// Significant digits in the table.
const SIG: usize = 6;

/// Exit status for a solver error: 2 for input the solver rejects (invalid input, unsuitable
/// tyre), 1 for a failure to converge (or anything else).
pub fn exit_status(e: &SteadyError) -> u8 {
    match e {
        SteadyError::InvalidInput { .. } | SteadyError::UnsuitableTyre { .. } => 2,
        _ => 1,
    }
}

/// The operating point from the command line: `load` in N, `slip_angle_deg` in degrees,
/// `speed` in m/s, the rest from `point`.
pub fn operating_point(
    load: f64,
    slip_angle_deg: f64,
    speed: f64,
    point: &PointArgs,
) -> Result<OperatingPoint, Failure> {
    // Checked here, in the unit the user typed; the library checks the radians again.
    if !(slip_angle_deg.is_finite() && slip_angle_deg.abs() < 90.0) {
        return Err(Failure::Usage(format!(
            "--slip-angle-deg = {slip_angle_deg} deg is not valid: finite, |ε| < 90 deg"
        )));
    }
    let closure = match (point.closure, point.lateral_force) {
        (ClosureArg::LeadingEdge, None) => LateralClosure::LeadingEdge,
        (ClosureArg::Paper, Some(f2)) => LateralClosure::Paper { lateral_force: f2 },
        (ClosureArg::LeadingEdge, Some(f2)) => {
            return Err(Failure::Usage(format!(
                "--lateral-force {f2} is only an input with --closure paper; under the default \
                 --closure leading-edge the lateral force F2 is an output"
            )))
        }
        (ClosureArg::Paper, None) => {
            return Err(Failure::Usage(
                "--closure paper needs the lateral force F2: give --lateral-force F2 (N)".into(),
            ))
        }
    };
    Ok(OperatingPoint {
        load,
        longitudinal_force: point.longitudinal_force,
        slip_angle: slip_angle_deg.to_radians(),
        speed,
        path_radius: point.path_radius,
        direction: Direction::from(point.direction),
        closure,
    })
}

/// The operating point of `tyre steady` / `tyre shape` options.
pub fn point_of(args: &crate::cli::SteadyPointArgs) -> Result<OperatingPoint, Failure> {
    operating_point(args.load, args.slip_angle_deg, args.speed, &args.point)
}

/// Runs `tyre steady`.
pub fn run(args: &SteadyArgs) -> Result<(), Failure> {
    let tyre = super::load_tyre(&args.tyre)?;
    let reading = Reading::from(args.tyre.reading);
    let point = point_of(&args.state)?;
    let method = SteadyMethod::from(args.state.point.method);
    let rolling = RollingTyre::new(&tyre, reading);
    let state = steady::solve(&rolling, &point, method)?;
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer_pretty(&mut out, &json(&tyre, reading, &state))?;
        writeln!(out)?;
    } else {
        out.write_all(table(&tyre, reading, &state).as_bytes())?;
    }
    out.flush()?;
    Ok(())
}

/// `name` of the method, as on the command line.
pub fn method_name(m: SteadyMethod) -> &'static str {
    match m {
        SteadyMethod::Exact => "exact",
        SteadyMethod::ClosedForm => "closed-form",
    }
}

/// One line per warning, `quantity = value (limit …): message`.
pub fn warning_line(w: &ValidityWarning) -> String {
    format!("{}: {}", warning_short(w), w.message)
}

/// `quantity = value (limit …)`.
pub fn warning_short(w: &ValidityWarning) -> String {
    format!(
        "{} = {} (limit {})",
        w.quantity,
        num(w.value, 4),
        num(w.limit, 4)
    )
}

/// `x`, or 0 when it is round-off against `scale` (for the table only; JSON keeps every digit).
fn tidy(x: f64, scale: f64) -> f64 {
    if x.abs() <= 1e-10 * scale.abs() {
        0.0
    } else {
        x
    }
}

// ---------------------------------------------------------------------------------------------
// Table

fn deg(x: f64) -> String {
    num(x.to_degrees(), SIG)
}

fn table(tyre: &Tyre, reading: Reading, s: &SteadyState) -> String {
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
    };
    out.push_str(&format!(
        "method: {} — {how}; reading of (1.12): {}\n\n",
        method_name(s.method),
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

// ---------------------------------------------------------------------------------------------
// JSON (README: "JSON output of `tyre steady --json`")

/// The operating point, with units in the keys.
#[derive(Serialize)]
pub struct PointJson {
    load_n: f64,
    longitudinal_force_n: f64,
    slip_angle_rad: f64,
    slip_angle_deg: f64,
    speed_m_s: f64,
    path_radius_m: Option<f64>,
    direction: Direction,
    closure: &'static str,
    lateral_force_n: Option<f64>,
}

impl From<&OperatingPoint> for PointJson {
    fn from(op: &OperatingPoint) -> Self {
        let (closure, lateral_force_n) = match op.closure {
            LateralClosure::LeadingEdge => ("leading-edge", None),
            LateralClosure::Paper { lateral_force } => ("paper", Some(lateral_force)),
        };
        Self {
            load_n: op.load,
            longitudinal_force_n: op.longitudinal_force,
            slip_angle_rad: op.slip_angle,
            slip_angle_deg: op.slip_angle.to_degrees(),
            speed_m_s: op.speed,
            path_radius_m: op.path_radius,
            direction: op.direction,
            closure,
            lateral_force_n,
        }
    }
}

#[derive(Serialize)]
struct EdgeJson {
    edge: &'static str,
    leading: bool,
    alpha_rad: f64,
    nu1_n: f64,
    nu2_n: f64,
    nu3_n: f64,
}

#[derive(Serialize)]
struct ContactReactionJson {
    alpha_rad: f64,
    mu1_n_per_rad: f64,
    mu2_n_per_rad: f64,
    mu3_n_per_rad: f64,
}

#[derive(Serialize)]
struct ShapeJson<'a> {
    alpha: &'a [f64],
    #[serde(rename = "U")]
    u: &'a [f64],
    #[serde(rename = "V")]
    v: &'a [f64],
    #[serde(rename = "W")]
    w: &'a [f64],
    in_contact: &'a [bool],
    tension_n: &'a [Option<f64>],
}

#[derive(Serialize)]
#[allow(non_snake_case)]
struct SteadyJson<'a> {
    tyre: &'a str,
    reading: &'static str,
    method: SteadyMethod,
    operating_point: PointJson,
    alpha1: f64,
    alpha2: f64,
    d1: f64,
    d2: f64,
    d3: f64,
    delta: Option<f64>,
    delta1: Option<f64>,
    spin_ratio: Option<f64>,
    F1: f64,
    F2: f64,
    P: f64,
    M2: f64,
    M3: f64,
    contact_length_m: f64,
    contact_centre_shift_m: f64,
    deflection_m: f64,
    edge_reactions: Vec<EdgeJson>,
    contact_reactions: Vec<ContactReactionJson>,
    shape: ShapeJson<'a>,
    warnings: &'a [ValidityWarning],
}

fn json<'a>(tyre: &'a Tyre, reading: Reading, s: &'a SteadyState) -> SteadyJson<'a> {
    let leading = match s.operating_point.direction {
        Direction::Forward => 0,
        Direction::Backward => 1,
    };
    SteadyJson {
        tyre: tyre.name(),
        reading: reading.name(),
        method: s.method,
        operating_point: PointJson::from(&s.operating_point),
        alpha1: s.alpha1,
        alpha2: s.alpha2,
        d1: s.d1,
        d2: s.d2,
        d3: s.d3,
        delta: s.delta,
        delta1: s.delta1,
        spin_ratio: s.spin_ratio,
        F1: s.loads.f1,
        F2: s.loads.f2,
        P: s.loads.p,
        M2: s.loads.m2,
        M3: s.loads.m3,
        contact_length_m: s.contact_length,
        contact_centre_shift_m: s.contact_centre_shift,
        deflection_m: tyre.geometry().tread_radius() * s.d2,
        edge_reactions: s
            .edge_reactions
            .iter()
            .enumerate()
            .map(|(k, e)| EdgeJson {
                edge: if k == 0 { "alpha1" } else { "alpha2" },
                leading: k == leading,
                alpha_rad: e.alpha,
                nu1_n: e.nu1,
                nu2_n: e.nu2,
                nu3_n: e.nu3,
            })
            .collect(),
        contact_reactions: s
            .contact_reactions
            .iter()
            .map(|&[alpha_rad, mu1, mu2, mu3]| ContactReactionJson {
                alpha_rad,
                mu1_n_per_rad: mu1,
                mu2_n_per_rad: mu2,
                mu3_n_per_rad: mu3,
            })
            .collect(),
        shape: ShapeJson {
            alpha: &s.shape.alpha,
            u: &s.shape.radial,
            v: &s.shape.circumferential,
            w: &s.shape.lateral,
            in_contact: &s.shape.in_contact,
            tension_n: &s.shape.tension,
        },
        warnings: &s.warnings,
    }
}
