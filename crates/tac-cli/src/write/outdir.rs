//! An output folder written all or nothing: files go to a staging folder inside it, are moved
//! into place when the run is done, and a `manifest.json` written last (tool, version,
//! command, scenario, seed, the files and their sizes) says the folder is one complete run.
//!
//! The rule a reader applies: **a folder is one complete run when it has `manifest.json` and no
//! `INCOMPLETE` note**; with `INCOMPLETE` (whatever else is there) it is not. The writer keeps
//! one of the two markers in the folder at every moment, whichever file operation a stopped
//! run was killed at (tested by stopping it at each of them in turn, `tests` below):
//! - on start the `INCOMPLETE` note goes in first (written beside it and renamed into place, so
//!   it is whole or absent), and only then is the old manifest removed; a folder that did not
//!   exist is made as a sibling with its note inside and renamed into place;
//! - on commit the files are moved in, then the new manifest, then the note is removed: a run
//!   stopped between the last two leaves both, which reads as incomplete (the safe side);
//! - the files a previous manifest listed are removed when the new run commits, so no file of
//!   an older run stays beside them; the staging folders of stopped runs are removed when the
//!   next run starts.

use serde::{Deserialize, Serialize};
use std::fs::{self, File};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::{Instant, SystemTime, UNIX_EPOCH};

/// An I/O error with the path it concerns and what was being done.
#[derive(Debug, thiserror::Error)]
#[error("cannot {action} {}: {source}", path.display())]
pub struct OutputError {
    /// What was being done: "create folder", "write", "move into place", ...
    pub action: &'static str,
    /// The file or folder.
    pub path: PathBuf,
    /// The OS error.
    #[source]
    pub source: std::io::Error,
}

/// `result` with the action and path attached to its error.
pub fn at<T>(
    action: &'static str,
    path: &Path,
    result: std::io::Result<T>,
) -> Result<T, OutputError> {
    result.map_err(|source| OutputError {
        action,
        path: path.to_path_buf(),
        source,
    })
}

/// A file operation of the writer: [`at`] of `f()`, and in this crate's tests a point where
/// a run can be stopped (see `kill::before`).
fn op<T>(
    action: &'static str,
    path: &Path,
    f: impl FnOnce() -> std::io::Result<T>,
) -> Result<T, OutputError> {
    #[cfg(test)]
    kill::before(action, path)?;
    at(action, path, f())
}

#[cfg(test)]
mod kill {
    //! Fault injection: the n-th file operation fails as if the process had been killed just
    //! before it (nothing after it runs; nothing is cleaned up).
    use super::OutputError;
    use std::cell::Cell;
    use std::path::Path;

    thread_local! {
        static LEFT: Cell<Option<u32>> = const { Cell::new(None) };
    }

    /// Stop before the `n`-th operation from now (0: the next one); `None`: never.
    pub(super) fn arm(n: Option<u32>) {
        LEFT.with(|l| l.set(n));
    }

    pub(super) fn before(action: &'static str, path: &Path) -> Result<(), OutputError> {
        LEFT.with(|l| match l.get() {
            Some(0) => Err(OutputError {
                action,
                path: path.to_path_buf(),
                source: std::io::Error::other("killed (fault injection)"),
            }),
            Some(n) => {
                l.set(Some(n - 1));
                Ok(())
            }
            None => Ok(()),
        })
    }
}

/// One file of a complete run.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FileEntry {
    /// Its name in the folder.
    pub name: String,
    /// Its size, bytes.
    pub bytes: u64,
}

/// What `manifest.json` holds.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Manifest {
    /// "tac".
    pub tool: String,
    /// The tool's version.
    pub version: String,
    /// The command that wrote the folder: `simulate`, `sweep`, ...
    pub command: String,
    /// The scenario as TOML (every key, defaults included), if the command ran one.
    pub scenario: Option<String>,
    /// Its seed.
    pub seed: Option<u64>,
    /// Start of the run, s since the Unix epoch.
    pub started_unix_s: u64,
    /// Wall-clock time of the run, s.
    pub wall_s: f64,
    /// The files of the run (the manifest itself not included).
    pub files: Vec<FileEntry>,
}

const MANIFEST: &str = "manifest.json";
const INCOMPLETE: &str = "INCOMPLETE";
const STAGING: &str = ".tac-staging-";

/// An output folder being written.
#[derive(Debug)]
pub struct RunDir {
    out: PathBuf,
    staging: PathBuf,
    stale: Vec<String>,
    started: (u64, Instant),
}

impl RunDir {
    /// Starts a run in `out` (created if needed): marks it incomplete and opens the staging
    /// folder.
    pub fn begin(out: &Path) -> Result<Self, OutputError> {
        let note_text = "A tac run writing into this folder has not finished (or was stopped): the \
             files here do not belong together. A complete run has manifest.json and no \
             INCOMPLETE.\n";
        if !out.exists() {
            // Made beside it with its note, then renamed into place: never without a marker.
            let parent = out.parent().filter(|p| !p.as_os_str().is_empty());
            if let Some(parent) = parent {
                op("create folder", out, || fs::create_dir_all(parent))?;
            }
            let name = out
                .file_name()
                .map_or("out".into(), |n| n.to_string_lossy());
            let fresh = out.with_file_name(format!(".{name}{STAGING}{}", std::process::id()));
            if fresh.exists() {
                op("clear", &fresh, || fs::remove_dir_all(&fresh))?;
            }
            op("create folder", &fresh, || fs::create_dir(&fresh))?;
            let note = fresh.join(INCOMPLETE);
            op("write", &note, || fs::write(&note, note_text))?;
            // Another run may have made it meanwhile: then ours is dropped and theirs used.
            if op("move into place", out, || fs::rename(&fresh, out)).is_err() {
                op("clear", &fresh, || fs::remove_dir_all(&fresh))?;
            }
        }
        let note = out.join(INCOMPLETE);
        let staged_note = out.join(format!("{INCOMPLETE}{STAGING}{}", std::process::id()));
        op("write", &staged_note, || fs::write(&staged_note, note_text))?;
        op("move into place", &note, || fs::rename(&staged_note, &note))?;
        let manifest = out.join(MANIFEST);
        let stale = fs::read_to_string(&manifest)
            .ok()
            .and_then(|t| serde_json::from_str::<Manifest>(&t).ok())
            .map(|m| m.files.into_iter().map(|f| f.name).collect())
            .unwrap_or_default();
        if manifest.exists() {
            op("remove", &manifest, || fs::remove_file(&manifest))?;
        }
        // Staging folders of runs that were stopped before they cleaned up.
        for entry in op("read", out, || fs::read_dir(out))?.flatten() {
            let path = entry.path();
            let name = entry.file_name();
            if name.to_string_lossy().starts_with(STAGING) && path.is_dir() {
                op("clear", &path, || fs::remove_dir_all(&path))?;
            }
        }
        let staging = out.join(format!("{STAGING}{}", std::process::id()));
        op("create folder", &staging, || fs::create_dir_all(&staging))?;
        let now = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        Ok(Self {
            out: out.to_path_buf(),
            staging,
            stale,
            started: (now, Instant::now()),
        })
    }

    /// The staging folder, for writers that take a folder (the figures).
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// Writes a whole file into the staging folder.
    pub fn write(&self, name: &str, bytes: impl AsRef<[u8]>) -> Result<(), OutputError> {
        let path = self.staging.join(name);
        op("write", &path, || fs::write(&path, bytes))
    }

    /// A buffered file in the staging folder, for writing in pieces.
    pub fn create(&self, name: &str) -> Result<StagedFile, OutputError> {
        let path = self.staging.join(name);
        let file = op("create", &path, || File::create(&path))?;
        Ok(StagedFile {
            w: BufWriter::with_capacity(1 << 16, file),
            path,
        })
    }

    /// Moves every staged file into the folder, removes the files of the previous run that
    /// this one did not write, then writes the manifest and removes the INCOMPLETE note.
    pub fn commit(
        self,
        command: &str,
        scenario: Option<(&str, u64)>,
    ) -> Result<Manifest, OutputError> {
        let mut names = Vec::new();
        for entry in op("read", &self.staging, || fs::read_dir(&self.staging))? {
            let entry = at("read", &self.staging, entry)?;
            names.push(entry.file_name().to_string_lossy().into_owned());
        }
        names.sort();
        let mut files = Vec::new();
        for name in &names {
            let (from, to) = (self.staging.join(name), self.out.join(name));
            let bytes = op("read", &from, || fs::metadata(&from))?.len();
            op("move into place", &to, || fs::rename(&from, &to))?;
            files.push(FileEntry {
                name: name.clone(),
                bytes,
            });
        }
        for old in self.stale.iter().filter(|o| !names.contains(o)) {
            let p = self.out.join(old);
            if p.is_file() {
                op("remove", &p, || fs::remove_file(&p))?;
            }
        }
        let manifest = Manifest {
            tool: "tac".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            command: command.into(),
            scenario: scenario.map(|(s, _)| s.to_string()),
            seed: scenario.map(|(_, seed)| seed),
            started_unix_s: self.started.0,
            wall_s: self.started.1.elapsed().as_secs_f64(),
            files,
        };
        let text = serde_json::to_string_pretty(&manifest).unwrap_or_default();
        let staged = self.staging.join(MANIFEST);
        op("write", &staged, || fs::write(&staged, text))?;
        let path = self.out.join(MANIFEST);
        op("move into place", &path, || fs::rename(&staged, &path))?;
        let note = self.out.join(INCOMPLETE);
        op("remove", &note, || fs::remove_file(&note))?;
        op("remove", &self.staging, || fs::remove_dir(&self.staging))?;
        Ok(manifest)
    }
}

/// A file being written in the staging folder.
#[derive(Debug)]
pub struct StagedFile {
    w: BufWriter<File>,
    path: PathBuf,
}

impl StagedFile {
    /// Appends `bytes`.
    pub fn write(&mut self, bytes: &[u8]) -> Result<(), OutputError> {
        op("write", &self.path, || self.w.write_all(bytes))
    }

    /// Flushes and closes it (its data on disk before it is moved into place).
    pub fn finish(self) -> Result<(), OutputError> {
        let path = self.path;
        let file = op("write", &path, || {
            self.w.into_inner().map_err(|e| e.into_error())
        })?;
        op("write", &path, || file.sync_all())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What a reader makes of a folder by the rule in the module docs.
    #[derive(Debug, PartialEq)]
    enum Reads {
        Absent,
        Complete(Vec<String>),
        Incomplete,
        Unmarked,
    }

    fn reads(out: &Path) -> Reads {
        if !out.exists() {
            return Reads::Absent;
        }
        if out.join(INCOMPLETE).exists() {
            return Reads::Incomplete;
        }
        match fs::read_to_string(out.join(MANIFEST)) {
            Ok(t) => {
                let m: Manifest = serde_json::from_str(&t).expect("a whole manifest");
                for f in &m.files {
                    let len = fs::metadata(out.join(&f.name)).map(|x| x.len());
                    assert_eq!(len.ok(), Some(f.bytes), "{} as listed", f.name);
                }
                Reads::Complete(m.files.into_iter().map(|f| f.name).collect())
            }
            Err(_) => Reads::Unmarked,
        }
    }

    fn run(out: &Path, files: &[(&str, &str)]) -> Result<(), OutputError> {
        let dir = RunDir::begin(out)?;
        for (name, text) in files {
            let mut f = dir.create(name)?;
            f.write(text.as_bytes())?;
            f.finish()?;
        }
        dir.commit("test", None).map(|_| ())
    }

    /// Regression (issue 31): `begin` removed the manifest before it wrote INCOMPLETE, so a
    /// kill in between left the old files with neither marker. Stopped before each file
    /// operation in turn, a first run into a new folder and a second run over a complete one
    /// leave a folder that reads as absent, incomplete or complete (with exactly its listed
    /// files), never unmarked; and the next run completes.
    #[test]
    fn a_run_killed_at_any_file_operation_leaves_a_marked_folder() {
        let first = [("a.csv", "1,2\n"), ("b.json", "{}")];
        let second = [("a.csv", "3,4,5\n")];
        for previous in [false, true] {
            let mut n = 0;
            loop {
                let root = std::env::temp_dir().join(format!(
                    "tac-outdir-kill-{}-{previous}-{n}",
                    std::process::id()
                ));
                let _ = fs::remove_dir_all(&root);
                let out = root.join("nested").join("out");
                if previous {
                    run(&out, &first).unwrap();
                    assert_eq!(
                        reads(&out),
                        Reads::Complete(vec!["a.csv".into(), "b.json".into()])
                    );
                }
                kill::arm(Some(n));
                let result = run(&out, if previous { &second } else { &first });
                kill::arm(None);
                let state = reads(&out);
                assert_ne!(state, Reads::Unmarked, "killed before operation {n}");
                if result.is_ok() {
                    assert!(matches!(state, Reads::Complete(_)));
                    fs::remove_dir_all(&root).unwrap();
                    break;
                }
                if !previous {
                    assert!(matches!(
                        state,
                        Reads::Absent | Reads::Incomplete | Reads::Complete(_)
                    ));
                }
                // The next run after the kill completes.
                run(&out, &second).unwrap();
                assert_eq!(reads(&out), Reads::Complete(vec!["a.csv".into()]));
                fs::remove_dir_all(&root).unwrap();
                n += 1;
            }
            println!("previous run {previous}: stopped before each of {n} file operations");
            assert!(n >= 10, "only {n} file operations were tried");
        }
    }
}
