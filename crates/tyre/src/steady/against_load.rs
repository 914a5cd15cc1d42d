//! Steady-rolling quantities against load: the default loads of a tyre (a span around its
//! nominal load), the characteristics row with the validity warnings of the theory at that
//! load, the vertical stiffness at any operating point, and the load sweep of contact length,
//! deflection and vertical stiffness.

use serde::Serialize;

use super::{
    characteristics_with, solve, Characteristics, OperatingPoint, RollingTyre, SteadyError,
};
use super::{SteadyMethod, Theory, ValidityWarning};
use crate::params::Tyre;

/// Slip angle of the exact steady state whose warnings decide whether a load is within the
/// linear theory's validity, deg (D3.15: `(n1 + n12) d2 / |n0| ≪ 1` limits it to small loads).
pub const VALIDITY_SLIP_ANGLE_DEG: f64 = 1.0;

/// The loads of the quantities against load when none are given, as multiples of the tyre's
/// nominal load ([`Tyre::nominal_load`]): from a quarter of it to twice it.
pub const LOAD_SPAN: (f64, f64) = (0.25, 2.0);

/// Number of loads of a characteristics table when none are given.
pub const CHARACTERISTICS_LOAD_COUNT: usize = 8;

/// `count` loads (N) evenly spaced from `LOAD_SPAN.0 · nominal` to `LOAD_SPAN.1 · nominal`,
/// both ends included (`count ≥ 2`; one load is the nominal itself). `nominal` is a load in N.
pub fn load_span(nominal: f64, count: usize) -> Vec<f64> {
    let (from, to) = LOAD_SPAN;
    match count {
        0 => Vec::new(),
        1 => vec![nominal],
        _ => (0..count)
            .map(|i| nominal * (from + (to - from) * i as f64 / (count - 1) as f64))
            .collect(),
    }
}

/// The loads of a characteristics table of `tyre` when none are given, N:
/// [`CHARACTERISTICS_LOAD_COUNT`] loads over [`LOAD_SPAN`] times its nominal load (0.25, 0.5,
/// …, 2 × nominal); `None` when the tyre has no nominal load (no `[load]` table).
pub fn characteristics_loads(tyre: &Tyre) -> Option<Vec<f64>> {
    tyre.nominal_load()
        .map(|p| load_span(p, CHARACTERISTICS_LOAD_COUNT))
}

/// Relative load step `h/P` of the central difference of [`vertical_stiffness`] (the same
/// step as [`characteristics`](super::characteristics)' vertical stiffness).
pub const VERTICAL_STIFFNESS_STEP: f64 = 1e-3;

/// The characteristics at one load with the validity warnings of the steady state there.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CharacteristicsRow {
    /// The characteristics (straight rolling, `F1 = 0`, forward, derivatives at ε = 0).
    pub characteristics: Characteristics,
    /// Warnings of the steady state of the row's theory at this load and
    /// ε = [`VALIDITY_SLIP_ANGLE_DEG`].
    pub warnings: Vec<ValidityWarning>,
}

impl CharacteristicsRow {
    /// Whether the load is within the linear theory's validity (no warnings).
    pub fn within_validity(&self) -> bool {
        self.warnings.is_empty()
    }
}

/// Characteristics and validity warnings at `load`, N, in the theory of `method`. The linear
/// theory's are those of problem E whatever the linear method
/// ([`characteristics`](super::characteristics), exact derivatives; the warnings of the exact
/// state); the finite theory's are those of [`characteristics_with`], the derivatives of its
/// ε = 0 state by the implicit-function theorem (D6.12), with the warnings of its own state.
pub fn characteristics_row(
    rolling: &RollingTyre,
    load: f64,
    method: SteadyMethod,
) -> Result<CharacteristicsRow, SteadyError> {
    let method = match method.theory() {
        Theory::Linear => SteadyMethod::Exact,
        Theory::Finite => method,
    };
    let characteristics = characteristics_with(rolling, load, method)?;
    let point = OperatingPoint::straight(load, VALIDITY_SLIP_ANGLE_DEG.to_radians());
    let warnings = solve(rolling, &point, method)?.warnings;
    Ok(CharacteristicsRow {
        characteristics,
        warnings,
    })
}

/// Vertical stiffness `k_z = ∂P/∂(r d2)`, N/m, at `point` by `method`: the central difference
/// `k_z ≈ 2h / (r [d2(P + h) − d2(P − h)])` with `h = `[`VERTICAL_STIFFNESS_STEP`]` · P`, every
/// other input of `point` held. At straight rolling, ε = 0, `F1 = 0` (exact) it is the
/// vertical stiffness of [`characteristics`](super::characteristics).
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

/// Lowest load at which [`validity_limit`] starts its search, N.
pub const VALIDITY_SEARCH_START: f64 = 1.0;

/// Relative width of the load bracket [`validity_limit`] stops at.
pub const VALIDITY_SEARCH_TOLERANCE: f64 = 1e-3;

/// Where a tyre leaves the linear theory's validity as the load grows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValidityLimit {
    /// The lowest load found with validity warnings, N (the upper end of the final bracket).
    pub load: f64,
    /// The highest load found without warnings, N (the lower end of the final bracket);
    /// `None` when the state at [`VALIDITY_SEARCH_START`] already has warnings.
    pub last_within: Option<f64>,
    /// The warnings of the exact steady state at [`ValidityLimit::load`].
    pub warnings: Vec<ValidityWarning>,
}

/// The load at which the exact steady state at ε = [`VALIDITY_SLIP_ANGLE_DEG`] (straight,
/// `F1 = 0`) first has validity warnings (D3.15), searched up to `max_load` (N): loads doubled
/// from [`VALIDITY_SEARCH_START`] until a state has warnings, then the bracket halved in
/// `ln P` to a relative width of [`VALIDITY_SEARCH_TOLERANCE`]. `None` when no load up to
/// `max_load` has warnings. It assumes the warnings, once raised, stay raised at higher loads
/// (they grow with the deflection `d2`); a non-monotone case would be found at its first
/// crossing on the doubling sequence.
pub fn validity_limit(
    rolling: &RollingTyre,
    max_load: f64,
) -> Result<Option<ValidityLimit>, SteadyError> {
    if !(max_load.is_finite() && max_load >= VALIDITY_SEARCH_START) {
        return Err(SteadyError::InvalidInput {
            field: "max_load",
            value: max_load,
            unit: "N",
            range: "finite and at least 1 N",
        });
    }
    let warnings_at = |load: f64| {
        let point = OperatingPoint::straight(load, VALIDITY_SLIP_ANGLE_DEG.to_radians());
        solve(rolling, &point, SteadyMethod::Exact).map(|s| s.warnings)
    };
    let mut within: Option<f64> = None;
    let mut load = VALIDITY_SEARCH_START;
    let mut warnings = loop {
        let w = warnings_at(load)?;
        if !w.is_empty() {
            break w;
        }
        if load >= max_load {
            return Ok(None);
        }
        within = Some(load);
        load = (2.0 * load).min(max_load);
    };
    if let Some(mut lo) = within {
        let mut hi = load;
        while hi / lo - 1.0 > VALIDITY_SEARCH_TOLERANCE {
            let mid = (lo * hi).sqrt();
            let w = warnings_at(mid)?;
            if w.is_empty() {
                lo = mid;
            } else {
                hi = mid;
                warnings = w;
            }
        }
        within = Some(lo);
        load = hi;
    }
    Ok(Some(ValidityLimit {
        load,
        last_within: within,
        warnings,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::steady::characteristics;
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
        assert!(characteristics_row(&t, 10.0, SteadyMethod::Exact)
            .unwrap()
            .within_validity());
        let r = characteristics_row(&t, 3000.0, SteadyMethod::Exact).unwrap();
        assert!(!r.within_validity());
        assert_eq!(r.characteristics.load, 3000.0);
    }

    #[test]
    fn the_validity_limit_brackets_the_first_warning() {
        // The passenger tyre (D3.15): the states just below and at the limit differ in having
        // warnings, and the limit splits the default table's loads as its flags do.
        let t = tyre();
        let lim = validity_limit(&t, 3000.0)
            .unwrap()
            .expect("exceeded below 3000 N");
        let below = lim.last_within.unwrap();
        assert!(lim.load / below - 1.0 <= VALIDITY_SEARCH_TOLERANCE);
        assert!(!lim.warnings.is_empty());
        let at = |p: f64| {
            characteristics_row(&t, p, SteadyMethod::Exact)
                .unwrap()
                .within_validity()
        };
        assert!(at(below) && !at(lim.load), "{lim:?}");
        // The loads of the table that was the default before the nominal loads.
        for p in [
            10.0, 30.0, 100.0, 200.0, 300.0, 500.0, 1000.0, 2000.0, 3000.0,
        ] {
            assert_eq!(at(p), p < lim.load, "P = {p} N, limit {lim:?}");
        }
        // Never exceeded below a load under the limit; invalid bound rejected.
        assert_eq!(validity_limit(&t, below).unwrap(), None);
        assert!(validity_limit(&t, f64::NAN).is_err());
    }

    #[test]
    fn the_default_loads_span_a_quarter_to_twice_the_nominal() {
        let loads = characteristics_loads(&Tyre::preset("passenger").unwrap()).unwrap();
        assert_eq!(loads.len(), CHARACTERISTICS_LOAD_COUNT);
        let expected = [
            1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 6000.0, 7000.0, 8000.0,
        ];
        for (p, e) in loads.iter().zip(expected) {
            assert!((p - e).abs() < 1e-9, "{loads:?}");
        }
        let axis = load_span(25e3, 40);
        assert_eq!(axis.len(), 40);
        assert!((axis[0] - 6250.0).abs() < 1e-9 && (axis[39] - 50e3).abs() < 1e-9);
        assert!(axis.windows(2).all(|w| w[1] > w[0]));
        let bare = Tyre::new(
            "bare",
            *Tyre::preset("passenger").unwrap().geometry(),
            2.2e5,
            *Tyre::preset("passenger").unwrap().mass(),
        )
        .unwrap();
        assert_eq!(characteristics_loads(&bare), None);
    }
}
