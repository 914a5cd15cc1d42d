//! The errata of the page: every row of the table of `docs/errata.md` (embedded at build time,
//! so the page is the same wherever the binary runs), whole, with its Markdown and formula
//! markup turned into HTML by [`super::markup`].

/// The errata table of the repository (docs/errata.md).
pub const ERRATA_MD: &str = include_str!("../../../../docs/errata.md");

/// Repository-relative path of the errata table.
pub const ERRATA_PATH: &str = "docs/errata.md";

/// One erratum: the cells of its row of the table, as Markdown.
#[derive(Debug, Clone, PartialEq)]
pub struct Erratum {
    /// `E1.3` etc.
    pub id: String,
    /// Where in the paper.
    pub place: String,
    /// What is printed.
    pub printed: String,
    /// Our reading.
    pub reading: String,
    /// How it was verified.
    pub verified: String,
}

/// The errata of `markdown` (rows of its table whose id starts with `E`), in file order.
/// Cells are split at ` | `: pipes inside formulas (`|n0|`) have no spaces around them.
pub fn parse(markdown: &str) -> Vec<Erratum> {
    markdown
        .lines()
        .filter_map(|line| {
            let row = line.trim().strip_prefix("| ")?.strip_suffix(" |")?;
            let cells: Vec<&str> = row.split(" | ").map(str::trim).collect();
            if cells.len() != 5 || !cells[0].starts_with('E') {
                return None;
            }
            Some(Erratum {
                id: cells[0].to_string(),
                place: cells[1].to_string(),
                printed: cells[2].to_string(),
                reading: cells[3].to_string(),
                verified: cells[4].to_string(),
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
        assert!(
            e13.reading.starts_with("`z₁'' + z₁ = −K"),
            "{}",
            e13.reading
        );
        assert!(e13.verified.ends_with("to ≤ 1e-8"), "{}", e13.verified);
        // E3.12's reading has `|n0|` inside a cell.
        let e312 = e.iter().find(|x| x.id == "E3.12").unwrap();
        assert_eq!(e312.place, "(3.11), α2 − α1");
        assert!(
            e312.reading.contains("`(n1+n12)d2/|n0|`"),
            "{}",
            e312.reading
        );
    }
}
