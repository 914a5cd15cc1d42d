//! # tyre — the Vil'ke–Dvornikov pneumatic-tyre model
//!
//! A physically based model of a wheel with a pneumatic tyre rolling without slip on a plane,
//! after V. G. Vil'ke and M. V. Dvornikov, "The rolling of a wheel with a pneumatic tyre on a
//! plane", *J. Appl. Math. Mech.* (PMM) 62(3), 1998. The sidewall is part of a torus under
//! inflation pressure; the tread is an inextensible ring. Everything is derived from the
//! geometry and the pressure: there are no fitted parameters.
//!
//! ## Notation
//! | paper | Rust | unit |
//! |---|---|---|
//! | `a` | [`TorusGeometry::torus_radius`] | m |
//! | `b` | [`TorusGeometry::tube_radius`] | m |
//! | `ψ0` | [`TorusGeometry::bead_half_angle`] | rad |
//! | `r = a + b` | [`TorusGeometry::tread_radius`] | m |
//! | `p` | [`Tyre::pressure`] | Pa |
//! | `u, v, w` | [`TreadDisplacement`] `radial, circumferential, lateral` | 1 (displacement / r) |
//! | `u_1, u_2, u_3` | [`SidewallDisplacement`] | 1 (displacement / b) |
//! | `f, g` | [`Sidewall::shape_f`], [`Sidewall::shape_g`] | 1 |
//! | `n0, n1, n2, n3, n12` | [`Coefficients`] | N·m |
//! | `−n0/r` | [`Derived::tread_tension`] | N |
//! | `P, F1, F2, M2, M3` | [`steady::DiscLoads`] | N, N·m |
//! | `α1, α2`, `d1, d2, d3` | [`steady::SteadyState`] | rad, 1 |
//! | `ε` | [`steady::OperatingPoint::slip_angle`] | rad |
//!
//! ## Modules
//! [`geometry`] (the torus), [`sidewall`] (kinematics (1.9)–(1.12), surface (1.1)),
//! [`stiffness`] (the coefficients of (1.13)), [`derived`] (tension, stiffnesses, roots,
//! stability), [`params`] (tyre files, presets), [`coefficient_report`] (what `tyre coeffs`
//! reports), [`steady`] (sections 3–4: straight rolling at a slip angle, rolling on a circle; one
//! folder per theory), [`mesh`] (the deformed sidewall for 3D output), [`stretched_string`] (the
//! classic string model, reference of the transient checks), [`dynamics`] (the time-domain
//! model: the tread ring with exact constraints, RATTLE, contact by stick and release, rig and
//! free drives, scenarios), [`text`] (numbers for messages and tables). `ARCHITECTURE.md` in the
//! repository draws the whole house.
//!
//! Equation numbers `(1.9)` refer to the paper; labels `D1.5`, `D3.11`, `D5.14` to the
//! derivation documents `docs/derivation.md`, `docs/derivation-steady.md` and
//! `docs/derivation-dynamics.md`, and `E1.1` to `docs/errata.md`.
//!
//! ## Example
//! ```
//! use tyre::{Reading, Tyre};
//! let tyre = Tyre::preset("passenger").unwrap();
//! let n = tyre.coefficients(Reading::Consistent);
//! assert!(n.n0 < 0.0 && n.n3 > 0.0);
//! ```

pub mod coefficient_report;
pub mod derived;
pub mod dynamics;
pub mod geometry;
mod linalg;
pub mod mesh;
pub mod params;
pub mod sidewall;
pub mod sidewall_law;
pub mod steady;
pub mod stiffness;
pub mod stretched_string;
pub mod text;
mod toml_file;
mod trig_poly;
mod vec3;

pub use derived::{Derived, Stability};
pub use geometry::{GeometryError, TorusGeometry};
pub use params::{LoadRating, MassProperties, Preset, Tyre, TyreFileError, PRESETS};
pub use sidewall::{Reading, Sidewall, SidewallDisplacement, TreadDisplacement};
pub use sidewall_law::{SidewallLaw, SidewallPotential};
pub use stiffness::{Coefficients, Method};
pub use text::{fmt_num, FmtNum};
pub use toml_file::{FileKind, Location, TomlFileError};
