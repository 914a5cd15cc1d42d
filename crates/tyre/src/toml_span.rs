//! Where in a TOML file a deserialisation error is: the line of a byte offset and the dotted key
//! of a span, for the error messages of tyre files ([`crate::params`]) and scenario files
//! ([`crate::dynamics::Scenario`]).

/// 1-based line of byte offset `offset` in `text`.
pub(crate) fn line_of(text: &str, offset: usize) -> usize {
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
pub(crate) fn locate(
    table: &toml::de::DeTable<'_>,
    span: &std::ops::Range<usize>,
    path: &mut Vec<String>,
) -> bool {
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
pub(crate) fn key_span(
    table: &toml::de::DeTable<'_>,
    path: &[&str],
) -> Option<std::ops::Range<usize>> {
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
pub(crate) fn backticked(message: &str) -> Option<&str> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(&message[start..start + len])
}

/// `path` and an optional `leaf` joined with dots.
pub(crate) fn join(path: &[String], leaf: Option<&str>) -> String {
    let mut parts: Vec<&str> = path.iter().map(String::as_str).collect();
    parts.extend(leaf);
    parts.join(".")
}
