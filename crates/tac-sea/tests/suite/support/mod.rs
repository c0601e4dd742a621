//! Byte-level mutations of a file's text for the parser fuzz tests (here and in tac-sim's
//! scenario fuzz test, which includes this file), and the check that an error names its place.
#![allow(dead_code)]

use proptest::prelude::*;
use proptest::sample::Index;

/// One byte-level change.
#[derive(Debug, Clone)]
pub enum Mutation {
    Flip(Index, u8),
    Set(Index, u8),
    Insert(Index, &'static str),
    Delete(Index, usize),
    Truncate(Index),
    DuplicateLine(Index),
}

/// Tokens that make parsers think: non-numbers, extremes, separators.
const TOKENS: [&str; 14] = [
    "NaN", "inf", "-inf", "1e999", "-0", "1e308", "\n", ",", " ", "#", "7", "0", "-1", "\u{feff}",
];

pub fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<Index>(), 0u8..8).prop_map(|(i, b)| Mutation::Flip(i, b)),
        (any::<Index>(), any::<u8>()).prop_map(|(i, b)| Mutation::Set(i, b)),
        (any::<Index>(), proptest::sample::select(&TOKENS[..]))
            .prop_map(|(i, t)| Mutation::Insert(i, t)),
        (any::<Index>(), 1usize..200).prop_map(|(i, n)| Mutation::Delete(i, n)),
        any::<Index>().prop_map(Mutation::Truncate),
        any::<Index>().prop_map(Mutation::DuplicateLine),
    ]
}

pub fn mutate(original: &[u8], ms: &[Mutation]) -> String {
    let mut b = original.to_vec();
    for m in ms {
        if b.is_empty() {
            break;
        }
        match m {
            Mutation::Flip(i, bit) => {
                let i = i.index(b.len());
                b[i] ^= 1 << bit;
            }
            Mutation::Set(i, v) => {
                let i = i.index(b.len());
                b[i] = *v;
            }
            Mutation::Insert(i, t) => {
                let i = i.index(b.len() + 1);
                b.splice(i..i, t.bytes());
            }
            Mutation::Delete(i, n) => {
                let i = i.index(b.len());
                b.drain(i..(i + n).min(b.len()));
            }
            Mutation::Truncate(i) => b.truncate(i.index(b.len())),
            Mutation::DuplicateLine(i) => {
                let i = i.index(b.len());
                let start = b[..i]
                    .iter()
                    .rposition(|&c| c == b'\n')
                    .map_or(0, |p| p + 1);
                let end = b[i..]
                    .iter()
                    .position(|&c| c == b'\n')
                    .map_or(b.len(), |p| i + p + 1);
                let line = b[start..end].to_vec();
                b.splice(end..end, line);
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

/// The refusal names `file` and a line in 1..=lines+1, or says the file is empty.
pub fn names_the_place(msg: &str, file: &str, text: &str) {
    let rest = msg
        .strip_prefix(file)
        .unwrap_or_else(|| panic!("`{msg}` does not start with the file {file}"));
    let line: usize = rest
        .strip_prefix(':')
        .and_then(|r| r.split(':').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("`{msg}` names no line"));
    let lines = text.lines().count();
    assert!(
        (1..=lines + 1).contains(&line),
        "`{msg}`: line {line} of {lines}"
    );
    if text.trim().is_empty() {
        assert!(
            msg.contains("empty"),
            "`{msg}` should say the file is empty"
        );
    }
}
