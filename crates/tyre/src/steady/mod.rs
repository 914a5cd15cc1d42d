//! Steady rolling: straight at a slip angle (section 3 of the paper) and on a circle
//! (section 4). Derivation chapters D3 and D4 in `docs/derivation-steady.md`.
//!
//! One folder per theory, each with its straight and circle problems inside: `linear/`, the
//! exact solution of the linearised problem ([`SteadyMethod::Exact`], problem E), and
//! `closed_form/`, the paper's corrected first-order closed forms
//! ([`SteadyMethod::ClosedForm`]). This module holds the types they share and the dispatch
//! [`solve`].
//!
//! The state is found for a vertical load `P` and a longitudinal force `F1` applied to the disc
//! (2.8); the contact edges `α1 < α2` (α = 0 at the bottom, α < 0 in front), the constants of
//! the contact solution (3.2) / (4.5)–(4.6), the free-arc solution (3.5), the concentrated edge
//! reactions and the remaining forces and moments follow. The lateral force `F2` is an output
//! under the default [`LateralClosure::LeadingEdge`] (D3.11), an input under
//! [`LateralClosure::Paper`].
//!
//! ```
//! use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod};
//! use tyre::{Reading, Tyre};
//! let tyre = RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent);
//! let point = OperatingPoint::straight(300.0, 1f64.to_radians());
//! let state = solve(&tyre, &point, SteadyMethod::Exact).unwrap();
//! assert!(state.loads.f2 > 0.0); // lateral force applied to the disc, N
//! assert!((state.loads.p - 300.0).abs() < 1e-9);
//! ```

use crate::derived::Derived;
use crate::geometry::TorusGeometry;
use crate::params::Tyre;
use crate::sidewall::Reading;
use crate::sidewall_law::{SidewallLaw, SidewallPotential};
use crate::stiffness::Coefficients;
use crate::text::{fmt_fixed, fmt_num};

mod against_load;
mod closed_form;
mod defaults;
mod finite;
mod linear;

pub use against_load::{
    characteristics_loads, characteristics_row, load_span, load_sweep, validity_limit,
    vertical_stiffness, CharacteristicsRow, LoadSweepPoint, ValidityLimit,
    CHARACTERISTICS_LOAD_COUNT, LOAD_SPAN, VALIDITY_SEARCH_START, VALIDITY_SEARCH_TOLERANCE,
    VALIDITY_SLIP_ANGLE_DEG, VERTICAL_STIFFNESS_STEP,
};
pub use defaults::{DEFAULT_METHOD, DEFAULT_SPEED};

/// Rolling direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// `Ω > 0`, the wheel centre moves along `+X1` (for ε = 0): the leading edge is α1.
    #[default]
    Forward,
    /// `Ω < 0`: the leading edge is α2.
    Backward,
}

/// The condition that fixes the lateral position of the contact line (D3.11).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum LateralClosure {
    /// The tread enters the contact without a lateral kink, `[W'] = 0` at the leading edge
    /// (D3.11); `F2` is an output and depends on ε (or on R).
    #[default]
    LeadingEdge,
    /// The paper's reading: `F2` (N) is given and the lateral offset of the contact line
    /// (`d3`, resp. `δ1`) is the output.
    Paper {
        /// `F2`, N, applied to the disc.
        lateral_force: f64,
    },
}

/// How the steady state is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SteadyMethod {
    /// The exact solution of the linearised boundary-value problem (problem E, D3.10).
    #[default]
    Exact,
    /// The paper's first-order closed forms (3.9)–(3.11), (4.8), corrected (D3.23, D4.5).
    ClosedForm,
    /// The finite-deformation theory (D6, `docs/derivation-finite.md`): the same hypotheses
    /// without linearisation — an exactly inextensible tread with exact kinematics and an exact
    /// sticking contact, the sidewall through the tyre's [`SidewallLaw`]. The steady state of
    /// the simulator's own model.
    Finite,
}

/// The theory a [`SteadyMethod`] belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Theory {
    /// The linearised theory of the paper (problem E and its closed forms).
    Linear,
    /// The finite-deformation theory (D6).
    #[default]
    Finite,
}

impl SteadyMethod {
    /// The theory the method belongs to.
    pub fn theory(self) -> Theory {
        match self {
            SteadyMethod::Exact | SteadyMethod::ClosedForm => Theory::Linear,
            SteadyMethod::Finite => Theory::Finite,
        }
    }
}

/// Where the wheel is going and what is applied to it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct OperatingPoint {
    /// `P`, N: vertical load on the disc (> 0).
    pub load: f64,
    /// `F1`, N: longitudinal force applied to the disc along its heading.
    pub longitudinal_force: f64,
    /// `ε`, rad: slip angle between the wheel plane and the velocity of the centre (straight).
    pub slip_angle: f64,
    /// `c`, m/s: speed of the wheel centre (≥ 0).
    pub speed: f64,
    /// `R`, m: radius of the circular path; `None` for straight rolling. Positive: the centre of
    /// the turn is on the `+x2` (axle) side.
    pub path_radius: Option<f64>,
    /// Rolling direction.
    pub direction: Direction,
    /// Lateral closure.
    pub closure: LateralClosure,
}

impl OperatingPoint {
    /// Checks every field of the point for a solve of `tyre` by `method`, before any work: the
    /// error [`solve`] would give for it, if any (finite `P > 0`, `F1`, `F2` of the paper
    /// closure; `|ε| < π/2`; `c ≥ 0`; on a circle `|R| > 2r` (exact) or `|R| > r` (closed form)
    /// and `ε = 0`). A sweep validates all its points with it before solving one. The closed
    /// form checks the tyre's coefficients first, as its solve does.
    pub fn validate(&self, tyre: &RollingTyre, method: SteadyMethod) -> Result<(), SteadyError> {
        match method {
            SteadyMethod::Exact => linear::validate_point(tyre, self),
            SteadyMethod::ClosedForm => closed_form::validate(tyre, self),
            SteadyMethod::Finite => finite::validate_point(tyre, self),
        }
    }

    /// Straight rolling at load `load` (N) and slip angle `slip_angle` (rad), forward, at
    /// [`DEFAULT_SPEED`], with no longitudinal force and the leading-edge closure.
    pub fn straight(load: f64, slip_angle: f64) -> Self {
        Self {
            load,
            longitudinal_force: 0.0,
            slip_angle,
            speed: DEFAULT_SPEED,
            path_radius: None,
            direction: Direction::Forward,
            closure: LateralClosure::LeadingEdge,
        }
    }
}

/// Forces and moments applied to the disc, with the paper's signs (2.8).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct DiscLoads {
    /// `F1`, N.
    pub f1: f64,
    /// `F2`, N.
    pub f2: f64,
    /// `P`, N.
    pub p: f64,
    /// `M2`, N·m: about the axle.
    pub m2: f64,
    /// `M3`, N·m: about the vertical.
    pub m3: f64,
}

/// The concentrated reaction `ν_k` of the plane on the tread at one contact edge (2.5), (2.6),
/// N, in the components of (2.10) (`ν1` along η1, `ν2` lateral, `ν3` along η3).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct EdgeReaction {
    /// Edge angle α_k, rad.
    pub alpha: f64,
    /// `ν1k`, N.
    pub nu1: f64,
    /// `ν2k`, N.
    pub nu2: f64,
    /// `ν3k`, N.
    pub nu3: f64,
}

/// The tread sampled around the whole circumference.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct TreadShape {
    /// α, rad, increasing, covering one revolution `[α1, α1 + 2π)`.
    pub alpha: Vec<f64>,
    /// `U(α)`, radial displacement / r.
    pub radial: Vec<f64>,
    /// `V(α)`, circumferential displacement / r.
    pub circumferential: Vec<f64>,
    /// `W(α)`, lateral displacement / r.
    pub lateral: Vec<f64>,
    /// Whether the sample lies in the contact `[α1, α2]`.
    pub in_contact: Vec<bool>,
    /// Tread tension `(g0 − n0 − ν)/r`, N, on the free arc; `None` in the contact, where the
    /// model leaves it undetermined (D3.11).
    pub tension: Vec<Option<f64>>,
}

/// A warning that the state leaves the model's small-deformation validity.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ValidityWarning {
    /// Name of the quantity, e.g. `"(n1 + n12) d2 / |n0|"`.
    pub quantity: String,
    /// Its value.
    pub value: f64,
    /// The bound it should stay well below.
    pub limit: f64,
    /// What it means.
    pub message: String,
}

/// A complete steady state.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SteadyState {
    /// How it was computed.
    pub method: SteadyMethod,
    /// The operating point it answers.
    pub operating_point: OperatingPoint,
    /// Contact edge `α1` (front; the leading edge in forward rolling), rad.
    pub alpha1: f64,
    /// Contact edge `α2` (rear), rad.
    pub alpha2: f64,
    /// Contact length `r(α2 − α1)`, m.
    pub contact_length: f64,
    /// Longitudinal position of the contact centre behind the axle, `r(α1 + α2)/2`, m.
    pub contact_centre_shift: f64,
    /// `d1` of (3.2) (straight) — longitudinal shift of the contact line / r. On a circle
    /// (exact method): `sin δ/κ ≈ (R/r)δ`, the same unknown (D4.2).
    pub d1: f64,
    /// `d2 = 1 − X3/r`: radial deflection of the wheel centre / r.
    pub d2: f64,
    /// `d3` of (3.2) (straight): lateral offset of the contact line / r. On a circle (exact
    /// method): `−δ1`, the offset in `W = (1 − cos(κα + δ))/κ − δ1` (4.5).
    pub d3: f64,
    /// `δ` of (4.5) (circle only).
    pub delta: Option<f64>,
    /// `δ1 = Ω/ω − R/r` (circle only).
    pub delta1: Option<f64>,
    /// `Ω/ω` (circle only).
    pub spin_ratio: Option<f64>,
    /// Forces and moments applied to the disc (2.8).
    pub loads: DiscLoads,
    /// Concentrated reactions at the two edges `[α1, α2]`.
    pub edge_reactions: [EdgeReaction; 2],
    /// Distributed contact reactions `μ1, μ2, μ3` (N per radian of α) sampled on the contact,
    /// from (3.1): `(α, μ1, μ2, μ3)`.
    pub contact_reactions: Vec<[f64; 4]>,
    /// The tread around the circumference.
    pub shape: TreadShape,
    /// Validity warnings (empty when the state is well inside the linear theory).
    pub warnings: Vec<ValidityWarning>,
}

/// Why a steady state could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SteadyError {
    /// An input is outside its valid range.
    #[error("{field} = {value} {unit} is not valid: {range}", value = fmt_num(.value))]
    InvalidInput {
        /// Name of the input (as on the command line).
        field: &'static str,
        /// Value given.
        value: f64,
        /// Unit.
        unit: &'static str,
        /// Valid range.
        range: &'static str,
    },
    /// The tyre's coefficients do not give a stable potential (D1.11a) or have the wrong signs.
    #[error("the tyre's coefficients do not allow a steady state: {reason}")]
    UnsuitableTyre {
        /// What is wrong.
        reason: String,
    },
    /// The state found leaves the model: a displacement reaches the size of the tyre.
    #[error(
        "the steady state is outside the model: {quantity} = {value} m reaches the tread radius r = {limit} m \
         (load {load} N; the linear theory holds for displacements well below r: reduce the applied forces)",
        value = fmt_num(.value),
        limit = fmt_num(.limit),
        load = fmt_num(.load)
    )]
    OutsideModel {
        /// The displacement, e.g. `the lateral tread displacement r·max|W|`.
        quantity: &'static str,
        /// Its value, m.
        value: f64,
        /// The tread radius `r`, m.
        limit: f64,
        /// `P`, N.
        load: f64,
    },
    /// The finite theory's Newton iteration, with its continuation in load, did not converge
    /// (D6.10).
    #[error(
        "no finite steady state found: {reason} (last residual {residual}; the continuation in \
         load stopped at {load_reached} N of {load} N; longitudinal force {longitudinal_force} N)",
        residual = fmt_num(.residual),
        load_reached = fmt_num(.load_reached),
        load = fmt_num(.load),
        longitudinal_force = fmt_num(.longitudinal_force)
    )]
    FiniteNoConvergence {
        /// What happened.
        reason: String,
        /// The last residual (max norm of the dimensionless equations).
        residual: f64,
        /// The highest load at which a finite state was found (0 when none), N.
        load_reached: f64,
        /// `P`, N.
        load: f64,
        /// `F1`, N.
        longitudinal_force: f64,
    },
    /// The finite state leaves the hypotheses of the finite theory (D6.11).
    #[error(
        "the steady state is outside the finite theory's hypotheses: {quantity} = {value} {unit} \
         reaches the limit {limit} {unit} ({meaning}; load {load} N)",
        value = fmt_num(.value),
        limit = fmt_num(.limit),
        load = fmt_num(.load)
    )]
    BeyondHypotheses {
        /// The quantity, e.g. `the radial tread displacement r·max(−U)`.
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// The limit.
        limit: f64,
        /// Unit of value and limit.
        unit: &'static str,
        /// What the limit means.
        meaning: &'static str,
        /// `P`, N.
        load: f64,
    },
    /// The root-find for the contact edges did not converge.
    #[error(
        "no steady state found: {reason} (load {load} N, longitudinal force {longitudinal_force} N)",
        load = fmt_num(.load),
        longitudinal_force = fmt_num(.longitudinal_force)
    )]
    NoConvergence {
        /// What happened.
        reason: String,
        /// `P`, N.
        load: f64,
        /// `F1`, N.
        longitudinal_force: f64,
    },
}

/// Why a tyre with coefficients `n` and tread radius `r` (m) is unsuitable when one of them is
/// not finite or `r ≤ 0`: the first such value, named.
pub(crate) fn not_finite(n: &Coefficients, r: f64) -> String {
    let names = ["n0", "n1", "n2", "n3", "n12"];
    match names.into_iter().zip(n.to_array()).find(|(_, v)| !v.is_finite()) {
        Some((name, value)) => format!(
            "the coefficient {name} = {} N·m is not finite (check the tyre's pressure and geometry)",
            fmt_num(value)
        ),
        None => format!(
            "the tread radius r = {} m is not valid: it must be finite and > 0",
            fmt_num(r)
        ),
    }
}

/// The checks every steady theory makes of `tyre` before any work: finite coefficients and
/// radius, `n0 < 0 < n3` (an inflated tread in tension, a positive lateral stiffness), a stable
/// second-order potential (D1.11a) and a finite tread density ≥ 0.
pub(crate) fn check_tyre(tyre: &RollingTyre) -> Result<(), SteadyError> {
    let n = tyre.coefficients;
    let r = tyre.tread_radius;
    let finite = n.to_array().iter().all(|v| v.is_finite());
    if !(finite && r.is_finite() && r > 0.0) {
        return Err(SteadyError::UnsuitableTyre {
            reason: not_finite(&n, r),
        });
    }
    if !(n.n0 < 0.0 && n.n3 > 0.0) {
        return Err(SteadyError::UnsuitableTyre {
            reason: format!(
                "need n0 < 0 < n3 (inflated tread in tension, positive lateral stiffness); \
                 n0 = {} N·m, n3 = {} N·m",
                fmt_num(n.n0),
                fmt_num(n.n3)
            ),
        });
    }
    let stability = tyre.derived().stability;
    if !stability.is_stable() {
        return Err(SteadyError::UnsuitableTyre {
            reason: format!(
                "the second-order potential is not positive definite (D1.11a): in-plane \
                 minimum {} N·m at m = {}, lateral minimum {} N·m at m = {}",
                fmt_num(stability.in_plane_min),
                stability.in_plane_min_mode,
                fmt_num(stability.lateral_min),
                stability.lateral_min_mode
            ),
        });
    }
    if !(tyre.tread_density.is_finite() && tyre.tread_density >= 0.0) {
        return Err(SteadyError::UnsuitableTyre {
            reason: format!(
                "tread density {} kg/m must be finite and ≥ 0",
                fmt_num(tyre.tread_density)
            ),
        });
    }
    Ok(())
}

/// The bound on the lateral tread displacement `max|W|` (of `r`) above which a state is flagged
/// as leaving the small-deformation theory, the same as the in-plane indicators' (D3.15).
const LATERAL_LIMIT: f64 = 0.1;

/// The state's displacements against the tyre's size: an error when a tread displacement
/// (`max|U|`, `max|V|`, `max|W|`, each of `r`) or the deflection `d2` reaches the tread radius
/// (the linear theory then describes no tyre at all), else the lateral warning when `max|W|`
/// exceeds [`LATERAL_LIMIT`].
fn check_size(state: &SteadyState, r: f64) -> Result<Option<ValidityWarning>, SteadyError> {
    let max_abs = |v: &[f64]| {
        v.iter().fold(0.0_f64, |m, x| {
            if x.is_nan() || m.is_nan() {
                f64::NAN
            } else {
                m.max(x.abs())
            }
        })
    };
    let shape = &state.shape;
    let measures = [
        (
            "the radial tread displacement r·max|U|",
            max_abs(&shape.radial),
        ),
        (
            "the circumferential tread displacement r·max|V|",
            max_abs(&shape.circumferential),
        ),
        (
            "the lateral tread displacement r·max|W|",
            max_abs(&shape.lateral),
        ),
        (
            "the lateral offset of the contact line r·|d3|",
            state.d3.abs(),
        ),
        ("the deflection r·d2", state.d2.abs()),
    ];
    for (quantity, value) in measures {
        if value.is_nan() || value >= 1.0 {
            return Err(SteadyError::OutsideModel {
                quantity,
                value: value * r,
                limit: r,
                load: state.operating_point.load,
            });
        }
    }
    let w = max_abs(&shape.lateral);
    Ok((w > LATERAL_LIMIT).then(|| ValidityWarning {
        quantity: "max|W|".into(),
        value: w,
        limit: LATERAL_LIMIT,
        message: format!(
            "the lateral tread displacement r·max|W| = {} m is {}× the tread radius (limit {}): \
             the linear lateral theory is not small (D3.15)",
            fmt_num(w * r),
            fmt_fixed(w, 2),
            LATERAL_LIMIT
        ),
    }))
}

impl SteadyError {
    /// Whether the error is caused by the input (the operating point, or a tyre or state the
    /// model does not describe) rather than by the solver.
    pub fn is_input_error(&self) -> bool {
        matches!(
            self,
            SteadyError::InvalidInput { .. }
                | SteadyError::UnsuitableTyre { .. }
                | SteadyError::OutsideModel { .. }
                | SteadyError::BeyondHypotheses { .. }
        )
    }
}

/// What the steady solvers need to know about a tyre.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RollingTyre {
    /// Coefficients of (1.13), N·m.
    pub coefficients: Coefficients,
    /// `r`, m.
    pub tread_radius: f64,
    /// `ρ`, kg/m.
    pub tread_density: f64,
    /// `m`, kg: wheel mass (for the centripetal force on a circle).
    pub wheel_mass: f64,
    /// The torus of the sidewall (the exact-arcs law needs it).
    pub geometry: TorusGeometry,
    /// `p`, Pa: gauge inflation pressure (the exact-arcs law needs it).
    pub pressure: f64,
    /// The sidewall law of the finite theory and of the simulator ([`SidewallLaw`]); the linear
    /// theory sees only its second-order part, (1.13), which is the same for every law.
    pub sidewall: SidewallLaw,
}

impl RollingTyre {
    /// From a tyre and a reading of (1.12), with the tyre's sidewall law
    /// ([`Tyre::sidewall_law`]).
    pub fn new(tyre: &Tyre, reading: Reading) -> Self {
        Self {
            coefficients: tyre.coefficients(reading),
            tread_radius: tyre.geometry().tread_radius(),
            tread_density: tyre.mass().tread_density,
            wheel_mass: tyre.mass().wheel_mass,
            geometry: *tyre.geometry(),
            pressure: tyre.pressure(),
            sidewall: tyre.sidewall_law(),
        }
    }

    /// The same tyre with the sidewall law `law`.
    pub fn with_sidewall(self, law: SidewallLaw) -> Self {
        Self {
            sidewall: law,
            ..self
        }
    }

    /// The sidewall potential of this tyre: its law, coefficients, torus and pressure.
    pub fn sidewall_potential(&self) -> SidewallPotential {
        SidewallPotential::new(
            self.sidewall,
            self.coefficients,
            self.geometry,
            self.pressure,
        )
    }

    /// Derived quantities (roots, relaxation length, …).
    pub fn derived(&self) -> Derived {
        Derived::new(&self.coefficients, self.tread_radius)
    }

    /// `g0 = ρ r³ Ω²`, N·m, at centre speed `speed` (m/s), `Ω = c/r`.
    pub fn g0(&self, speed: f64) -> f64 {
        self.tread_density * self.tread_radius * speed * speed
    }
}

/// The characteristics a vehicle-dynamics engineer reads off the steady states at one load
/// (straight rolling, F1 = 0, small slip angle, forward).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Characteristics {
    /// `P`, N.
    pub load: f64,
    /// `C_Fα = ∂F2/∂ε` at ε = 0, N/rad (exact for problem E, `= 2c_y(σ + a coth γh)²`, D3.19).
    pub cornering_stiffness: f64,
    /// `C_Mα = −∂M3/∂ε` at ε = 0, N·m/rad (positive: aligning), from the consistent-linear
    /// moment (D3.18), `= 2c_y[(σ² + σa coth γh) r sin(a/r) + a³/3]` (D3.20).
    pub aligning_stiffness: f64,
    /// `t = C_Mα / C_Fα`, m.
    pub pneumatic_trail: f64,
    /// Relaxation length `C_Fα / C_Fy`, m, with `C_Fy = F2/y` the lateral stiffness of the
    /// standing tyre (the wheel shifted laterally by `y` over a held contact, the free arc
    /// following by continuity at both edges). For this model
    /// `C_Fy = 2c_y(a + σ tanh γh)` and the relaxation length is
    /// `(σ + a coth γh)²/(a + σ tanh γh) ≈ σ + a`, the stretched-string value.
    pub relaxation_length: f64,
    /// Contact length `r(α2 − α1)`, m.
    pub contact_length: f64,
    /// Vertical stiffness `∂P/∂(r d2)`, N/m.
    pub vertical_stiffness: f64,
    /// Radial deflection `r d2`, m.
    pub deflection: f64,
}

/// Computes the steady state at `point` by `method`.
///
/// Each theory is a module of its own with its straight and circle problems inside
/// (`linear/`, `closed_form/`), and its `solve` chooses between them by
/// [`OperatingPoint::path_radius`]. A further theory is one more [`SteadyMethod`] variant and
/// one more arm here. A state whose displacement reaches the tread radius is an
/// [`SteadyError::OutsideModel`] error; a lateral displacement above a tenth of it adds a
/// warning.
pub fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    method: SteadyMethod,
) -> Result<SteadyState, SteadyError> {
    let mut state = match method {
        SteadyMethod::Exact => linear::solve(tyre, point),
        SteadyMethod::ClosedForm => closed_form::solve(tyre, point),
        SteadyMethod::Finite => finite::solve(tyre, point),
    }?;
    state
        .warnings
        .extend(check_size(&state, tyre.tread_radius)?);
    Ok(state)
}

/// The characteristics at vertical load `load` (N): straight rolling, `F1 = 0`, forward, the
/// default closure, by problem E. `C_Fα` and `C_Mα` are the exact ε-derivatives at ε = 0 (the
/// lateral problem is linear in sin ε, the in-plane problem depends on cos ε only), the
/// vertical stiffness is a central difference of P at `P(1 ± 10⁻³)`. Speed does not enter
/// (D3.14).
pub fn characteristics(tyre: &RollingTyre, load: f64) -> Result<Characteristics, SteadyError> {
    characteristics_with(tyre, load, SteadyMethod::Exact)
}

/// The characteristics at vertical load `load` (N) by the theory of `method`: the linear theory's
/// (problem E, see [`characteristics`]) for [`SteadyMethod::Exact`] and
/// [`SteadyMethod::ClosedForm`], the finite theory's for [`SteadyMethod::Finite`] (D6.12:
/// `C_Fα`, `C_Mα` by symmetric differences in ε, error `O(Δε²)`; the relaxation length from the
/// standing tyre's lateral stiffness, the vertical stiffness by a central difference in P).
pub fn characteristics_with(
    tyre: &RollingTyre,
    load: f64,
    method: SteadyMethod,
) -> Result<Characteristics, SteadyError> {
    match method.theory() {
        Theory::Linear => linear::characteristics(tyre, load),
        Theory::Finite => finite::characteristics(tyre, load),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn passenger() -> RollingTyre {
        RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
    }

    fn paper(load: f64, lateral_force: f64) -> OperatingPoint {
        OperatingPoint {
            closure: LateralClosure::Paper { lateral_force },
            ..OperatingPoint::straight(load, 0.0)
        }
    }

    #[test]
    fn a_lateral_force_far_beyond_the_tyre_is_outside_the_model() {
        // F2 = 1 MN at P = 10 N (the survey's P225): passed without a warning before.
        let t = passenger();
        for method in [SteadyMethod::Exact, SteadyMethod::ClosedForm] {
            let e = solve(&t, &paper(10.0, 1e6), method).unwrap_err();
            assert!(
                matches!(e, SteadyError::OutsideModel { .. }),
                "{method:?}: {e}"
            );
            assert!(e.is_input_error());
            let msg = e.to_string();
            assert!(
                msg.contains("lateral") && msg.contains("r = 0.3135 m"),
                "{msg}"
            );
        }
    }

    #[test]
    fn a_large_lateral_displacement_is_flagged() {
        let t = passenger();
        // Find a lateral force whose displacement is between a tenth of r and r.
        let flagged = [300.0, 1e3, 3e3, 1e4].into_iter().find_map(|f2| {
            let s = solve(&t, &paper(300.0, f2), SteadyMethod::Exact).ok()?;
            s.warnings
                .iter()
                .any(|w| w.quantity == "max|W|")
                .then_some(s)
        });
        let s = flagged.expect("some F2 gives a flagged state");
        let w = s.warnings.iter().find(|w| w.quantity == "max|W|").unwrap();
        assert!(w.value > LATERAL_LIMIT && w.value < 1.0, "{w:?}");
        // The ordinary point has no lateral warning.
        let s = solve(
            &t,
            &OperatingPoint::straight(300.0, 1f64.to_radians()),
            SteadyMethod::Exact,
        )
        .unwrap();
        assert!(
            s.warnings.iter().all(|w| w.quantity != "max|W|"),
            "{:?}",
            s.warnings
        );
    }

    #[test]
    fn validate_names_each_field_before_any_work() {
        let t = passenger();
        let ok = OperatingPoint::straight(300.0, 0.01);
        for method in [SteadyMethod::Exact, SteadyMethod::ClosedForm] {
            assert!(ok.validate(&t, method).is_ok());
            for (point, field) in [
                (OperatingPoint { load: 0.0, ..ok }, "load"),
                (
                    OperatingPoint {
                        load: f64::NAN,
                        ..ok
                    },
                    "load",
                ),
                (
                    OperatingPoint {
                        slip_angle: 1.6,
                        ..ok
                    },
                    "slip-angle",
                ),
                (OperatingPoint { speed: -1.0, ..ok }, "speed"),
                (
                    OperatingPoint {
                        longitudinal_force: f64::INFINITY,
                        ..ok
                    },
                    "longitudinal-force",
                ),
                (
                    OperatingPoint {
                        path_radius: Some(0.1),
                        slip_angle: 0.0,
                        ..ok
                    },
                    "path-radius",
                ),
                (
                    OperatingPoint {
                        path_radius: Some(50.0),
                        ..ok
                    },
                    "slip-angle",
                ),
                (paper(300.0, f64::NAN), "lateral-force"),
            ] {
                let e = point.validate(&t, method).unwrap_err();
                assert!(
                    matches!(e, SteadyError::InvalidInput { field: f, .. } if f == field),
                    "{method:?} {field}: {e}"
                );
                assert_eq!(
                    solve(&t, &point, method).unwrap_err().to_string(),
                    e.to_string()
                );
            }
        }
    }

    #[test]
    fn numbers_in_steady_errors_are_short() {
        let t = passenger();
        let e = solve(
            &t,
            &OperatingPoint::straight(1e300, 0.0),
            SteadyMethod::Exact,
        )
        .unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("1e300"), "{msg}");
        assert!(!msg.contains("000000"), "{msg}");
        let mut bad = t;
        bad.coefficients.n0 = f64::NEG_INFINITY;
        let msg = solve(
            &bad,
            &OperatingPoint::straight(300.0, 0.0),
            SteadyMethod::Exact,
        )
        .unwrap_err()
        .to_string();
        assert!(msg.contains("n0 = -inf N·m is not finite"), "{msg}");
        assert!(!msg.contains("Coefficients {"), "{msg}");
    }
}
