//! Shared numerical machinery of the steady-state BVP checks (`steady_bvp.rs`, straight
//! rolling; `steady_circle.rs`, rolling on a circle): small dense linear algebra, RK4 for a
//! linear autonomous system `y' = A y`, multiple shooting on the free arc, and Gauss–Legendre
//! quadrature. Nothing here knows the tyre's physics; the ODE coefficients, boundary rows and
//! growth-rate bounds are supplied by the tests.

use std::f64::consts::PI;

use tyre::steady::RollingTyre;
use tyre::{Reading, Tyre};

pub fn rolling(name: &str) -> RollingTyre {
    RollingTyre::new(&Tyre::preset(name).unwrap(), Reading::Consistent)
}

pub fn rel(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}

// ---------------------------------------------------------------------------------------------
// Dense linear algebra, RK4 for `y' = A y` with a general constant `A`, multiple shooting.

/// Solves `a x = b` (row-major `n × n`) by Gaussian elimination with partial pivoting, after
/// scaling every row to unit maximum.
pub fn solve_dense(mut a: Vec<f64>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for i in 0..n {
        let s = a[i * n..(i + 1) * n]
            .iter()
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        assert!(s > 0.0, "empty row {i}");
        for x in &mut a[i * n..(i + 1) * n] {
            *x /= s;
        }
        b[i] /= s;
    }
    for col in 0..n {
        let piv = (col..n)
            .max_by(|&i, &j| a[i * n + col].abs().total_cmp(&a[j * n + col].abs()))
            .unwrap();
        assert!(a[piv * n + col].abs() > 1e-300, "singular system");
        if piv != col {
            for k in 0..n {
                a.swap(piv * n + k, col * n + k);
            }
            b.swap(piv, col);
        }
        for row in col + 1..n {
            let f = a[row * n + col] / a[col * n + col];
            if f == 0.0 {
                continue;
            }
            for k in col..n {
                a[row * n + k] -= f * a[col * n + k];
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let mut s = b[row];
        for k in row + 1..n {
            s -= a[row * n + k] * x[k];
        }
        x[row] = s / a[row * n + row];
    }
    x
}

/// `y' = A y`, `A` row-major `m × m` (the ODE's coefficients only).
#[derive(Clone)]
pub struct Linear {
    a: Vec<f64>,
    m: usize,
    /// RK4 step, rad.
    h: f64,
}

impl Linear {
    /// `rate`: a bound on the growth rates (per rad); RK4 steps satisfy `h·rate ≤ 1e-3·scale`.
    pub fn new(a: Vec<f64>, m: usize, rate: f64, step_scale: f64) -> Self {
        assert_eq!(a.len(), m * m);
        Self {
            a,
            m,
            h: 1e-3 * step_scale / rate,
        }
    }

    /// The companion system `y' = A y` of `y^(m) = Σ_i c_i y^(i)`, `y = (y, y', …, y^(m−1))`:
    /// ones on the superdiagonal, `c` in the last row. `rate`, `step_scale` as in [`Self::new`].
    pub fn companion(c: Vec<f64>, rate: f64, step_scale: f64) -> Self {
        let m = c.len();
        let mut a = vec![0.0; m * m];
        for i in 0..m - 1 {
            a[i * m + i + 1] = 1.0;
        }
        a[(m - 1) * m..].copy_from_slice(&c);
        Self::new(a, m, rate, step_scale)
    }

    fn rhs(&self, y: &[f64]) -> Vec<f64> {
        (0..self.m)
            .map(|i| (0..self.m).map(|k| self.a[i * self.m + k] * y[k]).sum())
            .collect()
    }

    /// Integrates `y` over `len ≥ 0` with RK4 steps of at most `h`.
    pub fn propagate(&self, y: &[f64], len: f64) -> Vec<f64> {
        let steps = (len / self.h).ceil().max(1.0) as usize;
        let h = len / steps as f64;
        let mut y = y.to_vec();
        let axpy = |y: &[f64], k: &[f64], s: f64| -> Vec<f64> {
            y.iter().zip(k).map(|(a, b)| a + s * b).collect()
        };
        for _ in 0..steps {
            let k1 = self.rhs(&y);
            let k2 = self.rhs(&axpy(&y, &k1, 0.5 * h));
            let k3 = self.rhs(&axpy(&y, &k2, 0.5 * h));
            let k4 = self.rhs(&axpy(&y, &k3, h));
            for i in 0..y.len() {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        y
    }

    /// Transition matrix over `len` (column j = propagate(e_j)), row-major.
    pub fn transition(&self, len: f64) -> Vec<f64> {
        let m = self.m;
        let mut phi = vec![0.0; m * m];
        for j in 0..m {
            let mut e = vec![0.0; m];
            e[j] = 1.0;
            let col = self.propagate(&e, len);
            for i in 0..m {
                phi[i * m + j] = col[i];
            }
        }
        phi
    }
}

/// Multiple shooting on the free arc `[a, b]`: `M` equal segments over which the fastest mode
/// grows by at most `e^{1.2}`; the node values are the unknowns `0..m(M+1)`, followed by
/// `extra` parameters. `new` fills the `mM` continuity rows; the caller adds the `m + extra`
/// boundary rows.
pub struct Shooting {
    sys: Linear,
    a: f64,
    b: f64,
    segments: usize,
    extra: usize,
    rows: Vec<Vec<f64>>,
    rhs: Vec<f64>,
}

impl Shooting {
    pub fn new(sys: Linear, a: f64, b: f64, extra: usize, growth_rate: f64) -> Self {
        let m = sys.m;
        let segments = (((b - a) * growth_rate / 1.2).ceil() as usize).max(8);
        let phi = sys.transition((b - a) / segments as f64);
        let n = m * (segments + 1) + extra;
        let mut rows = Vec::new();
        let mut rhs = Vec::new();
        for j in 0..segments {
            for i in 0..m {
                let mut row = vec![0.0; n];
                row[m * (j + 1) + i] = 1.0;
                for k in 0..m {
                    row[m * j + k] = -phi[i * m + k];
                }
                rows.push(row);
                rhs.push(0.0);
            }
        }
        Self {
            sys,
            a,
            b,
            segments,
            extra,
            rows,
            rhs,
        }
    }

    pub fn unknowns(&self) -> usize {
        self.sys.m * (self.segments + 1) + self.extra
    }

    /// Index of component `i` of the node at `a` (`left = true`) or at `b`.
    pub fn node(&self, left: bool, i: usize) -> usize {
        if left {
            i
        } else {
            self.sys.m * self.segments + i
        }
    }

    /// Index of the extra parameter `p`.
    pub fn param(&self, p: usize) -> usize {
        self.sys.m * (self.segments + 1) + p
    }

    /// A row of zeros, one entry per unknown.
    pub fn zero_row(&self) -> Vec<f64> {
        vec![0.0; self.unknowns()]
    }

    /// Appends a boundary row `row · x = rhs`.
    pub fn push(&mut self, row: Vec<f64>, rhs: f64) {
        self.rows.push(row);
        self.rhs.push(rhs);
    }

    pub fn solve(self) -> ShootingSolution {
        let n = self.unknowns();
        assert_eq!(self.rows.len(), n, "square system");
        let a: Vec<f64> = self.rows.into_iter().flatten().collect();
        let x = solve_dense(a, self.rhs);
        ShootingSolution {
            sys: self.sys,
            a: self.a,
            b: self.b,
            segments: self.segments,
            x,
        }
    }
}

pub struct ShootingSolution {
    sys: Linear,
    a: f64,
    b: f64,
    segments: usize,
    x: Vec<f64>,
}

impl ShootingSolution {
    /// The value of the extra parameter `p`.
    pub fn param(&self, p: usize) -> f64 {
        self.x[self.sys.m * (self.segments + 1) + p]
    }

    fn node(&self, j: usize) -> &[f64] {
        &self.x[self.sys.m * j..self.sys.m * (j + 1)]
    }

    /// `y(α)` for α on the arc, integrated from the nearest node to the left.
    pub fn at(&self, alpha: f64) -> Vec<f64> {
        let seg = (self.b - self.a) / self.segments as f64;
        let j = (((alpha - self.a) / seg).floor().max(0.0) as usize).min(self.segments - 1);
        let x0 = self.a + j as f64 * seg;
        self.sys.propagate(self.node(j), (alpha - x0).max(0.0))
    }
}

// ---------------------------------------------------------------------------------------------
// Quadrature.

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// `∫_a^b f` by 24-point Gauss–Legendre.
pub fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let gl = gauss_legendre(24);
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    gl.iter().map(|&(x, w)| w * f(m + h * x)).sum::<f64>() * h
}
