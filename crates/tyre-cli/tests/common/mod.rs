//! Helpers shared by the end-to-end tests of the `tyre` binary.

#![allow(dead_code)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use assert_cmd::Command;
use serde_json::Value;
use vtkio::model::Attribute;

/// Series colours of the plots (crate::plot::style::PALETTE), as SVG writes them.
pub const C0: &str = "#0072B2";
pub const C1: &str = "#D55E00";
pub const C2: &str = "#009E73";
/// `C0` as RGB, as the PNG pictures hold it.
pub const C0_RGB: [u8; 3] = [0, 114, 178];

/// Tread radius of the passenger preset, m (a + b).
pub const R: f64 = 0.3135;

/// The `tyre` binary built by this package.
pub fn tyre() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tyre"))
}

/// A fresh, empty directory under the system temp dir, removed on drop.
pub struct TempDir(pub PathBuf);

impl TempDir {
    /// A new directory, unique to this process and call.
    pub fn new() -> Self {
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let dir = std::env::temp_dir().join(format!(
            "tyre-cli-test-{}-{}",
            std::process::id(),
            COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Self(dir)
    }

    /// Writes `text` to `name` inside the directory and returns its path.
    pub fn write(&self, name: &str, text: &str) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Standard output of a command that must succeed.
pub fn stdout_of(cmd: &mut Command) -> String {
    let out = cmd.assert().success().get_output().stdout.clone();
    String::from_utf8(out).unwrap()
}

/// Standard error of a command that must fail with `code` and print nothing on stdout.
pub fn stderr_of_failure(cmd: &mut Command, code: i32) -> String {
    let out = cmd.assert().code(code).get_output().clone();
    assert!(
        out.stdout.is_empty(),
        "stdout on failure: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    String::from_utf8(out.stderr).unwrap()
}

/// Standard output of a successful command, parsed as exactly one JSON value.
pub fn json_of(cmd: &mut Command) -> Value {
    let text = stdout_of(cmd);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("not one JSON object ({e}): {text}"))
}

// ---- Readers ------------------------------------------------------------------------------

/// A CSV table: the header and the rows as strings (every row as long as the header).
pub struct Csv {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Csv {
    pub fn parse(text: &str) -> Csv {
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .expect("a header line")
            .split(',')
            .map(str::to_string)
            .collect();
        let rows: Vec<Vec<String>> = lines
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect();
        for (i, r) in rows.iter().enumerate() {
            assert_eq!(r.len(), header.len(), "row {i}: {r:?}");
        }
        Csv { header, rows }
    }

    /// The CSV file at `path`.
    pub fn read(path: &Path) -> Csv {
        Csv::parse(&std::fs::read_to_string(path).unwrap())
    }

    fn index(&self) -> HashMap<&str, usize> {
        self.header
            .iter()
            .enumerate()
            .map(|(i, h)| (h.as_str(), i))
            .collect()
    }

    /// Column `name` as numbers (panics on an empty or non-numeric cell).
    pub fn col(&self, name: &str) -> Vec<f64> {
        let i = self.index()[name];
        self.rows
            .iter()
            .map(|r| {
                r[i].parse()
                    .unwrap_or_else(|_| panic!("{name}: `{}` is not a number", r[i]))
            })
            .collect()
    }

    /// Column `name` as numbers; an empty cell is NaN (panics on a non-numeric cell).
    pub fn col_or_nan(&self, name: &str) -> Vec<f64> {
        let i = self.index()[name];
        self.rows
            .iter()
            .map(|r| {
                if r[i].is_empty() {
                    f64::NAN
                } else {
                    r[i].parse()
                        .unwrap_or_else(|_| panic!("{name}: `{}` is not a number", r[i]))
                }
            })
            .collect()
    }

    pub fn text_col(&self, name: &str) -> Vec<&str> {
        let i = self.index()[name];
        self.rows.iter().map(|r| r[i].as_str()).collect()
    }
}

/// One `<polyline>`: stroke colour, stroke width and points (px).
#[derive(Debug)]
pub struct Line {
    pub stroke: String,
    pub width: String,
    pub points: Vec<(f64, f64)>,
}

/// What a parsed SVG holds.
pub struct Svg {
    pub width: u32,
    pub height: u32,
    pub lines: Vec<Line>,
    pub texts: Vec<String>,
    pub rect_fills: Vec<String>,
    /// `(fill, cx, cy)` of every `<circle>`.
    pub circles: Vec<(String, f64, f64)>,
}

pub fn parse_svg(path: &Path) -> Svg {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("the SVG is well-formed XML");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    let dim = |a: &str| root.attribute(a).unwrap().parse::<u32>().unwrap();
    let num = |n: roxmltree::Node, a: &str| -> f64 { n.attribute(a).unwrap().parse().unwrap() };
    let mut svg = Svg {
        width: dim("width"),
        height: dim("height"),
        lines: Vec::new(),
        texts: Vec::new(),
        rect_fills: Vec::new(),
        circles: Vec::new(),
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
            "text" => svg.texts.push(n.text().unwrap_or("").trim().into()),
            "rect" => svg
                .rect_fills
                .push(n.attribute("fill").unwrap_or("").into()),
            "circle" => svg.circles.push((
                n.attribute("fill").unwrap_or("").into(),
                num(n, "cx"),
                num(n, "cy"),
            )),
            _ => {}
        }
    }
    svg
}

impl Svg {
    pub fn count_text(&self, t: &str) -> usize {
        self.texts.iter().filter(|x| *x == t).count()
    }

    pub fn text_starting(&self, t: &str) -> Option<&str> {
        self.texts
            .iter()
            .find(|x| x.starts_with(t))
            .map(String::as_str)
    }

    pub fn has_text_starting(&self, t: &str) -> bool {
        self.text_starting(t).is_some()
    }

    /// Polylines of `stroke` with at least `min` points, top to bottom.
    pub fn long_lines(&self, stroke: &str, min: usize) -> Vec<&Line> {
        let mut v: Vec<&Line> = self
            .lines
            .iter()
            .filter(|l| l.stroke == stroke && l.points.len() >= min)
            .collect();
        v.sort_by(|a, b| a.points[0].1.total_cmp(&b.points[0].1));
        v
    }

    /// Polylines of `stroke` with at most 3 points (dashes).
    pub fn short_lines(&self, stroke: &str) -> usize {
        self.lines
            .iter()
            .filter(|l| l.stroke == stroke && l.points.len() <= 3)
            .count()
    }

    /// Horizontal dashed lines of `stroke`: the short horizontal pieces grouped by their y
    /// (px), with the x extent they cover; only groups of at least `min_dashes` pieces (a
    /// legend key has two).
    pub fn horizontal_dashes(&self, stroke: &str, min_dashes: usize) -> Vec<(f64, usize, f64)> {
        let mut groups: Vec<(f64, usize, f64, f64)> = Vec::new();
        for l in self.lines.iter().filter(|l| {
            l.stroke == stroke
                && l.points.len() <= 3
                && l.points.iter().all(|p| p.1 == l.points[0].1)
        }) {
            let y = l.points[0].1;
            let (x0, x1) = l
                .points
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                    (a.min(p.0), b.max(p.0))
                });
            match groups.iter_mut().find(|g| g.0 == y) {
                Some(g) => {
                    g.1 += 1;
                    g.2 = g.2.min(x0);
                    g.3 = g.3.max(x1);
                }
                None => groups.push((y, 1, x0, x1)),
            }
        }
        groups
            .into_iter()
            .filter(|g| g.1 >= min_dashes)
            .map(|g| (g.0, g.1, g.3 - g.2))
            .collect()
    }

    /// Short pieces (dashes, a few vertices of a dense curve each) of `stroke` in the rows
    /// `[y0, y1)`, px.
    pub fn dashes_in(&self, stroke: &str, y: (f64, f64)) -> usize {
        self.lines
            .iter()
            .filter(|l| {
                l.stroke == stroke
                    && l.points.len() <= 6
                    && l.points.iter().all(|p| (y.0..y.1).contains(&p.1))
            })
            .count()
    }
}

/// A decoded picture with at least the three colour channels.
pub struct Png {
    pub width: u32,
    pub height: u32,
    pub channels: usize,
    pub data: Vec<u8>,
}

impl Png {
    /// A PNG as the `tyre` binary writes it: 8-bit RGB or RGBA, stored as is (panics
    /// otherwise).
    pub fn read(path: &Path) -> Self {
        let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
        Self::decode(decoder, |info| {
            assert_eq!(info.bit_depth, png::BitDepth::Eight);
            match info.color_type {
                png::ColorType::Rgb => 3,
                png::ColorType::Rgba => 4,
                other => panic!("unexpected colour type {other:?}"),
            }
        })
    }

    /// Any colour PNG (a browser's screenshot), expanded to 8 bits per channel (palettes
    /// expanded, 16 bits stripped); panics on fewer than three channels.
    pub fn read_expanded(path: &Path) -> Self {
        let mut decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        Self::decode(decoder, |info| {
            let channels = info.color_type.samples();
            assert!(channels >= 3, "{:?}", info.color_type);
            channels
        })
    }

    /// The first frame of `decoder`, with `channels` giving (or rejecting) the channel count of
    /// its output format.
    fn decode(
        decoder: png::Decoder<std::fs::File>,
        channels: impl Fn(&png::OutputInfo) -> usize,
    ) -> Self {
        let mut reader = decoder.read_info().expect("a PNG header");
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).expect("a decodable PNG frame");
        let channels = channels(&info);
        buf.truncate(info.buffer_size());
        Self {
            width: info.width,
            height: info.height,
            channels,
            data: buf,
        }
    }

    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let i = (y as usize * self.width as usize + x as usize) * self.channels;
        [self.data[i], self.data[i + 1], self.data[i + 2]]
    }

    /// Pixels in `[x0, x1) × [y0, y1)` that satisfy `f`.
    pub fn count(&self, x: (u32, u32), y: (u32, u32), f: impl Fn([u8; 3]) -> bool) -> usize {
        let mut n = 0;
        for yy in y.0..y.1.min(self.height) {
            for xx in x.0..x.1.min(self.width) {
                if f(self.pixel(xx, yy)) {
                    n += 1;
                }
            }
        }
        n
    }

    /// Pixels of the rectangle `[x, y, w, h]` (inset by 2 px: no borders).
    pub fn region(&self, [x, y, w, h]: [u32; 4]) -> Vec<[u8; 3]> {
        let mut out = Vec::new();
        for j in (y + 2)..(y + h).saturating_sub(2).min(self.height) {
            for i in (x + 2)..(x + w).saturating_sub(2).min(self.width) {
                out.push(self.pixel(i, j));
            }
        }
        out
    }
}

/// The point-data array `name` of a `.vtu` piece: its number of components and its values.
pub fn point_array(attrs: &[Attribute], name: &str) -> (usize, Vec<f64>) {
    let a = attrs
        .iter()
        .find(|a| a.name() == name)
        .unwrap_or_else(|| panic!("no point-data array `{name}`"));
    match a {
        Attribute::DataArray(d) => (d.num_comp(), d.data.cast_into::<f64>().unwrap()),
        Attribute::Field { .. } => panic!("`{name}` is a field"),
    }
}
