//! The kinematics' integration tests, one module per file, in one test binary: what they
//! share is compiled and linked once, and the tests of different files run side by side.
//! One file's tests: `cargo test -p tac-kinematics --test suite <file>::`.

mod batch;
mod common;
mod crane;
mod f32_accuracy;
mod frames;
mod regressions;
mod round_trips;
