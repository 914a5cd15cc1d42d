//! `tyre plot lateral-force`: F₂ and M₃ against the slip angle ε for several loads (two
//! panels), with the stretched-string lines of the same tyre dashed beside them
//! (docs/derivation-steady.md D3.12).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::style::{self, colour};
use super::{Figure, PlotError};

/// The model's lines are wide and light so that the string's dashes stay visible on top of
/// them where the two agree.
const MODEL_WIDTH: u32 = 5;
/// Opacity of the model's lines.
const MODEL_ALPHA: f64 = 0.45;

/// The curves at one load.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadCurve {
    /// `P`, N.
    pub load: f64,
    /// ε, degrees.
    pub slip_angle_deg: Vec<f64>,
    /// `F2`, N, of the model at each ε.
    pub f2: Vec<f64>,
    /// `M3`, N·m, of the model at each ε.
    pub m3: Vec<f64>,
    /// `F2` of the stretched string, N: `2c_y(σ + a)² ε`.
    pub string_f2: Vec<f64>,
    /// `M3` of the stretched string, N·m: `−2c_y a(σ² + σa + a²/3) ε`.
    pub string_m3: Vec<f64>,
    /// Whether a state of this curve leaves the linear theory's validity.
    pub outside_validity: bool,
}

/// The whole picture.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralForce {
    /// Title line (tyre and operating point).
    pub title: String,
    /// How the model's curves were computed (for the note), e.g. `exact, problem E`.
    pub method: String,
    /// One curve per load.
    pub curves: Vec<LoadCurve>,
}

/// Legend text of the model's curve at `load`.
pub fn model_label(c: &LoadCurve) -> String {
    format!(
        "P = {} N{}",
        crate::text::num(c.load, 4),
        if c.outside_validity { " *" } else { "" }
    )
}

impl Figure for LateralForce {
    fn default_size(&self) -> (u32, u32) {
        (900, 900)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let note = if self.curves.iter().any(|c| c.outside_validity) {
            format!(
                "solid: model ({}); dashed: stretched string (D3.12);  * outside the linear validity (D3.15)",
                self.method
            )
        } else {
            format!(
                "solid: model ({}); dashed: stretched string (D3.12)",
                self.method
            )
        };
        let body = style::with_footer(&style::titled(root, &self.title)?, &note)?;
        let (top, bottom) = body.split_vertically(body.dim_in_pixel().1 / 2);
        let eps: Vec<&[f64]> = self.curves.iter().map(|c| &c.slip_angle_deg[..]).collect();
        let x = style::span(eps, 0.0);

        let f2 = style::span(
            self.curves
                .iter()
                .flat_map(|c| [&c.f2[..], &c.string_f2[..]]),
            0.05,
        );
        let mut chart = style::panel(
            &top,
            Some("Lateral force F₂ applied to the disc"),
            x.clone(),
            f2,
            "slip angle ε (deg)",
            "F₂ (N)",
        )?;
        for (i, c) in self.curves.iter().enumerate() {
            let col = colour(i);
            let pts = || c.slip_angle_deg.iter().copied();
            style::line(
                &mut chart,
                pts().zip(c.f2.iter().copied()),
                col.mix(MODEL_ALPHA).stroke_width(MODEL_WIDTH),
            )?
            .label(model_label(c))
            .legend(move |(x, y)| {
                PathElement::new(
                    vec![(x, y), (x + 24, y)],
                    col.mix(MODEL_ALPHA).stroke_width(MODEL_WIDTH),
                )
            });
            style::dashed_line(&mut chart, pts().zip(c.string_f2.iter().copied()), col)?
                .label(format!(
                    "P = {} N, stretched string",
                    crate::text::num(c.load, 4)
                ))
                .legend(style::dashed_key(col));
        }
        style::legend(&mut chart, SeriesLabelPosition::UpperLeft)?;

        let m3 = style::span(
            self.curves
                .iter()
                .flat_map(|c| [&c.m3[..], &c.string_m3[..]]),
            0.05,
        );
        let mut chart = style::panel(
            &bottom,
            Some("Aligning moment M₃ applied to the disc"),
            x,
            m3,
            "slip angle ε (deg)",
            "M₃ (N·m)",
        )?;
        for (i, c) in self.curves.iter().enumerate() {
            let col = colour(i);
            let pts = || c.slip_angle_deg.iter().copied();
            style::line(
                &mut chart,
                pts().zip(c.m3.iter().copied()),
                col.mix(MODEL_ALPHA).stroke_width(MODEL_WIDTH),
            )?;
            style::dashed_line(&mut chart, pts().zip(c.string_m3.iter().copied()), col)?;
        }
        Ok(())
    }
}
