//! RATTLE (D5.18): velocity Verlet on the constraint manifold of the link lengths.
//!
//! One step from `(q_n, v_n)`:
//!
//! 1. `v_{n+½} = v_n + ½Δt M⁻¹(F(q_n) − J(q_n)ᵀμ)`, `q_{n+1} = q_n + Δt v_{n+½}`, with `μ` such
//!    that `c(q_{n+1}) = 0` (Newton, cyclic tridiagonal `J(q_{n+1})M⁻¹J(q_n)ᵀ`);
//! 2. `v_{n+1} = v_{n+½} + ½Δt M⁻¹(F(q_{n+1}) − J(q_{n+1})ᵀη)`, with `η` such that
//!    `J(q_{n+1})v_{n+1} = 0` (linear, symmetric cyclic tridiagonal).
//!
//! `M` is constant and diagonal (lumped node masses, disc mass and inertias), `F` the sidewall
//! forces of the potential (D5.4) plus the applied loads. Only the nodes carry constraints; the
//! disc coordinates are plain Verlet. The scheme is symplectic, time-reversible and of second
//! order; the constraints hold to the Newton tolerance (round-off) at every step, and without
//! dissipation the energy error is `O(Δt²)` and bounded (no drift). Stability: `Δt < 2/ω_max`
//! (D5.20); [`Rattle`] refuses steps beyond [`RingModel::dt_max`] at the current spin speed.
//! Cost: O(N) per step and no allocation.

use super::constraints::{self, LinkSolver, Uniform, V3};
use super::ring::{RingModel, State};
use super::DynamicsError;

/// The RATTLE integrator for one [`RingModel`] at a fixed time step.
#[derive(Debug, Clone)]
pub struct Rattle<'m> {
    model: &'m RingModel,
    dt: f64,
    ws: LinkSolver,
    old_links: Vec<V3>,
    u: Vec<f64>,
    v: Vec<f64>,
    w: Vec<f64>,
    last_iterations: usize,
    max_iterations: usize,
}

impl<'m> Rattle<'m> {
    /// An integrator with time step `dt` (s). Errors: [`DynamicsError::InvalidInput`] unless
    /// `dt` is finite and > 0; [`DynamicsError::TimeStepTooLarge`] if `dt` exceeds
    /// [`RingModel::dt_max`] at rest (the limit at the actual spin speed, which is smaller, is
    /// checked by every [`Rattle::step`]).
    pub fn new(model: &'m RingModel, dt: f64) -> Result<Self, DynamicsError> {
        model.check_time_step(dt, 0.0)?;
        let n = model.nodes();
        Ok(Self {
            model,
            dt,
            ws: LinkSolver::new(n),
            old_links: vec![[0.0; 3]; n],
            u: vec![0.0; n],
            v: vec![0.0; n],
            w: vec![0.0; n],
            last_iterations: 0,
            max_iterations: 50,
        })
    }

    /// The time step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Newton iterations of the last position solve.
    pub fn last_newton_iterations(&self) -> usize {
        self.last_iterations
    }

    /// Advances `state` by one step Δt. On error the state is left unchanged where the error is
    /// detected before the update (node count, time step), or holds the failed step otherwise.
    pub fn step(&mut self, state: &mut State) -> Result<(), DynamicsError> {
        let model = self.model;
        let n = model.nodes();
        if state.pos.len() != n {
            return Err(DynamicsError::LengthMismatch {
                field: "state nodes",
                expected: n,
                got: state.pos.len(),
            });
        }
        model.check_time_step(self.dt, state.disc.spin_rate.abs() * model.radius())?;
        let dt = self.dt;
        let half = 0.5 * dt;
        if !state.accel_valid {
            model.accelerations(state, &mut self.u, &mut self.v, &mut self.w)?;
        }
        constraints::links(&state.pos, &mut self.old_links);
        // Kick and drift.
        for j in 0..n {
            for k in 0..3 {
                state.vel[j][k] += half * state.accel[j][k];
                state.pos[j][k] += dt * state.vel[j][k];
            }
        }
        let d = &mut state.disc;
        let a = state.disc_accel;
        for k in 0..3 {
            d.velocity[k] += half * a[k];
            d.position[k] += dt * d.velocity[k];
        }
        d.yaw_rate += half * a[3];
        d.yaw += dt * d.yaw_rate;
        d.spin_rate += half * a[4];
        d.spin += dt * d.spin_rate;
        // Position projection along the old constraint gradients.
        let inv_m = model.inv_node_mass();
        let projected = self.ws.project_positions_checked(
            &mut state.pos,
            &self.old_links,
            Uniform(inv_m),
            model.l0sq(),
            model.newton_tol(),
            self.max_iterations,
            state.time,
            constraints::NewtonStart::Zero,
        );
        match projected {
            Ok(iterations) => self.last_iterations = iterations,
            Err(e) => {
                if let DynamicsError::ConstraintSolve { iterations, .. } = e {
                    self.last_iterations = iterations;
                }
                state.accel_valid = false;
                return Err(e);
            }
        }
        // The half-step velocity that carries q_n to the projected q_{n+1}.
        let lambda = self.ws.multipliers();
        let scale = 2.0 * inv_m / dt;
        for i in 0..n {
            let im = if i == 0 { n - 1 } else { i - 1 };
            let (a, b) = (scale * lambda[im], scale * lambda[i]);
            for k in 0..3 {
                state.vel[i][k] -= a * self.old_links[im][k] - b * self.old_links[i][k];
            }
        }
        // Second kick and velocity projection.
        if let Err(e) = model.accelerations(state, &mut self.u, &mut self.v, &mut self.w) {
            state.accel_valid = false;
            return Err(e);
        }
        for j in 0..n {
            for k in 0..3 {
                state.vel[j][k] += half * state.accel[j][k];
            }
        }
        let d = &mut state.disc;
        let a = state.disc_accel;
        for k in 0..3 {
            d.velocity[k] += half * a[k];
        }
        d.yaw_rate += half * a[3];
        d.spin_rate += half * a[4];
        constraints::links(&state.pos, &mut self.old_links);
        self.ws
            .project_velocities(&mut state.vel, &self.old_links, Uniform(inv_m));
        state.time += dt;
        Ok(())
    }

    /// `steps` steps.
    pub fn run(&mut self, state: &mut State, steps: usize) -> Result<(), DynamicsError> {
        for _ in 0..steps {
            self.step(state)?;
        }
        Ok(())
    }
}
