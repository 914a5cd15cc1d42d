//! The operating point assumed when a front end is not told otherwise (the command line's
//! defaults name these).

/// Default vertical load `P` on the disc, N. The linear theory's validity for the passenger
/// tyre is limited to small loads (D3.15): at 300 N the indicator `(n1 + n12) d2 / |n0|` is
/// already about 1.
pub const DEFAULT_LOAD: f64 = 300.0;

/// Default speed `c` of the wheel centre, m/s (the steady state's geometry and loads do not
/// depend on it, D3.14; the edge reactions do).
pub const DEFAULT_SPEED: f64 = 10.0;
