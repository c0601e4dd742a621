//! The controller's integration tests, one module per file, in one test binary: what they
//! share is compiled and linked once, and the tests of different files run side by side.
//! One file's tests: `cargo test -p tac-control --test suite <file>::`.

mod claims;
mod common;
mod controller;
mod crane_loop;
mod reacquire;
mod robustness;
