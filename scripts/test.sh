#!/usr/bin/env bash
# Every test of the project: formatting, lints, docs, the Rust test suites, the firmware link
# check (host no_std binary + thumbv7em-none-eabihf build), the Cortex-M4F firmware under QEMU,
# the C library (host program and C firmware under QEMU) and the Python module (built and
# installed into a fresh venv, then its pytest suite with the stub check). Run from anywhere;
# exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each step's header says when it started (seconds into the run), for the suite's time budget.
step() { printf '\n==> %s (at %d s)\n' "$*" "$SECONDS"; }
# Incremental state only pays when the same crates are rebuilt; on a fresh clone it costs time
# and a gigabyte of disk. A developer who wants it sets CARGO_INCREMENTAL=1.
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"

# Beside the Rust steps, from the start, and waited for where they are used: QEMU,
# arm-none-eabi-gcc and chromium from Debian's packages (the Cortex-M4F and C library steps;
# the Python step's browser test), and a fresh venv with the Python module's test
# dependencies, then the module's wheel (the Python step): downloads that would leave the cores
# idle, and a release build that takes its share of them. Their logs are under $prep; a step
# whose preparation failed prints the log and does the work itself (with its retries), so
# nothing is skipped.
prep="$(mktemp -d)"
venv="$prep/venv"
# The registry's downloads are retried: a connection cut mid-wheel is waited out and tried
# again, three times at most. pip reports a full disk as the same interrupted download; `df`
# tells which it is. (CI's run of stop 38 failed so: pyarrow's 63 MB wheel stopped at 31 MB six
# times. The tests' Parquet engine is now fastparquet, 2 MB with cramjam.)
pip_install() {
    local attempt
    for attempt in 1 2 3; do
        if "$venv/bin/python" -m pip install --quiet --retries 10 --timeout 60 "$@"; then
            return 0
        fi
        echo "NOTE: pip install failed (attempt $attempt of 3)"
        [ "$attempt" -lt 3 ] && sleep $((attempt * 30))
    done
    return 1
}
declare -A prepared_pid
prepare() { # name, command...: runs the command in the background, its log in $prep/name.log
    local name="$1"
    shift
    "$@" >"$prep/$name.log" 2>&1 &
    prepared_pid[$name]=$!
}
prepared() { # name: waits for it; true if it succeeded, else prints its log
    local rc=0
    wait "${prepared_pid[$1]}" || rc=$?
    [ "$rc" = 0 ] && return 0
    echo "NOTE: preparing $1 in the background failed (exit $rc); its log:"
    cat "$prep/$1.log" || true
    return 1
}
# A failing step ends the run; what was started beside it ends with it, children and all.
kill_tree() {
    local child
    for child in $(pgrep -P "$1"); do kill_tree "$child"; done
    kill "$1" 2>/dev/null || true
}
trap 'for job in $(jobs -p); do kill_tree "$job"; done' EXIT
# (Called where errexit does not apply: each command's failure is returned explicitly.)
new_venv() {
    rm -rf "$venv"
    python3 -m venv "$venv" && pip_install --upgrade pip
}
python_env() {
    new_venv || return 1
    # The module's requirements and its [test] extra's, read from pyproject.toml.
    "$venv/bin/python" -c 'import tomllib; p = tomllib.load(open("bindings/python/pyproject.toml", "rb"))["project"]; print("\n".join(p.get("dependencies", []) + p["optional-dependencies"]["test"]))' \
        >"$prep/requirements.txt" || return 1
    pip_install -r "$prep/requirements.txt" || return 1
    "$venv/bin/python" -m pip wheel --quiet --no-deps --wheel-dir "$prep/wheel" ./bindings/python
}
# One apt at a time: QEMU's install, then arm-none-eabi-gcc's, then chromium's.
prepare debian bash -c 'bash scripts/install-qemu.sh && bash scripts/install-arm-gcc.sh && bash scripts/install-chromium.sh'
prepare python python_env

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy (all targets, warnings are errors)"
cargo clippy --workspace --all-targets --locked -- -D warnings

step "cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked

step "cargo test (workspace)"
# The live tests judge e_c only when the runner and the rig say they held their deadlines;
# when they did not, they write why here, and it is printed: a pass is never silent.
not_judged=target/tmp/live-not-judged.txt
rm -f "$not_judged"
cargo test --workspace --locked
# What the later steps run, built once in the tests' own unit graph (`--tests`: the same
# features, dev-dependencies included, so nothing built above is built again; a `-p` build
# resolves features for its package alone and rebuilt the dependencies: 1 min 45 s for tac-fmu
# on a fresh clone): the FMUs' shared library (a cdylib, which no test builds) beside
# target/debug/tac for the Python step's FMPy and libcosim tests and the guide's FMU snippets,
# the C library for scripts/c-library.sh, the firmware recorder for scripts/cortex-m4f.sh
# (TAC_PREBUILT tells them).
cargo build --workspace --locked --lib --bins --tests
export TAC_PREBUILT=1
if [ -s "$not_judged" ]; then
    echo "NOTE: live tests not judged on this host (they passed without comparing e_c):"
    cat "$not_judged"
fi

step "firmware link check: #![no_std] #![no_main] binary on the host, no allocator"
# Links only without std/alloc; with panic-never, only if no panic path survives in the calls.
cargo build --release --locked --manifest-path tests/firmware-link/Cargo.toml --features panic-never
tests/firmware-link/target/release/tac-firmware-link
echo "firmware link check: linked with no panic path, round trip passed (exit 0)"

step "firmware build: thumbv7em-none-eabihf (Cortex-M4F)"
target=thumbv7em-none-eabihf
if ! rustup target list --installed 2>/dev/null | grep -qx "$target"; then
    rustup target add "$target" || true
fi
if rustup target list --installed 2>/dev/null | grep -qx "$target"; then
    cargo build --locked -p tac-kinematics -p tac-control -p tac-io --target "$target"
    cargo build --locked --release -p tac-kinematics -p tac-control -p tac-io --target "$target"
else
    echo "NOTE: the $target target could not be installed on this machine;"
    echo "      the cross build was NOT run (the host no_std link check above did run)."
fi

# The Python bindings' lints beside the two QEMU steps, which keep one core busy and leave the
# other mostly idle (their instruction counts are QEMU's, -icount, whatever else runs). A
# failure is reported, and the lints run again in the foreground, at the Python step.
bindings_lint() {
    cargo fmt --manifest-path bindings/python/Cargo.toml -- --check &&
        cargo clippy --locked --manifest-path bindings/python/Cargo.toml --all-targets -- -D warnings
}
prepare bindings_lint bindings_lint

step "Cortex-M4F under QEMU: the f32 and f64 controller on a recorded input, against the host"
prepared debian || true # cortex-m4f.sh runs scripts/install-qemu.sh again, in the foreground
bash scripts/cortex-m4f.sh

step "C library: header, C host program and C firmware under QEMU, against the Rust controller"
bash scripts/c-library.sh

step "Python module: fmt, clippy, build and install into a fresh venv, pytest (+ stubtest)"
prepared bindings_lint || bindings_lint
bash scripts/install-chromium.sh # at once if the preparation installed it
if prepared python; then
    # The dependencies are in; the wheel built beside the Rust steps, with its [test] extra.
    pip_install "$(ls "$prep"/wheel/*.whl)[test]"
else
    new_venv
    pip_install ./bindings/python'[test]'
fi
# Two processes (pytest-xdist): the two mypy runs alone are 40 s of one core.
(cd bindings/python && "$venv/bin/python" -m pytest -q -n 2 tests)
rm -rf "$prep" # the venv and the wheel (a gigabyte); kept when a step fails, for its logs

step "all tests passed"
