//! The inputs of a scenario as functions of time, and the schedule of one run.

use std::f64::consts::TAU;
use std::fmt;

use serde::Deserialize;

use crate::dynamics::hub::{LoadSchedule, RigCommand, RigSchedule, Vertical};
use crate::dynamics::DiscLoads;

/// How the hub is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Rig mode (D5.22): path, slip angle and height or load prescribed; free spin under `M2`.
    Rig,
    /// Free mode (D5.23): all disc coordinates integrated under applied loads.
    Free,
}

impl fmt::Display for Mode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Mode::Rig => "rig",
            Mode::Free => "free",
        })
    }
}

/// One input as a function of time, in SI units (radians for angles).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Channel {
    /// The same value at all times.
    Constant(f64),
    /// Piecewise linear between `[t (s), value]` breakpoints (times non-decreasing; a repeated
    /// time is a jump), held constant outside them.
    Table(Vec<[f64; 2]>),
}

impl Channel {
    /// The value at time `t` (s); NaN for a table without breakpoints (which a parsed scenario
    /// never has).
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Channel::Constant(v) => *v,
            Channel::Table(points) => {
                let Some(first) = points.first() else {
                    return f64::NAN;
                };
                // Index of the first breakpoint later than t: right-continuous at jumps.
                let k = points.partition_point(|p| p[0] <= t);
                if k == 0 {
                    return first[1];
                }
                if k == points.len() {
                    return points[k - 1][1];
                }
                let ([t0, v0], [t1, v1]) = (points[k - 1], points[k]);
                v0 + (v1 - v0) * (t - t0) / (t1 - t0)
            }
        }
    }

    /// The largest value the channel takes.
    pub fn max(&self) -> f64 {
        match self {
            Channel::Constant(v) => *v,
            Channel::Table(points) => points.iter().map(|p| p[1]).fold(f64::MIN, f64::max),
        }
    }

    /// The largest absolute value the channel takes.
    pub fn max_abs(&self) -> f64 {
        match self {
            Channel::Constant(v) => v.abs(),
            Channel::Table(points) => points.iter().map(|p| p[1].abs()).fold(0.0, f64::max),
        }
    }

    /// Whether the channel is the same at all times.
    pub fn is_constant(&self) -> bool {
        match self {
            Channel::Constant(_) => true,
            Channel::Table(points) => points.iter().all(|p| p[1] == points[0][1]),
        }
    }

    pub(super) fn scaled(self, k: f64) -> Channel {
        match self {
            Channel::Constant(v) => Channel::Constant(k * v),
            Channel::Table(points) => {
                Channel::Table(points.into_iter().map(|[t, v]| [t, k * v]).collect())
            }
        }
    }
}

/// A sinusoidal slip angle `ε = A sin(2π f t)`, one run per frequency.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SineSteer {
    /// `A`, rad.
    pub amplitude: f64,
    /// The frequencies `f`, Hz, one run each.
    pub frequencies: Vec<f64>,
    /// The path wavelengths `λ = c/f`, m, when the file gave wavelengths.
    pub wavelengths: Option<Vec<f64>>,
}

impl SineSteer {
    /// `A sin(2π f t)` at the first frequency, rad (NaN without frequencies, which a parsed
    /// scenario never has).
    pub fn value(&self, t: f64) -> f64 {
        self.frequencies
            .first()
            .map_or(f64::NAN, |f| self.amplitude * (TAU * f * t).sin())
    }
}

/// The slip-angle input of the rig.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SlipAngleInput {
    /// A constant or a table, rad.
    Channel(Channel),
    /// A sine at a list of frequencies.
    Sine(SineSteer),
}

impl SlipAngleInput {
    /// The slip angle at time `t` (s), rad; for a sine, that of the first frequency.
    pub fn value(&self, t: f64) -> f64 {
        match self {
            SlipAngleInput::Channel(c) => c.value(t),
            SlipAngleInput::Sine(s) => s.value(t),
        }
    }
}

/// Vertical control of the rig.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum VerticalInput {
    /// Position control: the hub height `X3`, m.
    Height(Channel),
    /// Load control: the vertical load `P` applied to the disc, N.
    Load(Channel),
}

/// The inputs of rig mode (D5.22).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RigInputs {
    /// `c`, m/s.
    pub speed: Channel,
    /// `ε`, rad.
    pub slip_angle: SlipAngleInput,
    /// `κ`, 1/m (positive: centre of the turn on the `+x2` side).
    pub path_curvature: Channel,
    /// Height or load.
    pub vertical: VerticalInput,
    /// `M2`, N·m.
    pub spin_torque: Channel,
}

/// The inputs of free mode (D5.23): initial motion and applied loads (2.8).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FreeInputs {
    /// `c` at `t = 0`, m/s.
    pub initial_speed: f64,
    /// `ε` at `t = 0`, rad.
    pub initial_slip_angle: f64,
    /// `F1`, N.
    pub longitudinal_force: Channel,
    /// `F2`, N.
    pub lateral_force: Channel,
    /// `P`, N.
    pub load: Channel,
    /// `M2`, N·m.
    pub spin_torque: Channel,
    /// `M3`, N·m.
    pub yaw_moment: Channel,
}

impl FreeInputs {
    /// The applied loads at time `t` (s).
    pub fn loads(&self, t: f64) -> DiscLoads {
        DiscLoads {
            f1: self.longitudinal_force.value(t),
            f2: self.lateral_force.value(t),
            p: self.load.value(t),
            m2: self.spin_torque.value(t),
            m3: self.yaw_moment.value(t),
        }
    }
}

/// The inputs of a scenario.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Inputs {
    /// Rig mode.
    Rig(RigInputs),
    /// Free mode.
    Free(FreeInputs),
}

// ---------------------------------------------------------------------------------------------
// Schedules of one run.

/// The rig command of one run (a sine resolved to one frequency).
#[derive(Debug, Clone)]
pub(super) struct RunRig {
    pub(super) inputs: RigInputs,
    /// `(A, f)` of a sine; `None` when the slip angle is a channel.
    pub(super) sine: Option<(f64, f64)>,
}

impl RunRig {
    pub(super) fn slip_angle(&self, t: f64) -> f64 {
        match self.sine {
            Some((a, f)) => a * (TAU * f * t).sin(),
            None => self.inputs.slip_angle.value(t),
        }
    }
}

impl RigSchedule for RunRig {
    fn command(&self, t: f64) -> RigCommand {
        let i = &self.inputs;
        RigCommand {
            speed: i.speed.value(t),
            slip_angle: self.slip_angle(t),
            path_curvature: i.path_curvature.value(t),
            vertical: match &i.vertical {
                VerticalInput::Height(z) => Vertical::Height(z.value(t)),
                VerticalInput::Load(p) => Vertical::Load(p.value(t)),
            },
            spin_torque: i.spin_torque.value(t),
        }
    }
}

impl LoadSchedule for FreeInputs {
    fn loads(&self, t: f64) -> DiscLoads {
        FreeInputs::loads(self, t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::scenario::{tests::GOOD, Scenario};

    #[test]
    fn schedules_are_piecewise_linear_and_held() {
        let c = Channel::Table(vec![[0.1, 1.0], [0.3, 3.0], [0.3, -1.0], [0.5, 0.0]]);
        assert_eq!(c.value(-1.0), 1.0);
        assert_eq!(c.value(0.1), 1.0);
        assert!((c.value(0.2) - 2.0).abs() < 1e-15);
        assert!((c.value(0.3 - 1e-9) - 3.0).abs() < 1e-7);
        assert_eq!(c.value(0.3), -1.0);
        assert!((c.value(0.4) + 0.5).abs() < 1e-15);
        assert_eq!(c.value(0.5), 0.0);
        assert_eq!(c.value(9.0), 0.0);
        assert_eq!((c.max(), c.max_abs(), c.is_constant()), (3.0, 3.0, false));
        let single = Channel::Table(vec![[1.0, 7.0]]);
        assert_eq!((single.value(0.0), single.value(2.0)), (7.0, 7.0));
        assert!(single.is_constant());
        // Degrees to radians on the slip angle.
        let s = Scenario::from_toml_str(GOOD, "t.toml").unwrap();
        let eps = &s.rig().unwrap().slip_angle;
        assert!((eps.value(0.05) - 1f64.to_radians()).abs() < 1e-15);
        assert!((eps.value(0.2) + 1f64.to_radians()).abs() < 1e-15);
    }
}
