//! The meridian section of exact circular half-fibres (D1.15, D1.16).
//!
//! With `v = 0` every meridian section stays in its half-plane, and the enclosed volume is
//! `V = ∫ Q(u, w) dφ` with `Q = ∬ ρ dA` the first moment of the section about the axle
//! (m³/rad). Each half-fibre is the circular arc of length `L = bψ0` from its fixed bead to the
//! tread point; the section is the triangle (tread point, both beads) plus two circular
//! segments, each between a chord and its arc (D1.15). `Q` and its first and second partial
//! derivatives in `(u, w)` are computed together by forward-mode differentiation of that closed
//! form ([`Dual`]): exact up to round-off, no difference quotients.
//!
//! Local coordinates of the section: `X = ρ − ρ_b` (`ρ_b = a + b cos ψ0`, the bead radius),
//! `Y = y`. The beads are `(0, ±H)`, `H = b sin ψ0`; the tread point is
//! `(X0 + r u, r w)`, `X0 = b(1 − cos ψ0)`.

use std::ops::{Add, Mul, Sub};

use crate::geometry::TorusGeometry;

/// A number with its gradient and Hessian in the two variables `(u, w)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Dual {
    /// The value.
    pub(super) v: f64,
    /// `[∂/∂u, ∂/∂w]`.
    pub(super) g: [f64; 2],
    /// `[∂²/∂u², ∂²/∂u∂w, ∂²/∂w²]`.
    pub(super) h: [f64; 3],
}

impl Dual {
    #[inline]
    fn constant(v: f64) -> Self {
        Self {
            v,
            g: [0.0; 2],
            h: [0.0; 3],
        }
    }

    /// `v + slope · (variable k)`.
    #[inline]
    fn variable(v: f64, k: usize, slope: f64) -> Self {
        let mut g = [0.0; 2];
        g[k] = slope;
        Self { v, g, h: [0.0; 3] }
    }

    /// `f(self)` from `f, f', f''` at `self.v` (the chain rule to second order).
    #[inline]
    fn chain(self, f0: f64, f1: f64, f2: f64) -> Self {
        let g = self.g;
        Self {
            v: f0,
            g: [f1 * g[0], f1 * g[1]],
            h: [
                f1 * self.h[0] + f2 * g[0] * g[0],
                f1 * self.h[1] + f2 * g[0] * g[1],
                f1 * self.h[2] + f2 * g[1] * g[1],
            ],
        }
    }

    #[inline]
    fn recip(self) -> Self {
        let i = 1.0 / self.v;
        self.chain(i, -i * i, 2.0 * i * i * i)
    }

    #[inline]
    fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        self.chain(s, 0.5 / s, -0.25 / (s * self.v))
    }

    /// `(sin self, cos self)` from `sin, cos` of `self.v`, already known.
    #[inline]
    fn sin_cos_from(self, s: f64, c: f64) -> (Self, Self) {
        (self.chain(s, c, -s), self.chain(c, -s, -c))
    }

    /// `x ∈ (0, π)` with `sin x / x = self` (for `0 < self < 1`) and `sin x, cos x`: Halley in
    /// f64, then the derivatives by implicit differentiation, `x' = 1/sinc'(x)`,
    /// `x'' = −sinc''(x)/sinc'(x)³`.
    #[inline]
    fn inverse_sinc(self, guess: f64) -> (Self, Self, Self) {
        let (x, s, c) = inverse_sinc(self.v, guess);
        let d1 = (x * c - s) / (x * x);
        let d2 = (2.0 * s - 2.0 * x * c - x * x * s) / (x * x * x);
        let xd = self.chain(x, 1.0 / d1, -d2 / (d1 * d1 * d1));
        let (sd, cd) = xd.sin_cos_from(s, c);
        (xd, sd, cd)
    }
}

impl Add for Dual {
    type Output = Dual;
    #[inline]
    fn add(self, o: Dual) -> Dual {
        Dual {
            v: self.v + o.v,
            g: [self.g[0] + o.g[0], self.g[1] + o.g[1]],
            h: [self.h[0] + o.h[0], self.h[1] + o.h[1], self.h[2] + o.h[2]],
        }
    }
}

impl Sub for Dual {
    type Output = Dual;
    #[inline]
    fn sub(self, o: Dual) -> Dual {
        self + o * -1.0
    }
}

impl Mul for Dual {
    type Output = Dual;
    #[inline]
    fn mul(self, o: Dual) -> Dual {
        let (a, b) = (self, o);
        Dual {
            v: a.v * b.v,
            g: [a.g[0] * b.v + a.v * b.g[0], a.g[1] * b.v + a.v * b.g[1]],
            h: [
                a.h[0] * b.v + 2.0 * a.g[0] * b.g[0] + a.v * b.h[0],
                a.h[1] * b.v + a.g[0] * b.g[1] + a.g[1] * b.g[0] + a.v * b.h[1],
                a.h[2] * b.v + 2.0 * a.g[1] * b.g[1] + a.v * b.h[2],
            ],
        }
    }
}

impl Mul<f64> for Dual {
    type Output = Dual;
    #[inline]
    fn mul(self, k: f64) -> Dual {
        Dual {
            v: self.v * k,
            g: [self.g[0] * k, self.g[1] * k],
            h: [self.h[0] * k, self.h[1] * k, self.h[2] * k],
        }
    }
}

impl Add<f64> for Dual {
    type Output = Dual;
    #[inline]
    fn add(self, k: f64) -> Dual {
        Dual {
            v: self.v + k,
            ..self
        }
    }
}

/// Solves `sin x / x = s` for `x ∈ (0, π)`, `0 < s < 1`, and returns `(x, sin x, cos x)`.
/// `sinc` is strictly decreasing there, so the root is unique. Halley's iteration from `guess`
/// (cubic convergence: from the undeformed half-angle, two or three steps), safeguarded by
/// bisection on the bracket. A step `δ ≤ 1e-6 x` leaves an error `O(δ³)` below round-off, so it
/// is the last, and `sin, cos` at the root follow from those at the last iterate by the
/// rotation by `−δ` (to `O(δ⁴)`), with no further evaluation.
fn inverse_sinc(s: f64, guess: f64) -> (f64, f64, f64) {
    let (mut lo, mut hi) = (0.0, std::f64::consts::PI);
    let mut x = guess.clamp(1e-3, 3.1);
    for _ in 0..100 {
        let (sx, cx) = x.sin_cos();
        let g = sx / x - s;
        let g1 = (x * cx - sx) / (x * x);
        let g2 = (2.0 * sx - 2.0 * x * cx - x * x * sx) / (x * x * x);
        let step = g * g1 / (g1 * g1 - 0.5 * g * g2);
        if step.abs() <= 1e-6 * x {
            let (cd, sd) = (1.0 - 0.5 * step * step, step * (1.0 - step * step / 6.0));
            return (x - step, sx * cd - cx * sd, cx * cd + sx * sd);
        }
        if g > 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let next = x - step;
        x = if next > lo && next < hi {
            next
        } else {
            0.5 * (lo + hi)
        };
    }
    let (sx, cx) = x.sin_cos();
    (x, sx, cx)
}

/// Why a tread point has no exact-arcs section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum NoSection {
    /// The chord from the tread point to a bead (`+1`: the bead at `y > 0`, `−1`: at `y < 0`)
    /// is not shorter than the fibre: `chord / (bψ0)` is given.
    ChordTooLong { side: i8, chord_over_length: f64 },
    /// The tread point is not outside the bead line: `X = r(1 + u) − ρ_b` (m) is given.
    InsideBeadLine { offset: f64 },
    /// The two fibres meet at the tread point at an interior angle (rad, given) ≤ 0: they
    /// would cross.
    FibresFold { angle: f64 },
}

/// The constants of one torus's section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Section {
    /// `ρ_b = a + b cos ψ0`, m.
    rho_b: f64,
    /// `H = b sin ψ0`, m.
    half_width: f64,
    /// `X0 = b(1 − cos ψ0)`, m.
    x0: f64,
    /// `r = a + b`, m.
    r: f64,
    /// `L = bψ0`, m.
    length: f64,
    /// `ψ0/2`: the half-angle of each undeformed arc (the start of the Newton solve).
    half_angle: f64,
}

impl Section {
    pub(super) fn new(g: &TorusGeometry) -> Self {
        let (b, psi0) = (g.tube_radius(), g.bead_half_angle());
        Self {
            rho_b: g.bead_radius(),
            half_width: g.bead_half_width(),
            x0: 2.0 * b * (0.5 * psi0).sin().powi(2),
            r: g.tread_radius(),
            length: b * psi0,
            half_angle: 0.5 * psi0,
        }
    }

    /// `Q(u, w) = ∬ ρ dA` (m³/rad) with its derivatives in `(u, w)` (D1.15), or why the
    /// section does not exist (D1.16).
    pub(super) fn first_moment(&self, u: f64, w: f64) -> Result<Dual, NoSection> {
        let xt = Dual::variable(self.x0 + self.r * u, 0, self.r);
        let yt = Dual::variable(self.r * w, 1, self.r);
        if xt.v.is_nan() || xt.v <= 0.0 {
            return Err(NoSection::InsideBeadLine { offset: xt.v });
        }
        let hw = Dual::constant(self.half_width);
        let (top, turn_top) = self.segments(xt, hw - yt, 1)?;
        let (bottom, turn_bottom) = self.segments(xt, hw + yt, -1)?;
        // The interior angle of the section at the tread point, between the two fibres (π on
        // the torus): at 0 they are tangent, below they cross (D1.16).
        let angle = 2.0 * std::f64::consts::PI - turn_top - turn_bottom;
        if angle.is_nan() || angle <= 0.0 {
            return Err(NoSection::FibresFold { angle });
        }
        // Triangle (tread point, both beads): area X·H, first moment ∬X dA = area·X/3.
        let triangle = xt * (xt * (1.0 / 3.0) + self.rho_b) * self.half_width;
        Ok(triangle + top + bottom)
    }

    /// `∬ ρ dA` of the circular segment between the chord from the tread point
    /// `(X, Y)` to the bead `(0, ±H)` and its arc of length `L`, with `h = H ∓ Y` (D1.15):
    /// `L²α(x)(ρ_b + X/2) + L³β(x) h/c`, `c = √(X² + h²)`, `sin x / x = c/L`; with the angle
    /// `atan2(h, X) + x` between the fibre's tangent at the tread point and the −X direction
    /// (so the interior angle at the tread point is 2π minus the sum over both fibres).
    fn segments(&self, xt: Dual, h: Dual, side: i8) -> Result<(Dual, f64), NoSection> {
        let l = self.length;
        let chord = (xt * xt + h * h).sqrt();
        let ratio = chord * (1.0 / l);
        if !(ratio.v < 1.0 && ratio.v > 0.0) {
            return Err(NoSection::ChordTooLong {
                side,
                chord_over_length: ratio.v,
            });
        }
        let (x, s, c) = ratio.inverse_sinc(self.half_angle);
        let inv_x2 = (x * x).recip();
        // α = (2x − sin 2x)/(8x²): segment area / L²; β = [⅔ sin³x − (x − sin x cos x) cos x]/(8x³):
        // first moment about the chord / L³.
        let sc = s * c;
        let alpha = (x - sc) * inv_x2 * 0.25;
        let beta = (s * s * s * (2.0 / 3.0) - (x - sc) * c) * inv_x2 * x.recip() * 0.125;
        let area_part = alpha * (xt * 0.5 + self.rho_b) * (l * l);
        let moment_part = beta * h * chord.recip() * (l * l * l);
        Ok((area_part + moment_part, h.v.atan2(xt.v) + x.v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn passenger() -> TorusGeometry {
        TorusGeometry::new(0.2285, 0.085, 116.6_f64.to_radians()).unwrap()
    }

    /// The undeformed section is the torus section: `2πQ(0, 0)` is the Pappus volume (D1.9).
    #[test]
    fn undeformed_first_moment_is_the_pappus_volume() {
        for (psi0, aspect) in [(30.0, 1.2), (116.6, 2.7), (170.0, 10.0)] {
            let b = 0.085;
            let g = TorusGeometry::new(aspect * b, b, f64::to_radians(psi0)).unwrap();
            let q = Section::new(&g).first_moment(0.0, 0.0).unwrap();
            let v0 = g.enclosed_volume();
            let v = std::f64::consts::TAU * q.v;
            assert!((v - v0).abs() <= 1e-13 * v0, "ψ0 = {psi0}: {v} vs {v0}");
            // Mirror symmetry y → −y: no first derivative in w, no mixed second derivative.
            assert!(q.g[1].abs() <= 1e-14 * q.g[0].abs());
            assert!(q.h[1].abs() <= 1e-12 * q.h[0].abs());
        }
    }

    #[test]
    fn inverse_sinc_inverts_sinc() {
        for x in [1e-2, 0.3, 1.0, 2.0, 3.0] {
            let s = f64::sin(x) / x;
            for guess in [0.01, 1.0, 3.0] {
                let (y, sy, cy) = inverse_sinc(s, guess);
                assert!((y - x).abs() <= 1e-13 * x.max(1.0), "{x} from {guess}: {y}");
                assert!((sy - y.sin()).abs() <= 1e-15 && (cy - y.cos()).abs() <= 1e-15);
            }
        }
    }

    /// The forward-mode derivatives against central differences of the value.
    #[test]
    fn dual_derivatives_match_differences() {
        let s = Section::new(&passenger());
        let (u, w) = (-0.05, 0.02);
        let q = s.first_moment(u, w).unwrap();
        let e = 1e-5;
        let val = |u: f64, w: f64| s.first_moment(u, w).unwrap();
        let du = (val(u + e, w).v - val(u - e, w).v) / (2.0 * e);
        let dw = (val(u, w + e).v - val(u, w - e).v) / (2.0 * e);
        let duu = (val(u + e, w).g[0] - val(u - e, w).g[0]) / (2.0 * e);
        let duw = (val(u, w + e).g[0] - val(u, w - e).g[0]) / (2.0 * e);
        let dww = (val(u, w + e).g[1] - val(u, w - e).g[1]) / (2.0 * e);
        let scale = q.g[0].abs();
        assert!((du - q.g[0]).abs() <= 1e-8 * scale);
        assert!((dw - q.g[1]).abs() <= 1e-8 * scale);
        let scale = q.h[0].abs();
        assert!((duu - q.h[0]).abs() <= 1e-7 * scale);
        assert!((duw - q.h[1]).abs() <= 1e-7 * scale);
        assert!((dww - q.h[2]).abs() <= 1e-7 * scale);
    }

    #[test]
    fn out_of_range_points_are_named() {
        let s = Section::new(&passenger());
        assert!(matches!(
            s.first_moment(0.2, 0.0),
            Err(NoSection::ChordTooLong { side: 1, .. })
        ));
        assert!(matches!(
            s.first_moment(-0.5, 0.0),
            Err(NoSection::InsideBeadLine { .. })
        ));
        // Between the fold (u ≈ −0.294) and the bead line (u ≈ −0.393).
        assert!(matches!(
            s.first_moment(-0.35, 0.0),
            Err(NoSection::FibresFold { .. })
        ));
        assert!(s.first_moment(-0.29, 0.0).is_ok());
        assert!(matches!(
            s.first_moment(f64::NAN, 0.0),
            Err(NoSection::InsideBeadLine { .. })
        ));
    }
}
