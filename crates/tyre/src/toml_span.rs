//! Stage 1 of reading a TOML file, and where in it an error is, for the two file formats: tyre
//! files ([`crate::params`]) and scenario files ([`crate::dynamics::Scenario`]).
//!
//! [`parse`] deserialises the file and turns a serde error into a [`Stage1`] kind with its line;
//! each format maps the kinds to its own error enum, in its own words. [`Document`] gives the
//! lines of keys for the errors of stage 2, and [`Checker`] checks numbers there.

use std::marker::PhantomData;
use std::path::Path;

use serde::de::DeserializeOwned;

use crate::params::Location;

type Table<'a> = toml::de::DeTable<'a>;

/// A stage-1 error, without the file's name and wording.
#[derive(Debug)]
pub(crate) enum Stage1 {
    /// Not valid TOML, or a serde error of none of the other kinds.
    Syntax {
        /// What the parser said.
        message: String,
    },
    /// A key the format does not know.
    UnknownKey {
        /// Dotted key.
        key: String,
        /// The keys allowed there, as serde lists them (if it does).
        expected: Option<String>,
    },
    /// A required key is absent.
    MissingKey {
        /// Dotted key.
        key: String,
    },
    /// A value of the wrong type or shape.
    WrongType {
        /// Dotted key.
        key: String,
        /// What serde said.
        message: String,
    },
}

/// The parsed file, for the lines of its keys.
pub(crate) struct Document<'a> {
    text: &'a str,
    table: toml::Spanned<Table<'a>>,
}

/// Parses `text` and deserialises it into `T`: the value and the document, or the line (when
/// known) and kind of the first error. A serde message is a [`Stage1::WrongType`] when it starts
/// with one of `wrong_type` (e.g. `"invalid type"`), else a [`Stage1::Syntax`] error unless it
/// is about an unknown or missing key.
pub(crate) fn parse<'a, T: DeserializeOwned>(
    text: &'a str,
    wrong_type: &[&str],
) -> Result<(T, Document<'a>), (Option<usize>, Stage1)> {
    let table = Table::parse(text).map_err(|e| {
        let line = e.span().map(|s| line_of(text, s.start));
        let message = e.message().trim().to_string();
        (line, Stage1::Syntax { message })
    })?;
    let doc = Document { text, table };
    match toml::from_str(text) {
        Ok(value) => Ok((value, doc)),
        Err(e) => Err(doc.classify(&e, wrong_type)),
    }
}

impl Document<'_> {
    fn table(&self) -> &Table<'_> {
        self.table.get_ref()
    }

    /// Line and kind of a serde error of stage 1.
    fn classify(&self, err: &toml::de::Error, wrong_type: &[&str]) -> (Option<usize>, Stage1) {
        let message = err.message().trim().to_string();
        let span = err.span();
        let line = span.as_ref().map(|s| line_of(self.text, s.start));
        let mut path = Vec::new();
        if let Some(span) = &span {
            if span.end > span.start {
                locate(self.table(), span, &mut path);
            }
        }
        if message.starts_with("unknown field") {
            let expected = message.split_once("expected ").map(|(_, e)| e.to_string());
            let unknown = backticked(&message).unwrap_or("?");
            // `locate` ends at the unknown key itself, or at the table holding it.
            let key = if path.last().map(String::as_str) == Some(unknown) {
                join(&path, None)
            } else {
                join(&path, Some(unknown))
            };
            return (line, Stage1::UnknownKey { key, expected });
        }
        if message.starts_with("missing field") {
            // The line of the table that lacks it.
            let line = self.key_line_of(&path.iter().map(String::as_str).collect::<Vec<_>>());
            let key = join(&path, backticked(&message));
            return (line, Stage1::MissingKey { key });
        }
        if wrong_type.iter().any(|p| message.starts_with(p)) {
            let key = join(&path, None);
            return (line, Stage1::WrongType { key, message });
        }
        (line, Stage1::Syntax { message })
    }

    fn key_line_of(&self, path: &[&str]) -> Option<usize> {
        key_span(self.table(), path).map(|s| line_of(self.text, s.start))
    }

    /// The segments of dotted `key`, without the `[i]` of a list entry (which has no key of
    /// its own): `rig.load.table[2].value` is `rig`, `load`, `table`, `value`.
    fn segments(key: &str) -> Vec<&str> {
        key.split('.')
            .map(|s| s.find('[').map_or(s, |i| &s[..i]))
            .collect()
    }

    /// Line of the key at dotted `key` (list indices dropped), if present.
    pub(crate) fn key_line(&self, key: &str) -> Option<usize> {
        self.key_line_of(&Self::segments(key))
    }

    /// Line of the deepest existing key on the path of dotted `key` (list indices dropped):
    /// `rig.load.table[2].value` is on the line of `rig.load.table`.
    pub(crate) fn nearest_key_line(&self, key: &str) -> Option<usize> {
        let path = Self::segments(key);
        (1..=path.len())
            .rev()
            .find_map(|k| self.key_line_of(&path[..k]))
    }
}

/// The default name of a file: the stem of `origin`, else `origin` itself.
pub(crate) fn default_name(origin: &str) -> String {
    Path::new(origin)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| origin.to_string())
}

/// An error enum of a file format, with its variant for a number outside its valid range.
pub(crate) trait OutOfRange {
    /// How the variant holds the valid range.
    type Range;
    /// The error of `value` (in `unit`) at `key`, valid in `range`.
    fn out_of_range(
        location: Location,
        key: &str,
        value: f64,
        unit: &'static str,
        range: Self::Range,
    ) -> Self;
}

/// Checks the values of stage 2, with errors `E` located at their keys.
pub(crate) struct Checker<'a, E> {
    /// The file (or API call) the values came from.
    pub(crate) origin: &'a str,
    /// The line of a dotted key.
    pub(crate) line: &'a dyn Fn(&str) -> Option<usize>,
    error: PhantomData<E>,
}

impl<'a, E: OutOfRange> Checker<'a, E> {
    /// A checker for the file `origin` whose keys are on the lines `line` gives.
    pub(crate) fn new(origin: &'a str, line: &'a dyn Fn(&str) -> Option<usize>) -> Self {
        Checker {
            origin,
            line,
            error: PhantomData,
        }
    }

    /// File and line of `key`.
    pub(crate) fn location(&self, key: &str) -> Location {
        Location {
            origin: self.origin.to_string(),
            line: (self.line)(key),
        }
    }

    /// The out-of-range error of `value` at `key`.
    pub(crate) fn out_of_range(
        &self,
        key: &str,
        value: f64,
        unit: &'static str,
        range: impl Into<E::Range>,
    ) -> E {
        E::out_of_range(self.location(key), key, value, unit, range.into())
    }

    /// `value` if it is finite and `ok`, else its out-of-range error.
    pub(crate) fn check(
        &self,
        key: &str,
        value: f64,
        unit: &'static str,
        range: impl Into<E::Range>,
        ok: impl Fn(f64) -> bool,
    ) -> Result<f64, E> {
        if value.is_finite() && ok(value) {
            Ok(value)
        } else {
            Err(self.out_of_range(key, value, unit, range))
        }
    }
}

/// 1-based line of byte offset `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&c| c == b'\n')
        .count()
        + 1
}

/// Pushes onto `path` the dotted path of the deepest key whose key or value span contains
/// `span` (a `[table]` header's value span is the header only, so tables are searched whether or
/// not they contain it). Returns whether a key was found.
fn locate(table: &Table<'_>, span: &std::ops::Range<usize>, path: &mut Vec<String>) -> bool {
    let contains = |s: std::ops::Range<usize>| s.start <= span.start && span.end <= s.end;
    for (key, value) in table {
        let here = contains(key.span()) || contains(value.span());
        path.push(key.get_ref().to_string());
        let deeper = match value.get_ref() {
            toml::de::DeValue::Table(inner) => locate(inner, span, path),
            _ => false,
        };
        if here || deeper {
            return true;
        }
        path.pop();
    }
    false
}

/// Span of the key at dotted `path`, if present.
fn key_span(table: &Table<'_>, path: &[&str]) -> Option<std::ops::Range<usize>> {
    let (first, rest) = path.split_first()?;
    let (key, value) = table.iter().find(|(k, _)| k.get_ref() == first)?;
    if rest.is_empty() {
        return Some(key.span());
    }
    match value.get_ref() {
        toml::de::DeValue::Table(inner) => key_span(inner, rest),
        _ => None,
    }
}

/// The name inside the first pair of backticks of a serde message.
fn backticked(message: &str) -> Option<&str> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(&message[start..start + len])
}

/// `path` and an optional `leaf` joined with dots.
fn join(path: &[String], leaf: Option<&str>) -> String {
    let mut parts: Vec<&str> = path.iter().map(String::as_str).collect();
    parts.extend(leaf);
    parts.join(".")
}
