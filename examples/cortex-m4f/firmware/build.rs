//! Puts memory.x where the linker finds it, and passes the recording's path to the build.
use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    std::fs::copy("memory.x", out.join("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-env-changed=TAC_FIRMWARE_INPUT");
    if let Ok(p) = std::env::var("TAC_FIRMWARE_INPUT") {
        println!("cargo:rerun-if-changed={p}");
    }
}
