//! The tables of `tyre simulate`: the summary of a simulation and the list of built-in
//! scenarios.

use std::fmt::Write as _;
use std::path::PathBuf;

use tyre::dynamics::{Scenario, Simulation};
use tyre::SidewallLaw;

use crate::json::simulation::{final_of, last_half_means};
use crate::text::{num, warning_line, Table, SIG_COLUMNS};

fn opt(x: Option<f64>, k: f64) -> String {
    x.map_or_else(|| "–".into(), |x| num(k * x, SIG_COLUMNS))
}

/// The summary table of `tyre simulate`; `radius` is the tread radius r, m (for the deflection
/// r·d2), `sidewall` the simulator's sidewall law.
pub fn summary(
    scenario: &Scenario,
    tyre: &str,
    sidewall: SidewallLaw,
    radius: f64,
    sim: &Simulation,
    files: &[PathBuf],
) -> String {
    let mut text = format!(
        "Scenario `{}` ({} mode, tyre `{tyre}`, sidewall law {}): {}\n  N = {}, dt = {} s, c_E = {} N·s/(m·rad), {} s per run ({} steps, a row every {} steps)\n",
        scenario.name(),
        sim.mode,
        sidewall.name(),
        scenario.description(),
        sim.nodes,
        num(sim.dt, 4),
        num(sim.damping, SIG_COLUMNS),
        num(sim.duration, SIG_COLUMNS),
        sim.steps,
        sim.output_every,
    );
    let mut t = Table::new(
        "Mean over the last half of each run (loads on the disc, (2.8)), and the final contact",
    );
    t.row([
        "run",
        "F1 (N)",
        "F2 (N)",
        "P (N)",
        "M3 (N·m)",
        "r·d2 (mm)",
        "contact (mm)",
        "final α1 (rad)",
        "final α2 (rad)",
        "touchdowns",
    ]);
    for r in &sim.runs {
        let m = last_half_means(&r.samples);
        let f = final_of(r);
        t.row([
            r.label.clone(),
            num(m.f1_n, SIG_COLUMNS),
            num(m.f2_n, SIG_COLUMNS),
            num(m.p_n, SIG_COLUMNS),
            num(m.m3_n_m, SIG_COLUMNS),
            num(1e3 * radius * m.d2, SIG_COLUMNS),
            opt(m.contact_length_m, 1e3),
            opt(f.and_then(|f| f.alpha1_rad), 1.0),
            opt(f.and_then(|f| f.alpha2_rad), 1.0),
            r.events.touchdowns.to_string(),
        ]);
    }
    text.push_str(&t.render());
    for r in &sim.runs {
        for w in &r.warnings {
            let _ = writeln!(text, "WARNING (run {}): {}", r.label, warning_line(w));
        }
    }
    if sim.frequency_response().is_some() {
        let mut t = Table::new(
            "Frequency response of F2 to the slip angle (whole periods of the last half of each run)",
        );
        t.row([
            "run",
            "f (Hz)",
            "λ (m)",
            "|F2|/|ε| (N/rad)",
            "/ C_Fα",
            "phase (deg)",
            "periods",
        ]);
        // Runs without a sine steer have no point: pair each point with its own run.
        for (r, p) in sim.runs.iter().filter_map(|r| r.response.map(|p| (r, p))) {
            t.row([
                r.label.clone(),
                num(p.frequency, SIG_COLUMNS),
                opt(p.wavelength, 1.0),
                num(p.gain, SIG_COLUMNS),
                num(p.gain_ratio, 4),
                num(p.phase_deg, 4),
                p.periods.to_string(),
            ]);
        }
        text.push_str(&t.render());
    }
    for f in files {
        let _ = writeln!(text, "wrote {}", f.display());
    }
    text
}

/// The table of `tyre simulate --list`.
pub fn scenario_list(scenarios: &[Scenario]) -> String {
    let mut t = Table::new("Built-in scenarios (use with --scenario NAME)");
    t.row(["name", "duration (s)", "description"]);
    for s in scenarios {
        t.row([
            s.name().to_string(),
            num(s.duration(), SIG_COLUMNS),
            s.description().to_string(),
        ]);
    }
    t.render()
}
