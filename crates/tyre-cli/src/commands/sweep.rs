//! `tyre sweep`: steady states over a range of slip angles, loads or speeds, as CSV.
//!
//! Exactly one of `--slip-angle-deg`, `--load`, `--speed` is a range `START:STOP:STEP`; the
//! points are solved in parallel (rayon) and written in order. A point that fails gets a row
//! with empty values and the error in the `warnings` column; the sweep goes on, the exit status
//! stays 0 and the number of failed points is printed on standard error.

use std::io::{IsTerminal, Write};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use tyre::steady::{self, RollingTyre, SteadyMethod, DEFAULT_SPEED};
use tyre::Reading;
use tyre_output::csv::sweep::{row as csv_row, CIRCLE_HEADER, HEADER};

use crate::cli::{SweepArgs, Sweepable};
use crate::defaults;
use crate::error::Failure;
use crate::inputs::{load_tyre, operating_point};

/// Progress bar only for sweeps longer than this (and only on a terminal).
const PROGRESS_MIN_POINTS: usize = 200;

/// Runs `tyre sweep`.
pub fn run(args: &SweepArgs) -> Result<(), Failure> {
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

    let tyre = load_tyre(&args.tyre)?;
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    let method = SteadyMethod::from(args.point.method);
    // Checks --closure / --lateral-force once, before any work.
    operating_point(1.0, 0.0, 0.0, &args.point)?;

    let mut points = Vec::new();
    for &e in &slip.values() {
        for &p in &load.values() {
            for &c in &speed.values() {
                points.push((e, p, c));
            }
        }
    }

    let progress = if std::io::stderr().is_terminal() && points.len() > PROGRESS_MIN_POINTS {
        let bar =
            ProgressBar::with_draw_target(Some(points.len() as u64), ProgressDrawTarget::stderr());
        if let Ok(style) =
            ProgressStyle::with_template("{bar:40} {pos}/{len} points  {elapsed} (ETA {eta})")
        {
            bar.set_style(style);
        }
        Some(bar)
    } else {
        None
    };

    // Each point becomes its CSV row inside the parallel map, so that the (large) steady
    // states, with their sampled tread shapes, are dropped at once.
    let circle = args.point.path_radius.is_some();
    let rows: Vec<(String, Option<String>)> = points
        .par_iter()
        .map(|&(e, p, c)| {
            let point = operating_point(p, e, c, &args.point).expect("checked before the sweep");
            let r = steady::solve(&rolling, &point, method);
            if let Some(bar) = &progress {
                bar.inc(1);
            }
            csv_row((e, p, c), &r, circle)
        })
        .collect();
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }

    let mut text = String::with_capacity(rows.iter().map(|r| r.0.len()).sum::<usize>() + 200);
    text.push_str(HEADER);
    if circle {
        text.push(',');
        text.push_str(CIRCLE_HEADER);
    }
    text.push_str(",warnings\n");
    let mut failed = 0usize;
    let mut first_error = None;
    for (row, error) in &rows {
        text.push_str(row);
        if let Some(e) = error {
            failed += 1;
            first_error.get_or_insert(e.as_str());
        }
    }

    match &args.out {
        Some(path) => std::fs::write(path, &text).map_err(|e| Failure::write(e, path))?,
        None => {
            let mut out = std::io::stdout().lock();
            out.write_all(text.as_bytes())?;
            out.flush()?;
        }
    }
    if failed > 0 {
        eprintln!(
            "warning: {failed} of {} points failed (rows with empty values; the error is in the warnings column); first: {}",
            points.len(),
            first_error.unwrap_or_default()
        );
    }
    Ok(())
}
