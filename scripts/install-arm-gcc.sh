#!/usr/bin/env bash
# arm-none-eabi-gcc from Debian's packages (gcc-arm-none-eabi, binutils-arm-none-eabi), unless
# it is already there: the C firmware of scripts/c-library.sh. The test command starts it
# early, beside the Rust steps, after QEMU's and chromium's installs (one apt at a time).
set -euo pipefail
command -v arm-none-eabi-gcc >/dev/null 2>&1 && exit 0
echo "installing arm-none-eabi-gcc (Debian package)"
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends gcc-arm-none-eabi >/dev/null
arm-none-eabi-gcc --version | head -1
