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
//!   half-fibres that stay circular arcs between the clamped bead and the displaced tread point).
//!
//! Both the finite-deformation steady solver (`steady`, theory "finite") and the simulator's
//! ring (`dynamics`, D5.4) evaluate the law through [`SidewallPotential`]; the linear theory sees
//! only its second-order part, which is the same for both laws.

use crate::geometry::TorusGeometry;
use crate::stiffness::Coefficients;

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

/// A sidewall law bound to one tyre: its coefficients (1.13), its torus and its pressure.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SidewallPotential {
    law: SidewallLaw,
    coefficients: Coefficients,
    geometry: TorusGeometry,
    pressure: f64,
}

impl SidewallPotential {
    /// The law `law` for a tyre of torus `geometry` at gauge pressure `pressure` (Pa), whose
    /// second-order coefficients (1.13) are `coefficients` (N·m).
    pub fn new(
        law: SidewallLaw,
        coefficients: Coefficients,
        geometry: TorusGeometry,
        pressure: f64,
    ) -> Self {
        Self {
            law,
            coefficients,
            geometry,
            pressure,
        }
    }

    /// The law.
    pub fn law(&self) -> SidewallLaw {
        self.law
    }

    /// The coefficients of (1.13), N·m.
    pub fn coefficients(&self) -> &Coefficients {
        &self.coefficients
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
        Self { law, ..self }
    }

    /// `Π(u, v, w, u')` and its partial derivatives (see [`DensityTerms`]).
    pub fn density(&self, u: f64, v: f64, w: f64, du: f64) -> DensityTerms {
        match self.law {
            SidewallLaw::Quadratic => quadratic_density(&self.coefficients, u, v, w, du),
            SidewallLaw::ExactArcs => unimplemented!("exact-arcs law: issue 12, item 2"),
        }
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
