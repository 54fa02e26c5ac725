#!/usr/bin/env bash
# Installs what is missing, builds everything in the sanitizer build, and runs
# every test through ctest. The README's test command; CI runs exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh test
cmake --preset debug
cmake --build --preset debug --parallel "$(nproc)"
# One slot more than cores: the clang release build (release.clang) runs at
# the lowest priority beside the other tests (tests/release/CMakeLists.txt).
ctest --preset debug --parallel "$(( $(nproc) + 1 ))"
