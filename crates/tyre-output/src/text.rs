//! Text helpers of every output: significant-digit numbers, aligned tables, validity-warning
//! lines, CSV fields and HTML/XML escaping.

use std::fmt::Write as _;

use num_complex::Complex64;
use tyre::steady::{SteadyMethod, Theory, ValidityWarning};
use tyre::SidewallLaw;

pub use tyre::text::significant as num;

/// A value as a message quotes it: the library's message rule ([`tyre::fmt_num`]: at most six
/// significant digits, exponent form outside 1e-4..1e6, `NaN`, `inf`, `-inf` spelled out), so
/// that the command line's messages quote numbers as the library's do.
pub fn value(x: f64) -> String {
    tyre::fmt_num(x).to_string()
}

/// Significant digits of the tables of single values (`tyre coeffs`, `tyre steady`, the
/// report page).
pub const SIG: usize = 6;

/// Significant digits of the tables with many columns (`tyre characteristics`, `tyre
/// presets`, the summary of `tyre simulate`) and of the numbers in `tyre shape`'s lines.
pub const SIG_COLUMNS: usize = 5;

/// Significant digits of the numbers inside a validity warning.
pub const SIG_WARNING: usize = 4;

/// The name of a theory in the outputs (`"linear"`, `"finite"`; the JSON's `theory`).
pub fn theory_name(theory: Theory) -> &'static str {
    match theory {
        Theory::Linear => "linear",
        Theory::Finite => "finite",
    }
}

/// `theory: linear (exact, problem E); sidewall law: quadratic`: how a table's steady states
/// were computed, for its header line. (The linear theory uses only the second-order part of
/// the sidewall law, the same for every law.)
pub fn model_line(method: SteadyMethod, law: SidewallLaw) -> String {
    let how = match method {
        SteadyMethod::Exact => "exact, problem E",
        SteadyMethod::ClosedForm => "closed forms",
        SteadyMethod::Finite => "finite deformations, D6",
    };
    format!(
        "theory: {} ({how}); sidewall law: {}",
        theory_name(method.theory()),
        law.name()
    )
}

/// One line per validity warning, `quantity = value (limit …): message`.
pub fn warning_line(w: &ValidityWarning) -> String {
    format!("{}: {}", warning_short(w), w.message)
}

/// `quantity = value (limit …)`.
pub fn warning_short(w: &ValidityWarning) -> String {
    format!(
        "{} = {} (limit {})",
        w.quantity,
        num(w.value, SIG_WARNING),
        num(w.limit, SIG_WARNING)
    )
}

/// `re ± im i` with `sig` significant digits each.
pub fn complex(z: Complex64, sig: usize) -> String {
    let sign = if z.im < 0.0 { '−' } else { '+' };
    format!("{} {sign} {}i", num(z.re, sig), num(z.im.abs(), sig))
}

/// Display width of `s`: its characters, not counting combining marks (U+0300–U+036F).
fn width(s: &str) -> usize {
    s.chars()
        .filter(|c| !('\u{300}'..='\u{36f}').contains(c))
        .count()
}

/// A table of left-aligned text columns, printed with two spaces between columns and an
/// optional heading line.
#[derive(Debug, Default)]
pub struct Table {
    heading: Option<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// An empty table under `heading`.
    pub fn new(heading: impl Into<String>) -> Self {
        Self {
            heading: Some(heading.into()),
            rows: Vec::new(),
        }
    }

    /// Appends a row of cells.
    pub fn row<I, S>(&mut self, cells: I) -> &mut Self
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        self.rows.push(cells.into_iter().map(Into::into).collect());
        self
    }

    /// The table as text (each line indented by two spaces, trailing newline).
    pub fn render(&self) -> String {
        let columns = self.rows.iter().map(Vec::len).max().unwrap_or(0);
        let mut widths = vec![0; columns];
        for row in &self.rows {
            for (w, cell) in widths.iter_mut().zip(row) {
                *w = (*w).max(width(cell));
            }
        }
        let mut out = String::new();
        if let Some(h) = &self.heading {
            out.push_str(h);
            out.push('\n');
        }
        for row in &self.rows {
            let mut line = String::from(" ");
            for (i, cell) in row.iter().enumerate() {
                let pad = widths[i] - width(cell);
                let _ = write!(line, " {cell}{}", " ".repeat(pad));
                if i + 1 < row.len() {
                    line.push(' ');
                }
            }
            out.push_str(line.trim_end());
            out.push('\n');
        }
        out
    }
}

/// The extension of `path`, lower-cased (`None` when it has none or it is not UTF-8): how
/// `--out` chooses the output format.
pub fn lowercase_extension(path: &std::path::Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

/// A number for a CSV file: the shortest round-trip representation (`NaN`/`inf` as they are,
/// −0 as 0).
pub fn csv_number(x: f64) -> String {
    // `+ 0.0` turns −0 into 0.
    format!("{:?}", x + 0.0)
}

/// Quotes a CSV field when it needs it (RFC 4180).
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Escapes the five XML/HTML special characters (`'` as `&#39;`, valid in both): for text and
/// double-quoted attribute values of the report page and the ParaView collection.
pub fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields() {
        assert_eq!(csv_field("a; b"), "a; b");
        assert_eq!(csv_field("a, \"b\""), "\"a, \"\"b\"\"\"");
        assert_eq!(csv_number(1.0), "1.0");
        assert_eq!(csv_number(-0.25), "-0.25");
        assert_eq!(csv_number(-0.0), "0.0");
    }

    #[test]
    fn numbers() {
        assert_eq!(num(-1234.56789, 6), "-1234.57");
        assert_eq!(complex(Complex64::new(1.0, -2.0), 3), "1 − 2i");
        assert_eq!(complex(Complex64::new(-1.0, -0.0), 3), "-1 + 0i");
        assert_eq!(value(-1e-300), "-1e-300");
        assert_eq!(value(f64::NAN), "NaN");
        assert_eq!(value(f64::NEG_INFINITY), "-inf");
        assert_eq!(value(0.25), "0.25");
    }

    #[test]
    fn table_aligns_columns() {
        let mut t = Table::new("T");
        t.row(["a", "1", "m"]).row(["long name", "22", "N"]);
        assert_eq!(t.render(), "T\n  a          1   m\n  long name  22  N\n");
        let mut t = Table::new("T");
        t.row(["n̄", "1"]).row(["ab", "2"]);
        assert_eq!(t.render(), "T\n  n̄   1\n  ab  2\n");
    }
}
