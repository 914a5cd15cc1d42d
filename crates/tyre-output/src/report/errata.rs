//! The errata summary of the page: ids and one-line descriptions read from `docs/errata.md`
//! (embedded at build time, so the page is the same wherever the binary runs).

/// The errata table of the repository (docs/errata.md).
pub const ERRATA_MD: &str = include_str!("../../../../docs/errata.md");

/// Repository-relative path of the errata table (the page links to it).
pub const ERRATA_PATH: &str = "docs/errata.md";

/// Longest one-line description, characters.
const MAX_DESCRIPTION: usize = 150;

/// One erratum: id, place in the paper, and our reading (shortened, Markdown removed).
#[derive(Debug, Clone, PartialEq)]
pub struct Erratum {
    /// `E1.3` etc.
    pub id: String,
    /// Where in the paper.
    pub place: String,
    /// Our reading, on one line (at most `MAX_DESCRIPTION` characters).
    pub summary: String,
}

/// Removes Markdown emphasis and code marks.
fn plain(s: &str) -> String {
    s.replace(['`', '*'], "")
}

/// `s` cut to at most `n` characters (with `…` when cut).
fn shorten(s: &str, n: usize) -> String {
    if s.chars().count() <= n {
        return s.to_string();
    }
    let cut: String = s.chars().take(n - 1).collect();
    format!("{}…", cut.trim_end())
}

/// The errata of `markdown` (rows of its table whose id starts with `E`), in file order.
/// Cells are split at ` | `: pipes inside formulas (`|n0|`) have no spaces around them.
pub fn parse(markdown: &str) -> Vec<Erratum> {
    markdown
        .lines()
        .filter_map(|line| {
            let row = line.trim().strip_prefix("| ")?.strip_suffix(" |")?;
            let cells: Vec<&str> = row.split(" | ").collect();
            if cells.len() < 4 || !cells[0].starts_with('E') {
                return None;
            }
            Some(Erratum {
                id: cells[0].trim().to_string(),
                place: plain(cells[1].trim()),
                summary: shorten(&plain(cells[3].trim()), MAX_DESCRIPTION),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errata_of_the_repository() {
        let e = parse(ERRATA_MD);
        assert!(e.len() >= 30, "{}", e.len());
        let e13 = e.iter().find(|x| x.id == "E1.3").unwrap();
        assert_eq!(e13.place, "(1.12)");
        assert!(e13.summary.starts_with("z₁'' + z₁ = −K"), "{}", e13.summary);
        assert!(e13.summary.chars().count() <= MAX_DESCRIPTION);
        // E3.12's reading has `|n0|` inside a cell.
        let e312 = e.iter().find(|x| x.id == "E3.12").unwrap();
        assert_eq!(e312.place, "(3.11), α2 − α1");
        assert!(e.iter().all(|x| !x.summary.contains('`')));
    }
}
