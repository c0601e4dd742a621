//! The operability study's integration tests, one module per file, in one test binary: what they
//! share is compiled and linked once, and the tests of different files run side by side.
//! One file's tests: `cargo test -p tac-operability --test suite <file>::`.

mod linear;
mod study;
