//! `tyre plot load`: contact length, deflection r·d₂ and vertical stiffness against the load
//! (three panels, logarithmic load axis), with the loads outside the linear theory's validity
//! shaded (docs/derivation-steady.md D3.15).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::style;
use super::{Figure, PlotError};

/// The steady state at one load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadPoint {
    /// `P`, N.
    pub load: f64,
    /// Contact length `r(α2 − α1)`, mm.
    pub contact_length_mm: f64,
    /// Deflection `r·d2`, mm.
    pub deflection_mm: f64,
    /// Vertical stiffness `∂P/∂(r·d2)`, N/mm.
    pub vertical_stiffness_n_per_mm: f64,
    /// Whether the state is inside the linear theory's validity (no warnings).
    pub within_validity: bool,
}

impl From<&tyre::steady::LoadSweepPoint> for LoadPoint {
    /// The point of a library load sweep, in the picture's units.
    fn from(p: &tyre::steady::LoadSweepPoint) -> Self {
        Self {
            load: p.load,
            contact_length_mm: p.contact_length * 1e3,
            deflection_mm: p.deflection * 1e3,
            vertical_stiffness_n_per_mm: p.vertical_stiffness * 1e-3,
            within_validity: p.within_validity,
        }
    }
}

/// The whole picture.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadSweep {
    /// Title line.
    pub title: String,
    /// The states, by increasing load.
    pub points: Vec<LoadPoint>,
}

/// Legend text of the shaded region.
pub const OUTSIDE_LABEL: &str = "outside the linear validity (D3.15)";

impl LoadSweep {
    /// Load intervals `[from, to]` (N) whose points are outside the validity: each flagged
    /// point owns the interval up to the geometric midpoints with its neighbours.
    pub fn outside_intervals(&self) -> Vec<(f64, f64)> {
        let p = &self.points;
        let mut out: Vec<(f64, f64)> = Vec::new();
        for (i, q) in p.iter().enumerate() {
            if q.within_validity {
                continue;
            }
            let lo = if i == 0 {
                q.load
            } else {
                (p[i - 1].load * q.load).sqrt()
            };
            let hi = if i + 1 == p.len() {
                q.load
            } else {
                (p[i + 1].load * q.load).sqrt()
            };
            match out.last_mut() {
                Some(last) if (last.1 - lo).abs() <= 1e-9 * lo => last.1 = hi,
                _ => out.push((lo, hi)),
            }
        }
        out
    }
}

impl Figure for LoadSweep {
    fn default_size(&self) -> (u32, u32) {
        (900, 1050)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let body = style::with_footer(
            &style::titled(root, &self.title)?,
            "logarithmic load axis; shaded: loads whose steady state has validity warnings",
        )?;
        let panels = body.split_evenly((3, 1));
        let loads: Vec<f64> = self.points.iter().map(|q| q.load).collect();
        let (lo, hi) = (
            loads.iter().copied().fold(f64::INFINITY, f64::min),
            loads.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        let (lo, hi) = if hi > lo {
            (lo, hi)
        } else {
            (lo / 2.0, hi * 2.0)
        };
        let outside = self.outside_intervals();

        type Get = fn(&LoadPoint) -> f64;
        let rows: [(&str, &str, Get, usize); 3] = [
            (
                "Contact length r(α₂ − α₁)",
                "contact length (mm)",
                |q| q.contact_length_mm,
                0,
            ),
            (
                "Deflection of the wheel centre r·d₂",
                "r·d₂ (mm)",
                |q| q.deflection_mm,
                1,
            ),
            (
                "Vertical stiffness ∂P/∂(r·d₂)",
                "k_z (N/mm)",
                |q| q.vertical_stiffness_n_per_mm,
                2,
            ),
        ];
        for (area, (caption, y_desc, get, ci)) in panels.iter().zip(rows) {
            let ys: Vec<f64> = self.points.iter().map(get).collect();
            let y = style::span([&ys[..]], 0.06);
            let mut chart = style::panel(
                area,
                Some(caption),
                (lo..hi).log_scale(),
                y.clone(),
                "vertical load P (N)",
                y_desc,
            )?;
            let mut first = true;
            for &(a, b) in &outside {
                let a = a.max(lo);
                let b = b.min(hi);
                let s = chart.draw_series(std::iter::once(Rectangle::new(
                    [(a, y.start), (b, y.end)],
                    style::INVALID_SHADE.mix(0.45).filled(),
                )))?;
                if first {
                    s.label(OUTSIDE_LABEL)
                        .legend(style::box_key(style::INVALID_SHADE, 0.45));
                    first = false;
                }
            }
            let col = style::colour(ci);
            style::line(
                &mut chart,
                loads.iter().copied().zip(ys.iter().copied()),
                col.stroke_width(style::LINE_WIDTH),
            )?
            .label(y_desc.to_string())
            .legend(style::solid_key(col));
            chart.draw_series(
                loads
                    .iter()
                    .zip(&ys)
                    .map(|(&p, &v)| Circle::new((p, v), 3, col.filled())),
            )?;
            style::legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        }
        Ok(())
    }
}
