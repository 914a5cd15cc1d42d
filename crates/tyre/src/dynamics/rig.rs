//! Rig mode (D5.22), straight rolling with contact (D5.14–D5.17), started from the steady state
//! (D5.24).
//!
//! The hub moves with the prescribed velocity `Ẋ = c(cos ε, sin ε, 0)` at the prescribed height
//! `X3` (position control), `β = 0`; the spin θ is **free** under the model's applied `M2`
//! (default 0: free rolling; a prescribed `θ̇` would wind the tread up, because the discrete
//! contact line is laid with the chord `ℓ0`, not the arc `rh`). The plane is `x3 = 0`.
//!
//! One step is a RATTLE step (D5.18) in which stuck nodes have infinite mass. Events inside the
//! step: a free node whose height crosses 0 (touchdown, D5.14) and a trailing-edge node whose
//! release function `ν_z` of (D5.15b) crosses 0 (release). The earliest event's time is found by
//! linear interpolation within the step, the step is redone up to it, the event is applied and
//! the rest of the step follows (at most [`MAX_EVENTS`] events per step). A landing node is put
//! at height 0 exactly and frozen; a released node starts at rest.
//!
//! Outputs (D5.17): the loads on the disc by the ring route, `F_applied = ∂V/∂X` (`Ẍ = 0`),
//! `M3 = ∂V/∂β`, with the paper's signs; the ground route `Σf_j` for comparison; the sub-node
//! contact edges (D5.16). The discrete steady motion is periodic with the node-passage period
//! `ℓ0/c` ([`RigSim::passage_period`]): average over whole periods.

use std::f64::consts::{FRAC_PI_2, TAU};

use super::constraints::{links, V3};
use super::constraints::{next, prev, LinkSolver, NewtonStart};
use super::contact::{self, ContactSet};
use super::hub::{self, HubDrive, HubPath, RigCommand, Vertical};
use super::ring::{DiscState, RingModel, State, TreadField};
use super::{DiscLoads, DynamicsError};
use crate::geometry::wrap_angle;
use crate::steady::SteadyState;

/// Relative link-length tolerance `max|c_k|/ℓ0²` of the rig's position projection (a length
/// error of 5e-8·ℓ0, 0.7 nm at N = 128). Contact events already remove energy, so the round-off
/// tolerance of the free ring (which conserves energy to O(Δt²)) buys nothing here, and the
/// error of a step is far larger: the projection starts from a residual of 1e-5 to 1e-3 near
/// the contact edges (D5.15c). The check-1 means at N = 128 agree with those at 1e-9 to all
/// printed digits (1e-5 relative), and a projection then takes 0.98 Newton iterations on
/// average instead of 1.66 (4.38 steps per passage).
const RIG_NEWTON_TOLERANCE: f64 = 1e-7;

/// At most this many contact events are resolved inside one step.
pub const MAX_EVENTS: usize = 6;

/// How close, as a fraction of the step Δt, a predicted contact event must be to the end of
/// the piece integrated up to it for the event to be applied there (D5.15c). The event times
/// of the full-step detection are linear interpolations, whose error is of the same order.
const PREDICTION_TOLERANCE: f64 = 0.05;

/// Midpoint sub-intervals per piece of the time mean of the leading sub-node edge (D5.16): a
/// node lands with a finite vertical speed, so the gap of the first free node falls to zero
/// linearly and its square root, which the edge fit reads, is not smooth at the piece's end.
const LEADING_EDGE_SAMPLES: usize = 8;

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

/// One output sample of the rig.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct RigSample {
    /// Time, s.
    pub time: f64,
    /// Loads applied to the disc, ring route (D5.17), paper's signs (2.8).
    pub loads: DiscLoads,
    /// Sum of the ground reactions on the stuck nodes, N (inertial axes): the ground route.
    pub ground_force: [f64; 3],
    /// Moment of the ground reactions about the hub, vertical component, N·m.
    pub ground_m3: f64,
    /// Leading edge α1 (sub-node, D5.16), rad.
    pub alpha1: f64,
    /// Trailing edge α2 (sub-node, D5.16), rad.
    pub alpha2: f64,
    /// The edges by whole nodes, rad: `α` of the first stuck node − h/2 and of the last + h/2.
    /// A sawtooth of amplitude h in time; its mean over whole node passages is the edge without
    /// the bias of an interpolation (each node is stuck while `α ∈ [α1, α2]`), so check 1
    /// compares these means.
    pub node_edges: [f64; 2],
    /// Number of stuck nodes.
    pub stuck: usize,
    /// Spin rate θ̇, rad/s.
    pub spin_rate: f64,
    /// The hub's coordinates and rates (inertial axes).
    pub hub: DiscState,
    /// Kinematic slip angle `ε = atan2(Ẋ2, Ẋ1) − β`, rad (0 at rest).
    pub slip_angle: f64,
    /// `d2 = 1 − X3/r`: the hub's vertical deflection over the tread radius.
    pub d2: f64,
}

impl RigSample {
    fn accumulate(&mut self, s: &RigSample, k: f64) {
        self.loads.f1 += k * s.loads.f1;
        self.loads.f2 += k * s.loads.f2;
        self.loads.p += k * s.loads.p;
        self.loads.m2 += k * s.loads.m2;
        self.loads.m3 += k * s.loads.m3;
        for c in 0..3 {
            self.ground_force[c] += k * s.ground_force[c];
        }
        self.ground_m3 += k * s.ground_m3;
        self.alpha1 += k * s.alpha1;
        self.alpha2 += k * s.alpha2;
        self.node_edges[0] += k * s.node_edges[0];
        self.node_edges[1] += k * s.node_edges[1];
        self.stuck += s.stuck;
        self.spin_rate += k * s.spin_rate;
        self.slip_angle += k * s.slip_angle;
        self.d2 += k * s.d2;
        self.hub = s.hub;
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Event {
    Touchdown(usize),
    Release(usize),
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

fn interp(alpha: &[f64], y: &[f64], a: f64) -> f64 {
    let n = alpha.len();
    let i = match alpha.partition_point(|x| *x <= a) {
        0 => 0,
        k if k >= n => n - 2,
        k => k - 1,
    };
    let t = (a - alpha[i]) / (alpha[i + 1] - alpha[i]);
    y[i] + t * (y[i + 1] - y[i])
}

/// Position of the material point at `φ` (rad, with `α = φ − π/2` in the contact) on the steady
/// contact line, interpolated linearly in α between the contact edges, where the steady shape is
/// sampled exactly. The steady contact line is straight and inextensible, so this is exact; the
/// linear interpolation of `(U, V, W)` between shape samples is not (its error, `~α_e²/8` in U
/// when the contact spans few samples, is larger than `ℓ0` at large N and defeats the initial
/// projection).
fn contact_line_position(steady: &SteadyState, r: f64, x3: f64, phi: f64) -> V3 {
    let shape = &steady.shape;
    let at = |a: f64| -> V3 {
        let (u, v, w) = (
            interp(&shape.alpha, &shape.radial, a),
            interp(&shape.alpha, &shape.circumferential, a),
            interp(&shape.alpha, &shape.lateral, a),
        );
        let (s, c) = (a + FRAC_PI_2).sin_cos();
        [
            r * ((1.0 + u) * c - v * s),
            r * w,
            x3 + r * (-(1.0 + u) * s - v * c),
        ]
    };
    let (a1, a2) = (steady.alpha1, steady.alpha2);
    let a = a1 + (phi - FRAC_PI_2 - a1).rem_euclid(TAU);
    let (p1, p2) = (at(a1), at(a2));
    let t = (a - a1) / (a2 - a1);
    [0, 1, 2].map(|c| p1[c] + t * (p2[c] - p1[c]))
}

/// Cubic Lagrange interpolation through the four samples around `a`, taken from the indices
/// `lo..` only (one smooth segment of the shape).
fn interp_cubic(alpha: &[f64], y: &[f64], a: f64, lo: usize) -> f64 {
    let n = alpha.len();
    let i = alpha.partition_point(|x| *x <= a).saturating_sub(1);
    let i0 = i.saturating_sub(1).clamp(lo, n - 4);
    let mut sum = 0.0;
    for k in i0..i0 + 4 {
        let mut l = 1.0;
        for m in i0..i0 + 4 {
            if m != k {
                l *= (a - alpha[m]) / (alpha[k] - alpha[m]);
            }
        }
        sum += l * y[k];
    }
    sum
}

/// The smallest positive root of `aτ² + bτ + c = 0` (`c > 0`), if there is one.
fn first_root(a: f64, b: f64, c: f64) -> Option<f64> {
    if a == 0.0 {
        return (b < 0.0).then(|| -c / b);
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    // The stable pair of roots q/a and c/q.
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    [q / a, c / q]
        .into_iter()
        .filter(|t| *t > 0.0 && t.is_finite())
        .min_by(f64::total_cmp)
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

    /// Starts a simulation driven by `hub` (rig or free mode, D5.22–D5.23) from the steady state
    /// `steady` (D5.24): tread `u, v, w` from its shape at `α_j = φ_j − π/2` with rates
    /// `Ω(U', V', W')`, the nodes with `α_j ∈ [α1, α2]` stuck at height 0, the hub at
    /// `X3 = r(1 − d2)` moving at `c(cos ε, sin ε, 0)` with `β = 0` (yaw rate `c/R` on a circle),
    /// `θ̇ = c h/ℓ0` (the discrete rolling rate). In rig mode the schedule's command at `t = 0`
    /// should match the steady operating point, or the run starts with a transient.
    pub fn start(
        model: &'m RingModel,
        steady: &SteadyState,
        hub: HubDrive,
        dt: f64,
    ) -> Result<Self, DynamicsError> {
        let op = steady.operating_point;
        let drive = RigDrive::of_steady(steady, model.radius());
        let mut speed_max = drive.speed;
        if let HubDrive::Rig(s) = &hub {
            let first = s.command(0.0);
            hub::check_command(&first)?;
            speed_max = speed_max.max(first.speed);
        }
        model.check_time_step(dt, speed_max)?;
        let n = model.nodes();
        let h = model.spacing();
        let l0 = model.link_length();
        let omega = drive.speed * h / l0;
        let shape = &steady.shape;
        let (a1, a2) = (steady.alpha1, steady.alpha2);
        let mut field = TreadField::zeros(n);
        let mut stuck = vec![false; n];
        let da = 1e-3;
        for j in 0..n {
            let mut a = h * j as f64 - FRAC_PI_2;
            a = a1 + (a - a1).rem_euclid(TAU);
            let ys = [&shape.radial, &shape.circumferential, &shape.lateral];
            let val = ys.map(|y| interp(&shape.alpha, y, a));
            let der = ys.map(|y| {
                (interp(&shape.alpha, y, a + da) - interp(&shape.alpha, y, a - da)) / (2.0 * da)
            });
            // Free arc: cubic interpolation within the free-arc samples (the linear one leaves
            // first-order errors in v' that the initial projection cannot remove at large N).
            let (val, der) = if a > a2 {
                let lo = shape.alpha.partition_point(|x| *x < a2 - 1e-12);
                let d3 = 1e-5;
                (
                    ys.map(|y| interp_cubic(&shape.alpha, y, a, lo)),
                    ys.map(|y| {
                        (interp_cubic(&shape.alpha, y, a + d3, lo)
                            - interp_cubic(&shape.alpha, y, a - d3, lo))
                            / (2.0 * d3)
                    }),
                )
            } else {
                (val, der)
            };
            // The steady free arc satisfies the linearised (1.5) `u + v' = 0`; the second-order
            // part of (1.4) is restored here, so that the projection below only has O(α³) to do
            // (the SHAKE-type projection does not converge from the O(α²) defect at large N).
            if a <= a2 {
                // On the straight steady contact line (exact, see `contact_line_position`).
                let r = model.radius();
                let p = contact_line_position(steady, r, 0.0, h * j as f64);
                let (s, c) = (h * j as f64).sin_cos();
                field.u[j] = (p[0] * c - p[2] * s) / r - 1.0;
                field.v[j] = -(p[0] * s + p[2] * c) / r;
                field.w[j] = p[1] / r;
            } else {
                field.u[j] = val[0] - 0.5 * ((val[1] - der[0]).powi(2) + der[2].powi(2));
                field.v[j] = val[1];
                field.w[j] = val[2];
            }
            field.u_dot[j] = omega * der[0];
            field.v_dot[j] = omega * der[1];
            field.w_dot[j] = omega * der[2];
            stuck[j] = a <= a2;
        }
        let (sb, cb) = drive.slip_angle.sin_cos();
        let disc = DiscState {
            position: [0.0, 0.0, drive.height],
            velocity: [drive.speed * cb, drive.speed * sb, 0.0],
            yaw_rate: op.path_radius.map_or(0.0, |radius| drive.speed / radius),
            spin_rate: omega,
            ..DiscState::default()
        };
        let mut state = model.state_from_tread(disc, &field)?;
        let mut contact = ContactSet::new(n);
        for j in 0..n {
            if stuck[j] {
                contact.stuck[j] = true;
                state.pos[j][2] = 0.0;
                state.vel[j] = [0.0; 3];
                contact.anchor[j] = state.pos[j];
            }
        }
        let path = HubPath {
            heading: drive.slip_angle,
        };
        let mut sim = Self {
            model,
            drive,
            hub,
            path,
            backup_path: path,
            damp_hub: [0.0; 5],
            dt,
            backup: state.clone(),
            backup_contact: contact.clone(),
            backup_f: vec![[0.0; 3]; n],
            z_accel: vec![0.0; n],
            backup_z_accel: vec![0.0; n],
            mu: vec![0.0; n],
            backup_mu: vec![0.0; n],
            step_start: (state.clone(), contact.clone(), path),
            step_start_held: false,
            pieces_in_step: 0,
            contact_changed: true,
            state,
            contact,
            w: vec![0.0; n],
            solver: LinkSolver::new(n),
            old_links: vec![[0.0; 3]; n],
            links: vec![[0.0; 3]; n],
            f: vec![[0.0; 3]; n],
            su: vec![0.0; n],
            sv: vec![0.0; n],
            sw: vec![0.0; n],
            sample: RigSample::default(),
            step_average: RigSample::default(),
            counts: EventCounts::default(),
            max_link_error: 0.0,
            release: ReleaseRule::default(),
            damping_rate: 0.0,
            damp: vec![[0.0; 3]; n],
            run: None,
        };
        // Re-impose the links on the free nodes and the velocity constraints.
        sim.contact.weights(model.inv_node_mass(), &mut sim.w);
        super::constraints::project_initial(
            &mut sim.solver,
            &mut sim.state.pos,
            sim.w.as_slice(),
            model.l0sq(),
            model.newton_tol(),
        )?;
        sim.after_change(true);
        sim.max_link_error = 0.0;
        Ok(sim)
    }
    /// The trailing-edge release rule (default [`ReleaseRule::VerticalReaction`]).
    pub fn with_release_rule(mut self, rule: ReleaseRule) -> Self {
        self.release = rule;
        self
    }

    /// Switches on the steady-state-preserving damping of D5.24 on the free nodes, with the
    /// Rayleigh function `R = ½c_E Σ_j h|Ṙ_j − Ẋ − θ̇(DR)_j|²` (`(DR)_j` the central
    /// difference in φ), which vanishes on steady rolling up to O(h²). `c_e` in N·s/(m·rad): the
    /// force on a free node is `−c_E h(…)` and the damping rate `c_E/(ρr)`. Its reaction on the
    /// spin, `−∂R/∂θ̇`, is applied to the disc (without it the spin–tread torsion mode is driven
    /// unstable); its reaction on the prescribed hub, `−∂R/∂Ẋ`, is not included in the reported
    /// loads. Off (0) by default; applied explicitly (the velocity at the start of each half kick).
    pub fn with_damping(mut self, c_e: f64) -> Self {
        self.damping_rate = c_e.max(0.0) / (self.model.node_mass() / self.model.spacing());
        self
    }

    /// Power dissipated by the damping of D5.24 at the current state, W (`2R`, `R` its
    /// Rayleigh function; 0 without damping): a measure of the motion that is not steady rolling.
    pub fn damping_power(&self) -> f64 {
        if self.damping_rate == 0.0 {
            return 0.0;
        }
        let m = self.model.node_mass();
        let sum: f64 = self
            .damp
            .iter()
            .zip(&self.contact.stuck)
            .filter(|(_, s)| !**s)
            .map(|(d, _)| d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
            .sum();
        m * sum / self.damping_rate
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

    /// After a touchdown (`moved`: the landing nodes were put on the plane and stopped)
    /// re-projects the velocities and recomputes the accelerations; after either event,
    /// recomputes the reactions and the sample. A release moves nothing, and its node was at
    /// rest, so the velocities still satisfy `J q̇ = 0` with the new link set.
    fn after_change(&mut self, moved: bool) {
        let model = self.model;
        self.contact.weights(model.inv_node_mass(), &mut self.w);
        if moved {
            self.state.accel_valid = false;
            links(&self.state.pos, &mut self.links);
            self.solver
                .project_velocities(&mut self.state.vel, &self.links, self.w.as_slice());
        }
        self.refresh(moved);
    }

    /// Accelerations, link multipliers, reactions, edges and loads at the current state.
    /// `self.links` must hold the links of the current positions (every caller has just
    /// computed them, or restored a state together with them). `factorised`: the caller has
    /// just projected the velocities with these links and weights, so the solver's symmetric
    /// factorisation is theirs.
    fn refresh(&mut self, factorised: bool) {
        let model = self.model;
        let st = &mut self.state;
        if !st.accel_valid {
            model.accelerations(st, &mut self.su, &mut self.sv, &mut self.sw);
        }
        debug_assert!({
            let mut fresh = vec![[0.0; 3]; st.pos.len()];
            links(&st.pos, &mut fresh);
            fresh == self.links
        });
        self.solver.link_multipliers(
            &self.links,
            &st.vel,
            &st.accel,
            &self.contact.stuck,
            self.w.as_slice(),
            factorised,
        );
        self.mu.copy_from_slice(self.solver.multipliers());
        // One pass over the nodes, link j − 1 carried along (D5.15a): the ground reaction of a
        // stuck node, `f_j = −m a_j + 2μ_{j−1}Δ_{j−1} − 2μ_jΔ_j`, and its sums (the ground
        // route); the vertical acceleration of a free node (sidewall, damping and links), for
        // the touchdown predictor.
        let n = st.pos.len();
        let m = model.node_mass();
        let inv_m = model.inv_node_mass();
        let (links, mu) = (&self.links[..n], &self.mu[..n]);
        let (mut lm, mut mm) = (links[n - 1], mu[n - 1]);
        let x = st.disc.position;
        let (mut gf, mut gm3) = ([0.0; 3], 0.0);
        let outputs = self.f.iter_mut().zip(self.z_accel.iter_mut());
        let inputs = (st.accel.iter().zip(&self.damp)).zip(st.pos.iter().zip(&self.contact.stuck));
        for (j, ((f, za), ((a, d), (p, &stuck)))) in outputs.zip(inputs).enumerate() {
            let (lj, mj) = (links[j], mu[j]);
            if stuck {
                for c in 0..3 {
                    f[c] = -m * a[c] + 2.0 * mm * lm[c] - 2.0 * mj * lj[c];
                    gf[c] += f[c];
                }
                *za = 0.0;
                gm3 += (p[0] - x[0]) * f[1] - (p[1] - x[1]) * f[0];
            } else {
                *f = [0.0; 3];
                *za = a[2] + d[2] + 2.0 * inv_m * (mj * lj[2] - mm * lm[2]);
            }
            (lm, mm) = (lj, mj);
        }
        let dg = st.disc_grad;
        let disc = st.disc;
        let time = st.time;
        self.run = self.longest_run();
        let [a1, a2, n1, n2] = self.edges(self.run);
        self.sample = self.make_sample(dg, gf, gm3, [a1, a2, n1, n2], disc, time);
    }

    /// The output sample: loads applied to the disc `I q̈ + ∂V/∂q` (D5.17), with the prescribed
    /// accelerations of rig mode and the applied loads of the free coordinates.
    #[allow(clippy::too_many_arguments)]
    fn make_sample(
        &self,
        dg: [f64; 5],
        ground_force: [f64; 3],
        ground_m3: f64,
        edges: [f64; 4],
        disc: DiscState,
        time: f64,
    ) -> RigSample {
        let model = self.model;
        let (md, j1, j2) = model.disc_mass_properties();
        let inertia = [md, md, md, j1, j2];
        let free = hub::free_coordinates(&self.hub, time);
        let model_loads = model.applied(disc.yaw);
        let sched = hub::applied(&self.hub, time, disc.yaw);
        let presc = match &self.hub {
            HubDrive::Rig(s) => {
                hub::prescribed_accelerations(s.as_ref(), self.path.heading, time, self.dt)
            }
            HubDrive::Free(_) => [0.0; 4],
        };
        let mut g = [0.0; 5];
        for k in 0..5 {
            g[k] = if free[k] {
                model_loads[k] + sched[k]
            } else {
                inertia[k] * presc[k] + dg[k]
            };
        }
        let (sb, cb) = disc.yaw.sin_cos();
        let v = disc.velocity;
        let speed = v[0].hypot(v[1]);
        let slip_angle = if speed > 0.0 {
            wrap_angle(v[1].atan2(v[0]) - disc.yaw)
        } else {
            0.0
        };
        RigSample {
            time,
            loads: DiscLoads {
                f1: g[0] * cb + g[1] * sb,
                f2: -g[0] * sb + g[1] * cb,
                p: -g[2],
                m2: g[4],
                m3: g[3],
            },
            ground_force,
            ground_m3,
            alpha1: edges[0],
            alpha2: edges[1],
            node_edges: [edges[2], edges[3]],
            stuck: self.contact.count(),
            spin_rate: disc.spin_rate,
            hub: disc,
            slip_angle,
            d2: 1.0 - disc.position[2] / model.radius(),
        }
    }

    /// Whether the leading edge (where nodes land) is the `−α` end of the contact: forward
    /// rolling, `θ̇ ≥ 0`.
    fn leads_at_minus(state: &State) -> bool {
        state.disc.spin_rate >= 0.0
    }

    /// The longest run of stuck nodes `(first, length)`, `None` when no node or every node is
    /// stuck.
    fn longest_run(&self) -> Option<(usize, usize)> {
        let n = self.model.nodes();
        let stuck = &self.contact.stuck;
        // A run starts at j with j−1 free.
        let mut best = (0usize, 0usize);
        for j in 0..n {
            if stuck[j] && !stuck[prev(j, n)] {
                let mut len = 0;
                while len < n && stuck[(j + len) % n] {
                    len += 1;
                }
                if len > best.1 {
                    best = (j, len);
                }
            }
        }
        (best.1 > 0 && best.1 < n).then_some(best)
    }

    /// The contact angle `α = θ + φ_first − π/2` (rad, wrapped to (−π, π]) of node `first` at
    /// spin `theta`; node `first + k` of its run is at `α + kh`.
    fn run_alpha(&self, first: usize, theta: f64) -> f64 {
        wrap_angle(theta + self.model.spacing() * first as f64 - FRAC_PI_2)
    }

    /// The sub-node edge (D5.16) at one end of the stuck run `(first, len)`: the `−α` end
    /// (`minus`, between nodes `first − 1` and `first`) or the `+α` end, from the heights
    /// `z(node)` (m) of the two free nodes beyond it, with node `first` at contact angle
    /// `alpha_first` (rad); clamped to the interval between the edge node and its free
    /// neighbour.
    fn run_edge(
        &self,
        (first, len): (usize, usize),
        minus: bool,
        z: impl Fn(usize) -> f64,
        alpha_first: f64,
    ) -> f64 {
        let n = self.model.nodes() as isize;
        let h = self.model.spacing();
        let (edge, out) = if minus {
            (0, -1)
        } else {
            (len as isize - 1, 1)
        };
        let node = |k: isize| (first as isize + k).rem_euclid(n) as usize;
        let alpha = |k: isize| alpha_first + h * k as f64;
        let (k1, k2) = (edge + out, edge + 2 * out);
        let (lo, hi) = if minus { (k1, edge) } else { (edge, k1) };
        contact::sub_node_edge(alpha(k1), z(node(k1)), alpha(k2), z(node(k2)))
            .clamp(alpha(lo), alpha(hi))
    }

    /// Sub-node edges (D5.16) and whole-node edges of the run `run` (forward rolling):
    /// `[α1, α2, α_first − h/2, α_last + h/2]`, NaN without a run.
    fn edges(&self, run: Option<(usize, usize)>) -> [f64; 4] {
        let Some((first, len)) = run else {
            return [f64::NAN; 4];
        };
        let pos = &self.state.pos;
        let theta = self.state.disc.spin;
        let h = self.model.spacing();
        // At the trailing edge the heights corrected for the lag of Störmer–Verlet (D5.16):
        // `z + (Δt²/12) a_z`, with `a_z` the node's vertical acceleration.
        let leading_minus = Self::leads_at_minus(&self.state);
        let lag = self.dt * self.dt / 12.0;
        let za = &self.z_accel;
        let height =
            |corrected: bool| move |k: usize| pos[k][2] + if corrected { lag * za[k] } else { 0.0 };
        let alpha_first = self.run_alpha(first, theta);
        [
            self.run_edge((first, len), true, height(!leading_minus), alpha_first),
            self.run_edge((first, len), false, height(leading_minus), alpha_first),
            alpha_first - 0.5 * h,
            alpha_first + h * (len as f64 - 0.5),
        ]
    }

    /// The time mean of the leading sub-node edge over the piece just integrated (from
    /// `self.backup` to `self.state`, with the contact set of `self.run`), by the midpoint rule
    /// on [`LEADING_EDGE_SAMPLES`] sub-intervals, each node's height and the spin interpolated
    /// by cubic Hermite from their values and rates at the two ends (D5.16). Returns whether
    /// the leading edge is the `−α` one (`θ̇ ≥ 0`) and the mean, rad.
    fn leading_edge_mean(&self, piece: f64) -> Option<(bool, f64)> {
        let run = self.run?;
        let (s0, s1) = (&self.backup, &self.state);
        let minus = Self::leads_at_minus(s1);
        let (d0, d1) = (&s0.disc, &s1.disc);
        // Node `first` at the piece's start; the spin is interpolated relative to it.
        let alpha_start = self.run_alpha(run.0, d0.spin);
        let mut sum = 0.0;
        for i in 0..LEADING_EDGE_SAMPLES {
            let t = (i as f64 + 0.5) / LEADING_EDGE_SAMPLES as f64;
            let hermite = |y0: f64, d0: f64, y1: f64, d1: f64| {
                let (t2, t3) = (t * t, t * t * t);
                (2.0 * t3 - 3.0 * t2 + 1.0) * y0
                    + (t3 - 2.0 * t2 + t) * piece * d0
                    + (3.0 * t2 - 2.0 * t3) * y1
                    + (t3 - t2) * piece * d1
            };
            let z = |k: usize| hermite(s0.pos[k][2], s0.vel[k][2], s1.pos[k][2], s1.vel[k][2]);
            let turned = hermite(0.0, d0.spin_rate, d1.spin - d0.spin, d1.spin_rate);
            sum += self.run_edge(run, minus, z, alpha_start + turned);
        }
        Some((minus, sum / LEADING_EDGE_SAMPLES as f64))
    }

    /// The damping accelerations of the free nodes at the current state into `self.damp`, and
    /// the reactions `−∂R/∂q̇` of the damping on the free disc coordinates into `self.damp_hub`.
    /// The rigid rate removed is `Ẋ + β̇ l3 × (R_j − X) + θ̇ (DR)_j`: the ground-frame rate of a
    /// steadily rolling (and turning) tread, D5.24.
    fn compute_damping(&mut self) {
        let n = self.model.nodes();
        if self.damping_rate == 0.0 {
            return;
        }
        let st = &self.state;
        let g = self.damping_rate;
        let k = st.disc.spin_rate / (2.0 * self.model.spacing());
        let xd = st.disc.velocity;
        let x = st.disc.position;
        let yr = st.disc.yaw_rate;
        let inv_2h = 0.5 / self.model.spacing();
        let m = self.model.node_mass();
        let mut hub = [0.0; 5];
        let pos = &st.pos[..n];
        // Positions of nodes j − 1 and j + 1, carried along.
        let (mut pm, mut pj) = (pos[n - 1], pos[0]);
        let nodes = self.damp.iter_mut().zip(&st.vel).zip(&self.contact.stuck);
        for (j, ((damp, v), &stuck)) in nodes.enumerate() {
            let pp = pos[next(j, n)];
            let (below, here) = (pm, pj);
            (pm, pj) = (pj, pp);
            if stuck {
                *damp = [0.0; 3];
                continue;
            }
            let arm = [here[0] - x[0], here[1] - x[1]];
            let yaw_vel = [-yr * arm[1], yr * arm[0], 0.0];
            let (mut rate, mut dr) = ([0.0; 3], [0.0; 3]);
            for c in 0..3 {
                dr[c] = pp[c] - below[c];
                rate[c] = v[c] - xd[c] - yaw_vel[c] - k * dr[c];
            }
            for c in 0..3 {
                damp[c] = -g * rate[c];
                // −∂R/∂q̇ of the hub coordinates, −m_j Σ (∂rate/∂q̇)·damp_j (m_j taken out).
                hub[c] -= damp[c];
                hub[4] -= dr[c] * damp[c];
            }
            hub[3] -= arm[0] * damp[1] - arm[1] * damp[0];
        }
        for (c, x) in hub.iter_mut().enumerate() {
            *x *= if c == 4 { m * inv_2h } else { m };
        }
        let (md, j1, j2) = self.model.disc_mass_properties();
        let inertia = [md, md, md, j1, j2];
        for c in 0..5 {
            self.damp_hub[c] = hub[c] / inertia[c];
        }
    }

    /// Accelerations `[Ẍ1, Ẍ2, Ẍ3, β̈, θ̈]` of the free disc coordinates at `time` (sidewall,
    /// model loads, the schedule's applied loads and the damping's reaction); 0 for prescribed
    /// ones.
    fn hub_accelerations(&self, time: f64) -> [f64; 5] {
        let free = hub::free_coordinates(&self.hub, time);
        let applied = hub::applied(&self.hub, time, self.state.disc.yaw);
        let (md, j1, j2) = self.model.disc_mass_properties();
        let inertia = [md, md, md, j1, j2];
        let mut a = [0.0; 5];
        for k in 0..5 {
            if free[k] {
                a[k] = self.state.disc_accel[k] + applied[k] / inertia[k] + self.damp_hub[k];
            }
        }
        a
    }

    /// Kick (`Δt/2 · a`) and, if `drift`, drift (`Δt · q̇`) of the free disc coordinates.
    fn kick_hub(&mut self, a: [f64; 5], half: f64, drift: bool, free: [bool; 5]) {
        let d = &mut self.state.disc;
        for k in 0..5 {
            if !free[k] {
                continue;
            }
            let (q, qd) = match k {
                0..=2 => (&mut d.position[k], &mut d.velocity[k]),
                3 => (&mut d.yaw, &mut d.yaw_rate),
                _ => (&mut d.spin, &mut d.spin_rate),
            };
            *qd += half * a[k];
            if drift {
                *q += 2.0 * half * *qd;
            }
        }
    }

    /// One trial RATTLE step of length `dt` with the current contact set.
    fn trial(&mut self, dt: f64) -> Result<(), DynamicsError> {
        let model = self.model;
        let half = 0.5 * dt;
        // `w` follows the contact set: every change of it recomputes the weights.
        debug_assert!({
            let mut w = vec![0.0; self.w.len()];
            self.contact.weights(model.inv_node_mass(), &mut w);
            w == self.w
        });
        self.compute_damping();
        let st = &mut self.state;
        // The links of the start (`self.links` holds them, see `refresh`); `self.links` is
        // filled again at the end.
        std::mem::swap(&mut self.old_links, &mut self.links);
        // Kick and drift of the free nodes (`damp` is zero without damping), the kick with the
        // link forces of the index-1 multipliers μ of the start: RATTLE's position multipliers
        // are `λ = ½Δt²μ(t0) + O(Δt³)`, and the Newton iteration of the projection starts
        // there (D5.15c). μ is that of the current contact set, so this also holds after an
        // event; it is 0 on dropped links.
        let n = st.pos.len();
        let (old, mu) = (&self.old_links[..n], &self.mu[..n]);
        let (mut lm, mut mm) = (old[n - 1], mu[n - 1]);
        let nodes = st.vel.iter_mut().zip(st.pos.iter_mut());
        let forces = (st.accel.iter().zip(&self.damp)).zip(self.contact.stuck.iter().zip(&self.w));
        for (((v, p), ((a, d), (&stuck, &w))), (&li, &mi)) in
            nodes.zip(forces).zip(old.iter().zip(mu))
        {
            let (below, mu_below) = (lm, mm);
            (lm, mm) = (li, mi);
            if stuck {
                continue;
            }
            let c = dt * w;
            for k in 0..3 {
                v[k] += half * (a[k] + d[k]) - c * (mu_below * below[k] - mi * li[k]);
                p[k] += dt * v[k];
            }
        }
        let t0 = st.time;
        let t1 = t0 + dt;
        let free = hub::free_coordinates(&self.hub, t0);
        let a0 = self.hub_accelerations(t0);
        self.kick_hub(a0, half, true, free);
        if let HubDrive::Rig(schedule) = &self.hub {
            hub::advance_prescribed(
                schedule.as_ref(),
                &mut self.path,
                &mut self.state.disc,
                t0,
                dt,
            );
        }
        let st = &mut self.state;
        let projected = self.solver.project_positions_checked(
            &mut st.pos,
            &self.old_links,
            self.w.as_slice(),
            model.l0sq(),
            RIG_NEWTON_TOLERANCE.max(model.newton_tol()),
            50,
            st.time,
            NewtonStart::Applied(&self.mu, 0.5 * dt * dt),
        );
        if let Err(e) = projected {
            // Keep `self.links` those of the (failed) positions.
            links(&st.pos, &mut self.links);
            return Err(e);
        }
        // The half-step velocity that carries the start to the projected positions.
        self.solver.correct_velocities(
            &mut st.vel,
            &self.old_links,
            self.w.as_slice(),
            1.0 / dt,
            (&self.mu, 0.5 * dt * dt),
        );
        if !model.accelerations(st, &mut self.su, &mut self.sv, &mut self.sw) {
            links(&st.pos, &mut self.links);
            return Err(DynamicsError::NonFinite { time: st.time });
        }
        self.compute_damping();
        let a1 = self.hub_accelerations(t1);
        self.kick_hub(a1, half, false, free);
        let st = &mut self.state;
        let forces = st.accel.iter().zip(&self.damp).zip(&self.contact.stuck);
        for (v, ((a, d), &stuck)) in st.vel.iter_mut().zip(forces) {
            if stuck {
                continue;
            }
            for k in 0..3 {
                v[k] += half * (a[k] + d[k]);
            }
        }
        links(&st.pos, &mut self.links);
        self.solver
            .project_velocities(&mut st.vel, &self.links, self.w.as_slice());
        st.time = t1;
        let contact = &mut self.contact;
        for ((lifted, &stuck), p) in contact.lifted.iter_mut().zip(&contact.stuck).zip(&st.pos) {
            if !stuck && !*lifted && p[2] > 0.0 {
                *lifted = true;
                self.contact_changed = true;
            }
        }
        self.refresh(true);
        Ok(())
    }

    /// Keeps the step's start (once per step), from the backup of its first piece.
    fn hold_step_start(&mut self) {
        if !self.step_start_held {
            self.step_start.0.copy_from(&self.backup);
            self.step_start.1.copy_from(&self.backup_contact);
            self.step_start.2 = self.backup_path;
            self.step_start_held = true;
        }
    }

    /// Keeps the current state as the backup of the piece about to begin (the contact set only
    /// if it changed since the last save or restore).
    fn save(&mut self) {
        debug_assert!(self.contact_changed || self.backup_contact == self.contact);
        self.backup.copy_from(&self.state);
        self.backup_path = self.path;
        if self.contact_changed {
            self.backup_contact.copy_from(&self.contact);
            self.contact_changed = false;
        }
        self.backup_f.copy_from_slice(&self.f);
        self.backup_z_accel.copy_from_slice(&self.z_accel);
        self.backup_mu.copy_from_slice(&self.mu);
    }

    /// Returns to the backup.
    fn restore(&mut self) {
        debug_assert!(self.contact_changed || self.backup_contact == self.contact);
        self.state.copy_from(&self.backup);
        links(&self.state.pos, &mut self.links);
        self.path = self.backup_path;
        if self.contact_changed {
            self.contact.copy_from(&self.backup_contact);
            self.contact_changed = false;
        }
        self.f.copy_from_slice(&self.backup_f);
        self.z_accel.copy_from_slice(&self.backup_z_accel);
        self.mu.copy_from_slice(&self.backup_mu);
    }

    /// Whether stuck node `j` of `stuck` may be released (it is at an edge of its patch; see
    /// [`RigSim::detect`]) in the state `state`.
    fn releasable(&self, state: &State, contact: &ContactSet, j: usize) -> bool {
        let n = self.model.nodes();
        let stuck = &contact.stuck;
        // Material leaves the plane at the trailing edge of the rolling direction (the +α side
        // when θ̇ > 0). Under the vertical-reaction rule the leading node may leave too, but
        // only once it has been down for a node passage: a tensile reaction on a node that has
        // just landed is the O(h) pull of the first free link, and releasing it would chatter
        // at coarse N. At rest (tread speed below 1 mm/s) either edge may release. (D5.15b)
        // is written for θ̇ > 0.
        let spin_speed = state.disc.spin_rate * self.model.radius();
        let passage = self.model.spacing() / state.disc.spin_rate.abs();
        let plus = !stuck[next(j, n)];
        let minus = !stuck[prev(j, n)];
        let settled = state.time - contact.landed_at[j] >= passage;
        if self.release != ReleaseRule::VerticalReaction {
            plus
        } else if spin_speed > 1e-3 {
            plus || (minus && settled)
        } else if spin_speed < -1e-3 {
            minus || (plus && settled)
        } else {
            plus || minus
        }
    }

    /// Whether free node `j` may touch down: it has lifted off since its release and, under
    /// (D5.15b), is not one of the two nodes behind a stuck one (they dip below the plane by
    /// O(h²): (D5.15b) releases a node whose last half-node load is still downwards, and a
    /// touchdown there would chatter: release, fall, land, release …).
    fn may_land(&self, contact: &ContactSet, j: usize) -> bool {
        let n = self.model.nodes();
        let stuck = &contact.stuck;
        let behind = stuck[prev(j, n)] || stuck[prev(prev(j, n), n)];
        let guarded = self.release == ReleaseRule::ConcentratedPart && behind;
        !guarded && contact.lifted[j]
    }

    /// The earliest touchdown predicted within `span` (s) from the current state (D5.15c): a
    /// free node's height extrapolated with its velocity and acceleration (sidewall, links and
    /// damping). Returns its time from now (s) and the node.
    fn predict_touchdown(&self, span: f64) -> Option<(f64, usize)> {
        let n = self.model.nodes();
        let st = &self.state;
        let mut best: Option<(f64, usize)> = None;
        for j in 0..n {
            let z = st.pos[j][2];
            if self.contact.stuck[j] || z <= 0.0 {
                continue;
            }
            // A node cannot reach the plane within `span` if it is higher than its downward
            // speed and acceleration can carry it (most nodes: this skips the root).
            let (vz, az) = (st.vel[j][2], self.z_accel[j]);
            if z > span * ((-vz).max(0.0) + 0.5 * span * (-az).max(0.0)) {
                continue;
            }
            if !self.may_land(&self.contact, j) {
                continue;
            }
            let Some(tau) = first_root(0.5 * az, vz, z) else {
                continue;
            };
            if tau < span && best.map_or(true, |(b, _)| tau < b) {
                best = Some((tau, j));
            }
        }
        best
    }

    /// The earliest event of the trial step just taken (fraction of the step, event): a stuck
    /// edge node whose vertical reaction (or, under (D5.15b), its concentrated part) turned
    /// tensile, or a free node that went below the plane; the time by linear interpolation.
    fn detect(&self) -> Option<(f64, Event)> {
        let n = self.model.nodes();
        let stuck = &self.backup_contact.stuck;
        let mut best: Option<(f64, Event)> = None;
        let mut consider = |s: f64, e: Event| {
            if best.map_or(true, |(b, _)| s < b) {
                best = Some((s, e));
            }
        };
        for j in 0..n {
            if stuck[j] {
                let rf = |f: &[V3]| {
                    if self.release == ReleaseRule::VerticalReaction {
                        f[j][2]
                    } else {
                        contact::release_function(f, stuck, j)
                    }
                };
                let nu1 = rf(&self.f);
                if nu1 < 0.0 && self.releasable(&self.backup, &self.backup_contact, j) {
                    let nu0 = rf(&self.backup_f);
                    let s = if nu0 > 0.0 { nu0 / (nu0 - nu1) } else { 0.0 };
                    consider(s, Event::Release(j));
                }
            } else {
                let z1 = self.state.pos[j][2];
                if z1 < 0.0 && self.may_land(&self.backup_contact, j) {
                    let z0 = self.backup.pos[j][2];
                    let s = if z0 > 0.0 { z0 / (z0 - z1) } else { 0.0 };
                    consider(s, Event::Touchdown(j));
                }
            }
        }
        best
    }

    fn apply(&mut self, e: Event) {
        self.contact_changed = true;
        match e {
            Event::Touchdown(j) => {
                let n = self.model.nodes();
                // A landing node one or two free nodes away from the patch would leave a free
                // chain between two anchors on the plane that is (nearly) straight: its links
                // cannot move (a singular constraint Jacobian). The nodes of such a gap lie on
                // the plane up to O(h²): they land with it.
                let mut landing = vec![j];
                for dir in [n - 1, 1] {
                    let step = |k: usize| (k + dir) % n;
                    let (mut k, mut gap) = (step(j), Vec::new());
                    while gap.len() < 3 && !self.contact.stuck[k] {
                        gap.push(k);
                        k = step(k);
                    }
                    if gap.len() <= 2 && self.contact.stuck[k] {
                        landing.extend(gap);
                    }
                }
                for &k in &landing {
                    self.stick(k);
                }
                for &k in &landing {
                    for a in [(k + n - 1) % n, k] {
                        if self.contact.stuck[a] && self.contact.stuck[(a + 1) % n] {
                            let d = super::constraints::sub(
                                self.state.pos[(a + 1) % n],
                                self.state.pos[a],
                            );
                            let l0sq = self.model.l0sq();
                            let err = (super::constraints::dot(d, d) - l0sq).abs() / l0sq;
                            self.max_link_error = self.max_link_error.max(err);
                        }
                    }
                }
            }
            Event::Release(j) => {
                self.contact.stuck[j] = false;
                self.contact.lifted[j] = false;
                self.state.vel[j] = [0.0; 3];
                self.counts.releases += 1;
            }
        }
        self.after_change(matches!(e, Event::Touchdown(_)));
    }

    /// Sticks node `j` where it is, on the plane (height 0), at rest (D5.14), counting the
    /// landing speed and the kinetic energy removed.
    fn stick(&mut self, j: usize) {
        self.contact.stuck[j] = true;
        self.contact.landed_at[j] = self.state.time;
        self.state.pos[j][2] = 0.0;
        let v = self.state.vel[j];
        let speed = super::constraints::dot(v, v).sqrt();
        self.counts.touchdown_speed_sum += speed;
        self.counts.touchdown_speed_max = self.counts.touchdown_speed_max.max(speed);
        self.counts.touchdown_loss += 0.5 * self.model.node_mass() * speed * speed;
        self.state.vel[j] = [0.0; 3];
        self.contact.anchor[j] = self.state.pos[j];
        self.counts.touchdowns += 1;
    }

    /// Advances by one step Δt, resolving the contact events inside it.
    pub fn step(&mut self) -> Result<(), DynamicsError> {
        // The stability limit at the current tread and hub speeds (D5.20): a ramp may outrun it.
        let d = self.state.disc;
        let speed =
            (d.spin_rate.abs() * self.model.radius()).max(d.velocity[0].hypot(d.velocity[1]));
        self.model.check_time_step(self.dt, speed)?;
        // The step's start is kept only once a second piece begins (`advance`): until then it
        // is the backup of the first piece.
        self.pieces_in_step = 0;
        self.step_start_held = false;
        let counts = self.counts;
        self.step_average = RigSample::default();
        let mut result = self.advance(self.dt);
        // A step whose link projection fails (a contact event that leaves a nearly straight
        // free chain between anchors) is redone as two halves, up to three times.
        let mut pieces = 1;
        while matches!(result, Err(DynamicsError::ConstraintSolve { .. })) && pieces < 8 {
            self.hold_step_start();
            self.state.copy_from(&self.step_start.0);
            links(&self.state.pos, &mut self.links);
            self.contact.copy_from(&self.step_start.1);
            self.contact_changed = true;
            self.path = self.step_start.2;
            self.counts = counts;
            // The reactions, the touchdown predictor's accelerations and the sample of the
            // step's start, derived again from its state.
            self.contact
                .weights(self.model.inv_node_mass(), &mut self.w);
            self.compute_damping();
            self.refresh(false);
            self.step_average = RigSample::default();
            pieces *= 2;
            let piece = self.dt / pieces as f64;
            result = (0..pieces).try_for_each(|_| self.advance(piece));
        }
        if pieces > 1 && result.is_ok() {
            self.counts.split_steps += 1;
        }
        let end = self.sample;
        let average = &mut self.step_average;
        average.time = end.time;
        average.stuck = end.stuck;
        average.hub = end.hub;
        result
    }

    /// Adds a piece of length `piece` (s) from the sample `start` to the current sample to the
    /// step's time average (the trapezoid rule).
    fn average_piece(&mut self, start: &RigSample, piece: f64) {
        let w = 0.5 * piece / self.dt;
        self.step_average.accumulate(start, w);
        self.step_average.accumulate(&self.sample, w);
        // The leading edge by the sub-sampled mean instead (D5.16).
        if let Some((minus, mean)) = self.leading_edge_mean(piece) {
            let (average, a, b) = if minus {
                (
                    &mut self.step_average.alpha1,
                    start.alpha1,
                    self.sample.alpha1,
                )
            } else {
                (
                    &mut self.step_average.alpha2,
                    start.alpha2,
                    self.sample.alpha2,
                )
            };
            *average += 2.0 * w * mean - w * (a + b);
        }
    }

    /// Advances by `span` (s), resolving the contact events inside it (D5.15c). A piece is
    /// integrated up to the predicted time of the next touchdown, if one is predicted within
    /// it, and the touchdown is applied there if it is due within [`PREDICTION_TOLERANCE`]·Δt;
    /// any other event found in a piece (a release, an unpredicted or mispredicted touchdown)
    /// is located by linear interpolation and the piece is redone up to it.
    fn advance(&mut self, span: f64) -> Result<(), DynamicsError> {
        let mut remaining = span;
        let tiny = 1e-9 * span;
        let tol = PREDICTION_TOLERANCE * self.dt;
        let mut events = 0;
        loop {
            if self.pieces_in_step == 1 {
                // The first piece's backup is the step's start.
                self.hold_step_start();
            }
            self.save();
            self.pieces_in_step += 1;
            let start = self.sample;
            let predicted = self
                .predict_touchdown(remaining)
                .filter(|&(tau, _)| tau > tiny && events < MAX_EVENTS);
            let piece = predicted.map_or(remaining, |(tau, _)| tau);
            self.trial(piece)?;
            let mut advanced = piece;
            let event = match self.detect() {
                // A predicted touchdown just above the plane.
                None => predicted
                    .filter(|&(_, j)| self.state.pos[j][2] + tol * self.state.vel[j][2] <= 0.0)
                    .map(|(_, j)| Event::Touchdown(j)),
                Some((s, e)) => {
                    if events >= MAX_EVENTS {
                        self.counts.overflows += 1;
                        self.average_piece(&start, piece);
                        // Resolve what is left at the end of the step.
                        loop {
                            self.save();
                            match self.detect() {
                                Some((_, e)) => self.apply(e),
                                None => return Ok(()),
                            }
                        }
                    }
                    // A predicted touchdown just below the plane is applied where it is.
                    let on_time = predicted.map(|(_, j)| Event::Touchdown(j)) == Some(e)
                        && (1.0 - s) * piece <= tol;
                    if !on_time {
                        self.restore();
                        advanced = s * piece;
                        if advanced > tiny {
                            self.trial(advanced)?;
                        } else {
                            // The event is applied at the restored state: its damping, which
                            // the refresh after the event reads (a trial would recompute it).
                            self.compute_damping();
                        }
                    }
                    Some(e)
                }
            };
            if advanced > tiny {
                self.average_piece(&start, advanced);
            }
            if let Some(e) = event {
                if advanced == piece && predicted.is_some() {
                    self.counts.predicted += 1;
                }
                self.apply(e);
                events += 1;
            }
            remaining -= advanced;
            if remaining <= tiny {
                return Ok(());
            }
        }
    }

    /// Runs `steps` steps and returns the mean of their time averages
    /// ([`RigSim::step_average`]; the mean number of stuck nodes, counted at the step ends, is
    /// rounded down).
    pub fn run_mean(&mut self, steps: usize) -> Result<RigSample, DynamicsError> {
        let mut acc = RigSample::default();
        let k = 1.0 / steps.max(1) as f64;
        for _ in 0..steps {
            self.step()?;
            acc.accumulate(&self.step_average, k);
        }
        acc.stuck /= steps.max(1);
        acc.time = self.state.time;
        Ok(acc)
    }
}
