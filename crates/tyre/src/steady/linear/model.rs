//! Step 1 of the implementation notes (`docs/derivation-steady.md`): the constants of one
//! solve of problem E, and the free-arc ends at the contact edges (D3.1).

use std::f64::consts::TAU;

use super::contact::{Geometry, LateralShape};
use super::free_arc::InPlaneRoots;
use crate::steady::{check_tyre, RollingTyre, SteadyError};
use crate::stiffness::Coefficients;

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
        check_tyre(tyre)?;
        let n = tyre.coefficients;
        let r = tyre.tread_radius;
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
    pub(super) fn arc(edges: [f64; 2]) -> (f64, f64) {
        (edges[1], TAU + edges[0])
    }
}

/// Edge `k`: angle, free-side point and `σ_k` (D3.1).
pub(super) fn edge_data(edges: [f64; 2], k: usize) -> (f64, f64, f64) {
    let (a, b) = Model::arc(edges);
    if k == 0 {
        (edges[0], b, 1.0)
    } else {
        (edges[1], a, -1.0)
    }
}
