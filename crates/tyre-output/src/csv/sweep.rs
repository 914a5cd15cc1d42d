//! The CSV of `tyre sweep`: one row per operating point, the failed points with empty values
//! and the error in the `warnings` column.

use std::fmt::Write as _;

use tyre::steady::{SteadyError, SteadyState};

use crate::text::{csv_field, csv_number};

/// The CSV header of straight rolling: each column with its unit.
pub const HEADER: &str = "slip_angle_deg,load_n,speed_m_s,alpha1_rad,alpha2_rad,contact_length_m,d1,d2,d3,F1_n,F2_n,P_n,M2_n_m,M3_n_m";

/// Extra columns on a circle (`--path-radius`).
pub const CIRCLE_HEADER: &str = "delta,delta1,spin_ratio";

/// The CSV line (with its newline) of the point `(ε in deg, P, c)` and its result, and the
/// error message if it failed.
pub fn row(
    (e, p, c): (f64, f64, f64),
    r: &Result<SteadyState, SteadyError>,
    circle: bool,
) -> (String, Option<String>) {
    let mut text = String::with_capacity(320);
    let _ = write!(
        text,
        "{},{},{}",
        csv_number(e),
        csv_number(p),
        csv_number(c)
    );
    match r {
        Ok(s) => {
            let l = &s.loads;
            for x in [
                s.alpha1,
                s.alpha2,
                s.contact_length,
                s.d1,
                s.d2,
                s.d3,
                l.f1,
                l.f2,
                l.p,
                l.m2,
                l.m3,
            ] {
                let _ = write!(text, ",{}", csv_number(x));
            }
            if circle {
                for x in [s.delta, s.delta1, s.spin_ratio] {
                    let _ = write!(text, ",{}", x.map(csv_number).unwrap_or_default());
                }
            }
            let warnings: Vec<String> = s
                .warnings
                .iter()
                .map(|w| {
                    format!(
                        "{} = {} > {}",
                        w.quantity,
                        csv_number(w.value),
                        csv_number(w.limit)
                    )
                })
                .collect();
            let _ = writeln!(text, ",{}", csv_field(&warnings.join("; ")));
            (text, None)
        }
        Err(err) => {
            let empty = if circle { 14 } else { 11 };
            text.push_str(&",".repeat(empty));
            let _ = writeln!(text, ",{}", csv_field(&format!("error: {err}")));
            (text, Some(err.to_string()))
        }
    }
}
