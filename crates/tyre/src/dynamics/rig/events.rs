//! Contact events: the touchdown of a free node (D5.14), predicted before a piece (D5.15c) or
//! found after it; the release of a stuck edge node by its vertical reaction or by the release
//! function of (D5.15b) (D5.15); and applying an event: a landing node (and the nodes of a
//! short gap) stuck on the plane at rest, a released node set free at rest, then the velocity
//! projection and the refresh of the outputs.

use super::{ReleaseRule, RigSim};
use crate::dynamics::constraints::{self, links, next, prev, V3};
use crate::dynamics::contact::{self, ContactSet};
use crate::dynamics::ring::State;

#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Event {
    Touchdown(usize),
    Release(usize),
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
    /// The earliest touchdown predicted within `span` (s) from the current state (D5.15c): a
    /// free node's height extrapolated with its velocity and acceleration (sidewall, links and
    /// damping). Returns its time from now (s) and the node.
    pub(super) fn predict_touchdown(&self, span: f64) -> Option<(f64, usize)> {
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
    pub(super) fn detect(&self) -> Option<(f64, Event)> {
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

    pub(super) fn apply(&mut self, e: Event) {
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
                            let d =
                                constraints::sub(self.state.pos[(a + 1) % n], self.state.pos[a]);
                            let l0sq = self.model.l0sq();
                            let err = (constraints::dot(d, d) - l0sq).abs() / l0sq;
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
        let speed = constraints::dot(v, v).sqrt();
        self.counts.touchdown_speed_sum += speed;
        self.counts.touchdown_speed_max = self.counts.touchdown_speed_max.max(speed);
        self.counts.touchdown_loss += 0.5 * self.model.node_mass() * speed * speed;
        self.state.vel[j] = [0.0; 3];
        self.contact.anchor[j] = self.state.pos[j];
        self.counts.touchdowns += 1;
    }

    /// After a touchdown (`moved`: the landing nodes were put on the plane and stopped)
    /// re-projects the velocities and recomputes the accelerations; after either event,
    /// recomputes the reactions and the sample. A release moves nothing, and its node was at
    /// rest, so the velocities still satisfy `J q̇ = 0` with the new link set.
    pub(super) fn after_change(&mut self, moved: bool) {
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
}

#[cfg(test)]
mod tests {
    use super::super::test_rig::{self, length_residual, velocity_residual};
    use super::{first_root, Event};

    #[test]
    fn first_root_is_the_smallest_positive_root() {
        // (τ − 1)(τ − 3), both roots ahead: the first.
        assert_eq!(first_root(1.0, -4.0, 3.0), Some(1.0));
        // (τ + 1)(τ − 2): the positive one.
        assert_eq!(first_root(1.0, -1.0, -2.0), Some(2.0));
        // Linear: a node falling at 2 m/s from 1 m.
        assert_eq!(first_root(0.0, -2.0, 1.0), Some(0.5));
        // Rising, or decelerating before the plane: no landing.
        assert_eq!(first_root(0.0, 2.0, 1.0), None);
        assert_eq!(first_root(1.0, -1.0, 1.0), None);
        assert_eq!(first_root(1.0, 3.0, 2.0), None);
        // Nearly linear: the stable pair keeps the small root to round-off, where
        // `(−b − √(b² − 4ac))/2a` would lose all its digits.
        let (a, b, c): (f64, f64, f64) = (1e-12, -1.0, 1e-3);
        let exact = 2.0 * c / (-b + (b * b - 4.0 * a * c).sqrt());
        let tau = first_root(a, b, c).unwrap();
        assert!((tau / exact - 1.0).abs() < 1e-15, "{tau} vs {exact}");
    }

    #[test]
    fn a_touchdown_leaves_the_node_on_the_plane_with_the_links_satisfied() {
        // D5.14: the node that lands is put at height 0 and stopped, and the velocities are
        // projected onto the new constraint set, so `J q̇ = 0` holds to round-off after the
        // event. Moving the node by its remaining height z (the piece ends at the predicted
        // touchdown, D5.15c) changes the lengths of its links by at most `2z/ℓ0` relative to
        // ℓ0² (measured: z = 2.5e-7 m, residual 5.1e-7 against a bound of 1.6e-5); the
        // projection of the next piece takes them back to the rig's tolerance.
        let model = test_rig::model(64);
        let steady = test_rig::steady();
        let mut sim = test_rig::rig(&model, &steady);
        let dt = sim.dt;
        let (tau, j) = loop {
            sim.step().unwrap();
            if let Some(p) = sim.predict_touchdown(dt) {
                break p;
            }
        };
        sim.save();
        sim.trial(tau).unwrap();
        let height = sim.state.pos[j][2];
        let before = (sim.counts.touchdowns, sim.contact.count());
        sim.apply(Event::Touchdown(j));
        assert!(
            height.abs() < 1e-3 * model.link_length(),
            "z = {height} m at the touchdown"
        );
        assert!(sim.contact.stuck[j]);
        assert_eq!(sim.state.pos[j][2], 0.0);
        assert_eq!(sim.state.vel[j], [0.0; 3]);
        assert_eq!(sim.contact.anchor[j], sim.state.pos[j]);
        assert_eq!(sim.contact.landed_at[j], sim.state.time);
        let landed = sim.counts.touchdowns - before.0;
        assert!(landed >= 1);
        assert_eq!(sim.contact.count(), before.1 + landed);
        assert_eq!(sim.sample.stuck, sim.contact.count());
        let stuck = &sim.contact.stuck;
        let velocity = velocity_residual(&model, &sim.state, stuck);
        assert!(velocity < 1e-13, "J q̇ = {velocity:e} after the touchdown");
        let length = length_residual(&model, &sim.state, stuck);
        let moved = 2.0 * height.abs() / model.link_length();
        assert!(
            length < 1e-7 + moved,
            "link residual {length:e}, z = {height:e} m"
        );
        sim.step().unwrap();
        let length = length_residual(&model, &sim.state, &sim.contact.stuck);
        assert!(
            length < 2e-7,
            "link residual {length:e} after the next step"
        );
        assert_eq!(sim.state.pos[j], sim.contact.anchor[j]);
    }

    #[test]
    fn a_released_node_is_at_rest_and_needs_no_projection() {
        // D5.15: a stuck node is at rest, so releasing it moves nothing and the velocities
        // still satisfy `J q̇ = 0` with the new (larger) free set: a velocity projection with
        // the new weights changes them only by round-off (measured 3.6e-16 of the tread speed).
        let model = test_rig::model(64);
        let steady = test_rig::steady();
        let mut sim = test_rig::rig(&model, &steady);
        for _ in 0..5 {
            sim.step().unwrap();
        }
        let n = model.nodes();
        let (first, len) = sim.run.unwrap();
        // The trailing edge of forward rolling: the last node of the run.
        let j = (first + len - 1) % n;
        let vel = sim.state.vel.clone();
        let (releases, stuck) = (sim.counts.releases, sim.contact.count());
        sim.apply(Event::Release(j));
        assert!(!sim.contact.stuck[j] && !sim.contact.lifted[j]);
        assert_eq!(sim.state.vel, vel);
        assert_eq!(sim.state.vel[j], [0.0; 3]);
        assert_eq!(sim.counts.releases, releases + 1);
        assert_eq!(sim.sample.stuck, stuck - 1);
        let mut projected = sim.state.vel.clone();
        sim.solver
            .project_velocities(&mut projected, &sim.links, sim.w.as_slice());
        let speed = model.radius() * sim.state.disc.spin_rate;
        let change = projected
            .iter()
            .zip(&sim.state.vel)
            .flat_map(|(p, v)| (0..3).map(move |c| (p[c] - v[c]).abs()))
            .fold(0.0, f64::max);
        assert!(
            change < 1e-12 * speed,
            "the projection moves a velocity by {change:e} m/s"
        );
        assert!(velocity_residual(&model, &sim.state, &sim.contact.stuck) < 1e-13);
    }
}
