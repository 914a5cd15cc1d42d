//! The closed forms of straight rolling at a slip angle `ε`: the first-order in-plane state
//! (D3.23) and the lateral field in closed form (D3.17) with `W_c = −sin ε·α + d3`.

use std::f64::consts::PI;

use super::assemble::assemble;
use super::lateral::Lateral;
use crate::steady::{LateralClosure, OperatingPoint, RollingTyre, SteadyError, SteadyState};

/// Straight rolling by the corrected closed forms:
/// * in plane: [`in_plane`](super::in_plane::in_plane) (D3.23), `F1` and `P` as given, `M2 = −rF1` (D3.22, (3.10));
/// * lateral, closure (D3.11): `F2 = C_Fα sin ε`, `C_Fα = 2c_y (σ + a coth γh)²` (D3.19) with
///   `a = r(α2 − α1)/2`, and `d3 = sin ε (α1 + α2)/2 − sin ε (1/γ + ℓ coth γh) coth γh`
///   (D3.17; for backward rolling the closure sits at α2 and both `F2` and the second term of
///   `d3` change sign);
/// * lateral, paper's reading: `F2` given, `2d3 = (coth πγ/γ) rF2/n0 + sin ε (α1 + α2)` (D3.23,
///   (3.11) line 4 with the factor `1/γ` of E3.8);
/// * `M3` from (D3.18), which for a centred contact is (D3.20).
pub(super) fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<SteadyState, SteadyError> {
    let (ce, s) = (point.slip_angle.cos(), point.slip_angle.sin());
    let (_, ip, _) = super::first_order_in_plane(tyre, point, ce)?;
    let n = &tyre.coefficients;
    let r = tyre.tread_radius;
    let gamma = tyre.derived().gamma;
    let [a1, a2] = ip.alpha;
    let q = [0.0, -s, 0.0];
    let offset = match point.closure {
        LateralClosure::LeadingEdge => None,
        LateralClosure::Paper { lateral_force } => Some(
            0.5 * ((PI * gamma).tanh().recip() / gamma * r * lateral_force / n.n0 + s * (a1 + a2)),
        ),
    };
    let lat = Lateral::new(gamma, ip.alpha, q, point.direction, offset);
    let f2 = match point.closure {
        LateralClosure::LeadingEdge => -n.n3 / r * lat.ring_integral(),
        LateralClosure::Paper { lateral_force } => lateral_force,
    };
    Ok(assemble(tyre, point, &ip, &lat, f2, ce))
}

#[cfg(test)]
mod tests {
    use super::super::constants::{h_constants, slow_fast_roots};
    use super::super::testing::{passenger, rel};
    use super::*;
    use crate::steady::Direction;

    /// At P = 1 N: `α2 − α1 = −Pr/(n0 + n12(1 − cos ε))` (E3.13), and the closure gives `C_Fα = 2c_y(σ + a)²` (D3.19 with
    /// `coth γh = 1 + O(10⁻¹⁶)`) to 1e-6.
    #[test]
    fn small_load_cornering_stiffness_is_the_string_value() {
        let t = passenger();
        let der = t.derived();
        let eps = 1e-3;
        let st = solve(&t, &OperatingPoint::straight(1.0, eps)).unwrap();
        let n0 = t.coefficients.n0;
        let n12 = t.coefficients.n12;
        let len = -t.tread_radius / (n0 + n12 * (1.0 - eps.cos()));
        assert!(rel(st.alpha2 - st.alpha1, len) < 1e-14);
        let a = 0.5 * st.contact_length;
        let string = 2.0 * der.lateral_stiffness * (der.relaxation_length + a).powi(2);
        assert!(rel(st.loads.f2 / eps.sin(), string) < 1e-6);
    }

    /// The closed-form M3 (D3.18) reduces to (D3.20) for a centred contact, and the
    /// first-order edge reactions satisfy (3.9) lines 1–4 as corrected (E3.5, E3.6) and the
    /// first-order (2.5).
    #[test]
    fn moment_and_reactions_follow_the_printed_lines() {
        let t = passenger();
        let n = t.coefficients;
        let r = t.tread_radius;
        let eps = 0.02_f64;
        let (s, ce) = eps.sin_cos();
        let st = solve(&t, &OperatingPoint::straight(50.0, eps)).unwrap();
        let ell = 0.5 * (st.alpha2 - st.alpha1);
        let g = t.derived().gamma;
        let coth = 1.0 / (g * (PI - ell)).tanh();
        let m3 = 2.0 * s * (n.n0 * ell.sin() * (1.0 + g * ell * coth) - n.n3 * ell.powi(3) / 3.0);
        assert!(rel(st.loads.m3, m3) < 1e-12, "{} {}", st.loads.m3, m3);

        let mut pt = OperatingPoint::straight(50.0, eps);
        pt.longitudinal_force = 20.0;
        pt.speed = 25.0;
        let st = solve(&t, &pt).unwrap();
        let g0 = t.g0(pt.speed);
        let (d1, d2) = slow_fast_roots(&t);
        let [h1, h2, h3, h4, h5, h6] = h_constants(d1, d2).h;
        let (a1, a2) = (st.alpha1, st.alpha2);
        let e = &st.edge_reactions;
        let k = 2.0 * st.d1 - (1.0 - ce) * (a1 + a2);
        let lines = [
            (
                r / n.n0 * (e[0].nu1 + e[1].nu1),
                ((1.0 - ce) * (1.0 + h1) - g0 / n.n0 * ce) * (a2 - a1) + 2.0 * h2 * st.d2,
            ),
            (
                r / n.n0 * (e[0].nu1 - e[1].nu1),
                k * (1.0 + h3) + g0 / n.n0 * ce * (a1 + a2),
            ),
            (r / n.n0 * (e[0].nu3 + e[1].nu3), -k * h4),
            (
                r / n.n0 * (e[0].nu3 - e[1].nu3),
                2.0 - 2.0 * g0 * ce / n.n0
                    - 2.0 * (1.0 + (n.n1 + n.n12) / n.n0 + h5) * st.d2
                    - (1.0 - ce) * h6 * (a2 - a1),
            ),
        ];
        for (i, (got, want)) in lines.iter().enumerate() {
            assert!(
                (got - want).abs() < 1e-9 * want.abs().max(1.0),
                "line {}: {got} {want}",
                i + 1
            );
        }
        // F1 = −(ν31 + ν32) (3.10), and (2.5) at first order, ν1k = −ν3k⁽⁰⁾ α_k with
        // ν3k⁽⁰⁾ = σ_k (n0 − g0)/r (D3.13), which is exact in this scheme.
        assert!(rel(-(e[0].nu3 + e[1].nu3), pt.longitudinal_force) < 1e-9);
        for (k, sk) in [(0, 1.0), (1, -1.0)] {
            let want = -sk * (n.n0 - g0) / r * st.edge_reactions[k].alpha;
            assert!(rel(e[k].nu1, want) < 1e-9, "edge {k}: {} {want}", e[k].nu1);
        }
    }

    /// Backward rolling moves the closure to α2: F2 changes sign, M3 does not (mirror
    /// α → −α of the forward state at −ε).
    #[test]
    fn backward_rolling_mirrors_the_lateral_solution() {
        let t = passenger();
        let fwd = solve(&t, &OperatingPoint::straight(100.0, 0.01)).unwrap();
        let mut pt = OperatingPoint::straight(100.0, 0.01);
        pt.direction = Direction::Backward;
        let bwd = solve(&t, &pt).unwrap();
        assert!(rel(bwd.loads.f2, -fwd.loads.f2) < 1e-12);
        assert!(rel(bwd.loads.m3, fwd.loads.m3) < 1e-12);
        assert!(rel(bwd.d3, -fwd.d3) < 1e-12);
    }
}
