//! The sidewall law: the potential, per radian of the tread, through which the inflation
//! pressure and the sidewall act on the tread at finite displacements.
//!
//! Two laws share one interface, a density `Π(u, v, w, u')` (N·m per radian of φ) whose
//! integral `∫Π dφ` is the potential of the pressure `−pΔV`:
//!
//! * [`SidewallLaw::Quadratic`]: the paper's second-order law, whose variation is (1.13),
//!   `Π = n0u + ½n1u² + ½n2v² + ½n3w² + n12u'v` (D1.8, D5.4);
//! * [`SidewallLaw::ExactArcs`]: `−pΔV` with the enclosed volume computed exactly for finite
//!   tread displacements under the paper's kinematic hypotheses (inextensible meridian
//!   half-fibres that stay circular arcs between the clamped bead and the displaced tread point),
//!   (D1.17): `Π = −p[Q(u, w) − Q(0, 0)] + ½n2v² + n12u'v`, with `Q = ∬ρ dA` of the meridian
//!   section in closed form (D1.15). Exact for `v = 0`; the `v` terms are kept at second order
//!   (their cost at finite `v`: D1.18). Defined only where an arc of length `bψ0` reaches the
//!   tread point (D1.16): [`SidewallPotential::try_density`] says why not; the infallible
//!   accessors return `+∞` there, never NaN.
//!
//! Both the finite-deformation steady solver (`steady`, theory "finite") and the simulator's
//! ring (`dynamics`, D5.4) evaluate the law through [`SidewallPotential`]; the linear theory sees
//! only its second-order part, which is the same for both laws.

mod exact_arcs;

use crate::geometry::TorusGeometry;
use crate::sidewall::Reading;
use crate::stiffness::{coefficients as coefficients_of, Coefficients, Method};
use crate::text::fmt_num;
use exact_arcs::{Dual, NoSection, Section};

/// Which law gives the sidewall's potential.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SidewallLaw {
    /// The paper's second-order law (1.13).
    #[default]
    Quadratic,
    /// `−pΔV` with the volume of exact circular half-fibres.
    ExactArcs,
}

impl SidewallLaw {
    /// Every law, in the order the documentation lists them.
    pub const ALL: [SidewallLaw; 2] = [SidewallLaw::Quadratic, SidewallLaw::ExactArcs];

    /// The name used in tyre files (`[model] sidewall`), on the command line
    /// (`--sidewall`) and in JSON outputs.
    pub fn name(self) -> &'static str {
        match self {
            SidewallLaw::Quadratic => "quadratic",
            SidewallLaw::ExactArcs => "exact-arcs",
        }
    }

    /// The law named `name` (see [`SidewallLaw::name`]), or `None`.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|law| law.name() == name)
    }
}

impl std::fmt::Display for SidewallLaw {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The density `Π` of the sidewall potential at one tread point and its partial derivatives.
///
/// `u, v, w` are the dimensionless radial, circumferential and lateral tread displacements
/// (displacement / r, D1.1) and `u' = ∂u/∂φ`. The force per radian on the tread follows by the
/// variation `δ∫Π dφ = ∫[(Π_u − (Π_u')')δu + Π_v δv + Π_w δw] dφ`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DensityTerms {
    /// `Π`, N·m per radian.
    pub value: f64,
    /// `∂Π/∂u`, N·m per radian.
    pub d_u: f64,
    /// `∂Π/∂v`, N·m per radian.
    pub d_v: f64,
    /// `∂Π/∂w`, N·m per radian.
    pub d_w: f64,
    /// `∂Π/∂u'`, N·m per radian.
    pub d_du: f64,
}

impl DensityTerms {
    /// What [`SidewallPotential::density`] returns outside the range of the law: every field
    /// `+∞` (never NaN), so that `value.is_finite()` tells a caller to stop.
    pub const OUT_OF_RANGE: DensityTerms = DensityTerms {
        value: f64::INFINITY,
        d_u: f64::INFINITY,
        d_v: f64::INFINITY,
        d_w: f64::INFINITY,
        d_du: f64::INFINITY,
    };

    /// `[Π_u, Π_v, Π_w, Π_u']`.
    pub fn gradient(&self) -> [f64; 4] {
        [self.d_u, self.d_v, self.d_w, self.d_du]
    }
}

/// Why the law has no value at a tread state.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SidewallRangeError {
    /// A displacement is NaN or infinite.
    #[error(
        "the tread displacement (u, v, w, u') = ({u}, {v}, {w}, {du}) is not finite (valid range: finite)",
        u = fmt_num(.u),
        v = fmt_num(.v),
        w = fmt_num(.w),
        du = fmt_num(.du)
    )]
    NonFinite {
        /// `u`, dimensionless.
        u: f64,
        /// `v`, dimensionless.
        v: f64,
        /// `w`, dimensionless.
        w: f64,
        /// `u'`, dimensionless.
        du: f64,
    },
    /// The tread point is too far from a bead for a circular arc of length `bψ0` (D1.16).
    #[error(
        "exact-arcs sidewall law: the tread point (u = {u}, w = {w}) is too far from the bead at y {side} 0: the chord is {ratio} × the fibre length bψ0 (valid range: chord < bψ0, D1.16)",
        u = fmt_num(.u),
        w = fmt_num(.w),
        side = if *.side > 0 { ">" } else { "<" },
        ratio = fmt_num(.chord_over_length)
    )]
    FibreTooShort {
        /// `u`, dimensionless.
        u: f64,
        /// `w`, dimensionless.
        w: f64,
        /// `+1`: the bead at `y > 0`; `−1`: the bead at `y < 0`.
        side: i8,
        /// Chord bead–tread point over `bψ0` (≥ 1 here).
        chord_over_length: f64,
    },
    /// The two half-fibres would meet at the tread point at an interior angle ≤ 0, folding
    /// onto each other (D1.16).
    #[error(
        "exact-arcs sidewall law: at the tread point (u = {u}, w = {w}) the two half-fibres would meet at an interior angle of {angle_deg}° and cross (valid range: > 0°, D1.16)",
        u = fmt_num(.u),
        w = fmt_num(.w),
        angle_deg = fmt_num(.angle.to_degrees())
    )]
    FibresFold {
        /// `u`, dimensionless.
        u: f64,
        /// `w`, dimensionless.
        w: f64,
        /// The interior angle of the section at the tread point, rad (π on the torus).
        angle: f64,
    },
    /// The tread point is not outside the line of the beads (D1.16).
    #[error(
        "exact-arcs sidewall law: the tread point (u = {u}) is not outside the bead radius a + b cos ψ0 (valid range: u > {u_min}, D1.16)",
        u = fmt_num(.u),
        u_min = fmt_num(.u_min)
    )]
    InsideBeadLine {
        /// `u`, dimensionless.
        u: f64,
        /// `(a + b cos ψ0)/r − 1`, the bead line.
        u_min: f64,
    },
}

/// The exact law cannot use a coefficient override: its second-order part follows from the
/// torus and the pressure alone.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error(
    "the exact-arcs sidewall law computes its coefficients from the geometry and the pressure ({implied}), but the tyre carries different ones ({given}): a `coefficients` override (or the printed reading of (1.12)) cannot be used with sidewall = \"exact-arcs\"",
    implied = coefficient_list(.implied),
    given = coefficient_list(.given)
)]
pub struct CoefficientsIgnored {
    /// The coefficients given to the law, `[n0, n1, n2, n3, n12]`, N·m.
    pub given: [f64; 5],
    /// The coefficients the law implies, `[n0, n1, n2, n3, n12]`, N·m.
    pub implied: [f64; 5],
}

/// `n0 = …, n1 = …, n2 = …, n3 = …, n12 = … N·m`, for messages.
fn coefficient_list(c: &[f64; 5]) -> String {
    let names = ["n0", "n1", "n2", "n3", "n12"];
    let parts: Vec<String> = names
        .iter()
        .zip(c)
        .map(|(n, x)| format!("{n} = {}", fmt_num(x)))
        .collect();
    format!("{} N·m", parts.join(", "))
}

/// The constants of the exact-arcs law of one tyre.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ExactArcs {
    section: Section,
    /// `Q(0, 0)`, m³/rad.
    q0: f64,
    /// The coefficients of (1.13) that the law reduces to (consistent reading, D1.8).
    implied: Coefficients,
}

/// A sidewall law bound to one tyre: its coefficients (1.13), its torus and its pressure.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SidewallPotential {
    law: SidewallLaw,
    coefficients: Coefficients,
    geometry: TorusGeometry,
    pressure: f64,
    #[serde(skip)]
    exact: Option<ExactArcs>,
}

impl SidewallPotential {
    /// The law `law` for a tyre of torus `geometry` at gauge pressure `pressure` (Pa), whose
    /// second-order coefficients (1.13) are `coefficients` (N·m).
    ///
    /// The quadratic law uses `coefficients` alone. The exact-arcs law uses the torus and the
    /// pressure, and for its `v` terms the coefficients `n2, n12` that they imply
    /// ([`SidewallPotential::implied_coefficients`]); `coefficients` is then ignored, which
    /// [`SidewallPotential::check_coefficients`] reports.
    pub fn new(
        law: SidewallLaw,
        coefficients: Coefficients,
        geometry: TorusGeometry,
        pressure: f64,
    ) -> Self {
        let exact = (law == SidewallLaw::ExactArcs).then(|| {
            let section = Section::new(&geometry);
            ExactArcs {
                section,
                q0: section.first_moment(0.0, 0.0).map_or(f64::NAN, |q| q.v),
                implied: coefficients_of(
                    &geometry,
                    pressure,
                    Reading::Consistent,
                    Method::ClosedForm,
                ),
            }
        });
        Self {
            law,
            coefficients,
            geometry,
            pressure,
            exact,
        }
    }

    /// The law.
    pub fn law(&self) -> SidewallLaw {
        self.law
    }

    /// The coefficients of (1.13) given to the law, N·m.
    pub fn coefficients(&self) -> &Coefficients {
        &self.coefficients
    }

    /// The coefficients of (1.13) that the law reduces to at second order, N·m: the given ones
    /// for the quadratic law; for the exact-arcs law the consistent closed form (D1.8) of its
    /// torus and pressure (D1.17).
    pub fn implied_coefficients(&self) -> Coefficients {
        self.exact.map_or(self.coefficients, |e| e.implied)
    }

    /// `Err` when the law ignores the coefficients it was given: the exact-arcs law with
    /// coefficients that differ from [`SidewallPotential::implied_coefficients`] by more than
    /// 1e-9 of the largest (a `coefficients` override in a tyre file, or the printed reading).
    /// Callers reject that combination with this message.
    pub fn check_coefficients(&self) -> Result<(), CoefficientsIgnored> {
        let given = self.coefficients.to_array();
        let implied = self.implied_coefficients().to_array();
        let scale = implied.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let same = given
            .iter()
            .zip(implied)
            .all(|(g, i)| (g - i).abs() <= 1e-9 * scale);
        if same {
            Ok(())
        } else {
            Err(CoefficientsIgnored { given, implied })
        }
    }

    /// The torus.
    pub fn geometry(&self) -> &TorusGeometry {
        &self.geometry
    }

    /// Gauge pressure, Pa.
    pub fn pressure(&self) -> f64 {
        self.pressure
    }

    /// The same potential with the law `law`.
    pub fn with_law(self, law: SidewallLaw) -> Self {
        Self::new(law, self.coefficients, self.geometry, self.pressure)
    }

    /// `Π(u, v, w, u')` and its partial derivatives (see [`DensityTerms`]).
    ///
    /// The quadratic law is defined everywhere. Outside the range of the exact-arcs law (see
    /// [`SidewallPotential::try_density`]) this returns [`DensityTerms::OUT_OF_RANGE`] (every
    /// field `+∞`, never NaN).
    pub fn density(&self, u: f64, v: f64, w: f64, du: f64) -> DensityTerms {
        match self.law {
            SidewallLaw::Quadratic => quadratic_density(&self.coefficients, u, v, w, du),
            SidewallLaw::ExactArcs => self
                .try_density(u, v, w, du)
                .unwrap_or(DensityTerms::OUT_OF_RANGE),
        }
    }

    /// `Π(u, v, w, u')` and its partial derivatives, or why the law has none there: a
    /// displacement that is not finite, or (exact arcs, D1.16) a tread point with no arc of
    /// length `bψ0` to a bead, or inside the bead line.
    pub fn try_density(
        &self,
        u: f64,
        v: f64,
        w: f64,
        du: f64,
    ) -> Result<DensityTerms, SidewallRangeError> {
        if !(u.is_finite() && v.is_finite() && w.is_finite() && du.is_finite()) {
            return Err(SidewallRangeError::NonFinite { u, v, w, du });
        }
        match self.exact {
            None => Ok(quadratic_density(&self.coefficients, u, v, w, du)),
            Some(e) => {
                let q = self.first_moment(&e, u, w)?;
                let p = self.pressure;
                let c = &e.implied;
                // (D1.17): Π = −p[Q(u, w) − Q(0, 0)] + ½n2v² + n12u'v.
                Ok(DensityTerms {
                    value: -p * (q.v - e.q0) + 0.5 * c.n2 * v * v + c.n12 * du * v,
                    d_u: -p * q.g[0],
                    d_v: c.n2 * v + c.n12 * du,
                    d_w: -p * q.g[1],
                    d_du: c.n12 * v,
                })
            }
        }
    }

    /// The Hessian of `Π` in `(u, v, w, u')`, N·m per radian: analytic for the quadratic law;
    /// for the exact arcs by forward-mode differentiation of the closed form (D1.15, exact up to
    /// round-off). Outside the range of the law every entry is `+∞`.
    pub fn density_hessian(&self, u: f64, v: f64, w: f64, du: f64) -> [[f64; 4]; 4] {
        self.try_density_hessian(u, v, w, du)
            .unwrap_or([[f64::INFINITY; 4]; 4])
    }

    /// [`SidewallPotential::density_hessian`], or why the law has none there.
    pub fn try_density_hessian(
        &self,
        u: f64,
        v: f64,
        w: f64,
        du: f64,
    ) -> Result<[[f64; 4]; 4], SidewallRangeError> {
        if !(u.is_finite() && v.is_finite() && w.is_finite() && du.is_finite()) {
            return Err(SidewallRangeError::NonFinite { u, v, w, du });
        }
        let (c, uu, uw, ww) = match self.exact {
            None => {
                let c = &self.coefficients;
                (*c, c.n1, 0.0, c.n3)
            }
            Some(e) => {
                let q = self.first_moment(&e, u, w)?;
                let p = self.pressure;
                (e.implied, -p * q.h[0], -p * q.h[1], -p * q.h[2])
            }
        };
        Ok([
            [uu, 0.0, uw, 0.0],
            [0.0, c.n2, 0.0, c.n12],
            [uw, 0.0, ww, 0.0],
            [0.0, c.n12, 0.0, 0.0],
        ])
    }

    /// `Q(u, w)` of the exact section with its derivatives, or the range error.
    fn first_moment(&self, e: &ExactArcs, u: f64, w: f64) -> Result<Dual, SidewallRangeError> {
        e.section.first_moment(u, w).map_err(|why| match why {
            NoSection::ChordTooLong {
                side,
                chord_over_length,
            } => SidewallRangeError::FibreTooShort {
                u,
                w,
                side,
                chord_over_length,
            },
            NoSection::FibresFold { angle } => SidewallRangeError::FibresFold { u, w, angle },
            NoSection::InsideBeadLine { .. } => SidewallRangeError::InsideBeadLine {
                u,
                u_min: self.geometry.bead_radius() / self.geometry.tread_radius() - 1.0,
            },
        })
    }
}

/// The density of (1.13), D1.8: `Π = n0u + ½n1u² + ½n2v² + ½n3w² + n12u'v`.
fn quadratic_density(c: &Coefficients, u: f64, v: f64, w: f64, du: f64) -> DensityTerms {
    DensityTerms {
        value: c.n0 * u + 0.5 * (c.n1 * u * u + c.n2 * v * v + c.n3 * w * w) + c.n12 * du * v,
        d_u: c.n0 + c.n1 * u,
        d_v: c.n2 * v + c.n12 * du,
        d_w: c.n3 * w,
        d_du: c.n12 * v,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Tyre;
    use crate::sidewall::Reading;

    #[test]
    fn names_round_trip() {
        for law in SidewallLaw::ALL {
            assert_eq!(SidewallLaw::from_name(law.name()), Some(law));
        }
        assert_eq!(SidewallLaw::from_name("cubic"), None);
    }

    /// The mirror `y → −y` maps `w` to `−w` and leaves the tyre as it is: `Π` is even in `w`,
    /// `Π_w` odd; and `with_law` builds the same law as `new`.
    #[test]
    fn exact_law_is_even_in_w() {
        let tyre = Tyre::preset("passenger").unwrap();
        let c = tyre.coefficients(Reading::Consistent);
        let quad =
            SidewallPotential::new(SidewallLaw::Quadratic, c, *tyre.geometry(), tyre.pressure());
        let law = quad.with_law(SidewallLaw::ExactArcs);
        assert_eq!(
            law,
            SidewallPotential::new(SidewallLaw::ExactArcs, c, *tyre.geometry(), tyre.pressure())
        );
        for (u, v, w, du) in [(-0.08, 0.01, 0.03, 0.02), (0.04, -0.02, 0.1, -0.05)] {
            let a = law.try_density(u, v, w, du).unwrap();
            let b = law.try_density(u, v, -w, du).unwrap();
            assert!((a.value - b.value).abs() <= 1e-12 * a.value.abs());
            assert!((a.d_u - b.d_u).abs() <= 1e-12 * a.d_u.abs());
            assert!((a.d_w + b.d_w).abs() <= 1e-12 * a.d_w.abs());
        }
    }

    #[test]
    fn quadratic_partials_match_finite_differences() {
        let tyre = Tyre::preset("passenger").unwrap();
        let law = SidewallPotential::new(
            SidewallLaw::Quadratic,
            tyre.coefficients(Reading::Consistent),
            *tyre.geometry(),
            tyre.pressure(),
        );
        let x = [0.03, -0.02, 0.01, 0.05];
        let t = law.density(x[0], x[1], x[2], x[3]);
        let grad = [t.d_u, t.d_v, t.d_w, t.d_du];
        let step = 1e-6;
        for (k, g) in grad.iter().enumerate() {
            let mut plus = x;
            let mut minus = x;
            plus[k] += step;
            minus[k] -= step;
            let fp = law.density(plus[0], plus[1], plus[2], plus[3]).value;
            let fm = law.density(minus[0], minus[1], minus[2], minus[3]).value;
            let fd = (fp - fm) / (2.0 * step);
            assert!(
                (fd - g).abs() <= 1e-6 * g.abs().max(1.0),
                "{k}: {fd} vs {g}"
            );
        }
    }
}
