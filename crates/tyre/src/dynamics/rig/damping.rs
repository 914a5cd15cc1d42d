//! The steady-state-preserving damping of D5.24: a Rayleigh function of the free nodes' rates
//! relative to steady rolling, its forces on the nodes and its reaction on the disc.

use super::RigSim;
use crate::dynamics::constraints::next;

impl<'m> RigSim<'m> {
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

    /// The damping accelerations of the free nodes at the current state into `self.damp`, and
    /// the reactions `−∂R/∂q̇` of the damping on the free disc coordinates into `self.damp_hub`.
    /// The rigid rate removed is `Ẋ + β̇ l3 × (R_j − X) + θ̇ (DR)_j`: the ground-frame rate of a
    /// steadily rolling (and turning) tread, D5.24.
    pub(super) fn compute_damping(&mut self) {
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
}

#[cfg(test)]
mod tests {
    use super::super::test_rig::{self, set_free_state};
    use super::super::{RigDrive, RigSim};
    use crate::dynamics::ring::{DiscState, TreadField};

    /// The power of the damping forces at the current state, W: on the free nodes,
    /// `Σ m_j a_j·Ṙ_j`, and on the five disc coordinates, `Σ I_k a_k q̇_k` (`a` the damping
    /// accelerations `damp` and `damp_hub`).
    fn damping_force_power(sim: &RigSim<'_>) -> f64 {
        let m = sim.model.node_mass();
        let nodes: f64 = (sim.damp.iter().zip(&sim.state.vel))
            .map(|(a, v)| m * (a[0] * v[0] + a[1] * v[1] + a[2] * v[2]))
            .sum();
        let (md, j1, j2) = sim.model.disc_mass_properties();
        let d = sim.state.disc;
        let rates = [
            d.velocity[0],
            d.velocity[1],
            d.velocity[2],
            d.yaw_rate,
            d.spin_rate,
        ];
        let inertia = [md, md, md, j1, j2];
        let hub: f64 = (0..5)
            .map(|k| inertia[k] * sim.damp_hub[k] * rates[k])
            .sum();
        nodes + hub
    }

    #[test]
    fn damping_only_removes_energy() {
        // D5.24: the forces are −∂R/∂q̇ of a Rayleigh function R that is a quadratic form in the
        // rates, so their power on the whole system (nodes and disc) is −2R ≤ 0, the power
        // `damping_power` reports. Checked during a transient (a drive 10 % faster than the
        // steady one, at another slip angle and 1 % lower), where R is far from zero.
        let model = test_rig::model(64);
        let steady = test_rig::steady();
        let dt = model.link_length() / steady.operating_point.speed / 3.618;
        let drive = RigDrive {
            speed: 22.0,
            slip_angle: 0.03,
            height: 0.99 * model.radius() * (1.0 - steady.d2),
        };
        let mut sim = RigSim::new(&model, drive, &steady, dt)
            .unwrap()
            .with_damping(240.0);
        for _ in 0..12 {
            sim.step().unwrap();
            sim.compute_damping();
            let dissipated = sim.damping_power();
            let power = damping_force_power(&sim);
            assert!(dissipated > 0.0);
            assert!(power <= 0.0, "the damping does work {power} W");
            assert!(
                (power + dissipated).abs() < 1e-12 * dissipated,
                "power {power} W, 2R = {dissipated} W"
            );
            for (a, &stuck) in sim.damp.iter().zip(&sim.contact.stuck) {
                assert!(!stuck || *a == [0.0; 3], "a stuck node is damped");
            }
        }
    }

    #[test]
    fn damping_vanishes_on_rigid_rolling_to_second_order() {
        // The rigid rate removed from a node is `Ẋ + θ̇ (DR)_j` with the central difference
        // `(DR)_j = (R_{j+1} − R_{j−1})/2h`, which is `∂R/∂φ (sin h)/h`: on a ring rolling
        // rigidly the remaining rate is `(1 − sin h/h) rθ̇ ≈ h²rθ̇/6`, so the dissipated power
        // `c_E h Σ|rate|²` falls as h⁴ (16 times per doubling of N; measured 15.954 from 32 to
        // 64 nodes, 15.988 from 64 to 128).
        let steady = test_rig::steady();
        let power = |n: usize| {
            let model = test_rig::model(n);
            let mut sim = test_rig::rig(&model, &steady);
            let r = model.radius();
            let disc = DiscState {
                position: [0.0, 0.0, 2.0 * r],
                velocity: [20.0, 0.0, 0.0],
                spin_rate: 20.0 / r,
                ..DiscState::default()
            };
            let rolling = model.state_from_tread(disc, &TreadField::zeros(n)).unwrap();
            set_free_state(&mut sim, rolling);
            sim.damping_power()
        };
        let (p32, p64, p128) = (power(32), power(64), power(128));
        assert!(p32 > 0.0);
        assert!((p32 / p64 / 16.0 - 1.0).abs() < 0.02, "ratio {}", p32 / p64);
        assert!(
            (p64 / p128 / 16.0 - 1.0).abs() < 0.005,
            "ratio {}",
            p64 / p128
        );
    }
}
