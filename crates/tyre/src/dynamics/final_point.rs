//! The steady state a scenario settles to: the operating point of its final inputs, when they
//! are held at the end of the run (the reference of the time histories, `tyre plot history`).

use super::{Channel, Scenario, SlipAngleInput, VerticalInput};
use crate::steady::OperatingPoint;

/// The value of `channel` at the end `t_end` (s) of a run, if it is held there: a constant, or
/// a table whose last breakpoint lies before `t_end`.
fn held(channel: &Channel, t_end: f64) -> Option<f64> {
    let settled = channel.is_constant()
        || matches!(channel, Channel::Table(points) if points.last().is_some_and(|p| p[0] < t_end));
    settled.then(|| channel.value(t_end))
}

/// The steady operating point of `scenario`'s final inputs, where a steady state is what the
/// run settles to: rig mode under load control, every input held at the end `t_end` (s) of the
/// run (no sine, no ramp still going), no spin torque (the steady solver rolls freely).
/// Straight, or on the circle `R = 1/κ` (m, from the path curvature κ, 1/m); forward,
/// leading-edge closure, as the simulation's initial state. `None` when the run does not
/// settle to a steady state.
pub fn final_point(scenario: &Scenario, t_end: f64) -> Option<OperatingPoint> {
    let rig = scenario.rig()?;
    let SlipAngleInput::Channel(slip) = &rig.slip_angle else {
        return None;
    };
    let VerticalInput::Load(load) = &rig.vertical else {
        return None;
    };
    let speed = held(&rig.speed, t_end)?;
    let slip = held(slip, t_end)?;
    let curvature = held(&rig.path_curvature, t_end)?;
    let load = held(load, t_end)?;
    if held(&rig.spin_torque, t_end)? != 0.0 {
        return None;
    }
    let mut point = OperatingPoint::straight(load, slip);
    point.speed = speed;
    point.path_radius = (curvature != 0.0).then(|| 1.0 / curvature);
    Some(point)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario(rig: &str, duration: f64) -> Scenario {
        Scenario::from_toml_str(&format!("duration = {duration}\n[rig]\n{rig}\n"), "s.toml")
            .unwrap()
    }

    #[test]
    fn the_reference_is_taken_where_the_inputs_are_held() {
        // A step that is over at 0.2 s: steady at its final value.
        let step = scenario(
            "speed = 2\nload = { table = [[0.1, 300], [0.1, 400]] }\nslip_angle_deg = { table = [[0.01, 0], [0.02, 2]] }",
            0.3,
        );
        let p = final_point(&step, 0.3).unwrap();
        assert_eq!((p.load, p.speed, p.path_radius), (400.0, 2.0, None));
        assert!((p.slip_angle - 2f64.to_radians()).abs() < 1e-15);
        // The same run cut short, in the ramp: nothing held.
        assert!(final_point(&step, 0.015).is_none());
        // A circle of 1/κ.
        let curve = scenario(
            "speed = 10\nload = 300\npath_curvature = { table = [[0.1, 0], [0.2, 0.05]] }",
            0.6,
        );
        assert!((final_point(&curve, 0.6).unwrap().path_radius.unwrap() - 20.0).abs() < 1e-12);
        // Height control, spin torque, sine steer: no steady state to compare with.
        for rig in [
            "speed = 2\nheight = 0.31",
            "speed = 2\nload = 300\nspin_torque = 5",
            "speed = 2\nload = 300\nslip_angle_deg = { amplitude_deg = 1, frequency_hz = 20 }",
        ] {
            assert!(final_point(&scenario(rig, 0.3), 0.3).is_none(), "{rig}");
        }
        // Free mode.
        let free = Scenario::from_toml_str(
            "mode = \"free\"\nduration = 0.2\n[free]\ninitial_speed = 10\nload = 300\n",
            "f.toml",
        )
        .unwrap();
        assert!(final_point(&free, 0.2).is_none());
    }
}
