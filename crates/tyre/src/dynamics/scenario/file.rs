//! Stage 1 of a scenario file: the file as serde sees it, and what each key holds (for the
//! messages of missing keys and wrong types).

use std::fmt;

use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::Deserialize;

use super::inputs::Mode;
use crate::toml_file::{FileKind, Format};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawScenario {
    pub(super) name: Option<String>,
    pub(super) description: Option<String>,
    pub(super) mode: Option<Mode>,
    pub(super) duration: f64,
    pub(super) output_interval: Option<f64>,
    pub(super) snapshot_interval: Option<f64>,
    pub(super) numerics: Option<RawNumerics>,
    pub(super) rig: Option<RawRig>,
    pub(super) free: Option<RawFree>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawNumerics {
    pub(super) nodes: Option<i64>,
    pub(super) dt: Option<f64>,
    pub(super) damping: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRig {
    pub(super) speed: RawChannel,
    pub(super) slip_angle_deg: Option<RawChannel>,
    pub(super) path_curvature: Option<RawChannel>,
    pub(super) path_radius: Option<f64>,
    pub(super) load: Option<RawChannel>,
    pub(super) height: Option<RawChannel>,
    pub(super) spin_torque: Option<RawChannel>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawFree {
    pub(super) initial_speed: f64,
    pub(super) initial_slip_angle_deg: Option<f64>,
    pub(super) load: RawChannel,
    pub(super) longitudinal_force: Option<RawChannel>,
    pub(super) lateral_force: Option<RawChannel>,
    pub(super) spin_torque: Option<RawChannel>,
    pub(super) yaw_moment: Option<RawChannel>,
}

/// A channel as written: a number or an inline table.
#[derive(Debug)]
pub(super) enum RawChannel {
    Number(f64),
    Map(RawChannelMap),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawChannelMap {
    pub(super) table: Option<Vec<Vec<f64>>>,
    pub(super) amplitude_deg: Option<f64>,
    pub(super) frequency_hz: Option<OneOrMany>,
    pub(super) wavelength_m: Option<OneOrMany>,
}

const CHANNEL_EXPECTED: &str = "a number, or an inline table { table = [[t, value], ...] } (or, for slip_angle_deg, { amplitude_deg = A, frequency_hz = F } or { amplitude_deg = A, wavelength_m = L })";

impl<'de> Deserialize<'de> for RawChannel {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawChannel;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(CHANNEL_EXPECTED)
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<RawChannel, E> {
                Ok(RawChannel::Number(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<RawChannel, E> {
                Ok(RawChannel::Number(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<RawChannel, E> {
                Ok(RawChannel::Number(v as f64))
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<RawChannel, A::Error> {
                RawChannelMap::deserialize(de::value::MapAccessDeserializer::new(map))
                    .map(RawChannel::Map)
            }
        }
        d.deserialize_any(V)
    }
}

/// A number or an array of numbers.
#[derive(Debug)]
pub(super) struct OneOrMany(pub(super) Vec<f64>);

impl<'de> Deserialize<'de> for OneOrMany {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = OneOrMany;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number or an array of numbers")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<OneOrMany, E> {
                Ok(OneOrMany(vec![v]))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<OneOrMany, E> {
                Ok(OneOrMany(vec![v as f64]))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<OneOrMany, E> {
                Ok(OneOrMany(vec![v as f64]))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<OneOrMany, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = seq.next_element::<f64>()? {
                    v.push(x);
                }
                Ok(OneOrMany(v))
            }
        }
        d.deserialize_any(V)
    }
}

/// What each key holds (for missing-key and wrong-type messages).
pub(super) fn expectation(key: &str) -> &'static str {
    let leaf = key.rsplit('.').next().unwrap_or(key);
    match key {
        "name" | "description" => "a string (optional)",
        "mode" => "\"rig\" or \"free\" (optional, default \"rig\")",
        "duration" => "a number, s, > 0",
        "output_interval" | "snapshot_interval" => "a number, s, > 0 (optional)",
        "numerics" => "an optional table [numerics] with nodes, dt (s), damping (N·s/(m·rad))",
        "numerics.nodes" => "a whole number, even, ≥ 8",
        "numerics.dt" => "a number, s, > 0",
        "numerics.damping" => "a number, N·s/(m·rad), ≥ 0",
        "rig" => "a table [rig] with speed (m/s) and load (N) or height (m)",
        "free" => "a table [free] with initial_speed (m/s) and load (N)",
        "rig.path_radius" => "a number, m, ≠ 0 (constant)",
        "free.initial_speed" => "a number, m/s, ≥ 0",
        "free.initial_slip_angle_deg" => "a number, degrees, |ε| < 90",
        _ if leaf == "table" => "an array of [t, value] pairs of numbers (t in s)",
        _ if leaf == "amplitude_deg" => "a number, degrees",
        _ if leaf == "frequency_hz" || leaf == "wavelength_m" => "a number or an array of numbers",
        _ => CHANNEL_EXPECTED,
    }
}

/// Stage 1 of a scenario file: serde messages of a value of the wrong type or shape, what
/// each key holds.
pub(super) const FORMAT: Format = Format {
    kind: FileKind::Scenario,
    wrong_type: &[
        "invalid type",
        "invalid value",
        "invalid length",
        "unknown variant",
    ],
    expectation,
};

#[cfg(test)]
mod tests {
    use crate::dynamics::scenario::tests::{assert_has, error_of};

    #[test]
    fn syntax_and_structure_errors_name_the_line_and_key() {
        assert_has(
            &error_of("duration = 0.3\n[rig\nspeed = 2\n"),
            &["s.toml:2", "TOML syntax error"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = 2\nload = 300\nslip = 1\n"),
            &["s.toml:5", "unknown key `rig.slip`", "slip_angle_deg"],
        );
        assert_has(
            &error_of("duration = 0.3\nspeed = 2\n"),
            &["s.toml:2", "unknown key `speed`"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nload = 300\n"),
            &["missing key `rig.speed`"],
        );
        assert_has(
            &error_of("[rig]\nspeed = 2\nload = 300\n"),
            &["missing key `duration`"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = 2\n"),
            &["missing key `rig.load`", "height"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = \"fast\"\nload = 300\n"),
            &[
                "s.toml:3",
                "`rig.speed` has the wrong type",
                "a number, or an inline table",
            ],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = { tabel = [[0, 1]] }\nload = 300\n"),
            &["s.toml:3", "unknown key", "tabel", "table"],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = { table = [[0, 1, 2]] }\nload = 300\n"),
            &[
                "s.toml:3",
                "rig.speed.table",
                "breakpoint 0 has 3 numbers",
                "[t (s), value]",
            ],
        );
        assert_has(
            &error_of("mode = \"fly\"\nduration = 0.3\n[rig]\nspeed = 2\nload = 300\n"),
            &["s.toml:1", "`mode`", "rig", "free"],
        );
        assert_has(&error_of("duration = 0.3\n"), &["missing key `rig`"]);
        assert_has(
            &error_of("mode = \"free\"\nduration = 0.3\n[rig]\nspeed = 2\nload = 300\n"),
            &["s.toml:3", "`rig`", "mode = \"rig\""],
        );
        assert_has(
            &error_of("duration = 0.3\n[rig]\nspeed = 2\nload = 300\nheight = 0.3\n"),
            &["s.toml:5", "`rig.height`", "not both"],
        );
    }
}
