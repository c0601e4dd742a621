//! Byte-level mutations of the real scenario files (scenarios/*.toml and the paper's preset as
//! `tac preset` prints it), 10^4 cases each: reading never panics, and every refusal names the
//! file, and the line and column of the offending key whenever that key is set in the file.

use crate::support;

use proptest::prelude::*;
use std::path::Path;
use std::sync::OnceLock;
use support::{mutate, mutation};
use tac_sim::Scenario;

fn originals() -> &'static [(String, String)] {
    static F: OnceLock<Vec<(String, String)>> = OnceLock::new();
    F.get_or_init(|| {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
        let mut files: Vec<(String, String)> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .map(|p| {
                let name = p.file_name().unwrap().to_string_lossy().into_owned();
                (name, std::fs::read_to_string(&p).unwrap())
            })
            .collect();
        files.sort();
        files.push(("paper.toml".into(), Scenario::paper().to_toml()));
        files
    })
}

/// Whether `key`'s last part is assigned on some line of `text` (comments aside).
fn assigned(text: &str, key: &str) -> bool {
    let last = key.rsplit('.').next().unwrap_or(key);
    let last = last.split('[').next().unwrap_or(last);
    text.lines().any(|l| {
        let l = l.split('#').next().unwrap_or("").trim_start();
        l.strip_prefix(last)
            .is_some_and(|r| r.trim_start().starts_with('=') || r.starts_with(']'))
    }) || text.contains(&format!("[{last}]"))
        || text.contains(&format!("[[{last}]]"))
}

#[test]
fn the_unmutated_files_are_valid() {
    assert!(originals().len() >= 5);
    for (name, text) in originals() {
        Scenario::from_toml(name, text).unwrap_or_else(|e| panic!("{e}"));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10_000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn scenario_mutations(
        which in any::<proptest::sample::Index>(),
        ms in proptest::collection::vec(mutation(), 1..6),
    ) {
        let (name, original) = &originals()[which.index(originals().len())];
        let text = mutate(original.as_bytes(), &ms);
        if let Err(e) = Scenario::from_toml(name, &text) {
            let msg = e.to_string();
            prop_assert!(msg.starts_with(name.as_str()) && e.file == *name, "{msg}");
            match e.line {
                Some((line, col)) => {
                    let lines = text.lines().count().max(1);
                    prop_assert!(line >= 1 && line <= lines + 1 && col >= 1, "{msg}: {lines} lines");
                    prop_assert!(msg.starts_with(&format!("{name}:{line}:{col}: ")), "{msg}");
                }
                None => prop_assert!(
                    !e.key.is_empty() && !assigned(&text, &e.key),
                    "{msg}: no line, though the key is set in the file"
                ),
            }
        }
    }
}
