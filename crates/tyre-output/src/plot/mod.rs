//! Pictures of the model's results, drawn with `plotters` (SVG or PNG by the file's
//! extension). The library stays free of plotting: each plot kind takes data the library
//! computed (gathered by the front end, `tyre plot`) and draws it.
//!
//! Text is rendered with the embedded DejaVu Sans font (`assets/DejaVuSans.ttf`, registered
//! with `plotters`' `ab_glyph` backend), so PNGs come out the same on a machine with no
//! system fonts. SVGs name the font family `sans-serif` and leave the glyphs to the viewer.

pub mod contact_top_view;
pub mod lateral_force;
pub mod load;
pub mod simulation;
pub mod style;
pub mod tread_shape;

use std::fmt;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

/// The file format of a picture, from the output file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Scalable vector graphics (`.svg`).
    Svg,
    /// Portable network graphics (`.png`).
    Png,
}

impl Format {
    /// The format named by `path`'s extension (case-insensitive), or a message saying which
    /// extensions are understood.
    pub fn from_path(path: &Path) -> Result<Self, String> {
        let ext = crate::text::lowercase_extension(path);
        match ext.as_deref() {
            Some("svg") => Ok(Format::Svg),
            Some("png") => Ok(Format::Png),
            _ => Err(format!(
                "cannot tell the picture format of `{}`: --out must end in .svg or .png",
                path.display()
            )),
        }
    }
}

/// Why a picture could not be drawn or written.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotError(pub String);

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PlotError {}

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for PlotError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        PlotError(e.to_string())
    }
}

/// A picture that can be drawn on any `plotters` backend.
pub trait Figure {
    /// Default size in pixels (width, height).
    fn default_size(&self) -> (u32, u32);

    /// Draws the picture on `root` (already filled with the background).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError>;
}

/// Draws `figure` into `path` as `format`, `size` pixels (default: the figure's own).
pub fn render<F: Figure>(
    figure: &F,
    path: &Path,
    format: Format,
    size: Option<(u32, u32)>,
) -> Result<(), PlotError> {
    style::register_fonts()?;
    let size = size.unwrap_or_else(|| figure.default_size());
    match format {
        Format::Svg => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            draw_on(figure, &root)
        }
        Format::Png => {
            let root = BitMapBackend::new(path, size).into_drawing_area();
            draw_on(figure, &root)
        }
    }
}

/// Draws `figure` as SVG into a string, `size` pixels (default: the figure's own): the same
/// picture [`render`] writes to a `.svg` file.
pub fn render_svg<F: Figure>(figure: &F, size: Option<(u32, u32)>) -> Result<String, PlotError> {
    style::register_fonts()?;
    let size = size.unwrap_or_else(|| figure.default_size());
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw_on(figure, &root)?;
    }
    Ok(svg)
}

fn draw_on<F: Figure, DB: DrawingBackend>(
    figure: &F,
    root: &DrawingArea<DB, Shift>,
) -> Result<(), PlotError> {
    root.fill(&style::BACKGROUND)?;
    figure.draw(root)?;
    root.present()?;
    Ok(())
}

/// The tread samples of `state` as (α wrapped to (−π, π], sample index), sorted by α.
fn wrapped_order(state: &tyre::steady::SteadyState) -> Vec<(f64, usize)> {
    let mut order: Vec<(f64, usize)> = state
        .shape
        .alpha
        .iter()
        .enumerate()
        .map(|(i, &a)| (tyre::geometry::wrap_angle(a), i))
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_by_extension() {
        assert_eq!(Format::from_path(Path::new("a.svg")), Ok(Format::Svg));
        assert_eq!(Format::from_path(Path::new("dir/a.PNG")), Ok(Format::Png));
        assert!(Format::from_path(Path::new("a.pdf")).is_err());
        assert!(Format::from_path(Path::new("a")).is_err());
    }

    #[test]
    fn embedded_font_registers() {
        style::register_fonts().unwrap();
        let (w, h) = (style::FONT, 20.0)
            .into_font()
            .box_size("F₂ ε M₃ α")
            .unwrap_or((0, 0));
        assert!(w > 20 && h > 5, "{w}×{h}");
    }
}
