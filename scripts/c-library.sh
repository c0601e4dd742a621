#!/usr/bin/env bash
# The C library (crates/tac-ffi, issue 32): its header compiles alone under
# -std=c99 -Wall -Wextra -Werror -pedantic; the README's C block compiles and runs; the C host
# program (examples/c/replay.c, the
# system C compiler, libtac_ffi.a) replays the Cortex-M4F example's recorded run and must give
# the Rust controller's commands bit for bit, f64 and f32; then the staticlib for
# thumbv7em-none-eabihf (`firmware` profile) must have no panic path left (its panic handler
# calls an undefined symbol), and the C firmware (examples/c/firmware, arm-none-eabi-gcc,
# every exported function kept) links and runs under QEMU's mps2-an386 like the Rust firmware,
# with the same bit-for-bit check and its SysTick counts per tick. Bounded: QEMU is killed
# after 300 s. The recording is scripts/cortex-m4f.sh's (made here if missing).
set -euo pipefail
cd "$(dirname "$0")/.."

header=crates/tac-ffi/include/tac.h
recording="$(pwd)/target/cortex-m4f-recording.bin"
out=target/c-library
mkdir -p "$out"
warn=(-std=c99 -Wall -Wextra -Werror -pedantic)

echo "header: $header compiles alone (${warn[*]})"
cc "${warn[@]}" -fsyntax-only -x c "$header"

# The test command has built the library and the recorder (TAC_PREBUILT) with the workspace's
# features.
[ -n "${TAC_PREBUILT:-}" ] || cargo build --locked -q -p tac-ffi -p tac-firmware-recorder
[ -s "$recording" ] || target/debug/tac-firmware-recorder "$recording" 2000

echo "host: examples/c/replay.c against libtac_ffi.a ($(cc --version | head -1))"
cc "${warn[@]}" -O2 -I crates/tac-ffi/include -I examples/c examples/c/replay.c \
    target/debug/libtac_ffi.a -lpthread -ldl -lm -o "$out/tac-replay"
"$out/tac-replay" "$recording"

echo "README: its C block compiles and runs (exit 0: compensating, no fault)"
awk '/^```c$/ {on = 1; next} /^```$/ {on = 0} on' README.md >"$out/readme.c"
[ -s "$out/readme.c" ]
cc "${warn[@]}" -I crates/tac-ffi/include "$out/readme.c" target/debug/libtac_ffi.a \
    -lpthread -ldl -lm -o "$out/readme"
"$out/readme"

bash scripts/install-arm-gcc.sh
bash scripts/install-qemu.sh
target=thumbv7em-none-eabihf
rustup target list --installed | grep -qx "$target" || rustup target add "$target"
cargo rustc --locked -q -p tac-ffi --profile firmware --target "$target" --crate-type staticlib
lib="target/$target/firmware/libtac_ffi.a"
symbols="$(arm-none-eabi-nm "$lib" 2>/dev/null)"
if grep -q "U tac_ffi_panic_path_linked" <<<"$symbols"; then
    echo "FAIL: $lib has a panic path left (it calls tac_ffi_panic_path_linked)"
    exit 1
fi
# Every function the header declares is in the firmware's table of kept exports.
missing=0
for f in $(grep -oE '^[A-Za-z_][A-Za-z0-9_ *]* \**(tac_[a-z0-9_]+)\(' "$header" | grep -oE 'tac_[a-z0-9_]+\($' | tr -d '('); do
    grep -q "(AnyFunction)$f,\$" examples/c/firmware/main.c || { echo "FAIL: $f is not kept by examples/c/firmware/main.c"; missing=1; }
done
[ "$missing" = 0 ]
echo "firmware: examples/c/firmware with $(arm-none-eabi-gcc --version | head -1)"
arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 "${warn[@]}" -O2 \
    -ffreestanding -ffunction-sections -fdata-sections -nostdlib \
    -I crates/tac-ffi/include -I examples/c -I examples/c/firmware \
    "-DTAC_RECORDING=\"$recording\"" -T examples/c/firmware/link.ld \
    -Wl,--gc-sections -Wl,-z,noexecstack \
    examples/c/firmware/startup.c examples/c/firmware/main.c "$lib" -lgcc \
    -o "$out/tac-c-firmware.elf"
arm-none-eabi-size "$out/tac-c-firmware.elf"
echo
timeout 300 qemu-system-arm -cpu cortex-m4 -machine mps2-an386 -nographic \
    -semihosting-config enable=on,target=native -icount shift=0 \
    -kernel "$out/tac-c-firmware.elf"
