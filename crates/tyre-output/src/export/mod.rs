//! Writers of the deformed sidewall mesh ([`tyre::mesh::SurfaceMesh`]) in 3D file formats:
//! VTK XML unstructured grid (`.vtu`, for ParaView) and binary glTF 2.0 (`.glb`, for any glTF
//! viewer or browser).

pub mod glb;
pub mod pvd;
pub mod vtu;

use std::path::Path;

use tyre::mesh::SurfaceMesh;

/// A 3D output format, chosen by the file extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// VTK XML unstructured grid, `.vtu`.
    Vtu,
    /// Binary glTF 2.0, `.glb`.
    Glb,
}

impl Format {
    /// The format of `path` from its extension (case-insensitive), or a message naming the
    /// supported extensions.
    pub fn from_path(path: &Path) -> Result<Self, String> {
        let ext = crate::text::lowercase_extension(path);
        match ext.as_deref() {
            Some("vtu") => Ok(Format::Vtu),
            Some("glb") => Ok(Format::Glb),
            other => Err(format!(
                "--out {}: unsupported 3D format{}; use FILE.vtu (VTK XML unstructured grid, \
                 ParaView) or FILE.glb (binary glTF 2.0)",
                path.display(),
                match other {
                    Some(e) => format!(" `.{e}`"),
                    None => " (no extension)".into(),
                }
            )),
        }
    }
}

/// Writes `mesh` to `path` in `format`.
pub fn write(mesh: &SurfaceMesh, format: Format, path: &Path) -> anyhow::Result<()> {
    match format {
        Format::Vtu => vtu::write(mesh, path),
        Format::Glb => {
            let bytes = glb::encode(mesh)?;
            std::fs::write(path, bytes).map_err(|e| {
                anyhow::Error::new(e).context(format!("cannot write {}", path.display()))
            })
        }
    }
}
