//! TOML files: what the two file formats, tyre files ([`crate::params`]) and scenario files
//! ([`crate::dynamics::Scenario`]), have in common. Reading, stage 1 ([`parse`]: the text
//! deserialised, a serde error turned into a [`TomlFileError`] at its line), the lines of keys
//! for the errors of stage 2 ([`Document`]), and the checks of numbers there ([`Checker`]).
//!
//! [`TomlFileError`] holds the errors every TOML file can have; each format wraps it with
//! `#[from]` in its own error enum ([`crate::TyreFileError`], [`crate::dynamics::ScenarioError`]),
//! next to the errors only that format has.

use std::fmt;
use std::marker::PhantomData;
use std::path::Path;

use serde::de::DeserializeOwned;

use crate::text::fmt_num;

type Table<'a> = toml::de::DeTable<'a>;

/// Where in a tyre or scenario file something went wrong: the file (or preset, built-in, or
/// API call) and, when known, the 1-based line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The file path, `presets/NAME.toml`, `scenarios/NAME.toml` or `Tyre::new(NAME)`.
    pub origin: String,
    /// 1-based line in the file, when known.
    pub line: Option<usize>,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}", self.origin),
            None => write!(f, "{}", self.origin),
        }
    }
}

/// Which file format a [`TomlFileError`] is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum FileKind {
    /// A tyre file ([`crate::params`]).
    Tyre,
    /// A scenario file ([`crate::dynamics::Scenario`]).
    Scenario,
}

impl FileKind {
    /// How a number outside its range is said in this format's messages (the two formats'
    /// wordings predate the shared type and are kept).
    fn out_of_range(self) -> &'static str {
        match self {
            FileKind::Tyre => "is not valid",
            FileKind::Scenario => "is out of range",
        }
    }

    /// Where the valid keys are documented, for an unknown key without a list of them.
    fn format(self) -> &'static str {
        match self {
            FileKind::Tyre => "see the tyre-file format",
            FileKind::Scenario => "see the scenario format",
        }
    }
}

impl fmt::Display for FileKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            FileKind::Tyre => "tyre",
            FileKind::Scenario => "scenario",
        })
    }
}

/// Why a TOML file was rejected, for the reasons every file format shares.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TomlFileError {
    /// The file could not be read.
    #[error("{origin}: cannot read {kind} file: {source}")]
    Io {
        /// The path as given.
        origin: String,
        /// The format the file was read as.
        kind: FileKind,
        /// The underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The text is not valid TOML (including a key given twice).
    #[error("{location}: TOML syntax error: {message}")]
    Syntax {
        /// File and line.
        location: Location,
        /// What the TOML parser said.
        message: String,
    },
    /// A key the format does not know.
    #[error("{location}: unknown key `{key}`; valid keys here: {expected}")]
    UnknownKey {
        /// File and line.
        location: Location,
        /// Dotted key path, e.g. `geometry.radius`.
        key: String,
        /// The keys allowed at that place.
        expected: String,
    },
    /// A required key (or table) is absent.
    #[error("{location}: missing key `{key}`: expected {expected}")]
    MissingKey {
        /// File (and the line of the enclosing table, when known).
        location: Location,
        /// Dotted key path, e.g. `geometry.b`.
        key: String,
        /// What should be there, with unit and valid range.
        expected: String,
    },
    /// A key has a value of the wrong TOML type or shape.
    #[error("{location}: `{key}` has the wrong type: {message}; expected {expected}")]
    WrongType {
        /// File and line.
        location: Location,
        /// Dotted key path.
        key: String,
        /// What the deserializer said (includes the value found).
        message: String,
        /// What should be there, with unit and valid range.
        expected: String,
    },
    /// A numeric value outside its valid range (including NaN and ±inf).
    #[error("{location}: `{key}` = {value}{} {}: valid range is {range}", spaced(.unit), .kind.out_of_range(), value = fmt_num(.value))]
    OutOfRange {
        /// File and line.
        location: Location,
        /// The format.
        kind: FileKind,
        /// Dotted key path (with the breakpoint, e.g. `rig.load.table[2].value`).
        key: String,
        /// The value given.
        value: f64,
        /// Its unit as written in the file (empty for a number without one).
        unit: &'static str,
        /// The valid range, e.g. `0 < psi0_deg < 180 degrees`.
        range: String,
    },
}

/// ` unit`, or nothing for a dimensionless number.
pub(crate) fn spaced(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

/// What stage 1 needs to know of a file format.
pub(crate) struct Format {
    /// The format.
    pub(crate) kind: FileKind,
    /// Serde messages of a value of the wrong type (e.g. `"invalid type"`); the rest, but
    /// unknown and missing keys, are reported as syntax errors.
    pub(crate) wrong_type: &'static [&'static str],
    /// What each dotted key holds, for the messages of missing keys and wrong types.
    pub(crate) expectation: fn(&str) -> &'static str,
}

/// The text of the file at `path`, read as a file of `kind`.
pub(crate) fn read(path: &Path, kind: FileKind) -> Result<String, TomlFileError> {
    std::fs::read_to_string(path).map_err(|source| TomlFileError::Io {
        origin: path.display().to_string(),
        kind,
        source,
    })
}

/// A stage-1 error, without the file's name and wording.
#[derive(Debug)]
enum Stage1 {
    /// Not valid TOML, or a serde error of none of the other kinds: what the parser said.
    Syntax { message: String },
    /// A key the format does not know (dotted), and the keys allowed there if serde lists
    /// them.
    UnknownKey {
        key: String,
        expected: Option<String>,
    },
    /// A required key (dotted) is absent.
    MissingKey { key: String },
    /// A value of the wrong type or shape at the dotted key, and what serde said.
    WrongType { key: String, message: String },
}

/// The parsed file, for the lines of its keys.
pub(crate) struct Document<'a> {
    text: &'a str,
    table: toml::Spanned<Table<'a>>,
}

/// Parses `text` (the file `origin`, of `format`) and deserialises it into `T`: the value and
/// the document, or the first error at its line (when known). A serde message is a
/// [`TomlFileError::WrongType`] when it starts with one of `format.wrong_type`, else a
/// [`TomlFileError::Syntax`] error unless it is about an unknown or missing key.
pub(crate) fn parse<'a, T: DeserializeOwned>(
    text: &'a str,
    origin: &str,
    format: &Format,
) -> Result<(T, Document<'a>), TomlFileError> {
    let table = Table::parse(text).map_err(|e| {
        let line = e.span().map(|s| line_of(text, s.start));
        let message = syntax_message(text, &e);
        stage1_error(origin, format, line, Stage1::Syntax { message })
    })?;
    let doc = Document { text, table };
    match toml::from_str(text) {
        Ok(value) => Ok((value, doc)),
        Err(e) => {
            let (line, kind) = doc.classify(&e, format.wrong_type);
            Err(stage1_error(origin, format, line, kind))
        }
    }
}

/// What the TOML parser said about `text`, with the key named when it is given twice (the
/// parser's message does not name it; its span is the key as written).
fn syntax_message(text: &str, e: &toml::de::Error) -> String {
    let message = e.message().trim();
    let Some(span) = e.span() else {
        return message.to_string();
    };
    let key = text.get(span.clone()).map(str::trim).unwrap_or("");
    if message == "duplicate key" && !key.is_empty() {
        return format!("duplicate key `{key}` (a key may be defined only once in a table)");
    }
    match value_key(text, span.start) {
        Some(key) => format!("{message} in the value of `{key}`"),
        None => message.to_string(),
    }
}

/// The key whose value holds byte offset `offset` of `text`: the last `key =` before it on its
/// line (inside an inline table, the innermost one).
fn value_key(text: &str, offset: usize) -> Option<&str> {
    let offset = offset.min(text.len());
    let line_start = text.get(..offset)?.rfind('\n').map_or(0, |i| i + 1);
    let before = text.get(line_start..offset)?;
    let eq = before.rfind('=')?;
    let key = before[..eq].rsplit(['{', ',']).next()?.trim();
    let plain = |c: char| c.is_alphanumeric() || matches!(c, '_' | '-' | '.' | '"' | '\'');
    (!key.is_empty() && key.chars().all(plain)).then_some(key)
}

/// `message` with each backticked number (serde writes a float of the wrong type in positional
/// notation, 300 digits for `1e300`) written by [`fmt_num`] when that is shorter.
fn short_numbers(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    for (i, part) in message.split('`').enumerate() {
        if i > 0 {
            out.push('`');
        }
        let short = match part.parse::<f64>() {
            Ok(x) if i % 2 == 1 => fmt_num(x).to_string(),
            _ => part.to_string(),
        };
        out.push_str(if short.len() < part.len() {
            &short
        } else {
            part
        });
    }
    out
}

/// A stage-1 error of the file `origin` as a [`TomlFileError`], in the words of `format`.
fn stage1_error(origin: &str, format: &Format, line: Option<usize>, kind: Stage1) -> TomlFileError {
    let location = Location {
        origin: origin.to_string(),
        line,
    };
    match kind {
        Stage1::UnknownKey { key, expected } => TomlFileError::UnknownKey {
            location,
            key,
            expected: expected.unwrap_or_else(|| format.kind.format().into()),
        },
        Stage1::MissingKey { key } => TomlFileError::MissingKey {
            location,
            expected: (format.expectation)(&key).to_string(),
            key,
        },
        Stage1::WrongType { key, message } => TomlFileError::WrongType {
            location,
            expected: (format.expectation)(&key).to_string(),
            key,
            message,
        },
        Stage1::Syntax { message } => TomlFileError::Syntax { location, message },
    }
}

impl Document<'_> {
    fn table(&self) -> &Table<'_> {
        self.table.get_ref()
    }

    /// Line and kind of a serde error of stage 1.
    fn classify(&self, err: &toml::de::Error, wrong_type: &[&str]) -> (Option<usize>, Stage1) {
        let message = short_numbers(err.message().trim());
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
        let key = match path.is_empty() {
            false => Some(join(&path, None)),
            true => span
                .and_then(|s| value_key(self.text, s.start))
                .map(str::to_string),
        };
        let message = match key {
            Some(key) => format!("{message} in the value of `{key}`"),
            None => message,
        };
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

/// Checks the values of stage 2, with errors `E` (a format's error enum, which wraps
/// [`TomlFileError`]) located at their keys.
pub(crate) struct Checker<'a, E> {
    /// The file (or API call) the values came from.
    pub(crate) origin: &'a str,
    /// The line of a dotted key.
    pub(crate) line: &'a dyn Fn(&str) -> Option<usize>,
    kind: FileKind,
    error: PhantomData<E>,
}

impl<'a, E: From<TomlFileError>> Checker<'a, E> {
    /// A checker for the file `origin` of `kind` whose keys are on the lines `line` gives.
    pub(crate) fn new(
        origin: &'a str,
        kind: FileKind,
        line: &'a dyn Fn(&str) -> Option<usize>,
    ) -> Self {
        Checker {
            origin,
            line,
            kind,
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
        range: impl Into<String>,
    ) -> E {
        TomlFileError::OutOfRange {
            location: self.location(key),
            kind: self.kind,
            key: key.to_string(),
            value,
            unit,
            range: range.into(),
        }
        .into()
    }

    /// `value` if it is finite and `ok`, else its out-of-range error.
    pub(crate) fn check(
        &self,
        key: &str,
        value: f64,
        unit: &'static str,
        range: impl Into<String>,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{Scenario, ScenarioError};
    use crate::{Tyre, TyreFileError};

    #[test]
    fn a_syntax_error_in_a_value_names_its_key() {
        let text = "duration = 1\n[rig]\nspeed = 2\nload = 1e400\n";
        let e = Scenario::from_toml_str(text, "s.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("s.toml:4: TOML syntax error") && e.contains("in the value of `rig.load`"),
            "{e}"
        );
        let text = "duration = 1\n[rig]\nspeed = 2\nload = { table = [[0, 1e400]] }\n";
        let e = Scenario::from_toml_str(text, "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("in the value of `rig.load"), "{e}");
    }

    #[test]
    fn a_number_of_the_wrong_type_is_short() {
        let text = "duration = 1\n[numerics]\nnodes = 1e300\n[rig]\nspeed = 2\nload = 300\n";
        let e = Scenario::from_toml_str(text, "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("floating point `1e300`"), "{e}");
        assert_eq!(
            short_numbers("found `0.5` and `true`"),
            "found `0.5` and `true`"
        );
    }

    #[test]
    fn a_duplicate_key_is_named() {
        let p = crate::PRESETS[0].toml;
        let text = p.replacen("[mass]\n", "[mass]\nwheel_mass = 1.0\n", 1);
        let e = Tyre::from_toml_str(&text, "t.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("duplicate key `wheel_mass`"), "{e}");
        let text = format!("{p}\n[geometry]\na = 1\n");
        let e = Tyre::from_toml_str(&text, "t.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("duplicate key `geometry`"), "{e}");
        let text = "duration = 1\nduration = 2\n[rig]\nspeed = 2\nload = 300\n";
        let e = Scenario::from_toml_str(text, "s.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("s.toml:2: TOML syntax error: duplicate key `duration`"),
            "{e}"
        );
    }

    #[test]
    fn tyre_and_scenario_files_share_their_errors() {
        let p = Tyre::preset("passenger").unwrap();
        let e = Tyre::new("t", *p.geometry(), f64::NAN, *p.mass()).unwrap_err();
        assert!(matches!(
            e,
            TyreFileError::File(TomlFileError::OutOfRange {
                kind: FileKind::Tyre,
                ..
            })
        ));
        let text = "duration = -1\n[rig]\nspeed = 2\nload = 300\n";
        let e = Scenario::from_toml_str(text, "s.toml").unwrap_err();
        assert!(matches!(
            e,
            ScenarioError::File(TomlFileError::OutOfRange {
                kind: FileKind::Scenario,
                ..
            })
        ));
        // The wrapper is transparent: the I/O error stays the source.
        let e = Scenario::from_path(Path::new("/nonexistent/s.toml")).unwrap_err();
        assert!(matches!(&e, ScenarioError::File(TomlFileError::Io { .. })));
        let source = std::error::Error::source(&e).expect("a source");
        assert!(source.downcast_ref::<std::io::Error>().is_some());
    }
}
