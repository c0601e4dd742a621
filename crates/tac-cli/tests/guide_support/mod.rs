//! The guide test's tools: the repository, fenced blocks of a page, running a shell snippet,
//! and the generated parts of a page.

pub mod generated;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository's root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A fenced code block: its language, its text and the line its fence opens on.
pub struct Snippet {
    pub lang: String,
    pub body: String,
    pub line: usize,
}

/// The fenced blocks of a Markdown page.
pub fn blocks(text: &str) -> Vec<Snippet> {
    let mut out = Vec::new();
    let mut open: Option<Snippet> = None;
    for (i, l) in text.lines().enumerate() {
        match (&mut open, l.strip_prefix("```")) {
            (None, Some(lang)) => {
                open = Some(Snippet {
                    lang: lang.trim().to_string(),
                    body: String::new(),
                    line: i + 1,
                })
            }
            (Some(_), Some(_)) => out.extend(open.take()),
            (Some(s), None) => {
                s.body.push_str(l);
                s.body.push('\n');
            }
            (None, None) => {}
        }
    }
    out
}

/// Runs a shell snippet with bash (`-e -u -o pipefail`) in a fresh scratch folder holding
/// links to the repository's `scenarios/`, `data/` and `examples/`, with this build's `tac`
/// first on the `PATH`; panics with its output if it fails.
pub fn run_sh(body: &str, at: &str) {
    let name: String = at
        .rsplit('/')
        .next()
        .unwrap_or(at)
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect();
    let dir = repo().join("target/tmp/guide").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for d in ["scenarios", "data", "examples"] {
        std::os::unix::fs::symlink(repo().join(d).canonicalize().unwrap(), dir.join(d)).unwrap();
    }
    let bin = Path::new(env!("CARGO_BIN_EXE_tac")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let o = Command::new("bash")
        .args(["-euo", "pipefail", "-c", body])
        .current_dir(&dir)
        .env("PATH", path)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{at}: the snippet failed ({}):\n{body}\n--- stdout\n{}\n--- stderr\n{}",
        o.status,
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// `text` with the part between the markers of `name` replaced by `content`; panics naming the
/// page when the markers are missing.
pub fn replace_generated(text: &str, name: &str, content: &str, page: &Path) -> String {
    let begin = format!("<!-- generated: {name} (crates/tac-cli/tests/guide.rs) -->\n");
    let end = format!("<!-- end of generated: {name} -->");
    let (Some(a), Some(b)) = (text.find(&begin), text.find(&end)) else {
        panic!("{}: the markers of `{name}` are missing", page.display());
    };
    let a = a + begin.len();
    format!("{}{content}{}", &text[..a], &text[b..])
}
