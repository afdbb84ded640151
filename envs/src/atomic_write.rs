//! [`write_atomically`]: a file written under a temporary name beside it, then renamed into
//! place, so nobody (a reader, a resumed run) ever sees it half-written — not even after the
//! writer was killed with `kill -9` part-way. The one way every output file of the crate is
//! written.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::Path;

/// The name prefix of the temporary files [`write_atomically`] writes. A writer killed part-way
/// leaves one behind; it is never mistaken for an output, and an output folder opened again
/// removes it ([`remove_temporary_files`], called by [`crate::output::HeldDir::lock`]).
pub const TEMP_PREFIX: &str = ".swarmslam-tmp-";

/// Writes `path` with `write` through a temporary file in the same folder, renamed into place
/// once `write` succeeded and the buffer is flushed; on an error the temporary file is removed
/// and `path` is untouched. The file gets the usual permissions (0644 before the umask on Unix).
///
/// The rename is atomic, so `path` holds either its old contents or all the new ones. The data
/// is not synced to the disk: this protects against a killed process, not a power cut.
///
/// # Errors
/// The first I/O error of creating, writing or renaming the file.
pub fn write_atomically(
    path: &Path,
    write: impl FnOnce(BufWriter<File>) -> io::Result<BufWriter<File>>,
) -> io::Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut builder = tempfile::Builder::new();
    builder.prefix(TEMP_PREFIX);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    let (file, temp_path) = builder.tempfile_in(dir)?.into_parts();
    let mut w = write(BufWriter::new(file))?;
    w.flush()?;
    drop(w);
    temp_path.persist(path).map_err(|e| e.error)
}

/// [`write_atomically`] of the bytes `contents`.
///
/// # Errors
/// As [`write_atomically`].
pub fn write_bytes_atomically(path: &Path, contents: &[u8]) -> io::Result<()> {
    write_atomically(path, |mut w| {
        w.write_all(contents)?;
        Ok(w)
    })
}

/// Removes the temporary files [`write_atomically`] left in `folder` when its writer was killed
/// (nothing if the folder does not exist; sub-folders are not searched).
///
/// # Errors
/// The first I/O error of listing the folder or removing a file.
pub fn remove_temporary_files(folder: &Path) -> io::Result<()> {
    let entries = match std::fs::read_dir(folder) {
        Ok(entries) => entries,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(e),
    };
    for entry in entries {
        let path = entry?.path();
        let temporary = path
            .file_name()
            .and_then(|n| n.to_str())
            .is_some_and(|n| n.starts_with(TEMP_PREFIX));
        if temporary {
            std::fs::remove_file(&path)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_the_file_whole_and_leaves_no_temporary_file() {
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join("a.txt");
        write_bytes_atomically(&path, b"old\n").unwrap();
        write_bytes_atomically(&path, b"new contents\n").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new contents\n");
        let names: Vec<_> = std::fs::read_dir(tmp.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["a.txt"]);
    }

    #[test]
    fn a_failed_write_keeps_the_old_file_and_removes_the_temporary_one() {
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join("a.txt");
        write_bytes_atomically(&path, b"old\n").unwrap();
        let e = write_atomically(&path, |mut w| {
            w.write_all(b"half")?;
            Err(io::Error::other("disk full"))
        })
        .unwrap_err();
        assert_eq!(e.to_string(), "disk full");
        assert_eq!(std::fs::read(&path).unwrap(), b"old\n");
        assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), 1);
    }

    #[test]
    fn temporary_files_are_removed_and_other_files_kept() {
        let tmp = tempfile::tempdir().unwrap();
        std::fs::write(tmp.path().join(format!("{TEMP_PREFIX}abc")), "half").unwrap();
        std::fs::write(tmp.path().join("kept.txt"), "mine").unwrap();
        remove_temporary_files(tmp.path()).unwrap();
        let names: Vec<_> = std::fs::read_dir(tmp.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["kept.txt"]);
        remove_temporary_files(&tmp.path().join("absent")).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn the_file_is_readable_by_others() {
        use std::os::unix::fs::PermissionsExt;
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join("a.txt");
        write_bytes_atomically(&path, b"x").unwrap();
        let mode = std::fs::metadata(&path).unwrap().permissions().mode();
        assert_eq!(mode & 0o044, 0o044 & !umask(), "mode {mode:o}");
    }

    /// The process's umask, read from /proc (0o022 if unavailable).
    #[cfg(unix)]
    fn umask() -> u32 {
        std::fs::read_to_string("/proc/self/status")
            .ok()
            .and_then(|s| {
                s.lines()
                    .find_map(|l| l.strip_prefix("Umask:"))
                    .and_then(|v| u32::from_str_radix(v.trim(), 8).ok())
            })
            .unwrap_or(0o022)
    }
}
