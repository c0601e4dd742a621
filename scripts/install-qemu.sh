#!/usr/bin/env bash
# qemu-system-arm from Debian's packages, unless it is already there (for the Cortex-M4F run,
# scripts/cortex-m4f.sh; the test command starts it early, beside the Rust steps).
set -euo pipefail
command -v qemu-system-arm >/dev/null 2>&1 && exit 0
echo "installing qemu-system-arm (Debian package)"
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends qemu-system-arm >/dev/null
