//! The JSON object of `tyre steady --json` (README: "JSON output of `tyre steady --json`"):
//! radians and SI units, the units in the keys.

use serde::Serialize;
use tyre::steady::{
    Direction, LateralClosure, OperatingPoint, SteadyMethod, SteadyState, ValidityWarning,
};
use tyre::{Reading, Tyre};

use crate::text::theory_name;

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

/// The JSON object of `tyre steady --json` (README: "JSON output of `tyre steady --json`").
#[derive(Serialize)]
#[allow(non_snake_case)]
pub struct SteadyJson<'a> {
    tyre: &'a str,
    reading: &'static str,
    theory: &'static str,
    sidewall: &'static str,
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

/// The JSON object of `tyre steady --json` for the state `s` of `tyre` under `reading`; its
/// `theory` is the state's, its `sidewall` the tyre's law ([`Tyre::sidewall_law`]).
pub fn steady<'a>(tyre: &'a Tyre, reading: Reading, s: &'a SteadyState) -> SteadyJson<'a> {
    let leading = match s.operating_point.direction {
        Direction::Forward => 0,
        Direction::Backward => 1,
    };
    SteadyJson {
        tyre: tyre.name(),
        reading: reading.name(),
        theory: theory_name(s.method.theory()),
        sidewall: tyre.sidewall_law().name(),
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
