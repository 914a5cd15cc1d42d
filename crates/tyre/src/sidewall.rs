//! Sidewall kinematics: the displacement of every point of the sidewall in terms of the tread
//! displacements `u, v, w` (section 1 of the paper; derivation chapter D1).
//!
//! Notation (paper → Rust): `u_1, u_2, u_3` → [`SidewallDisplacement`] `normal, meridional,
//! circumferential` (displacement / b along η1, η2, η3); `u, v, w` → [`TreadDisplacement`]
//! `radial, circumferential, lateral` (displacement / r); `f, g` → [`Sidewall::shape_f`],
//! [`Sidewall::shape_g`]; `z_1` → [`Sidewall::normal_correction`]; `ψ` → `psi` (rad).
//!
//! Each half-fibre (`0 ≤ ψ ≤ ψ0` and `−ψ0 ≤ ψ ≤ 0`) is solved on its own: the curvature
//! hypothesis (1.7) with the four end conditions (1.8) fixes the first-order field (1.9); the
//! second-order normal correction (1.12) has three free constants on each half (two homogeneous
//! solutions and the change of fibre curvature) fixed by three conditions (D1.5): the correction
//! vanishes at the bead and at the tread point, and the fibre keeps its length.

use crate::geometry::TorusGeometry;

/// How to read the second-order normal correction (1.12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Reading {
    /// The reading derived in D1.5 (default): (1.12) with the unknown change of fibre
    /// curvature on its right-hand side and the fibre-length condition that fixes it.
    #[default]
    Consistent,
    /// (1.12) exactly as printed: no curvature constant, only `z_1 = 0` at `ψ = 0, ±ψ0`. The
    /// half-fibres then change length at second order; kept for comparison only (erratum E1.3).
    Printed,
}

impl Reading {
    /// Lower-case name as used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Reading::Consistent => "consistent",
            Reading::Printed => "printed",
        }
    }
}

/// Displacement of the tread line at one `φ`, scaled by the tread radius `r` (dimensionless):
/// `u` radial (outward), `v` circumferential (towards increasing φ), `w` lateral (along the
/// axle, towards `ψ > 0`); see (1.4).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TreadDisplacement {
    /// `u`: radial displacement / r.
    pub radial: f64,
    /// `v`: circumferential displacement / r.
    pub circumferential: f64,
    /// `w`: lateral displacement / r.
    pub lateral: f64,
}

/// Displacement of a sidewall point, scaled by the tube radius `b`, in the toroidal frame
/// `η1` (outward normal), `η2` (meridian tangent, increasing ψ), `η3` (circumferential);
/// these are `u_1, u_2, u_3` of (1.1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SidewallDisplacement {
    /// `u_1`: normal displacement / b.
    pub normal: f64,
    /// `u_2`: meridional displacement / b.
    pub meridional: f64,
    /// `u_3`: displacement / b along η3.
    pub circumferential: f64,
}

/// A function `p0 + p1 ψ + p2 ψ² + p3 ψ³ + c cos ψ + s sin ψ` on the half-fibre `0 ≤ ψ ≤ ψ0`.
///
/// Every shape function of the first- and second-order sidewall solution has this form
/// (D1.3, D1.6), so each one is stored as its six coefficients and integrated exactly.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct HalfFibreFunction {
    pub(crate) poly: [f64; 4],
    pub(crate) cos: f64,
    pub(crate) sin: f64,
}

impl HalfFibreFunction {
    pub(crate) fn value(&self, psi: f64) -> f64 {
        let [p0, p1, p2, p3] = self.poly;
        p0 + psi * (p1 + psi * (p2 + psi * p3)) + self.cos * psi.cos() + self.sin * psi.sin()
    }

    pub(crate) fn derivative(&self) -> Self {
        let [_, p1, p2, p3] = self.poly;
        Self {
            poly: [p1, 2.0 * p2, 3.0 * p3, 0.0],
            cos: self.sin,
            sin: -self.cos,
        }
    }

    /// `∫₀^ψ` of the function, which must have no cubic term.
    fn antiderivative(&self) -> Self {
        let [p0, p1, p2, p3] = self.poly;
        debug_assert!(p3 == 0.0, "antiderivative would leave the cubic range");
        Self {
            poly: [self.sin, p0, p1 / 2.0, p2 / 3.0],
            cos: -self.sin,
            sin: self.cos,
        }
    }

    /// `∫₀^x` of the function.
    fn integral_to(&self, x: f64) -> f64 {
        let [p0, p1, p2, p3] = self.poly;
        x * (p0 + x * (p1 / 2.0 + x * (p2 / 3.0 + x * p3 / 4.0)))
            + self.cos * x.sin()
            + self.sin * (1.0 - x.cos())
    }

    fn scaled(&self, k: f64) -> Self {
        Self {
            poly: self.poly.map(|c| c * k),
            cos: self.cos * k,
            sin: self.sin * k,
        }
    }

    fn minus(&self, other: &Self) -> Self {
        Self {
            poly: std::array::from_fn(|i| self.poly[i] - other.poly[i]),
            cos: self.cos - other.cos,
            sin: self.sin - other.sin,
        }
    }

    fn polynomial(poly: [f64; 3]) -> Self {
        Self {
            poly: [poly[0], poly[1], poly[2], 0.0],
            cos: 0.0,
            sin: 0.0,
        }
    }
}

/// The second-order problem (D1.5) for one quadratic monomial of the tread fields:
/// `z1'' + z1 = −K + P(ψ)` with `P = P0 + P1 ψ + P2 ψ²` (`rhs`), and the second-order
/// fibre stretch `s2 = z1 + z2'` (D1.2) that the normal correction must cancel,
/// `s2 = S0 + S1 ψ + S2 ψ²` (`stretch`).
struct SecondOrderSource {
    rhs: [f64; 3],
    stretch: [f64; 3],
}

/// The second-order corrections of one monomial on the right half-fibre: normal `z1` and
/// meridional `z2`.
struct SecondOrderSolution {
    normal: HalfFibreFunction,
    meridional: HalfFibreFunction,
}

/// Solves the second-order problem on the right half-fibre, D1.6.
///
/// Consistent reading: `z1 = Q + K + C1 cos ψ + C2 sin ψ`, `z1(0) = z1(ψ0) = 0`, and the length
/// condition `∫₀^ψ0 z1 = ∫₀^ψ0 s2` (D1.5a), with `Q` the polynomial particular solution;
/// written in the basis `Q − Q̄ − ΔQ sin(ψ − h)/sin h + β [cos h − cos(ψ − h)]`, `h = ψ0/2`,
/// which is regular on the whole range `0 < ψ0 < π`, and `z2 = ∫₀^ψ (s2 − z1)` (D1.6b), which
/// vanishes at the bead by the length condition. Printed reading: `K = 0` and no length
/// condition (singular where `sin ψ0 = 0`), and no meridional correction, as in the paper
/// (with `z2 = ∫(s2 − z1)` the bead would slide along the meridian).
fn solve_second_order(
    source: &SecondOrderSource,
    psi0: f64,
    reading: Reading,
) -> SecondOrderSolution {
    let [s0, s1, s2] = source.rhs;
    // Particular solution of z'' + z = s2 ψ² + s1 ψ + s0.
    let q = HalfFibreFunction::polynomial([s0 - 2.0 * s2, s1, s2]);
    let stretch = HalfFibreFunction::polynomial(source.stretch);
    let q_start = q.value(0.0);
    let q_end = q.value(psi0);
    let normal = match reading {
        Reading::Consistent => {
            let h = 0.5 * psi0;
            let mean = 0.5 * (q_start + q_end);
            let half_jump = 0.5 * (q_end - q_start);
            // ∫₀^ψ0 [cos h − cos(ψ − h)] dψ = ψ0 cos h − 2 sin h  (< 0 for 0 < ψ0 < π).
            let beta = (stretch.integral_to(psi0) - q.integral_to(psi0) + psi0 * mean)
                / (psi0 * h.cos() - 2.0 * h.sin());
            HalfFibreFunction {
                poly: [q.poly[0] - mean + beta * h.cos(), q.poly[1], q.poly[2], 0.0],
                cos: half_jump - beta * h.cos(),
                sin: -half_jump * h.cos() / h.sin() - beta * h.sin(),
            }
        }
        Reading::Printed => {
            let c1 = -q_start;
            let c2 = -(q_end + c1 * psi0.cos()) / psi0.sin();
            HalfFibreFunction {
                poly: q.poly,
                cos: c1,
                sin: c2,
            }
        }
    };
    let meridional = match reading {
        Reading::Consistent => stretch.minus(&normal).antiderivative(),
        Reading::Printed => HalfFibreFunction::default(),
    };
    SecondOrderSolution { meridional, normal }
}

/// Sidewall kinematics of one tyre geometry: the first-order shape functions (1.9), (1.10) and
/// the second-order normal correction (1.12) in the chosen [`Reading`].
///
/// Functions of ψ are defined on the whole fibre `−ψ0 ≤ ψ ≤ ψ0`: the right half is stored,
/// the left half follows from the parities of D1.4 (`f` odd, `g` even; erratum E1.1).
#[derive(Debug, Clone, PartialEq)]
pub struct Sidewall {
    psi0: f64,
    tread_to_tube: f64,
    reading: Reading,
    /// `f` on the right half, already multiplied by `r/b`.
    pub(crate) f: HalfFibreFunction,
    /// `g` on the right half, already multiplied by `r/b`.
    pub(crate) g: HalfFibreFunction,
    /// Coefficients of `u², w², uw, v²` in `z_1` on the right half.
    pub(crate) z_uu: HalfFibreFunction,
    pub(crate) z_ww: HalfFibreFunction,
    pub(crate) z_uw: HalfFibreFunction,
    pub(crate) z_vv: HalfFibreFunction,
    /// Coefficients of `u², w², uw, v²` in the meridional correction `z_2` on the right half.
    t_uu: HalfFibreFunction,
    t_ww: HalfFibreFunction,
    t_uw: HalfFibreFunction,
    t_vv: HalfFibreFunction,
}

/// The three constants of (1.9): `Δ, Δ1, Δ2`.
fn deltas(psi0: f64) -> (f64, f64, f64) {
    let (s, c) = psi0.sin_cos();
    (psi0 * s - 2.0 + 2.0 * c, psi0 * c - s, 1.0 - c - psi0 * s)
}

impl Sidewall {
    /// Builds the sidewall kinematics of `geometry` in the given reading.
    pub fn new(geometry: &TorusGeometry, reading: Reading) -> Self {
        let psi0 = geometry.bead_half_angle();
        let rb = geometry.tread_to_tube_ratio();
        let (s0, c0) = psi0.sin_cos();
        let (delta, delta1, delta2) = deltas(psi0);
        // (1.9), right half, times r/(bΔ).
        let k = rb / delta;
        let f = HalfFibreFunction {
            poly: [delta1, 1.0 - c0, 0.0, 0.0],
            cos: -delta1,
            sin: delta2,
        }
        .scaled(k);
        let g = HalfFibreFunction {
            poly: [-delta2, -s0, 0.0, 0.0],
            cos: c0 - 1.0,
            sin: s0,
        }
        .scaled(k);
        // f'' + f and g'' + g are linear in ψ (D1.3): coefficients (constant, slope).
        let (fa0, fa1) = (k * delta1, k * (1.0 - c0));
        let (ga0, ga1) = (-k * delta2, -k * s0);
        // z1'' + z1 = −K − ½ (u10' − u20)² − u30'², with u10' − u20 = −(u (f''+f) + w (g''+g)),
        // u30' = (r/b) v / ψ0 on the right half; stretch s2 = −½ [(u10' − u20)² + u30'²] (D1.5).
        let product = |x0: f64, x1: f64, y0: f64, y1: f64, weight: f64| {
            // weight · (x1 ψ + x0)(y1 ψ + y0) as [const, lin, quad].
            [
                weight * x0 * y0,
                weight * (x0 * y1 + x1 * y0),
                weight * x1 * y1,
            ]
        };
        // For u², w², uw the right-hand side equals the stretch; for v² it is twice it.
        let from_square = |poly: [f64; 3]| SecondOrderSource {
            rhs: poly,
            stretch: poly,
        };
        let slope_sq = (rb / psi0).powi(2);
        let [uu, ww, uw, vv] = [
            from_square(product(fa0, fa1, fa0, fa1, -0.5)),
            from_square(product(ga0, ga1, ga0, ga1, -0.5)),
            from_square(product(fa0, fa1, ga0, ga1, -1.0)),
            SecondOrderSource {
                rhs: [-slope_sq, 0.0, 0.0],
                stretch: [-0.5 * slope_sq, 0.0, 0.0],
            },
        ]
        .map(|source| solve_second_order(&source, psi0, reading));
        Self {
            psi0,
            tread_to_tube: rb,
            reading,
            f,
            g,
            z_uu: uu.normal,
            z_ww: ww.normal,
            z_uw: uw.normal,
            z_vv: vv.normal,
            t_uu: uu.meridional,
            t_ww: ww.meridional,
            t_uw: uw.meridional,
            t_vv: vv.meridional,
        }
    }

    /// The reading of (1.12) in use.
    pub fn reading(&self) -> Reading {
        self.reading
    }

    /// `ψ0`, rad.
    pub fn bead_half_angle(&self) -> f64 {
        self.psi0
    }

    /// `r/b`.
    pub fn tread_to_tube_ratio(&self) -> f64 {
        self.tread_to_tube
    }

    /// Evaluates a right-half function at `|ψ|` with the parity `odd`.
    fn eval(func: &HalfFibreFunction, psi: f64, odd: bool) -> f64 {
        let value = func.value(psi.abs());
        if odd && psi < 0.0 {
            -value
        } else {
            value
        }
    }

    /// Evaluates the derivative of a function of parity `odd` (its derivative has the other).
    fn eval_derivative(func: &HalfFibreFunction, psi: f64, odd: bool) -> f64 {
        Self::eval(&func.derivative(), psi, !odd)
    }

    /// `f(ψ)` of (1.9) including the factor `r/b`: the meridional displacement `u_2` per unit
    /// radial tread displacement `u`. Odd in ψ (E1.1).
    pub fn shape_f(&self, psi: f64) -> f64 {
        Self::eval(&self.f, psi, true)
    }

    /// `f'(ψ)`, the derivative with respect to ψ (rad⁻¹); even.
    pub fn shape_f_derivative(&self, psi: f64) -> f64 {
        Self::eval_derivative(&self.f, psi, true)
    }

    /// `g(ψ)` of (1.9) including the factor `r/b`: `u_2` per unit lateral tread displacement
    /// `w`. Even in ψ (E1.1).
    pub fn shape_g(&self, psi: f64) -> f64 {
        Self::eval(&self.g, psi, false)
    }

    /// `g'(ψ)`; odd.
    pub fn shape_g_derivative(&self, psi: f64) -> f64 {
        Self::eval_derivative(&self.g, psi, false)
    }

    /// `f''(ψ)`; odd.
    pub fn shape_f_second_derivative(&self, psi: f64) -> f64 {
        Self::eval(&self.f.derivative().derivative(), psi, true)
    }

    /// `g''(ψ)`; even.
    pub fn shape_g_second_derivative(&self, psi: f64) -> f64 {
        Self::eval(&self.g.derivative().derivative(), psi, false)
    }

    /// ψ-derivatives of [`Sidewall::second_order_coefficients`] at ψ.
    pub fn second_order_coefficients_derivative(&self, psi: f64) -> [f64; 4] {
        [
            Self::eval_derivative(&self.z_uu, psi, false),
            Self::eval_derivative(&self.z_ww, psi, false),
            Self::eval_derivative(&self.z_uw, psi, true),
            Self::eval_derivative(&self.z_vv, psi, false),
        ]
    }

    /// The coefficients `(A11, A33, 2A13, A22)` of `z_1 = A11 u² + A33 w² + 2A13 uw + A22 v²`
    /// at ψ (D1.6). `A11, A33, A22` are even, `A13` odd.
    pub fn second_order_coefficients(&self, psi: f64) -> [f64; 4] {
        [
            Self::eval(&self.z_uu, psi, false),
            Self::eval(&self.z_ww, psi, false),
            Self::eval(&self.z_uw, psi, true),
            Self::eval(&self.z_vv, psi, false),
        ]
    }

    /// The second-order normal correction `z_1(ψ)` of (1.12) for the tread displacement
    /// `tread` (dimensionless, scaled by b).
    pub fn normal_correction(&self, psi: f64, tread: TreadDisplacement) -> f64 {
        let [uu, ww, uw, vv] = self.second_order_coefficients(psi);
        let (u, v, w) = (tread.radial, tread.circumferential, tread.lateral);
        uu * u * u + ww * w * w + uw * u * w + vv * v * v
    }

    /// First-order sidewall displacement (1.9), (1.10) at ψ for the tread displacement `tread`.
    pub fn first_order_displacement(
        &self,
        psi: f64,
        tread: TreadDisplacement,
    ) -> SidewallDisplacement {
        let (u, v, w) = (tread.radial, tread.circumferential, tread.lateral);
        SidewallDisplacement {
            normal: -u * self.shape_f_derivative(psi) - w * self.shape_g_derivative(psi),
            meridional: u * self.shape_f(psi) + w * self.shape_g(psi),
            circumferential: -v * (1.0 - psi.abs() / self.psi0) * self.tread_to_tube,
        }
    }

    /// The second-order meridional correction `z_2(ψ) = ∫₀^ψ (s_2 − z_1)` (D1.6b), which keeps
    /// every material point of the fibre at its arc length `bψ` from the tread point. Odd in ψ
    /// for `u², w², v²`, even for `uw`. Zero in the printed reading, which has none.
    pub fn meridional_correction(&self, psi: f64, tread: TreadDisplacement) -> f64 {
        let (u, v, w) = (tread.radial, tread.circumferential, tread.lateral);
        Self::eval(&self.t_uu, psi, true) * u * u
            + Self::eval(&self.t_ww, psi, true) * w * w
            + Self::eval(&self.t_uw, psi, false) * u * w
            + Self::eval(&self.t_vv, psi, true) * v * v
    }

    /// Sidewall displacement to second order: (1.9), (1.10) plus the normal correction `z_1`
    /// and the meridional correction `z_2`. The circumferential field is the linear
    /// interpolation (1.10), which the model's hypotheses do not refine (D1.6b).
    pub fn displacement(&self, psi: f64, tread: TreadDisplacement) -> SidewallDisplacement {
        let mut d = self.first_order_displacement(psi, tread);
        d.normal += self.normal_correction(psi, tread);
        d.meridional += self.meridional_correction(psi, tread);
        d
    }
}

/// Position `R(φ, ψ)` of a point of the deformed sidewall in the disc frame `Cxyz`, m, (1.1)
/// with `X = 0, β = θ = 0`: `R = a e_x(φ) + b[(1 + u_1) η1 + u_2 η2 + u_3 η3]`.
///
/// The axle is the y axis; `e_x(φ) = (cos φ, 0, −sin φ)` and `η3 = e_z(φ) = (sin φ, 0, cos φ)`.
pub fn surface_point(
    geometry: &TorusGeometry,
    sidewall: &Sidewall,
    phi: f64,
    psi: f64,
    tread: TreadDisplacement,
) -> [f64; 3] {
    let d = sidewall.displacement(psi, tread);
    point_from_displacement(geometry, phi, psi, d)
}

/// `R(φ, ψ)` of (1.1) for a given sidewall displacement `d` (disc frame, m).
pub fn point_from_displacement(
    geometry: &TorusGeometry,
    phi: f64,
    psi: f64,
    d: SidewallDisplacement,
) -> [f64; 3] {
    let (a, b) = (geometry.torus_radius(), geometry.tube_radius());
    let (sp, cp) = psi.sin_cos();
    let (sf, cf) = phi.sin_cos();
    // Components in (e_x, e_y, e_z).
    let radial = a + b * ((1.0 + d.normal) * cp - d.meridional * sp);
    let axial = b * ((1.0 + d.normal) * sp + d.meridional * cp);
    let circ = b * d.circumferential;
    [radial * cf + circ * sf, axial, -radial * sf + circ * cf]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn geometry() -> TorusGeometry {
        TorusGeometry::new(0.2285, 0.085, 116.6_f64.to_radians()).unwrap()
    }

    #[test]
    fn first_order_shape_meets_end_conditions_1_8() {
        let s = Sidewall::new(&geometry(), Reading::Consistent);
        let rb = s.tread_to_tube_ratio();
        let p0 = s.bead_half_angle();
        for side in [1.0, -1.0] {
            assert!(s.shape_f(side * p0).abs() < 1e-12);
            assert!(s.shape_f_derivative(side * p0).abs() < 1e-12);
            assert!(s.shape_g(side * p0).abs() < 1e-12);
            assert!(s.shape_g_derivative(side * p0).abs() < 1e-12);
        }
        assert!(s.shape_f(0.0).abs() < 1e-12);
        assert!((s.shape_f_derivative(0.0) + rb).abs() < 1e-12);
        assert!((s.shape_g(0.0) - rb).abs() < 1e-12);
        assert!(s.shape_g_derivative(0.0).abs() < 1e-12);
    }

    #[test]
    fn second_order_correction_vanishes_at_ends_and_keeps_fibre_length() {
        let tread = TreadDisplacement {
            radial: 0.3,
            circumferential: -0.7,
            lateral: 0.5,
        };
        for reading in [Reading::Consistent, Reading::Printed] {
            let s = Sidewall::new(&geometry(), reading);
            let p0 = s.bead_half_angle();
            for psi in [0.0, p0, -p0] {
                for c in s.second_order_coefficients(psi) {
                    assert!(c.abs() < 1e-11, "{reading:?} at {psi}: {c}");
                }
            }
            // z2(0) = 0 by construction; z2(±ψ0) = 0 is the fibre-length condition (D1.5a).
            // The printed reading has no z2 at all.
            assert!(s.meridional_correction(0.0, tread).abs() < 1e-14);
            for psi in [p0, -p0, 0.5 * p0] {
                let z2 = s.meridional_correction(psi, tread).abs();
                match reading {
                    Reading::Consistent if psi.abs() == p0 => assert!(z2 < 1e-11, "{z2}"),
                    Reading::Consistent => assert!(z2 > 1e-3, "z2 is not trivially zero: {z2}"),
                    Reading::Printed => assert_eq!(z2, 0.0),
                }
            }
        }
    }

    /// (1.2) to second order: the fibre stretch `s = u1 + u2'` must equal
    /// `−½[(u1' − u2)² + u3'²]` up to third order, pointwise along the fibre.
    #[test]
    fn fibre_is_inextensible_to_second_order_pointwise() {
        let s = Sidewall::new(&geometry(), Reading::Consistent);
        let p0 = s.bead_half_angle();
        let errors: Vec<f64> = [1e-3, 5e-4]
            .iter()
            .map(|&eps| {
                let tread = TreadDisplacement {
                    radial: 0.4 * eps,
                    circumferential: -0.9 * eps,
                    lateral: 0.6 * eps,
                };
                let h = 1e-5;
                let mut worst: f64 = 0.0;
                for i in 1..40 {
                    let psi = -p0 + 2.0 * p0 * f64::from(i) / 40.0;
                    if psi.abs() < 2.0 * h {
                        continue;
                    }
                    let d = s.displacement(psi, tread);
                    let plus = s.displacement(psi + h, tread);
                    let minus = s.displacement(psi - h, tread);
                    let d1 = (plus.normal - minus.normal) / (2.0 * h);
                    let d2 = (plus.meridional - minus.meridional) / (2.0 * h);
                    let d3 = (plus.circumferential - minus.circumferential) / (2.0 * h);
                    // Exact (1.2): (1 + u1 + u2')² + (u1' − u2)² + u3'² − 1.
                    let residual =
                        (1.0 + d.normal + d2).powi(2) + (d1 - d.meridional).powi(2) + d3 * d3 - 1.0;
                    worst = worst.max(residual.abs());
                }
                worst
            })
            .collect();
        // Third-order residual: halving the amplitude divides it by about 8.
        let ratio = errors[0] / errors[1];
        assert!(
            (6.5..9.5).contains(&ratio),
            "ratio {ratio}, errors {errors:?}"
        );
    }
}
