//! Link the C library for `exit` and the C runtime's `_start`, which calls our `main`.
fn main() {
    println!("cargo:rustc-link-lib=c");
}
