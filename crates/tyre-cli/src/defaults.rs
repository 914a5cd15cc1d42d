//! The command line's own defaults, each declared once (clap's `default_value_t` and the
//! commands name them). Physics and numerics defaults live in the library:
//! [`tyre::steady::DEFAULT_METHOD`] (the theory), [`tyre::steady::DEFAULT_SPEED`],
//! [`tyre::steady::characteristics_loads`] and [`tyre::steady::LOAD_SPAN`] (the loads against
//! load, from the tyre's nominal load [`tyre::Tyre::nominal_load`], which is also the default
//! load of one steady state), [`tyre::dynamics::DEFAULT_NODES`],
//! [`tyre::dynamics::DEFAULT_DAMPING`].

use crate::cli::Resolution;

/// The preset used when neither `--tyre` nor `--preset` is given.
pub const PRESET: &str = "passenger";

/// Slip angle of `tyre steady`, `tyre shape`, `tyre sweep` and `tyre plot load`, deg.
pub const SLIP_ANGLE_DEG: f64 = 0.0;

/// Slip angle of `tyre plot tread-shape|contact-top-view` and of the report's 3D view, deg.
pub const SHAPE_SLIP_ANGLE_DEG: f64 = 1.0;

/// Loads of the `tyre plot lateral-force` curves, as multiples of the tyre's nominal load
/// (the ends and the middle of [`tyre::steady::LOAD_SPAN`]'s nominal).
pub const CURVE_LOAD_FRACTIONS: [f64; 3] = [0.25, 1.0, 2.0];

/// Slip angles of `tyre plot lateral-force`, deg: (START, STOP, STEP).
pub const SLIP_RANGE_DEG: (f64, f64, f64) = (-5.0, 5.0, 0.25);

/// Number of loads on the axis of `tyre plot load`, evenly spaced over
/// [`tyre::steady::LOAD_SPAN`] times the tyre's nominal load ([`tyre::steady::load_span`]).
pub const LOAD_AXIS_COUNT: usize = 40;

/// Displacement scale factor of `tyre shape`, `tyre simulate --pvd` and the report's 3D view.
pub const SHAPE_SCALE: f64 = 5.0;

/// Mesh of `tyre shape` (NPHI, NPSI).
pub const SHAPE_RESOLUTION: Resolution = Resolution {
    n_phi: 360,
    n_psi: 41,
};

/// Mesh of the frames of `tyre simulate --pvd` and of the report's 3D view: coarser than
/// `tyre shape`'s, since there is one mesh per frame (and the page stays small).
pub const COARSE_RESOLUTION: Resolution = Resolution {
    n_phi: 180,
    n_psi: 21,
};

/// Frames of `tyre simulate --pvd` when neither `--snapshots` nor the scenario's
/// `snapshot_interval` sets them.
pub const PVD_FRAMES: usize = 50;

/// Largest number of points of one sweep range: about a minute and a half of computing at
/// [`SWEEP_SECONDS_PER_POINT`] (a CSV of about 300 MB).
pub const MAX_SWEEP_POINTS: usize = 1_000_000;

/// Computing time of one sweep point for the estimate in the message of a range above
/// [`MAX_SWEEP_POINTS`], s: measured 0.04 ms of CPU a point (passenger tyre, exact method,
/// debug build of 2026-12-18 on the 2-core development machine), rounded up for a loaded
/// machine.
pub const SWEEP_SECONDS_PER_POINT: f64 = 1e-4;
