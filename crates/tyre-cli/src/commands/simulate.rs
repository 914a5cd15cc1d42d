//! `tyre simulate`: runs a scenario of the time-domain model ([`tyre::dynamics::simulate`]) and
//! writes the time histories as CSV.
//!
//! Files: the time histories to `--out FILE.csv` (or standard output), the tread snapshots of
//! `--snapshots` to `FILE-tread.csv`, the frequency response of a sine steer to
//! `FILE-response.csv`, and with `--pvd FILE.pvd` the deformed sidewall at every snapshot as a
//! ParaView time series ([`crate::export::pvd`]). A summary table goes to standard output when
//! the CSV goes to a file, to standard error when the CSV is on standard output; `--json`
//! prints a JSON summary instead. A progress bar appears on standard error when it is a
//! terminal.
//!
//! [`scenario_of`] and [`run_simulation`] are shared with `tyre plot history|response`.

use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use tyre::dynamics::{
    simulate, EventCounts, Mode, ResponsePoint, Run, Sample, Scenario, SimOptions, SimulateError,
    Simulation,
};
use tyre::mesh::{self, SurfaceMesh};
use tyre::steady::{DiscLoads, RollingTyre, ValidityWarning};
use tyre::{MassProperties, Reading, Sidewall, Tyre};

use super::steady::warning_line;
use crate::cli::{
    ScenarioArgs, SimulateArgs, DEFAULT_PVD_FRAMES, DEFAULT_PVD_RESOLUTION, DEFAULT_SHAPE_SCALE,
};
use crate::export::pvd::{self, Frame};
use crate::output::{csv_field, csv_number, num, Table};
use crate::Failure;

/// The CSV header of the time histories: each column with its unit.
pub const HEADER: &str = "time_s,x1_m,x2_m,x3_m,v1_m_s,v2_m_s,v3_m_s,yaw_rad,yaw_rate_rad_s,spin_rad,spin_rate_rad_s,heading_rad,speed_m_s,slip_angle_rad,d2,f1_N,f2_N,p_N,m2_Nm,m3_Nm,ground_fx_N,ground_fy_N,ground_fz_N,ground_m3_Nm,alpha1_rad,alpha2_rad,contact_length_m,stuck_nodes,run";

/// The CSV header of the tread snapshots.
pub const TREAD_HEADER: &str =
    "time_s,node,phi_rad,u,v,w,x_m,y_m,z_m,stuck,reaction_x_N,reaction_y_N,reaction_z_N,run";

/// The CSV header of the frequency response.
pub const RESPONSE_HEADER: &str = "run,frequency_hz,wavelength_m,load_N,slip_amplitude_rad,f2_amplitude_N,f2_mean_N,gain_N_per_rad,cornering_stiffness_N_per_rad,gain_ratio,phase_deg,periods,window_start_s,window_end_s";

/// Significant digits of the summary table.
const SIG: usize = 5;

/// The scenario named by `--scenario`: a built-in name, else a file.
fn load_scenario(arg: &str) -> Result<Scenario, Failure> {
    let user = |e: tyre::dynamics::ScenarioError| Failure::Usage(e.to_string());
    if Scenario::builtin_names().contains(&arg) {
        return Scenario::builtin(arg).map_err(user);
    }
    let path = Path::new(arg);
    if path.exists() || arg.ends_with(".toml") || arg.contains(std::path::MAIN_SEPARATOR) {
        Scenario::from_path(path).map_err(user)
    } else {
        Scenario::builtin(arg).map_err(user)
    }
}

/// The scenario of `--scenario NAME|FILE`, which must be given.
pub fn scenario_of(flags: &ScenarioArgs) -> Result<Scenario, Failure> {
    let name = flags.scenario.as_deref().ok_or_else(|| {
        Failure::Usage(
            "--scenario NAME|FILE is required (see `tyre simulate --list` for the built-ins)"
                .into(),
        )
    })?;
    load_scenario(name)
}

/// Runs `scenario` on the tyre (`rolling`, `mass`) with the overrides of `flags` and tread
/// snapshots every `snapshot_interval` seconds (none if `None`), with a progress bar on a
/// terminal. Errors in the user's values (exit status 2) name the flag or the scenario key.
pub fn run_simulation(
    rolling: &RollingTyre,
    mass: &MassProperties,
    scenario: &Scenario,
    flags: &ScenarioArgs,
    snapshot_interval: Option<f64>,
) -> Result<Simulation, Failure> {
    let options = SimOptions {
        nodes: flags.nodes,
        dt: flags.dt,
        damping: flags.damping,
        duration: flags.duration,
        output_interval: flags.output_interval,
        snapshot_interval,
    };
    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = ProgressBar::with_draw_target(Some(1000), ProgressDrawTarget::stderr());
        if let Ok(style) =
            ProgressStyle::with_template("{bar:40} {percent:>3}%  {msg}  {elapsed} (ETA {eta})")
        {
            bar.set_style(style);
        }
        bar.set_message(format!("simulating `{}`", scenario.name()));
        bar
    });
    let mut progress = |f: f64| {
        if let Some(b) = &bar {
            b.set_position((1000.0 * f).round() as u64);
        }
    };
    let result = simulate(rolling, mass, scenario, &options, &mut progress);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    result.map_err(|e| {
        if let SimulateError::InvalidOption {
            option,
            value,
            unit,
            range,
        } = &e
        {
            // The library names the SimOptions field; the user typed a flag.
            let flag = flags
                .flags()
                .into_iter()
                .find(|&(field, _, given)| given && field == *option)
                .map(|(_, flag, _)| flag)
                .or(
                    (*option == "snapshot_interval" && snapshot_interval.is_some())
                        .then_some("--snapshots"),
                );
            if let Some(flag) = flag {
                let unit = if unit.is_empty() {
                    String::new()
                } else {
                    format!(" {unit}")
                };
                return Failure::Usage(format!(
                    "{flag} {value}{unit} is not valid: valid range is {range}"
                ));
            }
        }
        if e.is_input_error() {
            Failure::Usage(e.to_string())
        } else {
            Failure::Other(anyhow::Error::new(e).context(format!(
                "the simulation of `{}` did not finish",
                scenario.name()
            )))
        }
    })
}

/// `FILE.csv` → `FILE-suffix.csv`.
fn sibling(out: &Path, suffix: &str) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "simulation".into());
    out.with_file_name(format!("{stem}-{suffix}.csv"))
}

/// What `--pvd` writes: the mesh of every frame and the collection(s).
struct PvdOutput {
    /// The `--pvd` path.
    path: PathBuf,
    /// Displacement scale, and whether it is the default.
    scale: (f64, bool),
    /// (NPHI, NPSI).
    resolution: (usize, usize),
}

impl PvdOutput {
    /// Checks `--pvd`, `--scale` and `--resolution` before any simulation: the extension and
    /// the mesh inputs.
    fn of(args: &SimulateArgs) -> Result<Option<Self>, Failure> {
        let Some(path) = &args.pvd else {
            return Ok(None);
        };
        if crate::output::lowercase_extension(path).as_deref() != Some("pvd") {
            return Err(Failure::Usage(format!(
                "--pvd {}: the time series is written as FILE.pvd (a ParaView collection of \
                 .vtu frames); use a name ending in .pvd",
                path.display()
            )));
        }
        let out = PvdOutput {
            path: path.clone(),
            scale: match args.scale {
                Some(k) => (k, false),
                None => (DEFAULT_SHAPE_SCALE, true),
            },
            resolution: args.resolution.unwrap_or(DEFAULT_PVD_RESOLUTION),
        };
        let (n_phi, n_psi) = out.resolution;
        mesh::check_mesh_inputs(n_phi, n_psi, out.scale.0).map_err(super::shape::mesh_failure)?;
        Ok(Some(out))
    }

    /// One frame's mesh.
    fn mesh(
        &self,
        tyre: &Tyre,
        sidewall: &Sidewall,
        shape: &tyre::steady::TreadShape,
        contact: (f64, f64),
        centre_height: f64,
    ) -> Result<SurfaceMesh, Failure> {
        let (n_phi, n_psi) = self.resolution;
        mesh::deformed_sidewall_of(
            tyre.geometry(),
            sidewall,
            shape,
            contact,
            centre_height,
            n_phi,
            n_psi,
            self.scale.0,
        )
        .map_err(super::shape::mesh_failure)
    }

    /// The collection of run `label`: the `--pvd` path itself for a single run, else
    /// `FILE-LABEL.pvd` (characters other than letters, digits, `.`, `-` and `_` in the label
    /// replaced by `_`).
    fn path_of(&self, label: &str, runs: usize) -> PathBuf {
        if runs <= 1 {
            return self.path.clone();
        }
        let stem = self
            .path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let label: String = label
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_') {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        self.path.with_file_name(format!("{stem}-{label}.pvd"))
    }

    /// The frames of `run`: one per tread snapshot, the tread shape from its node samples
    /// (D5.1), the contact edges from the sample nearest in time (none when that sample has no
    /// contact), the centre at the snapshot's hub height `X3`, moved into the world by the
    /// hub's `X1, X2` and yaw `β`.
    fn frames(&self, run: &Run, tyre: &Tyre, sidewall: &Sidewall) -> Result<Vec<Frame>, Failure> {
        let samples = &run.samples;
        let mut frames = Vec::with_capacity(run.snapshots.len());
        for snap in &run.snapshots {
            let shape =
                mesh::tread_shape_from_nodes(&snap.phi, snap.hub.spin, &snap.u, &snap.v, &snap.w)
                    .map_err(|e| {
                    Failure::Other(anyhow::Error::new(e).context(format!(
                        "the tread of run `{}` at t = {} s",
                        run.label, snap.time
                    )))
                })?;
            let k = samples.partition_point(|s| s.time < snap.time);
            let nearest = [k.checked_sub(1), Some(k)]
                .into_iter()
                .flatten()
                .filter_map(|i| samples.get(i))
                .min_by(|a, b| {
                    (a.time - snap.time)
                        .abs()
                        .total_cmp(&(b.time - snap.time).abs())
                });
            let contact = nearest
                .and_then(|s| s.edges)
                .map_or((f64::NAN, f64::NAN), |e| (e.alpha1, e.alpha2));
            let h = snap.hub.position;
            frames.push(Frame {
                time: snap.time,
                mesh: self.mesh(tyre, sidewall, &shape, contact, h[2])?,
                hub: [h[0], h[1]],
                yaw: snap.hub.yaw,
            });
        }
        Ok(frames)
    }

    /// Writes one collection per run; returns the `.pvd` paths and a line for the summary.
    fn write(
        &self,
        sim: &Simulation,
        tyre: &Tyre,
        reading: Reading,
    ) -> Result<(Vec<PathBuf>, String), Failure> {
        let sidewall = Sidewall::new(tyre.geometry(), reading);
        let mut paths = Vec::with_capacity(sim.runs.len());
        let mut frames_written = 0;
        for run in &sim.runs {
            let frames = self.frames(run, tyre, &sidewall)?;
            let path = self.path_of(&run.label, sim.runs.len());
            pvd::write_series(&frames, &path).map_err(Failure::Other)?;
            frames_written += frames.len();
            paths.push(path);
        }
        let (n_phi, n_psi) = self.resolution;
        let (k, defaulted) = self.scale;
        let note = format!(
            "time series: {} frame(s) in {} collection(s), meshes of {n_phi} × {n_psi} points in \
             the world frame (z up, ground z = 0); displacements drawn × {}{}",
            frames_written,
            paths.len(),
            num(k, 6),
            if defaulted {
                " (default; --scale K to change)"
            } else {
                ""
            }
        );
        Ok((paths, note))
    }
}

/// Runs `tyre simulate`.
pub fn run(args: &SimulateArgs) -> Result<(), Failure> {
    if args.list {
        return list(args.json);
    }
    let scenario = scenario_of(&args.sim)?;
    if args.snapshots.is_some() && args.out.is_none() && args.pvd.is_none() {
        return Err(Failure::Usage(
            "--snapshots writes FILE-tread.csv next to --out FILE.csv or sets the frames of \
             --pvd FILE.pvd; give --out or --pvd"
                .into(),
        ));
    }
    let tyre = super::load_tyre(&args.tyre)?;
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    let pvd_out = PvdOutput::of(args)?;
    // Snapshots: --snapshots, else the scenario's; --pvd needs some, by default
    // DEFAULT_PVD_FRAMES over the run.
    let snapshot_interval = args.snapshots.or(scenario.snapshot_interval()).or_else(|| {
        pvd_out.as_ref().map(|_| {
            args.sim.duration.unwrap_or(scenario.duration()) / (DEFAULT_PVD_FRAMES - 1) as f64
        })
    });
    let sim = run_simulation(
        &rolling,
        tyre.mass(),
        &scenario,
        &args.sim,
        snapshot_interval,
    )?;

    let write_file = |path: &Path, f: &dyn Fn(&mut dyn Write) -> std::io::Result<()>| {
        let wrap = |e: std::io::Error| {
            Failure::Other(
                anyhow::Error::new(e).context(format!("cannot write {}", path.display())),
            )
        };
        let mut w = BufWriter::new(File::create(path).map_err(wrap)?);
        f(&mut w).map_err(wrap)?;
        w.flush().map_err(wrap)
    };
    let mut files = Vec::new();
    match &args.out {
        Some(path) => {
            write_file(path, &|w| write_histories(w, &sim))?;
            files.push(path.clone());
            if args.snapshots.is_some() {
                let p = sibling(path, "tread");
                write_file(&p, &|w| write_tread(w, &sim))?;
                files.push(p);
            }
            if sim.frequency_response().is_some() {
                let p = sibling(path, "response");
                write_file(&p, &|w| write_response(w, &sim))?;
                files.push(p);
            }
        }
        None if !args.json => {
            let mut out = BufWriter::new(std::io::stdout().lock());
            write_histories(&mut out, &sim)?;
            out.flush()?;
        }
        None => {}
    }
    let mut notes = Vec::new();
    if let Some(p) = &pvd_out {
        let (paths, note) = p.write(&sim, &tyre, reading)?;
        files.extend(paths);
        notes.push(note);
    }

    if args.json {
        let mut out = std::io::stdout().lock();
        serde_json::to_writer_pretty(
            &mut out,
            &summary_json(&scenario, tyre.name(), &sim, &files),
        )?;
        writeln!(out)?;
        out.flush()?;
    } else {
        let mut text = summary_table(&scenario, tyre.name(), rolling.tread_radius, &sim, &files);
        for n in &notes {
            let _ = writeln!(text, "{n}");
        }
        if args.out.is_some() {
            let mut out = std::io::stdout().lock();
            out.write_all(text.as_bytes())?;
            out.flush()?;
        } else {
            eprint!("{text}");
        }
    }
    Ok(())
}

/// `tyre simulate --list`.
fn list(json: bool) -> Result<(), Failure> {
    let scenarios = Scenario::builtin_names()
        .into_iter()
        .map(Scenario::builtin)
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| {
            Failure::Other(anyhow::Error::new(e).context("a built-in scenario is invalid"))
        })?;
    let mut out = std::io::stdout().lock();
    if json {
        #[derive(Serialize)]
        struct Item<'a> {
            name: &'a str,
            description: &'a str,
            mode: Mode,
            duration_s: f64,
            runs: usize,
        }
        let items: Vec<Item<'_>> = scenarios
            .iter()
            .map(|s| Item {
                name: s.name(),
                description: s.description(),
                mode: s.mode(),
                duration_s: s.duration(),
                runs: s.run_frequencies().len(),
            })
            .collect();
        serde_json::to_writer_pretty(&mut out, &items)?;
        writeln!(out)?;
    } else {
        let mut t = Table::new("Built-in scenarios (use with --scenario NAME)");
        t.row(["name", "duration (s)", "description"]);
        for s in &scenarios {
            t.row([
                s.name().to_string(),
                num(s.duration(), SIG),
                s.description().to_string(),
            ]);
        }
        out.write_all(t.render().as_bytes())?;
    }
    out.flush()?;
    Ok(())
}

fn write_histories(w: &mut dyn Write, sim: &Simulation) -> std::io::Result<()> {
    writeln!(w, "{HEADER}")?;
    let mut line = String::with_capacity(512);
    for run in &sim.runs {
        let label = csv_field(&run.label);
        for s in &run.samples {
            line.clear();
            let h = &s.hub;
            let l = &s.loads;
            let values = [
                s.time,
                h.position[0],
                h.position[1],
                h.position[2],
                h.velocity[0],
                h.velocity[1],
                h.velocity[2],
                h.yaw,
                h.yaw_rate,
                h.spin,
                h.spin_rate,
                s.heading,
                s.speed,
                s.slip_angle,
                s.d2,
                l.f1,
                l.f2,
                l.p,
                l.m2,
                l.m3,
                s.ground_force[0],
                s.ground_force[1],
                s.ground_force[2],
                s.ground_m3,
            ];
            for (i, x) in values.iter().enumerate() {
                if i > 0 {
                    line.push(',');
                }
                line.push_str(&csv_number(*x));
            }
            match s.edges {
                Some(e) => {
                    let _ = write!(
                        line,
                        ",{},{},{}",
                        csv_number(e.alpha1),
                        csv_number(e.alpha2),
                        csv_number(e.contact_length)
                    );
                }
                None => line.push_str(",,,"),
            }
            let _ = writeln!(line, ",{},{label}", s.stuck);
            w.write_all(line.as_bytes())?;
        }
    }
    Ok(())
}

fn write_tread(w: &mut dyn Write, sim: &Simulation) -> std::io::Result<()> {
    writeln!(w, "{TREAD_HEADER}")?;
    let mut line = String::with_capacity(256);
    for run in &sim.runs {
        let label = csv_field(&run.label);
        for snap in &run.snapshots {
            for j in 0..snap.phi.len() {
                line.clear();
                let p = snap.positions[j];
                let f = snap.reactions[j];
                let _ = writeln!(
                    line,
                    "{},{j},{},{},{},{},{},{},{},{},{},{},{},{label}",
                    csv_number(snap.time),
                    csv_number(snap.phi[j]),
                    csv_number(snap.u[j]),
                    csv_number(snap.v[j]),
                    csv_number(snap.w[j]),
                    csv_number(p[0]),
                    csv_number(p[1]),
                    csv_number(p[2]),
                    u8::from(snap.stuck[j]),
                    csv_number(f[0]),
                    csv_number(f[1]),
                    csv_number(f[2])
                );
                w.write_all(line.as_bytes())?;
            }
        }
    }
    Ok(())
}

fn write_response(w: &mut dyn Write, sim: &Simulation) -> std::io::Result<()> {
    writeln!(w, "{RESPONSE_HEADER}")?;
    for run in &sim.runs {
        let Some(p) = run.response else { continue };
        writeln!(
            w,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            csv_field(&run.label),
            csv_number(p.frequency),
            p.wavelength.map(csv_number).unwrap_or_default(),
            csv_number(p.load),
            csv_number(p.slip_amplitude),
            csv_number(p.f2_amplitude),
            csv_number(p.f2_mean),
            csv_number(p.gain),
            csv_number(p.cornering_stiffness),
            csv_number(p.gain_ratio),
            csv_number(p.phase_deg),
            p.periods,
            csv_number(p.window[0]),
            csv_number(p.window[1])
        )?;
    }
    Ok(())
}

/// Means over the last half of a run.
#[derive(Debug, Clone, Copy, Serialize)]
struct Means {
    f1_n: f64,
    f2_n: f64,
    p_n: f64,
    m2_n_m: f64,
    m3_n_m: f64,
    d2: f64,
    /// `null` when no sample of the last half has a contact.
    contact_length_m: Option<f64>,
}

fn last_half_means(samples: &[Sample]) -> Means {
    let end = samples.last().map_or(0.0, |s| s.time);
    let half: Vec<&Sample> = samples.iter().filter(|s| s.time >= 0.5 * end).collect();
    let k = 1.0 / half.len().max(1) as f64;
    let sum = |f: &dyn Fn(&Sample) -> f64| k * half.iter().map(|s| f(s)).sum::<f64>();
    let with_contact: Vec<f64> = half
        .iter()
        .filter_map(|s| s.edges.map(|e| e.contact_length))
        .collect();
    Means {
        f1_n: sum(&|s| s.loads.f1),
        f2_n: sum(&|s| s.loads.f2),
        p_n: sum(&|s| s.loads.p),
        m2_n_m: sum(&|s| s.loads.m2),
        m3_n_m: sum(&|s| s.loads.m3),
        d2: sum(&|s| s.d2),
        contact_length_m: (!with_contact.is_empty())
            .then(|| with_contact.iter().sum::<f64>() / with_contact.len() as f64),
    }
}

/// The last sample of a run, for the summaries.
#[derive(Debug, Clone, Copy, Serialize)]
struct Final {
    time_s: f64,
    loads: DiscLoads,
    d2: f64,
    alpha1_rad: Option<f64>,
    alpha2_rad: Option<f64>,
    contact_length_m: Option<f64>,
    stuck_nodes: usize,
}

fn final_of(run: &Run) -> Option<Final> {
    let s = run.samples.last()?;
    Some(Final {
        time_s: s.time,
        loads: s.loads,
        d2: s.d2,
        alpha1_rad: s.edges.map(|e| e.alpha1),
        alpha2_rad: s.edges.map(|e| e.alpha2),
        contact_length_m: s.edges.map(|e| e.contact_length),
        stuck_nodes: s.stuck,
    })
}

#[derive(Serialize)]
struct RunJson<'a> {
    label: &'a str,
    drive_frequency_hz: Option<f64>,
    samples: usize,
    snapshots: usize,
    initial_loads: DiscLoads,
    initial_d2: f64,
    last_half_mean: Means,
    #[serde(rename = "final")]
    last: Option<Final>,
    events: EventCounts,
    node_passages: f64,
    warnings: &'a [ValidityWarning],
}

#[derive(Serialize)]
struct SummaryJson<'a> {
    scenario: &'a str,
    description: &'a str,
    mode: Mode,
    tyre: &'a str,
    nodes: usize,
    dt_s: f64,
    damping_n_s_per_m2: f64,
    duration_s: f64,
    steps_per_run: usize,
    output_every_steps: usize,
    runs: Vec<RunJson<'a>>,
    frequency_response: Option<Vec<ResponsePoint>>,
    files: Vec<String>,
}

fn summary_json<'a>(
    scenario: &'a Scenario,
    tyre: &'a str,
    sim: &'a Simulation,
    files: &[PathBuf],
) -> SummaryJson<'a> {
    SummaryJson {
        scenario: scenario.name(),
        description: scenario.description(),
        mode: sim.mode,
        tyre,
        nodes: sim.nodes,
        dt_s: sim.dt,
        damping_n_s_per_m2: sim.damping,
        duration_s: sim.duration,
        steps_per_run: sim.steps,
        output_every_steps: sim.output_every,
        runs: sim
            .runs
            .iter()
            .map(|r| RunJson {
                label: &r.label,
                drive_frequency_hz: r.drive_frequency,
                samples: r.samples.len(),
                snapshots: r.snapshots.len(),
                initial_loads: r.initial_loads,
                initial_d2: r.initial_d2,
                last_half_mean: last_half_means(&r.samples),
                last: final_of(r),
                events: r.events,
                node_passages: r.passages,
                warnings: &r.warnings,
            })
            .collect(),
        frequency_response: sim.frequency_response(),
        files: files.iter().map(|p| p.display().to_string()).collect(),
    }
}

fn opt(x: Option<f64>, k: f64) -> String {
    x.map_or_else(|| "–".into(), |x| num(k * x, SIG))
}

/// The summary table; `radius` is the tread radius r, m (for the deflection r·d2).
fn summary_table(
    scenario: &Scenario,
    tyre: &str,
    radius: f64,
    sim: &Simulation,
    files: &[PathBuf],
) -> String {
    let mut text = format!(
        "Scenario `{}` ({} mode, tyre `{tyre}`): {}\n  N = {}, dt = {} s, c_E = {} N·s/(m·rad), {} s per run ({} steps, a row every {} steps)\n",
        scenario.name(),
        sim.mode,
        scenario.description(),
        sim.nodes,
        num(sim.dt, 4),
        num(sim.damping, SIG),
        num(sim.duration, SIG),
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
            num(m.f1_n, SIG),
            num(m.f2_n, SIG),
            num(m.p_n, SIG),
            num(m.m3_n_m, SIG),
            num(1e3 * radius * m.d2, SIG),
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
                num(p.frequency, SIG),
                opt(p.wavelength, 1.0),
                num(p.gain, SIG),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sibling_files() {
        assert_eq!(
            sibling(Path::new("out/run.csv"), "tread"),
            Path::new("out/run-tread.csv")
        );
        assert_eq!(
            sibling(Path::new("run"), "response"),
            Path::new("run-response.csv")
        );
    }

    #[test]
    fn headers_have_units_and_match_the_rows() {
        assert_eq!(HEADER.split(',').count(), 29);
        assert!(HEADER.starts_with("time_s,x1_m,"));
        assert!(HEADER.ends_with("alpha1_rad,alpha2_rad,contact_length_m,stuck_nodes,run"));
        assert_eq!(TREAD_HEADER.split(',').count(), 14);
        assert_eq!(RESPONSE_HEADER.split(',').count(), 14);
    }
}
