//! `tyre sweep`: steady states over a range of slip angles, loads or speeds, as CSV.
//!
//! Exactly one of `--slip-angle-deg`, `--load`, `--speed` is a range `START:STOP:STEP` (at
//! most [`defaults::MAX_SWEEP_POINTS`] points). Every value, fixed or swept, is checked before
//! any point is solved, and `--out` is created (atomically, [`tyre_output::file`]) before the
//! work. The points are solved in parallel (rayon) in chunks of [`CHUNK_POINTS`], each chunk
//! written in order as it completes, so memory does not grow with the point count. A point that
//! fails gets a row with empty values and the error in the `warnings` column; the sweep goes
//! on and the number of failed points is printed on standard error. When every point failed
//! the exit status is 2 if the failures are the inputs' (e.g. a path radius the tyre cannot
//! roll on), else 1.

use std::io::{IsTerminal, Write};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use tyre::steady::{self, OperatingPoint, RollingTyre, SteadyError, DEFAULT_SPEED};
use tyre::Reading;
use tyre_output::csv::sweep::{row as csv_row, CIRCLE_HEADER, HEADER};

use crate::cli::{SweepArgs, Sweepable};
use crate::defaults;
use crate::error::Failure;
use crate::inputs::{
    check_point, commit, load_tyre_with_law, operating_point, output_file, steady_method,
};

/// Progress bar only for sweeps longer than this (and only on a terminal).
const PROGRESS_MIN_POINTS: usize = 200;

/// Points solved in parallel and then written together: enough to keep both cores busy, few
/// enough that the rows held at once stay small (about 300 kB).
pub const CHUNK_POINTS: usize = 1000;

/// Runs `tyre sweep`.
pub fn run(args: &SweepArgs) -> Result<(), Failure> {
    let method = steady_method(&args.point.model, args.point.method)?;
    let slip = args
        .slip_angle_deg
        .unwrap_or(Sweepable::Fixed(defaults::SLIP_ANGLE_DEG));
    let speed = args.speed.unwrap_or(Sweepable::Fixed(DEFAULT_SPEED));
    let load = args.load;
    let swept = [
        ("--slip-angle-deg", slip.is_range()),
        ("--load", load.is_range()),
        ("--speed", speed.is_range()),
    ];
    let ranges: Vec<_> = swept.iter().filter(|(_, r)| *r).map(|(n, _)| *n).collect();
    if ranges.len() != 1 {
        return Err(Failure::Usage(if ranges.is_empty() {
            "tyre sweep needs exactly one range START:STOP:STEP, in --slip-angle-deg, --load or --speed (e.g. --slip-angle-deg -2:2:0.5)".into()
        } else {
            format!(
                "tyre sweep sweeps exactly one input, but {} are ranges; give the others as single values",
                ranges.join(" and ")
            )
        }));
    }

    // The point of index i (the swept input takes its i-th value, the others are fixed).
    let count = slip.count() * load.count() * speed.count();
    let inputs_at = |i: usize| {
        (
            slip.value(i % slip.count()),
            load.value(i % load.count()),
            speed.value(i % speed.count()),
        )
    };
    let point_at = |i: usize| -> Result<((f64, f64, f64), OperatingPoint), Failure> {
        let (e, p, c) = inputs_at(i);
        let point = operating_point(p, e, c, &args.point)?;
        check_point(&point)?;
        Ok(((e, p, c), point))
    };
    // Every point, checked before any work: the fixed values and every value of the range.
    for i in 0..count {
        point_at(i)?;
    }
    let mut file = match &args.out {
        Some(path) => Some(output_file("--out", path, &["csv"])?),
        None => None,
    };
    let mut stdout = std::io::stdout().lock();
    let out: &mut dyn Write = match &mut file {
        Some(f) => f,
        None => &mut stdout,
    };

    let tyre = load_tyre_with_law(&args.tyre, args.point.model.sidewall)?;
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);

    let progress = if std::io::stderr().is_terminal() && count > PROGRESS_MIN_POINTS {
        let bar = ProgressBar::with_draw_target(Some(count as u64), ProgressDrawTarget::stderr());
        if let Ok(style) =
            ProgressStyle::with_template("{bar:40} {pos}/{len} points  {elapsed} (ETA {eta})")
        {
            bar.set_style(style);
        }
        Some(bar)
    } else {
        None
    };

    let circle = args.point.path_radius.is_some();
    let write_err = |e: std::io::Error| match &args.out {
        Some(path) => Failure::write(e, path),
        None => Failure::from(e),
    };
    let mut header = String::from(HEADER);
    if circle {
        header.push(',');
        header.push_str(CIRCLE_HEADER);
    }
    header.push_str(",warnings\n");
    out.write_all(header.as_bytes()).map_err(write_err)?;

    let mut failed = 0usize;
    let mut input_failures = 0usize;
    let mut first_error: Option<String> = None;
    for start in (0..count).step_by(CHUNK_POINTS) {
        let chunk = (start..count.min(start + CHUNK_POINTS))
            .map(point_at)
            .collect::<Result<Vec<_>, _>>()?;
        // Each point becomes its CSV row inside the parallel map, so that the (large) steady
        // states, with their sampled tread shapes, are dropped at once.
        let rows: Vec<(String, Option<String>, bool)> = chunk
            .par_iter()
            .map(|(inputs, point)| {
                let r = steady::solve(&rolling, point, method);
                if let Some(bar) = &progress {
                    bar.inc(1);
                }
                let input_error = r.as_ref().is_err_and(SteadyError::is_input_error);
                let (row, error) = csv_row(*inputs, &r, circle);
                (row, error, input_error)
            })
            .collect();
        for (row, error, input_error) in rows {
            out.write_all(row.as_bytes()).map_err(write_err)?;
            if let Some(e) = error {
                failed += 1;
                input_failures += usize::from(input_error);
                first_error.get_or_insert(e);
            }
        }
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    out.flush().map_err(write_err)?;
    if let Some(f) = file {
        commit(f)?;
    }
    let first = first_error.unwrap_or_default();
    if failed == count {
        let message = format!("all {failed} points of the sweep failed; first: {first}");
        return Err(if input_failures == failed {
            Failure::Usage(message)
        } else {
            Failure::Other(anyhow::anyhow!(message))
        });
    }
    if failed > 0 {
        eprintln!(
            "warning: {failed} of {} points failed (rows with empty values; the error is in the warnings column); first: {first}",
            count,
        );
    }
    Ok(())
}
