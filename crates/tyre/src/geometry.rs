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

/// Why a geometry was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A length is not a finite positive number.
    #[error("{name} = {value} m is not valid: it must be a finite length > 0 m")]
    NonPositiveLength {
        /// Name of the field.
        name: &'static str,
        /// Value given, m.
        value: f64,
    },
    /// The bead half-angle is outside (0, π).
    #[error("bead half-angle ψ0 = {value} rad ({deg:.3}°) is not valid: it must lie in (0°, 180°)", deg = value.to_degrees())]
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
    /// * `bead_half_angle` — `ψ0`, rad, in (0, π): the beads sit at `ψ = ±ψ0`.
    pub fn new(
        torus_radius: f64,
        tube_radius: f64,
        bead_half_angle: f64,
    ) -> Result<Self, GeometryError> {
        for (name, value) in [("a", torus_radius), ("b", tube_radius)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(GeometryError::NonPositiveLength { name, value });
            }
        }
        if !(bead_half_angle.is_finite() && bead_half_angle > 0.0 && bead_half_angle < PI) {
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
