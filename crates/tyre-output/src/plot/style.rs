//! What every plot shares: the embedded font, colours, text sizes, and a builder for one
//! panel (a cartesian chart with labelled axes and a light grid).

use std::ops::Range;
use std::sync::OnceLock;

use plotters::chart::SeriesAnno;
use plotters::coord::ranged1d::{AsRangedCoord, Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::PlotError;

/// The embedded font: DejaVu Sans (licence in `assets/DejaVuSans-LICENSE.txt`).
static FONT_BYTES: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// The font family every text of the plots uses (registered by [`register_fonts`]).
pub const FONT: &str = "sans-serif";

/// Registers the embedded font under [`FONT`] (once per process). Without it, `plotters`'
/// `ab_glyph` text backend has no font at all and every text fails to draw.
pub fn register_fonts() -> Result<(), PlotError> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES)
            .map_err(|_| "the embedded font assets/DejaVuSans.ttf is not a valid font".to_string())
    })
    .clone()
    .map_err(PlotError)
}

/// Background of every picture.
pub const BACKGROUND: RGBColor = WHITE;
/// Text and axes.
pub const INK: RGBColor = RGBColor(30, 30, 30);
/// Light grid lines.
pub const GRID: RGBColor = RGBColor(225, 225, 225);
/// Shading of the contact arc.
pub const CONTACT_SHADE: RGBColor = RGBColor(255, 200, 120);
/// Shading of the region outside the linear theory's validity.
pub const INVALID_SHADE: RGBColor = RGBColor(200, 200, 200);

/// Series colours (colour-blind-friendly, after Okabe & Ito).
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// The `i`-th series colour (cycling).
pub fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Text sizes, px.
pub const TITLE_SIZE: f64 = 22.0;
/// Axis descriptions.
pub const DESC_SIZE: f64 = 17.0;
/// Tick labels and legends.
pub const LABEL_SIZE: f64 = 14.0;

/// Width of data lines, px.
pub const LINE_WIDTH: u32 = 2;
/// Dash and gap of dashed lines, px.
pub const DASH: (i32, i32) = (8, 5);

/// A text style of `size` px in [`INK`].
pub fn text(size: f64) -> TextStyle<'static> {
    (FONT, size).into_font().color(&INK)
}

/// Puts a title line on top of `area` and returns the rest.
pub fn titled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>, PlotError> {
    Ok(area.titled(title, text(TITLE_SIZE))?)
}

/// Writes `note` centred in a strip at the bottom of `area` and returns the rest.
pub fn with_footer<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    note: &str,
) -> Result<DrawingArea<DB, Shift>, PlotError> {
    let h = area.dim_in_pixel().1;
    let (main, foot) = area.split_vertically(h.saturating_sub(28));
    let (w, fh) = foot.dim_in_pixel();
    foot.draw(&Text::new(
        note.to_string(),
        (w as i32 / 2, fh as i32 / 2),
        text(LABEL_SIZE).pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    Ok(main)
}

/// A chart builder with the margins and label areas of every panel.
pub fn builder<'a, 'b, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
) -> ChartBuilder<'a, 'b, DB> {
    let mut b = ChartBuilder::on(area);
    b.margin(12)
        .margin_right(24)
        .x_label_area_size(48)
        .y_label_area_size(78);
    b
}

/// A tick label: `v` with four significant digits, `0` for round-off against `span`.
pub fn tick(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span.abs() {
        "0".into()
    } else {
        crate::text::num(v, 4)
    }
}

/// One panel: a chart over `x` × `y` on `area` with an optional caption, axis descriptions
/// `x_desc` / `y_desc` (with units) and a light grid.
pub fn panel<'a, DB, X>(
    area: &'a DrawingArea<DB, Shift>,
    caption: Option<&str>,
    x: X,
    y: Range<f64>,
    x_desc: &str,
    y_desc: &str,
) -> Result<ChartContext<'a, DB, Cartesian2d<X::CoordDescType, RangedCoordf64>>, PlotError>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let mut builder = builder(area);
    if let Some(c) = caption {
        builder.caption(c, text(DESC_SIZE));
    }
    let mut chart = builder.build_cartesian_2d(x, y)?;
    let xr = chart.x_range();
    let yr = chart.y_range();
    check_axis(x_desc, &xr)?;
    check_axis(y_desc, &yr)?;
    let (xs, ys) = (xr.end - xr.start, yr.end - yr.start);
    let fx = move |v: &f64| tick(*v, xs);
    let fy = move |v: &f64| tick(*v, ys);
    chart
        .configure_mesh()
        .light_line_style(TRANSPARENT)
        .bold_line_style(GRID)
        .axis_style(INK)
        .label_style(text(LABEL_SIZE))
        .axis_desc_style(text(DESC_SIZE))
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()?;
    Ok(chart)
}

/// Largest magnitude of an axis end: beyond it the numbers are not the model's (e.g. a
/// relaxation length of 1e16 mm from a tyre outside the model) and the tick arithmetic of
/// `plotters` overflows.
pub const MAX_AXIS_MAGNITUDE: f64 = 1e12;

/// Refuses an axis whose ends are not finite or exceed [`MAX_AXIS_MAGNITUDE`], naming it.
pub fn check_axis(desc: &str, range: &Range<f64>) -> Result<(), PlotError> {
    let ok = |v: f64| v.is_finite() && v.abs() <= MAX_AXIS_MAGNITUDE;
    if ok(range.start) && ok(range.end) && (range.end - range.start).is_finite() {
        return Ok(());
    }
    Err(PlotError(format!(
        "cannot plot: the axis {desc} spans {} to {}, not finite or beyond ±{}",
        crate::text::value(range.start),
        crate::text::value(range.end),
        crate::text::num(MAX_AXIS_MAGNITUDE, 2)
    )))
}

/// The maximal runs of finite points of `points` (a line is split where a sample is not
/// finite: a gap, never a segment to or from NaN). Runs of one point are kept.
pub fn finite_runs(points: impl IntoIterator<Item = (f64, f64)>) -> Vec<Vec<(f64, f64)>> {
    let mut runs = vec![Vec::new()];
    for (x, y) in points {
        if x.is_finite() && y.is_finite() {
            runs.last_mut().expect("never empty").push((x, y));
        } else if !runs.last().expect("never empty").is_empty() {
            runs.push(Vec::new());
        }
    }
    if runs.len() > 1 && runs.last().is_some_and(Vec::is_empty) {
        runs.pop();
    }
    runs
}

/// Farthest a drawn point may lie outside the chart, in spans of its axis: farther points are
/// off the picture anyway, and their pixel coordinates would overflow `plotters`' integers.
const MAX_SPANS_OUTSIDE: f64 = 1e3;

/// `points` with those not finite or farther than [`MAX_SPANS_OUTSIDE`] outside the chart's
/// ranges replaced by NaN (so that [`finite_runs`] splits the line there).
fn drawable(
    x: Range<f64>,
    y: Range<f64>,
    points: impl IntoIterator<Item = (f64, f64)>,
) -> impl Iterator<Item = (f64, f64)> {
    let near = |v: f64, r: &Range<f64>| {
        let (lo, hi) = (r.start.min(r.end), r.start.max(r.end));
        let w = (hi - lo) * MAX_SPANS_OUTSIDE;
        v >= lo - w && v <= hi + w
    };
    points.into_iter().map(move |(a, b)| {
        if near(a, &x) && near(b, &y) {
            (a, b)
        } else {
            (f64::NAN, f64::NAN)
        }
    })
}

/// Draws the line through `points` on `chart` in `style`, split at non-finite samples and at
/// points far off the chart ([`finite_runs`]); the annotation of the last piece (to label the
/// line) is returned.
pub fn line<'c, 'a: 'c, DB, X, Y>(
    chart: &'c mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    points: impl IntoIterator<Item = (f64, f64)>,
    style: ShapeStyle,
) -> Result<&'c mut SeriesAnno<'a, DB>, PlotError>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let points = drawable(chart.x_range(), chart.y_range(), points);
    let mut runs = finite_runs(points);
    let last = runs.pop().unwrap_or_default();
    for run in runs {
        chart.draw_series(LineSeries::new(run, style))?;
    }
    Ok(chart.draw_series(LineSeries::new(last, style))?)
}

/// As [`line()`], dashed in `c` ([`dashed`]).
pub fn dashed_line<'c, 'a: 'c, DB, X, Y>(
    chart: &'c mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    points: impl IntoIterator<Item = (f64, f64)>,
    c: RGBColor,
) -> Result<&'c mut SeriesAnno<'a, DB>, PlotError>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let points = drawable(chart.x_range(), chart.y_range(), points);
    let mut runs = finite_runs(points);
    let last = runs.pop().unwrap_or_default();
    for run in runs {
        chart.draw_series(dashed(run, c))?;
    }
    Ok(chart.draw_series(dashed(last, c))?)
}

/// Draws the legend of `chart` (the labelled series) at `position`.
pub fn legend<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Result<(), PlotError>
where
    DB: DrawingBackend + 'a,
    CT: CoordTranslate,
{
    chart
        .configure_series_labels()
        .position(position)
        .background_style(BACKGROUND.mix(0.9))
        .border_style(INK)
        .label_font(text(LABEL_SIZE))
        .draw()?;
    Ok(())
}

/// A solid legend sample in `c`.
pub fn solid_key(c: RGBColor) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(LINE_WIDTH))
}

/// A dashed legend sample in `c` (two dashes).
pub fn dashed_key(
    c: RGBColor,
) -> impl Fn((i32, i32)) -> DashedPathElement<std::vec::IntoIter<(i32, i32)>, i32> {
    move |(x, y)| {
        DashedPathElement::new(
            vec![(x, y), (x + 24, y)],
            DASH.0,
            DASH.1,
            c.stroke_width(LINE_WIDTH),
        )
    }
}

/// A filled-box legend sample in `c` at opacity `alpha`.
pub fn box_key(c: RGBColor, alpha: f64) -> impl Fn((i32, i32)) -> Rectangle<(i32, i32)> {
    move |(x, y)| Rectangle::new([(x, y - 6), (x + 24, y + 6)], c.mix(alpha).filled())
}

/// Dashed line through `points` in `c`.
pub fn dashed<I>(points: I, c: RGBColor) -> DashedLineSeries<I::IntoIter, i32>
where
    I: IntoIterator,
    I::IntoIter: Clone,
{
    DashedLineSeries::new(points, DASH.0, DASH.1, c.stroke_width(LINE_WIDTH))
}

/// `[lo, hi]` of the finite values of `values` (`None` if there is none).
pub fn finite_range<'a>(values: impl IntoIterator<Item = &'a f64>) -> Option<(f64, f64)> {
    let mut r: Option<(f64, f64)> = None;
    for &v in values.into_iter().filter(|v| v.is_finite()) {
        r = Some(match r {
            None => (v, v),
            Some((lo, hi)) => (lo.min(v), hi.max(v)),
        });
    }
    r
}

/// `n` (≥ 2) values evenly spaced on a log scale from `lo` to `hi` (both > 0).
pub fn log_spaced(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let (a, b) = (lo.ln(), hi.ln());
    (0..n)
        .map(|k| (a + (b - a) * k as f64 / (n - 1) as f64).exp())
        .collect()
}

/// `[min, max]` of the finite values of all `series`, widened by `pad` of the span on each
/// side (and to a unit span around a constant); `(-1, 1)` when there is no finite value.
pub fn span<'a>(series: impl IntoIterator<Item = &'a [f64]>, pad: f64) -> Range<f64> {
    let Some((lo, hi)) = finite_range(series.into_iter().flatten()) else {
        return -1.0..1.0;
    };
    let w = hi - lo;
    if w <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let d = if lo == 0.0 { 1.0 } else { 0.5 * lo.abs() };
        return lo - d..hi + d;
    }
    lo - pad * w..hi + pad * w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_split_at_non_finite_samples() {
        let nan = f64::NAN;
        let runs = finite_runs([
            (0.0, 1.0),
            (1.0, nan),
            (2.0, 3.0),
            (3.0, 4.0),
            (f64::INFINITY, 0.0),
        ]);
        assert_eq!(runs, vec![vec![(0.0, 1.0)], vec![(2.0, 3.0), (3.0, 4.0)]]);
        assert_eq!(finite_runs([(0.0, nan)]), vec![Vec::<(f64, f64)>::new()]);
        assert_eq!(finite_runs([(0.0, 1.0), (1.0, 2.0)]).len(), 1);
        // A point 1e16 off a chart of span 2 is dropped (its pixel would overflow).
        let kept: Vec<_> = drawable(-1.0..1.0, 0.0..2.0, [(0.0, 1.0), (0.5, 1.4e16), (1.0, 1.0)])
            .map(|(x, _)| x.is_finite())
            .collect();
        assert_eq!(kept, [true, false, true]);
    }

    #[test]
    fn absurd_axes_are_refused_naming_the_axis() {
        assert!(check_axis("F₂ (N)", &(-400.0..400.0)).is_ok());
        let e = check_axis("σ (mm)", &(0.0..1.4e16)).unwrap_err();
        assert!(e.0.contains("σ (mm)") && e.0.contains("e16"), "{}", e.0);
        assert!(check_axis("x", &(f64::NAN..1.0)).is_err());
        assert!(check_axis("x", &(-1e300..1e300)).is_err());
    }
}
