//! Hostile inputs to the core of the model (issue 15): random geometries, pressures and
//! coefficient overrides, far outside any real tyre (lengths and pressures from 1e-320 to 1e300,
//! bead half-angles down to 0, NaN and ±∞), with a fixed proptest seed.
//!
//! The property: nothing panics, and every input gives either an error or finite results. A
//! geometry is either rejected by [`TorusGeometry::new`] or valid; the coefficients of a valid
//! geometry are either rejected by [`checked_coefficients`] (a scale `p b³` out of range) or
//! finite, and so are the derived quantities (tread tension, foundation stiffnesses, relaxation
//! length, free-arc roots, stability minima) of the consistent reading. Coefficients that are
//! not finite are never reported stable.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use tyre::derived::{stability, Derived};
use tyre::geometry::MIN_BEAD_HALF_ANGLE_DEG;
use tyre::stiffness::{checked_coefficients, Coefficients, Method};
use tyre::{Reading, TorusGeometry};

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 256,
        rng_seed: RngSeed::Fixed(0x15_0015),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A positive number spread over the whole f64 range on a log scale, or a hostile special.
fn wild_positive() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => (-320.0_f64..300.0).prop_map(|e| 10_f64.powf(e)),
        2 => 1e-3_f64..10.0,
        1 => prop_oneof![
            Just(0.0),
            Just(-1.0),
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::MIN_POSITIVE),
            Just(f64::MAX),
        ],
    ]
}

/// Any number, hostile ones included.
fn wild_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => wild_positive(),
        3 => wild_positive().prop_map(|x| -x),
        2 => -1e4_f64..1e4,
    ]
}

/// Bead half-angle, degrees: the whole open range and beyond, dense near 0 and 180.
fn psi0_deg() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0_f64..180.0,
        2 => (-6.0_f64..1.0).prop_map(|e| 10_f64.powf(e)),
        2 => (-6.0_f64..1.0).prop_map(|e| 180.0 - 10_f64.powf(e)),
        1 => prop_oneof![Just(-1.0), Just(180.0), Just(f64::NAN), Just(MIN_BEAD_HALF_ANGLE_DEG)],
    ]
}

fn reading() -> impl Strategy<Value = Reading> {
    prop_oneof![Just(Reading::Consistent), Just(Reading::Printed)]
}

fn method() -> impl Strategy<Value = Method> {
    prop_oneof![
        3 => Just(Method::ClosedForm),
        1 => (1_usize..64).prop_map(|n| Method::Quadrature(std::num::NonZeroUsize::new(n).unwrap())),
    ]
}

fn derived_values(d: &Derived) -> Vec<f64> {
    let mut v = vec![
        d.tread_tension,
        d.lateral_stiffness,
        d.circumferential_stiffness,
        d.radial_stiffness,
        d.relaxation_length,
        d.gamma,
        d.n_bar,
        d.stability.in_plane_min,
        d.stability.lateral_min,
    ];
    for root in d.in_plane_roots {
        v.extend([root.re, root.im]);
    }
    v
}

proptest! {
    #![proptest_config(config())]

    /// Geometry, pressure, reading and method at random: an error, or finite coefficients and
    /// (consistent reading) finite derived quantities of a stable tyre.
    #[test]
    fn coefficients_are_an_error_or_finite(
        b in wild_positive(),
        ratio in wild_number(),
        psi0 in psi0_deg(),
        pressure in wild_positive(),
        reading in reading(),
        method in method(),
    ) {
        let Ok(geometry) = TorusGeometry::new(ratio * b, b, psi0.to_radians()) else {
            return Ok(());
        };
        prop_assert!(geometry.bead_half_angle() >= MIN_BEAD_HALF_ANGLE_DEG.to_radians());
        let Ok(n) = checked_coefficients(&geometry, pressure, reading, method) else {
            return Ok(());
        };
        prop_assert!(n.is_finite(), "{geometry:?} p = {pressure}: {n:?}");
        let d = Derived::new(&n, geometry.tread_radius());
        if reading == Reading::Consistent {
            prop_assert!(n.n0 < 0.0 && n.n3 > 0.0, "{geometry:?} p = {pressure}: {n:?}");
            for x in derived_values(&d) {
                prop_assert!(x.is_finite(), "{geometry:?} p = {pressure}: {d:?}");
            }
        }
        if d.stability.is_stable() {
            prop_assert!(d.stability.in_plane_min.is_finite() && d.stability.lateral_min.is_finite());
        }
    }

    /// Random coefficients (as a tyre file's override may give): stability never says stable for
    /// a non-finite set, and a stable set has finite, positive mode energies.
    #[test]
    fn only_finite_coefficients_can_be_stable(
        n0 in wild_number(),
        n1 in wild_number(),
        n2 in wild_number(),
        n3 in wild_number(),
        n12 in wild_number(),
        radius in wild_positive(),
    ) {
        let n = Coefficients { n0, n1, n2, n3, n12 };
        let s = stability(&n);
        if !n.is_finite() {
            prop_assert!(!s.is_stable(), "{n:?}: {s:?}");
        }
        if s.is_stable() {
            prop_assert!(s.in_plane_min > 0.0 && s.lateral_min > 0.0);
            prop_assert!(s.in_plane_min.is_finite() && s.lateral_min.is_finite());
        }
        // Derived quantities never panic, whatever the input.
        let _ = Derived::new(&n, radius);
    }
}
