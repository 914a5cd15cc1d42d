//! `tyre simulate`: runs a scenario of the time-domain model ([`tyre::dynamics::simulate`]) and
//! writes the time histories as CSV.
//!
//! Files: the time histories to `--out FILE.csv` (or standard output), the tread snapshots of
//! `--snapshots` to `FILE-tread.csv`, the frequency response of a sine steer to
//! `FILE-response.csv`, and with `--pvd FILE.pvd` the deformed sidewall at every snapshot as a
//! ParaView time series ([`tyre_output::export::pvd`]). A summary table goes to standard output when
//! the CSV goes to a file, to standard error when the CSV is on standard output; `--json`
//! prints a JSON summary instead. A progress bar appears on standard error when it is a
//! terminal.

use std::fmt::Write as _;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use tyre::dynamics::{Run, Scenario, Simulation};
use tyre::mesh::{self, SurfaceMesh};
use tyre::steady::RollingTyre;
use tyre::{Reading, Sidewall, Tyre};
use tyre_output::export::pvd::{self, Frame};
use tyre_output::file::OutputFile;
use tyre_output::text::{lowercase_extension, num, SIG};
use tyre_output::{csv, json, table};

use crate::cli::{Resolution, SimulateArgs};
use crate::defaults;
use crate::error::Failure;
use crate::inputs::{
    commit, load_tyre_with_law, mesh_failure, output_file, run_simulation, scenario_of,
};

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
    resolution: Resolution,
}

impl PvdOutput {
    /// Checks `--pvd`, `--scale` and `--resolution` before any simulation: the extension and
    /// the mesh inputs.
    fn of(args: &SimulateArgs) -> Result<Option<Self>, Failure> {
        let Some(path) = &args.pvd else {
            return Ok(None);
        };
        if lowercase_extension(path).as_deref() != Some("pvd") {
            return Err(Failure::Usage(format!(
                "--pvd {}: the time series is written as FILE.pvd (a ParaView collection of \
                 .vtu frames); use a name ending in .pvd",
                path.display()
            )));
        }
        // The collection's folder must be writable (the probe is removed on drop) and the
        // frame folder FILE/ must not be a file.
        drop(output_file("--pvd", path, &["pvd"])?);
        let frames = path.with_extension("");
        if frames.exists() && !frames.is_dir() {
            return Err(Failure::Usage(format!(
                "--pvd {}: the frames go to the folder {}, which is a file",
                path.display(),
                frames.display()
            )));
        }
        let out = PvdOutput {
            path: path.clone(),
            scale: match args.scale {
                Some(k) => (k, false),
                None => (defaults::SHAPE_SCALE, true),
            },
            resolution: args.resolution.unwrap_or(defaults::COARSE_RESOLUTION),
        };
        let Resolution { n_phi, n_psi } = out.resolution;
        mesh::check_mesh_inputs(n_phi, n_psi, out.scale.0).map_err(mesh_failure)?;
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
        let Resolution { n_phi, n_psi } = self.resolution;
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
        .map_err(mesh_failure)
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
        let Resolution { n_phi, n_psi } = self.resolution;
        let (k, defaulted) = self.scale;
        let note = format!(
            "time series: {} frame(s) in {} collection(s), meshes of {n_phi} × {n_psi} points in \
             the world frame (z up, ground z = 0); displacements drawn × {}{}",
            frames_written,
            paths.len(),
            num(k, SIG),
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
    let out_file = match &args.out {
        Some(path) => Some(output_file("--out", path, &["csv"])?),
        None => None,
    };
    let pvd_out = PvdOutput::of(args)?;
    let tyre = load_tyre_with_law(&args.tyre, args.sidewall)?;
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    // Snapshots: --snapshots, else the scenario's; --pvd needs some, by default
    // defaults::PVD_FRAMES over the run.
    let snapshot_interval = args.snapshots.or(scenario.snapshot_interval()).or_else(|| {
        pvd_out.as_ref().map(|_| {
            args.sim.duration.unwrap_or(scenario.duration()) / (defaults::PVD_FRAMES - 1) as f64
        })
    });
    let sim = run_simulation(
        &rolling,
        tyre.mass(),
        &scenario,
        &args.sim,
        snapshot_interval,
    )?;

    let write_file = |mut file: OutputFile, f: &dyn Fn(&mut dyn Write) -> std::io::Result<()>| {
        let path = file.path().to_path_buf();
        f(&mut file).map_err(|e| Failure::write(e, &path))?;
        commit(file)
    };
    let sibling_file =
        |path: &Path| OutputFile::create(path).map_err(|e| Failure::Other(anyhow::anyhow!(e)));
    let mut files = Vec::new();
    match (&args.out, out_file) {
        (Some(path), Some(file)) => {
            write_file(file, &|w| csv::simulation::histories(w, &sim))?;
            files.push(path.clone());
            if args.snapshots.is_some() {
                let p = sibling(path, "tread");
                write_file(sibling_file(&p)?, &|w| csv::simulation::tread(w, &sim))?;
                files.push(p);
            }
            if sim.frequency_response().is_some() {
                let p = sibling(path, "response");
                write_file(sibling_file(&p)?, &|w| csv::simulation::response(w, &sim))?;
                files.push(p);
            }
        }
        _ if !args.json => {
            let mut out = BufWriter::new(std::io::stdout().lock());
            csv::simulation::histories(&mut out, &sim)?;
            out.flush()?;
        }
        _ => {}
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
            &json::simulation::summary(&scenario, tyre.name(), tyre.sidewall_law(), &sim, &files),
        )?;
        writeln!(out)?;
        out.flush()?;
    } else {
        let mut text = table::simulation::summary(
            &scenario,
            tyre.name(),
            tyre.sidewall_law(),
            rolling.tread_radius,
            &sim,
            &files,
        );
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
        serde_json::to_writer_pretty(&mut out, &json::simulation::scenario_list(&scenarios))?;
        writeln!(out)?;
    } else {
        out.write_all(table::simulation::scenario_list(&scenarios).as_bytes())?;
    }
    out.flush()?;
    Ok(())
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
}
