//! Time-domain model of the free wheel (issue 4, derivation chapter 5, `docs/derivation-dynamics.md`).
//!
//! This step implements the **free ring** of D5.1–D5.13 and the RATTLE integrator of D5.18:
//!
//! * `N` material tread nodes (`N ≥ 8`, even) at `φ_j = jh`, `h = 2π/N`, with inertial
//!   Cartesian positions `R_j` (m) and the lumped mass `m_j = ρ r h` (kg, D5.3);
//! * the disc's rigid-body coordinates `X = (X1, X2, X3)` (m), yaw `β` about the vertical and spin
//!   angle `θ` about the axle (rad), with the *disc's own* mass and inertias (D5.2):
//!   `m_d = m − 2πρr`, `J1d = J1 − πρr³`, `J2d = J2 − 2πρr³` (the paper's `m, J1, J2` include the
//!   tread). Camber is locked by a workless constraint (D5.1);
//! * the sidewall and pressure forces from the discrete potential (D5.4),
//!   `V = h Σ [n0 u_j + ½n1 u_j² + ½n2 v_j² + ½n3 w_j² + n12 (Du)_j v_j]`, with the relative
//!   components `(u_j, v_j, w_j)` of D5.1 and the central difference `(Du)_j`. With the exact link
//!   constraints the `n0 Σ u` term supplies the tension energy of the complete second-order
//!   potential D1.11 (tested);
//! * the exact inextensibility, one length constraint per link (D5.6),
//!   `|R_{k+1} − R_k| = ℓ0 = 2r sin(h/2)`, whose multipliers are the link tensions `T_k = 2μ_kℓ0`;
//! * [`Rattle`]: velocity Verlet with the constraint projection of D5.18, one cyclic tridiagonal
//!   Newton solve (Thomas + Sherman–Morrison, O(N)) for the positions and one linear cyclic
//!   tridiagonal solve for the velocities per step. Symplectic, time-reversible, second order,
//!   constraints held to round-off. Stable for `Δt < 2/ω_max`, see [`RingModel::dt_max`].
//!
//! Contact and driving ([`RigSim`], D5.14–D5.24): tread nodes stick where they land on the plane
//! `x3 = 0` (the no-slip condition (2.3)) and leave it at the trailing edge when their vertical
//! reaction would become tensile ([`ReleaseRule`]); events are timed inside the step. The hub is
//! driven by a [`HubDrive`]: rig mode (speed, slip angle, path curvature, height or load, spin
//! torque as functions of time, [`RigCommand`]) or free mode (applied `F1, F2, P, M2, M3`,
//! [`DiscLoads`]). The steady-state-preserving damping of D5.24 (off by default) damps the
//! motion that is not steady rolling. Started from the steady state (D5.24), constant inputs
//! converge to it (check 1, docs/derivation-dynamics.md D5.25). Scenarios (built-in and TOML)
//! and the simulation driver are in [`Scenario`] and [`simulate`].
//!
//! The free ring without contact: [`Rattle`] with constant loads `F1, F2, P, M2, M3`
//! ([`DiscLoads`], the paper's signs (2.8)) applied to the disc, no gravity (the paper has none;
//! `P` plays its role).
//!
//! Units: SI throughout (m, s, kg, N, N·m, rad); the tread displacements `u, v, w` are
//! dimensionless (displacement / r), as in the paper.
//!
//! ```
//! use tyre::dynamics::{Rattle, RingModel};
//! use tyre::steady::RollingTyre;
//! use tyre::{Reading, Tyre};
//! let tyre = Tyre::preset("passenger").unwrap();
//! let model = RingModel::new(&RollingTyre::new(&tyre, Reading::Consistent), tyre.mass(), 64).unwrap();
//! let mut state = model.spin_up(20.0).unwrap();          // free spin at 20 m/s, an equilibrium
//! let mut rattle = Rattle::new(&model, 0.8 * model.dt_max(20.0)).unwrap();
//! let e0 = model.energy(&state);
//! for _ in 0..100 {
//!     rattle.step(&mut state).unwrap();
//! }
//! // RATTLE keeps the energy error bounded (measured 7e-9 here; O(Δt²), see the tests).
//! assert!(((model.energy(&state) - e0) / e0).abs() < 1e-7);
//! assert!(model.constraint_residual(&state) < 1e-12);
//! ```

// Index loops over nodes and components read like the formulas of D5.4–D5.18.
#![allow(clippy::needless_range_loop)]

mod constraints;
mod contact;
mod final_point;
mod hub;
mod integrator;
mod rig;
mod ring;
mod scenario;
mod sine_fit;

pub use crate::steady::DiscLoads;
use crate::text::fmt_num;
pub use final_point::final_point;
pub use hub::{HubDrive, LoadSchedule, RigCommand, RigSchedule, Vertical};
pub use integrator::Rattle;
pub use rig::{EventCounts, ReleaseRule, RigDrive, RigSample, RigSim, MAX_EVENTS};
pub use ring::{DiscState, RingModel, State, TreadField, TreadSamples};
pub use scenario::{
    chatter_warning, simulate, simulate_interruptible, Channel, ContactEdges, FreeInputs, Inputs,
    Mode, ResponsePoint, RigInputs, Run, Sample, Scenario, ScenarioError, SimOptions,
    SimulateError, Simulation, SineSteer, SlipAngleInput, TooMuchWork, TreadSnapshot,
    VerticalInput, WorkEstimate, WorkSource, DEFAULT_STABILITY_FRACTION, MAX_NODE_STEPS, MAX_ROWS,
    MAX_SNAPSHOT_VALUES, MIN_STEPS_PER_PERIOD,
};
pub use scenario::{DEFAULT_DAMPING, DEFAULT_NODES};
pub use sine_fit::{fit_sinusoid, SineFit};

/// Why a dynamics model, state or step was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// The number of tread nodes is not allowed.
    #[error("nodes = {nodes} is not valid: the number of tread nodes must be even and ≥ 8")]
    InvalidNodes {
        /// The number asked for.
        nodes: usize,
    },
    /// A mass property leaves nothing (or less than nothing) for the disc (D5.2).
    #[error(
        "`{field}` = {total} {unit} is too small: the tread alone has {tread} {unit}, so the disc would have {disc} {unit} (valid range: {field} > {tread} {unit}, D5.2)",
        total = fmt_num(.total),
        tread = fmt_num(.tread),
        disc = fmt_num(total - tread)
    )]
    NonPositiveDiscProperty {
        /// The tyre-file key, e.g. `mass.wheel_mass`.
        field: &'static str,
        /// The value of the whole wheel (disc + undeformed tread).
        total: f64,
        /// The tread's share: `2πρr`, `πρr³` or `2πρr³`.
        tread: f64,
        /// Unit of both.
        unit: &'static str,
    },
    /// A numeric input outside its valid range (including NaN and ±inf).
    #[error("{field} = {value} {unit} is not valid: valid range is {range}", value = fmt_num(.value))]
    InvalidInput {
        /// Name of the input.
        field: &'static str,
        /// The value given.
        value: f64,
        /// Its unit.
        unit: &'static str,
        /// The valid range.
        range: &'static str,
    },
    /// The two descriptions of the tyre disagree.
    #[error(
        "`{field}` differs between the rolling tyre ({rolling}) and the mass properties ({mass})",
        rolling = fmt_num(.rolling),
        mass = fmt_num(.mass)
    )]
    InconsistentTyre {
        /// The quantity.
        field: &'static str,
        /// Value in the [`RollingTyre`](crate::steady::RollingTyre).
        rolling: f64,
        /// Value in the [`MassProperties`](crate::MassProperties).
        mass: f64,
    },
    /// The coefficients do not describe a tensioned, stable ring.
    #[error("the tyre's coefficients do not allow a free ring: {reason}")]
    UnsuitableTyre {
        /// What is wrong.
        reason: String,
    },
    /// A sampled field has the wrong length.
    #[error("`{field}` has {got} samples; expected one per node, {expected}")]
    LengthMismatch {
        /// Which field.
        field: &'static str,
        /// The number of nodes.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The time step exceeds the explicit stability limit (D5.20) at the current speed.
    #[error(
        "time step {dt} s exceeds the stability limit {dt_max} s of RATTLE at N = {nodes} and tread speed {speed} m/s (D5.20)",
        dt = fmt_num(.dt),
        dt_max = fmt_num(.dt_max),
        speed = fmt_num(.speed)
    )]
    TimeStepTooLarge {
        /// Δt, s.
        dt: f64,
        /// The limit `2/(1.1 ω_max)`, s.
        dt_max: f64,
        /// Number of nodes.
        nodes: usize,
        /// Tread speed `|θ̇| r`, m/s, at which the limit was evaluated.
        speed: f64,
    },
    /// The Newton iteration on the link multipliers did not converge.
    #[error(
        "the link-length constraints could not be solved at t = {time} s: residual {residual:e} (relative to ℓ0²) after {iterations} Newton iterations",
        time = fmt_num(.time)
    )]
    ConstraintSolve {
        /// Time of the state that was being advanced, s.
        time: f64,
        /// `max_k |c_k| / ℓ0²` at the last iterate.
        residual: f64,
        /// Iterations done.
        iterations: usize,
    },
    /// The state is no longer finite (the motion left the model's range).
    #[error("the state became non-finite at t = {time} s", time = fmt_num(.time))]
    NonFinite {
        /// Time, s.
        time: f64,
    },
    /// A tread node left the range of the sidewall law (exact arcs: no circular arc of length
    /// `bψ0` reaches it, D1.16).
    #[error("tread node {node} at t = {time} s: {reason}", time = fmt_num(.time))]
    SidewallOutOfRange {
        /// Time, s.
        time: f64,
        /// The node, `0..N`.
        node: usize,
        /// What the law says.
        reason: crate::sidewall_law::SidewallRangeError,
    },
}
