//! Writers of the deformed sidewall mesh ([`tyre::mesh::SurfaceMesh`]) in 3D file formats:
//! VTK XML unstructured grid (`.vtu`, for ParaView) and binary glTF 2.0 (`.glb`, for any glTF
//! viewer or browser).

pub mod glb;
pub mod pvd;
pub mod vtu;

use std::io::Write as _;
use std::path::Path;

use tyre::mesh::SurfaceMesh;

use crate::file::{io_message, OutputFile};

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

/// Writes `mesh` in `format` into `file` and commits it (see [`crate::file`]).
pub fn write(mesh: &SurfaceMesh, format: Format, mut file: OutputFile) -> anyhow::Result<()> {
    let path = file.path().to_path_buf();
    match format {
        Format::Vtu => vtu::write(mesh, &mut file)?,
        Format::Glb => {
            let bytes = glb::encode(mesh)?;
            file.write_all(&bytes)
                .map_err(|e| anyhow::anyhow!(io_message("write", &path, &e)))?;
        }
    }
    file.commit().map_err(anyhow::Error::msg)
}
