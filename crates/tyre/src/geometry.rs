//! Undeformed geometry of the tyre: the torus of section 1 of the paper.
//!
//! The sidewall is the part `|ψ| ≤ ψ0` of a torus whose tube (cross-section) circle has radius
//! `b` and whose centre circle has radius `a` about the wheel axis. The tread line is the
//! equator `ψ = 0`, of radius `r = a + b`; the beads are the circles `ψ = ±ψ0`, clamped to the rim.
//! The meridian section used throughout is the half-plane through the axle at angle `φ`, with
//! coordinates ρ (distance from the axle) and y (along the axle).

use std::f64::consts::PI;

/// The angle `angle` (rad) wrapped to (−π, π] (−π itself maps to π): the contact angle α of the
/// paper, measured from the downward vertical.
///
/// ```
/// use std::f64::consts::PI;
/// assert_eq!(tyre::geometry::wrap_angle(-PI), PI);
/// assert!((tyre::geometry::wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
/// ```
pub fn wrap_angle(angle: f64) -> f64 {
    let x = (angle + PI).rem_euclid(2.0 * PI) - PI;
    if x <= -PI {
        x + 2.0 * PI
    } else {
        x
    }
}

/// Smallest bead half-angle ψ0 accepted, degrees.
///
/// The shape functions (1.9) divide by `Δ = ψ0 sin ψ0 − 2 + 2 cos ψ0 ≈ −ψ0⁴/12`, and their
/// numerators cancel to the same order, so about `2 log10(12/ψ0⁴)` digits are lost: n0 (which
/// scales as ψ0³ for small ψ0) is off by 0.3 % at ψ0 = 1°, by 12 % at 0.5°, is noise (changing
/// sign) below 0.05°, and Δ rounds to zero (non-finite coefficients) below about 0.02°. At 5° the
/// loss is below 1e-6 relative. No tyre has beads this close together: ψ0 = 5° puts the rim
/// width `2b sin ψ0` at 0.17 b.
pub const MIN_BEAD_HALF_ANGLE_DEG: f64 = 5.0;

/// Range of the lengths `a`, `b` accepted, m: a micrometre to a thousand kilometres, so that
/// `r³` and the coefficients' powers of the size stay far inside the f64 range.
pub const LENGTH_RANGE_M: (f64, f64) = (1e-6, 1e6);

/// Largest aspect ratio `a/b` accepted: the dimensionless coefficients grow as `(a/b)³`
/// (D1.10), and a/b = 1e4 (a tube of 1 mm on a wheel of 10 m) is already no tyre.
pub const MAX_ASPECT_RATIO: f64 = 1e4;

/// Why a geometry was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A length is not a finite positive number within [`LENGTH_RANGE_M`].
    #[error(
        "{name} = {value:e} m is not valid: it must be a finite length from {min:e} m to {max:e} m",
        min = LENGTH_RANGE_M.0,
        max = LENGTH_RANGE_M.1
    )]
    NonPositiveLength {
        /// Name of the field.
        name: &'static str,
        /// Value given, m.
        value: f64,
    },
    /// `a/b` exceeds [`MAX_ASPECT_RATIO`].
    #[error("a/b = {ratio:e} (a = {a:e} m, b = {b:e} m) is not valid: it must be at most {MAX_ASPECT_RATIO:e}")]
    AspectRatioTooLarge {
        /// `a/b`.
        ratio: f64,
        /// Torus centre-circle radius, m.
        a: f64,
        /// Tube radius, m.
        b: f64,
    },
    /// The bead half-angle is outside [[`MIN_BEAD_HALF_ANGLE_DEG`], 180°).
    #[error(
        "bead half-angle ψ0 = {value:.6} rad ({deg:.4}°) is not valid: it must lie in [{MIN_BEAD_HALF_ANGLE_DEG}°, 180°) \
         (below {MIN_BEAD_HALF_ANGLE_DEG}° the shape functions (1.9) lose their digits to cancellation)",
        deg = value.to_degrees()
    )]
    BeadAngleOutOfRange {
        /// Value given, rad.
        value: f64,
    },
    /// The beads would sit on or across the wheel axis: the model needs a bead radius
    /// `a + b cos ψ0 > 0`, i.e. `a/b > −cos ψ0` (always met for ψ0 ≤ 90°).
    #[error(
        "bead radius a + b cos ψ0 = {bead_radius} m (a = {a} m, b = {b} m, ψ0 = {deg:.3}°) is not valid: \
         it must be > 0, i.e. a/b = {ratio:.4} must exceed −cos ψ0 = {min_ratio:.4}, or the sidewall crosses the axle",
        bead_radius = a + b * bead_half_angle.cos(),
        deg = bead_half_angle.to_degrees(),
        ratio = a / b,
        min_ratio = -bead_half_angle.cos()
    )]
    SidewallCrossesAxle {
        /// Torus centre-circle radius, m.
        a: f64,
        /// Tube radius, m.
        b: f64,
        /// Bead half-angle, rad.
        bead_half_angle: f64,
    },
}

/// Undeformed toroidal geometry of the sidewall (section 1, (1.1)).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TorusGeometry {
    torus_radius: f64,
    tube_radius: f64,
    bead_half_angle: f64,
}

impl TorusGeometry {
    /// Builds and validates a geometry.
    ///
    /// * `torus_radius` — `a`, m: wheel axis to the centre circle of the tube.
    /// * `tube_radius` — `b`, m: radius of the tube (the meridian circle).
    /// * `bead_half_angle` — `ψ0`, rad, in [[`MIN_BEAD_HALF_ANGLE_DEG`] (in rad), π): the beads
    ///   sit at `ψ = ±ψ0`.
    pub fn new(
        torus_radius: f64,
        tube_radius: f64,
        bead_half_angle: f64,
    ) -> Result<Self, GeometryError> {
        for (name, value) in [("a", torus_radius), ("b", tube_radius)] {
            if !(value.is_finite() && (LENGTH_RANGE_M.0..=LENGTH_RANGE_M.1).contains(&value)) {
                return Err(GeometryError::NonPositiveLength { name, value });
            }
        }
        let ratio = torus_radius / tube_radius;
        if ratio > MAX_ASPECT_RATIO {
            return Err(GeometryError::AspectRatioTooLarge {
                ratio,
                a: torus_radius,
                b: tube_radius,
            });
        }
        if !(bead_half_angle.is_finite()
            && bead_half_angle >= MIN_BEAD_HALF_ANGLE_DEG.to_radians()
            && bead_half_angle < PI)
        {
            return Err(GeometryError::BeadAngleOutOfRange {
                value: bead_half_angle,
            });
        }
        // The sidewall |ψ| ≤ ψ0 must stay clear of the axle; the rest of the torus (which
        // self-intersects when a < b) is not part of the tyre.
        if torus_radius + tube_radius * bead_half_angle.cos() <= 0.0 {
            return Err(GeometryError::SidewallCrossesAxle {
                a: torus_radius,
                b: tube_radius,
                bead_half_angle,
            });
        }
        Ok(Self {
            torus_radius,
            tube_radius,
            bead_half_angle,
        })
    }

    /// `a`, m: wheel axis to the centre circle of the tube.
    pub fn torus_radius(&self) -> f64 {
        self.torus_radius
    }

    /// `b`, m: the tube (meridian circle) radius.
    pub fn tube_radius(&self) -> f64 {
        self.tube_radius
    }

    /// `ψ0`, rad: the bead half-angle.
    pub fn bead_half_angle(&self) -> f64 {
        self.bead_half_angle
    }

    /// `r = a + b`, m: radius of the tread line.
    pub fn tread_radius(&self) -> f64 {
        self.torus_radius + self.tube_radius
    }

    /// `a/b`, dimensionless.
    pub fn aspect_ratio(&self) -> f64 {
        self.torus_radius / self.tube_radius
    }

    /// `r/b`, dimensionless: the factor that turns tread displacements (scaled by `r`) into
    /// sidewall displacements (scaled by `b`), see (1.4) and (1.8).
    pub fn tread_to_tube_ratio(&self) -> f64 {
        self.tread_radius() / self.tube_radius
    }

    /// Bead radius `a + b cos ψ0`, m: distance of the bead circles from the axle.
    pub fn bead_radius(&self) -> f64 {
        self.torus_radius + self.tube_radius * self.bead_half_angle.cos()
    }

    /// Bead axial half-spacing `b sin ψ0`, m (the rim width is twice this).
    pub fn bead_half_width(&self) -> f64 {
        self.tube_radius * self.bead_half_angle.sin()
    }

    /// Section height `r − (a + b cos ψ0)`, m: tread line above the bead circles.
    pub fn section_height(&self) -> f64 {
        self.tread_radius() - self.bead_radius()
    }

    /// Section width, m: the largest axial extent of the sidewall, `2b` if ψ0 ≥ π/2, else `2b sin ψ0`.
    pub fn section_width(&self) -> f64 {
        if self.bead_half_angle >= PI / 2.0 {
            2.0 * self.tube_radius
        } else {
            2.0 * self.bead_half_width()
        }
    }

    /// Undeformed enclosed volume `V0`, m³: the meridian region bounded by the sidewall arc
    /// `|ψ| ≤ ψ0` and the straight rim line between the beads, revolved about the axle
    /// (Pappus: `V0 = 2π · A · ρ̄`), derivation D1.9.
    pub fn enclosed_volume(&self) -> f64 {
        let (a, b, p0) = (self.torus_radius, self.tube_radius, self.bead_half_angle);
        // Circular segment of half-angle ψ0 (measured from the outer equator), cut off by the
        // chord at ρ = a + b cos ψ0: area b²(ψ0 − sin ψ0 cos ψ0), first moment about the tube
        // centre (in ρ) (2/3) b³ sin³ψ0.
        let area = b * b * (p0 - p0.sin() * p0.cos());
        let moment = 2.0 / 3.0 * b.powi(3) * p0.sin().powi(3);
        2.0 * PI * (a * area + moment)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regression (issue 15): ψ0 = 0.01° made the coefficients panic in `TrigPoly::mul` and
    /// ψ0 = 0.05° gave noise; both are now rejected with the bound in the message.
    #[test]
    fn bead_half_angle_below_the_bound_is_rejected_naming_it() {
        for deg in [0.01, 0.05, 1.0, 4.999] {
            let e = TorusGeometry::new(0.2285, 0.085, f64::to_radians(deg)).unwrap_err();
            assert!(
                matches!(e, GeometryError::BeadAngleOutOfRange { .. }),
                "{e}"
            );
            assert!(e.to_string().contains("[5°, 180°)"), "{e}");
        }
        assert!(TorusGeometry::new(0.2285, 0.085, MIN_BEAD_HALF_ANGLE_DEG.to_radians()).is_ok());
    }

    /// Regression (issue 15): a = 1e200, b = 1e199 was a valid geometry whose coefficients
    /// overflowed; lengths and a/b now have documented bounds.
    #[test]
    fn lengths_and_aspect_ratio_out_of_range_are_rejected() {
        let psi0 = 1.0;
        for (a, b) in [(1e200, 1e199), (0.2, 1e-300), (1e-7, 1e-7), (2e6, 1.0)] {
            let e = TorusGeometry::new(a, b, psi0).unwrap_err();
            assert!(matches!(e, GeometryError::NonPositiveLength { .. }), "{e}");
        }
        let e = TorusGeometry::new(1e3, 1e-5, psi0).unwrap_err();
        assert!(
            matches!(e, GeometryError::AspectRatioTooLarge { .. }),
            "{e}"
        );
        assert!(TorusGeometry::new(1e6, 1e6, psi0).is_ok());
        assert!(TorusGeometry::new(1e-6, 1e-6, psi0).is_ok());
    }
}
