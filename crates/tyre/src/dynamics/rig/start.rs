//! The start of a run from a steady state (D5.24): the steady tread shape laid on the nodes,
//! the contact nodes stuck on the exact steady contact line, the hub at the steady height and
//! speed, then one projection onto the link lengths (D5.6).
//!
//! A state of either theory can be laid. The finite theory's (the default start of a run,
//! D5.24) is the steady state of the rig's own model: its shape samples are exact tread points,
//! so they are laid as they are. The linear theory's samples satisfy the linearised (1.5) only,
//! and the second-order part of (1.4) is restored on the free arc.

use std::f64::consts::{FRAC_PI_2, TAU};

use super::{EventCounts, ReleaseRule, RigDrive, RigSample, RigSim};
use crate::dynamics::constraints::{self, LinkSolver, V3};
use crate::dynamics::contact::ContactSet;
use crate::dynamics::hub::{self, HubDrive, HubPath};
use crate::dynamics::ring::{DiscState, RingModel, TreadField};
use crate::dynamics::DynamicsError;
use crate::steady::{SteadyMethod, SteadyState};

fn interp(alpha: &[f64], y: &[f64], a: f64) -> f64 {
    let n = alpha.len();
    let i = match alpha.partition_point(|x| *x <= a) {
        0 => 0,
        k if k >= n => n - 2,
        k => k - 1,
    };
    let t = (a - alpha[i]) / (alpha[i + 1] - alpha[i]);
    y[i] + t * (y[i + 1] - y[i])
}

/// Position of the material point at `φ` (rad, with `α = φ − π/2` in the contact) on the steady
/// contact line, interpolated linearly in α between the contact edges, where the steady shape is
/// sampled exactly. The steady contact line is straight and inextensible, so this is exact; the
/// linear interpolation of `(U, V, W)` between shape samples is not (its error, `~α_e²/8` in U
/// when the contact spans few samples, is larger than `ℓ0` at large N and defeats the initial
/// projection).
fn contact_line_position(steady: &SteadyState, r: f64, x3: f64, phi: f64) -> V3 {
    let shape = &steady.shape;
    let at = |a: f64| -> V3 {
        let (u, v, w) = (
            interp(&shape.alpha, &shape.radial, a),
            interp(&shape.alpha, &shape.circumferential, a),
            interp(&shape.alpha, &shape.lateral, a),
        );
        let (s, c) = (a + FRAC_PI_2).sin_cos();
        [
            r * ((1.0 + u) * c - v * s),
            r * w,
            x3 + r * (-(1.0 + u) * s - v * c),
        ]
    };
    let (a1, a2) = (steady.alpha1, steady.alpha2);
    let a = a1 + (phi - FRAC_PI_2 - a1).rem_euclid(TAU);
    let (p1, p2) = (at(a1), at(a2));
    let t = (a - a1) / (a2 - a1);
    [0, 1, 2].map(|c| p1[c] + t * (p2[c] - p1[c]))
}

/// Position of the contact point at `α ∈ [α1, α2]` of a finite steady state (hub at height 0),
/// m: linear between the two neighbouring contact samples. The finite contact samples are
/// exact points of the contact line (D3.3; (4.5)–(4.6) on a circle), so this is exact on the
/// straight line and within `κr δα²/8` of the arc on a circle (`δα` the sample spacing).
fn finite_contact_position(steady: &SteadyState, r: f64, a: f64) -> V3 {
    let shape = &steady.shape;
    let nc = shape.in_contact.iter().take_while(|c| **c).count();
    let point = |i: usize| -> V3 {
        let (u, v, w) = (shape.radial[i], shape.circumferential[i], shape.lateral[i]);
        let (s, c) = (shape.alpha[i] + FRAC_PI_2).sin_cos();
        [
            r * ((1.0 + u) * c - v * s),
            r * w,
            r * (-(1.0 + u) * s - v * c),
        ]
    };
    let i = shape.alpha[..nc]
        .partition_point(|x| *x <= a)
        .clamp(1, nc - 1)
        - 1;
    let t = (a - shape.alpha[i]) / (shape.alpha[i + 1] - shape.alpha[i]);
    let (p1, p2) = (point(i), point(i + 1));
    [0, 1, 2].map(|c| p1[c] + t * (p2[c] - p1[c]))
}

/// Cubic Lagrange interpolation through the four samples around `a`, taken from the indices
/// `lo..` only (one smooth segment of the shape).
fn interp_cubic(alpha: &[f64], y: &[f64], a: f64, lo: usize) -> f64 {
    let n = alpha.len();
    let i = alpha.partition_point(|x| *x <= a).saturating_sub(1);
    let i0 = i.saturating_sub(1).clamp(lo, n - 4);
    let mut sum = 0.0;
    for k in i0..i0 + 4 {
        let mut l = 1.0;
        for m in i0..i0 + 4 {
            if m != k {
                l *= (a - alpha[m]) / (alpha[k] - alpha[m]);
            }
        }
        sum += l * y[k];
    }
    sum
}

impl<'m> RigSim<'m> {
    /// Starts a simulation driven by `hub` (rig or free mode, D5.22–D5.23) from the steady state
    /// `steady` (D5.24): tread `u, v, w` from its shape at `α_j = φ_j − π/2` with rates
    /// `Ω(U', V', W')`, the nodes with `α_j ∈ [α1, α2]` stuck at height 0, the hub at
    /// `X3 = r(1 − d2)` moving at `c(cos ε, sin ε, 0)` with `β = 0` (yaw rate `c/R` on a circle),
    /// `θ̇ = c h/ℓ0` (the discrete rolling rate). In rig mode the schedule's command at `t = 0`
    /// should match the steady operating point, or the run starts with a transient.
    pub fn start(
        model: &'m RingModel,
        steady: &SteadyState,
        hub: HubDrive,
        dt: f64,
    ) -> Result<Self, DynamicsError> {
        let op = steady.operating_point;
        let drive = RigDrive::of_steady(steady, model.radius());
        let mut speed_max = drive.speed;
        if let HubDrive::Rig(s) = &hub {
            let first = s.command(0.0);
            hub::check_command(&first)?;
            speed_max = speed_max.max(first.speed);
        }
        model.check_time_step(dt, speed_max)?;
        let n = model.nodes();
        let h = model.spacing();
        let l0 = model.link_length();
        let omega = drive.speed * h / l0;
        let shape = &steady.shape;
        let (a1, a2) = (steady.alpha1, steady.alpha2);
        let mut field = TreadField::zeros(n);
        let mut stuck = vec![false; n];
        let finite = steady.method == SteadyMethod::Finite;
        let da = 1e-3;
        for j in 0..n {
            let mut a = h * j as f64 - FRAC_PI_2;
            a = a1 + (a - a1).rem_euclid(TAU);
            let ys = [&shape.radial, &shape.circumferential, &shape.lateral];
            let val = ys.map(|y| interp(&shape.alpha, y, a));
            let der = ys.map(|y| {
                (interp(&shape.alpha, y, a + da) - interp(&shape.alpha, y, a - da)) / (2.0 * da)
            });
            // Free arc: cubic interpolation within the free-arc samples (the linear one leaves
            // first-order errors in v' that the initial projection cannot remove at large N).
            let (val, der) = if a > a2 {
                let lo = shape.alpha.partition_point(|x| *x < a2 - 1e-12);
                let d3 = 1e-5;
                (
                    ys.map(|y| interp_cubic(&shape.alpha, y, a, lo)),
                    ys.map(|y| {
                        (interp_cubic(&shape.alpha, y, a + d3, lo)
                            - interp_cubic(&shape.alpha, y, a - d3, lo))
                            / (2.0 * d3)
                    }),
                )
            } else {
                (val, der)
            };
            // The linear theory's free arc satisfies the linearised (1.5) `u + v' = 0`; the
            // second-order part of (1.4) is restored here, so that the projection below only
            // has O(α³) to do (the SHAKE-type projection does not converge from the O(α²)
            // defect at large N). The finite theory's free arc is exactly inextensible.
            if a <= a2 {
                let r = model.radius();
                let p = if finite {
                    finite_contact_position(steady, r, a)
                } else {
                    // On the straight steady contact line (see `contact_line_position`).
                    contact_line_position(steady, r, 0.0, h * j as f64)
                };
                let (s, c) = (h * j as f64).sin_cos();
                field.u[j] = (p[0] * c - p[2] * s) / r - 1.0;
                field.v[j] = -(p[0] * s + p[2] * c) / r;
                field.w[j] = p[1] / r;
            } else if finite {
                field.u[j] = val[0];
                field.v[j] = val[1];
                field.w[j] = val[2];
            } else {
                field.u[j] = val[0] - 0.5 * ((val[1] - der[0]).powi(2) + der[2].powi(2));
                field.v[j] = val[1];
                field.w[j] = val[2];
            }
            field.u_dot[j] = omega * der[0];
            field.v_dot[j] = omega * der[1];
            field.w_dot[j] = omega * der[2];
            stuck[j] = a <= a2;
        }
        let (sb, cb) = drive.slip_angle.sin_cos();
        let disc = DiscState {
            position: [0.0, 0.0, drive.height],
            velocity: [drive.speed * cb, drive.speed * sb, 0.0],
            yaw_rate: op.path_radius.map_or(0.0, |radius| drive.speed / radius),
            spin_rate: omega,
            ..DiscState::default()
        };
        let mut state = model.state_from_tread(disc, &field)?;
        let mut contact = ContactSet::new(n);
        for j in 0..n {
            if stuck[j] {
                contact.stuck[j] = true;
                state.pos[j][2] = 0.0;
                state.vel[j] = [0.0; 3];
                contact.anchor[j] = state.pos[j];
            }
        }
        let path = HubPath {
            heading: drive.slip_angle,
        };
        let mut sim = Self {
            model,
            drive,
            hub,
            path,
            backup_path: path,
            damp_hub: [0.0; 5],
            dt,
            backup: state.clone(),
            backup_contact: contact.clone(),
            backup_f: vec![[0.0; 3]; n],
            z_accel: vec![0.0; n],
            backup_z_accel: vec![0.0; n],
            mu: vec![0.0; n],
            backup_mu: vec![0.0; n],
            step_start: (state.clone(), contact.clone(), path),
            step_start_held: false,
            pieces_in_step: 0,
            contact_changed: true,
            state,
            contact,
            w: vec![0.0; n],
            solver: LinkSolver::new(n),
            old_links: vec![[0.0; 3]; n],
            links: vec![[0.0; 3]; n],
            f: vec![[0.0; 3]; n],
            su: vec![0.0; n],
            sv: vec![0.0; n],
            sw: vec![0.0; n],
            sample: RigSample::default(),
            step_average: RigSample::default(),
            counts: EventCounts::default(),
            max_link_error: 0.0,
            release: ReleaseRule::default(),
            damping_rate: 0.0,
            damp: vec![[0.0; 3]; n],
            run: None,
        };
        // Re-impose the links on the free nodes and the velocity constraints.
        sim.contact.weights(model.inv_node_mass(), &mut sim.w);
        constraints::project_initial(
            &mut sim.solver,
            &mut sim.state.pos,
            sim.w.as_slice(),
            model.l0sq(),
            model.newton_tol(),
        )?;
        sim.after_change(true);
        sim.max_link_error = 0.0;
        Ok(sim)
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::{FRAC_PI_2, TAU};

    use super::super::test_rig::{self, length_residual, velocity_residual};
    use crate::steady::{SteadyMethod, SteadyState};

    #[test]
    fn the_start_lies_on_the_constraints_with_the_contact_nodes_on_the_plane() {
        // D5.24: the nodes with α_j = φ_j − π/2 in [α1, α2] are stuck at height 0 and at rest
        // where they were laid; the links with a free end are at their lengths
        // (the initial projection goes to the round-off tolerance of the free ring), the
        // velocities satisfy `J q̇ = 0`, and the hub starts at the steady operating point with
        // the discrete rolling rate `θ̇ = c h/ℓ0`. For a state of either theory.
        for method in [SteadyMethod::Exact, SteadyMethod::Finite] {
            starts_on_the_constraints(&test_rig::steady_by(method));
        }
    }

    fn starts_on_the_constraints(steady: &SteadyState) {
        let model = test_rig::model(256);
        let sim = test_rig::rig(&model, steady);
        let (n, h) = (model.nodes(), model.spacing());
        let (a1, a2) = (steady.alpha1, steady.alpha2);
        let st = &sim.state;
        let mut contact = 0;
        for j in 0..n {
            let alpha = a1 + (h * j as f64 - FRAC_PI_2 - a1).rem_euclid(TAU);
            assert_eq!(sim.contact.stuck[j], alpha <= a2, "node {j} at α = {alpha}");
            if sim.contact.stuck[j] {
                assert_eq!(st.pos[j][2], 0.0);
                assert_eq!(st.vel[j], [0.0; 3]);
                assert_eq!(sim.contact.anchor[j], st.pos[j]);
                contact += 1;
            }
        }
        assert!(contact >= 6, "{contact} nodes in contact");
        let stuck = &sim.contact.stuck;
        let length = length_residual(&model, st, stuck);
        assert!(length < 1e-12, "link residual {length:e}");
        assert!(velocity_residual(&model, st, stuck) < 1e-13);
        let op = steady.operating_point;
        let (s, c) = op.slip_angle.sin_cos();
        let radius = model.radius();
        assert_eq!(st.disc.position, [0.0, 0.0, radius * (1.0 - steady.d2)]);
        assert_eq!(st.disc.velocity, [op.speed * c, op.speed * s, 0.0]);
        assert_eq!(st.disc.spin_rate, op.speed * h / model.link_length());
        assert_eq!(sim.max_frozen_link_error(), 0.0);
    }
}
