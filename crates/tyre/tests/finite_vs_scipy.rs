//! The finite-deformation steady solver against an independent solver of the same problem:
//! `tools/finite_bvp.py` (scipy `solve_bvp`), whose states are in `tools/finite_reference.json`.
//!
//! **Physics.** The finite theory (issue 12) is the steady state of the simulator's model with no
//! linearisation: an exactly inextensible tread moving along a fixed curve, the sidewall forces
//! of (1.13) on the exact disc-frame displacements (D5.1, D5.4), material at rest on the ground in
//! the contact, no concentrated vertical reaction at the edges (2.5), and the lateral closure
//! (D3.11) or the paper's (F2 given). The Python solver writes the free arc as the moving-string
//! equation `(T t)' − ρr²Ω² t' + f_sidewall + f_yaw = 0` for the position and the tension vector
//! (`docs/finite-bvp-notes.md`, B1–B9) and drives collocation to a residual of 1e-10 (its values
//! at 1e-9 and 1e-10 agree to better than 1e-8). The two solvers share no code and no
//! formulation, only the hypotheses and the conventions (edges α1 < α2, d1, d2 = 1 − X3/r, d3,
//! δ, δ1, the loads applied to the disc with the signs of (2.8)).
//!
//! **Tolerance** (the issue's "agrees to ≤ 1e-6"): `|a − b| ≤ 1e-6·|b| + floor`, with floors for
//! the quantities that vanish by symmetry (δ and M3 on the circle at F1 = 0): 1e-10 for angles
//! and the dimensionless constants, 1e-6 N for forces, 1e-7 N·m for moments.

use std::path::PathBuf;

use serde_json::Value;
use tyre::steady::{
    solve, Direction, LateralClosure, OperatingPoint, RollingTyre, SteadyMethod, SteadyState,
};
use tyre::{Reading, Tyre};

const REL: f64 = 1e-6;
const FLOOR_DIMENSIONLESS: f64 = 1e-10;
const FLOOR_FORCE_N: f64 = 1e-6;
const FLOOR_MOMENT_N_M: f64 = 1e-7;

fn reference() -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tools/finite_reference.json");
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (run tools/finite_bvp.py)", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("`{key}` is not a number in {v}"))
}

fn cases() -> Vec<Value> {
    let doc = reference();
    let cases = doc["cases"].as_array().expect("`cases` array").clone();
    assert!(cases.len() >= 8, "{} cases", cases.len());
    cases
}

/// The tyre of a case, checked against the coefficients the file was computed with.
fn tyre_of(inputs: &Value) -> RollingTyre {
    let name = inputs["tyre"].as_str().expect("tyre name");
    let tyre = RollingTyre::new(&Tyre::preset(name).unwrap(), Reading::Consistent);
    let n = tyre.coefficients;
    for (key, value) in [
        ("n0", n.n0),
        ("n1", n.n1),
        ("n2", n.n2),
        ("n3", n.n3),
        ("n12", n.n12),
        ("r", tyre.tread_radius),
        ("rho", tyre.tread_density),
        ("m", tyre.wheel_mass),
    ] {
        let file = num(inputs, key);
        assert!(
            (value - file).abs() <= 1e-12 * file.abs(),
            "{name}: {key} = {value} here, {file} in the reference file (rerun tools/finite_bvp.py)"
        );
    }
    tyre
}

fn point_of(inputs: &Value) -> OperatingPoint {
    let closure = match inputs["closure"].as_str() {
        Some("leading-edge") => LateralClosure::LeadingEdge,
        Some("paper") => LateralClosure::Paper {
            lateral_force: num(inputs, "F2"),
        },
        other => panic!("closure {other:?}"),
    };
    let direction = match inputs["direction"].as_str() {
        Some("forward") => Direction::Forward,
        Some("backward") => Direction::Backward,
        other => panic!("direction {other:?}"),
    };
    OperatingPoint {
        load: num(inputs, "P"),
        longitudinal_force: num(inputs, "F1"),
        slip_angle: num(inputs, "eps"),
        speed: num(inputs, "speed"),
        path_radius: inputs["R"].as_f64(),
        direction,
        closure,
    }
}

/// The compared fields of a state: name, value, floor.
fn fields(state: &SteadyState) -> Vec<(&'static str, Option<f64>, f64)> {
    vec![
        ("alpha1", Some(state.alpha1), FLOOR_DIMENSIONLESS),
        ("alpha2", Some(state.alpha2), FLOOR_DIMENSIONLESS),
        ("d2", Some(state.d2), FLOOR_DIMENSIONLESS),
        ("d3", Some(state.d3), FLOOR_DIMENSIONLESS),
        ("F2", Some(state.loads.f2), FLOOR_FORCE_N),
        ("M3", Some(state.loads.m3), FLOOR_MOMENT_N_M),
        ("delta", state.delta, FLOOR_DIMENSIONLESS),
        ("delta1", state.delta1, FLOOR_DIMENSIONLESS),
    ]
}

#[test]
fn reference_file_matches_the_presets_and_its_own_inputs() {
    for case in cases() {
        let name = case["name"].as_str().unwrap();
        let (inputs, outputs, solver) = (&case["inputs"], &case["outputs"], &case["solver"]);
        tyre_of(inputs);
        let point = point_of(inputs);
        // The reference states answer their own inputs.
        let p = point.load;
        assert!((num(outputs, "P") - p).abs() <= 1e-9 * p, "{name}: P");
        assert!(
            (num(outputs, "F1") - point.longitudinal_force).abs() <= 1e-9 * p,
            "{name}: F1"
        );
        if let LateralClosure::Paper { lateral_force } = point.closure {
            assert!(
                (num(outputs, "F2") - lateral_force).abs() <= 1e-9 * p,
                "{name}: F2"
            );
        }
        assert!(num(outputs, "alpha1") < num(outputs, "alpha2"), "{name}");
        assert_eq!(
            point.path_radius.is_some(),
            outputs.get("delta").is_some(),
            "{name}: circle fields"
        );
        // Solved to the tolerance the file states.
        assert!(num(solver, "tol") <= 1e-10, "{name}");
        assert!(
            num(solver, "max_rms_residual") <= 2.0 * num(solver, "tol"),
            "{name}"
        );
        assert!(
            num(solver, "max_change_in_units_of_1e_8") <= 1.0,
            "{name}: not converged to 1e-8"
        );
    }
}

#[test]
fn finite_solver_agrees_with_the_scipy_reference() {
    let mut failures = Vec::new();
    for case in cases() {
        let name = case["name"].as_str().unwrap();
        let (inputs, outputs) = (&case["inputs"], &case["outputs"]);
        let tyre = tyre_of(inputs);
        let point = point_of(inputs);
        let state = match solve(&tyre, &point, SteadyMethod::Finite) {
            Ok(s) => s,
            Err(e) => {
                failures.push(format!("{name}: {e}"));
                continue;
            }
        };
        for (key, value, floor) in fields(&state) {
            let Some(value) = value else {
                assert!(outputs.get(key).is_none(), "{name}: {key} missing");
                continue;
            };
            let want = num(outputs, key);
            if (value - want).abs() > REL * want.abs() + floor {
                failures.push(format!(
                    "{name}: {key} = {value:e}, reference {want:e} (rel diff {:.1e})",
                    (value - want).abs() / want.abs().max(floor)
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
