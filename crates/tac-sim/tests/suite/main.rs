//! The simulator's integration tests, one module per file, in one test binary: what they
//! share is compiled and linked once, and the tests of different files run side by side.
//! One file's tests: `cargo test -p tac-sim --test suite <file>::`.

mod common;
mod crane;
mod fuzz_scenario;
mod hostile_loop;
mod load;
mod mru_link;
mod rao_carried;
mod reliability;
mod sea_kinds;
mod simulation;
// The byte mutations of tac-sea's parser fuzz tests, for the scenario files.
#[path = "../../../tac-sea/tests/suite/support/mod.rs"]
mod support;
