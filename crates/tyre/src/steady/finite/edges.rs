//! The edge and balance rows of the free-arc problem (D6.3, D6.8, D6.9): positions matching
//! the contact at both edges, no concentrated vertical reaction (the tread leaves and enters
//! the plane tangentially, (2.5)), the lateral closure (D3.11, or the paper's given F2), and the
//! balance of P and F1 by the ring route.

#![allow(clippy::needless_range_loop)] // index loops over state components and stages are the clearest form here

use std::f64::consts::TAU;

use super::dual::{cross, sub, Dual, V3};
use super::free_arc::Params;
use super::model::{ContactParams, Model, Path};
use super::resultants::{contact_integrals, ring_force};
use crate::steady::Direction;

/// Dual slots of the rows: the state at `s = 0` (8), at `s = 1` (8), the parameters (5).
pub(super) const ROW_SLOTS: usize = 21;
const SLOT_END: usize = 8;
const SLOT_PARAMS: usize = 16;

/// What fixes the lateral position of the contact (D3.11).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Closure {
    /// No lateral kink where material enters (D3.11).
    LeadingEdge,
    /// The paper's reading: `F2/T0` given.
    LateralForce(f64),
    /// `q3` (`d3`, or `δ1` on the circle) given: the standing tyre shifted laterally.
    Offset(f64),
}

/// One finite problem: the model, the state size, the closure and the targets.
#[derive(Debug, Clone, Copy)]
pub(super) struct Problem {
    pub(super) model: Model,
    /// State size: 6 (straight), 8 (circle, with the accumulators `∫ŷ1, ∫ŷ2`).
    pub(super) d: usize,
    pub(super) closure: Closure,
    pub(super) direction: Direction,
    /// `P/T0`.
    pub(super) load: f64,
    /// `F1/T0`.
    pub(super) f1: f64,
}

/// The state at both ends of the free arc and the parameters, as duals.
#[derive(Debug, Clone, Copy)]
pub(super) struct Ends<const K: usize> {
    pub(super) y0: V3<K>,
    pub(super) m0: V3<K>,
    pub(super) ye: V3<K>,
    pub(super) me: V3<K>,
    /// `∫ŷ1 dα, ∫ŷ2 dα` over the free arc (circle).
    pub(super) q: [Dual<K>; 2],
    /// `[α1, α2, q1, d2, q3]`.
    pub(super) p: [Dual<K>; 5],
}

impl<const K: usize> Ends<K> {
    /// The ends with slots for `y(0)`, `y(1)` and the parameters (constants beyond `K`).
    pub(super) fn new(d: usize, y0: &[f64], ye: &[f64], p: &Params) -> Self {
        let at = |y: &[f64], i: usize, base: usize| Dual::var(y[i], base + i);
        let q = if d == 8 {
            [at(ye, 6, SLOT_END), at(ye, 7, SLOT_END)]
        } else {
            [Dual::cst(0.0); 2]
        };
        Self {
            y0: std::array::from_fn(|i| at(y0, i, 0)),
            m0: std::array::from_fn(|i| at(y0, 3 + i, 0)),
            ye: std::array::from_fn(|i| at(ye, i, SLOT_END)),
            me: std::array::from_fn(|i| at(ye, 3 + i, SLOT_END)),
            q,
            p: std::array::from_fn(|k| Dual::var(p[k], SLOT_PARAMS + k)),
        }
    }

    /// The contact unknowns.
    pub(super) fn contact(&self) -> ContactParams<K> {
        ContactParams {
            q1: self.p[2],
            d2: self.p[3],
            q3: self.p[4],
        }
    }
}

/// The rows, split as the block-banded solve takes them: those of `s = 0` and `s = 1` that go
/// into the band (positions; the accumulators start at zero), and the five border rows
/// (vertical tangency at both edges, closure, P, F1).
pub(super) struct Rows<const K: usize> {
    pub(super) left: Vec<Dual<K>>,
    pub(super) right: Vec<Dual<K>>,
    pub(super) border: [Dual<K>; 5],
}

/// Evaluates every edge and balance row.
pub(super) fn rows<const K: usize>(prob: &Problem, y0: &[f64], ye: &[f64], p: &Params) -> Rows<K> {
    let model = &prob.model;
    let e = Ends::<K>::new(prob.d, y0, ye, p);
    let c = e.contact();
    let (a1, a2) = (e.p[0], e.p[1]);
    let trailing = model.contact_point(a2, &c);
    let leading = model.contact_point(a1, &c);
    let free0 = model.free_point(a2, &e.y0, &e.m0);
    let free_e = model.free_point(a1 + TAU, &e.ye, &e.me);
    let mut left: Vec<Dual<K>> = sub(&e.y0, &trailing.y).to_vec();
    if prob.d == 8 {
        left.push(Dual::var(y0[6], 6));
        left.push(Dual::var(y0[7], 7));
    }
    let right: Vec<Dual<K>> = sub(&e.ye, &leading.y).to_vec();
    // (2.5): no concentrated vertical reaction, (m̂_f − m̂_c)·e3 = 0 with
    // m̂_c = −(ρr²Ω²/T0) t_c + p̂_c η1 and t_c horizontal (D6.3).
    let tang0 = e.m0[2] - trailing.p * trailing.eta1[2];
    let tang_e = e.me[2] - leading.p * leading.eta1[2];
    let kink = |t: &V3<K>, tc: &V3<K>| cross(t, tc)[2];
    let closure = match prob.closure {
        Closure::LeadingEdge => match prob.direction {
            Direction::Forward => kink(&free_e.t, &leading.t),
            Direction::Backward => kink(&free0.t, &trailing.t),
        },
        Closure::LateralForce(f2) => {
            let ci = contact_integrals(model, &e);
            ring_force(model, &e, &ci.force)[1] - f2
        }
        Closure::Offset(q3) => e.p[4] - q3,
    };
    let ci = contact_integrals(model, &e);
    let force = ring_force(model, &e, &ci.force);
    let border = [
        tang0,
        tang_e,
        closure,
        -force[2] - prob.load,
        force[0] - prob.f1,
    ];
    Rows {
        left,
        right,
        border,
    }
}

/// `Some((R/r, ω))` on the circle.
pub(super) fn circle(model: &Model) -> Option<(f64, f64)> {
    match model.path {
        Path::Circle { radius_r, omega } => Some((radius_r, omega)),
        Path::Straight { .. } => None,
    }
}
