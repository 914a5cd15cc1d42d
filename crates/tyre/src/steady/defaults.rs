//! The operating point and the theory assumed when a front end is not told otherwise (the
//! command line's defaults name these). The default load is the tyre's own nominal load
//! ([`crate::Tyre::nominal_load`]), not a constant.

use super::SteadyMethod;

/// The steady method used when none is chosen: the command line's `--theory` and `--method`
/// default to it. [`SteadyMethod::Exact`] (the linear theory's problem E) until the finite
/// theory passes its checks; then [`SteadyMethod::Finite`].
pub const DEFAULT_METHOD: SteadyMethod = SteadyMethod::Finite;

/// Default speed `c` of the wheel centre, m/s (the steady state's geometry and loads do not
/// depend on it, D3.14; the edge reactions do).
pub const DEFAULT_SPEED: f64 = 10.0;
