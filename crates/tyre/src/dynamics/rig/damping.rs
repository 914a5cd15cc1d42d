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
