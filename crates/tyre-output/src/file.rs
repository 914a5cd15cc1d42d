//! Output files: one check of an output path (its extension, case-insensitive, and a folder
//! that exists), and one atomic writer. An [`OutputFile`] is created before the work, as a
//! temporary file in the folder of the final path; the work streams into it and
//! [`OutputFile::commit`] renames it at the end. A failed run removes the temporary file and a
//! killed one leaves only the temporary file (`.tmp-PID-NAME`), never an empty or partial file
//! under the final name.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Checks that `path`, given with `flag`, ends in one of `extensions` (lower case, without
/// the dot; compared case-insensitively) and lies in a folder that exists. The message names
/// the flag and the path.
pub fn check_output_path(flag: &str, path: &Path, extensions: &[&str]) -> Result<(), String> {
    if path.is_dir() {
        return Err(format!(
            "{flag} {}: is a folder, not a file",
            path.display()
        ));
    }
    let ext = crate::text::lowercase_extension(path);
    if !extensions.iter().any(|e| ext.as_deref() == Some(*e)) {
        let wanted: Vec<String> = extensions.iter().map(|e| format!(".{e}")).collect();
        return Err(format!(
            "{flag} {}: {}; the file must end in {}",
            path.display(),
            match ext {
                Some(e) => format!("unsupported extension `.{e}`"),
                None => "no file extension".into(),
            },
            wanted.join(" or ")
        ));
    }
    if path.file_name().is_none() {
        return Err(format!("{flag} {}: not a file name", path.display()));
    }
    let folder = folder_of(path);
    if !folder.is_dir() {
        return Err(format!(
            "{flag} {}: the folder {} {}",
            path.display(),
            folder.display(),
            if folder.exists() {
                "is not a folder"
            } else {
                "does not exist"
            }
        ));
    }
    Ok(())
}

/// The folder `path` is in (`.` for a bare file name).
fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// An I/O error in words: what could not be done to which path, and why (the system's
/// message, without Rust's Debug form).
pub fn io_message(what: &str, path: &Path, e: &io::Error) -> String {
    format!("cannot {what} {}: {e}", path.display())
}

/// A file written atomically: a temporary file in the folder of the final path until
/// [`OutputFile::commit`] renames it (see the module docs).
#[derive(Debug)]
pub struct OutputFile {
    path: PathBuf,
    temp: PathBuf,
    writer: Option<BufWriter<File>>,
}

impl OutputFile {
    /// Creates the temporary file of `path` (the final file is not touched until
    /// [`commit`](Self::commit)). The error says which path could not be created and why.
    pub fn create(path: &Path) -> Result<Self, String> {
        let name = path
            .file_name()
            .ok_or_else(|| format!("{}: not a file name", path.display()))?;
        // The extension stays last, for writers that read the format from it.
        let temp = folder_of(path).join(format!(
            ".tmp-{}-{}",
            std::process::id(),
            name.to_string_lossy()
        ));
        let file = File::create(&temp).map_err(|e| io_message("create a file in", path, &e))?;
        Ok(Self {
            path: path.to_path_buf(),
            temp,
            writer: Some(BufWriter::new(file)),
        })
    }

    /// The final path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The temporary file, for writers that insist on a path (they replace its contents).
    pub fn temp_path(&self) -> &Path {
        &self.temp
    }

    /// Flushes the file and renames it to its final path.
    pub fn commit(mut self) -> Result<(), String> {
        if let Some(mut w) = self.writer.take() {
            w.flush()
                .and_then(|()| w.get_ref().sync_all())
                .map_err(|e| io_message("write", &self.path, &e))?;
        }
        std::fs::rename(&self.temp, &self.path).map_err(|e| io_message("write", &self.path, &e))
    }
}

impl Write for OutputFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match &mut self.writer {
            Some(w) => w.write(buf),
            None => Err(io::Error::other("the file is already committed")),
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        match &mut self.writer {
            Some(w) => w.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for OutputFile {
    /// Removes the temporary file of an uncommitted output.
    fn drop(&mut self) {
        if self.temp.exists() {
            self.writer.take();
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("tyre-output-file-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn extensions_are_case_insensitive_and_checked() {
        let p = Path::new("x.CSV");
        assert_eq!(check_output_path("--out", p, &["csv"]), Ok(()));
        let e = check_output_path("--out", Path::new("x.txt"), &["csv"]).unwrap_err();
        assert!(
            e.contains("--out x.txt") && e.contains(".txt") && e.contains("must end in .csv"),
            "{e}"
        );
        let e = check_output_path("--out", Path::new("x"), &["svg", "png"]).unwrap_err();
        assert!(e.contains("no file extension"), "{e}");
        let e = check_output_path("--html", Path::new("/nonexistent/dir/r.html"), &["html"])
            .unwrap_err();
        assert!(e.contains("does not exist"), "{e}");
        let e = check_output_path("--out", &std::env::temp_dir(), &["csv"]).unwrap_err();
        assert!(e.contains("is a folder"), "{e}");
    }

    #[test]
    fn nothing_appears_under_the_final_name_before_commit() {
        let dir = scratch("atomic");
        let path = dir.join("a.csv");
        let mut f = OutputFile::create(&path).unwrap();
        f.write_all(b"x,y\n").unwrap();
        assert!(!path.exists());
        f.commit().unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "x,y\n");
        {
            let mut f = OutputFile::create(&dir.join("b.csv")).unwrap();
            f.write_all(b"partial").unwrap();
        }
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
        assert_eq!(left.len(), 1, "a dropped output leaves nothing behind");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_unwritable_place_fails_at_creation_in_words() {
        let e = OutputFile::create(Path::new("/nonexistent/dir/x.csv")).unwrap_err();
        assert!(
            e.contains("/nonexistent/dir/x.csv") && !e.contains("Os {"),
            "{e}"
        );
    }
}
