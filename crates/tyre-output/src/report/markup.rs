//! The inline markup of the Markdown tables in `docs/` (code spans, emphasis, links) and the
//! TeX-like formula markup inside them (`^{1/2}`, `_{j1}`, `\dot v`, `\frac{a}{b}`, Greek
//! commands) as HTML: superscripts and subscripts as `<sup>`/`<sub>`, accents as Unicode
//! combining marks, fractions as `a/b`, commands as Unicode symbols. No script is needed to
//! read the result, and no backslash command is left in it.

use crate::text::esc;

/// Combining marks of the accent commands (`\dot v` → `v̇`).
const ACCENTS: [(&str, char); 7] = [
    ("dot", '\u{307}'),
    ("ddot", '\u{308}'),
    ("bar", '\u{304}'),
    ("overline", '\u{305}'),
    ("hat", '\u{302}'),
    ("tilde", '\u{303}'),
    ("vec", '\u{20d7}'),
];

/// Symbols of the other commands.
const SYMBOLS: [(&str, &str); 60] = [
    ("alpha", "α"),
    ("beta", "β"),
    ("gamma", "γ"),
    ("delta", "δ"),
    ("epsilon", "ε"),
    ("varepsilon", "ε"),
    ("zeta", "ζ"),
    ("eta", "η"),
    ("theta", "θ"),
    ("vartheta", "ϑ"),
    ("iota", "ι"),
    ("kappa", "κ"),
    ("lambda", "λ"),
    ("mu", "μ"),
    ("nu", "ν"),
    ("xi", "ξ"),
    ("pi", "π"),
    ("rho", "ρ"),
    ("sigma", "σ"),
    ("tau", "τ"),
    ("upsilon", "υ"),
    ("phi", "φ"),
    ("varphi", "φ"),
    ("chi", "χ"),
    ("psi", "ψ"),
    ("omega", "ω"),
    ("Gamma", "Γ"),
    ("Delta", "Δ"),
    ("Theta", "Θ"),
    ("Lambda", "Λ"),
    ("Xi", "Ξ"),
    ("Pi", "Π"),
    ("Sigma", "Σ"),
    ("Phi", "Φ"),
    ("Psi", "Ψ"),
    ("Omega", "Ω"),
    ("nabla", "∇"),
    ("partial", "∂"),
    ("infty", "∞"),
    ("int", "∫"),
    ("oint", "∮"),
    ("sum", "Σ"),
    ("prod", "Π"),
    ("cdot", "·"),
    ("times", "×"),
    ("pm", "±"),
    ("mp", "∓"),
    ("le", "≤"),
    ("leq", "≤"),
    ("ge", "≥"),
    ("geq", "≥"),
    ("ne", "≠"),
    ("neq", "≠"),
    ("approx", "≈"),
    ("sim", "∼"),
    ("to", "→"),
    ("rightarrow", "→"),
    ("parallel", "∥"),
    ("ll", "≪"),
    ("gg", "≫"),
];

/// Reads the formula markup of `s` from character `i` on.
struct Formula<'a> {
    s: &'a [char],
    i: usize,
}

impl Formula<'_> {
    fn peek(&self) -> Option<char> {
        self.s.get(self.i).copied()
    }

    /// The content of the `{…}` group at `self.i` (braces balanced), or `None` when there is none.
    fn group(&mut self) -> Option<String> {
        if self.peek() != Some('{') {
            return None;
        }
        let mut depth = 0;
        for j in self.i..self.s.len() {
            match self.s[j] {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        let inner: String = self.s[self.i + 1..j].iter().collect();
                        self.i = j + 1;
                        return Some(inner);
                    }
                }
                _ => {}
            }
        }
        None
    }

    /// The argument of a command: a group, else the next non-blank character.
    fn argument(&mut self) -> String {
        if let Some(g) = self.group() {
            return g;
        }
        while self.peek() == Some(' ') {
            self.i += 1;
        }
        match self.peek() {
            Some(c) => {
                self.i += 1;
                c.to_string()
            }
            None => String::new(),
        }
    }

    /// The HTML of the rest of the formula.
    fn html(&mut self) -> String {
        let mut out = String::new();
        while let Some(c) = self.peek() {
            self.i += 1;
            match c {
                '\\' => out.push_str(&self.command()),
                '^' | '_' => {
                    let tag = if c == '^' { "sup" } else { "sub" };
                    let body = if let Some(g) = self.group() {
                        formula(&g)
                    } else if c == '^' {
                        // One character (with its sign): `e^x`, `(−1)^sα`, `x^−1`.
                        let mut t = String::new();
                        if let Some(sign) = self.peek().filter(|s| *s == '−' || *s == '-') {
                            t.push(sign);
                            self.i += 1;
                        }
                        if let Some(x) = self.peek().filter(|x| !x.is_whitespace()) {
                            t.push(x);
                            self.i += 1;
                        }
                        esc(&t)
                    } else {
                        // A run of letters and digits: `G_ik`, `W_k1`, `C_Fφ`.
                        let start = self.i;
                        while self.peek().is_some_and(char::is_alphanumeric) {
                            self.i += 1;
                        }
                        esc(&self.s[start..self.i].iter().collect::<String>())
                    };
                    if body.is_empty() {
                        out.push(c);
                    } else {
                        out.push_str(&format!("<{tag}>{body}</{tag}>"));
                    }
                }
                _ => out.push_str(&esc(&c.to_string())),
            }
        }
        out
    }

    /// The HTML of the command after a backslash.
    fn command(&mut self) -> String {
        let start = self.i;
        while self.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
            self.i += 1;
        }
        let name: String = self.s[start..self.i].iter().collect();
        if name.is_empty() {
            // `\,` `\;` `\ ` are spaces, `\{` `\}` braces, `\\` a line break (a space here).
            return match self.peek() {
                Some(c) => {
                    self.i += 1;
                    match c {
                        '{' | '}' | '|' => c.to_string(),
                        '!' => String::new(),
                        _ => " ".into(),
                    }
                }
                None => String::new(),
            };
        }
        if let Some((_, mark)) = ACCENTS.iter().find(|(n, _)| *n == name) {
            let mut arg = formula(&self.argument());
            arg.push(*mark);
            return arg;
        }
        match name.as_str() {
            "frac" | "dfrac" | "tfrac" => {
                let (a, b) = (self.argument(), self.argument());
                format!("{}/{}", bracketed(&a), bracketed(&b))
            }
            "sqrt" => format!("√{}", bracketed(&self.argument())),
            "left" | "right" | "mathrm" | "mathbf" | "mathit" | "text" | "operatorname" => {
                String::new()
            }
            _ => match SYMBOLS.iter().find(|(n, _)| *n == name) {
                Some((_, sym)) => (*sym).to_string(),
                // Function names (`\sin`, `\exp`, `\th`) and anything unknown: the name.
                None => esc(&name),
            },
        }
    }
}

/// The HTML of `s` as a formula, in parentheses unless it is a single term (`a`, `12`, `x₁`).
fn bracketed(s: &str) -> String {
    let simple = s.chars().all(|c| c.is_alphanumeric() || c == '\\');
    if simple {
        formula(s)
    } else {
        format!("({})", formula(s))
    }
}

/// The HTML of a formula in the TeX-like markup (see the module documentation).
pub fn formula(s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    Formula { s: &chars, i: 0 }.html()
}

/// Whether a code span is an identifier or a path (`tests/x.rs`, `snake_case_name`), shown as
/// code, rather than a formula.
fn is_literal_code(s: &str) -> bool {
    !s.chars().any(char::is_whitespace)
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "_./-".contains(c))
        && (s.contains('/') || s.matches('_').count() >= 2)
}

/// The HTML of one line of Markdown: code spans (formulas in `<code class="math">`,
/// identifiers and paths in `<code>`), `**bold**`, `*italic*`, `[text](target)` links (a
/// relative target is given to `link`, which returns the URL to use), and the formula markup of
/// the text.
pub fn inline(s: &str, link: &dyn Fn(&str) -> String) -> String {
    let mut out = String::new();
    for (k, part) in s.split('`').enumerate() {
        if k % 2 == 1 {
            if is_literal_code(part) {
                out.push_str(&format!("<code>{}</code>", esc(part)));
            } else {
                out.push_str(&format!("<code class=\"math\">{}</code>", formula(part)));
            }
        } else {
            text(part, link, &mut out);
        }
    }
    out
}

/// Text outside code spans: emphasis, links and formula markup.
fn text(s: &str, link: &dyn Fn(&str) -> String, out: &mut String) {
    let (mut bold, mut italic) = (false, false);
    let mut rest = s;
    while !rest.is_empty() {
        // The next emphasis mark or link.
        let next = rest.find(['*', '[']).unwrap_or(rest.len());
        out.push_str(&formula(&rest[..next]));
        rest = &rest[next..];
        if let Some(r) = rest.strip_prefix("**") {
            out.push_str(if bold { "</b>" } else { "<b>" });
            bold = !bold;
            rest = r;
        } else if let Some(r) = rest.strip_prefix('*') {
            out.push_str(if italic { "</i>" } else { "<i>" });
            italic = !italic;
            rest = r;
        } else if let Some(r) = rest.strip_prefix('[') {
            let target = r.find("](").and_then(|t| {
                let close = r[t + 2..].find(')')?;
                Some((&r[..t], &r[t + 2..t + 2 + close], t + 3 + close))
            });
            match target {
                Some((label, href, used)) => {
                    let href = if href.contains("://") || href.starts_with('#') {
                        href.to_string()
                    } else {
                        link(href)
                    };
                    out.push_str(&format!(
                        "<a href=\"{}\">{}</a>",
                        esc(&href),
                        formula(label)
                    ));
                    rest = &r[used..];
                }
                None => {
                    out.push('[');
                    rest = r;
                }
            }
        }
    }
    if italic {
        out.push_str("</i>");
    }
    if bold {
        out.push_str("</b>");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn no_link(_: &str) -> String {
        unreachable!()
    }

    #[test]
    fn formulas_become_sup_sub_and_unicode() {
        assert_eq!(formula("x^{1/2}"), "x<sup>1/2</sup>");
        assert_eq!(formula("G_{j1}e^{−γπ}"), "G<sub>j1</sub>e<sup>−γπ</sup>");
        assert_eq!(formula("(−1)^sα_s"), "(−1)<sup>s</sup>α<sub>s</sub>");
        assert_eq!(formula("G_ik = D_i"), "G<sub>ik</sub> = D<sub>i</sub>");
        assert_eq!(formula("∇_{\\dot v} T"), "∇<sub>v\u{307}</sub> T");
        assert_eq!(formula("\\frac{a}{b} + \\frac{1}{x+y}"), "a/b + 1/(x+y)");
        assert_eq!(formula("\\alpha \\le \\sqrt{2}"), "α ≤ √2");
        assert_eq!(formula("\\th x < 1"), "th x &lt; 1");
        assert_eq!(formula("a_ + b^"), "a_ + b^");
    }

    #[test]
    fn code_spans_emphasis_and_links() {
        let link = |t: &str| format!("https://host/docs/{t}");
        assert_eq!(
            inline("*translation*: see `tests/a_b.rs` and `z_i`", &link),
            "<i>translation</i>: see <code>tests/a_b.rs</code> and \
             <code class=\"math\">z<sub>i</sub></code>"
        );
        assert_eq!(
            inline("**f is odd**; [stability.md](stability.md)", &link),
            "<b>f is odd</b>; <a href=\"https://host/docs/stability.md\">stability.md</a>"
        );
        assert_eq!(
            inline("[a](https://x.org/y) [not a link", &no_link),
            "<a href=\"https://x.org/y\">a</a> [not a link"
        );
    }
}
