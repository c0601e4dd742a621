//! `include/tac.h` is what cbindgen generates from this crate now (the test command fails on a
//! stale header); `TAC_BLESS=1 cargo test -p tac-ffi --test header` rewrites it.

use std::path::Path;

#[test]
fn the_committed_header_is_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut generated = Vec::new();
    cbindgen::Builder::new()
        .with_crate(dir)
        .with_config(config)
        .generate()
        .expect("cbindgen parses the crate")
        .write(&mut generated);
    let path = dir.join("include/tac.h");
    if std::env::var_os("TAC_BLESS").is_some() {
        std::fs::write(&path, &generated).expect("write include/tac.h");
        return;
    }
    let committed = std::fs::read(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} is not what cbindgen generates from the crate: run \
         TAC_BLESS=1 cargo test -p tac-ffi --test header, and commit it",
        path.display()
    );
}
