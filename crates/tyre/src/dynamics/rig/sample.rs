//! What a sample reads (D5.15a, D5.17): the accelerations and link multipliers at the current
//! state, the ground reactions of the stuck nodes and their sums (the ground route), the
//! vertical accelerations the touchdown predictor needs, the edges, and the loads applied to
//! the disc by the ring route; [`RigSample`] and its time averages.

use super::RigSim;
use crate::dynamics::constraints::links;
use crate::dynamics::hub::{self, HubDrive};
use crate::dynamics::ring::DiscState;
use crate::dynamics::DiscLoads;
use crate::geometry::wrap_angle;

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
    pub(super) fn accumulate(&mut self, s: &RigSample, k: f64) {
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

impl<'m> RigSim<'m> {
    /// Accelerations, link multipliers, reactions, edges and loads at the current state.
    /// `self.links` must hold the links of the current positions (every caller has just
    /// computed them, or restored a state together with them). `factorised`: the caller has
    /// just projected the velocities with these links and weights, so the solver's symmetric
    /// factorisation is theirs.
    pub(super) fn refresh(&mut self, factorised: bool) {
        let model = self.model;
        let st = &mut self.state;
        if !st.accel_valid {
            // A failure here (a node outside the sidewall law's range, a non-finite force)
            // leaves the cache invalid and is reported by the next step.
            let _ = model.accelerations(st, &mut self.su, &mut self.sv, &mut self.sw);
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
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::super::test_rig;
    use super::super::RigSim;
    use crate::dynamics::hub::{HubDrive, LoadSchedule};
    use crate::dynamics::DiscLoads;

    #[test]
    fn free_mode_reports_the_applied_loads_at_any_yaw() {
        // D5.23, D5.17: on a free coordinate the sample reports the applied load. F1 and F2 act
        // in the wheel's axes; they are turned into the inertial axes by the yaw to be applied
        // (2.8) and back to be reported, so they must come back unchanged at any yaw.
        let model = test_rig::model(32);
        let steady = test_rig::steady();
        let dt = model.link_length() / steady.operating_point.speed / 3.618;
        let loads = DiscLoads {
            f1: 30.0,
            f2: -45.0,
            p: 300.0,
            m2: 4.0,
            m3: -2.5,
        };
        let schedule: Arc<dyn LoadSchedule> = Arc::new(move |_t: f64| loads);
        let mut sim = RigSim::start(&model, &steady, HubDrive::Free(schedule), dt).unwrap();
        for yaw in [0.0, 0.7, -2.9] {
            sim.state.disc.yaw = yaw;
            sim.state.accel_valid = false;
            sim.refresh(false);
            let got = sim.sample().loads;
            let pairs = [
                (got.f1, loads.f1),
                (got.f2, loads.f2),
                (got.p, loads.p),
                (got.m2, loads.m2),
                (got.m3, loads.m3),
            ];
            for (g, l) in pairs {
                assert!((g - l).abs() < 1e-12 * loads.p, "{got:?} at β = {yaw}");
            }
        }
    }
}
