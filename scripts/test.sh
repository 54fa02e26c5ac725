#!/usr/bin/env bash
# Installs what is missing, builds everything in the sanitizer build, and runs
# every test through ctest. The README's test command; CI runs exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh test
cmake --preset debug
cmake --build --preset debug --parallel "$(nproc)"
ctest --preset debug --parallel "$(nproc)"
