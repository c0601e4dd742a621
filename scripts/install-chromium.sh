#!/usr/bin/env bash
# Debian's chromium, unless it is already there: the browser the Python tests drive headless
# (Playwright pointed at /usr/bin/chromium) to check `tac view`'s page. The test command starts
# it early, beside the Rust steps, after QEMU's install (one apt at a time). Its recommended
# packages are not needed headless (WebGL is its own SwiftShader), but for a font: Liberation.
set -euo pipefail
command -v chromium >/dev/null 2>&1 && exit 0
echo "installing chromium (Debian package)"
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends chromium fonts-liberation >/dev/null
chromium --version
