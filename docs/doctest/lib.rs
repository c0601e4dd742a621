//! The user guide's Rust snippets as doctests: every ```rust block of `README.md` and of the
//! chapters in `docs/src/` is compiled and run by `cargo test -p tac-guide` (and so by
//! `cargo test --workspace`); a snippet that no longer builds or runs fails the suite.

#[doc = include_str!("../../README.md")]
pub mod readme {}

macro_rules! chapters {
    ($($name:ident => $file:literal),* $(,)?) => {$(
        #[doc = include_str!(concat!("../src/", $file))]
        pub mod $name {}
    )*};
}

chapters! {
    introduction => "introduction.md",
    layout => "layout.md",
    paper => "paper.md",
    scenarios => "scenarios.md",
    crane => "crane.md",
    load => "load.md",
    operability => "operability.md",
    view => "view.md",
    live => "live.md",
    c => "c.md",
    fmu => "fmu.md",
    controller => "controller.md",
    sea => "sea.md",
    kinematics => "kinematics.md",
    python => "python.md",
    performance => "performance.md",
    testing => "testing.md",
}
