//! The work a simulation would do, estimated from its resolved numerics before any of it is
//! done, and the budget it must stay within; and the time step a sine steer needs.
//!
//! # Budget
//!
//! * node-steps `N × ⌈T/Δt⌉ × runs` ≤ [`MAX_NODE_STEPS`] (2·10⁹: about a minute of one core
//!   of the reference machine at N = 128);
//! * output rows `runs × T / max(output interval, Δt)` ≤ [`MAX_ROWS`] (10⁷);
//! * snapshot values `runs × N × T / max(snapshot interval, Δt)` ≤ [`MAX_SNAPSHOT_VALUES`]
//!   (10⁸, about a gigabyte of output);
//! * a sine steer of frequency `f`: at least [`MIN_STEPS_PER_PERIOD`] (20) steps a period,
//!   `f Δt ≤ 1/20`.

use std::fmt;

use crate::text::fmt_num;

/// The most node-steps (tread nodes × time steps × runs) a simulation may take: about a minute
/// of computing.
pub const MAX_NODE_STEPS: f64 = 2e9;
/// The most output rows (samples of all runs) a simulation may record.
pub const MAX_ROWS: f64 = 1e7;
/// The most snapshot values (nodes × snapshots of all runs) a simulation may record.
pub const MAX_SNAPSHOT_VALUES: f64 = 1e8;
/// The fewest time steps a period of a sine steer may have.
pub const MIN_STEPS_PER_PERIOD: f64 = 20.0;

/// Where a number of the estimate came from, for the message: an option, a key of the
/// scenario file, or the default.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WorkSource {
    /// A [`SimOptions`](super::SimOptions) field (the `tyre simulate` flag of that name).
    Option(&'static str),
    /// A key of the scenario file.
    Key(&'static str),
    /// The default.
    Default,
}

impl fmt::Display for WorkSource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WorkSource::Option(name) => write!(f, "option `{name}`"),
            WorkSource::Key(key) => write!(f, "`{key}` of the scenario"),
            WorkSource::Default => f.write_str("default"),
        }
    }
}

/// The resolved numerics of a simulation and where each came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorkEstimate {
    /// `T`, s: the duration of each run.
    pub duration: (f64, WorkSource),
    /// `Δt`, s.
    pub dt: (f64, WorkSource),
    /// `N`, tread nodes.
    pub nodes: (usize, WorkSource),
    /// Number of runs (one per frequency of a sine steer).
    pub runs: usize,
    /// Output interval, s.
    pub output_interval: (f64, WorkSource),
    /// Snapshot interval, s, if snapshots are recorded.
    pub snapshot_interval: Option<(f64, WorkSource)>,
}

impl WorkEstimate {
    /// Time steps of one run, `T/Δt`.
    pub fn steps(&self) -> f64 {
        (self.duration.0 / self.dt.0).ceil()
    }

    /// Node-steps of all runs, `N × T/Δt × runs`.
    pub fn node_steps(&self) -> f64 {
        self.nodes.0 as f64 * self.steps() * self.runs as f64
    }

    /// Output rows of all runs.
    pub fn rows(&self) -> f64 {
        self.runs as f64 * (self.duration.0 / self.output_interval.0.max(self.dt.0)).ceil()
    }

    /// Snapshot values (nodes × snapshots) of all runs.
    pub fn snapshot_values(&self) -> f64 {
        self.snapshot_interval.map_or(0.0, |(s, _)| {
            self.runs as f64 * self.nodes.0 as f64 * (self.duration.0 / s.max(self.dt.0)).ceil()
        })
    }

    /// Ok if every measure is within its budget, else what exceeds it, with the numbers and
    /// their sources.
    pub fn check(&self) -> Result<(), TooMuchWork> {
        let (t, ts) = self.duration;
        let (dt, dts) = self.dt;
        let (n, ns) = self.nodes;
        let runs = if self.runs == 1 {
            String::new()
        } else {
            format!(" × {} runs", self.runs)
        };
        let steps = format!(
            "duration {} s ({ts}) at dt {} s ({dts}) is {} steps",
            fmt_num(t),
            fmt_num(dt),
            fmt_num(self.steps())
        );
        if !within(self.node_steps(), MAX_NODE_STEPS) {
            return Err(TooMuchWork {
                estimate: format!(
                    "{steps} × N = {n} nodes ({ns}){runs} = {} node-steps",
                    fmt_num(self.node_steps())
                ),
                limit: format!(
                    "{} node-steps (about a minute); shorten the duration, raise dt or use fewer nodes",
                    fmt_num(MAX_NODE_STEPS)
                ),
            });
        }
        if !within(self.rows(), MAX_ROWS) {
            let (i, is) = self.output_interval;
            return Err(TooMuchWork {
                estimate: format!(
                    "duration {} s ({ts}) at the output interval {} s ({is}){runs} is {} output rows",
                    fmt_num(t),
                    fmt_num(i),
                    fmt_num(self.rows())
                ),
                limit: format!(
                    "{} rows; raise the output interval or shorten the duration",
                    fmt_num(MAX_ROWS)
                ),
            });
        }
        if let Some((s, ss)) = self.snapshot_interval {
            if !within(self.snapshot_values(), MAX_SNAPSHOT_VALUES) {
                return Err(TooMuchWork {
                    estimate: format!(
                        "duration {} s ({ts}) at the snapshot interval {} s ({ss}) × N = {n} nodes ({ns}){runs} is {} snapshot values",
                        fmt_num(t),
                        fmt_num(s),
                        fmt_num(self.snapshot_values())
                    ),
                    limit: format!(
                        "{} values; raise the snapshot interval, shorten the duration or use fewer nodes",
                        fmt_num(MAX_SNAPSHOT_VALUES)
                    ),
                });
            }
        }
        Ok(())
    }
}

/// `x ≤ limit`, false for NaN.
fn within(x: f64, limit: f64) -> bool {
    x <= limit
}

/// A simulation whose estimated work exceeds the budget.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the simulation is too large: {estimate}; the limit is {limit}")]
pub struct TooMuchWork {
    /// The estimate, with the numbers it came from and their sources.
    pub estimate: String,
    /// The budget and what to change.
    pub limit: String,
}

/// Whether a sine steer of frequency `f` (Hz) is resolved by the step `dt` (s): at least
/// [`MIN_STEPS_PER_PERIOD`] steps a period.
pub(super) fn resolves(f: f64, dt: f64) -> bool {
    f * dt * MIN_STEPS_PER_PERIOD <= 1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn estimate(duration: f64, dt: f64, nodes: usize) -> WorkEstimate {
        WorkEstimate {
            duration: (duration, WorkSource::Option("duration")),
            dt: (dt, WorkSource::Default),
            nodes: (nodes, WorkSource::Key("numerics.nodes")),
            runs: 1,
            output_interval: (duration / 1000.0, WorkSource::Default),
            snapshot_interval: None,
        }
    }

    #[test]
    fn the_budget_names_the_estimate_and_its_sources() {
        assert!(estimate(1.0, 1.5e-3, 128).check().is_ok());
        let e = estimate(1e9, 1.5e-3, 32).check().unwrap_err().to_string();
        for part in [
            "duration 1e9 s (option `duration`)",
            "dt 0.0015 s (default)",
            "6.66667e11 steps",
            "N = 32 nodes (`numerics.nodes` of the scenario)",
            "2.13333e13 node-steps",
            "the limit is 2e9 node-steps",
        ] {
            assert!(e.contains(part), "`{part}` missing from: {e}");
        }
        let e = estimate(1e300, 1e-300, 8).check().unwrap_err().to_string();
        assert!(e.contains("inf node-steps") && e.len() < 300, "{e}");
    }

    #[test]
    fn rows_and_snapshots_have_their_own_budgets() {
        let mut w = estimate(200.0, 1e-5, 8);
        w.output_interval = (1e-6, WorkSource::Option("output_interval"));
        let e = w.check().unwrap_err().to_string();
        assert!(
            e.contains("(option `output_interval`)") && e.contains("2e7 output rows"),
            "{e}"
        );
        let mut w = estimate(1000.0, 1e-3, 1024);
        w.output_interval = (0.1, WorkSource::Default);
        w.snapshot_interval = Some((1e-12, WorkSource::Key("snapshot_interval")));
        let e = w.check().unwrap_err().to_string();
        assert!(
            e.contains("snapshot values") && e.contains("`snapshot_interval` of the scenario"),
            "{e}"
        );
    }
}
