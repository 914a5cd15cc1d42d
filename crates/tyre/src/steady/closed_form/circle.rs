//! The closed forms on a circle of radius R (D4.5, at `g0 = 0`): the straight in-plane state at
//! `ε = 0` with `d1 = (R/r)δ` (D4.2) and the lateral field in closed form (D3.17) with the
//! contact parabola `W_c = −δ1 + (κ/2)(α + δ/κ)²`.

use std::f64::consts::{PI, TAU};

use super::assemble::assemble;
use super::lateral::Lateral;
use crate::steady::{
    LateralClosure, OperatingPoint, RollingTyre, SteadyError, SteadyState, ValidityWarning,
};

/// Largest share of the turn-slip force that the omitted tread inertia may reach before the
/// circle's closed form warns (1 %).
const INERTIA_LIMIT: f64 = 0.01;

/// Circle of radius R (D4.5, at `g0 = 0`; the `g0` terms of (4.8) are **not adopted**, because
/// the free tread's yaw inertia (D4.4) is missing from the paper's free shape, E4.4):
/// * `δ = F1 r²/(2 n0 R H4)` (from `F1 = +2n0 R H4 δ/r²`, sign corrected, E4.2), `M2 = −rF1`;
/// * `α1 + α2 = −2(1 + H3)(R/r)δ`, `α2 − α1 = −Pr/n0`, `d2 = +(α2 − α1)/(2H2)` (E4.3) — the
///   straight in-plane state at ε = 0 with `d1 = (R/r)δ` (D4.2);
/// * closure: `W_c = −δ1 + (κ/2)(α + δ/κ)²`, `κ = r/R` (D4.2), leading-edge closure, giving
///   `F2 = mRω² + C_Fφ/R`, `C_Fφ = 2c_y a(σ² + σa coth γh + a²/3)` for a centred contact
///   (D4.9), `ω = c/R`, and `δ1` from the same solution;
/// * paper's reading: `F2` given, `δ1` from `F2 = mRω² − 2(n0/r)γ δ1 th πγ` ((4.8), D4.5).
///
/// On the circle `d1` reports `(R/r)δ` (the same unknown, D4.2) and `d3` reports `−δ1`.
pub(super) fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    radius: f64,
) -> Result<SteadyState, SteadyError> {
    let (hc, ip, _) = super::first_order_in_plane(tyre, point, 1.0)?;
    let n = &tyre.coefficients;
    let r = tyre.tread_radius;
    let gamma = tyre.derived().gamma;
    let f1 = point.longitudinal_force;
    let kappa = r / radius;
    let delta = f1 * r * r / (2.0 * n.n0 * radius * hc.h[3]);
    let omega = point.speed / radius;
    let centripetal = tyre.wheel_mass * radius * omega * omega;
    // W_c = −δ1 + (κ/2)(α − α0)², α0 = −δ/κ.
    let a0 = -delta / kappa;
    let q = [0.5 * kappa * a0 * a0, -kappa * a0, 0.5 * kappa];
    let offset = match point.closure {
        LateralClosure::LeadingEdge => None,
        LateralClosure::Paper { lateral_force } => {
            let delta1 =
                -(lateral_force - centripetal) * r / (2.0 * n.n0 * gamma * (PI * gamma).tanh());
            Some(-delta1)
        }
    };
    let lat = Lateral::new(gamma, ip.alpha, q, point.direction, offset);
    let f2 = match point.closure {
        LateralClosure::LeadingEdge => centripetal - n.n3 / r * lat.ring_integral(),
        LateralClosure::Paper { lateral_force } => lateral_force,
    };
    let mut state = assemble(tyre, point, &ip, &lat, f2, 1.0);
    // The closed form of the circle is the g0 = 0 scheme (E4.4): its g0 terms of (4.8) are
    // not consistent, and its free shape leaves out the tread's inertial loads (D4.4), of
    // the size of the tread's centripetal force 2πρ r c²/R.
    let tread_centripetal = TAU * tyre.tread_density * r * point.speed.powi(2) / radius.abs();
    let turn_slip = (f2 - tyre.wheel_mass * point.speed.powi(2) / radius).abs();
    let ratio = tread_centripetal / turn_slip.max(f64::MIN_POSITIVE);
    if ratio > INERTIA_LIMIT {
        state.warnings.push(ValidityWarning {
            quantity: "2πρ r c²/R / |F2 − m c²/R|".into(),
            value: ratio,
            limit: INERTIA_LIMIT,
            message: format!(
                "the closed form on a circle is the g0 = 0 scheme: its speed terms are \
                 not consistent and its tread shape omits the tread's inertial loads, of the \
                 size of the tread's centripetal force ({tread_centripetal:.4} N at this \
                 speed; E4.4, D4.4): its F2 and δ1 are valid at low speed only; use the \
                 exact method"
            ),
        });
    }
    let delta1 = -lat.c;
    state.delta = Some(delta);
    state.delta1 = Some(delta1);
    state.spin_ratio = Some(radius / r + delta1);
    Ok(state)
}

#[cfg(test)]
mod tests {
    use super::super::solve;
    use super::super::testing::{passenger, rel};
    use super::*;

    /// Circle with the closure, F1 = 0: `F2 − mRω² = C_Fφ/R` (D4.9).
    #[test]
    fn circle_turn_slip_force() {
        let t = passenger();
        let der = t.derived();
        let mut pt = OperatingPoint::straight(300.0, 0.0);
        pt.path_radius = Some(20.0);
        let st = solve(&t, &pt).unwrap();
        let a = 0.5 * st.contact_length;
        let (sig, cy) = (der.relaxation_length, der.lateral_stiffness);
        let h = PI - 0.5 * (st.alpha2 - st.alpha1);
        let coth = 1.0 / (der.gamma * h).tanh();
        let cfphi = 2.0 * cy * a * (sig * sig + sig * a * coth + a * a / 3.0);
        let omega = pt.speed / 20.0;
        let want = t.wheel_mass * 20.0 * omega * omega + cfphi / 20.0;
        assert!(rel(st.loads.f2, want) < 1e-10, "{} {}", st.loads.f2, want);
        assert!(st.delta.unwrap().abs() < 1e-15);
        // Paper's reading with that F2 returns the same δ1 only to first order; it must at
        // least reproduce the given force.
        pt.closure = LateralClosure::Paper {
            lateral_force: st.loads.f2,
        };
        let sp = solve(&t, &pt).unwrap();
        assert_eq!(sp.loads.f2, st.loads.f2);
    }

    /// The circle's closed form is the g0 = 0 scheme (E4.4): at speed it must say that the
    /// tread's centripetal load is missing, and at a crawl it must not.
    #[test]
    fn circle_at_speed_warns_about_the_missing_tread_inertia() {
        let t = passenger();
        let at = |speed: f64| {
            let point = OperatingPoint {
                speed,
                path_radius: Some(1000.0),
                ..OperatingPoint::straight(300.0, 0.0)
            };
            solve(&t, &point).unwrap().warnings
        };
        let inertia = |w: &[ValidityWarning]| w.iter().any(|w| w.quantity.starts_with("2πρ"));
        assert!(inertia(&at(10.0)));
        assert!(!inertia(&at(1e-5)));
    }
}
