//! Stage 2 of a scenario file: the values, their valid ranges and the rules between keys
//! (one vertical control, one path, a sine that covers two periods), into a [`Scenario`].

use std::f64::consts::PI;

use super::file::{
    expectation, OneOrMany, RawChannel, RawChannelMap, RawFree, RawRig, RawScenario,
};
use super::inputs::{
    Channel, FreeInputs, Inputs, Mode, RigInputs, SineSteer, SlipAngleInput, VerticalInput,
};
use super::{Scenario, ScenarioError, DEFAULT_DAMPING, DEFAULT_NODES, MAX_NODES, MAX_RUNS};
use crate::toml_file::{self, TomlFileError};

/// Whether `nodes` is a valid number of tread nodes (the file's `numerics.nodes`, the option).
pub(super) fn valid_nodes(nodes: usize) -> bool {
    (8..=MAX_NODES).contains(&nodes) && nodes % 2 == 0
}

/// The valid range of [`valid_nodes`].
pub(super) fn nodes_range() -> String {
    format!("even, 8 ≤ nodes ≤ {MAX_NODES}")
}

/// Whether a run of `duration` (s) holds the 2 periods of the lowest drive frequency `f_min`
/// (Hz) that the response fit needs, up to round-off (a duration of exactly 2/f_min, or
/// 2λ/c for wavelengths, may give `duration · f_min` a little below 2).
pub(super) fn covers_two_periods(duration: f64, f_min: f64) -> bool {
    duration * f_min >= 2.0 - 1e-12
}

/// The valid range of [`covers_two_periods`].
pub(super) fn two_periods_range(f_min: f64) -> String {
    format!(
        "≥ 2 periods of the lowest drive frequency, {} s (the response is fitted over whole periods of the last half of each run)",
        2.0 / f_min
    )
}

/// What a channel may hold.
#[derive(Clone, Copy)]
struct ChannelSpec {
    unit: &'static str,
    range: &'static str,
    ok: fn(f64) -> bool,
}

const SPEED: ChannelSpec = ChannelSpec {
    unit: "m/s",
    range: "finite, ≥ 0 m/s",
    ok: |v| v >= 0.0,
};
const SLIP_DEG: ChannelSpec = ChannelSpec {
    unit: "degrees",
    range: "finite, -90 < ε < 90 degrees",
    ok: |v| v.abs() < 90.0,
};
const LOAD: ChannelSpec = ChannelSpec {
    unit: "N",
    range: "finite, ≥ 0 N (and > 0 at t = 0)",
    ok: |v| v >= 0.0,
};
const HEIGHT: ChannelSpec = ChannelSpec {
    unit: "m",
    range: "finite, > 0 m (and below the tread radius at t = 0)",
    ok: |v| v > 0.0,
};
const FINITE_N: ChannelSpec = ChannelSpec {
    unit: "N",
    range: "finite",
    ok: |_| true,
};
const FINITE_NM: ChannelSpec = ChannelSpec {
    unit: "N·m",
    range: "finite",
    ok: |_| true,
};
const CURVATURE: ChannelSpec = ChannelSpec {
    unit: "1/m",
    range: "finite",
    ok: |_| true,
};

/// Checks the values of a scenario, with errors naming their keys.
pub(super) type Checker<'a> = toml_file::Checker<'a, ScenarioError>;

impl Checker<'_> {
    /// Fails unless the load `channel` at `key` is > 0 at t = 0.
    fn positive_at_start(&self, key: &str, channel: &Channel) -> Result<(), ScenarioError> {
        let p = channel.value(0.0);
        if p <= 0.0 {
            return Err(self.out_of_range(
                key,
                p,
                "N",
                "> 0 N at t = 0 (the initial steady state needs contact)",
            ));
        }
        Ok(())
    }

    fn inconsistent(&self, key: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError::Inconsistent {
            location: self.location(key),
            key: key.to_string(),
            message: message.into(),
        }
    }

    /// A constant or table channel (a sine is rejected).
    fn channel(
        &self,
        key: &str,
        raw: RawChannel,
        spec: ChannelSpec,
    ) -> Result<Channel, ScenarioError> {
        match raw {
            RawChannel::Number(v) => {
                self.check(key, v, spec.unit, spec.range, spec.ok)?;
                Ok(Channel::Constant(v))
            }
            RawChannel::Map(m) => {
                let sine = m.amplitude_deg.is_some()
                    || m.frequency_hz.is_some()
                    || m.wavelength_m.is_some();
                if sine {
                    return Err(self.inconsistent(
                        key,
                        "a sine (amplitude_deg, frequency_hz, wavelength_m) is only allowed for rig.slip_angle_deg; give a number or { table = [[t, value], ...] }",
                    ));
                }
                let Some(points) = m.table else {
                    return Err(
                        self.inconsistent(key, "an inline table needs `table = [[t, value], ...]`")
                    );
                };
                self.table(key, points, spec)
            }
        }
    }

    fn table(
        &self,
        key: &str,
        rows: Vec<Vec<f64>>,
        spec: ChannelSpec,
    ) -> Result<Channel, ScenarioError> {
        let tkey = format!("{key}.table");
        if rows.is_empty() {
            return Err(
                self.inconsistent(&tkey, "the table needs at least one breakpoint [t, value]")
            );
        }
        if let Some((i, row)) = rows.iter().enumerate().find(|(_, r)| r.len() != 2) {
            return Err(self.inconsistent(
                &tkey,
                format!(
                    "breakpoint {i} has {} numbers; each breakpoint is a pair [t (s), value]",
                    row.len()
                ),
            ));
        }
        let points: Vec<[f64; 2]> = rows.iter().map(|r| [r[0], r[1]]).collect();
        for (i, [t, v]) in points.iter().enumerate() {
            let k = format!("{tkey}[{i}]");
            self.check(&format!("{k}.time"), *t, "s", "finite", |_| true)?;
            self.check(&format!("{k}.value"), *v, spec.unit, spec.range, spec.ok)?;
            if i > 0 && *t < points[i - 1][0] {
                return Err(self.inconsistent(
                    &tkey,
                    format!(
                        "breakpoint {i} has time {t} s, before the previous one ({} s): times must not decrease",
                        points[i - 1][0]
                    ),
                ));
            }
            if i > 1 && *t == points[i - 1][0] && *t == points[i - 2][0] {
                return Err(self.inconsistent(
                    &tkey,
                    format!("three breakpoints at the same time {t} s: a jump needs exactly two"),
                ));
            }
        }
        Ok(Channel::Table(points))
    }

    pub(super) fn validate(&self, raw: RawScenario) -> Result<Scenario, ScenarioError> {
        let duration = self.check("duration", raw.duration, "s", "finite, > 0 s", |v| v > 0.0)?;
        let positive_s = |key: &str, v: Option<f64>| -> Result<Option<f64>, ScenarioError> {
            v.map(|v| self.check(key, v, "s", "finite, > 0 s", |v| v > 0.0))
                .transpose()
        };
        let output_interval = positive_s("output_interval", raw.output_interval)?;
        let snapshot_interval = positive_s("snapshot_interval", raw.snapshot_interval)?;
        let (mut nodes, mut dt, mut damping) = (DEFAULT_NODES, None, DEFAULT_DAMPING);
        let mut nodes_given = false;
        if let Some(n) = raw.numerics {
            if let Some(k) = n.nodes {
                if !usize::try_from(k).is_ok_and(valid_nodes) {
                    return Err(self.out_of_range("numerics.nodes", k as f64, "", nodes_range()));
                }
                nodes = k as usize;
                nodes_given = true;
            }
            dt = positive_s("numerics.dt", n.dt)?;
            if let Some(c) = n.damping {
                damping = self.check(
                    "numerics.damping",
                    c,
                    "N·s/(m·rad)",
                    "finite, ≥ 0 N·s/(m·rad)",
                    |v| v >= 0.0,
                )?;
            }
        }
        let mode = raw.mode.unwrap_or(Mode::Rig);
        let inputs = match (mode, raw.rig, raw.free) {
            (Mode::Rig, Some(rig), None) => Inputs::Rig(self.rig(rig, duration)?),
            (Mode::Free, None, Some(free)) => Inputs::Free(self.free(free)?),
            (Mode::Rig, _, Some(_)) => {
                return Err(self.inconsistent(
                    "free",
                    "a [free] table needs mode = \"free\" (the mode is \"rig\"); give one of [rig] or [free]",
                ))
            }
            (Mode::Free, Some(_), _) => {
                return Err(self.inconsistent(
                    "rig",
                    "a [rig] table needs mode = \"rig\" (the mode is \"free\"); give one of [rig] or [free]",
                ))
            }
            (Mode::Rig, None, None) => {
                return Err(TomlFileError::MissingKey {
                    location: self.location("mode"),
                    key: "rig".into(),
                    expected: expectation("rig").into(),
                }
                .into())
            }
            (Mode::Free, None, None) => {
                return Err(TomlFileError::MissingKey {
                    location: self.location("mode"),
                    key: "free".into(),
                    expected: expectation("free").into(),
                }
                .into())
            }
        };
        let name = raw
            .name
            .unwrap_or_else(|| toml_file::default_name(self.origin));
        Ok(Scenario {
            name,
            description: raw.description.unwrap_or_default(),
            duration,
            output_interval,
            snapshot_interval,
            nodes,
            dt,
            damping,
            inputs,
            nodes_given,
            origin: self.origin.to_string(),
            lines: [
                "numerics.dt",
                "rig.height",
                "rig.slip_angle_deg.frequency_hz",
                "rig.slip_angle_deg.wavelength_m",
            ]
            .map(|k| (k, (self.line)(k)))
            .to_vec(),
        })
    }

    fn rig(&self, raw: RawRig, duration: f64) -> Result<RigInputs, ScenarioError> {
        let speed = self.channel("rig.speed", raw.speed, SPEED)?;
        let path_curvature = match (raw.path_curvature, raw.path_radius) {
            (Some(_), Some(_)) => {
                return Err(self.inconsistent(
                    "rig.path_radius",
                    "give either path_curvature (1/m) or path_radius (m), not both",
                ))
            }
            (Some(k), None) => self.channel("rig.path_curvature", k, CURVATURE)?,
            (None, Some(r)) => {
                let r = self.check("rig.path_radius", r, "m", "finite, ≠ 0 m", |v| v != 0.0)?;
                Channel::Constant(1.0 / r)
            }
            (None, None) => Channel::Constant(0.0),
        };
        let vertical =
            match (raw.load, raw.height) {
                (Some(_), Some(_)) => return Err(self.inconsistent(
                    "rig.height",
                    "give either load (N, load control) or height (m, position control), not both",
                )),
                (Some(p), None) => {
                    let p = self.channel("rig.load", p, LOAD)?;
                    self.positive_at_start("rig.load", &p)?;
                    VerticalInput::Load(p)
                }
                (None, Some(z)) => VerticalInput::Height(self.channel("rig.height", z, HEIGHT)?),
                (None, None) => {
                    return Err(TomlFileError::MissingKey {
                        location: self.location("rig"),
                        key: "rig.load".into(),
                        expected: "load (N, load control) or height (m, position control)".into(),
                    }
                    .into())
                }
            };
        let spin_torque = match raw.spin_torque {
            Some(m) => self.channel("rig.spin_torque", m, FINITE_NM)?,
            None => Channel::Constant(0.0),
        };
        let key = "rig.slip_angle_deg";
        let slip_angle = match raw.slip_angle_deg {
            None => SlipAngleInput::Channel(Channel::Constant(0.0)),
            Some(RawChannel::Map(m)) if m.amplitude_deg.is_some() => {
                self.sine(key, m, &speed, duration)?
            }
            Some(RawChannel::Map(m)) if m.frequency_hz.is_some() || m.wavelength_m.is_some() => {
                return Err(self.inconsistent(
                    key,
                    "a sine needs amplitude_deg (degrees) and one of frequency_hz or wavelength_m",
                ))
            }
            Some(raw) => {
                SlipAngleInput::Channel(self.channel(key, raw, SLIP_DEG)?.scaled(PI / 180.0))
            }
        };
        if path_curvature.value(0.0) != 0.0 && slip_angle.value(0.0) != 0.0 {
            return Err(self.inconsistent(
                key,
                format!(
                    "ε(0) = {}° on a curved path (κ(0) = {} 1/m): the initial steady state on a circle (section 4) has no slip angle; start straight or at ε(0) = 0",
                    slip_angle.value(0.0).to_degrees(),
                    path_curvature.value(0.0)
                ),
            ));
        }
        Ok(RigInputs {
            speed,
            slip_angle,
            path_curvature,
            vertical,
            spin_torque,
        })
    }

    fn sine(
        &self,
        key: &str,
        m: RawChannelMap,
        speed: &Channel,
        duration: f64,
    ) -> Result<SlipAngleInput, ScenarioError> {
        if m.table.is_some() {
            return Err(self.inconsistent(
                key,
                "give either a table or a sine (amplitude_deg with frequency_hz or wavelength_m), not both",
            ));
        }
        let a = self.check(
            &format!("{key}.amplitude_deg"),
            m.amplitude_deg.unwrap_or(f64::NAN),
            "degrees",
            "finite, 0 < |A| < 90 degrees",
            |v| v != 0.0 && v.abs() < 90.0,
        )?;
        let list = |name: &str, v: OneOrMany, unit: &'static str| {
            let k = format!("{key}.{name}");
            if v.0.is_empty() {
                return Err(self.inconsistent(&k, "the list is empty"));
            }
            if v.0.len() > MAX_RUNS {
                return Err(self.inconsistent(
                    &k,
                    format!("{} entries; at most {MAX_RUNS} runs", v.0.len()),
                ));
            }
            for (i, x) in v.0.iter().enumerate() {
                self.check(
                    &format!("{k}[{i}]"),
                    *x,
                    unit,
                    format!("finite, > 0 {unit}"),
                    |x| x > 0.0,
                )?;
            }
            Ok(v.0)
        };
        let (frequencies, wavelengths) = match (m.frequency_hz, m.wavelength_m) {
            (Some(f), None) => (list("frequency_hz", f, "Hz")?, None),
            (None, Some(l)) => {
                let l = list("wavelength_m", l, "m")?;
                let c = speed.value(0.0);
                if !speed.is_constant() || c <= 0.0 {
                    return Err(self.inconsistent(
                        &format!("{key}.wavelength_m"),
                        format!("a path wavelength needs a constant speed > 0 (rig.speed is {}); give frequency_hz instead", if speed.is_constant() { format!("{c} m/s") } else { "a table".to_string() }),
                    ));
                }
                (l.iter().map(|l| c / l).collect(), Some(l))
            }
            _ => {
                return Err(self.inconsistent(
                    key,
                    "a sine needs exactly one of frequency_hz (Hz) or wavelength_m (m)",
                ))
            }
        };
        let f_min = frequencies.iter().copied().fold(f64::INFINITY, f64::min);
        if !covers_two_periods(duration, f_min) {
            return Err(self.out_of_range("duration", duration, "s", two_periods_range(f_min)));
        }
        Ok(SlipAngleInput::Sine(SineSteer {
            amplitude: a.to_radians(),
            frequencies,
            wavelengths,
        }))
    }

    fn free(&self, raw: RawFree) -> Result<FreeInputs, ScenarioError> {
        let initial_speed = self.check(
            "free.initial_speed",
            raw.initial_speed,
            "m/s",
            "finite, ≥ 0 m/s",
            |v| v >= 0.0,
        )?;
        let initial_slip_angle = self
            .check(
                "free.initial_slip_angle_deg",
                raw.initial_slip_angle_deg.unwrap_or(0.0),
                "degrees",
                SLIP_DEG.range,
                SLIP_DEG.ok,
            )?
            .to_radians();
        let load = self.channel("free.load", raw.load, FINITE_N)?;
        self.positive_at_start("free.load", &load)?;
        let opt = |key: &str, c: Option<RawChannel>, spec| match c {
            Some(c) => self.channel(key, c, spec),
            None => Ok(Channel::Constant(0.0)),
        };
        Ok(FreeInputs {
            initial_speed,
            initial_slip_angle,
            longitudinal_force: opt("free.longitudinal_force", raw.longitudinal_force, FINITE_N)?,
            lateral_force: opt("free.lateral_force", raw.lateral_force, FINITE_N)?,
            load,
            spin_torque: opt("free.spin_torque", raw.spin_torque, FINITE_NM)?,
            yaw_moment: opt("free.yaw_moment", raw.yaw_moment, FINITE_NM)?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::scenario::tests::{assert_has, error_of};

    #[test]
    fn free_mode_parses() {
        let text = "mode = \"free\"\nduration = 0.2\n[free]\ninitial_speed = 10\nload = 300\nyaw_moment = { table = [[0, 0], [0.1, 2]] }\n";
        let s = Scenario::from_toml_str(text, "f.toml").unwrap();
        let f = s.free().unwrap();
        assert_eq!(s.mode(), Mode::Free);
        assert_eq!(f.initial_speed, 10.0);
        let l = f.loads(0.05);
        assert_eq!((l.p, l.f1, l.f2, l.m2), (300.0, 0.0, 0.0, 0.0));
        assert!((l.m3 - 1.0).abs() < 1e-15);
    }
    #[test]
    fn values_out_of_range_name_key_value_and_range() {
        let cases: [(&str, &[&str]); 12] = [
            ("duration = -1\n[rig]\nspeed = 2\nload = 300\n", &["s.toml:1", "`duration` = -1 s", "> 0 s"]),
            ("duration = nan\n[rig]\nspeed = 2\nload = 300\n", &["`duration` = NaN s"]),
            ("duration = 1\n[numerics]\nnodes = 63\n[rig]\nspeed = 2\nload = 300\n", &["s.toml:3", "`numerics.nodes` = 63", "even, 8 ≤ nodes"]),
            ("duration = 1\n[numerics]\ndamping = -1\n[rig]\nspeed = 2\nload = 300\n", &["s.toml:3", "`numerics.damping` = -1 N·s/(m·rad)", "≥ 0"]),
            ("duration = 1\n[rig]\nspeed = -2\nload = 300\n", &["s.toml:3", "`rig.speed` = -2 m/s", "≥ 0 m/s"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = 95\n", &["s.toml:5", "`rig.slip_angle_deg` = 95 degrees", "-90 < ε < 90"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = { table = [[0, 300], [1, -5]] }\n", &["s.toml:4", "`rig.load.table[1].value` = -5 N", "≥ 0 N"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = 0\n", &["s.toml:4", "`rig.load` = 0 N", "> 0 N at t = 0"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = { table = [[0.5, 300], [0.1, 200]] }\n", &["s.toml:4", "rig.load.table", "times must not decrease"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = 300\nspin_torque = { amplitude_deg = 1, frequency_hz = 2 }\n", &["s.toml:5", "rig.spin_torque", "only allowed for rig.slip_angle_deg"]),
            ("duration = 1\n[rig]\nspeed = { table = [[0, 1], [1, 2]] }\nload = 300\nslip_angle_deg = { amplitude_deg = 1, wavelength_m = 2 }\n", &["rig.slip_angle_deg.wavelength_m", "constant speed"]),
            ("duration = 1\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1, frequency_hz = 1 }\n", &["s.toml:1", "`duration` = 1 s", "≥ 2 periods", "2 s"]),
        ];
        for (text, parts) in cases {
            assert_has(&error_of(text), parts);
        }
        assert_has(
            &error_of("duration = 1\n[rig]\nspeed = 2\nload = 300\npath_curvature = 0.02\nslip_angle_deg = 1\n"),
            &["rig.slip_angle_deg", "no slip angle"],
        );
        assert_has(
            &error_of("duration = 1\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1 }\n"),
            &["exactly one of frequency_hz"],
        );
        assert_has(
            &error_of("duration = 4\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1, frequency_hz = [1, 0] }\n"),
            &["s.toml:5", "`rig.slip_angle_deg.frequency_hz[1]` = 0 Hz", "> 0 Hz"],
        );
    }

    #[test]
    fn a_sine_needs_an_amplitude() {
        assert_has(
            &error_of("duration = 4\n[rig]\nspeed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 0, frequency_hz = 1 }\n"),
            &["s.toml:5", "`rig.slip_angle_deg.amplitude_deg` = 0 degrees", "0 < |A| < 90"],
        );
    }
}
