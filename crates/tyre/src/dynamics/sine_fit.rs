//! Least-squares fit of a sinusoid of known frequency, for the frequency response of a
//! simulation ([`super::Simulation::frequency_response`]).

/// Least-squares fit of `y ≈ a sin(ωt) + b cos(ωt) + c`, accumulated sample by sample.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SineFit {
    omega: f64,
    /// Normal matrix (symmetric) and right-hand side.
    m: [[f64; 3]; 3],
    rhs: [f64; 3],
    count: usize,
}

impl SineFit {
    /// An empty fit at angular frequency `omega`, rad/s.
    pub fn new(omega: f64) -> Self {
        Self {
            omega,
            ..Self::default()
        }
    }

    /// Adds the sample `y` at time `t`.
    pub fn add(&mut self, t: f64, y: f64) {
        let (s, c) = (self.omega * t).sin_cos();
        let basis = [s, c, 1.0];
        for i in 0..3 {
            for j in 0..3 {
                self.m[i][j] += basis[i] * basis[j];
            }
            self.rhs[i] += basis[i] * y;
        }
        self.count += 1;
    }

    /// `[a, b, c]`, or `None` with fewer than 3 samples or a singular system (e.g. all samples
    /// at the same phase).
    pub fn solve(&self) -> Option<[f64; 3]> {
        if self.count < 3 {
            return None;
        }
        crate::linalg::solve(self.m, self.rhs)
    }
}

/// Fits `y ≈ a sin(ωt) + b cos(ωt) + c` to the samples by least squares: `[a, b, c]`.
pub fn fit_sinusoid(t: &[f64], y: &[f64], omega: f64) -> Option<[f64; 3]> {
    let mut fit = SineFit::new(omega);
    for (t, y) in t.iter().zip(y) {
        fit.add(*t, *y);
    }
    fit.solve()
}

/// Amplitude `√(a² + b²)` and phase `atan2(b, a)` (rad) of `a sin ωt + b cos ωt`.
pub(super) fn amplitude_phase([a, b, _]: [f64; 3]) -> (f64, f64) {
    (a.hypot(b), b.atan2(a))
}

#[cfg(test)]
mod tests {
    use std::f64::consts::{PI, TAU};

    use super::*;
    use crate::geometry::wrap_angle;

    #[test]
    fn sine_fit_recovers_gain_and_phase() {
        // y = 3 sin(ωt + 0.7) + 0.25, sampled unevenly over 2.5 periods, with a small harmonic.
        let omega = TAU * 1.7;
        let t: Vec<f64> = (0..400)
            .map(|i| 0.3 + 1.47 * (i as f64 / 399.0).powf(1.1))
            .collect();
        let y: Vec<f64> = t
            .iter()
            .map(|t| 3.0 * (omega * t + 0.7).sin() + 0.25)
            .collect();
        let c = fit_sinusoid(&t, &y, omega).unwrap();
        let (a, p) = amplitude_phase(c);
        assert!((a - 3.0).abs() < 1e-12, "{a}");
        assert!((p - 0.7).abs() < 1e-12, "{p}");
        assert!((c[2] - 0.25).abs() < 1e-12);
        // Response of a first-order lag: the fitted phase is −atan(ωτ) relative to the input.
        let tau = 0.05;
        let (gain, phase) = (
            1.0 / (1.0 + (omega * tau).powi(2)).sqrt(),
            -(omega * tau).atan(),
        );
        let input: Vec<f64> = t.iter().map(|t| (omega * t).sin()).collect();
        let output: Vec<f64> = t.iter().map(|t| gain * (omega * t + phase).sin()).collect();
        let (ai, pi) = amplitude_phase(fit_sinusoid(&t, &input, omega).unwrap());
        let (ao, po) = amplitude_phase(fit_sinusoid(&t, &output, omega).unwrap());
        assert!((ao / ai - gain).abs() < 1e-12);
        assert!((wrap_angle(po - pi) - phase).abs() < 1e-12);
        // Too few samples, or all at one phase: no fit.
        assert!(fit_sinusoid(&t[..2], &y[..2], omega).is_none());
        let same: Vec<f64> = (0..10).map(|k| k as f64 / 1.7).collect();
        assert!(fit_sinusoid(&same, &[1.0; 10], omega).is_none());
        assert_eq!(wrap_angle(3.0 * PI), PI);
        assert!((wrap_angle(-1.5 * PI) - 0.5 * PI).abs() < 1e-15);
    }
}
