//! The paper's first-order closed forms of steady rolling, with every erratum corrected:
//! straight rolling (3.9)–(3.11) as completed in D3.22–D3.23, the lateral problem with the
//! leading-edge closure D3.11 in closed form (D3.17, D3.19, D3.20), and the circle (4.8) at
//! `g0 = 0` as derived in D4.5.
//!
//! **What "first order" means here.** The in-plane state (edges, `d1`, `d2`, the edge reactions
//! `ν1k`, `ν3k`) is the paper's scheme of D3.13: the free arc is replaced by `[0, 2π]`
//! (`exp(D_k α_j) ≈ 1`) and the edge data `a_mj` of (3.7) are taken at first order. The lateral
//! problem depends on the in-plane state only through the edges (D3.10), and its solution for
//! given edges is elementary (D3.17); it is used as such, so that `F2` and `M3` are those of
//! (D3.19) and (D3.18)/(D3.20) evaluated at the first-order edges. The only first-order error
//! of `F2`, `M3`, `d3` is then the error of the edges.
//!
//! **The tread shape.** Contact: the contact solution (3.2) (D3.3) with `d = cos ε` and the
//! first-order constants (not its linearisation `U = −d2`, which would draw the flat contact
//! as a circular arc). Free arc, in plane: the paper's exponential solution (3.5),
//! `V = Σ C_k exp(D_k t)`, with the constants `C_k` of the first-order scheme (edge 2 at
//! `t = 0`, edge 1 at `t = 2π`), sampled on the true free arc `[α2, 2π + α1]` through the
//! linear map `t = 2π (α − α2)/(2π − (α2 − α1))`; derivatives are taken in `t`, which is the
//! paper's approximation `exp(D_k α_j) ≈ 1` again. `U = −V'`, tension from (D3.6a). Free arc,
//! lateral: the closed form (D3.17), which is exact for the given edges. The shape is therefore
//! continuous at the edges only to first order.
//!
//! One file per stage: `validate` (the input checks), `constants` (the roots `D1, D3` and the
//! constants `G13, G31, H1..H6` of (3.9)), `in_plane` (the first-order in-plane scheme, D3.23),
//! `lateral` (the lateral field for given edges, D3.17), `assemble` (reactions, tread shape,
//! warnings); [`straight`] and [`circle`] solve their lateral problems between them.

use self::constants::{h_constants, slow_fast_roots, HConstants};
use self::in_plane::{in_plane, InPlane};
pub(super) use self::validate::validate;
use super::{OperatingPoint, RollingTyre, SteadyError, SteadyState};

mod assemble;
mod circle;
mod constants;
mod in_plane;
mod lateral;
mod straight;
mod validate;

/// The paper's first-order steady state, corrected (D3.23, D3.17, D3.19, D3.20; D4.5 on a
/// circle). See the module documentation for what is first order and what is exact.
pub(super) fn solve(
    tyre: &RollingTyre,
    point: &OperatingPoint,
) -> Result<SteadyState, SteadyError> {
    match point.path_radius {
        None => straight::solve(tyre, point),
        Some(radius) => circle::solve(tyre, point, radius),
    }
}

/// The stages both paths share before their lateral problems: the input checks, the
/// constants of (3.9) and the first-order in-plane state at `cos_eps` (`cos ε`; 1 on a
/// circle). Returns the constants, the state and `g0`, N·m.
fn first_order_in_plane(
    tyre: &RollingTyre,
    point: &OperatingPoint,
    cos_eps: f64,
) -> Result<(HConstants, InPlane, f64), SteadyError> {
    validate(tyre, point)?;
    let g0 = tyre.g0(point.speed);
    let (dr1, dr3) = slow_fast_roots(tyre);
    let hc = h_constants(dr1, dr3);
    let ip = in_plane(tyre, &hc, point.load, point.longitudinal_force, cos_eps, g0)?;
    Ok((hc, ip, g0))
}

/// The tyre and the comparison of the unit tests.
#[cfg(test)]
mod testing {
    use crate::params::Tyre;
    use crate::sidewall::Reading;
    use crate::steady::RollingTyre;

    pub(super) fn passenger() -> RollingTyre {
        RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
    }

    pub(super) fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }
}
