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
    fn trial(&mut self, dt: f64) -> Result<(), DynamicsError> {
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
        if !model.accelerations(st, &mut self.su, &mut self.sv, &mut self.sw) {
            links(&st.pos, &mut self.links);
            return Err(DynamicsError::NonFinite { time: st.time });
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
    fn save(&mut self) {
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
