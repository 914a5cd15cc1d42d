//! `tyre plot tread-shape`: the tread displacements U, V, W (radial, circumferential,
//! lateral; shown as r·U, r·V, r·W in mm) against α around the whole circumference, α = 0 at
//! the bottom, with the contact arc [α₁, α₂] shaded.

use plotters::coord::Shift;
use plotters::prelude::*;
use tyre::steady::SteadyState;

use super::style;
use super::{Figure, PlotError};

/// The whole picture.
#[derive(Debug, Clone, PartialEq)]
pub struct TreadShapePlot {
    /// Title line.
    pub title: String,
    /// α, degrees, increasing over one revolution (−180° … 180°).
    pub alpha_deg: Vec<f64>,
    /// `r·U`, mm.
    pub radial_mm: Vec<f64>,
    /// `r·V`, mm.
    pub circumferential_mm: Vec<f64>,
    /// `r·W`, mm.
    pub lateral_mm: Vec<f64>,
    /// The contact edges `(α1, α2)`, degrees.
    pub contact_deg: (f64, f64),
}

/// Legend text of the contact shading.
pub const CONTACT_LABEL: &str = "contact arc [α₁, α₂]";

impl TreadShapePlot {
    /// The tread shape of `state` (tread radius `r`, m) around the circumference, α wrapped to
    /// (−180°, 180°], under `title`.
    pub fn of_state(state: &SteadyState, r: f64, title: &str) -> Self {
        let sh = &state.shape;
        let order = super::wrapped_order(state);
        let mm = |v: &[f64]| -> Vec<f64> { order.iter().map(|&(_, i)| r * v[i] * 1e3).collect() };
        Self {
            title: title.to_string(),
            alpha_deg: order.iter().map(|&(a, _)| a.to_degrees()).collect(),
            radial_mm: mm(&sh.radial),
            circumferential_mm: mm(&sh.circumferential),
            lateral_mm: mm(&sh.lateral),
            contact_deg: (state.alpha1.to_degrees(), state.alpha2.to_degrees()),
        }
    }
}

impl Figure for TreadShapePlot {
    fn default_size(&self) -> (u32, u32) {
        (900, 1050)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let body = style::with_footer(
            &style::titled(root, &self.title)?,
            "α = 0 at the bottom of the wheel, α < 0 in front of the axle; displacements of the tread ring",
        )?;
        let panels = body.split_evenly((3, 1));
        let rows: [(&str, &str, &[f64]); 3] = [
            (
                "Radial displacement U (outward)",
                "r·U (mm)",
                &self.radial_mm,
            ),
            (
                "Circumferential displacement V (towards increasing α)",
                "r·V (mm)",
                &self.circumferential_mm,
            ),
            (
                "Lateral displacement W (along x₂)",
                "r·W (mm)",
                &self.lateral_mm,
            ),
        ];
        let x = -180.0..180.0;
        for (i, (area, (caption, y_desc, ys))) in panels.iter().zip(rows).enumerate() {
            let y = style::span([ys], 0.08);
            let mut chart =
                style::panel(area, Some(caption), x.clone(), y.clone(), "α (deg)", y_desc)?;
            let (a1, a2) = self.contact_deg;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(a1, y.start), (a2, y.end)],
                    style::CONTACT_SHADE.mix(0.6).filled(),
                )))?
                .label(CONTACT_LABEL)
                .legend(style::box_key(style::CONTACT_SHADE, 0.6));
            let col = style::colour(i);
            style::line(
                &mut chart,
                self.alpha_deg.iter().copied().zip(ys.iter().copied()),
                col.stroke_width(style::LINE_WIDTH),
            )?
            .label(y_desc.trim_end_matches(" (mm)").to_string())
            .legend(style::solid_key(col));
            style::legend(&mut chart, SeriesLabelPosition::LowerRight)?;
        }
        Ok(())
    }
}
