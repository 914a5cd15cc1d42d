//! A small dense solver (LU with partial pivoting) for the fixed-size systems of the steady
//! problem (10×10 in-plane, 5×5 lateral, D3.10). Fixed-size arrays keep it allocation-free.

/// Solves `A x = b` in place by Gaussian elimination with partial pivoting. Returns `None` when
/// a pivot is zero or not finite (relative to the largest entry of its column), i.e. when the
/// system is singular to working precision.
#[allow(clippy::needless_range_loop)] // index loops are the clearest form of elimination
pub(crate) fn solve<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    let scale = a
        .iter()
        .flat_map(|row| row.iter())
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    for col in 0..N {
        let (piv, pmax) = (col..N)
            .map(|i| (i, a[i][col].abs()))
            .fold(
                (col, -1.0),
                |best, cur| if cur.1 > best.1 { cur } else { best },
            );
        if !(pmax.is_finite() && pmax > 1e-300 && pmax > scale * 1e-15) {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let inv = 1.0 / a[col][col];
        for i in col + 1..N {
            let f = a[i][col] * inv;
            if f != 0.0 {
                for j in col..N {
                    a[i][j] -= f * a[col][j];
                }
                b[i] -= f * b[col];
            }
        }
    }
    let mut x = [0.0; N];
    for i in (0..N).rev() {
        let mut s = b[i];
        for j in i + 1..N {
            s -= a[i][j] * x[j];
        }
        x[i] = s / a[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_permuted_system() {
        let a = [[0.0, 2.0, 1.0], [1.0, 0.0, 0.0], [3.0, 1.0, 4.0]];
        let x = [1.0, -2.0, 0.5];
        let b: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| a[i][j] * x[j]).sum());
        let y = solve(a, b).unwrap();
        for i in 0..3 {
            assert!((y[i] - x[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn rejects_singular() {
        assert!(solve([[1.0, 2.0], [2.0, 4.0]], [1.0, 1.0]).is_none());
        assert!(solve([[f64::NAN, 0.0], [0.0, 1.0]], [1.0, 1.0]).is_none());
    }
}
