//! Steady-rolling quantities against load: the characteristics row with the validity warnings
//! of the linear theory at that load, the vertical stiffness at any operating point, and the
//! load sweep of contact length, deflection and vertical stiffness.

use serde::Serialize;

use super::{characteristics, solve, Characteristics, OperatingPoint, RollingTyre, SteadyError};
use super::{SteadyMethod, ValidityWarning};

/// Slip angle of the exact steady state whose warnings decide whether a load is within the
/// linear theory's validity, deg (D3.15: `(n1 + n12) d2 / |n0| ≪ 1` limits it to small loads).
pub const VALIDITY_SLIP_ANGLE_DEG: f64 = 1.0;

/// Loads of a characteristics table when none are given, N.
pub const DEFAULT_CHARACTERISTICS_LOADS: [f64; 9] = [
    10.0, 30.0, 100.0, 200.0, 300.0, 500.0, 1000.0, 2000.0, 3000.0,
];

/// Relative load step `h/P` of the central difference of [`vertical_stiffness`] (the same
/// step as [`characteristics`]' vertical stiffness).
pub const VERTICAL_STIFFNESS_STEP: f64 = 1e-3;

/// The characteristics at one load with the validity warnings of the steady state there.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CharacteristicsRow {
    /// The characteristics (straight rolling, `F1 = 0`, forward, derivatives at ε = 0).
    pub characteristics: Characteristics,
    /// Warnings of the exact steady state at this load and ε = [`VALIDITY_SLIP_ANGLE_DEG`].
    pub warnings: Vec<ValidityWarning>,
}

impl CharacteristicsRow {
    /// Whether the load is within the linear theory's validity (no warnings).
    pub fn within_validity(&self) -> bool {
        self.warnings.is_empty()
    }
}

/// Characteristics and validity warnings at `load`, N.
pub fn characteristics_row(
    rolling: &RollingTyre,
    load: f64,
) -> Result<CharacteristicsRow, SteadyError> {
    let characteristics = characteristics(rolling, load)?;
    let point = OperatingPoint::straight(load, VALIDITY_SLIP_ANGLE_DEG.to_radians());
    let warnings = solve(rolling, &point, SteadyMethod::Exact)?.warnings;
    Ok(CharacteristicsRow {
        characteristics,
        warnings,
    })
}

/// Vertical stiffness `k_z = ∂P/∂(r d2)`, N/m, at `point` by `method`: the central difference
/// `k_z ≈ 2h / (r [d2(P + h) − d2(P − h)])` with `h = `[`VERTICAL_STIFFNESS_STEP`]` · P`, every
/// other input of `point` held. At straight rolling, ε = 0, `F1 = 0` (exact) it is the
/// vertical stiffness of [`characteristics`].
pub fn vertical_stiffness(
    rolling: &RollingTyre,
    point: &OperatingPoint,
    method: SteadyMethod,
) -> Result<f64, SteadyError> {
    let p = point.load;
    let at = |load: f64| OperatingPoint { load, ..*point };
    let lo = solve(rolling, &at(p * (1.0 - VERTICAL_STIFFNESS_STEP)), method)?;
    let hi = solve(rolling, &at(p * (1.0 + VERTICAL_STIFFNESS_STEP)), method)?;
    Ok(2.0 * VERTICAL_STIFFNESS_STEP * p / (rolling.tread_radius * (hi.d2 - lo.d2)))
}

/// One load of a [`load_sweep`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoadSweepPoint {
    /// `P`, N.
    pub load: f64,
    /// Contact length `r(α2 − α1)`, m.
    pub contact_length: f64,
    /// Radial deflection `r d2`, m.
    pub deflection: f64,
    /// Vertical stiffness `∂P/∂(r d2)`, N/m ([`vertical_stiffness`]).
    pub vertical_stiffness: f64,
    /// Whether the steady state at this load has no validity warnings.
    pub within_validity: bool,
}

/// Contact length, deflection and vertical stiffness at each of `loads` (N), every other input
/// of `point` held (its own load is not used).
pub fn load_sweep(
    rolling: &RollingTyre,
    point: &OperatingPoint,
    loads: &[f64],
    method: SteadyMethod,
) -> Result<Vec<LoadSweepPoint>, SteadyError> {
    loads
        .iter()
        .map(|&load| {
            let at = OperatingPoint { load, ..*point };
            let s = solve(rolling, &at, method)?;
            Ok(LoadSweepPoint {
                load,
                contact_length: s.contact_length,
                deflection: rolling.tread_radius * s.d2,
                vertical_stiffness: vertical_stiffness(rolling, &at, method)?,
                within_validity: s.warnings.is_empty(),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Reading, Tyre};

    fn tyre() -> RollingTyre {
        RollingTyre::new(&Tyre::preset("passenger").unwrap(), Reading::Consistent)
    }

    #[test]
    fn the_vertical_stiffness_agrees_with_the_characteristics() {
        // Both are the same central difference of d2 in P (step 1e-3 P); the characteristics
        // solve the edges alone, `solve` the whole state, each to its solver tolerance.
        let t = tyre();
        for load in [30.0, 300.0, 2000.0] {
            let c = characteristics(&t, load).unwrap().vertical_stiffness;
            let k = vertical_stiffness(
                &t,
                &OperatingPoint::straight(load, 0.0),
                SteadyMethod::Exact,
            )
            .unwrap();
            assert!((k / c - 1.0).abs() < 1e-6, "P = {load}: {k} vs {c}");
        }
    }

    #[test]
    fn the_load_sweep_grows_the_contact_and_flags_large_loads() {
        let t = tyre();
        let point = OperatingPoint::straight(1.0, 0.0);
        let sweep = load_sweep(&t, &point, &[10.0, 100.0, 3000.0], SteadyMethod::Exact).unwrap();
        assert!(sweep
            .windows(2)
            .all(|w| w[1].contact_length > w[0].contact_length));
        assert!(sweep.windows(2).all(|w| w[1].deflection > w[0].deflection));
        assert!(sweep.iter().all(|p| p.vertical_stiffness > 0.0));
        assert!(sweep[0].within_validity && !sweep[2].within_validity);
    }

    #[test]
    fn rows_flag_the_loads_outside_the_validity() {
        let t = tyre();
        assert!(characteristics_row(&t, 10.0).unwrap().within_validity());
        let r = characteristics_row(&t, 3000.0).unwrap();
        assert!(!r.within_validity());
        assert_eq!(r.characteristics.load, 3000.0);
    }
}
