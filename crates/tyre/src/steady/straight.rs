//! Problem E (D3.10): the exact solution of the linearised straight-rolling problem at a slip
//! angle. For fixed contact edges `(α1, α2)` the in-plane problem is a 10×10 linear system
//! (continuity of U, V, the U′- and V′-jumps (D3.8) and the no-kink condition (2.5) at both
//! edges) for the free-arc coefficients, `d1, d2` and `ν1k, ν3k`; the edges are then found by a
//! damped Newton iteration on the exact resultants `(P, F1)` (D3.9). The lateral problem is a
//! 5×5 linear system (continuity of W, the W′-jumps, and the closure D3.11 or the prescribed
//! `F2` of the paper).
//!
//! Backward rolling (`Ω < 0`). Material moves towards decreasing α (D3.1 with `α̇ = Ω < 0`), so
//! α2 is the leading edge. The contact kinematics (D3.3, with `c = rΩ` signed) are unchanged;
//! in the jump conditions (D3.8) the speed enters as `φ̇_k p = −Ω·ρr³ΩU′ = −g0 U′`, even in Ω,
//! and the free-arc equations (D3.6) contain `g0 = ρr³Ω²` only. So the in-plane problem is the
//! same in both directions, and the only change is the closure: `[W']_2 = 0` at α2, i.e.
//! `W'_f(α2) = −sin ε`. The result is the mirror image `α → −α`, `V → −V`, `ε → −ε`,
//! `F1 → −F1` of forward rolling: `F2(backward, ε) = −F2(forward, ε)`,
//! `M3(backward, ε) = M3(forward, ε)` (tested below).

use std::f64::consts::{PI, TAU};

use super::contact::{
    contact_parts, inplane_resultants, lateral_resultants_ground, ContactInPlane, ContactLateral,
    Geometry, LateralShape,
};
use super::free_arc::{tension_perturbation, InPlaneBasis, InPlaneRoots, LateralBasis};
use super::linalg;
use super::{
    Characteristics, Direction, DiscLoads, EdgeReaction, LateralClosure, OperatingPoint,
    RollingTyre, SteadyError, SteadyMethod, SteadyState, TreadShape, ValidityWarning,
};
use crate::stiffness::Coefficients;

/// Samples of the tread shape around the circumference.
const SHAPE_SAMPLES: usize = 361;
/// Samples of the distributed contact reactions.
const CONTACT_SAMPLES: usize = 33;
/// Threshold of the linear-validity indicators.
const INDICATOR_LIMIT: f64 = 0.1;
/// Slip angle beyond which the linear lateral theory is doubtful, rad (5°).
const SLIP_LIMIT: f64 = 5.0 * PI / 180.0;
/// Contact half-angle beyond which the small-angle picture is doubtful, rad.
const HALF_ANGLE_LIMIT: f64 = 0.5;

/// The constants of one solve: tyre, speed and slip angle (step 1 of the implementation notes).
#[derive(Debug, Clone, Copy)]
pub(super) struct Model {
    pub(super) n: Coefficients,
    pub(super) r: f64,
    pub(super) roots: InPlaneRoots,
    pub(super) gamma: f64,
    pub(super) g0: f64,
    /// In-plane contact kinematics.
    pub(super) geometry: Geometry,
    /// Lateral contact field.
    pub(super) shape: LateralShape,
    /// `[A, B]` of the free-arc particular solution `W_p = A + B cos α` (zero when straight).
    pub(super) particular: [f64; 2],
    /// Inertial part of the applied `F2`, N (`mRω²` on the circle, zero when straight).
    pub(super) inertia_f2: f64,
}

impl Model {
    /// Checks the tyre (`n0 < 0 < n3`, stable potential D1.11a, distinct roots) and builds the
    /// constants.
    pub(super) fn new(
        tyre: &RollingTyre,
        speed: f64,
        slip_angle: f64,
    ) -> Result<Self, SteadyError> {
        let n = tyre.coefficients;
        let r = tyre.tread_radius;
        let finite = n.to_array().iter().all(|v| v.is_finite());
        if !(finite && r.is_finite() && r > 0.0) {
            return Err(SteadyError::UnsuitableTyre {
                reason: format!(
                    "coefficients {:?} and tread radius {r} m must be finite, r > 0",
                    n
                ),
            });
        }
        if !(n.n0 < 0.0 && n.n3 > 0.0) {
            return Err(SteadyError::UnsuitableTyre {
                reason: format!(
                    "need n0 < 0 < n3 (inflated tread in tension, positive lateral stiffness); \
                     n0 = {} N·m, n3 = {} N·m",
                    n.n0, n.n3
                ),
            });
        }
        let stability = tyre.derived().stability;
        if !stability.is_stable() {
            return Err(SteadyError::UnsuitableTyre {
                reason: format!(
                    "the second-order potential is not positive definite (D1.11a): in-plane \
                     minimum {} N·m at m = {}, lateral minimum {} N·m at m = {}",
                    stability.in_plane_min,
                    stability.in_plane_min_mode,
                    stability.lateral_min,
                    stability.lateral_min_mode
                ),
            });
        }
        if !(tyre.tread_density.is_finite() && tyre.tread_density >= 0.0) {
            return Err(SteadyError::UnsuitableTyre {
                reason: format!(
                    "tread density {} kg/m must be finite and ≥ 0",
                    tyre.tread_density
                ),
            });
        }
        Ok(Self {
            n,
            r,
            roots: InPlaneRoots::new(&n)?,
            gamma: (-n.n3 / n.n0).sqrt(),
            g0: tyre.g0(speed),
            geometry: Geometry::Straight {
                cos_eps: slip_angle.cos(),
            },
            shape: LateralShape::Straight {
                sin_eps: slip_angle.sin(),
            },
            particular: [0.0; 2],
            inertia_f2: 0.0,
        })
    }

    /// Free-arc end `2π + α1` (leading-edge free point) and start `α2`.
    fn arc(edges: [f64; 2]) -> (f64, f64) {
        (edges[1], TAU + edges[0])
    }
}

/// The in-plane state for fixed edges.
#[derive(Debug, Clone, Copy)]
pub(super) struct InPlane {
    pub(super) edges: [f64; 2],
    pub(super) basis: InPlaneBasis,
    pub(super) coef: [f64; 4],
    pub(super) contact: ContactInPlane,
    pub(super) nu1: [f64; 2],
    pub(super) nu3: [f64; 2],
    pub(super) f1: f64,
    pub(super) p: f64,
    pub(super) m2: f64,
}

impl InPlane {
    /// `[V, V', V'', V''', V'''']` of the free arc at `x`.
    pub(super) fn v_free(&self, x: f64) -> [f64; 5] {
        let b = self.basis.eval(x);
        b.map(|row| (0..4).map(|j| row[j] * self.coef[j]).sum())
    }
}

/// Edge `k`: angle, free-side point and `σ_k` (D3.1).
fn edge_data(edges: [f64; 2], k: usize) -> (f64, f64, f64) {
    let (a, b) = Model::arc(edges);
    if k == 0 {
        (edges[0], b, 1.0)
    } else {
        (edges[1], a, -1.0)
    }
}

/// Step 2 of the implementation notes: the 10×10 in-plane system for fixed edges, then the
/// resultants (step 3). Unknowns `[c_1..c_4, d1, d2, ν11, ν12, ν31, ν32]`. `None` if singular.
pub(super) fn solve_inplane(model: &Model, edges: [f64; 2]) -> Option<InPlane> {
    let (n, r, g0) = (&model.n, model.r, model.g0);
    let (arc_a, arc_b) = Model::arc(edges);
    let basis = InPlaneBasis::new(&model.roots, arc_a, arc_b);
    let mut a = [[0.0; 10]; 10];
    let mut rhs = [0.0; 10];
    for k in 0..2 {
        let (ak, xf, sg) = edge_data(edges, k);
        let bf = basis.eval(xf);
        let [uc, vc, upc, vpc] = contact_parts(ak, &model.geometry);
        let (i_nu1, i_nu3) = (6 + k, 8 + k);
        let row = 5 * k;
        // (i) V_f = V_c.
        for j in 0..4 {
            a[row][j] = bf[0][j];
        }
        a[row][4] = -vc[1];
        a[row][5] = -vc[2];
        rhs[row] = vc[0];
        // (ii) U_f = −V'_f = U_c.
        for j in 0..4 {
            a[row + 1][j] = -bf[1][j];
        }
        a[row + 1][4] = -uc[1];
        a[row + 1][5] = -uc[2];
        rhs[row + 1] = uc[0];
        // (iii) ν1k line of (D3.8): g0σ(U'_c − U'_f) + σ(n0 − g0)(V − U')_f − rν1k = 0,
        // with U'_f = −V''_f.
        for j in 0..4 {
            a[row + 2][j] = g0 * sg * bf[2][j] + sg * (n.n0 - g0) * (bf[0][j] + bf[2][j]);
        }
        a[row + 2][4] = g0 * sg * upc[1];
        a[row + 2][5] = g0 * sg * upc[2];
        a[row + 2][i_nu1] = -r;
        rhs[row + 2] = -g0 * sg * upc[0];
        // (iv) ν3k line of (D3.8): g0σ(V'_c − V'_f) − σ(n0 − g0 + ν_f) + rν3k = 0, ν_f (D3.6a).
        for j in 0..4 {
            let nuf = tension_perturbation(n, bf[1][j], bf[3][j]);
            a[row + 3][j] = -g0 * sg * bf[1][j] - sg * nuf;
        }
        a[row + 3][4] = g0 * sg * vpc[1];
        a[row + 3][5] = g0 * sg * vpc[2];
        a[row + 3][i_nu3] = r;
        rhs[row + 3] = -g0 * sg * vpc[0] + sg * (n.n0 - g0);
        // (v) (2.5): ν1k cos α_k + ν3k sin α_k = 0.
        let (s, c) = ak.sin_cos();
        a[row + 4][i_nu1] = c;
        a[row + 4][i_nu3] = s;
    }
    let z = linalg::solve(a, rhs)?;
    let contact = ContactInPlane {
        geometry: model.geometry,
        d1: z[4],
        d2: z[5],
    };
    let nu1 = [z[6], z[7]];
    let nu3 = [z[8], z[9]];
    let (f1, p, m2) = inplane_resultants(n, r, &contact, edges, nu1, nu3);
    Some(InPlane {
        edges,
        basis,
        coef: [z[0], z[1], z[2], z[3]],
        contact,
        nu1,
        nu3,
        f1,
        p,
        m2,
    })
}

/// Step 4: damped quasi-Newton on `(ℓ, m) = ((α2 − α1)/2, (α1 + α2)/2)` for `(P, F1)`.
///
/// Start: the corrected first order (D3.23), `ℓ0 = −Pr/(2n0)` (capped at 0.5 rad), which
/// overestimates by up to 5× (D3.15); one evaluation at ℓ0 then fits `P ≈ c1ℓ + c3ℓ³` with
/// the first-order `c1 = −2n0/r` (the cubic is the sidewall radial stiffness, D3.15) and
/// restarts from its root. Iteration: a forward-difference Jacobian, then Broyden updates
/// (re-computed whenever the line search fails), steps limited to a factor of two in ℓ, and
/// backtracking on the residual norm.
pub(super) fn solve_edges(model: &Model, load: f64, f1: f64) -> Result<InPlane, SteadyError> {
    let fail = |reason: String| SteadyError::NoConvergence {
        reason,
        load,
        longitudinal_force: f1,
    };
    let scale = load.max(f1.abs());
    let eval = |l: f64, m: f64| -> Option<(InPlane, [f64; 2])> {
        if !(l > 0.0 && l < 0.5 * PI && (m - l) > -0.5 * PI && (m + l) < 0.5 * PI) {
            return None;
        }
        let ip = solve_inplane(model, [m - l, m + l])?;
        let res = [(ip.p - load) / scale, (ip.f1 - f1) / scale];
        res.iter().all(|v| v.is_finite()).then_some((ip, res))
    };
    let norm = |r: [f64; 2]| r[0].hypot(r[1]);
    let c1 = -2.0 * model.n.n0 / model.r;
    let mut l = (load / c1).min(0.5);
    let mut m = 0.0;
    let mut start = None;
    for _ in 0..60 {
        if let Some(v) = eval(l, m) {
            start = Some(v);
            break;
        }
        l *= 0.5;
    }
    let (mut cur, mut res) = start.ok_or_else(|| fail("no admissible starting contact".into()))?;
    // Cubic fit along m = 0.
    let c3 = (cur.p - c1 * l) / l.powi(3);
    if c3 > 0.0 && c3.is_finite() {
        let mut x = l.min(load / c1);
        for _ in 0..50 {
            let dx = (c1 * x + c3 * x.powi(3) - load) / (c1 + 3.0 * c3 * x * x);
            x -= dx;
            if dx.abs() < 1e-14 * x {
                break;
            }
        }
        if let Some((ip, r)) = eval(x, m) {
            if norm(r) < norm(res) {
                l = x;
                cur = ip;
                res = r;
            }
        }
    }
    let mut jac: Option<[[f64; 2]; 2]> = None;
    for _ in 0..100 {
        if norm(res) < 1e-14 {
            return Ok(cur);
        }
        let fresh = jac.is_none();
        let j = match jac {
            Some(j) => j,
            None => {
                let h = 1e-7 * l;
                let err = || fail("Jacobian evaluation failed".into());
                let (_, rl) = eval(l + h, m).ok_or_else(err)?;
                let (_, rm) = eval(l, m + h).ok_or_else(err)?;
                [
                    [(rl[0] - res[0]) / h, (rm[0] - res[0]) / h],
                    [(rl[1] - res[1]) / h, (rm[1] - res[1]) / h],
                ]
            }
        };
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if !(det.is_finite() && det != 0.0) {
            if !fresh {
                jac = None;
                continue;
            }
            return Err(fail(format!(
                "singular Jacobian at α = [{}, {}]",
                m - l,
                m + l
            )));
        }
        let mut dl = -(j[1][1] * res[0] - j[0][1] * res[1]) / det;
        let mut dm = -(-j[1][0] * res[0] + j[0][0] * res[1]) / det;
        // Limit the step: ℓ by a factor of two, m by ℓ.
        let limit = (dl.abs() / (0.5 * l)).max(dm.abs() / l).max(1.0);
        dl /= limit;
        dm /= limit;
        let mut t = 1.0;
        let mut accepted = None;
        for _ in 0..40 {
            if let Some((ip, r)) = eval(l + t * dl, m + t * dm) {
                if norm(r) < norm(res) || norm(r) < 1e-14 {
                    accepted = Some((ip, r));
                    break;
                }
            }
            t *= 0.5;
        }
        match accepted {
            Some((ip, r)) => {
                // Broyden's update J += (y − J s) sᵀ / sᵀs.
                let sv = [t * dl, t * dm];
                let y = [r[0] - res[0], r[1] - res[1]];
                let ss = sv[0] * sv[0] + sv[1] * sv[1];
                let mut jn = j;
                for (row, yi) in jn.iter_mut().zip(y) {
                    let u = (yi - (row[0] * sv[0] + row[1] * sv[1])) / ss;
                    row[0] += u * sv[0];
                    row[1] += u * sv[1];
                }
                jac = Some(jn);
                l += sv[0];
                m += sv[1];
                cur = ip;
                res = r;
            }
            None if !fresh => jac = None,
            None if norm(res) < 1e-11 => return Ok(cur),
            None => {
                return Err(fail(format!(
                    "line search failed at α = [{}, {}], residual {:e}",
                    m - l,
                    m + l,
                    norm(res)
                )))
            }
        }
    }
    if norm(res) < 1e-11 {
        Ok(cur)
    } else {
        Err(fail(format!("100 Newton steps, residual {:e}", norm(res))))
    }
}

/// The lateral state: `W = P e^{−γ(α−α_a)} + Q e^{−γ(α_b−α)} + W_p` on the free arc, with
/// `W_p = A + B cos α` (`particular = [A, B]`, zero in straight rolling).
#[derive(Debug, Clone, Copy)]
pub(super) struct Lateral {
    pub(super) basis: LateralBasis,
    pub(super) pq: [f64; 2],
    pub(super) contact: ContactLateral,
    pub(super) nu2: [f64; 2],
    pub(super) particular: [f64; 2],
}

impl Lateral {
    /// `(W_p, W_p')` at `x`.
    pub(super) fn w_particular(&self, x: f64) -> (f64, f64) {
        let [a, b] = self.particular;
        (a + b * x.cos(), -b * x.sin())
    }

    /// `(∫W_p, ∫W_p sin α)` over the free arc, exactly.
    pub(super) fn particular_integrals(&self) -> (f64, f64) {
        let [a, b] = self.particular;
        let (x0, x1) = (self.basis.a, self.basis.b);
        (
            a * (x1 - x0) + b * (x1.sin() - x0.sin()),
            -a * (x1.cos() - x0.cos()) + 0.5 * b * (x1.sin().powi(2) - x0.sin().powi(2)),
        )
    }

    /// `[W, W', W'']` of the free arc at `x`.
    #[cfg(test)]
    pub(super) fn w_free(&self, x: f64) -> [f64; 3] {
        let b = self.basis.eval(x);
        let [pa, pb] = self.particular;
        let wp = [pa + pb * x.cos(), -pb * x.sin(), -pb * x.cos()];
        let mut out = b.map(|row| row[0] * self.pq[0] + row[1] * self.pq[1]);
        for (o, p) in out.iter_mut().zip(wp) {
            *o += p;
        }
        out
    }

    /// `−(n3/r)∮W` (D3.9a), exact; the lateral force on the disc apart from its inertia.
    pub(super) fn f2_ring(&self, n: &Coefficients, r: f64, edges: [f64; 2]) -> f64 {
        let ints = self.basis.integrals();
        let free =
            ints[0][0] * self.pq[0] + ints[0][1] * self.pq[1] + self.particular_integrals().0;
        -n.n3 / r * (free + self.contact.integral(edges[0], edges[1]))
    }

    /// The consistent-linear `M3` of (D3.18):
    /// `∫_free (n3 − n0) W sin α + ∫_contact (n3 α − n0 sin α) W`.
    pub(super) fn m3_linear(&self, n: &Coefficients, edges: [f64; 2]) -> f64 {
        let ints = self.basis.integrals();
        let free =
            ints[1][0] * self.pq[0] + ints[1][1] * self.pq[1] + self.particular_integrals().1;
        (n.n3 - n.n0) * free + self.contact.moment_linear(n, edges[0], edges[1])
    }
}

/// Step 5: the 5×5 lateral system `[P_W, Q_W, d3, ν21, ν22]` for the contact field
/// `W_c = base(α) + d3` of `shape` and the free field `W_h + W_p` (`W_p` the particular
/// solution of the model, zero in straight rolling, D4.4 on the circle).
pub(super) fn solve_lateral(
    model: &Model,
    edges: [f64; 2],
    shape: LateralShape,
    closure: LateralClosure,
    direction: Direction,
) -> Option<Lateral> {
    let (n, r, g0) = (&model.n, model.r, model.g0);
    let (arc_a, arc_b) = Model::arc(edges);
    let basis = LateralBasis {
        gamma: model.gamma,
        a: arc_a,
        b: arc_b,
    };
    let template = Lateral {
        basis,
        pq: [0.0; 2],
        contact: ContactLateral { shape, d3: 0.0 },
        nu2: [0.0; 2],
        particular: model.particular,
    };
    let mut a = [[0.0; 5]; 5];
    let mut rhs = [0.0; 5];
    for k in 0..2 {
        let (ak, xf, sg) = edge_data(edges, k);
        let bf = basis.eval(xf);
        let (wp0, wp1) = template.w_particular(xf);
        // Continuity: W_f = W_c = base(α_k) + d3.
        a[2 * k][0] = bf[0][0];
        a[2 * k][1] = bf[0][1];
        a[2 * k][2] = -1.0;
        rhs[2 * k] = template.contact.base(ak) - wp0;
        // ν2k line of (D3.8): rν2k = σ[g0(W'_c − W'_f) − (n0 − g0)W'_f] = σ(g0 W'_c − n0 W'_f).
        a[2 * k + 1][0] = sg * n.n0 * bf[1][0];
        a[2 * k + 1][1] = sg * n.n0 * bf[1][1];
        a[2 * k + 1][3 + k] = r;
        rhs[2 * k + 1] = sg * g0 * template.contact.wp(ak) - sg * n.n0 * wp1;
    }
    match closure {
        LateralClosure::LeadingEdge => {
            // (D3.11): W'_f = W'_c at the leading edge (α1 forward, α2 backward).
            let (xf, ak) = match direction {
                Direction::Forward => (arc_b, edges[0]),
                Direction::Backward => (arc_a, edges[1]),
            };
            let bf = basis.eval(xf);
            a[4][0] = bf[1][0];
            a[4][1] = bf[1][1];
            rhs[4] = template.contact.wp(ak) - template.w_particular(xf).1;
        }
        LateralClosure::Paper { lateral_force } => {
            // F2 = F_inertia − (n3/r)∮W (D3.9a; identical to the ground route −ν21 − ν22 −
            // (n3/r)∫W_c in straight rolling).
            let [a1, a2] = edges;
            let ints = basis.integrals();
            let k = -n.n3 / r;
            a[4][0] = k * ints[0][0];
            a[4][1] = k * ints[0][1];
            a[4][2] = k * (a2 - a1);
            rhs[4] = lateral_force
                - model.inertia_f2
                - k * (template.contact.base_integral(a1, a2) + template.particular_integrals().0);
        }
    }
    let z = linalg::solve(a, rhs)?;
    Some(Lateral {
        pq: [z[0], z[1]],
        contact: ContactLateral { shape, d3: z[2] },
        nu2: [z[3], z[4]],
        ..template
    })
}

pub(super) fn invalid(
    field: &'static str,
    value: f64,
    unit: &'static str,
    range: &'static str,
) -> SteadyError {
    SteadyError::InvalidInput {
        field,
        value,
        unit,
        range,
    }
}

/// Checks the operating point of a straight-rolling solve.
pub(super) fn validate(point: &OperatingPoint) -> Result<(), SteadyError> {
    if !(point.load.is_finite() && point.load > 0.0) {
        return Err(invalid("load", point.load, "N", "finite and > 0"));
    }
    if !(point.slip_angle.is_finite() && point.slip_angle.abs() < 0.5 * PI) {
        return Err(invalid(
            "slip-angle",
            point.slip_angle,
            "rad",
            "finite, |ε| < π/2",
        ));
    }
    if !(point.speed.is_finite() && point.speed >= 0.0) {
        return Err(invalid("speed", point.speed, "m/s", "finite and ≥ 0"));
    }
    if !point.longitudinal_force.is_finite() {
        return Err(invalid(
            "longitudinal-force",
            point.longitudinal_force,
            "N",
            "finite",
        ));
    }
    if let LateralClosure::Paper { lateral_force } = point.closure {
        if !lateral_force.is_finite() {
            return Err(invalid("lateral-force", lateral_force, "N", "finite"));
        }
    }
    Ok(())
}

/// The full solution with its internal pieces (for the outputs and the residual tests).
#[derive(Debug, Clone, Copy)]
pub(super) struct Solution {
    pub(super) model: Model,
    pub(super) inplane: InPlane,
    pub(super) lateral: Lateral,
}

/// Steps 1–5 without the output assembly.
pub(super) fn solve_raw(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<Solution, SteadyError> {
    validate(point)?;
    if let Some(radius) = point.path_radius {
        return Err(invalid(
            "path-radius",
            radius,
            "m",
            "none: the exact solver handles straight rolling only (circle not implemented)",
        ));
    }
    let model = Model::new(tyre, point.speed, point.slip_angle)?;
    let inplane = solve_edges(&model, point.load, point.longitudinal_force)?;
    let lateral = solve_lateral(
        &model,
        inplane.edges,
        model.shape,
        point.closure,
        point.direction,
    )
    .ok_or_else(|| SteadyError::NoConvergence {
        reason: "the lateral system (5×5) is singular".into(),
        load: point.load,
        longitudinal_force: point.longitudinal_force,
    })?;
    Ok(Solution {
        model,
        inplane,
        lateral,
    })
}

/// Problem E (D3.10) for straight rolling: every field of [`SteadyState`].
pub(super) fn solve_exact(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<SteadyState, SteadyError> {
    let sol = solve_raw(tyre, point)?;
    Ok(assemble(&sol, point))
}

/// Step 6: outputs, samples and warnings.
pub(super) fn assemble(sol: &Solution, point: &OperatingPoint) -> SteadyState {
    let Solution {
        model,
        inplane: ip,
        lateral: lat,
    } = sol;
    let (n, r) = (&model.n, model.r);
    let [a1, a2] = ip.edges;
    let (arc_a, arc_b) = Model::arc(ip.edges);
    let f2 = model.inertia_f2 + lat.f2_ring(n, r, ip.edges);
    let m3_lin = lat.m3_linear(n, ip.edges);
    let (_, m3_ground) = lateral_resultants_ground(
        n,
        r,
        &ip.contact,
        &lat.contact,
        ip.edges,
        ip.nu1,
        lat.nu2,
        ip.nu3,
    );
    let loads = DiscLoads {
        f1: ip.f1,
        f2,
        p: ip.p,
        m2: ip.m2,
        m3: m3_lin,
    };
    let edge_reactions = [0, 1].map(|k| EdgeReaction {
        alpha: ip.edges[k],
        nu1: ip.nu1[k],
        nu2: lat.nu2[k],
        nu3: ip.nu3[k],
    });
    let contact_reactions = (0..CONTACT_SAMPLES)
        .map(|i| {
            let al = a1 + (a2 - a1) * i as f64 / (CONTACT_SAMPLES - 1) as f64;
            let (mu1, mu3) = ip.contact.mu13(n, r, al);
            [al, mu1, n.n3 * lat.contact.w(al) / r, mu3]
        })
        .collect();

    // Shape: contact samples [α1, α2], then the free arc (α2, 2π + α1].
    let tension_at = |x: f64| {
        let v = ip.v_free(x);
        (model.g0 - n.n0 - tension_perturbation(n, v[1], v[3])) / r
    };
    let nc = (((a2 - a1) / TAU * (SHAPE_SAMPLES - 1) as f64).round() as usize)
        .clamp(2, SHAPE_SAMPLES - 2);
    let nf = SHAPE_SAMPLES - nc;
    let mut shape = TreadShape::default();
    for i in 0..nc {
        let al = a1 + (a2 - a1) * i as f64 / (nc - 1) as f64;
        let [u, v, _, _] = ip.contact.fields(al);
        shape.alpha.push(al);
        shape.radial.push(u);
        shape.circumferential.push(v);
        shape.lateral.push(lat.contact.w(al));
        shape.in_contact.push(true);
        shape.tension.push(match i {
            0 => Some(tension_at(arc_b)),
            _ if i == nc - 1 => Some(tension_at(arc_a)),
            _ => None,
        });
    }
    let mut nu_max = 0.0_f64;
    let h = (arc_b - arc_a) / nf as f64;
    let vs = ip.basis.sample(&ip.coef, arc_a, h, nf);
    let ws = lat.basis.sample(lat.pq, arc_a, h, nf);
    for (i, (v, w)) in vs.iter().zip(ws).enumerate() {
        // The last sample is the leading edge's free side, exactly.
        let al = if i + 1 == nf {
            arc_b
        } else {
            arc_a + h * (i + 1) as f64
        };
        let nu = tension_perturbation(n, v[1], v[3]);
        nu_max = nu_max.max(nu.abs());
        shape.alpha.push(al);
        shape.radial.push(-v[1]);
        shape.circumferential.push(v[0]);
        shape.lateral.push(w + lat.w_particular(al).0);
        shape.in_contact.push(false);
        shape.tension.push(Some((model.g0 - n.n0 - nu) / r));
    }

    // Warnings.
    let mut warnings = Vec::new();
    let radial = (n.n1 + n.n12) * ip.contact.d2 / n.n0.abs();
    if radial.abs() > INDICATOR_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "(n1 + n12) d2 / |n0|".into(),
            value: radial,
            limit: INDICATOR_LIMIT,
            message: format!(
                "the first-order radial sidewall force is {:.2}× the tread preload (limit {}): \
                 the linearisation about the inflated state is not small (D3.15)",
                radial.abs(),
                INDICATOR_LIMIT
            ),
        });
    }
    // max|ν_f| over the free-arc samples and the trailing edge (the leading edge is the last
    // sample).
    let nu_trailing = {
        let v = ip.v_free(arc_a);
        tension_perturbation(n, v[1], v[3]).abs()
    };
    let nu_max = nu_max.max(nu_trailing) / n.n0.abs();
    if nu_max > INDICATOR_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "max|ν_f| / |n0|".into(),
            value: nu_max,
            limit: INDICATOR_LIMIT,
            message: format!(
                "the tension perturbation on the free arc reaches {:.2}× the preload tension \
                 (limit {}) (D3.15)",
                nu_max, INDICATOR_LIMIT
            ),
        });
    }
    let m3_scale = m3_lin.abs();
    if m3_scale > 1e-9 * ip.p.abs() * r {
        let spread = (m3_ground - m3_lin).abs() / m3_scale;
        if spread > INDICATOR_LIMIT {
            warnings.push(ValidityWarning {
                quantity: "|M3 ground − M3 linear| / |M3 linear|".into(),
                value: spread,
                limit: INDICATOR_LIMIT,
                message: format!(
                    "the aligning moment depends on the route by {:.1} % (ground route {:.4} N·m, \
                     consistent linear {:.4} N·m): the neglected second-order terms are that large",
                    100.0 * spread,
                    m3_ground,
                    m3_lin
                ),
            });
        }
    }
    if point.slip_angle.abs() > SLIP_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "|ε|".into(),
            value: point.slip_angle.abs(),
            limit: SLIP_LIMIT,
            message: format!(
                "slip angle {:.2}° is beyond the small-angle lateral theory ({:.0}°); full \
                 adhesion is assumed throughout",
                point.slip_angle.abs().to_degrees(),
                SLIP_LIMIT.to_degrees()
            ),
        });
    }
    let half = 0.5 * (a2 - a1);
    if half > HALF_ANGLE_LIMIT {
        warnings.push(ValidityWarning {
            quantity: "(α2 − α1)/2".into(),
            value: half,
            limit: HALF_ANGLE_LIMIT,
            message: format!(
                "contact half-angle {half:.3} rad exceeds {HALF_ANGLE_LIMIT} rad: the contact \
                 covers a large part of the tread"
            ),
        });
    }

    SteadyState {
        method: SteadyMethod::Exact,
        operating_point: *point,
        alpha1: a1,
        alpha2: a2,
        contact_length: r * (a2 - a1),
        contact_centre_shift: r * 0.5 * (a1 + a2),
        d1: ip.contact.d1,
        d2: ip.contact.d2,
        d3: lat.contact.d3,
        delta: None,
        delta1: None,
        spin_ratio: None,
        loads,
        edge_reactions,
        contact_reactions,
        shape,
        warnings,
    }
}

/// The characteristics at one load (straight rolling, `F1 = 0`, forward, ε → 0), see
/// [`super::characteristics`].
pub(super) fn characteristics(
    tyre: &RollingTyre,
    load: f64,
) -> Result<Characteristics, SteadyError> {
    validate(&OperatingPoint::straight(load, 0.0))?;
    let model = Model::new(tyre, 0.0, 0.0)?;
    let (n, r) = (&model.n, model.r);
    let ip = solve_edges(&model, load, 0.0)?;
    let singular = || SteadyError::NoConvergence {
        reason: "the lateral system (5×5) is singular".into(),
        load,
        longitudinal_force: 0.0,
    };
    // The lateral problem is linear in sin ε and the in-plane state depends on cos ε only, so
    // ∂/∂ε at ε = 0 is the lateral solution at sin ε = 1 on the ε = 0 in-plane state.
    let unit = solve_lateral(
        &model,
        ip.edges,
        LateralShape::Straight { sin_eps: 1.0 },
        LateralClosure::LeadingEdge,
        Direction::Forward,
    )
    .ok_or_else(singular)?;
    let cornering = unit.f2_ring(n, r, ip.edges);
    let aligning = -unit.m3_linear(n, ip.edges);
    // Standing tyre shifted laterally by y: the contact is held, W_c = d3 = −y/r, the free arc
    // follows by continuity at both edges (no closure, no rolling). C_Fy = F2/y.
    let (arc_a, arc_b) = Model::arc(ip.edges);
    let basis = LateralBasis {
        gamma: model.gamma,
        a: arc_a,
        b: arc_b,
    };
    let (ba, bb) = (basis.eval(arc_a)[0], basis.eval(arc_b)[0]);
    let pq = linalg::solve([ba, bb], [1.0, 1.0]).ok_or_else(singular)?;
    let shift = Lateral {
        basis,
        pq,
        contact: ContactLateral {
            shape: LateralShape::Straight { sin_eps: 0.0 },
            d3: 1.0,
        },
        nu2: [0.0; 2],
        particular: [0.0; 2],
    };
    let lateral_stiffness = shift.f2_ring(n, r, ip.edges) / (-r);
    // Vertical stiffness by a central difference of P in r d2.
    let hp = 1e-3 * load;
    let up = solve_edges(&model, load + hp, 0.0)?;
    let down = solve_edges(&model, load - hp, 0.0)?;
    let vertical = 2.0 * hp / (r * (up.contact.d2 - down.contact.d2));
    Ok(Characteristics {
        load,
        cornering_stiffness: cornering,
        aligning_stiffness: aligning,
        pneumatic_trail: aligning / cornering,
        relaxation_length: cornering / lateral_stiffness,
        contact_length: r * (ip.edges[1] - ip.edges[0]),
        vertical_stiffness: vertical,
        deflection: r * ip.contact.d2,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Reading, Tyre};

    fn tyre() -> RollingTyre {
        RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
    }

    fn point(load: f64, f1: f64, eps_deg: f64, speed: f64) -> OperatingPoint {
        OperatingPoint {
            longitudinal_force: f1,
            speed,
            ..OperatingPoint::straight(load, eps_deg.to_radians())
        }
    }

    /// The script's default tyre (tools/steady_check.py), exactly.
    fn script_tyre() -> RollingTyre {
        RollingTyre {
            coefficients: Coefficients {
                n0: -249.05,
                n1: 19016.0,
                n2: 3686.7,
                n3: 10078.0,
                n12: 671.12,
            },
            tread_radius: 0.3135,
            tread_density: 2.0,
            wheel_mass: 20.0,
        }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    /// Contact fields (D3.3) written out again, independently of `contact_parts`:
    /// `[U, V, U', V']`.
    fn contact_fields(al: f64, ce: f64, d1: f64, d2: f64) -> [f64; 4] {
        let x3 = 1.0 - d2;
        let lam = ce * al + d1;
        [
            lam * al.sin() + x3 * al.cos() - 1.0,
            lam * al.cos() - x3 * al.sin(),
            ce * al.sin() + lam * al.cos() - x3 * al.sin(),
            ce * al.cos() - lam * al.sin() - x3 * al.cos(),
        ]
    }

    /// Every equation of problem E (D3.10), evaluated from the solution's fields, relative to
    /// the natural scale of each equation. Returns the largest residual.
    fn max_residual(sol: &Solution, point: &OperatingPoint) -> f64 {
        let Solution {
            model: m,
            inplane: ip,
            lateral: lat,
        } = sol;
        let (n, r, g0) = (m.n, m.r, m.g0);
        let [a1, a2] = ip.edges;
        let (d1, d2, d3) = (ip.contact.d1, ip.contact.d2, lat.contact.d3);
        let s = point.slip_angle.sin();
        let ce = point.slip_angle.cos();
        let mut worst = 0.0_f64;
        let mut check = |value: f64, scale: f64| {
            if value.abs() / scale > 1e-10 {
                eprintln!("residual {value:e} at scale {scale:e}");
            }
            worst = worst.max(value.abs() / scale)
        };
        // Free-arc ODEs (D3.6b) at interior points, relative to the largest term on the arc.
        let xs: Vec<f64> = (0..=8)
            .map(|i| a2 + (TAU + a1 - a2) * i as f64 / 8.0)
            .collect();
        let (mut sv, mut sw) = (0.0_f64, 0.0_f64);
        for &x in &xs {
            let v = ip.v_free(x);
            sv = sv.max(n.n0.abs() * v[4].abs() + n.n1 * v[2].abs() + n.n2 * v[0].abs());
            sw = sw.max(n.n3 * lat.w_free(x)[0].abs());
        }
        for &x in &xs {
            let v = ip.v_free(x);
            let ode = n.n0 * v[4] + (2.0 * n.n0 + n.n1 + 2.0 * n.n12) * v[2] + (n.n0 - n.n2) * v[0];
            check(ode, sv.max(1e-300));
            let w = lat.w_free(x);
            check(n.n0 * w[2] + n.n3 * w[0], sw.max(1e-300));
        }
        for (k, (ak, xf, sg)) in [(a1, TAU + a1, 1.0), (a2, a2, -1.0)]
            .into_iter()
            .enumerate()
        {
            let [uc, vc, upc, vpc] = contact_fields(ak, ce, d1, d2);
            let v = ip.v_free(xf);
            let (uf, upf) = (-v[1], -v[2]);
            let nuf = -(n.n1 + n.n12) * v[1] - n.n0 * (v[1] + v[3]);
            check(v[0] - vc, 1.0);
            check(uf - uc, 1.0);
            // (D3.8), U' and V' lines.
            let nu1 = sg * (g0 * (upc - upf) + (n.n0 - g0) * (v[0] - upf)) / r;
            check(nu1 - ip.nu1[k], n.n0.abs() / r);
            let nu3 = sg * ((n.n0 - g0 + nuf) - g0 * (vpc - v[1])) / r;
            check(nu3 - ip.nu3[k], n.n0.abs() / r);
            // (2.5).
            check(ip.nu1[k] * ak.cos() + ip.nu3[k] * ak.sin(), n.n0.abs() / r);
            // Lateral: continuity and the W' line of (D3.8).
            let w = lat.w_free(xf);
            check(w[0] - (-s * ak + d3), 1.0);
            let nu2 = sg * (g0 * (-s - w[1]) - (n.n0 - g0) * w[1]) / r;
            check(nu2 - lat.nu2[k], n.n0.abs() / r);
        }
        // Closure.
        match point.closure {
            LateralClosure::LeadingEdge => {
                let xf = match point.direction {
                    Direction::Forward => TAU + a1,
                    Direction::Backward => a2,
                };
                check(lat.w_free(xf)[1] + s, 1.0);
            }
            LateralClosure::Paper { lateral_force } => {
                let (f2, _) = lateral_resultants_ground(
                    &n,
                    r,
                    &ip.contact,
                    &lat.contact,
                    ip.edges,
                    ip.nu1,
                    lat.nu2,
                    ip.nu3,
                );
                check(f2 - lateral_force, point.load);
            }
        }
        // Balance (D3.9) with an independent 40-point quadrature of the contact reactions.
        let q = gauss_quad::GaussLegendre::new(std::num::NonZeroUsize::new(40).unwrap());
        let mu = |al: f64| {
            let [u, v, up, vp] = contact_fields(al, ce, d1, d2);
            (
                (n.n0 + n.n1 * u - n.n12 * vp) / r,
                -(n.n2 * v + n.n12 * up) / r,
            )
        };
        let mut p = -q.integrate(a1, a2, |al| {
            let (m1, m3) = mu(al);
            m1 * al.cos() + m3 * al.sin()
        });
        let mut f1 = q.integrate(a1, a2, |al| {
            let (m1, m3) = mu(al);
            m1 * al.sin() - m3 * al.cos()
        });
        for k in 0..2 {
            let ak = ip.edges[k];
            p -= ip.nu1[k] * ak.cos() + ip.nu3[k] * ak.sin();
            f1 += ip.nu1[k] * ak.sin() - ip.nu3[k] * ak.cos();
        }
        check(p - point.load, point.load);
        check(f1 - point.longitudinal_force, point.load);
        // F2: ground route = ring route (D3.9a).
        let f2_ground =
            -n.n3 / r * q.integrate(a1, a2, |al| -s * al + d3) - lat.nu2[0] - lat.nu2[1];
        check(f2_ground - lat.f2_ring(&n, r, ip.edges), point.load);
        worst
    }

    #[test]
    fn residuals_of_every_equation_are_below_1e_10() {
        let t = tyre();
        let cases = [
            point(3000.0, 0.0, 1.0, 20.0),
            point(300.0, 200.0, 1.0, 20.0),
            point(30.0, -10.0, -2.0, 0.0),
            point(1000.0, 300.0, 4.0, 35.0),
            OperatingPoint {
                direction: Direction::Backward,
                ..point(500.0, 100.0, 2.0, 10.0)
            },
            OperatingPoint {
                closure: LateralClosure::Paper {
                    lateral_force: 150.0,
                },
                ..point(500.0, 0.0, 1.0, 10.0)
            },
        ];
        for p in cases {
            let sol = solve_raw(&t, &p).unwrap();
            let res = max_residual(&sol, &p);
            assert!(res < 1e-10, "{p:?}: residual {res:e}");
        }
    }

    #[test]
    fn complex_root_quartet_is_handled() {
        // n̄ = 0: D² = ±i √(1 − n2/n0)·…, a complex quartet (D3.7), stable potential.
        let t = RollingTyre {
            coefficients: Coefficients {
                n0: -250.0,
                n1: 500.0,
                n2: 3000.0,
                n3: 10000.0,
                n12: 0.0,
            },
            ..script_tyre()
        };
        assert!(t.derived().in_plane_roots[0].im.abs() > 1e-3);
        let p = point(100.0, 20.0, 1.0, 15.0);
        let sol = solve_raw(&t, &p).unwrap();
        let res = max_residual(&sol, &p);
        assert!(res < 1e-10, "residual {res:e}");
    }

    #[test]
    fn agrees_with_the_reference_script() {
        // tools/steady_check.py, blocks A–D (its tyre coefficients, rounded as in the script).
        let t = script_tyre();
        let s = solve_exact(&t, &point(3000.0, 0.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha2, 0.354881) < 2e-6 && rel(-s.alpha1, 0.354881) < 2e-6);
        assert!(rel(s.d2, 7.671005e-2) < 1e-6);
        assert!(rel(s.d3, -8.937061e-3) < 1e-6);
        assert!(rel(s.loads.f2, 294.239438) < 1e-8, "{}", s.loads.f2);
        assert!(rel(s.edge_reactions[0].nu3, -1068.3772) < 1e-6);
        assert!(rel(s.edge_reactions[1].nu2, -62.5006) < 1e-5);
        assert!(rel(s.loads.m3, -15.080) < 1e-4, "{}", s.loads.m3);
        let s = solve_exact(&t, &point(300.0, 0.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha2, 0.096692) < 5e-6);
        assert!(rel(s.loads.f2, 72.331131) < 1e-8, "{}", s.loads.f2);
        assert!(rel(s.d3, -4.431052e-3) < 1e-6);
        let s = solve_exact(&t, &point(300.0, 200.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha1, -0.087336) < 1e-5 && rel(s.alpha2, 0.106522) < 1e-5);
        assert!(rel(s.d1, 3.845063e-3) < 1e-6, "{}", s.d1);
        assert!(rel(s.loads.m2, -62.959577) < 1e-8, "{}", s.loads.m2);
        assert!(rel(s.loads.f2, 72.466149) < 1e-8);
        // The passenger preset in the consistent reading is the same tyre to ~5 digits.
        let s = solve_exact(&tyre(), &point(3000.0, 0.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha2, 0.354881) < 1e-5 && rel(s.d2, 0.076710) < 1e-5);
        assert!(rel(s.loads.f2, 294.24) < 1e-4);
        let s = solve_exact(&tyre(), &point(300.0, 200.0, 1.0, 20.0)).unwrap();
        assert!(rel(s.alpha1, -0.087336) < 2e-5 && rel(s.alpha2, 0.106522) < 2e-5);
        assert!(rel(s.d1, 3.845e-3) < 1e-4);
    }

    #[test]
    fn speed_changes_only_the_edge_reactions() {
        // D3.14: geometry and all five outputs are independent of speed; ν3k carries ρc².
        let t = tyre();
        for (load, f1) in [(3000.0, 0.0), (300.0, 200.0)] {
            let a = solve_exact(&t, &point(load, f1, 1.0, 0.0)).unwrap();
            let b = solve_exact(&t, &point(load, f1, 1.0, 30.0)).unwrap();
            let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-10 * scale;
            let pr = load * t.tread_radius;
            assert!(close(a.alpha1, b.alpha1, 1.0) && close(a.alpha2, b.alpha2, 1.0));
            assert!(close(a.d1, b.d1, 1.0) && close(a.d2, b.d2, 1.0) && close(a.d3, b.d3, 1.0));
            assert!(close(a.loads.f1, b.loads.f1, load) && close(a.loads.p, b.loads.p, load));
            assert!(
                close(a.loads.f2, b.loads.f2, load),
                "{} {}",
                a.loads.f2,
                b.loads.f2
            );
            assert!(close(a.loads.m2, b.loads.m2, pr) && close(a.loads.m3, b.loads.m3, pr));
            let g0 = t.g0(30.0);
            let dnu = b.edge_reactions[0].nu3 - a.edge_reactions[0].nu3;
            let expected = -g0 * 1_f64.to_radians().cos() * a.alpha1.cos() / t.tread_radius;
            assert!((dnu - expected).abs() < 1e-9 * g0, "{dnu} vs {expected}");
        }
    }

    #[test]
    fn cornering_stiffness_is_the_string_value() {
        // D3.19: C_Fα = 2c_y(σ + a coth γh)², and coth γh − 1 ≈ 1e-15 for this tyre.
        let t = tyre();
        let d = t.derived();
        for load in [30.0, 300.0, 3000.0] {
            let c = characteristics(&t, load).unwrap();
            let a = 0.5 * c.contact_length;
            let string = 2.0 * d.lateral_stiffness * (d.relaxation_length + a).powi(2);
            assert!(
                rel(c.cornering_stiffness, string) < 1e-6,
                "{load}: {c:?} vs {string}"
            );
            // Relaxation length ≈ σ + a, and C_Mα by (D3.20).
            assert!(rel(c.relaxation_length, d.relaxation_length + a) < 1e-6);
            let (sg, r) = (d.relaxation_length, t.tread_radius);
            let cm = 2.0
                * d.lateral_stiffness
                * ((sg * sg + sg * a) * r * (a / r).sin() + a.powi(3) / 3.0);
            assert!(
                rel(c.aligning_stiffness, cm) < 1e-9,
                "{} {cm}",
                c.aligning_stiffness
            );
            assert!(c.vertical_stiffness > 0.0 && c.deflection > 0.0);
            // Also from a small slip angle, F2/sin ε.
            let eps = 1e-3;
            let s = solve_exact(&t, &OperatingPoint::straight(load, eps)).unwrap();
            let a = 0.5 * s.contact_length;
            let string = 2.0 * d.lateral_stiffness * (d.relaxation_length + a).powi(2);
            assert!(rel(s.loads.f2 / eps.sin(), string) < 1e-6);
        }
    }

    #[test]
    fn lateral_outputs_are_odd_in_the_slip_angle() {
        let t = tyre();
        for f1 in [0.0, 200.0] {
            let a = solve_exact(&t, &point(500.0, f1, 2.0, 10.0)).unwrap();
            let b = solve_exact(&t, &point(500.0, f1, -2.0, 10.0)).unwrap();
            assert!((a.loads.f2 + b.loads.f2).abs() < 1e-10 * a.loads.f2.abs());
            assert!((a.loads.m3 + b.loads.m3).abs() < 1e-10 * a.loads.m3.abs());
            assert!((a.d3 + b.d3).abs() < 1e-10 * a.d3.abs());
            assert!(a.loads.f2 > 0.0 && a.loads.m3 < 0.0);
        }
    }

    #[test]
    fn backward_rolling_mirrors_leading_and_trailing() {
        // Mirror α → −α, V → −V, ε → −ε, F1 → −F1 (module doc).
        let t = tyre();
        let fwd = solve_exact(&t, &point(800.0, -150.0, -1.5, 12.0)).unwrap();
        let bwd = solve_exact(
            &t,
            &OperatingPoint {
                direction: Direction::Backward,
                ..point(800.0, 150.0, 1.5, 12.0)
            },
        )
        .unwrap();
        let eq = |x: f64, y: f64, scale: f64| assert!((x - y).abs() < 1e-9 * scale, "{x} vs {y}");
        eq(bwd.alpha1, -fwd.alpha2, 1.0);
        eq(bwd.alpha2, -fwd.alpha1, 1.0);
        eq(bwd.d1, -fwd.d1, 1.0);
        eq(bwd.d2, fwd.d2, 1.0);
        eq(bwd.d3, fwd.d3, 1.0);
        eq(bwd.loads.f1, -fwd.loads.f1, 800.0);
        eq(bwd.loads.f2, fwd.loads.f2, 800.0);
        eq(bwd.loads.m2, -fwd.loads.m2, 800.0 * 0.3);
        eq(bwd.loads.m3, -fwd.loads.m3, 800.0 * 0.3);
        eq(bwd.edge_reactions[0].nu2, fwd.edge_reactions[1].nu2, 800.0);
        eq(bwd.edge_reactions[0].nu3, -fwd.edge_reactions[1].nu3, 800.0);
        // Same ε, F1 = 0: the cornering force reverses, the aligning moment does not.
        let f = solve_exact(&t, &point(800.0, 0.0, 1.0, 12.0)).unwrap();
        let b = solve_exact(
            &t,
            &OperatingPoint {
                direction: Direction::Backward,
                ..point(800.0, 0.0, 1.0, 12.0)
            },
        )
        .unwrap();
        eq(b.loads.f2, -f.loads.f2, 800.0);
        eq(b.loads.m3, f.loads.m3, 800.0 * 0.3);
    }

    #[test]
    fn paper_closure_echoes_the_lateral_force() {
        let t = tyre();
        for f2 in [-500.0, 0.0, 500.0] {
            let p = OperatingPoint {
                closure: LateralClosure::Paper { lateral_force: f2 },
                ..point(3000.0, 0.0, 1.0, 20.0)
            };
            let s = solve_exact(&t, &p).unwrap();
            assert!((s.loads.f2 - f2).abs() < 1e-9 * 3000.0, "{}", s.loads.f2);
        }
    }

    #[test]
    fn outputs_are_complete() {
        let t = tyre();
        let s = solve_exact(&t, &point(3000.0, 0.0, 1.0, 20.0)).unwrap();
        assert_eq!(s.shape.alpha.len(), SHAPE_SAMPLES);
        assert_eq!(s.contact_reactions.len(), CONTACT_SAMPLES);
        assert_eq!(s.shape.alpha[0], s.alpha1);
        assert!(s.shape.alpha.contains(&s.alpha2));
        assert!((s.shape.alpha[SHAPE_SAMPLES - 1] - s.alpha1 - TAU).abs() < 1e-12);
        assert!(s.shape.alpha.windows(2).all(|w| w[1] > w[0]));
        // Continuity of the sampled shape across the leading edge (first and last samples).
        assert!((s.shape.radial[0] - s.shape.radial[SHAPE_SAMPLES - 1]).abs() < 1e-12);
        assert!((s.shape.lateral[0] - s.shape.lateral[SHAPE_SAMPLES - 1]).abs() < 1e-12);
        let quantities: Vec<_> = s.warnings.iter().map(|w| w.quantity.as_str()).collect();
        assert!(quantities.contains(&"(n1 + n12) d2 / |n0|"));
        assert!(quantities.contains(&"max|ν_f| / |n0|"));
        let small = solve_exact(&t, &point(3.0, 0.0, 0.1, 20.0)).unwrap();
        assert!(small.warnings.is_empty(), "{:?}", small.warnings);
        let large = solve_exact(&t, &point(300.0, 0.0, 8.0, 20.0)).unwrap();
        assert!(large.warnings.iter().any(|w| w.quantity == "|ε|"));
    }

    #[test]
    fn rejects_bad_input_and_unsuitable_tyres() {
        let t = tyre();
        let bad = [
            point(0.0, 0.0, 1.0, 10.0),
            point(f64::NAN, 0.0, 1.0, 10.0),
            point(300.0, f64::INFINITY, 1.0, 10.0),
            point(300.0, 0.0, 95.0, 10.0),
            point(300.0, 0.0, 1.0, -1.0),
        ];
        for p in bad {
            assert!(
                matches!(solve_exact(&t, &p), Err(SteadyError::InvalidInput { .. })),
                "{p:?}"
            );
        }
        let mut u = t;
        u.coefficients.n0 = 10.0;
        assert!(matches!(
            solve_exact(&u, &point(300.0, 0.0, 1.0, 10.0)),
            Err(SteadyError::UnsuitableTyre { .. })
        ));
        // Loads beyond any contact that fits: an error, not a panic.
        let r = solve_exact(&t, &point(1e9, 0.0, 1.0, 10.0));
        assert!(r.is_err(), "{:?}", r.map(|s| (s.alpha1, s.alpha2, s.loads)));
        // An absurd longitudinal force still has a root of the linear equations (α2 ≈ 1.5 rad):
        // it is returned with a warning, or refused — never a panic.
        if let Ok(s) = solve_exact(&t, &point(300.0, 1e6, 1.0, 10.0)) {
            assert!(s.warnings.iter().any(|w| w.quantity == "(α2 − α1)/2"));
        }
    }
}
