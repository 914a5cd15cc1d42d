//! Forward-mode dual numbers with `K` derivative slots: the Jacobians of the free-arc
//! right-hand side and of the edge and balance rows (D6.7) are exact to rounding for the
//! quadratic law, and exact up to the central differences of the law's partials otherwise.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A value with its gradient with respect to `K` independent variables.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Dual<const K: usize> {
    /// The value.
    pub(super) v: f64,
    /// Its partial derivatives.
    pub(super) d: [f64; K],
}

/// A vector of three duals.
pub(super) type V3<const K: usize> = [Dual<K>; 3];

impl<const K: usize> Dual<K> {
    /// A constant.
    pub(super) fn cst(v: f64) -> Self {
        Self { v, d: [0.0; K] }
    }

    /// The independent variable number `slot` with value `v` (a constant when `slot ≥ K`).
    pub(super) fn var(v: f64, slot: usize) -> Self {
        let mut d = [0.0; K];
        if slot < K {
            d[slot] = 1.0;
        }
        Self { v, d }
    }

    /// `sin` and `cos` together.
    pub(super) fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.v.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }

    /// `√x`.
    pub(super) fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        self.chain(s, 0.5 / s)
    }

    /// `f(x)` from its value `f` and slope `df` at `x`.
    pub(super) fn chain(self, f: f64, df: f64) -> Self {
        Self {
            v: f,
            d: self.d.map(|x| df * x),
        }
    }

    /// `a·x + b·y` with constants `a, b`.
    pub(super) fn lin(a: f64, x: Self, b: f64, y: Self) -> Self {
        let mut d = [0.0; K];
        for (k, dk) in d.iter_mut().enumerate() {
            *dk = a * x.d[k] + b * y.d[k];
        }
        Self {
            v: a * x.v + b * y.v,
            d,
        }
    }
}

impl<const K: usize> Add for Dual<K> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::lin(1.0, self, 1.0, o)
    }
}

impl<const K: usize> Sub for Dual<K> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self::lin(1.0, self, -1.0, o)
    }
}

impl<const K: usize> Mul for Dual<K> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let mut d = [0.0; K];
        for (k, dk) in d.iter_mut().enumerate() {
            *dk = self.d[k] * o.v + self.v * o.d[k];
        }
        Self { v: self.v * o.v, d }
    }
}

impl<const K: usize> Div for Dual<K> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.v;
        let q = self.v * inv;
        let mut d = [0.0; K];
        for (k, dk) in d.iter_mut().enumerate() {
            *dk = (self.d[k] - q * o.d[k]) * inv;
        }
        Self { v: q, d }
    }
}

impl<const K: usize> Neg for Dual<K> {
    type Output = Self;
    fn neg(self) -> Self {
        Self {
            v: -self.v,
            d: self.d.map(|x| -x),
        }
    }
}

impl<const K: usize> Add<f64> for Dual<K> {
    type Output = Self;
    fn add(self, o: f64) -> Self {
        Self {
            v: self.v + o,
            ..self
        }
    }
}

impl<const K: usize> Sub<f64> for Dual<K> {
    type Output = Self;
    fn sub(self, o: f64) -> Self {
        Self {
            v: self.v - o,
            ..self
        }
    }
}

impl<const K: usize> Mul<f64> for Dual<K> {
    type Output = Self;
    fn mul(self, o: f64) -> Self {
        Self {
            v: self.v * o,
            d: self.d.map(|x| x * o),
        }
    }
}

/// `a·b`.
pub(super) fn dot<const K: usize>(a: &V3<K>, b: &V3<K>) -> Dual<K> {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a × b`.
pub(super) fn cross<const K: usize>(a: &V3<K>, b: &V3<K>) -> V3<K> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `s·a`.
pub(super) fn scale<const K: usize>(s: Dual<K>, a: &V3<K>) -> V3<K> {
    [s * a[0], s * a[1], s * a[2]]
}

/// `a + b`.
pub(super) fn add<const K: usize>(a: &V3<K>, b: &V3<K>) -> V3<K> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a − b`.
pub(super) fn sub<const K: usize>(a: &V3<K>, b: &V3<K>) -> V3<K> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The values of `a`.
pub(super) fn values<const K: usize>(a: &V3<K>) -> [f64; 3] {
    a.map(|x| x.v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let f = |x: Dual<2>, y: Dual<2>| {
            let (s, c) = (x * y).sin_cos();
            (s + c * x) / (y * y + 1.0).sqrt() - x * 3.0
        };
        let (x0, y0) = (0.7, -1.3);
        let g = f(Dual::var(x0, 0), Dual::var(y0, 1));
        let h = 1e-6;
        let fx = (f(Dual::cst(x0 + h), Dual::cst(y0)).v - f(Dual::cst(x0 - h), Dual::cst(y0)).v)
            / (2.0 * h);
        let fy = (f(Dual::cst(x0), Dual::cst(y0 + h)).v - f(Dual::cst(x0), Dual::cst(y0 - h)).v)
            / (2.0 * h);
        assert!((g.d[0] - fx).abs() < 1e-8 && (g.d[1] - fy).abs() < 1e-8);
    }
}
