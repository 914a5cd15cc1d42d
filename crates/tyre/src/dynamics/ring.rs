//! The semi-discrete free ring (D5.1–D5.6): nodes, disc, potential, energy, spin-up.

use std::f64::consts::{PI, TAU};

use super::constraints::{self, dot, sub, LinkSolver, Uniform, V3};
use super::{DiscLoads, DynamicsError};
use crate::derived::stability;
use crate::sidewall_law::{DensityTerms, SidewallLaw, SidewallPotential, SidewallRangeError};
use crate::steady::RollingTyre;
use crate::stiffness::Coefficients;
use crate::vec3::cross;
use crate::MassProperties;

/// Rigid-body coordinates of the disc and their rates (D5.1). Inertial axes: `l1, l2` horizontal,
/// `l3` vertical up; at `β = 0` the axle is along `l2`.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct DiscState {
    /// `X = (X1, X2, X3)`, m: position of the wheel centre.
    pub position: [f64; 3],
    /// `Ẋ`, m/s.
    pub velocity: [f64; 3],
    /// `β`, rad: yaw about the vertical `l3`.
    pub yaw: f64,
    /// `β̇`, rad/s.
    pub yaw_rate: f64,
    /// `θ`, rad: spin angle about the axle.
    pub spin: f64,
    /// `θ̇`, rad/s (`Ω = c/r` in forward rolling at speed c).
    pub spin_rate: f64,
}

/// Tread displacement field and its rates at the nodes, relative to the disc (D5.1):
/// dimensionless `u` (radial), `v` (circumferential), `w` (lateral), and their time derivatives
/// (1/s) taken in the disc frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TreadField {
    /// `u_j`.
    pub u: Vec<f64>,
    /// `v_j`.
    pub v: Vec<f64>,
    /// `w_j`.
    pub w: Vec<f64>,
    /// `u̇_j`, 1/s.
    pub u_dot: Vec<f64>,
    /// `v̇_j`, 1/s.
    pub v_dot: Vec<f64>,
    /// `ẇ_j`, 1/s.
    pub w_dot: Vec<f64>,
}

impl TreadField {
    /// The undeformed tread at rest relative to the disc, `n` nodes.
    pub fn zeros(n: usize) -> Self {
        Self {
            u: vec![0.0; n],
            v: vec![0.0; n],
            w: vec![0.0; n],
            u_dot: vec![0.0; n],
            v_dot: vec![0.0; n],
            w_dot: vec![0.0; n],
        }
    }
}

/// The relative tread displacements of a state, sampled at the material node angles.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct TreadSamples {
    /// Material angle `φ_j = j h`, rad.
    pub phi: Vec<f64>,
    /// `u_j` (radial / r).
    pub u: Vec<f64>,
    /// `v_j` (circumferential / r).
    pub v: Vec<f64>,
    /// `w_j` (lateral / r).
    pub w: Vec<f64>,
}

/// The state of the free wheel: node positions and velocities (inertial, m and m/s), the disc
/// coordinates, and the time (s).
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub(crate) time: f64,
    pub(crate) pos: Vec<V3>,
    pub(crate) vel: Vec<V3>,
    pub(crate) disc: DiscState,
    /// Accelerations of the unconstrained forces at `pos` (nodes), valid when `accel_valid`.
    pub(crate) accel: Vec<V3>,
    /// `[Ẍ1, Ẍ2, Ẍ3, β̈, θ̈]` of the applied and sidewall forces.
    pub(crate) disc_accel: [f64; 5],
    /// `[∂V/∂X1, ∂V/∂X2, ∂V/∂X3, ∂V/∂β, ∂V/∂θ]` at `pos`, valid with `accel`.
    pub(crate) disc_grad: [f64; 5],
    pub(crate) accel_valid: bool,
}

impl State {
    /// Makes `self` a copy of `other` (same node count) without reallocating.
    pub(crate) fn copy_from(&mut self, other: &Self) {
        self.time = other.time;
        self.pos.copy_from_slice(&other.pos);
        self.vel.copy_from_slice(&other.vel);
        self.disc = other.disc;
        self.accel.copy_from_slice(&other.accel);
        self.disc_accel = other.disc_accel;
        self.disc_grad = other.disc_grad;
        self.accel_valid = other.accel_valid;
    }

    /// Time, s.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Number of tread nodes.
    pub fn nodes(&self) -> usize {
        self.pos.len()
    }
    /// Inertial node positions `R_j`, m.
    pub fn positions(&self) -> &[[f64; 3]] {
        &self.pos
    }
    /// Inertial node velocities `Ṙ_j`, m/s.
    pub fn velocities(&self) -> &[[f64; 3]] {
        &self.vel
    }
    /// The disc's coordinates and rates.
    pub fn disc(&self) -> DiscState {
        self.disc
    }
    /// Mutable node positions, m (for probes and tests: the link constraints are *not*
    /// re-imposed, so a step from a violated state starts with a projection onto them).
    pub fn positions_mut(&mut self) -> &mut [[f64; 3]] {
        self.accel_valid = false;
        &mut self.pos
    }
    /// Replaces the disc coordinates and rates.
    pub fn set_disc(&mut self, disc: DiscState) {
        self.accel_valid = false;
        self.disc = disc;
    }
}

/// The loads `F1, F2, P, M2, M3` (the paper's signs (2.8), wheel axes) as generalized forces on
/// the disc coordinates `[X1, X2, X3, β, θ]` (inertial axes) at yaw `yaw`:
/// `F1 cos β − F2 sin β`, `F1 sin β + F2 cos β`, `−P`, `M3`, `M2`.
pub(crate) fn generalized_forces(l: &DiscLoads, yaw: f64) -> [f64; 5] {
    let (sb, cb) = yaw.sin_cos();
    [
        l.f1 * cb - l.f2 * sb,
        l.f1 * sb + l.f2 * cb,
        -l.p,
        l.m3,
        l.m2,
    ]
}

/// The semi-discrete ring model of one tyre with `N` nodes (D5.1–D5.6), free mode.
#[derive(Debug, Clone, PartialEq)]
pub struct RingModel {
    n: usize,
    h: f64,
    radius: f64,
    rho: f64,
    coefficients: Coefficients,
    sidewall: SidewallPotential,
    cos: Vec<f64>,
    sin: Vec<f64>,
    m_node: f64,
    l0sq: f64,
    disc_mass: f64,
    disc_j1: f64,
    disc_j2: f64,
    loads: DiscLoads,
}

fn finite_positive(
    field: &'static str,
    value: f64,
    unit: &'static str,
) -> Result<(), DynamicsError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(DynamicsError::InvalidInput {
            field,
            value,
            unit,
            range: "finite, > 0",
        })
    }
}

/// `Q = Γ3(β)Γ2(θ)` (rows).
fn rotation(yaw: f64, spin: f64) -> [V3; 3] {
    let (sb, cb) = yaw.sin_cos();
    let (st, ct) = spin.sin_cos();
    [
        [cb * ct, -sb, cb * st],
        [sb * ct, cb, sb * st],
        [-st, 0.0, ct],
    ]
}

#[inline]
fn mul(q: &[V3; 3], y: V3) -> V3 {
    [dot(q[0], y), dot(q[1], y), dot(q[2], y)]
}

#[inline]
fn mul_t(q: &[V3; 3], d: V3) -> V3 {
    [
        q[0][0] * d[0] + q[1][0] * d[1] + q[2][0] * d[2],
        q[0][1] * d[0] + q[1][1] * d[1] + q[2][1] * d[2],
        q[0][2] * d[0] + q[1][2] * d[1] + q[2][2] * d[2],
    ]
}

/// The force of node `j` on the sidewall in inertial axes and its torque about the centre in
/// disc axes (D5.4): `g_j = [V_u e_x − V_v e_z + V_w e_y]/r` from the partials `[V_u, V_v, V_w]`
/// of the discrete potential, at the disc rotation `q`, the node's `(cos φ_j, sin φ_j)` and its
/// displacements `(u_j, v_j, w_j)`; returns `(Q g_j, y_j × g_j)`.
#[inline(always)]
fn node_force(
    q: &[V3; 3],
    r: f64,
    inv_r: f64,
    (cj, sj): (f64, f64),
    (uj, vj, wj): (f64, f64, f64),
    [vu, vv, vw]: [f64; 3],
) -> (V3, V3) {
    let gy = [
        (vu * cj - vv * sj) * inv_r,
        vw * inv_r,
        (-vu * sj - vv * cj) * inv_r,
    ];
    let y = [
        r * ((1.0 + uj) * cj - vj * sj),
        r * wj,
        r * (-(1.0 + uj) * sj - vj * cj),
    ];
    (mul(q, gy), cross(y, gy))
}

/// `[∂V/∂X1, ∂V/∂X2, ∂V/∂X3, ∂V/∂β, ∂V/∂θ]` from the sum of the nodes' forces (inertial axes)
/// and of their torques (disc axes) at spin `spin` (D5.4).
fn disc_gradient(spin: f64, force_sum: V3, torque: V3) -> [f64; 5] {
    let (st, ct) = spin.sin_cos();
    [
        -force_sum[0],
        -force_sum[1],
        -force_sum[2],
        st * torque[0] - ct * torque[2],
        -torque[1],
    ]
}

impl RingModel {
    /// The model of `tyre` (coefficients of (1.13) and tread radius) with the masses `mass`
    /// (`ρ`, `m`, `J1`, `J2` of the whole wheel, D5.2) and `nodes` tread nodes (even, ≥ 8), with
    /// no applied loads.
    ///
    /// Errors: [`DynamicsError::InvalidNodes`]; [`DynamicsError::InvalidInput`] for a
    /// non-finite or non-positive radius or mass property; [`DynamicsError::InconsistentTyre`]
    /// when `tyre` and `mass` disagree on `ρ` or `m`; [`DynamicsError::NonPositiveDiscProperty`]
    /// when `m ≤ 2πρr`, `J1 ≤ πρr³` or `J2 ≤ 2πρr³`; [`DynamicsError::UnsuitableTyre`] unless
    /// `n0 < 0` (a tensioned ring) and the complete potential D1.11 is positive definite, or
    /// when the exact-arcs law would ignore the tyre's coefficients
    /// ([`SidewallPotential::check_coefficients`]).
    ///
    /// The sidewall acts through the tyre's law ([`RollingTyre::sidewall_potential`], D5.4).
    pub fn new(
        tyre: &RollingTyre,
        mass: &MassProperties,
        nodes: usize,
    ) -> Result<Self, DynamicsError> {
        if nodes < 8 || nodes % 2 != 0 {
            return Err(DynamicsError::InvalidNodes { nodes });
        }
        let r = tyre.tread_radius;
        finite_positive("tread_radius", r, "m")?;
        finite_positive("mass.tread_density", mass.tread_density, "kg/m")?;
        finite_positive("mass.wheel_mass", mass.wheel_mass, "kg")?;
        finite_positive("mass.inertia_vertical", mass.inertia_vertical, "kg m^2")?;
        finite_positive("mass.inertia_axle", mass.inertia_axle, "kg m^2")?;
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
        if !close(tyre.tread_density, mass.tread_density) {
            return Err(DynamicsError::InconsistentTyre {
                field: "tread_density",
                rolling: tyre.tread_density,
                mass: mass.tread_density,
            });
        }
        if !close(tyre.wheel_mass, mass.wheel_mass) {
            return Err(DynamicsError::InconsistentTyre {
                field: "wheel_mass",
                rolling: tyre.wheel_mass,
                mass: mass.wheel_mass,
            });
        }
        let n = tyre.coefficients;
        if !n.to_array().iter().all(|c| c.is_finite()) {
            return Err(DynamicsError::UnsuitableTyre {
                reason: format!("non-finite coefficients {:?}", n.to_array()),
            });
        }
        if n.n0 >= 0.0 {
            return Err(DynamicsError::UnsuitableTyre {
                reason: format!(
                    "n0 = {} N·m: the tread is not in tension (need n0 < 0)",
                    n.n0
                ),
            });
        }
        let st = stability(&n);
        if !st.is_stable() {
            return Err(DynamicsError::UnsuitableTyre {
                reason: format!(
                    "the complete second-order potential (D1.11) is not positive definite: κ_v({}) = {} N·m, κ_w({}) = {} N·m",
                    st.in_plane_min_mode, st.in_plane_min, st.lateral_min_mode, st.lateral_min
                ),
            });
        }
        let sidewall = tyre.sidewall_potential();
        sidewall
            .check_coefficients()
            .map_err(|e| DynamicsError::UnsuitableTyre {
                reason: e.to_string(),
            })?;
        let rho = mass.tread_density;
        let rr3 = rho * r.powi(3);
        let parts = [
            ("mass.wheel_mass", mass.wheel_mass, TAU * rho * r, "kg"),
            (
                "mass.inertia_vertical",
                mass.inertia_vertical,
                PI * rr3,
                "kg m^2",
            ),
            ("mass.inertia_axle", mass.inertia_axle, TAU * rr3, "kg m^2"),
        ];
        for (field, total, tread, unit) in parts {
            if total <= tread {
                return Err(DynamicsError::NonPositiveDiscProperty {
                    field,
                    total,
                    tread,
                    unit,
                });
            }
        }
        let h = TAU / nodes as f64;
        let (sin, cos): (Vec<f64>, Vec<f64>) = (0..nodes).map(|j| (h * j as f64).sin_cos()).unzip();
        let l0 = 2.0 * r * (0.5 * h).sin();
        Ok(Self {
            n: nodes,
            h,
            radius: r,
            rho,
            coefficients: n,
            sidewall,
            cos,
            sin,
            m_node: rho * r * h,
            l0sq: l0 * l0,
            disc_mass: parts[0].1 - parts[0].2,
            disc_j1: parts[1].1 - parts[1].2,
            disc_j2: parts[2].1 - parts[2].2,
            loads: DiscLoads::default(),
        })
    }

    /// The same model with constant loads applied to the disc (free mode, D5.23), the paper's
    /// signs (2.8): `F1` (N) along the heading, `F2` (N) along the axle, `P` (N) downwards,
    /// `M2` (N·m) about the axle, `M3` (N·m) about the vertical. The force direction turns with
    /// the yaw β: `F = (F1 cos β − F2 sin β, F1 sin β + F2 cos β, −P)`.
    pub fn with_loads(mut self, loads: DiscLoads) -> Result<Self, DynamicsError> {
        for (field, value, unit) in [
            ("loads.f1", loads.f1, "N"),
            ("loads.f2", loads.f2, "N"),
            ("loads.p", loads.p, "N"),
            ("loads.m2", loads.m2, "N m"),
            ("loads.m3", loads.m3, "N m"),
        ] {
            if !value.is_finite() {
                return Err(DynamicsError::InvalidInput {
                    field,
                    value,
                    unit,
                    range: "finite",
                });
            }
        }
        self.loads = loads;
        Ok(self)
    }

    /// Number of nodes `N`.
    pub fn nodes(&self) -> usize {
        self.n
    }
    /// Node spacing `h = 2π/N`, rad.
    pub fn spacing(&self) -> f64 {
        self.h
    }
    /// Tread radius `r`, m.
    pub fn radius(&self) -> f64 {
        self.radius
    }
    /// Lumped node mass `m_j = ρ r h`, kg (D5.3).
    pub fn node_mass(&self) -> f64 {
        self.m_node
    }
    /// Link length `ℓ0 = 2r sin(h/2)`, m (D5.6).
    pub fn link_length(&self) -> f64 {
        self.l0sq.sqrt()
    }
    /// Disc mass `m_d = m − 2πρr`, kg, and inertias `J1d = J1 − πρr³`, `J2d = J2 − 2πρr³`,
    /// kg·m² (D5.2).
    pub fn disc_mass_properties(&self) -> (f64, f64, f64) {
        (self.disc_mass, self.disc_j1, self.disc_j2)
    }
    /// The coefficients of (1.13), N·m.
    pub fn coefficients(&self) -> Coefficients {
        self.coefficients
    }

    /// The sidewall law and its constants.
    pub fn sidewall(&self) -> &SidewallPotential {
        &self.sidewall
    }

    /// The applied loads.
    pub fn loads(&self) -> DiscLoads {
        self.loads
    }

    /// Estimate of the highest frequency of the discrete model at tread speed `speed` (m/s),
    /// rad/s (D5.20): the string CFL mode at the grid scale, `2√((T0 + ρc²)/ρ)/(rh)`, combined
    /// with the foundation, `ω_max² ≈ 4(T0 + ρc²)/(ρr²h²) + (n1 + n2 + n3 + 2|n12|)/(ρr³)`
    /// (within 1 % of, and above, the script's eigenvalues: 852 vs 851.6 at N = 32 at rest,
    /// 3744 vs 3710.6 at N = 128 at 20 m/s).
    pub fn omega_max(&self, speed: f64) -> f64 {
        let n = &self.coefficients;
        let r = self.radius;
        let tension = -n.n0 / r + self.rho * speed * speed;
        let string = 4.0 * tension / (self.rho * r * r * self.h * self.h);
        let foundation =
            (n.n1.abs() + n.n2.abs() + n.n3.abs() + 2.0 * n.n12.abs()) / (self.rho * r.powi(3));
        (string + foundation).sqrt()
    }

    /// The largest time step accepted by [`Rattle`](super::Rattle) at tread speed `speed` (m/s),
    /// s: `2/(1.1 ω_max)`, the Verlet limit with a 10 % margin (D5.20). The recommended
    /// production step is `0.8 · 2/ω_max`, about `0.88 dt_max`.
    pub fn dt_max(&self, speed: f64) -> f64 {
        2.0 / (1.1 * self.omega_max(speed))
    }

    /// Checks a time step `dt` (s) at tread speed `speed` (m/s): [`DynamicsError::InvalidInput`]
    /// unless it is finite and > 0, [`DynamicsError::TimeStepTooLarge`] above
    /// [`RingModel::dt_max`].
    pub(crate) fn check_time_step(&self, dt: f64, speed: f64) -> Result<(), DynamicsError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(DynamicsError::InvalidInput {
                field: "dt",
                value: dt,
                unit: "s",
                range: "finite, > 0",
            });
        }
        let dt_max = self.dt_max(speed);
        if dt > dt_max {
            return Err(DynamicsError::TimeStepTooLarge {
                dt,
                dt_max,
                nodes: self.n,
                speed,
            });
        }
        Ok(())
    }

    /// Builds a state from the disc coordinates and a tread field relative to the disc (D5.1
    /// inverted): `R_j = X + Q r[(1+u_j)e_x − v_j e_z + w_j e_y]`,
    /// `Ṙ_j = Ẋ + ω × (R_j − X) + Q r[u̇_j e_x − v̇_j e_z + ẇ_j e_y]` with
    /// `ω = β̇ l3 + θ̇ Γ3(β) e_y`, then projects the positions onto the link constraints (along
    /// the constraint gradients) and the velocities onto their tangent space.
    pub fn state_from_tread(
        &self,
        disc: DiscState,
        field: &TreadField,
    ) -> Result<State, DynamicsError> {
        let n = self.n;
        for (name, len) in [
            ("u", field.u.len()),
            ("v", field.v.len()),
            ("w", field.w.len()),
            ("u_dot", field.u_dot.len()),
            ("v_dot", field.v_dot.len()),
            ("w_dot", field.w_dot.len()),
        ] {
            if len != n {
                return Err(DynamicsError::LengthMismatch {
                    field: name,
                    expected: n,
                    got: len,
                });
            }
        }
        let disc_values = [
            (
                "disc.position",
                disc.position.iter().copied().sum::<f64>(),
                "m",
            ),
            (
                "disc.velocity",
                disc.velocity.iter().copied().sum::<f64>(),
                "m/s",
            ),
            ("disc.yaw", disc.yaw, "rad"),
            ("disc.yaw_rate", disc.yaw_rate, "rad/s"),
            ("disc.spin", disc.spin, "rad"),
            ("disc.spin_rate", disc.spin_rate, "rad/s"),
        ];
        for (name, value, unit) in disc_values {
            if !value.is_finite() {
                return Err(DynamicsError::InvalidInput {
                    field: name,
                    value,
                    unit,
                    range: "finite",
                });
            }
        }
        let all = [
            &field.u,
            &field.v,
            &field.w,
            &field.u_dot,
            &field.v_dot,
            &field.w_dot,
        ];
        if let Some(bad) = all.iter().flat_map(|f| f.iter()).find(|x| !x.is_finite()) {
            return Err(DynamicsError::InvalidInput {
                field: "tread field",
                value: *bad,
                unit: "1",
                range: "finite",
            });
        }
        let q = rotation(disc.yaw, disc.spin);
        let (sb, cb) = disc.yaw.sin_cos();
        let omega = [-disc.spin_rate * sb, disc.spin_rate * cb, disc.yaw_rate];
        let r = self.radius;
        let mut pos = vec![[0.0; 3]; n];
        let mut vel = vec![[0.0; 3]; n];
        for j in 0..n {
            let (c, s) = (self.cos[j], self.sin[j]);
            let ex = [c, 0.0, -s];
            let ez = [s, 0.0, c];
            let y = [
                r * ((1.0 + field.u[j]) * ex[0] - field.v[j] * ez[0]),
                r * field.w[j],
                r * ((1.0 + field.u[j]) * ex[2] - field.v[j] * ez[2]),
            ];
            let yd = [
                r * (field.u_dot[j] * ex[0] - field.v_dot[j] * ez[0]),
                r * field.w_dot[j],
                r * (field.u_dot[j] * ex[2] - field.v_dot[j] * ez[2]),
            ];
            let d = mul(&q, y);
            let rot = cross(omega, d);
            let rel = mul(&q, yd);
            for k in 0..3 {
                pos[j][k] = disc.position[k] + d[k];
                vel[j][k] = disc.velocity[k] + rot[k] + rel[k];
            }
        }
        let mut ws = LinkSolver::new(n);
        let mut own = vec![[0.0; 3]; n];
        constraints::links(&pos, &mut own);
        constraints::project_initial(
            &mut ws,
            &mut pos,
            Uniform(1.0 / self.m_node),
            self.l0sq,
            self.newton_tol(),
        )?;
        constraints::links(&pos, &mut own);
        ws.project_velocities(&mut vel, &own, Uniform(1.0 / self.m_node));
        Ok(State {
            time: 0.0,
            pos,
            vel,
            disc,
            accel: vec![[0.0; 3]; n],
            disc_accel: [0.0; 5],
            disc_grad: [0.0; 5],
            accel_valid: false,
        })
    }

    /// Steady free spin at centre speed `speed` (m/s, `Ω = c/r`; negative spins backwards): the
    /// undeformed tread and the disc rotating together at `θ̇ = Ω`, the disc centre at rest at
    /// the origin, `β = θ = 0`. With no loads this is an exact equilibrium of the discrete model:
    /// the links carry the tension `(T0 + ρc²)·h/(2 sin(h/2))` ([`RingModel::link_tensions`]),
    /// which RATTLE finds by itself at every step.
    pub fn spin_up(&self, speed: f64) -> Result<State, DynamicsError> {
        if !speed.is_finite() {
            return Err(DynamicsError::InvalidInput {
                field: "speed",
                value: speed,
                unit: "m/s",
                range: "finite",
            });
        }
        let disc = DiscState {
            spin_rate: speed / self.radius,
            ..DiscState::default()
        };
        self.state_from_tread(disc, &TreadField::zeros(self.n))
    }

    /// Newton tolerance of the link solve: a few ulp of `r/ℓ0` (round-off of |Δ|² relative to
    /// ℓ0² for coordinates of size r).
    pub(crate) fn newton_tol(&self) -> f64 {
        16.0 * f64::EPSILON * (self.radius * self.radius / self.l0sq).sqrt()
    }

    pub(crate) fn inv_node_mass(&self) -> f64 {
        1.0 / self.m_node
    }

    pub(crate) fn l0sq(&self) -> f64 {
        self.l0sq
    }

    /// The discrete potential (D5.4) and, if `grad` is given, `∂V/∂R_j` into it; returns `V`
    /// (J) and `[∂V/∂X1, ∂V/∂X2, ∂V/∂X3, ∂V/∂β, ∂V/∂θ]`, or the first node outside the range of
    /// the sidewall law. `u, v, w` are scratch of length N; they hold the node displacements
    /// on return, also on error.
    pub(crate) fn potential(
        &self,
        pos: &[V3],
        disc: &DiscState,
        grad: Option<&mut [V3]>,
        u: &mut [f64],
        v: &mut [f64],
        w: &mut [f64],
    ) -> Result<(f64, [f64; 5]), (usize, SidewallRangeError)> {
        self.potential_terms::<true>(pos, disc, grad.map(|g| (g, 1.0)), u, v, w)
    }

    /// [`RingModel::potential`], with the gradient written times `grad.1` (the accelerations
    /// take `−1/m_j`) and `V` summed only if `ENERGY` (else 0). Dispatches once per call: the
    /// quadratic law on its own inline path, any other law through its density (D5.4a).
    fn potential_terms<const ENERGY: bool>(
        &self,
        pos: &[V3],
        disc: &DiscState,
        grad: Option<(&mut [V3], f64)>,
        u: &mut [f64],
        v: &mut [f64],
        w: &mut [f64],
    ) -> Result<(f64, [f64; 5]), (usize, SidewallRangeError)> {
        match self.sidewall.law() {
            SidewallLaw::Quadratic => Ok(self.quadratic_terms::<ENERGY>(pos, disc, grad, u, v, w)),
            SidewallLaw::ExactArcs => self.law_terms::<ENERGY>(pos, disc, grad, u, v, w),
        }
    }

    /// [`RingModel::potential_terms`] through the law's density: `V = hΣΠ(u_j, v_j, w_j, (Du)_j)`
    /// and its exact gradient (D5.4a), `∂V/∂u_j = h[Π_u − (DΠ_u')]_j`, `∂V/∂v_j = hΠ_v`,
    /// `∂V/∂w_j = hΠ_w`, assembled as in (D5.4).
    fn law_terms<const ENERGY: bool>(
        &self,
        pos: &[V3],
        disc: &DiscState,
        grad: Option<(&mut [V3], f64)>,
        u: &mut [f64],
        v: &mut [f64],
        w: &mut [f64],
    ) -> Result<(f64, [f64; 5]), (usize, SidewallRangeError)> {
        let n = self.n;
        let r = self.radius;
        let inv_r = 1.0 / r;
        let h = self.h;
        let q = rotation(disc.yaw, disc.spin);
        let (u, v, w) = (&mut u[..n], &mut v[..n], &mut w[..n]);
        let (cos, sin) = (&self.cos[..n], &self.sin[..n]);
        self.displacements(&pos[..n], disc, &q, u, v, w);
        let inv_2h = 0.5 / h;
        let mut terms = vec![DensityTerms::default(); n];
        let mut energy = 0.0;
        for (j, t) in terms.iter_mut().enumerate() {
            let jm = if j == 0 { n - 1 } else { j - 1 };
            let jp = if j + 1 == n { 0 } else { j + 1 };
            let du = (u[jp] - u[jm]) * inv_2h;
            *t = self
                .sidewall
                .try_density(u[j], v[j], w[j], du)
                .map_err(|e| (j, e))?;
            if ENERGY {
                energy += t.value;
            }
        }
        let mut force_sum = [0.0; 3];
        let mut torque = [0.0; 3];
        if let Some((g, scale)) = grad {
            let g = &mut g[..n];
            for j in 0..n {
                let jm = if j == 0 { n - 1 } else { j - 1 };
                let jp = if j + 1 == n { 0 } else { j + 1 };
                let t = &terms[j];
                let vu = h * t.d_u - 0.5 * (terms[jp].d_du - terms[jm].d_du);
                let vv = h * t.d_v;
                let vw = h * t.d_w;
                let (cj, sj) = (cos[j], sin[j]);
                let (uj, vj, wj) = (u[j], v[j], w[j]);
                let (gr, t) = node_force(&q, r, inv_r, (cj, sj), (uj, vj, wj), [vu, vv, vw]);
                g[j] = [scale * gr[0], scale * gr[1], scale * gr[2]];
                for k in 0..3 {
                    force_sum[k] += gr[k];
                    torque[k] += t[k];
                }
            }
        }
        let disc_grad = disc_gradient(disc.spin, force_sum, torque);
        Ok((h * energy, disc_grad))
    }

    /// The displacements `u_j, v_j, w_j` (D5.1) of the nodes at `pos` relative to the disc at
    /// `disc`, whose rotation is `q`.
    fn displacements(
        &self,
        pos: &[V3],
        disc: &DiscState,
        q: &[V3; 3],
        u: &mut [f64],
        v: &mut [f64],
        w: &mut [f64],
    ) {
        let inv_r = 1.0 / self.radius;
        let nodes = u.iter_mut().zip(v.iter_mut()).zip(w.iter_mut());
        for ((((uj, vj), wj), p), (&cj, &sj)) in nodes.zip(pos).zip(self.cos.iter().zip(&self.sin))
        {
            let y = mul_t(q, sub(*p, disc.position));
            *uj = (y[0] * cj - y[2] * sj) * inv_r - 1.0;
            *vj = -(y[0] * sj + y[2] * cj) * inv_r;
            *wj = y[1] * inv_r;
        }
    }

    /// [`RingModel::potential_terms`] of the quadratic law, (D5.4) with the coefficients inline.
    fn quadratic_terms<const ENERGY: bool>(
        &self,
        pos: &[V3],
        disc: &DiscState,
        grad: Option<(&mut [V3], f64)>,
        u: &mut [f64],
        v: &mut [f64],
        w: &mut [f64],
    ) -> (f64, [f64; 5]) {
        let n = self.n;
        let r = self.radius;
        let inv_r = 1.0 / r;
        let h = self.h;
        let c = &self.coefficients;
        let q = rotation(disc.yaw, disc.spin);
        let (u, v, w) = (&mut u[..n], &mut v[..n], &mut w[..n]);
        let (cos, sin) = (&self.cos[..n], &self.sin[..n]);
        self.displacements(&pos[..n], disc, &q, u, v, w);
        let inv_2h = 0.5 / h;
        let mut energy = 0.0;
        let mut force_sum = [0.0; 3];
        let mut torque = [0.0; 3];
        let mut grad = grad.map(|(g, scale)| (&mut g[..n], scale));
        // u, v at j − 1 and j + 1, carried along.
        let (mut um, mut vm) = (u[n - 1], v[n - 1]);
        for j in 0..n {
            let jp = if j + 1 == n { 0 } else { j + 1 };
            let (up, vp) = (u[jp], v[jp]);
            let du = (up - um) * inv_2h;
            let dv = (vp - vm) * inv_2h;
            let (uj, vj, wj) = (u[j], v[j], w[j]);
            (um, vm) = (uj, vj);
            if ENERGY {
                energy += c.n0 * uj
                    + 0.5 * (c.n1 * uj * uj + c.n2 * vj * vj + c.n3 * wj * wj)
                    + c.n12 * du * vj;
            }
            if let Some((g, scale)) = grad.as_mut() {
                let vu = h * (c.n0 + c.n1 * uj - c.n12 * dv);
                let vv = h * (c.n2 * vj + c.n12 * du);
                let vw = h * c.n3 * wj;
                let (cj, sj) = (cos[j], sin[j]);
                let (gr, t) = node_force(&q, r, inv_r, (cj, sj), (uj, vj, wj), [vu, vv, vw]);
                g[j] = [*scale * gr[0], *scale * gr[1], *scale * gr[2]];
                for k in 0..3 {
                    force_sum[k] += gr[k];
                    torque[k] += t[k];
                }
            }
        }
        let disc_grad = disc_gradient(disc.spin, force_sum, torque);
        (h * energy, disc_grad)
    }

    /// The applied generalized forces `[F_X1, F_X2, F_X3, M3, M2]` at yaw `yaw`.
    pub(crate) fn applied(&self, yaw: f64) -> [f64; 5] {
        generalized_forces(&self.loads, yaw)
    }

    /// Computes the accelerations of the unconstrained forces into the state's cache.
    ///
    /// Errors: [`DynamicsError::SidewallOutOfRange`] when a node leaves the range of the sidewall
    /// law (the cache is then left invalid), [`DynamicsError::NonFinite`] when the sidewall's
    /// resultants are not finite (a non-finite force makes them so).
    pub(crate) fn accelerations(
        &self,
        state: &mut State,
        u: &mut [f64],
        v: &mut [f64],
        w: &mut [f64],
    ) -> Result<(), DynamicsError> {
        let im = -1.0 / self.m_node;
        let accel = Some((state.accel.as_mut_slice(), im));
        let (_, dg) = self
            .potential_terms::<false>(&state.pos, &state.disc, accel, u, v, w)
            .map_err(|(node, reason)| {
                state.accel_valid = false;
                DynamicsError::SidewallOutOfRange {
                    time: state.time,
                    node,
                    reason,
                }
            })?;
        let f = self.applied(state.disc.yaw);
        let inertia = [
            self.disc_mass,
            self.disc_mass,
            self.disc_mass,
            self.disc_j1,
            self.disc_j2,
        ];
        for k in 0..5 {
            state.disc_accel[k] = (f[k] - dg[k]) / inertia[k];
        }
        state.disc_grad = dg;
        state.accel_valid = true;
        if dg.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(DynamicsError::NonFinite { time: state.time })
        }
    }

    fn check_nodes(&self, state: &State) -> Result<(), DynamicsError> {
        if state.pos.len() == self.n {
            Ok(())
        } else {
            Err(DynamicsError::LengthMismatch {
                field: "state nodes",
                expected: self.n,
                got: state.pos.len(),
            })
        }
    }

    /// The discrete potential `V` of (D5.4), J (the pressure and sidewall energy `Π_p`): NaN if
    /// the state has the wrong number of nodes, `+∞` if a node is outside the range of the
    /// sidewall law (no arc reaches it, D1.16).
    pub fn potential_energy(&self, state: &State) -> f64 {
        let n = state.pos.len();
        let (mut u, mut v, mut w) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        if self.check_nodes(state).is_err() {
            return f64::NAN;
        }
        self.potential(&state.pos, &state.disc, None, &mut u, &mut v, &mut w)
            .map_or(f64::INFINITY, |(energy, _)| energy)
    }

    /// `∂V/∂R_j` (N, one per node) and `[∂V/∂X1, ∂V/∂X2, ∂V/∂X3, ∂V/∂β, ∂V/∂θ]` (N, N·m) of the
    /// potential (D5.4): the sidewall forces on the tread (reversed) and their resultants on the
    /// disc. `None` if the state has the wrong number of nodes or a node outside the range of
    /// the sidewall law.
    pub fn potential_gradient(&self, state: &State) -> Option<(Vec<[f64; 3]>, [f64; 5])> {
        self.check_nodes(state).ok()?;
        let n = self.n;
        let (mut u, mut v, mut w) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut g = vec![[0.0; 3]; n];
        let (_, dg) = self
            .potential(
                &state.pos,
                &state.disc,
                Some(&mut g),
                &mut u,
                &mut v,
                &mut w,
            )
            .ok()?;
        Some((g, dg))
    }

    /// Kinetic energy `T` of (D5.3), J.
    pub fn kinetic_energy(&self, state: &State) -> f64 {
        let d = &state.disc;
        let nodes: f64 = state.vel.iter().map(|x| dot(*x, *x)).sum();
        0.5 * (self.m_node * nodes
            + self.disc_mass * dot(d.velocity, d.velocity)
            + self.disc_j1 * d.yaw_rate * d.yaw_rate
            + self.disc_j2 * d.spin_rate * d.spin_rate)
    }

    /// Total energy `T + V − F·X − M2 θ − M3 β`, J. Conserved by the exact motion with no
    /// contact when `F1 = F2 = 0` or the yaw stays constant (the applied `F1, F2` turn with β
    /// and then do non-potential work); `P`, `M2`, `M3` are always accounted for.
    pub fn energy(&self, state: &State) -> f64 {
        let d = &state.disc;
        let f = self.applied(d.yaw);
        let work = f[0] * d.position[0]
            + f[1] * d.position[1]
            + f[2] * d.position[2]
            + f[3] * d.yaw
            + f[4] * d.spin;
        self.kinetic_energy(state) + self.potential_energy(state) - work
    }

    /// `max_k |c_k| / ℓ0²`, the relative violation of the link constraints (D5.6).
    pub fn constraint_residual(&self, state: &State) -> f64 {
        constraints::residual(&state.pos, self.l0sq)
    }

    /// The relative tread displacements `(u_j, v_j, w_j)` of (D5.1) at the nodes.
    pub fn tread_displacements(&self, state: &State) -> TreadSamples {
        let n = state.pos.len();
        let (mut u, mut v, mut w) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        if self.check_nodes(state).is_ok() {
            // The displacements are written also when a node is outside the law's range.
            let _ = self.potential(&state.pos, &state.disc, None, &mut u, &mut v, &mut w);
        }
        TreadSamples {
            phi: (0..n).map(|j| self.h * j as f64).collect(),
            u,
            v,
            w,
        }
    }

    /// The link tensions `T_k = 2μ_kℓ0` (N) of the exact motion at `state` (D5.6): the
    /// multipliers of the index-1 form, `J M⁻¹ Jᵀ μ = J M⁻¹ F + 2|Δ̇_k|²`, one cyclic tridiagonal
    /// solve. Link k joins nodes k and k+1. `None` if the state has the wrong number of nodes or
    /// a node outside the range of the sidewall law.
    pub fn link_tensions(&self, state: &State) -> Option<Vec<f64>> {
        self.check_nodes(state).ok()?;
        let n = self.n;
        let mut st = state.clone();
        let (mut u, mut v, mut w) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        if let Err(DynamicsError::SidewallOutOfRange { .. }) =
            self.accelerations(&mut st, &mut u, &mut v, &mut w)
        {
            return None;
        }
        let mut l = vec![[0.0; 3]; n];
        constraints::links(&st.pos, &mut l);
        let rhs: Vec<f64> = (0..n)
            .map(|k| {
                let kp = (k + 1) % n;
                let dd = sub(st.vel[kp], st.vel[k]);
                2.0 * dot(l[k], sub(st.accel[kp], st.accel[k])) + 2.0 * dot(dd, dd)
            })
            .collect();
        let mut ws = LinkSolver::new(n);
        ws.solve_symmetric(&l, Uniform(1.0 / self.m_node), |b| b.copy_from_slice(&rhs));
        let l0 = self.link_length();
        Some(ws.multipliers().iter().map(|mu| 2.0 * mu * l0).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Tyre;
    use crate::sidewall::Reading;

    /// D5.4a reduces to D5.4: the generic path through the density, fed the quadratic law, gives
    /// the inline path's energy and forces to round-off (1e-13 relative; the sums are ordered
    /// differently, so not bit for bit).
    #[test]
    fn the_density_path_of_the_quadratic_law_is_the_inline_path() {
        let t = Tyre::preset("passenger").unwrap();
        let model =
            RingModel::new(&RollingTyre::new(&t, Reading::Consistent), t.mass(), 16).unwrap();
        let n = model.nodes();
        let mut f = TreadField::zeros(n);
        for j in 0..n {
            let p = model.spacing() * j as f64;
            f.u[j] = 0.02 * (2.0 * p).sin();
            f.v[j] = 0.01 * (3.0 * p).cos() + 0.003;
            f.w[j] = 0.015 * (p + 0.4).cos();
        }
        let disc = DiscState {
            position: [0.01, 0.0, -0.02],
            yaw: 0.1,
            spin: 0.5,
            ..DiscState::default()
        };
        let st = model.state_from_tread(disc, &f).unwrap();
        let (mut u, mut v, mut w) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut g1, mut g2) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
        let (e1, d1) = model.quadratic_terms::<true>(
            &st.pos,
            &st.disc,
            Some((&mut g1, 1.0)),
            &mut u,
            &mut v,
            &mut w,
        );
        let (e2, d2) = model
            .law_terms::<true>(
                &st.pos,
                &st.disc,
                Some((&mut g2, 1.0)),
                &mut u,
                &mut v,
                &mut w,
            )
            .unwrap();
        let scale = g1.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
        assert!((e1 - e2).abs() <= 1e-13 * e1.abs());
        for (a, b) in g1.iter().flatten().zip(g2.iter().flatten()) {
            assert!((a - b).abs() <= 1e-13 * scale, "{a} vs {b}");
        }
        for (a, b) in d1.iter().zip(d2) {
            assert!((a - b).abs() <= 1e-13 * scale.max(a.abs()), "{a} vs {b}");
        }
    }
}
