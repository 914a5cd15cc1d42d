//! The JSON object of `tyre characteristics --json`: one row per load, SI units in the keys.

use serde::Serialize;
use tyre::steady::{CharacteristicsRow, Theory, ValidityWarning, VALIDITY_SLIP_ANGLE_DEG};
use tyre::{Reading, Tyre};

use crate::text::theory_name;

#[derive(Serialize)]
struct RowJson<'a> {
    load_n: f64,
    cornering_stiffness_n_per_rad: f64,
    cornering_stiffness_n_per_deg: f64,
    aligning_stiffness_n_m_per_rad: f64,
    pneumatic_trail_m: f64,
    relaxation_length_m: f64,
    contact_length_m: f64,
    vertical_stiffness_n_per_m: f64,
    deflection_m: f64,
    within_validity: bool,
    warnings: &'a [ValidityWarning],
}

/// The JSON object of `tyre characteristics --json`.
#[derive(Serialize)]
pub struct CharacteristicsJson<'a> {
    tyre: &'a str,
    reading: &'static str,
    theory: &'static str,
    sidewall: &'static str,
    validity_slip_angle_deg: f64,
    rows: Vec<Entry<'a>>,
}

/// A row, or a load whose steady state failed.
#[derive(Serialize)]
#[serde(untagged)]
enum Entry<'a> {
    Row(RowJson<'a>),
    Failed {
        load_n: f64,
        error: &'a str,
        beyond_hypotheses: bool,
    },
}

/// The JSON object of `tyre characteristics --json` for `rows` of `tyre` under `reading`, in
/// `theory` (the sidewall law is the tyre's, [`Tyre::sidewall_law`]).
pub fn characteristics<'a>(
    tyre: &'a Tyre,
    reading: Reading,
    theory: Theory,
    rows: &'a [CharacteristicsRow],
) -> CharacteristicsJson<'a> {
    document(
        tyre,
        reading,
        theory,
        rows.iter().map(|r| Entry::Row(row_json(r))).collect(),
    )
}

/// As [`characteristics`], a failed load (N, with the reason) keeping its place as
/// `{"load_n": P, "error": "…"}`.
pub fn characteristics_with_failures<'a>(
    tyre: &'a Tyre,
    reading: Reading,
    theory: Theory,
    results: &'a [crate::table::characteristics::LoadResult<'a>],
) -> CharacteristicsJson<'a> {
    let rows = results
        .iter()
        .map(|r| match r {
            Ok(r) => Entry::Row(row_json(r)),
            Err(f) => Entry::Failed {
                load_n: f.load,
                error: &f.reason,
                beyond_hypotheses: f.beyond_theory,
            },
        })
        .collect();
    document(tyre, reading, theory, rows)
}

fn document<'a>(
    tyre: &'a Tyre,
    reading: Reading,
    theory: Theory,
    rows: Vec<Entry<'a>>,
) -> CharacteristicsJson<'a> {
    CharacteristicsJson {
        tyre: tyre.name(),
        reading: reading.name(),
        theory: theory_name(theory),
        sidewall: tyre.sidewall_law().name(),
        validity_slip_angle_deg: VALIDITY_SLIP_ANGLE_DEG,
        rows,
    }
}

fn row_json(r: &CharacteristicsRow) -> RowJson<'_> {
    let c = &r.characteristics;
    RowJson {
        load_n: c.load,
        cornering_stiffness_n_per_rad: c.cornering_stiffness,
        cornering_stiffness_n_per_deg: c.cornering_stiffness.to_radians(),
        aligning_stiffness_n_m_per_rad: c.aligning_stiffness,
        pneumatic_trail_m: c.pneumatic_trail,
        relaxation_length_m: c.relaxation_length,
        contact_length_m: c.contact_length,
        vertical_stiffness_n_per_m: c.vertical_stiffness,
        deflection_m: c.deflection,
        within_validity: r.warnings.is_empty(),
        warnings: &r.warnings,
    }
}
