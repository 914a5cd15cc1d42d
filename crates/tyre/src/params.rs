//! Tyre files: a TOML description of one tyre (geometry, inflation, masses, optionally measured
//! coefficients), read in two stages into a validated [`Tyre`].
//!
//! # Format
//!
//! All lengths in m, pressure in Pa (gauge), masses in kg, inertias in kg·m², loads in N. The
//! three tables `[geometry]`, `[inflation]`, `[mass]` and every key in them are required;
//! `[load]` and `[model]` are optional; unknown keys are rejected anywhere in the file.
//!
//! ```toml
//! name = "passenger"                 # optional, default: file stem
//! description = "205/55 R16 car tyre" # optional, one line
//! source = "fitted to ETRTO nominal"  # optional, free text: where the numbers come from
//!
//! [geometry]
//! a = 0.2285        # m, wheel axis to the centre circle of the torus tube
//! b = 0.085         # m, tube radius; r = a + b is the tread radius
//! psi0_deg = 116.6  # degrees, bead half-angle, 5 ≤ ψ0 < 180
//!
//! [inflation]
//! pressure = 2.2e5  # Pa, gauge, > 0
//!
//! [mass]
//! tread_density = 2.0     # kg/m, ρ: mass of the tread per unit length
//! wheel_mass = 20.0       # kg, m
//! inertia_axle = 0.9      # kg·m², J2: about the axle
//! inertia_vertical = 0.5  # kg·m², J1: about the vertical axis through the centre
//!
//! # Optional: the tyre's rating. Without it, a command that needs a default load refuses and
//! # names `[load] nominal` and its `--load` / `--loads` flag.
//! [load]
//! nominal = 4000.0        # N, > 0 and ≤ maximum: the default operating load (FNOMIN)
//! maximum = 6031.0        # N, optional: the load capacity of the load index
//! index = "91"            # optional, the load index (or service description) as marked
//! source = "ETRTO LI 91 = 615 kg"  # optional, free text: where the numbers come from
//!
//! # Optional: the sidewall law of the finite theory and the simulator (default "quadratic",
//! # the paper's (1.13); "exact-arcs" is computed from geometry and pressure and cannot be
//! # combined with [coefficients]).
//! [model]
//! sidewall = "quadratic"
//!
//! # Optional: measured coefficients (N·m each) replacing the closed-form ones.
//! # [coefficients]
//! # n0 = -1200.0
//! # n1 = 9000.0
//! # n2 = 1500.0
//! # n3 = 1800.0
//! # n12 = 300.0
//! ```
//!
//! Stage 1 is serde with `deny_unknown_fields` (syntax, unknown/missing keys, wrong types);
//! stage 2 checks values (finite, positive, ψ0 in (0°, 180°), beads clear of the axle `a + b cos ψ0 > 0`, a stable override,
//! `0 < load.nominal ≤ load.maximum`, a known `model.sidewall`, no override with the exact-arcs law).
//! Every error is a [`TyreFileError`] that names the file, the dotted key (`geometry.psi0_deg`),
//! the offending value and the valid range.

use std::path::Path;

use serde::Deserialize;

use crate::derived::{self, Derived};
use crate::geometry::{GeometryError, TorusGeometry, LENGTH_RANGE_M, MIN_BEAD_HALF_ANGLE_DEG};
use crate::sidewall::Reading;
use crate::sidewall_law::SidewallLaw;
use crate::stiffness::{self, Coefficients, Method};
use crate::text::fmt_num;
pub use crate::toml_file::Location;
use crate::toml_file::{self, FileKind, Format, TomlFileError};

/// Mass properties of the wheel (section 2 of the paper).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MassProperties {
    /// `ρ`, kg/m: mass of the tread per unit length of the tread line.
    pub tread_density: f64,
    /// `m`, kg: mass of the wheel.
    pub wheel_mass: f64,
    /// `J2`, kg·m²: moment of inertia about the axle.
    pub inertia_axle: f64,
    /// `J1`, kg·m²: moment of inertia about the vertical axis through the wheel centre.
    pub inertia_vertical: f64,
}

/// The load rating of a tyre: its nominal load and, where known, its load capacity (the
/// `[load]` table of a tyre file).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LoadRating {
    /// Nominal load, N: the default vertical load of the steady commands (Pacejka's `FNOMIN`;
    /// users take about 65–70 % of the maximum load of the load index).
    pub nominal: f64,
    /// Maximum load, N: the load capacity of the load index (ETRTO / Tire and Rim Association
    /// tables) or the maker's limit; `None` when not given.
    pub maximum: Option<f64>,
    /// The load index or service description as marked on the tyre (`"91"`, `"156/150"`);
    /// `None` when not given.
    pub index: Option<String>,
    /// Where the numbers come from (empty when not given).
    pub source: String,
}

/// Why a tyre file (or a [`Tyre::new`] call) was rejected.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TyreFileError {
    /// An error every TOML file can have: I/O, syntax, unknown or missing key, wrong type, a
    /// number out of range.
    #[error(transparent)]
    File(#[from] TomlFileError),
    /// `a + b cos ψ0 ≤ 0`: the beads would sit on or across the wheel axis.
    #[error(
        "{location}: `geometry.a` = {a} m is too small for `geometry.b` = {b} m and `geometry.psi0_deg` = {psi0_deg}: \
         the bead radius a + b cos ψ0 = {bead_radius} m must be > 0 (valid range a/b > −cos ψ0 = {min_ratio:.4}; a/b = {ratio}), or the sidewall crosses the axle",
        a = fmt_num(.a),
        b = fmt_num(.b),
        psi0_deg = fmt_num(.psi0_deg),
        bead_radius = fmt_num(a + b * psi0_deg.to_radians().cos()),
        min_ratio = -psi0_deg.to_radians().cos(),
        ratio = fmt_num(a / b)
    )]
    SidewallCrossesAxle {
        /// File and line of `geometry.a`.
        location: Location,
        /// `a`, m.
        a: f64,
        /// `b`, m.
        b: f64,
        /// `ψ0`, degrees.
        psi0_deg: f64,
    },
    /// A `[coefficients]` override whose complete second-order potential is not positive definite.
    #[error(
        "{location}: `coefficients` override is unstable: the {kind} mode m = {mode} has energy {energy} N·m (valid range > 0 N·m for every mode; in-plane κ_v(m) = (n1 + 2 n12) m² + n2 − n0 (1 − m²)², lateral κ_w(m) = n3 − n0 m²)",
        energy = fmt_num(.energy)
    )]
    UnstableOverride {
        /// File and line of the `[coefficients]` table.
        location: Location,
        /// `"in-plane"` or `"lateral"`.
        kind: &'static str,
        /// Wave number of the weakest mode.
        mode: u32,
        /// Its energy per π/2, N·m (≤ 0).
        energy: f64,
    },
    /// The closed-form coefficients of a valid geometry and pressure are not finite (the scale
    /// `p b³` overflows or underflows, or the shape functions lose every digit), or their
    /// derived quantities are not.
    #[error(
        "{location}: `inflation.pressure` = {pressure} Pa with `geometry.b` = {b} m, `geometry.a` = {a} m and \
         `geometry.psi0_deg` = {psi0_deg} gives {quantity} = {value}, which is not finite \
         (p b³ = {scale} N·m; valid range: {MIN_SCALE:e} ≤ p b³ ≤ {MAX_SCALE:e} N·m and finite coefficients)",
        pressure = fmt_num(.pressure),
        a = fmt_num(.a),
        b = fmt_num(.b),
        psi0_deg = fmt_num(.psi0_deg),
        value = fmt_num(.value),
        scale = fmt_num(pressure * b.powi(3))
    )]
    CoefficientsNotFinite {
        /// File and line of `inflation.pressure`.
        location: Location,
        /// `p`, Pa.
        pressure: f64,
        /// `a`, m.
        a: f64,
        /// `b`, m.
        b: f64,
        /// `ψ0`, degrees.
        psi0_deg: f64,
        /// The first quantity that is not finite, with its unit (`n0 (N·m)`, `σ (m)`, …).
        quantity: &'static str,
        /// Its value.
        value: f64,
    },
    /// A `[coefficients]` override whose relaxation length `σ = r √(−n0/n3)` exceeds the
    /// model's range, [`MAX_RELAXATION_RATIO`] tread radii: the lateral stiffness is negligible.
    #[error(
        "{location}: `coefficients` override is outside the model: the relaxation length σ = r √(−n0/n3) = {sigma} m \
         is {ratio} tread radii (valid range: σ ≤ {MAX_RELAXATION_RATIO} r = {limit} m; raise `coefficients.n3`)",
        sigma = fmt_num(.sigma),
        ratio = fmt_num(sigma / tread_radius),
        limit = fmt_num(MAX_RELAXATION_RATIO * tread_radius)
    )]
    RelaxationLengthTooLong {
        /// File and line of the `[coefficients]` table.
        location: Location,
        /// `σ`, m.
        sigma: f64,
        /// `r`, m.
        tread_radius: f64,
    },
    /// The geometry was rejected by [`TorusGeometry::new`] (from files only for what no single
    /// key decides, e.g. the aspect ratio: each key is checked on its own first).
    #[error("{location}: invalid `geometry` (`a`, `b`, `psi0_deg`): {source}")]
    Geometry {
        /// File.
        location: Location,
        /// The geometry error.
        #[source]
        source: GeometryError,
    },
    /// A `[model] sidewall` that names no law.
    #[error(
        "{location}: `model.sidewall` = \"{value}\" is not valid: valid values are {valid}",
        valid = SidewallLaw::ALL.map(|l| format!("\"{}\"", l.name())).join(", ")
    )]
    UnknownSidewallLaw {
        /// File and line of `model.sidewall`.
        location: Location,
        /// The name given.
        value: String,
    },
    /// The exact-arcs law together with a `[coefficients]` override: the exact law is computed
    /// from the geometry and the pressure, so the override would not be used consistently.
    #[error(
        "{location}: `model.sidewall` = \"exact-arcs\" cannot be combined with a `[coefficients]` override: \
         the exact-arcs law is computed from the geometry and the pressure (remove `[coefficients]`, or use \
         sidewall = \"quadratic\")"
    )]
    ExactArcsWithOverride {
        /// File and line of `model.sidewall` (or the call that asked for it).
        location: Location,
    },
    /// No built-in preset of that name.
    #[error("unknown preset `{name}`; available presets: {available}")]
    UnknownPreset {
        /// The name asked for.
        name: String,
        /// Comma-separated list of the built-in presets.
        available: String,
    },
}

/// The smallest coefficient scale `p b³` (N·m) a tyre may have: below it the coefficients
/// underflow and their ratios are NaN.
pub const MIN_SCALE: f64 = 1e-100;

/// The largest coefficient scale `p b³` (N·m) a tyre may have: above it products of
/// coefficients overflow.
pub const MAX_SCALE: f64 = 1e100;

/// The longest relaxation length `σ = r √(−n0/n3)` of a `[coefficients]` override, in tread
/// radii: beyond it the free arc has no lateral stiffness to speak of and the lateral theory
/// (3.5) degenerates (the closed-form coefficients of real tyres give σ/r ≈ 0.1–1).
pub const MAX_RELAXATION_RATIO: f64 = 1000.0;

/// A built-in tyre file.
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// Name, as used by [`Tyre::preset`] and `tyre --preset`.
    pub name: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The TOML text of the tyre file.
    pub toml: &'static str,
}

/// The built-in presets (the files in `crates/tyre/presets/`).
pub static PRESETS: &[Preset] = &[
    Preset {
        name: "passenger",
        description: "passenger-car tyre, torus fitted to ETRTO 205/55 R16 at 2.2 bar",
        toml: include_str!("../presets/passenger.toml"),
    },
    Preset {
        name: "passenger-205-60-r15",
        description: "passenger-car tyre, torus fitted to ETRTO 205/60 R15 91 at 2.2 bar",
        toml: include_str!("../presets/passenger-205-60-r15.toml"),
    },
    Preset {
        name: "truck",
        description: "truck tyre, torus fitted to ETRTO 315/80 R22.5 at 8.5 bar",
        toml: include_str!("../presets/truck.toml"),
    },
    Preset {
        name: "bicycle",
        description: "road-bicycle tyre, torus fitted to ETRTO 25-622 (700x25C) at 6.5 bar",
        toml: include_str!("../presets/bicycle.toml"),
    },
];

/// A validated tyre: geometry, inflation pressure, masses and optionally measured coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct Tyre {
    name: String,
    description: String,
    source: String,
    geometry: TorusGeometry,
    pressure: f64,
    mass: MassProperties,
    coefficients_override: Option<Coefficients>,
    load: Option<LoadRating>,
    sidewall_law: SidewallLaw,
}

// ---------------------------------------------------------------------------------------------
// Stage 1: the raw file, as serde sees it.

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    name: Option<String>,
    description: Option<String>,
    source: Option<String>,
    geometry: RawGeometry,
    inflation: RawInflation,
    mass: RawMass,
    load: Option<RawLoad>,
    model: Option<RawModel>,
    coefficients: Option<RawCoefficients>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLoad {
    nominal: f64,
    maximum: Option<f64>,
    index: Option<String>,
    source: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModel {
    sidewall: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGeometry {
    a: f64,
    b: f64,
    psi0_deg: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInflation {
    pressure: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMass {
    tread_density: f64,
    wheel_mass: f64,
    inertia_axle: f64,
    inertia_vertical: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCoefficients {
    n0: f64,
    n1: f64,
    n2: f64,
    n3: f64,
    n12: f64,
}

/// What each key of the format holds (for missing-key and wrong-type messages).
fn expectation(key: &str) -> &'static str {
    match key {
        "name" | "description" | "source" => "a string (optional)",
        "geometry" => "a table [geometry] with a, b (m) and psi0_deg (degrees)",
        "inflation" => "a table [inflation] with pressure (Pa)",
        "mass" => {
            "a table [mass] with tread_density (kg/m), wheel_mass (kg), inertia_axle and inertia_vertical (kg m^2)"
        }
        "coefficients" => "an optional table [coefficients] with n0, n1, n2, n3, n12 (N·m)",
        "load" => "an optional table [load] with nominal (N) and optionally maximum (N), index and source",
        "model" => "an optional table [model] with sidewall (\"quadratic\" or \"exact-arcs\")",
        "load.nominal" => "a number, N, finite, > 0 and ≤ load.maximum",
        "load.maximum" => "a number, N, finite, ≥ load.nominal (optional)",
        "load.index" | "load.source" => "a string (optional)",
        "model.sidewall" => "a string, \"quadratic\" or \"exact-arcs\" (optional, default \"quadratic\")",
        "geometry.a" => "a number, m, finite, > 0 and > geometry.b",
        "geometry.b" => "a number, m, finite, > 0 and < geometry.a",
        "geometry.psi0_deg" => "a number, degrees, 5 ≤ psi0_deg < 180",
        "inflation.pressure" => "a number, Pa (gauge), finite, > 0",
        "mass.tread_density" => "a number, kg/m, finite, > 0",
        "mass.wheel_mass" => "a number, kg, finite, > 0",
        "mass.inertia_axle" | "mass.inertia_vertical" => "a number, kg m^2, finite, > 0",
        "coefficients.n0" => "a number, N·m, finite, < 0",
        k if k.starts_with("coefficients.") => "a number, N·m, finite",
        _ => "a valid value",
    }
}

/// Stage 1 of a tyre file: serde messages of a value of the wrong type, what each key holds.
const FORMAT: Format = Format {
    kind: FileKind::Tyre,
    wrong_type: &["invalid type", "invalid value"],
    expectation,
};

// ---------------------------------------------------------------------------------------------
// Stage 2: values.

/// Checks the values of a tyre, with errors naming their keys.
type Checker<'a> = toml_file::Checker<'a, TyreFileError>;

impl Checker<'_> {
    fn positive(&self, key: &str, value: f64, unit: &'static str) -> Result<f64, TyreFileError> {
        let range = match unit {
            "m" => "finite, > 0 m",
            "Pa" => "finite, > 0 Pa (gauge pressure)",
            "kg" => "finite, > 0 kg",
            "kg/m" => "finite, > 0 kg/m",
            "kg m^2" => "finite, > 0 kg m^2",
            _ => "finite, > 0",
        };
        self.check(key, value, unit, range, |v| v > 0.0)
    }

    fn mass(&self, m: &MassProperties) -> Result<(), TyreFileError> {
        self.positive("mass.tread_density", m.tread_density, "kg/m")?;
        self.positive("mass.wheel_mass", m.wheel_mass, "kg")?;
        self.positive("mass.inertia_axle", m.inertia_axle, "kg m^2")?;
        self.positive("mass.inertia_vertical", m.inertia_vertical, "kg m^2")?;
        Ok(())
    }

    fn coefficients(&self, c: &Coefficients) -> Result<(), TyreFileError> {
        self.check(
            "coefficients.n0",
            c.n0,
            "N·m",
            "finite, < 0 N·m (the tread is in tension -n0/r)",
            |v| v < 0.0,
        )?;
        for (key, value) in [
            ("coefficients.n1", c.n1),
            ("coefficients.n2", c.n2),
            ("coefficients.n3", c.n3),
            ("coefficients.n12", c.n12),
        ] {
            self.check(key, value, "N·m", "finite", |_| true)?;
        }
        let s = derived::stability(c);
        if !s.is_stable() {
            let (kind, mode, energy) = if s.in_plane_min <= s.lateral_min {
                ("in-plane", s.in_plane_min_mode, s.in_plane_min)
            } else {
                ("lateral", s.lateral_min_mode, s.lateral_min)
            };
            return Err(TyreFileError::UnstableOverride {
                location: self.location("coefficients"),
                kind,
                mode,
                energy,
            });
        }
        Ok(())
    }

    /// The override `c` on a tyre of tread radius `r` (m): a relaxation length within the
    /// model's range.
    fn relaxation_length(&self, c: &Coefficients, r: f64) -> Result<(), TyreFileError> {
        let sigma = Derived::new(c, r).relaxation_length;
        if sigma.is_finite() && sigma <= MAX_RELAXATION_RATIO * r {
            return Ok(());
        }
        Err(TyreFileError::RelaxationLengthTooLong {
            location: self.location("coefficients"),
            sigma,
            tread_radius: r,
        })
    }

    /// The `[load]` table: finite `0 < nominal ≤ maximum` (N), each key named.
    fn load(&self, raw: &RawLoad) -> Result<LoadRating, TyreFileError> {
        let maximum = match raw.maximum {
            Some(m) => Some(self.check("load.maximum", m, "N", "finite, > 0 N", |v| v > 0.0)?),
            None => None,
        };
        let range = match maximum {
            Some(m) => format!("finite, 0 N < nominal ≤ load.maximum = {} N", fmt_num(m)),
            None => "finite, > 0 N".to_string(),
        };
        let nominal = self.check("load.nominal", raw.nominal, "N", range, |v| {
            v > 0.0 && maximum.map_or(true, |m| v <= m)
        })?;
        Ok(LoadRating {
            nominal,
            maximum,
            index: raw.index.clone(),
            source: raw.source.clone().unwrap_or_default(),
        })
    }

    /// The `[model]` table's sidewall law (default [`SidewallLaw::Quadratic`]): a known name,
    /// and not the exact-arcs law beside a `[coefficients]` override.
    fn sidewall_law(
        &self,
        raw: Option<&RawModel>,
        has_override: bool,
    ) -> Result<SidewallLaw, TyreFileError> {
        let Some(name) = raw.and_then(|m| m.sidewall.as_deref()) else {
            return Ok(SidewallLaw::default());
        };
        let law =
            SidewallLaw::from_name(name).ok_or_else(|| TyreFileError::UnknownSidewallLaw {
                location: self.location("model.sidewall"),
                value: name.to_string(),
            })?;
        self.law_with_override(law, has_override)?;
        Ok(law)
    }

    /// Refuses the exact-arcs law on a tyre with a `[coefficients]` override.
    fn law_with_override(&self, law: SidewallLaw, has_override: bool) -> Result<(), TyreFileError> {
        if law == SidewallLaw::ExactArcs && has_override {
            return Err(TyreFileError::ExactArcsWithOverride {
                location: self.location("model.sidewall"),
            });
        }
        Ok(())
    }

    /// The closed-form coefficients of `geometry` at `pressure` (Pa), in both readings of
    /// (1.12), and their derived quantities: finite, with the scale `p b³` in
    /// [[`MIN_SCALE`], [`MAX_SCALE`]].
    fn closed_form(&self, geometry: &TorusGeometry, pressure: f64) -> Result<(), TyreFileError> {
        let b = geometry.tube_radius();
        let not_finite = |quantity, value| TyreFileError::CoefficientsNotFinite {
            location: self.location("inflation.pressure"),
            pressure,
            a: geometry.torus_radius(),
            b,
            psi0_deg: geometry.bead_half_angle().to_degrees(),
            quantity,
            value,
        };
        let scale = pressure * b.powi(3);
        if !(MIN_SCALE..=MAX_SCALE).contains(&scale) {
            return Err(not_finite("the coefficients' scale p b³ (N·m)", scale));
        }
        for reading in [Reading::Consistent, Reading::Printed] {
            let n = stiffness::coefficients(geometry, pressure, reading, Method::ClosedForm);
            let names = ["n0 (N·m)", "n1 (N·m)", "n2 (N·m)", "n3 (N·m)", "n12 (N·m)"];
            if let Some((name, value)) = names
                .into_iter()
                .zip(n.to_array())
                .find(|(_, v)| !v.is_finite())
            {
                return Err(not_finite(name, value));
            }
            if let Some((name, value)) =
                derived_not_finite(&Derived::new(&n, geometry.tread_radius()))
            {
                return Err(not_finite(name, value));
            }
        }
        Ok(())
    }
}

/// The first derived quantity of `d` that is not finite, named with its unit: the ratios of
/// the coefficients (the roots and `σ`, `γ` are NaN for a negative `n3` in a reading that is
/// unstable, which the steady solvers reject with their reason).
fn derived_not_finite(d: &Derived) -> Option<(&'static str, f64)> {
    [
        ("the tread tension T0 (N)", d.tread_tension),
        ("the lateral stiffness c_y (N/m²)", d.lateral_stiffness),
        (
            "the circumferential stiffness c_x (N/m²)",
            d.circumferential_stiffness,
        ),
        ("the radial stiffness c_r (N/m²)", d.radial_stiffness),
        ("n̄", d.n_bar),
    ]
    .into_iter()
    .find(|(_, v)| !v.is_finite())
}

impl Tyre {
    /// Builds a tyre from a validated geometry, gauge pressure `pressure` (Pa) and masses.
    ///
    /// Fails unless the pressure and every mass and inertia are finite and positive.
    pub fn new(
        name: impl Into<String>,
        geometry: TorusGeometry,
        pressure: f64,
        mass: MassProperties,
    ) -> Result<Tyre, TyreFileError> {
        let name = name.into();
        let origin = format!("Tyre::new({name})");
        let checker = Checker::new(&origin, FileKind::Tyre, &|_| None);
        checker.positive("inflation.pressure", pressure, "Pa")?;
        checker.mass(&mass)?;
        checker.closed_form(&geometry, pressure)?;
        Ok(Tyre {
            name,
            description: String::new(),
            source: String::new(),
            geometry,
            pressure,
            mass,
            coefficients_override: None,
            load: None,
            sidewall_law: SidewallLaw::default(),
        })
    }

    /// Replaces the closed-form coefficients by `c` (N·m each), e.g. calibrated to a measured
    /// tyre. Fails unless all are finite, `n0 < 0`, and the complete second-order potential is
    /// positive definite mode by mode ([`derived::stability`]), and unless the tyre's sidewall
    /// law is [`SidewallLaw::Quadratic`] (the exact-arcs law is computed from the geometry).
    pub fn with_coefficients(self, c: Coefficients) -> Result<Tyre, TyreFileError> {
        let origin = format!("Tyre::with_coefficients({})", self.name);
        let checker = Checker::new(&origin, FileKind::Tyre, &|_| None);
        checker.law_with_override(self.sidewall_law, true)?;
        checker.coefficients(&c)?;
        checker.relaxation_length(&c, self.geometry.tread_radius())?;
        Ok(Tyre {
            coefficients_override: Some(c),
            ..self
        })
    }

    /// Sets the load rating (`[load]`): fails unless `0 < nominal ≤ maximum`, both finite (N).
    pub fn with_load(self, load: LoadRating) -> Result<Tyre, TyreFileError> {
        let origin = format!("Tyre::with_load({})", self.name);
        let checker = Checker::new(&origin, FileKind::Tyre, &|_| None);
        let raw = RawLoad {
            nominal: load.nominal,
            maximum: load.maximum,
            index: load.index,
            source: Some(load.source),
        };
        Ok(Tyre {
            load: Some(checker.load(&raw)?),
            ..self
        })
    }

    /// Sets the sidewall law (`[model] sidewall`, the command line's `--sidewall`): fails for
    /// [`SidewallLaw::ExactArcs`] on a tyre with a `[coefficients]` override.
    pub fn with_sidewall_law(self, law: SidewallLaw) -> Result<Tyre, TyreFileError> {
        let origin = format!("Tyre::with_sidewall_law({})", self.name);
        let checker = Checker::new(&origin, FileKind::Tyre, &|_| None);
        checker.law_with_override(law, self.coefficients_override.is_some())?;
        Ok(Tyre {
            sidewall_law: law,
            ..self
        })
    }

    /// Sets the one-line description.
    pub fn with_description(self, description: impl Into<String>) -> Tyre {
        Tyre {
            description: description.into(),
            ..self
        }
    }

    /// Parses and validates a tyre file. `origin` names the file in error messages (a path, or
    /// e.g. `preset `truck``); it is also the default name (its file stem).
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Tyre, TyreFileError> {
        let (raw, doc): (RawFile, _) = toml_file::parse(text, origin, &FORMAT)?;
        let line = |key: &str| doc.key_line(key);
        let checker = Checker::new(origin, FileKind::Tyre, &line);

        let g = &raw.geometry;
        // The geometry's own bounds (`geometry::LENGTH_RANGE_M`, `MIN_BEAD_HALF_ANGLE_DEG`),
        // checked here so that the message names the key.
        let (min_length, max_length) = LENGTH_RANGE_M;
        let length = |key: &str, value: f64| {
            checker.check(
                key,
                value,
                "m",
                format!(
                    "finite, {min_length:e} m ≤ {} ≤ {max_length:e} m",
                    &key[9..]
                ),
                |v| (min_length..=max_length).contains(&v),
            )
        };
        let a = length("geometry.a", g.a)?;
        let b = length("geometry.b", g.b)?;
        let psi0_deg = checker.check(
            "geometry.psi0_deg",
            g.psi0_deg,
            "degrees",
            format!(
                "{MIN_BEAD_HALF_ANGLE_DEG} ≤ psi0_deg < 180 degrees (below \
                 {MIN_BEAD_HALF_ANGLE_DEG}° the shape functions (1.9) lose their digits)"
            ),
            |v| (MIN_BEAD_HALF_ANGLE_DEG..180.0).contains(&v),
        )?;
        if a + b * psi0_deg.to_radians().cos() <= 0.0 {
            return Err(TyreFileError::SidewallCrossesAxle {
                location: checker.location("geometry.a"),
                a,
                b,
                psi0_deg,
            });
        }
        let geometry = TorusGeometry::new(a, b, psi0_deg.to_radians()).map_err(|source| {
            TyreFileError::Geometry {
                location: checker.location("geometry"),
                source,
            }
        })?;
        let pressure = checker.positive("inflation.pressure", raw.inflation.pressure, "Pa")?;
        let m = &raw.mass;
        let mass = MassProperties {
            tread_density: m.tread_density,
            wheel_mass: m.wheel_mass,
            inertia_axle: m.inertia_axle,
            inertia_vertical: m.inertia_vertical,
        };
        checker.mass(&mass)?;
        let coefficients_override = match &raw.coefficients {
            None => {
                checker.closed_form(&geometry, pressure)?;
                None
            }
            Some(c) => {
                let c = Coefficients {
                    n0: c.n0,
                    n1: c.n1,
                    n2: c.n2,
                    n3: c.n3,
                    n12: c.n12,
                };
                checker.coefficients(&c)?;
                checker.relaxation_length(&c, geometry.tread_radius())?;
                Some(c)
            }
        };
        let load = raw.load.as_ref().map(|l| checker.load(l)).transpose()?;
        let sidewall_law =
            checker.sidewall_law(raw.model.as_ref(), coefficients_override.is_some())?;
        let name = raw.name.unwrap_or_else(|| toml_file::default_name(origin));
        Ok(Tyre {
            name,
            description: raw.description.unwrap_or_default(),
            source: raw.source.unwrap_or_default(),
            geometry,
            pressure,
            mass,
            coefficients_override,
            load,
            sidewall_law,
        })
    }

    /// Reads and validates the tyre file at `path` (see the module docs for the format).
    pub fn from_path(path: &Path) -> Result<Tyre, TyreFileError> {
        let text = toml_file::read(path, FileKind::Tyre)?;
        Tyre::from_toml_str(&text, &path.display().to_string())
    }

    /// One of the built-in [`PRESETS`] by name.
    pub fn preset(name: &str) -> Result<Tyre, TyreFileError> {
        let preset = PRESETS.iter().find(|p| p.name == name).ok_or_else(|| {
            TyreFileError::UnknownPreset {
                name: name.to_string(),
                available: PRESETS
                    .iter()
                    .map(|p| p.name)
                    .collect::<Vec<_>>()
                    .join(", "),
            }
        })?;
        Tyre::from_toml_str(preset.toml, &format!("presets/{}.toml", preset.name))
    }

    /// Name of the tyre.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// One-line description (empty if none was given).
    pub fn description(&self) -> &str {
        &self.description
    }

    /// Where the numbers come from (the file's `source` string; empty if none was given).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Undeformed torus geometry.
    pub fn geometry(&self) -> &TorusGeometry {
        &self.geometry
    }

    /// Gauge inflation pressure `p`, Pa.
    pub fn pressure(&self) -> f64 {
        self.pressure
    }

    /// Masses and moments of inertia.
    pub fn mass(&self) -> &MassProperties {
        &self.mass
    }

    /// The `[coefficients]` override, N·m each, if one was given.
    pub fn coefficients_override(&self) -> Option<&Coefficients> {
        self.coefficients_override.as_ref()
    }

    /// The load rating (`[load]`), if the file gives one.
    pub fn load(&self) -> Option<&LoadRating> {
        self.load.as_ref()
    }

    /// Nominal load, N (`[load] nominal`): the default vertical load of the steady commands;
    /// `None` when the file has no `[load]` table.
    pub fn nominal_load(&self) -> Option<f64> {
        self.load.as_ref().map(|l| l.nominal)
    }

    /// Maximum load, N (`[load] maximum`), if given.
    pub fn maximum_load(&self) -> Option<f64> {
        self.load.as_ref().and_then(|l| l.maximum)
    }

    /// The sidewall law of the finite theory and of the simulator (`[model] sidewall`,
    /// default [`SidewallLaw::Quadratic`]).
    pub fn sidewall_law(&self) -> SidewallLaw {
        self.sidewall_law
    }

    /// The coefficients `n0, n1, n2, n3, n12` (N·m): the override if present (`reading` is then
    /// irrelevant), else the closed form of (1.13) in the given reading of (1.12).
    pub fn coefficients(&self, reading: Reading) -> Coefficients {
        self.coefficients_override.unwrap_or_else(|| {
            stiffness::coefficients(&self.geometry, self.pressure, reading, Method::ClosedForm)
        })
    }

    /// Derived quantities (tread tension, foundation stiffnesses, relaxation length, free-arc
    /// roots, stability) of [`Tyre::coefficients`].
    pub fn derived(&self, reading: Reading) -> Derived {
        Derived::new(&self.coefficients(reading), self.geometry.tread_radius())
    }
}

/// JSON/TOML view of a tyre; every key carries its unit (`_m`, `_pa`, `_kg`, ...).
#[derive(serde::Serialize)]
struct TyreSummary<'a> {
    name: &'a str,
    description: &'a str,
    source: &'a str,
    geometry: GeometrySummary,
    pressure_pa: f64,
    mass: MassSummary,
    load: Option<LoadSummary<'a>>,
    sidewall: &'static str,
    coefficients_override: Option<&'a Coefficients>,
}

#[derive(serde::Serialize)]
struct LoadSummary<'a> {
    nominal_n: f64,
    maximum_n: Option<f64>,
    index: Option<&'a str>,
    source: &'a str,
}

#[derive(serde::Serialize)]
struct GeometrySummary {
    a_m: f64,
    b_m: f64,
    psi0_deg: f64,
    psi0_rad: f64,
    tread_radius_m: f64,
    aspect_ratio: f64,
    bead_radius_m: f64,
    bead_half_width_m: f64,
    section_height_m: f64,
    section_width_m: f64,
    enclosed_volume_m3: f64,
}

#[derive(serde::Serialize)]
struct MassSummary {
    tread_density_kg_per_m: f64,
    wheel_mass_kg: f64,
    inertia_axle_kg_m2: f64,
    inertia_vertical_kg_m2: f64,
}

impl serde::Serialize for Tyre {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let g = &self.geometry;
        let m = &self.mass;
        TyreSummary {
            name: &self.name,
            description: &self.description,
            source: &self.source,
            geometry: GeometrySummary {
                a_m: g.torus_radius(),
                b_m: g.tube_radius(),
                psi0_deg: g.bead_half_angle().to_degrees(),
                psi0_rad: g.bead_half_angle(),
                tread_radius_m: g.tread_radius(),
                aspect_ratio: g.aspect_ratio(),
                bead_radius_m: g.bead_radius(),
                bead_half_width_m: g.bead_half_width(),
                section_height_m: g.section_height(),
                section_width_m: g.section_width(),
                enclosed_volume_m3: g.enclosed_volume(),
            },
            pressure_pa: self.pressure,
            mass: MassSummary {
                tread_density_kg_per_m: m.tread_density,
                wheel_mass_kg: m.wheel_mass,
                inertia_axle_kg_m2: m.inertia_axle,
                inertia_vertical_kg_m2: m.inertia_vertical,
            },
            load: self.load.as_ref().map(|l| LoadSummary {
                nominal_n: l.nominal,
                maximum_n: l.maximum,
                index: l.index.as_deref(),
                source: &l.source,
            }),
            sidewall: self.sidewall_law.name(),
            coefficients_override: self.coefficients_override.as_ref(),
        }
        .serialize(serializer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
name = "test"
[geometry]
a = 0.2285
b = 0.085
psi0_deg = 116.6
[inflation]
pressure = 2.2e5
[mass]
tread_density = 2.0
wheel_mass = 20.0
inertia_axle = 0.9
inertia_vertical = 0.5
"#;

    const ORIGIN: &str = "dir/my-tyre.toml";

    /// `GOOD` with `line` (a `key = value` line or a fragment) replaced by `with`.
    fn edit(line: &str, with: &str) -> String {
        assert!(GOOD.contains(line), "{line}");
        GOOD.replacen(line, with, 1)
    }

    fn error_of(text: &str) -> String {
        let err = Tyre::from_toml_str(text, ORIGIN).expect_err("should be rejected");
        let msg = err.to_string();
        assert!(msg.contains(ORIGIN), "no origin in: {msg}");
        msg
    }

    fn assert_has(msg: &str, parts: &[&str]) {
        for p in parts {
            assert!(msg.contains(p), "`{p}` missing from: {msg}");
        }
    }

    #[test]
    fn good_file_parses() {
        let t = Tyre::from_toml_str(GOOD, ORIGIN).unwrap();
        assert_eq!(t.name(), "test");
        assert!((t.geometry().tread_radius() - 0.3135).abs() < 1e-12);
        assert!((t.geometry().bead_half_angle().to_degrees() - 116.6).abs() < 1e-9);
        assert_eq!(t.pressure(), 2.2e5);
        assert_eq!(t.mass().inertia_axle, 0.9);
        assert!(t.coefficients_override().is_none());
    }

    #[test]
    fn name_defaults_to_file_stem() {
        let t = Tyre::from_toml_str(&edit("name = \"test\"\n", ""), ORIGIN).unwrap();
        assert_eq!(t.name(), "my-tyre");
    }

    #[test]
    fn unknown_key_is_named_with_its_table() {
        let msg = error_of(&edit("b = 0.085", "b = 0.085\nradius = 0.3"));
        assert_has(&msg, &["geometry.radius", "psi0_deg", ":6"]);
        let msg = error_of(&format!("{GOOD}\n[extra]\nx = 1\n"));
        assert_has(&msg, &["`extra`", "geometry", "coefficients"]);
        let msg = error_of(&format!("colour = \"red\"\n{GOOD}"));
        assert_has(&msg, &["`colour`", ":1"]);
    }

    #[test]
    fn missing_key_is_named() {
        let msg = error_of(&edit("psi0_deg = 116.6\n", ""));
        assert_has(
            &msg,
            &[
                "missing key `geometry.psi0_deg`",
                "degrees",
                "5 ≤ psi0_deg < 180",
            ],
        );
        let msg = error_of(&edit("[inflation]\npressure = 2.2e5\n", ""));
        assert_has(&msg, &["missing key `inflation`", "Pa"]);
    }

    #[test]
    fn wrong_type_is_named() {
        let msg = error_of(&edit("wheel_mass = 20.0", "wheel_mass = \"heavy\""));
        assert_has(&msg, &["`mass.wheel_mass`", "heavy", "kg", "> 0", ":11"]);
        let msg = error_of(&edit("pressure = 2.2e5", "pressure = true"));
        assert_has(&msg, &["`inflation.pressure`", "true", "Pa"]);
    }

    #[test]
    fn integers_are_accepted_as_numbers() {
        let t = Tyre::from_toml_str(&edit("wheel_mass = 20.0", "wheel_mass = 20"), ORIGIN).unwrap();
        assert_eq!(t.mass().wheel_mass, 20.0);
    }

    #[test]
    fn nan_and_inf_are_rejected() {
        let msg = error_of(&edit("pressure = 2.2e5", "pressure = nan"));
        assert_has(
            &msg,
            &["`inflation.pressure` = NaN Pa", "finite, > 0 Pa", ":8"],
        );
        let msg = error_of(&edit("a = 0.2285", "a = inf"));
        assert_has(
            &msg,
            &["`geometry.a` = inf m", "finite, 1e-6 m ≤ a ≤ 1e6 m"],
        );
        let msg = error_of(&edit("psi0_deg = 116.6", "psi0_deg = -nan"));
        assert_has(
            &msg,
            &["`geometry.psi0_deg` = NaN degrees", "5 ≤ psi0_deg < 180"],
        );
    }

    #[test]
    fn non_positive_values_are_rejected() {
        for (line, with, key, value, range) in [
            (
                "b = 0.085",
                "b = 0.0",
                "geometry.b",
                "0 m",
                "1e-6 m ≤ b ≤ 1e6 m",
            ),
            (
                "a = 0.2285",
                "a = -0.2",
                "geometry.a",
                "-0.2 m",
                "1e-6 m ≤ a ≤ 1e6 m",
            ),
            (
                "pressure = 2.2e5",
                "pressure = -1e5",
                "inflation.pressure",
                "-100000 Pa",
                "> 0 Pa",
            ),
            (
                "tread_density = 2.0",
                "tread_density = 0",
                "mass.tread_density",
                "0 kg/m",
                "> 0 kg/m",
            ),
            (
                "wheel_mass = 20.0",
                "wheel_mass = -20",
                "mass.wheel_mass",
                "-20 kg",
                "> 0 kg",
            ),
            (
                "inertia_axle = 0.9",
                "inertia_axle = 0",
                "mass.inertia_axle",
                "0 kg m^2",
                "> 0 kg m^2",
            ),
            (
                "inertia_vertical = 0.5",
                "inertia_vertical = -0.5",
                "mass.inertia_vertical",
                "-0.5 kg m^2",
                "> 0 kg m^2",
            ),
        ] {
            let msg = error_of(&edit(line, with));
            assert_has(&msg, &[&format!("`{key}` = {value}"), range]);
        }
    }

    #[test]
    fn bead_angle_limits_are_rejected() {
        for value in ["0", "0.0", "1", "4.9", "180", "180.0", "200.5"] {
            let msg = error_of(&edit("psi0_deg = 116.6", &format!("psi0_deg = {value}")));
            let shown = value.trim_end_matches(".0");
            assert_has(
                &msg,
                &[
                    &format!("`geometry.psi0_deg` = {shown} degrees"),
                    "5 ≤ psi0_deg < 180",
                    ":6",
                ],
            );
        }
    }

    #[test]
    fn sidewall_crossing_the_axle_is_rejected() {
        // ψ0 = 116.6°: −cos ψ0 = 0.4478, so a/b = 0.4 puts the beads across the axle …
        let msg = error_of(&edit("a = 0.2285", "a = 0.034"));
        assert_has(
            &msg,
            &[
                "`geometry.a` = 0.034 m",
                "`geometry.b` = 0.085 m",
                "a/b > −cos ψ0 = 0.4478",
                "a/b = 0.4)",
                ":4",
            ],
        );
        // … while a/b = 0.6 < 1 is a valid sidewall (the rest of the torus is not the tyre).
        let text = edit("a = 0.2285", "a = 0.051");
        assert!(Tyre::from_toml_str(&text, "ok.toml").is_ok());
    }

    #[test]
    fn syntax_errors_give_the_line() {
        let msg = error_of(&edit("b = 0.085", "b = = 0.085"));
        assert_has(&msg, &["TOML syntax error", ":5"]);
    }

    #[test]
    fn unreadable_file_is_named() {
        let path = Path::new("/nonexistent/dir/tyre.toml");
        let msg = Tyre::from_path(path).unwrap_err().to_string();
        assert_has(&msg, &["/nonexistent/dir/tyre.toml", "cannot read"]);
    }

    fn with_override(n: [f64; 5]) -> String {
        let v: Vec<String> = n
            .iter()
            .map(|x| {
                if x.is_nan() {
                    "nan".into()
                } else {
                    format!("{x:?}")
                }
            })
            .collect();
        format!(
            "{GOOD}[coefficients]\nn0 = {}\nn1 = {}\nn2 = {}\nn3 = {}\nn12 = {}\n",
            v[0], v[1], v[2], v[3], v[4]
        )
    }

    #[test]
    fn good_override_replaces_the_closed_form() {
        let t = Tyre::from_toml_str(
            &with_override([-300.0, 5000.0, 800.0, 900.0, 120.0]),
            ORIGIN,
        )
        .unwrap();
        let expected = Coefficients {
            n0: -300.0,
            n1: 5000.0,
            n2: 800.0,
            n3: 900.0,
            n12: 120.0,
        };
        assert_eq!(t.coefficients_override(), Some(&expected));
        assert_eq!(t.coefficients(Reading::Printed), expected);
        assert_eq!(t.coefficients(Reading::Consistent), expected);
        assert!((t.derived(Reading::Consistent).tread_tension - 300.0 / 0.3135).abs() < 1e-9);
    }

    #[test]
    fn bad_overrides_are_rejected() {
        let msg = error_of(&with_override([300.0, 5000.0, 800.0, 900.0, 120.0]));
        assert_has(&msg, &["`coefficients.n0` = 300 N·m", "< 0 N·m", ":15"]);
        let msg = error_of(&with_override([-300.0, f64::NAN, 800.0, 900.0, 120.0]));
        assert_has(&msg, &["`coefficients.n1` = NaN N·m", "finite"]);
        let msg = error_of(&with_override([-300.0, 5000.0, 800.0, -900.0, 120.0]));
        assert_has(
            &msg,
            &["unstable", "lateral mode m = 0", "-900 N·m", "> 0 N·m"],
        );
        let msg = error_of(&with_override([-300.0, 5000.0, -800.0, 900.0, 120.0]));
        assert_has(
            &msg,
            &["unstable", "in-plane mode m = 0", "-500 N·m", "> 0 N·m"],
        );
        let msg = error_of(&format!("{GOOD}[coefficients]\nn0 = -1.0\n"));
        assert_has(&msg, &["missing key `coefficients.n1`"]);
        let err = Tyre::preset("passenger")
            .unwrap()
            .with_coefficients(Coefficients {
                n0: -1.0,
                n1: 0.0,
                n2: 0.0,
                n3: -1.0,
                n12: 0.0,
            })
            .unwrap_err()
            .to_string();
        assert_has(
            &err,
            &["Tyre::with_coefficients(passenger)", "lateral mode m = 0"],
        );
    }

    #[test]
    fn coefficients_that_are_not_finite_are_rejected_at_load() {
        // p b³ overflows (p = 1e300) or underflows (p = 1e-200) within the geometry's own
        // length bounds: each names the keys, the value and the range.
        for edits in [
            vec![("pressure = 2.2e5", "pressure = 1e300")],
            vec![("pressure = 2.2e5", "pressure = 1e-200")],
        ] {
            let mut text = GOOD.to_string();
            for (line, with) in edits {
                text = text.replacen(line, with, 1);
            }
            let msg = error_of(&text);
            assert_has(
                &msg,
                &[
                    "`inflation.pressure` =",
                    "`geometry.b` =",
                    "p b³",
                    "not finite",
                    "1e-100 ≤ p b³ ≤ 1e100 N·m",
                    ":8",
                ],
            );
            assert!(msg.len() < 400, "{msg}");
        }
        // Lengths that would overflow or underflow p b³ are refused by the geometry first
        // (`geometry::LENGTH_RANGE_M`), naming the key.
        for (line, with, key) in [
            ("a = 0.2285", "a = 1e200", "`geometry.a` = 1e200 m"),
            ("b = 0.085", "b = 1e-300", "`geometry.b` = 1e-300 m"),
        ] {
            let msg = error_of(&GOOD.replacen(line, with, 1));
            assert_has(&msg, &[key, "1e-6 m ≤", "≤ 1e6 m"]);
            assert!(msg.len() < 400, "{msg}");
        }
        let passenger = Tyre::preset("passenger").unwrap();
        let msg = Tyre::new("t", *passenger.geometry(), 1e300, *passenger.mass())
            .unwrap_err()
            .to_string();
        assert_has(
            &msg,
            &["Tyre::new(t)", "`inflation.pressure` = 1e300", "p b³ ="],
        );
    }

    #[test]
    fn an_override_with_a_relaxation_length_beyond_the_tyre_is_rejected() {
        // n3 = 1e-12 N·m: σ = r √(300/1e-12) ≈ 5e6 m (R10 of the survey: accepted as stable).
        let msg = error_of(&with_override([-300.0, 5000.0, 800.0, 1e-12, 120.0]));
        assert_has(
            &msg,
            &[
                "outside the model",
                "σ = r √(−n0/n3) = 5.42998e6 m",
                "σ ≤ 1000 r = 313.5 m",
                "coefficients.n3",
                ":14",
            ],
        );
    }

    #[test]
    fn numbers_in_messages_are_short() {
        let msg = error_of(&edit("wheel_mass = 20.0", "wheel_mass = -1e300"));
        assert_has(&msg, &["`mass.wheel_mass` = -1e300 kg"]);
        let msg = error_of(&edit("a = 0.2285", "a = 1e-300"));
        assert_has(&msg, &["`geometry.a` = 1e-300 m"]);
    }

    #[test]
    fn unknown_preset_lists_the_available_ones() {
        let msg = Tyre::preset("tractor").unwrap_err().to_string();
        assert_has(&msg, &["`tractor`", "passenger", "truck", "bicycle"]);
    }

    #[test]
    fn new_validates_pressure_and_masses() {
        let g = TorusGeometry::new(0.2285, 0.085, 116.6_f64.to_radians()).unwrap();
        let mass = MassProperties {
            tread_density: 2.0,
            wheel_mass: 20.0,
            inertia_axle: 0.9,
            inertia_vertical: 0.5,
        };
        assert!(Tyre::new("t", g, 2.2e5, mass).is_ok());
        let msg = Tyre::new("t", g, f64::NAN, mass).unwrap_err().to_string();
        assert_has(&msg, &["Tyre::new(t)", "`inflation.pressure` = NaN Pa"]);
        let bad = MassProperties {
            wheel_mass: 0.0,
            ..mass
        };
        let msg = Tyre::new("t", g, 2.2e5, bad).unwrap_err().to_string();
        assert_has(&msg, &["`mass.wheel_mass` = 0 kg", "> 0 kg"]);
    }

    #[test]
    fn every_preset_is_valid_and_stable() {
        assert!(PRESETS.len() >= 2);
        for p in PRESETS {
            let t = Tyre::preset(p.name).unwrap_or_else(|e| panic!("{}: {e}", p.name));
            assert_eq!(t.name(), p.name);
            assert_eq!(t.description(), p.description, "{}", p.name);
            assert!(!t.source().is_empty(), "{}", p.name);
            assert!(t.coefficients_override().is_none());
            let d = t.derived(Reading::Consistent);
            assert!(d.stability.is_stable(), "{}: {:?}", p.name, d.stability);
            let n = t.coefficients(Reading::Consistent);
            assert!(n.to_array().iter().all(|x| x.is_finite()), "{}", p.name);
            assert!(n.n0 < 0.0 && n.n3 > 0.0, "{}: {n:?}", p.name);
            assert!(d.relaxation_length.is_finite() && d.relaxation_length > 0.0);
        }
    }

    #[test]
    fn passenger_preset_is_the_reference_tyre() {
        let t = Tyre::preset("passenger").unwrap();
        let g = t.geometry();
        assert_eq!(
            (g.torus_radius(), g.tube_radius(), t.pressure()),
            (0.2285, 0.085, 2.2e5)
        );
        assert!((g.bead_half_angle().to_degrees() - 116.6).abs() < 1e-12);
        assert_eq!(
            *t.mass(),
            MassProperties {
                tread_density: 2.0,
                wheel_mass: 20.0,
                inertia_axle: 0.9,
                inertia_vertical: 0.5
            }
        );
    }

    #[test]
    fn the_load_table_is_read_and_checked_key_by_key() {
        let text = format!(
            "{GOOD}[load]\nnominal = 4000.0\nmaximum = 6031.0\nindex = \"91\"\nsource = \"ETRTO\"\n"
        );
        let t = Tyre::from_toml_str(&text, ORIGIN).unwrap();
        assert_eq!(t.nominal_load(), Some(4000.0));
        assert_eq!(t.maximum_load(), Some(6031.0));
        assert_eq!(t.load().unwrap().index.as_deref(), Some("91"));
        assert_eq!(t.load().unwrap().source, "ETRTO");
        let only = Tyre::from_toml_str(&format!("{GOOD}[load]\nnominal = 300\n"), ORIGIN).unwrap();
        assert_eq!(
            (only.nominal_load(), only.maximum_load()),
            (Some(300.0), None)
        );
        // Without the table there is no nominal load (no silent default).
        assert_eq!(
            Tyre::from_toml_str(GOOD, ORIGIN).unwrap().nominal_load(),
            None
        );
        for (table, parts) in [
            (
                "nominal = nan",
                vec!["`load.nominal` = NaN N", "finite, > 0 N", ":15"],
            ),
            ("nominal = -4000", vec!["`load.nominal` = -4000 N", "> 0 N"]),
            ("nominal = 0", vec!["`load.nominal` = 0 N"]),
            ("nominal = inf", vec!["`load.nominal` = inf N"]),
            (
                "nominal = 7000\nmaximum = 6031",
                vec![
                    "`load.nominal` = 7000 N",
                    "nominal ≤ load.maximum = 6031 N",
                    ":15",
                ],
            ),
            (
                "nominal = 4000\nmaximum = -1",
                vec!["`load.maximum` = -1 N", "> 0 N", ":16"],
            ),
            ("maximum = 6031", vec!["missing key `load.nominal`", "N"]),
            (
                "nominal = \"heavy\"",
                vec!["`load.nominal`", "wrong type", "N"],
            ),
            (
                "nominal = 4000\nrated = 1",
                vec!["unknown key `load.rated`", "nominal"],
            ),
        ] {
            let msg = error_of(&format!("{GOOD}[load]\n{table}\n"));
            assert_has(&msg, &parts);
        }
        let msg = Tyre::preset("passenger")
            .unwrap()
            .with_load(LoadRating {
                nominal: 1e4,
                maximum: Some(5e3),
                index: None,
                source: String::new(),
            })
            .unwrap_err()
            .to_string();
        assert_has(
            &msg,
            &["Tyre::with_load(passenger)", "`load.nominal` = 10000 N"],
        );
    }

    #[test]
    fn the_model_table_selects_the_sidewall_law() {
        let quadratic = Tyre::from_toml_str(GOOD, ORIGIN).unwrap();
        assert_eq!(quadratic.sidewall_law(), SidewallLaw::Quadratic);
        for law in SidewallLaw::ALL {
            let text = format!("{GOOD}[model]\nsidewall = \"{}\"\n", law.name());
            assert_eq!(
                Tyre::from_toml_str(&text, ORIGIN).unwrap().sidewall_law(),
                law
            );
        }
        let empty = Tyre::from_toml_str(&format!("{GOOD}[model]\n"), ORIGIN).unwrap();
        assert_eq!(empty.sidewall_law(), SidewallLaw::Quadratic);
        let msg = error_of(&format!("{GOOD}[model]\nsidewall = \"cubic\"\n"));
        assert_has(
            &msg,
            &[
                "`model.sidewall` = \"cubic\"",
                "\"quadratic\", \"exact-arcs\"",
                ":15",
            ],
        );
        let msg = error_of(&format!("{GOOD}[model]\nsidewall = 2\n"));
        assert_has(&msg, &["`model.sidewall`", "wrong type", "exact-arcs"]);
        let msg = error_of(&format!("{GOOD}[model]\ntheory = \"finite\"\n"));
        assert_has(&msg, &["unknown key `model.theory`", "sidewall"]);
        // The exact law is computed from the geometry: an override beside it is refused, from
        // the file and from the API, whichever comes first.
        let both = format!(
            "{}[model]\nsidewall = \"exact-arcs\"\n",
            with_override([-300.0, 5000.0, 800.0, 900.0, 120.0])
        );
        let msg = error_of(&both);
        assert_has(
            &msg,
            &[
                "exact-arcs",
                "[coefficients]",
                "geometry and the pressure",
                ":21",
            ],
        );
        let n = quadratic.coefficients(Reading::Consistent);
        let exact = quadratic.with_sidewall_law(SidewallLaw::ExactArcs).unwrap();
        let msg = exact.clone().with_coefficients(n).unwrap_err().to_string();
        assert_has(&msg, &["Tyre::with_coefficients(test)", "exact-arcs"]);
        let overridden = exact
            .with_sidewall_law(SidewallLaw::Quadratic)
            .unwrap()
            .with_coefficients(n)
            .unwrap();
        let msg = overridden
            .with_sidewall_law(SidewallLaw::ExactArcs)
            .unwrap_err()
            .to_string();
        assert_has(&msg, &["Tyre::with_sidewall_law(test)", "[coefficients]"]);
    }

    #[test]
    fn every_preset_has_a_nominal_load_within_its_rating() {
        for p in PRESETS {
            let t = Tyre::preset(p.name).unwrap();
            let load = t.load().unwrap_or_else(|| panic!("{}: no [load]", p.name));
            let maximum = load
                .maximum
                .unwrap_or_else(|| panic!("{}: no maximum", p.name));
            // FNOMIN as users choose it: 40–70 % of the maximum (a bicycle's rider, per wheel).
            let share = load.nominal / maximum;
            assert!((0.4..=0.7).contains(&share), "{}: {share}", p.name);
            assert!(!load.source.is_empty(), "{}", p.name);
            assert_eq!(t.sidewall_law(), SidewallLaw::Quadratic, "{}", p.name);
        }
        let nominal = |name| Tyre::preset(name).unwrap().nominal_load().unwrap();
        assert_eq!(nominal("passenger"), 4000.0);
        assert_eq!(nominal("passenger-205-60-r15"), 4000.0);
        assert_eq!(nominal("truck"), 25000.0);
    }

    #[test]
    fn the_205_60_r15_preset_matches_its_fit_rule_and_rolls_at_real_loads() {
        // Outer radius, section height and rim width of the ETRTO tyre exact (to the rounding of
        // a, b, ψ0: 0.1 mm); section width 2b free.
        let t = Tyre::preset("passenger-205-60-r15").unwrap();
        let g = t.geometry();
        for (what, value, nominal) in [
            ("tread radius", g.tread_radius(), 0.3135),
            ("section height", g.section_height(), 0.123),
            ("rim width", 2.0 * g.bead_half_width(), 0.1524),
            ("bead radius", g.bead_radius(), 0.1905),
        ] {
            assert!(
                (value - nominal).abs() < 1e-4,
                "{what}: {value} vs {nominal}"
            );
        }
        assert_eq!(t.pressure(), 2.2e5);
        assert_eq!(t.load().unwrap().index.as_deref(), Some("91"));
        assert!(t.derived(Reading::Consistent).stability.is_stable());
        let rolling = crate::steady::RollingTyre::new(&t, Reading::Consistent);
        let mut contact = 0.0;
        for load in [1000.0, 2000.0, 4000.0, 8000.0] {
            let point = crate::steady::OperatingPoint::straight(load, 1f64.to_radians());
            let s = crate::steady::solve(&rolling, &point, crate::steady::SteadyMethod::Exact)
                .unwrap_or_else(|e| panic!("P = {load}: {e}"));
            assert!((s.loads.p - load).abs() < 1e-6 * load, "P = {load}");
            assert!(s.loads.f2 > 0.0 && s.contact_length > contact, "P = {load}");
            contact = s.contact_length;
        }
    }
}
