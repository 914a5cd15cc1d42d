//! The contact edges (D5.16): the longest run of stuck nodes, its edges by whole nodes, and the
//! sub-node edges from the gaps of the two free nodes beyond each end (corrected at the
//! trailing edge for the lag of Störmer–Verlet), with the leading edge's time mean over a piece.

use std::f64::consts::FRAC_PI_2;

use super::RigSim;
use crate::dynamics::constraints::prev;
use crate::dynamics::contact;
use crate::dynamics::ring::State;
use crate::geometry::wrap_angle;

/// Midpoint sub-intervals per piece of the time mean of the leading sub-node edge (D5.16): a
/// node lands with a finite vertical speed, so the gap of the first free node falls to zero
/// linearly and its square root, which the edge fit reads, is not smooth at the piece's end.
const LEADING_EDGE_SAMPLES: usize = 8;

impl<'m> RigSim<'m> {
    /// Whether the leading edge (where nodes land) is the `−α` end of the contact: forward
    /// rolling, `θ̇ ≥ 0`.
    fn leads_at_minus(state: &State) -> bool {
        state.disc.spin_rate >= 0.0
    }

    /// The longest run of stuck nodes `(first, length)`, `None` when no node or every node is
    /// stuck.
    pub(super) fn longest_run(&self) -> Option<(usize, usize)> {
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
    pub(super) fn edges(&self, run: Option<(usize, usize)>) -> [f64; 4] {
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
    pub(super) fn leading_edge_mean(&self, piece: f64) -> Option<(bool, f64)> {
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
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use super::super::test_rig;
    use crate::geometry::wrap_angle;

    #[test]
    fn the_sub_node_edge_recovers_a_known_edge() {
        // D5.16: beyond an edge α_e the gap of the free tread is `g = c(α − α_e)²` to leading
        // order, and the estimator is the double root through the gaps of the first two free
        // nodes. On a synthetic configuration whose free nodes lie exactly on such parabolas it
        // returns α_e to round-off. The stuck run crosses node 0, and a shorter run elsewhere
        // must not be taken for the contact. At the trailing edge (+α, forward rolling) the
        // estimator reads the heights corrected for the lag of Störmer–Verlet, `z + (Δt²/12)a_z`,
        // so the parabola is laid through the corrected heights there, and the accelerations
        // at the leading edge must not enter.
        let model = test_rig::model(64);
        let steady = test_rig::steady();
        let mut sim = test_rig::rig(&model, &steady);
        let (n, h) = (model.nodes(), model.spacing());
        let (first, len) = (n - 3, 6);
        sim.contact.stuck.iter_mut().for_each(|s| *s = false);
        for k in 0..len {
            sim.contact.stuck[(first + k) % n] = true;
        }
        sim.contact.stuck[20] = true;
        sim.contact.stuck[21] = true;
        sim.state.disc.spin = 0.4;
        assert!(sim.state.disc.spin_rate > 0.0);
        let alpha_first = wrap_angle(0.4 + h * first as f64 - FRAC_PI_2);
        let (e1, e2) = (alpha_first - 0.3 * h, alpha_first + (len as f64 - 0.45) * h);
        let c = 0.5;
        let lag = sim.dt * sim.dt / 12.0;
        for k in 1..=2 {
            let lead = (first + n - k) % n;
            let alpha = alpha_first - k as f64 * h;
            sim.state.pos[lead][2] = c * (alpha - e1).powi(2);
            sim.z_accel[lead] = 3e4 * k as f64;
            let trail = (first + len - 1 + k) % n;
            let alpha = alpha_first + (len - 1 + k) as f64 * h;
            sim.z_accel[trail] = -2e4 * k as f64;
            sim.state.pos[trail][2] = c * (alpha - e2).powi(2) - lag * sim.z_accel[trail];
        }
        let run = sim.longest_run();
        assert_eq!(run, Some((first, len)));
        let [a1, a2, whole1, whole2] = sim.edges(run);
        assert!((a1 - e1).abs() < 1e-14, "α1 = {a1}, laid at {e1}");
        assert!((a2 - e2).abs() < 1e-14, "α2 = {a2}, laid at {e2}");
        assert_eq!(whole1, alpha_first - 0.5 * h);
        assert_eq!(whole2, alpha_first + (len as f64 - 0.5) * h);
    }

    #[test]
    fn a_wheel_with_every_node_or_none_stuck_has_no_edges() {
        let model = test_rig::model(32);
        let steady = test_rig::steady();
        let mut sim = test_rig::rig(&model, &steady);
        for all in [false, true] {
            sim.contact.stuck.iter_mut().for_each(|s| *s = all);
            assert_eq!(sim.longest_run(), None);
            assert!(sim.edges(None).iter().all(|e| e.is_nan()));
        }
    }
}
