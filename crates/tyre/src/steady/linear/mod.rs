//! Problem E (D3.10): the exact solution of the linearised steady-rolling problem, straight at
//! a slip angle ([`straight`]) and on a circle ([`circle`]).
//!
//! For fixed contact edges `(α1, α2)` the in-plane problem is a 10×10 linear system
//! (continuity of U, V, the U′- and V′-jumps (D3.8) and the no-kink condition (2.5) at both
//! edges) for the free-arc coefficients, `d1, d2` and `ν1k, ν3k`; the edges are then found by a
//! damped Newton iteration on the exact resultants `(P, F1)` (D3.9). The lateral problem is a
//! 5×5 linear system (continuity of W, the W′-jumps, and the closure D3.11 or the prescribed
//! `F2` of the paper).
//!
//! One file per stage, in the order of the implementation notes of `docs/derivation-steady.md`:
//! `model` (step 1, the constants), `in_plane` (steps 2–3, the in-plane system and its
//! resultants), `edges` (step 4, the Newton iteration on the edges), `lateral` (step 5),
//! `assemble` (step 6, outputs and warnings); beside them `free_arc` (the exact free-arc bases
//! (3.5)), `contact` (the contact fields, quadrature and resultants) and `validate` (the input
//! checks). [`straight`] and [`circle`] drive them for the two paths.

use super::{OperatingPoint, RollingTyre, SteadyError, SteadyState};

mod assemble;
mod circle;
mod contact;
mod edges;
mod free_arc;
mod in_plane;
mod lateral;
mod model;
mod straight;
mod validate;

pub(super) use straight::characteristics;
pub(super) use validate::validate_point;

/// Problem E at `point`: on a circle when it has a path radius, straight otherwise.
pub(super) fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<SteadyState, SteadyError> {
    match point.path_radius {
        Some(_) => circle::solve(tyre, point),
        None => straight::solve(tyre, point),
    }
}
