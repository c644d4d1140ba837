//! Reading text inputs and writing outputs, in one place.
//!
//! - [`read_text`]: every text input (presets, maps, scenarios, SUMO XML,
//!   OCP JSON, speed traces, grids, manifests) is read through it: gzip is
//!   accepted wherever text is (detected by its magic bytes, whatever the
//!   file name), a UTF-8 byte-order mark is skipped, and text that is not
//!   UTF-8 is an error saying where.
//! - [`write_atomic`] / [`write_atomic_with`]: every output file is written
//!   under a temporary name in the same directory and renamed into place,
//!   so an interrupted run never leaves a half-written table or figure.
//! - [`OutputDir`]: an output directory. It is checked before anything is
//!   computed (a file in its place is an error at once), and a rerun into a
//!   directory ecodrive made removes that directory's previous outputs
//!   first (listed in its `.ecodrive-outputs` file), so two runs' files
//!   never mix. A non-empty directory that ecodrive did not make is refused
//!   unless `force` is set (then its files are left alone and ours are
//!   written beside them).

use std::io::Read;
use std::path::{Path, PathBuf};

/// Largest decompressed size of a gzip input, bytes (a "zip bomb" is an
/// error, not an abort).
pub const MAX_TEXT_BYTES: u64 = 4 << 30;

/// Read a text file: gzip-compressed or plain, UTF-8 with or without a
/// byte-order mark. Errors are I/O errors whose message says what is wrong
/// (never the path: callers name the file).
pub fn read_text(path: &Path) -> std::io::Result<String> {
    let bytes = std::fs::read(path)?;
    decode_text(bytes)
}

/// Decode the bytes of a text input as [`read_text`] does.
pub fn decode_text(bytes: Vec<u8>) -> std::io::Result<String> {
    use std::io::{Error, ErrorKind};
    let bytes = if bytes.starts_with(&[0x1f, 0x8b]) {
        let mut out = Vec::new();
        flate2::read::MultiGzDecoder::new(&bytes[..])
            .take(MAX_TEXT_BYTES + 1)
            .read_to_end(&mut out)
            .map_err(|e| {
                Error::new(
                    ErrorKind::InvalidData,
                    format!("gzip data is corrupt or truncated ({e})"),
                )
            })?;
        if out.len() as u64 > MAX_TEXT_BYTES {
            return Err(Error::new(
                ErrorKind::InvalidData,
                format!("gzip data decompresses to more than {MAX_TEXT_BYTES} bytes"),
            ));
        }
        out
    } else {
        bytes
    };
    let start = if bytes.starts_with(&[0xef, 0xbb, 0xbf]) {
        3
    } else {
        0
    };
    match std::str::from_utf8(&bytes[start..]) {
        Ok(s) => Ok(s.to_string()),
        Err(e) => {
            let at = start + e.valid_up_to();
            let line = 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
            Err(Error::new(
                ErrorKind::InvalidData,
                format!("not UTF-8 text (line {line}, byte {at}); expected UTF-8 text, optionally gzip-compressed"),
            ))
        }
    }
}

/// The temporary name `path` is written under before the rename: a hidden
/// sibling that keeps the extension (figure backends choose the format by
/// it), e.g. `out/.states.partial-1234.png`.
pub fn temp_path(path: &Path) -> PathBuf {
    let dir = path.parent().unwrap_or(Path::new(""));
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    dir.join(format!(".{stem}.partial-{}{ext}", std::process::id()))
}

/// Write `bytes` to `path` atomically (temporary sibling, then rename).
pub fn write_atomic(path: &Path, bytes: impl AsRef<[u8]>) -> std::io::Result<()> {
    write_atomic_with(path, |tmp| std::fs::write(tmp, bytes.as_ref()), |e| e)
}

/// Let `write` create the file at a temporary path, then rename it to
/// `path` (a failed rename becomes an error by `rename_err`); on an error
/// the temporary file is removed and `path` is left as it was.
pub fn write_atomic_with<E>(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<(), E>,
    rename_err: impl FnOnce(std::io::Error) -> E,
) -> Result<(), E> {
    let tmp = temp_path(path);
    match write(&tmp) {
        Ok(()) => std::fs::rename(&tmp, path).map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            rename_err(e)
        }),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(e)
        }
    }
}

/// Check that an output file's directory exists and that `path` is not a
/// directory, before anything is computed.
pub fn check_output_file(path: &Path) -> Result<(), OutputError> {
    let bad = |message: String| OutputError {
        path: path.to_path_buf(),
        message,
    };
    if path.is_dir() {
        return Err(bad("is a directory, expected a file name".into()));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !parent.is_dir() {
        return Err(bad(format!(
            "the directory {} does not exist (create it first)",
            parent.display()
        )));
    }
    Ok(())
}

/// An output directory could not be used.
#[derive(Debug, thiserror::Error)]
#[error("output {path}: {message}")]
pub struct OutputError {
    /// The directory or file.
    pub path: PathBuf,
    /// What is wrong and what would fix it.
    pub message: String,
}

/// Name of the file that lists the outputs ecodrive wrote in a directory.
pub const OUTPUTS_LIST: &str = ".ecodrive-outputs";

/// An output directory prepared by [`OutputDir::prepare`]; call
/// [`OutputDir::finish`] after the last file is written.
#[derive(Debug)]
pub struct OutputDir {
    /// The directory.
    pub dir: PathBuf,
    /// Files (relative paths) that were there and are not ours (`force`).
    foreign: Vec<PathBuf>,
}

fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![PathBuf::new()];
    while let Some(rel) = stack.pop() {
        let Ok(rd) = std::fs::read_dir(dir.join(&rel)) else {
            continue;
        };
        for e in rd.flatten() {
            let r = rel.join(e.file_name());
            match e.file_type() {
                Ok(t) if t.is_dir() => stack.push(r),
                Ok(_) => out.push(r),
                Err(_) => {}
            }
        }
    }
    out.retain(|p| p != Path::new(OUTPUTS_LIST));
    out.sort();
    out
}

impl OutputDir {
    /// Check and prepare `dir` before computing: create it if missing; a
    /// file in its place is an error; our previous outputs there are
    /// removed; other files make it an error unless `force`.
    pub fn prepare(dir: &Path, force: bool) -> Result<Self, OutputError> {
        Self::prepare_keeping(dir, force, &[])
    }

    /// [`OutputDir::prepare`], but the files named in `keep` (relative
    /// names) are ours and are neither removed nor counted as foreign (a
    /// sweep's journal of finished runs, which a rerun resumes from).
    pub fn prepare_keeping(dir: &Path, force: bool, keep: &[&str]) -> Result<Self, OutputError> {
        let bad = |message: String| OutputError {
            path: dir.to_path_buf(),
            message,
        };
        if dir.exists() && !dir.is_dir() {
            return Err(bad(
                "exists and is not a directory; expected an output directory (choose another --out)"
                    .into(),
            ));
        }
        std::fs::create_dir_all(dir).map_err(|e| bad(format!("cannot create it: {e}")))?;
        let listed: Vec<PathBuf> = std::fs::read_to_string(dir.join(OUTPUTS_LIST))
            .map(|t| {
                t.lines()
                    .filter(|l| !l.is_empty())
                    .map(PathBuf::from)
                    .collect()
            })
            .unwrap_or_default();
        for rel in &listed {
            // Only plain relative names inside the directory are removed.
            if !keep.iter().any(|k| Path::new(k) == rel)
                && rel.is_relative()
                && rel
                    .components()
                    .all(|c| matches!(c, std::path::Component::Normal(_)))
            {
                let _ = std::fs::remove_file(dir.join(rel));
            }
        }
        remove_empty_dirs(dir);
        let mut foreign = files_under(dir);
        foreign.retain(|p| !keep.iter().any(|k| Path::new(k) == p));
        if !foreign.is_empty() && !force {
            let shown: Vec<String> = foreign
                .iter()
                .take(3)
                .map(|p| p.display().to_string())
                .collect();
            return Err(bad(format!(
                "is not empty and holds files ecodrive did not write ({}{}); choose an empty or new --out, or pass --force to write beside them",
                shown.join(", "),
                if foreign.len() > 3 { ", …" } else { "" }
            )));
        }
        // Write the list now (empty of new files): a run killed before
        // `finish` leaves a directory that is still recognised as ours.
        let list = dir.join(OUTPUTS_LIST);
        write_atomic(&list, "").map_err(|e| bad(format!("cannot write in it: {e}")))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            foreign,
        })
    }

    /// Record every file now in the directory (except those that were not
    /// ours) as this run's outputs.
    pub fn finish(&self) -> Result<(), OutputError> {
        let ours: Vec<String> = files_under(&self.dir)
            .into_iter()
            .filter(|p| !self.foreign.contains(p))
            .map(|p| p.display().to_string())
            .collect();
        let mut text = ours.join("\n");
        text.push('\n');
        write_atomic(&self.dir.join(OUTPUTS_LIST), text).map_err(|e| OutputError {
            path: self.dir.clone(),
            message: format!("cannot write {OUTPUTS_LIST}: {e}"),
        })
    }
}

fn remove_empty_dirs(dir: &Path) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    for e in rd.flatten() {
        if e.file_type().is_ok_and(|t| t.is_dir()) {
            let p = e.path();
            remove_empty_dirs(&p);
            let _ = std::fs::remove_dir(&p);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gzip_bom_and_bad_utf8() {
        use std::io::Write;
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
        gz.write_all(b"\xef\xbb\xbfhello").unwrap();
        assert_eq!(decode_text(gz.finish().unwrap()).unwrap(), "hello");
        assert_eq!(decode_text(b"\xef\xbb\xbfa,b".to_vec()).unwrap(), "a,b");
        let e = decode_text(b"a\nb\xff".to_vec()).unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("UTF-8"), "{e}");
        let e = decode_text(vec![0x1f, 0x8b, 1, 2]).unwrap_err().to_string();
        assert!(e.contains("gzip"), "{e}");
    }

    #[test]
    fn atomic_write_leaves_no_temporary_file() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("a.csv");
        write_atomic(&p, "x").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "x");
        let r: Result<(), std::io::Error> = write_atomic_with(
            &p,
            |tmp| {
                std::fs::write(tmp, "half")?;
                Err(std::io::Error::other("boom"))
            },
            |e| e,
        );
        assert!(r.is_err());
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "x");
        assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 1);
    }
}
