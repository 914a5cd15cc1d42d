//! `tyre plot contact-top-view`: the classic string picture. Seen from above, the lower half
//! of the tread (ground-frame positions, longitudinal `x = −r sin α (1 + U) − r V cos α`
//! forward, lateral `y = r W` along x₂), the wheel plane, the contact line highlighted and the
//! direction of travel through the contact. The lateral axis is exaggerated by a round factor
//! that is written on the plot.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use tyre::steady::SteadyState;

use super::style;
use super::{Figure, PlotError};

/// The whole picture.
#[derive(Debug, Clone, PartialEq)]
pub struct TopView {
    /// Title line.
    pub title: String,
    /// Longitudinal positions of the tread samples, mm (forward +), in order along the tread.
    pub x_mm: Vec<f64>,
    /// Lateral positions `r·W`, mm (along x₂).
    pub y_mm: Vec<f64>,
    /// Whether each sample lies in the contact.
    pub in_contact: Vec<bool>,
    /// Slip angle ε, degrees (the path is rotated +ε from the heading).
    pub slip_angle_deg: f64,
    /// Tread radius r, mm (the longitudinal axis spans ±r).
    pub radius_mm: f64,
}

/// Legend texts.
pub const TREAD_LABEL: &str = "tread centre line (free)";
/// Legend text of the contact line.
pub const CONTACT_LABEL: &str = "contact line";
/// Legend text of the wheel plane.
pub const PLANE_LABEL: &str = "wheel plane";
/// Legend text of the direction of travel.
pub const TRAVEL_LABEL: &str = "direction of travel (ε)";

impl TopView {
    /// The lower half of the tread of `state` (tread radius `r`, m) seen from above, under
    /// `title`: `x = −r sin α (1 + U) − r V cos α`, `y = r W`.
    pub fn of_state(state: &SteadyState, r: f64, title: &str) -> Self {
        let sh = &state.shape;
        let mut v = TopView {
            title: title.to_string(),
            x_mm: Vec::new(),
            y_mm: Vec::new(),
            in_contact: Vec::new(),
            slip_angle_deg: state.operating_point.slip_angle.to_degrees(),
            radius_mm: r * 1e3,
        };
        for (a, i) in super::wrapped_order(state) {
            if a.cos() <= 0.0 {
                continue; // upper half of the wheel: not part of the picture
            }
            let (u, vv, w) = (sh.radial[i], sh.circumferential[i], sh.lateral[i]);
            v.x_mm
                .push((-r * a.sin() * (1.0 + u) - r * vv * a.cos()) * 1e3);
            v.y_mm.push(r * w * 1e3);
            v.in_contact.push(sh.in_contact[i]);
        }
        v
    }
}

/// The smallest of 1, 2, 5 × 10ᵏ that is at least `x`.
fn round_up_125(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let e = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * e)
        .find(|&v| v >= x * (1.0 - 1e-12))
        .unwrap_or(10.0 * e)
}

impl TopView {
    /// The lateral exaggeration (a 1-2-5 number ≥ 1) and the lateral half-range (mm) of the
    /// plot for a plotting area of `px` × `py` pixels: the lateral axis is `factor` times as
    /// many pixels per mm as the longitudinal one.
    pub fn exaggeration(&self, px: f64, py: f64) -> (f64, f64) {
        let x_span = 2.0 * self.radius_mm * 1.05;
        let y_max = self
            .y_mm
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        // Natural scale: y half-range = (py/px) x_span / 2. We want the data to fill ~80 %.
        let natural = 0.5 * x_span * py / px;
        let wanted = if y_max > 0.0 {
            natural / (y_max / 0.8)
        } else {
            1.0
        };
        let factor = if wanted <= 1.0 {
            1.0
        } else {
            // Largest 1-2-5 value not above `wanted`.
            let up = round_up_125(wanted);
            if (up - wanted).abs() <= 1e-9 * wanted {
                up
            } else {
                let e = 10f64.powf(wanted.log10().floor());
                [5.0, 2.0, 1.0]
                    .into_iter()
                    .map(|m| m * e)
                    .find(|&v| v <= wanted)
                    .unwrap_or(e)
            }
        };
        (factor, natural / factor)
    }
}

impl Figure for TopView {
    fn default_size(&self) -> (u32, u32) {
        (1000, 620)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let body = style::with_footer(
            &style::titled(root, &self.title)?,
            "seen from above; wheel heading along +x₁ (right), axle x₂ up; lower half of the tread",
        )?;
        let body = body.titled(
            "Top view of the contact line and the lateral deflection of the tread",
            style::text(style::DESC_SIZE),
        )?;
        let x_half = self.radius_mm * 1.05;
        let x = -x_half..x_half;
        // First pass: the plotting area's size, to choose a round exaggeration.
        let (px, py) = {
            let probe = style::builder(&body).build_cartesian_2d(x.clone(), -1.0..1.0)?;
            let (rx, ry) = probe.plotting_area().get_pixel_range();
            (f64::from(rx.end - rx.start), f64::from(ry.end - ry.start))
        };
        let (factor, y_half) = self.exaggeration(px.max(1.0), py.max(1.0));
        let mut chart = style::panel(
            &body,
            None,
            x,
            -y_half..y_half,
            "longitudinal position x₁ (mm), forward →",
            "lateral position x₂ (mm)",
        )?;
        chart
            .draw_series(LineSeries::new(
                [(-x_half, 0.0), (x_half, 0.0)],
                style::INK.stroke_width(1),
            ))?
            .label(PLANE_LABEL)
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style::INK));

        let free = style::colour(0);
        style::line(
            &mut chart,
            self.x_mm.iter().copied().zip(self.y_mm.iter().copied()),
            free.stroke_width(style::LINE_WIDTH),
        )?
        .label(TREAD_LABEL)
        .legend(style::solid_key(free));

        let contact: Vec<(f64, f64)> = self
            .x_mm
            .iter()
            .zip(&self.y_mm)
            .zip(&self.in_contact)
            .filter(|(_, &c)| c)
            .map(|((&x, &y), _)| (x, y))
            .collect();
        if let Some(&(cx, cy)) = contact.get(contact.len() / 2) {
            // The path of the centre, through the contact centre: lateral/longitudinal = tan ε.
            let slope = self.slip_angle_deg.to_radians().tan();
            // Clipped to the plotting box here (plotters does not clip lines).
            let (mut x0, mut x1) = (-x_half, x_half);
            if slope != 0.0 {
                let (xa, xb) = (cx + (-y_half - cy) / slope, cx + (y_half - cy) / slope);
                x0 = x0.max(xa.min(xb));
                x1 = x1.min(xa.max(xb));
            }
            style::dashed_line(
                &mut chart,
                [(x0, cy + slope * (x0 - cx)), (x1, cy + slope * (x1 - cx))],
                style::colour(2),
            )?
            .label(TRAVEL_LABEL)
            .legend(style::dashed_key(style::colour(2)));
        }
        let hot = style::colour(1);
        style::line(
            &mut chart,
            contact.iter().copied(),
            hot.stroke_width(3 * style::LINE_WIDTH),
        )?
        .label(CONTACT_LABEL)
        .legend(|(x, y)| {
            PathElement::new(
                vec![(x, y), (x + 24, y)],
                style::colour(1).stroke_width(3 * style::LINE_WIDTH),
            )
        });

        style::legend(&mut chart, SeriesLabelPosition::UpperLeft)?;

        let note = format!(
            "lateral scale exaggerated ×{} (ε = {}°)",
            crate::text::num(factor, 3),
            crate::text::num(self.slip_angle_deg, 4)
        );
        let (rx, ry) = chart.plotting_area().get_pixel_range();
        root.draw(&Text::new(
            note,
            (rx.end - 10, ry.end - 10),
            style::text(style::DESC_SIZE).pos(Pos::new(HPos::Right, VPos::Bottom)),
        ))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exaggeration_is_round_and_fits() {
        let v = TopView {
            title: String::new(),
            x_mm: vec![-300.0, 0.0, 300.0],
            y_mm: vec![0.0, -1.9, 0.0],
            in_contact: vec![false, true, false],
            slip_angle_deg: 1.0,
            radius_mm: 300.0,
        };
        let (f, half) = v.exaggeration(800.0, 400.0);
        let mantissa = f / 10f64.powf(f.log10().floor());
        assert!(
            [1.0, 2.0, 5.0].iter().any(|m| (m - mantissa).abs() < 1e-9),
            "{f}"
        );
        assert!(
            (1.9 / 0.8 - 1e-9..1.9 / 0.8 * 2.6).contains(&half),
            "{half}"
        );
        // Pixels per mm: lateral = factor × longitudinal.
        let ppmm_x = 800.0 / (2.0 * 300.0 * 1.05);
        let ppmm_y = 400.0 / (2.0 * half);
        assert!((ppmm_y / ppmm_x - f).abs() < 1e-9 * f);
        assert_eq!(round_up_125(3.0), 5.0);
        assert_eq!(round_up_125(0.2), 0.2);
    }
}
