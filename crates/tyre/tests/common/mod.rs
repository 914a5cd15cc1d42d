//! Shared machinery of the independent pressure-potential checks: trigonometric probe fields,
//! the 3D enclosed volume of the deformed sidewall by the divergence theorem, exact extraction
//! of polynomial coefficients in the amplitude ε, and the (1.13) potential of a probe.
//!
//! Nothing here uses (1.11) or the D1.8 integrals: the volume is computed from the surface
//! point (1.1) alone, `V = (1/3) ∮ R · n dA`.

// Each test binary uses a different subset of this module.
#![allow(dead_code)]

use std::f64::consts::TAU;
use std::num::NonZeroUsize;

use tyre::sidewall::{point_from_displacement, Sidewall, SidewallDisplacement, TreadDisplacement};
use tyre::stiffness::{self, Coefficients, Method};
use tyre::{Reading, TorusGeometry};

/// Gauge pressure of the default tyre, Pa.
pub const PRESSURE: f64 = 2.2e5;

/// The default tyre: a = 0.2285 m, b = 0.085 m, ψ0 = 116.6°.
pub fn default_geometry() -> TorusGeometry {
    TorusGeometry::new(0.2285, 0.085, 116.6_f64.to_radians()).unwrap()
}

/// A geometry from `ψ0` in degrees and `a/b`, with b = 0.085 m.
pub fn geometry(psi0_deg: f64, aspect: f64) -> TorusGeometry {
    let b = 0.085;
    TorusGeometry::new(aspect * b, b, psi0_deg.to_radians()).unwrap()
}

/// The library's coefficients in the consistent reading, closed form.
pub fn library_coefficients(g: &TorusGeometry, p: f64) -> Coefficients {
    stiffness::coefficients(g, p, Reading::Consistent, Method::ClosedForm)
}

// ---------------------------------------------------------------------------------------------
// Small vector helpers.

pub type V3 = [f64; 3];

pub fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub fn scale(k: f64, a: V3) -> V3 {
    [k * a[0], k * a[1], k * a[2]]
}

pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

/// The toroidal frame `(η1, η2, η3)` at `(φ, ψ)` in disc coordinates, built from the brief's
/// definitions (not from the library): `e_x = (cos φ, 0, −sin φ)`, `e_y = (0, 1, 0)`,
/// `η3 = e_z = (sin φ, 0, cos φ)`, `η1 = cos ψ e_x + sin ψ e_y`, `η2 = −sin ψ e_x + cos ψ e_y`.
pub fn frame(phi: f64, psi: f64) -> [V3; 3] {
    let (sf, cf) = phi.sin_cos();
    let (sp, cp) = psi.sin_cos();
    let ex = [cf, 0.0, -sf];
    let ey = [0.0, 1.0, 0.0];
    let ez = [sf, 0.0, cf];
    [
        add(scale(cp, ex), scale(sp, ey)),
        add(scale(-sp, ex), scale(cp, ey)),
        ez,
    ]
}

// ---------------------------------------------------------------------------------------------
// Trigonometric fields.

/// `Σ (c_m cos mφ + s_m sin mφ)` over a list of `(m, c_m, s_m)`; `m = 0` is the mean.
#[derive(Debug, Clone, Default)]
pub struct Trig(pub Vec<(u32, f64, f64)>);

impl Trig {
    /// The zero field.
    pub fn zero() -> Self {
        Self(Vec::new())
    }

    /// A constant field.
    pub fn constant(c: f64) -> Self {
        Self(vec![(0, c, 0.0)])
    }

    /// The `k`-th φ-derivative at φ.
    pub fn derivative(&self, k: u32, phi: f64) -> f64 {
        self.0
            .iter()
            .map(|&(m, c, s)| {
                let mf = f64::from(m);
                if m == 0 {
                    return if k == 0 { c } else { 0.0 };
                }
                // d^k/dφ^k (c cos mφ + s sin mφ) = m^k (c cos(mφ + kπ/2) + s sin(mφ + kπ/2)).
                let x = mf * phi + f64::from(k) * std::f64::consts::FRAC_PI_2;
                mf.powi(k as i32) * (c * x.cos() + s * x.sin())
            })
            .sum()
    }

    /// The value at φ.
    pub fn value(&self, phi: f64) -> f64 {
        self.derivative(0, phi)
    }

    /// The field multiplied by `k`.
    pub fn scaled(&self, k: f64) -> Self {
        Self(self.0.iter().map(|&(m, c, s)| (m, k * c, k * s)).collect())
    }
}

/// A tread state along the whole circumference: values `(u, v, w)` and their φ-derivatives.
pub trait TreadField {
    /// `([u, v, w], [u', v', w'])` at φ.
    fn sample(&self, phi: f64) -> (V3, V3);
}

/// Independent trigonometric `u, v, w` (Test A).
#[derive(Debug, Clone, Default)]
pub struct FreeField {
    pub u: Trig,
    pub v: Trig,
    pub w: Trig,
}

impl FreeField {
    pub fn scaled(&self, k: f64) -> Self {
        Self {
            u: self.u.scaled(k),
            v: self.v.scaled(k),
            w: self.w.scaled(k),
        }
    }
}

impl TreadField for FreeField {
    fn sample(&self, phi: f64) -> (V3, V3) {
        (
            [self.u.value(phi), self.v.value(phi), self.w.value(phi)],
            [
                self.u.derivative(1, phi),
                self.v.derivative(1, phi),
                self.w.derivative(1, phi),
            ],
        )
    }
}

fn tread(q: V3) -> TreadDisplacement {
    TreadDisplacement {
        radial: q[0],
        circumferential: q[1],
        lateral: q[2],
    }
}

fn disp_vec(d: SidewallDisplacement) -> V3 {
    [d.normal, d.meridional, d.circumferential]
}

// ---------------------------------------------------------------------------------------------
// The 3D volume.

/// `∂(u1, u2, u3)/∂ψ` at fixed tread state, from the public ψ-derivatives of the shape
/// functions: `u1 = −u f' − w g' + z1`, `u2 = u f + w g + z2`, `u3 = −v (1 − |ψ|/ψ0) r/b`,
/// where the meridional correction obeys `z2' = s2 − z1` with the second-order stretch
/// `s2 = −½[(u10' − u20)² + u30'²]` (D1.2, D1.6b), `u10' − u20 = −u (f'' + f) − w (g'' + g)`.
/// Valid for ψ ≠ 0 (the fields have a kink at the tread line).
pub fn displacement_psi_derivative(s: &Sidewall, psi: f64, q: V3) -> V3 {
    let [u, v, w] = q;
    let [duu, dww, duw, dvv] = s.second_order_coefficients_derivative(psi);
    let dz1 = duu * u * u + dww * w * w + duw * u * w + dvv * v * v;
    let du3 = v * psi.signum() * s.tread_to_tube_ratio() / s.bead_half_angle();
    let shear = -u * (s.shape_f_second_derivative(psi) + s.shape_f(psi))
        - w * (s.shape_g_second_derivative(psi) + s.shape_g(psi));
    let tread = TreadDisplacement {
        radial: u,
        circumferential: v,
        lateral: w,
    };
    // The printed reading carries no meridional correction (see `Sidewall::displacement`).
    let dz2 = match s.reading() {
        tyre::Reading::Consistent => {
            -0.5 * (shear * shear + du3 * du3) - s.normal_correction(psi, tread)
        }
        tyre::Reading::Printed => 0.0,
    };
    [
        -u * s.shape_f_second_derivative(psi) - w * s.shape_g_second_derivative(psi) + dz1,
        u * s.shape_f_derivative(psi) + w * s.shape_g_derivative(psi) + dz2,
        du3,
    ]
}

/// `∂(u1, u2, u3)/∂(u, v, w)` by central differences. `Sidewall::displacement` is exactly a
/// quadratic polynomial in `(u, v, w)` at fixed ψ, so a central difference of any step is its
/// exact derivative; the step 0.5 only controls roundoff (≈ 1e-16 × |d| / step).
pub fn displacement_jacobian(s: &Sidewall, psi: f64, q: V3) -> [V3; 3] {
    const H: f64 = 0.5;
    let mut jac = [[0.0; 3]; 3];
    for (k, col) in jac.iter_mut().enumerate() {
        let mut qp = q;
        let mut qm = q;
        qp[k] += H;
        qm[k] -= H;
        let dp = disp_vec(s.displacement(psi, tread(qp)));
        let dm = disp_vec(s.displacement(psi, tread(qm)));
        for i in 0..3 {
            col[i] = (dp[i] - dm[i]) / (2.0 * H);
        }
    }
    jac
}

/// `(R, R_φ, R_ψ)` at `(φ, ψ)` for the tread field. `R` is the library's surface point (1.1);
/// the derivatives are analytic: `R_φ = (R_z, 0, −R_x) + b Σ ∂u_i/∂φ η_i` (the explicit
/// φ-dependence is a rotation about the axle, `de_x/dφ = −e_z`, `de_z/dφ = e_x`), and
/// `R_ψ = b[(u1_ψ − u2) η1 + (1 + u1 + u2_ψ) η2 + u3_ψ η3]` (`dη1/dψ = η2`, `dη2/dψ = −η1`).
pub fn point_and_tangents(
    g: &TorusGeometry,
    s: &Sidewall,
    field: &dyn TreadField,
    phi: f64,
    psi: f64,
) -> (V3, V3, V3) {
    let b = g.tube_radius();
    let (q, dq) = field.sample(phi);
    let d = s.displacement(psi, tread(q));
    let r = point_from_displacement(g, phi, psi, d);
    let [e1, e2, e3] = frame(phi, psi);
    let jac = displacement_jacobian(s, psi, q);
    let mut d_phi = [0.0; 3];
    for (k, col) in jac.iter().enumerate() {
        for i in 0..3 {
            d_phi[i] += col[i] * dq[k];
        }
    }
    let explicit = [r[2], 0.0, -r[0]];
    let r_phi = add(
        explicit,
        scale(
            b,
            add(
                add(scale(d_phi[0], e1), scale(d_phi[1], e2)),
                scale(d_phi[2], e3),
            ),
        ),
    );
    let [u1, u2, _] = disp_vec(d);
    let dp = displacement_psi_derivative(s, psi, q);
    let r_psi = scale(
        b,
        add(
            add(scale(dp[0] - u2, e1), scale(1.0 + u1 + dp[1], e2)),
            scale(dp[2], e3),
        ),
    );
    (r, r_phi, r_psi)
}

/// Quadrature set-up for the sidewall flux integral.
pub struct VolumeQuadrature {
    pub geometry: TorusGeometry,
    pub sidewall: Sidewall,
    /// Trapezoid points in φ (exact for trigonometric integrands of degree < n_phi).
    pub n_phi: usize,
    /// Gauss–Legendre nodes and weights on [−1, 1], used on each half-fibre.
    pub nodes: Vec<(f64, f64)>,
}

impl VolumeQuadrature {
    /// Consistent-reading kinematics.
    pub fn new(geometry: TorusGeometry, n_phi: usize, n_psi: usize) -> Self {
        Self::with_reading(geometry, n_phi, n_psi, Reading::Consistent)
    }

    /// Kinematics in the given reading of (1.12).
    pub fn with_reading(
        geometry: TorusGeometry,
        n_phi: usize,
        n_psi: usize,
        reading: Reading,
    ) -> Self {
        let rule = gauss_quad::GaussLegendre::new(NonZeroUsize::new(n_psi).unwrap());
        Self {
            sidewall: Sidewall::new(&geometry, reading),
            geometry,
            n_phi,
            nodes: rule.as_node_weight_pairs().to_vec(),
        }
    }

    /// `(1/3) ∬ R · (R_φ × R_ψ) dφ dψ` over the sidewall, m³. With this orientation
    /// `R_φ × R_ψ = b (a + b cos ψ) η1` on the undeformed torus: the outward normal.
    /// Each half-fibre `[−ψ0, 0]`, `[0, ψ0]` is integrated on its own (kink at ψ = 0).
    pub fn sidewall_flux(&self, field: &dyn TreadField) -> f64 {
        let psi0 = self.geometry.bead_half_angle();
        let mut total = 0.0;
        for j in 0..self.n_phi {
            let phi = TAU * j as f64 / self.n_phi as f64;
            let mut ring = 0.0;
            for (lo, hi) in [(-psi0, 0.0), (0.0, psi0)] {
                let half = 0.5 * (hi - lo);
                let mid = 0.5 * (hi + lo);
                for &(x, wt) in &self.nodes {
                    let psi = mid + half * x;
                    let (r, rp, rs) =
                        point_and_tangents(&self.geometry, &self.sidewall, field, phi, psi);
                    ring += wt * half * dot(r, cross(rp, rs));
                }
            }
            total += ring;
        }
        total * TAU / self.n_phi as f64 / 3.0
    }

    /// `(1/3) ∬ R · n dA` over the fixed rim cylinder `ρ = a + b cos ψ0`, `|y| ≤ b sin ψ0`,
    /// whose outward normal (out of the air) is `−e_ρ`: `−(1/3) ρ_b · 2π ρ_b · 2 b sin ψ0`.
    pub fn rim_flux(&self) -> f64 {
        let rho = self.geometry.bead_radius();
        -TAU * 2.0 * rho * rho * self.geometry.bead_half_width() / 3.0
    }

    /// Enclosed volume of the deformed tyre, m³.
    pub fn volume(&self, field: &dyn TreadField) -> f64 {
        self.sidewall_flux(field) + self.rim_flux()
    }
}

/// Solves the square system `m x = rhs` by Gaussian elimination with partial pivoting.
pub fn solve(mut m: Vec<Vec<f64>>, mut rhs: Vec<f64>) -> Vec<f64> {
    let n = rhs.len();
    for col in 0..n {
        let piv = (col..n)
            .max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))
            .unwrap();
        m.swap(col, piv);
        rhs.swap(col, piv);
        let (top, rest) = m.split_at_mut(col + 1);
        let pivot_row = &top[col];
        for (row, r) in rest.iter_mut().zip(col + 1..) {
            let f = row[col] / pivot_row[col];
            for (x, p) in row.iter_mut().zip(pivot_row).skip(col) {
                *x -= f * p;
            }
            rhs[r] -= f * rhs[col];
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let acc: f64 = rhs[row]
            - m[row][row + 1..]
                .iter()
                .zip(&x[row + 1..])
                .map(|(a, b)| a * b)
                .sum::<f64>();
        x[row] = acc / m[row][row];
    }
    x
}

/// Coefficients `c_1..c_deg` of a polynomial `f(ε) = Σ_{k=1}^{deg} c_k ε^k` with `f(0) = 0`,
/// from its values at `ε = ±h, ±2h, …` (`deg` nodes, symmetric). Exact for such polynomials up
/// to roundoff (the Vandermonde system in `t = ε/h` has small integer entries).
pub fn polynomial_coefficients(f: &dyn Fn(f64) -> f64, h: f64, deg: usize) -> Vec<f64> {
    let nodes: Vec<f64> = (1..=deg.div_ceil(2))
        .flat_map(|k| [k as f64, -(k as f64)])
        .take(deg)
        .collect();
    let m: Vec<Vec<f64>> = nodes
        .iter()
        .map(|&t| (1..=deg).map(|k| t.powi(k as i32)).collect())
        .collect();
    let rhs: Vec<f64> = nodes.iter().map(|&t| f(t * h)).collect();
    solve(m, rhs)
        .into_iter()
        .enumerate()
        .map(|(k, c)| c / h.powi(k as i32 + 1))
        .collect()
}

/// First- and second-order parts of the (1.13) potential,
/// `∫ n0 u dφ` and `∫ [½ n1 u² + ½ n2 v² + ½ n3 w² + n12 u' v] dφ`, together with the scale
/// `∫ [|n0 u|]` and `∫ [½|n1| u² + ½|n2| v² + ½|n3| w² + |n12 u' v|]` used for tolerances
/// (so a term that happens to vanish is still compared against the size of its pieces).
/// Periodic trapezoid rule, exact for trigonometric integrands of degree < `n_phi`.
pub fn potential_113(n: &Coefficients, field: &dyn TreadField, n_phi: usize) -> [f64; 4] {
    let mut acc = [0.0; 4];
    for j in 0..n_phi {
        let phi = TAU * j as f64 / n_phi as f64;
        let ([u, v, w], [du, _, _]) = field.sample(phi);
        let second = [
            0.5 * n.n1 * u * u,
            0.5 * n.n2 * v * v,
            0.5 * n.n3 * w * w,
            n.n12 * du * v,
        ];
        acc[0] += n.n0 * u;
        acc[1] += second.iter().sum::<f64>();
        acc[2] += (n.n0 * u).abs();
        acc[3] += second.iter().map(|t| t.abs()).sum::<f64>();
    }
    acc.map(|x| x * TAU / n_phi as f64)
}
