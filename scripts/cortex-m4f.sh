#!/usr/bin/env bash
# The controller on an emulated Cortex-M4F (issue 18): records a run's MRU bytes and encoder
# readings with the host's f32 and f64 commands (examples/cortex-m4f/recorder, a member of the
# main workspace), builds the firmware for thumbv7em-none-eabihf with that recording (its own
# workspace, examples/cortex-m4f/firmware), runs it under QEMU's mps2-an386 (installed from
# Debian's packages if missing) with -icount shift=0 and semihosting, and fails unless the
# firmware's commands match the host's. Prints the SysTick counts per tick (x40 = instructions
# under -icount shift=0). Bounded: QEMU is killed after 300 s.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-qemu.sh
target=thumbv7em-none-eabihf
rustup target list --installed | grep -qx "$target" || rustup target add "$target"

input="$(pwd)/target/cortex-m4f-recording.bin"
mkdir -p target
# The test command has built the recorder (TAC_PREBUILT) with the workspace's features.
[ -n "${TAC_PREBUILT:-}" ] || cargo build --locked -q -p tac-firmware-recorder
target/debug/tac-firmware-recorder "$input" 2000
cd examples/cortex-m4f/firmware
cargo fmt -- --check
TAC_FIRMWARE_INPUT="$input" cargo build --release --locked -q
TAC_FIRMWARE_INPUT="$input" cargo clippy --release --locked -q -- -D warnings
timeout 300 qemu-system-arm -cpu cortex-m4 -machine mps2-an386 -nographic \
    -semihosting-config enable=on,target=native -icount shift=0 \
    -kernel "target/$target/release/tac-cortex-m4f"
