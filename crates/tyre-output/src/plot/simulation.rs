//! Pictures of a simulation (issue 5, item 5): the time histories of the lateral force F₂,
//! the aligning moment M₃ and the contact edges α₁, α₂ ([`TimeHistories`]), and, for a
//! sinusoidal steer, the frequency response of F₂ to the steer angle ε ([`FrequencyResponse`]).
//!
//! Both take plain data (filled from the simulation by the command that runs it): forces and
//! moments applied to the disc with the paper's signs (2.8), angles in radians except where a
//! field says degrees.

use std::f64::consts::TAU;
use std::ops::Range;

use num_complex::Complex64;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::style::{self, colour, finite_range, log_spaced};
use super::{Figure, PlotError};

/// Colour of the first-order relaxation model in [`FrequencyResponse`].
pub const RELAXATION_COLOUR: RGBColor = RGBColor(90, 90, 90);
/// Radius of the markers of simulated points, px.
pub const MARKER_RADIUS: u32 = 4;
/// Number of samples of the relaxation model's curves.
pub const RELAXATION_SAMPLES: usize = 200;

/// The steady state a run should settle to: dashed horizontal lines in the run's colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyReference {
    /// `F2`, N.
    pub f2: f64,
    /// `M3`, N·m.
    pub m3: f64,
    /// Leading edge `α1`, rad.
    pub alpha1: f64,
    /// Trailing edge `α2`, rad.
    pub alpha2: f64,
}

impl From<&tyre::steady::SteadyState> for SteadyReference {
    /// The loads and edges of a steady state.
    fn from(state: &tyre::steady::SteadyState) -> Self {
        Self {
            f2: state.loads.f2,
            m3: state.loads.m3,
            alpha1: state.alpha1,
            alpha2: state.alpha2,
        }
    }
}

/// The outputs of one run of a simulation, sampled at `time`. All arrays have the length of
/// `time`; a non-finite value (e.g. NaN edges while the wheel has no contact) leaves a gap in
/// its line.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeHistory {
    /// Legend text of the run.
    pub label: String,
    /// `t`, s, increasing.
    pub time: Vec<f64>,
    /// `F2` applied to the disc, N.
    pub f2: Vec<f64>,
    /// `M3` applied to the disc, N·m.
    pub m3: Vec<f64>,
    /// Leading contact edge `α1`, rad.
    pub alpha1: Vec<f64>,
    /// Trailing contact edge `α2`, rad.
    pub alpha2: Vec<f64>,
    /// The steady values to compare with, if any.
    pub steady: Option<SteadyReference>,
}

impl TimeHistory {
    /// The time histories of `run`, NaN edges where it has no contact, with the reference
    /// `steady`.
    pub fn of_run(run: &tyre::dynamics::Run, steady: Option<SteadyReference>) -> Self {
        let s = &run.samples;
        let edge = |f: fn(&tyre::dynamics::ContactEdges) -> f64| -> Vec<f64> {
            s.iter()
                .map(|x| x.edges.as_ref().map_or(f64::NAN, f))
                .collect()
        };
        Self {
            label: run.label.clone(),
            time: s.iter().map(|x| x.time).collect(),
            f2: s.iter().map(|x| x.loads.f2).collect(),
            m3: s.iter().map(|x| x.loads.m3).collect(),
            alpha1: edge(|e| e.alpha1),
            alpha2: edge(|e| e.alpha2),
            steady,
        }
    }
}

/// Three stacked panels over time: F₂, M₃ and the contact edges α₁, α₂ (in degrees), one line
/// per run in its own colour, the steady values dashed in the same colour.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeHistories {
    /// Title line.
    pub title: String,
    /// The runs.
    pub runs: Vec<TimeHistory>,
}

/// Legend text of a run's steady reference lines.
pub fn steady_label(run: &TimeHistory) -> String {
    format!("{}: steady state", run.label)
}

/// The finite points of `(x, y)` as maximal runs of consecutive finite points (the pieces of
/// a line with gaps where a value is not finite).
fn finite_runs(x: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current = Vec::new();
    for (&a, &b) in x.iter().zip(y) {
        if a.is_finite() && b.is_finite() {
            current.push((a, b));
        } else if !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

impl TimeHistories {
    /// The time axis: the range of all runs' finite times (a unit span around a single time;
    /// `0..1` without data).
    pub fn time_range(&self) -> Range<f64> {
        match finite_range(self.runs.iter().flat_map(|r| &r.time)) {
            Some((lo, hi)) if hi > lo => lo..hi,
            Some((t, _)) => t - 0.5..t + 0.5,
            None => 0.0..1.0,
        }
    }
}

impl Figure for TimeHistories {
    fn default_size(&self) -> (u32, u32) {
        (900, 1050)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let note = if self.runs.iter().any(|r| r.steady.is_some()) {
            "solid: simulation; dashed: steady state of the same run; forces and moments applied to the disc (2.8)"
        } else {
            "forces and moments applied to the disc (2.8)"
        };
        let body = style::with_footer(&style::titled(root, &self.title)?, note)?;
        let panels = body.split_evenly((3, 1));
        let t = self.time_range();
        let deg = |v: &[f64]| v.iter().map(|a| a.to_degrees()).collect::<Vec<f64>>();

        type Lines = fn(&TimeHistory) -> Vec<Vec<f64>>;
        type Refs = fn(&SteadyReference) -> Vec<f64>;
        let rows: [(&str, &str, Lines, Refs); 3] = [
            (
                "Lateral force F₂ applied to the disc",
                "F₂ (N)",
                |r| vec![r.f2.clone()],
                |s| vec![s.f2],
            ),
            (
                "Aligning moment M₃ applied to the disc",
                "M₃ (N·m)",
                |r| vec![r.m3.clone()],
                |s| vec![s.m3],
            ),
            (
                "Contact edges: α₁ (leading, front) below, α₂ (trailing, rear) above",
                "α₁, α₂ (deg)",
                |r| vec![r.alpha1.clone(), r.alpha2.clone()],
                |s| vec![s.alpha1, s.alpha2],
            ),
        ];
        for (p, (area, (caption, y_desc, lines, refs))) in panels.iter().zip(rows).enumerate() {
            let in_degrees = p == 2;
            let unit = |v: Vec<f64>| if in_degrees { deg(&v) } else { v };
            let data: Vec<Vec<Vec<f64>>> = self
                .runs
                .iter()
                .map(|r| lines(r).into_iter().map(unit).collect())
                .collect();
            let steady: Vec<Option<Vec<f64>>> = self
                .runs
                .iter()
                .map(|r| r.steady.as_ref().map(|s| unit(refs(s))))
                .collect();
            let y = style::span(
                data.iter()
                    .flatten()
                    .map(|v| &v[..])
                    .chain(steady.iter().flatten().map(|v| &v[..])),
                0.06,
            );
            let mut chart = style::panel(area, Some(caption), t.clone(), y, "time t (s)", y_desc)?;
            for (i, (run, lines)) in self.runs.iter().zip(&data).enumerate() {
                let col = colour(i);
                for (k, line) in lines.iter().enumerate() {
                    for (j, piece) in finite_runs(&run.time, line).into_iter().enumerate() {
                        let s = chart.draw_series(LineSeries::new(
                            piece,
                            col.stroke_width(style::LINE_WIDTH),
                        ))?;
                        if p == 0 && k == 0 && j == 0 {
                            s.label(run.label.clone()).legend(style::solid_key(col));
                        }
                    }
                }
                if let Some(values) = &steady[i] {
                    for (k, &v) in values.iter().enumerate() {
                        if !v.is_finite() {
                            continue;
                        }
                        let s = chart
                            .draw_series(style::dashed(vec![(t.start, v), (t.end, v)], col))?;
                        if p == 0 && k == 0 {
                            s.label(steady_label(run)).legend(style::dashed_key(col));
                        }
                    }
                }
            }
            if p == 0 {
                style::legend(&mut chart, SeriesLabelPosition::LowerRight)?;
            }
        }
        Ok(())
    }
}

/// The first-order relaxation model of the lateral force: a lag over the relaxation length
/// `σ_F` travelled at the speed `c`,
///
/// `F2/ε / C_Fα = 1 / (1 + i ω σ_F / c)`, `ω = 2π f`,
///
/// gain `1/√(1 + (ωσ_F/c)²)`, phase `−atan(ωσ_F/c)` (F₂ lags the steer).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxationModel {
    /// `σ_F`, m.
    pub length: f64,
    /// `c`, m/s.
    pub speed: f64,
}

impl RelaxationModel {
    /// `F2/ε / C_Fα` at `frequency_hz`.
    pub fn response(&self, frequency_hz: f64) -> Complex64 {
        tyre::stretched_string::first_order_lag(TAU * frequency_hz / self.speed, self.length)
    }

    /// Legend text.
    pub fn label(&self) -> String {
        format!(
            "first-order relaxation, σ_F = {} mm, c = {} m/s",
            crate::text::num(1e3 * self.length, 4),
            crate::text::num(self.speed, 4)
        )
    }
}

/// Gain `|F2/ε| / C_Fα` (1) and phase `arg(F2/ε)` (deg, in (−180°, 180°]) of a complex
/// response `f2_per_eps` (N/rad, the amplitude of F₂ per amplitude of ε at one frequency)
/// normalised by the cornering stiffness `cornering_stiffness` (N/rad).
pub fn gain_and_phase(f2_per_eps: Complex64, cornering_stiffness: f64) -> (f64, f64) {
    (
        f2_per_eps.norm() / cornering_stiffness.abs(),
        f2_per_eps.arg().to_degrees(),
    )
}

/// A response against the steer frequency: the simulated points of one run (markers joined by
/// lines) or a given reference curve (e.g. the stretched string's, dashed).
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencySeries {
    /// Legend text.
    pub label: String,
    /// Steer frequency `f`, Hz (> 0: the axis is logarithmic; others are left out).
    pub frequency_hz: Vec<f64>,
    /// `|F2/ε| / C_Fα`, 1.
    pub gain: Vec<f64>,
    /// Phase of F₂ relative to ε, deg (negative: F₂ lags).
    pub phase_deg: Vec<f64>,
}

/// Two panels against the steer frequency (logarithmic axis): the gain `|F₂/ε| / C_Fα` and
/// the phase of F₂ relative to ε. Simulated points are markers joined by solid lines (one
/// colour per run); the first-order relaxation model (grey) and the reference curves (the
/// next colours after the runs') are dashed.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// Title line.
    pub title: String,
    /// The simulated runs.
    pub runs: Vec<FrequencySeries>,
    /// The relaxation model to compare with, if any.
    pub relaxation: Option<RelaxationModel>,
    /// Further reference curves.
    pub references: Vec<FrequencySeries>,
}

/// Points `(f, value)` of a curve against frequency (Hz).
pub type Curve = Vec<(f64, f64)>;

/// The positive, finite points of `(f, y)` (a log axis cannot show the others).
fn log_points(f: &[f64], y: &[f64]) -> Curve {
    f.iter()
        .zip(y)
        .filter(|(f, y)| f.is_finite() && **f > 0.0 && y.is_finite())
        .map(|(&f, &y)| (f, y))
        .collect()
}

impl FrequencyResponse {
    /// The frequency axis, Hz: the range of all positive frequencies of the runs and the
    /// references, widened by 10 % on each side (a factor of 10 each way around a single
    /// frequency; 0.1 to 10 Hz without data).
    pub fn frequency_range(&self) -> Range<f64> {
        let all = self
            .runs
            .iter()
            .flat_map(|r| &r.frequency_hz)
            .chain(self.references.iter().flat_map(|r| &r.frequency_hz))
            .filter(|f| **f > 0.0);
        match finite_range(all) {
            Some((lo, hi)) if hi > lo => lo / 1.1..hi * 1.1,
            Some((f, _)) => f / 10.0..f * 10.0,
            None => 0.1..10.0,
        }
    }

    /// The relaxation model's `(f, gain)` and `(f, phase in deg)` at
    /// [`RELAXATION_SAMPLES`] log-spaced frequencies over `range` (empty without a model).
    pub fn relaxation_curves(&self, range: &Range<f64>) -> (Curve, Curve) {
        let Some(model) = self.relaxation else {
            return (Vec::new(), Vec::new());
        };
        log_spaced(range.start, range.end, RELAXATION_SAMPLES)
            .into_iter()
            .map(|f| {
                let h = model.response(f);
                ((f, h.norm()), (f, h.arg().to_degrees()))
            })
            .unzip()
    }
}

impl Figure for FrequencyResponse {
    fn default_size(&self) -> (u32, u32) {
        (900, 900)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let body = style::with_footer(
            &style::titled(root, &self.title)?,
            "markers: simulation (sinusoidal steer); dashed: models; logarithmic frequency axis",
        )?;
        let (top, bottom) = body.split_vertically(body.dim_in_pixel().1 / 2);
        let x = self.frequency_range();
        let (relax_gain, relax_phase) = self.relaxation_curves(&x);

        let rows = [
            (
                &top,
                "Gain of the lateral force F₂ to the steer angle ε, over C_Fα",
                "|F₂/ε| / C_Fα (1)",
            ),
            (&bottom, "Phase of F₂ relative to ε", "phase of F₂/ε (deg)"),
        ];
        for (p, (area, caption, y_desc)) in rows.into_iter().enumerate() {
            // Panel 0 shows the gains, panel 1 the phases.
            let curve = |f: &[f64], gain: &[f64], phase: &[f64]| -> Curve {
                log_points(f, if p == 0 { gain } else { phase })
            };
            let runs: Vec<Curve> = self
                .runs
                .iter()
                .map(|r| curve(&r.frequency_hz, &r.gain, &r.phase_deg))
                .collect();
            let refs: Vec<Curve> = self
                .references
                .iter()
                .map(|r| curve(&r.frequency_hz, &r.gain, &r.phase_deg))
                .collect();
            let relax = if p == 0 { &relax_gain } else { &relax_phase };
            let ys: Vec<f64> = runs
                .iter()
                .chain(&refs)
                .flatten()
                .chain(relax)
                .map(|q| q.1)
                .collect();
            let mut y = style::span([&ys[..]], 0.06);
            // The gain starts at 0; the phase axis includes 0 (no lag).
            if p == 0 {
                y.start = 0.0;
            } else {
                y.end = y.end.max(0.03 * (y.end - y.start));
            }
            let mut chart = style::panel(
                area,
                Some(caption),
                x.clone().log_scale(),
                y,
                "steer frequency f (Hz)",
                y_desc,
            )?;
            for (i, (run, pts)) in self.runs.iter().zip(&runs).enumerate() {
                let col = colour(i);
                let s = chart.draw_series(LineSeries::new(
                    pts.iter().copied(),
                    col.stroke_width(style::LINE_WIDTH),
                ))?;
                if p == 0 {
                    s.label(run.label.clone()).legend(move |(x, y)| {
                        EmptyElement::at((x, y))
                            + PathElement::new(
                                vec![(0, 0), (24, 0)],
                                col.stroke_width(style::LINE_WIDTH),
                            )
                            + Circle::new((12, 0), MARKER_RADIUS, col.filled())
                    });
                }
                chart.draw_series(
                    pts.iter()
                        .map(|&q| Circle::new(q, MARKER_RADIUS, col.filled())),
                )?;
            }
            if let Some(model) = &self.relaxation {
                let s = chart.draw_series(style::dashed(relax.to_vec(), RELAXATION_COLOUR))?;
                if p == 0 {
                    s.label(model.label())
                        .legend(style::dashed_key(RELAXATION_COLOUR));
                }
            }
            for (k, (r, pts)) in self.references.iter().zip(&refs).enumerate() {
                let col = colour(self.runs.len() + k);
                let s = chart.draw_series(style::dashed(pts.clone(), col))?;
                if p == 0 {
                    s.label(r.label.clone()).legend(style::dashed_key(col));
                }
            }
            if p == 0 {
                style::legend(&mut chart, SeriesLabelPosition::LowerLeft)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn histories() -> TimeHistories {
        let n = 201;
        let time: Vec<f64> = (0..n).map(|k| 0.5 * k as f64 / (n - 1) as f64).collect();
        let step = |a: f64, tau: f64| -> Vec<f64> {
            time.iter().map(|t| a * (1.0 - (-t / tau).exp())).collect()
        };
        let mut b_alpha1: Vec<f64> = time
            .iter()
            .map(|t| -0.08 - 0.01 * (20.0 * t).sin())
            .collect();
        let mut b_alpha2: Vec<f64> = time
            .iter()
            .map(|t| 0.09 + 0.01 * (20.0 * t).sin())
            .collect();
        for k in 100..110 {
            b_alpha1[k] = f64::NAN;
            b_alpha2[k] = f64::NAN;
        }
        TimeHistories {
            title: "test".into(),
            runs: vec![
                TimeHistory {
                    label: "P = 300 N".into(),
                    f2: step(600.0, 0.05),
                    m3: step(-9.0, 0.04),
                    alpha1: vec![-0.09; n],
                    alpha2: step(0.1, 0.03),
                    time: time.clone(),
                    steady: Some(SteadyReference {
                        f2: 610.0,
                        m3: -9.5,
                        alpha1: -0.09,
                        alpha2: 0.1,
                    }),
                },
                TimeHistory {
                    label: "P = 500 N".into(),
                    f2: step(900.0, 0.07),
                    m3: step(-14.0, 0.06),
                    alpha1: b_alpha1,
                    alpha2: b_alpha2,
                    time,
                    steady: None,
                },
            ],
        }
    }

    const SIGMA: f64 = 0.3;
    const SPEED: f64 = 10.0;

    fn response() -> FrequencyResponse {
        let model = RelaxationModel {
            length: SIGMA,
            speed: SPEED,
        };
        let run = |label: &str, freqs: Vec<f64>, lag: f64| {
            let (gain, phase_deg) = freqs
                .iter()
                .map(|&f| {
                    let h = model.response(f) * Complex64::from_polar(1.0, -lag * f);
                    gain_and_phase(h * 1.0e4, 1.0e4)
                })
                .unzip();
            FrequencySeries {
                label: label.into(),
                frequency_hz: freqs,
                gain,
                phase_deg,
            }
        };
        let string_f: Vec<f64> = (0..60).map(|k| 0.15 * 1.1f64.powi(k)).collect();
        let string = FrequencySeries {
            label: "stretched string".into(),
            gain: string_f
                .iter()
                .map(|&f| model.response(0.8 * f).norm())
                .collect(),
            phase_deg: string_f
                .iter()
                .map(|&f| model.response(0.8 * f).arg().to_degrees() - 2.0 * f)
                .collect(),
            frequency_hz: string_f,
        };
        FrequencyResponse {
            title: "test".into(),
            runs: vec![
                run(
                    "c = 10 m/s",
                    vec![0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0],
                    0.01,
                ),
                run("c = 20 m/s", vec![0.3, 1.0, 3.0, 10.0, 30.0], 0.02),
            ],
            relaxation: Some(model),
            references: vec![string],
        }
    }

    // ---- Reading the SVG back -------------------------------------------------------------

    /// Series colours as SVG writes them (style::PALETTE) and the relaxation model's grey.
    const C0: &str = "#0072B2";
    const C1: &str = "#D55E00";
    const C2: &str = "#009E73";
    const GREY: &str = "#5A5A5A";
    const INK: &str = "#1E1E1E";

    /// One `<polyline>`: stroke colour, stroke width, points (px).
    #[derive(Debug)]
    struct Line {
        stroke: String,
        width: String,
        points: Vec<(f64, f64)>,
    }

    impl Line {
        /// Length of the path, px.
        fn length(&self) -> f64 {
            self.points
                .windows(2)
                .map(|s| (s[1].0 - s[0].0).hypot(s[1].1 - s[0].1))
                .sum()
        }
    }

    /// One `<text>`: anchor, position (px), content.
    #[derive(Debug)]
    struct Label {
        anchor: String,
        x: f64,
        y: f64,
        text: String,
    }

    struct Svg {
        lines: Vec<Line>,
        texts: Vec<Label>,
        /// `(fill, cx, cy)` of every `<circle>`.
        circles: Vec<(String, f64, f64)>,
        /// `[x, y, width, height]` of the legend boxes (unfilled rectangles in ink).
        legend_boxes: Vec<[f64; 4]>,
    }

    fn parse(text: &str) -> Svg {
        let doc = roxmltree::Document::parse(text).expect("the SVG is well-formed XML");
        let num = |n: roxmltree::Node, a: &str| -> f64 { n.attribute(a).unwrap().parse().unwrap() };
        let mut svg = Svg {
            lines: Vec::new(),
            texts: Vec::new(),
            circles: Vec::new(),
            legend_boxes: Vec::new(),
        };
        for n in doc.descendants().filter(|n| n.is_element()) {
            match n.tag_name().name() {
                "polyline" => svg.lines.push(Line {
                    stroke: n.attribute("stroke").unwrap_or("").into(),
                    width: n.attribute("stroke-width").unwrap_or("").into(),
                    points: n
                        .attribute("points")
                        .unwrap_or("")
                        .split_whitespace()
                        .map(|p| {
                            let (x, y) = p.split_once(',').unwrap();
                            (x.parse().unwrap(), y.parse().unwrap())
                        })
                        .collect(),
                }),
                "text" => svg.texts.push(Label {
                    anchor: n.attribute("text-anchor").unwrap_or("").into(),
                    x: num(n, "x"),
                    y: num(n, "y"),
                    text: n.text().unwrap_or("").trim().into(),
                }),
                "circle" => svg.circles.push((
                    n.attribute("fill").unwrap_or("").into(),
                    num(n, "cx"),
                    num(n, "cy"),
                )),
                "rect"
                    if n.attribute("fill") == Some("none")
                        && n.attribute("stroke") == Some(INK) =>
                {
                    svg.legend_boxes
                        .push(["x", "y", "width", "height"].map(|a| num(n, a)))
                }
                _ => {}
            }
        }
        svg
    }

    impl Svg {
        fn count_text(&self, t: &str) -> usize {
            self.texts.iter().filter(|l| l.text == t).count()
        }

        /// The panels, top to bottom, with their axis maps fitted to the tick labels.
        fn panels(&self, log_x: bool) -> Vec<Panel> {
            let ink2 = || {
                self.lines
                    .iter()
                    .filter(|l| l.stroke == INK && l.points.len() == 2)
            };
            let mut panels = Vec::new();
            // A y axis: a long vertical ink line; its x axis starts at its bottom.
            for y_axis in ink2().filter(|l| {
                l.points[0].0 == l.points[1].0 && (l.points[1].1 - l.points[0].1).abs() > 50.0
            }) {
                let ax = y_axis.points[0].0;
                let (top, bottom) = (y_axis.points[0].1, y_axis.points[1].1);
                let x_axis = ink2()
                    .find(|l| {
                        l.points[0].1 == l.points[1].1
                            && (l.points[0].1 - bottom).abs() <= 1.0
                            && l.points[1].0 - l.points[0].0 > 50.0
                    })
                    .expect("an x axis under the y axis");
                let (left, right) = (x_axis.points[0].0, x_axis.points[1].0);
                let ticks = |pick: &dyn Fn(&Label) -> Option<f64>| -> Vec<(f64, f64)> {
                    self.texts
                        .iter()
                        .filter_map(|l| Some((l.text.parse::<f64>().ok()?, pick(l)?)))
                        .collect()
                };
                let y_ticks = ticks(&|l| {
                    (l.anchor == "end"
                        && l.x < ax
                        && l.x > ax - 20.0
                        && (top..=bottom).contains(&l.y))
                    .then_some(l.y)
                });
                let x_ticks = ticks(&|l| {
                    (l.anchor == "middle"
                        && l.y > bottom
                        && l.y < bottom + 20.0
                        && (left - 1.0..=right + 1.0).contains(&l.x))
                    .then_some(l.x)
                });
                panels.push(Panel {
                    px: (left, right),
                    py: (top, bottom),
                    x: Map::fit(&x_ticks, log_x),
                    y: Map::fit(&y_ticks, false),
                });
            }
            panels.sort_by(|a, b| a.py.0.total_cmp(&b.py.0));
            panels
        }

        /// Polylines in `stroke`, width 2, of more than two points and longer than a dash,
        /// inside `panel`.
        fn data_lines<'a>(
            &'a self,
            panel: &'a Panel,
            stroke: &'a str,
        ) -> impl Iterator<Item = &'a Line> {
            self.lines.iter().filter(move |l| {
                l.stroke == stroke
                    && l.width == "2"
                    && l.points.len() > 2
                    && l.length() > style::DASH.0 as f64 + 1.0
                    && panel.contains(l.points[0])
            })
        }

        /// Dashes (polylines of width 2 at most a dash long, 1 px of rounding) in `stroke`
        /// inside `panel` and outside every legend box.
        fn dashes<'a>(
            &'a self,
            panel: &'a Panel,
            stroke: &'a str,
        ) -> impl Iterator<Item = &'a Line> {
            self.lines.iter().filter(move |l| {
                l.stroke == stroke
                    && l.width == "2"
                    && l.points.len() >= 2
                    && l.length() <= style::DASH.0 as f64 + 1.0
                    && panel.contains(l.points[0])
                    && !self.in_legend(l.points[0])
            })
        }

        fn in_legend(&self, p: (f64, f64)) -> bool {
            self.legend_boxes
                .iter()
                .any(|b| (b[0]..=b[0] + b[2]).contains(&p.0) && (b[1]..=b[1] + b[3]).contains(&p.1))
        }
    }

    /// A linear map `px = a + b·g(value)`, `g` the identity or log10, fitted to tick labels.
    #[derive(Debug)]
    struct Map {
        a: f64,
        b: f64,
        log: bool,
    }

    impl Map {
        fn fit(ticks: &[(f64, f64)], log: bool) -> Self {
            assert!(ticks.len() >= 2, "at least two tick labels: {ticks:?}");
            let g: Vec<(f64, f64)> = ticks
                .iter()
                .map(|&(v, px)| (if log { v.log10() } else { v }, px))
                .collect();
            let n = g.len() as f64;
            let (mx, my) = (
                g.iter().map(|p| p.0).sum::<f64>() / n,
                g.iter().map(|p| p.1).sum::<f64>() / n,
            );
            let sxy: f64 = g.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
            let sxx: f64 = g.iter().map(|p| (p.0 - mx).powi(2)).sum();
            let b = sxy / sxx;
            let map = Map {
                a: my - b * mx,
                b,
                log,
            };
            // Tick labels sit on their ticks to the pixel.
            for &(v, px) in ticks {
                assert!((map.px(v) - px).abs() <= 1.0, "{map:?}: {v} at {px}");
            }
            map
        }

        fn px(&self, v: f64) -> f64 {
            self.a + self.b * if self.log { v.log10() } else { v }
        }

        fn value(&self, px: f64) -> f64 {
            let g = (px - self.a) / self.b;
            if self.log {
                10f64.powf(g)
            } else {
                g
            }
        }

        /// On a log axis: the change of `ln(value)` over one pixel.
        fn ln_per_px(&self) -> f64 {
            std::f64::consts::LN_10 / self.b.abs()
        }

        /// Data units per pixel (at `v` on a log axis).
        fn per_px(&self, v: f64) -> f64 {
            (self.value(self.px(v) + 1.0) - v).abs()
        }
    }

    /// One panel: plot area (px) and its axis maps.
    #[derive(Debug)]
    struct Panel {
        px: (f64, f64),
        py: (f64, f64),
        x: Map,
        y: Map,
    }

    impl Panel {
        fn contains(&self, p: (f64, f64)) -> bool {
            (self.px.0 - 1.0..=self.px.1 + 1.0).contains(&p.0)
                && (self.py.0 - 1.0..=self.py.1 + 1.0).contains(&p.1)
        }

        /// Pixel position of a data point.
        fn to_px(&self, (x, y): (f64, f64)) -> (f64, f64) {
            (self.x.px(x), self.y.px(y))
        }
    }

    /// `[min, max]` of the data values of `points` (px) on `map`, over coordinate `c`.
    fn extent(points: &[(f64, f64)], map: &Map, c: usize) -> (f64, f64) {
        let v: Vec<f64> = points
            .iter()
            .map(|p| map.value(if c == 0 { p.0 } else { p.1 }))
            .collect();
        (
            v.iter().copied().fold(f64::INFINITY, f64::min),
            v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        )
    }

    fn data_extent(v: &[f64]) -> (f64, f64) {
        finite_range(v).unwrap()
    }

    /// Distance (px) from `p` to the polyline through `line`.
    fn distance_to(line: &[(f64, f64)], p: (f64, f64)) -> f64 {
        line.windows(2)
            .map(|s| {
                let (a, b) = (s[0], s[1]);
                let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                let len2 = dx * dx + dy * dy;
                let t = if len2 > 0.0 {
                    (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// How far (px) a drawn point may be from its data mapped through the fitted axes. Pixel
    /// coordinates are integers: 0.5 px of rounding for the point, and 0.5 px for each tick
    /// the axis map is fitted to, which grows where the map is extrapolated beyond the ticks
    /// (the frequency axis has only the ticks 1 and 10 Hz and the data reach 46 Hz: a factor
    /// of 2.3, so 1.2 px); 2 px covers both.
    const PX_TOL: f64 = 2.0;

    #[test]
    fn time_histories_svg_has_each_run_in_each_panel_spanning_its_data() {
        let fig = histories();
        let svg = parse(&crate::plot::render_svg(&fig, None).unwrap());
        // Axis descriptions (with units) and the legend: one entry per run and one per
        // steady reference (only the first run has one).
        assert_eq!(svg.count_text("time t (s)"), 3);
        for desc in [
            "F₂ (N)",
            "M₃ (N·m)",
            "α₁, α₂ (deg)",
            "P = 300 N",
            "P = 500 N",
        ] {
            assert_eq!(svg.count_text(desc), 1, "{desc}");
        }
        assert_eq!(svg.count_text("P = 300 N: steady state"), 1);
        assert_eq!(svg.count_text("P = 500 N: steady state"), 0);

        let panels = svg.panels(false);
        assert_eq!(panels.len(), 3);
        let t_range = fig.time_range();
        let deg = |v: &[f64]| v.iter().map(|a| a.to_degrees()).collect::<Vec<f64>>();
        for (p, panel) in panels.iter().enumerate() {
            // The time axis spans the data's times.
            assert!((panel.x.value(panel.px.0) - t_range.start).abs() <= panel.x.per_px(0.0));
            assert!((panel.x.value(panel.px.1) - t_range.end).abs() <= panel.x.per_px(0.0));
            for (i, (run, stroke)) in fig.runs.iter().zip([C0, C1]).enumerate() {
                let series: Vec<Vec<f64>> = match p {
                    0 => vec![run.f2.clone()],
                    1 => vec![run.m3.clone()],
                    _ => vec![deg(&run.alpha1), deg(&run.alpha2)],
                };
                let lines: Vec<&Line> = svg.data_lines(panel, stroke).collect();
                // One polyline per series, or per finite piece (run 1's edges have a gap of
                // 10 NaN samples: two pieces of 100 and 91 points each).
                let expected: Vec<usize> = if p == 2 && i == 1 {
                    vec![100, 91, 100, 91]
                } else {
                    vec![201; series.len()]
                };
                let counts: Vec<usize> = lines.iter().map(|l| l.points.len()).collect();
                assert_eq!(counts, expected, "panel {p}, run {i}");
                // Each series' line spans the data's range in t and in the value, to the pixel.
                let mut lines = lines.iter();
                for s in &series {
                    let pieces = finite_runs(&run.time, s).len();
                    let pts: Vec<(f64, f64)> = lines
                        .by_ref()
                        .take(pieces)
                        .flat_map(|l| l.points.clone())
                        .collect();
                    let (lo, hi) = data_extent(s);
                    let (ylo, yhi) = extent(&pts, &panel.y, 1);
                    let tol = PX_TOL * panel.y.per_px(0.0);
                    assert!(
                        (ylo - lo).abs() <= tol && (yhi - hi).abs() <= tol,
                        "panel {p}, run {i}: {ylo}..{yhi} vs {lo}..{hi}"
                    );
                    let (tlo, thi) = extent(&pts, &panel.x, 0);
                    let tol = PX_TOL * panel.x.per_px(0.0);
                    assert!((tlo - run.time[0]).abs() <= tol && (thi - run.time[200]).abs() <= tol);
                    // ... and the k-th point is the k-th finite sample, to the pixel.
                    let samples: Vec<(f64, f64)> = finite_runs(&run.time, s).concat();
                    assert_eq!(samples.len(), pts.len());
                    for (q, d) in pts.iter().zip(&samples) {
                        let e = panel.to_px(*d);
                        assert!(
                            (q.0 - e.0).hypot(q.1 - e.1) <= PX_TOL,
                            "panel {p}: {q:?} vs {e:?}"
                        );
                    }
                }
            }
            // The steady references: dashed horizontal lines across the plot at the steady
            // values of run 0, none for run 1.
            let steady = fig.runs[0].steady.unwrap();
            let values = match p {
                0 => vec![steady.f2],
                1 => vec![steady.m3],
                _ => vec![steady.alpha1.to_degrees(), steady.alpha2.to_degrees()],
            };
            let dashes: Vec<&Line> = svg.dashes(panel, C0).collect();
            for v in &values {
                let y = panel.y.px(*v);
                let on: Vec<&&Line> = dashes
                    .iter()
                    .filter(|l| l.points.iter().all(|q| (q.1 - y).abs() <= PX_TOL))
                    .collect();
                let (x0, x1) = (
                    on.iter()
                        .map(|l| l.points[0].0)
                        .fold(f64::INFINITY, f64::min),
                    on.iter()
                        .map(|l| l.points[1].0)
                        .fold(f64::NEG_INFINITY, f64::max),
                );
                assert!(on.len() > 30, "panel {p}: {} dashes at {v}", on.len());
                assert!(
                    x0 - panel.px.0 <= 2.0 && panel.px.1 - x1 <= 2.0 * style::DASH.0 as f64,
                    "{x0}..{x1}"
                );
            }
            assert_eq!(
                dashes.len(),
                svg.dashes(panel, C0)
                    .filter(|l| values
                        .iter()
                        .any(|v| (l.points[0].1 - panel.y.px(*v)).abs() <= PX_TOL))
                    .count()
            );
            assert_eq!(svg.dashes(panel, C1).count(), 0, "run 1 has no reference");
        }
    }

    #[test]
    fn frequency_response_svg_has_markers_lines_and_model_curves() {
        let fig = response();
        let svg = parse(&crate::plot::render_svg(&fig, None).unwrap());
        let model = fig.relaxation.unwrap();
        // Legend: two runs, the relaxation model, the given reference curve; axis labels.
        for text in [
            "c = 10 m/s",
            "c = 20 m/s",
            "first-order relaxation, σ_F = 300 mm, c = 10 m/s",
            "stretched string",
            "|F₂/ε| / C_Fα (1)",
            "phase of F₂/ε (deg)",
        ] {
            assert_eq!(svg.count_text(text), 1, "{text}");
        }
        assert_eq!(
            model.label(),
            "first-order relaxation, σ_F = 300 mm, c = 10 m/s"
        );
        assert_eq!(svg.count_text("steer frequency f (Hz)"), 2);

        let panels = svg.panels(true);
        assert_eq!(panels.len(), 2);
        let f_range = fig.frequency_range();
        // The relaxation model sampled here, independently of the figure's own sampling.
        let (model_gain, model_phase): (Curve, Curve) = (0..1000)
            .map(|k| {
                let f = f_range.start * (f_range.end / f_range.start).powf(k as f64 / 999.0);
                let h = model.response(f);
                ((f, h.norm()), (f, h.arg().to_degrees()))
            })
            .unzip();
        for (p, panel) in panels.iter().enumerate() {
            // The logarithmic frequency axis spans the data (10 % beyond on each side).
            for (px, f) in [(panel.px.0, f_range.start), (panel.px.1, f_range.end)] {
                assert!(
                    (panel.x.value(px) / f).ln().abs() <= 2.0 * panel.x.ln_per_px(),
                    "{} vs {f}",
                    panel.x.value(px)
                );
            }
            for (i, (run, stroke)) in fig.runs.iter().zip([C0, C1]).enumerate() {
                let ys = if p == 0 { &run.gain } else { &run.phase_deg };
                let data: Vec<(f64, f64)> = run
                    .frequency_hz
                    .iter()
                    .copied()
                    .zip(ys.iter().copied())
                    .collect();
                // Joined by one line through every point, in order, to the pixel.
                let lines: Vec<&Line> = svg.data_lines(panel, stroke).collect();
                assert_eq!(lines.len(), 1, "panel {p}, run {i}");
                assert_eq!(lines[0].points.len(), data.len());
                for (q, d) in lines[0].points.iter().zip(&data) {
                    let e = panel.to_px(*d);
                    assert!((q.0 - e.0).hypot(q.1 - e.1) <= PX_TOL, "{q:?} vs {e:?}");
                }
                let (lo, hi) = data_extent(ys);
                let (ylo, yhi) = extent(&lines[0].points, &panel.y, 1);
                let tol = PX_TOL * panel.y.per_px(0.0);
                assert!((ylo - lo).abs() <= tol && (yhi - hi).abs() <= tol);
                let (flo, fhi) = extent(&lines[0].points, &panel.x, 0);
                let (dlo, dhi) = data_extent(&run.frequency_hz);
                let tol = PX_TOL * panel.x.ln_per_px();
                assert!((flo / dlo).ln().abs() <= tol && (fhi / dhi).ln().abs() <= tol);
                // A marker on every simulated point (plus one in the legend's key).
                let markers: Vec<(f64, f64)> = svg
                    .circles
                    .iter()
                    .filter(|c| {
                        c.0 == stroke && panel.contains((c.1, c.2)) && !svg.in_legend((c.1, c.2))
                    })
                    .map(|c| (c.1, c.2))
                    .collect();
                assert_eq!(markers.len(), data.len(), "panel {p}, run {i}");
                for d in &data {
                    let e = panel.to_px(*d);
                    assert!(markers
                        .iter()
                        .any(|m| (m.0 - e.0).hypot(m.1 - e.1) <= PX_TOL));
                }
            }
            // The models: dashes on the mapped curves (the relaxation model's own samples,
            // the reference curve's points), from one side of the data to the other.
            let reference = &fig.references[0];
            let ref_y = if p == 0 {
                &reference.gain
            } else {
                &reference.phase_deg
            };
            let curves: [(&str, Vec<(f64, f64)>); 2] = [
                (
                    GREY,
                    if p == 0 {
                        model_gain.clone()
                    } else {
                        model_phase.clone()
                    },
                ),
                (
                    C2,
                    reference
                        .frequency_hz
                        .iter()
                        .copied()
                        .zip(ref_y.iter().copied())
                        .collect(),
                ),
            ];
            for (stroke, curve) in curves {
                let mapped: Vec<(f64, f64)> = curve.iter().map(|&d| panel.to_px(d)).collect();
                let dashes: Vec<&Line> = svg.dashes(panel, stroke).collect();
                assert!(
                    dashes.len() > 30,
                    "panel {p}, {stroke}: {} dashes",
                    dashes.len()
                );
                for q in dashes.iter().flat_map(|l| &l.points) {
                    let d = distance_to(&mapped, *q);
                    assert!(
                        d <= PX_TOL,
                        "panel {p}, {stroke}: {q:?} is {d} px off the curve"
                    );
                }
                let xs = dashes.iter().flat_map(|l| &l.points).map(|q| q.0);
                let (x0, x1) = (
                    xs.clone().fold(f64::INFINITY, f64::min),
                    xs.fold(f64::NEG_INFINITY, f64::max),
                );
                let (m0, m1) = (mapped[0].0, mapped[mapped.len() - 1].0);
                assert!(
                    x0 - m0 <= PX_TOL + style::DASH.1 as f64
                        && m1 - x1 <= 2.0 * style::DASH.0 as f64,
                    "{x0}..{x1} vs {m0}..{m1}"
                );
            }
        }
        // The relaxation model: gain 1/√2 and phase −45° at ωσ_F/c = 1.
        let f_c = model.speed / (TAU * model.length);
        let (g, ph) = gain_and_phase(model.response(f_c) * 2.5e4, -2.5e4);
        assert!((g - 0.5f64.sqrt()).abs() < 1e-12 && (ph + 45.0).abs() < 1e-12);
    }

    /// A decoded RGB(A) picture.
    struct Png {
        width: u32,
        height: u32,
        channels: usize,
        data: Vec<u8>,
    }

    impl Png {
        fn render<F: Figure>(figure: &F) -> Self {
            static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
            let path = std::env::temp_dir().join(format!(
                "tyre-cli-simulation-plot-{}-{}.png",
                std::process::id(),
                COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
            ));
            crate::plot::render(figure, &path, crate::plot::Format::Png, None).unwrap();
            let file = std::fs::File::open(&path).unwrap();
            let mut reader = png::Decoder::new(file).read_info().expect("a PNG header");
            let mut buf = vec![0; reader.output_buffer_size()];
            let info = reader.next_frame(&mut buf).expect("a decodable PNG frame");
            let _ = std::fs::remove_file(&path);
            let channels = match info.color_type {
                png::ColorType::Rgb => 3,
                png::ColorType::Rgba => 4,
                other => panic!("unexpected colour type {other:?}"),
            };
            buf.truncate(info.buffer_size());
            Self {
                width: info.width,
                height: info.height,
                channels,
                data: buf,
            }
        }

        fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
            let i = (y as usize * self.width as usize + x as usize) * self.channels;
            [self.data[i], self.data[i + 1], self.data[i + 2]]
        }

        /// Pixels in the rows `[y0, y1)` (all columns) that satisfy `f`.
        fn count(&self, y: (u32, u32), f: impl Fn([u8; 3]) -> bool) -> usize {
            (y.0..y.1.min(self.height))
                .flat_map(|yy| (0..self.width).map(move |xx| (xx, yy)))
                .filter(|&(xx, yy)| f(self.pixel(xx, yy)))
                .count()
        }
    }

    fn rgb(hex: &str) -> [u8; 3] {
        let v = u32::from_str_radix(&hex[1..], 16).unwrap();
        [(v >> 16) as u8, (v >> 8) as u8, v as u8]
    }

    #[test]
    fn png_renders_every_panel() {
        // Time histories: each third of the picture (one panel each) holds both runs'
        // colours; the title strip holds text (the embedded font).
        let png = Png::render(&histories());
        assert_eq!((png.width, png.height), (900, 1050));
        assert_eq!(png.pixel(png.width - 2, 2), [255, 255, 255]);
        let dark = |p: [u8; 3]| p.iter().all(|&c| c < 128);
        assert!(png.count((0, 24), dark) > 100, "title");
        let third = png.height / 3;
        for k in 0..3 {
            let rows = (k * third, (k + 1) * third);
            for c in [C0, C1] {
                let n = png.count(rows, |p| p == rgb(c));
                assert!(n > 300, "panel {k}: {n} pixels of {c}");
            }
            assert!(png.count(rows, dark) > 500, "panel {k}: axes and labels");
        }
        // Frequency response: each half holds both runs, the model's grey and the reference.
        let png = Png::render(&response());
        assert_eq!((png.width, png.height), (900, 900));
        let half = png.height / 2;
        for k in 0..2 {
            let rows = (k * half, (k + 1) * half);
            for c in [C0, C1, C2, GREY] {
                let n = png.count(rows, |p| p == rgb(c));
                assert!(n > 200, "panel {k}: {n} pixels of {c}");
            }
        }
    }

    #[test]
    fn finite_pieces_and_ranges() {
        let x = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let y = [1.0, f64::NAN, 2.0, 3.0, f64::INFINITY, 4.0];
        assert_eq!(
            finite_runs(&x, &y),
            vec![
                vec![(0.0, 1.0)],
                vec![(2.0, 2.0), (3.0, 3.0)],
                vec![(5.0, 4.0)]
            ]
        );
        assert!(finite_runs(&x, &[f64::NAN; 6]).is_empty());
        let empty = TimeHistories {
            title: String::new(),
            runs: vec![],
        };
        assert_eq!(empty.time_range(), 0.0..1.0);
        let none = FrequencyResponse {
            title: String::new(),
            runs: vec![],
            relaxation: None,
            references: vec![],
        };
        assert_eq!(none.frequency_range(), 0.1..10.0);
        assert!(none.relaxation_curves(&(0.1..10.0)).0.is_empty());
        // Without data the figures still draw (empty panels).
        crate::plot::render_svg(&empty, None).unwrap();
        crate::plot::render_svg(&none, None).unwrap();
    }
}
