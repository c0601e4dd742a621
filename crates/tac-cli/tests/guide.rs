//! The user guide (`docs/src/`, mdBook layout) and the README are checked here: every shell
//! snippet runs (in a scratch folder with `scenarios/` and `data/` linked and this build's `tac`
//! on the `PATH`), the `tac paper` output they show is the real one, the tables generated from
//! the code (scenario keys, series columns, metrics) are current, every chapter is in the
//! book, and ARCHITECTURE.md's crate graph is `cargo metadata`'s. The Rust snippets are the
//! doctests of `docs/doctest` (crate `tac-guide`), the Python ones run in
//! `bindings/python/tests/test_guide.py`.
//!
//! `TAC_BLESS=1 cargo test -p tac-cli --test guide` rewrites the generated tables and the graph.

mod guide_support;

use guide_support::{Snippet, blocks, generated, replace_generated, repo, run_sh};
use std::collections::BTreeSet;
use std::path::Path;
use std::process::{Child, Command, Stdio};

/// The guide's chapters and the README.
fn pages() -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(repo().join("docs/src"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    v.sort();
    v.push(repo().join("README.md"));
    v
}

#[test]
fn every_chapter_is_in_the_book_and_its_doctests() {
    let summary = std::fs::read_to_string(repo().join("docs/src/SUMMARY.md")).unwrap();
    let doctests = std::fs::read_to_string(repo().join("docs/doctest/lib.rs")).unwrap();
    for p in pages() {
        let name = p.file_name().unwrap().to_str().unwrap();
        if name == "SUMMARY.md" || name == "README.md" {
            continue;
        }
        assert!(
            summary.contains(&format!("({name})")),
            "{name} not in SUMMARY.md"
        );
        assert!(
            doctests.contains(&format!("\"{name}\"")),
            "{name} not in docs/doctest/lib.rs"
        );
    }
}

/// Every line of a shown output block but `...` appears in the real output, in order.
fn shown_in(shown: &str, real: &str, page: &Path) {
    let mut rest = real;
    for line in shown.lines().filter(|l| l.trim() != "...") {
        match rest.find(line) {
            Some(i) => rest = &rest[i + line.len()..],
            None => panic!(
                "{}: the shown line\n  {line}\nis not in `tac paper`'s output (in order):\n{real}",
                page.display()
            ),
        }
    }
}

#[test]
fn shell_snippets_run_and_the_paper_output_shown_is_real() {
    // The main job runs beside the snippets (they are one process at a time; it is the longest
    // of them) and its output is compared once they are done.
    let out = repo().join("target/tmp/guide/paper");
    let _ = std::fs::remove_dir_all(&out);
    let paper = Command::new(env!("CARGO_BIN_EXE_tac"))
        .args(["paper", "-q", "--out"])
        .arg(&out)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Ended if a snippet fails first (a test's panic must not leave it running).
    struct Ends(Option<Child>);
    impl Drop for Ends {
        fn drop(&mut self) {
            if let Some(c) = self.0.as_mut() {
                let _ = c.kill();
                let _ = c.wait();
            }
        }
    }
    let mut paper = Ends(Some(paper));
    let mut ran = 0;
    let mut paper_shown = Vec::new();
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for Snippet { lang, body, line } in blocks(&text) {
            let at = format!("{}:{line}", page.display());
            if lang == "text" && body.starts_with("TAC geometry:") {
                paper_shown.push((page.clone(), body));
                continue;
            }
            if lang != "sh" {
                continue;
            }
            // The README's two commands: the test command is this run itself; the main job
            // runs below and its output is compared with what the pages show.
            if body.contains("bash scripts/test.sh") {
                assert!(
                    body.contains("cargo run --release --bin tac -- paper"),
                    "{at}"
                );
                continue;
            }
            assert!(
                !body.contains("cargo run"),
                "{at}: a guide snippet calls `tac` (the test puts this build's on the PATH)"
            );
            run_sh(&body, &at);
            ran += 1;
        }
    }
    assert!(ran >= 4, "only {ran} shell snippets found");
    assert!(!paper_shown.is_empty());
    let o = paper.0.take().unwrap().wait_with_output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let real = String::from_utf8(o.stdout).unwrap();
    for (page, shown) in paper_shown {
        shown_in(&shown, &real, &page);
    }
}

#[test]
fn generated_tables_are_current() {
    let page = repo().join("docs/src/scenarios.md");
    let text = std::fs::read_to_string(&page).unwrap();
    let mut new = text.clone();
    for (name, table) in generated::tables() {
        new = replace_generated(&new, name, &table, &page);
    }
    if std::env::var_os("TAC_BLESS").is_some() {
        std::fs::write(&page, &new).unwrap();
    } else {
        assert!(
            new == text,
            "{}: a generated table is stale; `TAC_BLESS=1 cargo test -p tac-cli --test guide` \
             rewrites it",
            page.display()
        );
    }
}

/// The workspace's crates and what each depends on (normal and build dependencies among the
/// project's own crates), from `cargo metadata` of the workspace and of the Python module.
fn crate_graph() -> Vec<(String, BTreeSet<String>)> {
    let mut graph = Vec::new();
    for manifest in ["Cargo.toml", "bindings/python/Cargo.toml"] {
        let o = Command::new(env!("CARGO"))
            .args([
                "metadata",
                "--format-version",
                "1",
                "--no-deps",
                "--offline",
            ])
            .arg("--manifest-path")
            .arg(repo().join(manifest))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let meta: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        for p in meta["packages"].as_array().unwrap() {
            let name = p["name"].as_str().unwrap().to_string();
            let deps = p["dependencies"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|d| d["kind"].is_null() || d["kind"] == "build")
                .map(|d| d["name"].as_str().unwrap().to_string())
                .filter(|d| d.starts_with("tac-"))
                .collect();
            graph.push((name, deps));
        }
    }
    graph.sort();
    graph
}

#[test]
fn the_architecture_diagram_is_cargo_metadata() {
    let graph = crate_graph();
    // Layer by layer: a crate sits one above the highest of those it depends on.
    fn layer(n: &str, graph: &[(String, BTreeSet<String>)]) -> usize {
        graph
            .iter()
            .find(|(name, _)| name == n)
            .map_or(0, |(_, d)| {
                d.iter().map(|d| layer(d, graph) + 1).max().unwrap_or(0)
            })
    }
    let mut ordered: Vec<_> = graph
        .iter()
        .map(|(n, d)| (layer(n, &graph), n, d))
        .collect();
    ordered.sort();
    let mut block = String::new();
    for (_, name, deps) in ordered {
        let deps: Vec<&str> = deps.iter().map(String::as_str).collect();
        let deps = if deps.is_empty() {
            "(none of the project's)".to_string()
        } else {
            deps.join(", ")
        };
        block.push_str(&format!("{name:<22} -> {deps}\n"));
    }
    let page = repo().join("ARCHITECTURE.md");
    let text = std::fs::read_to_string(&page).unwrap();
    let new = replace_generated(
        &text,
        "crate-graph",
        &format!("```text\n{block}```\n"),
        &page,
    );
    if std::env::var_os("TAC_BLESS").is_some() {
        std::fs::write(&page, &new).unwrap();
    } else {
        assert!(
            new == text,
            "ARCHITECTURE.md's crate graph is not cargo metadata's; `TAC_BLESS=1 cargo test -p \
             tac-cli --test guide` rewrites it:\n{block}"
        );
    }
    // The arrows that must never exist (ARCHITECTURE.md).
    let deps = |n: &str| {
        graph
            .iter()
            .find(|(name, _)| name == n)
            .map(|(_, d)| d.clone())
            .unwrap_or_default()
    };
    for low in [
        "tac-kinematics",
        "tac-control",
        "tac-io",
        "tac-sea",
        "tac-workspace",
    ] {
        for high in ["tac-sim", "tac-operability", "tac-view", "tac-cli"] {
            assert!(!deps(low).contains(high), "{low} -> {high}");
        }
    }
    assert!(!deps("tac-sim").contains("tac-operability"));
    assert!(!deps("tac-sim").contains("tac-view"));
    assert!(!deps("tac-view").contains("tac-cli") && !deps("tac-view").contains("tac-operability"));
    assert!(!deps("tac-sea").contains("tac-workspace"));
    assert!(!deps("tac-workspace").contains("tac-sea"));
    for c in ["tac-sea", "tac-workspace", "tac-io"] {
        assert!(!deps(c).contains("tac-control"), "{c} -> tac-control");
    }
    assert!(!deps("tac-control").contains("tac-io"));
    assert!(
        !deps("tac-python").contains("tac-cli"),
        "the bindings use tac-cli"
    );
}
