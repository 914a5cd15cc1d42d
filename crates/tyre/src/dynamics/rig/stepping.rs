//! Stepping: one step Δt in pieces between contact events (D5.15c), each piece a RATTLE trial
//! step (D5.18) with the stuck nodes of infinite mass and the hub prescribed (rig mode, D5.22)
//! or free (D5.23); the backup a piece is redone from, and the step's start a failed step is
//! redone from in halves; the step's time average over its pieces.

use super::events::Event;
use super::{RigSample, RigSim, MAX_EVENTS};
use crate::dynamics::constraints::{links, NewtonStart};
use crate::dynamics::hub::{self, HubDrive};
use crate::dynamics::DynamicsError;

/// Relative link-length tolerance `max|c_k|/ℓ0²` of the rig's position projection (a length
/// error of 5e-8·ℓ0, 0.7 nm at N = 128). Contact events already remove energy, so the round-off
/// tolerance of the free ring (which conserves energy to O(Δt²)) buys nothing here, and the
/// error of a step is far larger: the projection starts from a residual of 1e-5 to 1e-3 near
/// the contact edges (D5.15c). The check-1 means at N = 128 agree with those at 1e-9 to all
/// printed digits (1e-5 relative), and a projection then takes 0.98 Newton iterations on
/// average instead of 1.66 (4.38 steps per passage).
const RIG_NEWTON_TOLERANCE: f64 = 1e-7;

/// How close, as a fraction of the step Δt, a predicted contact event must be to the end of
/// the piece integrated up to it for the event to be applied there (D5.15c). The event times
/// of the full-step detection are linear interpolations, whose error is of the same order.
const PREDICTION_TOLERANCE: f64 = 0.05;

impl<'m> RigSim<'m> {
    /// Advances by one step Δt, resolving the contact events inside it.
    pub fn step(&mut self) -> Result<(), DynamicsError> {
        // The stability limit at the current tread and hub speeds (D5.20): a ramp may outrun it.
        let d = self.state.disc;
        let speed =
            (d.spin_rate.abs() * self.model.radius()).max(d.velocity[0].hypot(d.velocity[1]));
        self.model.check_time_step(self.dt, speed)?;
        // The step's start is kept only once a second piece begins (`advance`): until then it
        // is the backup of the first piece.
        self.pieces_in_step = 0;
        self.step_start_held = false;
        let counts = self.counts;
        self.step_average = RigSample::default();
        let mut result = self.advance(self.dt);
        // A step whose link projection fails (a contact event that leaves a nearly straight
        // free chain between anchors) is redone as two halves, up to three times.
        let mut pieces = 1;
        while matches!(result, Err(DynamicsError::ConstraintSolve { .. })) && pieces < 8 {
            self.hold_step_start();
            self.state.copy_from(&self.step_start.0);
            links(&self.state.pos, &mut self.links);
            self.contact.copy_from(&self.step_start.1);
            self.contact_changed = true;
            self.path = self.step_start.2;
            self.counts = counts;
            // The reactions, the touchdown predictor's accelerations and the sample of the
            // step's start, derived again from its state.
            self.contact
                .weights(self.model.inv_node_mass(), &mut self.w);
            self.compute_damping();
            self.refresh(false);
            self.step_average = RigSample::default();
            pieces *= 2;
            let piece = self.dt / pieces as f64;
            result = (0..pieces).try_for_each(|_| self.advance(piece));
        }
        if pieces > 1 && result.is_ok() {
            self.counts.split_steps += 1;
        }
        let end = self.sample;
        let average = &mut self.step_average;
        average.time = end.time;
        average.stuck = end.stuck;
        average.hub = end.hub;
        result
    }

    /// Runs `steps` steps and returns the mean of their time averages
    /// ([`RigSim::step_average`]; the mean number of stuck nodes, counted at the step ends, is
    /// rounded down).
    pub fn run_mean(&mut self, steps: usize) -> Result<RigSample, DynamicsError> {
        let mut acc = RigSample::default();
        let k = 1.0 / steps.max(1) as f64;
        for _ in 0..steps {
            self.step()?;
            acc.accumulate(&self.step_average, k);
        }
        acc.stuck /= steps.max(1);
        acc.time = self.state.time;
        Ok(acc)
    }

    /// Advances by `span` (s), resolving the contact events inside it (D5.15c). A piece is
    /// integrated up to the predicted time of the next touchdown, if one is predicted within
    /// it, and the touchdown is applied there if it is due within [`PREDICTION_TOLERANCE`]·Δt;
    /// any other event found in a piece (a release, an unpredicted or mispredicted touchdown)
    /// is located by linear interpolation and the piece is redone up to it.
    fn advance(&mut self, span: f64) -> Result<(), DynamicsError> {
        let mut remaining = span;
        let tiny = 1e-9 * span;
        let tol = PREDICTION_TOLERANCE * self.dt;
        let mut events = 0;
        loop {
            if self.pieces_in_step == 1 {
                // The first piece's backup is the step's start.
                self.hold_step_start();
            }
            self.save();
            self.pieces_in_step += 1;
            let start = self.sample;
            let predicted = self
                .predict_touchdown(remaining)
                .filter(|&(tau, _)| tau > tiny && events < MAX_EVENTS);
            let piece = predicted.map_or(remaining, |(tau, _)| tau);
            self.trial(piece)?;
            let mut advanced = piece;
            let event = match self.detect() {
                // A predicted touchdown just above the plane.
                None => predicted
                    .filter(|&(_, j)| self.state.pos[j][2] + tol * self.state.vel[j][2] <= 0.0)
                    .map(|(_, j)| Event::Touchdown(j)),
                Some((s, e)) => {
                    if events >= MAX_EVENTS {
                        self.counts.overflows += 1;
                        self.average_piece(&start, piece);
                        // Resolve what is left at the end of the step.
                        loop {
                            self.save();
                            match self.detect() {
                                Some((_, e)) => self.apply(e),
                                None => return Ok(()),
                            }
                        }
                    }
                    // A predicted touchdown just below the plane is applied where it is.
                    let on_time = predicted.map(|(_, j)| Event::Touchdown(j)) == Some(e)
                        && (1.0 - s) * piece <= tol;
                    if !on_time {
                        self.restore();
                        advanced = s * piece;
                        if advanced > tiny {
                            self.trial(advanced)?;
                        } else {
                            // The event is applied at the restored state: its damping, which
                            // the refresh after the event reads (a trial would recompute it).
                            self.compute_damping();
                        }
                    }
                    Some(e)
                }
            };
            if advanced > tiny {
                self.average_piece(&start, advanced);
            }
            if let Some(e) = event {
                if advanced == piece && predicted.is_some() {
                    self.counts.predicted += 1;
                }
                self.apply(e);
                events += 1;
            }
            remaining -= advanced;
            if remaining <= tiny {
                return Ok(());
            }
        }
    }

    /// Adds a piece of length `piece` (s) from the sample `start` to the current sample to the
    /// step's time average (the trapezoid rule).
    fn average_piece(&mut self, start: &RigSample, piece: f64) {
        let w = 0.5 * piece / self.dt;
        self.step_average.accumulate(start, w);
        self.step_average.accumulate(&self.sample, w);
        // The leading edge by the sub-sampled mean instead (D5.16).
        if let Some((minus, mean)) = self.leading_edge_mean(piece) {
            let (average, a, b) = if minus {
                (
                    &mut self.step_average.alpha1,
                    start.alpha1,
                    self.sample.alpha1,
                )
            } else {
                (
                    &mut self.step_average.alpha2,
                    start.alpha2,
                    self.sample.alpha2,
                )
            };
            *average += 2.0 * w * mean - w * (a + b);
        }
    }

    /// One trial RATTLE step of length `dt` with the current contact set.
    pub(super) fn trial(&mut self, dt: f64) -> Result<(), DynamicsError> {
        let model = self.model;
        let half = 0.5 * dt;
        // `w` follows the contact set: every change of it recomputes the weights.
        debug_assert!({
            let mut w = vec![0.0; self.w.len()];
            self.contact.weights(model.inv_node_mass(), &mut w);
            w == self.w
        });
        self.compute_damping();
        let st = &mut self.state;
        // The links of the start (`self.links` holds them, see `refresh`); `self.links` is
        // filled again at the end.
        std::mem::swap(&mut self.old_links, &mut self.links);
        // Kick and drift of the free nodes (`damp` is zero without damping), the kick with the
        // link forces of the index-1 multipliers μ of the start: RATTLE's position multipliers
        // are `λ = ½Δt²μ(t0) + O(Δt³)`, and the Newton iteration of the projection starts
        // there (D5.15c). μ is that of the current contact set, so this also holds after an
        // event; it is 0 on dropped links.
        let n = st.pos.len();
        let (old, mu) = (&self.old_links[..n], &self.mu[..n]);
        let (mut lm, mut mm) = (old[n - 1], mu[n - 1]);
        let nodes = st.vel.iter_mut().zip(st.pos.iter_mut());
        let forces = (st.accel.iter().zip(&self.damp)).zip(self.contact.stuck.iter().zip(&self.w));
        for (((v, p), ((a, d), (&stuck, &w))), (&li, &mi)) in
            nodes.zip(forces).zip(old.iter().zip(mu))
        {
            let (below, mu_below) = (lm, mm);
            (lm, mm) = (li, mi);
            if stuck {
                continue;
            }
            let c = dt * w;
            for k in 0..3 {
                v[k] += half * (a[k] + d[k]) - c * (mu_below * below[k] - mi * li[k]);
                p[k] += dt * v[k];
            }
        }
        let t0 = st.time;
        let t1 = t0 + dt;
        let free = hub::free_coordinates(&self.hub, t0);
        let a0 = self.hub_accelerations(t0);
        self.kick_hub(a0, half, true, free);
        if let HubDrive::Rig(schedule) = &self.hub {
            hub::advance_prescribed(
                schedule.as_ref(),
                &mut self.path,
                &mut self.state.disc,
                t0,
                dt,
            );
        }
        let st = &mut self.state;
        let projected = self.solver.project_positions_checked(
            &mut st.pos,
            &self.old_links,
            self.w.as_slice(),
            model.l0sq(),
            RIG_NEWTON_TOLERANCE.max(model.newton_tol()),
            50,
            st.time,
            NewtonStart::Applied(&self.mu, 0.5 * dt * dt),
        );
        if let Err(e) = projected {
            // Keep `self.links` those of the (failed) positions.
            links(&st.pos, &mut self.links);
            return Err(e);
        }
        // The half-step velocity that carries the start to the projected positions.
        self.solver.correct_velocities(
            &mut st.vel,
            &self.old_links,
            self.w.as_slice(),
            1.0 / dt,
            (&self.mu, 0.5 * dt * dt),
        );
        if let Err(e) = model.accelerations(st, &mut self.su, &mut self.sv, &mut self.sw) {
            links(&st.pos, &mut self.links);
            return Err(e);
        }
        self.compute_damping();
        let a1 = self.hub_accelerations(t1);
        self.kick_hub(a1, half, false, free);
        let st = &mut self.state;
        let forces = st.accel.iter().zip(&self.damp).zip(&self.contact.stuck);
        for (v, ((a, d), &stuck)) in st.vel.iter_mut().zip(forces) {
            if stuck {
                continue;
            }
            for k in 0..3 {
                v[k] += half * (a[k] + d[k]);
            }
        }
        links(&st.pos, &mut self.links);
        self.solver
            .project_velocities(&mut st.vel, &self.links, self.w.as_slice());
        st.time = t1;
        let contact = &mut self.contact;
        for ((lifted, &stuck), p) in contact.lifted.iter_mut().zip(&contact.stuck).zip(&st.pos) {
            if !stuck && !*lifted && p[2] > 0.0 {
                *lifted = true;
                self.contact_changed = true;
            }
        }
        self.refresh(true);
        Ok(())
    }

    /// Accelerations `[Ẍ1, Ẍ2, Ẍ3, β̈, θ̈]` of the free disc coordinates at `time` (sidewall,
    /// model loads, the schedule's applied loads and the damping's reaction); 0 for prescribed
    /// ones.
    fn hub_accelerations(&self, time: f64) -> [f64; 5] {
        let free = hub::free_coordinates(&self.hub, time);
        let applied = hub::applied(&self.hub, time, self.state.disc.yaw);
        let (md, j1, j2) = self.model.disc_mass_properties();
        let inertia = [md, md, md, j1, j2];
        let mut a = [0.0; 5];
        for k in 0..5 {
            if free[k] {
                a[k] = self.state.disc_accel[k] + applied[k] / inertia[k] + self.damp_hub[k];
            }
        }
        a
    }

    /// Kick (`Δt/2 · a`) and, if `drift`, drift (`Δt · q̇`) of the free disc coordinates.
    fn kick_hub(&mut self, a: [f64; 5], half: f64, drift: bool, free: [bool; 5]) {
        let d = &mut self.state.disc;
        for k in 0..5 {
            if !free[k] {
                continue;
            }
            let (q, qd) = match k {
                0..=2 => (&mut d.position[k], &mut d.velocity[k]),
                3 => (&mut d.yaw, &mut d.yaw_rate),
                _ => (&mut d.spin, &mut d.spin_rate),
            };
            *qd += half * a[k];
            if drift {
                *q += 2.0 * half * *qd;
            }
        }
    }

    /// Keeps the step's start (once per step), from the backup of its first piece.
    fn hold_step_start(&mut self) {
        if !self.step_start_held {
            self.step_start.0.copy_from(&self.backup);
            self.step_start.1.copy_from(&self.backup_contact);
            self.step_start.2 = self.backup_path;
            self.step_start_held = true;
        }
    }

    /// Keeps the current state as the backup of the piece about to begin (the contact set only
    /// if it changed since the last save or restore).
    pub(super) fn save(&mut self) {
        debug_assert!(self.contact_changed || self.backup_contact == self.contact);
        self.backup.copy_from(&self.state);
        self.backup_path = self.path;
        if self.contact_changed {
            self.backup_contact.copy_from(&self.contact);
            self.contact_changed = false;
        }
        self.backup_f.copy_from_slice(&self.f);
        self.backup_z_accel.copy_from_slice(&self.z_accel);
        self.backup_mu.copy_from_slice(&self.mu);
    }

    /// Returns to the backup.
    fn restore(&mut self) {
        debug_assert!(self.contact_changed || self.backup_contact == self.contact);
        self.state.copy_from(&self.backup);
        links(&self.state.pos, &mut self.links);
        self.path = self.backup_path;
        if self.contact_changed {
            self.contact.copy_from(&self.backup_contact);
            self.contact_changed = false;
        }
        self.f.copy_from_slice(&self.backup_f);
        self.z_accel.copy_from_slice(&self.backup_z_accel);
        self.mu.copy_from_slice(&self.backup_mu);
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::super::test_rig::{self, airborne_state, set_free_state};
    use super::super::{EventCounts, RigSample, RigSim};
    use crate::dynamics::hub::HubDrive;
    use crate::dynamics::{DiscLoads, Rattle};

    #[test]
    fn a_backup_and_a_restore_round_trip_the_whole_state() {
        // A piece is redone from its backup when an event is found inside it (D5.15c): the
        // restore must return every field a trial reads, bit for bit, and the piece redone
        // from it must be the same piece.
        let model = test_rig::model(32);
        let steady = test_rig::steady();
        let mut sim = test_rig::rig(&model, &steady);
        for _ in 0..7 {
            sim.step().unwrap();
        }
        let before = sim.clone();
        sim.save();
        let dt = sim.dt;
        sim.trial(dt).unwrap();
        assert_ne!(sim.state, before.state);
        let first = (sim.state.clone(), sim.f.clone(), sim.mu.clone(), sim.sample);
        sim.restore();
        assert_eq!(sim.state, before.state);
        assert_eq!(sim.contact, before.contact);
        assert_eq!(sim.path, before.path);
        assert_eq!(sim.links, before.links);
        assert_eq!(sim.f, before.f);
        assert_eq!(sim.z_accel, before.z_accel);
        assert_eq!(sim.mu, before.mu);
        sim.trial(dt).unwrap();
        assert_eq!(
            (sim.state.clone(), sim.f.clone(), sim.mu.clone(), sim.sample),
            first
        );
    }

    #[test]
    fn a_step_without_contact_agrees_with_the_free_integrator() {
        // With no node stuck, no damping and no applied loads, a rig step in free mode is the
        // RATTLE step of the free ring (D5.18). The two differ only in the Newton iteration of
        // the position projection: the rig starts it from the multipliers of the index-1 form
        // and stops at |c_k|/ℓ0² ≤ 1e-7, the free ring starts from 0 and goes to round-off.
        // Newton converges quadratically, so the rig's last iterate is far below its stopping
        // test: measured over 40 steps, 4.0e-13 m in position (hub 3.3e-13 m), 2.2e-11 m/s in
        // velocity.
        let model = test_rig::model(32);
        let steady = test_rig::steady();
        let speed = 20.0;
        let dt = model.link_length() / speed / 3.618;
        let zero: Arc<dyn crate::dynamics::LoadSchedule> = Arc::new(|_t: f64| DiscLoads::default());
        let mut sim = RigSim::start(&model, &steady, HubDrive::Free(zero), dt).unwrap();
        let mut reference = airborne_state(&model, speed);
        set_free_state(&mut sim, reference.clone());
        let mut rattle = Rattle::new(&model, dt).unwrap();
        let (mut dx, mut dv, mut dd) = (0.0f64, 0.0f64, 0.0f64);
        for _ in 0..40 {
            sim.step().unwrap();
            rattle.step(&mut reference).unwrap();
            let st = &sim.state;
            for j in 0..model.nodes() {
                for c in 0..3 {
                    dx = dx.max((st.pos[j][c] - reference.pos[j][c]).abs());
                    dv = dv.max((st.vel[j][c] - reference.vel[j][c]).abs());
                }
            }
            let (a, b) = (st.disc, reference.disc);
            for c in 0..3 {
                dd = dd.max((a.position[c] - b.position[c]).abs());
            }
            dd = dd.max((a.spin - b.spin).abs() * model.radius());
            assert_eq!(st.time, reference.time);
        }
        assert_eq!(sim.event_counts(), EventCounts::default());
        assert_eq!(sim.sample().stuck, 0);
        assert!(
            dx < 1e-11 && dd < 1e-11,
            "positions differ by {dx:e} m, hub by {dd:e} m"
        );
        assert!(dv < 1e-9, "velocities differ by {dv:e} m/s");
    }

    #[test]
    fn a_rig_started_in_its_steady_state_stays_there() {
        // Constant inputs from the steady state (D5.24, D5.25): the start transient decays (the
        // damping rate of c_E = 240 is 383 s⁻¹; 50 node passages are 37 ms at N = 128), and the
        // means over five node passages then settle to a periodic state of the discrete model and
        // stay there. Its offsets from the continuous steady state are the discretisation error
        // of N = 128 under position control (measured: P −4.3 %, F2 −7.4 %; at most 5.4 % and
        // 9.1 % during the transient); check 1 (tests/dynamics_contact.rs) converges them. The
        // spin stays at the discrete rolling rate `c h/ℓ0` (measured within 2.3e-4).
        let model = test_rig::model(128);
        let steady = test_rig::steady();
        let mut sim = test_rig::rig(&model, &steady);
        let rolling_rate = steady.operating_point.speed * model.spacing() / model.link_length();
        let steps = (5.0 * sim.passage_period() / sim.dt).round() as usize;
        let blocks: Vec<_> = (0..30).map(|_| sim.run_mean(steps).unwrap()).collect();
        let rel = |a: f64, b: f64| a / b - 1.0;
        for b in &blocks {
            assert!(
                rel(b.loads.p, steady.loads.p).abs() < 0.08,
                "P = {} N",
                b.loads.p
            );
            assert!(
                rel(b.loads.f2, steady.loads.f2).abs() < 0.12,
                "F2 = {} N",
                b.loads.f2
            );
            assert!(
                rel(b.spin_rate, rolling_rate).abs() < 5e-4,
                "θ̇ = {}",
                b.spin_rate
            );
        }
        // The settled blocks (after 50 passages) agree to a few 1e-4 of the steady values
        // (measured spreads: P 3.7e-4, F2 2.9e-4, M3 2.5e-3).
        let spread = |f: &dyn Fn(&RigSample) -> f64, scale: f64| {
            let values = blocks[10..].iter().map(f);
            let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            });
            (hi - lo) / scale.abs()
        };
        let spreads = [
            spread(&|b| b.loads.p, steady.loads.p),
            spread(&|b| b.loads.f2, steady.loads.f2),
            spread(&|b| b.loads.m3, steady.loads.m3),
        ];
        assert!(
            spreads[0] < 2e-3 && spreads[1] < 2e-3,
            "P, F2 spreads {spreads:?}"
        );
        assert!(spreads[2] < 3e-2, "M3 spread {spreads:?}");
    }
}
