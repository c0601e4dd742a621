//! The `tac` program's integration tests, one module per file, in one test binary: what they
//! share is compiled and linked once, and the tests of different files run side by side.
//! One file's tests: `cargo test -p tac-cli --test suite <file>::`.
//! `tests/guide.rs`, `tests/live.rs` stay binaries of their own (they run alone).

mod cli;
mod formats;
mod studies;
