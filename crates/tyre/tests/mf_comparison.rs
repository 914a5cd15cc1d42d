//! The model against published MF-Tyre data of a 205/60 R15 at 2.2 bar and its nominal load
//! (docs/derivation-finite.md D6.15, README "Against measured tyre data"): the figures the
//! documents publish for the linear theory and the finite theory with both sidewall laws, on
//! the preset fitted to the tyre's geometry only.

use tyre::steady::{characteristics_with, RollingTyre, SteadyMethod};
use tyre::{Reading, SidewallLaw, Tyre};

/// `(C_Fα N/rad, relaxation length m, k_z N/m, contact length m, trail m)` at 4000 N, as
/// published (rounded to the digits shown in the documents).
fn published(method: SteadyMethod, law: SidewallLaw) -> [f64; 5] {
    match (method, law) {
        (SteadyMethod::Exact, _) => [20_740.0, 0.1775, 182_600.0, 0.2568, 0.05694],
        (SteadyMethod::Finite, SidewallLaw::Quadratic) => {
            [14_560.0, 0.1479, 185_900.0, 0.2447, 0.05056]
        }
        (SteadyMethod::Finite, SidewallLaw::ExactArcs) => {
            [11_510.0, 0.1643, 96_200.0, 0.3159, 0.06869]
        }
        _ => unreachable!(),
    }
}

#[test]
fn the_published_comparison_with_mf_tyre_data() {
    let tyre = Tyre::preset("passenger-205-60-r15").unwrap();
    let nominal = tyre.nominal_load().unwrap();
    assert_eq!(nominal, 4000.0);
    for (method, law) in [
        (SteadyMethod::Exact, SidewallLaw::Quadratic),
        (SteadyMethod::Finite, SidewallLaw::Quadratic),
        (SteadyMethod::Finite, SidewallLaw::ExactArcs),
    ] {
        let rolling = RollingTyre::new(&tyre, Reading::Consistent).with_sidewall(law);
        let c = characteristics_with(&rolling, nominal, method).unwrap();
        let got = [
            c.cornering_stiffness,
            c.relaxation_length,
            c.vertical_stiffness,
            c.contact_length,
            c.pneumatic_trail,
        ];
        for (name, (g, p)) in ["C_Fα", "σ_relax", "k_z", "contact", "trail"]
            .iter()
            .zip(got.iter().zip(published(method, law)))
        {
            assert!(
                (g / p - 1.0).abs() < 5e-4,
                "{method:?} {law}: {name} = {g} against the published {p}"
            );
        }
    }
}

/// The README's quick start: the passenger tyre at its nominal load in the default theory, and
/// its lateral force at 1°.
#[test]
fn the_quick_start_figures_of_the_finite_theory() {
    let tyre = Tyre::preset("passenger").unwrap();
    let rolling = RollingTyre::new(&tyre, Reading::Consistent);
    assert_eq!(tyre::steady::DEFAULT_METHOD, SteadyMethod::Finite);
    let c = characteristics_with(&rolling, 4000.0, SteadyMethod::Finite).unwrap();
    for (name, got, published) in [
        ("C_Fα", c.cornering_stiffness, 14_509.0),
        ("trail", c.pneumatic_trail, 0.0506),
        ("contact", c.contact_length, 0.245),
        ("k_z", c.vertical_stiffness, 186e3),
        ("deflection", c.deflection, 0.0301),
    ] {
        let digits = if name == "C_Fα" { 5e-5 } else { 2e-3 };
        assert!(
            (got / published - 1.0).abs() < digits,
            "{name} = {got} against {published}"
        );
    }
    let point = tyre::steady::OperatingPoint {
        speed: 20.0,
        ..tyre::steady::OperatingPoint::straight(4000.0, 1f64.to_radians())
    };
    let state = tyre::steady::solve(&rolling, &point, SteadyMethod::Finite).unwrap();
    assert!((state.loads.f2 - 253.8).abs() < 0.05, "{}", state.loads.f2);
}

/// The README's limits of the finite theory on the passenger tyre: the free tread loses its
/// tension near 7.2 kN with the quadratic law (the solver refuses from about 7.1 kN, where less
/// than 0.5 % of it is left) and near 4.2 kN with exact arcs.
#[test]
fn the_finite_theory_stops_where_the_tread_loses_its_tension() {
    let tyre = Tyre::preset("passenger").unwrap();
    for (law, below, above) in [
        (SidewallLaw::Quadratic, 7000.0, 7250.0),
        (SidewallLaw::ExactArcs, 4150.0, 4300.0),
    ] {
        let rolling = RollingTyre::new(&tyre, Reading::Consistent).with_sidewall(law);
        let at = |p: f64| {
            tyre::steady::solve(
                &rolling,
                &tyre::steady::OperatingPoint::straight(p, 0.0),
                SteadyMethod::Finite,
            )
        };
        assert!(
            at(below).is_ok(),
            "{law} at {below} N: {:?}",
            at(below).err()
        );
        let e = at(above).unwrap_err();
        assert!(
            matches!(e, tyre::steady::SteadyError::BeyondHypotheses { .. }),
            "{law} at {above} N: {e}"
        );
        assert!(e.to_string().contains("tension"), "{e}");
    }
}
