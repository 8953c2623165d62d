//! Output: all-or-nothing file writes, and a stdout that tolerates a closed pipe.

use anyhow::{Context, Result};
use std::fs::{self, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Write every `(path, contents)` pair, all or nothing as far as the file system allows: each
/// file is first written in full to a temporary file in its destination's directory, and only
/// when every temporary file is complete are they renamed into place (an atomic replace on
/// POSIX). On failure the temporary files are removed.
pub fn write_all(files: &[(PathBuf, String)]) -> Result<()> {
    let mut temps: Vec<PathBuf> = Vec::new();
    let staged: Result<()> = (|| {
        for (path, contents) in files {
            temps.push(write_temp(path, contents)?);
        }
        Ok(())
    })();
    if let Err(e) = staged {
        for t in &temps {
            let _ = fs::remove_file(t);
        }
        return Err(e);
    }
    let mut result = Ok(());
    for (i, ((path, _), temp)) in files.iter().zip(&temps).enumerate() {
        if let Err(e) = fs::rename(temp, path) {
            for t in &temps[i..] {
                let _ = fs::remove_file(t);
            }
            result = Err(e).with_context(|| format!("cannot write {}", path.display()));
            break;
        }
    }
    result
}

/// Write `contents` to a new temporary file beside `path`; returns its path.
fn write_temp(path: &Path, contents: &str) -> Result<PathBuf> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let file_name = path
        .file_name()
        .with_context(|| format!("cannot write {}: not a file name", path.display()))?;
    let mut attempt = 0u32;
    loop {
        let temp = dir.join(format!(
            ".{}.{}.{attempt}.tmp",
            file_name.to_string_lossy(),
            std::process::id()
        ));
        match OpenOptions::new().write(true).create_new(true).open(&temp) {
            Ok(mut f) => {
                let written = f.write_all(contents.as_bytes()).and_then(|()| f.sync_all());
                if let Err(e) = written {
                    drop(f);
                    let _ = fs::remove_file(&temp);
                    return Err(e).with_context(|| format!("cannot write {}", path.display()));
                }
                return Ok(temp);
            }
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists && attempt < 100 => attempt += 1,
            Err(e) => return Err(e).with_context(|| format!("cannot write {}", path.display())),
        }
    }
}

/// Standard output, line by line. A closed pipe (`suregrasp parts | head -1`) is not an error:
/// once the reader has gone, further output is silently dropped.
#[derive(Default)]
pub struct Out {
    closed: bool,
}

impl Out {
    /// Print `line` and a newline.
    pub fn line(&mut self, line: &str) -> Result<()> {
        if self.closed {
            return Ok(());
        }
        let mut stdout = io::stdout().lock();
        match writeln!(stdout, "{line}").and_then(|()| stdout.flush()) {
            Ok(()) => Ok(()),
            Err(e) if e.kind() == io::ErrorKind::BrokenPipe => {
                self.closed = true;
                Ok(())
            }
            Err(e) => Err(e).context("cannot write to standard output"),
        }
    }
}
