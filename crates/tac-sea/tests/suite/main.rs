//! Tac-sea's integration tests, one module per file, in one test binary: what they
//! share is compiled and linked once, and the tests of different files run side by side.
//! One file's tests: `cargo test -p tac-sea --test suite <file>::`.

mod convention;
mod default_vessel;
mod fuzz_parsers;
mod rao_coverage;
mod rao_import;
mod sea;
mod spectra;
mod support;
mod vessel_motion;
