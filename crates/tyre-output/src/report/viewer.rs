//! The vendored 3D viewer (three.js, `assets/viewer/`, MIT licence) and the page's own viewer
//! code (`viewer.js`), inlined into the report.
//!
//! A `file://` page cannot fetch modules, and modules inlined into it cannot import each other
//! by relative path. So each vendored module is put into the page as the text of a
//! `<script type="text/x-vendored-module" data-specifier="…">` (which the browser does not run),
//! and the page's bootstrap (`bootstrap.js`, a classic script) makes a blob URL of each, an
//! import map from the specifiers to those URLs, and then starts `viewer.js` as a module. The
//! only change to the vendored files is that their relative imports become those specifiers.

/// Version of the vendored three.js (npm package `three`).
pub const THREE_VERSION: &str = "0.184.0";

/// Licence of the vendored three.js.
pub const THREE_LICENSE: &str = include_str!("../../assets/viewer/three-0.184.0/LICENSE");

/// One vendored module: its import-map specifier, its source, and the relative imports to
/// rewrite to specifiers (`from`, `to`).
struct Vendored {
    specifier: &'static str,
    source: &'static str,
    rewrites: &'static [(&'static str, &'static str)],
}

const VENDORED: [Vendored; 6] = [
    Vendored {
        specifier: "three/core",
        source: include_str!("../../assets/viewer/three-0.184.0/build/three.core.min.js"),
        rewrites: &[],
    },
    Vendored {
        specifier: "three",
        source: include_str!("../../assets/viewer/three-0.184.0/build/three.module.min.js"),
        rewrites: &[("\"./three.core.min.js\"", "\"three/core\"")],
    },
    Vendored {
        specifier: "three/addons/utils/BufferGeometryUtils.js",
        source: include_str!(
            "../../assets/viewer/three-0.184.0/examples/jsm/utils/BufferGeometryUtils.js"
        ),
        rewrites: &[],
    },
    Vendored {
        specifier: "three/addons/utils/SkeletonUtils.js",
        source: include_str!(
            "../../assets/viewer/three-0.184.0/examples/jsm/utils/SkeletonUtils.js"
        ),
        rewrites: &[],
    },
    Vendored {
        specifier: "three/addons/loaders/GLTFLoader.js",
        source: include_str!(
            "../../assets/viewer/three-0.184.0/examples/jsm/loaders/GLTFLoader.js"
        ),
        rewrites: &[
            (
                "'../utils/BufferGeometryUtils.js'",
                "'three/addons/utils/BufferGeometryUtils.js'",
            ),
            (
                "'../utils/SkeletonUtils.js'",
                "'three/addons/utils/SkeletonUtils.js'",
            ),
        ],
    },
    Vendored {
        specifier: "three/addons/controls/OrbitControls.js",
        source: include_str!(
            "../../assets/viewer/three-0.184.0/examples/jsm/controls/OrbitControls.js"
        ),
        rewrites: &[],
    },
];

/// The page's viewer module (imports `three` and the add-ons by specifier).
pub const VIEWER_JS: &str = include_str!("viewer.js");

/// The classic script that builds the import map and starts [`VIEWER_JS`].
pub const BOOTSTRAP_JS: &str = include_str!("bootstrap.js");

/// Whether `text` can be the raw text of an HTML `<script>` element unchanged.
pub fn script_safe(text: &str) -> bool {
    let lower = text.to_ascii_lowercase();
    !lower.contains("</script") && !lower.contains("<!--")
}

/// The vendored modules as `(specifier, source with rewritten imports)`, in dependency order.
pub fn modules() -> Vec<(&'static str, String)> {
    VENDORED
        .iter()
        .map(|v| {
            let mut s = v.source.to_string();
            for (from, to) in v.rewrites {
                assert!(
                    s.contains(from),
                    "vendored {} has no import {from}",
                    v.specifier
                );
                s = s.replace(from, to);
            }
            (v.specifier, s)
        })
        .collect()
}

/// The `<script>` elements of the viewer: the vendored modules, the viewer module, and the
/// bootstrap that runs them.
pub fn scripts() -> String {
    let mut out = String::new();
    for (specifier, source) in modules() {
        assert!(script_safe(&source), "{specifier} cannot be inlined");
        out.push_str(&format!(
            "<script type=\"text/x-vendored-module\" data-specifier=\"{specifier}\">\n{source}\n</script>\n"
        ));
    }
    out.push_str(&format!(
        "<script type=\"text/x-viewer-module\" id=\"viewer-main\">\n{VIEWER_JS}\n</script>\n"
    ));
    out.push_str(&format!("<script>\n{BOOTSTRAP_JS}\n</script>\n"));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Relative import specifiers (`'./x'`, `"../x"`) after `from` or `import`.
    fn relative_imports(s: &str) -> Vec<String> {
        let mut found = Vec::new();
        for kw in ["from", "import"] {
            for (i, _) in s.match_indices(kw) {
                let rest = s[i + kw.len()..].trim_start();
                if let Some(q) = rest.chars().next().filter(|c| *c == '\'' || *c == '"') {
                    let spec: String = rest[1..].chars().take_while(|c| *c != q).collect();
                    if spec.starts_with("./") || spec.starts_with("../") {
                        found.push(spec);
                    }
                }
            }
        }
        found
    }

    #[test]
    fn vendored_modules_import_by_specifier_only() {
        let m = modules();
        assert_eq!(m.len(), 6);
        for (spec, src) in &m {
            assert!(
                relative_imports(src).is_empty(),
                "{spec}: {:?}",
                relative_imports(src)
            );
            assert!(script_safe(src), "{spec}");
        }
        assert!(relative_imports(VENDORED[1].source).contains(&"./three.core.min.js".to_string()));
        assert!(script_safe(VIEWER_JS) && script_safe(BOOTSTRAP_JS));
        assert!(THREE_LICENSE.contains("The MIT License"));
    }
}
