//! Output: checked destinations, sets of files published together, and a stdout that tolerates
//! a closed pipe.
//!
//! # Which destinations are written
//!
//! * A path that does not exist is created (its folder must exist).
//! * An existing **regular file** is replaced (atomically, keeping its permission bits).
//! * Anything else is refused before anything is written: a directory, a FIFO, a character or
//!   block device (`/dev/null`, `/dev/full`), a socket. Replacing it by a regular file (what a
//!   plain rename would do) would destroy it; writing into it would not be all-or-nothing.
//! * A **symbolic link** named by the user (`--json`, `--svg`: [`Dest::Named`]) is written
//!   through: its final target must be a regular file or not exist, and that target is replaced;
//!   the link stays a link. A symbolic link in the place of a file whose name the program
//!   derived (the part's files in `--out`: [`Dest::Derived`]) is refused, so nothing lands
//!   outside `--out` that the user did not name.
//!
//! # What a failure or a kill leaves
//!
//! [`write_set`] first writes every file in full into a hidden staging folder
//! (`.suregrasp-staging-XXXXXX`) inside each destination's folder, then makes the data durable
//! with one `syncfs(2)` per file system (not one fsync per file; other systems: fsync per file),
//! then renames each staged file over its destination (`rename(2)`, atomic per file) and fsyncs
//! each destination folder once so the renames are durable.
//!
//! * A failure or kill **before the first rename** (while computing, writing or syncing: all
//!   but a few microseconds of a run) leaves every destination as it was; a kill may leave the
//!   hidden staging folder, which holds nothing else and may be deleted.
//! * The renames themselves take no data I/O (a dozen `rename` calls). POSIX has no rename of
//!   several files at once, so a kill **between two renames** leaves the files renamed so far
//!   new and the rest old, with the rest still in the staging folder; re-running the command
//!   completes the set. A rename that fails (rare: the folder vanished, no space for a folder
//!   entry) is reported with the files already replaced.
//! * Each single file is always either the complete old one or the complete new one.
//! * Not covered: a destination changed by another process between the check and the rename
//!   (rename replaces whatever non-folder is there then), and hard links (a replaced file gets a
//!   new inode; other links keep the old contents).

use anyhow::{anyhow, bail, Context, Result};
use std::collections::HashSet;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Sets of outputs at least this large (bytes) are announced on stderr before they are put in
/// place.
pub const LARGE: usize = 100_000_000;

/// How a destination was named, which decides what a symbolic link there means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dest {
    /// The user named this path (`--json`, `--svg`): a symbolic link is written through.
    Named,
    /// The program derived the name (the part's files in `--out`): a symbolic link is refused.
    Derived,
}

/// One file to write: text (SVG, JSON) or bytes (PNG).
pub struct OutFile {
    pub path: PathBuf,
    pub contents: Vec<u8>,
    pub dest: Dest,
}

impl OutFile {
    pub fn named(path: &Path, contents: impl Into<Vec<u8>>) -> OutFile {
        OutFile {
            path: path.to_path_buf(),
            contents: contents.into(),
            dest: Dest::Named,
        }
    }
    pub fn derived(path: PathBuf, contents: impl Into<Vec<u8>>) -> OutFile {
        OutFile {
            path,
            contents: contents.into(),
            dest: Dest::Derived,
        }
    }
}

/// `svg` drawn as PNG bytes at its own size (one pixel per SVG pixel), in-process with the
/// render crate's embedded font; `path` names the PNG in the error.
pub fn png_of(svg: &str, path: &Path) -> Result<Vec<u8>> {
    suregrasp_render::svg_to_png(svg, 1.0)
        .map_err(|e| anyhow!("cannot draw {} as PNG: {e}", path.display()))
}

/// For every derived `NAME.svg` of `files`, its picture as a derived `NAME.png` right after it
/// (`plan --png`, `demo --png`): part of the same set, so published with it or not at all.
pub fn add_pngs(files: &mut Vec<OutFile>) -> Result<()> {
    let mut all = Vec::with_capacity(files.len() * 2);
    for f in files.drain(..) {
        let png = if f.dest == Dest::Derived && f.path.extension().is_some_and(|e| e == "svg") {
            let path = f.path.with_extension("png");
            let svg = std::str::from_utf8(&f.contents).context("an SVG that is not UTF-8")?;
            Some(OutFile::derived(path.clone(), png_of(svg, &path)?))
        } else {
            None
        };
        all.push(f);
        all.extend(png);
    }
    *files = all;
    Ok(())
}

/// What is at a path, in words, when it is not something we may replace.
fn kind_of(meta: &fs::Metadata) -> Option<&'static str> {
    let t = meta.file_type();
    if t.is_file() {
        return None;
    }
    if t.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return Some("a FIFO (named pipe)");
        }
        if t.is_char_device() {
            return Some("a character device");
        }
        if t.is_block_device() {
            return Some("a block device");
        }
        if t.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a regular file")
}

/// Where the contents for `path` finally go: `path` itself, or for a user-named symbolic link
/// its final target. Errors say why the destination is refused.
pub fn resolve(path: &Path, dest: Dest) -> Result<PathBuf> {
    let shown = path.display();
    let mut at = path.to_path_buf();
    for _ in 0..40 {
        let meta = match fs::symlink_metadata(&at) {
            Ok(m) => m,
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                return real_parent(&at).with_context(|| format!("cannot write {shown}"));
            }
            Err(e) => return Err(e).with_context(|| format!("cannot write {shown}")),
        };
        if meta.file_type().is_symlink() {
            if dest == Dest::Derived {
                bail!(
                    "cannot write {shown}: it is a symbolic link; files named after the part are never written through links (remove the link or choose another --out)"
                );
            }
            let target = fs::read_link(&at).with_context(|| format!("cannot write {shown}"))?;
            at = match at.parent() {
                Some(dir) if target.is_relative() => dir.join(target),
                _ => target,
            };
            continue;
        }
        if let Some(what) = kind_of(&meta) {
            let via = if at == path {
                String::new()
            } else {
                format!(" (the target of the link, {})", at.display())
            };
            bail!(
                "cannot write {shown}: it{via} is {what}, not a regular file; refusing to write to or replace it"
            );
        }
        return real_parent(&at).with_context(|| format!("cannot write {shown}"));
    }
    bail!("cannot write {shown}: too many levels of symbolic links")
}

/// `path` with its folder made absolute and free of links (the folder must exist).
fn real_parent(path: &Path) -> Result<PathBuf> {
    let name = path.file_name().ok_or_else(|| anyhow!("not a file name"))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let dir = fs::canonicalize(dir).with_context(|| format!("the folder {}", dir.display()))?;
    Ok(dir.join(name))
}

/// Write one user-named file (see the module docs).
pub fn write_file(path: &Path, contents: impl Into<Vec<u8>>) -> Result<()> {
    write_set(vec![OutFile::named(path, contents)])
}

/// One destination folder's staging area.
struct Stage {
    dir: PathBuf,
    temp: tempfile::TempDir,
}

/// Write every file of the set, all or nothing as far as POSIX allows (see the module docs).
pub fn write_set(files: Vec<OutFile>) -> Result<()> {
    // Check every destination before writing anything.
    let mut targets = Vec::with_capacity(files.len());
    let mut seen = HashSet::new();
    for f in &files {
        let t = resolve(&f.path, f.dest)?;
        if !seen.insert(t.clone()) {
            bail!(
                "cannot write {}: another output of this run is the same file",
                f.path.display()
            );
        }
        targets.push(t);
    }
    // One staging folder per destination folder.
    let mut stages: Vec<Stage> = Vec::new();
    let mut staged = Vec::with_capacity(files.len());
    for (f, target) in files.iter().zip(&targets) {
        let dir = target.parent().expect("resolved paths have a folder");
        let k = match stages.iter().position(|s| s.dir == dir) {
            Some(k) => k,
            None => {
                let temp = tempfile::Builder::new()
                    .prefix(".suregrasp-staging-")
                    .tempdir_in(dir)
                    .with_context(|| {
                        format!(
                            "cannot write {}: cannot create a staging folder in {}",
                            f.path.display(),
                            dir.display()
                        )
                    })?;
                stages.push(Stage {
                    dir: dir.to_path_buf(),
                    temp,
                });
                stages.len() - 1
            }
        };
        let name = target.file_name().expect("resolved paths have a name");
        let path = stages[k].temp.path().join(name);
        write_new(&path, &f.contents, target)
            .with_context(|| format!("cannot write {}", f.path.display()))?;
        staged.push(path);
    }
    sync_data(&stages, &staged).context("cannot write the output files: sync failed")?;
    let bytes: usize = files.iter().map(|f| f.contents.len()).sum();
    if bytes >= LARGE {
        // Not silently: huge parts make huge exact diagrams (USAGE.md, "Limits").
        eprintln!(
            "warning: writing {:.0} MB in {} file(s): the diagram JSON keeps every exact region of the part (see \"Limits\" in USAGE.md)",
            bytes as f64 / 1e6,
            files.len()
        );
    }
    // Publish. Re-check each destination just before (it may have changed meanwhile).
    for (i, ((f, target), from)) in files.iter().zip(&targets).zip(&staged).enumerate() {
        let published = || {
            let done: Vec<String> = files[..i]
                .iter()
                .map(|f| f.path.display().to_string())
                .collect();
            if done.is_empty() {
                String::new()
            } else {
                format!(" (already replaced: {})", done.join(", "))
            }
        };
        if let Err(e) = resolve(&f.path, f.dest) {
            return Err(anyhow!("{e:#}{}", published()));
        }
        if let Err(e) = fs::rename(from, target) {
            return Err(anyhow!(
                "cannot write {}: {e}{}",
                f.path.display(),
                published()
            ));
        }
    }
    for s in &stages {
        // Make the renames durable; a folder that cannot be opened for that is not an error
        // of the write itself.
        if let Ok(d) = File::open(&s.dir) {
            let _ = d.sync_all();
        }
    }
    Ok(())
}

/// Create `path` (new) with `contents`, with the permission bits of `like` if that exists.
fn write_new(path: &Path, contents: &[u8], like: &Path) -> io::Result<()> {
    let mut f = OpenOptions::new().write(true).create_new(true).open(path)?;
    f.write_all(contents)?;
    if let Ok(meta) = fs::metadata(like) {
        f.set_permissions(meta.permissions())?;
    }
    Ok(())
}

/// Make the staged files' data durable: one `syncfs` per file system on Linux, else an fsync
/// per file.
fn sync_data(stages: &[Stage], staged: &[PathBuf]) -> io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::fs::MetadataExt;
        let _ = staged;
        let mut devices = HashSet::new();
        for s in stages {
            let d = File::open(s.temp.path())?;
            if devices.insert(d.metadata()?.dev()) {
                rustix::fs::syncfs(&d)?;
            }
        }
        Ok(())
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = stages;
        for p in staged {
            File::open(p)?.sync_all()?;
        }
        Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_replaces_regular_files_and_leaves_no_staging_folder() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.txt");
        fs::write(&a, "old").unwrap();
        write_set(vec![
            OutFile::derived(a.clone(), "new a"),
            OutFile::derived(dir.path().join("b.txt"), "new b"),
        ])
        .unwrap();
        assert_eq!(fs::read_to_string(&a).unwrap(), "new a");
        let mut names: Vec<_> = fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        names.sort();
        assert_eq!(names, ["a.txt", "b.txt"]);
    }

    #[cfg(unix)]
    #[test]
    fn links_are_followed_only_when_named() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("target.txt");
        fs::write(&target, "old").unwrap();
        let link = dir.path().join("link.txt");
        std::os::unix::fs::symlink("target.txt", &link).unwrap();
        let e = write_set(vec![OutFile::derived(link.clone(), "x")]).unwrap_err();
        assert!(format!("{e:#}").contains("symbolic link"), "{e:#}");
        assert_eq!(fs::read_to_string(&target).unwrap(), "old");
        write_file(&link, "new").unwrap();
        assert!(fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(fs::read_to_string(&target).unwrap(), "new");
    }

    #[test]
    fn two_outputs_for_one_file_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.txt");
        let e = write_set(vec![
            OutFile::named(&a, "1"),
            OutFile::named(&dir.path().join(".").join("a.txt"), "2"),
        ])
        .unwrap_err();
        assert!(format!("{e:#}").contains("same file"), "{e:#}");
        assert!(!a.exists());
    }
}
