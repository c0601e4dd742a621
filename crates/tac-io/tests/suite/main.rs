//! Tac-io's integration tests, one module per file, in one test binary: what they
//! share is compiled and linked once, and the tests of different files run side by side.
//! One file's tests: `cargo test -p tac-io --test suite <file>::`.

mod conventions;
mod frames;
mod fuzz;
mod hostile;
mod outliers;
mod predictor;
mod round_trip;
