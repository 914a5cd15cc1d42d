//! Dense and banded Gaussian elimination with partial pivoting, for the stage systems of one
//! collocation element and the block-banded Newton system of the free arc (D6.7).

#![allow(clippy::needless_range_loop)] // index loops over state components and stages are the clearest form here

/// A dense LU factorisation (row-major, `n × n`) with its row pivots.
pub(super) struct DenseLu {
    n: usize,
    a: Vec<f64>,
    piv: Vec<usize>,
}

impl DenseLu {
    /// Factors `a` (row-major `n × n`); `None` when a pivot is zero or not finite.
    pub(super) fn new(mut a: Vec<f64>, n: usize) -> Option<Self> {
        let mut piv = vec![0; n];
        for k in 0..n {
            let (mut p, mut best) = (k, a[k * n + k].abs());
            for i in k + 1..n {
                let v = a[i * n + k].abs();
                if v > best {
                    (p, best) = (i, v);
                }
            }
            if !(best.is_finite() && best > 1e-300) {
                return None;
            }
            piv[k] = p;
            if p != k {
                let (top, bottom) = a.split_at_mut(p * n);
                top[k * n..(k + 1) * n].swap_with_slice(&mut bottom[..n]);
            }
            let (top, bottom) = a.split_at_mut((k + 1) * n);
            let pivot_row = &top[k * n + k..(k + 1) * n];
            let inv = 1.0 / pivot_row[0];
            for row in bottom.chunks_exact_mut(n) {
                let f = row[k] * inv;
                row[k] = f;
                if f != 0.0 {
                    axpy(&mut row[k + 1..], -f, &pivot_row[1..]);
                }
            }
        }
        Some(Self { n, a, piv })
    }

    /// Solves for `cols` right-hand sides stored row-major in `b` (`n × cols`), in place.
    pub(super) fn solve(&self, b: &mut [f64], cols: usize) {
        let n = self.n;
        let b = &mut b[..n * cols];
        // The factor swapped whole rows (P A = L U): permute b first, then substitute.
        for k in 0..n {
            let p = self.piv[k];
            if p != k {
                let (top, bottom) = b.split_at_mut(p * cols);
                top[k * cols..(k + 1) * cols].swap_with_slice(&mut bottom[..cols]);
            }
        }
        if cols == 1 {
            self.solve_one(b);
            return;
        }
        // L y = b: row i less Σ_{k<i} L_ik · row k.
        for i in 1..n {
            let (done, rest) = b.split_at_mut(i * cols);
            let bi = &mut rest[..cols];
            let lrow = &self.a[i * n..i * n + i];
            for (bk, &f) in done.chunks_exact(cols).zip(lrow) {
                if f != 0.0 {
                    axpy(bi, -f, bk);
                }
            }
        }
        // U x = y from the last row up.
        for i in (0..n).rev() {
            let (head, solved) = b.split_at_mut((i + 1) * cols);
            let bi = &mut head[i * cols..];
            let urow = &self.a[i * n + i + 1..(i + 1) * n];
            for (bj, &f) in solved.chunks_exact(cols).zip(urow) {
                if f != 0.0 {
                    axpy(bi, -f, bj);
                }
            }
            let inv = 1.0 / self.a[i * n + i];
            bi.iter_mut().for_each(|x| *x *= inv);
        }
    }

    /// The substitutions for one permuted right-hand side, by row dot products.
    fn solve_one(&self, b: &mut [f64]) {
        let n = self.n;
        for i in 1..n {
            let s = dot(&self.a[i * n..i * n + i], &b[..i]);
            b[i] -= s;
        }
        for i in (0..n).rev() {
            let s = dot(&self.a[i * n + i + 1..(i + 1) * n], &b[i + 1..n]);
            b[i] = (b[i] - s) / self.a[i * n + i];
        }
    }
}

/// `Σ x_i y_i`.
fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}

/// `y += a·x` over the common length.
fn axpy(y: &mut [f64], a: f64, x: &[f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

/// A banded matrix with `kl` sub- and `ku` super-diagonals, stored with room for the fill of
/// partial pivoting (`kl` more super-diagonals), factored in place.
pub(super) struct Band {
    n: usize,
    kl: usize,
    width: usize,
    data: Vec<f64>,
    piv: Vec<usize>,
}

impl Band {
    /// A zero `n × n` band matrix.
    pub(super) fn zeros(n: usize, kl: usize, ku: usize) -> Self {
        let width = 2 * kl + ku + 1;
        Self {
            n,
            kl,
            width,
            data: vec![0.0; n * width],
            piv: vec![0; n],
        }
    }

    fn idx(&self, i: usize, j: usize) -> usize {
        debug_assert!(j + self.kl >= i && j + self.kl - i < self.width);
        i * self.width + (j + self.kl - i)
    }

    /// Sets entry `(i, j)`, which must lie in the band.
    pub(super) fn set(&mut self, i: usize, j: usize, v: f64) {
        let k = self.idx(i, j);
        self.data[k] = v;
    }

    /// Factors in place; `false` when a pivot is zero or not finite.
    pub(super) fn factor(&mut self) -> bool {
        let (n, kl, w) = (self.n, self.kl, self.width);
        for k in 0..n {
            let last = (k + kl).min(n - 1);
            let (mut p, mut best) = (k, self.data[self.idx(k, k)].abs());
            for i in k + 1..=last {
                let v = self.data[self.idx(i, k)].abs();
                if v > best {
                    (p, best) = (i, v);
                }
            }
            if !(best.is_finite() && best > 1e-300) {
                return false;
            }
            self.piv[k] = p;
            let jmax = (k + w - kl - 1).min(n - 1);
            if p != k {
                for j in k..=jmax {
                    let (a, b) = (self.idx(k, j), self.idx(p, j));
                    self.data.swap(a, b);
                }
            }
            let inv = 1.0 / self.data[self.idx(k, k)];
            for i in k + 1..=last {
                let ik = self.idx(i, k);
                let f = self.data[ik] * inv;
                self.data[ik] = f;
                if f != 0.0 {
                    for j in k + 1..=jmax {
                        let kj = self.data[self.idx(k, j)];
                        let ij = self.idx(i, j);
                        self.data[ij] -= f * kj;
                    }
                }
            }
        }
        true
    }

    /// Solves `A x = b` in place after [`Band::factor`].
    pub(super) fn solve(&self, b: &mut [f64]) {
        let (n, kl, w) = (self.n, self.kl, self.width);
        for k in 0..n {
            let p = self.piv[k];
            if p != k {
                b.swap(k, p);
            }
            let last = (k + kl).min(n - 1);
            for i in k + 1..=last {
                b[i] -= self.data[self.idx(i, k)] * b[k];
            }
        }
        for i in (0..n).rev() {
            let jmax = (i + w - kl - 1).min(n - 1);
            let mut s = b[i];
            for (j, bj) in b.iter().enumerate().take(jmax + 1).skip(i + 1) {
                s -= self.data[self.idx(i, j)] * bj;
            }
            b[i] = s / self.data[self.idx(i, i)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_and_dense_solvers_agree_with_the_product() {
        // A random banded matrix (fixed seed by a linear congruence) that needs pivoting.
        let (n, kl, ku) = (23, 4, 3);
        let mut seed = 12345_u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let mut dense = vec![0.0; n * n];
        let mut band = Band::zeros(n, kl, ku);
        for i in 0..n {
            for j in i.saturating_sub(kl)..(i + ku + 1).min(n) {
                let v = rnd();
                dense[i * n + j] = v;
                band.set(i, j, v);
            }
        }
        let x: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let b: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| dense[i * n + j] * x[j]).sum())
            .collect();
        assert!(band.factor());
        let mut xb = b.clone();
        band.solve(&mut xb);
        let lu = DenseLu::new(dense, n).unwrap();
        let mut xd = b;
        lu.solve(&mut xd, 1);
        for i in 0..n {
            assert!((xb[i] - x[i]).abs() < 1e-10 && (xd[i] - x[i]).abs() < 1e-10);
        }
    }
}
