//! How the hub is driven (D5.22 rig mode, D5.23 free mode): commanded kinematics or applied
//! loads as functions of time, and the hub's own integration over one step.

use std::fmt;
use std::sync::Arc;

use super::ring::DiscState;
use super::{DiscLoads, DynamicsError};

/// Vertical control of the rig (D5.22).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Vertical {
    /// Position control: the hub height `X3` above the plane, m. `P` is an output.
    Height(f64),
    /// Load control: the vertical load `P` applied to the disc, N (downwards); `X3` follows from
    /// `m_d Ẍ3 = −P − ∂V/∂X3`.
    Load(f64),
}

/// What the rig commands at one instant (D5.22). The hub moves along a path of heading `χ`
/// with `χ̇ = c κ`, `Ẋ = c(cos χ, sin χ, ·)`, and the wheel plane is yawed to `β = χ − ε`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RigCommand {
    /// `c`, m/s: speed of the wheel centre (≥ 0).
    pub speed: f64,
    /// `ε`, rad: slip angle, the angle from the wheel plane to the velocity of the centre.
    pub slip_angle: f64,
    /// `κ = 1/R`, 1/m: curvature of the path; positive when the centre of the turn is on the
    /// `+x2` (axle) side, as [`OperatingPoint::path_radius`](crate::steady::OperatingPoint).
    pub path_curvature: f64,
    /// Height or load.
    pub vertical: Vertical,
    /// `M2`, N·m: driving/braking moment applied to the disc about the axle (0: free rolling).
    pub spin_torque: f64,
}

/// A rig schedule: the command at time `t` (s). Implemented for closures.
pub trait RigSchedule: Send + Sync {
    /// The command at time `time`, s.
    fn command(&self, time: f64) -> RigCommand;
}

impl<F: Fn(f64) -> RigCommand + Send + Sync> RigSchedule for F {
    fn command(&self, time: f64) -> RigCommand {
        self(time)
    }
}

/// A free-mode schedule: the loads `F1, F2, P, M2, M3` applied to the disc at time `t` (s),
/// with the paper's signs (2.8). Implemented for closures.
pub trait LoadSchedule: Send + Sync {
    /// The loads at time `time`, s.
    fn loads(&self, time: f64) -> DiscLoads;
}

impl<F: Fn(f64) -> DiscLoads + Send + Sync> LoadSchedule for F {
    fn loads(&self, time: f64) -> DiscLoads {
        self(time)
    }
}

/// How the hub is driven.
#[derive(Clone)]
pub enum HubDrive {
    /// Rig mode (D5.22): the path, heading and height (or load) are prescribed; the spin is free
    /// under the commanded `M2`.
    Rig(Arc<dyn RigSchedule>),
    /// Free mode (D5.23): all five coordinates are integrated under the applied loads.
    Free(Arc<dyn LoadSchedule>),
}

impl HubDrive {
    /// Rig mode with the same command at all times.
    pub fn constant(command: RigCommand) -> Self {
        HubDrive::Rig(Arc::new(move |_t: f64| command))
    }
}

impl fmt::Debug for HubDrive {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HubDrive::Rig(_) => f.write_str("HubDrive::Rig(..)"),
            HubDrive::Free(_) => f.write_str("HubDrive::Free(..)"),
        }
    }
}

/// Half-width of the central differences of a schedule, s.
const SCHEDULE_DT: f64 = 1e-6;

/// The integrated state of the hub's path (rig mode): heading `χ` of the path, rad.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct HubPath {
    pub heading: f64,
}

/// Which disc coordinates `[X1, X2, X3, β, θ]` the equations of motion integrate.
pub(crate) fn free_coordinates(drive: &HubDrive, time: f64) -> [bool; 5] {
    match drive {
        HubDrive::Rig(s) => {
            let load = matches!(s.command(time).vertical, Vertical::Load(_));
            [false, false, load, false, true]
        }
        HubDrive::Free(_) => [true; 5],
    }
}

/// Applied generalized forces `[f1, f2, f3, M3, M2]` (inertial axes, N and N·m) on the free
/// coordinates from the schedule at `time` (zero for prescribed ones), at yaw `yaw`.
pub(crate) fn applied(drive: &HubDrive, time: f64, yaw: f64) -> [f64; 5] {
    match drive {
        HubDrive::Rig(s) => {
            let c = s.command(time);
            let f3 = match c.vertical {
                Vertical::Load(p) => -p,
                Vertical::Height(_) => 0.0,
            };
            [0.0, 0.0, f3, 0.0, c.spin_torque]
        }
        HubDrive::Free(s) => super::ring::generalized_forces(&s.loads(time), yaw),
    }
}

/// Heading rate `χ̇ = cκ` and velocity `c(cos χ, sin χ)` of a command at heading `heading`.
fn path_rates(c: &RigCommand, heading: f64) -> (f64, [f64; 2]) {
    let (s, co) = heading.sin_cos();
    (c.speed * c.path_curvature, [c.speed * co, c.speed * s])
}

/// Advances the prescribed hub coordinates of rig mode from `t0` to `t0 + dt` by the trapezoid
/// rule on `χ̇ = cκ`, `Ẋ = c(cos χ, sin χ)` (second order), and sets `β = χ − ε`, its rate, and
/// the height (position control) at the new time. Free coordinates are left alone.
pub(crate) fn advance_prescribed(
    schedule: &dyn RigSchedule,
    path: &mut HubPath,
    disc: &mut DiscState,
    t0: f64,
    dt: f64,
) {
    let c0 = schedule.command(t0);
    let c1 = schedule.command(t0 + dt);
    let (k0, v0) = path_rates(&c0, path.heading);
    let chi1 = path.heading + 0.5 * dt * (k0 + c1.speed * c1.path_curvature);
    let (k1, v1) = path_rates(&c1, chi1);
    disc.position[0] += 0.5 * dt * (v0[0] + v1[0]);
    disc.position[1] += 0.5 * dt * (v0[1] + v1[1]);
    disc.velocity[0] = v1[0];
    disc.velocity[1] = v1[1];
    path.heading = chi1;
    set_orientation(schedule, disc, chi1, k1, t0 + dt);
}

/// Sets `β = χ − ε(t)`, `β̇ = cκ − ε̇`, and, under position control, `X3` and `Ẋ3`.
pub(crate) fn set_orientation(
    schedule: &dyn RigSchedule,
    disc: &mut DiscState,
    heading: f64,
    heading_rate: f64,
    time: f64,
) {
    let c = schedule.command(time);
    let before = (time - SCHEDULE_DT).max(0.0);
    let (a, b) = (
        schedule.command(time + SCHEDULE_DT),
        schedule.command(before),
    );
    let span = time + SCHEDULE_DT - before;
    let d = |f: &dyn Fn(&RigCommand) -> f64| (f(&a) - f(&b)) / span;
    disc.yaw = heading - c.slip_angle;
    disc.yaw_rate = heading_rate - d(&|c| c.slip_angle);
    if let Vertical::Height(x3) = c.vertical {
        disc.position[2] = x3;
        disc.velocity[2] = d(&|c| match c.vertical {
            Vertical::Height(z) => z,
            Vertical::Load(_) => 0.0,
        });
    }
}

/// Prescribed accelerations `[Ẍ1, Ẍ2, Ẍ3, β̈]` of rig mode at `time` and heading `heading`, by
/// central differences of the schedule over one step `dt` (s), for the inertial part of the
/// reported loads (D5.17). Over a step the difference is the step-averaged acceleration, so a
/// kink of a piecewise-linear schedule (a jump of the rate) gives the impulse spread over one
/// step rather than a spike that depends on the difference width.
pub(crate) fn prescribed_accelerations(
    schedule: &dyn RigSchedule,
    heading: f64,
    time: f64,
    dt: f64,
) -> [f64; 4] {
    let e = 0.5 * dt.max(SCHEDULE_DT);
    let (t0, t1) = ((time - e).max(0.0), time + e);
    let span = t1 - t0;
    let (a, b, m) = (
        schedule.command(t0),
        schedule.command(t1),
        schedule.command(time),
    );
    let speed_rate = (b.speed - a.speed) / span;
    let heading_rate = m.speed * m.path_curvature;
    let heading_acc = (b.speed * b.path_curvature - a.speed * a.path_curvature) / span;
    let (s, c) = heading.sin_cos();
    let ax = speed_rate * c - m.speed * heading_rate * s;
    let ay = speed_rate * s + m.speed * heading_rate * c;
    let height = |c: &RigCommand| match c.vertical {
        Vertical::Height(z) => Some(z),
        Vertical::Load(_) => None,
    };
    let second = |fa: f64, fm: f64, fb: f64| {
        let (h0, h1) = (time - t0, t1 - time);
        2.0 * (h0 * fb - span * fm + h1 * fa) / (h0 * h1 * span)
    };
    let az = match (height(&a), height(&m), height(&b)) {
        (Some(za), Some(zm), Some(zb)) if t0 < time => second(za, zm, zb),
        _ => 0.0,
    };
    let eps_acc = if t0 < time {
        second(a.slip_angle, m.slip_angle, b.slip_angle)
    } else {
        0.0
    };
    [ax, ay, az, heading_acc - eps_acc]
}

/// Checks a command's numbers: [`DynamicsError::InvalidInput`] naming the first invalid field.
pub(crate) fn check_command(c: &RigCommand) -> Result<(), DynamicsError> {
    let bad = |field, value, unit, range| {
        Err(DynamicsError::InvalidInput {
            field,
            value,
            unit,
            range,
        })
    };
    if !(c.speed.is_finite() && c.speed >= 0.0) {
        return bad("speed", c.speed, "m/s", "finite, ≥ 0");
    }
    if !(c.slip_angle.is_finite() && c.slip_angle.abs() < std::f64::consts::FRAC_PI_2) {
        return bad("slip_angle", c.slip_angle, "rad", "|ε| < π/2");
    }
    if !c.path_curvature.is_finite() {
        return bad("path_curvature", c.path_curvature, "1/m", "finite");
    }
    if !c.spin_torque.is_finite() {
        return bad("spin_torque", c.spin_torque, "N·m", "finite");
    }
    match c.vertical {
        Vertical::Height(z) if !(z.is_finite() && z > 0.0) => bad("height", z, "m", "finite, > 0"),
        Vertical::Load(p) if !p.is_finite() => bad("load", p, "N", "finite"),
        _ => Ok(()),
    }
}
