//! The rig (D5.22) and the free wheel (D5.23) rolling on the plane with contact (D5.14–D5.17),
//! started from the steady state (D5.24): [`RigSim`].
//!
//! In rig mode the hub moves with the prescribed velocity `Ẋ = c(cos ε, sin ε, 0)` at the
//! prescribed height `X3` (position control) or under a load, on a straight or curved path; the
//! spin θ is **free** under the applied `M2` (default 0: free rolling; a prescribed `θ̇` would
//! wind the tread up, because the discrete contact line is laid with the chord `ℓ0`, not the
//! arc `rh`). In free mode all five disc coordinates move under applied loads. The plane is
//! `x3 = 0`.
//!
//! One step is a RATTLE step (D5.18) in which stuck nodes have infinite mass. Events inside the
//! step: a free node whose height crosses 0 (touchdown, D5.14) and a trailing-edge node whose
//! vertical reaction, or its release function `ν_z` of (D5.15b), crosses 0 (release). The step
//! is integrated in pieces that end at the events (D5.15c): touchdowns are predicted, other
//! events located by linear interpolation and the piece redone up to them (at most
//! [`MAX_EVENTS`] events per step). A landing node is put at height 0 exactly and frozen; a
//! released node starts at rest.
//!
//! Outputs (D5.17): the loads on the disc by the ring route, `F_applied = ∂V/∂X` (`Ẍ = 0`),
//! `M3 = ∂V/∂β`, with the paper's signs; the ground route `Σf_j` for comparison; the sub-node
//! contact edges (D5.16). The discrete steady motion is periodic with the node-passage period
//! `ℓ0/c` ([`RigSim::passage_period`]): average over whole periods.
//!
//! One concern per file:
//!
//! * `mod.rs`: [`RigSim`] and its accessors, the drive, release rule and event counters;
//! * `start.rs`: the start from a steady state, the steady shape laid on the nodes (D5.24);
//! * `stepping.rs`: [`RigSim::step`], the pieces between events (D5.15c), the RATTLE trial
//!   step with stuck nodes and a prescribed or free hub (D5.18, D5.22, D5.23), backups and
//!   restores, steps redone in halves;
//! * `events.rs`: touchdown prediction and detection (D5.14, D5.15c), the release rules (D5.15,
//!   D5.15b), and applying an event;
//! * `damping.rs`: the steady-state-preserving damping `c_E` and its reaction on the disc
//!   (D5.24);
//! * `sample.rs`: what a sample reads: ground reactions (D5.15a), loads (D5.17), [`RigSample`];
//! * `edges.rs`: the stuck run and its sub-node edges (D5.16).

mod damping;
mod edges;
mod events;
mod sample;
mod start;
mod stepping;

pub use sample::RigSample;

use super::constraints::{LinkSolver, V3};
use super::contact::ContactSet;
use super::hub::{HubDrive, HubPath, RigCommand, Vertical};
use super::ring::{RingModel, State};
use super::DynamicsError;
use crate::steady::SteadyState;

/// At most this many contact events are resolved inside one step.
pub const MAX_EVENTS: usize = 6;

/// Prescribed hub motion of the rig (straight path, position control).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RigDrive {
    /// `c`, m/s: hub speed.
    pub speed: f64,
    /// `ε`, rad: slip angle, `Ẋ = c(cos ε, sin ε, 0)` at `β = 0`.
    pub slip_angle: f64,
    /// `X3`, m: hub height above the plane.
    pub height: f64,
}

impl RigDrive {
    /// The drive of the steady state `steady` of a tread of radius `radius` (m): its speed and
    /// slip angle, at the height `X3 = r(1 − d2)`.
    fn of_steady(steady: &SteadyState, radius: f64) -> Self {
        let op = steady.operating_point;
        Self {
            speed: op.speed,
            slip_angle: op.slip_angle,
            height: radius * (1.0 - steady.d2),
        }
    }

    /// The rig command of this drive on a path of curvature `path_curvature` (1/m), at free
    /// spin.
    fn command(self, path_curvature: f64) -> RigCommand {
        RigCommand {
            speed: self.speed,
            slip_angle: self.slip_angle,
            path_curvature,
            vertical: Vertical::Height(self.height),
            spin_torque: 0.0,
        }
    }
}

/// When the last stuck node at the trailing edge leaves the plane (D5.15).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReleaseRule {
    /// When its vertical ground reaction `f_z` would become tensile (the unilateral contact).
    /// The default: measured, it gives F2 and M3 closer to the steady state than
    /// [`ReleaseRule::ConcentratedPart`] (D5.25), and released nodes do not sag below the plane.
    #[default]
    VerticalReaction,
    /// When the *concentrated* part `f_z − ½hμ_n` would become tensile (D5.15b). It releases a
    /// node that still carries half a node's distributed load, so released nodes sag below the
    /// plane; the two free nodes behind the edge are then kept from touching down again.
    ConcentratedPart,
}

/// Counters of the contact events.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct EventCounts {
    /// Touchdowns.
    pub touchdowns: usize,
    /// Releases.
    pub releases: usize,
    /// Steps whose events exceeded [`MAX_EVENTS`] (resolved at the end of the step).
    pub overflows: usize,
    /// Sum of the speeds `|Ṙ_j|` of the landing nodes, m/s (the velocity zeroed at touchdown).
    pub touchdown_speed_sum: f64,
    /// Largest landing speed, m/s.
    pub touchdown_speed_max: f64,
    /// Kinetic energy removed at touchdowns, J (D5.14: the capture is inelastic).
    pub touchdown_loss: f64,
    /// Steps redone in pieces because the link projection failed at the full step.
    pub split_steps: usize,
    /// Events applied at a predicted time, without the full-step trial that locates the others
    /// (D5.15c).
    pub predicted: usize,
}

/// Rig-mode simulation of straight rolling with contact.
#[derive(Debug, Clone)]
pub struct RigSim<'m> {
    model: &'m RingModel,
    drive: RigDrive,
    hub: HubDrive,
    path: HubPath,
    backup_path: HubPath,
    /// `[Ẍ1, Ẍ2, Ẍ3, β̈, θ̈]` of the damping's reaction on the free disc coordinates.
    damp_hub: [f64; 5],
    dt: f64,
    state: State,
    contact: ContactSet,
    backup: State,
    backup_contact: ContactSet,
    backup_f: Vec<V3>,
    /// Vertical accelerations of the free nodes (links, sidewall and damping), m/s², at the
    /// current state, and at the start of the trial: the touchdown predictor (D5.15c).
    z_accel: Vec<f64>,
    backup_z_accel: Vec<f64>,
    /// The link multipliers `μ` of the index-1 form (kg/s², D5.6) at the current state, and at
    /// the start of the trial: the link projection starts from `λ = ½Δt²μ` (D5.15c).
    mu: Vec<f64>,
    backup_mu: Vec<f64>,
    /// The state at the start of the current step (to redo it in pieces), valid when
    /// `step_start_held`; until a second piece begins it is the first piece's backup.
    step_start: (State, ContactSet, HubPath),
    step_start_held: bool,
    /// Pieces begun in the current step.
    pieces_in_step: usize,
    /// Whether `contact` changed since the last save or restore (else `backup_contact` is a
    /// copy of it).
    contact_changed: bool,
    w: Vec<f64>,
    solver: LinkSolver,
    old_links: Vec<V3>,
    links: Vec<V3>,
    f: Vec<V3>,
    su: Vec<f64>,
    sv: Vec<f64>,
    sw: Vec<f64>,
    sample: RigSample,
    /// Time average of the samples over the last step (trapezoid rule over its pieces).
    step_average: RigSample,
    counts: EventCounts,
    max_link_error: f64,
    release: ReleaseRule,
    /// Damping rate `c_E/(ρr)` of the steady-state-preserving damping (D5.24), 1/s.
    damping_rate: f64,
    damp: Vec<V3>,
    /// The longest stuck run `(first, length)` of the current contact set, as of the last
    /// [`RigSim::refresh`].
    run: Option<(usize, usize)>,
}

impl<'m> RigSim<'m> {
    /// Starts the rig at the steady state `steady` (forward, D5.24) with the hub held at the
    /// steady height `X3 = r(1 − d2)` and moving at the steady speed and slip angle, on the
    /// steady path (straight, or the circle of `path_radius`); time step `dt` (s).
    pub fn from_steady(
        model: &'m RingModel,
        steady: &SteadyState,
        dt: f64,
    ) -> Result<Self, DynamicsError> {
        let curvature = steady
            .operating_point
            .path_radius
            .map_or(0.0, |radius| 1.0 / radius);
        let command = RigDrive::of_steady(steady, model.radius()).command(curvature);
        Self::start(model, steady, HubDrive::constant(command), dt)
    }

    /// As [`RigSim::from_steady`] with another constant straight drive (the tread still starts
    /// from `steady`'s shape).
    pub fn new(
        model: &'m RingModel,
        drive: RigDrive,
        steady: &SteadyState,
        dt: f64,
    ) -> Result<Self, DynamicsError> {
        Self::start(model, steady, HubDrive::constant(drive.command(0.0)), dt)
    }

    /// The trailing-edge release rule (default [`ReleaseRule::VerticalReaction`]).
    pub fn with_release_rule(mut self, rule: ReleaseRule) -> Self {
        self.release = rule;
        self
    }

    /// The time step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The prescribed drive.
    pub fn drive(&self) -> RigDrive {
        self.drive
    }

    /// The node-passage period `ℓ0/(r|θ̇|)` at the current spin rate, s: the period of the
    /// discrete steady motion (`ℓ0/c` in free rolling at speed c; infinite at rest).
    pub fn passage_period(&self) -> f64 {
        self.model.spacing() / self.state.disc.spin_rate.abs()
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Which nodes are stuck.
    pub fn stuck(&self) -> &[bool] {
        &self.contact.stuck
    }

    /// The latest output sample.
    pub fn sample(&self) -> RigSample {
        self.sample
    }

    /// The time average of the samples over the last step, by the trapezoid rule over the
    /// pieces between its contact events, so that a quantity that jumps at an event (the
    /// edges) is averaged with its values on either side (D5.15c); `time`, `stuck` and `hub`
    /// are those at the end of the step. Means of end-of-step samples carry an O(Δt) sampling
    /// error of those jumps instead.
    pub fn step_average(&self) -> RigSample {
        self.step_average
    }

    /// Event counters since the start.
    pub fn event_counts(&self) -> EventCounts {
        self.counts
    }

    /// Largest relative length error `|c_k|/ℓ0²` of a link frozen between two stuck nodes
    /// (from placing a landing node at height 0 exactly).
    pub fn max_frozen_link_error(&self) -> f64 {
        self.max_link_error
    }

    /// Ground anchors `R_j` of the stuck nodes, m (the positions where they landed; stale for
    /// free nodes).
    pub fn anchors(&self) -> &[[f64; 3]] {
        &self.contact.anchor
    }

    /// Ground reactions on the nodes, N (zero on free nodes).
    pub fn reactions(&self) -> &[[f64; 3]] {
        &self.f
    }
}

/// A small rig for the unit tests of the rig's files: the passenger tyre at the operating point
/// of check 1 (300 N, ε = 1°, 20 m/s), started from its exact steady state.
#[cfg(test)]
mod test_rig {
    use super::RigSim;
    use crate::dynamics::constraints::{dot, links, sub};
    use crate::dynamics::contact::ContactSet;
    use crate::dynamics::ring::{DiscState, RingModel, State, TreadField};
    use crate::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod, SteadyState};
    use crate::{Reading, Tyre};

    fn passenger() -> (RollingTyre, crate::MassProperties) {
        let t = Tyre::preset("passenger").unwrap();
        (RollingTyre::new(&t, Reading::Consistent), *t.mass())
    }

    /// The ring model of the passenger tyre with `n` nodes.
    pub(super) fn model(n: usize) -> RingModel {
        let (t, mass) = passenger();
        RingModel::new(&t, &mass, n).unwrap()
    }

    /// The exact steady state (problem E) at 300 N, ε = 1°, 20 m/s.
    pub(super) fn steady() -> SteadyState {
        steady_by(SteadyMethod::Exact)
    }

    /// The steady state by `method` at 300 N, ε = 1°, 20 m/s.
    pub(super) fn steady_by(method: SteadyMethod) -> SteadyState {
        let (t, _) = passenger();
        let mut point = OperatingPoint::straight(300.0, 1f64.to_radians());
        point.speed = 20.0;
        solve(&t, &point, method).unwrap()
    }

    /// The rig at the steady state with the benchmark's 3.62 steps per node passage (the
    /// contact events fall at changing phases of the step, D5.15c) and the check-1 damping
    /// `c_E = 240` N·s/(m·rad) (D5.26).
    pub(super) fn rig<'m>(model: &'m RingModel, steady: &SteadyState) -> RigSim<'m> {
        let dt = model.link_length() / steady.operating_point.speed / 3.618;
        RigSim::from_steady(model, steady, dt)
            .unwrap()
            .with_damping(240.0)
    }

    /// `max_k |Δ_k·Δ̇_k| / (ℓ0 · v)` over the links with a free end, `v` the tread speed
    /// `r|θ̇|`: the relative violation of the velocity constraints `J q̇ = 0` (D5.6).
    pub(super) fn velocity_residual(model: &RingModel, state: &State, stuck: &[bool]) -> f64 {
        let n = state.pos.len();
        let speed = model.radius() * state.disc.spin_rate.abs();
        (0..n)
            .filter(|&k| !(stuck[k] && stuck[(k + 1) % n]))
            .map(|k| {
                let kp = (k + 1) % n;
                let d = sub(state.pos[kp], state.pos[k]);
                dot(d, sub(state.vel[kp], state.vel[k])).abs()
            })
            .fold(0.0, f64::max)
            / (model.link_length() * speed)
    }

    /// `max_k |c_k| / ℓ0²` over the links with a free end (D5.6).
    pub(super) fn length_residual(model: &RingModel, state: &State, stuck: &[bool]) -> f64 {
        let n = state.pos.len();
        let l0sq = model.link_length().powi(2);
        (0..n)
            .filter(|&k| !(stuck[k] && stuck[(k + 1) % n]))
            .map(|k| {
                let d = sub(state.pos[(k + 1) % n], state.pos[k]);
                (dot(d, d) - l0sq).abs() / l0sq
            })
            .fold(0.0, f64::max)
    }

    /// A wheel in the air: an m = 2 lateral wave of amplitude `10⁻³r` on the tread, spinning at
    /// `speed/r` with the hub moving at `speed` (m/s) along `x1` at the height `2r`, so that no
    /// node comes near the plane.
    pub(super) fn airborne_state(model: &RingModel, speed: f64) -> State {
        let n = model.nodes();
        let mut field = TreadField::zeros(n);
        for j in 0..n {
            field.w[j] = 1e-3 * (2.0 * model.spacing() * j as f64).cos();
        }
        let r = model.radius();
        let disc = DiscState {
            position: [0.0, 0.0, 2.0 * r],
            velocity: [speed, 0.0, 0.0],
            spin_rate: speed / r,
            ..DiscState::default()
        };
        model.state_from_tread(disc, &field).unwrap()
    }

    /// Puts `sim` in `state` with no node stuck, its damping and outputs recomputed.
    pub(super) fn set_free_state(sim: &mut RigSim<'_>, state: State) {
        let n = state.pos.len();
        sim.state = state;
        sim.contact = ContactSet::new(n);
        sim.contact_changed = true;
        sim.contact.weights(sim.model.inv_node_mass(), &mut sim.w);
        links(&sim.state.pos, &mut sim.links);
        sim.compute_damping();
        sim.refresh(false);
    }
}
